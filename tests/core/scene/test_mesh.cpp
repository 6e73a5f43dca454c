#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "graspling/scene/mesh.hpp"
#include "graspling/scene/target.hpp"

#include "../../../core/scene/src/mesh_reader.hpp"

using namespace graspling;
using namespace graspling::scene;

namespace {
std::filesystem::path meshes() {
  // GRASPLING_TEST_DATA_DIR is <repo>/tests/data; the meshes ship in <repo>/data/meshes.
  return std::filesystem::path(GRASPLING_TEST_DATA_DIR).parent_path().parent_path() / "data" /
         "meshes";
}
std::filesystem::path temp_file(const std::string& name, const std::string& text) {
  auto p = std::filesystem::temp_directory_path() / ("graspling_test_" + name);
  std::ofstream(p) << text;
  return p;
}
template <std::size_t N>
std::filesystem::path temp_bytes(const std::string& name, const char (&bytes)[N]) {
  auto p = std::filesystem::temp_directory_path() / ("graspling_test_" + name);
  std::ofstream(p, std::ios::binary).write(bytes, N - 1);  // without the literal's last '\0'
  return p;
}
// The message of the MeshError that `f` throws.
template <class F>
std::string mesh_error(F&& f) {
  try {
    f();
  } catch (const MeshError& e) {
    return e.what();
  }
  return "no MeshError";
}
}  // namespace

TEST_CASE("each shipped mesh loads closed, in metres, with its analytic volume", "[scene][mesh]") {
  struct Case {
    const char* file;
    double scale;
    double volume;  // m^3
  };
  const double hex = 3 * std::sqrt(3.0) / 2 * 0.025 * 0.025 * 0.05;
  const Case cases[] = {{"box.obj", 1.0, 0.06 * 0.04 * 0.03},
                        {"hex_prism.stl", 0.001, hex},
                        {"wedge.gltf", 1.0, 0.5 * 0.06 * 0.04 * 0.03},
                        {"icosphere.ply", 1.0, 0}};
  for (const auto& c : cases) {
    INFO(c.file);
    const physics::TriangleMesh m = load_mesh(meshes() / c.file, c.scale);
    CHECK(closed_mesh_problem(m).empty());
    const double v = signed_volume(m);
    if (c.volume > 0) CHECK(v == Approx(c.volume).epsilon(1e-5));
    // The icosphere (one subdivision, radius 3 cm) lies between its inscribed and
    // circumscribed spheres' volumes.
    if (c.volume == 0) {
      CHECK(v < 4.0 / 3.0 * M_PI * std::pow(0.03, 3));
      CHECK(v > 4.0 / 3.0 * M_PI * std::pow(0.03 * 0.93, 3));
      CHECK(m.vertices.size() == 42);
      CHECK(m.triangles.size() == 80);
    }
  }
  // STL stores every triangle's corners separately; welding must share them (8 box corners
  // of a hexagonal prism: 12 vertices).
  CHECK(load_mesh(meshes() / "hex_prism.stl", 0.001).vertices.size() == 12);
}

TEST_CASE("a mesh target: hull shape centred, mass from density x volume", "[scene][mesh]") {
  const Target t = Target::from_mesh(meshes() / "box.obj", 1.0, 500.0);
  CHECK(t.mass() == Approx(500.0 * 7.2e-5));
  const auto& hull = std::get<physics::ConvexHull>(t.shape());
  physics::Vec3 mean = physics::Vec3::Zero();
  for (const auto& p : hull.points) mean += p;
  CHECK((mean / double(hull.points.size())).norm() < 1e-12);
  CHECK(t.bounding_radius() == Approx(std::sqrt(0.03 * 0.03 + 0.02 * 0.02 + 0.015 * 0.015)));
  // Its bounding capsule along x: the box's half length in x and its corners' distance from x.
  CHECK(t.capsule_half_length() == Approx(0.03));
  CHECK(t.capsule_radius() == Approx(std::hypot(0.02, 0.015)));
  // The wedge's centroid is not its file origin: its triangle's centroid is at y = -0.02/3,
  // so the file origin sits at +0.02/3 in the body frame (glTF stores floats).
  const Target w = Target::from_mesh(meshes() / "wedge.gltf");
  CHECK(w.file_origin().y() == Approx(0.02 / 3).margin(1e-7));
}

