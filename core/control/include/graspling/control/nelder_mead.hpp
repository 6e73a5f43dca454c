#pragma once
/// A small derivative-free minimiser (Nelder–Mead simplex, the standard coefficients), for
/// tuning a handful of parameters against a noisy-free but non-smooth measure such as the
/// PID's reach speed and accuracy.

#include <functional>
#include <vector>

namespace graspling::control {

struct NelderMeadOptions {
  int max_evaluations = 100;  ///< of the objective
  double initial_step = 0.3;  ///< offset of the initial simplex's vertices, per coordinate
  double tolerance = 1e-4;    ///< stop when the simplex's values differ by less than this
};

struct NelderMeadResult {
  std::vector<double> x;  ///< the best point found
  double value = 0;       ///< the objective there
  int evaluations = 0;
  std::vector<double> best_by_evaluation;  ///< best value after each evaluation
};

/// Minimises `f` from `x0`. Throws ConfigError for empty x0 or a non-positive budget.
NelderMeadResult nelder_mead(const std::function<double(const std::vector<double>&)>& f,
                             std::vector<double> x0, const NelderMeadOptions& options = {});

}  // namespace graspling::control
