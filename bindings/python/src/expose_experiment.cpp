// graspling.experiment in Python: the trial, the episode, Stage 1 (reach-to-touch), Stage 2
// (reach-to-grasp), the experiment and its studies. Trials and evaluations release the GIL; a
// progress callback takes it back for each call, and checks for Ctrl-C there.
#include <functional>
#include <optional>

#include "common.hpp"

#include "graspling/backends.hpp"
#include "graspling/experiment/episode.hpp"
#include "graspling/experiment/experiment.hpp"
#include "graspling/experiment/grasp_ceiling.hpp"
#include "graspling/experiment/soak.hpp"
#include "graspling/experiment/speed_accuracy.hpp"
#include "graspling/experiment/stage1.hpp"
#include "graspling/experiment/stage2.hpp"
#include "graspling/experiment/trial.hpp"

namespace graspling::python {

using namespace experiment;

void expose_experiment(py::module_& m) {
  with_fields(
      py::class_<StateCheckConfig>(m, "StateCheckConfig",
                                   "The check of a trial's final state (m, m, rad): a state that "
                                   "fails it ends the trial failed."))
      .def(py::init<>());
  with_fields(py::class_<TrialConfig>(m, "TrialConfig", "How one trial runs (s, rad, rad/s)."))
      .def(py::init<>());

  py::enum_<TrialEnd>(m, "TrialEnd", "How a trial ended.")
      .value("settled", TrialEnd::settled, "the arm came to rest at its goal without a touch")
      .value("timeout", TrialEnd::timeout, "neither settled nor touched within the timeout")
      .value("touched", TrialEnd::touched, "touch_window after the first touch")
      .value("unseen", TrialEnd::unseen, "the retina did not see the target: no reach")
      .value("failed", TrialEnd::failed,
             "the simulation blew up (non-finite, runaway, torn pads): never learnt from");

  py::class_<PhaseCost>(m, "PhaseCost",
                        "One phase of a trial's wall clock: wall (s), engine (s of it inside the "
                        "backend's step), steps.")
      .def_readonly("wall", &PhaseCost::wall, "s of wall clock in all")
      .def_readonly("engine", &PhaseCost::engine, "s of it inside the backend's step")
      .def_readonly("steps", &PhaseCost::steps, "count of steps it simulated");
  py::class_<TrialCost>(m, "TrialCost", "A trial's wall clock by phase.")
      .def_readonly("build", &TrialCost::build,
                    "the fresh world with the hand/arm, pads and target")
      .def_readonly("reach", &TrialCost::reach,
                    "Stage 1's whole reach, or a Stage 2 reach until its grasp reflex triggers")
      .def_readonly("close", &TrialCost::close, "the hand closing until the test (or the end)")
      .def_readonly("test", &TrialCost::test, "the stable-grasp test");

  py::class_<TrialResult>(m, "TrialResult", "One trial's outcome; joint triples in rad.")
      .def_readonly("target_position", &TrialResult::target_position,
                    "m, world: where the target was presented, shape (3,)")
      .def_readonly("retina_location", &TrialResult::retina_location,
                    "the network's input: retina-centred (x, y normalised, z m), shape (3,)")
      .def_readonly("seen", &TrialResult::seen, "whether the retina saw the target")
      .def_readonly(
          "goal", &TrialResult::goal,
          "rad (shoulder yaw, pitch, elbow), shape (3,): the goal provider's goal (clamped)")
      .def_readonly(
          "reach_goal", &TrialResult::reach_goal,
          "rad (shoulder yaw, pitch, elbow), shape (3,): the PID's final goal, goal carried on by "
          "goal_extension (clamped; in Stage 2 the goal the perturbation is removed to)")
      .def_readonly("end", &TrialResult::end, "how the trial ended")
      .def_readonly("touched", &TrialResult::touched, "whether some frame had a non-zero reward")
      .def_readonly("best_reward", &TrialResult::best_reward,
                    "the highest reward of any frame (0: no touch)")
      .def_readonly("best_joints", &TrialResult::best_joints,
                    "rad (shoulder yaw, pitch, elbow), shape (3,): the joint angles in that frame")
      .def_readonly("best_time", &TrialResult::best_time, "s: when that frame was")
      .def_readonly("best_total_touch", &TrialResult::best_total_touch,
                    "N: the whole-hand touch in that frame")
      .def_readonly("best_target_position", &TrialResult::best_target_position,
                    "m, world: the target's centre in that frame, shape (3,); 0 without a touch")
      .def_readonly("best_retina_location", &TrialResult::best_retina_location,
                    "retina-centred (x, y normalised, z m) of the target in that frame, shape "
                    "(3,); 0 without a touch")
      .def_readonly("final_joints", &TrialResult::final_joints,
                    "rad (shoulder yaw, pitch, elbow), shape (3,): at the end")
      .def_readonly("closest_distance", &TrialResult::closest_distance,
                    "m: the smallest hand-target surface gap over the trial (0 from the first "
                    "touch on): the miss distance")
      .def_readonly(
          "closest_joints", &TrialResult::closest_joints,
          "rad (shoulder yaw, pitch, elbow), shape (3,): the joint angles at the closest approach")
      .def_readonly("closest_point_distance", &TrialResult::closest_point_distance,
                    "m: the smallest distance of the hand point from the presented target position")
      .def_readonly("target_max_shift", &TrialResult::target_max_shift,
                    "m: the largest distance the target's centre moved from where it was presented")
      .def_readonly("final_hand", &TrialResult::final_hand,
                    "m, world: the hand point at the end, shape (3,)")
      .def_readonly("steps", &TrialResult::steps, "count of physics steps")
      .def_readonly("duration", &TrialResult::duration, "s simulated")
      .def_readonly("final_state_hash", &TrialResult::final_state_hash,
                    "physics state hash of the world at the trial's end (after a grasp "
                    "trial's test); 0 when the target was unseen. A re-run on the same build "
                    "gives the same number.")
      .def_readonly("status", &TrialResult::status, "the first failed step, when end is failed")
      .def_readonly("failed_step", &TrialResult::failed_step, "the failed step's index, or -1")
      .def_readonly("pads_intact", &TrialResult::pads_intact, "False when the pad lattice tore")
      .def_readonly("state_problem", &TrialResult::state_problem,
                    "what the final-state check found wrong; empty when it passed or did not run")
      .def_readonly(
          "touched_before_failure", &TrialResult::touched_before_failure,
          "a failed trial touched before it failed (never learnt from, not counted as a touch)")
      .def_readonly("first_touch_time", &TrialResult::first_touch_time,
                    "s: the first touching frame (-1: no touch)")
      .def_readonly("exploration_noise", &TrialResult::exploration_noise,
                    "rad sd added to the goal (Stage 1 training trials)")
      .def_readonly("wall_time", &TrialResult::wall_time,
                    "s of wall clock, world building included")
      .def_readonly("build_time", &TrialResult::build_time,
                    "s of wall clock spent building the world")
      .def_readonly("cost", &TrialResult::cost,
                    "wall_time by phase, with the engine's part of each");

  // Held by shared_ptr: Stage 1, Stage 2 and every Episode share one setup, kept alive by each.
  py::class_<TrialSetup, std::shared_ptr<TrialSetup>>(
      m, "TrialSetup",
      "What every trial of a run shares: backend, hand/arm, target, retina, PID gains and the "
      "trial config. Immutable once made; Stage1.setup is the experiment's.")
      .def(py::init([](const std::string& backend,
                       std::optional<std::shared_ptr<body::ArmModel>> arm,
                       const scene::TargetSpec& target, const vision::RetinaSpec& retina,
                       const TrialConfig& config) {
             if (!arm || !*arm) arm = std::make_shared<body::ArmModel>(body::ArmModel::create({}));
             return std::make_shared<TrialSetup>(
                 TrialSetup::create(default_registry(), backend, *arm, target, retina, config));
           }),
           py::arg("backend") = std::string("bullet"), py::arg("arm") = py::none(),
           py::arg("target") = scene::TargetSpec{}, py::arg("retina") = vision::RetinaSpec{},
           py::arg("config") = TrialConfig{},
           "Validates everything; the PID gains are the backend's tuned ones and solver "
           "iterations 0 become the backend's default. BackendError for an unknown backend, "
           "ConfigError naming a bad field.")
      .def_readonly("backend", &TrialSetup::backend, "the registry key ('bullet', 'ode')")
      .def_property_readonly(
          "arm", [](const TrialSetup& s) { return std::const_pointer_cast<body::ArmModel>(s.arm); },
          "the hand/arm")
      .def_readonly("target", &TrialSetup::target, "the presented object")
      .def_readonly("retina", &TrialSetup::retina, "the camera")
      .def_readonly("pid", &TrialSetup::pid, "the PID gains (tuned for the backend)")
      .def_readonly("config", &TrialSetup::config,
                    "how each trial runs (solver iterations resolved)");

  m.def(
      "default_solver_iterations",
      [](const std::string& backend) {
        return default_solver_iterations(default_registry(), backend);
      },
      py::arg("backend"),
      "The solver iterations a trial's world gets on `backend` when the config leaves them "
      "to it (TrialConfig.world.solver_iterations 0), as the backend declares them: Bullet 30, "
      "ODE 20.");

  py::enum_<NoiseClock>(m, "NoiseClock", "What the exploration noise schedule counts.")
      .value("trials", NoiseClock::trials, "training trials done")
      .value("touches", NoiseClock::touches,
             "rewarded training trials so far: the noise falls as competence grows");

  with_fields(
      py::class_<Stage1Config>(m, "Stage1Config", "Every number of Stage 1 (docs/experiment.md)."))
      .def(py::init<>())
      .def_readwrite("seed", &Stage1Config::seed,
                     "the run's seed: targets, initial weights, noise, training order")
      .def_readwrite("retina", &Stage1Config::retina, "the camera")
      .def_readwrite("threads", &Stage1Config::threads,
                     "count of threads for training (run_batch) and held-out evaluation")
      .def(
          "validate", [](const Stage1Config& c) { validate(c); },
          "Checks every field; ConfigError naming it.");

  py::class_<Evaluation>(m, "Evaluation", "Noise-free reaches to held-out targets (cm).")
      .def_readonly("targets", &Evaluation::targets, "count of held-out targets")
      .def_readonly("touched", &Evaluation::touched, "count of them touched")
      .def_readonly("success_rate", &Evaluation::success_rate, "fraction: touched / targets")
      .def_readonly("rmse_cm", &Evaluation::rmse_cm,
                    "cm: the RMS closest approach over all targets")
      .def_readonly("miss_mean_cm", &Evaluation::miss_mean_cm,
                    "cm: the mean hand-target gap of the misses (not touched, not failed)")
      .def_readonly("miss_sd_cm", &Evaluation::miss_sd_cm,
                    "cm: its sample sd (0 with fewer than 2 misses)")
      .def_readonly("failed", &Evaluation::failed,
                    "count of trials whose simulation blew up (not touched)")
      .def_readonly("touched_then_failed", &Evaluation::touched_then_failed,
                    "count of those that touched before the blow-up")
      .def_readonly("wall_time", &Evaluation::wall_time, "s")
      .def_readonly("results", &Evaluation::results, "one TrialResult per target, in target order");

  py::class_<CurvePoint>(m, "CurvePoint",
                         "One learning-curve point: held-out reaches after `trials` training "
                         "trials.")
      .def_readonly("trials", &CurvePoint::trials, "count of training trials done")
      .def_readonly("rmse_cm", &CurvePoint::rmse_cm,
                    "cm: the RMS closest approach over the curve's held-out targets")
      .def_readonly("success_rate", &CurvePoint::success_rate, "fraction of them touched");

  py::class_<Stage1Report>(m, "Stage1Report", "A whole Stage 1 run's numbers.")
      .def_readonly("backend", &Stage1Report::backend, "the backend's name")
      .def_readonly("trials", &Stage1Report::trials, "count of training trials")
      .def_readonly("rewarded_trials", &Stage1Report::rewarded_trials,
                    "count of training trials that touched (and trained)")
      .def_readonly("failed_trials", &Stage1Report::failed_trials,
                    "count of training trials whose simulation blew up")
      .def_readonly("curve", &Stage1Report::curve, "the learning curve's points")
      .def_readonly("final_evaluation", &Stage1Report::final_evaluation,
                    "the held-out evaluation at the end")
      .def_readonly("training_wall_time", &Stage1Report::training_wall_time,
                    "s: training trials only")
      .def_readonly("wall_time", &Stage1Report::wall_time, "s: everything");

  py::class_<Stage1>(m, "Stage1", "Stage 1, reaching to touch (paper §5): its mutable state.")
      .def(py::init([](const Stage1Config& c, const std::string& backend) {
             return Stage1::create(c, default_registry(), backend);
           }),
           py::arg("config") = Stage1Config{}, py::arg("backend") = std::string("bullet"),
           "Validates the config and builds the setup on `backend`.")
      .def_property_readonly("config", &Stage1::config, "Stage 1's config")
      .def_property_readonly(
          "setup",
          [](const Stage1& s) { return std::const_pointer_cast<TrialSetup>(s.setup_ptr()); },
          "The trial setup its trials share (for an Episode).")
      .def_property_readonly("network", &Stage1::network, py::return_value_policy::copy,
                             "a copy of the reach network")
      .def_property_readonly("buffer", &Stage1::buffer, py::return_value_policy::copy,
                             "a copy of the training buffer")
      .def_property_readonly("trials_done", &Stage1::trials_done, "count of training trials run")
      .def_property_readonly("rewarded_trials", &Stage1::rewarded_trials,
                             "count of training trials that touched")
      .def_property_readonly("failed_trials", &Stage1::failed_trials,
                             "count of training trials whose simulation blew up")
      .def("noise_at", &Stage1::noise_at, py::arg("t"),
           "rad sd: the noise schedule at clock value `t` (trials or touches: noise_clock).")
      .def("next_noise", &Stage1::next_noise,
           "rad sd: the exploration noise of the next training trial.")
      .def("curriculum_radius", &Stage1::curriculum_radius, py::arg("trial"),
           "rad: how far from the rest pose (yaw, pitch, elbow) training trial `trial`'s "
           "target may lie under the curriculum (inf when it is off or over).")
      .def("training_target", &Stage1::training_target, py::arg("trial"),
           py::return_value_policy::copy,
           "The target of training trial `trial` (the training stream, under the curriculum).")
      .def("held_out_targets", &Stage1::held_out_targets, py::arg("n"),
           "The first `n` targets of the held-out test stream.")
      .def("run_trial", &Stage1::run_trial, py::call_guard<py::gil_scoped_release>(),
           "Runs the next training trial (network goal + noise, reach, log the best frame, "
           "train after a touch).")
      .def(
          "state_bytes", [](const Stage1& s) { return py::bytes(s.state_bytes()); },
          "The learning state (network, buffer, streams, counters) as checksummed bytes.")
      .def(
          "restore",
          [](Stage1& s, const py::bytes& b, const std::string& source) {
            s.restore(std::string(b), source);
          },
          py::arg("bytes"), py::arg("source") = std::string("<bytes>"),
          "Puts back state_bytes(); FormatError naming `source` for damaged or foreign bytes.")
      .def(
          "evaluate",
          [](const Stage1& s, const std::vector<scene::TargetSample>& targets, int threads) {
            return interruptible([&](const std::atomic<bool>* cancel) {
              return s.evaluate(targets, threads, cancel);
            });
          },
          py::arg("targets"), py::arg("threads") = 2,
          "Noise-free reaches to `targets` with the current network on `threads` threads; "
          "changes nothing. Ctrl-C stops it (KeyboardInterrupt).")
      .def(
          "run",
          [](Stage1& s, py::object progress) {
            // Always called back, so Ctrl-C interrupts between trials (KeyboardInterrupt; the
            // trials run so far stay learnt).
            std::function<void(int, const TrialResult&)> cb = [progress](int i,
                                                                         const TrialResult& r) {
              py::gil_scoped_acquire gil;
              if (PyErr_CheckSignals() != 0) throw py::error_already_set();
              if (!progress.is_none()) progress(i, r);
            };
            py::gil_scoped_release release;
            return s.run(cb);
          },
          py::arg("progress") = py::none(),
          "The remaining training trials and the learning curve; progress(i, result) after each.");

  // ---- Stage 2 and the whole experiment ----
  py::enum_<ArmAtReflex>(m, "ArmAtReflex", "What the arm does once the grasp reflex triggered.")
      .value("reach_on", ArmAtReflex::reach_on,
             "the reach goes on to the plain goal (perturbation removed) while the hand closes")
      .value("stop", ArmAtReflex::stop, "the arm holds where it is while the hand closes")
      .value("until_palm", ArmAtReflex::until_palm,
             "the reach goes on until the palm touches the target, then the arm holds");
  with_fields(
      py::class_<GraspTrialConfig>(
          m, "GraspTrialConfig", "What a Stage 2 trial adds: perturbation removal, reflex, test."))
      .def(py::init<>());

  py::class_<GraspTrialResult>(m, "GraspTrialResult",
                               "How a Stage 2 trial went (rad, s, N, m); `reach` holds the "
                               "Stage 1 fields.")
      .def_readonly("reach", &GraspTrialResult::reach,
                    "the Stage 1 part: target, retina, goal, end, best frame, closest approach, "
                    "steps (the grasp test included), failure")
      .def_readonly("perturbation", &GraspTrialResult::perturbation,
                    "rad (shoulder yaw, pitch, elbow), shape (3,): as applied")
      .def_readonly("removal_time", &GraspTrialResult::removal_time,
                    "s: when the perturbation was removed (-1: never applied)")
      .def_readonly("reflex_triggered", &GraspTrialResult::reflex_triggered,
                    "whether the grasp reflex triggered")
      .def_readonly("reflex_time", &GraspTrialResult::reflex_time,
                    "s: when the reflex triggered (-1: never)")
      .def_readonly("reflex_part", &GraspTrialResult::reflex_part,
                    "the hand part that pressed hardest when the reflex triggered "
                    "(TouchSystem.part_names); empty when it never did")
      .def_readonly("reflex_joints", &GraspTrialResult::reflex_joints,
                    "rad (shoulder yaw, pitch, elbow), shape (3,): when the reflex triggered; 0 "
                    "when it never did")
      .def_readonly("reflex_location", &GraspTrialResult::reflex_location,
                    "retina-centred (x, y normalised, z m) of the target then, shape (3,); 0 when "
                    "the reflex never triggered")
      .def_readonly(
          "seated", &GraspTrialResult::seated,
          "whether the palm felt the target (touch above the reflex threshold) at some frame")
      .def_readonly("seated_time", &GraspTrialResult::seated_time,
                    "s: the first such frame (-1: never)")
      .def_readonly(
          "seated_joints", &GraspTrialResult::seated_joints,
          "rad (shoulder yaw, pitch, elbow), shape (3,): at that first frame; 0 when never seated")
      .def_readonly("seated_location", &GraspTrialResult::seated_location,
                    "retina-centred (x, y normalised, z m) of the target then, shape (3,); 0 when "
                    "never seated")
      .def_readonly("opposition", &GraspTrialResult::opposition,
                    "whether some frame had an opposition touch")
      .def_readonly("tested", &GraspTrialResult::tested,
                    "whether the stable-grasp test ran (opposition held after closing)")
      .def_readonly("thumb_touch_closed", &GraspTrialResult::thumb_touch_closed,
                    "N: the thumb pad's touch when the hand had closed (0 without a reflex)")
      .def_readonly(
          "finger_touch_closed", &GraspTrialResult::finger_touch_closed,
          "N: the strongest finger pad's touch when the hand had closed (0 without a reflex)")
      .def_readonly(
          "target_shift_closed", &GraspTrialResult::target_shift_closed,
          "m: how far the target then was from where it was presented (0 without a reflex)")
      .def_readonly("hand_to_axis_closed", &GraspTrialResult::hand_to_axis_closed,
                    "m: from the hand point to the target's axis when the hand had closed (0 "
                    "without a reflex)")
      .def_readonly("max_deviation", &GraspTrialResult::max_deviation,
                    "m: the largest pad-cube deviation from rest in the reach")
      .def_readonly("grasped", &GraspTrialResult::grasped, "whether the test found a stable grasp")
      .def_readonly("test", &GraspTrialResult::test, "the grasp test's details, when tested")
      .def_readonly(
          "reward", &GraspTrialResult::reward,
          "the trial's reward: the best frame's graded reward, or stable_reward for a stable grasp")
      .def_property_readonly(
          "outcome", [](const GraspTrialResult& r) { return outcome(r); },
          "one word for how it ended: 'grasped', 'dropped', 'no_opposition', 'touched', "
          "'settled', 'timeout', 'failed' or 'unseen'")
      .def_property_readonly(
          "failure", [](const GraspTrialResult& r) { return to_string(grasp_failure(r)); },
          "'grasped', or the first thing that went wrong (one of GRASP_FAILURES)");

  py::enum_<PerturbationRule>(m, "PerturbationRule",
                              "What the perturbation network learns from (Stage2Config).")
      .value("rewarded_choices", PerturbationRule::rewarded_choices,
             "the paper's: rewarded trials log an item; each bank learns the chosen value's "
             "bump")
      .value("outcomes", PerturbationRule::outcomes,
             "every trial logs an item; each bank learns whether the chosen value reached "
             "min_reward");
  py::enum_<ReachTarget>(m, "ReachTarget",
                         "What the reach network learns from a Stage 2 grasp (Stage2Config).")
      .value("held", ReachTarget::held, "the arm state that held the target")
      .value("unextended", ReachTarget::unextended,
             "the goal whose extension (goal_extension) is the held state");
  py::enum_<ReachFrame>(m, "ReachFrame",
                        "Which frame of a Stage 2 grasp the reach network learns (Stage2Config).")
      .value("held", ReachFrame::held, "when the hand had closed on the target")
      .value("seated", ReachFrame::seated, "the first frame the palm felt the target")
      .value("reflex", ReachFrame::reflex, "when the grasp reflex triggered");
  py::enum_<ReachLocation>(m, "ReachLocation",
                           "Which retina location Stage 2's reach network pairs with an arm state "
                           "(Stage2Config).")
      .value("presented", ReachLocation::presented,
             "where the target was presented, as the retina saw it before the reach")
      .value("at_frame", ReachLocation::at_frame,
             "where the retina saw the target in the frame whose arm state is learnt");
  py::enum_<PerturbationInput>(m, "PerturbationInput",
                               "What the perturbation network takes as the input of the items "
                               "it learns (Stage2Config).")
      .value("logged_goal", PerturbationInput::logged_goal,
             "the goal arm state of the trial that logged the item")
      .value("current_goal", PerturbationInput::current_goal,
             "the goal the reach network gives now for where that trial's target was seen");
  py::enum_<GoalSource>(m, "GoalSource", "Where a Stage 2 trial's goal comes from (Stage2Config).")
      .value("network", GoalSource::network, "the reach network, from what the retina saw")
      .value("own", GoalSource::own,
             "the target's own motor state (the reach network neither acts nor learns)");

  with_fields(
      py::class_<Stage2Config>(m, "Stage2Config", "Every number of Stage 2 (docs/experiment.md)."))
      .def(py::init<>())
      .def_readwrite("threads", &Stage2Config::threads,
                     "count of threads for the grid evaluation and for a batch's trials")
      .def(
          "validate", [](const Stage2Config& c) { validate(c); },
          "Checks every field; ConfigError naming it.");

  py::class_<GraspEvaluation>(m, "GraspEvaluation",
                              "A grid evaluation: noise-free grasp trials with or without the "
                              "perturbation; rates are fractions of the targets.")
      .def_readonly("perturbed", &GraspEvaluation::perturbed,
                    "whether the network's perturbation was applied")
      .def_readonly("targets", &GraspEvaluation::targets, "count of grid locations")
      .def_readonly("grasped", &GraspEvaluation::grasped, "count of stable grasps")
      .def_readonly("opposition", &GraspEvaluation::opposition,
                    "count of trials with an opposition touch")
      .def_readonly("touched", &GraspEvaluation::touched, "count of trials with any touch")
      .def_readonly("failed", &GraspEvaluation::failed, "count of trials whose simulation blew up")
      .def_readonly("grasp_success_rate", &GraspEvaluation::grasp_success_rate,
                    "fraction: grasped / targets")
      .def_readonly("opposition_touch_rate", &GraspEvaluation::opposition_touch_rate,
                    "fraction: opposition / targets")
      .def_readonly("touch_rate", &GraspEvaluation::touch_rate, "fraction: touched / targets")
      .def_readonly("wall_time", &GraspEvaluation::wall_time, "s")
      .def_readonly("sim_steps", &GraspEvaluation::sim_steps,
                    "count of physics steps over all trials")
      .def_readonly("locations", &GraspEvaluation::locations, "the grid, in order")
      .def_readonly("results", &GraspEvaluation::results, "one GraspTrialResult per location");

  py::class_<Stage2>(m, "Stage2",
                     "Stage 2, reaching to grasp (paper §6): both networks, both buffers and the "
                     "random streams, continuing from a Stage 1.")
      .def(py::init([](const Stage1& stage1, const Stage2Config& c) {
             return Stage2::create(c, stage1);
           }),
           py::arg("stage1"), py::arg("config") = Stage2Config{},
           "Takes copies of Stage 1's setup, sampler, reach network and buffer; validates the "
           "config (ConfigError naming the field).")
      .def_property_readonly("config", &Stage2::config, "Stage 2's config")
      .def_property_readonly(
          "setup",
          [](const Stage2& s) { return std::const_pointer_cast<TrialSetup>(s.setup_ptr()); },
          "The trial setup its trials share (Stage 1's; for an Episode).")
      .def_property_readonly("reach_network", &Stage2::reach_network, py::return_value_policy::copy,
                             "a copy of the reach network")
      .def_property_readonly("perturbation_network", &Stage2::perturbation_network,
                             py::return_value_policy::copy, "a copy of the perturbation network")
      .def_property_readonly("reach_buffer", &Stage2::reach_buffer, py::return_value_policy::copy,
                             "a copy of the reach network's buffer")
      .def_property_readonly("perturbation_buffer", &Stage2::perturbation_buffer,
                             py::return_value_policy::copy,
                             "a copy of the perturbation network's buffer")
      .def("perturbation_items", &Stage2::perturbation_items,
           "The items the perturbation network would be trained on now, each input a goal.")
      .def_property_readonly("trials_done", &Stage2::trials_done, "count of training trials run")
      .def_property_readonly("rewarded_trials", &Stage2::rewarded_trials,
                             "count of training trials whose reward reached min_reward")
      .def_property_readonly("opposition_trials", &Stage2::opposition_trials,
                             "count of training trials with an opposition touch")
      .def_property_readonly("stable_trials", &Stage2::stable_trials,
                             "count of training trials with a stable grasp")
      .def_property_readonly("failed_trials", &Stage2::failed_trials,
                             "count of training trials whose simulation blew up")
      .def_property_readonly("learning_time", &Stage2::learning_time,
                             "s of wall clock spent learning since made or restored")
      .def("noise_at", &Stage2::noise_at, py::arg("trial"),
           "Activity units (sd of the noise on the perturbation banks): the exploration noise of "
           "training trial `trial`, counted from the end of reach_phase.")
      .def("learning_rate_at", &Stage2::learning_rate_at, py::arg("trial"),
           "Per unit reward: the perturbation network's learning rate for training trial "
           "`trial` (train.learning_rate times learning_rate_factor).")
      .def("training_target", &Stage2::training_target, py::arg("trial"),
           py::return_value_policy::copy,
           "The target of training trial `trial` (Stage 2's own training stream).")
      .def("grid", &Stage2::grid, "The evaluation grid's targets, in order.")
      .def("run_trial", &Stage2::run_trial, py::call_guard<py::gil_scoped_release>(),
           "Runs the next training trial and learns from it.")
      .def(
          "run_batch",
          [](Stage2& s, int max_trials) {
            if (max_trials < 1)
              throw ConfigError("Stage2.run_batch.max_trials",
                                "must be at least 1, got " + std::to_string(max_trials));
            py::gil_scoped_release release;
            return s.run_batch(max_trials);
          },
          py::arg("max_trials") = 1,
          "The next trials (at most max_trials; fewer at the end), side by side on "
          "config.threads threads with the numbers of one at a time.")
      .def_property_readonly("speculative_trials", &Stage2::speculative_trials,
                             "count of trials run_batch started ahead (batch 1) since made or "
                             "restored")
      .def_property_readonly("discarded_trials", &Stage2::discarded_trials,
                             "count of those it cancelled or discarded")
      .def(
          "evaluate",
          [](const Stage2& s, const std::vector<scene::TargetSample>& targets, bool perturbed,
             int threads) {
            return interruptible([&](const std::atomic<bool>* cancel) {
              return s.evaluate(targets, perturbed, threads, cancel);
            });
          },
          py::arg("targets"), py::arg("perturbed") = true, py::arg("threads") = 2,
          "Noise-free grasp trials at `targets`, with the network's perturbation or none. "
          "Ctrl-C stops it (KeyboardInterrupt).")
      .def(
          "state_bytes", [](const Stage2& s) { return py::bytes(s.state_bytes()); },
          "The learning state as checksummed bytes.")
      .def(
          "restore",
          [](Stage2& s, const py::bytes& b, const std::string& source) {
            s.restore(std::string(b), source);
          },
          py::arg("bytes"), py::arg("source") = std::string("<bytes>"),
          "Puts back state_bytes(); FormatError naming `source` for damaged or foreign bytes.");

  py::class_<Episode::Body>(m, "EpisodeBody",
                            "One body of an Episode's world as built: what a viewer draws.")
      .def_readonly("id", &Episode::Body::id, "its id in the episode's world")
      .def_readonly("slot", &Episode::Body::slot, "its row in Episode.body_states")
      .def_readonly("name", &Episode::Body::name, "the name it was built with")
      .def_readonly("shape", &Episode::Body::shape, "its collision shape, in its body frame")
      .def_readonly("motion", &Episode::Body::motion, "dynamic, kinematic or static")
      .def("__repr__", [](const Episode::Body& b) {
        return "EpisodeBody(" + std::to_string(b.slot) + ", '" + b.name + "')";
      });

  py::class_<Episode>(
      m, "Episode",
      "One trial's world that the caller drives, built as a trial builds it (fresh world, hand "
      "at rest, target presented at `where`, the retina's look taken). Finish it as a trial "
      "(reach_to_touch, reach_to_grasp: the same numbers as Stage 1's and Stage 2's trials) or "
      "step it (set_goal, step, and read touch, motor_state, reward). Not thread-safe.")
      .def(py::init([](std::shared_ptr<TrialSetup> setup, const scene::TargetSample& where,
                       std::optional<scene::PresenterConfig> presenter) {
             return Episode(std::move(setup), where, presenter ? &*presenter : nullptr);
           }),
           py::arg("setup"), py::arg("where"), py::arg("presenter") = py::none(),
           "presenter: how the target is held (None: the setup's trial config's; Stage 2's "
           "trials use GraspTrialConfig.presenter).")
      .def_property_readonly("where", &Episode::where, "where the target was presented")
      .def_property_readonly("seen", &Episode::seen, "whether the retina saw the target")
      .def_property_readonly("retina_location", &Episode::retina_location,
                             "retina-centred (x, y normalised, z m), shape (3,); 0 when unseen")
      .def("reach_to_touch", &Episode::reach_to_touch, py::arg("goal"),
           py::call_guard<py::gil_scoped_release>(),
           "The rest of a Stage 1 trial to `goal` (shoulder yaw, pitch, elbow; rad, shape (3,)).")
      .def("reach_to_grasp", &Episode::reach_to_grasp, py::arg("config"), py::arg("goal"),
           py::arg("perturbation"), py::call_guard<py::gil_scoped_release>(),
           "The rest of a Stage 2 trial to `goal` with `perturbation` (rad, shape (3,) each).")
      .def("set_goal", &Episode::set_goal, py::arg("goal"),
           "The PID's goal motor state, shape (5,): shoulder yaw, pitch, elbow, twist (rad), "
           "closure (0 open .. 1 closed); clamped into the joints' ranges.")
      .def_property_readonly("goal", &Episode::goal, "the goal as clamped, shape (5,)")
      .def(
          "step",
          [](Episode& e, int n) {
            if (n < 1)
              throw ConfigError("Episode.step.n", "must be at least 1, got " + std::to_string(n));
            py::gil_scoped_release release;
            physics::StepStatus st;
            for (int i = 0; i < n && !e.over(); ++i) st = e.step();
            return st;
          },
          py::arg("n") = 1,
          "n physics steps under the PID (fewer if one fails); the last step's status.")
      .def_property_readonly("failed", &Episode::failed,
                             "a step failed (engine trouble or torn pads): the episode is over")
      .def_property_readonly("over", &Episode::over,
                             "whether nothing more can be done: finished as a trial, tested, or "
                             "failed")
      .def_property_readonly("steps", &Episode::steps, "count of physics steps so far")
      .def_property_readonly("time", &Episode::time, "s simulated since the presentation")
      .def_property_readonly("time_step", &Episode::time_step, "s")
      .def_property_readonly("motor_state", &Episode::motor_state,
                             "rad (closure: fraction), shape (5,)")
      .def_property_readonly("motor_rate", &Episode::motor_rate, "rad/s (closure: 1/s), shape (5,)")
      .def_property_readonly("touch", &Episode::touch, py::return_value_policy::reference_internal,
                             "this frame's touch readings (live views: copy to keep)")
      .def("reward", &Episode::reward, "this frame's graded tactile reward (Stage 2's)")
      .def("whole_hand_reward", &Episode::whole_hand_reward,
           "this frame's Stage 1 reward: the whole hand's touch, graded as a touch")
      .def_property_readonly("target_pose", &Episode::target_pose, "the target's pose this frame")
      .def_property_readonly("hand_point", &Episode::hand_point, "m, world, shape (3,)")
      .def_property_readonly("target_shift", &Episode::target_shift,
                             "m from where the target was presented")
      .def("test_grasp", &Episode::test_grasp, py::arg("config") = touch::GraspTestConfig{},
           py::call_guard<py::gil_scoped_release>(),
           "The stable-grasp test from this frame (release, lift); the episode is over after.")
      .def("bodies", &Episode::bodies,
           "Every live body of the world (arm links, phalanges, pad cubes, target, presenter), "
           "in slot order.")
      .def_property_readonly("body_states", &Episode::body_states,
                             py::return_value_policy::reference_internal,
                             "this frame's body poses and velocities, one row per slot (a live "
                             "view: copy to keep)")
      .def(
          "watch",
          [](Episode& e, std::optional<std::function<void()>> observer, int every_steps) {
            e.watch(observer ? std::move(*observer) : std::function<void()>{}, every_steps);
          },
          py::arg("observer"), py::arg("every_steps") = 1,
          "Calls observer() after every `every_steps`-th physics step from now on, also inside "
          "reach_to_touch, reach_to_grasp and test_grasp; None stops. It may read the episode "
          "but not change it; an exception it raises ends the call that was stepping.");

  with_fields(py::class_<ExperimentConfig>(
                  m, "ExperimentConfig",
                  "The whole experiment's config; its JSON form is the config file."))
      .def(py::init<>())
      .def_static("from_json", &config_from_json, py::arg("text"),
                  py::arg("source") = std::string("<string>"),
                  py::arg("base_dir") = std::filesystem::path(),
                  "Parses a config file's text; ConfigError naming the key for an unknown key, "
                  "a wrong type or a value out of range. A relative mesh path is taken from "
                  "base_dir when given, else from the working folder.")
      .def_static(
          "load", [](const std::filesystem::path& p) { return load_config(p); }, py::arg("path"),
          "Reads and parses a config file (ConfigError naming the file or the key); a "
          "relative mesh path in it is resolved from the file's folder.")
      .def("resolved_stage1", &ExperimentConfig::resolved_stage1,
           "Stage 1's config with the run's seed and threads applied.")
      .def("resolved_stage2", &ExperimentConfig::resolved_stage2,
           "Stage 2's config with the run's threads applied.")
      .def(
          "to_json", [](const ExperimentConfig& c) { return to_json(c); },
          "Every key with its value, as indented JSON: a complete config file.")
      .def(
          "validate", [](const ExperimentConfig& c) { validate(c); },
          "Checks every key, and every check the stages' components make when built.");
  m.attr("MAX_CONFIG_BYTES") = kMaxConfigBytes;
  m.def("config_reference", &config_reference,
        "Every key of a config file with its default, unit, range and meaning, as Markdown "
        "(from the config schema; docs/config-reference.md is this text).");

  py::class_<Progress>(m, "Progress", "One progress event of run_experiment.")
      .def_readonly("phase", &Progress::phase,
                    "'stage1', 'stage1-curve', 'stage1-eval', 'stage2', 'stage2-eval' or "
                    "'stage2-eval-unperturbed'")
      .def_readonly("done", &Progress::done, "count of the phase's items done")
      .def_readonly("total", &Progress::total, "count of the phase's items")
      .def("__repr__", [](const Progress& p) {
        return "<Progress " + p.phase + " " + std::to_string(p.done) + "/" +
               std::to_string(p.total) + ">";
      });

  py::class_<RunOptions>(m, "RunOptions", "Where and how run_experiment writes its run.")
      .def(py::init<>())
      .def_readwrite("out_dir", &RunOptions::out_dir, "the run's folder")
      .def_readwrite(
          "resume", &RunOptions::resume,
          "continue the run in out_dir from its checkpoint (its config and backend must match)")
      .def_readwrite("force", &RunOptions::force, "overwrite out_dir's files of another run")
      .def_readwrite("stop_after", &RunOptions::stop_after,
                     "count of training trials (both stages, resumes included) after which to stop "
                     "as if interrupted; -1 runs to the end")
      .def_readwrite("folder_locked", &RunOptions::folder_locked,
                     "the caller holds out_dir's .graspling.lock already (otherwise the run "
                     "takes it; a folder another run holds is an OutputError)");

  m.def(
      "run_experiment",
      [](const ExperimentConfig& c, const std::string& backend, RunOptions o, py::object progress) {
        // Always called back, so Ctrl-C interrupts between trials (the checkpoint of the
        // last finished trial stays) even without a progress function.
        o.progress = [progress](const Progress& p) {
          py::gil_scoped_acquire gil;
          if (PyErr_CheckSignals() != 0) throw py::error_already_set();
          if (!progress.is_none()) progress(p);
        };
        py::gil_scoped_release release;
        return run_experiment(c, default_registry(), backend, o);
      },
      py::arg("config"), py::arg("backend"), py::arg("options"), py::arg("progress") = py::none(),
      "Runs (or resumes) both stages into options.out_dir; returns report.json's text.");
  py::enum_<RunPhase>(m, "RunPhase", "A run's phases, in order; `done` once all have run.")
      .value("stage1_training", RunPhase::stage1_training,
             "Stage 1's trials, with its learning curve")
      .value("stage1_eval", RunPhase::stage1_eval, "Stage 1's held-out evaluation")
      .value("stage2_training", RunPhase::stage2_training, "Stage 2's trials")
      .value("stage2_eval", RunPhase::stage2_eval, "the grid, with the learnt perturbation")
      .value("stage2_eval_unperturbed", RunPhase::stage2_eval_unperturbed, "the grid, without it")
      .value("stage2_ceiling", RunPhase::stage2_ceiling,
             "the grasp ceiling per grid point (Stage2Config.ceiling)")
      .value("done", RunPhase::done, "every phase has run");
  // The phase methods release the GIL; progress takes it back for each call (and lets
  // Ctrl-C interrupt between trials, the last finished trial's checkpoint kept).
  auto with_progress = [](RunOptions o, py::object progress) {
    o.progress = [progress](const Progress& p) {
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (!progress.is_none()) progress(p);
    };
    return o;
  };
  py::class_<Experiment>(
      m, "Experiment",
      "The experiment driver phase by phase (run_experiment is Experiment(...).run()). Making "
      "one validates the config, locks and opens the folder (fresh, or resumed from its "
      "checkpoint); each phase method runs its phase when the run stands at it, checkpoints, "
      "and moves on; a phase already run is a no-op, one not reached a PhaseError.")
      .def(py::init([with_progress](const ExperimentConfig& c, const std::string& backend,
                                    RunOptions o, py::object progress) {
             RunOptions opts = with_progress(std::move(o), std::move(progress));
             py::gil_scoped_release release;
             return Experiment(c, default_registry(), backend, std::move(opts));
           }),
           py::arg("config"), py::arg("backend"), py::arg("options"),
           py::arg("progress") = py::none(),
           "Validates the config, locks and opens options.out_dir (fresh, or resumed); "
           "progress(Progress) after every trial and evaluation.")
      .def_property_readonly("phase", &Experiment::phase, "the phase the run stands at")
      .def("train_stage1", &Experiment::train_stage1, py::call_guard<py::gil_scoped_release>(),
           "Stage 1's trials and learning curve; False when stopped by options.stop_after.")
      .def("evaluate_stage1", &Experiment::evaluate_stage1,
           py::call_guard<py::gil_scoped_release>(), "Stage 1's held-out evaluation.")
      .def("train_stage2", &Experiment::train_stage2, py::call_guard<py::gil_scoped_release>(),
           "Stage 2's trials; False when stopped by options.stop_after.")
      .def("evaluate_grid", &Experiment::evaluate_grid, py::arg("perturbed"),
           py::call_guard<py::gil_scoped_release>(),
           "The grid with the learnt perturbation (perturbed=True, first) or without it.")
      .def("find_ceiling", &Experiment::find_ceiling, py::call_guard<py::gil_scoped_release>(),
           "The grasp ceiling per grid point, when stage2.ceiling is on.")
      .def("write_report", &Experiment::write_report, py::call_guard<py::gil_scoped_release>(),
           "Writes report.json as the run stands (partial before done); returns its text.")
      .def("run", &Experiment::run, py::call_guard<py::gil_scoped_release>(),
           "Every phase not yet run, in order, then the report.")
      .def_property_readonly("config", &Experiment::config,
                             py::return_value_policy::reference_internal,
                             "the run's config as it runs: the backend's solver iterations "
                             "filled in")
      .def_property_readonly("stage1", &Experiment::stage1,
                             py::return_value_policy::reference_internal,
                             "Stage 1's state (its network, buffer, counters) as the run stands.")
      .def_property_readonly("stage2", &Experiment::stage2,
                             py::return_value_policy::reference_internal,
                             "Stage 2's state as the run stands; None before Stage 2 began.");

  // ---- the grasp ceiling (grasp_ceiling.hpp) ----
  py::class_<GraspCeilingConfig>(
      m, "GraspCeilingConfig",
      "How the grasp-ceiling search runs: candidates per arm DOF "
      "over [-span, span] rad around center, tried by distance from it, center first.")
      .def(py::init<>())
      .def_readwrite("points", &GraspCeilingConfig::points,
                     "count of candidates per arm DOF (shoulder yaw, pitch, elbow), spread evenly "
                     "over [-span, span]")
      .def_readwrite("span", &GraspCeilingConfig::span,
                     "rad: the largest perturbation tried per DOF")
      .def_readwrite("center", &GraspCeilingConfig::center,
                     "rad: the perturbation the candidates are spread around (yaw, pitch, elbow)")
      .def_readwrite("stop_at_first", &GraspCeilingConfig::stop_at_first,
                     "stop searching a point at its first stable grasp")
      .def_readwrite("threads", &GraspCeilingConfig::threads, "count of points searched at once");
  py::enum_<CeilingStart>(m, "CeilingStart", "Where the ceiling search starts at each grid point.")
      .value("own", CeilingStart::own,
             "the target's own motor state (where the sampler put it: in the open hand)")
      .value("network", CeilingStart::network,
             "the Stage 1 reach network's goal for what the retina sees");
  m.def("ceiling_candidates", &ceiling_candidates, py::arg("config"),
        "The candidate perturbations (rad), in the order tried.");
  py::list failures;
  for (int c = 0; c < kGraspFailures; ++c) failures.append(to_string(GraspFailure(c)));
  m.attr("GRASP_FAILURES") = py::tuple(failures);
  py::class_<CeilingPoint>(m, "CeilingPoint", "One searched grid point.")
      .def_readonly("where", &CeilingPoint::where, "the grid location")
      .def_readonly("goal", &CeilingPoint::goal,
                    "rad (shoulder yaw, pitch, elbow), shape (3,): the goal the search perturbs")
      .def_readonly("graspable", &CeilingPoint::graspable, "whether some candidate grasped")
      .def_readonly("best", &CeilingPoint::best,
                    "rad (shoulder yaw, pitch, elbow), shape (3,): the first (smallest) grasping "
                    "perturbation; 0 when none did")
      .def_readonly("tried", &CeilingPoint::tried, "count of candidates run")
      .def_readonly("grasps", &CeilingPoint::grasps, "count of them that grasped")
      .def_readonly("trials", &CeilingPoint::trials,
                    "one GraspTrialResult per tried candidate, in order")
      .def_property_readonly(
          "causes",
          [](const CeilingPoint& p) {
            py::dict d;
            for (int c = 0; c < kGraspFailures; ++c) d[to_string(GraspFailure(c))] = p.causes[c];
            return d;
          },
          "count of tried trials by cause (GRASP_FAILURES)")
      .def_property_readonly(
          "outcomes",
          [](const CeilingPoint& p) {
            py::list l;
            for (GraspFailure f : p.outcomes) l.append(to_string(f));
            return l;
          },
          "each tried candidate's cause (GRASP_FAILURES), in order");
  py::class_<CeilingReport>(m, "CeilingReport", "The grasp ceiling over a set of locations.")
      .def_readonly("candidates", &CeilingReport::candidates,
                    "rad (shoulder yaw, pitch, elbow), shape (3,) each: the candidate "
                    "perturbations, in the order tried")
      .def_readonly("points", &CeilingReport::points, "one CeilingPoint per location, in order")
      .def_readonly("graspable", &CeilingReport::graspable,
                    "count of points with a grasping perturbation")
      .def_readonly("ceiling", &CeilingReport::ceiling, "fraction: graspable / points")
      .def_readonly("trials", &CeilingReport::trials, "count of grasp trials run")
      .def_readonly("unperturbed_grasps", &CeilingReport::unperturbed_grasps,
                    "count of points whose unperturbed goal grasped")
      .def_readonly("wall_time", &CeilingReport::wall_time, "s")
      .def_property_readonly(
          "causes",
          [](const CeilingReport& r) {
            py::dict d;
            for (int c = 0; c < kGraspFailures; ++c) d[to_string(GraspFailure(c))] = r.causes[c];
            return d;
          },
          "count of every trial by cause (GRASP_FAILURES)");
  m.def(
      "grasp_ceiling",
      [](const Stage1& stage1, const Stage2Config& stage2, CeilingStart from,
         const GraspCeilingConfig& config) { return grasp_ceiling(stage1, stage2, from, config); },
      py::arg("stage1"), py::arg("stage2"), py::arg("start"),
      py::arg("config") = GraspCeilingConfig{}, py::call_guard<py::gil_scoped_release>(),
      "Searches Stage 2's grid for a perturbation that grasps each point, from the targets' own "
      "motor states or stage1's reach network.");
  m.def(
      "grasp_ceiling",
      [](const Stage1& stage1, const Stage2Config& stage2,
         const std::vector<Eigen::Vector3d>& goals,
         const GraspCeilingConfig& config) { return grasp_ceiling(stage1, stage2, goals, config); },
      py::arg("stage1"), py::arg("stage2"), py::arg("goals"),
      py::arg("config") = GraspCeilingConfig{}, py::call_guard<py::gil_scoped_release>(),
      "The same search from given goals (rad, one (yaw, pitch, elbow) per grid point in "
      "TargetSampler.grid order), e.g. a finished run's final reach network's goals.");

  // ---- the soak (soak.hpp) ----
  py::class_<SoakConfig>(m, "SoakConfig", "The mix of a soak's grasp trials (soak.hpp).")
      .def(py::init<>())
      .def_readwrite("trials", &SoakConfig::trials, "count of grasp trials")
      .def_readwrite("seed", &SoakConfig::seed, "every trial's seed derives from it")
      .def_readwrite("threads", &SoakConfig::threads, "count of trials run at once")
      .def_readwrite("wild_goal_probability", &SoakConfig::wild_goal_probability,
                     "fraction of trials whose goal is drawn uniformly over the joint ranges (else "
                     "the target's own motor state plus goal_noise)")
      .def_readwrite("goal_noise", &SoakConfig::goal_noise,
                     "rad sd per DOF on the target's own motor state")
      .def_readwrite("stop_probability", &SoakConfig::stop_probability,
                     "per arm DOF, the probability its goal is set to one of its two stops")
      .def_readwrite("fast_probability", &SoakConfig::fast_probability,
                     "fraction of trials that are fast reaches")
      .def_readwrite("fast_reach_time", &SoakConfig::fast_reach_time,
                     "s: a fast reach's goal ramp (instead of TrialConfig.reach_time)")
      .def_readwrite("perturbation_min", &SoakConfig::perturbation_min,
                     "rad: each trial's perturbation is drawn uniformly in [min, max] per DOF "
                     "(yaw, pitch, elbow)")
      .def_readwrite("perturbation_max", &SoakConfig::perturbation_max,
                     "rad: the upper end, per DOF (yaw, pitch, elbow)")
      .def_readwrite("audit_distance", &SoakConfig::audit_distance,
                     "m: the audit's bound on how far the hand and target may end from the "
                     "target's presented place")
      .def_readwrite("memory_interval", &SoakConfig::memory_interval,
                     "count of trials between memory samples (and progress calls)")
      .def(
          "validate", [](const SoakConfig& c) { validate(c); },
          "Checks every field; ConfigError naming it.");
  py::class_<SoakFailure>(m, "SoakFailure", "A trial the soak singled out.")
      .def_readonly("trial", &SoakFailure::trial, "the trial's index")
      .def_readonly("trial_seed", &SoakFailure::trial_seed, "soak_trial(..., trial_seed) reruns it")
      .def_readonly("cause", &SoakFailure::cause,
                    "'non_finite', 'runaway_velocity', 'pads_torn', 'state_check: ...', or the "
                    "audit's finding")
      .def_readonly("fast", &SoakFailure::fast, "whether it was a fast reach")
      .def_readonly("goal", &SoakFailure::goal, "rad (shoulder yaw, pitch, elbow), shape (3,)")
      .def_readonly("perturbation", &SoakFailure::perturbation,
                    "rad (shoulder yaw, pitch, elbow), shape (3,)");
  py::class_<SoakResult>(m, "SoakResult", "What a soak counted.")
      .def_readonly("trials", &SoakResult::trials, "count of trials run")
      .def_readonly("outcomes", &SoakResult::outcomes,
                    "count of trials by outcome (GraspTrialResult.outcome)")
      .def_readonly("failure_causes", &SoakResult::failure_causes,
                    "count of the detected blow-ups by cause")
      .def_readonly("detected", &SoakResult::detected, "every detected blow-up")
      .def_readonly("undetected", &SoakResult::undetected,
                    "results the audit refused (should be none)")
      .def_readonly("fast_trials", &SoakResult::fast_trials, "count of fast reaches")
      .def_readonly("stop_goals", &SoakResult::stop_goals,
                    "count of trials with at least one DOF's goal at a stop")
      .def_readonly("wild_goals", &SoakResult::wild_goals, "count of trials with a wild goal")
      .def_readonly("grasp_tests", &SoakResult::grasp_tests,
                    "count of trials that ran the grasp test")
      .def_readonly("sim_steps", &SoakResult::sim_steps, "count of physics steps")
      .def_readonly("wall_time", &SoakResult::wall_time, "s")
      .def_readonly("memory", &SoakResult::memory,
                    "(trials done, resident memory in MiB) every memory_interval trials");
  m.def(
      "run_soak",
      [](const Stage1& stage1, const Stage2Config& stage2, const SoakConfig& config,
         py::object progress) {
        SoakProgress p = [progress](const SoakResult& r) {
          py::gil_scoped_acquire gil;
          if (PyErr_CheckSignals() != 0) throw py::error_already_set();
          if (!progress.is_none()) progress(r);
        };
        py::gil_scoped_release release;
        return run_soak(stage1.setup(), stage2.trial, stage1.sampler(), config, p);
      },
      py::arg("stage1"), py::arg("stage2"), py::arg("config"), py::arg("progress") = py::none(),
      "Runs a soak of Stage 2's grasp trial on stage1's setup (its backend, arm, target and "
      "sampler) with stage2's trial config; progress(result so far) every memory_interval "
      "trials.");
  m.def(
      "soak_trial",
      [](const Stage1& stage1, const Stage2Config& stage2, const SoakConfig& config,
         std::uint64_t trial_seed) {
        SoakTrial t;
        {
          py::gil_scoped_release release;  // the trial; the dict needs the GIL
          t = soak_trial(stage1.setup(), stage2.trial, stage1.sampler(), config, trial_seed);
        }
        py::dict d;
        d["goal"] = t.goal;
        d["perturbation"] = t.perturbation;
        d["fast"] = t.fast;
        d["stop_goal"] = t.stop_goal;
        d["wild_goal"] = t.wild_goal;
        d["outcome"] = std::string(outcome(t.result));
        d["state_problem"] = t.result.reach.state_problem;
        d["steps"] = t.result.reach.steps;
        return d;
      },
      py::arg("stage1"), py::arg("stage2"), py::arg("config"), py::arg("trial_seed"),
      "Reruns one soak trial from its seed.");

  // ---- speed against accuracy (speed_accuracy.hpp) ----
  py::class_<SimTrace>(m, "SimTrace",
                       "One run of a scene at one setting: its cost and its sampled state. "
                       "Its samples may be set, to compare traces saved earlier.")
      .def(py::init<>())
      .def_readwrite("time_step", &SimTrace::time_step, "s: the world's")
      .def_readonly("solver_iterations", &SimTrace::solver_iterations,
                    "count: the world's (0 resolved to the backend's default)")
      .def_readonly("steps", &SimTrace::steps, "count of steps run")
      .def_readonly("simulated", &SimTrace::simulated, "s of simulated time (steps x time_step)")
      .def_readonly("wall", &SimTrace::wall, "s of wall time over the steps (building excluded)")
      .def_readonly("engine", &SimTrace::engine, "s of it inside the backend's step")
      .def_readwrite("times", &SimTrace::times, "s: the simulated time of each sample")
      .def_readwrite("states", &SimTrace::states,
                     "one vector per sample: hinge angles (rad) for the arm scenes; the target's "
                     "centre in the palm frame and the palm's position (m) for the grasp scene")
      .def_readwrite("energy", &SimTrace::energy,
                     "J per sample: kinetic + potential (the free swing only)")
      .def_readwrite("kinetic", &SimTrace::kinetic,
                     "J per sample: the kinetic part (the free swing only)")
      .def_readonly("status", &SimTrace::status, "the first step that failed, if any")
      .def_readonly("outcome", &SimTrace::outcome,
                    "the grasp scene's: 'stable', GraspTestResult.reason, or 'failed'; empty for "
                    "the arm scenes")
      .def_property_readonly("wall_per_simulated_second", &SimTrace::wall_per_simulated_second,
                             "s of wall time per simulated second (0 when nothing was "
                             "simulated)");
  py::class_<FreeSwingConfig>(m, "FreeSwingConfig",
                              "The passive arm let go under gravity (no limits, motors, damping).")
      .def(py::init<>())
      .def_readwrite("arm", &FreeSwingConfig::arm, "the hand/arm")
      .def_readwrite("start", &FreeSwingConfig::start,
                     "the motor state it is let go from: rad (closure 0 .. 1), shape (5,)")
      .def_readwrite("duration", &FreeSwingConfig::duration, "s simulated")
      .def_readwrite("sample_interval", &FreeSwingConfig::sample_interval,
                     "s between samples (at least the time step)");
  py::class_<ReachTraceConfig>(m, "ReachTraceConfig", "The PID reach from rest to a goal.")
      .def(py::init<>())
      .def_readwrite("arm", &ReachTraceConfig::arm, "the hand/arm")
      .def_readwrite("goal", &ReachTraceConfig::goal,
                     "the goal motor state: rad (closure 0 .. 1), shape (5,)")
      .def_readwrite("duration", &ReachTraceConfig::duration, "s simulated")
      .def_readwrite("sample_interval", &ReachTraceConfig::sample_interval,
                     "s between samples (at least the time step)");
  m.def(
      "free_swing",
      [](const std::string& backend, const physics::WorldConfig& world,
         const FreeSwingConfig& config) {
        return free_swing(default_registry(), backend, world, config);
      },
      py::arg("backend"), py::arg("world"), py::arg("config") = FreeSwingConfig{},
      py::call_guard<py::gil_scoped_release>(),
      "The free swing at the world's time step and solver iterations: hinge angles and energy.");
  m.def(
      "reach_trace",
      [](const std::string& backend, const physics::WorldConfig& world,
         const ReachTraceConfig& config) {
        return reach_trace(default_registry(), backend, world, config);
      },
      py::arg("backend"), py::arg("world"), py::arg("config") = ReachTraceConfig{},
      py::call_guard<py::gil_scoped_release>(), "The PID reach, its hinge angles sampled.");
  m.def(
      "grasp_trace",
      [](const std::string& backend, const physics::WorldConfig& world,
         const touch::GraspScenarioConfig& config) {
        return grasp_trace(default_registry(), backend, world, config);
      },
      py::arg("backend"), py::arg("world"), py::arg("config") = touch::GraspScenarioConfig{},
      py::call_guard<py::gil_scoped_release>(),
      "The grasp scene (reach, present, close, release, lift, hold), sampled per phase.");
  m.def("consistency_error", &consistency_error, py::arg("trace"), py::arg("reference"),
        "RMS over the samples of the state difference against a finer run (rad or m).");
  m.def("energy_drift", &energy_drift, py::arg("trace"),
        "A free swing's largest |E(t) - E(0)| over its largest kinetic energy.");
}

}  // namespace graspling::python
