// graspling.control in Python: PID gains, the arm controller, one reach.
#include "common.hpp"

#include "graspling/control/reach.hpp"

namespace graspling::python {

using namespace control;

void expose_control(py::module_& m) {
  py::class_<PidGains>(m, "PidGains", "Gains of one joint: kp (N m/rad), ki (N m/(rad s)), kd (N m s/rad).")
      .def(py::init<>())
      .def(py::init([](double kp, double ki, double kd, double integral_limit, double max_output) {
             return PidGains{kp, ki, kd, integral_limit, max_output};
           }),
           py::arg("kp"), py::arg("ki"), py::arg("kd"),
           py::arg("integral_limit") = std::numeric_limits<double>::infinity(),
           py::arg("max_output") = std::numeric_limits<double>::infinity())
      .def_readwrite("kp", &PidGains::kp)
      .def_readwrite("ki", &PidGains::ki)
      .def_readwrite("kd", &PidGains::kd)
      .def_readwrite("integral_limit", &PidGains::integral_limit)
      .def_readwrite("max_output", &PidGains::max_output);

  py::class_<ArmControllerConfig>(m, "ArmControllerConfig", "PID gains per motor DOF.")
      .def(py::init<>())
      .def_readwrite("gains", &ArmControllerConfig::gains);

  py::class_<ArmController>(m, "ArmController", "One PID per hinge, driving the arm to a goal motor state.")
      .def(py::init<const body::HandArm&, const ArmControllerConfig&>(), py::arg("arm"),
           py::arg("config") = ArmControllerConfig{}, py::keep_alive<1, 2>())
      .def("set_goal", &ArmController::set_goal, py::arg("goal"))
      .def("set_goal_clamped", &ArmController::set_goal_clamped, py::arg("goal"))
      .def_property_readonly("goal", &ArmController::goal)
      .def("reset", &ArmController::reset)
      .def(
          "update",
          [](ArmController& c, const physics::JointStates& js, double dt, py::array_t<double> torques) {
            auto t = torques.mutable_unchecked<1>();
            c.update(js, dt, std::span<double>(t.mutable_data(0), std::size_t(t.shape(0))));
          },
          py::arg("joint_states"), py::arg("dt"), py::arg("torques"),
          "Writes the arm's joint torques into the (writable, float64) torques array.");

  py::class_<ReachOptions>(m, "ReachOptions")
      .def(py::init<>())
      .def_readwrite("timeout", &ReachOptions::timeout)
      .def_readwrite("tolerance", &ReachOptions::tolerance)
      .def_readwrite("velocity_tolerance", &ReachOptions::velocity_tolerance)
      .def_readwrite("hold_time", &ReachOptions::hold_time);

  py::class_<ReachResult>(m, "ReachResult")
      .def_readonly("goal", &ReachResult::goal)
      .def_readonly("final_state", &ReachResult::final_state)
      .def_readonly("final_error", &ReachResult::final_error)
      .def_readonly("max_joint_error", &ReachResult::max_joint_error)
      .def_readonly("settled", &ReachResult::settled)
      .def_readonly("settle_time", &ReachResult::settle_time)
      .def_readonly("overshoot", &ReachResult::overshoot)
      .def_readonly("hand_position", &ReachResult::hand_position)
      .def_readonly("hand_position_fk", &ReachResult::hand_position_fk)
      .def_readonly("steps", &ReachResult::steps)
      .def_readonly("duration", &ReachResult::duration)
      .def_readonly("status", &ReachResult::status);

  m.def("run_reach", &run_reach, py::arg("world"), py::arg("arm"), py::arg("controller"),
        py::arg("goal"), py::arg("options") = ReachOptions{},
        py::call_guard<py::gil_scoped_release>(),
        "Drives the arm to `goal` with the PID until it settles or times out.");
}

}  // namespace graspling::python
