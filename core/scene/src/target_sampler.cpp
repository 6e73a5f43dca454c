#include "graspling/scene/target_sampler.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <deque>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <variant>

#include "graspling/common/errors.hpp"

namespace graspling::scene {

using body::MotorState;

namespace {

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// Mean of d under weights exp(lambda d), computed stably.
double tilted_mean(const std::vector<double>& d, double lambda) {
  double top = -1e300;
  for (double x : d) top = std::max(top, lambda * x);
  double sw = 0, swd = 0;
  for (double x : d) {
    const double w = std::exp(lambda * x - top);
    sw += w;
    swd += w * x;
  }
  return swd / sw;
}

// The calibration's outcome: the tilt and reference distance, or the ConfigError it raised.
struct Calibration {
  double tilt = 0, ref_distance = 0;
  std::optional<std::pair<std::string, std::string>> error;  // field, message
};

// The calibration is a pure function of what it reads: the palm's chain of joints, the hand's
// start, the resting arm's axes and the config. A run computes the same one several times
// (reading the config file, validate(), Stage1::create) and the config fuzzer thousands of
// times, so the last few are kept, keyed by the exact bits of everything it reads.
class CalibrationCache {
 public:
  std::optional<Calibration> find(const std::string& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [k, c] : entries_)
      if (k == key) return c;
    return std::nullopt;
  }
  void add(std::string key, Calibration c) {
    std::lock_guard<std::mutex> lock(mutex_);
    entries_.emplace_front(std::move(key), std::move(c));
    if (entries_.size() > 8) entries_.pop_back();
  }
  static CalibrationCache& get() {
    static CalibrationCache cache;
    return cache;
  }

 private:
  std::mutex mutex_;
  std::deque<std::pair<std::string, Calibration>> entries_;
};

void put(std::string& key, double v) {
  const auto bits = std::bit_cast<std::uint64_t>(v);
  key.append(reinterpret_cast<const char*>(&bits), sizeof bits);
}
void put(std::string& key, const Vec3& v) {
  for (int k = 0; k < 3; ++k) put(key, v[k]);
}
void put(std::string& key, const physics::Pose& p) {
  put(key, p.position);
  for (int k = 0; k < 4; ++k) put(key, p.orientation.coeffs()[k]);
}

}  // namespace

void validate(const TargetSamplerConfig& c, const body::ArmSpec& arm) {
  static const char* names[4] = {"shoulder_yaw", "shoulder_pitch", "elbow", "forearm_twist"};
  for (int k = 0; k < 4; ++k) {
    const auto& r = c.motor_ranges[k];
    const std::string f = std::string("TargetSamplerConfig.motor_ranges[") + names[k] + "]";
    if (!std::isfinite(r.lower) || !std::isfinite(r.upper) || r.lower > r.upper)
      throw ConfigError(f, "needs finite lower <= upper");
    if (r.lower < arm.ranges[k].lower || r.upper > arm.ranges[k].upper)
      throw ConfigError(f, "must lie within the arm's range [" + num(arm.ranges[k].lower) + ", " +
                               num(arm.ranges[k].upper) + "] rad, got [" + num(r.lower) + ", " +
                               num(r.upper) + "]");
  }
  if (c.motor_ranges[0].lower == c.motor_ranges[0].upper &&
      c.motor_ranges[1].lower == c.motor_ranges[1].upper &&
      c.motor_ranges[2].lower == c.motor_ranges[2].upper)
    throw ConfigError("TargetSamplerConfig.motor_ranges",
                      "the shoulder yaw, shoulder pitch and elbow ranges are all single points: "
                      "every target would lie at one place");
  schema::check(c, "TargetSamplerConfig");
  if (!(c.min_distance >= 0) || !(c.min_distance < c.mean_distance))
    throw ConfigError("TargetSamplerConfig.min_distance",
                      "must be in [0, mean_distance) m, got " + num(c.min_distance));
  if (!(c.split_margin >= 0) || !(c.split_margin < 0.25 * c.split_cell))
    throw ConfigError("TargetSamplerConfig.split_margin",
                      "must be in [0, split_cell / 4) m, got " + num(c.split_margin));
  if (c.calibration_samples < 1000)
    throw ConfigError("TargetSamplerConfig.calibration_samples",
                      "must be >= 1000, got " + std::to_string(c.calibration_samples));
}

TargetStream TargetStream::training(std::uint64_t seed) {
  TargetStream s;
  s.set = TargetSet::training;
  s.rng.seed(splitmix(seed));
  return s;
}

TargetStream TargetStream::test(std::uint64_t seed) {
  TargetStream s;
  s.set = TargetSet::test;
  s.rng.seed(splitmix(splitmix(seed) ^ 0x7E57C0FFEE5EEDull));
  return s;
}

MotorState TargetSampler::motor(double yaw, double pitch, double elbow, double twist) const {
  MotorState q;
  q << yaw, pitch, elbow, twist, 0.0;
  return q;
}

