// Writes the fuzzers' seed inputs to FUZZ_DIR/corpus/<fuzzer>/ and FUZZ_DIR/config.dict:
//
//   build/fuzz/fuzz/make_corpus fuzz
//
// config/      the default config (to_json) and the shipped alternatives (config/experiment/),
//              and edge cases: {}, a list, the largest seed, a timeout no step reaches, a
//              number beyond double, nesting just past the limit, bytes that are not UTF-8
// checkpoint/  a run's checkpoint.bin in Stage 1 and one at the grasp ceiling (Stage 2), and
//              the bare Stage 1 and Stage 2 states, all of the default experiment
// network/     Mlp, ReachNetwork, PerturbationNetwork of their default shapes, an empty and a
//              three-item TrainingBuffer, a truncated reach network
// mesh/        data/meshes (a closed box, hexagonal prism, icosphere, wedge, an open box),
//              an OFF and an ASCII STL tetrahedron, a flat square, a NaN vertex, an empty file,
//              each after the byte that picks its format (mesh_formats.hpp)
// config.dict  every key of the default config, for libFuzzer's -dict
//
// Everything is written from the library itself, so a format change is a rerun away.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <set>
#include <string>
#include <string_view>

#include "../core/experiment/src/checkpoint.hpp"
#include "fixture.hpp"
#include "graspling/learn/mlp.hpp"
#include "graspling/learn/perturbation_network.hpp"
#include "graspling/learn/reach_network.hpp"
#include "graspling/learn/training_buffer.hpp"
#include "mesh_formats.hpp"

namespace fs = std::filesystem;
using namespace graspling;
using Json = experiment::detail::Record::Json;

