// What a resumed run needs of its checkpoint's record (detail::check_record): found by
// fuzz/fuzz_checkpoint, a checkpoint at the grasp ceiling whose grid evaluations lacked their
// points aborted the process on --resume (a JSON lookup of a key that is not there).

#include <catch2/catch.hpp>

#include <filesystem>
#include <memory>
#include <string>

#include "../../../core/experiment/src/checkpoint.hpp"
#include "graspling/common/binary_io.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/experiment/experiment.hpp"
#include "graspling/experiment/trial.hpp"
#include "support/stub_backend.hpp"

using namespace graspling;
using namespace graspling::experiment;
using Json = detail::Record::Json;

namespace {

using graspling::test::stub_registry;

Json points(std::size_t n) {
  Json p = Json::array();
  for (std::size_t i = 0; i < n; ++i) p.push_back({{"grasped", i % 2 == 0}});
  return p;
}

// A record as the run writes it at `phase`.
detail::Record record_at(std::uint32_t phase, std::size_t grid) {
  detail::Record r;
  r.phase = phase;
  r.curve = Json::array({{{"trial", 0}, {"rmse_cm", 3.0}, {"success_rate", 0.5}}});
  if (phase > detail::stage1_eval) r.stage1_eval = {{"n", 100}};
  if (phase > detail::stage2_eval) r.stage2_eval = {{"n", grid}, {"points", points(grid)}};
  if (phase > detail::stage2_eval_unperturbed) r.stage2_eval_u = r.stage2_eval;
  return r;
}

}  // namespace

TEST_CASE("a checkpoint's record is refused when a resumed run could not use it", "[experiment]") {
  const std::size_t grid = 147;
  for (std::uint32_t phase = detail::stage1_training; phase <= detail::done; ++phase)
    CHECK_NOTHROW(detail::check_record(record_at(phase, grid), grid, "cp"));
  auto refused = [&](detail::Record r) {
    CHECK_THROWS_AS(detail::check_record(r, grid, "cp"), FormatError);
  };
  detail::Record r = record_at(detail::stage1_training, grid);
  r.curve = 5;
  refused(r);
  r = record_at(detail::stage1_training, grid);
  r.stage1_eval = {{"n", 100}};  // an evaluation of a phase not done
  refused(r);
  r = record_at(detail::stage2_ceiling, grid);
  r.stage2_eval.erase("points");
  refused(r);
  r = record_at(detail::stage2_ceiling, grid);
  r.stage2_eval_u["points"] = points(grid - 1);
  refused(r);
  r = record_at(detail::stage2_ceiling, grid);
  r.stage2_eval["points"][3]["grasped"] = "yes";
  refused(r);
  r = record_at(detail::stage2_ceiling, grid);
  r.stage2_eval_u = nullptr;  // a phase done without its result
  refused(r);
  r = record_at(detail::done, grid);
  r.stage2_ceiling = Json::array();
  refused(r);
}

TEST_CASE("resuming at the grasp ceiling from evaluations without their points is refused",
          "[experiment]") {
  const physics::BackendRegistry registry = stub_registry();
  ExperimentConfig config;
  config.stage2.ceiling = true;
  // What run_experiment writes into the checkpoint: the backend's solver iterations.
  ExperimentConfig ran = config;
  ran.stage1.trial.world.solver_iterations = default_solver_iterations(registry, "stub");
  Stage1 s1 = Stage1::create(ran.resolved_stage1(), registry, "stub");
  Stage2 s2 = Stage2::create(ran.resolved_stage2(), s1);
  detail::Checkpoint c;
  c.config_json = to_json(ran);
  c.backend = "stub";
  c.record.phase = detail::stage2_ceiling;
  c.record.stage1_eval = {{"n", 100}};
  c.record.stage2_eval = {{"n", 147}};  // no "points"
  c.record.stage2_eval_u = {{"n", 147}};
  c.stage1_state = s1.state_bytes();
  c.stage2_state = s2.state_bytes();
  const auto dir = std::filesystem::temp_directory_path() / "graspling_test_resume_ceiling";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  io::atomic_write_file(dir / "checkpoint.bin", detail::to_bytes(c));
  RunOptions options;
  options.out_dir = dir;
  options.resume = true;
  CHECK_THROWS_WITH(run_experiment(config, registry, "stub", options),
                    Catch::Contains("cannot resume") && Catch::Contains("grid points"));
  std::filesystem::remove_all(dir);
}

TEST_CASE("a phase asked for before the run reaches it is refused naming both", "[experiment]") {
  const physics::BackendRegistry registry = stub_registry();
  const auto dir = std::filesystem::temp_directory_path() / "graspling_test_phase_order";
  std::filesystem::remove_all(dir);
  RunOptions options;
  options.out_dir = dir;
  {
    Experiment run(ExperimentConfig{}, registry, "stub", options);
    CHECK(run.phase() == RunPhase::stage1_training);
    CHECK(run.stage2() == nullptr);
    CHECK(run.config().stage1.trial.world.solver_iterations ==
          default_solver_iterations(registry, "stub"));  // as it runs
    CHECK_THROWS_AS(run.evaluate_stage1(), PhaseError);
    CHECK_THROWS_WITH(run.train_stage2(),
                      Catch::Contains("train_stage2: the run stands at stage1_training") &&
                          Catch::Contains("evaluate_stage1 first"));
    CHECK_THROWS_AS(run.evaluate_grid(true), PhaseError);
    CHECK_THROWS_AS(run.evaluate_grid(false), PhaseError);
    CHECK_THROWS_AS(run.find_ceiling(), PhaseError);
    CHECK(run.phase() == RunPhase::stage1_training);  // nothing ran
    CHECK(std::filesystem::exists(dir / "config.json"));
  }
  CHECK(std::string(to_string(RunPhase::stage2_eval_unperturbed)) == "stage2_eval_unperturbed");
  std::filesystem::remove_all(dir);
}
