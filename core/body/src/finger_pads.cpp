#include "graspling/body/finger_pads.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "graspling/common/errors.hpp"

namespace graspling::body {

using namespace physics;

namespace {
std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The pose of a body slot from a readout.
Pose pose_of(const BodyStates& s, BodyId id) {
  return s.pose_of(id.index);
}
}  // namespace

void validate(const PadSleepConfig& c) {
  schema::check(c, "PadSleepConfig");
  if (!(c.sleep_distance >= c.wake_distance && std::isfinite(c.sleep_distance)))
    throw ConfigError(
        "PadSleepConfig.sleep_distance",
        "must be >= wake_distance (" + num(c.wake_distance) + " m), got " + num(c.sleep_distance));
  if (!(c.sleep_deviation > 0 && std::isfinite(c.sleep_deviation)))
    throw ConfigError("PadSleepConfig.sleep_deviation",
                      "must be > 0 m, got " + num(c.sleep_deviation));
}

FingerPads FingerPads::build(World& world, const HandArm& arm, const PadSpec& spec,
                             const PadSleepConfig& sleep) {
  arm.check_world(world, "FingerPads::build");  // else the pads join another world's bodies
  const ArmModel& m = arm.model();
  std::vector<PadMount> mounts;
  for (int link : m.distal_phalanges()) {
    const Link& l = m.links()[link];
    const DigitSpec& d = m.spec().digits[l.digit];
    PadMount pm;
    pm.phalanx = arm.bodies()[link];
    pm.phalanx_half_extents = std::get<Box>(l.shape).half_extents;
    pm.inner_side = -d.curl_direction;
    pm.digit = l.digit;
    pm.thumb = d.is_thumb;
    pm.name = d.name + "_pad";
    mounts.push_back(pm);
  }
  return build(world, mounts, spec, sleep);
}

FingerPads FingerPads::build(World& world, const std::vector<PadMount>& mounts, const PadSpec& spec,
                             const PadSleepConfig& sleep) {
  validate(spec);
  validate(sleep);
  for (std::size_t i = 0; i < mounts.size(); ++i) {
    const PadMount& pm = mounts[i];
    const std::string f = "PadMount[" + std::to_string(i) + "]";
    if (!world.is_valid(pm.phalanx))
      throw ConfigError(f + ".phalanx", "is not a body of this world");
    if (pm.inner_side != 1 && pm.inner_side != -1)
      throw ConfigError(f + ".inner_side", "must be +1 or -1");
    if (!(pm.phalanx_half_extents.minCoeff() > 0))
      throw ConfigError(f + ".phalanx_half_extents", "must be > 0 m");
  }
  FingerPads fp;
  fp.world_serial_ = world.serial();
  fp.spec_ = spec;
  fp.sleep_ = sleep;
  const double dt = world.config().time_step;
  const double bound = max_explicit_time_step(spec);
  if (!world.capabilities().implicit_springs && dt > bound) {
    fp.warnings_.push_back("PadSpec: time step " + num(dt) + " s is above the stable bound " +
                           num(bound) + " s of backend '" + std::string(world.backend_name()) +
                           "' (explicit springs) for this stiffness and cube mass; the pads "
                           "may explode");
    std::fprintf(stderr, "graspling: warning: %s\n", fp.warnings_.back().c_str());
  }
  const Capabilities caps = world.capabilities();
  if (fp.sleep_.enabled && !(caps.kinematic_bodies && caps.motion_type_switch)) {
    fp.sleep_.enabled = false;
    fp.warnings_.push_back("PadSleepConfig.enabled: backend '" + std::string(world.backend_name()) +
                           "' cannot switch bodies to kinematic; the pads stay live");
    std::fprintf(stderr, "graspling: warning: %s\n", fp.warnings_.back().c_str());
  }
  BodyStates states;
  world.read_body_states(states);
  const auto& s = spec;
  for (const PadMount& pm : mounts) {
    Pad pad;
    pad.mount = pm;
    const Vec3 h = pm.phalanx_half_extents;
    const double side = pm.inner_side;
    auto index = [&](int l, int r, int c) { return (l * s.rows + r) * s.columns + c; };
    for (int l = 0; l < s.layers; ++l)
      for (int r = 0; r < s.rows; ++r)
        for (int c = 0; c < s.columns; ++c) {
          const double out = h.z() + s.pitch / 2 + (s.layers - 1 - l) * s.pitch;
          pad.rest.push_back({s.offset_along + (r - (s.rows - 1) / 2.0) * s.pitch,
                              (c - (s.columns - 1) / 2.0) * s.pitch, side * out});
        }
    pad.centre = Vec3::Zero();
    for (const Vec3& p : pad.rest) pad.centre += p;
    pad.centre /= double(pad.rest.size());
    for (const Vec3& p : pad.rest)
      pad.radius = std::max(pad.radius, (p - pad.centre).norm() + s.cube_size * std::sqrt(3.0) / 2);
    const Pose ph = pose_of(states, pm.phalanx);
    for (int i = 0; i < int(pad.rest.size()); ++i) {
      BodyDesc d;
      d.name = pm.name + "_" + std::to_string(i);
      d.shape = Box{Vec3::Constant(s.cube_size / 2)};
      d.mass = s.cube_mass;
      d.pose = ph * Pose{pad.rest[i], Quat::Identity()};
      d.friction = s.friction;
      // Like the arm: no collision with the phalanx, the other cubes or the arm
      // (docs/engine_notes.md #7).
      d.collision_group = kArmCollisionGroup;
      d.collision_mask = ~kArmCollisionGroup;
      pad.cubes.push_back(world.add_body(d));
    }
    for (int i = 0; i < int(pad.rest.size()); ++i) {
      SpringDesc a;
      a.name = pm.name + "_anchor_" + std::to_string(i);
      a.a = pm.phalanx;
      a.b = pad.cubes[i];
      a.frame_in_a = {pad.rest[i], Quat::Identity()};
      a.linear_stiffness = s.anchor.stiffness;
      a.linear_damping = s.anchor.damping;
      a.lock_rotation = true;  // cubes translate only, their faces stay parallel to the skin
      pad.spring_descs.push_back(a);
    }
    for (int l = 0; l < s.layers; ++l)
      for (int r = 0; r < s.rows; ++r)
        for (int c = 0; c < s.columns; ++c) {
          const int i = index(l, r, c);
          auto link = [&](int j) {
            SpringDesc n;
            n.name = pm.name + "_link_" + std::to_string(i) + "_" + std::to_string(j);
            n.a = pad.cubes[i];
            n.b = pad.cubes[j];
            n.frame_in_a = {pad.rest[j] - pad.rest[i], Quat::Identity()};
            n.linear_stiffness = s.neighbour.stiffness;
            n.linear_damping = s.neighbour.damping;
            pad.spring_descs.push_back(n);
          };
          if (r + 1 < s.rows) link(index(l, r + 1, c));
          if (c + 1 < s.columns) link(index(l, r, c + 1));
          if (l + 1 < s.layers) link(index(l + 1, r, c));
        }
    for (const SpringDesc& d : pad.spring_descs) pad.springs.push_back(world.add_spring(d));
    const int p = int(fp.pads_.size());
    for (int i = 0; i < int(pad.cubes.size()); ++i) {
      const std::uint32_t slot = pad.cubes[i].index;
      if (fp.slot_pad_.size() <= slot) {
        fp.slot_pad_.resize(slot + 1, -1);
        fp.slot_cube_.resize(slot + 1, -1);
      }
      fp.slot_pad_[slot] = p;
      fp.slot_cube_[slot] = i;
    }
    fp.pads_.push_back(std::move(pad));
  }
  fp.touched_.assign(fp.pads_.size(), 0);
  return fp;
}

void validate(const WatchBounds& b) {
  if (!(b.radius >= 0 && std::isfinite(b.radius)))
    throw ConfigError("WatchBounds.radius", "must be >= 0 m, got " + num(b.radius));
  if (!std::isfinite(b.capsule_radius))
    throw ConfigError("WatchBounds.capsule_radius",
                      "must be finite (< 0: no capsule), got " + num(b.capsule_radius));
  if (b.capsule_radius >= 0 &&
      !(b.capsule_half_length >= 0 && std::isfinite(b.capsule_half_length)))
    throw ConfigError("WatchBounds.capsule_half_length",
                      "must be >= 0 m, got " + num(b.capsule_half_length));
}

void FingerPads::watch(BodyId body, double radius) {
  watch(body, WatchBounds{radius});
}

void FingerPads::watch(BodyId body, const WatchBounds& bounds) {
  validate(bounds);
  for (auto& w : watched_)
    if (w.body == body) {
      w.bounds = bounds;
      return;
    }
  watched_.push_back({body, bounds});
}

void FingerPads::unwatch(BodyId body) {
  std::erase_if(watched_, [&](const Watched& w) { return w.body == body; });
}

void FingerPads::check_world(const World& world, const char* what) const {
  if (world.serial() != world_serial_)
    throw StaleIdError(std::string(what) + ": the pads were built in another world (world #" +
                       std::to_string(world_serial_) + "), not in this one (world #" +
                       std::to_string(world.serial()) + ")");
}

void FingerPads::set_sleep_enabled(World& world, bool enabled) {
  check_world(world, "FingerPads.set_sleep_enabled");
  sleep_.enabled = enabled;
  if (!enabled) wake_all(world);
}

void FingerPads::wake_all(World& world) {
  check_world(world, "FingerPads.wake_all");
  BodyStates states;
  world.read_body_states(states);
  for (Pad& p : pads_)
    if (!p.awake) wake(world, p, states);
}

int FingerPads::awake_count() const {
  int n = 0;
  for (const Pad& p : pads_) n += p.awake;
  return n;
}

void FingerPads::carry(World& world, const Pad& pad, const BodyStates& states) {
  const std::uint32_t ph = pad.mount.phalanx.index;
  const Pose pose = states.pose_of(ph);
  const Vec3 v = states.linear_velocity_of(ph), w = states.angular_velocity_of(ph);
  const std::size_t n = pad.cubes.size();
  carry_poses_.resize(n);
  carry_linear_.resize(n);
  carry_angular_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 r = pose.orientation * pad.rest[i];
    carry_poses_[i] = {pose.position + r, pose.orientation};
    carry_linear_[i] = v + w.cross(r);
    carry_angular_[i] = w;
  }
  world.set_body_states(pad.cubes, carry_poses_, carry_linear_, carry_angular_);
  // The sleeping lattice's weight still hangs on the phalanx.
  const double mass = spec_.cube_mass * double(pad.cubes.size());
  world.apply_force(pad.mount.phalanx, mass * world.config().gravity,
                    pose.transform_point(pad.centre));
}

