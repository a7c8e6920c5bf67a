// hatp-plan: the human-aware HTN planner. Parses flags and calls hatp::run_command (see man/hatp-plan.1).

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>

#include "saphari/core/budget.hpp"
#include "saphari/core/exit_code.hpp"
#include "saphari/core/file_header.hpp"
#include "saphari/core/memory.hpp"
#include "saphari/hatp/command.hpp"
#include "usage.hpp"

int main(int argc, char** argv) {
  using namespace saphari;
  core::configure_allocator();
  hatp::CommandOptions options;
  CLI::App app{"hatp-plan: plans HDDL problems by hierarchical task decomposition (see man hatp-plan)"};
  app.set_version_flag("--version", std::string("hatp-plan ") + std::string(core::saphari_version()));
  app.add_option("domain", options.domain_path, "HDDL domain file")->required();
  app.add_option("problem", options.problem_path, "HDDL problem file")->required();
  app.add_option("-o,--output", options.output_path, "plan file to write ('-': standard output)");
  std::string format = "native";
  auto* format_option =
      app.add_option("--format", format, "plan format")->check(CLI::IsMember({"native", "json", "ipc"}));
  auto* validate = app.add_option("--validate", options.validate_path,
                                  "check this plan against the domain and problem instead of planning");
  auto* emit_ltm = app.add_flag("--emit-ltm", options.emit_ltm,
                                "write the domain's LTM schemata (Prolog, for wm-run) instead of planning")
                       ->excludes(validate)
                       ->excludes(format_option);
  app.add_flag("--emit-world", options.emit_world,
               "plan, then write the problem's world (TOML, for wm-run) with the humans' steps as a commented script")
      ->excludes(validate)
      ->excludes(emit_ltm)
      ->excludes(format_option);
  std::string search = "portfolio";
  app.add_option("--search", search, "search: both interleaved, or one alone")
      ->check(CLI::IsMember({"portfolio", "depth-first", "best-first", "lifted"}));
  std::string mode = "first";
  app.add_option("--mode", mode, "first plan, optimal (proven least cost) or anytime (better plans until a limit)")
      ->check(CLI::IsMember({"first", "optimal", "anytime"}));
  app.add_option("--timeout", options.planner.timeout_seconds, "stop after this many seconds (0: no limit)")
      ->check(usage::non_negative_number());
  app.add_option("--max-nodes", options.planner.max_nodes, "stop after expanding this many nodes (0: no limit)")
      ->check(usage::whole_number());
  double memory_mib = 0;
  app.add_option("--memory", memory_mib, "stop when resident memory exceeds this many MiB (0: no limit)")
      ->check(usage::non_negative_number());
  bool no_beliefs = false;
  app.add_flag("--no-beliefs", no_beliefs,
               "plan as if every agent knew the true state: ignore the problem's belief states (:beliefs)");
  app.add_option("--seed", options.planner.seed, "seed, recorded in the plan's header")->check(usage::whole_number());
  bool quiet = false;
  bool verbose = false;
  app.add_flag("-q,--quiet", quiet, "print errors only");
  app.add_flag("-v,--verbose", verbose, "print grounding and search statistics");
  if (std::optional<int> status = usage::parse(app, argc, argv, "hatp-plan", std::cerr)) return *status;
  options.format = *plan::parse_plan_format(format);
  options.planner.strategy = search == "depth-first"  ? hatp::SearchStrategy::DepthFirst
                             : search == "best-first" ? hatp::SearchStrategy::BestFirst
                             : search == "lifted"     ? hatp::SearchStrategy::Lifted
                                                      : hatp::SearchStrategy::Portfolio;
  options.planner.mode = mode == "optimal"   ? hatp::SearchMode::Optimal
                         : mode == "anytime" ? hatp::SearchMode::Anytime
                                             : hatp::SearchMode::First;
  options.planner.memory_bytes = static_cast<std::size_t>(memory_mib * 1024 * 1024);
  options.planner.beliefs = !no_beliefs;
  options.verbosity = quiet ? -1 : verbose ? 1 : 0;
  options.progress_on_terminal = isatty(STDERR_FILENO) != 0;
  core::install_stop_signal_handlers();
  try {
    return core::to_int(hatp::run_command(options, std::cerr));
  } catch (const std::exception& error) {
    std::cerr << "hatp-plan: internal error: " << error.what() << '\n';
    return core::to_int(core::ExitCode::InternalError);
  }
}
