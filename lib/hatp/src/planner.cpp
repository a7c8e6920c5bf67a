#include "saphari/hatp/planner.hpp"

#include <chrono>
#include <memory>

#include "best_first.hpp"
#include "depth_first.hpp"
#include "saphari/htn/grounding.hpp"

namespace saphari::hatp {
namespace {

// Expansions per turn of each search in the portfolio: small enough that the faster one for a problem
// finishes nearly as early as it would alone, large enough that switching costs nothing.
constexpr std::uint64_t slice = 512;

}  // namespace

PlanningResult plan(const htn::Domain& domain, const htn::Problem& problem, const PlannerOptions& options) {
  core::Budget budget({options.timeout_seconds, options.memory_bytes});
  PlanningResult result;
  SearchStatistics& statistics = result.statistics;

  htn::GroundModel ground;
  try {
    ground = htn::ground(domain, problem, &budget);
  } catch (const htn::GroundingStopped&) {
    result.stop_reason = budget.stop_reason();
    result.explanation = result.stop_reason == core::StopReason::Interrupted
                             ? std::string("interrupted by a signal while grounding")
                             : "stopped by the " + std::string(core::describe(result.stop_reason)) + " while grounding";
    result.status = PlanningStatus::LimitReached;
    statistics.grounding_seconds = budget.elapsed_seconds();
    statistics.peak_memory_bytes = core::peak_rss_bytes();
    return result;
  }
  statistics.grounding_seconds = ground.statistics.seconds;
  statistics.ground_facts = ground.facts.size();
  statistics.ground_actions = ground.actions.size();
  statistics.ground_methods = ground.methods.size();
  statistics.ground_tasks = ground.tasks.size();
  auto finish = [&](PlanningStatus status) -> PlanningResult {
    result.status = status;
    statistics.search_seconds = budget.elapsed_seconds() - statistics.grounding_seconds;
    statistics.peak_memory_bytes = core::peak_rss_bytes();
    return std::move(result);
  };
  if (ground.tasks[ground.root].methods.empty()) {
    result.explanation = "reachability analysis proves that the initial task network cannot be refined into actions";
    return finish(PlanningStatus::Unsolvable);
  }
  if (ground.goal_unsatisfiable) {
    result.explanation = "reachability analysis proves that the goal can never hold";
    return finish(PlanningStatus::Unsolvable);
  }

  detail::SearchModel model(ground);
  std::unique_ptr<detail::DepthFirstSearch> depth_first;
  std::unique_ptr<detail::BestFirstSearch> best_first;
  if (options.strategy != SearchStrategy::BestFirst)
    depth_first = std::make_unique<detail::DepthFirstSearch>(model, statistics);
  if (options.strategy != SearchStrategy::DepthFirst)
    best_first = std::make_unique<detail::BestFirstSearch>(model, statistics);

  auto solved = [&](std::vector<detail::Decision> decisions, const char* by) {
    result.plan = detail::extract_plan(model, decisions);
    result.plan->seed = options.seed;
    statistics.solved_by = by;
    return finish(PlanningStatus::Solved);
  };
  while (depth_first || best_first) {
    if (budget.exhausted_now()) {
      result.stop_reason = budget.stop_reason();
      result.explanation = result.stop_reason == core::StopReason::Interrupted
                               ? std::string("interrupted by a signal")
                               : "stopped by the " + std::string(core::describe(result.stop_reason));
      return finish(PlanningStatus::LimitReached);
    }
    if (options.max_nodes > 0 && statistics.expanded >= options.max_nodes) {
      result.node_limit = true;
      result.explanation = "stopped by the node limit";
      return finish(PlanningStatus::LimitReached);
    }
    // Each search's turn is cut to what the node limit leaves, so that the limit is never overshot.
    auto turn = [&] {
      return options.max_nodes > 0 ? std::min(slice, options.max_nodes - statistics.expanded) : slice;
    };
    if (depth_first) {
      detail::StepResult step = depth_first->run(turn());
      if (step == detail::StepResult::Solved) return solved(depth_first->solution(), "depth-first");
      // Loop detection prunes, so an exhausted depth-first search proves nothing while best first goes on.
      if (step == detail::StepResult::Exhausted) {
        depth_first.reset();
        if (!best_first) {
          result.explanation = "the depth-first search space (with loop pruning) is exhausted";
          return finish(PlanningStatus::Unsolvable);
        }
      }
    }
    if (options.max_nodes > 0 && statistics.expanded >= options.max_nodes) continue;
    if (best_first) {
      detail::StepResult step = best_first->run(turn());
      if (step == detail::StepResult::Solved) return solved(best_first->solution(), "best-first");
      if (step == detail::StepResult::Exhausted) {
        result.explanation = "the search space is exhausted: no refinement of the initial task network is executable";
        return finish(PlanningStatus::Unsolvable);
      }
    }
  }
  return finish(PlanningStatus::Unsolvable);
}

}  // namespace saphari::hatp
