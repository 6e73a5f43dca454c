#pragma once
/// Unit activation functions of the feedforward networks, with their derivatives for
/// back-propagation.

#include <string_view>

#include <Eigen/Core>

namespace graspling::learn {

/// The transfer function of a layer's units, applied elementwise to its net input.
enum class Activation : unsigned char {
  Linear = 0,   ///< f(z) = z; for regression outputs (the reach network's joint angles).
  Tanh = 1,     ///< f(z) = tanh z, in (-1, 1); the default hidden unit.
  Sigmoid = 2,  ///< f(z) = 1 / (1 + e^-z), in (0, 1); the population-code bank units.
  Relu = 3,     ///< f(z) = max(0, z); its derivative at 0 is taken as 0.
};

/// Applies `f` elementwise: out = f(z).
void activate(Activation f, const Eigen::VectorXd& z, Eigen::VectorXd& out);

/// The derivative f'(z) elementwise, computed from the net input z and the output a = f(z) (tanh
/// and sigmoid use a, which is cheaper and what back-propagation has at hand).
void activation_derivative(Activation f, const Eigen::VectorXd& z, const Eigen::VectorXd& a,
                           Eigen::VectorXd& out);

/// The lower-case name of `f` ("linear", "tanh", "sigmoid", "relu"), for messages and docs.
std::string_view activation_name(Activation f);

/// True when `code` is the numeric value of an Activation (used when reading checkpoints).
bool is_activation_code(unsigned code);

}  // namespace graspling::learn
