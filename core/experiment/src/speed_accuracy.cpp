#include "graspling/experiment/speed_accuracy.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "graspling/body/arm_model.hpp"
#include "graspling/body/hand_arm.hpp"
#include "graspling/physics/shapes.hpp"
#include "graspling/physics/state.hpp"

namespace graspling::experiment {

using namespace physics;

namespace {

using Clock = std::chrono::steady_clock;

void check_times(double duration, double sample_interval, const char* duration_field,
                 const char* interval_field) {
  if (!(duration > 0 && std::isfinite(duration)))
    throw ConfigError(duration_field, "must be > 0 s");
  if (!(sample_interval > 0 && std::isfinite(sample_interval)))
    throw ConfigError(interval_field, "must be > 0 s");
}

/// Whole steps for `seconds` at `dt`, refused beyond 10^9 (a mistyped duration or step).
int steps_for(double seconds, double dt, const char* field) {
  physics::require_steps(seconds, dt, field);
  return std::max(1, int(std::lround(seconds / dt)));
}

/// When to sample: at the step nearest to each whole multiple of the interval, so runs at
/// different steps sample the same times to within half a step.
class Sampler {
 public:
  Sampler(double interval, double dt, const char* field) : interval_(interval), dt_(dt) {
    if (!(interval >= dt)) throw ConfigError(field, "must be at least the world's time step");
  }
  /// Whether step `i` (1-based) is the next sample's.
  bool due(int i) {
    if (i != int(std::lround(double(next_) * interval_ / dt_))) return false;
    ++next_;
    return true;
  }

 private:
  double interval_, dt_;
  long next_ = 1;
};

void begin(SimTrace& t, const World& w) {
  t.time_step = w.config().time_step;
  t.solver_iterations = w.config().solver_iterations;
}

void finish(SimTrace& t, const World& w, std::uint64_t steps0, double engine0,
            Clock::time_point t0) {
  t.wall = std::chrono::duration<double>(Clock::now() - t0).count();
  t.steps = w.step_count() - steps0;
  t.engine = w.engine_time() - engine0;
  t.simulated = double(t.steps) * t.time_step;
}

Eigen::VectorXd angles_of(const JointStates& js) {
  return Eigen::Map<const Eigen::VectorXd>(js.angle.data(), Eigen::Index(js.angle.size()));
}

/// Runs `step` for `duration` s of `w`'s steps (stopping at the first that fails), calling
/// `sample(i)` before the first step (i = 0) and at each sample's step i; times the steps.
template <class Step, class Sample>
void run_sampled(SimTrace& t, World& w, double duration, double interval,
                 const char* duration_field, const char* interval_field, Step step, Sample sample) {
  begin(t, w);
  const int n = steps_for(duration, t.time_step, duration_field);
  Sampler every(interval, t.time_step, interval_field);
  sample(0);
  const std::uint64_t steps0 = w.step_count();
  const double engine0 = w.engine_time();
  const auto t0 = Clock::now();
  for (int i = 1; i <= n; ++i) {
    const StepStatus s = step();
    if (!s.ok()) {
      t.status = s;
      break;
    }
    if (every.due(i)) sample(i);
  }
  finish(t, w, steps0, engine0, t0);
}

}  // namespace

void validate(const FreeSwingConfig& c) {
  check_times(c.duration, c.sample_interval, "FreeSwingConfig.duration",
              "FreeSwingConfig.sample_interval");
  body::ArmModel::create(c.arm).check_in_range(c.start, "FreeSwingConfig.start");
}

void validate(const ReachTraceConfig& c) {
  check_times(c.duration, c.sample_interval, "ReachTraceConfig.duration",
              "ReachTraceConfig.sample_interval");
  body::ArmModel::create(c.arm).check_in_range(c.goal, "ReachTraceConfig.goal");
}

SimTrace free_swing(const BackendRegistry& registry, const std::string& backend,
                    const WorldConfig& world_config, const FreeSwingConfig& cfg) {
  validate(cfg);
  auto world = registry.create(backend, world_config);
  World& w = *world;
  const body::ArmModel model = body::ArmModel::create(cfg.arm);
  const std::vector<Pose> poses = model.link_poses(cfg.start);
  std::vector<BodyId> ids;
  std::vector<double> mass;
  std::vector<MassProperties> props;
  for (std::size_t i = 0; i < model.links().size(); ++i) {
    const body::Link& l = model.links()[i];
    BodyDesc d;
    d.name = l.name;
    d.shape = l.shape;
    d.pose = poses[i];
    d.motion = l.parent < 0 ? MotionType::fixed : MotionType::dynamic;
    d.mass = l.parent < 0 ? 1.0 : l.mass;
    d.collision_mask = 0;  // a passive chain: no contacts, so nothing but the joints acts
    ids.push_back(w.add_body(d));
    mass.push_back(l.parent < 0 ? 0.0 : l.mass);
    props.push_back(mass_properties(l.shape));
  }
  for (int i : model.jointed_links()) {
    const body::Link& l = model.links()[std::size_t(i)];
    if (l.digit >= 0) {
      // The digits welded where they are: free, they spin and make the swing chaotic.
      FixedJointDesc f;
      f.name = l.name;
      f.parent = ids[std::size_t(l.parent)];
      f.child = ids[std::size_t(i)];
      f.frame_in_parent = poses[std::size_t(l.parent)].inverse() * poses[std::size_t(i)];
      w.add_fixed_joint(f);
      continue;
    }
    HingeDesc h;
    h.name = l.name;
    h.parent = ids[std::size_t(l.parent)];
    h.child = ids[std::size_t(i)];
    h.frame_in_parent = l.joint_in_parent;
    h.frame_in_child = l.joint_in_child;
    h.limited = false;
    w.add_hinge(h);
  }
  const Vec3 g = w.config().gravity;
  BodyStates bs;
  SimTrace t;
  auto energy = [&] {
    w.read_body_states(bs);
    double e = 0, kinetic = 0;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      if (mass[i] == 0) continue;
      const std::size_t slot = ids[i].index;
      const Pose p = bs.pose_of(slot);
      const Mat3 r = p.orientation.toRotationMatrix();
      const Vec3 omega = bs.angular_velocity_of(slot);
      const Vec3 com = p.transform_point(props[i].center_of_mass);
      const Vec3 v = bs.linear_velocity_of(slot) + omega.cross(r * props[i].center_of_mass);
      const Mat3 inertia = r * (props[i].inertia_per_mass * mass[i]) * r.transpose();
      const double k = 0.5 * mass[i] * v.squaredNorm() + 0.5 * omega.dot(inertia * omega);
      kinetic += k;
      e += k - mass[i] * g.dot(com);
    }
    t.kinetic.push_back(kinetic);
    return e;
  };
  const double dt = w.config().time_step;
  JointStates js;
  run_sampled(
      t, w, cfg.duration, cfg.sample_interval, "FreeSwingConfig.duration",
      "FreeSwingConfig.sample_interval", [&] { return w.step(); },
      [&](int step) {
        w.read_joint_states(js);
        t.times.push_back(step * dt);
        t.states.push_back(angles_of(js));
        t.energy.push_back(energy());
      });
  return t;
}

