#pragma once
/// @file The parts of the Python module `telos._telos`, one function per area, called by the
/// module's init function (module.cpp).

#include <pybind11/pybind11.h>

namespace telos::python {

/// `InputError` (a `ValueError` with `file`, `line` and `column`) and `format_double`.
void bind_input_error(pybind11::module_& m);
/// `Goal`, `InferenceConfig`, `EstimatorBank` and the batch `infer`.
void bind_inference(pybind11::module_& m);
/// MICO kinematics (FK, Jacobian) and `CollisionWorld`.
void bind_robot(pybind11::module_& m);
/// `Scenario`, `load_scenario`, `load_goals` and `run_trial`.
void bind_scenarios(pybind11::module_& m);

}  // namespace telos::python
