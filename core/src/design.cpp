#include "design.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <optional>
#include <unordered_map>

#include "hash.hpp"
#include "maic/suggest.hpp"
#include "maic/units.hpp"
#include "sampling.hpp"
#include "tree_path.hpp"

namespace maic {

namespace {

// What one key of the design names.
struct Dim {
  enum Kind { Param, Path, Seed, Definition } kind = Param;
  std::size_t node = kNoNode;     // Param, Path, Seed
  std::string param;              // Param, Path: the node's parameter
  std::vector<std::string> path;  // Path: the fields below the parameter
  std::string definition;         // Definition: "materials.<key>.<field>" or "particles..."
  const ParamSpec* spec = nullptr;
  Location where;
};

class Lookup {
 public:
  Lookup(Plan& plan, const Definitions& defs, std::vector<Dim>& dims)
      : plan_(plan), defs_(defs), dims_(dims) {}

  const ParamSpec* operator()(const std::string& key, const Value& dist, Diagnostics& diag) {
    const std::vector<std::string> seg = split_key(key);
    Dim d;
    d.where = dist.key_where();
    if (seg.size() < 2) return unknown(key, dist, diag, "");
    if (seg[0] == "materials" || seg[0] == "particles") {
      if (seg.size() != 3 || seg[2] == "material" || seg[2] == "like")
        return unknown(key, dist, diag,
                       fmt::format(": a definition's field is {}.<name>.<field> (a number or "
                                   "quantity)",
                                   seg[0]));
      const auto written = seg[0] == "materials" ? defs_.material_field(seg[1], seg[2])
                                                 : defs_.particle_field(seg[1], seg[2]);
      if (!written)
        return unknown(
            key, dist, diag,
            fmt::format(": {} '{}' has no field '{}' defined (the design takes its "
                        "unit from the value defined)",
                        seg[0] == "materials" ? "material" : "particle", seg[1], seg[2]));
      d.kind = Dim::Definition;
      d.definition = key;
      d.spec = infer_field_spec(plan_, key, *written, diag, "sample.params", false);
      return keep(d);
    }
    auto node = std::find_if(plan_.nodes.begin(), plan_.nodes.end(),
                             [&](const PlanNode& n) { return n.name() == seg[0]; });
    if (node == plan_.nodes.end()) {
      std::vector<std::string> names = {"materials", "particles"};
      for (const auto& n : plan_.nodes) names.push_back(n.name());
      return unknown(key, dist, diag,
                     fmt::format(": no node '{}'{}; a key is <node>.<parameter>, "
                                 "materials.<key>.<field> or particles.<name>.<field>",
                                 seg[0], did_you_mean(seg[0], names)));
    }
    if (!node->ref.component) return nullptr;  // its plugin is unknown: already reported
    d.node = static_cast<std::size_t>(node - plan_.nodes.begin());
    d.param = seg[1];
    const auto& params = node->ref.component->params;
    auto spec = std::find_if(params.begin(), params.end(),
                             [&](const ParamSpec& s) { return s.name == seg[1]; });
    if (spec == params.end()) {
      if (seg[1] == "seed" && seg.size() == 2) {
        d.kind = Dim::Seed;
        d.spec = &seed_spec();
        return keep(d);
      }
      std::vector<std::string> names;
      for (const auto& s : params) names.push_back(s.name);
      return unknown(key, dist, diag,
                     fmt::format(": {} has no parameter '{}'{}", node->decl.plugin, seg[1],
                                 did_you_mean(seg[1], names)));
    }
    if (seg.size() == 2) {
      d.spec = &*spec;
      return keep(d);
    }
    d.kind = Dim::Path;
    d.path.assign(seg.begin() + 2, seg.end());
    const auto written =
        spec->type == ParamType::Tree ? written_at(*node, *spec, d.path) : std::nullopt;
    if (!written)
      return unknown(key, dist, diag,
                     fmt::format(": node '{}' gives no value at '{}' of its parameter '{}' (the "
                                 "design replaces a value written there, and takes its unit "
                                 "from it)",
                                 seg[0], fmt::join(d.path, "."), seg[1]));
    d.spec = infer_field_spec(plan_, key, *written, diag, "sample.params", false);
    return keep(d);
  }

 private:
  const ParamSpec* keep(Dim& d) {
    if (!d.spec) return nullptr;
    dims_.push_back(d);
    return d.spec;
  }
  const ParamSpec* unknown(const std::string& key, const Value& dist, Diagnostics& diag,
                           const std::string& why) {
    diag.error(dist.key_where(), fmt::format("sample.params: cannot sample '{}'{}", key, why));
    return nullptr;
  }

