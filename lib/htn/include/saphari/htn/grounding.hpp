#pragma once
/// Grounding: the lifted model instantiated over the problem's objects, with reachability pruning.
///
/// Three phases. Bottom-up, as a Datalog fixpoint over the delete relaxation: an action is reachable when the
/// positive atoms of its precondition are reachable facts; a parameter that no such atom binds stays open (an
/// action pattern), and a ground action is made only when a method uses it. Top-down, demand: the initial task
/// network asks for task instances, and each method of a demanded task passes demand to its compound subtasks,
/// as patterns in which what the method does not bind (through its task, its precondition and its primitive
/// subtasks) stays open rather than ranging over its type. Bottom-up again, refinement: a ground method exists
/// when all its subtasks are refinable (reachable actions, or tasks with a ground method) and its task instance
/// matches a demand pattern. Demand alone enumerated products of free variables (millions of Woodworking
/// methods); refinement alone grounded for task instances nobody asks for (up to 30 times more methods).
/// Last, it keeps what the root reaches, evaluates static predicates and equality away, and numbers what is
/// left densely. Run it on htn::factor_private_parameters' output to keep independent choices from multiplying.
///
///     htn::GroundModel model = htn::ground(domain, problem);
///     // model.tasks[model.root].methods: ways to refine the initial task network
///
/// Facts are the fluent atoms only (static predicates are decided at grounding time). The problem's initial
/// task network becomes the single method of an artificial root task, so the search starts from one task.
/// Partially ordered method bodies are linearised in their topological order (see TaskNetwork::order),
/// which keeps every plan found valid.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "saphari/core/budget.hpp"
#include "saphari/htn/model.hpp"

namespace saphari::htn {

using FactId = std::uint32_t;
using GroundTaskId = std::uint32_t;
using GroundActionId = std::uint32_t;
using GroundMethodId = std::uint32_t;

/// A ground formula that is not a plain conjunction of literals (from or, exists, forall, imply).
struct GroundFormula {
  enum class Kind : std::uint8_t { True, False, Fact, Not, And, Or };
  Kind kind = Kind::True;
  FactId fact = 0;                      ///< Kind::Fact
  std::vector<std::uint32_t> children;  ///< indices into GroundModel::formulas
};

/// A condition: the conjunction of the literals and, when `residual` is set, of that formula too.
struct GroundCondition {
  std::vector<FactId> positive;
  std::vector<FactId> negative;
  std::uint32_t residual = none;  ///< index into GroundModel::formulas, or none
};

struct ConditionalEffect {
  GroundCondition condition;
  FactId fact = 0;
  bool add = true;
};

struct GroundAction {
  ActionId lifted = 0;
  std::vector<ObjectId> arguments;  ///< the action's parameters
  GroundTaskId task = 0;
  GroundCondition precondition;
  std::vector<FactId> add;
  std::vector<FactId> del;
  std::vector<ConditionalEffect> conditional;
};

/// What a method added by htn::compile_beliefs stands for; neither is shown in a plan as a decomposition.
enum class BeliefRole : std::uint8_t {
  None,     ///< a method of the domain (or the root's)
  Wrapper,  ///< subtasks (check, action): the action takes the place of the wrapper task in the plan
  Check,    ///< subtasks () or (communication action, check): the communication action stands alone in the plan
  Checked,  ///< a domain method decided by a believer: its first subtask, a belief check, is not shown
};

struct GroundMethod {
  MethodId lifted = 0;              ///< htn::none for the root's method and the belief methods
  std::vector<ObjectId> arguments;  ///< the method's parameters
  GroundTaskId task = 0;
  GroundCondition precondition;
  std::vector<GroundTaskId> subtasks;  ///< in execution order
  BeliefRole belief_role = BeliefRole::None;
};

struct GroundTask {
  TaskId lifted = 0;  ///< htn::none for the artificial root
  std::vector<ObjectId> arguments;
  bool primitive = false;
  GroundActionId action = none;         ///< when primitive
  std::vector<GroundMethodId> methods;  ///< when compound
};

/// A fact of an agent's belief (htn::compile_beliefs): `agent` believes that `fact` holds (believed_true) or
/// that it does not. Neither of the two facts of a pair holding means the agent does not know.
struct BeliefFact {
  ObjectId agent = 0;
  FactId fact = 0;
  bool believed_true = true;
};

struct GroundingStatistics {
  std::size_t reachable_facts = 0;  ///< fluent facts of the relaxed reachability fixpoint
  std::size_t actions_before_pruning = 0;
  std::size_t methods_before_pruning = 0;
  double seconds = 0;
};

struct GroundModel {
  const Domain* domain = nullptr;
  const Problem* problem = nullptr;
  std::vector<GroundAtom> facts;  ///< fact id -> atom
  std::vector<FactId> initial_state;
  std::vector<GroundAction> actions;
  std::vector<GroundMethod> methods;
  std::vector<GroundTask> tasks;
  std::vector<GroundFormula> formulas;
  GroundTaskId root = 0;  ///< the artificial task whose methods are the initial task networks
  GroundCondition goal;
  /// Each action's cost (HATP), never negative; empty when every action costs 1 (a domain without costs), so
  /// that the competition's domains pay nothing for it. Durations and actors matter to the plan's streams
  /// only (plan/streams.hpp): the grounder checks the durations and keeps neither.
  std::vector<double> action_costs;
  double action_cost(GroundActionId a) const { return action_costs.empty() ? 1 : action_costs[a]; }
  bool goal_unsatisfiable = false;  ///< the goal is false whatever the state (e.g. an unreachable fact)
  /// Facts from first_belief_fact on are the agents' beliefs (htn::compile_beliefs), described here in order;
  /// their atoms in `facts` are placeholders with predicate htn::none. No belief facts: first_belief_fact is
  /// facts.size().
  FactId first_belief_fact = 0;
  std::vector<BeliefFact> belief_facts;
  GroundingStatistics statistics;

