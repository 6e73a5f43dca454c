#include "raw/recording_world.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace graspling::bench {

using physics::Pose;
using physics::Vec3;

RecordingWorld::RecordingWorld(std::unique_ptr<physics::World> engine)
    : World(engine->config()), engine_(std::move(engine)) {
  if (engine_->body_slot_count() || engine_->joint_slot_count() || engine_->spring_slot_count())
    throw std::logic_error("RecordingWorld: the engine world must be empty");
}

template <class T>
void RecordingWorld::put(std::vector<std::optional<T>>& slots, std::uint32_t slot, T entry) {
  if (entry.engine_id.index != slot)
    throw std::logic_error("RecordingWorld: the engine world put an object in another slot");
  if (slots.size() <= slot) slots.resize(std::size_t(slot) + 1);
  slots[slot] = std::move(entry);
}

RawSceneDesc RecordingWorld::scene() const {
  RawSceneDesc out;
  out.config = config();
  // Slot -> position in out.bodies.
  constexpr std::uint32_t kDead = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> index(bodies_rec_.size(), kDead);
  for (std::uint32_t s = 0; s < bodies_rec_.size(); ++s) {
    if (!bodies_rec_[s]) continue;
    index[s] = std::uint32_t(out.bodies.size());
    out.bodies.push_back(bodies_rec_[s]->record);
  }
  // A joint or filter naming a removed body would otherwise land on body 0 unnoticed.
  auto position = [&](std::uint32_t slot) {
    if (slot >= index.size() || index[slot] == kDead)
      throw std::logic_error("RecordingWorld::scene: a live joint or filter names body slot " +
                             std::to_string(slot) + ", which is not live");
    return index[slot];
  };
  auto renumber = [&](physics::BodyId id) { return physics::BodyId{position(id.index), 0}; };
  for (const auto& h : hinges_rec_) {
    if (!h) continue;
    physics::HingeDesc d = h->record;
    d.parent = renumber(d.parent);
    d.child = renumber(d.child);
    out.hinges.push_back(d);
  }
  for (const auto& s : springs_rec_) {
    if (!s) continue;
    physics::SpringDesc d = s->record;
    d.a = renumber(d.a);
    d.b = renumber(d.b);
    out.springs.push_back(d);
  }
  for (const auto& [a, b] : disabled_pairs_)
    out.disabled_pairs.emplace_back(position(a), position(b));
  return out;
}

void RecordingWorld::do_add_body(std::uint32_t slot, const physics::BodyDesc& desc,
                                 const BodyBuild& build) {
  put(bodies_rec_, slot, {RawBody{desc, build.mass, build.inertia}, engine_->add_body(desc)});
}

void RecordingWorld::do_add_hinge(std::uint32_t slot, const physics::HingeDesc& desc) {
  // The description as given: its ids are this world's, and the engine's are the same slots.
  physics::HingeDesc e = desc;
  e.parent = bodies_rec_.at(desc.parent.index)->engine_id;
  e.child = bodies_rec_.at(desc.child.index)->engine_id;
  put(hinges_rec_, slot, {desc, engine_->add_hinge(e)});
}

void RecordingWorld::do_add_fixed_joint(std::uint32_t, const physics::FixedJointDesc&) {
  // No raw scene has fixed joints (nothing graspling builds for the hand uses them).
  throw std::logic_error("RecordingWorld: fixed joints are not recorded");
}

void RecordingWorld::do_add_spring(std::uint32_t slot, const physics::SpringDesc& desc) {
  physics::SpringDesc e = desc;
  e.a = bodies_rec_.at(desc.a.index)->engine_id;
  e.b = bodies_rec_.at(desc.b.index)->engine_id;
  put(springs_rec_, slot, {desc, engine_->add_spring(e)});
}

void RecordingWorld::do_remove_body(std::uint32_t slot) {
  // The base has already removed the body's joints and springs through the hooks below.
  engine_->remove_body(bodies_rec_[slot]->engine_id);
  bodies_rec_[slot].reset();
  std::erase_if(disabled_pairs_,
                [slot](const auto& p) { return p.first == slot || p.second == slot; });
}

void RecordingWorld::do_remove_joint(std::uint32_t slot) {
  engine_->remove_joint(hinges_rec_[slot]->engine_id);
  hinges_rec_[slot].reset();
}

void RecordingWorld::do_remove_spring(std::uint32_t slot) {
  engine_->remove_spring(springs_rec_[slot]->engine_id);
  springs_rec_[slot].reset();
}

void RecordingWorld::do_set_body_pose(std::uint32_t slot, const Pose& pose) {
  engine_->set_body_pose(bodies_rec_[slot]->engine_id, pose);
  bodies_rec_[slot]->record.desc.pose = pose;
}

void RecordingWorld::do_set_body_velocity(std::uint32_t slot, const Vec3& linear,
                                          const Vec3& angular) {
  engine_->set_body_velocity(bodies_rec_[slot]->engine_id, linear, angular);
  physics::BodyDesc& d = bodies_rec_[slot]->record.desc;
  if (d.motion == physics::MotionType::fixed) return;  // as every backend: static never moves
  d.linear_velocity = linear;
  d.angular_velocity = angular;
}

void RecordingWorld::do_apply_force(std::uint32_t, const Vec3&, const Vec3&) {
  // A load for the next step only: no part of the scene.
}

void RecordingWorld::do_set_body_motion(std::uint32_t slot, physics::MotionType motion) {
  engine_->set_body_motion(bodies_rec_[slot]->engine_id, motion);
  bodies_rec_[slot]->record.desc.motion = motion;
}

void RecordingWorld::do_set_pair_collision(std::uint32_t a, std::uint32_t b, bool enabled) {
  engine_->set_pair_collision(bodies_rec_[a]->engine_id, bodies_rec_[b]->engine_id, enabled);
  const auto key = a < b ? std::pair{a, b} : std::pair{b, a};
  if (enabled)
    disabled_pairs_.erase(key);
  else
    disabled_pairs_.insert(key);
}

void RecordingWorld::do_set_joint_torques(std::span<const double>) {
  // Torques are the stepping loop's, not the scene's.
}

physics::StepStatus RecordingWorld::do_step() {
  throw std::logic_error("RecordingWorld: a recording world does not step");
}

void RecordingWorld::do_read_joint_states(physics::JointStates& out) const {
  engine_->read_joint_states(out);
}

void RecordingWorld::do_read_body_states(physics::BodyStates& out) const {
  engine_->read_body_states(out);
}

void RecordingWorld::do_read_contacts(std::vector<physics::Contact>& out) const {
  engine_->read_contacts(out);
}

}  // namespace graspling::bench
