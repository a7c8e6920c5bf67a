#include "saphari/htn/grounding.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <functional>
#include <unordered_map>
#include <unordered_set>

#include "saphari/core/sequence_set.hpp"
#include "saphari/htn/expression.hpp"

namespace saphari::htn {
namespace {

// ---- tuples: facts and ground tasks alike ------------------------------------------------------------

// A relation of fixed arity: its tuples in order of arrival and, per argument position, which tuples hold
// which object there. Relations are the predicates (facts) followed by the tasks (ground task instances).
// A primitive task's tuple may leave a position open (none): an action pattern, whose variable no precondition
// literal binds, stands for every object there instead of one tuple per object.
struct Relation {
  std::uint32_t arity = 0;
  std::vector<ObjectId> data;  // tuple i is data[i * arity, (i + 1) * arity)
  std::uint32_t size = 0;
  std::vector<std::vector<std::uint32_t>> by_position;  // [position * object_count + object] -> tuples
  std::vector<std::vector<std::uint32_t>> open;         // [position] -> tuples open there
  std::uint32_t open_tuples = 0;                        // tuples open somewhere

  const ObjectId* tuple(std::uint32_t i) const { return data.data() + std::size_t(i) * arity; }
};

class TupleStore {
 public:
  TupleStore(const std::vector<std::uint32_t>& arities, std::size_t object_count) : object_count_(object_count) {
    relations_.resize(arities.size());
    for (std::size_t r = 0; r < arities.size(); ++r) {
      relations_[r].arity = arities[r];
      relations_[r].by_position.resize(arities[r] * object_count);
      relations_[r].open.resize(arities[r]);
    }
  }

  // Adds a tuple; returns its index in its relation and whether it is new.
  std::pair<std::uint32_t, bool> insert(std::uint32_t relation, const std::vector<ObjectId>& arguments) {
    auto [id, inserted] = index_.insert(relation, arguments.data(), arguments.size());
    if (!inserted) return {position_[id], false};
    Relation& r = relations_[relation];
    std::uint32_t i = r.size++;
    position_.push_back(i);
    r.data.insert(r.data.end(), arguments.begin(), arguments.end());
    bool open = false;
    for (std::uint32_t p = 0; p < r.arity; ++p) {
      open = open || arguments[p] == none;
      (arguments[p] == none ? r.open[p] : r.by_position[p * object_count_ + arguments[p]]).push_back(i);
    }
    r.open_tuples += open ? 1 : 0;
    return {i, true};
  }

  std::optional<std::uint32_t> find(std::uint32_t relation, const std::vector<ObjectId>& arguments) const {
    auto id = index_.find(relation, arguments.data(), arguments.size());
    if (!id) return std::nullopt;
    return position_[*id];
  }

  const Relation& relation(std::uint32_t r) const { return relations_[r]; }
  // The tuples of relation r with object o at position p (empty when none).
  const std::vector<std::uint32_t>& with(std::uint32_t r, std::uint32_t p, ObjectId o) const {
    return relations_[r].by_position[p * object_count_ + o];
  }
  // The tuples of relation r open at position p.
  const std::vector<std::uint32_t>& open_at(std::uint32_t r, std::uint32_t p) const { return relations_[r].open[p]; }

 private:
  std::size_t object_count_;
  std::vector<Relation> relations_;
  core::SequenceSet index_;
  std::vector<std::uint32_t> position_;  // index_ id -> index in its relation
};

// ---- schemas: actions, methods and the initial task network, seen as join queries -------------------

struct JoinLiteral {
  std::uint32_t relation = 0;
  std::vector<Term> arguments;
};

struct Filter {
  enum class Kind { Equal, NotEqual, NotStatic } kind = Kind::Equal;
  Term left, right;            // Equal, NotEqual
  std::uint32_t relation = 0;  // NotStatic
  std::vector<Term> arguments;
};

// Actions are grounded bottom-up over the relaxed facts. Methods twice: a demand schema (the method's task,
// then its precondition and primitive subtasks) passes demand down to its compound subtasks, as patterns in
// which what the method does not bind is left open; a refinement schema (precondition, primitive and compound
// subtasks) then builds the ground methods bottom-up from refinable subtasks, for demanded task instances only.
// Demand alone enumerates every object for a variable that only a compound subtask mentions, a product that
// made some domains' grounding explode; refinement alone grounds for task instances nothing asks for.
enum class SchemaKind { Action, MethodDemand, Method, RootDemand, Root };

struct Schema {
  SchemaKind kind = SchemaKind::Action;
  std::uint32_t id = 0;  // ActionId or MethodId
  const std::vector<Variable>* variables = nullptr;
  std::uint32_t parameter_count = 0;
  std::vector<JoinLiteral> literals;
  std::vector<Filter> filters;
  std::vector<std::vector<std::uint32_t>> orders;  // per trigger literal: the order of the others
  std::vector<std::uint32_t> full_order;           // all literals, when nothing triggers
};

struct Instance {
  std::uint32_t schema = 0;
  std::vector<ObjectId> arguments;
};

class Grounder {
 public:
  Grounder(const Domain& domain, const Problem& problem, core::Budget* budget, std::size_t max_instances)
      : budget_(budget),
        max_instances_(max_instances),
        domain_(domain),
        problem_(problem),
        predicate_count_(static_cast<std::uint32_t>(domain.predicates.size())),
        store_(arities(), problem.objects.size()) {}

  GroundModel run() {
    auto start = std::chrono::steady_clock::now();
    require_initial_network(problem_);
    find_static_predicates();
    compute_type_members();
    build_schemas();
    reach();
    GroundModel model = build_model();
    model.statistics.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return model;
  }

 private:
  std::vector<std::uint32_t> arities() const {
    std::vector<std::uint32_t> result;
    for (const Predicate& p : domain_.predicates)
      result.push_back(static_cast<std::uint32_t>(p.parameter_types.size()));
    for (const Task& t : domain_.tasks) result.push_back(static_cast<std::uint32_t>(t.parameter_types.size()));
    return result;
  }

  std::uint32_t task_relation(TaskId task) const { return predicate_count_ + task; }

  void find_static_predicates() {
    fluent_.assign(domain_.predicates.size(), false);
    for (const Action& action : domain_.actions) {
      for (const Effect& effect : action.effects) fluent_[effect.atom.predicate] = true;
    }
  }

  void compute_type_members() {
    type_members_.assign(domain_.types.size(), std::vector<char>(problem_.objects.size(), 0));
    objects_of_type_.assign(domain_.types.size(), {});
    for (TypeId t = 0; t < domain_.types.size(); ++t) {
      for (ObjectId o = 0; o < problem_.objects.size(); ++o) {
        if (has_type(domain_, problem_, o, t)) {
          type_members_[t][o] = 1;
          objects_of_type_[t].push_back(o);
        }
      }
    }
  }

