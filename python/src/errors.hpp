// The core's errors as Python exceptions: maic::InputError becomes maic.InputError with the
// file, line, column and message of the place it points at; any other maic::Error becomes
// maic.Error. The classes are Python's (maic/_errors.py), so that they pickle and print as
// Python users expect; this side only fills them in.
#pragma once

#include <pybind11/pybind11.h>

#include <vector>

#include "maic/errors.hpp"

namespace maic::python {

// maic._errors.<name>: Error, InputError or RunError.
pybind11::object error_class(const char* name);

// Raises maic.InputError for the first error, carrying all of them in its `errors` list (a
// workflow's validation reports every error, compiler-style).
[[noreturn]] void raise_input_errors(const std::vector<InputError>& errors);

// Raises `exc`, an instance of an exception class, in Python.
[[noreturn]] void raise(const pybind11::object& exc);

// Translates maic::InputError and maic::Error thrown by any binding.
void register_translators();

}  // namespace maic::python
