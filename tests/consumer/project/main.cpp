// An outside program using the installed graspling: list the backends, build the arm on the
// default one and step it; a header of every layer and the generated version header are found.
#include <cstdio>
#include <cstring>

#include "graspling/backends.hpp"
#include "graspling/body/hand_arm.hpp"
#include "graspling/common/errors.hpp"
#include "graspling/experiment/experiment.hpp"
#include "graspling/physics/convex_distance.hpp"
#include "graspling/version.hpp"

int main() {
  if (std::strcmp(graspling::experiment::version(), GRASPLING_VERSION_STRING) != 0) return 1;
  std::printf("graspling %s\n", GRASPLING_VERSION_STRING);
  auto names = graspling::available_backends();
  for (const auto& n : names) std::printf("backend: %s\n", n.c_str());
  if (names.empty()) return 0;
  auto world = graspling::default_registry().create(graspling::default_backend());
  auto arm = graspling::body::HandArm::build(*world);
  for (int i = 0; i < 10; ++i)
    if (!world->step().ok()) return 1;
  std::printf("stepped %zu bodies\n", world->body_count());
  return arm.joints().size() == 10 ? 0 : 1;
}