  // Splits the top-level conjunction of a precondition into join literals and filters; the rest is left
  // to the exact evaluation after the fixpoint (an over-approximation of reachability, never an under one).
  void split_precondition(const Formula& f, std::uint32_t parameter_count, Schema& schema) {
    auto only_parameters = [&](const std::vector<Term>& terms) {
      return std::all_of(terms.begin(), terms.end(),
                         [&](const Term& t) { return !t.is_variable() || t.index < parameter_count; });
    };
    switch (f.kind) {
      case Formula::Kind::And:
        for (const Formula& child : f.children) split_precondition(child, parameter_count, schema);
        break;
      case Formula::Kind::Atom:
        if (only_parameters(f.atom.arguments)) schema.literals.push_back({f.atom.predicate, f.atom.arguments});
        break;
      case Formula::Kind::Equal:
        if (only_parameters({f.left, f.right})) schema.filters.push_back({Filter::Kind::Equal, f.left, f.right, 0, {}});
        break;
      case Formula::Kind::Not: {
        const Formula& inner = f.children[0];
        if (inner.kind == Formula::Kind::Equal && only_parameters({inner.left, inner.right})) {
          schema.filters.push_back({Filter::Kind::NotEqual, inner.left, inner.right, 0, {}});
        } else if (inner.kind == Formula::Kind::Atom && !fluent_[inner.atom.predicate] &&
                   only_parameters(inner.atom.arguments)) {
          schema.filters.push_back({Filter::Kind::NotStatic, {}, {}, inner.atom.predicate, inner.atom.arguments});
        }
        break;
      }
      default: break;
    }
  }

  // Join order for the literals other than `trigger`: each next literal is the one with most variables
  // already bound, static ones first among equals (they are complete from the start and usually small).
  std::vector<std::uint32_t> join_order(const Schema& schema, std::uint32_t trigger) const {
    std::vector<char> bound(schema.parameter_count, 0);
    std::vector<char> used(schema.literals.size(), 0);
    auto bind_all = [&](const JoinLiteral& literal) {
      for (const Term& t : literal.arguments) {
        if (t.is_variable()) bound[t.index] = 1;
      }
    };
    if (trigger != none) {
      used[trigger] = 1;
      bind_all(schema.literals[trigger]);
    }
    std::vector<std::uint32_t> order;
    std::size_t remaining = schema.literals.size() - (trigger != none ? 1 : 0);
    for (std::size_t step = 0; step < remaining; ++step) {
      std::uint32_t best = none;
      int best_score = -1;
      for (std::uint32_t i = 0; i < schema.literals.size(); ++i) {
        if (used[i]) continue;
        const JoinLiteral& literal = schema.literals[i];
        int bound_count = 0;
        int variables = 0;
        for (const Term& t : literal.arguments) {
          if (!t.is_variable() || bound[t.index]) {
            ++bound_count;
          } else {
            ++variables;
          }
        }
        bool is_static = literal.relation < predicate_count_ && !fluent_[literal.relation];
        int score = bound_count * 4 + (is_static ? 2 : 0) + (variables == 0 ? 8 : 0);
        if (score > best_score) {
          best_score = score;
          best = i;
        }
      }
      used[best] = 1;
      bind_all(schema.literals[best]);
      order.push_back(best);
    }
    return order;
  }

  // Which literals' new tuples start a join of the schema.
  enum class Triggers { EveryLiteral, CompoundSubtasks, None };

  bool is_compound_task_relation(std::uint32_t relation) const {
    return relation >= predicate_count_ && !domain_.tasks[relation - predicate_count_].primitive;
  }

  // A join order per triggering literal (a demand schema's literal 0, its task, included); join_order is
  // quadratic in the literals, and an initial task network may have thousands.
  void add_schema(Schema schema, Triggers triggers) {
    auto index = static_cast<std::uint32_t>(schemas_.size());
    schema.orders.resize(schema.literals.size());
    for (std::uint32_t i = 0; i < schema.literals.size(); ++i) {
      std::uint32_t relation = schema.literals[i].relation;
      bool demand_trigger = i == 0 && schema.kind == SchemaKind::MethodDemand;
      bool triggering = triggers == Triggers::EveryLiteral ||
                        (triggers == Triggers::CompoundSubtasks && is_compound_task_relation(relation));
      if (triggering) triggers_[relation].emplace_back(index, i);
      if (triggering || demand_trigger) schema.orders[i] = join_order(schema, i);
    }
    schema.full_order = join_order(schema, none);
    schemas_.push_back(std::move(schema));
  }

  void build_schemas() {
    triggers_.assign(predicate_count_ + domain_.tasks.size(), {});
    demand_triggers_.assign(domain_.tasks.size(), {});
    demand_masks_.assign(domain_.tasks.size(), {});
    for (ActionId a = 0; a < domain_.actions.size(); ++a) {
      const Action& action = domain_.actions[a];
      Schema schema{SchemaKind::Action, a, &action.variables, action.parameter_count, {}, {}, {}, {}};
      split_precondition(action.precondition, action.parameter_count, schema);
      add_schema(std::move(schema), Triggers::EveryLiteral);
    }
    for (MethodId m = 0; m < domain_.methods.size(); ++m) {
      const Method& method = domain_.methods[m];
      // Demand: literal 0 is the method's task, its only trigger.
      Schema demand{
          SchemaKind::MethodDemand, m, &method.network.variables, method.network.parameter_count, {}, {}, {}, {}};
      demand.literals.push_back({task_relation(method.task), method.task_arguments});
      split_precondition(method.precondition, method.network.parameter_count, demand);
      add_subtasks(method.network, demand, false);
      demand_triggers_[method.task].push_back(static_cast<std::uint32_t>(schemas_.size()));
      add_schema(std::move(demand), Triggers::None);
      // Refinement: triggered by its compound subtasks, whose relations grow while primitive ones are complete.
      Schema refinement{
          SchemaKind::Method, m, &method.network.variables, method.network.parameter_count, {}, {}, {}, {}};
      split_precondition(method.precondition, method.network.parameter_count, refinement);
      add_subtasks(method.network, refinement, true);
      add_schema(std::move(refinement), Triggers::CompoundSubtasks);
    }
    const TaskNetwork& network = *problem_.initial_network;
    Schema root_demand{SchemaKind::RootDemand, 0, &network.variables, network.parameter_count, {}, {}, {}, {}};
    split_precondition(network.constraints, network.parameter_count, root_demand);
    add_subtasks(network, root_demand, false);
    root_demand_ = static_cast<std::uint32_t>(schemas_.size());
    add_schema(std::move(root_demand), Triggers::None);
    Schema root{SchemaKind::Root, 0, &network.variables, network.parameter_count, {}, {}, {}, {}};
    split_precondition(network.constraints, network.parameter_count, root);
    add_subtasks(network, root, true);
    root_ = static_cast<std::uint32_t>(schemas_.size());
    add_schema(std::move(root), Triggers::None);
  }

