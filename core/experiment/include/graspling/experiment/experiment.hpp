#pragma once
/// The main job: both stages of the paper's experiment end to end, with their evaluations,
/// written to an output folder, checkpointed after every trial so an interrupted run resumes
/// from its last finished trial with identical results.
///
/// The folder gets:
///   report.json   every number (docs/experiment_report.md lists the keys)
///   trials.csv    one row per trial of every phase (training, learning curve, evaluations)
///   config.json   the run's whole config (a valid config file: rerun with --config)
///   checkpoint.bin  the run's state after its last finished trial (atomic writes)
/// Figures and report.md are drawn from report.json by the Python package
/// (`graspling experiment`).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "graspling/common/errors.hpp"
#include "graspling/experiment/config.hpp"
#include "graspling/experiment/stage1.hpp"
#include "graspling/experiment/stage2.hpp"
#include "graspling/physics/registry.hpp"

namespace graspling::experiment {

/// An output folder that cannot be used as asked: it holds another run's results (and
/// neither resume nor force was given), or resume found no checkpoint or one of another run.
class OutputError : public Error {
 public:
  using Error::Error;
};

/// One progress event: `done` of `total` items of `phase` ("stage1", "stage1-curve",
/// "stage1-eval", "stage2", "stage2-eval", "stage2-eval-unperturbed").
struct Progress {
  std::string phase;
  int done = 0;
  int total = 0;
};

/// The lock file a run holds in its folder (an exclusive flock, released when the run ends).
inline constexpr const char* kLockFile = ".graspling.lock";

struct RunOptions {
  std::filesystem::path out_dir = "runs/default";
  /// Continue the run in out_dir from its checkpoint (its config and backend must match).
  bool resume = false;
  /// Overwrite out_dir's files of another run.
  bool force = false;
  /// Stop, as if interrupted, once this many training trials (both stages counted, this
  /// invocation's and those before a resume) are done; -1 runs to the end. For tests and
  /// for splitting a long run; the report is written with status "partial".
  long stop_after = -1;
  /// The caller holds out_dir's lock (kLockFile, an flock) already. Otherwise the run takes
  /// it for as long as it runs, and a folder another run holds is an OutputError.
  bool folder_locked = false;
  /// Called after every trial and evaluation (may be empty); runs on the caller's thread.
  std::function<void(const Progress&)> progress;
};

/// Runs (or resumes) the experiment on `backend`, writing into options.out_dir; returns
/// report.json's text. Throws ConfigError for a bad config and BackendError for an unknown
/// backend before writing anything, OutputError for an unusable folder.
std::string run_experiment(const ExperimentConfig& config, const physics::BackendRegistry& registry,
                           const std::string& backend, const RunOptions& options);

/// A run's phases, in order; a run stands at the one under way (`done` once all have run).
enum class RunPhase {
  stage1_training,          ///< Stage 1's trials, with its learning curve
  stage1_eval,              ///< Stage 1's held-out evaluation
  stage2_training,          ///< Stage 2's trials
  stage2_eval,              ///< the grid, with the learnt perturbation
  stage2_eval_unperturbed,  ///< the grid, without it
  stage2_ceiling,           ///< the grasp ceiling per grid point (Stage2Config::ceiling)
  done,
};
const char* to_string(RunPhase phase);

/// A phase asked for before the run has reached it (Stage 2's training before Stage 1's
/// evaluation, say); the message names both.
class PhaseError : public Error {
 public:
  using Error::Error;
};

/// The experiment driver, phase by phase: run_experiment() is `Experiment(...).run()`.
///
/// Making one validates the config, takes the folder's lock (unless options.folder_locked),
/// and opens the folder: fresh (config.json written) or resumed from its checkpoint.bin,
/// which sets the phase. Each phase method runs its phase when the run stands at it, ends
/// with a checkpoint, and moves the run on; it does nothing for a phase already run, and
/// throws PhaseError for one not reached yet. So a study can train Stage 1 alone and stop,
/// resume a folder and redo only the report, or train Stage 2 from a finished Stage 1 with
/// its own progress handling in between. The folder's lock is held until the object goes.
class Experiment {
 public:
  Experiment(const ExperimentConfig& config, const physics::BackendRegistry& registry,
             const std::string& backend, RunOptions options);
  ~Experiment();
  Experiment(Experiment&&) noexcept;
  Experiment& operator=(Experiment&&) noexcept;

  RunPhase phase() const;
  /// Stage 1's training trials and learning curve. False when stopped by
  /// options.stop_after before the last trial (the checkpoint holds what ran).
  bool train_stage1();
  /// Stage 1's held-out evaluation; then Stage 2 is made from the trained Stage 1.
  void evaluate_stage1();
  /// Stage 2's training trials; false when stopped by options.stop_after.
  bool train_stage2();
  /// The grid evaluation with the learnt perturbation (`perturbed`), or without it; the
  /// perturbed grid comes first.
  void evaluate_grid(bool perturbed);
  /// The grasp ceiling at each grid point, when Stage2Config::ceiling is on (else nothing).
  void find_ceiling();
  /// Writes report.json for the run as it stands (status "partial" before `done`) and
  /// returns its text.
  std::string write_report();
  /// Every phase the run has not done, in order, then the report; stopped by
  /// options.stop_after, a partial report.
  std::string run();

  /// The run's config as it runs: the backend's solver iterations filled in.
  const ExperimentConfig& config() const;
  const Stage1& stage1() const;
  /// Null until Stage 1's evaluation has made it.
  const Stage2* stage2() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The version string written into every report ("0.1.0").
const char* version();

}  // namespace graspling::experiment
