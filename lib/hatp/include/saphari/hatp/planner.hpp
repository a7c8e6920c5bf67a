#pragma once
/// HATP, the planner: SHOP-style ordered refinement of the initial task network into actions.
///
/// The problem is grounded (htn/grounding.hpp), then searched in the space of progression nodes (state, list
/// of tasks still to do): the first task of the list is either an action, applied when its precondition
/// holds, or a compound task, replaced by the subtasks of one of its applicable methods. Two searches share
/// that space and run interleaved in one process, since neither dominates on the benchmarks:
///  - depth first, methods in the domain's order, with loop detection (a compound task met again in the same
///    state below itself is pruned) and memoisation of every (state, task list) node already explored;
///  - greedy best first on the number of actions the remaining tasks need at least (from the task
///    decomposition graph), with duplicate detection; complete where the space is finite.
/// The first plan found by either is returned.
///
///     hatp::PlannerOptions options;
///     options.timeout_seconds = 20;
///     hatp::PlanningResult result = hatp::plan(domain, problem, options);
///     if (result.status == hatp::PlanningStatus::Solved) plan::write_plan(out, *result.plan, format);
///
/// The plan is checked by nothing here: plan::validate is the independent check.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "saphari/core/budget.hpp"
#include "saphari/htn/beliefs.hpp"
#include "saphari/htn/model.hpp"
#include "saphari/plan/plan.hpp"

namespace saphari::hatp {

enum class SearchStrategy {
  Portfolio,   ///< lifted first for a few nodes, then all three interleaved (the default)
  DepthFirst,  ///< ground depth first in SHOP's order only
  BestFirst,   ///< ground greedy best first only
  Lifted,      ///< lifted depth first only, without grounding
};

/// What the search looks for: the first plan (the portfolio, fastest), or the least costly one by branch and
/// bound over the ground model, proven (Optimal) or the best found within the limits (Anytime). The branch and
/// bound is depth first whatever the strategy, except SearchStrategy::Lifted, which grounds nothing and so
/// cannot bound: Optimal or Anytime with it throws std::invalid_argument.
enum class SearchMode { First, Optimal, Anytime };

/// What the search has done so far, reported to PlannerOptions::on_progress.
struct SearchProgress {
  double seconds = 0;               ///< since planning started, grounding included
  std::uint64_t expanded = 0;       ///< nodes expanded, by every search together
  std::uint64_t generated = 0;      ///< successor nodes created
  std::optional<double> best_cost;  ///< the least cost of the plans found (modes Optimal and Anytime)
};

struct PlannerOptions {
  double timeout_seconds = 0;    ///< 0: none
  std::uint64_t max_nodes = 0;   ///< expanded search nodes; 0: none
  std::size_t memory_bytes = 0;  ///< resident memory; 0: none
  std::uint64_t seed = 0;        ///< recorded in the plan; the search itself is deterministic
  SearchStrategy strategy = SearchStrategy::Portfolio;
  SearchMode mode = SearchMode::First;
  /// Plans with the problem's belief states (htn/beliefs.hpp): a believer's actions need it to believe their
  /// preconditions, and communication actions are inserted where it does not. False (`--no-beliefs`): every
  /// agent is taken to know the true state. The lifted search does not plan with beliefs: with belief states
  /// the portfolio runs the ground searches only, and SearchStrategy::Lifted throws std::invalid_argument.
  bool beliefs = true;
  /// Called with each plan that costs less than every earlier one (modes Optimal and Anytime).
  std::function<void(const plan::Plan&)> on_better_plan;
  /// Called between turns of the search (every few hundred nodes), at most once per progress_interval_seconds
  /// and never before that much time has passed: a search that ends sooner reports nothing. Grounding is one
  /// step, not reported within. Timing decides only when it is called, never what the search does.
  std::function<void(const SearchProgress&)> on_progress;
  double progress_interval_seconds = 1;
};

enum class PlanningStatus {
  Solved,        ///< a plan was found
  Unsolvable,    ///< proven: reachability, or the whole search space explored
  LimitReached,  ///< time, nodes, memory or an interrupt stopped the search
};

struct SearchStatistics {
  std::uint64_t expanded = 0;    ///< nodes whose first task was refined or applied
  std::uint64_t generated = 0;   ///< successor nodes created
  std::uint64_t duplicates = 0;  ///< nodes pruned because they had been seen before
  std::uint64_t loops = 0;       ///< refinements pruned by loop detection
  std::uint64_t dead_ends = 0;   ///< nodes pruned because a goal literal could no longer be achieved
  std::uint64_t bounded = 0;     ///< nodes pruned by the cost bound (modes optimal and anytime)
  std::uint64_t plans = 0;       ///< plans found (more than one in modes optimal and anytime)
  std::uint64_t max_depth = 0;   ///< the longest refinement path explored
  std::uint64_t candidates = 0;  ///< lifted search: atoms and objects tried while binding method parameters
  double grounding_seconds = 0;
  double search_seconds = 0;
  std::size_t ground_facts = 0;
  std::size_t ground_actions = 0;
  std::size_t ground_methods = 0;
  std::size_t ground_tasks = 0;
  std::size_t actions_before_pruning = 0;  ///< what relaxed reachability and refinability kept, before the
  std::size_t methods_before_pruning = 0;  ///< top-down pruning from the initial task network
  std::size_t peak_memory_bytes = 0;
  bool grounding_abandoned = false;  ///< the ground model was too large: the lifted search went on alone
  std::string solved_by;             ///< "lifted depth-first", "depth-first" or "best-first"
  std::vector<std::string> shed;     ///< searches dropped to stay within the memory limit, in order
  htn::BeliefStatistics beliefs;     ///< what planning with beliefs added to the ground model
};

struct PlanningResult {
  PlanningStatus status = PlanningStatus::Unsolvable;
  std::optional<plan::Plan> plan;
  /// Modes Optimal and Anytime: the search space was exhausted, so no plan costs less than `plan`.
  bool optimality_proven = false;
  core::StopReason stop_reason = core::StopReason::None;  ///< when LimitReached and a budget stopped it
  bool node_limit = false;                                ///< when LimitReached by max_nodes
  std::string explanation;                                ///< why there is no plan, in a sentence for the user
  SearchStatistics statistics;
};

/// Plans for `problem`. Throws core::InputError for a problem the planner cannot take (no :htn, or a cost or
/// duration of a reachable ground action that reads a function value the problem does not give: checked before
/// any search, whatever the strategy and mode), and std::invalid_argument for SearchStrategy::Lifted on a problem
/// with belief states (unless beliefs is false) or with SearchMode::Optimal or Anytime.
PlanningResult plan(const htn::Domain& domain, const htn::Problem& problem, const PlannerOptions& options);

}  // namespace saphari::hatp
