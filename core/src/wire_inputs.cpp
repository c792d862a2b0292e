// Input wiring: each input of a node to the output it names, checked for existence and
// compatibility (kind, dimension, schema), taken per instance when the node follows the source's
// instances (foreach, the workflow's design) and joined into one table otherwise.
#include <fmt/format.h>

#include <algorithm>

#include "maic/suggest.hpp"
#include "plan_steps.hpp"

namespace maic {

// Whether `node` takes input `src` per instance: `src`'s instances are a leading part of the
// node's instance structure (it is the foreach node, or runs over the same instances as it or
// as one of the nodes it follows).
static bool takes_per_instance(const PlanNode& node, const PlanNode& src) {
  return (node.foreach != kNoNode || node.in_design) && !src.sweep_axes.empty() &&
         src.sweep_axes.size() <= node.sweep_axes.size() &&
         std::equal(src.sweep_axes.begin(), src.sweep_axes.end(), node.sweep_axes.begin());
}

// A swept node gives tables: its scalar outputs become one-column tables, and every table
// gains the swept parameters as columns (unless the component already reports them).
std::vector<PortSpec> effective_outputs(const PlanNode& node, const Component& c) {
  if (!node.swept()) return c.outputs;
  std::vector<PortSpec> out;
  for (const auto& p : c.outputs) {
    PortSpec e = p;
    if (p.kind == PortKind::Scalar) {
      e.kind = PortKind::Table;
      e.schema = Schema{
          p.name, {ColumnSpec{p.name, ColumnType::Float64, p.dimension.si_unit(), p.doc}}, p.doc};
    }
    if (!e.schema.accepts_any()) {
      for (std::size_t a = 0; a < node.sweep_names.size(); ++a) {
        const std::string& sname = node.sweep_names[a];
        if (e.schema.find(sname)) continue;
        const ParamSpec* spec = node.sweep_specs[a];
        e.schema.columns.push_back(ColumnSpec{
            sname, sweep_column_type(*spec),
            spec->type == ParamType::Real ? spec->dimension.si_unit() : "1", "swept parameter"});
      }
    }
    out.push_back(std::move(e));
  }
  return out;
}

static std::string port_type_text(const PortSpec& p) {
  if (p.kind == PortKind::Scalar) return fmt::format("a scalar ({})", p.dimension.si_unit());
  if (p.schema.accepts_any()) return "a table";
  return p.schema.name.empty() ? "a table" : fmt::format("a table of schema '{}'", p.schema.name);
}

// The source output an input names, or null: after an error to `diag`, or silently when the
// source's plugin is unknown (already reported). Taken per instance, an output is what the
// component gives, not the joined table.
static const PortSpec* source_output(const Plan& plan, const PlanNode& node, const InputDecl& in,
                                     const NodeIndex& by_name, Diagnostics& diag) {
  auto src_it = by_name.find(in.source_node);
  if (src_it == by_name.end()) {
    // Every node's name, for the suggestion: built only here, as building it for every node
    // made checking a workflow quadratic in its size.
    std::vector<std::string> node_names;
    for (const auto& n : plan.nodes) node_names.push_back(n.name());
    diag.error(in.where, fmt::format("input '{}' refers to missing node '{}'{}", in.port,
                                     in.source_node, did_you_mean(in.source_node, node_names)));
    return nullptr;
  }
  const PlanNode& src = plan.nodes[src_it->second];
  if (!src.ref.component) return nullptr;  // its plugin is unknown: already reported
  const PortSpec* out = src.output(in.source_port);
  if (out && takes_per_instance(node, src))
    out = &*std::find_if(src.ref.component->outputs.begin(), src.ref.component->outputs.end(),
                         [&](const PortSpec& p) { return p.name == in.source_port; });
  if (!out) {
    std::vector<std::string> outs;
    for (const auto& p : src.outputs) outs.push_back(p.name);
    diag.error(in.where, fmt::format("node '{}' ({}) has no output port '{}'{}; its outputs: {}",
                                     src.name(), src.decl.plugin, in.source_port,
                                     did_you_mean(in.source_port, outs), fmt::join(outs, ", ")));
  }
  return out;
}

// Whether output `out` of `src` can feed input `want` of `node`: the same kind, a scalar of the
// same dimension, a table whose schema the input accepts. Reports why not to `diag`.
static bool compatible(const PlanNode& src, const PortSpec& out, const PlanNode& node,
                       const PortSpec& want, const InputDecl& in, Diagnostics& diag) {
  const Component& c = *node.ref.component;
  std::string ends =
      fmt::format("'{}.{}' gives {}, but '{}.{}' ({}) expects {}", src.name(), out.name,
                  port_type_text(out), node.name(), want.name, c.name, port_type_text(want));
  if (out.kind != want.kind) {
    diag.error(in.where, "port type mismatch: " + ends);
    return false;
  }
  if (want.kind == PortKind::Scalar && out.dimension != want.dimension) {
    diag.error(in.where, fmt::format("port type mismatch: '{}.{}' gives {}, but '{}.{}' expects {}",
                                     src.name(), out.name, out.dimension.describe(), node.name(),
                                     want.name, want.dimension.describe()));
    return false;
  }
  if (want.kind == PortKind::Table) {
    auto why = schema_mismatch(out.schema, want.schema);
    if (!why.empty()) {
      diag.error(in.where, fmt::format("schema mismatch: {}: {}", ends, fmt::join(why, "; ")));
      return false;
    }
  }
  return true;
}

// Every required input of the node must be wired.
static void check_unwired(const PlanNode& node, Diagnostics& diag) {
  const Component& c = *node.ref.component;
  for (const auto& p : c.inputs) {
    bool wired = std::any_of(node.decl.inputs.begin(), node.decl.inputs.end(),
                             [&](const auto& in) { return in.port == p.name; });
    if (!wired && !p.is_optional)
      diag.error(node.decl.where,
                 fmt::format("required input '{}' of node '{}' ({}) is not wired: add "
                             "'inputs: {{{}: <node>.<port>}}' ({})",
                             p.name, node.name(), c.name, p.name, port_type_text(p)));
  }
}

void wire_inputs(Plan& plan, std::size_t idx, const NodeIndex& by_name, Diagnostics& diag) {
  PlanNode& node = plan.nodes[idx];
  const Component& c = *node.ref.component;
  std::vector<std::string> in_names;
  for (const auto& p : c.inputs) in_names.push_back(p.name);

  for (const auto& in : node.decl.inputs) {
    auto spec_it = std::find_if(c.inputs.begin(), c.inputs.end(),
                                [&](const auto& p) { return p.name == in.port; });
    if (spec_it == c.inputs.end()) {
      diag.error(in.where, fmt::format("{} has no input port '{}'{}{}", c.name, in.port,
                                       did_you_mean(in.port, in_names),
                                       in_names.empty() ? "; it takes no inputs"
                                                        : fmt::format("; its inputs: {}",
                                                                      fmt::join(in_names, ", "))));
      continue;
    }
    const PortSpec* out = source_output(plan, node, in, by_name, diag);
    if (!out) continue;
    const std::size_t source = by_name.at(in.source_node);
    const PlanNode& src = plan.nodes[source];
    const PortSpec& want = *spec_it;
    if (!compatible(src, *out, node, want, in, diag)) continue;
    const bool per_instance = takes_per_instance(node, src);
    node.inputs.push_back(
        PlanInput{in.port, source, in.source_port,
                  per_instance ? node.instances.size() / src.instances.size() : 0});
    if (!per_instance && src.instances.size() > 1 && !want.joins_sweep)
      diag.warning(in.where,
                   fmt::format("'{}.{}' takes the {} instances of '{}' joined into one table (the "
                               "rows of every sweep point, with the swept columns), and {} "
                               "computes one answer from all of them; for one result per sweep "
                               "point add 'foreach: {}' to node '{}'",
                               node.name(), want.name, src.instances.size(), src.name(), c.name,
                               src.name(), node.name()));
  }
  check_unwired(node, diag);
}

}  // namespace maic
