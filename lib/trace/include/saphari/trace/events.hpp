#pragma once
/// The events of a wm-run trace (DESIGN §4): what the executive did, one event per line of a JSON Lines file.
///
/// A trace file is one header line, then for every trial a TrialBegin, the trial's events in time order and a
/// TrialEnd. A batch (`wm-run --trials N`) writes its trials one after the other into one file; a batch split
/// over processes (`--trial-range A:B`) writes files whose trials metrics() merges by trial number.
///
/// Every event is a JSON object whose first key is "event" (its kind, below) and, after the header, whose
/// second key is "t" (virtual time in seconds). Keys come in the order of the struct's members; numbers are
/// rounded to 6 decimals (trace::round6) and printed in their shortest form, so that the same run gives the
/// same bytes on every machine. Node ids are stable: allocated in order from 1 within a trial, never reused.
///
///     trace::Writer writer(out);
///     writer.write(trace::Header{...});
///     writer.write(trace::TrialBegin{.t = 0, .trial = 0, .seed = 1});
///
/// Every event compares with == member by member (the reader's round trip gives equal events). Every member has
/// a default, so that a designated initializer may leave any out (-Wmissing-field-initializers stays quiet).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace saphari::trace {

/// The format name and version in the header line.
inline constexpr const char* trace_format = "saphari-trace";
inline constexpr int trace_format_version = 1;

/// x rounded to 6 decimals, the precision of every number in a trace.
double round6(double x);

struct Input {
  std::string role{};    ///< "ltm", "plan", "world", "config", "policy"
  std::string file{};    ///< as given on the command line
  std::string sha256{};  ///< of the file's bytes, lowercase hex

  bool operator==(const Input&) const = default;
};

struct Parameter {
  std::string name{};  ///< e.g. "k_p"
  double value = 0;

  bool operator==(const Parameter&) const = default;
};

/// The first line. "event":"header", then format, version, tool, tool_version, seed, trials (the batch's
/// first trial and count), inputs, parameters (in the order given).
struct Header {
  std::string format = trace_format;
  int version = trace_format_version;
  std::string tool = "wm-run";
  std::string tool_version{};
  std::uint64_t seed = 0;
  std::uint64_t first_trial = 0;
  std::uint64_t trial_count = 1;
  std::vector<Input> inputs{};
  std::vector<Parameter> parameters{};

  bool operator==(const Header&) const = default;
};

struct TrialBegin {
  double t = 0;
  std::uint64_t trial = 0;
  std::uint64_t seed = 0;  ///< the trial's own seed (batch seed + trial)

  bool operator==(const TrialBegin&) const = default;
};

/// Where an object, location or agent is at the start of a trial (after random placement) or when it moves.
struct Placement {
  double t = 0;
  std::string name{};
  std::string kind{};  ///< "object", "location", "robot", "human"
  double x = 0;
  double y = 0;

  bool operator==(const Placement&) const = default;
};

/// A change of the WM tree. op: "allocated" (a node enters, with its parent; 0 for the root), "expanded"
/// (its children came from the LTM; alternative = index of the schema clause), "removed" (reason: "accomplished",
/// "no-definition", "parent-removed", "plan-done", "failed"), "goal-bonus" (the node's subtree gained k_g).
struct NodeEvent {
  double t = 0;
  std::string op{};
  std::uint64_t node = 0;
  std::uint64_t parent = 0;
  std::string schema{};    ///< the instance, in the LTM's syntax: pick(robot1,'red-cube','spot-red')
  std::string kind{};      ///< "abstract" or "concrete"
  double emphasis = 1;     ///< the sub-schema's emphasis number
  std::string releaser{};  ///< releaser text (Releaser::text()), "TRUE" when always
  std::string detail{};    ///< op-specific: the removal reason, the alternative, the plan step ("red:1")

  bool operator==(const NodeEvent&) const = default;
};

/// One activation of a behaviour instance (its clock fired): its attentional state then.
struct Activation {
  double t = 0;
  std::string behaviour{};  ///< the instance: go(robot1,start,'spot-red')
  std::uint64_t node = 0;   ///< the released node carrying it with the highest mu (0 when none is released)
  double lambda = 1;
  double mu = 1;
  double e = 1;       ///< mu / lambda
  double period = 1;  ///< clipped 1/e
  bool released = false;
  std::optional<double> stimulus{};  ///< a, when the behaviour has one

  bool operator==(const Activation&) const = default;
};

struct Candidate {
  std::string behaviour{};
  std::uint64_t node = 0;
  double emphasis = 0;
  bool released = true;
  bool stimulated = false;  ///< bottom-up stimulated: lambda < 1

  bool operator==(const Candidate&) const = default;
};

