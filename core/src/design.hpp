// The workflow's own sample design (issue 15 part 2): one `sample:` section at the top of the
// file draws the points of a design over parameters of several nodes and over fields of the
// definitions (particles:, materials:), so that a Saltelli or Morris design keeps its rows
// aligned through a chain. docs/writing-workflows.md, "A design over the whole workflow".
//
//   sample:
//     design: saltelli
//     points: 16
//     params:
//       device.wall_restitution: {uniform: [0.7, 0.95]}          # <node>.<parameter>
//       device.species.host.restitution: {uniform: [0.6, 0.9]}   # into a structure parameter
//       device.seed: {uniform: [1, 1000]}                        # the DEM's noise as an input
//       materials.pmma.yield_stress: {uniform: [5 MPa, 15 MPa]}  # a material's field
//       particles.guest.radius: {triangular: [80 nm, 100 nm, 120 nm]}
//
// A node is in the design when it owns one of its keys or when its resolved parameters change
// from point to point (it reads a sampled definition). Every node in the design runs once per
// point, point i of each taking point i of the design nodes upstream of it; its tables carry
// every key of the design as a column (named as written). Nodes outside it run once, and a node
// downstream of the design sees the joined tables unless it says `foreach: <design node>`.
//
// A point that gives a node the same parameters and the same upstream results as an earlier
// point is that point's run, not a new one (PlanNode::same_as): a Saltelli row that moves only a
// downstream input reuses every upstream run. So that equal inputs give equal results, a design
// node's instance is seeded by the first point it repeats (its own index when it repeats none),
// unless the design samples its `seed`.
#pragma once

#include "definitions.hpp"
#include "resolve.hpp"
#include "workflow.hpp"

namespace maic {

// Draws the workflow's design (plan.workflow.sample) and gives the nodes it reaches their
// instances. Runs after every node's own sweep and sample are expanded and before foreach.
void apply_workflow_design(Plan& plan, const Definitions& defs, Diagnostics& diag);

// After the inputs are wired: PlanNode::same_as for the nodes that run over the design's points,
// and their seeds from it.
void mark_repeated_instances(Plan& plan);

}  // namespace maic
