// The final-state check of every trial (TrialConfig::state_check): a state it refuses ends
// the trial failed, says why, and teaches nothing. The thresholds are set below what any
// trial's state meets, so each check is seen to fire; the defaults pass the trials of every
// other test (the pinned digests of test_trial_loop.cpp did not move).

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>

#include "support/backends.hpp"

#include "graspling/backends.hpp"
#include "graspling/experiment/grasp_trial.hpp"
#include "graspling/experiment/trial.hpp"

using namespace graspling;
using namespace graspling::experiment;
using graspling::test::backends_under_test;

namespace {

TrialSetup setup_with(const std::string& backend, const StateCheckConfig& check) {
  auto arm = std::make_shared<const body::ArmModel>(body::ArmModel::create({}));
  TrialConfig tc;
  tc.state_check = check;
  return TrialSetup::create(default_registry(), backend, arm, {}, {}, tc);
}

scene::TargetSample a_target(const TrialSetup& setup) {
  auto stream = scene::TargetStream::training(5);
  return scene::TargetSampler::create(setup.arm).draw(stream);
}

}  // namespace

TEST_CASE("a trial whose final state fails the check ends failed and teaches nothing",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  const TrialSetup plain = setup_with(backend, {});
  const scene::TargetSample where = a_target(plain);
  const Eigen::Vector3d own = where.motor_state.head<3>();
  auto goal = [&](const Eigen::Vector3d&) { return own; };
  const TrialResult ok = run_trial(plain, where, goal);
  INFO(backend << ": " << to_string(ok.end) << ", reward " << ok.best_reward);
  REQUIRE(ok.end == TrialEnd::touched);
  CHECK(ok.state_problem.empty());

  StateCheckConfig chain;
  chain.max_chain_gap = 1e-12;  // no engine's chain is that exact
  const TrialResult a = run_trial(setup_with(backend, chain), where, goal);
  CHECK(a.end == TrialEnd::failed);
  CHECK_THAT(a.state_problem, Catch::Contains("from its forward kinematics"));
  CHECK(a.best_reward == 0);
  CHECK_FALSE(a.touched);
  CHECK(a.touched_before_failure);
  CHECK(a.steps == ok.steps);  // the check only judges: the physics was the same

  StateCheckConfig deep;
  deep.max_depth = 1e-12;  // a touch at the end has some penetration
  const TrialResult b = run_trial(setup_with(backend, deep), where, goal);
  CHECK(b.end == TrialEnd::failed);
  CHECK_THAT(b.state_problem, Catch::Contains("deep") && Catch::Contains("through another"));

  // Stage 2's trial too, after its grasp test.
  auto none = [](const Eigen::Vector3d&) { return Eigen::Vector3d::Zero().eval(); };
  const GraspTrialResult g =
      run_grasp_trial(setup_with(backend, chain), GraspTrialConfig{}, where, goal, none);
  CHECK(g.reach.end == TrialEnd::failed);
  CHECK_THAT(g.reach.state_problem, Catch::Contains("from its forward kinematics"));
  CHECK(g.reward == 0);
  CHECK_FALSE(g.grasped);
  CHECK_FALSE(g.opposition);
  CHECK(std::string(outcome(g)) == "failed");
}

TEST_CASE("the state check's thresholds are config keys, refused out of range", "[experiment]") {
  for (double bad : {0.0, -1.0, std::nan("")}) {
    TrialConfig c;
    c.state_check.max_chain_gap = bad;
    CHECK_THROWS_WITH(validate(c), Catch::Contains("TrialConfig.state_check.max_chain_gap"));
    c = TrialConfig{};
    c.state_check.max_depth = bad;
    CHECK_THROWS_WITH(validate(c), Catch::Contains("TrialConfig.state_check.max_depth"));
  }
  TrialConfig c;
  c.state_check.joint_slack = -0.1;
  CHECK_THROWS_WITH(validate(c), Catch::Contains("TrialConfig.state_check.joint_slack"));
}