  // The network's primitive subtasks as join literals, and its compound ones too when `compound`.
  void add_subtasks(const TaskNetwork& network, Schema& schema, bool compound) {
    for (const Subtask& subtask : network.subtasks) {
      if (compound || domain_.tasks[subtask.task].primitive)
        schema.literals.push_back({task_relation(subtask.task), subtask.arguments});
    }
  }

  // ---- the fixpoint --------------------------------------------------------------------------------

  // Phase 1, bottom-up: the actions of the delete relaxation, to a fixpoint. Phase 2, top-down: demand
  // patterns from the initial task network down through the methods. Phase 3, bottom-up: the ground methods
  // whose subtasks are all refinable, for demanded task instances, to a fixpoint; then the root's.
  void reach() {
    for (const GroundAtom& atom : problem_.init) insert(atom.predicate, atom.arguments);
    for (std::uint32_t s = 0; s < schemas_.size(); ++s) {
      if (schemas_[s].kind == SchemaKind::Action && schemas_[s].literals.empty()) run_join(s, none, nullptr);
    }
    drain_events();

    run_join(root_demand_, none, nullptr);
    while (next_demand_ < demand_.size()) {
      std::uint32_t id = next_demand_++;
      check_budget();
      for (std::uint32_t schema : demand_triggers_[demand_.prefix(id)]) run_join(schema, 0, demand_.values(id));
    }

    for (std::uint32_t s = 0; s < schemas_.size(); ++s) {
      const Schema& schema = schemas_[s];
      if (schema.kind != SchemaKind::Method) continue;
      bool triggered = std::any_of(schema.literals.begin(), schema.literals.end(),
                                   [&](const JoinLiteral& l) { return is_compound_task_relation(l.relation); });
      if (!triggered) run_join(s, none, nullptr);
    }
    drain_events();
    run_join(root_, none, nullptr);
  }

  void drain_events() {
    while (!events_.empty()) {
      auto [relation, tuple] = events_.front();
      events_.pop_front();
      check_budget();
      for (auto [schema, literal] : triggers_[relation])
        run_join(schema, literal, store_.relation(relation).tuple(tuple));
    }
  }

  // A demanded task pattern: the task's arguments, none where any object may come.
  void demand(TaskId task, const std::vector<ObjectId>& pattern) {
    auto [id, is_new] = demand_.insert(task, pattern.data(), pattern.size());
    if (!is_new) return;
    count_instance();
    std::vector<char> open(pattern.size());
    for (std::size_t p = 0; p < pattern.size(); ++p) open[p] = pattern[p] == none;
    auto& masks = demand_masks_[task];
    if (std::find(masks.begin(), masks.end(), open) == masks.end()) masks.push_back(std::move(open));
  }

  bool demanded(TaskId task, const std::vector<ObjectId>& arguments) {
    for (const std::vector<char>& open : demand_masks_[task]) {
      scratch_ = arguments;
      for (std::size_t p = 0; p < open.size(); ++p) {
        if (open[p]) scratch_[p] = none;
      }
      if (demand_.find(task, scratch_.data(), scratch_.size())) return true;
    }
    return false;
  }

  void insert(std::uint32_t relation, const std::vector<ObjectId>& arguments) {
    auto [index, is_new] = store_.insert(relation, arguments);
    if (is_new) events_.emplace_back(relation, index);
  }

  static bool term_value(const Term& t, const std::vector<ObjectId>& binding, ObjectId& value) {
    if (!t.is_variable()) {
      value = t.index;
      return true;
    }
    value = binding[t.index];
    return value != none;
  }
  bool term_value(const Term& t, ObjectId& value) const { return term_value(t, binding_, value); }

  bool filters_hold(const Schema& schema) { return filters_hold(schema, binding_); }
  // Filters whose terms are all bound in `binding`; the others wait.
  bool filters_hold(const Schema& schema, const std::vector<ObjectId>& binding) {
    for (const Filter& filter : schema.filters) {
      if (filter.kind == Filter::Kind::NotStatic) {
        scratch_.clear();
        bool complete = true;
        for (const Term& t : filter.arguments) {
          ObjectId v;
          if (!term_value(t, binding, v)) {
            complete = false;
            break;
          }
          scratch_.push_back(v);
        }
        if (complete && store_.find(filter.relation, scratch_)) return false;
        continue;
      }
      ObjectId a, b;
      if (!term_value(filter.left, binding, a) || !term_value(filter.right, binding, b)) continue;
      if ((filter.kind == Filter::Kind::Equal) != (a == b)) return false;
    }
    return true;
  }

  // Binds the literal's variables to the tuple; returns false (binding unchanged) when they disagree.
  bool bind(const Schema& schema, const JoinLiteral& literal, const ObjectId* tuple,
            std::vector<VariableIndex>& newly) {
    newly.clear();
    for (std::size_t p = 0; p < literal.arguments.size(); ++p) {
      const Term& t = literal.arguments[p];
      if (tuple[p] == none) continue;  // an open position of a demand pattern
      if (!t.is_variable()) {
        if (t.index != tuple[p]) return unbind(newly), false;
        continue;
      }
      ObjectId& slot = binding_[t.index];
      if (slot == none) {
        if (!type_members_[(*schema.variables)[t.index].type][tuple[p]]) return unbind(newly), false;
        slot = tuple[p];
        newly.push_back(t.index);
      } else if (slot != tuple[p]) {
        return unbind(newly), false;
      }
    }
    return true;
  }

  void unbind(const std::vector<VariableIndex>& variables) {
    for (VariableIndex v : variables) binding_[v] = none;
  }

  void run_join(std::uint32_t schema_index, std::uint32_t trigger, const ObjectId* tuple) {
    const Schema& schema = schemas_[schema_index];
    binding_.assign(schema.parameter_count, none);
    if (trigger != none) {
      std::vector<VariableIndex> newly;
      if (!bind(schema, schema.literals[trigger], tuple, newly)) return;
      if (!filters_hold(schema)) return;
      join(schema_index, schema.orders[trigger], 0);
    } else {
      join(schema_index, schema.full_order, 0);
    }
  }

