// dialogue-solve: dialogue models and POMDPs to policies. Parses flags and calls dialogue::run_command
// (see man/dialogue-solve.1).

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>

#include "saphari/core/budget.hpp"
#include "saphari/core/exit_code.hpp"
#include "saphari/core/file_header.hpp"
#include "saphari/dialogue/command.hpp"
#include "usage.hpp"

int main(int argc, char** argv) {
  using namespace saphari;
  dialogue::CommandOptions options;
  CLI::App app{
      "dialogue-solve: compiles dialogue graphs into POMDPs, solves them into policies, simulates and draws "
      "policies (see man dialogue-solve)"};
  app.set_version_flag("--version", std::string("dialogue-solve ") + std::string(core::saphari_version()));
  app.require_subcommand(1);
  bool quiet = false, verbose = false;
  std::string format = "policy";
  // -q is honoured by every subcommand, so it is also a global flag (before the subcommand). Every other flag
  // is given only to the subcommands that use it: one that would be ignored is refused.
  app.add_flag("-q,--quiet", quiet, "print errors only");
  const auto add_model = [&](CLI::App* command, bool reads_policy) {
    command->add_option("model", options.model_path, "dialogue graph (.toml) or Cassandra POMDP (.pomdp)")->required();
    if (reads_policy) command->add_option("policy", options.policy_path, "policy file (from solve)")->required();
    command->add_option("-o,--output", options.output_path, "file to write ('-': standard output)");
    command->add_option("--domain", options.domain_path, "HDDL domain whose tasks the execute moves must name");
    command->add_flag("-q,--quiet", quiet, "print errors only");
  };
  const auto add_horizon = [&](CLI::App* command) {
    command->add_option("--horizon", options.horizon, "finite horizon in steps (needed for discount 1)")
        ->check(usage::positive_whole_number());
  };
  const auto add_limits = [&](CLI::App* command) {
    command->add_option("--timeout", options.timeout_seconds, "stop after this many seconds (0: none)")
        ->check(usage::non_negative_number());
    command->add_option("--memory", options.memory_megabytes, "stop at this resident memory in MiB (0: none)")
        ->check(usage::whole_number());
  };
  CLI::App* solve = app.add_subcommand("solve", "solves the model into a policy (alpha vectors with bounds)");
  add_model(solve, false);
  add_horizon(solve);
  solve->add_option("--seed", options.seed, "seed (recorded in the policy's header)")->check(usage::whole_number());
  solve->add_flag("-v,--verbose", verbose, "print a progress line every second");
  solve->add_option("--format", format, "policy format")->check(CLI::IsMember({"policy", "alpha"}));
  solve->add_option("--precision", options.precision, "stop when upper - lower at b0 is at most this")
      ->check(usage::non_negative_number());
  add_limits(solve);
  solve->add_option("--max-vectors", options.max_vectors, "stop before the policy holds more vectors (0: none)")
      ->check(usage::whole_number());
  solve->add_option("--max-trials", options.max_trials, "stop after this many trials (0: none)")
      ->check(usage::whole_number());
  CLI::App* compile = app.add_subcommand("compile", "compiles a dialogue graph into a Cassandra .pomdp file");
  add_model(compile, false);
  CLI::App* simulate = app.add_subcommand("simulate", "mean discounted reward of a policy, with a 95% interval");
  add_model(simulate, true);
  add_horizon(simulate);
  simulate->add_option("--seed", options.seed, "seed the runs are drawn from (recorded in the header)")
      ->check(usage::whole_number());
  add_limits(simulate);
  simulate->add_option("--runs", options.runs, "runs to average")->check(usage::positive_whole_number());
  simulate->add_option("--steps", options.steps, "steps per run (0: until discount^t < 1e-6)")
      ->check(usage::whole_number());
  CLI::App* graph = app.add_subcommand("graph", "the policy graph from b0 as Graphviz DOT");
  add_model(graph, true);
  add_horizon(graph);
  graph->add_option("--max-nodes", options.max_nodes, "expand at most this many nodes")
      ->check(usage::positive_whole_number());
  if (std::optional<int> status = usage::parse(app, argc, argv, "dialogue-solve", std::cerr)) return *status;
  options.subcommand = solve->parsed()      ? dialogue::Subcommand::Solve
                       : compile->parsed()  ? dialogue::Subcommand::Compile
                       : simulate->parsed() ? dialogue::Subcommand::Simulate
                                            : dialogue::Subcommand::Graph;
  options.format = format == "alpha" ? dialogue::PolicyFormat::Alpha : dialogue::PolicyFormat::Saphari;
  options.verbosity = quiet ? -1 : verbose ? 1 : 0;
  options.progress_on_terminal = isatty(STDERR_FILENO) != 0;
  core::install_exit_signal_handlers();  // solve and simulate stop at a signal instead, writing what they reached
  try {
    return core::to_int(dialogue::run_command(options, std::cerr));
  } catch (const std::exception& error) {
    std::cerr << "dialogue-solve: internal error: " << error.what() << '\n';
    return core::to_int(core::ExitCode::InternalError);
  }
}
