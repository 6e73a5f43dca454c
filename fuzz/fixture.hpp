#pragma once
// The default experiment's stages, built once without a physics engine: the registry holds a
// stub "ode" backend that makes no worlds (restoring a stage's state never steps one). The
// checkpoint fuzzer restores into copies of these, and make_corpus writes their states.

#include <memory>
#include <optional>

#include "graspling/common/errors.hpp"
#include "graspling/experiment/config.hpp"
#include "graspling/experiment/stage1.hpp"
#include "graspling/experiment/stage2.hpp"
#include "graspling/experiment/trial.hpp"
#include "graspling/physics/registry.hpp"

namespace fuzz {

struct Stages {
  graspling::physics::BackendRegistry registry;
  graspling::experiment::ExperimentConfig config;
  std::optional<graspling::experiment::Stage1> stage1;
  std::optional<graspling::experiment::Stage2> stage2;

  Stages() {
    registry.add(
        {"ode",
         "stub for the fuzzers: restores states, makes no world",
         [](const graspling::physics::WorldConfig&) -> std::unique_ptr<graspling::physics::World> {
           throw graspling::Error("the fuzzers' stub backend makes no worlds");
         },
         {}});
    // As run_experiment does: the backend's solver iterations where the config leaves them 0.
    config.stage1.trial.world.solver_iterations =
        graspling::experiment::default_solver_iterations(registry, "ode");
    stage1.emplace(
        graspling::experiment::Stage1::create(config.resolved_stage1(), registry, "ode"));
    stage2.emplace(graspling::experiment::Stage2::create(config.resolved_stage2(), *stage1));
  }

  static const Stages& get() {
    static const Stages s;
    return s;
  }
};

}  // namespace fuzz
