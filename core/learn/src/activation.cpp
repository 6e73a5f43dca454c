#include "graspling/learn/activation.hpp"

#include <cmath>

namespace graspling::learn {

void activate(Activation f, const Eigen::VectorXd& z, Eigen::VectorXd& out) {
  switch (f) {
    case Activation::Linear:
      out = z;
      return;
    case Activation::Tanh:
      out = z.array().tanh();
      return;
    case Activation::Sigmoid:
      // 1 / (1 + e^-z) overflows gracefully: e^-z = inf gives 0.
      out = (1.0 + (-z.array()).exp()).inverse();
      return;
    case Activation::Relu:
      out = z.array().max(0.0);
      return;
  }
}

void activation_derivative(Activation f, const Eigen::VectorXd& z, const Eigen::VectorXd& a,
                           Eigen::VectorXd& out) {
  switch (f) {
    case Activation::Linear:
      out.setOnes(z.size());
      return;
    case Activation::Tanh:
      out = 1.0 - a.array().square();
      return;
    case Activation::Sigmoid:
      out = a.array() * (1.0 - a.array());
      return;
    case Activation::Relu:
      out = (z.array() > 0.0).cast<double>();
      return;
  }
}

std::string_view activation_name(Activation f) {
  switch (f) {
    case Activation::Linear:
      return "linear";
    case Activation::Tanh:
      return "tanh";
    case Activation::Sigmoid:
      return "sigmoid";
    case Activation::Relu:
      return "relu";
  }
  return "unknown";
}

bool is_activation_code(unsigned code) {
  return code <= static_cast<unsigned>(Activation::Relu);
}

}  // namespace graspling::learn