  Plan& plan_;
  const Definitions& defs_;
  std::vector<Dim>& dims_;
};

// The parameters a node is given at design point p.
Value::Map node_params_at(const PlanNode& node, std::size_t v, const std::vector<Dim>& dims,
                          const std::vector<Value>& point, Diagnostics& diag) {
  Value::Map given = node.decl.params;
  for (std::size_t k = 0; k < dims.size(); ++k) {
    const Dim& d = dims[k];
    if (d.node != v || d.kind == Dim::Seed) continue;
    auto it = std::find_if(given.begin(), given.end(),
                           [&](const auto& kv) { return kv.first == d.param; });
    if (d.kind == Dim::Param) {
      if (it != given.end())
        diag.error(d.where, fmt::format("'{}' is given in both the node's params and the "
                                        "workflow's sample design",
                                        d.param));
      else
        given.emplace_back(d.param, point[k]);
      continue;
    }
    if (it == given.end()) {  // a default structure: write it out to change one field
      const auto& params = node.ref.component->params;
      auto spec = std::find_if(params.begin(), params.end(),
                               [&](const ParamSpec& s) { return s.name == d.param; });
      it = given.emplace(given.end(), d.param, spec->default_value.value_or(Value()));
    }
    it->second = replaced(it->second, d.path, 0, as_written(*d.spec, point[k]));
  }
  return given;
}

}  // namespace

void apply_workflow_design(Plan& plan, const Definitions& defs, Diagnostics& diag) {
  const Value& sample = plan.workflow.sample;
  if (sample.is_null()) return;
  std::vector<Dim> dims;
  const std::size_t errors = diag.errors.size();
  SampleDesign s = draw_design(sample, Lookup(plan, defs, dims),
                               derive_seed(plan.workflow.seed, "sample:", 0), diag);
  if (diag.errors.size() != errors || s.points.empty()) return;
  const std::size_t n_points = s.points.size();
  bool any_definition = false;
  for (const auto& d : dims) any_definition |= d.kind == Dim::Definition;

  for (std::size_t v = 0; v < plan.nodes.size(); ++v) {
    PlanNode& node = plan.nodes[v];
    if (!node.ref.component) continue;
    const Component& c = *node.ref.component;
    const bool owns =
        std::any_of(dims.begin(), dims.end(), [&](const Dim& d) { return d.node == v; });
    const bool binds = std::any_of(c.params.begin(), c.params.end(), [](const ParamSpec& p) {
      return !p.binding.empty() || !p.item_bindings.empty();
    });
    if (!owns && !(any_definition && binds)) continue;
    std::vector<Params> instances;
    std::vector<std::int64_t> seeds;
    Diagnostics local;
    for (std::size_t p = 0; p < n_points; ++p) {
      std::map<std::string, Value, std::less<>> overrides;
      for (std::size_t k = 0; k < dims.size(); ++k)
        if (dims[k].kind == Dim::Definition)
          overrides.emplace(dims[k].definition, as_written(*dims[k].spec, s.points[p][k]));
        else if (dims[k].kind == Dim::Seed && dims[k].node == v)
          seeds.push_back(s.points[p][k].as_int());
      defs.set_overrides(&overrides);
      instances.push_back(resolve_params(c, node_params_at(node, v, dims, s.points[p], local),
                                         node.decl.where, local, &defs));
      defs.set_overrides(nullptr);
      if (!local.ok()) break;  // one point's errors say it; the others would repeat them
    }
    for (auto& e : local.errors)
      if (std::none_of(diag.errors.begin(), diag.errors.end(),
                       [&](const InputError& d) { return d.formatted() == e.formatted(); }))
        diag.errors.push_back(e);
    if (!local.ok()) continue;
    if (!owns && std::all_of(instances.begin(), instances.end(), [&](const Params& q) {
          return q.canonical() == instances.front().canonical();
        }))
      continue;  // it binds definitions, but none the design samples
    if (!node.decl.sweep.empty() || !node.decl.sample.is_null()) {
      diag.error(
          node.decl.where,
          fmt::format("node '{}' is in the workflow's sample design (it {}) and has its "
                      "own {}: a node in the design runs over the design's points",
                      node.name(), owns ? "owns some of its keys" : "reads a sampled definition",
                      node.decl.sweep.empty() ? "sample" : "sweep"));
      continue;
    }
    node.in_design = true;
    node.instances = std::move(instances);
    node.instance_seed = std::move(seeds);
    node.sweep_names = s.names;
    node.sweep_specs = s.specs;
    node.sweep_point = s.points;
    node.own_sweep = 0;
  }
}

void mark_repeated_instances(Plan& plan) {
  for (std::size_t v : plan.order) {
    PlanNode& node = plan.nodes[v];
    if (node.sweep_axes != std::vector<std::size_t>{kDesignAxis} || node.instances.empty())
      continue;
    const bool sampled_seed = !node.instance_seed.empty();
    std::unordered_map<std::string, std::size_t> first;
    node.same_as.resize(node.instances.size());
    for (std::size_t i = 0; i < node.instances.size(); ++i) {
      std::string sig = node.instances[i].canonical();
      if (sampled_seed) sig += fmt::format("|seed={}", node.instance_seed[i]);
      for (const auto& in : node.inputs) {
        if (!in.stride) continue;
        const PlanNode& src = plan.nodes[in.source];
        const std::size_t j = i / in.stride;
        sig += fmt::format("|{}={}", in.port, src.same_as.empty() ? j : src.same_as[j]);
      }
      node.same_as[i] = first.emplace(std::move(sig), i).first->second;
    }
    if (!sampled_seed)  // equal inputs, equal noise: seeded by the point it repeats
      for (std::size_t i = 0; i < node.instances.size(); ++i)
        node.instance_seed.push_back(static_cast<std::int64_t>(node.same_as[i]));
  }
}

}  // namespace maic
