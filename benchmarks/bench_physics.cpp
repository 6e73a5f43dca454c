// Physics steps per second of the hand/arm on each backend through graspling (World +
// PID + batched readouts), against the same bodies and hinges stepped directly on the
// engine (raw/), so graspling's overhead is a ratio measured in one run: the hand/arm
// without pads, and with live finger pads (the pad lattices' cubes and springs, captured
// from FingerPads::build by a RecordingWorld) in free air and closing on a held cylinder.
//
//   ./build/cmake/benchmarks/bench_physics                 # Google Benchmark tables, then both
//   ./build/cmake/benchmarks/bench_physics --paired-only   # the overhead without pads only
//   ./build/cmake/benchmarks/bench_physics --paired-pads   # with live pads only: the
//                                                          # faithfulness check, then the ratios
//   ./build/cmake/benchmarks/bench_physics --check-pads    # the faithfulness check alone

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "graspling/backends.hpp"
#include "graspling/body/finger_pads.hpp"
#include "graspling/body/hand_arm.hpp"
#include "graspling/control/arm_controller.hpp"
#include "graspling/experiment/trial.hpp"
#include "graspling/touch/grasp_scenario.hpp"
#include "raw/raw_scene.hpp"
#include "raw/recording_world.hpp"

using namespace graspling;

namespace {

// The goal the arm reaches for while being timed: a sweep from rest that keeps every joint
// moving for the first second, then holding.
const body::MotorState kGoal = (body::MotorState() << 0.4, 0.5, 1.1, 0.3, 0.6).finished();

// One step as the experiment's trials take it: the PID on the last readout, torques, step,
// readout.
void pid_step(physics::World& world, control::ArmController& controller, physics::JointStates& js,
              std::vector<double>& torques) {
  controller.update(js, world.config().time_step, torques);
  world.set_joint_torques(torques);
  world.step();
  world.read_joint_states(js);
}

/// The hand/arm through graspling: one step = PID update + set torques + step + readout.
struct GrasplingArm {
  std::unique_ptr<physics::World> world;
  body::HandArm arm;
  control::ArmController controller;
  physics::JointStates js;
  std::vector<double> torques;

  explicit GrasplingArm(const std::string& backend)
      : world(default_registry().create(backend, {})),
        arm(body::HandArm::build(*world)),
        controller(arm) {
    controller.set_goal(kGoal);
    torques.assign(world->joint_slot_count(), 0.0);
    world->read_joint_states(js);
  }
  void step() { pid_step(*world, controller, js, torques); }
};

/// The same bodies and hinges built straight on the engine, with the same PID law inline.
struct RawArm {
  std::unique_ptr<bench::RawScene> scene;
  std::vector<double> angles, rates, goals, integral, torques;
  std::vector<control::PidGains> gains;
  double dt;

