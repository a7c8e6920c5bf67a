#include "saphari/hatp/command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

#include "saphari/core/atomic_file.hpp"
#include "saphari/core/diagnostic.hpp"
#include "saphari/hatp/ltm_export.hpp"
#include "saphari/hatp/progress.hpp"
#include "saphari/hatp/world_export.hpp"
#include "saphari/htn/hddl.hpp"
#include "saphari/plan/reader.hpp"
#include "saphari/plan/validator.hpp"

namespace saphari::hatp {
namespace {

void report_statistics(std::ostream& err, const SearchStatistics& s) {
  err << fmt::format(
      "hatp-plan: grounding {:.3f} s: {} facts, {} actions, {} methods, {} tasks ({} actions and {} methods "
      "before pruning)\n"
      "hatp-plan: search {:.3f} s: {} expanded, {} generated, {} duplicates, {} loops and {} dead ends pruned, "
      "depth {}, {} lifted binding candidates\n"
      "hatp-plan: peak memory {:.1f} MiB\n",
      s.grounding_seconds, s.ground_facts, s.ground_actions, s.ground_methods, s.ground_tasks, s.actions_before_pruning,
      s.methods_before_pruning, s.search_seconds, s.expanded, s.generated, s.duplicates, s.loops, s.dead_ends,
      s.max_depth, s.candidates, double(s.peak_memory_bytes) / (1024.0 * 1024.0));
  if (s.plans > 1 || s.bounded > 0) {
    err << fmt::format("hatp-plan: branch and bound: {} plans found, {} nodes pruned by the cost bound\n", s.plans,
                       s.bounded);
  }
  if (s.beliefs.believers > 0) {
    const htn::BeliefStatistics& b = s.beliefs;
    err << fmt::format(
        "hatp-plan: beliefs: {} believers, {} belief facts, {} perception instances ({} effects), {} actions and {} "
        "methods checked, {} communication actions\n",
        b.believers, b.belief_facts, b.perception_instances, b.perception_effects, b.wrapped_actions, b.checked_methods,
        b.communication_actions);
  }
  for (const std::string& name : s.shed) {
    err << fmt::format("hatp-plan: the {} search was dropped to stay within the memory limit\n", name);
  }
}

core::ExitCode validate_command(const CommandOptions& options, const htn::Domain& domain, const htn::Problem& problem,
                                std::ostream& err) {
  plan::Plan plan = plan::read_plan_file(options.validate_path);
  plan::ValidationOptions validation;
  validation.beliefs = options.planner.beliefs;
  plan::ValidationReport report = plan::validate(domain, problem, plan, validation);
  for (const core::Diagnostic& diagnostic : report.diagnostics) core::report(err, diagnostic);
  if (!report.valid()) {
    if (options.verbosity >= 0) {
      err << fmt::format("hatp-plan: {}: the plan is not valid ({} error{})\n", options.validate_path,
                         report.error_count, report.error_count == 1 ? "" : "s");
    }
    return core::ExitCode::BadInput;
  }
  if (options.verbosity >= 0) {
    err << fmt::format("hatp-plan: {}: valid plan of {} actions\n", options.validate_path, plan.actions.size());
  }
  return core::ExitCode::Success;
}

core::ExitCode emit_ltm_command(const CommandOptions& options, const htn::Domain& domain, std::ostream& err) {
  core::AtomicOutput output(options.output_path);
  write_ltm(output.stream(), domain, {.seed = options.planner.seed});
  output.commit();
  if (options.verbosity > 0) {
    err << fmt::format(
        "hatp-plan: LTM of {} written: schemata of {} methods, {} primitive behaviours\n", domain.name,
        std::count_if(domain.methods.begin(), domain.methods.end(), [](const htn::Method& m) { return !m.auxiliary; }),
        domain.actions.size());
  }
  return core::ExitCode::Success;
}

// The world of the problem, with the humans' script from the plan when one was found; `no_plan` (the planner's
// explanation) says why there is none otherwise. Written whatever the search gave, so that a problem the planner cannot
// solve yet still has a world to edit.
void write_world_output(core::AtomicOutput& output, const CommandOptions& options, const htn::Domain& domain,
                        const htn::Problem& problem, const plan::Plan* plan, std::string no_plan, std::ostream& err) {
  write_world(output.stream(), domain, problem, plan, {.seed = options.planner.seed, .no_plan = std::move(no_plan)});
  output.commit();
  if (options.verbosity > 0) {
    const WorldThings things = world_things(domain, problem);
    err << fmt::format("hatp-plan: world of {} written: {} locations, {} objects, {} agents ({} left out){}\n",
                       problem.name, things.locations.size(), things.objects.size(), things.agents.size(),
                       things.left_out.size(), plan != nullptr ? "" : ", no human script");
  }
}

}  // namespace

core::ExitCode run_command(const CommandOptions& options, std::ostream& err) {
  if (options.emit_ltm && !options.validate_path.empty()) {
    throw std::invalid_argument("hatp::run_command: emit_ltm and validate_path exclude each other");
  }
  if (options.emit_world && (options.emit_ltm || !options.validate_path.empty())) {
    throw std::invalid_argument("hatp::run_command: emit_world excludes emit_ltm and validate_path");
  }
  // The cost-bounded search of --mode optimal and anytime is a branch and bound over the ground model: the lifted
  // search, which never grounds, has no bound to prune by and no exhausted space to prove optimality from.
  // Refused before any file is read, as a flag that contradicts another.
  if (options.planner.strategy == SearchStrategy::Lifted && options.planner.mode != SearchMode::First &&
      options.validate_path.empty() && !options.emit_ltm) {
    err << fmt::format(
        "hatp-plan: error: --search lifted cannot seek the least costly plan: --mode {} runs a branch and bound over "
        "the ground model; leave out --search (or give depth-first), or use --mode first with the lifted search\n",
        options.planner.mode == SearchMode::Optimal ? "optimal" : "anytime");
    return core::ExitCode::BadUsage;
  }
  try {
    htn::Domain domain = htn::read_domain_file(options.domain_path);
    htn::Problem problem = htn::read_problem_file(options.problem_path, domain);
    if (options.emit_ltm) return emit_ltm_command(options, domain, err);
    if (!options.validate_path.empty()) return validate_command(options, domain, problem, err);

    if (options.planner.strategy == SearchStrategy::Lifted && options.planner.beliefs && !problem.beliefs.empty()) {
      err << fmt::format(
          "hatp-plan: error: --search lifted does not plan with beliefs, and {} gives belief states: "
          "choose another search, or plan without them (--no-beliefs)\n",
          options.problem_path);
      return core::ExitCode::BadUsage;
    }
    // Opened before planning, so that an output that cannot be written fails at once, not after the search.
    core::AtomicOutput output(options.output_path);
    PlannerOptions planner = options.planner;
    ProgressLine progress(err);  // cleared before anything else is written, and when an error unwinds
    if (options.progress_on_terminal && options.verbosity >= 0) {
      planner.on_progress = [&](const SearchProgress& p) { progress.update(progress_text(p)); };
    }
    if (planner.mode == SearchMode::Anytime && options.verbosity >= 0) {
      planner.on_better_plan = [&](const plan::Plan& better) {
        progress.clear();
        err << fmt::format("hatp-plan: plan of cost {} ({} actions)\n", plan::format_number(better.cost),
                           better.actions.size());
      };
    }
    PlanningResult result = plan(domain, problem, planner);
    progress.clear();
    if (options.verbosity > 0) report_statistics(err, result.statistics);
    const SearchStatistics& s = result.statistics;
    switch (result.status) {
      case PlanningStatus::Solved: {
        if (options.emit_world) {
          write_world_output(output, options, domain, problem, &*result.plan, "", err);
        } else {
          plan::write_plan(output.stream(), *result.plan, options.format);
          output.commit();
        }
        if (options.verbosity > 0) {
          err << fmt::format("hatp-plan: plan of {} actions found by {} search\n", result.plan->actions.size(),
                             s.solved_by);
        }
        // --mode optimal and anytime seek the least cost: a limit or a signal that stopped them before the proof
        // is a limit reached (exit 20), although the best plan found is written.
        bool unproven = options.planner.mode != SearchMode::First && !result.optimality_proven;
        if (options.verbosity >= 0 && options.planner.mode != SearchMode::First) {
          err << fmt::format(
              "hatp-plan: {}: plan of cost {}, {}\n", options.problem_path, plan::format_number(result.plan->cost),
              result.optimality_proven ? "proven optimal" : "best found, optimality " + result.plan->optimality);
        }
        return unproven ? core::ExitCode::LimitReached : core::ExitCode::Success;
      }
      case PlanningStatus::Unsolvable:
        if (options.verbosity >= 0)
          err << fmt::format("hatp-plan: {}: no plan: {}\n", options.problem_path, result.explanation);
        if (options.emit_world) {
          write_world_output(output, options, domain, problem, nullptr, result.explanation, err);
        }
        return core::ExitCode::NoResult;
      case PlanningStatus::LimitReached:
        if (options.verbosity >= 0) {
          err << fmt::format(
              "hatp-plan: {}: {} after {:.2f} s; explored {} nodes ({} duplicates, {} loops pruned, depth {}); "
              "no plan written\n",
              options.problem_path, result.explanation, s.grounding_seconds + s.search_seconds, s.expanded,
              s.duplicates, s.loops, s.max_depth);
        }
        if (options.emit_world) {
          write_world_output(output, options, domain, problem, nullptr, result.explanation, err);
        }
        return core::ExitCode::LimitReached;
    }
    return core::ExitCode::InternalError;
  } catch (const core::InputError& error) {
    core::report(err, error.diagnostic());
    return core::ExitCode::BadInput;
  } catch (const core::OutputError& error) {
    err << "hatp-plan: error: " << error.what() << '\n';
    return core::ExitCode::BadUsage;
  } catch (const std::bad_alloc&) {
    err << "hatp-plan: error: out of memory (try --memory to stop the search before this happens)\n";
    return core::ExitCode::LimitReached;
  }
}

}  // namespace saphari::hatp
