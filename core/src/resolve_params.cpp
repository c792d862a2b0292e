// Parameter resolution: one value against its declaration (units to SI, type, range, choices),
// and all of a component's parameters from a node's params, its defaults and the workflow's
// definitions (particles:, materials:) they are bound to.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "maic/suggest.hpp"
#include "resolve.hpp"
#include "structure.hpp"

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

}  // namespace maic
