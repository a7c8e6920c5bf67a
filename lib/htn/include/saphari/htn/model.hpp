#pragma once
/// The lifted HTN model: an HDDL domain and problem as declared, with every name resolved to an index.
///
/// A Domain holds types, constants, predicates, tasks (primitive and compound), actions and methods; a
/// Problem holds the objects (the domain's constants first), the initial state, the initial task network and
/// an optional goal. Names are kept exactly as declared, since the competition's verifier is case sensitive.
/// Variables are indices into the enclosing schema's variable table (parameters first, then variables bound by
/// quantifiers), so formulas carry no strings.
///
///     htn::Domain domain = htn::read_domain(text, "domain.hddl");
///     htn::Problem problem = htn::read_problem(problem_text, "p01.hddl", domain);
///
/// This module does not ground or search: see htn/grounding.hpp and lib/hatp.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "saphari/core/diagnostic.hpp"

namespace saphari::htn {

using TypeId = std::uint32_t;
using ObjectId = std::uint32_t;
using PredicateId = std::uint32_t;
using TaskId = std::uint32_t;
using ActionId = std::uint32_t;
using MethodId = std::uint32_t;
using VariableIndex = std::uint32_t;
using FunctionId = std::uint32_t;
using RuleId = std::uint32_t;

inline constexpr std::uint32_t none = UINT32_MAX;

struct Type {
  std::string name;
  std::vector<TypeId> parents;  ///< direct supertypes; `object` has none
  core::SourceLocation location;
};

struct Object {
  std::string name;
  std::vector<TypeId> types;  ///< declared types (several for `- (either a b)`)
  core::SourceLocation location;
};

struct Variable {
  std::string name;  ///< with its '?'
  TypeId type = 0;
};

struct Predicate {
  std::string name;
  std::vector<TypeId> parameter_types;
  core::SourceLocation location;
};

/// An argument: a variable of the enclosing schema or an object (constant).
struct Term {
  enum class Kind : std::uint8_t { Variable, Object };
  Kind kind = Kind::Object;
  std::uint32_t index = 0;  ///< VariableIndex or ObjectId

