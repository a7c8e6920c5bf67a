#include "saphari/hatp/planner.hpp"

#include <chrono>
#include <memory>
#include <stdexcept>

#include "best_first.hpp"
#include "depth_first.hpp"
#include "lifted_search.hpp"
#include "portfolio.hpp"
#include "saphari/core/memory.hpp"
#include "saphari/htn/expression.hpp"
#include "saphari/htn/factoring.hpp"
#include "saphari/htn/grounding.hpp"
#include "saphari/plan/streams.hpp"

namespace saphari::hatp {
namespace {

// Expansions per turn of each search in the portfolio: small enough that the fastest one for a problem
// finishes nearly as early as it would alone, large enough that switching costs nothing. Turns are counted
// in nodes, never in time, so that the same inputs always give the same plan.
constexpr std::uint64_t slice = 512;

// Nodes (expanded plus generated) the lifted search gets before anything is ground: most problems whose
// plan it finds at all, it finds within this many (87 of the 193 it solves among the competition's within
// 1,024, 149 within 8,192), and a failed look costs a few milliseconds.
constexpr std::uint64_t quick_probe = 8 * 1024;

// The lifted search runs alone for this many nodes (expanded plus generated) before grounding starts: it
// solves the easy problems of domains whose ground model is large without paying for grounding.
constexpr std::uint64_t lifted_probe = 60'000;
// What a turn of the long probe counts for at least: a turn that paused in a long enumeration of bindings
// has spent its work without creating nodes.
constexpr std::uint64_t least_probe_turn = 4 * slice;

// Ground actions and methods (before pruning) beyond which grounding is abandoned for the lifted search: about
// 1 GiB of grounder memory on the competition domains.
constexpr std::size_t max_ground_instances = 1'500'000;

// A first grounding stops at this size, cheap enough to try on every problem: small problems then get the
// reachability verdict at once, and only larger ones pay for the lifted probe before grounding in full.
constexpr std::size_t small_ground_instances = 100'000;

using detail::Engine;

class LiftedEngine : public Engine {
 public:
  LiftedEngine(const htn::Domain& domain, const htn::Problem& problem, SearchStatistics& statistics,
               std::size_t visited_bytes)
      : domain_(domain),
        problem_(problem),
        statistics_(statistics),
        visited_bytes_(visited_bytes),
        search_(domain, problem, statistics, visited_bytes) {}
  detail::StepResult run(std::uint64_t nodes) override { return search_.run(nodes); }
  plan::Plan solution() const override { return search_.solution(); }
  const char* name() const override { return "lifted depth-first"; }
  bool complete() const override { return false; }
  detail::MemoryUse memory_use() const override { return search_.memory_use(); }
  std::unique_ptr<Engine> restarted() const override {
    return std::make_unique<LiftedEngine>(domain_, problem_, statistics_, visited_bytes_);
  }

 private:
  const htn::Domain& domain_;
  const htn::Problem& problem_;
  SearchStatistics& statistics_;
  std::size_t visited_bytes_;
  detail::LiftedSearch search_;
};

// A search over the ground model: DepthFirstSearch or BestFirstSearch.
template <typename Search>
class GroundEngine : public Engine {
 public:
  GroundEngine(const detail::SearchModel& model, SearchStatistics& statistics, std::size_t visited_bytes,
               const char* name, bool complete)
      : model_(model),
        statistics_(statistics),
        visited_bytes_(visited_bytes),
        search_(model, statistics, visited_bytes),
        name_(name),
        complete_(complete) {}
  detail::StepResult run(std::uint64_t nodes) override { return search_.run(nodes); }
  plan::Plan solution() const override { return detail::extract_plan(model_, search_.solution()); }
  const char* name() const override { return name_; }
  bool complete() const override { return complete_; }
  detail::MemoryUse memory_use() const override { return search_.memory_use(); }
  std::unique_ptr<Engine> restarted() const override {
    return std::make_unique<GroundEngine>(model_, statistics_, visited_bytes_, name_, complete_);
  }

