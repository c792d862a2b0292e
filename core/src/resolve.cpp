#include "resolve.hpp"

#include "design.hpp"

#include "hash.hpp"
#include "sampling.hpp"
#include "structure.hpp"
#include "tree_path.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "graph.hpp"
#include "maic/suggest.hpp"

namespace maic {

static std::string spec_summary(const ParamSpec& s) {
  switch (s.type) {
    case ParamType::Real:
      return s.dimension.describe();
    case ParamType::Choice:
      return fmt::format("one of {}", fmt::join(s.choices, ", "));
    default:
      return std::string(param_type_name(s.type));
  }
}

Value resolve_param(const ParamSpec& spec, const Value& raw) {
  const Location& at = raw.where();
  auto fail = [&](const std::string& why) { return InputError(at, spec.name + ": " + why); };
  auto check_range = [&](double x, const std::string& shown) {
    bool low = spec.min_exclusive ? !(x > spec.min) : !(x >= spec.min);
    bool high = spec.max_exclusive ? !(x < spec.max) : !(x <= spec.max);
    if (std::isnan(x) || low || high) {
      std::string unit = spec.type == ParamType::Real ? " " + spec.dimension.si_unit() : "";
      if (unit == " 1") unit.clear();
      throw fail(
          fmt::format("{} is outside the allowed range {}{}", shown, spec.range_text(), unit));
    }
  };
  switch (spec.type) {
    case ParamType::Real: {
      if (!raw.is_number() && !raw.is_string())
        throw fail(
            fmt::format("expected {}, got {}", spec.dimension.describe(), kind_name(raw.kind())));
      double x = 0;
      try {
        x = raw.as_si(spec.dimension);
      } catch (const InputError& e) {
        throw fail(e.message);
      }
      std::string shown = raw.is_string() ? fmt::format("'{}' (= {:g} {})", raw.as_string(), x,
                                                        spec.dimension.si_unit())
                                          : fmt::format("{:g}", x);
      check_range(x, shown);
      return Value(x, at);
    }
    case ParamType::Integer: {
      if (raw.kind() != Value::Kind::Int)
        throw fail(fmt::format("expected an integer, got '{}'", raw.brief()));
      check_range(static_cast<double>(raw.as_int()), std::to_string(raw.as_int()));
      return raw;
    }
    case ParamType::Boolean:
      if (raw.kind() != Value::Kind::Bool)
        throw fail(fmt::format("expected true or false, got '{}'", raw.brief()));
      return raw;
    case ParamType::String:
      if (raw.is_string()) return raw;
      if (raw.is_number() || raw.kind() == Value::Kind::Bool) return Value(raw.brief(), at);
      throw fail(fmt::format("expected a string, got {}", kind_name(raw.kind())));
    case ParamType::Choice: {
      if (raw.is_string() && std::find(spec.choices.begin(), spec.choices.end(), raw.as_string()) !=
                                 spec.choices.end())
        return raw;
      throw fail(fmt::format("'{}' is not one of {}{}", raw.brief(), fmt::join(spec.choices, ", "),
                             raw.is_string() ? did_you_mean(raw.as_string(), spec.choices) : ""));
    }
    case ParamType::Tree:
      return raw;
  }
  return raw;
}

// A real's value in messages: "'100 nm' (= 1e-07 m)", or the plain text of anything else.
static std::string shown(const ParamSpec& spec, const Value& raw, const Value& resolved) {
  if (spec.type != ParamType::Real) return fmt::format("'{}'", raw.brief());
  const std::string unit = spec.dimension.si_unit() == "1" ? "" : " " + spec.dimension.si_unit();
  if (raw.is_string()) return fmt::format("'{}' (= {:g}{})", raw.brief(), resolved.as_real(), unit);
  return fmt::format("{:g}{}", resolved.as_real(), unit);
}

// The definition's value as this parameter takes it: a real scaled by the binding's factor (a
// diameter bound to a radius), then checked like a value of the node, at the definition.
static Value from_definition(const ParamSpec& spec, const Bound& def) {
  try {
    if (spec.type == ParamType::Real && spec.binding_factor != 1.0)
      return resolve_param(
          spec, Value(spec.binding_factor * def.value.as_si(spec.dimension), def.value.where()));
    return resolve_param(spec, def.value);
  } catch (const InputError& e) {
    throw InputError(e.where,
                     fmt::format("{} (the workflow's {}, bound to {}'s parameter)", e.message,
                                 def.origin.substr(0, def.origin.find(" at ")), spec.name));
  }
}

static bool agrees(const ParamSpec& spec, const Value& mine, const Value& theirs,
                   const Value& mine_raw, const Value& theirs_raw) {
  if (spec.type == ParamType::Real) {
    const double a = mine.as_real(), b = theirs.as_real();
    return a == b || std::fabs(a - b) <= 1e-9 * std::max(std::fabs(a), std::fabs(b));
  }
  if (spec.type == ParamType::Tree) return same_value(mine_raw, theirs_raw);
  return mine.canonical() == theirs.canonical();
}

// The items of a list-of-mappings parameter named like a defined particle, completed from the
// definition (ParamSpec::binds_items) and checked against it.
static Value bind_items(const ParamSpec& spec, const Value& tree, const Definitions& defs) {
  if (!tree.is_list()) return tree;
  Value::List items = tree.as_list();
  for (std::size_t k = 0; k < items.size(); ++k) {
    Value& item = items[k];
    const Value* key = item.is_map() ? item.find(spec.item_key) : nullptr;
    if (!key || !key->is_string() || !defs.defines_particle(key->as_string())) continue;
    Value::Map fields = item.as_map();
    for (const ItemBinding& b : spec.item_bindings) {
      const auto def = defs.find(key->as_string() + "." + b.path);
      if (!def) continue;
      const std::string label = fmt::format("{}[{}].{}", spec.name, k, b.field);
      const double want = [&] {
        try {
          return def->value.as_si(b.dimension);
        } catch (const InputError& e) {
          throw InputError(e.where, fmt::format("{}, bound to {}", e.message, label));
        }
      }();
      const Value* mine = item.find(b.field);
      if (!mine) {
        fields.emplace_back(b.field, def->value);
        continue;
      }
      double have = 0;
      try {
        have = mine->as_si(b.dimension);
      } catch (const InputError& e) {
        throw InputError(e.where, label + ": " + e.message);
      }
      if (have != want &&
          !(std::fabs(have - want) <= 1e-9 * std::max(std::fabs(have), std::fabs(want))))
        throw InputError(
            mine->where(),
            fmt::format("{}: '{}' (= {:g} {}) contradicts the workflow's {} = '{}' (= {:g} {}); "
                        "give it in one place: leave it out here, or change the definition",
                        label, mine->brief(), have, b.dimension.si_unit(), def->origin,
                        def->value.brief(), want, b.dimension.si_unit()));
    }
    Value filled(std::move(fields), item.where());
    item = std::move(filled);
  }
  Value out(std::move(items), tree.where());
  out.set_key_where(tree.key_where());
  return out;
}

Params resolve_params(const Component& c, const Value::Map& given, const Location& node_where,
                      Diagnostics& diag, const Definitions* defs) {
  Params out;
  std::vector<std::string> names;
  for (const auto& s : c.params) names.push_back(s.name);
  for (const auto& [k, v] : given) {
    if (std::find(names.begin(), names.end(), k) == names.end())
      diag.error(v.key_where(),
                 fmt::format("unknown parameter '{}' for {}{}", k, c.name, did_you_mean(k, names)));
  }
  for (const auto& spec : c.params) {
    auto it = std::find_if(given.begin(), given.end(),
                           [&](const auto& kv) { return kv.first == spec.name; });
    try {
      std::optional<Bound> def;
      if (defs && !spec.binding.empty()) def = defs->find(spec.binding);
      if (def) {
        const Value theirs = from_definition(spec, *def);
        if (it == given.end()) {
          out.set(spec.name, theirs, true, def->origin);
        } else {
          const Value mine = resolve_param(spec, it->second);
          if (!agrees(spec, mine, theirs, it->second, def->value))
            throw InputError(
                it->second.where(),
                fmt::format("{}: {} contradicts the workflow's {} = {}; give it in one place: "
                            "leave it out of the node, or change the definition",
                            spec.name, shown(spec, it->second, mine), def->origin,
                            spec.binding_factor != 1.0
                                ? fmt::format("'{}' x {:g} = {:g} {}", def->value.brief(),
                                              spec.binding_factor, theirs.as_real(),
                                              spec.dimension.si_unit())
                                : shown(spec, def->value, theirs)));
          // Agreeing, the definition's value stands: a restatement in other units may round
          // differently, and the cache key must not depend on where the value was written.
          out.set(spec.name, theirs, true, def->origin);
        }
      } else if (it != given.end()) {
        out.set(spec.name, resolve_param(spec, it->second), true);
      } else if (spec.default_value) {
        out.set(spec.name, resolve_param(spec, *spec.default_value), false);
      } else if (!spec.is_optional) {
        diag.error(node_where,
                   fmt::format("missing required parameter '{}' ({}) for {}: {}{}", spec.name,
                               spec_summary(spec), c.name, spec.doc,
                               spec.binding.empty()
                                   ? ""
                                   : fmt::format("; give it in the node's params, or define it "
                                                 "once for the workflow in its particles: "
                                                 "section ({})",
                                                 spec.binding)));
      }
      if (defs && !spec.item_bindings.empty() && out.has(spec.name) && defs->has_particles())
        out.set(spec.name, bind_items(spec, out.value(spec.name), *defs), out.given(spec.name),
                out.origin(spec.name));
    } catch (const InputError& e) {
      diag.errors.push_back(e);
    }
  }
  // Declared structures after every parameter is resolved: a field may be required only under
  // another parameter's word (ParamSpec::required_when).
  for (const auto& spec : c.params)
    if (diag.ok() && spec.type == ParamType::Tree && spec.shape != Shape::Any &&
        out.has(spec.name)) {
      try {
        check_structure(spec, out.value(spec.name), out);
      } catch (const InputError& e) {
        diag.errors.push_back(e);
      }
    }
  if (diag.ok() && c.validate) {
    try {
      c.validate(out);
    } catch (const InputError& e) {
      diag.errors.push_back(e.where.known() ? e : InputError(node_where, e.message));
    } catch (const std::exception& e) {
      diag.error(node_where, fmt::format("{}: {}", c.name, e.what()));
    }
  }
  return out;
}

ColumnType sweep_column_type(const ParamSpec& spec) {
  switch (spec.type) {
    case ParamType::Real:
      return ColumnType::Float64;
    case ParamType::Integer:
    case ParamType::Boolean:
      return ColumnType::Int64;
    default:
      return ColumnType::String;
  }
}

const PortSpec* PlanNode::output(std::string_view port) const {
  for (const auto& p : outputs)
    if (p.name == port) return &p;
  return nullptr;
}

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
static void check_foreach(Plan& plan, std::size_t v,
                          const std::map<std::string, std::size_t>& by_name, Diagnostics& diag) {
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
static void expand_foreach(Plan& plan, std::size_t v, Diagnostics& diag) {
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
static std::vector<PortSpec> effective_outputs(const PlanNode& node, const Component& c) {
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

static void wire_inputs(Plan& plan, std::size_t idx,
                        const std::map<std::string, std::size_t>& by_name, Diagnostics& diag) {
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
    auto src_it = by_name.find(in.source_node);
    if (src_it == by_name.end()) {
      // Every node's name, for the suggestion: built only here, as building it for every node
      // made checking a workflow quadratic in its size.
      std::vector<std::string> node_names;
      for (const auto& n : plan.nodes) node_names.push_back(n.name());
      diag.error(in.where, fmt::format("input '{}' refers to missing node '{}'{}", in.port,
                                       in.source_node, did_you_mean(in.source_node, node_names)));
      continue;
    }
    const PlanNode& src = plan.nodes[src_it->second];
    if (!src.ref.component) continue;  // its plugin is unknown: already reported
    // Taken per instance, an output is what the component gives, not the joined table.
    const bool per_instance = takes_per_instance(node, src);
    const PortSpec* out = src.output(in.source_port);
    if (out && per_instance)
      out = &*std::find_if(src.ref.component->outputs.begin(), src.ref.component->outputs.end(),
                           [&](const PortSpec& p) { return p.name == in.source_port; });
    if (!out) {
      std::vector<std::string> outs;
      for (const auto& p : src.outputs) outs.push_back(p.name);
      diag.error(in.where, fmt::format("node '{}' ({}) has no output port '{}'{}; its outputs: {}",
                                       src.name(), src.decl.plugin, in.source_port,
                                       did_you_mean(in.source_port, outs), fmt::join(outs, ", ")));
      continue;
    }
    const PortSpec& want = *spec_it;
    std::string ends =
        fmt::format("'{}.{}' gives {}, but '{}.{}' ({}) expects {}", src.name(), out->name,
                    port_type_text(*out), node.name(), want.name, c.name, port_type_text(want));
    if (out->kind != want.kind) {
      diag.error(in.where, "port type mismatch: " + ends);
      continue;
    }
    if (want.kind == PortKind::Scalar && out->dimension != want.dimension) {
      diag.error(in.where,
                 fmt::format("port type mismatch: '{}.{}' gives {}, but '{}.{}' expects {}",
                             src.name(), out->name, out->dimension.describe(), node.name(),
                             want.name, want.dimension.describe()));
      continue;
    }
    if (want.kind == PortKind::Table) {
      auto why = schema_mismatch(out->schema, want.schema);
      if (!why.empty()) {
        diag.error(in.where, fmt::format("schema mismatch: {}: {}", ends, fmt::join(why, "; ")));
        continue;
      }
    }
    node.inputs.push_back(
        PlanInput{in.port, src_it->second, in.source_port,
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

Plan build_plan(Workflow wf, Registry& registry, Diagnostics& diag) {
  Plan plan;
  plan.workflow = std::move(wf);
  std::map<std::string, std::size_t> by_name;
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
          if (p.find("/" + lib + ".so") != std::string::npos) extra += "; " + p;
        diag.error(decl.plugin_where,
                   fmt::format("unknown plugin '{}'{}{}{}", decl.plugin,
                               did_you_mean(decl.plugin, registry.component_names()), extra,
                               registry.search_hint()));
      }
    }
    plan.nodes.push_back(std::move(node));
  }
  // The definitions, with the record files of the libraries the workflow uses (in library name
  // order, each file once).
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
  const Definitions defs(plan.workflow, files, diag);
  std::set<std::string> bound_fields;
  for (auto& node : plan.nodes) {
    if (!node.ref.component) continue;
    const Component& c = *node.ref.component;
    for (const auto& spec : c.params) {
      if (const auto dot = spec.binding.find('.'); dot != std::string::npos)
        bound_fields.insert(
            spec.binding.substr(dot + 1, spec.binding.find('.', dot + 1) - dot - 1));
      for (const auto& b : spec.item_bindings)
        bound_fields.insert(b.path.substr(0, b.path.find('.')));
    }
    expand_sweep(plan, node, c, diag);
    if (!node.decl.sample.is_null()) expand_sample(node, c, plan.workflow.seed, diag);
    std::size_t count = node.sweep_point.empty() ? 1 : node.sweep_point.size();
    for (std::size_t i = 0; i < count; ++i) {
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
          it = given.emplace(given.end(), seg[0],
                             find_spec(c, seg[0])->default_value.value_or(Value()));
        it->second =
            replaced(it->second, path, 0, as_written(*node.sweep_specs[a], node.sweep_point[i][a]));
      }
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

  apply_workflow_design(plan, defs, diag);

  // Which particle fields are read is known only when every node's component is.
  if (std::all_of(plan.nodes.begin(), plan.nodes.end(),
                  [](const PlanNode& n) { return n.ref.component != nullptr; }))
    defs.check_use(bound_fields, diag);

  // The graph as written: wires to bad ports count too, so that a cycle through them is found.
  std::vector<Edge> edges;
  for (const auto& decl : plan.workflow.nodes)
    for (const auto& in : decl.inputs)
      if (auto it = by_name.find(in.source_node); it != by_name.end())
        edges.emplace_back(it->second, by_name[decl.name]);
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
  for (std::size_t i = 0; i < plan.nodes.size(); ++i) check_foreach(plan, i, by_name, diag);
  // Upstream first, so that a foreach node's own structure is known when it is followed.
  for (std::size_t v : plan.order)
    if (plan.nodes[v].ref.component) expand_foreach(plan, v, diag);
  for (auto& node : plan.nodes)
    if (node.ref.component) node.outputs = effective_outputs(node, *node.ref.component);
  for (std::size_t i = 0; i < plan.nodes.size(); ++i)
    if (plan.nodes[i].ref.component) wire_inputs(plan, i, by_name, diag);
  if (diag.ok()) mark_repeated_instances(plan);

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
