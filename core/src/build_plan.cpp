// Plan building: from a parsed workflow and the loaded plugins to a checked plan, in steps —
// each node's component, the definitions, each node's instances (node_instances.cpp), the
// workflow's design (design.cpp), the graph and its order (graph.cpp), foreach, the wiring of the
// inputs (wire_inputs.cpp) and the components' declare and advise hooks.
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "design.hpp"
#include "graph.hpp"
#include "maic/suggest.hpp"
#include "plan_steps.hpp"

namespace maic {

const PortSpec* PlanNode::output(std::string_view port) const {
  for (const auto& p : outputs)
    if (p.name == port) return &p;
  return nullptr;
}

// Each node with the component its `plugin` names; an unknown one is reported with what the
// registry could not load from the library of that name.
static NodeIndex find_components(Plan& plan, Registry& registry, Diagnostics& diag) {
  NodeIndex by_name;
  for (const auto& decl : plan.workflow.nodes) {
    PlanNode node;
    node.decl = decl;
    by_name[decl.name] = plan.nodes.size();
    if (!decl.plugin.empty()) {
      if (const ComponentRef* ref = registry.find(decl.plugin)) {
        node.ref = *ref;
      } else {
        std::string extra;
        auto lib = decl.plugin.substr(0, decl.plugin.find('.'));
        for (const auto& p : registry.problems())
          if (p.find("/" + lib + ".so") != std::string::npos ||
              p.find("/" + lib + ".py") != std::string::npos)
            extra += "; " + p;
        diag.error(decl.plugin_where,
                   fmt::format("unknown plugin '{}'{}{}{}", decl.plugin,
                               did_you_mean(decl.plugin, registry.component_names()), extra,
                               registry.search_hint()));
      }
    }
    plan.nodes.push_back(std::move(node));
  }
  return by_name;
}

// The record files of the libraries the workflow uses, for the definitions (in library name
// order, each file once).
static std::vector<RecordFileRef> record_files(const Plan& plan) {
  std::map<std::string, const LoadedLibrary*> libraries;
  for (const auto& node : plan.nodes)
    if (node.ref.library) libraries[node.ref.library->library->name] = node.ref.library;
  std::vector<RecordFileRef> files;
  for (const auto& [_, lib] : libraries)
    for (const auto& rf : lib->library->record_files) {
      RecordFileRef ref{rf.collection, (lib->path.parent_path() / rf.file).lexically_normal()};
      if (std::none_of(files.begin(), files.end(), [&](const RecordFileRef& f) {
            return f.collection == ref.collection && f.file == ref.file;
          }))
        files.push_back(std::move(ref));
    }
  return files;
}

// The particle fields the components' parameters are bound to (`radius` of
// `particles.host.radius`), for Definitions::check_use.
static std::set<std::string> bound_fields(const Plan& plan) {
  std::set<std::string> fields;
  for (const auto& node : plan.nodes) {
    if (!node.ref.component) continue;
    for (const auto& spec : node.ref.component->params) {
      if (const auto dot = spec.binding.find('.'); dot != std::string::npos)
        fields.insert(spec.binding.substr(dot + 1, spec.binding.find('.', dot + 1) - dot - 1));
      for (const auto& b : spec.item_bindings) fields.insert(b.path.substr(0, b.path.find('.')));
    }
  }
  return fields;
}

// The graph as written: wires to bad ports count too, so that a cycle through them is found.
// Sets the plan's order, predecessors and successors; returns a cycle (empty if none).
static std::vector<std::size_t> order_graph(Plan& plan, const NodeIndex& by_name) {
  std::vector<Edge> edges;
  for (const auto& decl : plan.workflow.nodes)
    for (const auto& in : decl.inputs)
      if (auto it = by_name.find(in.source_node); it != by_name.end())
        edges.emplace_back(it->second, by_name.at(decl.name));
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<std::size_t> cycle;
  plan.order = topological_order(plan.nodes.size(), edges, cycle);
  plan.preds.assign(plan.nodes.size(), {});
  plan.succs.assign(plan.nodes.size(), {});
  for (const auto& [a, b] : edges) {
    plan.preds[b].push_back(a);
    plan.succs[a].push_back(b);
  }
  return cycle;
}

// foreach, each node's outputs as a whole and the wiring of its inputs; then which instances of
// the design repeat an earlier one.
static void connect_nodes(Plan& plan, const NodeIndex& by_name, Diagnostics& diag) {
  for (std::size_t i = 0; i < plan.nodes.size(); ++i) check_foreach(plan, i, by_name, diag);
  // Upstream first, so that a foreach node's own structure is known when it is followed.
  for (std::size_t v : plan.order)
    if (plan.nodes[v].ref.component) expand_foreach(plan, v, diag);
  for (auto& node : plan.nodes)
    if (node.ref.component) node.outputs = effective_outputs(node, *node.ref.component);
  for (std::size_t i = 0; i < plan.nodes.size(); ++i)
    if (plan.nodes[i].ref.component) wire_inputs(plan, i, by_name, diag);
  if (diag.ok()) mark_repeated_instances(plan);
}

// The components' declare and advise hooks, upstream first: each node's declared outputs
// (its instances' joined, so that validity ranges become their union) feed the advise hook of
// every instance downstream. A warning is reported once per node, however many instances give it.
static void advise(const Plan& plan, Diagnostics& diag) {
  std::vector<std::map<std::string, Table>> declared(plan.nodes.size());
  for (std::size_t v : plan.order) {
    const PlanNode& node = plan.nodes[v];
    const Component& c = *node.ref.component;
    const std::string prefix = fmt::format("{} ({}): ", node.name(), c.name);
    if (c.declare) {
      std::map<std::string, std::vector<Table>> parts;
      for (const Params& p : node.instances) {
        try {
          for (auto& [port, t] : c.declare(p)) parts[port].push_back(std::move(t));
        } catch (const std::exception& e) {
          diag.warning(node.decl.where,
                       prefix + "cannot state its outputs before the run: " + e.what());
          break;
        }
      }
      for (auto& [port, tables] : parts) declared[v][port] = concatenate(tables);
    }
    if (!c.advise) continue;
    std::map<std::string, Table> inputs;
    for (const PlanInput& in : node.inputs) {
      const auto& d = declared[in.source];
      if (auto it = d.find(in.source_port); it != d.end()) inputs[in.port] = it->second;
    }
    std::vector<std::string> seen;
    for (const Params& p : node.instances) {
      std::vector<std::string> msgs;
      try {
        msgs = c.advise(p, inputs);
      } catch (const std::exception& e) {
        msgs = {std::string("cannot check its parameters before the run: ") + e.what()};
      }
      for (const auto& m : msgs)
        if (std::find(seen.begin(), seen.end(), m) == seen.end()) {
          seen.push_back(m);
          diag.warning(node.decl.where, prefix + m);
        }
    }
  }
}

// `ranks:` only where the component can use them: one that runs on one process would ignore it.
static void check_ranks(const Plan& plan, Diagnostics& diag) {
  for (const PlanNode& node : plan.nodes)
    if (node.decl.ranks > 0 && node.ref.component && !node.ref.component->mpi_parallel)
      diag.error(node.decl.ranks_where,
                 fmt::format("node '{}': 'ranks' is for MPI-parallel components, and {} runs "
                             "each instance on one process (`maic plugins show {}` says which "
                             "are); remove 'ranks' or choose an MPI-parallel component",
                             node.name(), node.ref.component->name, node.ref.component->name));
}

Plan build_plan(Workflow wf, Registry& registry, Diagnostics& diag) {
  Plan plan;
  plan.workflow = std::move(wf);
  const NodeIndex by_name = find_components(plan, registry, diag);
  check_ranks(plan, diag);
  const Definitions defs(plan.workflow, record_files(plan), diag);
  for (auto& node : plan.nodes)
    if (node.ref.component) expand_node(plan, node, defs, diag);

  apply_workflow_design(plan, defs, diag);

  // Which particle fields are read is known only when every node's component is.
  if (std::all_of(plan.nodes.begin(), plan.nodes.end(),
                  [](const PlanNode& n) { return n.ref.component != nullptr; }))
    defs.check_use(bound_fields(plan), diag);

  const std::vector<std::size_t> cycle = order_graph(plan, by_name);
  connect_nodes(plan, by_name, diag);

  if (!cycle.empty()) {
    std::vector<std::string> names;
    for (auto v : cycle) names.push_back(plan.nodes[v].name());
    names.push_back(names.front());
    diag.error(plan.nodes[cycle.front()].decl.where,
               fmt::format("cycle: {}", fmt::join(names, " -> ")));
    return plan;
  }
  for (std::size_t v : plan.order)
    for (std::size_t p : plan.preds[v])
      plan.nodes[v].level = std::max(plan.nodes[v].level, plan.nodes[p].level + 1);
  if (diag.ok()) advise(plan, diag);
  return plan;
}

}  // namespace maic
