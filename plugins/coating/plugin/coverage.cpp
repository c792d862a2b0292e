// coating.coverage: the one coverage answer (issue 13 part 3). The projected coverage theta(t) of
// the hosts by bonded guests from the n-guest population balance (engine/coverage.hpp): the
// device's host-host collision rate, the guests each collision presses (the loaded disc of
// impact.guest_host, the batch's dose), the probability that a pressed guest bonds (the bonds at
// each coverage level) and sticks (the sticking criterion's v_crit rows), and the saturation of
// a surface that guests cover once. The band comes from resampling the collisions (their force
// and speed distribution and their number) and the sticking criterion's rows.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <numbers>
#include <span>

#include "engine/alonso.hpp"
#include "engine/coverage.hpp"
#include "maic/contact/guest_layer.hpp"
#include "maic/schemas/collisions.hpp"
#include "maic/schemas/critical_velocity.hpp"
#include "maic/schemas/meta.hpp"
#include "maic/units.hpp"
#include "maic/validity.hpp"
#include "plugin/collision_window.hpp"
#include "plugin/common.hpp"
#include "plugin/components.hpp"
#include "plugin/range_checks.hpp"

namespace maic::coating_plugin {
namespace {

using coating::CoverageCurve;
using coating::CoverageModel;
using coating::Saturation;
constexpr double kInf = std::numeric_limits<double>::infinity();

// --- counter-based draws (reruns are byte-identical, independent of evaluation order) --------

std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
double uniform(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  return (static_cast<double>(mix(mix(mix(seed) ^ a) ^ b) >> 11) + 0.5) * 0x1.0p-53;
}
double normal(std::uint64_t seed, std::uint64_t a) {  // Box-Muller
  const double u1 = uniform(seed, a, 1), u2 = uniform(seed, a, 2);
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

// --- the inputs -------------------------------------------------------------------------------

// The bonds by level and collision: p = bonded x sticking, disc = rho^2 / r_g^2.
struct BondGrid {
  std::vector<double> levels;
  std::vector<std::int64_t> collisions;    // distinct collision ids, in table order
  std::vector<std::vector<double>> speed;  // [level][j]
  std::vector<std::vector<char>> bonded;   // [level][j]
  std::vector<std::vector<double>> disc;   // [level][j]
};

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

// The transfer curve from a resample: weights[j] = how often collision j is drawn; v_crit: the
// thresholds whose sticking fractions are averaged (one for a bootstrap replicate).
coating::TransferCurve transfer_curve(const BondGrid& g, const std::vector<double>& weights,
                                      const std::vector<double>& v_crit) {
  coating::TransferCurve c;
  c.coverage = g.levels;
  double total = 0;
  for (double w : weights) total += w;
  for (std::size_t l = 0; l < g.levels.size(); ++l) {
    double p = 0, pd = 0;
    for (std::size_t j = 0; j < g.collisions.size(); ++j) {
      if (!weights[j] || !g.bonded[l][j]) continue;
      double stick = 1;
      if (!v_crit.empty()) {
        std::size_t n = 0;
        for (double vc : v_crit) n += g.speed[l][j] <= vc;
        stick = static_cast<double>(n) / v_crit.size();
      }
      p += weights[j] * stick;
      pd += weights[j] * stick * g.disc[l][j];
    }
    c.p.push_back(total > 0 ? p / total : 0);
    c.p_disc.push_back(total > 0 ? pd / total : 0);
  }
  return c;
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

struct Band {
  std::vector<double> low, high;
};

// 5 and 95 % quantiles per column of replicate rows (type 7).
Band band(std::vector<std::vector<double>> per_time) {
  Band b;
  for (auto& x : per_time) {
    std::sort(x.begin(), x.end());
    auto q = [&](double prob) -> double {
      if (x.empty()) return NAN;
      const double h = (x.size() - 1) * prob;
      const std::size_t lo = static_cast<std::size_t>(std::floor(h));
      const std::size_t hi = std::min(lo + 1, x.size() - 1);
      if (std::isinf(x[lo]) || std::isinf(x[hi])) return x[hi];
      return x[lo] + (h - lo) * (x[hi] - x[lo]);
    };
    b.low.push_back(q(0.05));
    b.high.push_back(q(0.95));
  }
  return b;
}

// The measured coverage to compare with (input `measured`): t [s], coverage [1], uncertainty [1].
struct Measured {
  std::vector<double> t, theta, sigma;
};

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

double chi_squared(const CoverageModel& m, const Measured& d) {
  const CoverageCurve c(m, 1500);
  double x = 0;
  for (std::size_t i = 0; i < d.t.size(); ++i) {
    const double r = (c.coverage_at(d.t[i]) - d.theta[i]) / d.sigma[i];
    x += r * r;
  }
  return x;
}

// phi fitted to the measured coverage by least squares weighted by the uncertainties: a grid of
// 101 values on [0, 1] and a golden-section refinement; the interval is where chi^2 stays within
// 1 of its minimum (one parameter, Gaussian errors: the 68 % profile interval).
struct PhiFit {
  double phi = 0, lo = 0, hi = 0, chi2 = 0;
};

PhiFit fit_phi(CoverageModel m, const Measured& d) {
  std::vector<double> grid(101), chi(101);
  std::size_t best = 0;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    grid[k] = k / 100.0;
    m.phi = grid[k];
    chi[k] = chi_squared(m, d);
    if (chi[k] < chi[best]) best = k;
  }
  double a = grid[best > 0 ? best - 1 : 0], b = grid[std::min<std::size_t>(best + 1, 100)];
  const double g = (std::sqrt(5.0) - 1) / 2;
  auto f = [&](double phi) {
    m.phi = phi;
    return chi_squared(m, d);
  };
  for (int i = 0; i < 40; ++i) {
    const double x1 = b - g * (b - a), x2 = a + g * (b - a);
    (f(x1) < f(x2) ? b : a) = (f(x1) < f(x2) ? x2 : x1);
  }
  PhiFit r;
  r.phi = 0.5 * (a + b);
  r.chi2 = f(r.phi);
  // the profile interval: the grid's crossings of chi2_min + 1, linearly interpolated
  const double level = r.chi2 + 1;
  r.lo = 0, r.hi = 1;
  for (std::size_t k = best; k > 0; --k)
    if (chi[k - 1] > level) {
      r.lo = grid[k - 1] + (level - chi[k - 1]) / (chi[k] - chi[k - 1]) * (grid[k] - grid[k - 1]);
      break;
    }
  for (std::size_t k = best; k + 1 < grid.size(); ++k)
    if (chi[k + 1] > level) {
      r.hi = grid[k] + (level - chi[k]) / (chi[k + 1] - chi[k]) * (grid[k + 1] - grid[k]);
      break;
    }
  r.lo = std::min(r.lo, r.phi), r.hi = std::max(r.hi, r.phi);
  return r;
}

void run(RunContext& ctx) {
  const Table& collisions = ctx.table("collisions");
  const CollisionWindow w = read_collision_window(ctx, collisions);
  const Table& bonds = ctx.table("bonds");
  // The particle sizes are the bonds' (defined once, in impact.guest_host) and checked against
  // the collisions' host radius.
  const double r_g = meta_number(bonds, schemas::meta::kGuestRadius, "bonds");
  const double R_b = meta_number(bonds, schemas::meta::kHostRadius, "bonds");
  if (std::abs(R_b - w.host_radius) > 1e-9 * w.host_radius)
    throw Error("the bonds' host_radius " + format_short(R_b) + " m differs from the collisions' " +
                format_short(w.host_radius) + " m (" + w.radius_source +
                "): the two inputs describe different hosts");
  const double d = 2 * r_g, D = 2 * w.host_radius;
  const std::string theory = ctx.string("theory");
  const BondGrid grid = read_bonds(bonds, theory, r_g);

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
  CoverageModel m;
  m.gamma = coating::per_host_collision_rate(w.rows.size(), w.hosts, w.window);
  m.eps_g = d * d / (4 * D * D);
  std::string dose_source;
  m.theta_dose = dose_coverage(ctx, bonds, D, d, dose_source);
  if (!(m.theta_dose > 0) || !std::isfinite(m.theta_dose))
    throw InputError(ctx.value("dose").where(), "dose: the guest dose must be > 0");
  m.phi = ctx.real("loose_in_gap");
  m.saturation = saturation(ctx.string("saturation"));
  m.theta_sites = coating::sites_hexagonal(D, d) * m.eps_g;
  if (m.theta_dose > 1)
    ctx.warn("the guest dose is " + format_short(m.theta_dose) +
             " Hersey monolayers: its projected area exceeds the host surface, so at least the "
             "excess cannot bond to the host and stays loose");
  // The coverage in the gap runs from phi theta_dose (no guest bonded yet) to theta_dose (or 1):
  // the bonds at the levels that bracket that range are the ones the balance applies.
  const double gap_lo = std::min(1.0, m.phi * m.theta_dose), gap_hi = std::min(1.0, m.theta_dose);
  if (gap_hi > grid.levels.back() + 1e-12 || gap_lo < grid.levels.front() - 1e-12)
    ctx.warn("the guests in the gap span coverage " + format_short(gap_lo) + "-" +
             format_short(gap_hi) + " but the bonds were evaluated at " +
             format_short(grid.levels.front()) + "-" + format_short(grid.levels.back()) +
             ": P_t is held at the end levels beyond");
  std::vector<double> used;
  for (std::size_t l = 0; l < grid.levels.size(); ++l) {
    const bool below_next = l + 1 < grid.levels.size() && grid.levels[l + 1] <= gap_lo;
    const bool above_prev = l > 0 && grid.levels[l - 1] >= gap_hi;
    if (!below_next && !above_prev) used.push_back(grid.levels[l]);
  }
  // Checked at every level used; each quantity warns once, with the level of most values outside.
  std::vector<std::pair<std::string, std::string>> ranges;
  std::map<std::string, std::pair<std::string, int>> worst;  // quantity -> (message, levels)
  // the messages begin with their count ("9 of 4128 ...", maic/validity.hpp)
  auto count = [](const std::string& m) { return std::strtoull(m.c_str(), nullptr, 10); };
  for (double level : used) {
    const auto r = check_ranges(
        ctx,
        rows_at_coverage(bonds, level, {"normal_velocity", theory == "rp" ? "H_p" : "a_" + theory}),
        theory, d, false);
    for (const auto& [q, msg] : r) {
      ranges.emplace_back(q + "@" + format_short(level), msg);
      if (msg.find(" outside the valid range") == std::string::npos) continue;
      auto& w = worst[q];
      if (w.first.empty() || count(msg) > count(w.first)) w.first = msg;
      ++w.second;
    }
  }
  for (const auto& [q, w] : worst)
    ctx.warn(w.first + (w.second > 1 ? " (the worst of " + std::to_string(w.second) +
                                           " coverage levels used with values outside)"
                                     : ""));

  const std::vector<double> all(grid.collisions.size(), 1.0);
  m.transfer = transfer_curve(grid, all, v_crit);
  const Measured measured = read_measured(ctx);
  const bool fitting = ctx.string("fit") == "loose_in_gap";
  PhiFit fit;
  std::string fitted = "nothing fitted";
  if (fitting) {
    if (measured.t.empty())
      throw InputError(ctx.value("fit").where(),
                       "fit: loose_in_gap needs the input 'measured' wired (t, coverage, "
                       "uncertainty)");
    ctx.progress(0, "fitting loose_in_gap");
    fit = fit_phi(m, measured);
    m.phi = fit.phi;
    fitted = "loose_in_gap = " + format_short(fit.phi) + " (68 % interval " + format_short(fit.lo) +
             "-" + format_short(fit.hi) + ", chi^2 " + format_short(fit.chi2) + " for " +
             std::to_string(measured.t.size() - 1) +
             " degrees of freedom) FITTED to the measured input of this node";
    ctx.warn("loose_in_gap is fitted to the measured coverage (" + fitted +
             "): this node's comparison is a fit, not a prediction");
  }
  const CoverageCurve central(m);

  std::vector<double> times = time_list(ctx.value("times"), "times");
  const std::size_t n_times = times.size();
  times.insert(times.end(), measured.t.begin(), measured.t.end());
  std::vector<double> targets;
  for (const Value& v : ctx.value("targets").as_list()) targets.push_back(v.as_si(dim::none));
  for (double x : targets)
    if (!(x > 0 && x < 1))
      throw InputError(ctx.value("targets").where(),
                       "targets: each must be in (0, 1), got " + format_short(x));

  // The band: bootstrap replicates of the collisions (with their count Poisson-varied, which
  // moves gamma) and one sticking threshold drawn per replicate.
  const int B = static_cast<int>(ctx.integer("replicates"));
  std::vector<std::vector<double>> theta_rep(times.size()), t_rep(targets.size() + 1), att_rep(1);
  const std::size_t J = grid.collisions.size();
  for (int r = 0; r < B; ++r) {
    if (ctx.cancelled()) throw Cancelled();
    if (r % 20 == 0) ctx.progress(static_cast<double>(r) / B, "replicates");
    std::vector<double> weights(J, 0.0);
    for (std::size_t k = 0; k < J; ++k)
      weights[std::min<std::size_t>(J - 1,
                                    static_cast<std::size_t>(uniform(ctx.seed(), r, k) * J))] += 1;
    std::vector<double> vc;
    if (!v_crit.empty())
      vc.push_back(v_crit[std::min<std::size_t>(
          v_crit.size() - 1,
          static_cast<std::size_t>(uniform(ctx.seed(), r, ~0ull) * v_crit.size()))]);
    CoverageModel mr = m;
    if (fitting)  // the fit's uncertainty joins the band
      mr.phi =
          std::clamp(fit.phi + 0.5 * (fit.hi - fit.lo) * normal(ctx.seed() ^ 0xf17, r), 0.0, 1.0);
    const double n = static_cast<double>(w.rows.size());
    mr.gamma = std::max(0.0, m.gamma * (1 + normal(ctx.seed() ^ 0x5eed, r) / std::sqrt(n)));
    mr.transfer = transfer_curve(grid, weights, vc);
    const CoverageCurve c(mr, 1500);
    for (std::size_t i = 0; i < times.size(); ++i) theta_rep[i].push_back(c.coverage_at(times[i]));
    for (std::size_t i = 0; i < targets.size(); ++i) t_rep[i].push_back(c.time_to(targets[i]));
    t_rep[targets.size()].push_back(c.time_to(0.9 * c.attainable()));
    att_rep[0].push_back(c.attainable());
  }
  const Band tb = band(theta_rep), hb = band(t_rep), ab = band(att_rep);

  std::vector<double> th, lo, hi;
  for (std::size_t i = 0; i < times.size(); ++i) {
    th.push_back(central.coverage_at(times[i]));
    lo.push_back(B ? tb.low[i] : NAN);
    hi.push_back(B ? tb.high[i] : NAN);
  }
  auto part = [](const std::vector<double>& v, std::size_t a, std::size_t b) {
    return std::vector<double>(v.begin() + a, v.begin() + b);
  };
  Table cov;
  cov.add("t", "s", part(times, 0, n_times)).add("theta", "1", part(th, 0, n_times));
  cov.add("theta_low", "1", part(lo, 0, n_times)).add("theta_high", "1", part(hi, 0, n_times));
  {
    const std::size_t e = times.size();
    Table cmp;
    std::vector<double> diff;
    double worst = 0;
    for (std::size_t i = n_times; i < e; ++i) {
      diff.push_back(th[i] - measured.theta[i - n_times]);
      worst = std::max(worst, std::abs(diff.back()));
    }
    cmp.add("t", "s", measured.t).add("measured", "1", measured.theta);
    cmp.add("uncertainty", "1", measured.sigma).add("theta", "1", part(th, n_times, e));
    cmp.add("theta_low", "1", part(lo, n_times, e)).add("theta_high", "1", part(hi, n_times, e));
    cmp.add("difference", "1", std::move(diff));
    cmp.meta["max_abs_difference"] = measured.t.empty() ? "no measured input" : format_short(worst);
    cmp.meta["fitted"] = fitted;
    ctx.set_output("comparison", std::move(cmp));
  }

  Table head;
  std::vector<std::string> what;
  std::vector<double> value, t_c, t_lo, t_hi;
  for (std::size_t i = 0; i <= targets.size(); ++i) {
    const bool att = i == targets.size();
    const double target = att ? 0.9 * central.attainable() : targets[i];
    what.push_back(att ? "90 % of the attainable coverage"
                       : format_short(100 * target) + " % coverage");
    value.push_back(target);
    t_c.push_back(central.time_to(target));
    t_lo.push_back(B ? hb.low[i] : NAN);
    t_hi.push_back(B ? hb.high[i] : NAN);
  }
  what.push_back("attainable coverage (t -> infinity)");
  value.push_back(central.attainable());
  t_c.push_back(kInf);
  t_lo.push_back(B ? ab.low[0] : NAN);  // for this row: the coverage band, not times
  t_hi.push_back(B ? ab.high[0] : NAN);
  head.add("quantity", std::move(what)).add("coverage", "1", std::move(value));
  head.add("t", "s", std::move(t_c))
      .add("t_low", "s", std::move(t_lo))
      .add("t_high", "s", std::move(t_hi));
  head.meta["last_row"] =
      "the attainable coverage; its t_low/t_high hold the coverage's 5-95 % band";

  Table curve;
  curve.add("coverage_in_gap", "1", m.transfer.coverage).add("P_t", "1", m.transfer.p);
  curve.add("P_t_disc_guests", "1", m.transfer.p_disc);

  auto& meta = cov.meta;
  meta["model"] =
      "d theta/dt = 2 gamma eps_g <P_t n> S(theta), n = 1 + phi (theta_dose - theta) rho_l^2 / "
      "(2 r_g^2), theta_gap = theta + phi (theta_dose - theta) (engine/coverage.hpp); Alonso's "
      "eq 4.50 for n = 1, S = 1 - theta/theta_sites";
  meta["gamma_t"] = format_short(m.gamma) + " 1/s: " + describe(w, collisions.rows());
  meta["eps_g"] = format_short(m.eps_g);
  meta["dose"] = dose_source + ": theta_dose " + format_short(m.theta_dose);
  meta["loose_in_gap"] = format_short(m.phi);
  meta["saturation"] = ctx.string("saturation") + " (limit " +
                       format_short(coating::saturation_limit(m.saturation, m.theta_sites)) + ")";
  meta["attainable"] = format_short(central.attainable());
  meta["theory"] = theory;
  meta["fitted"] = fitted;
  meta["levels_used"] = std::to_string(used.size()) + " coverage level(s) of the bonds, " +
                        format_short(used.front()) + "-" + format_short(used.back());
  meta["band"] = B ? std::to_string(B) +
                         " bootstrap replicates of the collisions (count varied as Poisson), one "
                         "sticking threshold per replicate; 5-95 %"
                   : "none (replicates: 0)";
  for (const auto& [q, msg] : ranges) meta["out_of_range:" + q] = msg;
  ctx.set_output("coverage", std::move(cov));
  ctx.set_output("headline", std::move(head));
  ctx.set_output("transfer_curve", std::move(curve));
}

// Before the run: a guest far outside the particle sizes behind the sticking criterion. The
// guest's size is impact.guest_host's; its declaration is not available here, so the bonds'
// guest radius is known only at run time; the advice uses the declared bonds meta when present.
std::vector<std::string> advise(const Params&, const std::map<std::string, Table>& declared) {
  std::vector<std::string> out;
  auto vc = declared.find("critical_velocity");
  auto bonds = declared.find("bonds");
  if (vc == declared.end() || bonds == declared.end()) return out;
  auto r = bonds->second.meta.find("guest_radius");
  if (r == bonds->second.meta.end()) return out;
  if (auto range = valid_range(vc->second, "diameter")) {
    const double d = 2 * parse_si(r->second, dim::length);
    const std::string msg =
        out_of_range_message("guest diameters are, for the sticking criterion,",
                             count_out_of_range(*range, std::span<const double>(&d, 1)), *range);
    if (!msg.empty()) out.push_back(msg);
  }
  return out;
}

void validate(const Params& p) {
  time_list(p.value("times"), "times");
  const Value& t = p.value("targets");
  if (!t.is_list() || t.as_list().empty())
    throw InputError(t.where(), "targets: expected a list of coverages in (0, 1), e.g. [0.5]");
  for (const Value& v : t.as_list()) {
    const double x = v.as_si(dim::none);
    if (!(x > 0 && x < 1))
      throw InputError(v.where(), "targets: " + v.brief() + " is outside the allowed range (0, 1)");
  }
  int given = p.given("dose") + p.given("guests_per_host") + p.given("guest_mass_fraction");
  if (given > 1)
    throw InputError(p.value(p.given("dose") ? "dose" : "guests_per_host").where(),
                     "give at most one of dose, guests_per_host and guest_mass_fraction");
}

}  // namespace

Component coverage() {
  Component c;
  c.name = "coating.coverage";
  c.version = "1";
  c.doc =
      "The coverage theta(t) of the hosts by bonded guests: Alonso's population balance with n "
      "guests per collision (the loaded disc of impact.guest_host), the batch's dose as supply "
      "and the surface's saturation (RSA jamming by default); the time to reach stated "
      "coverages, with a band from the collisions and the sticking criterion";
  c.params = collision_window_params();
  c.params.push_back(Param::choice("theory", {"hertz", "dmt", "jkr", "md", "mp", "rp", "auto"},
                                   "Which bonded_<theory> column decides a bond: auto (the larger "
                                   "of the Maugis-Dugdale and the plastic Maugis-Pollock contact)")
                         .def("auto"));
  c.params.push_back(Param::choice("saturation", {"rsa", "alonso", "hexagonal", "overlap"},
                                   "rsa (default): guests bond only on bare host surface and do "
                                   "not move, jamming at 0.547; alonso: 1 - theta/theta_hex; "
                                   "hexagonal: close packing 0.907; overlap: guests bond where "
                                   "they land, on host or guest (theta = 1 - exp(-dose used))")
                         .def("rsa"));
  c.params.push_back(Param::real("dose", dim::none,
                                 "Guest dose in Hersey monolayers (4 D^2/d^2 guests per host "
                                 "cover it once); or give guests_per_host or guest_mass_fraction")
                         .positive()
                         .at_most(100)
                         .def(1.0));
  c.params.push_back(Param::real("guests_per_host", dim::none, "Guest dose as guests per host")
                         .positive()
                         .optional());
  c.params.push_back(Param::real("guest_mass_fraction", dim::none,
                                 "Guest dose as the guests' mass fraction of the mixture")
                         .above(0)
                         .below(1)
                         .optional());
  c.params.push_back(Param::real("loose_in_gap", dim::none,
                                 "phi: fraction of the loose guests spread over the host "
                                 "surfaces (pressed in each collision's loaded disc) rather than "
                                 "held in agglomerates; 0 is Alonso's one guest per collision")
                         .range(0, 1)
                         .def(1.0));
  c.params.push_back(
      Param::tree("times", "Process times at which theta is reported")
          .def(Value(Value::List{Value("1 min"), Value("3 min"), Value("5 min"), Value("7 min"),
                                 Value("10 min"), Value("30 min"), Value("1 h")})));
  c.params.push_back(Param::tree("targets", "Coverages whose times are reported (fractions)")
                         .def(Value(Value::List{Value(0.5)})));
  c.params.push_back(Param::choice("fit", {"none", "loose_in_gap"},
                                   "none (default): a prediction; loose_in_gap: fit phi to the "
                                   "measured input by weighted least squares (reported as "
                                   "fitted, with its 68 % interval, and warned about)")
                         .def("none"));
  c.params.push_back(Param::integer("replicates", "Bootstrap replicates of the band (0: none)")
                         .range(0, 10000)
                         .def(200));
  c.inputs = {
      Port::table("collisions", schemas::collisions(),
                  "Collision log; host-host rows give gamma_t"),
      Port::table("bonds",
                  Schema{"bonds",
                         {{"normal_velocity", ColumnType::Float64, "m/s", "impact speed"},
                          {"coverage", ColumnType::Float64, "1", "coverage level"},
                          {"loaded_disc_area", ColumnType::Float64, "m^2", "loaded disc"}},
                         "impact.guest_host bonds"},
                  "impact.guest_host's bonds at every coverage level"),
      Port::table("critical_velocity", schemas::critical_velocity(),
                  "The sticking criterion's v_crit rows (impact.sticking_law or md)")
          .joins(),  // a sweep over the geometries is the point
      Port::table("measured",
                  Schema{"measured",
                         {{"t", ColumnType::Float64, "s", "processing time"},
                          {"coverage", ColumnType::Float64, "1", "measured coverage"},
                          {"uncertainty", ColumnType::Float64, "1", "its standard error"}},
                         "a measured coverage curve"},
                  "Measured coverage to compare with (e.g. io.read_csv of an experiment)"),
  };
  c.inputs[2].is_optional = true;
  c.inputs[3].is_optional = true;
  c.outputs = {Port::any_table("coverage", "theta at each requested time with its 5-95 % band"),
               Port::any_table("headline",
                               "time to each target, to 90 % of the attainable coverage, and "
                               "the attainable coverage"),
               Port::any_table("transfer_curve", "P_t against the coverage in the gap"),
               Port::any_table("comparison",
                               "measured and predicted coverage at the measured input's times "
                               "and their difference (no rows without `measured`)")};

  c.validate = validate;
  c.advise = advise;
  c.run = run;
  return c;
}

}  // namespace maic::coating_plugin
