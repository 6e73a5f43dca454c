#include "graspling/experiment/experiment.hpp"

#include <chrono>
#include <cstdio>
#include <optional>
#include <sstream>
#include <system_error>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <nlohmann/json.hpp>

#include "checkpoint.hpp"
#include "detail.hpp"
#include "graspling/common/binary_io.hpp"
#include "graspling/experiment/grasp_ceiling.hpp"
#include "graspling/version.hpp"
#include "speculation.hpp"

namespace graspling::experiment {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using detail::Checkpoint;
using detail::Record;
using detail::seconds_since;
using enum detail::Phase;

const char* version() {
  return GRASPLING_VERSION_STRING;
}

namespace {

constexpr const char* kCsvHeader =
    "stage,phase,index,target_x,target_y,target_z,motor_yaw,motor_pitch,motor_elbow,motor_twist,"
    "goal_yaw,goal_pitch,goal_elbow,pert_yaw,pert_pitch,pert_elbow,end,touched,opposition,"
    "grasped,best_reward,closest_cm,steps,state_hash,wall_s,build_s,reach_s,close_s,test_s,"
    "engine_s\n";

// The files a run owns in its folder.
const char* const kRunFiles[] = {"report.json", "trials.csv", "config.json", "checkpoint.bin"};

Json vec(const Eigen::Vector3d& v) {
  return Json::array({v[0], v[1], v[2]});
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// A state hash as trials.csv writes it: 16 hexadecimal digits.
std::string hex_hash(std::uint64_t h) {
  char b[20];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

void add_row(Record& rec, int stage, const char* phase, int index, const scene::TargetSample& where,
             const TrialResult& r, const Eigen::Vector3d& perturbation, const std::string& end,
             bool opposition, bool grasped) {
  std::ostringstream o;
  o << stage << ',' << phase << ',' << index;
  for (int k = 0; k < 3; ++k) o << ',' << num(where.position[k]);
  for (int k = 0; k < 4; ++k) o << ',' << num(where.motor_state[k]);
  for (int k = 0; k < 3; ++k) o << ',' << num(r.goal[k]);
  for (int k = 0; k < 3; ++k) o << ',' << num(perturbation[k]);
  o << ',' << end << ',' << int(r.touched) << ',' << int(opposition) << ',' << int(grasped) << ','
    << num(r.best_reward) << ',' << num(100 * r.closest_distance) << ',' << r.steps << ','
    << hex_hash(r.final_state_hash) << ',' << num(r.wall_time);
  const TrialCost& c = r.cost;
  for (const PhaseCost* p : {&c.build, &c.reach, &c.close, &c.test}) o << ',' << num(p->wall);
  o << ',' << num(c.build.engine + c.reach.engine + c.close.engine + c.test.engine) << '\n';
  rec.csv += o.str();
  rec.sim_steps += r.steps;
}

void add_stage1_rows(Record& rec, const char* phase, const std::vector<scene::TargetSample>& at,
                     const Evaluation& e) {
  for (std::size_t i = 0; i < e.results.size(); ++i)
    add_row(rec, 1, phase, int(i), at[i], e.results[i], Eigen::Vector3d::Zero(),
            to_string(e.results[i].end), false, false);
}

void add_stage2_rows(Record& rec, const char* phase, const GraspEvaluation& e) {
  for (std::size_t i = 0; i < e.results.size(); ++i) {
    const auto& r = e.results[i];
    add_row(rec, 2, phase, int(i), e.locations[i], r.reach, r.perturbation, outcome(r),
            r.opposition, r.grasped);
  }
}

Json stage1_eval_json(const std::vector<scene::TargetSample>& at, const Evaluation& e) {
  Json points = Json::array();
  for (std::size_t i = 0; i < e.results.size(); ++i) {
    const TrialResult& r = e.results[i];
    points.push_back({{"target", vec(at[i].position)},
                      {"motor", vec(at[i].motor_state.head<3>())},
                      {"goal", vec(r.goal)},
                      {"touched", r.touched},
                      {"closest_cm", 100 * r.closest_distance},
                      {"end", to_string(r.end)}});
  }
  int misses = 0;  // the misses the miss distance is over: not touched, not failed
  for (const TrialResult& r : e.results) misses += !r.touched && r.end != TrialEnd::failed;
  return {{"n", e.targets},
          {"touched", e.touched},
          {"touch_success_rate", e.success_rate},
          {"failed", e.failed},
          {"touched_then_failed", e.touched_then_failed},
          {"rmse_cm", e.rmse_cm},
          {"miss_distance_cm", {{"mean", e.miss_mean_cm}, {"sd", e.miss_sd_cm}, {"n", misses}}},
          {"points", points},
          {"wall_s", e.wall_time}};
}

Json stage2_eval_json(const GraspEvaluation& e) {
  Json points = Json::array();
  for (std::size_t i = 0; i < e.results.size(); ++i) {
    const auto& r = e.results[i];
    points.push_back({{"target", vec(e.locations[i].position)},
                      {"motor", vec(e.locations[i].motor_state.head<3>())},
                      {"goal", vec(r.reach.goal)},
                      {"perturbation", vec(r.perturbation)},
                      {"grasped", r.grasped},
                      {"opposition", r.opposition},
                      {"touched", r.reach.touched},
                      {"end", outcome(r)}});
  }
  return {{"n", e.targets},
          {"grasped", e.grasped},
          {"grasp_success_rate", e.grasp_success_rate},
          {"opposition_touch_rate", e.opposition_touch_rate},
          {"touch_rate", e.touch_rate},
          {"failed", e.failed},
          {"points", points},
          {"wall_s", e.wall_time}};
}

// The grasp ceiling of Stage 2's final reach network (Stage2Config::ceiling): the points
// either evaluation grasped are graspable (their perturbation, learnt or none, is the
// witness); the others are searched.
Json stage2_ceiling_json(const Stage2& s2, const std::vector<scene::TargetSample>& grid,
                         const Json& with, const Json& without, std::uint64_t& sim_steps) {
  const Stage2Config& c2 = s2.config();
  GraspCeilingConfig cc;
  cc.points = c2.ceiling_points;
  cc.span = c2.ceiling_span;
  cc.threads = c2.threads;
  cc.stop_at_first = true;
  int learnt = 0, plain = 0, either = 0;
  std::vector<std::size_t> left;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const bool a = with["points"][i]["grasped"].get<bool>();
    const bool b = without["points"][i]["grasped"].get<bool>();
    learnt += a;
    plain += b;
    either += a || b;
    if (!a && !b) left.push_back(i);
  }
  std::vector<scene::TargetSample> searched;
  for (std::size_t i : left) searched.push_back(grid[i]);
  CeilingReport r;
  if (!searched.empty()) r = grasp_ceiling(s2.setup(), c2.trial, searched, s2.reach_network(), cc);
  Json causes = Json::object();
  for (int k = 1; k < kGraspFailures; ++k)
    causes[to_string(GraspFailure(k))] = r.causes[std::size_t(k)];
  for (const CeilingPoint& p : r.points)
    for (const GraspTrialResult& t : p.trials) sim_steps += t.reach.steps;
  Json points = Json::array();
  for (std::size_t k = 0; k < r.points.size(); ++k)
    points.push_back({{"index", left[k]},
                      {"graspable", r.points[k].graspable},
                      {"best", vec(r.points[k].best)},
                      {"tried", r.points[k].tried}});
  const int graspable = either + r.graspable;
  const int n = int(grid.size());
  return {{"ceiling", n ? double(graspable) / n : 0.0},
          {"graspable", graspable},
          {"n", n},
          {"grasped_learnt", learnt},
          {"grasped_plain", plain},
          {"grasped_either", either},
          {"searched", int(searched.size())},
          {"found", r.graspable},
          {"trials", r.trials},
          {"candidates", int(ceiling_candidates(cc).size())},
          {"points_per_dof", c2.ceiling_points},
          {"span", c2.ceiling_span},
          {"causes", causes},
          {"points", points},
          {"wall_s", r.wall_time}};
}

// Stage 2's learning curve: the opposition and grasp rates of each block of `interval`
// training trials (the last block may be shorter; `trials` says how many it holds).
Json stage2_curve(const std::string& outcomes, int interval) {
  Json curve = Json::array();
  if (interval <= 0) return curve;
  for (std::size_t start = 0; start < outcomes.size(); start += std::size_t(interval)) {
    const std::size_t n = std::min(outcomes.size() - start, std::size_t(interval));
    int opposition = 0, grasped = 0;
    for (std::size_t k = start; k < start + n; ++k) {
      opposition += outcomes[k] != '.';
      grasped += outcomes[k] == 'G';
    }
    curve.push_back({{"trial", start + n},
                     {"trials", n},
                     {"opposition_touch_rate", double(opposition) / double(n)},
                     {"grasp_success_rate", double(grasped) / double(n)}});
  }
  return curve;
}

// ---- the output folder ----

// An exclusive flock on dir/.graspling.lock (creating dir) while it lives; OutputError at once
// when another process (or another open of it in this one) holds it. The kernel releases it
// however the process ends.
class FolderLock {
 public:
  explicit FolderLock(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec)
      throw OutputError("cannot create the output folder " + dir.string() + ": " + ec.message());
    const fs::path p = dir / kLockFile;
    fd_ = ::open(p.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw OutputError("cannot open " + p.string() + ": " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int err = errno;
      ::close(fd_);
      if (err == EWOULDBLOCK)
        throw OutputError(dir.string() + " is in use by another run (it holds " + p.string() +
                          "); wait for it to end, or choose another folder");
      throw OutputError("cannot lock " + p.string() + ": " + std::strerror(err));
    }
  }
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;
  ~FolderLock() { ::close(fd_); }

 private:
  int fd_ = -1;
};

void prepare_folder(const fs::path& dir, const RunOptions& o) {
  std::error_code ec;
  if (o.resume && o.force)
    throw OutputError("resume and force both given: resume continues the run in " + dir.string() +
                      ", force discards it; choose one");
  if (o.resume) return;  // checked against the checkpoint by the caller
  std::vector<fs::path> present;
  for (const char* f : kRunFiles)
    if (fs::exists(dir / f, ec)) present.push_back(dir / f);
  for (const auto& p : present)
    if (!fs::is_regular_file(p, ec))
      throw OutputError(p.string() +
                        " is a folder or another non-file where a run's file belongs; "
                        "remove it (nothing was changed)");
  if (!present.empty() && !o.force)
    throw OutputError(dir.string() + " holds another run's results (" +
                      present.front().filename().string() +
                      "); use --resume to continue that run or --force to overwrite it");
  for (const auto& p : present) fs::remove(p, ec);
  fs::create_directories(dir, ec);
  if (ec)
    throw OutputError("cannot create the output folder " + dir.string() + ": " + ec.message());
}

void write_text(const fs::path& p, const std::string& text) {
  try {
    io::atomic_write_file(p, text);
  } catch (const Error& e) {
    throw OutputError(std::string("cannot write ") + p.string() + ": " + e.what());
  }
}

Json paper_numbers() {
  return {{"stage1",
           {{"touch_success_rate", 0.76}, {"miss_distance_cm", {{"mean", 3.5}, {"sd", 1.3}}}}},
          {"stage2",
           {{"grasp_success_rate", nullptr},
            {"note", "the paper reports Stage 2 only as figures 5a and 5b"}}}};
}

}  // namespace

namespace {

// FNV-1a of a network's checkpoint bytes, so a report shows that learning changed it.
std::string fingerprint(const std::string& bytes) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(io::fnv1a64(bytes)));
  return std::string(b);
}

// One run of the experiment in its folder, one method per phase (docs/experiment.md): Stage 1's
// training with its learning curve, its held-out evaluation, Stage 2's training, the grid with
// and without the perturbation, the grasp ceiling, and the report. run() takes the phases in
// order from wherever the checkpoint left off; each phase ends with a checkpoint, and a phase
// that --stop-after interrupts returns false (the run then writes a partial report).
class ExperimentRun {
 public:
  ExperimentRun(const ExperimentConfig& config, const physics::BackendRegistry& registry,
                const std::string& backend, const RunOptions& options)
      : t0_(std::chrono::steady_clock::now()),
        config_(config),
        backend_(backend),
        options_(options),
        dir_(options.out_dir),
        config_json_(to_json(config_)),
        c1_(config_.resolved_stage1()),
        c2_(config_.resolved_stage2()),
        s1_(Stage1::create(c1_, registry, backend)),
        reach_initial_(fingerprint(s1_.network().to_bytes())) {}

