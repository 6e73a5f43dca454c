#include "graspling/experiment/config.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "graspling/common/errors.hpp"

namespace graspling::experiment {

using Json = nlohmann::ordered_json;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A value's allowed interval, with the unit for messages.
struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
  const char* unit = "";
  bool contains(double v) const {
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string describe() const {
    std::ostringstream o;
    auto num = [&](double x) {
      std::ostringstream s;
      s << x;
      return s.str();
    };
    if (lo == -kInf && hi == kInf) return "must be a finite number";
    if (hi == kInf)
      o << "must be " << (lo_open ? "> " : ">= ") << num(lo);
    else if (lo == -kInf)
      o << "must be " << (hi_open ? "< " : "<= ") << num(hi);
    else
      o << "must be in " << (lo_open ? "(" : "[") << num(lo) << ", " << num(hi)
        << (hi_open ? ")" : "]");
    if (*unit) o << " " << unit;
    return o.str();
  }
};
Range any(const char* unit = "") {
  return {-kInf, kInf, false, false, unit};
}
Range above(double lo, const char* unit = "") {
  return {lo, kInf, true, false, unit};
}
Range at_least(double lo, const char* unit = "") {
  return {lo, kInf, false, false, unit};
}
Range between(double lo, double hi, const char* unit = "") {
  return {lo, hi, false, false, unit};
}

// Walks the config tree once per use: writing every field to JSON, or reading the fields a
// JSON object has (type and range checked, unknown keys refused), with full key paths.
class Binder {
 public:
  enum class Mode { write, read };
  Binder(Mode mode, Json* root, std::string source) : mode_(mode), source_(std::move(source)) {
    stack_.push_back({root, "", {}});
  }

  void section(const char* key, const std::function<void()>& body) {
    Json* parent = top().node;
    Json* child = nullptr;
    if (mode_ == Mode::write) {
      (*parent)[key] = Json::object();
      child = &(*parent)[key];
    } else {
      top().seen.insert(key);
      auto it = parent->find(key);
      if (it == parent->end()) return;  // the whole section keeps its defaults
      if (!it->is_object()) fail(path(key), "must be an object of keys, got " + kind(*it));
      child = &*it;
    }
    stack_.push_back({child, path(key), {}});
    body();
    if (mode_ == Mode::read)
      for (auto it = child->begin(); it != child->end(); ++it)
        if (!top().seen.count(it.key()))
          fail(path(it.key().c_str()), "unknown key" + suggestion(it.key()));
    stack_.pop_back();
  }

  /// After the walk: refuses keys of the top level that nothing read.
  void finish() {
    if (mode_ != Mode::read) return;
    for (auto it = top().node->begin(); it != top().node->end(); ++it)
      if (!top().seen.count(it.key())) fail(it.key(), "unknown key" + suggestion(it.key()));
  }

  template <class T>
  void number(const char* key, T& value, const Range& range) {
    if (mode_ == Mode::write) {
      (*top().node)[key] = value;
      return;
    }
    const Json* j = find(key);
    if (!j) return;
    if (!j->is_number()) fail(path(key), "must be a number, got " + kind(*j));
    const double v = j->get<double>();
    if constexpr (std::is_integral_v<T>) {
      if (!j->is_number_integer() && !j->is_number_unsigned())
        fail(path(key), "must be a whole number, got " + j->dump());
      if constexpr (std::is_unsigned_v<T>) {
        if (!j->is_number_unsigned() && j->get<std::int64_t>() < 0)
          fail(path(key), "must be >= 0, got " + j->dump());
        const auto u = j->get<std::uint64_t>();
        if (!range.contains(double(u))) fail(path(key), range.describe() + ", got " + j->dump());
        value = T(u);
        return;
      } else {
        const auto i = j->get<std::int64_t>();
        if (i < std::numeric_limits<T>::min() || i > std::numeric_limits<T>::max() ||
            !range.contains(double(i)))
          fail(path(key), range.describe() + ", got " + j->dump());
        value = T(i);
        return;
      }
    }
    if (!range.contains(v)) fail(path(key), range.describe() + ", got " + j->dump());
    value = T(v);
  }

