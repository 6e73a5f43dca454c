// Fuzzes the mesh loader as a mesh target uses it: Target::from_mesh (load_mesh through
// assimp, welding, the closed-solid and volume checks, then the convex hull and the mass
// properties). load_mesh reads a file and assimp picks its reader by the file's extension and
// content, so the input's first byte picks the extension (mesh_formats.hpp) and the
// rest is written to a file of that name in a private temporary folder.
//
// A MeshError (or another graspling::Error) is a refusal; an accepted mesh must give a target
// of finite, positive mass and volume.

#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "graspling/scene/target.hpp"
#include "harness.hpp"
#include "mesh_formats.hpp"

namespace {

const std::filesystem::path& folder() {
  static const std::filesystem::path dir = [] {
    std::string tmpl = (std::filesystem::temp_directory_path() / "graspling-fuzz-mesh.XXXXXX");
    if (!mkdtemp(tmpl.data())) {
      std::perror("mkdtemp");
      std::abort();
    }
    std::filesystem::path d = tmpl;
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(folder(), ec);
    });
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::filesystem::path file =
      folder() / (std::string("mesh.") + fuzz::kMeshExtensions[data[0] % fuzz::kMeshFormats]);
  {
    std::FILE* f = std::fopen(file.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data + 1, 1, size - 1, f);
    std::fclose(f);
  }
  std::optional<graspling::scene::Target> target;
  if (fuzz::accepts([&] { target = graspling::scene::Target::from_mesh(file); })) {
    fuzz::check(std::isfinite(target->mass()) && target->mass() > 0 &&
                    std::isfinite(target->volume()) && target->volume() > 0,
                "an accepted mesh gives a target without a finite, positive mass and volume");
    fuzz::check(target->inertia().allFinite(), "an accepted mesh gives a non-finite inertia");
  }
  std::error_code ec;
  std::filesystem::remove(file, ec);
  return 0;
}