  // The folder: fresh (config.json written) or resumed from its checkpoint.
  void open();

  std::string run() {
    if (!train_stage1()) return stop();
    evaluate_stage1();
    if (!train_stage2()) return stop();
    evaluate_grid(true);
    evaluate_grid(false);
    find_ceiling();
    return write_report();
  }

  // The phases: each runs when the run stands at it and does nothing otherwise.
  bool train_stage1();
  void evaluate_stage1();
  bool train_stage2();
  void evaluate_grid(bool perturbed);
  void find_ceiling();
  // report.json as the run stands: complete once done (then the final wall time saved),
  // else partial (saved first).
  std::string write_report() {
    if (rec_.phase != done) return stop();
    const std::string text = report(true);
    write_text(dir_ / "report.json", text);
    save();  // the final wall time
    return text;
  }

  std::uint32_t phase() const { return rec_.phase; }
  const ExperimentConfig& config() const { return config_; }
  const Stage1& stage1() const { return s1_; }
  const Stage2* stage2() const { return s2_ ? &*s2_ : nullptr; }

 private:
  void make_stage2() {
    s2_.emplace(Stage2::create(c2_, s1_));
    perturbation_initial_ = fingerprint(s2_->perturbation_network().to_bytes());
  }
  double elapsed() const { return wall_before_ + seconds_since(t0_); }
  void notify(const char* phase, int done, int total) const {
    if (options_.progress) options_.progress(Progress{phase, done, total});
  }
  long trials_done() const { return long(s1_.trials_done()) + (s2_ ? s2_->trials_done() : 0); }
  bool interrupted() const {
    return options_.stop_after >= 0 && trials_done() >= options_.stop_after;
  }
  // trials.csv and checkpoint.bin as they stand.
  void save() {
    const detail::AddSeconds timed(io_seconds_);
    rec_.total_wall = elapsed();
    Checkpoint c{config_json_, backend_, rec_, s1_.state_bytes(), s2_ ? s2_->state_bytes() : ""};
    write_text(dir_ / "trials.csv", std::string(kCsvHeader) + rec_.csv);
    write_text(dir_ / "checkpoint.bin", to_bytes(c));
  }
  // Interrupted (--stop-after): saved, with a partial report.
  std::string stop() {
    save();
    const std::string text = report(false);
    write_text(dir_ / "report.json", text);
    return text;
  }
  std::string report(bool complete) const;