  void flag(const char* key, bool& value) {
    if (mode_ == Mode::write) {
      (*top().node)[key] = value;
      return;
    }
    const Json* j = find(key);
    if (!j) return;
    if (!j->is_boolean()) fail(path(key), "must be true or false, got " + kind(*j));
    value = j->get<bool>();
  }

  template <class V>  // Eigen 3-vectors
  void vec3(const char* key, V& value, const Range& range) {
    if (mode_ == Mode::write) {
      (*top().node)[key] = {value[0], value[1], value[2]};
      return;
    }
    const Json* j = find(key);
    if (!j) return;
    if (!j->is_array() || j->size() != 3)
      fail(path(key), "must be a list of 3 numbers, got " + j->dump());
    for (int k = 0; k < 3; ++k) {
      const Json& e = (*j)[std::size_t(k)];
      if (!e.is_number()) fail(path(key), "must be a list of 3 numbers, got " + j->dump());
      if (!range.contains(e.get<double>()))
        fail(path(key) + "[" + std::to_string(k) + "]", range.describe() + ", got " + e.dump());
      value[k] = e.get<double>();
    }
  }

  template <class V>  // a fixed-size list of numbers: an Eigen vector or a std::array<double, N>
  void numbers(const char* key, V& value, std::size_t n, const Range& range) {
    if (mode_ == Mode::write) {
      Json a = Json::array();
      for (std::size_t k = 0; k < n; ++k) a.push_back(value[k]);
      (*top().node)[key] = a;
      return;
    }
    const Json* j = find(key);
    if (!j) return;
    const std::string expect = "a list of " + std::to_string(n) + " numbers";
    if (!j->is_array() || j->size() != n)
      fail(path(key), "must be " + expect + ", got " + j->dump());
    V got = value;
    for (std::size_t k = 0; k < n; ++k) {
      const Json& e = (*j)[k];
      if (!e.is_number()) fail(path(key), "must be " + expect + ", got " + j->dump());
      if (!range.contains(e.get<double>()))
        fail(path(key) + "[" + std::to_string(k) + "]", range.describe() + ", got " + e.dump());
      got[k] = e.get<double>();
    }
    value = got;
  }

  template <class Seq>  // std::array<int, N> or std::vector<int>
  void ints(const char* key, Seq& value, const Range& range, std::size_t min_size,
            std::size_t max_size) {
    if (mode_ == Mode::write) {
      Json a = Json::array();
      for (int v : value) a.push_back(v);
      (*top().node)[key] = a;
      return;
    }
    const Json* j = find(key);
    if (!j) return;
    const std::string expect = min_size == max_size
                                   ? "a list of " + std::to_string(min_size) + " whole numbers"
                                   : "a list of " + std::to_string(min_size) + " to " +
                                         std::to_string(max_size) + " whole numbers";
    if (!j->is_array() || j->size() < min_size || j->size() > max_size)
      fail(path(key), "must be " + expect + ", got " + j->dump());
    std::vector<int> got;
    for (std::size_t k = 0; k < j->size(); ++k) {
      const Json& e = (*j)[k];
      if (!e.is_number_integer()) fail(path(key), "must be " + expect + ", got " + j->dump());
      if (!range.contains(double(e.get<std::int64_t>())))
        fail(path(key) + "[" + std::to_string(k) + "]", range.describe() + ", got " + e.dump());
      got.push_back(int(e.get<std::int64_t>()));
    }
    if constexpr (std::is_same_v<Seq, std::vector<int>>)
      value = got;
    else
      for (std::size_t k = 0; k < got.size(); ++k) value[k] = got[k];
  }

  /// A list of [lower, upper] pairs, e.g. motor sub-ranges; each pair must have lower <= upper.
  template <std::size_t N>
  void ranges(const char* key, std::array<body::Range, N>& value, const Range& range) {
    if (mode_ == Mode::write) {
      Json a = Json::array();
      for (const auto& r : value) a.push_back({r.lower, r.upper});
      (*top().node)[key] = a;
      return;
    }
    const Json* j = find(key);
    if (!j) return;
    const std::string expect = "a list of " + std::to_string(N) + " [lower, upper] pairs";
    if (!j->is_array() || j->size() != N)
      fail(path(key), "must be " + expect + ", got " + j->dump());
    std::array<body::Range, N> got{};
    for (std::size_t k = 0; k < N; ++k) {
      const Json& e = (*j)[k];
      const std::string at = path(key) + "[" + std::to_string(k) + "]";
      if (!e.is_array() || e.size() != 2 || !e[0].is_number() || !e[1].is_number())
        fail(at, "must be a [lower, upper] pair of numbers, got " + e.dump());
      got[k] = {e[0].get<double>(), e[1].get<double>()};
      if (!range.contains(got[k].lower) || !range.contains(got[k].upper))
        fail(at, range.describe() + ", got " + e.dump());
      if (got[k].lower > got[k].upper) fail(at, "lower must be <= upper, got " + e.dump());
    }
    value = got;
  }

