// graspling's per-step path allocates nothing once warm: every heap allocation made while a
// controlled step runs (PID, pads, the engine's step, touch readout) is counted and put down
// to the engine when an engine library is on its call stack, to graspling otherwise.
//
// The count replaces malloc and its kin in this test executable (so every library's
// allocations pass through it); it only counts while a thread has armed it, so every other
// test runs as before.

// Under AddressSanitizer or ThreadSanitizer (scripts/sanitize.sh) the sanitizer owns malloc,
// so the file is empty there.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define GRASPLING_TEST_COUNTS_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define GRASPLING_TEST_COUNTS_ALLOCATIONS 0
#endif
#endif
#ifndef GRASPLING_TEST_COUNTS_ALLOCATIONS
#define GRASPLING_TEST_COUNTS_ALLOCATIONS 1
#endif

#if GRASPLING_TEST_COUNTS_ALLOCATIONS

#include <catch2/catch.hpp>

#include <dlfcn.h>
#include <execinfo.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

#include "graspling/backends.hpp"
#include "graspling/experiment/grasp_trial.hpp"
#include "graspling/experiment/stage1.hpp"
#include "graspling/experiment/trial.hpp"
#include "graspling/touch/grasp_scenario.hpp"
#include "support/backends.hpp"

namespace {

thread_local bool g_armed = false;
thread_local bool g_inside = false;  // the hook's own work (backtrace, dladdr) is not counted
thread_local long g_engine = 0, g_own = 0;
thread_local std::map<std::string, long>* g_own_sites = nullptr;

bool in_engine_library(const char* path) {
  return path && (std::strstr(path, "libBullet") || std::strstr(path, "libLinearMath") ||
                  std::strstr(path, "libode"));
}

void count_allocation() {
  if (!g_armed || g_inside) return;
  g_inside = true;
  void* frames[48];
  const int n = backtrace(frames, 48);
  bool engine = false;
  std::string site;
  for (int i = 2; i < n && !engine; ++i) {  // 0: this function, 1: malloc
    Dl_info info{};
    if (dladdr(frames[i], &info) == 0) continue;
    if (in_engine_library(info.dli_fname)) engine = true;
    if (site.empty() && info.dli_sname && std::strstr(info.dli_fname, "graspling"))
      site = info.dli_sname;
  }
  if (engine) {
    ++g_engine;
  } else {
    ++g_own;
    if (g_own_sites) ++(*g_own_sites)[site.empty() ? "?" : site];
  }
  g_inside = false;
}

}  // namespace

// glibc's own allocator, under the names it exports for this purpose.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

// Defined in the executable, these take the place of libc's for every library in the
// process: the engines' allocators (Bullet's btAlignedAlloc, ODE's dAlloc), Eigen's and
// operator new all end in them.
void* malloc(std::size_t size) {
  count_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  count_allocation();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  count_allocation();
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  count_allocation();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  count_allocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  count_allocation();
  void* p = __libc_memalign(alignment, size);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) {
  __libc_free(p);
}
}

using namespace graspling;

namespace {

struct Counts {
  long own = 0, engine = 0;
  std::map<std::string, long> sites;
};

// What `run` allocates, counted.
template <class F>
Counts counted(F&& run) {
  Counts c;
  g_own = g_engine = 0;
  g_own_sites = &c.sites;
  g_armed = true;
  run();
  g_armed = false;
  g_own_sites = nullptr;
  c.own = g_own;
  c.engine = g_engine;
  return c;
}

// A backtrace loads what it needs the first time: once before anything is counted.
void warm_backtrace() {
  void* frames[4];
  backtrace(frames, 4);
}

// `steps` controlled steps of `s`, counted.
Counts count_steps(touch::GraspScenario& s, int steps) {
  return counted([&] {
    for (int i = 0; i < steps; ++i) REQUIRE(s.step().ok());
  });
}

std::string describe(const Counts& c) {
  std::string out =
      std::to_string(c.own) + " by graspling, " + std::to_string(c.engine) + " by the engine;";
  for (const auto& [site, n] : c.sites) out += " " + site + " x" + std::to_string(n);
  return out;
}

}  // namespace

