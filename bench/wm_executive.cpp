// wm-executive: the executive's speed, measured on whole trials (bench/README.md).
//
// 1. One trial of the multiple-plans experiment (DESIGN §5), run N times with seeds 1..N: wall time per trial
//    (median, max) and its split between Prolog (LTM queries), the world (OMPL paths, stepping, assessment) and
//    the executive proper.
// 2. Cycles per second with B behaviours in the WM (default 10,000 gotoxy instances of one schema, spread over
//    the map, all competing for the robot): two runs of different virtual lengths, so that the allocation of the
//    tree (one LTM query per node) cancels out of the rate.

#include <fmt/format.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <vector>

#include "saphari/core/diagnostic.hpp"
#include "saphari/core/exit_code.hpp"
#include "saphari/wm/executive.hpp"
#include "saphari/wm/parameters.hpp"

namespace {

using namespace saphari;

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

void bench_trials(const std::string& source, int trials) {
  wm::Scenario scenario = wm::load_scenario({{source + "/domains/pick-carry-place/ltm.pl"},
                                             {source + "/tests/golden/plans/pick-carry-place-red.plan",
                                              source + "/tests/golden/plans/pick-carry-place-blue.plan"},
                                             source + "/domains/pick-carry-place/world.toml",
                                             {}});
  wm::Parameters parameters;
  wm::read_parameters_file(source + "/domains/pick-carry-place/executive.toml", parameters);
  std::vector<double> wall;
  double prolog = 0, world = 0, executive = 0, cycles = 0;
  for (int k = 0; k < trials; ++k) {
    auto start = std::chrono::steady_clock::now();
    wm::TrialResult r = wm::run_trial(scenario, parameters, {static_cast<std::uint64_t>(k), 1u + k}, nullptr);
    wall.push_back(seconds(start));
    prolog += r.prolog_seconds;
    world += r.world_seconds;
    executive += r.executive_seconds;
    cycles += static_cast<double>(r.cycles);
  }
  std::sort(wall.begin(), wall.end());
  double total = prolog + world + executive;
  fmt::print(
      "multiple-plans trial ({} trials, no observer): median {:.2f} ms, max {:.2f} ms wall; "
      "{:.0f} cycles per trial\n",
      trials, 1e3 * wall[wall.size() / 2], 1e3 * wall.back(), cycles / trials);
  fmt::print("  split: prolog {:.1f}%, world (OMPL, stepping, assessment) {:.1f}%, executive {:.1f}%\n",
             100 * prolog / total, 100 * world / total, 100 * executive / total);
}

// 3. The Airbus case's nominal three-slot run (domains/airbus, problems/airbus/p3-nominal.world.toml): the
//    whole trial, from the loaded scenario, 10 times.
void bench_airbus(const std::string& source) {
  wm::Scenario scenario = wm::load_scenario({{source + "/domains/airbus/ltm.pl"},
                                             {source + "/tests/golden/plans/airbus-p3-optimal.plan"},
                                             source + "/problems/airbus/p3-nominal.world.toml",
                                             {},
                                             source + "/domains/airbus/domain.hddl",
                                             source + "/problems/airbus/p3.hddl"});
  wm::Parameters parameters;
  wm::read_parameters_file(source + "/domains/airbus/executive.toml", parameters);
  std::vector<double> wall;
  std::string outcome;
  double virtual_time = 0;
  for (int k = 0; k < 10; ++k) {
    auto start = std::chrono::steady_clock::now();
    wm::TrialResult r = wm::run_trial(scenario, parameters, {0, 1}, nullptr);
    wall.push_back(seconds(start));
    outcome = r.outcome;
    virtual_time = r.time;
  }
  std::sort(wall.begin(), wall.end());
  fmt::print("Airbus three-slot nominal run: {} at {:.2f} s virtual; median {:.2f} ms, max {:.2f} ms wall\n", outcome,
             virtual_time, 1e3 * wall[wall.size() / 2], 1e3 * wall.back());
}

void bench_cycles(const std::string& source, int behaviours, double virtual_seconds) {
  std::filesystem::path ltm =
      std::filesystem::temp_directory_path() / fmt::format("wm-executive-{}-{}.pl", behaviours, ::getpid());
  {
    std::ofstream out(ltm);
    out << ":- op(500, xfy, '.').\n:- op(600, fx, '-').\nschema(many,[\n";
    for (int i = 0; i < behaviours; ++i) {
      double x = 0.5 + 9.0 * ((i * 7919) % behaviours) / behaviours;
      double y = 0.5 + 7.0 * ((i * 104729) % behaviours) / behaviours;
      out << fmt::format("    [gotoxy({:.4f},{:.4f}),1,[\"TRUE\"]]{}\n", x, y, i + 1 < behaviours ? "," : "]).");
    }
  }
  wm::Scenario scenario =
      wm::load_scenario({{ltm.string()}, {}, source + "/domains/pick-carry-place/world.toml", {"many"}});
  std::filesystem::remove(ltm);
  // Default parameters but no goal bonus: each arrival would raise the task's mu by k_g and so the sampling
  // rate of all 10,000 behaviours; without it the load is steady and the rate comparable between runs.
  wm::Parameters parameters;
  parameters.k_g = 0;
  struct Run {
    double wall, cycles, activations;
  };
  auto run = [&](double limit) {
    parameters.time_limit = limit;
    auto start = std::chrono::steady_clock::now();
    wm::TrialResult r = wm::run_trial(scenario, parameters, {0, 1}, nullptr);
    return Run{seconds(start), static_cast<double>(r.cycles), static_cast<double>(r.activations)};
  };
  Run short_run = run(1);
  Run long_run = run(1 + virtual_seconds);
  double cycles = long_run.cycles - short_run.cycles;
  double wall = long_run.wall - short_run.wall;
  double activations = long_run.activations - short_run.activations;
  fmt::print(
      "{} behaviours in the WM: {:.0f} cycles per second ({:.1f} us per cycle, {:.1f} activations per "
      "cycle, {:.0f} ns per activation; allocation {:.2f} s)\n",
      behaviours, cycles / wall, 1e6 * wall / cycles, activations / cycles, 1e9 * wall / activations,
      short_run.wall - short_run.cycles * wall / cycles);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"wm-executive: times trials of the multiple-plans experiment and cycles of a large WM"};
  std::string source = SAPHARI_SOURCE_DIR;
  int trials = 200;
  int behaviours = 10000;
  app.add_option("--source", source, "the repository (its domains/ and tests/golden/plans/)");
  app.add_option("--trials", trials, "multiple-plans trials to time")->check(CLI::PositiveNumber);
  app.add_option("--behaviours", behaviours, "behaviours in the large WM")->check(CLI::PositiveNumber);
  double virtual_seconds = 100;
  app.add_option("--seconds", virtual_seconds, "virtual seconds the large WM runs for")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  // As the tools do: a located message and exit 30 for bad input (a generated LTM it refuses), never
  // `terminate called`, which is how --behaviours 10000 once ended.
  try {
    bench_trials(source, trials);
    bench_airbus(source);
    bench_cycles(source, behaviours, virtual_seconds);
  } catch (const core::InputError& error) {
    core::report(std::cerr, error.diagnostic());
    return core::to_int(core::ExitCode::BadInput);
  } catch (const std::exception& error) {
    std::cerr << "wm-executive: internal error: " << error.what() << '\n';
    return core::to_int(core::ExitCode::InternalError);
  }
  return 0;
}
