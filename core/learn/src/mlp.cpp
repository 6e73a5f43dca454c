#include "graspling/learn/mlp.hpp"

#include <cassert>
#include <cmath>
#include <cstring>
#include <sstream>

#include "graspling/common/binary_io.hpp"
#include "graspling/common/errors.hpp"

namespace graspling::learn {

namespace {

constexpr std::string_view kMagic = "GRSPMLP1";
// Large enough for any network this library builds; a bound keeps a bad config from allocating
// absurd amounts.
constexpr int kMaxLayerSize = 1 << 20;

}  // namespace

void validate(const MlpConfig& config) {
  const auto& sizes = config.layer_sizes;
  if (sizes.size() < 2)
    throw ConfigError("MlpConfig.layer_sizes", "needs at least an input and an output layer, got " +
                                                   std::to_string(sizes.size()) + " layer(s)");
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    if (sizes[i] < 1 || sizes[i] > kMaxLayerSize)
      throw ConfigError("MlpConfig.layer_sizes", "layer " + std::to_string(i) + " has " +
                                                     std::to_string(sizes[i]) +
                                                     " units; every layer needs between 1 and " +
                                                     std::to_string(kMaxLayerSize));
  }
  if (config.activations.size() != sizes.size() - 1)
    throw ConfigError("MlpConfig.activations", "needs one activation per non-input layer (" +
                                                   std::to_string(sizes.size() - 1) + "), got " +
                                                   std::to_string(config.activations.size()));
  for (Activation a : config.activations)
    if (!is_activation_code(static_cast<unsigned>(a)))
      throw ConfigError("MlpConfig.activations", "holds an unknown activation code");
  if (config.init != WeightInit::GlorotUniform && config.init != WeightInit::HeUniform)
    throw ConfigError("MlpConfig.init", "unknown weight initialisation scheme");
}

Eigen::VectorXd MlpGradient::flat() const {
  Eigen::Index n = 0;
  for (std::size_t l = 0; l < weights.size(); ++l) n += weights[l].size() + biases[l].size();
  Eigen::VectorXd out(n);
  Eigen::Index k = 0;
  for (std::size_t l = 0; l < weights.size(); ++l) {
    out.segment(k, weights[l].size()) = weights[l].reshaped();
    k += weights[l].size();
    out.segment(k, biases[l].size()) = biases[l];
    k += biases[l].size();
  }
  return out;
}

Mlp Mlp::create(const MlpConfig& config, Rng& rng) {
  validate(config);
  Mlp net;
  net.config_ = config;
  const auto& sizes = config.layer_sizes;
  const std::size_t layers = sizes.size() - 1;
  net.weights_.resize(layers);
  net.biases_.resize(layers);
  for (std::size_t l = 0; l < layers; ++l) {
    const int fan_in = sizes[l];
    const int fan_out = sizes[l + 1];
    const double limit = config.init == WeightInit::HeUniform
                             ? std::sqrt(6.0 / fan_in)
                             : std::sqrt(6.0 / static_cast<double>(fan_in + fan_out));
    Eigen::MatrixXd& w = net.weights_[l];
    w.resize(fan_out, fan_in);
    // Column-major fill order, fixed so the draw sequence is part of the format's meaning.
    for (Eigen::Index i = 0; i < w.size(); ++i) w.data()[i] = uniform(rng, -limit, limit);
    net.biases_[l] = Eigen::VectorXd::Zero(fan_out);
  }
  return net;
}

std::size_t Mlp::parameter_count() const {
  std::size_t n = 0;
  for (std::size_t l = 0; l < weights_.size(); ++l)
    n += static_cast<std::size_t>(weights_[l].size() + biases_[l].size());
  return n;
}

Eigen::VectorXd Mlp::forward(const Eigen::VectorXd& input) const {
  MlpWorkspace ws;
  return forward(input, ws);
}

const Eigen::VectorXd& Mlp::forward(const Eigen::VectorXd& input, MlpWorkspace& ws) const {
  assert(input.size() == input_size());
  const std::size_t layers = weights_.size();
  ws.net.resize(layers);
  ws.activation.resize(layers + 1);
  ws.activation[0] = input;
  for (std::size_t l = 0; l < layers; ++l) {
    ws.net[l].noalias() = weights_[l] * ws.activation[l];
    ws.net[l] += biases_[l];
    activate(config_.activations[l], ws.net[l], ws.activation[l + 1]);
  }
  return ws.activation[layers];
}

