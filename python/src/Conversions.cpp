#include "python/src/Conversions.hpp"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <stdexcept>

namespace py = pybind11;

namespace slungsim::python {
namespace {

std::string reprOf(py::handle h) {
  std::string text = py::repr(h).cast<std::string>();
  if (text.size() > 120) text = text.substr(0, 117) + "...";
  return text;
}

[[noreturn]] void badReturn(const std::string& controller, py::handle returned,
                            const std::string& problem) {
  throw std::invalid_argument(
      "controller '" + controller + "' returned " + reprOf(returned) + ": " + problem +
      "; expected (thrust_N, torque_B_Nm) with a number and 3 numbers, or a slungsim.Command");
}

double thrustFrom(py::handle value, const std::string& controller, py::handle returned) {
  if (PyBool_Check(value.ptr()) || !PyNumber_Check(value.ptr()) || PyUnicode_Check(value.ptr())) {
    badReturn(controller, returned,
              "thrust_N is a " + py::type::of(value).attr("__name__").cast<std::string>() +
                  ", not a number");
  }
  const double thrust = py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
  if (!std::isfinite(thrust)) badReturn(controller, returned, "thrust_N is not finite");
  return thrust;
}

Eigen::Vector3d torqueFrom(py::handle value, const std::string& controller, py::handle returned) {
  if (PyUnicode_Check(value.ptr()) || PyBytes_Check(value.ptr())) {
    badReturn(controller, returned, "torque_B_Nm is a string, not 3 numbers");
  }
  py::array_t<double> array;
  try {
    array = py::array_t<double, py::array::forcecast>::ensure(value);
  } catch (const py::error_already_set&) {
  }
  if (!array) {
    PyErr_Clear();
    badReturn(controller, returned, "torque_B_Nm is not a sequence of numbers");
  }
  if (array.ndim() != 1 || array.shape(0) != 3) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < array.ndim(); ++i) {
      if (i > 0) shape += ", ";
      shape += std::to_string(array.shape(i));
    }
    shape += array.ndim() == 1 ? ",)" : ")";
    badReturn(controller, returned, "torque_B_Nm has shape " + shape + ", not (3,)");
  }
  const Eigen::Vector3d torque(array.at(0), array.at(1), array.at(2));
  if (!torque.allFinite()) badReturn(controller, returned, "torque_B_Nm is not finite");
  return torque;
}

py::array_t<double> vec(const Eigen::Vector3d& v) {
  py::array_t<double> a(3);
  auto m = a.mutable_unchecked<1>();
  for (int i = 0; i < 3; ++i) m(i) = v[i];
  return a;
}

Eigen::Vector3d vec3(const py::handle& h, const char* name) {
  auto a = py::array_t<double, py::array::forcecast>::ensure(h);
  if (!a || a.ndim() != 1 || a.shape(0) != 3) {
    throw std::invalid_argument(std::string(name) + " must be 3 numbers");
  }
  return {a.at(0), a.at(1), a.at(2)};
}

}  // namespace

Command commandFromPython(py::handle returned, const std::string& controller_name) {
  if (py::isinstance<Command>(returned)) {
    Command c = returned.cast<Command>();
    if (!std::isfinite(c.thrust_N) || !c.torque_B_Nm.allFinite()) {
      badReturn(controller_name, returned, "the command is not finite");
    }
    return c;
  }
  if (!PyTuple_Check(returned.ptr()) && !PyList_Check(returned.ptr())) {
    badReturn(
        controller_name, returned,
        "a " + py::type::of(returned).attr("__name__").cast<std::string>() + " is not a command");
  }
  const py::sequence items = py::reinterpret_borrow<py::sequence>(returned);
  if (items.size() != 2) {
    badReturn(controller_name, returned,
              std::to_string(items.size()) + " items instead of 2 (thrust_N, torque_B_Nm)");
  }
  Command c;
  c.thrust_N = thrustFrom(items[0], controller_name, returned);
  c.torque_B_Nm = torqueFrom(items[1], controller_name, returned);
  return c;
}

/// A list of 3-vectors as an N x 3 array.
py::array_t<double> rows(const std::vector<Eigen::Vector3d>& vectors) {
  py::array_t<double> a({static_cast<py::ssize_t>(vectors.size()), py::ssize_t{3}});
  auto w = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < vectors.size(); ++i) {
    for (int j = 0; j < 3; ++j) w(static_cast<py::ssize_t>(i), j) = vectors[i][j];
  }
  return a;
}