TEST_CASE("bad mesh files give a MeshError naming the file and the problem", "[scene][mesh]") {
  const auto open = meshes() / "open_box.obj";
  std::string msg = mesh_error([&] { load_mesh(open); });
  CHECK_THAT(msg, Catch::Contains("open_box.obj") && Catch::Contains("not closed") &&
                      Catch::Contains("MeshSpec.path"));
  msg = mesh_error([&] { load_mesh(meshes() / "no_such_mesh.obj"); });
  CHECK_THAT(msg, Catch::Contains("no_such_mesh.obj") && Catch::Contains("no such file"));
  const auto empty = temp_file("empty.obj", "# nothing here\n");
  msg = mesh_error([&] { load_mesh(empty); });
  CHECK_THAT(msg, Catch::Contains("empty.obj"));
  CHECK((msg.find("no triangles") != std::string::npos ||
         msg.find("does not load") != std::string::npos));
  const auto junk = temp_file("junk.stl", "solid junk\n this is not an stl file\n");
  msg = mesh_error([&] { load_mesh(junk); });
  CHECK_THAT(msg, Catch::Contains("junk.stl"));
  // MeshError is a ConfigError, so callers catching config errors catch it too.
  CHECK_THROWS_AS(Target::from_mesh(open), ConfigError);
  CHECK_THROWS_WITH(Target::from_mesh(meshes() / "box.obj", -1.0),
                    Catch::Contains("TargetSpec.mesh.scale"));
}

TEST_CASE("a file whose reader makes a face without corners is a MeshError, not an abort",
          "[scene][mesh]") {
  // Found by fuzz_mesh: assimp's OFF reader turns the last line into a face of no indices,
  // and its triangulation then fails an internal assertion that aborts the process.
  const auto off = temp_file("faceless.off",
                             "OFF\n4 4 0\n0 0 0\n0.05 0 0\n0 0.05 0\n0 0 0.05\n"
                             "3 0 2 1\n\x13 0 1 3\n3  3\n");
  std::string msg = mesh_error([&] { load_mesh(off); });
  CHECK_THAT(msg, Catch::Contains("faceless.off") && Catch::Contains("does not load"));
  // Its PLY reader makes a face of no corners from a face of count 0, which assimp's own
  // validation lets through.
  const auto ply = temp_file("faceless.ply",
                             "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 2\n"
                             "property list uchar int vertex_indices\nend_header\n"
                             "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n0\n");
  msg = mesh_error([&] { load_mesh(ply); });
  CHECK_THAT(msg, Catch::Contains("faceless.ply") && Catch::Contains("a face without corners"));
}

TEST_CASE("a file that crashes or hangs assimp's reader is a MeshError", "[scene][mesh]") {
  // Found by fuzz_mesh (fuzz/corpus/mesh/found_ply_segv.ply, found_ply_loop.ply): assimp
  // 5.2.5's PLY reader reads out of bounds (SIGSEGV) on the first, and seeks forever on the
  // second. The file is read in a process of its own, on a budget of reads and seeks.
  const char segv[] =
      "ply\nformat ascii 1.0\ncolment graspling icosphere r 0.03 m\001graspling hex prism r26 "
      "h50 mm                      , 1 subdivision\nelement vertex 42\nproperty float x\nprope"
      "rty flo      at y\nprop     e\016\000\000\000rty\000 f";
  std::string msg = mesh_error([&] { load_mesh(temp_bytes("segv.ply", segv)); });
  CHECK_THAT(msg, Catch::Contains("segv.ply") && Catch::Contains("does not load"));
  const char loop[] =
      "ply\nformat ascii 1.0\nc\000# graspling test mesh: box with its top faceomment grasplin"
      "g icosphere r 0.03 m, 1 subdivision\nelement vertex 42\nproperty float x\nproperty floa"
      "t y\npro~et mesh: box with its top face missing (not closed), metres\nv -0.03 -0.02 -0."
      "015\nv 0.03 -0.0 missing (not closed), metres\nv -0.2 -0.rty float z\ne03 -0.02 -0.015"
      "\nv 0.03 ";
  msg = mesh_error([&] { load_mesh(temp_bytes("loop.ply", loop)); });
  CHECK_THAT(msg, Catch::Contains("loop.ply") && Catch::Contains("does not load"));
  // A mesh still loads after them, and the shipped meshes load as before.
  CHECK(load_mesh(meshes() / "box.obj").triangles.size() == 12);
}

