#pragma once
/// The progress line hatp-plan draws on a terminal while it searches: one line on stderr, rewritten in place.
///
/// The planner reports a SearchProgress between turns of its search, at most once per
/// PlannerOptions::progress_interval_seconds (the mechanism of dialogue-solve's solver: a callback the
/// library calls, a line the command draws). ProgressLine draws them: each update returns to the start of the
/// line (`\r`) and writes over the previous one, padded with spaces where it was longer; clear() blanks it, so
/// that a message or the end of the run leaves no half line behind. The command draws it only when stderr is a
/// terminal: written to a file or a pipe, stderr is the same bytes with or without it.
///
///     hatp::ProgressLine line(std::cerr);
///     options.on_progress = [&](const hatp::SearchProgress& p) { line.update(hatp::progress_text(p)); };
///     hatp::plan(domain, problem, options);
///     line.clear();
///
/// Not here: timing. What is drawn depends only on the reports it is given.

#include <cstddef>
#include <ostream>
#include <string>

#include "saphari/hatp/planner.hpp"

namespace saphari::hatp {

/// `hatp-plan: 12 s, 1520000 nodes expanded, 3041000 generated, best cost 23.6` (the cost when a plan is known).
std::string progress_text(const SearchProgress& progress);

/// One line of `out`, rewritten in place (see the file comment). Clears itself when destroyed.
class ProgressLine {
 public:
  explicit ProgressLine(std::ostream& out) : out_(out) {}
  ~ProgressLine() { clear(); }
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// Draws `text` over the line drawn before, and flushes.
  void update(const std::string& text);
  /// Blanks the line drawn, if any, and leaves the cursor at its start; nothing when none is drawn.
  void clear();

 private:
  std::ostream& out_;
  std::size_t width_ = 0;  // of the line on the terminal; 0 when none is drawn
};

}  // namespace saphari::hatp