void bindPlainTypes(py::module_& m) {
  py::class_<Observation>(m, "Observation",
                          "What a controller measures at a control tick (after the sensor "
                          "model). World W: x forward, y left, z up; body B: FLU.")
      .def(py::init<>())
      .def_readwrite("t_s", &Observation::t_s, "simulated time [s]")
      .def_property(
          "p_W_m", [](const Observation& o) { return vec(o.p_W); },
          [](Observation& o, py::handle v) { o.p_W = vec3(v, "p_W_m"); },
          "vehicle CoM position, world [m]")
      .def_property(
          "v_W_m_s", [](const Observation& o) { return vec(o.v_W); },
          [](Observation& o, py::handle v) { o.v_W = vec3(v, "v_W_m_s"); },
          "vehicle CoM velocity, world [m/s]")
      .def_property(
          "q_WB_wxyz",
          [](const Observation& o) {
            py::array_t<double> a(4);
            auto w = a.mutable_unchecked<1>();
            w(0) = o.q_WB.w(), w(1) = o.q_WB.x(), w(2) = o.q_WB.y(), w(3) = o.q_WB.z();
            return a;
          },
          [](Observation& o, py::handle v) {
            auto a = py::array_t<double, py::array::forcecast>::ensure(v);
            if (!a || a.ndim() != 1 || a.shape(0) != 4) {
              throw std::invalid_argument("q_WB_wxyz must be 4 numbers (w, x, y, z)");
            }
            o.q_WB = Eigen::Quaterniond(a.at(0), a.at(1), a.at(2), a.at(3));
          },
          "body-to-world attitude quaternion (w, x, y, z)")
      .def_property_readonly(
          "R_WB",
          [](const Observation& o) {
            return Eigen::Matrix3d(o.q_WB.normalized().toRotationMatrix());
          },
          "body-to-world rotation matrix (3x3) of the normalised attitude")
      .def_property(
          "w_B_rad_s", [](const Observation& o) { return vec(o.w_B); },
          [](Observation& o, py::handle v) { o.w_B = vec3(v, "w_B_rad_s"); },
          "body angular rate, body frame [rad/s]")
      .def_readwrite("alpha_rad", &Observation::alpha_rad,
                     "rod angle from the down-vertical in world x-z, + toward +x [rad]")
      .def_readwrite("alpha_rate_rad_s", &Observation::alpha_rate_rad_s, "d(alpha)/dt [rad/s]")
      .def_readwrite("beta_rad", &Observation::beta_rad,
                     "rod angle from the down-vertical in world y-z, + toward +y [rad]")
      .def_readwrite("beta_rate_rad_s", &Observation::beta_rate_rad_s, "d(beta)/dt [rad/s]")
      .def_property_readonly(
          "link_dir_W", [](const Observation& o) { return rows(o.payload.link_dir_W); },
          "payload block: each link's unit direction top -> end, world (N x 3; the rod and the "
          "cable are one link)")
      .def_property_readonly(
          "link_dir_rate_W_1_s",
          [](const Observation& o) { return rows(o.payload.link_dir_rate_W); },
          "d/dt of each link's direction (N x 3) [1/s]")
      .def_property_readonly(
          "attachment_dir_W", [](const Observation& o) { return vec(o.payload.attachment_dir_W); },
          "unit direction of the payload at the attachment (alpha and beta are its angles)")
      .def_property_readonly(
          "attachment_dir_rate_W_1_s",
          [](const Observation& o) { return vec(o.payload.attachment_dir_rate_W); },
          "d/dt of the attachment direction [1/s]")
      .def_property_readonly(
          "load_p_W_m", [](const Observation& o) { return vec(o.payload.load_p_W); },
          "the load's centre, world [m]")
      .def_property_readonly(
          "load_v_W_m_s", [](const Observation& o) { return vec(o.payload.load_v_W); },
          "the load's velocity, world [m/s]")
      .def_property_readonly(
          "line_tension_N", [](const Observation& o) { return o.payload.line_tension_N; },
          "kind cable: the line's pull at the attachment (0 slack; 0 for the other kinds) [N]")
      .def_property_readonly(
          "line_taut", [](const Observation& o) { return o.payload.line_taut; },
          "kind cable: the line is at its length (always True for the other kinds)")
      .def("__repr__", [](const Observation& o) {
        return "Observation(t_s=" + std::to_string(o.t_s) + ", p_W_m=(" +
               std::to_string(o.p_W.x()) + ", " + std::to_string(o.p_W.y()) + ", " +
               std::to_string(o.p_W.z()) + "), alpha_rad=" + std::to_string(o.alpha_rad) + ")";
      });

  py::class_<Reference>(m, "Reference", "The desired trajectory at a time (before alpha feedback).")
      .def(py::init<>())
      .def_property(
          "p_W_m", [](const Reference& r) { return vec(r.p_W); },
          [](Reference& r, py::handle v) { r.p_W = vec3(v, "p_W_m"); }, "position, world [m]")
      .def_property(
          "v_W_m_s", [](const Reference& r) { return vec(r.v_W); },
          [](Reference& r, py::handle v) { r.v_W = vec3(v, "v_W_m_s"); }, "velocity, world [m/s]")
      .def_property(
          "a_W_m_s2", [](const Reference& r) { return vec(r.a_W); },
          [](Reference& r, py::handle v) { r.a_W = vec3(v, "a_W_m_s2"); },
          "acceleration feed-forward, world [m/s^2]")
      .def_readwrite("yaw_rad", &Reference::yaw_rad, "heading [rad]")
      .def("__repr__", [](const Reference& r) {
        return "Reference(p_W_m=(" + std::to_string(r.p_W.x()) + ", " + std::to_string(r.p_W.y()) +
               ", " + std::to_string(r.p_W.z()) + "))";
      });

  py::class_<Command>(m, "Command", "Collective thrust along +z_B and body torques.")
      .def(py::init([](double thrust_N, py::handle torque_B_Nm) {
             Command c;
             c.thrust_N = thrust_N;
             c.torque_B_Nm =
                 torque_B_Nm.is_none() ? Eigen::Vector3d::Zero() : vec3(torque_B_Nm, "torque_B_Nm");
             return c;
           }),
           py::arg("thrust_N") = 0.0, py::arg("torque_B_Nm") = py::none())
      .def_readwrite("thrust_N", &Command::thrust_N, "collective thrust [N]")
      .def_property(
          "torque_B_Nm", [](const Command& c) { return vec(c.torque_B_Nm); },
          [](Command& c, py::handle v) { c.torque_B_Nm = vec3(v, "torque_B_Nm"); },
          "(roll, pitch, yaw) body torques [N m]")
      .def_readonly("fail_safe", &Command::fail_safe,
                    "True when a built-in law fell back to its fail-safe")
      .def("__repr__", [](const Command& c) {
        return "Command(thrust_N=" + std::to_string(c.thrust_N) + ", torque_B_Nm=(" +
               std::to_string(c.torque_B_Nm.x()) + ", " + std::to_string(c.torque_B_Nm.y()) + ", " +
               std::to_string(c.torque_B_Nm.z()) + "))";
      });

  py::class_<PlantModel>(m, "PlantModel",
                         "What a controller may know about the plant (nominal values, SI).")
      .def_readonly("vehicle_mass_kg", &PlantModel::vehicle_mass_kg)
      .def_readonly("payload_mass_kg", &PlantModel::payload_mass_kg)
      .def_readonly("rod_length_m", &PlantModel::rod_length_m)
      .def_property_readonly("inertia_B_kgm2",
                             [](const PlantModel& p) { return vec(p.inertia_B_kgm2); })
      .def_readonly("gravity_m_s2", &PlantModel::gravity_m_s2)
      .def_readonly("arm_length_m", &PlantModel::arm_length_m)
      .def_readonly("max_rotor_thrust_N", &PlantModel::max_rotor_thrust_N)
      .def_readonly("max_thrust_N", &PlantModel::max_thrust_N,
                    "the layout's largest collective thrust")
      .def_property_readonly(
          "max_torque_B_Nm", [](const PlantModel& p) { return vec(p.max_torque_B_Nm); },
          "the layout's largest torque about each body axis alone (roll, pitch, yaw)")
      .def_readonly("control_period_s", &PlantModel::control_period_s)
      .def_property_readonly("total_mass_kg", &PlantModel::totalMass_kg);
}

}  // namespace slungsim::python