  /// What the model holds, counted from its vectors' sizes (with a malloc chunk's overhead per vector):
  /// deterministic, unlike the resident size, so that decisions made on it keep outputs reproducible.
  std::size_t memory_bytes() const;

  /// `name arg1 arg2` of a ground task, as the plan files print it.
  std::string task_name(GroundTaskId task) const;
  std::string fact_name(FactId fact) const;
};

/// Thrown when the budget given to ground() ran out (time, memory or a stop request) before it finished, or
/// when the model grew beyond the size it was allowed.
class GroundingStopped : public std::runtime_error {
 public:
  enum class Reason { Budget, TooLarge };
  explicit GroundingStopped(Reason reason)
      : std::runtime_error(reason == Reason::Budget ? "grounding stopped by its budget" : "ground model too large"),
        reason_(reason) {}
  Reason reason() const noexcept { return reason_; }

 private:
  Reason reason_;
};

/// Grounds `problem`. The result's tasks[root].methods is empty when reachability proves that the initial
/// task network cannot be refined into actions. Throws core::InputError for a problem without an :htn, and
/// GroundingStopped when `budget` (if any) runs out or when more than `max_instances` ground actions and
/// methods (before pruning; 0: no limit) would be built.
GroundModel ground(const Domain& domain, const Problem& problem, core::Budget* budget = nullptr,
                   std::size_t max_instances = 0);

/// Whether condition holds in a state given as a membership test (used by the searches and tests).
template <typename Holds>
bool satisfied(const GroundModel& model, const GroundCondition& condition, Holds&& holds);

}  // namespace saphari::htn

// ---- implementation of the template ------------------------------------------------------------------

namespace saphari::htn {

namespace detail {
template <typename Holds>
bool evaluate_formula(const GroundModel& model, std::uint32_t index, Holds& holds) {
  const GroundFormula& f = model.formulas[index];
  switch (f.kind) {
    case GroundFormula::Kind::True: return true;
    case GroundFormula::Kind::False: return false;
    case GroundFormula::Kind::Fact: return holds(f.fact);
    case GroundFormula::Kind::Not: return !evaluate_formula(model, f.children[0], holds);
    case GroundFormula::Kind::And:
      for (std::uint32_t c : f.children) {
        if (!evaluate_formula(model, c, holds)) return false;
      }
      return true;
    case GroundFormula::Kind::Or:
      for (std::uint32_t c : f.children) {
        if (evaluate_formula(model, c, holds)) return true;
      }
      return false;
  }
  return false;
}
}  // namespace detail

template <typename Holds>
bool satisfied(const GroundModel& model, const GroundCondition& condition, Holds&& holds) {
  for (FactId f : condition.positive) {
    if (!holds(f)) return false;
  }
  for (FactId f : condition.negative) {
    if (holds(f)) return false;
  }
  return condition.residual == none || detail::evaluate_formula(model, condition.residual, holds);
}

}  // namespace saphari::htn