TargetSample TargetSampler::make_sample(const MotorState& q) const {
  const physics::Pose palm = arm_->link_pose(q, arm_->palm());
  TargetSample t;
  t.motor_state = q;
  t.position = palm.transform_point(config_.touch_point);
  t.distance = (t.position - hand_start_).norm();
  const Vec3 across = palm.orientation * Vec3::UnitY();
  t.orientation = physics::axis_angle(Vec3::UnitZ(), std::atan2(across.y(), across.x()));
  return t;
}

TargetSample TargetSampler::sample_at(const MotorState& q) const {
  if (!q.allFinite()) throw ConfigError("TargetSampler.sample_at.q", "must be finite");
  MotorState m = q;
  m[int(body::Dof::closure)] = 0.0;
  return make_sample(m);
}

Vec3 TargetSampler::touch_point(const MotorState& q) const {
  return arm_->link_pose(q, arm_->palm()).transform_point(config_.touch_point);
}

bool TargetSampler::in_set(const Vec3& p, TargetSet set) const {
  const double c = config_.split_cell, m = config_.split_margin;
  long long parity = 0;
  for (int k = 0; k < 3; ++k) {
    const double u = p[k] / c;
    const double f = std::floor(u);
    const double frac = u - f;
    if (std::min(frac, 1 - frac) * c < m) return false;
    parity += (long long)f;
  }
  const bool test_cell = (parity & 1) != 0;
  return test_cell == (set == TargetSet::test);
}

bool TargetSampler::admissible(const Vec3& p) const {
  if ((p - hand_start_).norm() < config_.min_distance) return false;
  for (const auto& [a, b] : rest_segments_) {
    const Vec3 ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    if ((p - (a + t * ab)).norm() < config_.arm_clearance) return false;
  }
  return true;
}

TargetSampler TargetSampler::create(std::shared_ptr<const body::ArmModel> arm,
                                    const TargetSamplerConfig& config) {
  if (!arm) throw ConfigError("TargetSampler.arm", "must not be null");
  validate(config, arm->spec());
  TargetSampler s;
  s.arm_ = std::move(arm);
  s.config_ = config;
  s.hand_start_ = s.arm_->hand_position(s.arm_->spec().rest);
  {
    const auto poses = s.arm_->link_poses(s.arm_->spec().rest);
    for (const auto& link_name : {"upper_arm", "forearm"})
      for (std::size_t i = 0; i < s.arm_->links().size(); ++i)
        if (s.arm_->links()[i].name == link_name) {
          const auto& cap = std::get<physics::Capsule>(s.arm_->links()[i].shape);
          s.rest_segments_.emplace_back(poses[i].transform_point({-cap.length / 2, 0, 0}),
                                        poses[i].transform_point({cap.length / 2, 0, 0}));
        }
  }

  // Tune an exponential tilt on distance so that uniform motor states, reweighted, have the
  // configured mean distance from the hand's start.
  const auto& r = config.motor_ranges;
  std::string key;
  for (const auto& range : r) put(key, range.lower), put(key, range.upper);
  put(key, config.touch_point);
  put(key, config.mean_distance);
  put(key, config.min_distance);
  put(key, config.arm_clearance);
  put(key, double(config.calibration_samples));
  put(key, s.hand_start_);
  for (const auto& [a, b] : s.rest_segments_) put(key, a), put(key, b);
  put(key, s.arm_->spec().shoulder_position);
  for (int i = s.arm_->palm(); i > 0; i = s.arm_->links()[i].parent) {
    const body::Link& l = s.arm_->links()[i];
    put(key, double(i)), put(key, double(l.parent)), put(key, double(l.dof));
    put(key, l.coupling), put(key, l.joint_in_parent), put(key, l.joint_in_child);
  }
  std::optional<Calibration> cal = CalibrationCache::get().find(key);
  if (!cal) {
    cal.emplace();
    Rng rng(splitmix(0xCA11B8A7Eull));
    std::vector<double> d;
    for (int i = 0; i < config.calibration_samples; ++i) {
      double v[4];
      for (int k = 0; k < 4; ++k) v[k] = uniform(rng, r[k].lower, r[k].upper);
      const Vec3 p = s.touch_point(s.motor(v[0], v[1], v[2], v[3]));
      if (s.admissible(p)) d.push_back((p - s.hand_start_).norm());
    }
    const double want = config.mean_distance;
    double lo = -200, hi = 200;  // 1/m
    if (d.size() < 100) {
      cal->error.emplace("TargetSamplerConfig.min_distance",
                         "leaves almost no reachable location (" + std::to_string(d.size()) +
                             " of " + std::to_string(config.calibration_samples) + ")");
    } else if (const auto [near, far] = std::minmax_element(d.begin(), d.end());
               !(*far - *near > 1e-6)) {
      cal->error.emplace("TargetSamplerConfig.motor_ranges",
                         "put every reachable target at one distance from the hand's start (" +
                             num(*near) + " m): no mean distance can be tuned");
    } else if (const double at_lo = tilted_mean(d, lo), at_hi = tilted_mean(d, hi);
               !(want > at_lo && want < at_hi)) {
      cal->error.emplace("TargetSamplerConfig.mean_distance",
                         "the reachable space gives mean distances in (" + num(at_lo) + ", " +
                             num(at_hi) + ") m, got " + num(want));
    } else {
      for (int it = 0; it < 100; ++it) {
        const double mid = 0.5 * (lo + hi);
        (tilted_mean(d, mid) < want ? lo : hi) = mid;
      }
      cal->tilt = 0.5 * (lo + hi);
      const auto [mn, mx] = std::minmax_element(d.begin(), d.end());
      cal->ref_distance = cal->tilt >= 0 ? *mx : *mn;
    }
    CalibrationCache::get().add(key, *cal);
  }
  if (cal->error) throw ConfigError(cal->error->first, cal->error->second);
  s.tilt_ = cal->tilt;
  s.ref_distance_ = cal->ref_distance;
  return s;
}