/// A contention decision on a resource whose winner changed (or lost its hold): the released candidates, the
/// winner (empty with no candidate; an exact tie goes to the behaviour instantiated first), and how many
/// consecutive cycles it has held.
struct Contention {
  double t = 0;
  std::string resource{};  ///< "robot.action"
  std::vector<Candidate> candidates{};
  std::string winner{};
  int held = 0;

  bool operator==(const Contention&) const = default;
};

/// A behaviour instance sent to the world (it won its resource for the hold's cycles).
struct Dispatch {
  double t = 0;
  std::string behaviour{};
  std::uint64_t node = 0;
  std::string plan_step{};  ///< "red:1" when the node is a plan step, else empty

  bool operator==(const Dispatch&) const = default;
};

/// A dispatched behaviour ended. outcome: "done", "failed" (why in detail), "interrupted" (another won).
struct Completion {
  double t = 0;
  std::string behaviour{};
  std::uint64_t node = 0;
  std::string outcome{};
  std::string detail{};

  bool operator==(const Completion&) const = default;
};

/// A working-memory variable changed (situation assessment or a behaviour wrote it). Distances (`dist(a,b)`),
/// which change at every cycle while anything moves, are not traced.
struct WmvChange {
  double t = 0;
  std::string name{};  ///< red.present, dist(robot1,human1), hand.'red-cube'
  double value = 0;

  bool operator==(const WmvChange&) const = default;
};

/// Something the world did by itself: a scripted human action started or ended, an object moved by a human.
struct WorldEvent {
  double t = 0;
  std::string agent{};  ///< "human1"
  std::string what{};   ///< "move", "take", "leave", ...
  std::vector<std::string> arguments{};

  bool operator==(const WorldEvent&) const = default;
};

/// A supervision event. kind: "goal" (a task to achieve was allocated), "plan-step" (a plan action was matched to
/// a WM node: detail "red:1 node 7"), "substitution", "action-repair", "plan-repair", "plan-done".
struct Supervision {
  double t = 0;
  std::string kind{};
  std::string detail{};

  bool operator==(const Supervision&) const = default;
};

/// One plan step in a decision: a released plan action when a plan action was dispatched.
struct DecisionCandidate {
  std::string action{};     ///< the behaviour instance
  std::string plan_step{};  ///< "red:1"
  double emphasis = 0;
  bool stimulated = false;
  bool best = false;  ///< begins a minimal-total-path completion of every plan, each plan's order respected

  bool operator==(const DecisionCandidate&) const = default;
};

/// A dispatch of a plan action judged by the oracle (DESIGN §5): the candidates, the one selected, whether it
/// broke its plan's order (violation), the optimal completion's length before it (optimum) and the best
/// completion's length once it is taken (after, >= optimum; worse when after > optimum + 1e-6).
struct Decision {
  double t = 0;
  std::string selected{};
  std::vector<DecisionCandidate> candidates{};
  bool violation = false;
  bool worse = false;
  double optimum = 0;
  double after = 0;

  bool operator==(const Decision&) const = default;
};

/// One move of the dialogue manager (lib/dialogue): what it heard, what it now believes, what it does.
struct DialogueMove {
  double t = 0;
  /// The observation heard before this move ("speech=bring-glue,conf=high"); "" for the first move.
  std::string heard{};
  std::string belief{};    ///< the likeliest dialogue state after hearing it ("requested/bring-glue")
  double probability = 0;  ///< that state's probability
  std::string move{};      ///< the policy's action: "ask", "wait", "confirm/bring-glue", "execute/bring-glue"
  std::string task{};      ///< for an execute: the WM task allocated ("bring(glue,operator)"); otherwise ""
  bool surprise = false;   ///< what was heard was impossible under the model: the belief restarted from b0

  bool operator==(const DialogueMove&) const = default;
};

/// The end of a trial. outcome: "achieved" (every plan and task done), "stuck" (nothing released and work
/// left, and no replanning possible), "failed" (plan-level repair gave up: no plan from the state, or the
/// replans used up), "time-limit". path: metres the robot drove.
struct TrialEnd {
  double t = 0;
  std::uint64_t trial = 0;
  std::string outcome{};
  std::uint64_t dispatches = 0;
  double path = 0;
  std::uint64_t cycles = 0;

  bool operator==(const TrialEnd&) const = default;
};

/// Every TrialEnd.outcome the format knows, in the order the tables of trace-replay list them.
inline constexpr std::array<std::string_view, 4> trial_outcomes{"achieved", "stuck", "time-limit", "failed"};

using Event = std::variant<Header, TrialBegin, Placement, NodeEvent, Activation, Contention, Dispatch, Completion,
                           WmvChange, WorldEvent, Supervision, Decision, DialogueMove, TrialEnd>;

/// The "event" value of each kind: "header", "trial", "place", "node", "activation", "contention", "dispatch",
/// "complete", "wmv", "world", "supervision", "decision", "dialogue", "end".
const char* event_name(const Event& event);

}  // namespace saphari::trace
