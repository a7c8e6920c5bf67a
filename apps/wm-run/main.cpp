// wm-run: the attentional executive. Parses flags and calls wm::run_command (see man/wm-run.1).

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>

#include "saphari/core/budget.hpp"
#include "saphari/core/exit_code.hpp"
#include "saphari/core/file_header.hpp"
#include "saphari/core/memory.hpp"
#include "saphari/wm/command.hpp"
#include "usage.hpp"

int main(int argc, char** argv) {
  using namespace saphari;
  core::configure_allocator();
  wm::CommandOptions options;
  CLI::App app{"wm-run: executes plans and tasks under attentional regulation in a scripted world (see man wm-run)"};
  app.set_version_flag("--version", std::string("wm-run ") + std::string(core::saphari_version()));
  app.add_option("--ltm", options.files.ltm, "LTM file (Prolog schemata); repeatable");
  app.add_option("--plan", options.files.plans, "plan file from hatp-plan; repeatable, one WM plan each");
  app.add_option("--world", options.files.world, "scripted world (*.world.toml)");
  app.add_option("--domain", options.files.domain, "HDDL domain the plans solve (checks them and the world)");
  app.add_option("--problem", options.files.problem, "HDDL problem the plans solve (with --domain)");
  app.add_option("--task", options.files.tasks, "a schema instance to achieve, e.g. 'carry(red-cube,base)'");
  app.add_option("--dialogue", options.files.dialogue, "dialogue graph (.toml) whose moves the policy makes");
  app.add_option("--policy", options.files.policy, "policy of the dialogue (dialogue-solve solve)");
  app.add_option("-o,--output", options.output_path, "trace file to write ('-': standard output)");
  app.add_option("--config", options.config_path, "TOML file whose [executive] table sets parameters");
  std::vector<std::string> settings;
  app.add_option("--set", settings, "NAME=VALUE: set one parameter (after --config); repeatable");
  app.add_option("--seed", options.seed, "seed of trial 0; trial k uses seed + k")->check(usage::whole_number());
  auto* trials = app.add_option("--trials", options.trial_count, "number of trials, from trial 0")
                     ->check(usage::positive_whole_number());
  app.add_option("--timeout", options.timeout_seconds, "stop the batch after this many seconds (0: none)")
      ->check(usage::non_negative_number());
  std::size_t memory_mib = 0;
  app.add_option("--memory", memory_mib, "stop the batch beyond this resident memory in MiB (0: none)")
      ->check(usage::whole_number());
  std::string range;
  app.add_option("--trial-range", range, "A:B: run trials A to B-1 only (to split a batch)")->excludes(trials);
  std::string events = "all";
  app.add_option("--events", events, "all events, or decisions only (no activation, contention, wmv)")
      ->check(CLI::IsMember({"all", "decisions"}));
  bool no_beliefs = false;
  app.add_flag("--no-beliefs", no_beliefs,
               "no perspective taking: the humans' beliefs stay out of the WM and replans (--set beliefs=0)");
  app.add_flag("--metrics", options.metrics, "print the decision metrics table (stderr when the trace is stdout)");
  app.add_flag("--list-behaviours", options.list_behaviours, "print the behaviours and exit");
  app.add_flag("--list-variables", options.list_variables,
               "print every working-memory variable situation assessment writes for --world (and the facts of "
               "--domain), and exit");
  app.add_flag("--check", options.check,
               "read and cross-check every file, check that releasers and goals name variables something writes, "
               "run nothing");
  app.add_flag("--trust-ltm", options.trust_ltm, "run the LTM files' code unchecked, without the sandbox");
  bool quiet = false;
  bool verbose = false;
  app.add_flag("-q,--quiet", quiet, "print errors only");
  app.add_flag("-v,--verbose", verbose, "print each trial's outcome and time split");
  if (std::optional<int> status = usage::parse(app, argc, argv, "wm-run", std::cerr)) return *status;
  const auto bad_usage = [](const std::string& message) {
    std::cerr << "wm-run: error: " << message << "; see wm-run --help\n";
    return core::to_int(core::ExitCode::BadUsage);
  };
  if (options.list_variables && options.files.world.empty()) return bad_usage("--list-variables needs --world");
  if (!options.list_behaviours && !options.list_variables &&
      (options.files.world.empty() || options.files.ltm.empty())) {
    return bad_usage("--ltm and --world are required (unless --list-behaviours or --list-variables)");
  }
  try {
    if (!range.empty()) {
      auto [a, b] = wm::parse_trial_range(range);
      options.first_trial = a;
      options.trial_count = b - a;
    }
    for (const std::string& s : settings) options.settings.push_back(wm::parse_setting(s));
    if (no_beliefs) options.settings.emplace_back("beliefs", 0.0);
  } catch (const std::invalid_argument& error) {
    return bad_usage(error.what());
  }
  options.memory_bytes = memory_mib * 1024 * 1024;
  options.details = events == "all";
  options.verbosity = quiet ? -1 : verbose ? 1 : 0;
  options.progress = !quiet && options.trial_count > 1 && isatty(STDERR_FILENO) != 0;
  core::install_stop_signal_handlers();
  try {
    return core::to_int(wm::run_command(options, std::cout, std::cerr));
  } catch (const std::exception& error) {
    std::cerr << "wm-run: internal error: " << error.what() << '\n';
    return core::to_int(core::ExitCode::InternalError);
  }
}