  template <class E>
  void choice(const char* key, E& value, const std::vector<std::pair<const char*, E>>& names) {
    if (mode_ == Mode::write) {
      for (const auto& [n, e] : names)
        if (e == value) (*top().node)[key] = n;
      return;
    }
    const Json* j = find(key);
    if (!j) return;
    std::string all;
    for (const auto& [n, e] : names) all += std::string(all.empty() ? "" : ", ") + "\"" + n + "\"";
    if (!j->is_string()) fail(path(key), "must be one of " + all + ", got " + j->dump());
    for (const auto& [n, e] : names)
      if (j->get<std::string>() == n) {
        value = e;
        return;
      }
    fail(path(key), "must be one of " + all + ", got " + j->dump());
  }

 private:
  struct Frame {
    Json* node;
    std::string path;
    std::set<std::string> seen;
  };
  Frame& top() { return stack_.back(); }
  std::string path(const char* key) const {
    return stack_.back().path.empty() ? key : stack_.back().path + "." + key;
  }
  const Json* find(const char* key) {
    top().seen.insert(key);
    auto it = top().node->find(key);
    return it == top().node->end() ? nullptr : &*it;
  }
  static std::string kind(const Json& j) {
    if (j.is_null()) return "null";
    if (j.is_boolean()) return "a boolean (" + j.dump() + ")";
    if (j.is_number()) return "a number (" + j.dump() + ")";
    if (j.is_string()) return "a string (" + j.dump() + ")";
    if (j.is_array()) return "a list";
    return "an object";
  }
  // The known keys of the current section, when the unknown one looks like a typo of one,
  // or the key that replaced a renamed one.
  std::string suggestion(const std::string& key) const {
    struct Renamed {
      const char* old_key;
      const char* new_key;
      const char* how;
    };
    static constexpr Renamed kRenamed[] = {
        {"grace_steps", "grace_time", "in seconds: 20 steps at 1 ms are 0.02"},
    };
    for (const Renamed& r : kRenamed)
      if (key == r.old_key && stack_.back().seen.count(r.new_key))
        return std::string(" (renamed \"") + r.new_key + "\", " + r.how + ")";
    std::string best;
    std::size_t best_d = 3;
    for (const auto& k : stack_.back().seen) {
      // Levenshtein distance, small strings.
      std::vector<std::size_t> prev(k.size() + 1), cur(k.size() + 1);
      for (std::size_t b = 0; b <= k.size(); ++b) prev[b] = b;
      for (std::size_t a = 1; a <= key.size(); ++a) {
        cur[0] = a;
        for (std::size_t b = 1; b <= k.size(); ++b)
          cur[b] = std::min(
              {prev[b] + 1, cur[b - 1] + 1, prev[b - 1] + (key[a - 1] == k[b - 1] ? 0 : 1)});
        std::swap(prev, cur);
      }
      if (prev[k.size()] < best_d) {
        best_d = prev[k.size()];
        best = k;
      }
    }
    return best.empty() ? "" : " (did you mean \"" + best + "\"?)";
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw ConfigError(key, what + " (in " + source_ + ")");
  }
  Mode mode_;
  std::string source_;
  std::vector<Frame> stack_;
};

// ---- the tree: one function per config struct, used for reading and writing alike ----

void bind(Binder& b, learn::AnnealingConfig& a, const char* unit) {
  b.choice<learn::AnnealingShape>("shape", a.shape,
                                  {{"exponential", learn::AnnealingShape::Exponential},
                                   {"linear", learn::AnnealingShape::Linear},
                                   {"constant", learn::AnnealingShape::Constant}});
  b.number("initial", a.initial, at_least(0, unit));
  b.number("final_value", a.final_value, at_least(0, unit));
  b.number("time_constant", a.time_constant, above(0, "trials"));
  b.number("end_trial", a.end_trial, above(0, "trials"));
}

void bind(Binder& b, learn::TrainConfig& t) {
  b.number("epochs", t.epochs, between(1, 1000, "passes"));
  b.number("learning_rate", t.learning_rate, above(0));
  b.choice<learn::BatchOrder>(
      "order", t.order,
      {{"shuffled", learn::BatchOrder::Shuffled}, {"in_order", learn::BatchOrder::InOrder}});
}

void bind(Binder& b, learn::TrainingBufferConfig& c) {
  b.number("capacity", c.capacity, between(1, 1e6, "items"));
}

void bind(Binder& b, scene::PresenterConfig& p) {
  b.number("frequency", p.frequency, above(0, "Hz"));
  b.number("damping_ratio", p.damping_ratio, above(0));
  b.number("max_force", p.max_force, above(0, "N"));
  b.number("max_torque", p.max_torque, above(0, "N m"));
}

void bind(Binder& b, TrialConfig& t) {
  b.section("world", [&] {
    b.number("time_step", t.world.time_step, between(1e-5, 0.01, "s"));
    b.number("solver_iterations", t.world.solver_iterations, between(0, 1000));
  });
  b.number("timeout", t.timeout, above(0, "s"));
  b.number("settle_tolerance", t.settle_tolerance, above(0, "rad"));
  b.number("settle_velocity", t.settle_velocity, above(0, "rad/s"));
  b.number("settle_hold", t.settle_hold, at_least(0, "s"));
  b.number("reach_time", t.reach_time, at_least(0, "s"));
  b.number("touch_window", t.touch_window, at_least(0, "s"));
  b.vec3("hand_point", t.hand_point, between(-0.5, 0.5, "m"));
  b.number("reward_time_constant", t.reward_time_constant, at_least(0, "s"));
  b.number("goal_extension", t.goal_extension, between(0, 1, "rad"));
  b.section("state_check", [&] {
    b.number("max_chain_gap", t.state_check.max_chain_gap, above(0, "m"));
    b.number("max_depth", t.state_check.max_depth, above(0, "m"));
    b.number("joint_slack", t.state_check.joint_slack, at_least(0, "rad"));
  });
  b.section("presenter", [&] { bind(b, t.presenter); });
  b.section("pads", [&] {
    b.number("cube_mass", t.pads.cube_mass, above(0, "kg"));
    b.number("friction", t.pads.friction, at_least(0));
    b.section("anchor", [&] {
      b.vec3("stiffness", t.pads.anchor.stiffness, above(0, "N/m"));
      b.vec3("damping", t.pads.anchor.damping, at_least(0, "N s/m"));
    });
    b.section("neighbour", [&] {
      b.vec3("stiffness", t.pads.neighbour.stiffness, above(0, "N/m"));
      b.vec3("damping", t.pads.neighbour.damping, at_least(0, "N s/m"));
    });
  });
  b.section("pad_sleep", [&] {
    b.flag("enabled", t.pad_sleep.enabled);
    b.number("wake_distance", t.pad_sleep.wake_distance, at_least(0, "m"));
    b.number("sleep_distance", t.pad_sleep.sleep_distance, at_least(0, "m"));
  });
  b.section("touch", [&] {
    b.number("contact_threshold", t.touch.contact_threshold, above(0, "N"));
    b.number("slip_threshold", t.touch.slip_threshold, above(0, "m/s"));
    b.number("tear_deviation", t.touch.tear_deviation, above(0, "m"));
    b.flag("sense_self_contact", t.touch.sense_self_contact);
  });
  b.section("reward", [&] {
    b.number("touch_scale", t.reward.touch_scale, above(0, "N"));
    b.number("opposition_threshold", t.reward.opposition_threshold, at_least(0, "N"));
    b.number("opposition_scale", t.reward.opposition_scale, above(0, "N"));
    b.number("back_weight", t.reward.back_weight, between(0, 1, "weight"));
    b.number("stable_reward", t.reward.stable_reward, above(2));
  });
}

void bind(Binder& b, Stage1Config& s) {
  b.number("trials", s.trials, between(0, 1e6, "trials"));
  b.number("goal_widening", s.goal_widening, above(0, "rad"));
  b.number("goal_margin", s.goal_margin, at_least(0, "rad"));
  b.section("noise", [&] { bind(b, s.noise, "rad"); });
  b.choice<NoiseClock>("noise_clock", s.noise_clock,
                       {{"trials", NoiseClock::trials}, {"touches", NoiseClock::touches}});
  b.choice<learn::NoiseBound>(
      "noise_bound", s.noise_bound,
      {{"clamp", learn::NoiseBound::clamp}, {"reflect", learn::NoiseBound::reflect}});
  b.choice<ItemLocation>(
      "item_location", s.item_location,
      {{"presented", ItemLocation::presented}, {"best_frame", ItemLocation::best_frame}});
  b.number("noise_competence_radius", s.noise_competence_radius, at_least(0));
  b.number("noise_near", s.noise_near, at_least(0, "rad"));
  b.number("novelty_noise", s.novelty_noise, at_least(0, "rad"));
  b.number("novelty_from", s.novelty_from, at_least(0));
  b.number("novelty_to", s.novelty_to, above(0));
  b.number("curriculum_trials", s.curriculum_trials, between(0, 1e6, "trials"));
  b.number("curriculum_start", s.curriculum_start, above(0, "rad"));
  b.section("train", [&] { bind(b, s.train); });
  b.section("buffer", [&] { bind(b, s.buffer); });
  b.section("network", [&] {
    b.ints("hidden_layers", s.network.hidden_layers, between(1, 4096, "units"), 1, 8);
    b.vec3("input_min", s.network.input_min, any());
    b.vec3("input_max", s.network.input_max, any());
  });
  b.number("curve_interval", s.curve_interval, between(0, 1e6, "trials"));
  b.number("curve_targets", s.curve_targets, between(1, 1e5, "targets"));
  b.number("eval_targets", s.eval_targets, between(1, 1e5, "targets"));
  b.section("trial", [&] { bind(b, s.trial); });
  b.section("sampler", [&] {
    b.ranges("motor_ranges", s.sampler.motor_ranges, between(-3.2, 3.2, "rad"));
    b.number("mean_distance", s.sampler.mean_distance, above(0, "m"));
    b.number("min_distance", s.sampler.min_distance, at_least(0, "m"));
    b.number("arm_clearance", s.sampler.arm_clearance, at_least(0, "m"));
    b.number("split_cell", s.sampler.split_cell, above(0, "m"));
    b.number("split_margin", s.sampler.split_margin, at_least(0, "m"));
    b.vec3("touch_point", s.sampler.touch_point, between(-0.5, 0.5, "m"));
  });
  b.section("arm", [&] {
    // Motor state order: shoulder yaw, shoulder pitch, elbow, forearm twist (rad), closure.
    b.numbers("rest", s.arm.rest, body::kDofs, between(-3.2, 3.2, "rad"));
    b.numbers("max_torque", s.arm.max_torque, body::kDofs, above(0, "N m"));
    b.number("friction", s.arm.friction, at_least(0));
    b.section("digits", [&] {
      for (body::DigitSpec& d : s.arm.digits)
        b.section(d.name.c_str(),
                  [&] { b.number("max_flexion", d.max_flexion, between(0, 3.2, "rad")); });
    });
  });
  b.section("target", [&] {
    b.number("radius", s.target.cylinder.radius, between(0.005, 0.2, "m"));
    b.number("length", s.target.cylinder.length, between(0.01, 1.0, "m"));
    b.number("mass", s.target.cylinder.mass, above(0, "kg"));
    b.number("friction", s.target.friction, at_least(0));
  });
}

void bind(Binder& b, Stage2Config& s) {
  b.number("trials", s.trials, between(0, 1e6, "trials"));
  b.number("batch", s.batch, between(1, 64, "trials"));
  b.number("reach_noise", s.reach_noise, at_least(0, "rad"));
  b.number("min_reward", s.min_reward, above(0));
  b.number("reach_min_reward", s.reach_min_reward, at_least(0));
  b.choice<ReachTarget>("reach_target", s.reach_target,
                        {{"held", ReachTarget::held}, {"unextended", ReachTarget::unextended}});
  b.choice<ReachFrame>(
      "reach_frame", s.reach_frame,
      {{"held", ReachFrame::held}, {"seated", ReachFrame::seated}, {"reflex", ReachFrame::reflex}});
  b.choice<ReachLocation>(
      "reach_location", s.reach_location,
      {{"presented", ReachLocation::presented}, {"at_frame", ReachLocation::at_frame}});
  b.number("reach_phase", s.reach_phase, between(0, 1e6, "trials"));
  b.number("reach_stage1_items", s.reach_stage1_items, between(0, 1e6, "items"));
  b.number("reach_stage1_weight", s.reach_stage1_weight, between(0, 1, "reward factor"));
  b.choice<GoalSource>("goal_source", s.goal_source,
                       {{"network", GoalSource::network}, {"own", GoalSource::own}});
  b.choice<PerturbationRule>("perturbation_rule", s.perturbation_rule,
                             {{"rewarded_choices", PerturbationRule::rewarded_choices},
                              {"outcomes", PerturbationRule::outcomes}});
  b.choice<PerturbationInput>("perturbation_input", s.perturbation_input,
                              {{"logged_goal", PerturbationInput::logged_goal},
                               {"current_goal", PerturbationInput::current_goal}});
  b.number("outcome_spread", s.outcome_spread, between(0, 1, "loss weight"));
  b.number("curve_interval", s.curve_interval, between(0, 1e6, "trials"));
  b.ints("grid", s.grid, between(1, 100, "points"), 3, 3);
  b.flag("ceiling", s.ceiling);
  b.ints("ceiling_points", s.ceiling_points, between(1, 41, "points"), 3, 3);
  b.numbers("ceiling_span", s.ceiling_span, 3, between(0, 2, "rad"));
  b.section("perturbation_noise", [&] { bind(b, s.perturbation_noise, "activity"); });
  b.section("learning_rate_factor", [&] { bind(b, s.learning_rate_factor, "factor"); });
  b.vec3("exploration_width", s.exploration_width, between(0, 3.2, "rad"));
  b.section("train", [&] { bind(b, s.train); });
  b.section("buffer", [&] { bind(b, s.buffer); });
  b.section("network", [&] {
    b.number("bank_size", s.network.bank_size, between(3, 1000, "units"));
    b.number("tuning_width", s.network.tuning_width, above(0, "unit spacings"));
    b.vec3("perturbation_min", s.network.perturbation_min, between(-3.2, 3.2, "rad"));
    b.vec3("perturbation_max", s.network.perturbation_max, between(-3.2, 3.2, "rad"));
    b.ints("hidden_layers", s.network.hidden_layers, between(1, 4096, "units"), 1, 8);
    b.number("goal_code_size", s.network.goal_code_size, between(0, 1000, "units"));
    b.number("goal_code_width", s.network.goal_code_width, above(0, "unit spacings"));
  });
  b.section("trial", [&] {
    GraspTrialConfig& t = s.trial;
    b.number("removal_distance", t.removal_distance, above(0, "m"));
    b.number("removal_timeout", t.removal_timeout, above(0, "s"));
    b.number("close_time", t.close_time, above(0, "s"));
    b.choice<ArmAtReflex>("arm_at_reflex", t.arm_at_reflex,
                          {{"reach_on", ArmAtReflex::reach_on},
                           {"stop", ArmAtReflex::stop},
                           {"until_palm", ArmAtReflex::until_palm}});
    b.section("presenter", [&] { bind(b, t.presenter); });
    b.section("reflex", [&] {
      b.number("threshold", t.reflex.threshold, at_least(0, "N"));
      b.number("closing_rate", t.reflex.closing_rate, above(0, "1/s"));
      b.number("closed", t.reflex.closed, between(0, 1));
      b.flag("pads_trigger", t.reflex.pads_trigger);
      b.flag("thumb_triggers", t.reflex.thumb_triggers);
      b.flag("palm_triggers", t.reflex.palm_triggers);
    });
    b.section("test", [&] {
      b.number("settle_time", t.test.settle_time, at_least(0, "s"));
      b.number("lift_angle", t.test.lift_angle, above(0, "rad"));
      b.number("lift_time", t.test.lift_time, above(0, "s"));
      b.number("hold_time", t.test.hold_time, at_least(0, "s"));
      b.number("max_drift", t.test.max_drift, above(0, "m"));
      b.number("grace_time", t.test.grace_time, between(0, 1e3, "s"));
      b.number("slip_time_constant", t.test.slip_time_constant, at_least(0, "s"));
      b.flag("stop_when_decided", t.test.stop_when_decided);
    });
  });
}

void bind(Binder& b, ExperimentConfig& c) {
  b.number("seed", c.seed, any());
  b.number("threads", c.threads, between(1, 64, "threads"));
  b.section("stage1", [&] { bind(b, c.stage1); });
  b.section("stage2", [&] { bind(b, c.stage2); });
}

}  // namespace