SimTrace reach_trace(const BackendRegistry& registry, const std::string& backend,
                     const WorldConfig& world_config, const ReachTraceConfig& cfg,
                     const control::ArmControllerConfig* pid) {
  validate(cfg);
  auto world = registry.create(backend, world_config);
  World& w = *world;
  const body::HandArm arm = body::HandArm::build(w, cfg.arm);
  control::ArmController controller(
      arm, pid ? *pid : control::ArmControllerConfig::for_backend(registry.info(backend)));
  controller.set_goal(cfg.goal);
  SimTrace t;
  const double dt = w.config().time_step;
  JointStates js;
  std::vector<double> torques(w.joint_slot_count(), 0.0);
  w.read_joint_states(js);
  run_sampled(
      t, w, cfg.duration, cfg.sample_interval, "ReachTraceConfig.duration",
      "ReachTraceConfig.sample_interval",
      [&] {
        controller.update(js, dt, torques);
        w.set_joint_torques(torques);
        const StepStatus s = w.step();
        w.read_joint_states(js);
        return s;
      },
      [&](int step) {
        t.times.push_back(step * dt);
        t.states.push_back(angles_of(js));
      });
  return t;
}

SimTrace grasp_trace(const BackendRegistry& registry, const std::string& backend,
                     const WorldConfig& world_config, const touch::GraspScenarioConfig& cfg) {
  touch::GraspScenario s =
      touch::GraspScenario::create(registry.create(backend, world_config), cfg);
  World& w = *s.world;
  SimTrace t;
  begin(t, w);
  auto sample = [&] {
    const BodyStates& bs = s.touch->body_states();
    const Pose palm = bs.pose_of(s.arm->palm_body().index);
    Eigen::VectorXd v(6);
    v << palm.inverse().transform_point(bs.position_of(s.target.index)), palm.position;
    t.times.push_back(w.time());
    t.states.push_back(v);
  };
  const std::uint64_t steps0 = w.step_count();
  const double engine0 = w.engine_time();
  const auto t0 = Clock::now();
  bool ok = s.reach();
  if (ok) sample();
  ok = ok && s.present();
  if (ok) sample();
  ok = ok && s.close();
  if (ok) sample();
  if (ok) {
    const touch::GraspTestResult r = s.test();
    t.status = r.status;
    t.outcome = r.status.ok() ? r.reason : "failed";
    if (r.status.ok()) sample();
  } else {
    t.outcome = "failed";
  }
  finish(t, w, steps0, engine0, t0);
  if (!ok) t.status = s.last_status;
  return t;
}

double consistency_error(const SimTrace& trace, const SimTrace& reference) {
  if (trace.states.empty() || reference.states.empty())
    throw ConfigError("consistency_error", "both traces need samples");
  double sum = 0;
  std::size_t j = 0;
  for (std::size_t i = 0; i < trace.states.size(); ++i) {
    const double ti = trace.times[i];
    while (j + 1 < reference.times.size() &&
           std::abs(reference.times[j + 1] - ti) <= std::abs(reference.times[j] - ti))
      ++j;
    if (trace.states[i].size() != reference.states[j].size())
      throw ConfigError("consistency_error", "the traces' states differ in size");
    sum += (trace.states[i] - reference.states[j]).squaredNorm();
  }
  return std::sqrt(sum / double(trace.states.size()));
}

double energy_drift(const SimTrace& trace) {
  if (trace.energy.empty()) return 0;
  const double e0 = trace.energy.front();
  double worst = 0, scale = 0;
  for (double e : trace.energy) worst = std::max(worst, std::abs(e - e0));
  for (double k : trace.kinetic) scale = std::max(scale, k);
  return scale > 0 ? worst / scale : 0.0;
}

}  // namespace graspling::experiment
