#include <catch2/catch.hpp>

#include <cmath>

#include "graspling/backends.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/physics/registry.hpp"

using namespace graspling;
using namespace graspling::physics;

TEST_CASE("an unknown backend is refused, naming it and listing the available ones") {
  BackendRegistry r;
  register_builtin_backends(r);
  try {
    r.create("havok", {});
    FAIL("expected BackendError");
  } catch (const BackendError& e) {
    std::string msg = e.what();
    CHECK(msg.find("havok") != std::string::npos);
    for (const auto& n : r.names()) CHECK(msg.find(n) != std::string::npos);
  }
}

TEST_CASE("available_backends lists what this build has") {
  auto names = available_backends();
#ifdef GRASPLING_TEST_EXPECT_BULLET
  CHECK(std::find(names.begin(), names.end(), "bullet") != names.end());
#endif
  CHECK(names == default_registry().names());
  if (!names.empty())
    CHECK(default_backend() == (std::find(names.begin(), names.end(), "bullet") != names.end()
                                    ? "bullet"
                                    : names.front()));
}

TEST_CASE("registration is explicit and a name can be taken once") {
  BackendRegistry r;
  CHECK(r.names().empty());
  CHECK_THROWS_AS(r.add({"x", "desc", nullptr, {}}), BackendError);
  r.add({"x", "desc", [](const WorldConfig&) -> std::unique_ptr<World> { return nullptr; }, {}});
  CHECK(r.has("x"));
  CHECK_THROWS_AS(
      r.add(
          {"x", "again", [](const WorldConfig&) -> std::unique_ptr<World> { return nullptr; }, {}}),
      BackendError);
}

TEST_CASE("a bad world config is refused before any backend runs") {
  BackendRegistry r;
  bool called = false;
  r.add({"x",
         "desc",
         [&](const WorldConfig&) -> std::unique_ptr<World> {
           called = true;
           return nullptr;
         },
         {}});
  WorldConfig c;
  c.time_step = -1;
  CHECK_THROWS_WITH(r.create("x", c), Catch::Contains("WorldConfig.time_step"));
  for (const double g : {1e300, -2000.0, std::nan("")}) {
    c = {};
    c.gravity = {0, 0, g};
    CHECK_THROWS_WITH(r.create("x", c), Catch::Contains("WorldConfig.gravity"));
  }
  c = {};
  c.gravity = {0, 0, -kMaxGravity};  // 100 g is still a world
  CHECK_NOTHROW(validate(c));
  CHECK_FALSE(called);
}

TEST_CASE("plugins that do not exist or are not plugins are refused clearly") {
  BackendRegistry r;
  CHECK_THROWS_WITH(r.load_plugin("/nonexistent/libgraspling_x_plugin.so"),
                    Catch::Contains("does not load"));
  CHECK(r.load_plugins("/nonexistent:/also/not").empty());
}

TEST_CASE("a backend's declared defaults are checked when it registers") {
  auto info = [](int iterations, double tuned) {
    BackendInfo b;
    b.name = "declares";
    b.create = [](const WorldConfig&) -> std::unique_ptr<World> { return nullptr; };
    b.defaults.solver_iterations = iterations;
    b.defaults.tuned["pid.elbow"] = {1, 2, 3, tuned};
    return b;
  };
  BackendRegistry r;
  CHECK_THROWS_WITH(r.add(info(-1, 0.1)),
                    Catch::Contains("defaults.solver_iterations must be >= 0, got -1"));
  CHECK_THROWS_WITH(r.add(info(30, std::nan(""))),
                    Catch::Contains("defaults.tuned[\"pid.elbow\"] holds a non-finite number"));
  CHECK(r.names().empty());  // nothing half-registered
  r.add(info(30, 0.1));
  CHECK(r.info("declares").defaults.solver_iterations == 30);
  CHECK(r.info("declares").defaults.tuned.at("pid.elbow") == std::vector<double>{1, 2, 3, 0.1});
}

TEST_CASE("every built-in backend declares its solver iterations and a full set of gains") {
  for (const std::string& name : default_registry().names()) {
    INFO("backend " << name);
    const BackendDefaults& d = default_registry().info(name).defaults;
    CHECK(d.solver_iterations > 0);
    for (const char* dof : {"shoulder_yaw", "shoulder_pitch", "elbow", "forearm_twist", "closure"})
      CHECK(d.tuned.count(std::string("pid.") + dof) == 1);
  }
}
