// What the coating components read from a DEM collisions table: the host-host rows of the
// statistics window, the window's length, how many hosts there are and their radius. Each of
// the last three comes from the component's parameter when the user gave it, else from the
// table's meta (written by dem.device), else it is an error that says which to give.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "maic/plugin.hpp"

namespace maic::coating_plugin {

struct CollisionWindow {
  std::vector<std::size_t> rows;  // host-host rows of the table
  std::string pair;               // "host-host" for host species "host"
  double window = 0;              // s
  std::size_t hosts = 0;
  double host_radius = 0;  // m
  std::string window_source, hosts_source, radius_source;
  std::vector<std::string> pairs_present;  // every distinct pair name in the table
};

// The parameters this reads (shared by the components): host_species, window, host_count,
// host_radius.
std::vector<ParamSpec> collision_window_params();

// Throws maic::Error with a message naming the input, the column or meta key, and what to give.
// A table without host-host rows is an error (the coating time would be infinite) unless
// allow_none.
CollisionWindow read_collision_window(const RunContext& ctx, const Table& collisions,
                                      bool allow_none = false);

// "host-host: 968 of 17887 collisions in a 0.1 s window, 1000 hosts of radius 100 um (window:
// the table's meta; ...)".
std::string describe(const CollisionWindow& w, std::size_t table_rows);

}  // namespace maic::coating_plugin