  void join(std::uint32_t schema_index, const std::vector<std::uint32_t>& order, std::size_t depth) {
    const Schema& schema = schemas_[schema_index];
    if (depth == order.size()) {
      if (schema.kind == SchemaKind::MethodDemand || schema.kind == SchemaKind::RootDemand) {
        demand_subtasks(schema);
      } else if (schema.kind == SchemaKind::Action) {
        emit_action_pattern(schema_index);
      } else {
        enumerate_free(schema_index, 0);
      }
      return;
    }
    const JoinLiteral& literal = schema.literals[order[depth]];
    const Relation& relation = store_.relation(literal.relation);
    // Every argument known and no pattern to match: one lookup instead of a scan.
    if (relation.open_tuples == 0) {
      Lookup lookup = exact_lookup(literal);
      if (lookup == Lookup::Found) join(schema_index, order, depth + 1);
      if (lookup != Lookup::Unbound) return;
    }
    // The most selective bound argument chooses the candidate tuples: those with its value there, and those
    // open there.
    const std::vector<std::uint32_t>* candidates = nullptr;
    const std::vector<std::uint32_t>* open = nullptr;
    for (std::size_t p = 0; p < literal.arguments.size(); ++p) {
      ObjectId value;
      if (!term_value(literal.arguments[p], value)) continue;
      auto position = static_cast<std::uint32_t>(p);
      const std::vector<std::uint32_t>& tuples = store_.with(literal.relation, position, value);
      const std::vector<std::uint32_t>& open_tuples = store_.open_at(literal.relation, position);
      if (tuples.empty() && open_tuples.empty()) return;
      if (candidates == nullptr || tuples.size() + open_tuples.size() < candidates->size() + open->size()) {
        candidates = &tuples;
        open = &open_tuples;
      }
    }
    // Tuples inserted during this loop are handled by their own events; the snapshot keeps the loop finite
    // and its indices valid while the vectors grow.
    std::size_t count = candidates != nullptr ? candidates->size() : relation.size;
    std::size_t open_count = open != nullptr ? open->size() : 0;
    std::vector<VariableIndex> newly;
    for (std::size_t k = 0; k < count + open_count; ++k) {
      std::uint32_t i = candidates == nullptr ? static_cast<std::uint32_t>(k)
                        : k < count           ? (*candidates)[k]
                                              : (*open)[k - count];
      check_budget();  // a join can run long without emitting anything
      if (!bind(schema, literal, store_.relation(literal.relation).tuple(i), newly)) continue;
      if (filters_hold(schema)) join(schema_index, order, depth + 1);
      unbind(newly);
    }
  }

  enum class Lookup { Found, Absent, Unbound };

  // Whether the literal is a tuple of its relation, when every argument of it is known.
  Lookup exact_lookup(const JoinLiteral& literal) {
    lookup_arguments_.clear();
    for (const Term& t : literal.arguments) {
      ObjectId value;
      if (!term_value(t, value)) return Lookup::Unbound;
      lookup_arguments_.push_back(value);
    }
    check_budget();
    return store_.find(literal.relation, lookup_arguments_) ? Lookup::Found : Lookup::Absent;
  }

  void enumerate_free(std::uint32_t schema_index, std::uint32_t variable) {
    const Schema& schema = schemas_[schema_index];
    while (variable < schema.parameter_count && binding_[variable] != none) ++variable;
    if (variable == schema.parameter_count) {
      emit(schema_index);
      return;
    }
    for (ObjectId o : objects_of_type_[(*schema.variables)[variable].type]) {
      check_budget();
      binding_[variable] = o;
      if (filters_hold(schema)) enumerate_free(schema_index, variable + 1);
    }
    binding_[variable] = none;
  }

  std::vector<ObjectId> instantiate(const std::vector<Term>& terms, const std::vector<ObjectId>& binding) const {
    std::vector<ObjectId> result;
    result.reserve(terms.size());
    for (const Term& t : terms) result.push_back(t.is_variable() ? binding[t.index] : t.index);
    return result;
  }

  const TaskNetwork& network_of(const Schema& schema) const {
    bool root = schema.kind == SchemaKind::Root || schema.kind == SchemaKind::RootDemand;
    return root ? *problem_.initial_network : domain_.methods[schema.id].network;
  }

  void demand_subtasks(const Schema& schema) {
    for (const Subtask& subtask : network_of(schema).subtasks) {
      if (!domain_.tasks[subtask.task].primitive) demand(subtask.task, instantiate(subtask.arguments, binding_));
    }
  }

  void count_instance() {
    if (max_instances_ > 0 && ++instance_count_ > max_instances_)
      throw GroundingStopped(GroundingStopped::Reason::TooLarge);
  }

  // An action's binding from its precondition literals: parameters no literal binds stay open. The adds are
  // grounded for every object at an open position they mention; the action itself only when a method uses it.
  void emit_action_pattern(std::uint32_t schema_index) {
    const Schema& schema = schemas_[schema_index];
    const Action& action = domain_.actions[schema.id];
    check_budget();
    std::vector<VariableIndex> open;
    for (VariableIndex v = 0; v < action.parameter_count; ++v) {
      if (binding_[v] != none) continue;
      if (objects_of_type_[action.variables[v].type].empty()) return;
      open.push_back(v);
    }
    if (!seen_instances_.insert(schema_index, binding_.data(), binding_.size()).second) return;
    count_instance();
    std::vector<ObjectId> binding = binding_;  // the insertions below may not change the caller's binding
    std::vector<ObjectId> arguments(binding.begin(), binding.begin() + action.parameter_count);
    if (open.empty()) add_ground_action(schema.id, arguments);
    insert(task_relation(action.task), arguments);
    for (const Effect& effect : action.effects) {
      if (effect.negative) continue;
      // Every add of every conditional effect: over-approximates reachability, as it must.
      std::vector<VariableIndex> enumerated = effect.bound;
      for (const Term& t : effect.atom.arguments) {
        if (t.is_variable() && t.index < action.parameter_count && binding[t.index] == none &&
            std::find(enumerated.begin(), enumerated.end(), t.index) == enumerated.end()) {
          enumerated.push_back(t.index);
        }
      }
      std::vector<ObjectId> full = binding;
      full.resize(action.variables.size(), none);
      for_each_binding(action.variables, enumerated, 0, full, [&](const std::vector<ObjectId>& b) {
        insert(effect.atom.predicate, instantiate(effect.atom.arguments, b));
      });
    }
  }

