// coating.contact_area_time: thesis sec. 4.4.1. Every formula is an engine call
// (engine/contact_area.hpp); this file reads the window, sums the patches and builds the tables.
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "engine/contact_area.hpp"
#include "maic/contact/elastic.hpp"
#include "maic/contact/hertz_impact.hpp"
#include "maic/schemas/collisions.hpp"
#include "plugin/collision_window.hpp"
#include "plugin/common.hpp"
#include "plugin/components.hpp"

namespace maic::coating_plugin {

namespace {

Schema terms_schema() {
  return Schema{
      "coating_area_terms",
      {
          {"count", ColumnType::String, "1", "once (thesis) or both (each patch on two hosts)"},
          {"collisions", ColumnType::Int64, "1", "host-host collisions in the window"},
          {"total_patch_area", ColumnType::Float64, "m^2",
           "sum of pi a^2 over them (a: thesis eq 4.42)"},
          {"mean_patch_radius", ColumnType::Float64, "m", "sqrt(mean pi a^2 / pi)"},
          {"host_surface", ColumnType::Float64, "m^2", "hosts * pi D^2"},
          {"window", ColumnType::Float64, "s", "length of the collision window"},
          {"coating_time", ColumnType::Float64, "s",
           "window * host_surface / (surfaces per patch * total_patch_area)"},
          {"coverage_at_coating_time", ColumnType::Float64, "1",
           "covered fraction then, if patches overlap at random: 1 - 1/e"},
          {"time_to_90", ColumnType::Float64, "s", "time to 90 % coverage under random overlap"},
          {"time_to_99", ColumnType::Float64, "s", "time to 99 % coverage under random overlap"},
      },
      "one row per way of counting the patches"};
}

void run(RunContext& ctx) {
  const Table& collisions = ctx.table("collisions");
  const CollisionWindow w = read_collision_window(ctx, collisions);
  const double E = ctx.real("host_youngs_modulus"), nu = ctx.real("host_poisson_ratio");
  const double D = 2 * w.host_radius;
  const auto& dem_force = collisions.f64("max_normal_force");
  // the peak force of each collision: the DEM's, or rebuilt by Hertz impact with the real host
  // modulus (issue 8: independent of the DEM's spring stiffness, ERRATA I40)
  const bool rebuild = ctx.string("force_from") == "hertz_impact";
  if (rebuild)
    for (const char* col : {"normal_velocity", "reduced_mass", "effective_radius"})
      if (!collisions.has(col) || collisions.column(col).type() != ColumnType::Float64)
        throw Error(std::string("input 'collisions': force_from: hertz_impact needs the column ") +
                    col + " (float64, SI; dem.device writes it), or set force_from: dem");
  // E* of two host spheres, 1 / (2 (1 - nu^2) / E)
  const double e_star = contact::reduced_modulus(E, nu, E, nu);
  double total = 0, mean_dem = 0, mean_used = 0;
  for (std::size_t r : w.rows) {
    if (!(dem_force[r] >= 0) || !std::isfinite(dem_force[r]))
      throw Error("input 'collisions': max_normal_force[" + std::to_string(r) + "] = " +
                  format_short(dem_force[r]) + " N is outside the allowed range [0, inf) N");
    double F = dem_force[r];
    if (rebuild) {
      const double v = collisions.f64("normal_velocity")[r];
      const double m = collisions.f64("reduced_mass")[r], R = collisions.f64("effective_radius")[r];
      if (!(v >= 0 && std::isfinite(v)) || !(m > 0 && std::isfinite(m)) ||
          !(R > 0 && std::isfinite(R)))
        throw Error("input 'collisions': row " + std::to_string(r) + ": normal_velocity " +
                    format_short(v) + " m/s, reduced_mass " + format_short(m) +
                    " kg, effective_radius " + format_short(R) +
                    " m must be finite, >= 0, > 0, > 0");
      // Johnson (1985) eqs 11.22-11.24: F_max of the real-material impact [N]
      F = contact::hertz_impact(v, m, R, e_star).force;
    }
    mean_dem += dem_force[r];
    mean_used += F;
    total += coating::host_host_patch_area(F, E, nu, D);
  }
  if (!(total > 0))
    throw Error("input 'collisions': the " + std::to_string(w.rows.size()) + " " + w.pair +
                " collisions have zero peak force, so no patch area: the coating time would be "
                "infinite");

  const coating::PatchCount chosen = patch_count(ctx.params());
  std::vector<std::string> count;
  std::vector<std::int64_t> n;
  std::vector<double> area, radius, surface, window, t, cov, t90, t99;
  double chosen_time = 0;
  for (auto c : {coating::PatchCount::kOnce, coating::PatchCount::kBoth}) {
    const double tc = coating::area_coating_time(total, w.window, w.hosts, D, c);
    if (c == chosen) chosen_time = tc;
    count.push_back(c == coating::PatchCount::kOnce ? "once" : "both");
    n.push_back(static_cast<std::int64_t>(w.rows.size()));
    area.push_back(total);
    radius.push_back(std::sqrt(total / static_cast<double>(w.rows.size()) / std::numbers::pi));
    surface.push_back(static_cast<double>(w.hosts) * std::numbers::pi * D * D);
    window.push_back(w.window);
    t.push_back(tc);
    cov.push_back(coating::random_overlap_coverage(1.0));
    t90.push_back(coating::time_to_coverage(0.90, tc));
    t99.push_back(coating::time_to_coverage(0.99, tc));
  }
  Table terms;
  terms.add("count", count)
      .add("collisions", "1", n)
      .add("total_patch_area", "m^2", area)
      .add("mean_patch_radius", "m", radius)
      .add("host_surface", "m^2", surface)
      .add("window", "s", window)
      .add("coating_time", "s", t)
      .add("coverage_at_coating_time", "1", cov)
      .add("time_to_90", "s", t90)
      .add("time_to_99", "s", t99);
  terms.meta["inputs"] = describe(w, collisions.rows());
  terms.meta["default_count"] = ctx.params().string("patch_count");
  terms.meta["default_count_reason"] = kPatchCountReason;
  const double nrows = static_cast<double>(w.rows.size());
  terms.meta["force_from"] = ctx.string("force_from");
  terms.meta["force"] =
      rebuild ? "each collision's peak force rebuilt from normal_velocity, reduced_mass and "
                "effective_radius by Hertz impact with E* " +
                    format_short(e_star) + " Pa (Johnson 1985, eqs 11.22-11.24)"
              : "max_normal_force of the collisions table, as the DEM computed it";
  terms.meta["mean_dem_force"] = format_short(mean_dem / nrows);
  terms.meta["mean_force_used"] = format_short(mean_used / nrows);
  ctx.set_output("coating_time", Scalar{chosen_time, "s"});
  ctx.set_output("terms", std::move(terms));
}

}  // namespace

Component contact_area_time() {
  Component c;
  c.name = "coating.contact_area_time";
  c.version = "2";  // 2: force_from, hertz_impact by default
  c.doc =
      "Coating time by contact-area accumulation (thesis sec. 4.4.1): t = window * A_hosts / "
      "(k * sum pi a^2), a^3 = (3/8)((1-nu^2)/E) F_n D (eq 4.42) over the window's host-host "
      "collisions; k = 2 (both host surfaces, default) or 1 (the thesis); random-overlap "
      "coverage times";
  c.params = collision_window_params();
  for (auto& p : host_material_params()) c.params.push_back(std::move(p));
  c.params.push_back(patch_count_param());
  c.params.push_back(
      Param::choice(
          "force_from", {"hertz_impact", "dem"},
          "Peak force of each host-host collision in eq 4.42: hertz_impact (default) "
          "rebuilds it from the impact speed, reduced mass and effective radius with "
          "the real host modulus, independent of the DEM's springs (docs/errata.md I40); dem "
          "takes the DEM's max_normal_force, as the thesis")
          .def("hertz_impact"));
  c.inputs = {Port::table("collisions", schemas::collisions(),
                          "Collision log; uses pair and max_normal_force (and normal_velocity, "
                          "reduced_mass, effective_radius for hertz_impact); meta window_duration, "
                          "count_<host>, host_radius when present")};
  c.outputs = {Port::scalar("coating_time", dim::time, "With the patch_count chosen"),
               Port::table("terms", terms_schema(), "Both counts and the random-overlap times")};
  c.run = run;
  return c;
}

}  // namespace maic::coating_plugin