TargetSample TargetSampler::draw(TargetStream& stream) const {
  const auto& r = config_.motor_ranges;
  for (int attempt = 0; attempt < 1000000; ++attempt) {
    double v[4];
    for (int k = 0; k < 4; ++k) v[k] = uniform(stream.rng, r[k].lower, r[k].upper);
    const double u = uniform01(stream.rng);
    const MotorState q = motor(v[0], v[1], v[2], v[3]);
    const Vec3 p = touch_point(q);
    if (!admissible(p) || !in_set(p, stream.set)) continue;
    const double dist = (p - hand_start_).norm();
    if (u >= std::exp(tilt_ * (dist - ref_distance_))) continue;
    return make_sample(q);
  }
  throw Error("TargetSampler::draw: no admissible location in 10^6 attempts");
}

std::vector<TargetSample> TargetSampler::draw(TargetStream& stream, int n) const {
  std::vector<TargetSample> out;
  out.reserve(std::max(n, 0));
  for (int i = 0; i < n; ++i) out.push_back(draw(stream));
  return out;
}

std::vector<TargetSample> TargetSampler::grid(std::array<int, 3> counts) const {
  for (int k = 0; k < 3; ++k)
    if (counts[k] < 1 || counts[k] > 1000)
      throw ConfigError("TargetSampler.grid.counts[" + std::to_string(k) + "]",
                        "must be in [1, 1000], got " + std::to_string(counts[k]));
  const auto& r = config_.motor_ranges;
  auto at = [&](int k, int i) {
    return r[k].lower + (i + 0.5) / counts[k] * (r[k].upper - r[k].lower);
  };
  const double twist = 0.5 * (r[3].lower + r[3].upper);
  std::vector<TargetSample> out;
  for (int a = 0; a < counts[0]; ++a)
    for (int b = 0; b < counts[1]; ++b)
      for (int c = 0; c < counts[2]; ++c) {
        out.push_back(make_sample(motor(at(0, a), at(1, b), at(2, c), twist)));
      }
  return out;
}

TouchIkResult solve_touch_ik(const body::ArmModel& arm, const Vec3& touch_point,
                             const Vec3& location, int max_iterations) {
  const auto& R = arm.spec().ranges;
  auto fk = [&](const MotorState& q) {
    return arm.link_pose(q, arm.palm()).transform_point(touch_point);
  };
  auto clamp = [&](MotorState& q) {
    for (int k = 0; k < 4; ++k) q[k] = R[k].clamp(q[k]);
    q[4] = 0;
  };
  TouchIkResult best;
  best.error = 1e300;
  // Starting states spread over the range of the shoulder and elbow.
  for (double fy : {0.5, 0.2, 0.8})
    for (double fp : {0.5, 0.2, 0.8})
      for (double fe : {0.5, 0.2, 0.8}) {
        MotorState q;
        q << R[0].lower + fy * (R[0].upper - R[0].lower),
            R[1].lower + fp * (R[1].upper - R[1].lower),
            R[2].lower + fe * (R[2].upper - R[2].lower), 0.0, 0.0;
        int it = 0;
        Vec3 e = location - fk(q);
        for (; it < max_iterations && e.norm() > 1e-5; ++it) {
          Eigen::Matrix<double, 3, 4> J;
          for (int k = 0; k < 4; ++k) {
            MotorState dq = q;
            const double h = 1e-6;
            dq[k] += h;
            J.col(k) = (fk(dq) - fk(q)) / h;
          }
          const double lambda = 0.01;  // m: damping of the least squares
          const Eigen::Matrix3d A =
              J * J.transpose() + lambda * lambda * Eigen::Matrix3d::Identity();
          Eigen::Vector4d step = J.transpose() * A.ldlt().solve(e);
          if (step.norm() > 0.3) step *= 0.3 / step.norm();
          for (int k = 0; k < 4; ++k) q[k] += step[k];
          clamp(q);
          e = location - fk(q);
        }
        if (e.norm() < best.error) best = {q, e.norm(), it};
        if (best.error < 1e-4) return best;
      }
  return best;
}

}  // namespace graspling::scene
