#include "plugin/collision_window.hpp"
#include "maic/format.hpp"

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>

#include "maic/schemas/meta.hpp"
#include "maic/units.hpp"

namespace maic::coating_plugin {

namespace {

// A meta value with a unit ("0.1 s", "1e-4", "100 um"), or NaN when the key is absent.
double meta_quantity(const Table& t, const std::string& key, Dimension d) {
  return schemas::meta::quantity(t, key, d, "collisions");
}

// dem.device also writes the window as "[t0, t1] s (t_start)".
double window_from_interval(const Table& t) {
  const auto it = t.meta.find("window");
  if (it == t.meta.end()) return NAN;
  static const std::regex interval(R"(^\s*\[\s*([^,\]]+),\s*([^\]]+)\]\s*s\b)");
  std::smatch m;
  if (!std::regex_search(it->second, m, interval)) return NAN;
  try {
    return std::stod(m[2].str()) - std::stod(m[1].str());
  } catch (const std::exception&) {
    return NAN;
  }
}

}  // namespace

std::vector<ParamSpec> collision_window_params() {
  return {
      Param::string("host_species",
                    "Species name of the hosts in the collisions table's pair "
                    "column (pair '<host>-<host>')")
          .def("host"),
      Param::real("window", dim::time,
                  "Length of the collisions table's time window; when omitted, the table's meta "
                  "(window_duration, or dem.device's window interval)")
          .positive()
          .optional(),
      Param::integer("host_count",
                     "Hosts in the device; when omitted, the table's meta "
                     "count_<host_species>")
          .range(1, 1e12)
          .optional(),
      Param::real("host_radius", dim::length,
                  "Host radius; when omitted, the table's meta host_radius if it has one, else "
                  "this default")
          .positive()
          .def("100 um")
          .binds("host.radius"),
  };
}

CollisionWindow read_collision_window(const RunContext& ctx, const Table& collisions,
                                      bool allow_none) {
  schemas::meta::require_rows(collisions, "collisions");
  const Params& p = ctx.params();
  CollisionWindow w;
  const std::string& host = p.string("host_species");
  w.pair = host + "-" + host;
  const auto& pairs = collisions.str("pair");
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (pairs[i] == w.pair) w.rows.push_back(i);
    if (std::find(w.pairs_present.begin(), w.pairs_present.end(), pairs[i]) ==
        w.pairs_present.end())
      w.pairs_present.push_back(pairs[i]);
  }
  if (w.rows.empty() && !allow_none) {
    std::string present;
    for (const auto& s : w.pairs_present) present += (present.empty() ? "" : ", ") + s;
    throw Error("input 'collisions': no '" + w.pair + "' collisions among its " +
                std::to_string(pairs.size()) +
                " rows (pairs present: " + (present.empty() ? std::string("none") : present) +
                "); the coating time would be infinite. Run the DEM longer or with a later "
                "statistics window, or set host_species to the hosts' name");
  }

  if (p.given("window")) {
    w.window = p.real("window");
    w.window_source = "given";
  } else if (double d = meta_quantity(collisions, schemas::meta::kWindowDuration, dim::time);
             !std::isnan(d)) {
    w.window = d;
    w.window_source = "the table's meta window_duration";
  } else if (double i = window_from_interval(collisions); !std::isnan(i)) {
    w.window = i;
    w.window_source = "the table's meta window";
  } else {
    throw Error(
        "input 'collisions': its meta has no window_duration or window; give the "
        "parameter window (the time span the collisions were logged over)");
  }
  if (!(w.window > 0) || !std::isfinite(w.window))
    throw Error("window = " + format_short(w.window) + " s (" + w.window_source +
                ") is outside the allowed range (0, inf) s: a zero window has no collision rate");

  const std::string count_key = schemas::meta::count_key(host);
  if (p.given("host_count")) {
    w.hosts = static_cast<std::size_t>(p.integer("host_count"));
    w.hosts_source = "given";
  } else if (double n = meta_quantity(collisions, count_key, dim::none); !std::isnan(n)) {
    if (!(n >= 1) || n != std::floor(n))
      throw Error("input 'collisions': meta " + count_key + " = " + format_short(n) +
                  " is not a whole number >= 1");
    w.hosts = static_cast<std::size_t>(n);
    w.hosts_source = "the table's meta " + count_key;
  } else {
    throw Error("input 'collisions': its meta has no " + count_key +
                "; give the parameter host_count (the number of hosts in the device)");
  }

  if (p.given("host_radius")) {
    w.host_radius = p.real("host_radius");
    const std::string& origin = p.origin("host_radius");
    // Named without its file position: the table's meta must not depend on how the workflow's
    // path was typed.
    w.radius_source =
        origin.empty() ? "given" : "the workflow's " + origin.substr(0, origin.find(" at "));
    // The workflow's definition and the DEM that wrote the table must have simulated one host.
    const double r = meta_quantity(collisions, "host_radius", dim::length);
    if (!origin.empty() && !std::isnan(r) &&
        std::fabs(r - w.host_radius) > 1e-9 * std::max(r, w.host_radius))
      throw Error("input 'collisions': its meta host_radius = " + format_short(r) +
                  " m (the DEM's host species) contradicts host_radius = " +
                  format_short(w.host_radius) + " m from " + w.radius_source + " (" + origin + ")" +
                  ": bind the DEM's host species to the same particle, or correct one of them");
  } else if (double r = meta_quantity(collisions, "host_radius", dim::length); !std::isnan(r)) {
    if (!(r > 0) || !std::isfinite(r))
      throw Error("input 'collisions': meta host_radius = " + format_short(r) +
                  " m is outside the allowed range (0, inf) m");
    w.host_radius = r;
    w.radius_source = "the table's meta host_radius";
  } else {
    w.host_radius = p.real("host_radius");
    w.radius_source = "default";
  }
  return w;
}

std::string describe(const CollisionWindow& w, std::size_t table_rows) {
  return w.pair + ": " + std::to_string(w.rows.size()) + " of " + std::to_string(table_rows) +
         " collisions in a " + format_short(w.window) + " s window (" + w.window_source + "), " +
         std::to_string(w.hosts) + " hosts (" + w.hosts_source + ") of radius " +
         format_short(w.host_radius) + " m (" + w.radius_source + ")";
}

}  // namespace maic::coating_plugin
