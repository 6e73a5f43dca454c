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
#include <string>

#include "graspling/common/errors.hpp"
#include "graspling/experiment/config.hpp"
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

/// The version string written into every report ("0.1.0").
const char* version();

}  // namespace graspling::experiment