double Mlp::loss(const Eigen::VectorXd& input, const Eigen::VectorXd& target) const {
  assert(target.size() == output_size());
  return 0.5 * (forward(input) - target).squaredNorm();
}

double Mlp::gradient(const Eigen::VectorXd& input, const Eigen::VectorXd& target, MlpWorkspace& ws,
                     MlpGradient& out) const {
  return backward(input, target, nullptr, ws, out);
}

double Mlp::gradient(const Eigen::VectorXd& input, const Eigen::VectorXd& target,
                     const Eigen::VectorXd& weight, MlpWorkspace& ws, MlpGradient& out) const {
  return backward(input, target, &weight, ws, out);
}

double Mlp::backward(const Eigen::VectorXd& input, const Eigen::VectorXd& target,
                     const Eigen::VectorXd* weight, MlpWorkspace& ws, MlpGradient& out) const {
  assert(target.size() == output_size());
  assert(!weight || weight->size() == output_size());
  const std::size_t layers = weights_.size();
  const Eigen::VectorXd& y = forward(input, ws);
  ws.delta.resize(layers);
  out.weights.resize(layers);
  out.biases.resize(layers);
  // Output layer: dL/dz = (y - t) * f'(z).
  Eigen::VectorXd& top = ws.delta[layers - 1];
  top = y - target;
  double loss = 0;
  if (weight) {
    loss = 0.5 * (top.array().square() * weight->array()).sum();
    top.array() *= weight->array();
  } else {
    loss = 0.5 * top.squaredNorm();
  }
  for (std::size_t l = layers; l-- > 0;) {
    activation_derivative(config_.activations[l], ws.net[l], ws.activation[l + 1], ws.derivative);
    ws.delta[l].array() *= ws.derivative.array();
    out.weights[l].noalias() = ws.delta[l] * ws.activation[l].transpose();
    out.biases[l] = ws.delta[l];
    if (l > 0) ws.delta[l - 1].noalias() = weights_[l].transpose() * ws.delta[l];
  }
  return loss;
}

double Mlp::train_item(const Eigen::VectorXd& input, const Eigen::VectorXd& target,
                       double step_size, MlpWorkspace& ws, MlpGradient& scratch,
                       MlpGradient* applied, const Eigen::VectorXd* weight) {
  if (step_size == 0.0) {
    // Nothing to learn: no gradient, and the weights stay bit-for-bit as they are.
    if (applied) {
      applied->weights.resize(weights_.size());
      applied->biases.resize(biases_.size());
      for (std::size_t k = 0; k < weights_.size(); ++k) {
        applied->weights[k].setZero(weights_[k].rows(), weights_[k].cols());
        applied->biases[k].setZero(biases_[k].size());
      }
    }
    const Eigen::VectorXd& y = forward(input, ws);
    if (weight) return 0.5 * ((y - target).array().square() * weight->array()).sum();
    return 0.5 * (y - target).squaredNorm();
  }
  const double l = backward(input, target, weight, ws, scratch);
  const double scale = -step_size;
  // step = scale * gradient, then parameters += step: the step is computed once, so doubling
  // step_size doubles it exactly (a multiplication by 2 is exact in binary floating point).
  for (std::size_t k = 0; k < weights_.size(); ++k) {
    scratch.weights[k] *= scale;
    scratch.biases[k] *= scale;
    weights_[k] += scratch.weights[k];
    biases_[k] += scratch.biases[k];
  }
  if (applied) *applied = scratch;
  return l;
}

void Mlp::add_scaled(const MlpGradient& step, double scale) {
  assert(step.weights.size() == weights_.size());
  for (std::size_t k = 0; k < weights_.size(); ++k) {
    weights_[k] += scale * step.weights[k];
    biases_[k] += scale * step.biases[k];
  }
}

Eigen::VectorXd Mlp::parameters() const {
  Eigen::VectorXd out(static_cast<Eigen::Index>(parameter_count()));
  Eigen::Index k = 0;
  for (std::size_t l = 0; l < weights_.size(); ++l) {
    out.segment(k, weights_[l].size()) = weights_[l].reshaped();
    k += weights_[l].size();
    out.segment(k, biases_[l].size()) = biases_[l];
    k += biases_[l].size();
  }
  return out;
}

