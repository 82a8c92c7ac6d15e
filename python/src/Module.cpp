// slungsim._core: the pybind11 module. The Pythonic wrapper (load_scenario's overrides dict,
// telemetry_frame, the environment) is python/slungsim/*.py; stubs in _core.pyi.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "controllers/ControllerRegistry.hpp"
#include "engine/BuildInfo.hpp"
#include "engine/Telemetry.hpp"
#include "python/src/Conversions.hpp"
#include "python/src/PySimulation.hpp"
#include "worlds/ScenarioError.hpp"
#include "worlds/ScenarioLoader.hpp"

namespace py = pybind11;
using slungsim::python::PySimulation;

namespace slungsim::python {
namespace {

py::dict runResultDict(const PySimulation& sim) {
  const RunResult r = sim.result();
  py::dict d;
  d["status"] = std::string(toString(r.status));
  d["message"] = r.message;
  d["simulated_time_s"] = r.t_end_s;
  d["ticks"] = r.ticks;
  d["wall_time_s"] = r.wall_time_s;
  d["real_time_factor"] = r.realTimeFactor();
  d["controller_failsafe"] = r.controller_failsafe_count;
  return d;
}

void bindScenario(py::module_& m) {
  py::class_<Scenario>(m, "Scenario",
                       "A validated scenario: every parameter of one run (worlds/README.md).")
      .def_readonly("name", &Scenario::name)
      .def_readonly("description", &Scenario::description)
      .def_readonly("source_path", &Scenario::source_path)
      .def_readonly("overrides", &Scenario::overrides, "the key=value overrides applied, in order")
      .def_property_readonly("duration_s", [](const Scenario& s) { return s.setup.sim.duration_s; })
      .def_property_readonly("physics_hz",
                             [](const Scenario& s) { return s.setup.sim.rates.physics_rate_hz; })
      .def_property_readonly("control_hz",
                             [](const Scenario& s) { return s.setup.sim.rates.controlRate_hz(); })
      .def_property_readonly("log_hz",
                             [](const Scenario& s) { return s.setup.sim.rates.logRate_hz(); })
      .def_property_readonly(
          "control_period_ticks",
          [](const Scenario& s) { return s.setup.sim.rates.control_period_ticks; })
      .def_property_readonly("seed", [](const Scenario& s) { return s.setup.sim.seed; })
      .def_property_readonly("controller", [](const Scenario& s) { return s.controller.name; })
      .def_property_readonly("plant", [](const Scenario& s) { return plantModelFor(s.setup); })
      .def("__repr__", [](const Scenario& s) {
        return "Scenario('" + s.name + "', controller='" + s.controller.name +
               "', duration_s=" + std::to_string(s.setup.sim.duration_s) + ")";
      });

  m.def(
      "_load_scenario",
      [](const std::string& name_or_path, const std::vector<std::string>& overrides) {
        return ScenarioLoader::loadFile(ScenarioLoader::resolve(name_or_path), overrides);
      },
      py::arg("name_or_path"), py::arg("overrides"));
  m.def(
      "worlds",
      [] {
        std::vector<std::string> names;
        for (const std::string& path : ScenarioLoader::shippedWorlds()) {
          names.push_back(std::filesystem::path(path).stem().string());
        }
        return names;
      },
      "Names of the shipped worlds.");
  m.def(
      "controllers",
      [] {
        std::vector<std::string> names;
        for (const auto& e : ControllerRegistry::builtIn().entries()) names.push_back(e.name);
        return names;
      },
      "Names of the registered C++ controllers.");
  m.def(
      "telemetry_columns",
      [](const Scenario* scenario) {
        std::vector<std::tuple<std::string, std::string, std::string>> out;
        for (const TelemetryColumn& c :
             scenario ? telemetryColumns(scenario->setup.payload) : telemetryColumns())
          out.emplace_back(c.name, c.unit, c.meaning);
        return out;
      },
      py::arg("scenario") = py::none(),
      "(name, unit, meaning) of every telemetry column, in CSV order: the 47 every run has, or "
      "all of a scenario's (a chain adds link<i>_x/_y/_z, a cable tension and cable_distance).");
}

void bindState(py::module_& m) {
  py::class_<PyState>(m, "State",
                      "An exact snapshot of a Simulation (bodies, commands, motors, every random "
                      "stream, sensor pipeline, turbulence, controller state, tick) and the "
                      "fingerprint of its scenario. Copyable; Simulation.set_state(s) continues "
                      "bit-for-bit in any Simulation with the same fingerprint.")
      .def_property_readonly(
          "tick", [](const PyState& s) { return s.state.tick; }, "physics ticks completed")
      .def_property_readonly("finished", [](const PyState& s) { return s.state.finished; })
      .def_property_readonly(
          "has_controller_state",
          [](const PyState& s) {
            for (const VehicleState& v : s.state.vehicles) {
              if (v.controller == nullptr) return false;
            }
            return true;
          },
          "False for Python controllers: they keep their own state")
      .def_property_readonly(
          "fingerprint", [](const PyState& s) { return s.origin->hash; },
          "hash of the scenario it was taken from (Simulation.fingerprint)")
      .def("__copy__", [](const PyState& s) { return PyState(s); })
      .def("__deepcopy__", [](const PyState& s, py::dict) { return PyState(s); })
      .def("__repr__", [](const PyState& s) {
        return "State(tick=" + std::to_string(s.state.tick) +
               (s.state.finished ? ", finished" : "") + ", fingerprint=" + s.origin->hash + ")";
      });
}

/// The float64 buffer of `n` values in `h` (a C-contiguous, writeable 1-D NumPy array), written
/// in place: no conversion, no copy (a copy would be written instead of the caller's buffer).
double* outputBuffer(py::handle h, py::ssize_t n, const char* what) {
  if (!py::isinstance<py::array>(h)) {
    throw py::type_error(std::string(what) + " must be a NumPy float64 array of " +
                         std::to_string(n) + " values");
  }
  auto a = py::reinterpret_borrow<py::array>(h);
  if (!a.dtype().is(py::dtype::of<double>()) || a.ndim() != 1 || a.shape(0) != n ||
      (a.flags() & py::array::c_style) == 0 || !a.writeable()) {
    throw py::type_error(std::string(what) + " must be a writeable, contiguous float64 array of " +
                         std::to_string(n) + " values");
  }
  return static_cast<double*>(a.mutable_data());
}

py::tuple envResult(const EnvStepResult& r) {
  return py::make_tuple(static_cast<int>(r.status), r.clipped, r.reward, r.tracking_error_m,
                        r.alpha_rad, r.beta_rad, r.time_s);
}

/// The C++ exception being handled as the Python error pybind11 would raise for it.
void setPythonError() {
  try {
    throw;
  } catch (py::error_already_set& e) {
    e.restore();
  } catch (const py::builtin_exception& e) {
    e.set_error();
  } catch (const std::invalid_argument& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  } catch (const std::exception& e) {
    PyErr_SetString(PyExc_RuntimeError, e.what());
  }
}

PyObject* envStepCall(PyObject* self, PyObject* const* args, Py_ssize_t nargs) {
  try {
    if (nargs != 3) throw py::type_error("_env_step(action, swing_weight, observation)");
    PySimulation& sim = py::cast<PySimulation&>(py::handle(self));
    const double swing_weight = PyFloat_AsDouble(args[1]);
    if (swing_weight == -1.0 && PyErr_Occurred()) throw py::error_already_set();
    double* out = outputBuffer(args[2], kEnvObservationSize, "observation");
    // A float64 contiguous array is read in place; anything else converted (a copy).
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(args[0]);
    if (!a || a.size() != 4) {
      PyErr_Clear();
      EnvStepResult bad;
      bad.status = EnvStepResult::kBadAction;
      return envResult(bad).release().ptr();
    }
    return envResult(sim.envStep(a.data(), swing_weight, out)).release().ptr();
  } catch (...) {
    setPythonError();
    return nullptr;
  }
}

void bindEnvironment(py::module_& m, py::class_<PySimulation>& simulation) {
  py::class_<HeldAction>(m, "HeldAction",
                         "The action bounds of an environment (slungsim.env): a Simulation built "
                         "with one holds the action of each _env_step, clipped to [low, high] "
                         "(thrust_N, then the roll, pitch and yaw torques [N m]).")
      .def(py::init([](const std::array<double, 4>& low, const std::array<double, 4>& high) {
             for (int i = 0; i < 4; ++i) {
               if (!std::isfinite(low[i]) || !std::isfinite(high[i]) || low[i] > high[i]) {
                 throw std::invalid_argument(
                     "HeldAction: low and high must be finite with low "
                     "<= high, element " +
                     std::to_string(i));
               }
             }
             return HeldAction{low, high};
           }),
           py::arg("low"), py::arg("high"))
      .def_readonly("low", &HeldAction::low)
      .def_readonly("high", &HeldAction::high);
  // _env_step is a METH_FASTCALL method descriptor, not a pybind11 function: pybind11's
  // dispatcher allocates its argument vectors on every call (and a descriptor is called without
  // a bound-method object), so a step allocates nothing.
  static PyMethodDef env_step{
      "_env_step", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&envStepCall)),
      METH_FASTCALL,
      "_env_step(action, swing_weight, observation): one environment step into `observation` "
      "(17 float64) -> (status 0 running / 1 truncated / 2 terminated / 3 bad action, clipped, "
      "reward, tracking_error_m, alpha_rad, beta_rad, time_s)."};
  auto* type = reinterpret_cast<PyTypeObject*>(simulation.ptr());
  simulation.attr("_env_step") =
      py::reinterpret_steal<py::object>(PyDescr_NewMethod(type, &env_step));
  simulation.def(
      "_env_observation",
      [](PySimulation& sim, py::handle observation) {
        return envResult(
            sim.envObservation(outputBuffer(observation, kEnvObservationSize, "observation")));
      },
      py::arg("observation"), "The environment's observation now, as _env_step.");
}

