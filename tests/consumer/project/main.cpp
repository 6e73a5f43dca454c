// An outside program using the installed graspling: list the backends, build the arm on the
// default one and step it.
#include <cstdio>

#include "graspling/backends.hpp"
#include "graspling/body/hand_arm.hpp"

int main() {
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
