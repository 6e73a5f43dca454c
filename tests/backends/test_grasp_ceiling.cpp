// The grasp ceiling on every backend: a tiny grid searched from the targets' own motor
// states; its counts agree with the trials it ran, and the found perturbation grasps again.

#include <catch2/catch.hpp>

#include "support/backends.hpp"

#include "graspling/backends.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/experiment/grasp_ceiling.hpp"

using namespace graspling;
using namespace graspling::experiment;
using graspling::test::backends_under_test;

namespace {
/// The trial setup of the defaults: no reach network is needed, the goals are given.
Stage1 untrained_stage1(const std::string& backend) {
  Stage1Config s1;
  s1.trials = 0;
  return Stage1::create(s1, default_registry(), backend);
}
}  // namespace

TEST_CASE("the grasp ceiling searches each grid point and its report adds up",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  const Stage1 stage1 = untrained_stage1(backend);
  Stage2Config s2;
  s2.grid = {2, 1, 2};
  GraspCeilingConfig c;
  c.points = {1, 3, 1};
  c.span = {0, 0.3, 0};
  const CeilingReport rep = grasp_ceiling(stage1, s2, CeilingStart::own, c);
  REQUIRE(rep.points.size() == 4);
  REQUIRE(rep.candidates.size() == 3);
  int graspable = 0, trials = 0, causes = 0;
  for (const CeilingPoint& p : rep.points) {
    INFO(backend << " point " << p.where.motor_state.transpose());
    CHECK(p.goal.isApprox(p.where.motor_state.head<3>()));  // from its own motor state
    CHECK(p.tried >= 1);
    CHECK(p.tried == int(p.outcomes.size()));
    // Stops at its first grasp: a grasp is the last outcome, and the only one.
    CHECK(p.grasps == (p.graspable ? 1 : 0));
    if (p.graspable) CHECK(p.outcomes.back() == GraspFailure::none);
    if (!p.graspable) CHECK(p.tried == 3);
    graspable += p.graspable;
    trials += p.tried;
  }
  for (int n : rep.causes) causes += n;
  CHECK(rep.graspable == graspable);
  CHECK(rep.trials == trials);
  CHECK(causes == trials);
  CHECK(rep.ceiling == Approx(graspable / 4.0));
  // The first grasping perturbation grasps again in a trial of its own (trials are pure).
  for (const CeilingPoint& p : rep.points)
    if (p.graspable) {
      const auto r = run_grasp_trial(
          stage1.setup(), s2.trial, p.where, [&](const Eigen::Vector3d&) { return p.goal; },
          [&](const Eigen::Vector3d&) { return p.best; });
      CHECK(r.grasped);
      break;
    }
}

TEST_CASE("the grasp ceiling refuses goals that do not match the locations", "[backend]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  const Stage1 stage1 = untrained_stage1(backend);
  const auto grid = stage1.sampler().grid({2, 1, 1});
  CHECK_THROWS_WITH(
      grasp_ceiling(stage1.setup(), GraspTrialConfig{}, grid, {Eigen::Vector3d::Zero()}),
      Catch::Contains("grasp_ceiling.goals"));
}

TEST_CASE("the grasp ceiling of given goals searches Stage 2's grid from them",
          "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(backends_under_test()));
  const Stage1 stage1 = untrained_stage1(backend);
  Stage2Config s2;
  s2.grid = {2, 1, 1};
  GraspCeilingConfig c;
  c.points = {1, 1, 1};
  c.span = {0, 0, 0};
  const CeilingReport own = grasp_ceiling(stage1, s2, CeilingStart::own, c);
  // A run's final goals stand in here: each grid point's own state, then the same shifted.
  std::vector<Eigen::Vector3d> goals;
  for (const CeilingPoint& p : own.points) goals.push_back(p.where.motor_state.head<3>());
  const CeilingReport given = grasp_ceiling(stage1, s2, goals, c);
  REQUIRE(given.points.size() == 2);
  for (std::size_t k = 0; k < 2; ++k) {
    CHECK(given.points[k].goal.isApprox(goals[k]));
    CHECK(given.points[k].outcomes == own.points[k].outcomes);  // the same trial, bit for bit
  }
  for (Eigen::Vector3d& g : goals) g += Eigen::Vector3d(0.05, -0.1, 0.2);
  const CeilingReport moved = grasp_ceiling(stage1, s2, goals, c);
  for (std::size_t k = 0; k < 2; ++k) CHECK(moved.points[k].goal.isApprox(goals[k]));
  goals.pop_back();
  CHECK_THROWS_WITH(grasp_ceiling(stage1, s2, goals, c), Catch::Contains("grasp_ceiling.goals"));
}
