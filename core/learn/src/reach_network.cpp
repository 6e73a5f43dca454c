#include "graspling/learn/reach_network.hpp"

#include <bit>
#include <cmath>
#include <utility>

#include "graspling/common/binary_io.hpp"
#include "graspling/common/errors.hpp"

namespace graspling::learn {

namespace {

constexpr std::string_view kMagic = "GRSPRCH1";

MlpConfig mlp_config(const ReachNetworkConfig& c) {
  MlpConfig m;
  m.layer_sizes = {3};
  for (int h : c.hidden_layers) m.layer_sizes.push_back(h);
  m.layer_sizes.push_back(3);
  m.activations.assign(c.hidden_layers.size(), c.hidden_activation);
  m.activations.push_back(c.output_activation);
  m.init = c.init;
  return m;
}

}  // namespace

ReachNetwork::ReachNetwork(ReachNetworkConfig config, Scaling in, Scaling out, Mlp net)
    : config_(std::move(config)),
      input_scaling_(std::move(in)),
      output_scaling_(std::move(out)),
      net_(std::move(net)) {}

ReachNetwork ReachNetwork::create(const ReachNetworkConfig& config, Rng& rng) {
  schema::check(config, "ReachNetworkConfig");
  Scaling in = Scaling::create(config.input_min, config.input_max, "ReachNetworkConfig.input_max");
  Scaling out =
      Scaling::create(config.output_min, config.output_max, "ReachNetworkConfig.output_max");
  MlpConfig m = mlp_config(config);
  try {
    validate(m);
  } catch (const ConfigError& e) {
    throw ConfigError("ReachNetworkConfig.hidden_layers", e.what());
  }
  return ReachNetwork(config, std::move(in), std::move(out), Mlp::create(m, rng));
}

Eigen::VectorXd ReachNetwork::normalise_input(const Eigen::Vector3d& retina_location) const {
  return input_scaling_.to_unit(retina_location);
}

Eigen::VectorXd ReachNetwork::normalise_target(const Eigen::Vector3d& joint_angles) const {
  return output_scaling_.to_unit(joint_angles);
}

Eigen::Vector3d ReachNetwork::goal(const Eigen::Vector3d& retina_location) const {
  Eigen::VectorXd q = output_scaling_.from_unit(net_.forward(normalise_input(retina_location)));
  if (config_.clamp_goal) q = output_scaling_.clamp(q);
  return q;
}

const char* to_string(NoiseBound bound) {
  switch (bound) {
    case NoiseBound::clamp:
      return "clamp";
    case NoiseBound::reflect:
      return "reflect";
  }
  return "?";
}

namespace {
// x folded into [lo, hi] by reflection at its ends (a triangle wave of period 2 (hi - lo)).
double reflect_into(double x, double lo, double hi) {
  if (x >= lo && x <= hi) return x;  // inside: untouched, to the bit
  const double w = hi - lo;
  if (!(w > 0.0)) return lo;
  double u = std::fmod(x - lo, 2.0 * w);
  if (u < 0.0) u += 2.0 * w;
  return lo + (u <= w ? u : 2.0 * w - u);
}
}  // namespace

Eigen::Vector3d ReachNetwork::noisy_goal(const Eigen::Vector3d& retina_location, double noise_sd,
                                         Rng& rng, NoiseBound bound) const {
  if (!std::isfinite(noise_sd) || noise_sd < 0.0)
    throw ConfigError("ReachNetwork::noisy_goal.noise_sd",
                      "must be finite and >= 0 rad, got " + std::to_string(noise_sd));
  Eigen::VectorXd q = goal(retina_location);
  if (noise_sd == 0.0) return q;
  for (int i = 0; i < 3; ++i) q[i] += noise_sd * standard_normal(rng);
  if (bound == NoiseBound::reflect) {
    for (int i = 0; i < 3; ++i)
      q[i] = reflect_into(q[i], output_scaling_.min()[i], output_scaling_.max()[i]);
    return q;
  }
  return output_scaling_.clamp(q);
}

TrainReport ReachNetwork::train(const TrainingBuffer& buffer, const TrainConfig& config, Rng& rng) {
  validate(config);
  if (buffer.config().input_size != 3 || buffer.config().target_size != 3)
    throw ConfigError("TrainingBufferConfig.input_size",
                      "the reach network trains on 3 -> 3 items (retina location -> joint "
                      "angles), the buffer holds " +
                          std::to_string(buffer.config().input_size) + " -> " +
                          std::to_string(buffer.config().target_size));
  std::vector<ScaledItem> items(buffer.size());
  for (std::size_t i = 0; i < buffer.size(); ++i) {
    const TrainingItem& raw = buffer[i];
    items[i].input = input_scaling_.to_unit(raw.input);
    items[i].target = output_scaling_.to_unit(raw.target);
    items[i].reward = raw.reward;
  }
  return train_items(net_, items, config, rng);
}

std::string ReachNetwork::to_bytes() const {
  io::ByteWriter w;
  w.bytes(kMagic);
  w.u32(format_version);
  w.vector(input_scaling_.min());
  w.vector(input_scaling_.max());
  w.vector(output_scaling_.min());
  w.vector(output_scaling_.max());
  const std::string net = net_.to_bytes();
  w.u64(net.size());
  w.bytes(net);
  return w.finish();
}

void ReachNetwork::from_bytes(std::string_view bytes, const std::string& source) {
  io::ByteReader r(bytes, source);
  const std::uint32_t version = r.begin(kMagic, "graspling reach network");
  if (version != format_version)
    r.fail("unsupported reach network format version " + std::to_string(version) +
           " (this build reads " + std::to_string(format_version) + ")");
  const char* names[4] = {"input_min", "input_max", "output_min", "output_max"};
  const Eigen::VectorXd* mine[4] = {&input_scaling_.min(), &input_scaling_.max(),
                                    &output_scaling_.min(), &output_scaling_.max()};
  for (int k = 0; k < 4; ++k) {
    Eigen::VectorXd v(3);
    r.vector(v, std::string("the normalisation range ") + names[k]);
    for (int i = 0; i < 3; ++i)
      if (std::bit_cast<std::uint64_t>(v[i]) != std::bit_cast<std::uint64_t>((*mine[k])[i]))
        r.fail(std::string("normalisation mismatch: the file was saved with ") + names[k] + "[" +
               std::to_string(i) + "] = " + std::to_string(v[i]) + ", this network has " +
               std::to_string((*mine[k])[i]) + " (its weights would mean something else)");
  }
  const std::uint64_t n = r.u64("the size of the embedded network");
  const std::string_view net = r.bytes(n, "the embedded network");
  r.end();
  net_.from_bytes(net, source + " (reach network weights)");
}

void ReachNetwork::save(const std::filesystem::path& path) const {
  io::atomic_write_file(path, to_bytes());
}

void ReachNetwork::load(const std::filesystem::path& path) {
  from_bytes(io::read_whole_file(path), path.string());
}

}  // namespace graspling::learn