  static Term variable(VariableIndex v) { return {Kind::Variable, v}; }
  static Term object(ObjectId o) { return {Kind::Object, o}; }
  bool is_variable() const { return kind == Kind::Variable; }
  friend bool operator==(const Term&, const Term&) = default;
};

struct Atom {
  PredicateId predicate = 0;
  std::vector<Term> arguments;
};

/// A precondition or goal formula.
struct Formula {
  enum class Kind : std::uint8_t { True, Atom, Equal, Not, And, Or, Imply, Forall, Exists };
  Kind kind = Kind::True;
  Atom atom;                         ///< Kind::Atom
  Term left, right;                  ///< Kind::Equal
  std::vector<Formula> children;     ///< Not: 1, Imply: 2 (if, then), Forall/Exists: 1 (the body)
  std::vector<VariableIndex> bound;  ///< Forall/Exists: the quantified variables
  core::SourceLocation location;
};

/// A numeric function of the domain (`:functions`). Static: its values are given in the problem's `:init` as
/// `(= (f a b) 3.5)` and no action changes them. `total-cost` is not one: actions name it only to say their
/// cost (`(increase (total-cost) EXPR)`).
struct Function {
  std::string name;
  std::vector<TypeId> parameter_types;
  core::SourceLocation location;
};

/// A numeric expression over an action's parameters: a number, a function term, or an arithmetic operation.
struct Expression {
  enum class Kind : std::uint8_t { Number, Function, Add, Subtract, Multiply, Divide };
  Kind kind = Kind::Number;
  double number = 0;                 ///< Kind::Number
  FunctionId function = 0;           ///< Kind::Function
  std::vector<Term> arguments;       ///< Kind::Function
  std::vector<Expression> children;  ///< the operands: Add and Multiply 2 or more, Subtract 1 (negation) or 2, Divide 2
  core::SourceLocation location;
};

/// One literal of a normalised effect: `forall (bound) (when condition (not)? atom)`.
struct Effect {
  std::vector<VariableIndex> bound;  ///< universally quantified variables, empty for a plain literal
  Formula condition;                 ///< Kind::True for an unconditional effect
  Atom atom;
  bool negative = false;
};

/// A task name with typed parameters. Every action is also a primitive task of the same name.
struct Task {
  std::string name;
  std::vector<TypeId> parameter_types;
  bool primitive = false;
  ActionId action = none;  ///< when primitive
  bool auxiliary = false;  ///< added by htn::factor_private_parameters, never shown in a plan
  core::SourceLocation location;
};

struct Action {
  std::string name;
  TaskId task = 0;
  std::vector<Variable> variables;  ///< parameters first, then quantified variables
  std::uint32_t parameter_count = 0;
  Formula precondition;
  std::vector<Effect> effects;
  /// The agents doing it (HATP): the parameters of `:actors (?a ?b)` when given (a joint action such as a
  /// handover names two), else the first parameter of an agent type; empty in a domain without agents.
  std::vector<VariableIndex> actors;
  std::optional<Expression> cost;      ///< `(increase (total-cost) EXPR)` in the effect; none: the default cost
  std::optional<Expression> duration;  ///< `:duration EXPR`; none: 1
  /// A communication action (HATP perspective taking, `:informs (?hearer ?about)`): besides its cost it
  /// changes no fact; it makes the hearer's belief of every fact naming the `about` object agree with the true
  /// state. It belongs to no method: the planner inserts it before an action of the hearer that needs it.
  struct Communication {
    VariableIndex hearer = 0;
    VariableIndex about = 0;
  };
  std::optional<Communication> communication;
  core::SourceLocation location;
};

struct Subtask {
  std::string label;  ///< the id written in the method (`task0`), empty when none was given
  TaskId task = 0;
  std::vector<Term> arguments;
  core::SourceLocation location;
};

/// A task network: subtasks with ordering constraints, as in a method body or the problem's :htn.
struct TaskNetwork {
  std::vector<Variable> variables;  ///< the network's parameters, then quantified variables
  std::uint32_t parameter_count = 0;
  std::vector<Subtask> subtasks;                                   ///< in the order written
  std::vector<std::pair<std::uint32_t, std::uint32_t>> orderings;  ///< (before, after) subtask indices
  Formula constraints;  ///< `:constraints`, folded into the method's precondition for methods
  /// A topological order of the subtasks; when `totally_ordered` it is the only one.
  std::vector<std::uint32_t> order;
  bool totally_ordered = true;
};

struct Method {
  std::string name;
  TaskId task = 0;
  std::vector<Term> task_arguments;
  Formula precondition;    ///< `:precondition` and `:constraints` together
  TaskNetwork network;     ///< its variables are the method's variables
  bool auxiliary = false;  ///< added by htn::factor_private_parameters: its one subtask stands in its place
  /// `:decided-by ?a` (HATP perspective taking): the agent of the task that chooses this method, so that, when
  /// it has a belief state, the precondition must hold in its beliefs too. An argument of the task.
  std::optional<VariableIndex> decider;
  core::SourceLocation location;
};

/// A social rule (HATP): a pattern over the whole plan whose violations cost `penalty` each, added to the
/// plan's cost: Cost(P) = sum of the action costs + sum of the rules' penalties.
struct SocialRule {
  enum class Kind : std::uint8_t {
    WastedTime,         ///< penalty x the time agents wait idle for another agent's action (earliest schedule)
    UndesiredSequence,  ///< penalty x the bindings of `parameters` for which `sequence` occurs in this order
    EffortBalance,      ///< penalty x (the largest minus the smallest total action cost of the agents)
    CrossedLinks,       ///< penalty x the number of cross-stream links (after transitive reduction)
  };
  std::string name;
  Kind kind = Kind::WastedTime;
  double penalty = 0;
  /// UndesiredSequence: the rule's typed variables, and the actions that make the pattern, each an action name
  /// with terms over those variables (or constants), in plan order, not necessarily consecutive. `parameters`
  /// holds the parameters first, then the variables bound by quantifiers in `condition`, as Action::variables.
  std::vector<Variable> parameters;
  std::uint32_t parameter_count = 0;
  struct Step {
    ActionId action = 0;
    std::vector<Term> arguments;
    core::SourceLocation location;
  };
  std::vector<Step> sequence;
  /// UndesiredSequence: what must hold, for a binding of the parameters, in the state just before the first
  /// step for the occurrence to count; Kind::True when the rule has no `:condition`.
  Formula condition;
  /// WastedTime and EffortBalance: the agent types whose agents count (empty: every agent).
  std::vector<TypeId> agent_types;
  core::SourceLocation location;
};

/// A perception rule (HATP perspective taking, `(:observe NAME ...)`): whenever `condition` holds in the true
/// state, for a binding of the parameters, the agent `observer` perceives whether `fact` holds, and its belief
/// of that fact becomes the truth. `variables` holds the parameters, then the variables bound by quantifiers in
/// `condition`, as Action::variables.
struct ObservationRule {
  std::string name;
  std::vector<Variable> variables;
  std::uint32_t parameter_count = 0;
  VariableIndex observer = 0;
  Atom fact;
  Formula condition;  ///< Kind::True when the rule has no `:condition`: the fact is always perceived
  core::SourceLocation location;
};

struct Domain {
  std::string name;
  std::string file;
  std::vector<std::string> requirements;
  std::vector<Type> types;        ///< types[0] is `object`
  std::vector<Object> constants;  ///< the first objects of every problem
  std::vector<Predicate> predicates;
  std::vector<Task> tasks;
  std::vector<Action> actions;
  std::vector<Method> methods;
  std::vector<Function> functions;  ///< static numeric functions (`total-cost` is not among them)
  std::vector<SocialRule> rules;
  std::vector<ObservationRule> observations;  ///< in the order written
  /// The type `agent` when declared (HATP): objects of it or of a subtype are agents, each with its stream.
  std::optional<TypeId> agent_type;
  /// Whether the domain declares `:action-costs`: an action without a cost then costs 0, otherwise 1.
  bool action_costs = false;
  core::SourceLocation location;