  void add_ground_action(ActionId action, const std::vector<ObjectId>& arguments) {
    if (!ground_actions_.insert(action, arguments.data(), arguments.size()).second) return;
    instances_.push_back({action_schema(action), arguments});
    insert(task_relation(domain_.actions[action].task), arguments);
  }

  // Action schemas come first, in the domain's order.
  static std::uint32_t action_schema(ActionId action) { return action; }

  // Whether the ground action of the arguments is possible as far as its schema can tell alone: the types of
  // the parameters its pattern left open, and its filters.
  bool action_possible(ActionId action, const std::vector<ObjectId>& arguments) {
    const Action& lifted = domain_.actions[action];
    for (VariableIndex v = 0; v < lifted.parameter_count; ++v) {
      if (!type_members_[lifted.variables[v].type][arguments[v]]) return false;
    }
    return filters_hold(schemas_[action_schema(action)], arguments);
  }

  void emit(std::uint32_t schema_index) {
    const Schema& schema = schemas_[schema_index];
    check_budget();
    std::vector<ObjectId> task_arguments;
    if (schema.kind == SchemaKind::Method) {
      const Method& method = domain_.methods[schema.id];
      task_arguments = instantiate(method.task_arguments, binding_);
      if (!demanded(method.task, task_arguments)) return;
    }
    if (seen_instances_.find(schema_index, binding_.data(), binding_.size())) return;
    std::vector<ObjectId> binding = binding_;  // the insertions below may not change the caller's binding
    std::vector<std::pair<ActionId, std::vector<ObjectId>>> primitive;
    for (const Subtask& subtask : network_of(schema).subtasks) {
      const Task& task = domain_.tasks[subtask.task];
      if (!task.primitive) continue;
      primitive.emplace_back(task.action, instantiate(subtask.arguments, binding));
      if (!action_possible(primitive.back().first, primitive.back().second)) return;
    }
    seen_instances_.insert(schema_index, binding.data(), binding.size());
    instances_.push_back({schema_index, binding});
    count_instance();
    for (const auto& [action, arguments] : primitive) add_ground_action(action, arguments);
    if (schema.kind == SchemaKind::Method) insert(task_relation(domain_.methods[schema.id].task), task_arguments);
  }

  void for_each_binding(const std::vector<Variable>& variables, const std::vector<VariableIndex>& bound, std::size_t i,
                        std::vector<ObjectId>& binding,
                        const std::function<void(const std::vector<ObjectId>&)>& visit) {
    if (i == bound.size()) {
      visit(binding);
      return;
    }
    for (ObjectId o : objects_of_type_[variables[bound[i]].type]) {
      binding[bound[i]] = o;
      for_each_binding(variables, bound, i + 1, binding, visit);
    }
  }

  // ---- from the fixpoint to the ground model -------------------------------------------------------

  // Ground formulas are built in a scratch arena first, simplified as they are built; only what remains of a
  // residual formula is copied into the model.
  static constexpr std::uint32_t formula_true = UINT32_MAX - 1;
  static constexpr std::uint32_t formula_false = UINT32_MAX - 2;

  std::uint32_t scratch_node(GroundFormula node) {
    scratch_formulas_.push_back(std::move(node));
    return static_cast<std::uint32_t>(scratch_formulas_.size() - 1);
  }

  std::uint32_t ground_atom(const Atom& atom, const std::vector<ObjectId>& binding) {
    std::vector<ObjectId> arguments = instantiate(atom.arguments, binding);
    if (!fluent_[atom.predicate]) {
      return store_.find(atom.predicate, arguments) ? formula_true : formula_false;
    }
    auto tuple = store_.find(atom.predicate, arguments);
    if (!tuple) return formula_false;  // never reachable, so never true
    return scratch_node({GroundFormula::Kind::Fact, fact_of_tuple(atom.predicate, *tuple), {}});
  }

  std::uint32_t ground_formula(const Formula& f, std::vector<ObjectId>& binding,
                               const std::vector<Variable>& variables) {
    using K = Formula::Kind;
    switch (f.kind) {
      case K::True: return formula_true;
      case K::Atom: return ground_atom(f.atom, binding);
      case K::Equal: {
        ObjectId a = f.left.is_variable() ? binding[f.left.index] : f.left.index;
        ObjectId b = f.right.is_variable() ? binding[f.right.index] : f.right.index;
        return a == b ? formula_true : formula_false;
      }
      case K::Not: {
        std::uint32_t inner = ground_formula(f.children[0], binding, variables);
        if (inner == formula_true) return formula_false;
        if (inner == formula_false) return formula_true;
        return scratch_node({GroundFormula::Kind::Not, 0, {inner}});
      }
      case K::Imply: {
        Formula disjunction;
        disjunction.kind = K::Or;
        Formula negated;
        negated.kind = K::Not;
        negated.children = {f.children[0]};
        disjunction.children = {std::move(negated), f.children[1]};
        return ground_formula(disjunction, binding, variables);
      }
      case K::And:
      case K::Or: {
        bool conjunction = f.kind == K::And;
        std::vector<std::uint32_t> children;
        for (const Formula& child : f.children) {
          std::uint32_t c = ground_formula(child, binding, variables);
          if (c == (conjunction ? formula_false : formula_true)) return c;
          if (c == (conjunction ? formula_true : formula_false)) continue;
          children.push_back(c);
        }
        return combine(conjunction, std::move(children));
      }
      case K::Forall:
      case K::Exists: {
        bool conjunction = f.kind == K::Forall;
        std::vector<std::uint32_t> children;
        bool decided = false;
        std::function<void(std::size_t)> expand = [&](std::size_t i) {
          if (decided) return;
          if (i == f.bound.size()) {
            std::uint32_t c = ground_formula(f.children[0], binding, variables);
            if (c == (conjunction ? formula_false : formula_true)) {
              decided = true;
            } else if (c != (conjunction ? formula_true : formula_false)) {
              children.push_back(c);
            }
            return;
          }
          for (ObjectId o : objects_of_type_[variables[f.bound[i]].type]) {
            binding[f.bound[i]] = o;
            expand(i + 1);
          }
        };
        expand(0);
        if (decided) return conjunction ? formula_false : formula_true;
        return combine(conjunction, std::move(children));
      }
    }
    return formula_true;
  }

  std::uint32_t combine(bool conjunction, std::vector<std::uint32_t> children) {
    if (children.empty()) return conjunction ? formula_true : formula_false;
    if (children.size() == 1) return children[0];
    // Flatten nested nodes of the same kind, so that a conjunction of literals stays one list.
    std::vector<std::uint32_t> flat;
    GroundFormula::Kind kind = conjunction ? GroundFormula::Kind::And : GroundFormula::Kind::Or;
    for (std::uint32_t c : children) {
      if (scratch_formulas_[c].kind == kind) {
        const auto& grandchildren = scratch_formulas_[c].children;
        flat.insert(flat.end(), grandchildren.begin(), grandchildren.end());
      } else {
        flat.push_back(c);
      }
    }
    return scratch_node({kind, 0, std::move(flat)});
  }

