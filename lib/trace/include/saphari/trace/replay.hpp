#pragma once
/// `trace-replay replay`: runs the world's discrete state forward from a trace's own actions and checks that the
/// working-memory variables the trace recorded follow it. trace-replay links no motion planner, so this is the
/// symbolic part of the world: who holds which object (`O.A`, `hand.O`), the slots' flags (`S.cleaned`, `S.pasted`,
/// `S.installed`) and the location a finished go or look left the robot at (`R.at(L)`). The state starts from the
/// trial's first recorded values; the robot's completed behaviours, read by kind and argument roles through the
/// behaviour table (saphari/behaviour/table.hpp), and the humans' world events (took, received, gave, placed,
/// worked) change it; every recorded value must agree with it once no action on its part of the world is under
/// way, within one and a half cycles (the header's `tick`).
///
///     trace::ReplayReport report = trace::replay_file("run.trace");
///     for (const core::Diagnostic& d : report.errors) core::report(std::cerr, d);

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "saphari/core/diagnostic.hpp"

namespace saphari::trace {

struct ReplayReport {
  std::vector<core::Diagnostic> errors;  ///< each at the recorded value's line, with a note at the action
  std::uint64_t trials = 0;
  std::uint64_t actions = 0;  ///< actions replayed
  std::uint64_t checked = 0;  ///< recorded values of those facts compared
  bool consistent() const { return errors.empty(); }
};

/// Streams the trace. Throws core::InputError for a malformed one.
ReplayReport replay_file(const std::string& path, std::size_t max_errors = 100);

}  // namespace saphari::trace