Stage1Config ExperimentConfig::resolved_stage1() const {
  Stage1Config s = stage1;
  s.seed = seed;
  s.threads = threads;
  return s;
}

Stage2Config ExperimentConfig::resolved_stage2() const {
  Stage2Config s = stage2;
  s.threads = threads;
  return s;
}

namespace {

// A component's field ("TargetSamplerConfig.min_distance") as the config key it comes from
// ("stage1.sampler.min_distance"), for errors found by the stages' and components' own checks.
std::string config_key(const std::string& field, int stage) {
  struct Prefix {
    const char* field;
    const char* key;
  };
  static const Prefix common[] = {
      {"Stage1Config.threads", "threads"}, {"Stage2Config.threads", "threads"},
      {"Stage1Config.seed", "seed"},       {"Stage1Config.", "stage1."},
      {"Stage2Config.", "stage2."},
  };
  static const Prefix stage1[] = {
      {"ReachNetworkConfig.output_max", "stage1.goal_margin"},  // the goal range it bounds
      {"ReachNetworkConfig.", "stage1.network."},
      {"MlpConfig.", "stage1.network.hidden_layers"},
      {"TrialConfig.", "stage1.trial."},
      {"WorldConfig.", "stage1.trial.world."},
      {"PresenterConfig.", "stage1.trial.presenter."},
      {"PadSpec.", "stage1.trial.pads."},
      {"PadSleepConfig.", "stage1.trial.pad_sleep."},
      {"TouchConfig.", "stage1.trial.touch."},
      {"TactileRewardConfig.", "stage1.trial.reward."},
      {"TargetSamplerConfig.", "stage1.sampler."},
      {"TargetSpec.cylinder.", "stage1.target."},
      {"TargetSpec.", "stage1.target."},
      {"ArmSpec.", "stage1.arm."},
      {"TrainingBufferConfig.", "stage1.buffer."},
      {"AnnealingConfig.", "stage1.noise."},
      {"TrainConfig.", "stage1.train."},
  };
  static const Prefix stage2[] = {
      {"PerturbationNetworkConfig.", "stage2.network."},
      {"PopulationCodeConfig.", "stage2.network."},
      {"MlpConfig.", "stage2.network.hidden_layers"},
      {"GraspTrialConfig.", "stage2.trial."},
      {"PresenterConfig.", "stage2.trial.presenter."},
      {"GraspReflexConfig.", "stage2.trial.reflex."},
      {"GraspTestConfig.", "stage2.trial.test."},
      {"TrainingBufferConfig.", "stage2.buffer."},
      {"AnnealingConfig.", "stage2.perturbation_noise."},
      {"TrainConfig.", "stage2.train."},
  };
  auto match = [&](const auto& table) -> std::optional<std::string> {
    for (const Prefix& p : table) {
      const std::string_view f(p.field);
      if (field.compare(0, f.size(), f) != 0) continue;
      const std::string key = p.key;
      return key.back() == '.' ? key + field.substr(f.size()) : key;
    }
    return std::nullopt;
  };
  if (auto k = match(common)) return *k;
  if (auto k = stage == 1 ? match(stage1) : match(stage2)) return *k;
  return (stage == 1 ? "stage1: " : "stage2: ") + field;
}

// Runs `check`, naming a ConfigError it throws by its config key (and `where`, when given).
template <class F>
void as_config_keys(int stage, const std::string& where, F&& check) {
  try {
    check();
  } catch (const ConfigError& e) {
    const std::string& f = e.field();
    std::string what = e.what();
    if (what.compare(0, f.size() + 2, f + ": ") == 0) what = what.substr(f.size() + 2);
    throw ConfigError(config_key(f, stage), what + where);
  }
}

constexpr int kMaxConfigDepth = 64;

// Bytes of `text` that are not UTF-8 as \xNN, so that a message quoting them is text.
std::string printable(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t n = c < 0x80           ? 1
                    : (c >> 5) == 0x6  ? 2
                    : (c >> 4) == 0xE  ? 3
                    : (c >> 3) == 0x1E ? 4
                                       : 0;
    bool ok = n > 0 && i + n <= text.size() && !(c < 0x20 && c != '\n' && c != '\t');
    for (std::size_t k = 1; ok && k < n; ++k)
      ok = (static_cast<unsigned char>(text[i + k]) >> 6) == 0x2;
    if (ok && n > 1 && c < 0xC2) ok = false;  // overlong
    if (ok) {
      out.append(text.substr(i, n));
      i += n;
    } else {
      char b[5];
      std::snprintf(b, sizeof b, "\\x%02X", unsigned(c));
      out += b;
      ++i;
    }
  }
  return out;
}

