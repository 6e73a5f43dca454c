#pragma once
// Private: a run's checkpoint.bin, the record of what the run has done (phase, learning curve,
// evaluations, trial rows, wall times) with the stages' learning state, and its byte form.
// experiment.cpp writes and reads it; the fuzzers (fuzz/) read it.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace graspling::experiment::detail {

// The run's phases, in order; a checkpoint records the one under way.
enum Phase : std::uint32_t {
  stage1_training = 0,
  stage1_eval = 1,
  stage2_training = 2,
  stage2_eval = 3,
  stage2_eval_unperturbed = 4,
  stage2_ceiling = 5,
  done = 6,
};

// Everything a run has done so far, apart from the stages' learning state.
struct Record {
  using Json = nlohmann::ordered_json;
  std::uint32_t phase = stage1_training;
  Json curve = Json::array();       // Stage 1's learning curve points
  Json stage1_eval;                 // null until done
  Json stage2_eval, stage2_eval_u;  // null until done
  Json stage2_ceiling;              // null until done (or when Stage2Config::ceiling is off)
  std::string csv;                  // rows, header excluded
  std::string stage2_outcomes;  // per Stage 2 training trial: '.', 'o' (opposition), 'G' (grasp)
  std::uint64_t sim_steps = 0;
  double stage1_wall = 0, stage2_wall = 0, total_wall = 0;  // s, summed over resumes
};

// 2: the Stage 2 training outcomes (for its learning curve) follow the trial rows.
// 4: the trial rows carry motor_twist and state_hash (a replay's check).
inline constexpr std::uint32_t kCheckpointVersion = 4;

struct Checkpoint {
  std::string config_json;
  std::string backend;
  Record record;
  std::string stage1_state, stage2_state;  // stage2_state empty before Stage 2
};

// checkpoint.bin's bytes: magic "GRSPEXP1", version, the config and backend, the record, the
// stages' states (Stage1::state_bytes, Stage2::state_bytes), checksum.
std::string to_bytes(const Checkpoint& c);
// Reads to_bytes()'s form back; FormatError naming `source` for anything else. The stages'
// states are returned as bytes, for Stage1::restore and Stage2::restore.
Checkpoint checkpoint_from_bytes(std::string_view bytes, const std::string& source);
// Refuses (FormatError naming `source`) a record that a resumed run cannot use: learning
// curve or evaluations of another kind than the run writes, results missing for a phase
// marked done or present for one not yet done, or grid evaluations (objects whose "points"
// hold a boolean "grasped" each) of other than `grid_points` points.
void check_record(const Record& rec, std::size_t grid_points, const std::string& source);

}  // namespace graspling::experiment::detail
