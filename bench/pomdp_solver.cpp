// pomdp-solver: the point-based solver's figures on benchmark POMDPs (see bench/README.md).
//   anytime:   the bounds at b0 after each --seconds limit (default 10 and 60) on each model (default Hallway and
//              RockSample_5_5), one fresh run per limit; run it under `taskset -c 0` for one core.
//   reference: time to a gap of 1e-4 relative on every model whose V(b0) the benchmarks README lists.

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <filesystem>
#include <iostream>

#include "saphari/core/diagnostic.hpp"
#include "saphari/core/exit_code.hpp"
#include "saphari/pomdp/cassandra.hpp"
#include "saphari/pomdp/solver.hpp"

namespace {

using namespace saphari;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int run(int argc, char** argv) {
  CLI::App app{"pomdp-solver: anytime bounds and reference-value times of the POMDP solver"};
  std::string folder = std::string(SAPHARI_SOURCE_DIR) + "/../shared/benchmarks/pomdp";
  std::vector<std::string> models = {"Hallway.pomdp", "RockSample_5_5.pomdp"};
  std::vector<double> limits = {10, 60};
  bool reference = false;
  app.add_option("--benchmarks", folder, "folder of the .pomdp files");
  app.add_option("--models", models, "model files (in the folder) for the anytime table");
  app.add_option("--seconds", limits, "time limits for the anytime table");
  app.add_flag("--reference", reference, "time the README's reference models to a gap of 1e-4 relative instead");
  CLI11_PARSE(app, argc, argv);
  if (!std::filesystem::exists(folder)) {
    std::cerr << "pomdp-solver: no benchmark folder at " << folder << " (skipped)\n";
    return 0;
  }
  if (reference) {
    const std::vector<std::string> files = {
        "tiger.95.POMDP",   "tiger.aaai.POMDP", "voicemail.pomdp",
        "1d.POMDP",         "4x3.95.POMDP",     "cheese.95.POMDP",
        "parr95.95.POMDP",  "shuttle.95.POMDP", "uav-search.raissa-bravo.orig.POMDP",
        "loadunload.pomdp", "heavenhell.pomdp", "RockSample_4_4.pomdp"};
    fmt::print("{:<36} {:>10} {:>10} {:>8} {:>9} {:>9}\n", "model", "lower", "upper", "vectors", "read s", "solve s");
    for (const std::string& file : files) {
      auto start = std::chrono::steady_clock::now();
      pomdp::Model model = pomdp::read_cassandra_file(folder + "/" + file).model;
      const double read = seconds_since(start);
      pomdp::SolverOptions options;
      options.precision = 1e-4 * std::max(1.0, std::abs(pomdp::solve(model, {.max_trials = 1}).lower));
      start = std::chrono::steady_clock::now();
      pomdp::Solution solution = pomdp::solve(model, options);
      fmt::print("{:<36} {:>10.5f} {:>10.5f} {:>8} {:>9.3f} {:>9.3f}\n", file, solution.lower, solution.upper,
                 solution.vectors.size(), read, seconds_since(start));
    }
    return 0;
  }
  fmt::print("{:<24} {:>7} {:>10} {:>10} {:>8} {:>8} {:>9}\n", "model", "seconds", "lower", "upper", "vectors",
             "trials", "backups");
  for (const std::string& file : models) {
    pomdp::Model model = pomdp::read_cassandra_file(folder + "/" + file).model;
    for (double limit : limits) {
      pomdp::Solution solution = pomdp::solve(model, {.precision = 1e-6, .timeout_seconds = limit});
      fmt::print("{:<24} {:>7.0f} {:>10.5f} {:>10.5f} {:>8} {:>8} {:>9}\n", file, limit, solution.lower, solution.upper,
                 solution.vectors.size(), solution.trials, solution.backups);
      std::fflush(stdout);
    }
  }
  return 0;
}

}  // namespace

// As the tools do: a located message and exit 30 for a model it cannot read, never `terminate called`.
int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const saphari::core::InputError& error) {
    saphari::core::report(std::cerr, error.diagnostic());
    return saphari::core::to_int(saphari::core::ExitCode::BadInput);
  } catch (const std::exception& error) {
    std::cerr << "pomdp-solver: internal error: " << error.what() << '\n';
    return saphari::core::to_int(saphari::core::ExitCode::InternalError);
  }
}
