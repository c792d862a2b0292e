// Declared structure parameters (ParamSpec::shape): the checks the core runs on them.
#pragma once

#include <string>
#include <vector>

#include "maic/params.hpp"

namespace maic {

// `value` against its declaration: keys, required fields (`context`, the component's resolved
// parameters, decides the fields required only under another parameter's word), dimensions,
// ranges, list lengths, unique fields. Throws InputError at the offending value, naming its
// path ("species[1].radius"). A Shape::Any structure passes unchecked.
void check_structure(const ParamSpec& spec, const Value& value, const Params& context);

// A declaration's own consistency, at plugin load (registry.cpp): a list or map has one item,
// a record at least one field, no field twice, a field required_when names a choice of `top`
// (the component's parameters) and one of its words. Throws Error naming `path`.
void check_declaration(const ParamSpec& spec, const std::string& path,
                       const std::vector<ParamSpec>& top);

}  // namespace maic
