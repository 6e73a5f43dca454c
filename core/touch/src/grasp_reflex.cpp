#include "graspling/touch/grasp_reflex.hpp"

#include <algorithm>
#include <cmath>

#include "graspling/common/errors.hpp"

namespace graspling::touch {

void validate(const GraspReflexConfig& c) {
  schema::check(c, "GraspReflexConfig");
}

GraspReflex::GraspReflex(const GraspReflexConfig& config) : config_(config) {
  validate(config_);
}

void GraspReflex::update(const TouchSystem& touch, double dt, control::ArmController& controller) {
  if (!triggered_) {
    for (int p = 0; config_.pads_trigger && p < touch.pad_count(); ++p)
      if ((config_.thumb_triggers || !touch.is_thumb_pad(p)) &&
          touch.pad_touch(p) > config_.threshold)
        triggered_ = true;
    if (config_.palm_triggers) {
      if (palm_part_ == -2) {
        const auto& names = touch.part_names();
        const auto it = std::find(names.begin(), names.end(), "palm");
        palm_part_ = it == names.end() ? -1 : int(it - names.begin());
      }
      if (palm_part_ >= 0 &&
          touch.readings().part_touch[std::size_t(palm_part_)] > config_.threshold)
        triggered_ = true;
    }
    if (!triggered_) return;
  } else {
    since_ += dt;
  }
  body::MotorState goal = controller.goal();
  const int k = int(body::Dof::closure);
  if (goal[k] >= config_.closed) return;
  goal[k] = std::min(config_.closed, goal[k] + config_.closing_rate * dt);
  controller.set_goal_clamped(goal);
}

void GraspReflex::reset() {
  triggered_ = false;
  since_ = 0;
}

}  // namespace graspling::touch
