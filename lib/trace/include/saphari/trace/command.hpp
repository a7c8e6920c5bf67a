#pragma once
/// The trace-replay command: `metrics` (the §5 table over one or many traces) and `check` (well formed and
/// consistent). apps/trace-replay parses flags into CommandOptions and calls run_command(), which owns what a
/// user sees: the table written atomically (no partial file on error), diagnostics on stderr, and the exit
/// status of DESIGN §1 (0 success, 30 bad input, 31 bad usage: an output that cannot be written, standard input
/// named twice).

#include <ostream>
#include <string>
#include <vector>

#include "saphari/core/exit_code.hpp"
#include "saphari/trace/metrics.hpp"

namespace saphari::trace {

enum class Subcommand { Metrics, Check };

struct CommandOptions {
  Subcommand subcommand = Subcommand::Metrics;
  std::vector<std::string> inputs;  ///< trace files; "-" is standard input (once at most)
  std::string output_path = "-";    ///< metrics: where the table goes ("-": standard output)
  TableFormat format = TableFormat::Text;
  int verbosity = 0;  ///< -1 quiet (errors only), 0 normal
};

core::ExitCode run_command(const CommandOptions& options, std::ostream& err);

}  // namespace saphari::trace
