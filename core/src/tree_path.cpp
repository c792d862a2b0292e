#include "tree_path.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "maic/units.hpp"

namespace maic {

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = key.find('.', start);
    out.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) return out;
    start = dot + 1;
  }
}

// The position of a structure's entry `seg`: a mapping's key, or the item of a list of mappings
// whose `name` is seg (or its index).
namespace {

std::optional<std::size_t> child_index(const Value& v, const std::string& seg) {
  if (v.is_map()) {
    const auto& m = v.as_map();
    for (std::size_t i = 0; i < m.size(); ++i)
      if (m[i].first == seg) return i;
    return std::nullopt;
  }
  if (!v.is_list()) return std::nullopt;
  const auto& list = v.as_list();
  for (std::size_t i = 0; i < list.size(); ++i)
    if (const Value* name = list[i].is_map() ? list[i].find("name") : nullptr;
        name && name->is_string() && name->as_string() == seg)
      return i;
  // An index (at most 9 digits: a longer one names no list item and would overflow stoul).
  if (!seg.empty() && seg.size() <= 9 && std::all_of(seg.begin(), seg.end(), ::isdigit) &&
      std::stoul(seg) < list.size())
    return std::stoul(seg);
  return std::nullopt;
}

}  // namespace

const Value* child(const Value& v, const std::string& seg) {
  const auto i = child_index(v, seg);
  if (!i) return nullptr;
  return v.is_map() ? &v.as_map()[*i].second : &v.as_list()[*i];
}

// `v` with the entry at path[i..] replaced by `leaf` (written where the old one was).
Value replaced(const Value& v, const std::vector<std::string>& path, std::size_t i,
               const Value& leaf) {
  if (i == path.size()) {
    if (leaf.is_string()) return Value(leaf.as_string(), v.where());
    if (leaf.kind() == Value::Kind::Int) return Value(leaf.as_int(), v.where());
    return Value(leaf.as_real(), v.where());
  }
  const auto k = child_index(v, path[i]);
  if (!k) return v;
  Value out;
  if (v.is_map()) {
    Value::Map m = v.as_map();
    m[*k].second = replaced(m[*k].second, path, i + 1, leaf);
    out = Value(std::move(m), v.where());
  } else {
    Value::List l = v.as_list();
    l[*k] = replaced(l[*k], path, i + 1, leaf);
    out = Value(std::move(l), v.where());
  }
  out.set_key_where(v.key_where());
  return out;
}

// A sampled or swept field has no declaration: its dimension is that of the value written for it
// (it must be written), its range non-negative when that value is (physical magnitudes; a
// component checks its own ranges when it reads the value).
const ParamSpec* infer_field_spec(Plan& plan, const std::string& key, const Value& written,
                                  Diagnostics& diag, const std::string& context, bool integers) {
  if (integers && written.kind() == Value::Kind::Int) {
    ParamSpec spec = Param::integer(key, "a field a sweep sets");
    if (written.as_int() >= 0) spec.non_negative();
    plan.design_specs->push_back(std::move(spec));
    return &plan.design_specs->back();
  }
  Quantity q;
  try {
    if (written.is_number())
      q = Quantity{written.as_real(), dim::none};
    else if (written.is_string())
      q = parse_quantity(written.as_string());
    else
      throw UnitError("not a number");
  } catch (const std::exception&) {
    diag.error(
        written.where(),
        fmt::format("{}.{}: only numbers and quantities can be {}; the value written "
                    "here is {}",
                    context, key, context == "sweep" ? "swept" : "sampled", written.brief()));
    return nullptr;
  }
  ParamSpec spec = Param::real(key, q.dimension, "a field the design samples or a sweep sets");
  if (q.value >= 0) spec.non_negative();
  plan.design_specs->push_back(std::move(spec));
  return &plan.design_specs->back();
}

// The written value of a node parameter's field at `path` (the node's params, else the
// parameter's default).
std::optional<Value> written_at(const PlanNode& node, const ParamSpec& spec,
                                const std::vector<std::string>& path) {
  const Value* at = spec.default_value ? &*spec.default_value : nullptr;
  for (const auto& [k, given] : node.decl.params)
    if (k == spec.name) at = &given;
  for (const auto& seg : path)
    if (!at || !(at = child(*at, seg))) return std::nullopt;
  return *at;
}

// How a structure's field or a definition carries a drawn SI value: as the number for a
// dimensionless one, as "<value> <SI unit>" otherwise (components parse quantities).
Value as_written(const ParamSpec& spec, const Value& v) {
  if (spec.type == ParamType::Integer) return Value(v.as_int());
  if (spec.dimension.dimensionless()) return Value(v.as_real());
  return Value(fmt::format("{:.17g} {}", v.as_real(), spec.dimension.si_unit()));
}

}  // namespace maic
