// The calibration of impact.sticking_law's continuum law on the MD size ladder
// (workflows/md_size_ladder.yaml, docs/sticking.md): the ladder's sizes from the joined
// md.critical_velocity tables, the weighted least-squares fit in log-log, and the Student t
// quantiles of its bands. Plain statistics on the ladder's numbers; the law itself is in
// libs/contact (maic/contact/sticking.hpp).
#pragma once

#include <string>
#include <vector>

#include "maic/table.hpp"

namespace maic::impact_plugin {

// One size of the ladder: x = ln s (s = R* E*/w, the law's size parameter), y = ln(v_md/v_law)
// with its standard error.
struct LadderPoint {
  long molecules = 0;
  double diameter = 0;  // [m]
  double s = 0;         // adhesion size parameter [-]
  double v_md = 0;      // geometric mean over the seeds' v_crit [m/s]
  double ln_se = 0;     // standard error of ln v_md [-]
  double v_law = 0;     // Thornton-Ning V_s for the same spheres [m/s]
  int seeds = 0;        // bracketed seeds
};

// V = alpha V_s (s/s_ref)^(beta + 5/6): ln(V/V_s) = ln alpha + b (ln s - ln s_ref), b = beta + 5/6,
// fitted by weighted least squares with weights 1/ln_se^2, s_ref the weighted mean of ln s (so
// that ln alpha and beta are uncorrelated). The standard errors are the weighted-least-squares
// ones scaled by sqrt(chi2/dof) when the scatter exceeds the error bars (chi2/dof > 1).
struct StickingFit {
  double alpha = 1, ln_alpha_se = 0;       // prefactor and the standard error of ln alpha
  double beta = -5.0 / 6.0, beta_se = 0;   // exponent of V in s and its standard error
  double s_ref = 1, s_min = 1, s_max = 1;  // reference size and the fitted range
  double chi2_per_dof = 0;
  int points = 0, dof = 0;
};
// Throws maic::Error for fewer than 3 points or a non-positive error.
StickingFit fit_ladder(const std::vector<LadderPoint>& points);

// Student t quantile for p in {0.75, 0.95, 0.975} (the quartiles, the 90 % and 95 % two-sided
// bands): exact for dof 1 and 2, the Cornish-Fisher expansion (Abramowitz & Stegun 26.7.5) for
// dof >= 3 (within 1 % of the tables); the normal quantile for dof <= 0 (known variance).
double t_quantile(double p, int dof);

// The ladder's sizes from the joined md.critical_velocity tables (columns molecules, diameter,
// v_crit, v_stick, v_nonstick, v_law, adhesion_size; several rows per size when the sweep also
// runs over lattice orientations) and, if given, the joined seeds tables (molecules, bracketed,
// v_crit, v_stick, v_nonstick). The samples of a size are its bracketed seeds (or its rows);
// v_md is their geometric mean and ln_se the standard error of its ln from the samples' spread
// (pooled over the sizes) and their brackets. Sizes without a bracketed sample and those of fewer
// than min_molecules are left out (listed in *skipped).
std::vector<LadderPoint> ladder_points(const Table& ladder, const Table* seeds, long min_molecules,
                                       std::vector<std::string>* skipped);

}  // namespace maic::impact_plugin
