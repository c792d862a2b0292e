// Sampled designs over uncertain parameters (issue 15 parts 1-2): a node's `sample:` section
// gives distributions for some of its parameters and a design that draws `points` instances from
// them. The instances are then those of a sweep whose points are the draws (names and values in
// PlanNode::sweep_names / sweep_point), so joining, foreach, caching and provenance work as for
// a sweep. docs/writing-workflows.md, "Sampled designs".
//
//   sample:
//     design: lhs             # monte_carlo | lhs | sobol | saltelli | morris
//     points: 16              # sobol, saltelli: a power of two (saltelli: N, run N (d + 2));
//                             # morris: trajectories r, run r (d + 1)
//     seed: 7                 # optional: the workflow's seed (with the node's name) otherwise
//     params:
//       scale: {uniform: [1 mm, 3 mm]}
//       factor: {normal: {mean: 2, sd: 0.5, truncate: [0, 4]}}
//       size: {lognormal: {median: 2 mm, gsd: 1.3}}
//       depth: {triangular: [1 m, 2 m, 4 m]}
//       mode: {choice: [fast, careful]}         # or {choice: {values: [...], weights: [...]}}
//
// Every bound, mean, median, mode and choice is a value of the parameter (units, dimension and
// range checked); sd has the parameter's dimension; gsd (> 1) has none. An integer parameter
// takes `uniform: [low, high]` as the integers low..high, equally likely. A draw is a point u in
// (0, 1)^d of the design (Monte Carlo; Latin hypercube: one point per stratum 1/N of each axis;
// Sobol: the origin and then Boost's sequence, which together make the balanced first 2^k
// points, by default digitally shifted with a random mask per axis, `scramble: false` for the
// plain sequence; Saltelli: the matrices A, B (a 2d-dimensional Sobol design split) and AB_k, A
// with column k from B, for Sobol indices: Saltelli et al., Comput. Phys. Commun. 181 (2010)
// 259; Morris: r one-at-a-time trajectories on the levels 0, 1/3, 2/3, 1, each axis moved once
// by 2/3, Morris, Technometrics 33 (1991) 161: bounded distributions only), mapped through each
// distribution's inverse CDF.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "maic/plugin.hpp"
#include "workflow.hpp"

namespace maic {

// The draws of a node's sample section: names[k] and points[i][k], each value resolved like a
// parameter value. Errors go to diag at their locations (nothing drawn then).
struct SampleDesign {
  std::vector<std::string> names;
  std::vector<const ParamSpec*> specs;
  std::vector<std::vector<Value>> points;
};
SampleDesign draw_sample(const Value& sample, const Component& c, std::uint64_t seed,
                         Diagnostics& diag);

// The same for any parameters: `lookup` gives the declaration of the parameter a sample's key
// names, or reports the key at its location and gives nullptr (the workflow's design,
// design.hpp, names parameters of several nodes and fields of the definitions).
using SpecLookup =
    std::function<const ParamSpec*(const std::string& name, const Value& dist, Diagnostics&)>;
SampleDesign draw_design(const Value& sample, const SpecLookup& lookup, std::uint64_t seed,
                         Diagnostics& diag);

// The pseudo-parameter `seed` of a sample (for a component without a parameter of that name):
// an integer whose drawn value seeds the instance's random numbers (RunContext::seed) instead
// of the instance's index, so that the stochastic noise of a model (the DEM's insertion, an
// MD's velocities) is a sampled input like any other, e.g. `seed: {uniform: [1, 64]}`; two
// instances with the same drawn seed share one noise realisation.
const ParamSpec& seed_spec();

// Points of the unit hypercube (0, 1)^d [n][d] by design ("monte_carlo", "lhs", "sobol"), or
// [n (d + 2)][d] for "saltelli" (A, B, AB_1 .. AB_d, n rows each), [n (d + 1)][d] for "morris"
// (n trajectories).
std::vector<std::vector<double>> unit_design(const std::string& design, std::size_t n,
                                             std::size_t d, std::uint64_t seed, bool scramble);

}  // namespace maic