TEST_CASE("a warm controlled step allocates nothing in graspling's code", "[backend][touch]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  warm_backtrace();

  SECTION("pads asleep, the arm reaching") {
    touch::GraspScenarioConfig cfg;
    cfg.sleep.enabled = true;
    touch::GraspScenario s =
        touch::GraspScenario::create(default_registry().create(backend, {}), cfg);
    for (int i = 0; i < 50; ++i) REQUIRE(s.step().ok());  // warm: readouts sized
    const Counts c = count_steps(s, 300);
    INFO(describe(c));
    CHECK(s.pads->awake_count() == 0);
    CHECK(c.own == 0);
  }
  SECTION("pads awake, closed on the cylinder") {
    touch::GraspScenarioConfig cfg;
    cfg.sleep.enabled = false;
    touch::GraspScenario s =
        touch::GraspScenario::create(default_registry().create(backend, {}), cfg);
    REQUIRE((s.reach() && s.present() && s.close()));
    for (int i = 0; i < 50; ++i) REQUIRE(s.step().ok());
    const Counts c = count_steps(s, 300);
    INFO(describe(c));
    CHECK(s.touch->contacts().size() > 10);
    CHECK(c.own == 0);
  }
}

// A whole trial allocates to build its world; if its steps allocated too, a longer trial
// would allocate more. Two trials that differ only in how long they last must allocate the
// same.
TEST_CASE("a trial's allocations do not grow with its length", "[backend][experiment]") {
  const std::string backend = GENERATE(from_range(test::backends_under_test()));
  INFO("backend " << backend);
  warm_backtrace();
  // The experiment's hand/arm, target, sampler and trial (Stage 1's defaults).
  const experiment::Stage1Config defaults;
  auto arm = std::make_shared<const body::ArmModel>(body::ArmModel::create(defaults.arm));
  const auto sampler = scene::TargetSampler::create(arm, defaults.sampler);
  auto stream = scene::TargetStream::training(3);
  const auto targets = sampler.draw(stream, 8);

  SECTION("a reach that misses, until its timeout (the reach loop, gap and touch each step)") {
    long own[2] = {0, 0};
    std::uint64_t steps[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      experiment::TrialConfig tc = defaults.trial;
      tc.timeout = 1.0 + k;   // s: 1,000 or 2,000 steps
      tc.settle_hold = 10.0;  // s: never settles, so it ends at the timeout
      const auto setup =
          experiment::TrialSetup::create(default_registry(), backend, arm, defaults.target, {}, tc);
      const Eigen::Vector3d rest = arm->spec().rest.head<3>();  // stays far from the target
      experiment::TrialResult r;
      own[k] = counted([&] {
                 r = experiment::run_trial(setup, targets[0],
                                           [&](const Eigen::Vector3d&) { return rest; });
               }).own;
      REQUIRE(r.end == experiment::TrialEnd::timeout);
      steps[k] = r.steps;
    }
    CHECK(steps[1] >= steps[0] + 900);
    INFO("graspling's allocations: " << own[0] << " in " << steps[0] << " steps, " << own[1]
                                     << " in " << steps[1]);
    CHECK(own[1] == own[0]);
  }
  SECTION("a grasp trial with its grasp test (reflex, closing, release, lift, hold)") {
    // The first training target whose trial reaches the grasp test, from its own motor state
    // with the elbow opened (a perturbation that grasps at most grid points); the test runs
    // to the hold's end, 0.5 or 1.5 s.
    bool compared = false;
    for (const auto& where : targets) {
      long own[2] = {0, 0};
      bool tested[2] = {false, false};
      std::uint64_t steps[2] = {0, 0};
      for (int k = 0; k < 2; ++k) {
        experiment::GraspTrialConfig gc;
        gc.test.stop_when_decided = false;
        gc.test.hold_time = 0.5 + k;
        const auto setup = experiment::TrialSetup::create(default_registry(), backend, arm,
                                                          defaults.target, {}, defaults.trial);
        const Eigen::Vector3d own_state = where.motor_state.head<3>();
        experiment::GraspTrialResult r;
        own[k] = counted([&] {
                   r = experiment::run_grasp_trial(
                       setup, gc, where, [&](const Eigen::Vector3d&) { return own_state; },
                       [&](const Eigen::Vector3d&) { return Eigen::Vector3d(0, 0, 0.6); });
                 }).own;
        tested[k] = r.tested;
        steps[k] = r.reach.steps;
      }
      if (!(tested[0] && tested[1])) continue;
      CHECK(steps[1] >= steps[0] + 900);
      INFO("graspling's allocations: " << own[0] << " in " << steps[0] << " steps, " << own[1]
                                       << " in " << steps[1]);
      CHECK(own[1] == own[0]);
      compared = true;
      break;
    }
    CHECK(compared);
  }
}

#endif  // GRASPLING_TEST_COUNTS_ALLOCATIONS
