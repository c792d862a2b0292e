// From a parsed workflow and the plugins to a checked plan: every parameter resolved to SI and
// range-checked, every sweep expanded, every input wired to a compatible output, no cycles.
#pragma once

#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "definitions.hpp"
#include "maic/plugin.hpp"
#include "registry.hpp"
#include "workflow.hpp"

namespace maic {

// One value against its declaration: units converted to SI, type, range and choices checked.
// Throws InputError at the value's location.
Value resolve_param(const ParamSpec& spec, const Value& raw);

// All of a component's parameters from what the workflow gives; missing optional ones take
// their defaults. A parameter bound to a definition of `defs` (ParamSpec::binds) takes the
// definition's value when the node leaves it out, and must agree with it when the node gives it.
// Unknown or missing names, bad values and contradictions are reported to `diag`.
Params resolve_params(const Component& c, const Value::Map& given, const Location& node_where,
                      Diagnostics& diag, const Definitions* defs = nullptr);

struct PlanInput {
  std::string port;
  std::size_t source = 0;  // index into Plan::nodes
  std::string source_port;
  // 0: the source's joined output. Otherwise the input is taken per instance (foreach): instance
  // i of the consumer receives instance i / stride of the source, as the component gave it.
  std::size_t stride = 0;
};

inline constexpr std::size_t kNoNode = static_cast<std::size_t>(-1);
// The most instances a node may have (a sweep's product, foreach times its own sweep, a design's
// points): beyond it a workflow is refused at its location instead of exhausting the memory.
inline constexpr std::size_t kMaxInstances = 1000000;
// The sweep axis of the workflow's design (design.hpp): every node in it runs over its points.
inline constexpr std::size_t kDesignAxis = static_cast<std::size_t>(-2);

struct PlanNode {
  NodeDecl decl;
  ComponentRef ref;
  // One per instance: the foreach node's instances (outermost) times the own sweep points; one
  // if neither.
  std::vector<Params> instances;
  std::size_t foreach = kNoNode;  // index into Plan::nodes
  // The nodes whose sweeps span the instances, outermost first: the foreach node's, then this
  // node if it has a sweep of its own. Two nodes with the same axes have matching instances.
  std::vector<std::size_t> sweep_axes;
  // The swept parameters that become columns: inherited through foreach, then the own ones in
  // the order written (from own_sweep on); each with its declaration (in the node that sweeps it).
  std::vector<std::string> sweep_names;
  std::vector<const ParamSpec*> sweep_specs;
  std::size_t own_sweep = 0;
  std::vector<std::vector<Value>> sweep_point;  // per instance: SI values of sweep_names
  // Per instance, when the node samples the pseudo-parameter `seed` (sampling.hpp): the drawn
  // value that seeds it instead of its index; empty otherwise.
  std::vector<std::int64_t> instance_seed;
  // In the workflow's design (design.hpp): its instances are the design's points.
  bool in_design = false;
  // Per instance, when the node runs over the design's points: the first instance with the same
  // parameters, seed and upstream results (itself if none), whose run this one reuses; empty:
  // every instance runs.
  std::vector<std::size_t> same_as;
  std::vector<PlanInput> inputs;
  std::vector<PortSpec> outputs;  // what the node as a whole gives (a swept scalar is a table)
  int level = 0;                  // longest path from a source node
  const std::string& name() const { return decl.name; }
  bool swept() const { return !sweep_names.empty(); }
  const PortSpec* output(std::string_view port) const;
};

struct Plan {
  Workflow workflow;
  std::vector<PlanNode> nodes;                  // in file order
  std::vector<std::size_t> order;               // a topological order
  std::vector<std::vector<std::size_t>> preds;  // distinct predecessor nodes
  std::vector<std::vector<std::size_t>> succs;
  // The declarations the design infers for the fields it samples (a material's, a particle's, a
  // structure parameter's item): PlanNode::sweep_specs point into it.
  std::shared_ptr<std::deque<ParamSpec>> design_specs = std::make_shared<std::deque<ParamSpec>>();
};

// Builds the plan; errors go to `diag` (the plan is unusable unless diag.ok()).
Plan build_plan(Workflow wf, Registry& registry, Diagnostics& diag);

// The column type a swept parameter becomes in the node's output tables.
ColumnType sweep_column_type(const ParamSpec& spec);

}  // namespace maic
