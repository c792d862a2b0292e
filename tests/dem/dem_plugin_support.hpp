// Shared by the test_plugin_dem*.cpp files: dem.device from the module as it ships (dlopen, like
// `maic` does), run through maic::invoke, and small parameter sets.
#pragma once

#include <dlfcn.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "maic/invoke.hpp"
#include "maic/yaml.hpp"

namespace dem_test {

using maic::Table;
using maic::Value;

inline const maic::Component& device() {
  // Never closed: the component's std::function objects live in the module.
  static const maic::Library* lib = [] {
    void* handle = dlopen(MAIC_DEM_PLUGIN, RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw std::runtime_error(dlerror());
    auto entry =
        reinterpret_cast<const maic_plugin_header* (*)()>(dlsym(handle, MAIC_PLUGIN_ENTRY_NAME));
    if (!entry) throw std::runtime_error("no entry point");
    const maic_plugin_header* header = entry();
    if (header->abi_version != MAIC_ABI_VERSION) throw std::runtime_error("ABI mismatch");
    return header->library();
  }();
  for (const auto& c : lib->components)
    if (c.name == "dem.device") return c;
  throw std::runtime_error("no dem.device");
}

inline Value& param(Value::Map& p, const std::string& name) {
  for (auto& [k, v] : p)
    if (k == name) return v;
  p.emplace_back(name, Value());
  return p.back().second;
}

inline Value vec(double x, double y, double z) {
  return Value(Value::List{Value(x), Value(y), Value(z)});
}

// Hosts of 200 um settling from the bottom 4 mm of a 5 x 5 x 10 mm box after 2 ms: collisions
// from the first milliseconds of the 8 ms run (the checkpoint and stream tests).
inline Value::Map settling_bed(int hosts) {
  return {
      {"box", Value(Value::Map{{"x", Value("5 mm")}, {"y", Value("5 mm")}, {"z", Value("10 mm")}})},
      {"species",
       maic::parse_yaml_text("- {name: host, count: " + std::to_string(hosts) +
                                 ", radius: 200 um, density: 1190, stiffness: 100 N/m}\n",
                             "species.yaml")},
      {"insert_height", Value("4 mm")},
      {"settle", Value("2 ms")},
      {"duration", Value("8 ms")},
      {"time_step", Value("1 us")},
      {"sample_every", Value("1 ms")}};
}

constexpr double kPi = 3.14159265358979323846;
constexpr double kMu0 = 1.25663706212e-6;  // [N/A^2] (CODATA 2018)

}  // namespace dem_test
