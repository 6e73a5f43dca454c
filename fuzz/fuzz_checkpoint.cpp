// Fuzzes the readers of a run's checkpoint.bin, as `graspling experiment --resume` uses them:
// the checkpoint itself (detail::checkpoint_from_bytes: config, backend, the run's record,
// the stages' states), detail::check_record (what a resumed run needs of the record), then
// Stage1::restore and Stage2::restore of the states it holds, then what the resumed run does
// with the record (the report's sections, the learning curve it extends, the evaluations the
// grasp ceiling reads, as if stage2.ceiling were on). Each input also goes to Stage1::restore
// and Stage2::restore directly (their own magic numbers tell them apart), so their formats
// are fuzzed without an enclosing checkpoint.
//
// Every input runs twice: as it is, and with its checksum made right (checksum.hpp).
//
// An accepted state must be consistent (0 <= counters <= trials done <= the config's trials)
// and what the writer writes from it must read back.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "../core/experiment/src/checkpoint.hpp"
#include "checksum.hpp"
#include "fixture.hpp"
#include "harness.hpp"

namespace {

using graspling::experiment::Stage1;
using graspling::experiment::Stage2;
namespace detail = graspling::experiment::detail;
using Json = detail::Record::Json;

void check_stage1(const Stage1& s) {
  const int done = s.trials_done();
  fuzz::check(0 <= done && done <= s.config().trials, "Stage 1 restored with trials done " +
                                                          std::to_string(done) + " of " +
                                                          std::to_string(s.config().trials));
  fuzz::check(0 <= s.rewarded_trials() && s.rewarded_trials() <= done && 0 <= s.failed_trials() &&
                  s.failed_trials() <= done,
              "Stage 1 restored with counters out of range: rewarded " +
                  std::to_string(s.rewarded_trials()) + ", failed " +
                  std::to_string(s.failed_trials()) + " of " + std::to_string(done));
  Stage1 again = s;
  fuzz::check(fuzz::accepts([&] { again.restore(s.state_bytes(), "state_bytes"); }),
              "a restored Stage 1's state_bytes do not restore");
}

void check_stage2(const Stage2& s) {
  const int done = s.trials_done();
  fuzz::check(0 <= done && done <= s.config().trials, "Stage 2 restored with trials done " +
                                                          std::to_string(done) + " of " +
                                                          std::to_string(s.config().trials));
  for (int n : {s.rewarded_trials(), s.opposition_trials(), s.stable_trials(), s.failed_trials()})
    fuzz::check(0 <= n && n <= done, "Stage 2 restored with a counter of " + std::to_string(n) +
                                         " for " + std::to_string(done) + " trials done");
  Stage2 again = s;
  fuzz::check(fuzz::accepts([&] { again.restore(s.state_bytes(), "state_bytes"); }),
              "a restored Stage 2's state_bytes do not restore");
}

// What run_experiment does with an accepted checkpoint's record when it resumes (see
// core/experiment/src/experiment.cpp): any exception here is a finding.
void use_record(const detail::Record& rec, std::size_t grid_size) {
  Json report;
  report["learning_curve"] = rec.curve;
  if (!rec.stage1_eval.is_null()) report["stage1_eval"] = rec.stage1_eval;
  if (!rec.stage2_eval.is_null()) {
    Json e = rec.stage2_eval;
    if (!rec.stage2_eval_u.is_null()) e["without_perturbation"] = rec.stage2_eval_u;
    report["stage2_eval"] = e;
  }
  if (!rec.stage2_ceiling.is_null()) report["ceiling"] = rec.stage2_ceiling;
  (void)report.dump(2);
  if (rec.phase == detail::stage1_training) {  // the curve grows by a point
    Json curve = rec.curve;
    curve.push_back({{"trial", 0}, {"rmse_cm", 0.0}, {"success_rate", 0.0}});
  }
  if (rec.phase == detail::stage2_ceiling) {  // the ceiling reads both evaluations' points
    const Json& with = rec.stage2_eval;
    const Json& without = rec.stage2_eval_u;
    for (std::size_t i = 0; i < grid_size; ++i) {
      (void)with["points"][i]["grasped"].get<bool>();
      (void)without["points"][i]["grasped"].get<bool>();
    }
  }
}

void read_checkpoint(std::string_view bytes) {
  const fuzz::Stages& stages = fuzz::Stages::get();
  static const std::size_t grid_size = stages.stage2->grid().size();
  std::optional<detail::Checkpoint> c;
  if (!fuzz::accepts([&] { c = detail::checkpoint_from_bytes(bytes, "checkpoint.bin"); })) return;
  fuzz::check(
      fuzz::accepts([&] { (void)detail::checkpoint_from_bytes(detail::to_bytes(*c), "w"); }),
      "an accepted checkpoint, written again, does not read back");
  // As run_experiment resumes: the record checked, then the stages restored.
  if (!fuzz::accepts([&] { detail::check_record(c->record, grid_size, "checkpoint.bin"); })) return;
  Stage1 s1 = *stages.stage1;
  if (!fuzz::accepts([&] { s1.restore(c->stage1_state, "checkpoint.bin"); })) return;
  check_stage1(s1);
  if (!c->stage2_state.empty()) {
    Stage2 s2 = *stages.stage2;
    if (!fuzz::accepts([&] { s2.restore(c->stage2_state, "checkpoint.bin"); })) return;
    check_stage2(s2);
  }
  if (fuzz::accepts([&] { use_record(c->record, grid_size); })) return;
  fuzz::finding("the resumed run's use of an accepted record throws a graspling::Error");
}

void read_states(std::string_view bytes) {
  const fuzz::Stages& stages = fuzz::Stages::get();
  Stage1 s1 = *stages.stage1;
  if (fuzz::accepts([&] { s1.restore(bytes, "stage1"); })) check_stage1(s1);
  Stage2 s2 = *stages.stage2;
  if (fuzz::accepts([&] { s2.restore(bytes, "stage2"); })) check_stage2(s2);
}

void read_all(std::string_view bytes) {
  read_checkpoint(bytes);
  read_states(bytes);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)fuzz::Stages::get();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  read_all(bytes);
  const std::string fixed = fuzz::with_checksum(bytes);
  if (!fixed.empty() && fixed != bytes) read_all(fixed);
  return 0;
}