// Refuses text nested deeper than kMaxConfigDepth arrays and objects (a config file's
// deepest key is 5 levels down), before the parser recurses into it.
void check_depth(std::string_view text, const std::string& source) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (ch == '\\')
        escaped = true;
      else if (ch == '"')
        in_string = false;
    } else if (ch == '"') {
      in_string = true;
    } else if (ch == '[' || ch == '{') {
      if (++depth > kMaxConfigDepth)
        throw ConfigError("config", "nests lists and objects deeper than " +
                                        std::to_string(kMaxConfigDepth) + " levels (at byte " +
                                        std::to_string(i) + "; in " + source + ")");
    } else if (ch == ']' || ch == '}') {
      --depth;
    }
  }
}

}  // namespace

void validate(const ExperimentConfig& c) {
  if (c.threads < 1 || c.threads > 64)
    throw ConfigError("threads", "must be in [1, 64], got " + std::to_string(c.threads));
  const Stage1Config s1 = c.resolved_stage1();
  as_config_keys(1, "", [&] { Stage1::check(s1); });
  as_config_keys(2, "", [&] { Stage2::check(c.resolved_stage2(), s1); });
}

ExperimentConfig config_from_json(std::string_view text, const std::string& source_given) {
  const std::string source = printable(source_given);
  if (text.size() > kMaxConfigBytes)
    throw ConfigError("config", "is larger than " + std::to_string(kMaxConfigBytes) +
                                    " bytes, the most a config file may have (in " + source + ")");
  check_depth(text, source);
  Json root;
  try {
    root = Json::parse(text.begin(), text.end());
  } catch (const Json::exception& e) {  // parse_error, or out_of_range for a number like 1e309
    throw ConfigError("config", "is not valid JSON (in " + source + "): " + printable(e.what()));
  }
  if (!root.is_object())
    throw ConfigError("config", "must be a JSON object of keys (in " + source + ")");
  ExperimentConfig c;
  Binder b(Binder::Mode::read, &root, source);
  bind(b, c);
  b.finish();
  if (c.threads < 1 || c.threads > 64)
    throw ConfigError("threads", "must be in [1, 64], got " + std::to_string(c.threads));
  const std::string where = " (in " + source + ")";
  const Stage1Config s1 = c.resolved_stage1();
  as_config_keys(1, where, [&] { Stage1::check(s1); });
  as_config_keys(2, where, [&] { Stage2::check(c.resolved_stage2(), s1); });
  return c;
}

ExperimentConfig load_config(const std::filesystem::path& path) {
  const std::string name = printable(path.string());
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ConfigError("config", "cannot read " + name + ": it is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("config", "cannot read the file " + name);
  // At most one byte past the limit: a larger file (or /dev/zero) is refused unread.
  std::string text(kMaxConfigBytes + 1, '\0');
  in.read(text.data(), std::streamsize(text.size()));
  if (in.bad()) throw ConfigError("config", "reading the file " + name + " failed");
  text.resize(std::size_t(in.gcount()));
  return config_from_json(text, path.string());
}

std::string to_json(const ExperimentConfig& config) {
  ExperimentConfig c = config;
  Json root = Json::object();
  Binder b(Binder::Mode::write, &root, "");
  bind(b, c);
  return root.dump(2) + "\n";
}

}  // namespace graspling::experiment
