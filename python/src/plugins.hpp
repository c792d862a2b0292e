// maic.plugins(): the libraries and components that `maic plugins` lists, as Python data.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace maic::python {

// [{"name", "version", "path", "components": [{"name", "version", "doc", "params", "inputs",
// "outputs"}]}], one per library, by name. Files the loader rejected are warnings on stderr, as
// `maic plugins` prints them.
pybind11::list plugins(const std::vector<std::string>& plugin_path);

}  // namespace maic::python
