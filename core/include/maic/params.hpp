// Parameter declarations (what a component accepts) and resolved parameters (what it gets).
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "maic/units.hpp"
#include "maic/value.hpp"

namespace maic {

enum class ParamType {
  Real,     // a double in SI, of a declared dimension; YAML may give "100 nm"
  Integer,  // an int64
  Boolean,
  String,  // free text, e.g. a path
  Choice,  // one of a declared list of words
  Tree,    // any YAML structure, checked by the component's own validate hook
};
std::string_view param_type_name(ParamType t);

// One parameter. Built with the helpers below, e.g.
//   Param::real("guest_radius", dim::length, "Radius of the guest").positive().def("100 nm")
struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Real;
  Dimension dimension{};               // for Real
  std::optional<Value> default_value;  // absent: the parameter is required, unless optional
  // No default and may be omitted: the component then finds it absent (Params::given false,
  // Params::has false) and takes the value from elsewhere, typically an input's metadata.
  bool is_optional = false;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::vector<std::string> choices;  // for Choice
  std::string doc;

  ParamSpec& def(Value v) {
    default_value = std::move(v);
    return *this;
  }
  ParamSpec& optional() {
    is_optional = true;
    return *this;
  }
  ParamSpec& range(double lo, double hi) {  // closed: [lo, hi]
    min = lo;
    max = hi;
    min_exclusive = max_exclusive = false;
    return *this;
  }
  ParamSpec& at_least(double lo) {
    min = lo;
    min_exclusive = false;
    return *this;
  }
  ParamSpec& above(double lo) {
    min = lo;
    min_exclusive = true;
    return *this;
  }
  ParamSpec& at_most(double hi) {
    max = hi;
    max_exclusive = false;
    return *this;
  }
  ParamSpec& below(double hi) {
    max = hi;
    max_exclusive = true;
    return *this;
  }
  ParamSpec& positive() { return above(0.0); }
  ParamSpec& non_negative() { return at_least(0.0); }

  bool required() const { return !default_value.has_value() && !is_optional; }
  bool has_range() const;
  // "(0, inf)", "[1, 10]": the allowed range in SI for messages and `maic plugins show`.
  std::string range_text() const;
};

namespace Param {
ParamSpec real(std::string name, Dimension d, std::string doc);
ParamSpec integer(std::string name, std::string doc);
ParamSpec boolean(std::string name, std::string doc);
ParamSpec string(std::string name, std::string doc);
ParamSpec choice(std::string name, std::vector<std::string> choices, std::string doc);
ParamSpec tree(std::string name, std::string doc);
}  // namespace Param

// Parameters after validation: every declared parameter is present (given or defaulted),
// numbers are SI, and each value keeps the file location it came from.
class Params {
 public:
  double real(std::string_view name) const;
  std::int64_t integer(std::string_view name) const;
  bool boolean(std::string_view name) const;
  const std::string& string(std::string_view name) const;  // String and Choice
  const Value& value(std::string_view name) const;         // any type; Tree parameters
  bool has(std::string_view name) const;
  // True when the user set it in the workflow (not the default).
  bool given(std::string_view name) const;

  void set(std::string name, Value v, bool given);
  const std::map<std::string, Value, std::less<>>& all() const { return values_; }
  // Deterministic rendering of every value, for the cache key and the provenance.
  std::string canonical() const;

 private:
  std::map<std::string, Value, std::less<>> values_;
  std::map<std::string, bool, std::less<>> given_;
};

}  // namespace maic
