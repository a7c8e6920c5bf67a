#pragma once
/// Perspective taking (HATP): the agents' belief states compiled into the ground model, so that every ground
/// search plans with beliefs without knowing about them.
///
/// An agent with a belief state in the problem (`(:beliefs AGENT ...)`, a believer) does an action only when
/// the action's precondition holds in the true state and the agent believes it holds, and chooses a method
/// the domain says it decides (`:decided-by ?a`, e.g. where to fetch an item from) only when it believes the
/// method's precondition too: its belief of each fact these preconditions read is a pair of facts,
/// `believes f` and `believes-not f` (neither: it does not know). Other methods are the planner's choices and
/// read the true state only.
/// Beliefs start as the true initial state, but for the belief state's literals, and then change by what the
/// agents perceive and are told:
///  - an agent perceives the effects of its own actions;
///  - the domain's perception rules (`(:observe ...)`): whenever a rule's condition holds in the true state,
///    its observer's belief of its fact becomes the truth (the rules hold in the initial state too). Each
///    action carries, as conditional effects, the rule instances whose fact or condition it may change, their
///    conditions regressed through the action, since the search evaluates effect conditions before it;
///  - a communication action (`:informs (?hearer ?about)`) makes the hearer's beliefs of the facts naming
///    `about` agree with the truth.
/// The facts tracked for a believer are those its actions' preconditions read; the other beliefs cannot
/// change a plan.
///
/// Communication is inserted, not decomposed: every method subtask that is an action of a believer becomes a
/// wrapper task whose one method (BeliefRole::Wrapper) does (check, action); the check task's methods
/// (BeliefRole::Check) are `()`, when the believers already believe the precondition, then one per
/// communication action that can tell a believer actor about an object the precondition names and whose
/// facts it has wrong: (communication, check). A method decided by a believer gets such a check as its first
/// subtask (BeliefRole::Checked). So the search chooses between informing a human and a plan in which someone
/// else acts, by cost like any other choice. Plans show the communication actions outside the decomposition
/// (no task has them as subtasks).
///
///     htn::GroundModel model = htn::ground(domain, problem);
///     if (!problem.beliefs.empty()) htn::compile_beliefs(model);
///
/// Not modelled: beliefs about beliefs, and what an agent believes of a fact none of its actions and decided
/// methods reads.

#include <cstddef>

#include "saphari/htn/grounding.hpp"

namespace saphari::htn {

struct BeliefStatistics {
  std::size_t believers = 0;
  std::size_t belief_facts = 0;           ///< the `believes` and `believes-not` facts added
  std::size_t perception_instances = 0;   ///< ground instances of the perception rules, over tracked facts
  std::size_t wrapped_actions = 0;        ///< believers' actions given a belief check
  std::size_t checked_methods = 0;        ///< methods decided by a believer given a belief check
  std::size_t communication_actions = 0;  ///< ground communication actions added
  std::size_t perception_effects = 0;     ///< conditional effects added for perception
};

/// Compiles the problem's belief states into `model` (made by htn::ground from the same domain and problem).
/// Does nothing when the problem has no belief state. Throws core::InputError for a communication action whose
/// cost or duration cannot be computed, as the grounder does for other actions.
BeliefStatistics compile_beliefs(GroundModel& model);

}  // namespace saphari::htn
