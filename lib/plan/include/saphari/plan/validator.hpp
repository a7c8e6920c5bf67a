#pragma once
/// The independent plan validator: does a plan solve an HDDL problem?
///
/// It works on the lifted model (htn::Domain, htn::Problem) and shares no code with the planner's grounder
/// or search, so that a bug in one is not hidden by the same bug in the other. It checks:
///  - every action names a declared action, with the right number of arguments, all declared objects of the
///    parameters' types; executed in order from the initial state, every precondition holds (and, or, not,
///    imply, forall, exists, =) and the effects apply (conditional and universal effects: all conditions
///    are evaluated in the state before the action, then deletes are applied, then adds);
///  - the decomposition: every action and every task is the child of exactly one task or of root; no cycles;
///    each task is a declared compound task with arguments of its parameters' types, decomposed by a declared
///    method for that task; some binding of the method's variables (each ranging over the objects of its
///    type) unifies the method's task with the task and the method's subtasks one to one with the plan's
///    subtasks (listed in any order), the children's positions in the action sequence respect the method's
///    ordering, and the method's precondition holds in the state before the first action below the task
///    (for a task with no action below it: the state at the earliest position its siblings allow);
///  - root matches the problem's initial task network the same way (its `:constraints` act as the
///    precondition, in the initial state); without `:htn` the decomposition is not checked (a warning says
///    so when the plan has one);
///  - the goal holds in the final state;
///  - when the problem gives belief states (`:beliefs`) and ValidationOptions::beliefs is set: every believer
///    among an action's actors believes the action's precondition, its beliefs following the perception
///    rules, its own actions and the communication actions (beliefs.hpp); a believer that decides a method
///    (`:decided-by`) believes the method's precondition in the state where its truth is checked, for a binding
///    that makes it true too (a parameter only the precondition binds may take any value both true and
///    believed); communication actions may stand outside the decomposition, where the planner inserts them;
///  - the annotations the plan states (a native or JSON plan of a domain with HATP extensions; an IPC plan
///    states none): its cost, action cost, each social rule's penalty and its makespan, and each action's cost,
///    duration, start and end, against those recomputed from its actions alone (plan/streams.hpp, as the
///    planner annotates what it writes), within 1e-6 (the writers round to 6 decimals) plus 1e-9 of the number.
///    A stated number that differs is an error at the line that states it, e.g.
///    `p.plan:5:1: error: the plan states cost 1 but its actions and penalties cost 23.6`.
///
/// Execution stops at the first action that cannot be executed; later preconditions and the goal are then
/// not checked, and the decomposition is still checked without them. Diagnostics name the plan's ids and
/// carry the plan's locations, e.g.
/// `p01.plan:8:1: error: action 3 (drive truck-0 a b): precondition (road a b) does not hold`.
///
/// Nothing recurses over the plan (deep decomposition chains are walked with explicit stacks), and the
/// search for a method binding is bounded by ValidationOptions::max_binding_steps.
///
///     plan::ValidationReport report = plan::validate(domain, problem, plan);
///     for (const core::Diagnostic& d : report.diagnostics) core::report(std::cerr, d);
///     return report.valid() ? 0 : 1;
///
/// Not checked: the stated agents, streams and cross-stream links (they are not numbers a plan could be judged
/// cheaper by); plans of partially ordered methods are judged by the positions of the actions below each
/// subtask, not by interleavings with other tasks.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "saphari/core/diagnostic.hpp"
#include "saphari/htn/model.hpp"
#include "saphari/plan/plan.hpp"

namespace saphari::plan {

struct ValidationOptions {
  /// Errors listed in the report; beyond that they are counted and one note says how many were left out.
  std::size_t max_errors = 100;
  /// Candidate bindings tried per task before the validator gives up on it (an error, the plan is refused).
  std::uint64_t max_binding_steps = 1'000'000;
  /// Check the agents' beliefs (HATP perspective taking) when the problem gives belief states: every action of
  /// a believer, and every method it decides, must be believed possible by it. False: judge the plan on the
  /// true state alone (a plan made with `hatp-plan --no-beliefs`).
  bool beliefs = true;
};

struct ValidationReport {
  /// Errors, warnings and notes in the order found: first the plan's names and signatures, then the
  /// decomposition's structure, then everything that needs a state, in execution order, then the goal, then
  /// the tasks without actions that no parent could place (checked without a state), then the annotations.
  std::vector<core::Diagnostic> diagnostics;
  std::size_t error_count = 0;       ///< all errors, also those beyond max_errors
  std::size_t executed_actions = 0;  ///< actions applied before the first one that could not be

  bool valid() const noexcept { return error_count == 0; }
};

/// Validates `plan` for `problem` of `domain` (the problem read for that domain). Never throws for a bad
/// plan: everything wrong with it is in the report.
ValidationReport validate(const htn::Domain& domain, const htn::Problem& problem, const Plan& plan,
                          const ValidationOptions& options = {});

}  // namespace saphari::plan
