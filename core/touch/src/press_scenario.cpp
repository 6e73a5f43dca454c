#include "graspling/touch/press_scenario.hpp"

#include <cmath>

namespace graspling::touch {

using namespace physics;

PressScenario PressScenario::create(std::unique_ptr<World> world, const PressScenarioConfig& cfg) {
  PressScenario s;
  s.config = cfg;
  s.world = std::move(world);
  body::PadMount m;
  BodyDesc b;
  b.name = "phalanx";
  b.shape = Box{m.phalanx_half_extents};
  b.motion = MotionType::fixed;
  b.collision_group = body::kArmCollisionGroup;
  b.collision_mask = ~body::kArmCollisionGroup;
  s.base = s.world->add_body(b);
  m.phalanx = s.base;
  m.inner_side = +1;  // skin up
  m.name = "pad";
  s.pads = std::make_unique<body::FingerPads>(body::FingerPads::build(*s.world, {m}, cfg.pad));
  const auto& p = cfg.pad;
  s.surface_z =
      m.phalanx_half_extents.z() + p.pitch / 2 + (p.layers - 1) * p.pitch + p.cube_size / 2;
  s.presser_bottom = std::visit(
      [](const auto& sh) -> double {
        using T = std::decay_t<decltype(sh)>;
        if constexpr (std::is_same_v<T, Sphere>) return sh.radius;
        if constexpr (std::is_same_v<T, Box>) return sh.half_extents.z();
        if constexpr (std::is_same_v<T, Capsule> || std::is_same_v<T, Cylinder>) return sh.radius;
        double lo = 0;
        if constexpr (std::is_same_v<T, ConvexHull>)
          for (const auto& q : sh.points) lo = std::min(lo, q.z());
        return -lo;
      },
      cfg.presser);
  BodyDesc d;
  d.name = "presser";
  d.shape = cfg.presser;
  d.motion = MotionType::kinematic;
  d.friction = cfg.presser_friction;
  d.pose.position = {p.offset_along, 0, s.surface_z + s.presser_bottom + 0.002};
  s.presser = s.world->add_body(d);
  s.touch = std::make_unique<TouchSystem>(nullptr, *s.pads, cfg.touch);
  s.touch->read(*s.world);
  return s;
}

bool PressScenario::move_to(double z) {
  const double dt = world->config().time_step;
  bool ok = true;
  const double start = touch->body_states().position_of(presser.index).z();
  const long limit = long(std::abs(z - start) / (config.speed * dt)) + 10;
  for (long n = 0;; ++n) {
    const Vec3 p = touch->body_states().position_of(presser.index);
    const double dz = z - p.z();
    if (!std::isfinite(dz) || n > limit) return false;
    const double step = config.speed * dt;
    if (std::abs(dz) <= step) {
      world->set_body_pose(presser, {{p.x(), p.y(), z}, Quat::Identity()});
      world->set_body_velocity(presser, Vec3::Zero(), Vec3::Zero());
      ok = touch->step(*world, *pads).ok() && ok;
      return ok;
    }
    world->set_body_velocity(presser, {0, 0, dz > 0 ? config.speed : -config.speed}, Vec3::Zero());
    ok = touch->step(*world, *pads).ok() && ok;
  }
}

PressResult PressScenario::average(int steps, const Vec3& velocity) {
  PressResult r;
  const int n = touch->readings().links;
  r.meissner.assign(n, 0.0);
  r.pacinian.assign(n, 0.0);
  r.slip.assign(n, 0.0);
  std::vector<int> contact_steps(n, 0);
  double force = 0;
  int counted = 0;
  for (int i = 0; i < steps; ++i) {
    world->set_body_velocity(presser, velocity, Vec3::Zero());
    r.ok = touch->step(*world, *pads).ok() && r.ok;
    const TouchReadings& t = touch->readings();
    for (int k = 0; k < n; ++k) {
      r.meissner[k] += t.meissner[k];
      r.pacinian[k] += t.pacinian[k];
      if (t.meissner[k] > touch->config().contact_threshold) {
        r.slip[k] += t.slip[k];
        ++contact_steps[k];
      }
    }
    for (const auto& c : touch->contacts())
      if (c.body_a == presser || c.body_b == presser) force += c.normal_force;
    r.max_deviation = std::max(r.max_deviation, t.max_deviation);
    ++counted;
  }
  r.force = force / counted;
  double slip_sum = 0;
  for (int k = 0; k < n; ++k) {
    r.meissner[k] /= counted;
    r.pacinian[k] /= counted;
    r.mean_meissner += r.meissner[k] / n;
    r.mean_pacinian += r.pacinian[k] / n;
    r.max_pacinian = std::max(r.max_pacinian, r.pacinian[k]);
    if (contact_steps[k] > counted / 2) {
      r.slip[k] /= contact_steps[k];
      ++r.links_in_contact;
      slip_sum += r.slip[k];
      r.max_slip = std::max(r.max_slip, r.slip[k]);
    } else {
      r.slip[k] = 0;
    }
  }
  r.mean_slip = r.links_in_contact ? slip_sum / r.links_in_contact : 0;
  r.ok = r.ok && std::isfinite(r.max_deviation);
  return r;
}

PressResult PressScenario::press(double depth) {
  const double dt = world->config().time_step;
  const bool ok = move_to(surface_z + presser_bottom - depth);
  for (int i = 0; i < int(std::lround(config.settle_time / dt)); ++i) touch->step(*world, *pads);
  PressResult r = average(std::max(1, int(std::lround(config.average_time / dt))), Vec3::Zero());
  r.depth = depth;
  r.ok = r.ok && ok;
  return r;
}

PressResult PressScenario::drag(double speed, double seconds) {
  const double dt = world->config().time_step;
  const int n = std::max(2, int(std::lround(seconds / dt)));
  const Vec3 v{speed, 0, 0};
  for (int i = 0; i < n / 2; ++i) {
    world->set_body_velocity(presser, v, Vec3::Zero());
    touch->step(*world, *pads);
  }
  PressResult r = average(n - n / 2, v);
  world->set_body_velocity(presser, Vec3::Zero(), Vec3::Zero());
  r.depth = surface_z + presser_bottom - touch->body_states().position_of(presser.index).z();
  return r;
}

}  // namespace graspling::touch
