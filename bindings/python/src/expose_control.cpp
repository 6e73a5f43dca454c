// graspling.control in Python: PID gains, the arm controller, one reach.
#include "common.hpp"

#include "graspling/backends.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/control/pid_tuning.hpp"
#include "graspling/control/reach.hpp"

namespace graspling::python {

using namespace control;

void expose_control(py::module_& m) {
  py::class_<PidGains>(m, "PidGains",
                       "Gains of one joint: kp (N m/rad), ki (N m/(rad s)), kd (N m s/rad).")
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

  py::class_<ArmController>(m, "ArmController",
                            "One PID per hinge, driving the arm to a goal motor state.")
      .def(py::init<const body::HandArm&, const ArmControllerConfig&>(), py::arg("arm"),
           py::arg("config") = ArmControllerConfig{}, py::keep_alive<1, 2>())
      .def("set_goal", &ArmController::set_goal, py::arg("goal"))
      .def("set_goal_clamped", &ArmController::set_goal_clamped, py::arg("goal"))
      .def_property_readonly("goal", &ArmController::goal)
      .def("reset", &ArmController::reset)
      .def(
          "update",
          [](ArmController& c, const physics::JointStates& js, double dt, py::array torques) {
            // Written in place, so only the array itself will do: a converted copy (another
            // dtype, strided) would take the torques and drop them.
            if (!py::isinstance<py::array_t<double, py::array::c_style>>(torques) ||
                torques.ndim() != 1 || !torques.writeable())
              throw ConfigError("ArmController.update.torques",
                                "must be a writable, contiguous, 1-D float64 NumPy array "
                                "(np.zeros(world.joint_slot_count)), got " +
                                    std::string(py::str(torques.dtype())) + " with " +
                                    std::to_string(torques.ndim()) + " dimension(s)");
            c.update(js, dt,
                     std::span<double>(static_cast<double*>(torques.mutable_data()),
                                       std::size_t(torques.shape(0))));
          },
          py::arg("joint_states"), py::arg("dt"), py::arg("torques"),
          "Writes the arm's joint torques into `torques` (a writable float64 array of "
          "world.joint_slot_count entries). ConfigError, with nothing written, for a dt that is "
          "not finite and > 0, a readout or torque array too short for the arm, or a "
          "non-finite joint state.");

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
        "Drives the arm to `goal` with the PID until it settles or times out. StaleIdError "
        "when the arm is not (or no longer wholly) in `world`, ConfigError when the controller "
        "drives another arm, ConcurrentUseError when another thread uses `world`.");

  py::class_<NelderMeadOptions>(m, "NelderMeadOptions")
      .def(py::init<>())
      .def_readwrite("max_evaluations", &NelderMeadOptions::max_evaluations)
      .def_readwrite("initial_step", &NelderMeadOptions::initial_step)
      .def_readwrite("tolerance", &NelderMeadOptions::tolerance);

  py::class_<PidTuningConfig>(m, "PidTuningConfig", "How tune_pid scores and searches gains.")
      .def(py::init<>())
      .def_readwrite("goals", &PidTuningConfig::goals)
      .def_readwrite("seed", &PidTuningConfig::seed)
      .def_readwrite("goal_margin", &PidTuningConfig::goal_margin)
      .def_readwrite("error_weight", &PidTuningConfig::error_weight)
      .def_readwrite("reach", &PidTuningConfig::reach)
      .def_readwrite("search", &PidTuningConfig::search)
      .def_readwrite("world", &PidTuningConfig::world);

  py::class_<ReachMeasure>(
      m, "ReachMeasure",
      "Mean of settle time + error_weight x final joint error over the goals (s).")
      .def_readonly("value", &ReachMeasure::value)
      .def_readonly("mean_settle_time", &ReachMeasure::mean_settle_time)
      .def_readonly("mean_max_joint_error", &ReachMeasure::mean_max_joint_error)
      .def_readonly("mean_overshoot", &ReachMeasure::mean_overshoot)
      .def_readonly("settled", &ReachMeasure::settled)
      .def_readonly("failed", &ReachMeasure::failed)
      .def_readonly("goals", &ReachMeasure::goals);

  py::class_<PidTuningResult>(m, "PidTuningResult")
      .def_readonly("before", &PidTuningResult::before)
      .def_readonly("after", &PidTuningResult::after)
      .def_readonly("measure_before", &PidTuningResult::measure_before)
      .def_readonly("measure_after", &PidTuningResult::measure_after)
      .def_readonly("evaluations", &PidTuningResult::evaluations)
      .def_readonly("best_by_evaluation", &PidTuningResult::best_by_evaluation);

  m.def(
      "reach_measure",
      [](const std::string& backend, const body::ArmSpec& spec, const ArmControllerConfig& gains,
         const PidTuningConfig& config) {
        return reach_measure(default_registry(), backend, spec, gains, config);
      },
      py::arg("backend"), py::arg("spec") = body::ArmSpec{},
      py::arg("gains") = ArmControllerConfig{}, py::arg("config") = PidTuningConfig{},
      py::call_guard<py::gil_scoped_release>(), "Scores a set of PID gains on a backend.");
  m.def(
      "tune_pid",
      [](const std::string& backend, const body::ArmSpec& spec, const ArmControllerConfig& start,
         const PidTuningConfig& config) {
        return tune_pid(default_registry(), backend, spec, start, config);
      },
      py::arg("backend"), py::arg("spec") = body::ArmSpec{},
      py::arg("start") = ArmControllerConfig{}, py::arg("config") = PidTuningConfig{},
      py::call_guard<py::gil_scoped_release>(),
      "Nelder-Mead search of the PID gains for reach speed and accuracy (paper 4.4).");
  m.def(
      "tuned_gains",
      [](const std::string& backend) {
        return ArmControllerConfig::for_backend(default_registry().info(backend));
      },
      py::arg("backend"),
      "The gains a backend declares as tuned for it (BackendDefaults.tuned \"pid.<dof>\"); the "
      "defaults for each DOF it leaves out.");
}

}  // namespace graspling::python
