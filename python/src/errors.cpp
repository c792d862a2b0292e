#include "errors.hpp"

#include <filesystem>

namespace py = pybind11;

namespace maic::python {

namespace {

py::object input_error(const InputError& e) {
  return error_class("InputError")(e.message, e.where.file, e.where.line, e.where.column,
                                   py::arg("text") = e.formatted());
}

// Sets the Python error from an exception object, for a translator (which must not throw).
void set_error(const py::object& exc) {
  PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(exc.ptr())), exc.ptr());
}

}  // namespace

py::object error_class(const char* name) {
  return py::module_::import("maic._errors").attr(name);
}

void raise(const py::object& exc) {
  set_error(exc);
  throw py::error_already_set();
}

void raise_input_errors(const std::vector<InputError>& errors) {
  py::list all;
  for (const InputError& e : errors) all.append(input_error(e));
  py::object first = all[0];
  first.attr("errors") = all;
  raise(first);
}

void register_translators() {
  py::register_exception_translator([](std::exception_ptr p) {
    if (!p) return;
    try {
      std::rethrow_exception(p);
    } catch (const InputError& e) {
      set_error(input_error(e));
    } catch (const Error& e) {
      set_error(error_class("Error")(e.what()));
    } catch (const std::filesystem::filesystem_error& e) {  // the core's own file handling
      set_error(error_class("Error")(e.what()));
    }
  });
}

}  // namespace maic::python
