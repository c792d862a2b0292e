// A node's instances: its sweep's cartesian product or its sample's draws, each resolved to SI
// (resolve_params.cpp), then the instance structure it takes from the node it runs foreach over.
#include <fmt/format.h>

#include <algorithm>

#include "hash.hpp"
#include "maic/suggest.hpp"
#include "plan_steps.hpp"
#include "sampling.hpp"
#include "tree_path.hpp"

namespace maic {

static const ParamSpec* find_spec(const Component& c, std::string_view name) {
  for (const auto& s : c.params)
    if (s.name == name) return &s;
  return nullptr;
}

// A sampled design's draws as the instances of a sweep (sampling.hpp); a sampled parameter may
// not also be given in params.
static void expand_sample(PlanNode& node, const Component& c, std::uint64_t workflow_seed,
                          Diagnostics& diag) {
  SampleDesign s = draw_sample(node.decl.sample, c,
                               derive_seed(workflow_seed, "sample:" + node.name(), 0), diag);
  for (const auto& n : s.names)
    if (std::any_of(node.decl.params.begin(), node.decl.params.end(),
                    [&](const auto& kv) { return kv.first == n; }))
      diag.error(node.decl.sample.where(),
                 fmt::format("'{}' is given in both params and sample", n));
  node.sweep_names = std::move(s.names);
  node.sweep_specs = std::move(s.specs);
  node.sweep_point = std::move(s.points);
}

// A sweep key into a structure parameter, `species.magnet.count`: the declaration inferred from
// the value written there (tree_path.hpp), or null after an error.
static const ParamSpec* field_sweep_spec(Plan& plan, const PlanNode& node, const Component& c,
                                         const std::string& key, const Value& list,
                                         Diagnostics& diag) {
  const std::vector<std::string> seg = split_key(key);
  const ParamSpec* tree = find_spec(c, seg[0]);
  if (!tree || tree->type != ParamType::Tree) {
    diag.error(list.key_where(),
               fmt::format("cannot sweep '{}': a dotted key names a field inside a structure "
                           "parameter of {}, and '{}' is {}",
                           key, c.name, seg[0], tree ? "not one" : "not a parameter"));
    return nullptr;
  }
  const std::vector<std::string> path(seg.begin() + 1, seg.end());
  const auto written = written_at(node, *tree, path);
  if (!written) {
    diag.error(list.key_where(),
               fmt::format("cannot sweep '{}': node '{}' gives no value at '{}' of its parameter "
                           "'{}' (a sweep replaces a value written there, and takes its unit "
                           "from it)",
                           key, node.name(), fmt::join(path, "."), seg[0]));
    return nullptr;
  }
  return infer_field_spec(plan, key, *written, diag, "sweep", true);
}

// Expands the sweep into instances: the cartesian product, first key outermost.
static void expand_sweep(Plan& plan, PlanNode& node, const Component& c, Diagnostics& diag) {
  std::vector<std::vector<Value>> axes;
  std::vector<std::string> names;
  for (const auto& s : c.params) names.push_back(s.name);
  for (const auto& [k, list] : node.decl.sweep) {
    const bool field = k.find('.') != std::string::npos;
    const ParamSpec* spec =
        field ? field_sweep_spec(plan, node, c, k, list, diag) : find_spec(c, k);
    if (field && !spec) continue;
    if (!spec) {
      diag.error(list.key_where(), fmt::format("cannot sweep unknown parameter '{}' of {}{}", k,
                                               c.name, did_you_mean(k, names)));
      continue;
    }
    const std::string& name = k;  // a lambda cannot capture a structured binding in clang 14
    if (std::any_of(node.decl.params.begin(), node.decl.params.end(),
                    [&](const auto& kv) { return kv.first == name; }))
      diag.error(list.key_where(), fmt::format("'{}' is given in both params and sweep", k));
    std::vector<Value> axis;
    for (const auto& v : list.as_list()) {
      try {
        axis.push_back(resolve_param(*spec, v));
      } catch (const InputError& e) {
        diag.errors.push_back(e);
      }
    }
    node.sweep_names.push_back(k);
    node.sweep_specs.push_back(spec);
    axes.push_back(std::move(axis));
  }
  double product = 1;  // in floating point: the product of long axes overflows an integer
  for (const auto& a : axes) product *= static_cast<double>(a.size());
  if (product > static_cast<double>(kMaxInstances)) {
    diag.error(node.decl.sweep.front().second.key_where(),
               fmt::format("the sweep makes {:.0f} instances, more than the {} a node may have; "
                           "sweep fewer values or split the study into nodes",
                           product, kMaxInstances));
    node.sweep_names.clear();
    node.sweep_specs.clear();
    return;
  }
  const auto total = static_cast<std::size_t>(product);
  if (axes.empty() || total == 0) return;
  for (std::size_t i = 0; i < total; ++i) {
    std::vector<Value> point(axes.size());
    std::size_t rest = i;
    for (std::size_t a = axes.size(); a-- > 0;) {
      point[a] = axes[a][rest % axes[a].size()];
      rest /= axes[a].size();
    }
    node.sweep_point.push_back(std::move(point));
  }
}

// Instance i's parameters as the node writes them: its params with the sweep point's values in
// place, a key into a structure parameter written into the node's value of it. A sampled `seed`
// is not a parameter: it goes to PlanNode::instance_seed.
static Value::Map instance_params(PlanNode& node, const Component& c, std::size_t i) {
  Value::Map given = node.decl.params;
  for (std::size_t a = 0; a < node.sweep_names.size() && !node.sweep_point.empty(); ++a) {
    if (node.sweep_specs[a] == &seed_spec()) {  // seeds the instance, not a parameter
      node.instance_seed.push_back(node.sweep_point[i][a].as_int());
      continue;
    }
    const std::string& key = node.sweep_names[a];
    if (key.find('.') == std::string::npos) {
      given.emplace_back(key, node.sweep_point[i][a]);
      continue;
    }
    // a field inside a structure parameter: written into the node's value of it
    const std::vector<std::string> seg = split_key(key);
    const std::vector<std::string> path(seg.begin() + 1, seg.end());
    auto it = std::find_if(given.begin(), given.end(),
                           [&](const auto& kv) { return kv.first == seg[0]; });
    if (it == given.end())  // a default structure: write it out to change one field
      it =
          given.emplace(given.end(), seg[0], find_spec(c, seg[0])->default_value.value_or(Value()));
    it->second =
        replaced(it->second, path, 0, as_written(*node.sweep_specs[a], node.sweep_point[i][a]));
  }
  return given;
}

void expand_node(Plan& plan, PlanNode& node, const Definitions& defs, Diagnostics& diag) {
  const Component& c = *node.ref.component;
  expand_sweep(plan, node, c, diag);
  if (!node.decl.sample.is_null()) expand_sample(node, c, plan.workflow.seed, diag);
  std::size_t count = node.sweep_point.empty() ? 1 : node.sweep_point.size();
  for (std::size_t i = 0; i < count; ++i) {
    const Value::Map given = instance_params(node, c, i);
    // Report parameter errors once, not once per sweep instance.
    Diagnostics local;
    node.instances.push_back(resolve_params(c, given, node.decl.where, local, &defs));
    // (Two parameters bound through one bad definition report it once, too.)
    for (auto& e : local.errors)
      if (std::none_of(diag.errors.begin(), diag.errors.end(),
                       [&](const InputError& d) { return d.formatted() == e.formatted(); }))
        diag.errors.push_back(e);
  }
}

// Whether node `target` is upstream of node `v`: `v`'s inputs come from it, directly or through
// other nodes. `preds` are the graph's as written.
static bool is_upstream(std::size_t target, std::size_t v,
                        const std::vector<std::vector<std::size_t>>& preds) {
  std::vector<char> seen(preds.size(), 0);
  std::vector<std::size_t> todo = preds[v];
  while (!todo.empty()) {
    std::size_t u = todo.back();
    todo.pop_back();
    if (u == target) return true;
    if (seen[u]) continue;
    seen[u] = 1;
    todo.insert(todo.end(), preds[u].begin(), preds[u].end());
  }
  return false;
}

// Checks that `foreach` names a node upstream of this one and records it.
void check_foreach(Plan& plan, std::size_t v, const NodeIndex& by_name, Diagnostics& diag) {
  PlanNode& node = plan.nodes[v];
  const std::string& want = node.decl.foreach;
  const Location& where = node.decl.foreach_where;
  if (want.empty()) return;
  auto it = by_name.find(want);
  if (it == by_name.end() || it->second == v) {
    std::vector<std::string> others;
    for (const auto& n : plan.nodes)
      if (n.name() != node.name()) others.push_back(n.name());
    if (it == by_name.end())
      diag.error(where, fmt::format("foreach refers to missing node '{}'{}", want,
                                    did_you_mean(want, others)));
    else
      diag.error(where, fmt::format("node '{}' cannot run foreach over itself: name the upstream "
                                    "node whose instances it follows",
                                    want));
    return;
  }
  if (!is_upstream(it->second, v, plan.preds)) {
    std::vector<std::string> upstream;
    for (std::size_t u = 0; u < plan.nodes.size(); ++u)
      if (is_upstream(u, v, plan.preds)) upstream.push_back(plan.nodes[u].name());
    diag.error(where,
               fmt::format("foreach node '{}' is not upstream of '{}'{}: none of its inputs come "
                           "from it, directly or through other nodes; {}",
                           want, node.name(), did_you_mean(want, upstream),
                           upstream.empty() ? fmt::format("'{}' has no inputs", node.name())
                                            : fmt::format("upstream of '{}': {}", node.name(),
                                                          fmt::join(upstream, ", "))));
    return;
  }
  node.foreach = it->second;
}

// Gives a node its instance structure: the foreach node's instances, outermost, times its own
// sweep points. The foreach node's structure must already be known.
void expand_foreach(Plan& plan, std::size_t v, Diagnostics& diag) {
  PlanNode& node = plan.nodes[v];
  if (node.in_design) {  // over the design's points, like every design node (design.hpp)
    if (node.foreach != kNoNode && !plan.nodes[node.foreach].in_design)
      diag.error(node.decl.foreach_where,
                 fmt::format("node '{}' is in the workflow's sample design, so it runs once per "
                             "design point; 'foreach: {}' (a node outside the design) cannot "
                             "also apply",
                             node.name(), plan.nodes[node.foreach].name()));
    node.sweep_axes = {kDesignAxis};
    return;
  }
  if (node.foreach == kNoNode) {
    if (node.swept()) node.sweep_axes = {v};
    return;
  }
  const PlanNode& src = plan.nodes[node.foreach];
  if (!src.ref.component) return;  // its plugin is unknown: already reported
  const bool sampled = !node.decl.sample.is_null();
  for (const auto& own : node.sweep_names) {
    if (std::find(src.sweep_names.begin(), src.sweep_names.end(), own) == src.sweep_names.end())
      continue;
    auto k = std::find_if(node.decl.sweep.begin(), node.decl.sweep.end(),
                          [&](const auto& kv) { return kv.first == own; });
    diag.error(k != node.decl.sweep.end() ? k->second.key_where() : node.decl.sample.where(),
               fmt::format("'{}' is already swept upstream and comes with 'foreach: {}'; sweep it "
                           "in one place",
                           own, src.name()));
  }
  const std::vector<Params> own_instances = std::move(node.instances);
  const std::vector<std::vector<Value>> own_points = std::move(node.sweep_point);
  node.instances.clear();
  node.sweep_point.clear();
  const std::size_t outer = src.instances.size();
  if (sampled) {  // zipped: draw i goes with the upstream instance i (a design along a chain)
    if (own_points.size() != outer) {
      diag.error(node.decl.sample.where(),
                 fmt::format("a sampled node with 'foreach: {}' draws one point per instance of "
                             "it: points must be {}, got {}",
                             src.name(), outer, own_points.size()));
      return;
    }
    for (std::size_t o = 0; o < outer; ++o) {
      node.instances.push_back(own_instances[o]);
      std::vector<Value> point =
          src.sweep_point.empty() ? std::vector<Value>{} : src.sweep_point[o];
      point.insert(point.end(), own_points[o].begin(), own_points[o].end());
      node.sweep_point.push_back(std::move(point));
    }
    node.own_sweep = src.sweep_names.size();
    node.sweep_names.insert(node.sweep_names.begin(), src.sweep_names.begin(),
                            src.sweep_names.end());
    node.sweep_specs.insert(node.sweep_specs.begin(), src.sweep_specs.begin(),
                            src.sweep_specs.end());
    node.sweep_axes = src.sweep_axes;  // the same instances as upstream, not a product
    return;
  }
  if (static_cast<double>(outer) * static_cast<double>(own_instances.size()) >
      static_cast<double>(kMaxInstances)) {
    diag.error(node.decl.foreach_where,
               fmt::format("'foreach: {}' makes {} x {} instances, more than the {} a node may "
                           "have",
                           src.name(), outer, own_instances.size(), kMaxInstances));
    return;
  }
  for (std::size_t o = 0; o < outer; ++o)
    for (std::size_t i = 0; i < own_instances.size(); ++i) {
      node.instances.push_back(own_instances[i]);
      std::vector<Value> point =
          src.sweep_point.empty() ? std::vector<Value>{} : src.sweep_point[o];
      if (!own_points.empty())
        point.insert(point.end(), own_points[i].begin(), own_points[i].end());
      if (!point.empty()) node.sweep_point.push_back(std::move(point));
    }
  node.own_sweep = src.sweep_names.size();
  node.sweep_names.insert(node.sweep_names.begin(), src.sweep_names.begin(), src.sweep_names.end());
  node.sweep_specs.insert(node.sweep_specs.begin(), src.sweep_specs.begin(), src.sweep_specs.end());
  node.sweep_axes = src.sweep_axes;
  if (!own_points.empty()) node.sweep_axes.push_back(v);
}

}  // namespace maic
