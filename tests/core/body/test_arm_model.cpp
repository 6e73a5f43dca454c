#include <catch2/catch.hpp>

#include "graspling/body/arm_model.hpp"
#include "graspling/common/errors.hpp"

using namespace graspling;
using namespace graspling::body;

namespace {
MotorState q(double yaw, double pitch, double elbow, double twist, double closure) {
  return (MotorState() << yaw, pitch, elbow, twist, closure).finished();
}
constexpr double kEps = 1e-12;
}  // namespace

TEST_CASE("forward kinematics puts the palm where the geometry says") {
  ArmModel m = ArmModel::create(ArmSpec{});
  const ArmSpec& s = m.spec();
  const double l1 = s.upper_arm.length, l2 = s.forearm.length, hx = s.palm_half_extents.x();
  // Straight arm ahead.
  CHECK((m.hand_position(q(0, 0, 0, 0, 0)) - Vec3(l1 + l2 + hx, 0, 0)).norm() < kEps);
  // Positive yaw turns the arm to +y; positive pitch points it down.
  CHECK((m.hand_position(q(M_PI / 2, 0, 0, 0, 0)) - Vec3(0, l1 + l2 + hx, 0)).norm() < kEps);
  CHECK((m.hand_position(q(0, M_PI / 2, 0, 0, 0)) - Vec3(0, 0, -(l1 + l2 + hx))).norm() < kEps);
  // Elbow flexion raises the forearm: at 90 degrees it points straight up.
  CHECK((m.hand_position(q(0, 0, M_PI / 2, 0, 0)) - Vec3(l1, 0, l2 + hx)).norm() < kEps);
  // Twist turns the palm about the forearm axis without moving its centre.
  auto p0 = m.link_poses(q(0, 0, 0, 0, 0));
  auto p1 = m.link_poses(q(0, 0, 0, 1.0, 0));
  CHECK((p0[m.palm()].position - p1[m.palm()].position).norm() < kEps);
  const Vec3 palm_normal = p1[m.palm()].orientation * Vec3(0, 0, -1);
  CHECK((palm_normal - Vec3(0, std::sin(1.0), -std::cos(1.0))).norm() < 1e-9);
  // The shoulder position offsets everything.
  ArmSpec moved;
  moved.shoulder_position = {0.1, 0.2, 0.3};
  CHECK(
      (ArmModel::create(moved).hand_position(q(0, 0, 0, 0, 0)) - Vec3(0.1 + l1 + l2 + hx, 0.2, 0.3))
          .norm() < kEps);
}

TEST_CASE("the closure parameter drives every digit joint") {
  ArmModel m = ArmModel::create(ArmSpec{});
  auto a = m.joint_angles(q(0.1, 0.2, 0.3, 0.4, 0.5));
  const auto& links = m.links();
  const auto& jl = m.jointed_links();
  int digit_joints = 0;
  for (std::size_t j = 0; j < jl.size(); ++j) {
    const Link& l = links[jl[j]];
    if (l.digit >= 0) {
      CHECK(a[j] == Approx(0.5 * m.spec().digits[l.digit].max_flexion));
      ++digit_joints;
    }
  }
  CHECK(digit_joints == 6);  // a thumb and two fingers of two phalanges
  CHECK(m.distal_phalanges().size() == 3);
  // Open: fingers straight ahead of the palm; closed: finger tips curl under the palm and
  // the thumb's tip moves forward, towards them.
  const ArmSpec& s = m.spec();
  auto open = m.link_poses(q(0, 0, 0, 0, 0));
  auto shut = m.link_poses(q(0, 0, 0, 0, 1));
  const int index_tip = m.distal_phalanges()[0];
  const int thumb_tip = m.distal_phalanges()[2];
  CHECK(open[index_tip].position.z() == Approx(0).margin(kEps));
  CHECK(shut[index_tip].position.z() < -0.02);
  CHECK(shut[thumb_tip].position.x() > open[thumb_tip].position.x() + 0.02);
  (void)s;
}

TEST_CASE("a bad ArmSpec is refused naming the field") {
  ArmSpec s;
  s.upper_arm.length = -0.1;
  CHECK_THROWS_WITH(ArmModel::create(s), Catch::Contains("ArmSpec.upper_arm.length"));
  s = ArmSpec{};
  s.forearm.mass = 0;
  CHECK_THROWS_WITH(ArmModel::create(s), Catch::Contains("ArmSpec.forearm.mass"));
  s = ArmSpec{};
  s.digits.pop_back();  // no thumb
  CHECK_THROWS_WITH(ArmModel::create(s), Catch::Contains("thumb"));
  s = ArmSpec{};
  s.digits[0].phalanges = 1;
  CHECK_THROWS_WITH(ArmModel::create(s), Catch::Contains("ArmSpec.digits[0].phalanges"));
  s = ArmSpec{};
  s.rest[2] = 3.0;
  CHECK_THROWS_WITH(ArmModel::create(s), Catch::Contains("ArmSpec.rest[elbow]"));
  s = ArmSpec{};
  s.ranges[1] = {1.0, 0.5};
  CHECK_THROWS_AS(ArmModel::create(s), ConfigError);
}

TEST_CASE("a goal outside its range is refused naming the DOF") {
  ArmModel m = ArmModel::create(ArmSpec{});
  CHECK_NOTHROW(m.check_in_range(m.spec().rest));
  CHECK_THROWS_WITH(m.check_in_range(q(0, 0, 3.0, 0, 0)), Catch::Contains("elbow"));
  CHECK_THROWS_WITH(m.check_in_range(q(0, 0, 1, 0, 1.5)), Catch::Contains("closure"));
  CHECK_THROWS_AS(m.check_in_range(q(std::nan(""), 0, 1, 0, 0)), ConfigError);
}

TEST_CASE("one link's pose is that link's pose of the whole tree, to the bit") {
  ArmModel m = ArmModel::create(ArmSpec{});
  const auto& R = m.spec().ranges;
  for (int k = 0; k < 50; ++k) {
    MotorState s;
    for (int d = 0; d < kDofs; ++d)
      s[d] = R[d].lower + (R[d].upper - R[d].lower) * std::fmod(0.618034 * (k * kDofs + d), 1.0);
    const std::vector<Pose> all = m.link_poses(s);
    for (int i = 0; i < int(all.size()); ++i) {
      const Pose one = m.link_pose(s, i);
      for (int c = 0; c < 3; ++c) CHECK(one.position[c] == all[i].position[c]);
      CHECK(one.orientation.coeffs() == all[i].orientation.coeffs());
    }
  }
  CHECK_THROWS_AS(m.link_pose(q(0, 0, 0, 0, 0), int(m.links().size())), ConfigError);
}
