// Physics steps per second of the hand/arm on each backend through graspling (World +
// PID + batched readouts), against the same bodies and hinges stepped directly on the
// engine (raw/), so graspling's overhead is a ratio measured in one run.
//
//   ./build/cmake/benchmarks/bench_physics                 # Google Benchmark tables
//   ./build/cmake/benchmarks/bench_physics --paired-only   # just the overhead ratios

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

#include "graspling/backends.hpp"
#include "graspling/body/hand_arm.hpp"
#include "graspling/control/arm_controller.hpp"
#include "raw/raw_scene.hpp"

using namespace graspling;

namespace {

// The goal the arm reaches for while being timed: a sweep from rest that keeps every joint
// moving for the first second, then holding.
const body::MotorState kGoal = (body::MotorState() << 0.4, 0.5, 1.1, 0.3, 0.6).finished();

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
  void step() {
    controller.update(js, world->config().time_step, torques);
    world->set_joint_torques(torques);
    world->step();
    world->read_joint_states(js);
  }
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

template <class Arm>
void bm_arm(benchmark::State& state, std::string backend) {
  Arm arm(backend);
  for (auto _ : state) arm.step();
  state.SetItemsProcessed(state.iterations());
  state.counters["steps/s"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

template <class Arm>
double seconds_for(const std::string& backend, int steps) {
  Arm arm(backend);
  auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < steps; ++i) arm.step();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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
      const double tg = seconds_for<GrasplingArm>(backend, steps);
      const double tr = seconds_for<RawArm>(backend, steps);
      ratio.push_back(tg / tr);
      g_rate.push_back(steps / tg);
      r_rate.push_back(steps / tr);
    }
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v[v.size() / 2];
    };
    const double m = median(ratio);
    std::printf("| %s | %.0f | %.0f | %.3f | %+.1f%% |\n", backend.c_str(), median(g_rate),
                median(r_rate), m, (m - 1) * 100);
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool paired_only = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--paired-only") == 0)
      paired_only = true;
    else
      args.push_back(argv[i]);
  }
  if (!paired_only) {
    for (const auto& b : available_backends()) {
      benchmark::RegisterBenchmark(("hand_arm/graspling/" + b).c_str(), bm_arm<GrasplingArm>, b);
      benchmark::RegisterBenchmark(("hand_arm/raw/" + b).c_str(), bm_arm<RawArm>, b);
    }
    int n = int(args.size());
    benchmark::Initialize(&n, args.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
  }
  paired_overhead();
  return 0;
}