void Mlp::set_parameters(const Eigen::VectorXd& values) {
  if (values.size() != static_cast<Eigen::Index>(parameter_count()))
    throw graspling::Error("Mlp::set_parameters: expected " + std::to_string(parameter_count()) +
                           " values, got " + std::to_string(values.size()));
  Eigen::Index k = 0;
  for (std::size_t l = 0; l < weights_.size(); ++l) {
    weights_[l].reshaped() = values.segment(k, weights_[l].size());
    k += weights_[l].size();
    biases_[l] = values.segment(k, biases_[l].size());
    k += biases_[l].size();
  }
}

std::string Mlp::to_bytes() const {
  io::ByteWriter w;
  w.bytes(kMagic);
  w.u32(format_version);
  w.u32(static_cast<std::uint32_t>(config_.layer_sizes.size()));
  for (int s : config_.layer_sizes) w.u32(static_cast<std::uint32_t>(s));
  for (Activation a : config_.activations) w.u8(static_cast<std::uint8_t>(a));
  for (std::size_t l = 0; l < weights_.size(); ++l) {
    w.matrix(weights_[l]);
    w.vector(biases_[l]);
  }
  return w.finish();
}

namespace {

std::string shape_text(const std::vector<int>& sizes) {
  std::ostringstream s;
  for (std::size_t i = 0; i < sizes.size(); ++i) s << (i ? "-" : "") << sizes[i];
  return s.str();
}

}  // namespace

void Mlp::from_bytes(std::string_view bytes, const std::string& source) {
  io::ByteReader r(bytes, source);
  const std::uint32_t version = r.begin(kMagic, "graspling network (Mlp)");
  if (version != format_version)
    r.fail("unsupported Mlp format version " + std::to_string(version) + " (this build reads " +
           std::to_string(format_version) + ")");
  const std::uint32_t count = r.u32("the number of layers");
  // Compare the shape before reading any weights, so a wrong or corrupted header never allocates.
  const auto& mine = config_.layer_sizes;
  std::vector<int> theirs;
  bool same = count == mine.size();
  for (std::uint32_t i = 0; i < count && i <= mine.size(); ++i) {
    const std::uint32_t s = r.u32("the layer sizes");
    theirs.push_back(static_cast<int>(s));
    if (i >= mine.size() || s != static_cast<std::uint32_t>(mine[i])) same = false;
  }
  if (!same)
    r.fail("network shape mismatch: the file holds a " + shape_text(theirs) +
           (count > theirs.size() ? "-..." : "") + " network, this network is " + shape_text(mine));
  for (std::size_t l = 0; l + 1 < mine.size(); ++l) {
    const std::uint8_t code = r.u8("the layer activations");
    if (code != static_cast<std::uint8_t>(config_.activations[l]))
      r.fail("activation mismatch in layer " + std::to_string(l + 1) + ": the file has " +
             (is_activation_code(code) ? std::string(activation_name(static_cast<Activation>(code)))
                                       : "code " + std::to_string(code)) +
             ", this network has " + std::string(activation_name(config_.activations[l])));
  }
  std::vector<Eigen::MatrixXd> w(weights_.size());
  std::vector<Eigen::VectorXd> b(biases_.size());
  for (std::size_t l = 0; l < weights_.size(); ++l) {
    w[l].resize(weights_[l].rows(), weights_[l].cols());
    b[l].resize(biases_[l].size());
    r.matrix(w[l], "the weights of layer " + std::to_string(l + 1));
    r.vector(b[l], "the biases of layer " + std::to_string(l + 1));
  }
  r.end();
  // Only a fully checked file replaces the weights.
  weights_ = std::move(w);
  biases_ = std::move(b);
}

void Mlp::save(const std::filesystem::path& path) const {
  io::atomic_write_file(path, to_bytes());
}

void Mlp::load(const std::filesystem::path& path) {
  from_bytes(io::read_whole_file(path), path.string());
}

bool Mlp::identical_to(const Mlp& other) const {
  if (config_.layer_sizes != other.config_.layer_sizes ||
      config_.activations != other.config_.activations)
    return false;
  for (std::size_t l = 0; l < weights_.size(); ++l) {
    if (std::memcmp(weights_[l].data(), other.weights_[l].data(),
                    sizeof(double) * static_cast<std::size_t>(weights_[l].size())) != 0 ||
        std::memcmp(biases_[l].data(), other.biases_[l].data(),
                    sizeof(double) * static_cast<std::size_t>(biases_[l].size())) != 0)
      return false;
  }
  return true;
}

}  // namespace graspling::learn