  std::optional<TypeId> find_type(std::string_view wanted) const;
  std::optional<PredicateId> find_predicate(std::string_view wanted) const;
  std::optional<TaskId> find_task(std::string_view wanted) const;
  std::optional<MethodId> find_method(std::string_view wanted) const;
  std::optional<FunctionId> find_function(std::string_view wanted) const;
  /// Whether `type` is `ancestor` or one of its (transitive) subtypes.
  bool is_subtype(TypeId type, TypeId ancestor) const;

  // Name indexes, filled by the reader.
  std::unordered_map<std::string, TypeId> type_index;
  std::unordered_map<std::string, PredicateId> predicate_index;
  std::unordered_map<std::string, TaskId> task_index;
  std::unordered_map<std::string, MethodId> method_index;
  std::unordered_map<std::string, FunctionId> function_index;
};

/// A function's value for given arguments, from the problem's `:init`.
struct FunctionValue {
  FunctionId function = 0;
  std::vector<ObjectId> arguments;
  double value = 0;
  core::SourceLocation location;
};

struct GroundAtom {
  PredicateId predicate = 0;
  std::vector<ObjectId> arguments;
  friend bool operator==(const GroundAtom&, const GroundAtom&) = default;
};

/// What an agent believes of one fact at the start, when it differs from the true state (HATP perspective
/// taking): that it holds, that it does not, or nothing (`(unknown FACT)`).
struct BeliefLiteral {
  enum class Value : std::uint8_t { True, False, Unknown };
  GroundAtom atom;
  Value value = Value::True;
  core::SourceLocation location;
};

/// An agent's initial belief state (`(:beliefs AGENT LITERAL...)`): the true initial state but for its
/// literals. An agent with a belief state is a believer: the planner plans its actions on its beliefs. An agent
/// without one (the robot) knows the true state.
struct BeliefState {
  ObjectId agent = 0;
  std::vector<BeliefLiteral> literals;  ///< in the order written
  core::SourceLocation location;
};

struct Problem {
  std::string name;
  std::string file;
  std::string domain_name;
  std::vector<Object> objects;  ///< the domain's constants first, then the problem's objects
  std::vector<GroundAtom> init;
  std::vector<FunctionValue> function_values;  ///< `(= (f a b) 3.5)` in :init
  std::optional<TaskNetwork> initial_network;  ///< absent when the problem has no :htn
  Formula goal;                                ///< Kind::True when there is no :goal
  std::vector<Variable> goal_variables;        ///< variables bound by quantifiers in the goal
  std::vector<BeliefState> beliefs;            ///< in the order written; at most one per agent
  core::SourceLocation location;
  core::SourceLocation init_location;  ///< the `(:init` section, where values are missed; `location` without one

  std::optional<ObjectId> find_object(std::string_view wanted) const;
  std::unordered_map<std::string, ObjectId> object_index;
};

/// The problem's initial task network. Throws core::InputError at the problem when it has no :htn, which an
/// HTN planner cannot do without.
const TaskNetwork& require_initial_network(const Problem& problem);

/// Whether object o is of type t (one of its declared types is t or a subtype of t).
bool has_type(const Domain& domain, const Problem& problem, ObjectId o, TypeId t);

/// The objects of type t, in id order.
std::vector<ObjectId> objects_of_type(const Domain& domain, const Problem& problem, TypeId t);

}  // namespace saphari::htn
