// Every shared schema by name, for components that take a schema name as a parameter
// (io.read_csv). Add a schema here when it gets its own header.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "maic/schemas/collisions.hpp"
#include "maic/schemas/critical_velocity.hpp"
#include "maic/schemas/granular_state.hpp"

namespace maic::schemas {

inline std::vector<Schema> all() {
  return {collisions(), critical_velocity(), granular_state()};
}

inline std::optional<Schema> find(std::string_view name) {
  for (auto& s : all())
    if (s.name == name) return s;
  return std::nullopt;
}

inline std::vector<std::string> names() {
  std::vector<std::string> out;
  for (const auto& s : all()) out.push_back(s.name);
  return out;
}

}  // namespace maic::schemas
