// Paths into the value of a structure (Tree) parameter: `species.host.friction` names the
// `friction` of the item of `species` whose `name` is host. The workflow's sample design
// (design.hpp) and a node's sweep (node_instances.cpp) replace a value written at such a path; the
// field has no declaration of its own, so its dimension is the one of the value written there.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "resolve.hpp"

namespace maic {

// "a.b.c" -> {"a", "b", "c"}.
std::vector<std::string> split_key(const std::string& key);

// A structure's entry `seg`: a mapping's key, or the item of a list of mappings whose `name` is
// seg (or its index). Null if none.
const Value* child(const Value& v, const std::string& seg);

// `v` with the entry at path[i..] replaced by `leaf` (written where the old one was); `v` itself
// when the path names nothing.
Value replaced(const Value& v, const std::vector<std::string>& path, std::size_t i,
               const Value& leaf);

// The written value of a node parameter's field at `path` (the node's params, else the
// parameter's default).
std::optional<Value> written_at(const PlanNode& node, const ParamSpec& spec,
                                const std::vector<std::string>& path);

// A declaration for the field at `key`, inferred from the value written there: a real of the
// written value's dimension (an integer when `integers` and an integer is written), non-negative
// when that value is. Stored in plan.design_specs; null after an error to `diag`, whose message
// starts with `context` ("sample.params", "sweep").
const ParamSpec* infer_field_spec(Plan& plan, const std::string& key, const Value& written,
                                  Diagnostics& diag, const std::string& context, bool integers);

// How a field carries a resolved SI value: the number for a dimensionless real or an integer,
// "<value> <SI unit>" otherwise (components parse quantities).
Value as_written(const ParamSpec& spec, const Value& v);

}  // namespace maic
