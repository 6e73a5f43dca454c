#include "graspling/control/nelder_mead.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "graspling/common/errors.hpp"

namespace graspling::control {

NelderMeadResult nelder_mead(const std::function<double(const std::vector<double>&)>& f,
                             std::vector<double> x0, const NelderMeadOptions& o) {
  const std::size_t n = x0.size();
  if (n == 0) throw ConfigError("nelder_mead.x0", "needs at least one coordinate");
  if (o.max_evaluations < int(n) + 1)
    throw ConfigError("NelderMeadOptions.max_evaluations", "must be at least dimensions + 1");
  if (!(o.initial_step > 0)) throw ConfigError("NelderMeadOptions.initial_step", "must be > 0");

  NelderMeadResult r;
  r.value = INFINITY;
  auto eval = [&](const std::vector<double>& x) {
    double v = f(x);
    if (!std::isfinite(v)) v = INFINITY;
    ++r.evaluations;
    if (v < r.value) {
      r.value = v;
      r.x = x;
    }
    r.best_by_evaluation.push_back(r.value);
    return v;
  };

  std::vector<std::vector<double>> p(n + 1, x0);
  for (std::size_t i = 0; i < n; ++i) p[i + 1][i] += o.initial_step;
  std::vector<double> v(n + 1);
  for (std::size_t i = 0; i <= n; ++i) v[i] = eval(p[i]);

  auto point = [&](const std::vector<double>& c, const std::vector<double>& w, double t) {
    std::vector<double> x(n);
    for (std::size_t k = 0; k < n; ++k) x[k] = c[k] + t * (w[k] - c[k]);
    return x;
  };

  while (r.evaluations < o.max_evaluations) {
    std::vector<std::size_t> idx(n + 1);
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    const std::size_t best = idx.front(), worst = idx.back(), second = idx[n - 1];
    if (std::isfinite(v[worst]) && v[worst] - v[best] < o.tolerance) break;
    std::vector<double> c(n, 0.0);
    for (std::size_t i = 0; i <= n; ++i)
      if (i != worst)
        for (std::size_t k = 0; k < n; ++k) c[k] += p[i][k] / double(n);

    const auto xr = point(c, p[worst], -1.0);  // reflection
    const double vr = eval(xr);
    if (vr < v[best]) {
      if (r.evaluations >= o.max_evaluations) break;
      const auto xe = point(c, p[worst], -2.0);  // expansion
      const double ve = eval(xe);
      if (ve < vr)
        p[worst] = xe, v[worst] = ve;
      else
        p[worst] = xr, v[worst] = vr;
    } else if (vr < v[second]) {
      p[worst] = xr, v[worst] = vr;
    } else {
      if (r.evaluations >= o.max_evaluations) break;
      const bool outside = vr < v[worst];
      const auto xc = point(c, outside ? xr : p[worst], 0.5);  // contraction
      const double vc = eval(xc);
      if (vc < std::min(vr, v[worst])) {
        p[worst] = xc, v[worst] = vc;
      } else {  // shrink towards the best
        for (std::size_t i = 0; i <= n && r.evaluations < o.max_evaluations; ++i) {
          if (i == best) continue;
          p[i] = point(p[best], p[i], 0.5);
          v[i] = eval(p[i]);
        }
      }
    }
  }
  return r;
}

}  // namespace graspling::control
