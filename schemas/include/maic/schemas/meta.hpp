// Metadata that crosses plugins: the keys one component writes into a table's meta and another
// reads back as a number (dem.device's collisions -> impact and coating; impact.guest_host's
// bonds -> coating). Written by set_quantity at full precision (the shortest text that reads
// back to the same double) with the SI unit, read by quantity with a clear error, so that
// no value loses digits between two scales.
#pragma once

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "maic/errors.hpp"
#include "maic/format.hpp"
#include "maic/table.hpp"
#include "maic/units.hpp"

namespace maic::schemas::meta {

// collisions (dem.device): the radius of the species named "host" [m], the statistics window's
// length [s], and count_<species> (an integer) per species
inline constexpr const char* kHostRadius = "host_radius";
inline constexpr const char* kWindowDuration = "window_duration";
inline std::string count_key(const std::string& species) {
  return "count_" + species;
}
// collisions whose rows went to a file as the run went (dem.device's collision_stream): the
// file; the table itself has no rows. A component that needs the rows calls require_rows.
inline constexpr const char* kStreamedTo = "streamed_to";

// bonds (impact.guest_host): the guest's radius and both densities [m, kg m^-3]
inline constexpr const char* kGuestRadius = "guest_radius";
inline constexpr const char* kGuestDensity = "guest_density";
inline constexpr const char* kHostDensity = "host_density";

// "<value> <unit>" at full precision; the number alone for a dimensionless value.
inline void set_quantity(Table& t, const std::string& key, double si, const Dimension& d) {
  t.meta[key] = format_exact(si) + (d.dimensionless() ? "" : " " + d.si_unit());
}

// The value of `key` in SI (a unit in the text is converted; none means SI), NaN when the key is
// absent. A value that is not a quantity of dimension d is an Error naming `input` and the key.
inline double quantity(const Table& t, const std::string& key, const Dimension& d,
                       const std::string& input) {
  const auto it = t.meta.find(key);
  if (it == t.meta.end()) return NAN;
  try {
    return parse_si(it->second, d);
  } catch (const UnitError& e) {
    throw Error("input '" + input + "': meta " + key + " = '" + it->second + "': " + e.what());
  }
}

// Throws an Error naming `input` when t's rows were streamed to a file (kStreamedTo): an empty
// table would otherwise read as a run without collisions.
inline void require_rows(const Table& t, const std::string& input) {
  const auto it = t.meta.find(kStreamedTo);
  if (it == t.meta.end()) return;
  throw Error("input '" + input + "' has no rows: its device node streamed them to " + it->second +
              " (collision_stream: true), and this component needs them in the table; set "
              "collision_stream: false on that node, or read the file outside maic");
}

// Before the run (Component::advise): a warning when the table declared for input `port` will
// arrive without its rows (the producer's declare hook set kStreamedTo), for a consumer that
// calls require_rows at run time; empty otherwise.
inline std::vector<std::string> advise_rows(const std::map<std::string, Table>& declared,
                                            const std::string& port) {
  const auto it = declared.find(port);
  if (it == declared.end() || !it->second.meta.count(kStreamedTo)) return {};
  return {"input '" + port + "' will have no rows: its device node streams them to " +
          it->second.meta.at(kStreamedTo) +
          " (collision_stream: true), and this node needs them: it will refuse to run; set "
          "collision_stream: false on that node"};
}

}  // namespace maic::schemas::meta
