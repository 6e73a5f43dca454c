// The grasp ceiling's engine-free parts: the candidate perturbations and the failure causes.

#include <catch2/catch.hpp>

#include "graspling/common/errors.hpp"
#include "graspling/experiment/grasp_ceiling.hpp"

using namespace graspling;
using namespace graspling::experiment;

TEST_CASE("ceiling candidates span the grid, none first, then by size", "[experiment]") {
  GraspCeilingConfig c;
  c.points = {1, 5, 3};
  c.span = {0.4, 0.6, 0.3};
  const auto v = ceiling_candidates(c);
  REQUIRE(v.size() == 15);
  CHECK(v[0].isZero());
  for (std::size_t i = 1; i < v.size(); ++i) CHECK(v[i].norm() >= v[i - 1].norm() - 1e-12);
  for (const auto& p : v) {
    CHECK(p[0] == 0.0);  // one yaw point: 0 only
    CHECK(std::abs(p[1]) <= 0.6 + 1e-12);
    CHECK(std::abs(p[2]) <= 0.3 + 1e-12);
  }
  CHECK(v.back().cwiseAbs().isApprox(Eigen::Vector3d(0, 0.6, 0.3)));
  // An even count has no 0: the search then starts at the smallest perturbation.
  c.points = {2, 1, 1};
  const auto w = ceiling_candidates(c);
  REQUIRE(w.size() == 2);
  CHECK(std::abs(w[0][0]) == Approx(0.4));
}

TEST_CASE("ceiling candidates around a center start at it and keep their spacing", "[experiment]") {
  GraspCeilingConfig c;
  c.points = {1, 3, 3};
  c.span = {0.0, 0.02, 0.02};
  const auto around_zero = ceiling_candidates(c);
  c.center = {0.1, -0.6, 0.4};
  const auto v = ceiling_candidates(c);
  REQUIRE(v.size() == around_zero.size());
  const Eigen::Vector3d center(0.1, -0.6, 0.4);
  CHECK(v[0].isApprox(center));
  for (std::size_t i = 0; i < v.size(); ++i) CHECK((v[i] - center - around_zero[i]).norm() < 1e-12);
  for (std::size_t i = 1; i < v.size(); ++i)
    CHECK((v[i] - center).norm() >= (v[i - 1] - center).norm() - 1e-12);
}

TEST_CASE("a bad ceiling config is refused naming the field", "[experiment]") {
  GraspCeilingConfig c;
  c.points = {1, 0, 5};
  CHECK_THROWS_WITH(validate(c), Catch::Contains("GraspCeilingConfig.points"));
  c = {};
  c.span[2] = -0.1;
  CHECK_THROWS_WITH(validate(c), Catch::Contains("GraspCeilingConfig.span"));
  c = {};
  c.center[1] = 2.5;
  CHECK_THROWS_WITH(validate(c), Catch::Contains("GraspCeilingConfig.center"));
  c = {};
  c.threads = 0;
  CHECK_THROWS_WITH(validate(c), Catch::Contains("GraspCeilingConfig.threads"));
}

TEST_CASE("a grasp trial's failure is named by the first thing that went wrong", "[experiment]") {
  GraspTrialResult r;
  CHECK(grasp_failure(r) == GraspFailure::missed);
  r.reach.touched = true;  // by the back of a digit: no reflex
  CHECK(grasp_failure(r) == GraspFailure::pushed_off);
  r.reflex_triggered = true;
  CHECK(grasp_failure(r) == GraspFailure::no_opposition);
  r.target_shift_closed = 0.10;  // carried along in the hand: not shoved
  CHECK(grasp_failure(r) == GraspFailure::no_opposition);
  r.hand_to_axis_closed = 0.05;
  CHECK(grasp_failure(r) == GraspFailure::shoved_away);
  r.hand_to_axis_closed = 0.0;
  r.tested = true;
  r.test.stayed = false;
  CHECK(grasp_failure(r) == GraspFailure::dropped);
  r.test.stayed = true;
  r.test.contact_kept = false;
  CHECK(grasp_failure(r) == GraspFailure::lost_contact);
  r.test.contact_kept = true;
  CHECK(grasp_failure(r) == GraspFailure::slipped);
  r.grasped = true;
  CHECK(grasp_failure(r) == GraspFailure::none);
  r.grasped = false;
  r.reach.end = TrialEnd::failed;
  r.reach.pads_intact = false;
  CHECK(grasp_failure(r) == GraspFailure::pad_torn);
  r.reach.pads_intact = true;
  CHECK(grasp_failure(r) == GraspFailure::engine_failure);
  for (int k = 0; k < kGraspFailures; ++k) CHECK(std::string(to_string(GraspFailure(k))) != "?");
}
