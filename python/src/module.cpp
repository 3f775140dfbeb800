// The extension module `telos._telos`; the package `telos` (python/telos) re-exports it.
#include "bindings.hpp"

PYBIND11_MODULE(_telos, m) {
  m.doc() = "telos: intent inference, scenarios and trials of a shared-autonomy MICO arm";
  m.attr("__version__") = TELOS_VERSION;
  telos::python::bind_input_error(m);
  telos::python::bind_inference(m);
  telos::python::bind_robot(m);
  telos::python::bind_scenarios(m);
}
