// What coating.coverage (plugin/coverage.cpp) computes from its inputs besides the balance
// itself (engine/coverage.hpp): the transfer curve P_t of a resample of the collisions, phi
// fitted to a measured coverage, and the 5-95 % band of bootstrap replicates.
#pragma once

#include <cstddef>
#include <vector>

#include "engine/coverage.hpp"
#include "maic/plugin.hpp"
#include "plugin/coverage_inputs.hpp"

namespace maic::coating_plugin::coverage_detail {

// The transfer curve from a resample: weights[j] = how often collision j is drawn; v_crit: the
// thresholds whose sticking fractions are averaged (one for a bootstrap replicate).
coating::TransferCurve transfer_curve(const BondGrid& g, const std::vector<double>& weights,
                                      const std::vector<double>& v_crit);

// phi fitted to the measured coverage by least squares weighted by the uncertainties: a grid of
// 101 values on [0, 1] and a golden-section refinement; the interval is where chi^2 stays within
// 1 of its minimum (one parameter, Gaussian errors: the 68 % profile interval).
struct PhiFit {
  double phi = 0, lo = 0, hi = 0, chi2 = 0;
};

PhiFit fit_phi(coating::CoverageModel m, const Measured& d);

// 5 and 95 % quantiles per column of replicate rows.
struct Band {
  std::vector<double> low, high;
};

// The bands of the replicates: theta at each time [1], the time to each target and to 90 % of
// the attainable coverage [s], and the attainable coverage [1] (one column).
struct Bands {
  int replicates = 0;
  Band theta, time, attainable;
};

// The band: `replicates` bootstrap replicates of the collisions (with their count Poisson-varied,
// which moves gamma) and one sticking threshold drawn per replicate; with `fit` (phi fitted), the
// fit's uncertainty too. Counter-based draws from ctx.seed(): reruns are byte-identical.
Bands replicate_bands(RunContext& ctx, const coating::CoverageModel& m, const CoverageInputs& in,
                      const PhiFit* fit, const std::vector<double>& times,
                      const std::vector<double>& targets);

}  // namespace maic::coating_plugin::coverage_detail
