#pragma once
// Which backends a [backend] test runs on: GRASPLING_TEST_BACKENDS (comma separated) when
// set, else every backend this build has. Use as
//   const std::string backend = GENERATE(from_range(graspling::test::backends_under_test()));

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "graspling/backends.hpp"

namespace graspling::test {

inline std::vector<std::string> backends_under_test() {
  std::vector<std::string> out;
  if (const char* env = std::getenv("GRASPLING_TEST_BACKENDS"); env && *env) {
    std::stringstream s(env);
    std::string name;
    while (std::getline(s, name, ','))
      if (!name.empty()) out.push_back(name);
  } else {
    out = available_backends();
  }
  return out;
}

}  // namespace graspling::test