  explicit RawArm(const std::string& backend) {
    auto model = body::ArmModel::create(body::ArmSpec{});
    bench::RawSceneDesc desc;
    dt = desc.config.time_step;
    const auto poses = model.link_poses(model.spec().rest);
    for (std::size_t i = 0; i < model.links().size(); ++i) {
      const body::Link& l = model.links()[i];
      bench::RawBody b;
      b.desc.shape = l.shape;
      b.desc.pose = poses[i];
      b.desc.friction = model.spec().friction;
      b.desc.motion = l.parent < 0 ? physics::MotionType::fixed : physics::MotionType::dynamic;
      b.desc.collision_mask = 0;  // the arm has no self-collision (as in HandArm)
      b.mass = l.parent < 0 ? 0.0 : l.mass;
      b.inertia = physics::mass_properties(l.shape).inertia_per_mass * b.mass;
      desc.bodies.push_back(b);
    }
    control::ArmControllerConfig cfg;
    for (int i : model.jointed_links()) {
      const body::Link& l = model.links()[i];
      physics::HingeDesc h;
      h.parent = {std::uint32_t(l.parent), 0};
      h.child = {std::uint32_t(i), 0};
      h.frame_in_parent = l.joint_in_parent;
      h.frame_in_child = l.joint_in_child;
      h.limited = true;
      h.lower = l.limits.lower;
      h.upper = l.limits.upper;
      desc.hinges.push_back(h);
      control::PidGains g = cfg.gains[l.dof];
      g.max_output = std::min(g.max_output, model.spec().max_torque[l.dof]);
      gains.push_back(g);
    }
    goals = model.joint_angles(kGoal);
    integral.assign(goals.size(), 0.0);
    torques.assign(goals.size(), 0.0);
    scene = bench::make_raw_scene(backend, desc);
    scene->read(angles, rates);
  }
  void step() {
    for (std::size_t j = 0; j < goals.size(); ++j)
      torques[j] = control::pid_update(gains[j], integral[j], goals[j] - angles[j], rates[j], dt);
    scene->step(torques);
    scene->read(angles, rates);
  }
};

template <class Arm, class... Args>
void bm_arm(benchmark::State& state, Args... args) {
  Arm arm(args...);
  for (auto _ : state) arm.step();
  state.SetItemsProcessed(state.iterations());
  state.counters["steps/s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

/// Wall seconds and this thread's CPU seconds for `steps` steps of an Arm built from `args`
/// (the build is not timed). CPU time is not charged while another process has the core, so
/// on a shared machine it is the steadier measure of the work a step takes.
struct Timing {
  double wall = 0, cpu = 0;
};
double thread_cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
template <class Arm, class... Args>
Timing time_steps(int steps, const Args&... args) {
  Arm arm(args...);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_seconds();
  for (int i = 0; i < steps; ++i) arm.step();
  return {std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
          thread_cpu_seconds() - c0};
}
template <class Arm, class... Args>
double seconds_for(int steps, const Args&... args) {
  return time_steps<Arm>(steps, args...).wall;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// Alternating rounds of the two, so drift in machine load hits both; median ratio.
void paired_overhead() {
  const int steps = 3000, rounds = 7;
  std::printf(
      "\nhand/arm steps per second, graspling vs the raw engine, %d alternating rounds "
      "of %d steps (1 ms step, PID on every hinge):\n",
      rounds, steps);
  std::printf("| backend | graspling steps/s | raw steps/s | graspling / raw time | overhead |\n");
  std::printf("|---|---|---|---|---|\n");
  for (const auto& backend : available_backends()) {
    std::vector<double> ratio, g_rate, r_rate;
    for (int k = 0; k < rounds; ++k) {
      const double tg = seconds_for<GrasplingArm>(steps, backend);
      const double tr = seconds_for<RawArm>(steps, backend);
      ratio.push_back(tg / tr);
      g_rate.push_back(steps / tg);
      r_rate.push_back(steps / tr);
    }
    const double m = median(ratio);
    std::printf("| %s | %.0f | %.0f | %.3f | %+.1f%% |\n", backend.c_str(), median(g_rate),
                median(r_rate), m, (m - 1) * 100);
  }
}

// --- the hand/arm with live pads --------------------------------------------------------

/// What the padded hand does while timed. Both start still and drive every hinge by PID.
enum class PadWorkload {
  /// From the rest pose to kGoal: every joint moving for the first second, the pads riding
  /// along in free air (nothing for them to touch: they collide with nothing of the hand).
  free_air,
  /// The shared grasp scenario's hand at its approach pose with the cylinder held (kinematic)
  /// in the open hand, closing (goal closure 1): the thumb's pad touches the cylinder from
  /// 28 ms on, all three pads (16 cube-cylinder pairs, 2 points each) by 0.1 s.
  grasp,
};
const char* name(PadWorkload w) {
  return w == PadWorkload::free_air ? "free air" : "closing on cylinder";
}

/// The experiment's world on a backend: TrialConfig's (1 ms step) with the backend's solver
/// iterations (experiment::default_solver_iterations: Bullet 30, ODE 20).
physics::WorldConfig experiment_world(const std::string& backend) {
  physics::WorldConfig w = experiment::TrialConfig::default_world();
  w.solver_iterations = experiment::default_solver_iterations(default_registry(), backend);
  return w;
}

/// The start pose and PID goal of a workload.
body::MotorState pad_start(PadWorkload w) {
  return w == PadWorkload::free_air ? body::ArmSpec{}.rest : touch::GraspScenarioConfig{}.approach;
}
body::MotorState pad_goal(PadWorkload w) {
  if (w == PadWorkload::free_air) return kGoal;
  body::MotorState g = touch::GraspScenarioConfig{}.approach;
  g[int(body::Dof::closure)] = 1.0;
  return g;
}

/// The padded hand as graspling's builders make it, in any world (a backend's, or a
/// RecordingWorld for the raw scene): HandArm, FingerPads with the default PadSpec and
/// sleeping off (every pad live), and for the grasp the scenario's cylinder held kinematic
/// where GraspScenario presents it.
struct PaddedHand {
  body::HandArm arm;
  body::FingerPads pads;

  PaddedHand(physics::World& world, PadWorkload w)
      : arm(body::HandArm::build(world,
                                 std::make_shared<const body::ArmModel>(body::ArmModel::create({})),
                                 pad_start(w))),
        pads(body::FingerPads::build(world, arm, body::PadSpec{}, live_pads())) {
    if (w != PadWorkload::grasp) return;
    const touch::GraspScenarioConfig g;
    const physics::Pose palm = arm.model().link_poses(pad_start(w))[arm.model().palm()];
    physics::BodyDesc d;
    d.name = "cylinder";
    d.shape = physics::Cylinder{g.radius, g.length};
    d.motion = physics::MotionType::kinematic;
    d.friction = g.friction;
    d.pose = palm *
             physics::Pose{g.centre_in_palm, physics::axis_angle(physics::Vec3::UnitZ(), M_PI / 2)};
    world.add_body(d);
  }
  static body::PadSleepConfig live_pads() {
    body::PadSleepConfig c;
    c.enabled = false;
    return c;
  }
};

/// The padded hand through graspling, on the experiment's world and PID gains: one step =
/// PID update + set torques + step + joint readout, as the no-pad GrasplingArm.
struct GrasplingPads {
  std::unique_ptr<physics::World> world;
  PaddedHand hand;
  control::ArmController controller;
  physics::JointStates js;
  std::vector<double> torques;

  GrasplingPads(const std::string& backend, PadWorkload w)
      : world(default_registry().create(backend, experiment_world(backend))),
        hand(*world, w),
        controller(hand.arm,
                   control::ArmControllerConfig::for_backend(default_registry().info(backend))) {
    controller.set_goal(pad_goal(w));
    torques.assign(world->joint_slot_count(), 0.0);
    world->read_joint_states(js);
  }
  void step() { pid_step(*world, controller, js, torques); }
};

/// The same scene recorded from the same builders and built straight on the engine, with
/// ArmController's law inline (the backend's gains, torque limits, anti-windup at the arm's
/// stops). Hinges come in joint-slot order, which is the arm's joint order.
struct RawPads {
  bench::RawSceneDesc desc;
  std::unique_ptr<bench::RawScene> scene;
  std::vector<double> angles, rates, goals, integral, torques;
  std::vector<control::PidGains> gains;
  std::vector<body::Range> limits;
  std::vector<char> arm_joint;  // not a digit joint: anti-windup at the stops
  double dt;

  /// `match_backend`: RawSceneDesc::match_backend (the faithfulness check only).
  RawPads(const std::string& backend, PadWorkload w, bool match_backend = false) {
    const physics::WorldConfig cfg = experiment_world(backend);
    bench::RecordingWorld rec(default_registry().create(backend, cfg));
    const PaddedHand hand(rec, w);
    desc = rec.scene();
    dt = cfg.time_step;
    const body::ArmModel& model = hand.arm.model();
    const control::ArmControllerConfig pid =
        control::ArmControllerConfig::for_backend(default_registry().info(backend));
    for (std::size_t j = 0; j < model.jointed_links().size(); ++j) {
      if (hand.arm.joints()[j].index != j) throw std::logic_error("arm joints not in slot order");
      const body::Link& l = model.links()[model.jointed_links()[j]];
      control::PidGains g = pid.gains[l.dof];
      g.max_output = std::min(g.max_output, model.spec().max_torque[l.dof]);
      gains.push_back(g);
      limits.push_back(l.limits);
      arm_joint.push_back(l.dof != int(body::Dof::closure));
    }
    goals = model.joint_angles(pad_goal(w));
    integral.assign(goals.size(), 0.0);
    torques.assign(desc.hinges.size(), 0.0);
    desc.match_backend = match_backend;
    scene = bench::make_raw_scene(backend, desc);
    scene->read(angles, rates);
  }
  void step() {
    constexpr double kAtStop = 0.01;  // rad, as ArmController
    for (std::size_t j = 0; j < goals.size(); ++j) {
      const double err = goals[j] - angles[j];
      const bool at_lower = arm_joint[j] && angles[j] <= limits[j].lower + kAtStop;
      const bool at_upper = arm_joint[j] && angles[j] >= limits[j].upper - kAtStop;
      if (at_lower) integral[j] = std::max(integral[j], 0.0);
      if (at_upper) integral[j] = std::min(integral[j], 0.0);
      const bool hold = (at_lower && err < 0) || (at_upper && err > 0);
      torques[j] = control::pid_update(gains[j], integral[j], err, rates[j], dt, !hold);
    }
    scene->step(torques);
    scene->read(angles, rates);
  }
};

/// The contract's hinge angle (the child frame's twist about the parent frame's z) from body
/// poses, so both sides are compared on one definition (ODE's own hinge angle differs).
double twist_angle(const physics::HingeDesc& h, const std::vector<physics::Pose>& poses) {
  const physics::Quat qp = poses[h.parent.index].orientation * h.frame_in_parent.orientation;
  const physics::Quat qc = poses[h.child.index].orientation * h.frame_in_child.orientation;
  const physics::Quat rel = qp.conjugate() * qc;
  return std::remainder(2.0 * std::atan2(rel.z(), rel.w()), 2 * M_PI);
}

/// The largest gaps between graspling's world and a raw scene now: in hinge angle (rad, on
/// the contract's definition) and in body position (m, every link and pad cube).
std::pair<double, double> state_gap(const GrasplingPads& g, const RawPads& r) {
  physics::BodyStates bs;
  std::vector<physics::Pose> poses;
  g.world->read_body_states(bs);
  r.scene->read_poses(poses);
  double angle = 0, position = 0;
  for (std::size_t j = 0; j < r.desc.hinges.size(); ++j)
    angle = std::max(angle, std::abs(g.js.angle[j] - twist_angle(r.desc.hinges[j], poses)));
  for (std::size_t i = 0; i < poses.size(); ++i)
    position = std::max(position, (bs.position_of(i) - poses[i].position).norm());
  return {angle, position};
}

/// Faithfulness of the raw padded scene. Open loop: graspling steps under its PID, the raw
/// scene gets the very torques graspling applied, step by step, from the same start; the
/// largest gaps up to each checkpoint. Closed loop: each under its own PID (the raw scene's
/// reading its own angles), the gap after the last checkpoint. On ODE also with the raw
/// scene doing the backend's own per-step extras (RawSceneDesc::match_backend): what is left
/// of the gap without them is the whole difference between the two scenes. Returns false
/// when a scene that should match graspling's bit for bit (Bullet's, ODE's with the extras)
/// drifts from it by more than kFaithful in the open loop.
constexpr double kFaithful = 1e-12;  // rad and m: rounding of two ways to read the same state

bool check_pads() {
  bool faithful = true;
  const int checkpoints[] = {10, 100, 300, 1000};
  const int last = checkpoints[std::size(checkpoints) - 1];
  {
    RawPads r(available_backends().front(), PadWorkload::grasp);
    std::printf(
        "\nthe padded scene: %zu bodies (arm links, pad cubes and the grasp's kinematic "
        "cylinder), %zu hinges, %zu springs\n",
        r.desc.bodies.size(), r.desc.hinges.size(), r.desc.springs.size());
  }
  std::printf(
      "raw padded scene vs graspling from the same start: the largest gap (hinge angle rad / "
      "body position m) up to each step with graspling's torques replayed on the raw scene, "
      "and after %d steps with each under its own PID:\n",
      last);
  std::printf("| backend | scene | raw scene |");
  for (int c : checkpoints) std::printf(" %d steps |", c);
  std::printf(" closed loop |\n|---|---|---|");
  for (std::size_t c = 0; c <= std::size(checkpoints); ++c) std::printf("---|");
  std::printf("\n");
  for (const auto& backend : available_backends())
    for (PadWorkload w : {PadWorkload::free_air, PadWorkload::grasp})
      for (bool match : {false, true}) {
        if (match && backend != "ode") continue;  // nothing to match on other engines
        std::printf("| %s | %s | %s |", backend.c_str(), name(w),
                    match ? "+ backend's stops, friction directions" : "plain (timed)");
        GrasplingPads g(backend, w);
        RawPads r(backend, w, match);
        double angle_gap = 0, position_gap = 0;
        for (int n = 1, k = 0; k < int(std::size(checkpoints)); ++n) {
          g.step();
          r.scene->step(g.torques);
          const auto [a, p] = state_gap(g, r);
          angle_gap = std::max(angle_gap, a);
          position_gap = std::max(position_gap, p);
          if (n == checkpoints[k]) {
            std::printf(" %.1e / %.1e |", angle_gap, position_gap);
            ++k;
          }
        }
        GrasplingPads gc(backend, w);
        RawPads rc(backend, w, match);
        for (int n = 0; n < last; ++n) {
          gc.step();
          rc.step();
        }
        const auto [a, p] = state_gap(gc, rc);
        std::printf(" %.1e / %.1e |\n", a, p);
        if ((match || backend != "ode") && !(angle_gap <= kFaithful && position_gap <= kFaithful)) {
          std::printf("NOT FAITHFUL: the %s raw scene (%s) parts from graspling's\n",
                      backend.c_str(), name(w));
          faithful = false;
        }
      }
  return faithful;
}

/// Alternating rounds of graspling and raw with live pads, as paired_overhead; median ratio,
/// of CPU time (and of wall time, for comparison with the table without pads).
void paired_pads_overhead() {
  const int steps = 1000, rounds = 11;
  std::printf(
      "\nhand/arm with live pads, steps per CPU second, graspling vs the raw engine, %d "
      "alternating rounds of %d steps (the experiment's world: 1 ms step, Bullet 30 / ODE 20 "
      "solver iterations; its PID gains on every hinge):\n",
      rounds, steps);
  std::printf(
      "| backend | scene | graspling steps/s | raw steps/s | graspling / raw time | overhead | "
      "overhead, wall clock |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const auto& backend : available_backends())
    for (PadWorkload w : {PadWorkload::free_air, PadWorkload::grasp}) {
      std::vector<double> ratio, wall_ratio, g_rate, r_rate;
      for (int k = 0; k < rounds; ++k) {
        const Timing tg = time_steps<GrasplingPads>(steps, backend, w);
        const Timing tr = time_steps<RawPads>(steps, backend, w);
        ratio.push_back(tg.cpu / tr.cpu);
        wall_ratio.push_back(tg.wall / tr.wall);
        g_rate.push_back(steps / tg.cpu);
        r_rate.push_back(steps / tr.cpu);
      }
      const double m = median(ratio);
      std::printf("| %s | %s | %.0f | %.0f | %.3f | %+.1f%% | %+.1f%% |\n", backend.c_str(),
                  name(w), median(g_rate), median(r_rate), m, (m - 1) * 100,
                  (median(wall_ratio) - 1) * 100);
    }
}

}  // namespace

int main(int argc, char** argv) {
  bool paired_only = false, paired_pads = false, check_only = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--paired-only") == 0)
      paired_only = true;
    else if (std::strcmp(argv[i], "--paired-pads") == 0)
      paired_pads = true;
    else if (std::strcmp(argv[i], "--check-pads") == 0)
      check_only = true;
    else
      args.push_back(argv[i]);
  }
  // --check-pads: the faithfulness check alone, exit code 1 if a scene that should match
  // does not (a ctest entry).
  if (check_only) return check_pads() ? 0 : 1;
  if (!paired_only && !paired_pads) {
    for (const auto& b : available_backends()) {
      benchmark::RegisterBenchmark(("hand_arm/graspling/" + b).c_str(),
                                   bm_arm<GrasplingArm, std::string>, b);
      benchmark::RegisterBenchmark(("hand_arm/raw/" + b).c_str(), bm_arm<RawArm, std::string>, b);
      for (PadWorkload w : {PadWorkload::free_air, PadWorkload::grasp}) {
        const std::string tail = b + (w == PadWorkload::free_air ? "/free_air" : "/grasp");
        benchmark::RegisterBenchmark(("hand_arm_pads/graspling/" + tail).c_str(),
                                     bm_arm<GrasplingPads, std::string, PadWorkload>, b, w);
        benchmark::RegisterBenchmark(("hand_arm_pads/raw/" + tail).c_str(),
                                     bm_arm<RawPads, std::string, PadWorkload>, b, w);
      }
    }
    int n = int(args.size());
    benchmark::Initialize(&n, args.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
  }
  // --paired-only prints the no-pad table, --paired-pads the padded check and table; both
  // flags print both (what `graspling bench` quotes), neither adds the Google Benchmark runs.
  const bool all = !paired_only && !paired_pads;
  if (all || paired_only) paired_overhead();
  if (all || paired_pads) {
    if (!check_pads()) return 1;
    paired_pads_overhead();
  }
  return 0;
}
