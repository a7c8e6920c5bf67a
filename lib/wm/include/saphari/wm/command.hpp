#pragma once
/// The wm-run command: read the LTM, the plans and the world, run a batch of trials, write the trace.
///
/// apps/wm-run only parses flags into CommandOptions and calls run_command(), which owns what a user sees: the
/// trace written atomically (nothing on bad input), diagnostics on stderr as `file:line:col: error: ...`, a
/// progress line on stderr for batches when it is a terminal, the metrics table with --metrics, and the exit
/// status of DESIGN §1: 0 every trial achieved its plans and tasks; 10 some trial got stuck; 20 some trial
/// reached the time limit; 30 bad input; 31 bad usage (an unknown parameter) or an output that cannot be
/// written.
///
/// Trial k of a batch uses seed S + k, whatever range runs it, so `--trials 10` equals `--trial-range 0:5`
/// plus `--trial-range 5:10` (trace-replay metrics merges their traces into the same table).

#include <cstdint>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "saphari/core/exit_code.hpp"
#include "saphari/wm/executive.hpp"

namespace saphari::wm {

struct CommandOptions {
  ScenarioFiles files;
  std::string output_path = "-";
  std::string config_path;                               ///< TOML with an [executive] table, optional
  std::vector<std::pair<std::string, double>> settings;  ///< --set NAME=VALUE, applied after the config
  std::uint64_t seed = 0;
  std::uint64_t first_trial = 0;
  std::uint64_t trial_count = 1;
  double timeout_seconds = 0;    ///< stop the batch after this wall time (0: none), between trials
  std::size_t memory_bytes = 0;  ///< stop the batch beyond this resident memory (0: none), between trials
  bool details = true;           ///< activation, contention and WMV events (off: --events decisions)
  bool metrics = false;
  bool list_behaviours = false;
  /// Read and cross-check every file, and check the LTM's releasers and goals name only variables something
  /// writes (check.hpp); run nothing. Exit 0 when all is well, 30 otherwise.
  bool check = false;
  /// Print every variable situation assessment writes for the world (and the domain's facts), run nothing.
  bool list_variables = false;
  /// Run the LTM files' code unchecked, without SWI-Prolog's sandbox (--trust-ltm).
  bool trust_ltm = false;
  bool progress = false;  ///< draw a progress line on `err` (the app sets it when stderr is a terminal)
  int verbosity = 0;      ///< -1 quiet, 0 normal, 1 verbose (the time split per trial)
};

/// Parses "A:B" (trials A to B-1). Throws std::invalid_argument.
std::pair<std::uint64_t, std::uint64_t> parse_trial_range(const std::string& text);
/// Parses "NAME=VALUE". Throws std::invalid_argument.
std::pair<std::string, double> parse_setting(const std::string& text);

core::ExitCode run_command(const CommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace saphari::wm
