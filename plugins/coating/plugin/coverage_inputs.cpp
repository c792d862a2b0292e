// What coating.coverage reads (coverage_inputs.hpp): each input checked, every error naming the
// input, the row and the range or the column it misses.
#include "plugin/coverage_inputs.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "maic/contact/guest_layer.hpp"
#include "maic/schemas/meta.hpp"
#include "maic/units.hpp"
#include "plugin/common.hpp"

namespace maic::coating_plugin::coverage_detail {

using coating::Saturation;

namespace {

double meta_number(const Table& t, const char* key, const char* input) {
  const double v = schemas::meta::quantity(t, key, dim::none, input);
  if (std::isnan(v))
    throw Error(std::string("input '") + input + "' has no meta '" + key +
                "' (impact.guest_host writes it)");
  return v;
}

BondGrid read_bonds(const Table& b, const std::string& theory, double r_g) {
  const std::string col = "bonded_" + theory;
  for (const char* c : {"collision", "coverage", "loaded_disc_area", "normal_velocity"})
    if (!b.has(c))
      throw Error(std::string("input 'bonds' has no column '") + c +
                  "' (impact.guest_host version 3 writes it)");
  if (!b.has(col))
    throw Error("input 'bonds' has no column '" + col + "' (theory: " + theory + ")");
  if (b.rows() == 0)
    throw Error("input 'bonds' has no rows: the adhesion model evaluated no host-host collisions");
  BondGrid g;
  const auto& cov = b.f64("coverage");
  std::map<std::int64_t, std::size_t> index;
  for (std::int64_t c : b.i64("collision"))
    if (index.emplace(c, g.collisions.size()).second) g.collisions.push_back(c);
  const auto& id = b.i64("collision");
  const auto& v = b.f64("normal_velocity");
  const auto& area = b.f64("loaded_disc_area");
  const auto& bonded = b.i64(col);
  for (std::size_t i = 0; i < b.rows(); ++i) {
    auto bad = [&](const char* c, double x, const char* range) {
      return Error("input 'bonds': row " + std::to_string(i) + ": " + c + " = " + format_short(x) +
                   " is outside the allowed range " + range);
    };
    if (!(cov[i] >= 0 && cov[i] <= 1)) throw bad("coverage", cov[i], "[0, 1]");
    if (!(v[i] >= 0) || !std::isfinite(v[i])) throw bad("normal_velocity", v[i], "[0, inf) m/s");
    if (!(area[i] >= 0) || !std::isfinite(area[i]))
      throw bad("loaded_disc_area", area[i], "[0, inf) m^2");
  }
  // the levels, sorted once every value is known to be in [0, 1]
  g.levels = cov;
  std::sort(g.levels.begin(), g.levels.end());
  g.levels.erase(std::unique(g.levels.begin(), g.levels.end()), g.levels.end());
  const std::size_t L = g.levels.size(), J = g.collisions.size();
  g.speed.assign(L, std::vector<double>(J, NAN));
  g.bonded.assign(L, std::vector<char>(J, 0));
  g.disc.assign(L, std::vector<double>(J, NAN));
  for (std::size_t i = 0; i < b.rows(); ++i) {
    const std::size_t l =
        std::lower_bound(g.levels.begin(), g.levels.end(), cov[i]) - g.levels.begin();
    const std::size_t j = index[id[i]];
    g.speed[l][j] = v[i];
    g.bonded[l][j] = bonded[i] != 0;
    g.disc[l][j] = area[i] / (std::numbers::pi * r_g * r_g);
  }
  for (std::size_t l = 0; l < L; ++l)
    for (std::size_t j = 0; j < J; ++j)
      if (std::isnan(g.speed[l][j]))
        throw Error("input 'bonds': collision " + std::to_string(g.collisions[j]) +
                    " has no row at coverage " + format_short(g.levels[l]) +
                    " (every collision must be evaluated at every level)");
  return g;
}

// The sticking criterion's thresholds, each > 0; none (with a warning) when it is not wired.
std::vector<double> read_v_crit(RunContext& ctx) {
  std::vector<double> v_crit;
  if (ctx.has_input("critical_velocity")) {
    v_crit = ctx.table("critical_velocity").f64("v_crit");
    if (v_crit.empty()) throw Error("input 'critical_velocity' has no rows");
    for (std::size_t i = 0; i < v_crit.size(); ++i)
      if (!(v_crit[i] > 0) || !std::isfinite(v_crit[i]))
        throw Error("input 'critical_velocity': v_crit[" + std::to_string(i) + "] = " +
                    format_short(v_crit[i]) + " m/s is outside the allowed range (0, inf) m/s");
  } else {
    ctx.warn("critical_velocity is not wired: every bonded guest sticks (no sticking criterion)");
  }
  return v_crit;
}

}  // namespace

CoverageInputs read_inputs(RunContext& ctx) {
  CoverageInputs in;
  in.collisions = &ctx.table("collisions");
  in.window = read_collision_window(ctx, *in.collisions);
  const CollisionWindow& w = in.window;
  in.bonds = &ctx.table("bonds");
  const Table& bonds = *in.bonds;
  // The particle sizes are the bonds' (defined once, in impact.guest_host) and checked against
  // the collisions' host radius.
  in.r_g = meta_number(bonds, schemas::meta::kGuestRadius, "bonds");
  const double R_b = meta_number(bonds, schemas::meta::kHostRadius, "bonds");
  if (std::abs(R_b - w.host_radius) > 1e-9 * w.host_radius)
    throw Error("the bonds' host_radius " + format_short(R_b) + " m differs from the collisions' " +
                format_short(w.host_radius) + " m (" + w.radius_source +
                "): the two inputs describe different hosts");
  in.d = 2 * in.r_g, in.D = 2 * w.host_radius;
  in.theory = ctx.string("theory");
  in.grid = read_bonds(bonds, in.theory, in.r_g);
  in.v_crit = read_v_crit(ctx);
  return in;
}

Saturation saturation(const std::string& s) {
  if (s == "rsa") return Saturation::kRsa;
  if (s == "alonso") return Saturation::kAlonso;
  if (s == "overlap") return Saturation::kOverlap;
  return Saturation::kHexagonal;
}

// theta_dose from the one of dose / guests_per_host / guest_mass_fraction the node gives.
double dose_coverage(const RunContext& ctx, const Table& bonds, double D, double d,
                     std::string& source) {
  const Params& p = ctx.params();
  int given = p.given("dose") + p.given("guests_per_host") + p.given("guest_mass_fraction");
  if (given > 1)
    throw InputError(p.value(p.given("dose") ? "dose" : "guests_per_host").where(),
                     "give at most one of dose, guests_per_host and guest_mass_fraction");
  if (p.given("guests_per_host")) {
    source = "guests_per_host " + format_short(p.real("guests_per_host"));
    return contact::dose_coverage(p.real("guests_per_host"), D, d);
  }
  if (p.given("guest_mass_fraction")) {
    const double x = p.real("guest_mass_fraction");
    const double n = contact::guests_per_host_from_mass_ratio(
        x / (1 - x), D, meta_number(bonds, schemas::meta::kHostDensity, "bonds"), d,
        meta_number(bonds, schemas::meta::kGuestDensity, "bonds"));
    source =
        "guest_mass_fraction " + format_short(x) + " (" + format_short(n) + " guests per host)";
    return contact::dose_coverage(n, D, d);
  }
  source = "dose " + format_short(p.real("dose")) + " Hersey monolayer(s)";
  return p.real("dose");
}

Measured read_measured(const RunContext& ctx) {
  Measured m;
  if (!ctx.has_input("measured")) return m;
  const Table& t = ctx.table("measured");
  const Schema needed{"measured",
                      {{"t", ColumnType::Float64, "s", ""},
                       {"coverage", ColumnType::Float64, "1", ""},
                       {"uncertainty", ColumnType::Float64, "1", ""}},
                      ""};
  const auto why = schema_violations(t, needed);
  if (!why.empty())
    throw Error("input 'measured': " + why.front() +
                " (coating.coverage compares with columns t [s], coverage [1], uncertainty [1])");
  m.t = t.f64("t"), m.theta = t.f64("coverage"), m.sigma = t.f64("uncertainty");
  if (m.t.empty()) throw Error("input 'measured' has no rows");
  for (std::size_t i = 0; i < m.t.size(); ++i) {
    auto bad = [&](const char* c, double x, const char* range) {
      return Error("input 'measured': row " + std::to_string(i) + ": " + c + " = " +
                   format_short(x) + " is outside the allowed range " + range);
    };
    if (!(m.t[i] >= 0) || !std::isfinite(m.t[i])) throw bad("t", m.t[i], "[0, inf) s");
    if (!(m.theta[i] >= 0 && m.theta[i] <= 1)) throw bad("coverage", m.theta[i], "[0, 1]");
    if (!(m.sigma[i] > 0 && m.sigma[i] < 1)) throw bad("uncertainty", m.sigma[i], "(0, 1)");
  }
  return m;
}

}  // namespace maic::coating_plugin::coverage_detail
