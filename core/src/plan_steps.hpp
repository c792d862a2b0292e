// The steps of build_plan (resolve.hpp) that live in files of their own: a node's instances
// (node_instances.cpp: its sweep, its sample, foreach) and the wiring of its inputs
// (wire_inputs.cpp). build_plan.cpp calls them in order; every error goes to `diag` at its
// location, so that all of them are reported before anything runs.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "definitions.hpp"
#include "resolve.hpp"

namespace maic {

// Node name -> index into Plan::nodes.
using NodeIndex = std::map<std::string, std::size_t>;

// The node's own instances, before the workflow's design and foreach: its sweep's cartesian
// product (first key outermost) or its sample's draws, each resolved to SI against its component
// and the definitions. A parameter error is reported once, not once per instance.
void expand_node(Plan& plan, PlanNode& node, const Definitions& defs, Diagnostics& diag);

// Checks that node v's `foreach` names a node upstream of it (plan.preds as written) and records
// it in PlanNode::foreach.
void check_foreach(Plan& plan, std::size_t v, const NodeIndex& by_name, Diagnostics& diag);

// Gives node v its instance structure: the foreach node's instances, outermost, times its own
// sweep points. The foreach node's structure must already be known.
void expand_foreach(Plan& plan, std::size_t v, Diagnostics& diag);

// What the node as a whole gives: a swept node's scalar outputs become one-column tables, and
// every table gains the swept parameters as columns (unless the component already reports them).
std::vector<PortSpec> effective_outputs(const PlanNode& node, const Component& c);

// Wires node idx's inputs to the outputs they name, checking that each exists and is compatible
// (kind, dimension, schema), and that every required input is wired.
void wire_inputs(Plan& plan, std::size_t idx, const NodeIndex& by_name, Diagnostics& diag);

}  // namespace maic