void bindSimulation(py::module_& m) {
  py::class_<PySimulation> simulation(m, "Simulation", py::dynamic_attr(),
                                      "One run of a scenario with a registered or a Python "
                                      "controller (or an environment's HeldAction).");
  simulation
      .def(py::init<const Scenario&, py::object>(), py::arg("scenario"),
           py::arg("controller") = py::none())
      .def("step", &PySimulation::step, py::arg("ticks") = 1,
           "Advances up to `ticks` physics ticks; False once the run has ended.")
      .def(
          "_run",
          [](PySimulation& sim, std::optional<double> until_s) {
            sim.runUntil(until_s);
            return runResultDict(sim);
          },
          py::arg("until_s") = py::none())
      .def_property_readonly("time_s", &PySimulation::time_s)
      .def_property_readonly("tick", &PySimulation::tick)
      .def_property_readonly("total_ticks", &PySimulation::totalTicks)
      .def_property_readonly("finished", &PySimulation::finished)
      .def_property_readonly("scenario", &PySimulation::scenario)
      .def_property_readonly("controller_name", &PySimulation::controllerName)
      .def_property_readonly("plant", &PySimulation::plant)
      .def("observation", &PySimulation::observation,
           "The true (noise-free) observation now; draws no random numbers.")
      .def("reference", &PySimulation::reference, "The reference trajectory now.")
      .def("state", &PySimulation::state, "An exact, copyable snapshot.")
      .def("set_state", &PySimulation::setState, py::arg("state"),
           "Restores a snapshot of a Simulation of the same scenario (the same fingerprint; "
           "ValueError naming the keys that differ otherwise).")
      .def("reset", &PySimulation::reset, py::arg("seed") = py::none(),
           "Back to tick 0 as a Simulation freshly built from the scenario with `seed` (default: "
           "the last seed) would be, bit for bit, without rebuilding the bodies (a restore of "
           "the state taken when it was built, with the seed's random streams). The telemetry is "
           "emptied; a Python controller's reset() is called, as when it is built.")
      .def_property_readonly("seed", &PySimulation::seed,
                             "the seed of the random streams (the scenario's, or the last reset's)")
      .def_property_readonly(
          "fingerprint", [](const PySimulation& sim) { return sim.fingerprint().hash; },
          "hash of every resolved parameter a state's meaning depends on (all but the seed and "
          "the names); states pass between Simulations with equal fingerprints")
      .def(
          "_fingerprint_parameters",
          [](const PySimulation& sim) { return sim.fingerprint().parameters; },
          "the (key, value) texts the fingerprint hashes")
      .def("telemetry", &PySimulation::telemetry,
           "dict column -> NumPy array, exactly telemetry.csv's columns.")
      .def("_result", &runResultDict)
      .def("_summary_json", &PySimulation::summaryJson)
      .def("scenario_yaml", &PySimulation::scenarioYaml,
           "The fully resolved scenario (every key, defaults filled in, overrides applied), as a "
           "run folder's scenario.yaml: `slungsim run` of it runs the scenario again. A Python "
           "law is not in it (the scenario's own controller is).");
  bindEnvironment(m, simulation);
}

}  // namespace
}  // namespace slungsim::python

PYBIND11_MODULE(_core, m) {
  m.doc() = "slungsim: quadrotor with a slung payload (Bullet, double precision).";
  static py::exception<slungsim::ScenarioError> scenario_error(m, "ScenarioError",
                                                               PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const slungsim::ScenarioError& e) {
      const auto type = py::reinterpret_borrow<py::object>(scenario_error.ptr());
      py::object error = type(e.what());
      error.attr("location") = e.location();  // "file:line:col"
      error.attr("key") = e.key();            // "payload.mass_kg", or "" for the file
      PyErr_SetObject(type.ptr(), error.ptr());
    }
  });
  m.attr("__version__") = slungsim::slungsimVersion();
  slungsim::python::bindPlainTypes(m);
  slungsim::python::bindScenario(m);
  slungsim::python::bindState(m);
  slungsim::python::bindSimulation(m);
}
