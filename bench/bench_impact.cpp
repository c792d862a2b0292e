// impact.guest_host on 10^6 synthetic host-host collisions (the goal: under 1 s on one
// core), and the Maugis-Dugdale radius by table lookup against the direct solve. Usage:
//   maic_bench_impact [google-benchmark flags]
// BM_GuestHost runs the component as a workflow node does (maic::invoke on the module that maic
// loads: parameter resolution, the validate hook, input and output checks), without HDF5.
#include <benchmark/benchmark.h>
#include <dlfcn.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/contact_mechanics.hpp"
#include "engine/maugis_dugdale_table.hpp"
#include "maic/invoke.hpp"

namespace {

using namespace maic::impact;

// Alumina guest (100 nm) on PMMA (100 um), Table 3.1; lambda of that pair at z0 = 0.4 nm.
constexpr double kW = 0.2162;
const double kReff = effective_radius(100e-9, 100e-6);
const double kK = contact_modulus_K(k_constant(345e9, 0.26), k_constant(3.3e9, 0.5));
constexpr double kLambda = 1.8;

// Forces log-uniform in 1e-5..0.1 N and velocities log-uniform in 1e-3..1 m/s, like the thesis's
// host-host distributions (Figs 4.27, 4.28), with every tenth row a magnet-host collision.
maic::Table synthetic_collisions(std::size_t n) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<std::string> pair(n);
  std::vector<double> t(n), d(n, 4e-5), v(n), F(n), overlap(n, 2e-7), Ft(n, 4e-3);
  for (std::size_t i = 0; i < n; ++i) {
    pair[i] = i % 10 == 9 ? "magnet-host" : "host-host";
    t[i] = 1e-7 * static_cast<double>(i);
    v[i] = std::pow(10.0, -3 + 3 * u(rng));
    F[i] = std::pow(10.0, -5 + 4 * u(rng));
  }
  maic::Table c;
  c.add("pair", std::move(pair)).add("t_start", "s", std::move(t)).add("duration", "s", d);
  c.add("normal_velocity", "m/s", std::move(v)).add("max_normal_force", "N", std::move(F));
  c.add("max_overlap", "m", overlap).add("max_tangential_force", "N", Ft);
  return c;
}

#ifdef MAIC_IMPACT_PLUGIN
const maic::Component& guest_host() {
  static const maic::Component* c = [] {
    void* handle = dlopen(MAIC_IMPACT_PLUGIN, RTLD_NOW | RTLD_LOCAL);
    if (!handle) throw std::runtime_error(dlerror());
    auto entry =
        reinterpret_cast<const maic_plugin_header* (*)()>(dlsym(handle, MAIC_PLUGIN_ENTRY_NAME));
    for (const auto& comp : entry()->library()->components)
      if (comp.name == "impact.guest_host") return &comp;
    throw std::runtime_error("no impact.guest_host");
  }();
  return *c;
}

void BM_GuestHost(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  // Built once: copying a million-row table (with its strings) is not the component's cost.
  const std::map<std::string, maic::Datum> inputs = {{"collisions", synthetic_collisions(n)}};
  // The synthetic forces are the loads (the table has no reduced_mass or effective_radius for the
  // default force_from: hertz_impact), each on one guest: 10^6 guests, not one per collision at
  // each of the default load sharing's 17 coverage levels.
  const maic::Value::Map params = {{"formulas", state.range(1) ? "thesis" : "corrected"},
                                   {"force_from", "dem"},
                                   {"load_sharing", "single"}};
  std::size_t rows = 0;
  for (auto _ : state) {
    auto out = maic::invoke(guest_host(), params, inputs);
    rows = std::get<maic::Table>(out.at("bonds")).rows();
    benchmark::DoNotOptimize(out);
  }
  state.counters["collisions"] = static_cast<double>(n);
  state.counters["selected"] = static_cast<double>(rows);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}
BENCHMARK(BM_GuestHost)
    ->ArgsProduct({{1000000}, {0, 1}})
    ->ArgNames({"rows", "thesis"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
#endif

void BM_MdDirect(benchmark::State& state) {
  double P = 1e-5;
  for (auto _ : state) {
    benchmark::DoNotOptimize(maugis_dugdale_contact_radius(P, kW, kReff, kK, kLambda));
    P = P < 0.1 ? P * 1.1 : 1e-5;
  }
}
BENCHMARK(BM_MdDirect)->Unit(benchmark::kMicrosecond);

void BM_MdTableBuild(benchmark::State& state) {
  for (auto _ : state) {
    MaugisDugdaleRadiusTable table(kW, kReff, kK, kLambda, 1e-5, 0.1);
    benchmark::DoNotOptimize(table.nodes());
  }
}
BENCHMARK(BM_MdTableBuild)->Unit(benchmark::kMillisecond);

void BM_MdTableLookup(benchmark::State& state) {
  const MaugisDugdaleRadiusTable table(kW, kReff, kK, kLambda, 1e-5, 0.1);
  double P = 1e-5;
  for (auto _ : state) {
    benchmark::DoNotOptimize(table.radius(P));
    P = P < 0.1 ? P * 1.001 : 1e-5;
  }
}
BENCHMARK(BM_MdTableLookup)->Unit(benchmark::kNanosecond);

}  // namespace

BENCHMARK_MAIN();
