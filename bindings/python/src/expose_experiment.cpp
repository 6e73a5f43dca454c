// graspling.experiment in Python: the trial and Stage 1 (reach-to-touch). Trials and
// evaluations release the GIL; a progress callback takes it back for each call.
#include "common.hpp"

#include "graspling/backends.hpp"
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

  py::enum_<TrialEnd>(m, "TrialEnd")
      .value("settled", TrialEnd::settled)
      .value("timeout", TrialEnd::timeout)
      .value("touched", TrialEnd::touched)
      .value("unseen", TrialEnd::unseen)
      .value("failed", TrialEnd::failed);

  py::class_<PhaseCost>(m, "PhaseCost",
                        "One phase of a trial's wall clock: wall (s), engine (s of it inside the "
                        "backend's step), steps.")
      .def_readonly("wall", &PhaseCost::wall)
      .def_readonly("engine", &PhaseCost::engine)
      .def_readonly("steps", &PhaseCost::steps);
  py::class_<TrialCost>(m, "TrialCost", "A trial's wall clock by phase.")
      .def_readonly("build", &TrialCost::build)
      .def_readonly("reach", &TrialCost::reach)
      .def_readonly("close", &TrialCost::close)
      .def_readonly("test", &TrialCost::test);

  py::class_<TrialResult>(m, "TrialResult", "One trial's outcome; joint triples in rad.")
      .def_readonly("target_position", &TrialResult::target_position)
      .def_readonly("retina_location", &TrialResult::retina_location)
      .def_readonly("seen", &TrialResult::seen)
      .def_readonly("goal", &TrialResult::goal)
      .def_readonly("reach_goal", &TrialResult::reach_goal)
      .def_readonly("end", &TrialResult::end)
      .def_readonly("touched", &TrialResult::touched)
      .def_readonly("best_reward", &TrialResult::best_reward)
      .def_readonly("best_joints", &TrialResult::best_joints)
      .def_readonly("best_time", &TrialResult::best_time)
      .def_readonly("best_total_touch", &TrialResult::best_total_touch)
      .def_readonly("best_target_position", &TrialResult::best_target_position)
      .def_readonly("best_retina_location", &TrialResult::best_retina_location)
      .def_readonly("final_joints", &TrialResult::final_joints)
      .def_readonly("closest_distance", &TrialResult::closest_distance)
      .def_readonly("closest_joints", &TrialResult::closest_joints)
      .def_readonly("closest_point_distance", &TrialResult::closest_point_distance)
      .def_readonly("target_max_shift", &TrialResult::target_max_shift)
      .def_readonly("final_hand", &TrialResult::final_hand)
      .def_readonly("steps", &TrialResult::steps)
      .def_readonly("duration", &TrialResult::duration)
      .def_readonly("status", &TrialResult::status)
      .def_readonly("failed_step", &TrialResult::failed_step)
      .def_readonly("pads_intact", &TrialResult::pads_intact)
      .def_readonly("state_problem", &TrialResult::state_problem)
      .def_readonly("touched_before_failure", &TrialResult::touched_before_failure)
      .def_readonly("first_touch_time", &TrialResult::first_touch_time)
      .def_readonly("exploration_noise", &TrialResult::exploration_noise)
      .def_readonly("wall_time", &TrialResult::wall_time)
      .def_readonly("build_time", &TrialResult::build_time)
      .def_readonly("cost", &TrialResult::cost);

  m.def(
      "default_solver_iterations",
      [](const std::string& backend) {
        return default_solver_iterations(default_registry(), backend);
      },
      py::arg("backend"),
      "The solver iterations a trial's world gets on `backend` when the config leaves them "
      "to it (TrialConfig.world.solver_iterations 0), as the backend declares them: Bullet 30, "
      "ODE 20.");

  py::enum_<NoiseClock>(m, "NoiseClock")
      .value("trials", NoiseClock::trials)
      .value("touches", NoiseClock::touches);

  with_fields(
      py::class_<Stage1Config>(m, "Stage1Config", "Every number of Stage 1 (docs/experiment.md)."))
      .def(py::init<>())
      .def_readwrite("seed", &Stage1Config::seed)
      .def_readwrite("retina", &Stage1Config::retina)
      .def_readwrite("threads", &Stage1Config::threads)
      .def("validate", [](const Stage1Config& c) { validate(c); });

  py::class_<Evaluation>(m, "Evaluation", "Noise-free reaches to held-out targets (cm).")
      .def_readonly("targets", &Evaluation::targets)
      .def_readonly("touched", &Evaluation::touched)
      .def_readonly("success_rate", &Evaluation::success_rate)
      .def_readonly("rmse_cm", &Evaluation::rmse_cm)
      .def_readonly("miss_mean_cm", &Evaluation::miss_mean_cm)
      .def_readonly("miss_sd_cm", &Evaluation::miss_sd_cm)
      .def_readonly("failed", &Evaluation::failed)
      .def_readonly("touched_then_failed", &Evaluation::touched_then_failed)
      .def_readonly("wall_time", &Evaluation::wall_time)
      .def_readonly("results", &Evaluation::results);

  py::class_<CurvePoint>(m, "CurvePoint")
      .def_readonly("trials", &CurvePoint::trials)
      .def_readonly("rmse_cm", &CurvePoint::rmse_cm)
      .def_readonly("success_rate", &CurvePoint::success_rate);

  py::class_<Stage1Report>(m, "Stage1Report")
      .def_readonly("backend", &Stage1Report::backend)
      .def_readonly("trials", &Stage1Report::trials)
      .def_readonly("rewarded_trials", &Stage1Report::rewarded_trials)
      .def_readonly("failed_trials", &Stage1Report::failed_trials)
      .def_readonly("curve", &Stage1Report::curve)
      .def_readonly("final_evaluation", &Stage1Report::final_evaluation)
      .def_readonly("training_wall_time", &Stage1Report::training_wall_time)
      .def_readonly("wall_time", &Stage1Report::wall_time);

  py::class_<Stage1>(m, "Stage1", "Stage 1, reaching to touch (paper §5): its mutable state.")
      .def(py::init([](const Stage1Config& c, const std::string& backend) {
             return Stage1::create(c, default_registry(), backend);
           }),
           py::arg("config") = Stage1Config{}, py::arg("backend") = std::string("bullet"))
      .def_property_readonly("config", &Stage1::config)
      .def_property_readonly("network", &Stage1::network, py::return_value_policy::copy)
      .def_property_readonly("buffer", &Stage1::buffer, py::return_value_policy::copy)
      .def_property_readonly("trials_done", &Stage1::trials_done)
      .def_property_readonly("rewarded_trials", &Stage1::rewarded_trials)
      .def_property_readonly("failed_trials", &Stage1::failed_trials)
      .def("noise_at", &Stage1::noise_at, py::arg("t"))
      .def("next_noise", &Stage1::next_noise)
      .def("curriculum_radius", &Stage1::curriculum_radius, py::arg("trial"))
      .def("training_target", &Stage1::training_target, py::arg("trial"),
           py::return_value_policy::copy)
      .def("held_out_targets", &Stage1::held_out_targets, py::arg("n"))
      .def("run_trial", &Stage1::run_trial, py::call_guard<py::gil_scoped_release>())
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
      .def("evaluate", &Stage1::evaluate, py::arg("targets"), py::arg("threads") = 2,
           py::call_guard<py::gil_scoped_release>())
      .def(
          "run",
          [](Stage1& s, py::object progress) {
            std::function<void(int, const TrialResult&)> cb;
            if (!progress.is_none())
              cb = [progress](int i, const TrialResult& r) {
                py::gil_scoped_acquire gil;
                progress(i, r);
              };
            py::gil_scoped_release release;
            return s.run(cb);
          },
          py::arg("progress") = py::none());

  // ---- Stage 2 and the whole experiment ----
  py::enum_<ArmAtReflex>(m, "ArmAtReflex", "What the arm does once the grasp reflex triggered.")
      .value("reach_on", ArmAtReflex::reach_on)
      .value("stop", ArmAtReflex::stop)
      .value("until_palm", ArmAtReflex::until_palm);
  with_fields(
      py::class_<GraspTrialConfig>(
          m, "GraspTrialConfig", "What a Stage 2 trial adds: perturbation removal, reflex, test."))
      .def(py::init<>());

  py::class_<GraspTrialResult>(m, "GraspTrialResult",
                               "How a Stage 2 trial went (rad, s, N, m); `reach` holds the "
                               "Stage 1 fields.")
      .def_readonly("reach", &GraspTrialResult::reach)
      .def_readonly("perturbation", &GraspTrialResult::perturbation)
      .def_readonly("removal_time", &GraspTrialResult::removal_time)
      .def_readonly("reflex_triggered", &GraspTrialResult::reflex_triggered)
      .def_readonly("reflex_time", &GraspTrialResult::reflex_time)
      .def_readonly("reflex_part", &GraspTrialResult::reflex_part)
      .def_readonly("reflex_joints", &GraspTrialResult::reflex_joints)
      .def_readonly("reflex_location", &GraspTrialResult::reflex_location)
      .def_readonly("seated", &GraspTrialResult::seated)
      .def_readonly("seated_time", &GraspTrialResult::seated_time)
      .def_readonly("seated_joints", &GraspTrialResult::seated_joints)
      .def_readonly("seated_location", &GraspTrialResult::seated_location)
      .def_readonly("opposition", &GraspTrialResult::opposition)
      .def_readonly("tested", &GraspTrialResult::tested)
      .def_readonly("thumb_touch_closed", &GraspTrialResult::thumb_touch_closed)
      .def_readonly("finger_touch_closed", &GraspTrialResult::finger_touch_closed)
      .def_readonly("target_shift_closed", &GraspTrialResult::target_shift_closed)
      .def_readonly("hand_to_axis_closed", &GraspTrialResult::hand_to_axis_closed)
      .def_readonly("max_deviation", &GraspTrialResult::max_deviation)
      .def_readonly("grasped", &GraspTrialResult::grasped)
      .def_readonly("test", &GraspTrialResult::test)
      .def_readonly("reward", &GraspTrialResult::reward)
      .def_property_readonly("outcome", [](const GraspTrialResult& r) { return outcome(r); })
      .def_property_readonly("failure",
                             [](const GraspTrialResult& r) { return to_string(grasp_failure(r)); });

  py::enum_<PerturbationRule>(m, "PerturbationRule",
                              "What the perturbation network learns from (Stage2Config).")
      .value("rewarded_choices", PerturbationRule::rewarded_choices)
      .value("outcomes", PerturbationRule::outcomes);
  py::enum_<ReachTarget>(m, "ReachTarget",
                         "What the reach network learns from a Stage 2 grasp (Stage2Config).")
      .value("held", ReachTarget::held)
      .value("unextended", ReachTarget::unextended);
  py::enum_<ReachFrame>(m, "ReachFrame",
                        "Which frame of a Stage 2 grasp the reach network learns (Stage2Config).")
      .value("held", ReachFrame::held)
      .value("seated", ReachFrame::seated)
      .value("reflex", ReachFrame::reflex);
  py::enum_<ReachLocation>(m, "ReachLocation",
                           "Which retina location Stage 2's reach network pairs with an arm state "
                           "(Stage2Config).")
      .value("presented", ReachLocation::presented)
      .value("at_frame", ReachLocation::at_frame);
  py::enum_<PerturbationInput>(m, "PerturbationInput",
                               "What the perturbation network takes as the input of the items "
                               "it learns (Stage2Config).")
      .value("logged_goal", PerturbationInput::logged_goal)
      .value("current_goal", PerturbationInput::current_goal);
  py::enum_<GoalSource>(m, "GoalSource", "Where a Stage 2 trial's goal comes from (Stage2Config).")
      .value("network", GoalSource::network)
      .value("own", GoalSource::own);

  with_fields(
      py::class_<Stage2Config>(m, "Stage2Config", "Every number of Stage 2 (docs/experiment.md)."))
      .def(py::init<>())
      .def_readwrite("threads", &Stage2Config::threads)
      .def("validate", [](const Stage2Config& c) { validate(c); });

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
          "load", [](const std::filesystem::path& p) { return load_config(p); }, py::arg("path"))
      .def("resolved_stage1", &ExperimentConfig::resolved_stage1,
           "Stage 1's config with the run's seed and threads applied.")
      .def("resolved_stage2", &ExperimentConfig::resolved_stage2,
           "Stage 2's config with the run's threads applied.")
      .def("to_json", [](const ExperimentConfig& c) { return to_json(c); })
      .def(
          "validate", [](const ExperimentConfig& c) { validate(c); },
          "Checks every key, and every check the stages' components make when built.");
  m.attr("MAX_CONFIG_BYTES") = kMaxConfigBytes;
  m.def("config_reference", &config_reference,
        "Every key of a config file with its default, unit, range and meaning, as Markdown "
        "(from the config schema; docs/config-reference.md is this text).");

  py::class_<Progress>(m, "Progress", "One progress event of run_experiment.")
      .def_readonly("phase", &Progress::phase)
      .def_readonly("done", &Progress::done)
      .def_readonly("total", &Progress::total)
      .def("__repr__", [](const Progress& p) {
        return "<Progress " + p.phase + " " + std::to_string(p.done) + "/" +
               std::to_string(p.total) + ">";
      });

  py::class_<RunOptions>(m, "RunOptions", "Where and how run_experiment writes its run.")
      .def(py::init<>())
      .def_readwrite("out_dir", &RunOptions::out_dir)
      .def_readwrite("resume", &RunOptions::resume)
      .def_readwrite("force", &RunOptions::force)
      .def_readwrite("stop_after", &RunOptions::stop_after)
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
      .value("stage1_training", RunPhase::stage1_training)
      .value("stage1_eval", RunPhase::stage1_eval)
      .value("stage2_training", RunPhase::stage2_training)
      .value("stage2_eval", RunPhase::stage2_eval)
      .value("stage2_eval_unperturbed", RunPhase::stage2_eval_unperturbed)
      .value("stage2_ceiling", RunPhase::stage2_ceiling)
      .value("done", RunPhase::done);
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
           py::arg("progress") = py::none())
      .def_property_readonly("phase", &Experiment::phase)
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
                             py::return_value_policy::reference_internal)
      .def_property_readonly("stage1", &Experiment::stage1,
                             py::return_value_policy::reference_internal,
                             "Stage 1's state (its network, buffer, counters) as the run stands.");

  // ---- the grasp ceiling (grasp_ceiling.hpp) ----
  py::class_<GraspCeilingConfig>(
      m, "GraspCeilingConfig",
      "How the grasp-ceiling search runs: candidates per arm DOF "
      "over [-span, span] rad around center, tried by distance from it, center first.")
      .def(py::init<>())
      .def_readwrite("points", &GraspCeilingConfig::points)
      .def_readwrite("span", &GraspCeilingConfig::span)
      .def_readwrite("center", &GraspCeilingConfig::center)
      .def_readwrite("stop_at_first", &GraspCeilingConfig::stop_at_first)
      .def_readwrite("threads", &GraspCeilingConfig::threads);
  py::enum_<CeilingStart>(m, "CeilingStart")
      .value("own", CeilingStart::own)
      .value("network", CeilingStart::network);
  m.def("ceiling_candidates", &ceiling_candidates, py::arg("config"),
        "The candidate perturbations (rad), in the order tried.");
  py::list failures;
  for (int c = 0; c < kGraspFailures; ++c) failures.append(to_string(GraspFailure(c)));
  m.attr("GRASP_FAILURES") = py::tuple(failures);
  py::class_<CeilingPoint>(m, "CeilingPoint", "One searched grid point.")
      .def_readonly("where", &CeilingPoint::where)
      .def_readonly("goal", &CeilingPoint::goal)
      .def_readonly("graspable", &CeilingPoint::graspable)
      .def_readonly("best", &CeilingPoint::best)
      .def_readonly("tried", &CeilingPoint::tried)
      .def_readonly("grasps", &CeilingPoint::grasps)
      .def_readonly("trials", &CeilingPoint::trials)
      .def_property_readonly("causes",
                             [](const CeilingPoint& p) {
                               py::dict d;
                               for (int c = 0; c < kGraspFailures; ++c)
                                 d[to_string(GraspFailure(c))] = p.causes[c];
                               return d;
                             })
      .def_property_readonly("outcomes", [](const CeilingPoint& p) {
        py::list l;
        for (GraspFailure f : p.outcomes) l.append(to_string(f));
        return l;
      });
  py::class_<CeilingReport>(m, "CeilingReport", "The grasp ceiling over a set of locations.")
      .def_readonly("candidates", &CeilingReport::candidates)
      .def_readonly("points", &CeilingReport::points)
      .def_readonly("graspable", &CeilingReport::graspable)
      .def_readonly("ceiling", &CeilingReport::ceiling)
      .def_readonly("trials", &CeilingReport::trials)
      .def_readonly("unperturbed_grasps", &CeilingReport::unperturbed_grasps)
      .def_readonly("wall_time", &CeilingReport::wall_time)
      .def_property_readonly("causes", [](const CeilingReport& r) {
        py::dict d;
        for (int c = 0; c < kGraspFailures; ++c) d[to_string(GraspFailure(c))] = r.causes[c];
        return d;
      });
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
      .def_readwrite("trials", &SoakConfig::trials)
      .def_readwrite("seed", &SoakConfig::seed)
      .def_readwrite("threads", &SoakConfig::threads)
      .def_readwrite("wild_goal_probability", &SoakConfig::wild_goal_probability)
      .def_readwrite("goal_noise", &SoakConfig::goal_noise)
      .def_readwrite("stop_probability", &SoakConfig::stop_probability)
      .def_readwrite("fast_probability", &SoakConfig::fast_probability)
      .def_readwrite("fast_reach_time", &SoakConfig::fast_reach_time)
      .def_readwrite("perturbation_min", &SoakConfig::perturbation_min)
      .def_readwrite("perturbation_max", &SoakConfig::perturbation_max)
      .def_readwrite("audit_distance", &SoakConfig::audit_distance)
      .def_readwrite("memory_interval", &SoakConfig::memory_interval)
      .def("validate", [](const SoakConfig& c) { validate(c); });
  py::class_<SoakFailure>(m, "SoakFailure", "A trial the soak singled out.")
      .def_readonly("trial", &SoakFailure::trial)
      .def_readonly("trial_seed", &SoakFailure::trial_seed)
      .def_readonly("cause", &SoakFailure::cause)
      .def_readonly("fast", &SoakFailure::fast)
      .def_readonly("goal", &SoakFailure::goal)
      .def_readonly("perturbation", &SoakFailure::perturbation);
  py::class_<SoakResult>(m, "SoakResult", "What a soak counted.")
      .def_readonly("trials", &SoakResult::trials)
      .def_readonly("outcomes", &SoakResult::outcomes)
      .def_readonly("failure_causes", &SoakResult::failure_causes)
      .def_readonly("detected", &SoakResult::detected)
      .def_readonly("undetected", &SoakResult::undetected)
      .def_readonly("fast_trials", &SoakResult::fast_trials)
      .def_readonly("stop_goals", &SoakResult::stop_goals)
      .def_readonly("wild_goals", &SoakResult::wild_goals)
      .def_readonly("grasp_tests", &SoakResult::grasp_tests)
      .def_readonly("sim_steps", &SoakResult::sim_steps)
      .def_readonly("wall_time", &SoakResult::wall_time)
      .def_readonly("memory", &SoakResult::memory);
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

  m.attr("VERSION") = version();
  // ---- speed against accuracy (speed_accuracy.hpp) ----
  py::class_<SimTrace>(m, "SimTrace",
                       "One run of a scene at one setting: its cost and its sampled state. "
                       "Its samples may be set, to compare traces saved earlier.")
      .def(py::init<>())
      .def_readwrite("time_step", &SimTrace::time_step)
      .def_readonly("solver_iterations", &SimTrace::solver_iterations)
      .def_readonly("steps", &SimTrace::steps)
      .def_readonly("simulated", &SimTrace::simulated)
      .def_readonly("wall", &SimTrace::wall)
      .def_readonly("engine", &SimTrace::engine)
      .def_readwrite("times", &SimTrace::times)
      .def_readwrite("states", &SimTrace::states)
      .def_readwrite("energy", &SimTrace::energy)
      .def_readwrite("kinetic", &SimTrace::kinetic)
      .def_readonly("status", &SimTrace::status)
      .def_readonly("outcome", &SimTrace::outcome)
      .def_property_readonly("wall_per_simulated_second", &SimTrace::wall_per_simulated_second);
  py::class_<FreeSwingConfig>(m, "FreeSwingConfig",
                              "The passive arm let go under gravity (no limits, motors, damping).")
      .def(py::init<>())
      .def_readwrite("arm", &FreeSwingConfig::arm)
      .def_readwrite("start", &FreeSwingConfig::start)
      .def_readwrite("duration", &FreeSwingConfig::duration)
      .def_readwrite("sample_interval", &FreeSwingConfig::sample_interval);
  py::class_<ReachTraceConfig>(m, "ReachTraceConfig", "The PID reach from rest to a goal.")
      .def(py::init<>())
      .def_readwrite("arm", &ReachTraceConfig::arm)
      .def_readwrite("goal", &ReachTraceConfig::goal)
      .def_readwrite("duration", &ReachTraceConfig::duration)
      .def_readwrite("sample_interval", &ReachTraceConfig::sample_interval);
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
