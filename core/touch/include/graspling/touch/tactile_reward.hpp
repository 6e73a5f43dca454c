#pragma once
/// Tactile rewards (paper §5, §6), graded so that any touch < any opposition touch < a
/// stable grasp, and continuous within the first two grades:
///   touch       r = T / (T + touch_scale)                  in (0, 1),  T = whole-hand touch (N)
///   opposition  r = 1 + m / (m + opposition_scale), m = min(Tthumb, Tfinger)  in (1, 2)
///   stable      r = stable_reward (> 2), from the stable-grasp test (grasp_test.hpp)
/// Opposition: the thumb pad and at least one finger pad each above opposition_threshold at
/// the same time (Tfinger = the strongest finger pad).

#include "graspling/common/schema.hpp"
#include "graspling/touch/touch_system.hpp"

namespace graspling::touch {

/// docs/touch.md gives the reasons for each default.
struct TactileRewardConfig {
  /// N of whole-hand touch at which the touch reward is 0.5: 0.5 N, a firm touch
  /// (a 50 g weight) against the 5 mN contact threshold, so rewards grow over that range.
  double touch_scale = 0.5;
  /// N on the thumb pad and on a finger pad for an opposition touch: 0.02 N, the grasp
  /// reflex's trigger, so opposition means both sides feel the object.
  double opposition_threshold = 0.02;
  /// N of the weaker side at which the opposition bonus is 0.5: 0.3 N.
  double opposition_scale = 0.3;
  /// The reward of a stable grasp: 3, one grade above the best opposition touch.
  double stable_reward = 3.0;
  /// Weight of the digits' backs and sides in the whole-hand touch T (the pads and the palm
  /// weigh 1): 1 sums every part as it is (paper §5); below 1 the hairy skin of the backs,
  /// with far fewer mechanoreceptors than the glabrous palm and pads, counts for less.
  double back_weight = 1.0;
};

template <class V>
void fields(V& v, schema::Tag<TactileRewardConfig>) {
  v.field("touch_scale", &TactileRewardConfig::touch_scale,
          {"N", schema::above(0), "whole-hand touch at which the touch reward is 0.5"});
  v.field("opposition_threshold", &TactileRewardConfig::opposition_threshold,
          {"N", schema::at_least(0),
           "force on the thumb pad and a finger pad for an opposition touch"});
  v.field("opposition_scale", &TactileRewardConfig::opposition_scale,
          {"N", schema::above(0), "force of the weaker side at which the opposition bonus is 0.5"});
  v.field("back_weight", &TactileRewardConfig::back_weight,
          {"weight", schema::between(0, 1), "weight of the digits' backs and sides in the touch"});
  v.field("stable_reward", &TactileRewardConfig::stable_reward,
          {"", schema::above(2), "the reward of a stable grasp (above the best touch, 2)"});
}

/// The whole-hand touch T (N): every hand part's touch, the digits' backs weighted by
/// back_weight.
double whole_hand_touch(const TouchSystem& touch, const TactileRewardConfig& config);

/// ConfigError naming e.g. "TactileRewardConfig.touch_scale".
void validate(const TactileRewardConfig& config);

enum class TouchGrade { none = 0, touch = 1, opposition = 2, stable = 3 };
const char* to_string(TouchGrade grade);

struct TactileReward {
  TouchGrade grade = TouchGrade::none;
  double value = 0;  ///< dimensionless, 0 for no touch
};

/// The reward of one frame's readings; `stable_grasp` from a grasp test lifts it to the top
/// grade. Never throws.
TactileReward tactile_reward(const TouchSystem& touch, const TactileRewardConfig& config = {},
                             bool stable_grasp = false);
/// The same from raw numbers: whole-hand touch, thumb-pad touch and strongest finger-pad
/// touch (N), above the contact threshold `contact` (N).
TactileReward tactile_reward(double total_touch, double thumb_touch, double finger_touch,
                             double contact, const TactileRewardConfig& config,
                             bool stable_grasp = false);

}  // namespace graspling::touch
