#include "python/src/PythonController.hpp"

#include <stdexcept>

#include "python/src/Conversions.hpp"

namespace py = pybind11;

namespace slungsim::python {
namespace {

constexpr const char* kExpected =
    "expected a callable controller(observation, reference) -> (thrust_N, torque_B_Nm) or "
    "slungsim.Command, or an object with update(observation, reference) and optionally reset()";

/// The Python traceback of the exception being handled, as text. An exception raised by the call
/// itself (not inside a Python frame) has no traceback: None, not a null handle, which pybind11
/// could not pass on.
std::string tracebackText(py::error_already_set& error) {
  try {
    const py::object trace = error.trace() ? error.trace() : py::none();
    py::object lines = py::module_::import("traceback")
                           .attr("format_exception")(error.type(), error.value(), trace);
    std::string text;
    for (py::handle line : lines) text += line.cast<std::string>();
    while (!text.empty() && text.back() == '\n') text.pop_back();
    return text;
  } catch (const py::error_already_set&) {
    return error.what();
  }
}

/// Throws py::type_error unless `function` can be called with `arity` positional arguments (its
/// inspect.signature binds them). Callables without a signature (some builtins) pass.
void checkArity(py::handle function, int arity, const std::string& shown_as,
                const std::string& controller_name) {
  const py::module_ inspect = py::module_::import("inspect");
  py::object signature;
  try {
    signature = inspect.attr("signature")(function);
  } catch (py::error_already_set& error) {
    if (error.matches(PyExc_ValueError) || error.matches(PyExc_TypeError)) return;
    throw;
  }
  py::tuple arguments(arity);
  for (int i = 0; i < arity; ++i) arguments[i] = py::none();
  try {
    signature.attr("bind")(*arguments);
  } catch (py::error_already_set& error) {
    if (!error.matches(PyExc_TypeError)) throw;
    const std::string why = py::str(error.value()).cast<std::string>();
    const std::string shown = shown_as + py::str(signature).cast<std::string>();
    if (arity == 0) {
      throw py::type_error("controller '" + controller_name +
                           "': reset() must take no arguments, but it is " + shown + " (" + why +
                           ")");
    }
    throw py::type_error("controller '" + controller_name +
                         "' cannot be called with (observation, reference): its signature is " +
                         shown + " (" + why + "); " + kExpected);
  }
}

}  // namespace

std::string pythonControllerName(py::handle law) {
  py::handle named = law;
  if (!py::hasattr(law, "__qualname__")) named = py::type::of(law);
  std::string name = py::str(named.attr("__qualname__")).cast<std::string>();
  if (py::hasattr(named, "__module__") && !named.attr("__module__").is_none()) {
    const std::string module = py::str(named.attr("__module__")).cast<std::string>();
    if (module != "__main__" && module != "builtins") name = module + "." + name;
  }
  return "python:" + name;
}

PythonController::PythonController(py::object law) : name_(pythonControllerName(law)) {
  if (py::hasattr(law, "update") && PyCallable_Check(law.attr("update").ptr())) {
    update_ = law.attr("update");
    checkArity(update_, 2, "update", name_);
    if (py::hasattr(law, "reset") && PyCallable_Check(law.attr("reset").ptr())) {
      reset_ = law.attr("reset");
      checkArity(reset_, 0, "reset", name_);
    }
  } else if (PyCallable_Check(law.ptr())) {
    update_ = law;
    checkArity(update_, 2, "", name_);
  } else {
    throw std::invalid_argument(
        "controller must be a registered name, a callable (observation, reference) -> "
        "(thrust_N, torque_B_Nm), or an object with update(observation, reference); got a " +
        py::type::of(law).attr("__name__").cast<std::string>());
  }
}

PythonController::~PythonController() {
  py::gil_scoped_acquire gil;  // the Python references are released with the GIL held
  update_ = py::object();
  reset_ = py::object();
}

Command PythonController::update(const Observation& observation, const Reference& reference) {
  py::gil_scoped_acquire gil;
  if (interrupted_) return last_;  // the run is about to be interrupted: hold the last command
  try {
    py::object returned = update_(observation, reference);
    last_ = commandFromPython(returned, name_);
    return last_;
  } catch (py::error_already_set& error) {
    if (error.matches(PyExc_KeyboardInterrupt)) {
      interrupted_ = true;
      return last_;
    }
    throw std::runtime_error("Python controller '" + name_ + "' raised:\n" + tracebackText(error));
  }
}

void PythonController::reset() {
  py::gil_scoped_acquire gil;
  interrupted_ = false;
  last_ = Command{};
  if (reset_) reset_();
}

bool PythonController::takeInterrupt() {
  const bool was = interrupted_;
  interrupted_ = false;
  return was;
}

}  // namespace slungsim::python
