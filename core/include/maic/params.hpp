// Parameter declarations (what a component accepts) and resolved parameters (what it gets).
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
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

// What a structure parameter (ParamType::Tree) holds. Any: any YAML, checked by the component's
// own validate hook. The others are declared field by field (Param::record, Param::list,
// Param::map): the core checks keys, required fields, dimensions and ranges before the
// component's hook runs, with errors at the offending value, and the component reads the value
// in SI through maic::Record (record.hpp). The value itself is kept as written, so declaring a
// structure does not change a cache key.
enum class Shape {
  Any,
  Record,  // a mapping with declared fields (`fields`)
  List,    // a list whose items are all `item[0]`
  Map,     // a mapping from free names to values that are all `item[0]`
};

// For a structure parameter that is a list of mappings (a particle species list): items whose
// `key` field names a particle of the workflow's `particles:` section take `field` from the
// definition at `path` (relative to that particle: "radius", "material.density") when they leave
// it out, and must agree with it (as a quantity of `dimension`) when they give it.
struct ItemBinding {
  std::string field;
  std::string path;
  Dimension dimension{};
};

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
  // A field of the workflow's definitions this parameter is bound to: "<particle>.<field>", or a
  // path through the particle's material record, "host.material.youngs_modulus" (the core
  // resolves material keys through the workflow's `materials:` section and the libraries'
  // record files). When the workflow defines it, the node may leave the parameter out (it takes
  // the definition's value, times binding_factor for a real) or give the same value; a
  // different one is an error at the node's value. Empty: not bound.
  std::string binding;
  double binding_factor = 1.0;
  // Structure parameters only: the list items bound to particles by their `item_key` field.
  std::string item_key;
  std::vector<ItemBinding> item_bindings;
  // Declared structures (Shape): a record's fields; a list's or map's item, one entry (a vector,
  // because a ParamSpec cannot hold a ParamSpec by value); a list's exact length (0: any) and
  // its least number of items.
  Shape shape = Shape::Any;
  std::vector<ParamSpec> fields;
  std::vector<ParamSpec> item;
  std::size_t length = 0;
  std::size_t min_items = 0;
  // A field of a list's record items whose value no two items may share (a species' name).
  bool unique = false;
  // A field required only when the component's parameter `required_when_param` is one of the
  // words `required_when_words` (a species' stiffness under the contact models that take one).
  std::string required_when_param;
  std::vector<std::string> required_when_words;
  // The heading `maic plugins show` lists the parameter under (Param::section); empty: none.
  std::string group;
  // From a QuantityKind (units.hpp): the name and unit help prints, "stiffness [N/m]".
  std::string quantity_name;
  std::string quantity_unit;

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
  // Binds the parameter to a definition path (see `binding`); a real takes factor x the
  // definition's value (a diameter bound to a radius: factor 2).
  ParamSpec& binds(std::string path, double factor = 1.0) {
    binding = std::move(path);
    binding_factor = factor;
    return *this;
  }
  // Binds the items of a list-of-mappings structure to particles by their `key` field.
  ParamSpec& binds_items(std::string key, std::vector<ItemBinding> fields) {
    item_key = std::move(key);
    item_bindings = std::move(fields);
    return *this;
  }
  ParamSpec& unique_in_list() {
    unique = true;
    return *this;
  }
  // Required when the component's choice parameter `param` is one of `words`; else optional.
  ParamSpec& required_when(std::string param, std::vector<std::string> words) {
    is_optional = true;
    required_when_param = std::move(param);
    required_when_words = std::move(words);
    return *this;
  }
  ParamSpec& at_least_items(std::size_t n) {
    min_items = n;
    return *this;
  }
  ParamSpec& positive() { return above(0.0); }
  ParamSpec& non_negative() { return at_least(0.0); }

  bool required() const { return !default_value.has_value() && !is_optional; }
  bool has_range() const;
  // "(0, inf)", "[1, 10]": the allowed range in SI for messages and `maic plugins show`.
  std::string range_text() const;
};

