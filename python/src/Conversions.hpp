#pragma once
// Between Python and the engine's plain types: the controller's return value (a
// slungsim.Command, or (thrust_N, torque_B_Nm)) checked with an error that names what came back,
// the --set text of a Python value, and the pybind11 classes of Observation, Reference, Command,
// PlantModel (units in the attribute names, NumPy vectors).

#include <pybind11/pybind11.h>

#include <string>

#include "controllers/Controller.hpp"

namespace slungsim::python {

/// The Command a Python controller returned. Throws std::invalid_argument with a message that
/// names the controller, what it returned (repr) and what was expected.
Command commandFromPython(pybind11::handle returned, const std::string& controller_name);

/// Binds Observation, Reference, Command and PlantModel.
void bindPlainTypes(pybind11::module_& module);

}  // namespace slungsim::python
