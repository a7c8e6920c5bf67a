#pragma once
/// The hatp-plan command: read the domain and problem, plan (or validate a given plan), write the plan file.
///
/// apps/hatp-plan only parses flags into CommandOptions and calls run_command(), which owns everything a user
/// sees: the plan written atomically, diagnostics and the search report on stderr, and the exit status of
/// DESIGN §1 (0 plan written, 10 no plan exists, 20 a limit stopped the search, 30 bad input or an invalid
/// plan given to --validate, 31 an output that cannot be written, or flags that exclude each other), and a
/// progress line on a terminal (CommandOptions::progress_on_terminal). With --emit-ltm it writes the domain's LTM
/// schemata instead (0 written, 30 bad input, 31 an output that cannot be written). With --emit-world it plans as
/// ever and writes the problem's world for wm-run instead of the plan (hatp/world_export.hpp), a world without a
/// human script when no plan is found, and exits as planning would.

#include <ostream>
#include <string>

#include "saphari/core/exit_code.hpp"
#include "saphari/hatp/planner.hpp"
#include "saphari/plan/writer.hpp"

namespace saphari::hatp {

struct CommandOptions {
  std::string domain_path;
  std::string problem_path;
  std::string output_path = "-";  ///< "-": standard output
  std::string validate_path;      ///< when set, validate this plan instead of planning
  /// Write the LTM schemata of the domain (hatp/ltm_export.hpp) instead of planning; the problem is read and
  /// checked, nothing is planned. Excludes validate_path (std::invalid_argument when both are given).
  bool emit_ltm = false;
  /// Plan, then write the problem's world (hatp/world_export.hpp) with the humans' steps of the plan as its
  /// commented script, instead of the plan; without a plan, the world all the same. Excludes validate_path and
  /// emit_ltm (std::invalid_argument).
  bool emit_world = false;
  plan::PlanFormat format = plan::PlanFormat::Native;
  PlannerOptions planner;
  int verbosity = 0;  ///< -1 quiet (errors only), 0 normal, 1 verbose (search statistics)
  /// stderr is a terminal: draw a progress line while planning (hatp/progress.hpp; not when quiet). The app sets
  /// it; with it false, `err` receives exactly the same bytes however long the search takes.
  bool progress_on_terminal = false;
};

core::ExitCode run_command(const CommandOptions& options, std::ostream& err);

}  // namespace saphari::hatp
