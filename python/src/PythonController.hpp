#pragma once
// A Python control law behind the engine's one Controller interface: it is called by the same
// fixed-rate callback as the C++ laws (same control period, zero-order hold, sensor model,
// latency and jitter). It takes the GIL for the call only; the physics between control ticks
// runs without it.
//
// The Python side is any callable `(observation, reference) -> command`, or an object with
// `update(observation, reference)` and (optionally) `reset()`. A command is a slungsim.Command or
// a pair (thrust_N, torque_B_Nm). An exception or a value that is not a command ends the run with
// status controller_error and the traceback / what was returned in the message (the Simulation
// turns the C++ exception thrown here into that status). KeyboardInterrupt is not an error: it is
// remembered, and the caller interrupts the run.

#include <pybind11/pybind11.h>

#include <string>

#include "controllers/Controller.hpp"

namespace slungsim::python {

class PythonController final : public Controller {
 public:
  /// Throws std::invalid_argument if `law` is neither callable nor has a callable `update`, and
  /// py::type_error (TypeError) naming the expected and the actual signature if the law cannot be
  /// called with (observation, reference) or its reset() not without arguments
  /// (inspect.signature; a callable without a signature is taken on trust).
  explicit PythonController(pybind11::object law);
  ~PythonController() override;

  Command update(const Observation& observation, const Reference& reference) override;
  void reset() override;
  std::string_view name() const override { return name_; }

  /// True once the Python code raised KeyboardInterrupt (cleared by takeInterrupt()).
  bool takeInterrupt();

 private:
  pybind11::object update_;
  pybind11::object reset_;  ///< none when the object has no reset()
  std::string name_;        ///< "python:<qualified name>"
  bool interrupted_ = false;
  Command last_;  ///< returned while an interrupt is pending
};

/// "python:<module>.<qualname>" of a callable or an object's class.
std::string pythonControllerName(pybind11::handle law);

}  // namespace slungsim::python