  const std::chrono::steady_clock::time_point t0_;
  const ExperimentConfig config_;
  const std::string backend_;
  const RunOptions& options_;
  const fs::path dir_;
  const std::string config_json_;
  const Stage1Config c1_;
  const Stage2Config c2_;
  Stage1 s1_;
  std::optional<Stage2> s2_;
  const std::string reach_initial_;
  std::string perturbation_initial_;
  Record rec_;
  double wall_before_ = 0;  // s of wall time before this invocation (a resumed run's)
  double io_seconds_ = 0;   // s writing trials.csv and checkpoint.bin, this process
};

void ExperimentRun::open() {
  if (!options_.resume) {
    write_text(dir_ / "config.json", config_json_);
    return;
  }
  const fs::path cp = dir_ / "checkpoint.bin";
  std::error_code ec;
  if (!fs::exists(cp, ec))
    throw OutputError("nothing to resume in " + dir_.string() + ": no checkpoint.bin");
  Checkpoint c;
  try {
    c = detail::checkpoint_from_bytes(io::read_whole_file(cp), cp.string());
  } catch (const Error& e) {
    throw OutputError(std::string("cannot resume: ") + e.what());
  }
  if (c.backend != backend_)
    throw OutputError("cannot resume " + dir_.string() + ": its run is on backend '" + c.backend +
                      "', not '" + backend_ + "'");
  if (c.config_json != config_json_)
    throw OutputError("cannot resume " + dir_.string() +
                      ": its run has another config (see its config.json); resume with that "
                      "config, or start afresh with --force");
  try {
    const auto& g = c2_.grid;
    detail::check_record(c.record, std::size_t(g[0]) * std::size_t(g[1]) * std::size_t(g[2]),
                         cp.string());
    s1_.restore(c.stage1_state, cp.string());
    if (!c.stage2_state.empty()) {
      make_stage2();
      s2_->restore(c.stage2_state, cp.string());
    }
  } catch (const Error& e) {
    throw OutputError(std::string("cannot resume: ") + e.what());
  }
  rec_ = std::move(c.record);
  wall_before_ = rec_.total_wall;
}

bool ExperimentRun::train_stage1() {
  if (rec_.phase != stage1_training) return true;
  const auto curve_set = s1_.held_out_targets(c1_.curve_targets);
  auto curve_point = [&] {
    const Evaluation e = s1_.evaluate(curve_set, c1_.threads);
    add_stage1_rows(rec_, "curve", curve_set, e);
    rec_.curve.push_back(
        {{"trial", s1_.trials_done()}, {"rmse_cm", e.rmse_cm}, {"success_rate", e.success_rate}});
  };
  const auto t1 = std::chrono::steady_clock::now();
  const double before = rec_.stage1_wall;
  if (c1_.curve_interval > 0 && s1_.trials_done() == 0 && rec_.curve.empty()) curve_point();
  // Until the last trial, or until --stop-after's count of trials.
  const int until = options_.stop_after >= 0
                        ? int(std::min<long>(c1_.trials, std::max(0L, options_.stop_after)))
                        : c1_.trials;
  s1_.train(until, [&](int first, const std::vector<TrialResult>& batch, bool point) {
    for (std::size_t k = 0; k < batch.size(); ++k) {
      const TrialResult& r = batch[k];
      const int i = first + int(k);
      add_row(rec_, 1, "train", i, s1_.training_target(i), r, Eigen::Vector3d::Zero(),
              to_string(r.end), false, false);
    }
    if (point) curve_point();
    rec_.stage1_wall = before + seconds_since(t1);
    save();
    notify("stage1", s1_.trials_done(), c1_.trials);
  });
  if (s1_.trials_done() < c1_.trials) {
    rec_.stage1_wall = before + seconds_since(t1);
    return false;
  }
  rec_.phase = stage1_eval;
  return true;
}

void ExperimentRun::evaluate_stage1() {
  if (rec_.phase != stage1_eval) return;
  const auto t1 = std::chrono::steady_clock::now();
  const auto targets = s1_.held_out_targets(c1_.eval_targets);
  notify("stage1-eval", 0, int(targets.size()));
  const Evaluation e = s1_.evaluate(targets, c1_.threads);
  add_stage1_rows(rec_, "eval", targets, e);
  rec_.stage1_eval = stage1_eval_json(targets, e);
  rec_.stage1_wall += seconds_since(t1);
  rec_.phase = stage2_training;
  make_stage2();
  save();
  notify("stage1-eval", int(targets.size()), int(targets.size()));
}

bool ExperimentRun::train_stage2() {
  if (rec_.phase != stage2_training) return true;
  if (!s2_) make_stage2();  // resumed from a checkpoint written before Stage 2 began
  const auto t1 = std::chrono::steady_clock::now();
  const double before = rec_.stage2_wall;
  while (s2_->trials_done() < c2_.trials) {
    if (interrupted()) {
      rec_.stage2_wall = before + seconds_since(t1);
      return false;
    }
    const int first = s2_->trials_done();
    // Up to the next multiple of kTrialsPerBatch trials per call; a checkpoint follows.
    long n = detail::kTrialsPerBatch - first % detail::kTrialsPerBatch;
    if (options_.stop_after >= 0) n = std::clamp(options_.stop_after - trials_done(), 1L, n);
    const std::vector<GraspTrialResult> batch = s2_->run_batch(int(n));
    for (std::size_t k = 0; k < batch.size(); ++k) {
      const GraspTrialResult& r = batch[k];
      const int i = first + int(k);
      add_row(rec_, 2, "train", i, s2_->training_target(i), r.reach, r.perturbation, outcome(r),
              r.opposition, r.grasped);
      rec_.stage2_outcomes += r.grasped ? 'G' : r.opposition ? 'o' : '.';
    }
    rec_.stage2_wall = before + seconds_since(t1);
    save();
    notify("stage2", s2_->trials_done(), c2_.trials);
  }
  rec_.phase = stage2_eval;
  return true;
}

// The grid, with the learnt perturbation or without it; each is a phase of its own.
void ExperimentRun::evaluate_grid(bool perturbed) {
  if (rec_.phase != (perturbed ? stage2_eval : stage2_eval_unperturbed)) return;
  const auto points = s2_->grid();
  const char* phase = perturbed ? "stage2-eval" : "stage2-eval-unperturbed";
  const auto t1 = std::chrono::steady_clock::now();
  notify(phase, 0, int(points.size()));
  const GraspEvaluation e = s2_->evaluate(points, perturbed, c2_.threads);
  add_stage2_rows(rec_, perturbed ? "eval" : "eval_noperturb", e);
  (perturbed ? rec_.stage2_eval : rec_.stage2_eval_u) = stage2_eval_json(e);
  rec_.stage2_wall += seconds_since(t1);
  rec_.phase = perturbed ? stage2_eval_unperturbed : stage2_ceiling;
  save();
  notify(phase, int(points.size()), int(points.size()));
}

void ExperimentRun::find_ceiling() {
  if (rec_.phase != stage2_ceiling) return;
  if (c2_.ceiling) {
    const auto points = s2_->grid();
    const auto t1 = std::chrono::steady_clock::now();
    notify("stage2-ceiling", 0, int(points.size()));
    rec_.stage2_ceiling =
        stage2_ceiling_json(*s2_, points, rec_.stage2_eval, rec_.stage2_eval_u, rec_.sim_steps);
    rec_.stage2_wall += seconds_since(t1);
    notify("stage2-ceiling", int(points.size()), int(points.size()));
  }
  rec_.phase = done;
  save();
}

std::string ExperimentRun::report(bool complete) const {
  Json j;
  j["format"] = "graspling-experiment-report";
  j["format_version"] = 1;
  j["graspling_version"] = version();
  j["backend"] = backend_;
  j["seed"] = config_.seed;
  j["status"] = complete ? "complete" : "partial";
  j["config"] = Json::parse(config_json_);
  Json st1;
  st1["trials"] = s1_.trials_done();
  st1["rewarded_trials"] = s1_.rewarded_trials();
  st1["failed_trials"] = s1_.failed_trials();
  st1["learning_curve"] = rec_.curve;
  if (!rec_.stage1_eval.is_null()) st1["eval"] = rec_.stage1_eval;
  st1["wall_s"] = rec_.stage1_wall;
  j["stage1"] = st1;
  if (s2_) {
    Json st2;
    st2["trials"] = s2_->trials_done();
    st2["rewarded_trials"] = s2_->rewarded_trials();
    st2["opposition_trials"] = s2_->opposition_trials();
    st2["stable_trials"] = s2_->stable_trials();
    st2["failed_trials"] = s2_->failed_trials();
    st2["learning_curve"] = stage2_curve(rec_.stage2_outcomes, c2_.curve_interval);
    if (!rec_.stage2_eval.is_null()) {
      Json e = rec_.stage2_eval;
      if (!rec_.stage2_eval_u.is_null()) e["without_perturbation"] = rec_.stage2_eval_u;
      st2["eval"] = e;
    }
    if (!rec_.stage2_ceiling.is_null()) st2["ceiling"] = rec_.stage2_ceiling;
    st2["wall_s"] = rec_.stage2_wall;
    j["stage2"] = st2;
  }
  Json nets;
  nets["reach_initial"] = reach_initial_;
  nets["reach_after_stage1"] = fingerprint(s1_.network().to_bytes());
  if (s2_) {
    nets["reach_final"] = fingerprint(s2_->reach_network().to_bytes());
    nets["perturbation_initial"] = perturbation_initial_;
    nets["perturbation_final"] = fingerprint(s2_->perturbation_network().to_bytes());
  }
  j["networks"] = nets;
  j["paper"] = paper_numbers();
  j["timing"] = {{"wall_s", elapsed()},
                 {"sim_steps", rec_.sim_steps},
                 {"stage1_wall_s", rec_.stage1_wall},
                 {"stage2_wall_s", rec_.stage2_wall},
                 {"threads", config_.threads},
                 {"stage1_learning_s", s1_.learning_time()},
                 {"stage2_learning_s", s2_ ? s2_->learning_time() : 0.0},
                 {"io_s", io_seconds_}};
  return j.dump(2) + "\n";
}

// The config as it runs: the report and the checkpoint carry the numbers that ran, so the
// backend's solver iterations where the config leaves them to the backend (0).
ExperimentConfig as_run(const ExperimentConfig& given, const physics::BackendRegistry& registry,
                        const std::string& backend) {
  validate(given);
  (void)registry.info(backend);  // BackendError naming the backends there are
  ExperimentConfig config = given;
  if (config.stage1.trial.world.solver_iterations == 0)
    config.stage1.trial.world.solver_iterations = default_solver_iterations(registry, backend);
  return config;
}

}  // namespace

