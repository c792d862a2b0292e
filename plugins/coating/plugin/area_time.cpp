// coating.contact_area_time: thesis sec. 4.4.1. Every formula is an engine call
// (engine/contact_area.hpp); this file reads the window, sums the patches and builds the tables.
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/contact_area.hpp"
#include "maic/contact/impact_forces.hpp"
#include "maic/schemas/collisions.hpp"
#include "maic/schemas/meta.hpp"
#include "maic/table_rows.hpp"
#include "plugin/collision_window.hpp"
#include "plugin/common.hpp"
#include "plugin/components.hpp"

namespace maic::coating_plugin {

namespace {

// One row per way of counting the patches.
struct TermsRow {
  std::string count;
  std::int64_t collisions = 0;
  double total_patch_area = 0, mean_patch_radius = 0, host_surface = 0, window = 0,
         coating_time = 0, coverage_at_coating_time = 0, time_to_90 = 0, time_to_99 = 0;
};

const TableRows<TermsRow>& terms_rows() {
  static const TableRows<TermsRow> rows =
      TableRows<TermsRow>()
          .add("count", "1", "once (thesis) or both (each patch on two hosts)", &TermsRow::count)
          .add("collisions", "1", "host-host collisions in the window", &TermsRow::collisions)
          .add("total_patch_area", "m^2", "sum of pi a^2 over them (a: thesis eq 4.42)",
               &TermsRow::total_patch_area)
          .add("mean_patch_radius", "m", "sqrt(mean pi a^2 / pi)", &TermsRow::mean_patch_radius)
          .add("host_surface", "m^2", "hosts * pi D^2", &TermsRow::host_surface)
          .add("window", "s", "length of the collision window", &TermsRow::window)
          .add("coating_time", "s",
               "window * host_surface / (surfaces per patch * total_patch_area)",
               &TermsRow::coating_time)
          .add("coverage_at_coating_time", "1",
               "covered fraction then, if patches overlap at random: 1 - 1/e",
               &TermsRow::coverage_at_coating_time)
          .add("time_to_90", "s", "time to 90 % coverage under random overlap",
               &TermsRow::time_to_90)
          .add("time_to_99", "s", "time to 99 % coverage under random overlap",
               &TermsRow::time_to_99);
  return rows;
}

// The peak force of each host-host collision of the window: the DEM's, or rebuilt by Hertz
// impact with the real host modulus (issue 8: independent of the DEM's spring stiffness, ERRATA
// I40), and the E* of the rebuilding (none for the DEM's).
struct PeakForces {
  std::vector<double> force;     // per row of the table [N]
  std::optional<double> e_star;  // [Pa]
};

PeakForces peak_forces(const RunContext& ctx, const Table& collisions, const CollisionWindow& w) {
  const auto& dem_force = collisions.f64("max_normal_force");
  for (std::size_t r : w.rows)
    if (!(dem_force[r] >= 0) || !std::isfinite(dem_force[r]))
      throw Error("input 'collisions': max_normal_force[" + std::to_string(r) + "] = " +
                  format_short(dem_force[r]) + " N is outside the allowed range [0, inf) N");
  if (ctx.string("force_from") != "hertz_impact") return {dem_force, std::nullopt};
  const schemas::HertzImpactColumns c = schemas::hertz_impact_columns(collisions);
  // both bodies are hosts: the pair's E* is 1 / (2 (1 - nu^2) / E)
  const std::string& host = ctx.string("host_species");
  const std::map<std::string, contact::ElasticMaterial> species = {
      {host, {host, ctx.real("host_youngs_modulus"), ctx.real("host_poisson_ratio")}}};
  try {
    contact::RebuiltForces f = contact::hertz_impact_forces(
        {c.pair, c.normal_velocity, c.reduced_mass, c.effective_radius}, w.rows, species);
    return {std::move(f.force), f.moduli.front().e_star};
  } catch (const std::invalid_argument& e) {
    throw Error(std::string("input 'collisions': ") + e.what());
  }
}

void run(RunContext& ctx) {
  const Table& collisions = ctx.table("collisions");
  const CollisionWindow w = read_collision_window(ctx, collisions);
  const double E = ctx.real("host_youngs_modulus"), nu = ctx.real("host_poisson_ratio");
  const double D = 2 * w.host_radius;
  const auto& dem_force = collisions.f64("max_normal_force");
  const PeakForces peak = peak_forces(ctx, collisions, w);
  double total = 0, mean_dem = 0, mean_used = 0;
  for (std::size_t r : w.rows) {
    mean_dem += dem_force[r];
    mean_used += peak.force[r];
    total += coating::host_host_patch_area(peak.force[r], E, nu, D);
  }
  if (!(total > 0))
    throw Error("input 'collisions': the " + std::to_string(w.rows.size()) + " " + w.pair +
                " collisions have zero peak force, so no patch area: the coating time would be "
                "infinite");

  const coating::PatchCount chosen = patch_count(ctx.params());
  const double nrows = static_cast<double>(w.rows.size());
  std::vector<TermsRow> rows;
  double chosen_time = 0;
  for (auto c : {coating::PatchCount::kOnce, coating::PatchCount::kBoth}) {
    const double tc = coating::area_coating_time(total, w.window, w.hosts, D, c);
    if (c == chosen) chosen_time = tc;
    rows.push_back({c == coating::PatchCount::kOnce ? "once" : "both",
                    static_cast<std::int64_t>(w.rows.size()), total,
                    std::sqrt(total / nrows / std::numbers::pi),
                    static_cast<double>(w.hosts) * std::numbers::pi * D * D, w.window, tc,
                    coating::random_overlap_coverage(1.0), coating::time_to_coverage(0.90, tc),
                    coating::time_to_coverage(0.99, tc)});
  }
  Table terms = terms_rows().table(rows);
  terms.meta["inputs"] = describe(w, collisions.rows());
  terms.meta["default_count"] = ctx.params().string("patch_count");
  terms.meta["default_count_reason"] = kPatchCountReason;
  terms.meta["force_from"] = ctx.string("force_from");
  terms.meta["force"] =
      peak.e_star ? "each collision's peak force rebuilt from normal_velocity, reduced_mass "
                    "and effective_radius by Hertz impact with E* " +
                        format_short(*peak.e_star) + " Pa (Johnson 1985, eqs 11.22-11.24)"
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
               Port::table("terms",
                           terms_rows().schema("coating_area_terms",
                                               "one row per way of counting the patches"),
                           "Both counts and the random-overlap times")};
  c.run = run;
  c.advise = [](const Params&, const std::map<std::string, Table>& declared) {
    return schemas::meta::advise_rows(declared, "collisions");
  };
  return c;
}

}  // namespace maic::coating_plugin
