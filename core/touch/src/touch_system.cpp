#include "graspling/touch/touch_system.hpp"

#include <algorithm>
#include <cmath>

#include "graspling/common/errors.hpp"

namespace graspling::touch {

using namespace physics;

void validate(const TouchConfig& c) {
  schema::check(c, "TouchConfig");
}

TouchSystem::TouchSystem(const body::HandArm* arm, const body::FingerPads& pads,
                         const TouchConfig& config)
    : pads_(&pads), config_(config) {
  validate(config_);
  const int np = int(pads.size());
  const int nl = pads.spec().surface_links();
  readings_.pads = np;
  readings_.links = nl;
  readings_.meissner.assign(std::size_t(np) * nl, 0.0);
  readings_.pacinian.assign(std::size_t(np) * nl, 0.0);
  readings_.slip.assign(std::size_t(np) * nl, 0.0);
  slip_weight_.assign(std::size_t(np) * nl, 0.0);
  slip_sum_.assign(std::size_t(np) * nl, 0.0);
  slip_plain_.assign(std::size_t(np) * nl, 0.0);
  slip_count_.assign(std::size_t(np) * nl, 0);
  for (const auto& p : pads.pads()) {
    part_names_.push_back(p.mount.name);
    pad_thumb_.push_back(p.mount.thumb);
  }
  if (arm) {
    const auto& m = arm->model();
    auto mark = [&](BodyId id, int part) {
      if (part_of_slot_.size() <= id.index) part_of_slot_.resize(id.index + 1, -1);
      part_of_slot_[id.index] = part;
    };
    for (std::size_t d = 0; d < m.spec().digits.size(); ++d) {
      const int part = int(part_names_.size());
      part_names_.push_back(m.spec().digits[d].name + "_back");
      for (std::size_t i = 0; i < m.links().size(); ++i)
        if (m.links()[i].digit == int(d)) mark(arm->bodies()[i], part);
    }
    mark(arm->palm_body(), int(part_names_.size()));
    part_names_.push_back("palm");
  }
  readings_.part_touch.assign(part_names_.size(), 0.0);
  for (const auto& name : part_names_)
    back_part_.push_back(name.size() > 5 && name.compare(name.size() - 5, 5, "_back") == 0);
  contacts_.reserve(256);
}

void TouchSystem::read(const World& world) {
  pads_->check_world(world, "TouchSystem.read");
  world.read_body_states(states_);
  world.read_contacts(contacts_);
  TouchReadings& r = readings_;
  const int nl = r.links;
  std::fill(r.meissner.begin(), r.meissner.end(), 0.0);
  std::fill(r.part_touch.begin(), r.part_touch.end(), 0.0);
  std::fill(slip_weight_.begin(), slip_weight_.end(), 0.0);
  std::fill(slip_sum_.begin(), slip_sum_.end(), 0.0);
  std::fill(slip_plain_.begin(), slip_plain_.end(), 0.0);
  std::fill(slip_count_.begin(), slip_count_.end(), 0);

  // Contacts: a cube's contact counts for the surface link above it (same row and column).
  auto on_body = [&](BodyId id, const Contact& c) {
    const int p = pads_->pad_of_slot(id.index);
    if (p >= 0) {
      const int link = pads_->cube_of_slot(id.index) % nl;
      const std::size_t k = std::size_t(p) * nl + link;
      const double speed = c.tangential_velocity.norm();
      r.meissner[k] += c.normal_force;
      r.part_touch[p] += c.normal_force;
      slip_weight_[k] += c.normal_force;
      slip_sum_[k] += c.normal_force * speed;
      slip_plain_[k] += speed;
      slip_count_[k] += 1;
      return;
    }
    if (id.index < part_of_slot_.size() && part_of_slot_[id.index] >= 0)
      r.part_touch[part_of_slot_[id.index]] += c.normal_force;
  };
  auto on_hand = [&](BodyId id) {
    return pads_->pad_of_slot(id.index) >= 0 ||
           (id.index < part_of_slot_.size() && part_of_slot_[id.index] >= 0);
  };
  for (const Contact& c : contacts_) {
    // The hand touching itself (a fingertip pad on the thumb's) is not touch of the object:
    // it would reward closing an empty hand and count the digits' relative motion as slip.
    if (!config_.sense_self_contact && on_hand(c.body_a) && on_hand(c.body_b)) continue;
    on_body(c.body_a, c);
    on_body(c.body_b, c);
  }
  r.max_slip = 0;
  for (std::size_t k = 0; k < r.slip.size(); ++k) {
    double s = 0;
    if (r.meissner[k] > config_.contact_threshold)
      s = slip_weight_[k] > 0 ? slip_sum_[k] / slip_weight_[k]
                              : slip_plain_[k] / std::max(1, slip_count_[k]);
    r.slip[k] = s;
    r.max_slip = std::max(r.max_slip, s);
  }
  r.total_touch = 0;
  for (double t : r.part_touch) r.total_touch += t;

  // Pacinian: each cube's deviation from rest in its phalanx's frame. Only the surface
  // links' deviations are readings (a square root each); every cube counts for the largest
  // deviation (the tear test), kept squared until the end: the square root of the largest
  // square is the largest root, bit for bit, so the deeper cubes need no root. A deviation
  // past 1e150 m, or NaN, makes the largest 1e300 (a torn lattice either way).
  double max_squared = 0;
  const auto& pads = pads_->pads();
  for (int p = 0; p < r.pads; ++p) {
    const body::Pad& pad = pads[p];
    const Pose ph = states_.pose_of(pad.mount.phalanx.index);
    const Quat qi = ph.orientation.conjugate();
    for (std::size_t i = 0; i < pad.cubes.size(); ++i) {
      const Vec3 local = qi * (states_.position_of(pad.cubes[i].index) - ph.position);
      const double dev2 = (local - pad.rest[i]).squaredNorm();
      max_squared = std::max(max_squared, std::isfinite(dev2) ? dev2 : 1e300);
      if (int(i) < nl) r.pacinian[std::size_t(p) * nl + i] = std::sqrt(dev2);
    }
  }
  r.max_deviation = max_squared < 1e300 ? std::sqrt(max_squared) : 1e300;
  r.intact = r.max_deviation <= config_.tear_deviation && std::isfinite(r.total_touch) &&
             std::isfinite(r.max_slip);
}

StepStatus TouchSystem::step(World& world, body::FingerPads& pads) {
  if (states_.size() == 0) read(world);
  pads.update(world, states_, contacts_);
  const StepStatus s = world.step();
  read(world);
  if (step_hook_) step_hook_();
  return s;
}

}  // namespace graspling::touch
