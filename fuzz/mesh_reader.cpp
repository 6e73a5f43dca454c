// fuzz_mesh_reader: the mesh reader process of a fuzz build, built without sanitizers or
// coverage (fuzz/CMakeLists.txt). load_mesh forks and runs this with the socket's descriptor
// as its argument (core/scene/src/mesh.cpp, exec_uninstrumented_reader). Not for direct use.

#include <cstdio>
#include <cstdlib>

#include "mesh_reader.hpp"

int main(int argc, char** argv) {
  char* end = nullptr;
  const long fd = argc == 2 ? std::strtol(argv[1], &end, 10) : -1;
  if (fd < 0 || !end || *end != '\0') {
    std::fprintf(stderr, "usage: fuzz_mesh_reader <socket descriptor> (run by load_mesh)\n");
    return 2;
  }
  graspling::scene::detail::serve_mesh_reader(int(fd));
}
