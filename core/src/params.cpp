#include "maic/params.hpp"

#include <fmt/format.h>

#include <cmath>

namespace maic {

std::string_view param_type_name(ParamType t) {
  switch (t) {
    case ParamType::Real:
      return "real";
    case ParamType::Integer:
      return "integer";
    case ParamType::Boolean:
      return "boolean";
    case ParamType::String:
      return "string";
    case ParamType::Choice:
      return "choice";
    case ParamType::Tree:
      return "structure";
  }
  return "?";
}

bool ParamSpec::has_range() const {
  return std::isfinite(min) || std::isfinite(max);
}

static std::string bound(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:g}", v);
}

std::string ParamSpec::range_text() const {
  return fmt::format("{}{}, {}{}", min_exclusive || std::isinf(min) ? "(" : "[", bound(min),
                     bound(max), max_exclusive || std::isinf(max) ? ")" : "]");
}

namespace Param {
static ParamSpec make(std::string name, ParamType t, std::string doc) {
  ParamSpec p;
  p.name = std::move(name);
  p.type = t;
  p.doc = std::move(doc);
  return p;
}
ParamSpec real(std::string name, Dimension d, std::string doc) {
  ParamSpec p = make(std::move(name), ParamType::Real, std::move(doc));
  p.dimension = d;
  return p;
}
ParamSpec real(std::string name, QuantityKind q, std::string doc) {
  ParamSpec p = real(std::move(name), q.dimension, std::move(doc));
  p.quantity_name = q.name;
  p.quantity_unit = q.unit;
  return p;
}
ParamSpec integer(std::string name, std::string doc) {
  return make(std::move(name), ParamType::Integer, std::move(doc));
}
ParamSpec boolean(std::string name, std::string doc) {
  return make(std::move(name), ParamType::Boolean, std::move(doc));
}
ParamSpec string(std::string name, std::string doc) {
  return make(std::move(name), ParamType::String, std::move(doc));
}
ParamSpec choice(std::string name, std::vector<std::string> choices, std::string doc) {
  ParamSpec p = make(std::move(name), ParamType::Choice, std::move(doc));
  p.choices = std::move(choices);
  return p;
}
ParamSpec tree(std::string name, std::string doc) {
  return make(std::move(name), ParamType::Tree, std::move(doc));
}
static ParamSpec structure(std::string name, Shape shape, std::string doc) {
  ParamSpec p = make(std::move(name), ParamType::Tree, std::move(doc));
  p.shape = shape;
  return p;
}
ParamSpec record(std::string name, std::vector<ParamSpec> fields, std::string doc) {
  ParamSpec p = structure(std::move(name), Shape::Record, std::move(doc));
  p.fields = std::move(fields);
  return p;
}
ParamSpec list(std::string name, ParamSpec item, std::string doc) {
  ParamSpec p = structure(std::move(name), Shape::List, std::move(doc));
  p.item.push_back(std::move(item));
  return p;
}
ParamSpec map(std::string name, ParamSpec item, std::string doc) {
  ParamSpec p = structure(std::move(name), Shape::Map, std::move(doc));
  p.item.push_back(std::move(item));
  return p;
}
ParamSpec vector3(std::string name, Dimension d, std::string doc) {
  ParamSpec p = list(std::move(name), real("", d, ""), std::move(doc));
  p.length = 3;
  return p;
}
ParamSpec vector3(std::string name, QuantityKind q, std::string doc) {
  ParamSpec p = list(std::move(name), real("", q, ""), std::move(doc));
  p.length = 3;
  return p;
}
ParamSpec fields(std::vector<ParamSpec> fields) {
  return record("", std::move(fields), "");
}
std::vector<ParamSpec> section(const std::string& group, std::vector<ParamSpec> specs) {
  for (ParamSpec& s : specs) s.group = group;
  return specs;
}
}  // namespace Param

const Value& Params::value(std::string_view name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw Error(fmt::format("no parameter '{}'", name));
  return it->second;
}

double Params::real(std::string_view name) const {
  return value(name).as_real();
}
std::int64_t Params::integer(std::string_view name) const {
  return value(name).as_int();
}
bool Params::boolean(std::string_view name) const {
  return value(name).as_bool();
}
const std::string& Params::string(std::string_view name) const {
  return value(name).as_string();
}
bool Params::has(std::string_view name) const {
  return values_.find(name) != values_.end();
}
bool Params::given(std::string_view name) const {
  auto it = given_.find(name);
  return it != given_.end() && it->second;
}

const std::string& Params::origin(std::string_view name) const {
  static const std::string none;
  auto it = origin_.find(name);
  return it == origin_.end() ? none : it->second;
}

void Params::set(std::string name, Value v, bool given, std::string origin) {
  given_[name] = given;
  if (origin.empty())
    origin_.erase(name);
  else
    origin_[name] = std::move(origin);
  values_.insert_or_assign(std::move(name), std::move(v));
}

std::string Params::canonical() const {
  std::string out = "{";
  for (const auto& [k, v] : values_) out += (out.size() > 1 ? ", " : "") + k + ": " + v.canonical();
  return out + "}";
}

}  // namespace maic
