// Fuzzes the network and training-buffer file readers (what Stage 1 and Stage 2 states embed,
// and what save()/load() write and read): from_bytes of Mlp, ReachNetwork,
// PerturbationNetwork and TrainingBuffer, each of its default shape. Every input goes to all
// four (their magic numbers tell them apart), as it is and with its checksum made right
// (checksum.hpp).
//
// An accepted input must be exactly what the writer writes for the object read (to_bytes()
// gives the input back), and the object must work: a forward pass, a goal, a perturbation,
// every buffer item of the buffer's sizes, and logging one more item.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "checksum.hpp"
#include "graspling/learn/mlp.hpp"
#include "graspling/learn/perturbation_network.hpp"
#include "graspling/learn/reach_network.hpp"
#include "graspling/learn/training_buffer.hpp"
#include "harness.hpp"

namespace {

using namespace graspling::learn;
using graspling::Rng;

struct Readers {
  Rng rng{1};
  Mlp mlp = Mlp::create(MlpConfig{}, rng);
  ReachNetwork reach = ReachNetwork::create(ReachNetworkConfig{}, rng);
  PerturbationNetwork perturbation = PerturbationNetwork::create(PerturbationNetworkConfig{}, rng);
  TrainingBuffer buffer = TrainingBuffer::create(TrainingBufferConfig{});

  static const Readers& get() {
    static const Readers r;
    return r;
  }
};

template <class T>
void round_trip(const T& read, std::string_view bytes, const char* what) {
  if (read.to_bytes() != bytes)
    fuzz::finding(std::string(what) + " accepted bytes that its to_bytes() does not give back");
}

void read_all(std::string_view bytes) {
  const Readers& r = Readers::get();
  {
    Mlp m = r.mlp;
    if (fuzz::accepts([&] { m.from_bytes(bytes); })) {
      round_trip(m, bytes, "Mlp");
      fuzz::check(m.forward(Eigen::VectorXd::Zero(m.input_size())).size() == m.output_size(),
                  "a read Mlp's output has the wrong size");
    }
  }
  {
    ReachNetwork n = r.reach;
    if (fuzz::accepts([&] { n.from_bytes(bytes); })) {
      round_trip(n, bytes, "ReachNetwork");
      (void)n.goal(Eigen::Vector3d(0.0, 0.0, 0.4));
    }
  }
  {
    PerturbationNetwork n = r.perturbation;
    if (fuzz::accepts([&] { n.from_bytes(bytes); })) {
      // A file of an older format (its u32 version after the 8-byte magic) is read and
      // written back in the current one: what must hold is that the rewritten bytes read
      // back to themselves.
      const bool current =
          bytes.size() >= 12 && std::uint8_t(bytes[8]) == PerturbationNetwork::format_version;
      if (current) {
        round_trip(n, bytes, "PerturbationNetwork");
      } else {
        const std::string upgraded = n.to_bytes();
        PerturbationNetwork again = r.perturbation;
        fuzz::check(fuzz::accepts([&] { again.from_bytes(upgraded); }),
                    "PerturbationNetwork refused its own rewrite of an older file");
        round_trip(again, upgraded, "PerturbationNetwork (an older file rewritten)");
      }
      (void)n.best(Eigen::Vector3d(0.0, 0.0, 1.3));
    }
  }
  {
    TrainingBuffer b = r.buffer;
    if (fuzz::accepts([&] { b.from_bytes(bytes); })) {
      round_trip(b, bytes, "TrainingBuffer");
      fuzz::check(b.size() <= b.capacity() && b.total_logged() >= b.size(),
                  "a read buffer's counts are inconsistent");
      for (std::size_t i = 0; i < b.size(); ++i)
        fuzz::check(b[i].input.size() == b.config().input_size &&
                        b[i].target.size() == b.config().target_size,
                    "a read buffer's item has the wrong size");
      b.log(Eigen::VectorXd::Zero(b.config().input_size),
            Eigen::VectorXd::Zero(b.config().target_size), 1.0);
      fuzz::check(b.size() <= b.capacity(), "a read buffer grew past its capacity");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)Readers::get();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  read_all(bytes);
  const std::string fixed = fuzz::with_checksum(bytes);
  if (!fixed.empty() && fixed != bytes) read_all(fixed);
  return 0;
}
