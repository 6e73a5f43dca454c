// The paper's experiment from C++: both stages on a backend, written to a folder as
// report.json, trials.csv, config.json and checkpoint.bin — the same files, to the byte
// (timings aside), as `graspling experiment` writes before drawing its figures.
//
//   example_experiment [--backend bullet|ode] [--config FILE] [--seed N] [--out DIR]
//                      [--resume] [--force]

#include <cstdlib>
#include <iostream>
#include <string>

#include "graspling/backends.hpp"
#include "graspling/experiment/experiment.hpp"

int main(int argc, char** argv) {
  using namespace graspling::experiment;
  std::string backend = graspling::default_backend();
  ExperimentConfig config;
  RunOptions options;
  bool seed_given = false;
  std::uint64_t seed = 1;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw graspling::ConfigError(a, "needs a value");
        return argv[++i];
      };
      if (a == "--backend")
        backend = value();
      else if (a == "--config")
        config = load_config(value());
      else if (a == "--seed")
        seed = std::stoull(value()), seed_given = true;
      else if (a == "--out")
        options.out_dir = value();
      else if (a == "--resume")
        options.resume = true;
      else if (a == "--force")
        options.force = true;
      else
        throw graspling::ConfigError(a, "unknown option");
    }
    if (seed_given) config.seed = seed;
    if (options.out_dir == RunOptions{}.out_dir)
      options.out_dir = "runs/" + backend + "-seed" + std::to_string(config.seed) + "-cpp";
    options.progress = [](const Progress& p) {
      if (p.done == p.total || p.done % 50 == 0)
        std::cerr << "  " << p.phase << ": " << p.done << "/" << p.total << "\n";
    };
    run_experiment(config, graspling::default_registry(), backend, options);
    std::cout << "wrote " << (options.out_dir / "report.json").string() << "\n";
    return 0;
  } catch (const graspling::Error& e) {
    std::cerr << "example_experiment: error: " << e.what() << "\n";
    return 2;
  }
}