void FingerPads::sleep(World& world, Pad& pad, const BodyStates& states) {
  for (SpringId id : pad.springs) world.remove_spring(id);
  pad.springs.clear();
  for (BodyId c : pad.cubes) world.set_body_motion(c, MotionType::kinematic);
  pad.awake = false;
  carry(world, pad, states);
}

void FingerPads::wake(World& world, Pad& pad, const BodyStates& states) {
  // At rest on the phalanx, moving with it: where the kinematic lattice already is.
  const std::uint32_t ph = pad.mount.phalanx.index;
  const Pose pose = states.pose_of(ph);
  const Vec3 v = states.linear_velocity_of(ph), w = states.angular_velocity_of(ph);
  for (std::size_t i = 0; i < pad.cubes.size(); ++i) {
    const Vec3 r = pose.orientation * pad.rest[i];
    world.set_body_motion(pad.cubes[i], MotionType::dynamic);
    world.set_body_pose(pad.cubes[i], {pose.position + r, pose.orientation});
    world.set_body_velocity(pad.cubes[i], v + w.cross(r), w);
  }
  for (const SpringDesc& d : pad.spring_descs) pad.springs.push_back(world.add_spring(d));
  pad.awake = true;
}

void FingerPads::update(World& world, const BodyStates& states, std::span<const Contact> contacts) {
  check_world(world, "FingerPads.update");
  std::fill(touched_.begin(), touched_.end(), 0);
  for (const Contact& c : contacts) {
    const int pa = pad_of_slot(c.body_a.index), pb = pad_of_slot(c.body_b.index);
    if (pa >= 0) touched_[pa] = 1;
    if (pb >= 0) touched_[pb] = 1;
  }
  const bool may_sleep = sleep_.enabled && !watched_.empty();
  for (std::size_t p = 0; p < pads_.size(); ++p) {
    Pad& pad = pads_[p];
    if (!may_sleep) {
      if (!pad.awake) wake(world, pad, states);
      continue;
    }
    const Pose ph = states.pose_of(pad.mount.phalanx.index);
    const Vec3 centre = ph.transform_point(pad.centre);
    double gap = 1e300;
    for (const Watched& w : watched_) {
      if (w.body.index >= states.size() || !world.is_valid(w.body)) continue;  // removed
      const Pose body = states.pose_of(w.body.index);
      const Vec3 rel = centre - body.position;
      double d = rel.norm() - w.bounds.radius;
      if (w.bounds.capsule_radius >= 0) {
        // Distance from the pad centre to the body's x segment, in the body frame.
        Vec3 local = body.orientation.conjugate() * rel;
        local.x() -=
            std::clamp(local.x(), -w.bounds.capsule_half_length, w.bounds.capsule_half_length);
        d = std::max(d, local.norm() - w.bounds.capsule_radius);
      }
      gap = std::min(gap, d - pad.radius);
    }
    if (!pad.awake) {
      if (touched_[p] || gap < sleep_.wake_distance)
        wake(world, pad, states);
      else
        carry(world, pad, states);
      continue;
    }
    if (touched_[p] || gap < sleep_.sleep_distance) continue;
    bool settled = true;
    const Quat qi = ph.orientation.conjugate();
    for (std::size_t i = 0; i < pad.cubes.size() && settled; ++i) {
      const Vec3 local = qi * (states.position_of(pad.cubes[i].index) - ph.position);
      settled = (local - pad.rest[i]).norm() < sleep_.sleep_deviation;
    }
    if (settled) sleep(world, pad, states);
  }
}

}  // namespace graspling::body
