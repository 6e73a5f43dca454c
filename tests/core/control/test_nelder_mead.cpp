#include <catch2/catch.hpp>

#include "graspling/common/errors.hpp"
#include "graspling/control/nelder_mead.hpp"

using namespace graspling;
using namespace graspling::control;

TEST_CASE("Nelder-Mead finds the minimum of a shifted quadratic and of Rosenbrock") {
  auto quad = [](const std::vector<double>& x) {
    return (x[0] - 1.5) * (x[0] - 1.5) + 3 * (x[1] + 0.5) * (x[1] + 0.5) + 2.0;
  };
  NelderMeadResult r = nelder_mead(quad, {0.0, 0.0}, {400, 0.5, 1e-12});
  CHECK(r.x[0] == Approx(1.5).margin(1e-4));
  CHECK(r.x[1] == Approx(-0.5).margin(1e-4));
  CHECK(r.value == Approx(2.0).margin(1e-8));
  // The recorded progress never gets worse.
  for (std::size_t i = 1; i < r.best_by_evaluation.size(); ++i)
    CHECK(r.best_by_evaluation[i] <= r.best_by_evaluation[i - 1]);
  CHECK(r.evaluations <= 400);

  auto rosen = [](const std::vector<double>& x) {
    return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2);
  };
  NelderMeadResult s = nelder_mead(rosen, {-1.2, 1.0}, {2000, 0.5, 1e-14});
  CHECK(s.x[0] == Approx(1.0).margin(1e-3));
  CHECK(s.x[1] == Approx(1.0).margin(2e-3));
}

TEST_CASE("Nelder-Mead treats a non-finite objective as worst and respects its budget") {
  int calls = 0;
  auto f = [&](const std::vector<double>& x) {
    ++calls;
    return x[0] > 2 ? NAN : (x[0] - 1) * (x[0] - 1);
  };
  NelderMeadResult r = nelder_mead(f, {0.0}, {30, 1.0, 1e-12});
  CHECK(calls == r.evaluations);
  CHECK(calls <= 30);
  CHECK(r.x[0] == Approx(1.0).margin(1e-3));
  CHECK_THROWS_AS(nelder_mead(f, {}, {}), ConfigError);
  CHECK_THROWS_AS(nelder_mead(f, {0.0, 0.0}, {2, 0.1, 1e-3}), ConfigError);
}