 private:
  const detail::SearchModel& model_;
  SearchStatistics& statistics_;
  std::size_t visited_bytes_;
  Search search_;
  const char* name_;
  bool complete_;
};

std::string stop_explanation(core::StopReason reason, const char* while_doing) {
  std::string text = reason == core::StopReason::Interrupted ? std::string("interrupted by a signal")
                                                             : "stopped by the " + std::string(core::describe(reason));
  return text + while_doing;
}

// Branch and bound: depth first over the ground model, each plan's full cost (its actions' and its social
// rules' penalties) lowering the bound, until the space is exhausted (proven) or a limit stops it.
template <typename Finish, typename Progress>
PlanningResult optimize(detail::SearchModel& model, const htn::Domain& domain, const htn::Problem& problem,
                        const PlannerOptions& options, core::Budget& budget, PlanningResult& result, Finish& finish,
                        Progress& progress) {
  SearchStatistics& statistics = result.statistics;
  model.compute_min_cost();
  // Social rules look at the whole plan: two ways to the same state and task list may then differ in what
  // the rest costs, so only the action costs' bound prunes.
  detail::DepthFirstSearch search(model, statistics, options.memory_bytes / 8, {true, domain.rules.empty()});
  std::optional<plan::Plan> best;
  auto out_of_nodes = [&] { return options.max_nodes > 0 && statistics.expanded >= options.max_nodes; };
  for (;;) {
    progress(best ? std::optional<double>(best->cost) : std::nullopt);
    if (budget.exhausted_now() || out_of_nodes()) {
      result.node_limit = out_of_nodes();
      result.stop_reason = budget.stop_reason();
      result.explanation = result.node_limit ? "stopped by the node limit" : stop_explanation(budget.stop_reason(), "");
      if (!best) return finish(PlanningStatus::LimitReached);
      best->optimality = "not proven: " + result.explanation;
      result.plan = std::move(best);
      return finish(PlanningStatus::Solved);
    }
    std::uint64_t nodes = slice;
    if (options.max_nodes > 0) nodes = std::min(nodes, options.max_nodes - statistics.expanded);
    detail::StepResult step = search.run(nodes);
    if (step == detail::StepResult::Exhausted) break;
    if (step != detail::StepResult::Solved) continue;
    ++statistics.plans;
    plan::Plan found = detail::extract_plan(model, search.solution());
    found.seed = options.seed;
    plan::annotate_streams(domain, problem, found);
    if (!best || found.cost < best->cost - 1e-9) {
      best = std::move(found);
      statistics.solved_by = "branch-and-bound";
      if (options.on_better_plan) options.on_better_plan(*best);
    }
    search.continue_below(best->cost);
  }
  if (!best) {
    result.explanation = "the search space is exhausted: no refinement of the initial task network is executable";
    return finish(PlanningStatus::Unsolvable);
  }
  best->optimality = "proven";
  result.optimality_proven = true;
  result.plan = std::move(best);
  return finish(PlanningStatus::Solved);
}

}  // namespace

PlanningResult plan(const htn::Domain& domain, const htn::Problem& problem, const PlannerOptions& options) {
  htn::require_initial_network(problem);
  const bool with_beliefs = options.beliefs && !problem.beliefs.empty();
  if (with_beliefs && options.strategy == SearchStrategy::Lifted) {
    throw std::invalid_argument(
        "the lifted search does not plan with beliefs: choose another search, or ignore the "
        "problem's belief states");
  }
  if (options.strategy == SearchStrategy::Lifted && options.mode != SearchMode::First) {
    throw std::invalid_argument(
        "the lifted search cannot seek the least costly plan: modes optimal and anytime search the ground model");
  }
  core::Budget budget({options.timeout_seconds, options.memory_bytes});
  PlanningResult result;
  SearchStatistics& statistics = result.statistics;
  auto finish = [&](PlanningStatus status) -> PlanningResult {
    result.status = status;
    statistics.search_seconds = budget.elapsed_seconds() - statistics.grounding_seconds;
    statistics.peak_memory_bytes = core::peak_rss_bytes();
    return std::move(result);
  };
  auto solved = [&](const Engine& engine) {
    result.plan = engine.solution();
    result.plan->seed = options.seed;
    ++statistics.plans;
    if (plan::uses_hatp_extensions(domain)) plan::annotate_streams(domain, problem, *result.plan);
    statistics.solved_by = engine.name();
    return finish(PlanningStatus::Solved);
  };
  // Between turns: a report at most once per interval, the first after one interval.
  double last_progress = 0;
  auto progress = [&](std::optional<double> best_cost) {
    if (!options.on_progress) return;
    double now = budget.elapsed_seconds();
    if (now - last_progress < options.progress_interval_seconds) return;
    last_progress = now;
    options.on_progress({now, statistics.expanded, statistics.generated, best_cost});
  };
  auto out_of_nodes = [&] { return options.max_nodes > 0 && statistics.expanded >= options.max_nodes; };
  // Each turn is cut to what the node limit leaves, so that the limit is never overshot.
  auto turn = [&](std::uint64_t nodes) {
    return options.max_nodes > 0 ? std::min(nodes, options.max_nodes - statistics.expanded) : nodes;
  };
  auto limit_reached = [&](const char* while_doing) {
    if (out_of_nodes()) {
      result.node_limit = true;
      result.explanation = "stopped by the node limit";
    } else {
      result.stop_reason = budget.stop_reason();
      result.explanation = stop_explanation(result.stop_reason, while_doing);
    }
    return finish(PlanningStatus::LimitReached);
  };

  // Each search's visited set may hold an eighth of the memory limit: together they stay well inside it.
  const std::size_t visited_bytes = options.memory_bytes / 8;
  std::vector<std::unique_ptr<Engine>> engines;
  // Every search sees the domain with private parameters factored out: the ground ones for the size of the
  // ground model, the lifted one because a parameter bound later, when its subtask comes first, is a choice
  // that no longer multiplies the others' (the initial task network's parameters above all).
  const htn::FactoredModel factored = htn::factor_private_parameters(domain, problem);
  std::size_t ground_bytes = 0;
  htn::GroundModel ground;
  std::unique_ptr<detail::SearchModel> model;
  // Grounds within `max_instances`; false when the model is larger. Fills `model` and the ground engines.
  enum class Grounded { Yes, TooLarge, Stopped, Unsolvable };
  auto try_grounding = [&](std::size_t max_instances) {
    double start = budget.elapsed_seconds();
    try {
      ground = htn::ground(factored.domain, factored.problem, &budget, max_instances);
    } catch (const htn::GroundingStopped& stopped) {
      statistics.grounding_seconds += budget.elapsed_seconds() - start;
      return stopped.reason() == htn::GroundingStopped::Reason::TooLarge ? Grounded::TooLarge : Grounded::Stopped;
    }
    statistics.grounding_seconds += ground.statistics.seconds;
    if (with_beliefs) {
      double compile_start = budget.elapsed_seconds();
      statistics.beliefs = htn::compile_beliefs(ground);
      statistics.grounding_seconds += budget.elapsed_seconds() - compile_start;
    }
    statistics.ground_facts = ground.facts.size();
    statistics.ground_actions = ground.actions.size();
    statistics.ground_methods = ground.methods.size();
    statistics.ground_tasks = ground.tasks.size();
    statistics.actions_before_pruning = ground.statistics.actions_before_pruning;
    statistics.methods_before_pruning = ground.statistics.methods_before_pruning;
    if (ground.tasks[ground.root].methods.empty()) {
      result.explanation = "reachability analysis proves that the initial task network cannot be refined into actions";
      return Grounded::Unsolvable;
    }
    if (ground.goal_unsatisfiable) {
      result.explanation = "reachability analysis proves that the goal can never hold";
      return Grounded::Unsolvable;
    }
    model = std::make_unique<detail::SearchModel>(ground);
    ground_bytes = ground.memory_bytes();
    core::release_free_memory();  // the grounder's temporaries, freed but still resident
    if (options.strategy != SearchStrategy::BestFirst) {
      engines.push_back(std::make_unique<GroundEngine<detail::DepthFirstSearch>>(*model, statistics, visited_bytes,
                                                                                 "depth-first", false));
    }
    if (options.strategy != SearchStrategy::DepthFirst) {
      engines.push_back(std::make_unique<GroundEngine<detail::BestFirstSearch>>(*model, statistics, visited_bytes,
                                                                                "best-first", true));
    }
    return Grounded::Yes;
  };
  auto after_grounding = [&](Grounded grounded) -> std::optional<PlanningResult> {
    if (grounded == Grounded::Unsolvable) return finish(PlanningStatus::Unsolvable);
    if (grounded == Grounded::Stopped) return limit_reached(" while grounding");
    return std::nullopt;
  };

  if (options.mode != SearchMode::First) {
    Grounded grounded = try_grounding(max_ground_instances);
    if (auto done = after_grounding(grounded)) return std::move(*done);
    if (grounded == Grounded::TooLarge) {
      statistics.grounding_abandoned = true;
      result.explanation = "the ground model is too large for the cost-bounded search of --mode optimal or anytime";
      return finish(PlanningStatus::LimitReached);
    }
    engines.clear();  // the portfolio's searches are not used: one branch and bound
    return optimize(*model, domain, problem, options, budget, result, finish, progress);
  }

  // A cost or duration that reads the problem's function values must have them for every ground action that
  // reachability keeps, whatever search finds the plan: the grounder evaluates them all and refuses a missing
  // one (core::InputError), as --mode optimal always did. So such a domain is ground before the lifted probe,
  // which would otherwise return a plan whose own actions have their values, the problem unchecked. Only the
  // HATP domains read function values, and their ground models are small; none of the competition's does.
  // The plans found are the same: the searches do not depend on when the ground model was built.
  std::optional<Grounded> grounded_first;
  if (htn::reads_function_values(domain)) {
    if (options.strategy == SearchStrategy::Lifted) {
      try {
        htn::ground(factored.domain, factored.problem, &budget, max_ground_instances);  // to check, then dropped
      } catch (const htn::GroundingStopped& stopped) {
        if (stopped.reason() != htn::GroundingStopped::Reason::TooLarge) return limit_reached(" while grounding");
      }
    } else {
      grounded_first = try_grounding(max_ground_instances);
      if (auto done = after_grounding(*grounded_first)) return std::move(*done);
    }
  }

  // The lifted search, created first: a short probe before any grounding solves at once the problems it
  // finds quickly, for which grounding would cost more than their whole search.
  std::unique_ptr<LiftedEngine> lifted;
  bool lifted_exhausted = false;
  // Beliefs are compiled into the ground model only: with them the portfolio is the ground searches.
  const bool portfolio_with_lifted = options.strategy == SearchStrategy::Portfolio && !with_beliefs;
  if (options.strategy == SearchStrategy::Lifted || portfolio_with_lifted) {
    lifted = std::make_unique<LiftedEngine>(factored.domain, factored.problem, statistics, visited_bytes);
  }
  // Runs the lifted search alone for about `nodes` nodes. Generated nodes count too: a node with millions
  // of children (bindings of free variables) must not keep the probe from ever ending.
  auto probe = [&](std::uint64_t nodes, std::uint64_t least_turn) -> std::optional<PlanningResult> {
    for (std::uint64_t probed = 0; probed < nodes;) {
      progress(std::nullopt);
      if (budget.exhausted_now() || out_of_nodes()) return limit_reached("");
      std::uint64_t before = statistics.expanded + statistics.generated;
      detail::StepResult step = lifted->run(turn(std::min(slice, nodes - probed)));
      if (step == detail::StepResult::Solved) return solved(*lifted);
      if (step == detail::StepResult::Exhausted) {
        lifted_exhausted = true;
        return std::nullopt;
      }
      probed += std::max<std::uint64_t>(least_turn, statistics.expanded + statistics.generated - before);
    }
    return std::nullopt;
  };
  if (portfolio_with_lifted) {
    if (auto done = probe(quick_probe, slice)) return std::move(*done);
  }

  bool grounded_small = false;
  if (options.strategy != SearchStrategy::Lifted) {
    Grounded grounded = grounded_first
                            ? *grounded_first
                            : try_grounding(portfolio_with_lifted ? small_ground_instances : max_ground_instances);
    if (auto done = after_grounding(grounded)) return std::move(*done);
    grounded_small = grounded == Grounded::Yes;
    if (grounded == Grounded::TooLarge && !portfolio_with_lifted) {
      statistics.grounding_abandoned = true;
      // With beliefs only ground searches plan: the way out is planning without them.
      result.explanation = with_beliefs
                               ? "the ground model with beliefs is too large for the ground searches; "
                                 "try --no-beliefs (then --search portfolio or lifted)"
                               : "the ground model is too large for this search; try --search portfolio or lifted";
      return finish(PlanningStatus::LimitReached);
    }
  }
  if (portfolio_with_lifted && !grounded_small) {
    if (!lifted_exhausted) {
      if (auto done = probe(lifted_probe, least_probe_turn)) return std::move(*done);
    }
    // Ground in full, unless that was tried already (a model too large then is too large now).
    Grounded grounded = grounded_first ? *grounded_first : try_grounding(max_ground_instances);
    if (auto done = after_grounding(grounded)) return std::move(*done);
    statistics.grounding_abandoned = grounded == Grounded::TooLarge;
  }
  if (lifted && !lifted_exhausted) engines.insert(engines.begin(), std::move(lifted));

  // What the ground and search models leave of the memory limit (measured: about 1.5 times the ground
  // model's own count once the grounder's memory is released), less a sixth for everything else (measured on
  // Woodworking 25: the process held 250 MiB beyond what the searches count); at least a quarter of it.
  const std::size_t reserved = options.memory_bytes / 6 + ground_bytes * 3 / 2;
  detail::MemoryShedding shedding(reserved < options.memory_bytes * 3 / 4 ? options.memory_bytes - reserved
                                                                          : options.memory_bytes / 4);
  while (!engines.empty()) {
    if (!shedding.fit(engines, statistics.shed)) {
      result.stop_reason = core::StopReason::Memory;
      result.explanation = stop_explanation(result.stop_reason, "");
      return finish(PlanningStatus::LimitReached);
    }
    for (std::size_t i = 0; i < engines.size();) {
      progress(std::nullopt);
      if (budget.exhausted_now() || out_of_nodes()) return limit_reached("");
      detail::StepResult step = engines[i]->run(turn(slice));
      if (step == detail::StepResult::Solved) return solved(*engines[i]);
      if (step == detail::StepResult::Exhausted) {
        if (engines[i]->complete()) {
          result.explanation = "the search space is exhausted: no refinement of the initial task network is executable";
          return finish(PlanningStatus::Unsolvable);
        }
        // Loop detection prunes, so an exhausted depth-first search proves nothing while another goes on.
        engines.erase(engines.begin() + std::ptrdiff_t(i));
        continue;
      }
      ++i;
    }
  }
  result.explanation = "the depth-first search space (with loop pruning) is exhausted";
  return finish(PlanningStatus::Unsolvable);
}

}  // namespace saphari::hatp