const char* to_string(RunPhase phase) {
  switch (phase) {
    case RunPhase::stage1_training:
      return "stage1_training";
    case RunPhase::stage1_eval:
      return "stage1_eval";
    case RunPhase::stage2_training:
      return "stage2_training";
    case RunPhase::stage2_eval:
      return "stage2_eval";
    case RunPhase::stage2_eval_unperturbed:
      return "stage2_eval_unperturbed";
    case RunPhase::stage2_ceiling:
      return "stage2_ceiling";
    case RunPhase::done:
      return "done";
  }
  return "?";
}

static_assert(int(RunPhase::stage1_training) == int(stage1_training) &&
                  int(RunPhase::stage1_eval) == int(stage1_eval) &&
                  int(RunPhase::stage2_training) == int(stage2_training) &&
                  int(RunPhase::stage2_eval) == int(stage2_eval) &&
                  int(RunPhase::stage2_eval_unperturbed) == int(stage2_eval_unperturbed) &&
                  int(RunPhase::stage2_ceiling) == int(stage2_ceiling) &&
                  int(RunPhase::done) == int(done),
              "RunPhase mirrors the checkpoint's phase numbers");

struct Experiment::Impl {
  // In this order: the options outlive the run that keeps a reference to them, and the lock
  // is taken before the folder is touched and released after the run's last write.
  RunOptions options;
  std::optional<FolderLock> lock;
  std::optional<ExperimentRun> run;

