#include "graspling/touch/tactile_reward.hpp"

#include <algorithm>
#include <cmath>

#include "graspling/common/errors.hpp"

namespace graspling::touch {

void validate(const TactileRewardConfig& c) {
  schema::check(c, "TactileRewardConfig");  // stable_reward > 2: above every opposition touch
}

const char* to_string(TouchGrade g) {
  switch (g) {
    case TouchGrade::none:
      return "none";
    case TouchGrade::touch:
      return "touch";
    case TouchGrade::opposition:
      return "opposition";
    case TouchGrade::stable:
      return "stable";
  }
  return "?";
}

TactileReward tactile_reward(double total, double thumb, double finger, double contact,
                             const TactileRewardConfig& c, bool stable) {
  if (stable) return {TouchGrade::stable, c.stable_reward};
  if (thumb > c.opposition_threshold && finger > c.opposition_threshold)
    return {TouchGrade::opposition,
            1.0 + std::min(thumb, finger) / (std::min(thumb, finger) + c.opposition_scale)};
  if (total > contact) return {TouchGrade::touch, total / (total + c.touch_scale)};
  return {};
}

double whole_hand_touch(const TouchSystem& t, const TactileRewardConfig& c) {
  if (c.back_weight == 1.0) return t.readings().total_touch;
  const auto& parts = t.readings().part_touch;
  double sum = 0;
  for (std::size_t i = 0; i < parts.size(); ++i)
    sum += t.is_back_part(int(i)) ? c.back_weight * parts[i] : parts[i];
  return sum;
}

TactileReward tactile_reward(const TouchSystem& t, const TactileRewardConfig& c, bool stable) {
  double thumb = 0, finger = 0;
  for (int p = 0; p < t.pad_count(); ++p)
    (t.is_thumb_pad(p) ? thumb : finger) =
        std::max(t.is_thumb_pad(p) ? thumb : finger, t.pad_touch(p));
  return tactile_reward(whole_hand_touch(t, c), thumb, finger, t.config().contact_threshold, c,
                        stable);
}

}  // namespace graspling::touch
