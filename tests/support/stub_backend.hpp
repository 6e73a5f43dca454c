#pragma once
// A registry whose one backend, "stub", makes no worlds: for core tests that build stages and
// restore their state (which never steps a world) without linking an engine.

#include <memory>

#include "graspling/common/errors.hpp"
#include "graspling/physics/registry.hpp"

namespace graspling::test {

inline physics::BackendRegistry stub_registry() {
  physics::BackendRegistry r;
  r.add({"stub",
         "makes no worlds",
         [](const physics::WorldConfig&) -> std::unique_ptr<physics::World> {
           throw Error("the stub backend makes no worlds");
         },
         {}});
  return r;
}

}  // namespace graspling::test
