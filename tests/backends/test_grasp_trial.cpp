// The Stage 2 trial on every backend: the perturbation is applied and removed, the reflex
// closes the hand, and the grasp test runs; a probe (hidden) prints how often grasps happen.

#include <catch2/catch.hpp>

#include <cstdlib>
#include <iostream>

#include "support/backends.hpp"

#include "graspling/backends.hpp"
#include "graspling/experiment/grasp_trial.hpp"

using namespace graspling;
using namespace graspling::experiment;
using graspling::test::backends_under_test;

namespace {

std::shared_ptr<const body::ArmModel> default_arm() {
  return std::make_shared<const body::ArmModel>(body::ArmModel::create({}));
}

}  // namespace

TEST_CASE("probe: grasps from the target's own motor state with perturbations", "[.stage2-probe]") {
  const char* be = std::getenv("PROBE_BACKEND");
  const std::string backend = be ? be : "bullet";
  auto arm = default_arm();
  scene::TargetSpec spec;
  if (const char* r = std::getenv("PROBE_RADIUS")) spec.cylinder.radius = std::atof(r);
  const auto setup = TrialSetup::create(default_registry(), backend, arm, spec);
  const auto sampler = scene::TargetSampler::create(arm);
  auto stream = scene::TargetStream::training(5);
  const auto targets = sampler.draw(stream, 12);
  GraspTrialConfig gc;
  if (const char* v = std::getenv("PROBE_LIFT")) gc.test.lift_time = std::atof(v);
  if (const char* v = std::getenv("PROBE_SLIPTAU")) gc.test.slip_time_constant = std::atof(v);
  for (Eigen::Vector3d p :
       {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, -0.3, 0), Eigen::Vector3d(0, -0.3, -0.3),
        Eigen::Vector3d(0, 0, -0.4), Eigen::Vector3d(0, -0.5, 0.2)}) {
    int grasped = 0, opp = 0, touched = 0, failed = 0;
    double wall = 0;
    for (const auto& where : targets) {
      const Eigen::Vector3d own = where.motor_state.head<3>();
      const auto r = run_grasp_trial(
          setup, gc, where, [&](const Eigen::Vector3d&) { return own; },
          [&](const Eigen::Vector3d&) { return p; });
      grasped += r.grasped;
      opp += r.opposition;
      touched += r.reach.touched;
      failed += r.reach.end == TrialEnd::failed;
      wall += r.reach.wall_time;
      std::cout << "  " << outcome(r) << " removal " << r.removal_time << " reflex "
                << r.reflex_time << " closest " << r.reach.closest_distance * 100 << " cm"
                << (r.tested ? " test: " + r.test.reason : std::string()) << " slip "
                << r.test.max_slip << " drift " << r.test.drift << " rise " << r.test.target_rise
                << " thumb " << r.test.min_thumb_touch << " finger " << r.test.min_finger_touch
                << " dev " << r.test.max_deviation << " best " << r.reach.best_reward << "\n";
    }
    std::cout << backend << " perturbation " << p.transpose() << ": grasped " << grasped
              << ", opposition " << opp << ", touched " << touched << ", failed " << failed
              << " of " << targets.size() << ", wall " << wall << " s\n";
  }
}