  // PhaseError unless the run has reached `phase` (the phase method `what` runs).
  void require(detail::Phase phase, const char* what, const char* first) const {
    if (run->phase() < std::uint32_t(phase))
      throw PhaseError(std::string(what) + ": the run stands at " +
                       to_string(RunPhase(run->phase())) + "; " + first + " first");
  }
};

Experiment::Experiment(const ExperimentConfig& config, const physics::BackendRegistry& registry,
                       const std::string& backend, RunOptions options)
    : impl_(std::make_unique<Impl>()) {
  const ExperimentConfig c = as_run(config, registry, backend);
  impl_->options = std::move(options);
  if (!impl_->options.folder_locked) impl_->lock.emplace(impl_->options.out_dir);
  prepare_folder(impl_->options.out_dir, impl_->options);
  impl_->run.emplace(c, registry, backend, impl_->options);
  impl_->run->open();
}

Experiment::~Experiment() = default;
Experiment::Experiment(Experiment&&) noexcept = default;
Experiment& Experiment::operator=(Experiment&&) noexcept = default;

RunPhase Experiment::phase() const {
  return RunPhase(impl_->run->phase());
}
bool Experiment::train_stage1() {
  return impl_->run->train_stage1();
}
void Experiment::evaluate_stage1() {
  impl_->require(stage1_eval, "evaluate_stage1", "train_stage1");
  impl_->run->evaluate_stage1();
}
bool Experiment::train_stage2() {
  impl_->require(stage2_training, "train_stage2", "evaluate_stage1");
  return impl_->run->train_stage2();
}
void Experiment::evaluate_grid(bool perturbed) {
  if (perturbed)
    impl_->require(stage2_eval, "evaluate_grid(perturbed)", "train_stage2");
  else
    impl_->require(stage2_eval_unperturbed, "evaluate_grid(unperturbed)",
                   "evaluate_grid(perturbed)");
  impl_->run->evaluate_grid(perturbed);
}
void Experiment::find_ceiling() {
  impl_->require(stage2_ceiling, "find_ceiling", "evaluate_grid(unperturbed)");
  impl_->run->find_ceiling();
}
std::string Experiment::write_report() {
  return impl_->run->write_report();
}
std::string Experiment::run() {
  return impl_->run->run();
}
const ExperimentConfig& Experiment::config() const {
  return impl_->run->config();
}
const Stage1& Experiment::stage1() const {
  return impl_->run->stage1();
}
const Stage2* Experiment::stage2() const {
  return impl_->run->stage2();
}

std::string run_experiment(const ExperimentConfig& config, const physics::BackendRegistry& registry,
                           const std::string& backend, const RunOptions& options) {
  return Experiment(config, registry, backend, options).run();
}

}  // namespace graspling::experiment