  std::uint32_t copy_formula(std::uint32_t node, GroundModel& model) {
    GroundFormula copy = scratch_formulas_[node];
    for (std::uint32_t& child : copy.children) child = copy_formula(child, model);
    model.formulas.push_back(std::move(copy));
    return static_cast<std::uint32_t>(model.formulas.size() - 1);
  }

  // The condition of a ground formula; false when it can never hold.
  bool to_condition(std::uint32_t node, GroundCondition& condition, GroundModel& model) {
    condition = {};
    if (node == formula_false) return false;
    if (node == formula_true) return true;
    std::vector<std::uint32_t> parts;
    if (scratch_formulas_[node].kind == GroundFormula::Kind::And) {
      parts = scratch_formulas_[node].children;
    } else {
      parts = {node};
    }
    std::vector<std::uint32_t> rest;
    for (std::uint32_t part : parts) {
      const GroundFormula& f = scratch_formulas_[part];
      if (f.kind == GroundFormula::Kind::Fact) {
        condition.positive.push_back(f.fact);
      } else if (f.kind == GroundFormula::Kind::Not &&
                 scratch_formulas_[f.children[0]].kind == GroundFormula::Kind::Fact) {
        condition.negative.push_back(scratch_formulas_[f.children[0]].fact);
      } else {
        rest.push_back(part);
      }
    }
    auto tidy = [](std::vector<FactId>& facts) {
      std::sort(facts.begin(), facts.end());
      facts.erase(std::unique(facts.begin(), facts.end()), facts.end());
    };
    tidy(condition.positive);
    tidy(condition.negative);
    for (FactId f : condition.positive) {
      if (std::binary_search(condition.negative.begin(), condition.negative.end(), f)) return false;
    }
    if (!rest.empty()) {
      std::uint32_t residual = rest.size() == 1 ? rest[0] : scratch_node({GroundFormula::Kind::And, 0, rest});
      condition.residual = copy_formula(residual, model);
    }
    return true;
  }

  std::uint32_t condition_of(const Formula& f, std::vector<ObjectId> binding, const std::vector<Variable>& variables,
                             GroundCondition& condition, GroundModel& model, bool& possible) {
    scratch_formulas_.clear();
    binding.resize(variables.size(), none);
    std::uint32_t node = ground_formula(f, binding, variables);
    possible = to_condition(node, condition, model);
    return node;
  }

  FactId fact_of_tuple(PredicateId predicate, std::uint32_t tuple) {
    auto [found, inserted] = fact_ids_.try_emplace((std::uint64_t(predicate) << 32) | tuple, 0);
    if (inserted) {
      found->second = static_cast<FactId>(facts_.size());
      const Relation& r = store_.relation(predicate);
      facts_.push_back({predicate, std::vector<ObjectId>(r.tuple(tuple), r.tuple(tuple) + r.arity)});
    }
    return found->second;
  }

  GroundModel build_model() {
    GroundModel model;
    model.domain = &domain_;
    model.problem = &problem_;
    // Fact ids in a fixed order: every fluent tuple of the fixpoint, by predicate then arrival.
    for (PredicateId p = 0; p < predicate_count_; ++p) {
      if (!fluent_[p]) continue;
      for (std::uint32_t i = 0; i < store_.relation(p).size; ++i) fact_of_tuple(p, i);
    }
    model.statistics.reachable_facts = facts_.size();

    // Candidate tasks: every task tuple, plus the root.
    std::vector<GroundTask> tasks;
    std::unordered_map<std::uint64_t, GroundTaskId> task_of_tuple;
    auto task_id = [&](TaskId lifted, std::uint32_t tuple) {
      auto [found, inserted] = task_of_tuple.try_emplace((std::uint64_t(lifted) << 32) | tuple, 0);
      if (inserted) {
        found->second = static_cast<GroundTaskId>(tasks.size());
        const Relation& r = store_.relation(task_relation(lifted));
        GroundTask task;
        task.lifted = lifted;
        task.arguments.assign(r.tuple(tuple), r.tuple(tuple) + r.arity);
        task.primitive = domain_.tasks[lifted].primitive;
        tasks.push_back(std::move(task));
      }
      return found->second;
    };
    auto root = static_cast<GroundTaskId>(tasks.size());
    tasks.push_back({none, {}, false, none, {}});

    // Sized once: these vectors are the grounder's largest, and doubling would hold two copies at its peak.
    std::size_t action_instances = ground_actions_.size();
    std::vector<GroundAction> actions;
    std::vector<GroundMethod> methods;
    actions.reserve(action_instances);
    methods.reserve(instances_.size() - action_instances);
    std::size_t task_tuples = 1;
    for (TaskId t = 0; t < domain_.tasks.size(); ++t) task_tuples += store_.relation(task_relation(t)).size;
    tasks.reserve(task_tuples);
    for (const Instance& instance : instances_) {
      check_budget();
      const Schema& schema = schemas_[instance.schema];
      if (schema.kind == SchemaKind::Action) {
        const Action& lifted = domain_.actions[schema.id];
        GroundAction action;
        action.lifted = schema.id;
        action.arguments = instance.arguments;
        bool possible = true;
        condition_of(lifted.precondition, instance.arguments, lifted.variables, action.precondition, model, possible);
        if (!possible) continue;
        ground_effects(lifted, instance.arguments, action, model);
        auto tuple = store_.find(task_relation(lifted.task), instance.arguments);
        action.task = task_id(lifted.task, *tuple);
        tasks[action.task].action = static_cast<GroundActionId>(actions.size());
        actions.push_back(std::move(action));
      } else {
        GroundMethod method;
        method.arguments = instance.arguments;
        const TaskNetwork* network;
        const Formula* precondition;
        if (schema.kind == SchemaKind::Method) {
          const Method& lifted = domain_.methods[schema.id];
          method.lifted = schema.id;
          network = &lifted.network;
          precondition = &lifted.precondition;
          method.task = task_id(lifted.task, *store_.find(task_relation(lifted.task),
                                                          instantiate(lifted.task_arguments, instance.arguments)));
        } else {
          method.lifted = none;
          network = &*problem_.initial_network;
          precondition = &network->constraints;
          method.task = root;
        }
        bool possible = true;
        condition_of(*precondition, instance.arguments, network->variables, method.precondition, model, possible);
        if (!possible) continue;
        for (std::uint32_t s : network->order) {
          const Subtask& subtask = network->subtasks[s];
          method.subtasks.push_back(
              task_id(subtask.task,
                      *store_.find(task_relation(subtask.task), instantiate(subtask.arguments, instance.arguments))));
        }
        methods.push_back(std::move(method));
      }
    }
    // What the fixpoint kept is in the model's terms now.
    instances_ = {};
    seen_instances_ = {};
    ground_actions_ = {};
    demand_ = {};
    model.statistics.actions_before_pruning = actions.size();
    model.statistics.methods_before_pruning = methods.size();
    prune(model, std::move(tasks), std::move(actions), std::move(methods), root);
    if (std::any_of(domain_.actions.begin(), domain_.actions.end(),
                    [&](const Action& a) { return a.cost || a.duration || domain_.action_costs; })) {
      FunctionTable functions(domain_, problem_);
      model.action_costs.reserve(model.actions.size());
      for (const GroundAction& action : model.actions) {
        const Action& lifted = domain_.actions[action.lifted];
        model.action_costs.push_back(action_cost(functions, lifted, action.arguments));
        action_duration(functions, lifted, action.arguments);  // bad input (negative, missing value) fails here
      }
    }
    return model;
  }

