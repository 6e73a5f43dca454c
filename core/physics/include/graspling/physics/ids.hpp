#pragma once
/// Value handles for objects living in a physics world: a slot index plus a generation
/// count, so a handle to a removed object is detected (StaleIdError), never dereferenced.

#include <cstdint>
#include <functional>

namespace graspling::physics {

/// A typed handle: `index` names a slot in the world, `generation` says which occupant.
template <class Tag>
struct Id {
  static constexpr std::uint32_t kInvalidIndex = 0xffffffffu;
  std::uint32_t index = kInvalidIndex;
  std::uint32_t generation = 0;

  constexpr bool is_null() const { return index == kInvalidIndex; }
  friend constexpr bool operator==(Id, Id) = default;
};

struct BodyTag {};
struct JointTag {};
struct SpringTag {};

using BodyId = Id<BodyTag>;      ///< a rigid body (dynamic, kinematic or static)
using JointId = Id<JointTag>;    ///< a hinge or fixed joint
using SpringId = Id<SpringTag>;  ///< a 6-DOF spring between two bodies

}  // namespace graspling::physics

template <class Tag>
struct std::hash<graspling::physics::Id<Tag>> {
  std::size_t operator()(graspling::physics::Id<Tag> id) const noexcept {
    return (std::size_t(id.generation) << 32) ^ id.index;
  }
};
