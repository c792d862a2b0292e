#include "plugin/sticking_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "maic/errors.hpp"

namespace maic::impact_plugin {

double t_quantile(double p, int dof) {
  double z = 0;  // standard normal quantile
  if (p == 0.75)
    z = 0.6744897501960817;
  else if (p == 0.95)
    z = 1.6448536269514722;
  else if (p == 0.975)
    z = 1.959963984540054;
  else
    throw Error("t_quantile: p must be 0.75, 0.95 or 0.975");
  if (dof <= 0) return z;
  if (dof == 1) return std::tan(std::numbers::pi * (p - 0.5));  // Cauchy
  if (dof == 2) return (2 * p - 1) / std::sqrt(2 * p * (1 - p));
  const double n = dof, z3 = z * z * z, z5 = z3 * z * z, z7 = z5 * z * z;
  return z + (z3 + z) / (4 * n) + (5 * z5 + 16 * z3 + 3 * z) / (96 * n * n) +
         (3 * z7 + 19 * z5 + 17 * z3 - 15 * z) / (384 * n * n * n);
}

StickingFit fit_ladder(const std::vector<LadderPoint>& pts) {
  if (pts.size() < 3)
    throw Error("sticking law fit: needs at least 3 ladder sizes with a bracketed v_crit, got " +
                std::to_string(pts.size()));
  double W = 0, Sx = 0, Sy = 0;
  for (const auto& p : pts) {
    if (!(p.ln_se > 0) || !(p.v_md > 0) || !(p.v_law > 0) || !(p.s > 0))
      throw Error("sticking law fit: ladder size with " + std::to_string(p.molecules) +
                  " molecules has a non-positive v_crit, v_law, size or error");
    const double w = 1 / (p.ln_se * p.ln_se);
    W += w;
    Sx += w * std::log(p.s);
    Sy += w * std::log(p.v_md / p.v_law);
  }
  const double xm = Sx / W, ym = Sy / W;
  double Sxx = 0, Sxy = 0;
  for (const auto& p : pts) {
    const double w = 1 / (p.ln_se * p.ln_se), dx = std::log(p.s) - xm;
    Sxx += w * dx * dx;
    Sxy += w * dx * (std::log(p.v_md / p.v_law) - ym);
  }
  if (!(Sxx > 0)) throw Error("sticking law fit: the ladder sizes are all the same");
  StickingFit f;
  const double b = Sxy / Sxx;
  double chi2 = 0;
  for (const auto& p : pts) {
    const double r = std::log(p.v_md / p.v_law) - ym - b * (std::log(p.s) - xm);
    chi2 += r * r / (p.ln_se * p.ln_se);
  }
  f.points = static_cast<int>(pts.size());
  f.dof = f.points - 2;
  f.chi2_per_dof = chi2 / f.dof;
  const double scale = std::max(1.0, f.chi2_per_dof);
  f.alpha = std::exp(ym);
  f.ln_alpha_se = std::sqrt(scale / W);
  f.beta = b - 5.0 / 6.0;
  f.beta_se = std::sqrt(scale / Sxx);
  f.s_ref = std::exp(xm);
  f.s_min = f.s_max = pts[0].s;
  for (const auto& p : pts) f.s_min = std::min(f.s_min, p.s), f.s_max = std::max(f.s_max, p.s);
  return f;
}

std::vector<LadderPoint> ladder_points(const Table& ladder, const Table* seeds, long min_molecules,
                                       std::vector<std::string>* skipped) {
  for (const char* c :
       {"molecules", "diameter", "v_crit", "v_stick", "v_nonstick", "v_law", "adhesion_size"})
    if (!ladder.has(c))
      throw Error(std::string("input 'ladder': no column '") + c +
                  "' (md.critical_velocity's critical_velocity, joined over a sweep of "
                  "molecules)");
  if (seeds)
    for (const char* c : {"molecules", "bracketed", "v_crit", "v_stick", "v_nonstick"})
      if (!seeds->has(c))
        throw Error(std::string("input 'ladder_seeds': no column '") + c +
                    "' (md.critical_velocity's seeds, joined over the same sweep)");
  const auto mol = ladder.i64("molecules");
  const auto D = ladder.f64("diameter"), vc = ladder.f64("v_crit"), vs = ladder.f64("v_stick"),
             vn = ladder.f64("v_nonstick"), vl = ladder.f64("v_law"),
             s = ladder.f64("adhesion_size");
  // A size is every row of its molecules (a sweep over lattice orientations gives several); its
  // samples are the bracketed seeds of those rows (ladder_seeds) or the rows themselves.
  std::vector<std::int64_t> sizes;
  for (auto m : mol)
    if (std::find(sizes.begin(), sizes.end(), m) == sizes.end()) sizes.push_back(m);
  std::vector<LadderPoint> out;
  std::vector<std::vector<double>> samples;  // ln v of each fitted size's samples
  for (const std::int64_t m : sizes) {
    const std::size_t i =
        static_cast<std::size_t>(std::find(mol.begin(), mol.end(), m) - mol.begin());
    LadderPoint p;
    p.molecules = m;
    p.diameter = D[i];
    p.s = s[i];
    p.v_law = vl[i];
    if (m < min_molecules) {
      if (skipped) skipped->push_back(std::to_string(m) + " molecules (below fit_min_molecules)");
      continue;
    }
    // ln v per sample; the variance of the mean from the samples' spread and the brackets'
    // width (a value uniform in its bracket: half-width/sqrt 3)
    std::vector<double> lv, h2;
    const auto add = [&](double v, double lo, double hi) {
      lv.push_back(std::log(v));
      const double h = (hi - lo) / (2 * std::sqrt(3.0) * v);
      h2.push_back(h * h);
    };
    if (seeds) {
      const auto sm = seeds->i64("molecules"), sb = seeds->i64("bracketed");
      const auto sv = seeds->f64("v_crit"), ss = seeds->f64("v_stick"),
                 sn = seeds->f64("v_nonstick");
      for (std::size_t j = 0; j < seeds->rows(); ++j)
        if (sm[j] == m && sb[j] == 1 && sv[j] > 0) add(sv[j], ss[j], sn[j]);
    } else {
      for (std::size_t j = 0; j < ladder.rows(); ++j)
        if (mol[j] == m && vc[j] > 0) add(vc[j], vs[j], vn[j]);
    }
    p.seeds = static_cast<int>(lv.size());
    if (p.seeds == 0) {
      if (skipped) skipped->push_back(std::to_string(m) + " molecules (no bracketed run)");
      continue;
    }
    double mean = 0, hb = 0;
    for (double x : lv) mean += x / p.seeds;
    for (double x : h2) hb += x / p.seeds;
    p.v_md = std::exp(mean);
    p.ln_se = hb;  // the mean squared bracket term for now; the spread is added below
    out.push_back(p);
    samples.push_back(std::move(lv));
  }
  // The samples' scatter about their size's mean, pooled over the sizes: the orientation (or
  // seed) scatter of ln v is taken as the same at every size. With two samples per size a
  // per-size variance has one degree of freedom and would hand one size, whose two samples
  // happen to agree, almost all the weight.
  double ss = 0;
  int dof = 0;
  for (const auto& lv : samples) {
    if (lv.size() < 2) continue;
    double mean = 0;
    for (double x : lv) mean += x / static_cast<double>(lv.size());
    for (double x : lv) ss += (x - mean) * (x - mean);
    dof += static_cast<int>(lv.size()) - 1;
  }
  const double pooled = dof > 0 ? ss / dof : 0.0;
  for (auto& p : out) p.ln_se = std::sqrt((pooled + p.ln_se) / p.seeds);
  return out;
}

}  // namespace maic::impact_plugin