  void ground_effects(const Action& lifted, const std::vector<ObjectId>& arguments, GroundAction& action,
                      GroundModel& model) {
    std::vector<ObjectId> binding = arguments;
    binding.resize(lifted.variables.size(), none);
    for (const Effect& effect : lifted.effects) {
      for_each_binding(lifted.variables, effect.bound, 0, binding, [&](const std::vector<ObjectId>& b) {
        std::vector<ObjectId> fact_arguments = instantiate(effect.atom.arguments, b);
        auto tuple = store_.find(effect.atom.predicate, fact_arguments);
        if (!tuple) return;  // deleting a fact that can never hold changes nothing
        FactId fact = fact_of_tuple(effect.atom.predicate, *tuple);
        if (effect.condition.kind == Formula::Kind::True) {
          (effect.negative ? action.del : action.add).push_back(fact);
          return;
        }
        ConditionalEffect conditional;
        bool possible = true;
        condition_of(effect.condition, b, lifted.variables, conditional.condition, model, possible);
        if (!possible) return;
        conditional.fact = fact;
        conditional.add = !effect.negative;
        if (conditional.condition.positive.empty() && conditional.condition.negative.empty() &&
            conditional.condition.residual == none) {
          (effect.negative ? action.del : action.add).push_back(fact);
        } else {
          action.conditional.push_back(std::move(conditional));
        }
      });
    }
    for (auto* list : {&action.add, &action.del}) {
      std::sort(list->begin(), list->end());
      list->erase(std::unique(list->begin(), list->end()), list->end());
    }
  }

  // Keeps what the root can reach through methods whose subtasks can all be refined, and renumbers densely.
  void prune(GroundModel& model, std::vector<GroundTask> tasks, std::vector<GroundAction> actions,
             std::vector<GroundMethod> methods, GroundTaskId root) {
    // Bottom-up: a task is refinable when it is a kept action or has a method with refinable subtasks.
    std::vector<char> refinable(tasks.size(), 0);
    for (const GroundAction& a : actions) refinable[a.task] = 1;
    std::vector<std::vector<std::uint32_t>> methods_using(tasks.size());
    std::vector<std::uint32_t> missing(methods.size(), 0);
    std::vector<std::uint32_t> worklist;
    for (std::uint32_t m = 0; m < methods.size(); ++m) {
      for (GroundTaskId t : methods[m].subtasks) {
        if (!refinable[t]) {
          ++missing[m];
          methods_using[t].push_back(m);
        }
      }
      if (missing[m] == 0) worklist.push_back(m);
    }
    std::vector<char> method_ok(methods.size(), 0);
    while (!worklist.empty()) {
      std::uint32_t m = worklist.back();
      worklist.pop_back();
      method_ok[m] = 1;
      GroundTaskId t = methods[m].task;
      if (refinable[t]) continue;
      refinable[t] = 1;
      for (std::uint32_t user : methods_using[t]) {
        if (--missing[user] == 0) worklist.push_back(user);
      }
    }
    std::vector<std::vector<std::uint32_t>> task_methods(tasks.size());
    for (std::uint32_t m = 0; m < methods.size(); ++m) {
      if (method_ok[m]) task_methods[methods[m].task].push_back(m);
    }
    // Top-down from the root.
    std::vector<GroundTaskId> new_task(tasks.size(), none);
    std::vector<std::uint32_t> new_method(methods.size(), none);
    std::vector<GroundTaskId> order{root};
    new_task[root] = 0;
    for (std::size_t i = 0; i < order.size(); ++i) {
      GroundTaskId t = order[i];
      for (std::uint32_t m : task_methods[t]) {
        for (GroundTaskId s : methods[m].subtasks) {
          if (new_task[s] == none) {
            new_task[s] = static_cast<GroundTaskId>(order.size());
            order.push_back(s);
          }
        }
      }
    }
    // Facts used by what is kept, renumbered in their first-seen order.
    std::vector<FactId> new_fact(facts_.size(), none);
    auto keep_fact = [&](FactId& f) {
      if (new_fact[f] == none) {
        new_fact[f] = static_cast<FactId>(model.facts.size());
        model.facts.push_back(facts_[f]);
      }
      f = new_fact[f];
    };
    std::function<void(std::uint32_t)> keep_formula_facts = [&](std::uint32_t index) {
      GroundFormula& formula = model.formulas[index];
      if (formula.kind == GroundFormula::Kind::Fact) keep_fact(formula.fact);
      for (std::uint32_t c : formula.children) keep_formula_facts(c);
    };
    std::vector<char> formula_done(model.formulas.size(), 0);
    auto keep_condition = [&](GroundCondition& condition) {
      for (FactId& f : condition.positive) keep_fact(f);
      for (FactId& f : condition.negative) keep_fact(f);
      if (condition.residual != none && !formula_done[condition.residual]) {
        formula_done[condition.residual] = 1;
        keep_formula_facts(condition.residual);
      }
    };
    model.tasks.resize(order.size());
    std::size_t kept_actions = 0;
    std::size_t kept_methods = 0;
    for (GroundTaskId t : order) {
      kept_actions += tasks[t].primitive ? 1 : 0;
      kept_methods += task_methods[t].size();
    }
    model.actions.reserve(kept_actions);
    model.methods.reserve(kept_methods);
    for (std::size_t i = 0; i < order.size(); ++i) {
      GroundTask& task = tasks[order[i]];
      task.methods.clear();
      if (task.primitive) {
        GroundAction& action = actions[task.action];
        action.task = static_cast<GroundTaskId>(i);
        keep_condition(action.precondition);
        for (FactId& f : action.add) keep_fact(f);
        for (FactId& f : action.del) keep_fact(f);
        for (ConditionalEffect& e : action.conditional) {
          keep_condition(e.condition);
          keep_fact(e.fact);
        }
        task.action = static_cast<GroundActionId>(model.actions.size());
        model.actions.push_back(std::move(action));
      } else {
        // Methods in the order the domain writes them (SHOP's order), then by arguments.
        std::vector<std::uint32_t> kept = task_methods[order[i]];
        std::sort(kept.begin(), kept.end(), [&](std::uint32_t a, std::uint32_t b) {
          if (methods[a].lifted != methods[b].lifted) return methods[a].lifted < methods[b].lifted;
          return methods[a].arguments < methods[b].arguments;
        });
        for (std::uint32_t m : kept) {
          GroundMethod method = std::move(methods[m]);  // each method belongs to one task, kept once
          method.task = static_cast<GroundTaskId>(i);
          for (GroundTaskId& s : method.subtasks) s = new_task[s];
          keep_condition(method.precondition);
          new_method[m] = static_cast<GroundMethodId>(model.methods.size());
          task.methods.push_back(new_method[m]);
          model.methods.push_back(std::move(method));
        }
      }
      model.tasks[i] = std::move(task);
    }
    model.root = 0;
    // The goal before the initial state: a goal fact that no action touches must still be in the state.
    bool possible = true;
    std::vector<Variable> goal_variables = problem_.goal_variables;
    condition_of(problem_.goal, {}, goal_variables, model.goal, model, possible);
    model.goal_unsatisfiable = !possible;
    if (possible) {
      formula_done.resize(model.formulas.size(), 0);
      keep_condition(model.goal);
    }
    // The initial state in the new numbering; facts nothing uses are dropped from it.
    for (const GroundAtom& atom : problem_.init) {
      if (!fluent_[atom.predicate]) continue;
      auto tuple = store_.find(atom.predicate, atom.arguments);
      FactId f = fact_of_tuple(atom.predicate, *tuple);
      if (new_fact[f] != none) model.initial_state.push_back(new_fact[f]);
    }
    std::sort(model.initial_state.begin(), model.initial_state.end());
    model.initial_state.erase(std::unique(model.initial_state.begin(), model.initial_state.end()),
                              model.initial_state.end());
  }