// The words of a choice and the values they stand for, declared once: the declaration takes
// its words, the component reads the value (Params::choice) instead of comparing strings.
template <class E>
class Choices {
 public:
  Choices(std::initializer_list<std::pair<const char*, E>> words) : words_(words) {}
  std::vector<std::string> words() const {
    std::vector<std::string> out;
    for (const auto& w : words_) out.emplace_back(w.first);
    return out;
  }
  // A word the declaration accepted; another is a programming error (the core checked it).
  E of(std::string_view word) const {
    for (const auto& w : words_)
      if (word == w.first) return w.second;
    throw std::logic_error("Choices: '" + std::string(word) + "' is not a declared word");
  }
  std::string_view word(E value) const {
    for (const auto& w : words_)
      if (w.second == value) return w.first;
    throw std::logic_error("Choices: a value without a word");
  }

 private:
  std::vector<std::pair<const char*, E>> words_;
};

namespace Param {
ParamSpec real(std::string name, Dimension d, std::string doc);
// A real whose help names its quantity: stiffness [N/m], frequency [Hz], angle [rad].
ParamSpec real(std::string name, QuantityKind q, std::string doc);
ParamSpec integer(std::string name, std::string doc);
ParamSpec boolean(std::string name, std::string doc);
ParamSpec string(std::string name, std::string doc);
ParamSpec choice(std::string name, std::vector<std::string> choices, std::string doc);
ParamSpec tree(std::string name, std::string doc);
template <class E>
ParamSpec choice(std::string name, const Choices<E>& c, std::string doc) {
  return choice(std::move(name), c.words(), std::move(doc));
}
// Declared structures (Shape). A record: a mapping with these fields (each a ParamSpec with its
// dimension, range, default and doc; a field may itself be a structure).
ParamSpec record(std::string name, std::vector<ParamSpec> fields, std::string doc);
// A list whose every item is `item` (its name is not used); `fields(...)` makes a record item.
ParamSpec list(std::string name, ParamSpec item, std::string doc);
// A mapping from free names ("magnet-host") to values that are all `item`.
ParamSpec map(std::string name, ParamSpec item, std::string doc);
// A list of 3 reals of dimension d, [x, y, z], each in SI or with a unit.
ParamSpec vector3(std::string name, Dimension d, std::string doc);
ParamSpec vector3(std::string name, QuantityKind q, std::string doc);
// A record item of a list or map.
ParamSpec fields(std::vector<ParamSpec> fields);
// The parameters listed under one heading of `maic plugins show`.
std::vector<ParamSpec> section(const std::string& group, std::vector<ParamSpec> specs);
}  // namespace Param

// Parameters after validation: every declared parameter is present (given or defaulted),
// numbers are SI, and each value keeps the file location it came from.
class Params {
 public:
  double real(std::string_view name) const;
  std::int64_t integer(std::string_view name) const;
  bool boolean(std::string_view name) const;
  const std::string& string(std::string_view name) const;  // String and Choice
  template <class E>
  E choice(std::string_view name, const Choices<E>& c) const {
    return c.of(string(name));
  }
  const Value& value(std::string_view name) const;  // any type; Tree parameters
  bool has(std::string_view name) const;
  // True when the user set it in the workflow (not the default): in the node, or through a
  // definition of the workflow's particles or materials it is bound to.
  bool given(std::string_view name) const;
  // Where a value bound to a definition came from ("particles.host.radius at wf.yaml:4:20");
  // empty when the node gave it or it is the default.
  const std::string& origin(std::string_view name) const;

  void set(std::string name, Value v, bool given, std::string origin = {});
  const std::map<std::string, Value, std::less<>>& all() const { return values_; }
  // Deterministic rendering of every value, for the cache key and the provenance.
  std::string canonical() const;

 private:
  std::map<std::string, Value, std::less<>> values_;
  std::map<std::string, bool, std::less<>> given_;
  std::map<std::string, std::string, std::less<>> origin_;
};

}  // namespace maic
