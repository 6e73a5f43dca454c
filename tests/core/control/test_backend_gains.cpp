// The gains a backend declares (BackendDefaults::tuned, "pid.<dof>") reach the arm's
// controller; what it leaves out keeps the controller's defaults; a malformed entry is refused
// naming the key. No engine: a BackendInfo is plain data.

#include <catch2/catch.hpp>

#include "graspling/common/errors.hpp"
#include "graspling/control/arm_controller.hpp"

using namespace graspling;
using control::ArmControllerConfig;

namespace {

physics::BackendInfo info_with(std::map<std::string, std::vector<double>> tuned) {
  physics::BackendInfo info;
  info.name = "test";
  info.defaults.tuned = std::move(tuned);
  return info;
}

}  // namespace

TEST_CASE("a backend's declared gains replace the defaults DOF by DOF",
          "[control][backend_defaults]") {
  const ArmControllerConfig c =
      ArmControllerConfig::for_backend(info_with({{"pid.elbow", {200, 300, 4, 0.2}}}));
  const auto defaults = ArmControllerConfig::default_gains();
  const auto elbow = std::size_t(body::Dof::elbow);
  CHECK(c.gains[elbow].kp == 200);
  CHECK(c.gains[elbow].ki == 300);
  CHECK(c.gains[elbow].kd == 4);
  CHECK(c.gains[elbow].integral_limit == 0.2);
  for (std::size_t d = 0; d < c.gains.size(); ++d) {
    if (d == elbow) continue;
    INFO("dof " << body::dof_name(int(d)));
    CHECK(c.gains[d].kp == defaults[d].kp);
    CHECK(c.gains[d].kd == defaults[d].kd);
  }
  // A backend that declares none has the defaults everywhere.
  const ArmControllerConfig none = ArmControllerConfig::for_backend(info_with({}));
  for (std::size_t d = 0; d < none.gains.size(); ++d) CHECK(none.gains[d].kp == defaults[d].kp);
}

TEST_CASE("a malformed declared gain is refused naming its key", "[control][backend_defaults]") {
  try {
    ArmControllerConfig::for_backend(info_with({{"pid.closure", {1, 2, 3}}}));
    FAIL("three numbers were accepted");
  } catch (const ConfigError& e) {
    CHECK(e.field() == "test.defaults.tuned[\"pid.closure\"]");
    CHECK(std::string(e.what()).find("4 numbers") != std::string::npos);
  }
  CHECK_THROWS_AS(ArmControllerConfig::for_backend(info_with({{"pid.elbow", {-1, 0, 0, 0.1}}})),
                  ConfigError);
}
