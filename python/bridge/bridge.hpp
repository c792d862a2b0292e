// The bridge between the core and components written in Python (docs/writing-plugins.md,
// "Components in Python"): a shared object the core loads when a plugin folder holds a module
// <library>.py. It embeds the interpreter (pybind11), imports the module and turns its
// COMPONENTS into a maic::Library. Loaded by the core's registry through the C entry point
// maic_python_library (registry.cpp), never linked by it.
#pragma once

#include <pybind11/embed.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>

#include "maic/plugin.hpp"

namespace py = pybind11;

namespace maic::python {

// One COMPONENTS entry of the module in `file` as a component of `library`; throws maic::Error
// naming the file, the component and the field at fault. Call with the GIL held.
Component declare(const py::dict& d, const std::string& library, const std::string& file);
// The component's run: parameters and inputs to Python, its outputs back, under the GIL.
std::function<void(RunContext&)> make_run(py::function fn, const Component& c);
// A Python exception as text: its type, message and traceback.
std::string describe_python_error(const py::error_already_set& e);
std::string read_text(const std::string& file);

}  // namespace maic::python
