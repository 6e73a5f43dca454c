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
           py::arg("max_output") = std::numeric_limits<double>::infinity(),
           "kp N m/rad, ki N m/(rad s), kd N m s/rad, integral_limit rad s, max_output N m.")
      .def_readwrite("kp", &PidGains::kp, "N m/rad: the proportional gain")
      .def_readwrite("ki", &PidGains::ki, "N m/(rad s): the integral gain")
      .def_readwrite("kd", &PidGains::kd, "N m s/rad: the derivative gain, on the measured rate")
      .def_readwrite("integral_limit", &PidGains::integral_limit,
                     "rad s: the largest |integral of the error| kept (anti-windup)")
      .def_readwrite("max_output", &PidGains::max_output,
                     "N m: the largest |torque|; the actuator's own limit applies on top");

  py::class_<ArmControllerConfig>(m, "ArmControllerConfig",
                                  "PID gains per motor DOF (digit joints share the closure's).")
      .def(py::init<>())
      .def_readwrite("gains", &ArmControllerConfig::gains,
                     "5 PidGains: shoulder yaw, pitch, elbow, forearm twist, closure");

  py::class_<ArmController>(m, "ArmController",
                            "One PID per hinge, driving the arm to a goal motor state.")
      .def(py::init<const body::HandArm&, const ArmControllerConfig&>(), py::arg("arm"),
           py::arg("config") = ArmControllerConfig{}, py::keep_alive<1, 2>(),
           "A controller of `arm` (kept alive by it); ConfigError for bad gains.")
      .def("set_goal", &ArmController::set_goal, py::arg("goal"),
           "Sets the goal motor state (rad; closure 0 .. 1; shape (5,)); ConfigError naming the "
           "DOF when one is out of its range.")
      .def("set_goal_clamped", &ArmController::set_goal_clamped, py::arg("goal"),
           "Sets the goal motor state (shape (5,)), clamping each DOF into its range.")
      .def_property_readonly("goal", &ArmController::goal,
                             "the goal motor state: rad (closure 0 .. 1), shape (5,)")
      .def("reset", &ArmController::reset, "Zeroes the integrators.")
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

  py::class_<ReachOptions>(m, "ReachOptions",
                           "When a reach ends: settled (every joint near its goal and slow for "
                           "hold_time) or timed out.")
      .def(py::init<>())
      .def_readwrite("timeout", &ReachOptions::timeout, "s of simulated time")
      .def_readwrite("tolerance", &ReachOptions::tolerance,
                     "rad: every arm joint and the mean digit joint this close to the goal...")
      .def_readwrite("velocity_tolerance", &ReachOptions::velocity_tolerance,
                     "rad/s: ...and slower than this...")
      .def_readwrite("hold_time", &ReachOptions::hold_time,
                     "s: ...for this long, to count as settled");

  py::class_<ReachResult>(m, "ReachResult", "The outcome of one reach (run_reach).")
      .def_readonly("goal", &ReachResult::goal,
                    "the goal motor state: rad (closure 0 .. 1), shape (5,)")
      .def_readonly("final_state", &ReachResult::final_state,
                    "the measured motor state at the end, shape (5,)")
      .def_readonly("final_error", &ReachResult::final_error, "goal - final_state, shape (5,)")
      .def_readonly("max_joint_error", &ReachResult::max_joint_error,
                    "rad: the largest |goal - angle| over every hinge of the arm at the end")
      .def_readonly("settled", &ReachResult::settled,
                    "whether the reach settled before the timeout")
      .def_readonly("settle_time", &ReachResult::settle_time,
                    "s from the start after which every joint stayed within tolerance; the full "
                    "duration if it never settled")
      .def_readonly("overshoot", &ReachResult::overshoot,
                    "rad (>= 0): the largest excursion past the goal per motor DOF (closure: the "
                    "mean of its joints), 5 values")
      .def_readonly("hand_position", &ReachResult::hand_position,
                    "m, world: the palm centre at the end, simulated, shape (3,)")
      .def_readonly("hand_position_fk", &ReachResult::hand_position_fk,
                    "m, world: the same from the core's forward kinematics, shape (3,)")
      .def_readonly("steps", &ReachResult::steps, "count of physics steps")
      .def_readonly("duration", &ReachResult::duration, "s simulated")
      .def_readonly("status", &ReachResult::status,
                    "the first non-ok step, if any (the reach stops there)");

  m.def("run_reach", &run_reach, py::arg("world"), py::arg("arm"), py::arg("controller"),
        py::arg("goal"), py::arg("options") = ReachOptions{},
        py::call_guard<py::gil_scoped_release>(),
        "Drives the arm to `goal` with the PID until it settles or times out. StaleIdError "
        "when the arm is not (or no longer wholly) in `world`, ConfigError when the controller "
        "drives another arm, ConcurrentUseError when another thread uses `world`.");

  py::class_<NelderMeadOptions>(m, "NelderMeadOptions",
                                "The budget and simplex of a Nelder-Mead search.")
      .def(py::init<>())
      .def_readwrite("max_evaluations", &NelderMeadOptions::max_evaluations,
                     "count of evaluations of the objective")
      .def_readwrite("initial_step", &NelderMeadOptions::initial_step,
                     "offset of the initial simplex's vertices, per coordinate (tune_pid's "
                     "coordinates are the gains' log-scales)")
      .def_readwrite(
          "tolerance", &NelderMeadOptions::tolerance,
          "stop when the simplex's values differ by less than this (the objective's unit)");

  py::class_<PidTuningConfig>(m, "PidTuningConfig", "How tune_pid scores and searches gains.")
      .def(py::init<>())
      .def_readwrite("goals", &PidTuningConfig::goals,
                     "count of random goal motor states per evaluation of the measure")
      .def_readwrite("seed", &PidTuningConfig::seed,
                     "of the goal stream (the same goals for every evaluation)")
      .def_readwrite("goal_margin", &PidTuningConfig::goal_margin,
                     "rad (closure: fraction) kept inside each range for goals")
      .def_readwrite("error_weight", &PidTuningConfig::error_weight,
                     "s/rad: the measure's price of accuracy (100: a 0.01 rad final error costs as "
                     "much as 1 s slower)")
      .def_readwrite("reach", &PidTuningConfig::reach, "each reach's options")
      .def_readwrite("search", &PidTuningConfig::search, "the search's budget and simplex size")
      .def_readwrite("world", &PidTuningConfig::world, "the worlds the reaches run in");

  py::class_<ReachMeasure>(
      m, "ReachMeasure",
      "Mean of settle time + error_weight x final joint error over the goals (s).")
      .def_readonly("value", &ReachMeasure::value,
                    "s: the mean over goals of settle time (the timeout if never) + error_weight x "
                    "the largest final joint error; lower is better")
      .def_readonly("mean_settle_time", &ReachMeasure::mean_settle_time, "s")
      .def_readonly("mean_max_joint_error", &ReachMeasure::mean_max_joint_error, "rad")
      .def_readonly("mean_overshoot", &ReachMeasure::mean_overshoot, "rad, over goals and DOFs")
      .def_readonly("settled", &ReachMeasure::settled, "count of goals that settled")
      .def_readonly("failed", &ReachMeasure::failed, "count of goals whose simulation failed")
      .def_readonly("goals", &ReachMeasure::goals, "count of goals reached for");

  py::class_<PidTuningResult>(m, "PidTuningResult", "What tune_pid found.")
      .def_readonly("before", &PidTuningResult::before, "the starting gains")
      .def_readonly("after", &PidTuningResult::after, "the best gains found")
      .def_readonly("measure_before", &PidTuningResult::measure_before,
                    "the measure of the starting gains")
      .def_readonly("measure_after", &PidTuningResult::measure_after,
                    "the measure of the best gains")
      .def_readonly("evaluations", &PidTuningResult::evaluations,
                    "count of evaluations of the measure")
      .def_readonly("best_by_evaluation", &PidTuningResult::best_by_evaluation,
                    "s: the best measure value after each evaluation");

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
