// Stage1::restore and Stage2::restore refuse a state whose counters cannot be (found by
// fuzz/fuzz_checkpoint: a Stage 2 state of 65536 rewarded trials of 0 was accepted, and a
// count of 2^63 or more wrapped to a negative number of trials done). The stages are built on
// a stub backend: restoring never makes a world.

#include <catch2/catch.hpp>

#include <cstdint>
#include <memory>
#include <string>

#include "graspling/common/binary_io.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/experiment/config.hpp"
#include "graspling/physics/registry.hpp"
#include "support/stub_backend.hpp"

using namespace graspling;
using namespace graspling::experiment;

namespace {

using graspling::test::stub_registry;

// `state` with the u64 `at` bytes before its checksum set to `value`, checksum recomputed.
std::string with_counter(std::string state, std::size_t at, std::uint64_t value) {
  const std::size_t pos = state.size() - 8 - at;
  for (int i = 0; i < 8; ++i) state[pos + i] = char((value >> (8 * i)) & 0xff);
  const std::uint64_t sum = io::fnv1a64(std::string_view(state).substr(0, state.size() - 8));
  for (int i = 0; i < 8; ++i) state[state.size() - 8 + i] = char((sum >> (8 * i)) & 0xff);
  return state;
}

}  // namespace

TEST_CASE("a stage state whose counters cannot be is refused", "[experiment]") {
  const physics::BackendRegistry registry = stub_registry();
  const ExperimentConfig config;
  Stage1 s1 = Stage1::create(config.resolved_stage1(), registry, "stub");
  Stage2 s2 = Stage2::create(config.resolved_stage2(), s1);

  const std::string st1 = s1.state_bytes();  // ..., done, rewarded, failed, checksum
  CHECK_NOTHROW(s1.restore(with_counter(st1, 24, 5), "s1"));  // 5 trials done
  CHECK(s1.trials_done() == 5);
  CHECK_THROWS_AS(s1.restore(with_counter(st1, 16, 1), "s1"), FormatError);  // 1 of 0
  CHECK_THROWS_AS(s1.restore(with_counter(st1, 8, 1), "s1"), FormatError);

  const std::string st2 = s2.state_bytes();  // ..., done, rewarded, opposition, stable, failed
  CHECK_NOTHROW(s2.restore(with_counter(st2, 40, 7), "s2"));
  CHECK(s2.trials_done() == 7);
  for (std::size_t at : {32, 24, 16, 8})
    CHECK_THROWS_AS(s2.restore(with_counter(st2, at, 65536), "s2"), FormatError);
  CHECK_THROWS_AS(s2.restore(with_counter(st2, 40, std::uint64_t(1) << 63), "s2"), FormatError);
  CHECK(s2.trials_done() == 7);  // a refused state changes nothing
}