  void check_budget() {
    if (budget_ != nullptr && budget_->exhausted()) throw GroundingStopped(GroundingStopped::Reason::Budget);
  }

  core::Budget* budget_;
  std::size_t max_instances_;
  const Domain& domain_;
  const Problem& problem_;
  std::uint32_t predicate_count_;
  TupleStore store_;
  std::vector<char> fluent_;
  std::vector<std::vector<char>> type_members_;
  std::vector<std::vector<ObjectId>> objects_of_type_;
  std::vector<Schema> schemas_;
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> triggers_;  // relation -> (schema, literal)
  std::vector<std::vector<std::uint32_t>> demand_triggers_;                     // task -> its methods' demand schemas
  std::uint32_t root_demand_ = 0;
  std::uint32_t root_ = 0;
  core::SequenceSet demand_;  // task, pattern
  std::uint32_t next_demand_ = 0;
  std::vector<std::vector<std::vector<char>>> demand_masks_;  // task -> its patterns' open positions
  std::size_t instance_count_ = 0;
  std::deque<std::pair<std::uint32_t, std::uint32_t>> events_;  // (relation, tuple)
  std::vector<ObjectId> binding_;
  std::vector<ObjectId> scratch_;
  std::vector<ObjectId> lookup_arguments_;
  core::SequenceSet seen_instances_;
  core::SequenceSet ground_actions_;  // action, arguments
  std::vector<Instance> instances_;
  std::vector<GroundFormula> scratch_formulas_;
  std::unordered_map<std::uint64_t, FactId> fact_ids_;
  std::vector<GroundAtom> facts_;
};

}  // namespace

GroundModel ground(const Domain& domain, const Problem& problem, core::Budget* budget, std::size_t max_instances) {
  return Grounder(domain, problem, budget, max_instances).run();
}

std::size_t GroundModel::memory_bytes() const {
  constexpr std::size_t chunk = 16;  // malloc's overhead per allocation
  auto bytes = [&](const auto& vector) {
    using Element = typename std::decay_t<decltype(vector)>::value_type;
    return vector.capacity() * sizeof(Element) + (vector.capacity() > 0 ? chunk : 0);
  };
  auto condition_bytes = [&](const GroundCondition& c) { return bytes(c.positive) + bytes(c.negative); };
  std::size_t total = bytes(facts) + bytes(initial_state) + bytes(actions) + bytes(methods) + bytes(tasks) +
                      bytes(formulas) + condition_bytes(goal) + bytes(action_costs);
  for (const GroundAtom& atom : facts) total += bytes(atom.arguments);
  for (const GroundAction& a : actions) {
    total += bytes(a.arguments) + condition_bytes(a.precondition) + bytes(a.add) + bytes(a.del) + bytes(a.conditional);
    for (const ConditionalEffect& e : a.conditional) total += condition_bytes(e.condition);
  }
  for (const GroundMethod& m : methods)
    total += bytes(m.arguments) + condition_bytes(m.precondition) + bytes(m.subtasks);
  for (const GroundTask& t : tasks) total += bytes(t.arguments) + bytes(t.methods);
  for (const GroundFormula& f : formulas) total += bytes(f.children);
  return total + bytes(belief_facts);
}

std::string GroundModel::task_name(GroundTaskId task) const {
  const GroundTask& t = tasks[task];
  std::string name = t.lifted == none ? std::string("__root") : domain->tasks[t.lifted].name;
  for (ObjectId o : t.arguments) name += " " + problem->objects[o].name;
  return name;
}

std::string GroundModel::fact_name(FactId fact) const {
  if (fact >= first_belief_fact && fact - first_belief_fact < belief_facts.size()) {
    const BeliefFact& belief = belief_facts[fact - first_belief_fact];
    return fmt::format("({} {} {})", belief.believed_true ? "believes" : "believes-not",
                       problem->objects[belief.agent].name, fact_name(belief.fact));
  }
  const GroundAtom& atom = facts[fact];
  std::string name = "(" + domain->predicates[atom.predicate].name;
  for (ObjectId o : atom.arguments) name += " " + problem->objects[o].name;
  return name + ")";
}

}  // namespace saphari::htn
