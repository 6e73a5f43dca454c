#include "graspling/learn/perturbation_network.hpp"

#include <bit>
#include <cmath>
#include <utility>

#include "graspling/common/binary_io.hpp"
#include "graspling/common/errors.hpp"

namespace graspling::learn {

namespace {

constexpr std::string_view kMagic = "GRSPPRT1";
const char* const kDimension[3] = {"shoulder 1", "shoulder 2", "elbow"};

int goal_input_count(const PerturbationNetworkConfig& c) {
  return c.goal_code_size > 0 ? 3 * c.goal_code_size : 3;
}

MlpConfig subnetwork_config(const PerturbationNetworkConfig& c, int i) {
  MlpConfig m;
  m.layer_sizes = {goal_input_count(c) + i};
  for (int h : c.hidden_layers) m.layer_sizes.push_back(h);
  m.layer_sizes.push_back(c.bank_size);
  m.activations.assign(c.hidden_layers.size(), c.hidden_activation);
  m.activations.push_back(Activation::Sigmoid);
  m.init = c.init;
  return m;
}

PopulationCode make_bank(const PerturbationNetworkConfig& c, int i) {
  PopulationCodeConfig b;
  b.size = c.bank_size;
  b.min = c.perturbation_min[i];
  b.max = c.perturbation_max[i];
  b.tuning_width = c.tuning_width;
  try {
    return PopulationCode::create(b);
  } catch (const ConfigError& e) {
    // Name the perturbation network's own field, not the bank's.
    const std::string& f = e.field();
    const std::string field =
        f == "PopulationCodeConfig.size"           ? "PerturbationNetworkConfig.bank_size"
        : f == "PopulationCodeConfig.tuning_width" ? "PerturbationNetworkConfig.tuning_width"
                                                   : "PerturbationNetworkConfig.perturbation_max";
    std::string what = e.what();  // without the bank's own field name
    if (what.rfind(f + ": ", 0) == 0) what.erase(0, f.size() + 2);
    throw ConfigError(field, std::string("dimension ") + kDimension[i] + ": " + what);
  }
}

std::vector<PopulationCode> make_goal_codes(const PerturbationNetworkConfig& c) {
  std::vector<PopulationCode> codes;
  if (c.goal_code_size == 0) return codes;
  if (c.goal_code_size < 3)  // its range is the schema's
    throw ConfigError("PerturbationNetworkConfig.goal_code_size",
                      "must be 0 (a linear goal input) or 3..1000 units per dimension, got " +
                          std::to_string(c.goal_code_size));
  for (int k = 0; k < 3; ++k) {
    PopulationCodeConfig b;
    b.size = c.goal_code_size;
    b.min = c.goal_min[k];
    b.max = c.goal_max[k];
    b.tuning_width = c.goal_code_width;
    codes.push_back(PopulationCode::create(b));  // the range was validated by Scaling already
  }
  return codes;
}

}  // namespace

PerturbationNetwork::PerturbationNetwork(PerturbationNetworkConfig config, Scaling goal,
                                         std::array<PopulationCode, 3> banks,
                                         std::vector<PopulationCode> goal_codes,
                                         std::array<Mlp, 3> nets)
    : config_(std::move(config)),
      goal_scaling_(std::move(goal)),
      banks_(std::move(banks)),
      goal_codes_(std::move(goal_codes)),
      nets_(std::move(nets)) {}

PerturbationNetwork PerturbationNetwork::create(const PerturbationNetworkConfig& config, Rng& rng) {
  schema::check(config, "PerturbationNetworkConfig");
  Scaling goal =
      Scaling::create(config.goal_min, config.goal_max, "PerturbationNetworkConfig.goal_max");
  std::array<PopulationCode, 3> banks{make_bank(config, 0), make_bank(config, 1),
                                      make_bank(config, 2)};
  std::vector<PopulationCode> goal_codes = make_goal_codes(config);
  for (int i = 0; i < 3; ++i) {
    try {
      validate(subnetwork_config(config, i));
    } catch (const ConfigError& e) {
      throw ConfigError("PerturbationNetworkConfig.hidden_layers", e.what());
    }
  }
  // N1, N2, N3 draw their initial weights in that order.
  Mlp n1 = Mlp::create(subnetwork_config(config, 0), rng);
  Mlp n2 = Mlp::create(subnetwork_config(config, 1), rng);
  Mlp n3 = Mlp::create(subnetwork_config(config, 2), rng);
  return PerturbationNetwork(config, std::move(goal), std::move(banks), std::move(goal_codes),
                             {std::move(n1), std::move(n2), std::move(n3)});
}

int PerturbationNetwork::goal_inputs() const {
  return goal_input_count(config_);
}

Eigen::VectorXd PerturbationNetwork::subnetwork_input(int i, const Eigen::Vector3d& goal,
                                                      const Eigen::Vector3d& perturbation) const {
  const int g = goal_inputs();
  Eigen::VectorXd x(g + i);
  if (goal_codes_.empty()) {
    x.head(3) = goal_scaling_.to_unit(goal);
  } else {
    const int k = config_.goal_code_size;
    for (int d = 0; d < 3; ++d) x.segment(d * k, k) = goal_codes_[std::size_t(d)].encode(goal[d]);
  }
  for (int j = 0; j < i; ++j) x[g + j] = banks_[j].normalise(perturbation[j]);
  return x;
}

PerturbationSample PerturbationNetwork::run(const Eigen::Vector3d& goal, double noise_level,
                                            Rng* rng, const Eigen::Vector3d& width) const {
  PerturbationSample s;
  MlpWorkspace ws;
  for (int i = 0; i < 3; ++i) {
    s.activity[i] = nets_[i].forward(subnetwork_input(i, goal, s.perturbation), ws);
    s.noisy_activity[i] = s.activity[i];
    if (noise_level > 0.0)
      for (Eigen::Index k = 0; k < s.noisy_activity[i].size(); ++k) {
        double sd = noise_level;
        if (width[i] > 0.0) {
          const double v = banks_[std::size_t(i)].preferred(int(k)) / width[i];
          sd *= std::exp(-0.5 * v * v);
        }
        s.noisy_activity[i][k] += sd * standard_normal(*rng);
      }
    const Decoded d = banks_[i].decode(s.noisy_activity[i]);
    s.winner[i] = d.winner;
    s.perturbation[i] = d.value;
  }
  return s;
}

PerturbationSample PerturbationNetwork::sample(const Eigen::Vector3d& goal, double noise_level,
                                               Rng& rng, const Eigen::Vector3d& width) const {
  if (!std::isfinite(noise_level) || noise_level < 0.0)
    throw ConfigError("PerturbationNetwork::sample.noise_level",
                      "must be finite and >= 0, got " + std::to_string(noise_level));
  for (int i = 0; i < 3; ++i)
    if (!(width[i] >= 0.0 && std::isfinite(width[i])))
      throw ConfigError("PerturbationNetwork::sample.width",
                        "must be finite and >= 0 rad, got " + std::to_string(width[i]));
  return run(goal, noise_level, &rng, width);
}

PerturbationSample PerturbationNetwork::best(const Eigen::Vector3d& goal) const {
  return run(goal, 0.0, nullptr, Eigen::Vector3d::Zero());
}

std::array<TrainReport, 3> PerturbationNetwork::train_banks(const TrainingBuffer& buffer,
                                                            const TrainConfig& config, Rng& rng,
                                                            const ItemMaker& make) {
  validate(config);
  if (buffer.config().input_size != 3 || buffer.config().target_size != 3)
    throw ConfigError("TrainingBufferConfig.input_size",
                      "the perturbation network trains on 3 -> 3 items (goal arm state -> "
                      "applied perturbation), the buffer holds " +
                          std::to_string(buffer.config().input_size) + " -> " +
                          std::to_string(buffer.config().target_size));
  std::array<TrainReport, 3> reports;
  std::vector<ScaledItem> items(buffer.size());
  for (int i = 0; i < 3; ++i) {
    for (std::size_t k = 0; k < buffer.size(); ++k) {
      const TrainingItem& raw = buffer[k];
      const Eigen::Vector3d applied = raw.target;
      items[k].input = subnetwork_input(i, raw.input, applied);
      make(i, applied[i], raw.reward, items[k]);
    }
    reports[i] = train_items(nets_[i], items, config, rng);
  }
  return reports;
}

std::array<TrainReport, 3> PerturbationNetwork::train(const TrainingBuffer& buffer,
                                                      const TrainConfig& config, Rng& rng) {
  return train_banks(buffer, config, rng,
                     [&](int i, double applied, double reward, ScaledItem& item) {
                       item.target = banks_[i].encode(applied);
                       item.reward = reward;
                     });
}

std::array<TrainReport, 3> PerturbationNetwork::train_outcomes(const TrainingBuffer& buffer,
                                                               const TrainConfig& config,
                                                               double success_reward, Rng& rng,
                                                               double spread) {
  if (!(success_reward > 0.0) || !std::isfinite(success_reward))
    throw ConfigError("PerturbationNetwork::train_outcomes.success_reward",
                      "must be finite and > 0, got " + std::to_string(success_reward));
  if (!(spread >= 0.0 && spread <= 1.0))
    throw ConfigError("PerturbationNetwork::train_outcomes.spread",
                      "must be in [0, 1], got " + std::to_string(spread));
  const int n = config_.bank_size;
  return train_banks(buffer, config, rng,
                     [&](int i, double applied, double reward, ScaledItem& item) {
                       item.target = Eigen::VectorXd::Constant(n, reward >= success_reward);
                       item.weight = banks_[i].encode(applied);  // the chosen value's units
                       if (spread > 0.0) item.weight.array() = item.weight.array().max(spread);
                       item.reward = 1.0;
                     });
}

std::string PerturbationNetwork::to_bytes() const {
  io::ByteWriter w;
  w.bytes(kMagic);
  w.u32(format_version);
  w.vector(goal_scaling_.min());
  w.vector(goal_scaling_.max());
  w.vector(config_.perturbation_min);
  w.vector(config_.perturbation_max);
  w.u32(static_cast<std::uint32_t>(config_.bank_size));
  w.f64(config_.tuning_width);
  w.u32(static_cast<std::uint32_t>(config_.goal_code_size));
  w.f64(config_.goal_code_width);
  for (const Mlp& net : nets_) {
    const std::string b = net.to_bytes();
    w.u64(b.size());
    w.bytes(b);
  }
  return w.finish();
}

void PerturbationNetwork::from_bytes(std::string_view bytes, const std::string& source) {
  io::ByteReader r(bytes, source);
  const std::uint32_t version = r.begin(kMagic, "graspling perturbation network");
  if (version != 1 && version != format_version)
    r.fail("unsupported perturbation network format version " + std::to_string(version) +
           " (this build reads 1 and " + std::to_string(format_version) + ")");
  const char* names[4] = {"goal_min", "goal_max", "perturbation_min", "perturbation_max"};
  const Eigen::VectorXd mine[4] = {goal_scaling_.min(), goal_scaling_.max(),
                                   config_.perturbation_min, config_.perturbation_max};
  const auto same = [](double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
  };
  for (int k = 0; k < 4; ++k) {
    Eigen::VectorXd v(3);
    r.vector(v, std::string("the range ") + names[k]);
    for (int i = 0; i < 3; ++i)
      if (!same(v[i], mine[k][i]))
        r.fail(std::string("range mismatch: the file was saved with ") + names[k] + "[" +
               std::to_string(i) + "] = " + std::to_string(v[i]) + ", this network has " +
               std::to_string(mine[k][i]) + " (its weights would mean something else)");
  }
  const std::uint32_t bank_size = r.u32("the bank size");
  if (bank_size != static_cast<std::uint32_t>(config_.bank_size))
    r.fail("network shape mismatch: the file has banks of " + std::to_string(bank_size) +
           " units, this network has " + std::to_string(config_.bank_size));
  const double width = r.f64("the tuning width");
  if (!same(width, config_.tuning_width))
    r.fail("tuning width mismatch: the file was saved with " + std::to_string(width) +
           " spacings, this network has " + std::to_string(config_.tuning_width));
  // Version 1 predates the goal code: its networks saw the goal linearly.
  const std::uint32_t code_size = version == 1 ? 0 : r.u32("the goal code size");
  const double code_width = version == 1 ? config_.goal_code_width : r.f64("the goal code width");
  if (code_size != static_cast<std::uint32_t>(config_.goal_code_size))
    r.fail("goal input mismatch: the file was saved with goal_code_size " +
           std::to_string(code_size) + ", this network has " +
           std::to_string(config_.goal_code_size));
  if (!same(code_width, config_.goal_code_width))
    r.fail("goal code width mismatch: the file was saved with " + std::to_string(code_width) +
           " spacings, this network has " + std::to_string(config_.goal_code_width));
  std::array<std::string_view, 3> blobs;
  for (int i = 0; i < 3; ++i) {
    const std::string which = "subnetwork N" + std::to_string(i + 1);
    const std::uint64_t n = r.u64("the size of " + which);
    blobs[i] = r.bytes(n, which);
  }
  r.end();
  // Load into copies so a failure in N3 leaves N1 and N2 as they were.
  std::array<Mlp, 3> loaded = nets_;
  for (int i = 0; i < 3; ++i)
    loaded[i].from_bytes(blobs[i], source + " (subnetwork N" + std::to_string(i + 1) + ")");
  nets_ = std::move(loaded);
}

void PerturbationNetwork::save(const std::filesystem::path& path) const {
  io::atomic_write_file(path, to_bytes());
}

void PerturbationNetwork::load(const std::filesystem::path& path) {
  from_bytes(io::read_whole_file(path), path.string());
}

}  // namespace graspling::learn
