#pragma once
/// The plan model: what hatp-plan writes and wm-run, the validator and trace-replay read.
///
/// A Plan is the primitive actions in execution order, each with an id, and the decomposition that produced
/// them: the ids of the initial task network's tasks (`root`) and, for every abstract task, the method used
/// and the ids of its subtasks. This is the content of the competition's plan format (`==>` ... `<==`), so
/// that an IPC verifier can check what we write. Names are strings, kept exactly as declared in the domain,
/// so that a plan can be read without the planner's data structures. Actions and decompositions share one
/// space of ids.
///
///     plan::Plan plan = plan::read_plan(text, "p01.plan");
///     plan::ValidationReport report = plan::validate(domain, problem, plan);
///
/// The writers, the reader and the validator are in writer.hpp, reader.hpp and validator.hpp. The model
/// itself checks nothing: the reader refuses malformed files, the validator judges the content.

#include <cstdint>
#include <string>
#include <vector>

#include "saphari/core/diagnostic.hpp"

namespace saphari::plan {

using StepId = std::uint32_t;

/// One primitive action of the plan.
struct Action {
  StepId id = 0;
  std::string name;
  std::vector<std::string> arguments;
  // The HATP annotations (plan/streams.hpp computes them; meaningful when Plan::annotated):
  std::vector<std::string> actors{};  ///< the agents doing it: its streams (two for a joint action)
  double cost = 1;
  double duration = 1;
  double start = 0;  ///< in the earliest schedule
  double end = 1;
  std::vector<StepId> after{};      ///< cross-stream links: the other agents' actions it waits for, by id, ascending
  core::SourceLocation location{};  ///< where the reader found it; empty for a plan built in memory
  /// Where the reader found each number above; line 0 when the file does not state it (see Plan::states).
  core::SourceLocation cost_location{}, duration_location{}, start_location{}, end_location{};
};

/// What one social rule costs the plan.
struct RulePenalty {
  std::string rule;
  double penalty = 0;  ///< the rule's penalty times its measure (violations, waiting time, imbalance, links)
  core::SourceLocation location{};  ///< where the reader found it; empty for a plan built in memory
};

/// One agent's action stream: the ids of the actions it takes part in, in execution order.
struct Stream {
  std::string agent;
  std::vector<StepId> actions;
};

/// One abstract task of the decomposition and how it was refined.
struct Decomposition {
  StepId id = 0;
  std::string task;
  std::vector<std::string> arguments;
  std::string method;
  std::vector<StepId> subtasks;   ///< ids of actions or of other decompositions, in execution order
  core::SourceLocation location;  ///< where the reader found it; empty for a plan built in memory
};

struct Plan {
  std::string domain;           ///< the domain's name; empty when unknown (an IPC plan does not say)
  std::string problem;          ///< the problem's name; empty when unknown
  std::vector<Action> actions;  ///< in execution order
  std::vector<StepId> root;     ///< the initial task network's tasks, in execution order
  std::vector<Decomposition> decompositions;
  std::uint64_t seed = 0;  ///< written in the header

  // The HATP annotations, for a domain with agents, costs, durations or social rules:
  bool annotated = false;
  std::vector<Stream> streams;         ///< one per agent of the problem, in the problem's order
  double action_cost = 0;              ///< the sum of the action costs
  std::vector<RulePenalty> penalties;  ///< one per social rule of the domain, in its order
  double cost = 0;                     ///< action_cost plus the penalties
  double makespan = 0;                 ///< the end of the earliest schedule
  /// How the search ended: empty when it took the first plan; "proven" when it proved this plan of least cost;
  /// otherwise why it stopped before (e.g. "stopped by the time limit").
  std::string optimality;

  std::string file;                    ///< the file it was read from; empty for a plan built in memory
  core::SourceLocation root_location;  ///< where the reader found `root`
  /// Where the reader found `cost`, `action_cost` and `makespan`; line 0 when the file does not state them.
  core::SourceLocation cost_location, action_cost_location, makespan_location;

  /// Whether the plan states the number found at `location` (one of the locations above): a plan read from a
  /// file states what the file writes, a plan built in memory all of its annotations when it is annotated.
  bool states(const core::SourceLocation& location) const { return annotated && (file.empty() || location.line != 0); }
};

}  // namespace saphari::plan