TEST_CASE("a face of more than 1024 corners is a MeshError, not a long triangulation",
          "[scene][mesh]") {
  // Found by fuzz_mesh (fuzz/corpus/mesh/found_ply_many_corners.ply): assimp's triangulation
  // of a PLY face of 9,334 corners over 43 vertices took 16.8 s. A face of 1025 corners, each a
  // vertex of a square, is refused; one of 1024 (a square's corners over and over, which
  // triangulates to nothing closed) reaches the later checks.
  auto ply_with_face = [](int corners) {
    std::string text =
        "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
        "property float z\nelement face 1\nproperty list int int vertex_indices\nend_header\n"
        "0 0 0\n1 0 0\n1 1 0\n0 1 0\n" +
        std::to_string(corners);
    for (int k = 0; k < corners; ++k) text += " " + std::to_string(k % 4);
    return text + "\n";
  };
  std::string msg =
      mesh_error([&] { load_mesh(temp_file("corners1025.ply", ply_with_face(1025))); });
  CHECK_THAT(msg, Catch::Contains("corners1025.ply") &&
                      Catch::Contains("has a face of 1025 corners (face 0); at most 1024"));
  msg = mesh_error([&] { load_mesh(temp_file("corners1024.ply", ply_with_face(1024))); });
  // 1,024 corners pass the limit and reach the later checks: this face is not a closed surface.
  CHECK_THAT(msg, Catch::Contains("corners1024.ply") && Catch::Contains(": not closed: ") &&
                      !Catch::Contains("corners (face"));
}

TEST_CASE("a count far too large for its file is a MeshError within the reader's memory allowance",
          "[scene][mesh]") {
  // Found by fuzz_mesh (fuzz/corpus/mesh/found_ply_huge_count.ply) once its reader ran
  // uninstrumented: assimp's PLY reader allocates and fills the corners a face claims before
  // anything checks them. Without the reader's memory limit this 188-byte file took 14.5 GB
  // and 32 s, and the answer was assimp's "Face 0 has too many faces".
  const auto ply = temp_file("huge_count.ply",
                             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 1\n"
                             "property list uchar int vertex_indices\nend_header\n"
                             "0 0 0\n1 0 0\n0 1 0\n927050983 0 1 2\n");
#if !GRASPLING_MESH_READER_MEMORY_LIMIT
  WARN("a sanitizer build: the mesh reader sets no memory limit here, so this file is not read");
#else
  const std::string msg = mesh_error([&] { load_mesh(ply); });
  CHECK_THAT(msg, Catch::Contains("huge_count.ply") &&
                      Catch::Contains("took more than its memory allowance of 256 MiB"));
  // The limit is per file: a mesh still loads after it.
  CHECK(load_mesh(meshes() / "box.obj").triangles.size() == 12);
#endif
}

TEST_CASE("the closed check counts edges not shared by exactly two triangles", "[scene][mesh]") {
  physics::TriangleMesh tet;
  tet.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  CHECK(closed_mesh_problem(tet).empty());
  CHECK(signed_volume(tet) == Approx(1.0 / 6));
  tet.triangles.pop_back();
  CHECK_THAT(closed_mesh_problem(tet), Catch::Contains("3 of 6 edges"));
  // Duplicate corners are merged by welding before the check.
  physics::TriangleMesh split;
  for (const auto& t :
       std::vector<std::array<int, 3>>{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}) {
    const int b = int(split.vertices.size());
    for (int k : t) split.vertices.push_back(tet.vertices[k]);
    split.triangles.push_back({b, b + 1, b + 2});
  }
  CHECK_FALSE(closed_mesh_problem(split).empty());
  CHECK(closed_mesh_problem(weld_vertices(split, 1e-9)).empty());
}
