#pragma once
/// What the executive did, per trial, from the events alone: `trace-replay summary`, for a person to read at a
/// glance.
///
///     trace::Summary s = trace::summarize(trace::read_trace_file("run.trace"));
///     trace::write_summary(std::cout, s);
///
/// Per trial (TrialBegin .. TrialEnd): how it ended, when, its dispatches and the robot's path; every plan of a
/// "goal" supervision event ("plan NAME (N steps)") with its steps done by the robot (a plan-step dispatch that
/// completed done, or a "substituted" step), done by others ("observed" with a plan step) and left; other goals
/// (tasks); the dialogue manager's moves (what it heard, the move, the likeliest state); substitutions (and when the
/// substitute completed the step), interruptions and failures (completions), repairs ("plan-repair", "action-repair");
/// the robot's dispatches in order (the timeline) and what it observed others do. A supervision kind it does not know
/// is counted and listed under its name, so that a new kind shows up before this summary learns it. It does not judge
/// the decisions (that is metrics.hpp) nor check the events (check.hpp): a detail it cannot parse is shown as it is.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "saphari/trace/events.hpp"
#include "saphari/trace/reader.hpp"

namespace saphari::trace {

/// One thing that happened at a time: an action and, for some, why or what followed.
struct SummaryItem {
  double t = 0;
  std::string what{};    ///< the action, or the supervision event's detail
  std::string detail{};  ///< a completion's detail, an observed action's plan step ("p:3"), a repair's kind

  bool operator==(const SummaryItem&) const = default;
};

/// A plan of the trial and how far its steps went.
struct PlanSummary {
  std::string name{};
  std::optional<std::uint64_t> steps{};  ///< from its goal event; unknown when only a step names the plan
  std::uint64_t by_robot = 0;            ///< done by a dispatch of the step, or by a substitute
  std::uint64_t substituted = 0;         ///< of by_robot, those done by a substitute
  std::uint64_t by_others = 0;           ///< observed done by another agent
  std::optional<double> done_at{};       ///< the "plan-done" event's time

  /// Steps neither done by the robot nor observed (0 when steps is unknown).
  std::uint64_t left() const;
  bool operator==(const PlanSummary&) const = default;
};

/// A behaviour that is no plan step took the robot from a plan step ("substitution": "A for B (P:K); watching C").
struct Substitution {
  double t = 0;
  std::string substitute{};         ///< A
  std::string replaced{};           ///< B
  std::string plan_step{};          ///< P:K
  std::string watching{};           ///< C: the other agents' actions now watched instead (may be empty)
  std::optional<double> done_at{};  ///< when "substituted" said the step was done by the substitute

  bool operator==(const Substitution&) const = default;
};

/// A dispatch of the robot and how it ended.
struct TimelineEntry {
  double t = 0;
  std::string behaviour{};
  std::string plan_step{};  ///< empty when no plan step
  std::string outcome{};    ///< the completion's: "done", "failed", "interrupted"; empty when none came

  bool operator==(const TimelineEntry&) const = default;
};

struct TrialSummary {
  std::string file{};  ///< the input it came from (its name in diagnostics)
  std::uint64_t trial = 0;
  std::uint64_t seed = 0;
  std::string outcome{};  ///< TrialEnd's: "achieved", "stuck", "time-limit"
  double end = 0;         ///< TrialEnd's time, seconds
  std::uint64_t dispatches = 0;
  double path = 0;                       ///< metres the robot drove
  std::vector<std::string> tasks{};      ///< goals that are no plan, in order
  std::vector<PlanSummary> plans{};      ///< in the order their goals (or first steps) came
  std::vector<DialogueMove> dialogue{};  ///< the dialogue manager's moves, in order
  std::vector<Substitution> substitutions{};
  std::vector<SummaryItem> interruptions{};  ///< what: the behaviour, detail: why
  std::vector<SummaryItem> failures{};       ///< what: the behaviour, detail: why
  std::vector<SummaryItem> repairs{};        ///< what: the event's detail, detail: "plan" or "action"
  std::vector<TimelineEntry> timeline{};     ///< every dispatch, in order
  std::uint64_t monitored = 0;               ///< other agents' actions watched ("monitor" events)
  std::vector<SummaryItem> observed{};       ///< what: the action, detail: its plan step or empty
  /// What the humans came to believe and the actions they could not do, from the world's events `believes`,
  /// `diverges`, `agrees` and `blocked`: what: the human, detail: "believes glue-bottle at shelf" (or "believes
  /// robot1 holds glue-bottle", "believes glue-bottle elsewhere", "does not know where glue-bottle is"),
  /// "diverges on glue-bottle", "agrees on glue-bottle", "blocked: glue-bottle".
  std::vector<SummaryItem> humans{};
  std::map<std::string, std::vector<SummaryItem>> other{};  ///< unknown supervision kinds: what = detail

  bool operator==(const TrialSummary&) const = default;
};

struct Summary {
  std::vector<TrialSummary> trials{};  ///< in input order, then file order

  bool operator==(const Summary&) const = default;
};

/// Builds a summary from events, streamed, one input after another.
class SummaryBuilder {
 public:
  /// Adds one event of the input named `file`. The events must be structured as the reader guarantees (trials
  /// that begin and end); std::invalid_argument otherwise.
  void add(const Event& event, const std::string& file);
  /// The trials added so far (a trial not yet ended is left out).
  const Summary& result() const { return summary_; }

 private:
  PlanSummary& plan(const std::string& name);
  void count_step(const std::string& plan_step, bool by_robot, bool substituted);

  Summary summary_;
  std::optional<TrialSummary> open_;
  std::map<std::uint64_t, std::size_t> running_;     // node -> its dispatch in open_->timeline
  std::map<std::string, std::size_t> substituting_;  // plan step -> its substitution
  std::set<std::string> steps_done_;                 // plan steps counted (each step counts once)
  std::set<std::string> locations_;                  // the trial's locations (its placements)
};

/// The summary of one trace in memory.
Summary summarize(const Trace& trace);

/// The summary of trace files, streamed, in the order given. Throws core::InputError.
Summary summarize_files(const std::vector<std::string>& paths);

struct SummaryOptions {
  std::size_t max_entries = 12;  ///< per list (timeline, observed, interruptions, ...); 0: no limit
  std::size_t width = 100;       ///< lists wrap before this column (an entry is never split)
  bool show_files = false;       ///< name the input before each trial (several inputs)
};

/// Writes one block per trial (blank lines between) and, when there are several trials, a last line that
/// counts them by outcome: "3 trials: achieved 2, stuck 1, time-limit 0" (then any other outcome by name).
/// Times and metres with 2 decimals. Deterministic: the same summary gives the same bytes.
void write_summary(std::ostream& out, const Summary& summary, const SummaryOptions& options = {});

/// The same summary as one JSON document, for programs: `{"format": "saphari-summary", "version": 1, "trials":
/// [...]}`, every trial with every list whole (no max_entries), keys in a fixed order, numbers rounded to 6
/// decimals (as in a trace), one line.
void write_summary_json(std::ostream& out, const Summary& summary);

}  // namespace saphari::trace
