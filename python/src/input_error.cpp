// telos::InputError as the Python exception telos.InputError, with its location as attributes.
#include "telos/core/input_error.hpp"

#include <Python.h>

#include "bindings.hpp"
#include "telos/core/trace_sink.hpp"

namespace py = pybind11;

namespace telos::python {

void bind_input_error(py::module_& m) {
  // Held for the interpreter's lifetime, as pybind11's own registered exceptions are.
  static PyObject* const error = PyErr_NewExceptionWithDoc(
      "telos._telos.InputError",
      "Bad input (a scenario or goal file, an override, a parameter): str(e) reads "
      "'file:line:column: key: what was expected'; e.file, e.line and e.column hold the "
      "location (None where unknown).",
      PyExc_ValueError, nullptr);
  m.attr("InputError") = py::handle(error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::gil_scoped_acquire gil;
      py::object value =
          py::reinterpret_steal<py::object>(PyObject_CallFunction(error, "s", e.what()));
      if (!value) return;  // the call set its own Python error
      const auto& where = e.where();
      value.attr("file") = where.file.empty() ? py::none() : py::object(py::str(where.file));
      value.attr("line") = where.line ? py::object(py::int_(*where.line)) : py::none();
      value.attr("column") = where.column ? py::object(py::int_(*where.column)) : py::none();
      value.attr("message") = e.message();
      PyErr_SetObject(error, value.ptr());
    }
  });
  m.def("format_double", &telos::format_double, py::arg("value"),
        "The shortest text that reads back as `value`, as telos writes numbers in traces and "
        "belief files.");
}

}  // namespace telos::python