namespace {

fs::path g_corpus;

void write(const std::string& fuzzer, const std::string& name, std::string_view bytes) {
  const fs::path p = g_corpus / fuzzer / name;
  fs::create_directories(p.parent_path());
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + p.string());
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + p.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

char format_byte(std::string_view ext) {
  for (std::size_t i = 0; i < fuzz::kMeshFormats; ++i)
    if (ext == fuzz::kMeshExtensions[i]) return char(i);
  throw std::runtime_error("no mesh format ." + std::string(ext));
}

void collect_keys(const Json& j, std::set<std::string>& keys) {
  if (!j.is_object()) return;
  for (auto it = j.begin(); it != j.end(); ++it) {
    keys.insert(it.key());
    collect_keys(it.value(), keys);
  }
}

void configs(const fs::path& fuzz_dir) {
  const std::string defaults = experiment::to_json(experiment::ExperimentConfig{});
  write("config", "default.json", defaults);
  for (const auto& e : fs::directory_iterator(fuzz_dir.parent_path() / "config" / "experiment"))
    if (e.path().extension() == ".json") write("config", e.path().filename(), read(e.path()));
  write("config", "empty_object.json", "{}");
  write("config", "list.json", "[1, 2, 3]");
  write("config", "largest_seed.json", "{\"seed\": 18446744073709551615}");
  write("config", "unreachable_timeout.json", "{\"stage1\": {\"trial\": {\"timeout\": 1e19}}}");
  write("config", "beyond_double.json", "{\"seed\": 1e309}");
  write("config", "not_utf8.json", "{\"stage1\": {\"s\xff\xfe\": 1}}");
  write("config", "too_deep.json",
        "{\"stage1\": {\"network\": {\"hidden_layers\": " + std::string(63, '[') + "16" +
            std::string(63, ']') + "}}}");
  // libFuzzer's dictionary: every key, quoted as it appears in a file, and JSON's words.
  std::set<std::string> keys;
  collect_keys(Json::parse(defaults), keys);
  std::string dict = "# make_corpus: every key of the default config, and JSON's words\n";
  for (const std::string& k : keys) dict += "\"\\\"" + k + "\\\"\"\n";
  for (const char* w : {"true", "false", "null", "{", "}", "[", "]", ":", ",", "1e309", "-0",
                        "18446744073709551616", "\\\\u0000", "\\\"tanh\\\"", "\\\"linear\\\""})
    dict += std::string("\"") + w + "\"\n";
  std::ofstream(fuzz_dir / "config.dict", std::ios::trunc) << dict;
}

void networks() {
  Rng rng(1);
  write("network", "mlp.bin", learn::Mlp::create(learn::MlpConfig{}, rng).to_bytes());
  const std::string reach = learn::ReachNetwork::create({}, rng).to_bytes();
  write("network", "reach.bin", reach);
  write("network", "reach_truncated.bin", reach.substr(0, reach.size() / 2));
  write("network", "perturbation.bin", learn::PerturbationNetwork::create({}, rng).to_bytes());
  learn::TrainingBuffer buffer = learn::TrainingBuffer::create({});
  write("network", "buffer_empty.bin", buffer.to_bytes());
  for (int i = 0; i < 3; ++i)
    buffer.log(Eigen::Vector3d(0.1 * i, -0.2, 0.4), Eigen::Vector3d(0.3, 0.5 * i, 1.2), 0.5 * i);
  write("network", "buffer_3.bin", buffer.to_bytes());
}

void checkpoints() {
  const fuzz::Stages& s = fuzz::Stages::get();
  const std::string state1 = s.stage1->state_bytes(), state2 = s.stage2->state_bytes();
  write("checkpoint", "stage1_state.bin", state1);
  write("checkpoint", "stage2_state.bin", state2);
  experiment::detail::Checkpoint c;
  c.config_json = experiment::to_json(s.config);
  c.backend = "ode";
  c.record.curve.push_back({{"trial", 0}, {"rmse_cm", 12.5}, {"success_rate", 0.25}});
  c.record.csv =
      "1,curve,0,0.1,0.2,0.3,0.4,0.5,1.2,0.4,0.5,1.2,0,0,0,timeout,0,0,0,0,3.5,900,0.1\n";
  c.record.sim_steps = 900;
  c.stage1_state = state1;
  write("checkpoint", "stage1.bin", experiment::detail::to_bytes(c));
  // At the grasp ceiling: both grid evaluations done, every grid point's outcome stored.
  c.record.phase = experiment::detail::stage2_ceiling;
  c.record.stage1_eval = {{"n", 0}, {"touched", 0}, {"points", Json::array()}};
  Json points = Json::array();
  const std::size_t grid = s.stage2->grid().size();
  for (std::size_t i = 0; i < grid; ++i) points.push_back({{"grasped", i % 5 == 0}});
  c.record.stage2_eval = {{"n", grid}, {"points", points}};
  c.record.stage2_eval_u = c.record.stage2_eval;
  c.record.stage2_outcomes = "..o.G";
  c.record.stage1_wall = 1.5;
  c.record.stage2_wall = 2.5;
  c.record.total_wall = 4.0;
  c.stage2_state = state2;
  write("checkpoint", "stage2_ceiling.bin", experiment::detail::to_bytes(c));
}

void meshes(const fs::path& fuzz_dir) {
  for (const auto& e : fs::directory_iterator(fuzz_dir.parent_path() / "data" / "meshes")) {
    const std::string ext = e.path().extension().string().substr(1);
    write("mesh", e.path().filename(), format_byte(ext) + read(e.path()));
  }
  const char* tetra_off =
      "OFF\n4 4 0\n0 0 0\n0.05 0 0\n0 0.05 0\n0 0 0.05\n"
      "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  write("mesh", "tetra.off", format_byte("off") + std::string(tetra_off));
  const char* tetra_stl =
      "solid t\n"
      "facet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 0.05 0\nvertex 0.05 0 0\n"
      "endloop\nendfacet\n"
      "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 0.05 0 0\nvertex 0 0 0.05\n"
      "endloop\nendfacet\n"
      "facet normal -1 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 0.05\nvertex 0 0.05 0\n"
      "endloop\nendfacet\n"
      "facet normal 1 1 1\nouter loop\nvertex 0.05 0 0\nvertex 0 0.05 0\nvertex 0 0 0.05\n"
      "endloop\nendfacet\n"
      "endsolid t\n";
  write("mesh", "tetra_ascii.stl", format_byte("stl") + std::string(tetra_stl));
  write("mesh", "flat.obj",
        format_byte("obj") + std::string("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n"));
  write("mesh", "nan_vertex.obj",
        format_byte("obj") +
            std::string(
                "v 0 0 0\nv nan 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"));
  write("mesh", "empty.obj", std::string(1, format_byte("obj")));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_corpus FUZZ_DIR (the repository's fuzz/ folder)\n";
    return 2;
  }
  const fs::path fuzz_dir = fs::absolute(argv[1]);
  g_corpus = fuzz_dir / "corpus";
  try {
    configs(fuzz_dir);
    networks();
    checkpoints();
    meshes(fuzz_dir);
  } catch (const std::exception& e) {
    std::cerr << "make_corpus: " << e.what() << "\n";
    return 1;
  }
  std::cout << "make_corpus: wrote " << g_corpus.string() << " and config.dict\n";
  return 0;
}
