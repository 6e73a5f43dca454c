#include "graspling/control/pid.hpp"

#include <algorithm>
#include <cmath>

#include "graspling/common/errors.hpp"

namespace graspling::control {

void validate(const PidGains& g, const std::string& field) {
  auto nonneg = [&](double v, const char* name, bool allow_inf) {
    if (!(v >= 0) || (!allow_inf && !std::isfinite(v)))
      throw ConfigError(field + "." + name, "must be " +
                                                std::string(allow_inf ? "" : "finite and ") +
                                                ">= 0, got " + std::to_string(v));
  };
  nonneg(g.kp, "kp", false);
  nonneg(g.ki, "ki", false);
  nonneg(g.kd, "kd", false);
  nonneg(g.integral_limit, "integral_limit", true);
  nonneg(g.max_output, "max_output", true);
}

double pid_update(const PidGains& g, double& integral, double error, double rate, double dt,
                  bool integrate) {
  if (integrate) integral = std::clamp(integral + error * dt, -g.integral_limit, g.integral_limit);
  const double u = g.kp * error + g.ki * integral - g.kd * rate;
  return std::clamp(u, -g.max_output, g.max_output);
}

}  // namespace graspling::control
