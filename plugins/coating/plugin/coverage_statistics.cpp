// What coating.coverage computes besides the balance (coverage_statistics.hpp): the transfer
// curve of a resample, the fit of phi and the bootstrap band.
#include "plugin/coverage_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace maic::coating_plugin::coverage_detail {

using coating::CoverageCurve;
using coating::CoverageModel;

namespace {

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

double chi_squared(const CoverageModel& m, const Measured& d) {
  const CoverageCurve c(m, 1500);
  double x = 0;
  for (std::size_t i = 0; i < d.t.size(); ++i) {
    const double r = (c.coverage_at(d.t[i]) - d.theta[i]) / d.sigma[i];
    x += r * r;
  }
  return x;
}

}  // namespace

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

Bands replicate_bands(RunContext& ctx, const CoverageModel& m, const CoverageInputs& in,
                      const PhiFit* fit, const std::vector<double>& times,
                      const std::vector<double>& targets) {
  const BondGrid& grid = in.grid;
  const std::vector<double>& v_crit = in.v_crit;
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
    if (fit)  // the fit's uncertainty joins the band
      mr.phi = std::clamp(fit->phi + 0.5 * (fit->hi - fit->lo) * normal(ctx.seed() ^ 0xf17, r), 0.0,
                          1.0);
    const double n = static_cast<double>(in.window.rows.size());
    mr.gamma = std::max(0.0, m.gamma * (1 + normal(ctx.seed() ^ 0x5eed, r) / std::sqrt(n)));
    mr.transfer = transfer_curve(grid, weights, vc);
    const CoverageCurve c(mr, 1500);
    for (std::size_t i = 0; i < times.size(); ++i) theta_rep[i].push_back(c.coverage_at(times[i]));
    for (std::size_t i = 0; i < targets.size(); ++i) t_rep[i].push_back(c.time_to(targets[i]));
    t_rep[targets.size()].push_back(c.time_to(0.9 * c.attainable()));
    att_rep[0].push_back(c.attainable());
  }
  Bands out;
  out.replicates = B;
  out.theta = band(theta_rep), out.time = band(t_rep), out.attainable = band(att_rep);
  return out;
}

}  // namespace maic::coating_plugin::coverage_detail
