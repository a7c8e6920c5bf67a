#include "lifted_search.hpp"

#include <algorithm>
#include <limits>
#include <set>

#include "saphari/core/rng.hpp"

namespace saphari::hatp::detail {
namespace {

using htn::Formula;
using htn::MethodId;
using htn::ObjectId;
using htn::PredicateId;
using htn::TaskId;
using htn::Term;
using htn::VariableIndex;

constexpr std::uint32_t none = htn::none;

// An argument of an achiever pattern: a parameter of the task, a constant, or anything.
constexpr std::int64_t any_argument = -1;
std::int64_t constant_argument(ObjectId o) { return -2 - std::int64_t(o); }

struct Pattern {
  PredicateId predicate = 0;
  bool positive = true;
  std::vector<std::int64_t> arguments;
  auto operator<=>(const Pattern&) const = default;
};

struct JoinLiteral {
  PredicateId predicate = 0;
  std::vector<Term> arguments;  // over the method's variables
};

// How to bind a method's variables: the literals to join, in order, and the exact checks at the end.
// A literal of the precondition checked as soon as its variables are bound: a negative atom or an
// (in)equality, so that a wrong choice fails before the variables after it are enumerated.
struct Filter {
  enum class Kind { NotAtom, Equal, NotEqual } kind = Kind::NotAtom;
  PredicateId predicate = 0;
  std::vector<Term> arguments;  // NotAtom; Equal and NotEqual compare arguments[0] and arguments[1]
  std::size_t ready = 0;        // the join depth after which all its variables are bound (0: before any)
};

struct MethodPlan {
  TaskId task = none;                                 // none for the root's initial task network
  const std::vector<Term>* task_arguments = nullptr;  // null for the root
  const htn::TaskNetwork* network = nullptr;
  const Formula* precondition = nullptr;
  std::vector<JoinLiteral> literals;
  std::vector<VariableIndex> free;  // parameters that neither the task nor a literal binds, enumerated last
  std::vector<Filter> filters;
  htn::ActionId first_action = none;  // the first subtask, when it is an action
  std::vector<Term> first_action_arguments;
};

}  // namespace

struct LiftedSearch::Impl {
  Impl(const htn::Domain& d, const htn::Problem& p, SearchStatistics& s, std::size_t visited_bytes)
      : domain(d), problem(p), statistics(s), visited(visited_bytes) {
    object_count = problem.objects.size();
    objects_of_type.resize(domain.types.size());
    is_of_type.assign(domain.types.size(), std::vector<char>(object_count, 0));
    for (htn::TypeId t = 0; t < domain.types.size(); ++t) {
      objects_of_type[t] = htn::objects_of_type(domain, problem, t);
      for (ObjectId o : objects_of_type[t]) is_of_type[t][o] = 1;
    }
    std::size_t base = 0;
    for (const htn::Predicate& predicate : domain.predicates) {
      position_base.push_back(base);
      base += predicate.parameter_types.size() * object_count;
    }
    by_position.resize(base);
    by_predicate.resize(domain.predicates.size());
    for (const htn::GroundAtom& atom : problem.init) {
      std::uint32_t id = intern_atom(atom.predicate, atom.arguments.data());
      if (!holds(id)) flip(id);
    }
    undo.clear();
    build_method_plans();
    build_goal_patterns();
    std::uint32_t root = instances.insert(root_task(), nullptr, 0).first;
    instance_goal_bits_for(root);
    push_frame(push_cell(root, no_cell, no_cell));
  }

  const htn::Domain& domain;
  const htn::Problem& problem;
  SearchStatistics& statistics;
  std::size_t object_count = 0;
  std::vector<std::vector<ObjectId>> objects_of_type;
  std::vector<std::vector<char>> is_of_type;

  // ---- the state: atoms interned as they first become true, a bitset of which hold now --------------
  core::SequenceSet atoms;
  std::vector<std::uint64_t> truth;
  std::vector<std::size_t> position_base;
  std::vector<std::vector<std::uint32_t>> by_position;
  std::vector<std::vector<std::uint32_t>> by_predicate;
  std::uint64_t state_hash = 0;
  std::vector<std::uint32_t> undo;

  static std::uint64_t zobrist(std::uint32_t atom) { return core::splitmix64(0x7a3d1ULL + atom); }
  bool holds(std::uint32_t atom) const { return atom < truth.size() * 64 && ((truth[atom >> 6] >> (atom & 63)) & 1U); }
  void flip(std::uint32_t atom) {
    truth[atom >> 6] ^= std::uint64_t{1} << (atom & 63);
    state_hash ^= zobrist(atom);
    undo.push_back(atom);
  }

  std::uint32_t intern_atom(PredicateId predicate, const ObjectId* arguments) {
    std::size_t arity = domain.predicates[predicate].parameter_types.size();
    auto [id, is_new] = atoms.insert(predicate, arguments, arity);
    if (is_new) {
      if (truth.size() * 64 <= id) truth.resize(truth.size() * 2 + 1, 0);
      by_predicate[predicate].push_back(id);
      for (std::size_t i = 0; i < arity; ++i)
        by_position[position_base[predicate] + i * object_count + arguments[i]].push_back(id);
    }
    return id;
  }

  // ---- formulas over the state -----------------------------------------------------------------------

  ObjectId value(const Term& t, const std::vector<ObjectId>& binding) const {
    return t.is_variable() ? binding[t.index] : t.index;
  }

  bool evaluate(const Formula& f, std::vector<ObjectId>& binding, const std::vector<htn::Variable>& variables) {
    using K = Formula::Kind;
    switch (f.kind) {
      case K::True: return true;
      case K::Atom: {
        ObjectId arguments[16];
        std::vector<ObjectId> large;
        ObjectId* args = arguments;
        if (f.atom.arguments.size() > 16) {
          large.resize(f.atom.arguments.size());
          args = large.data();
        }
        for (std::size_t i = 0; i < f.atom.arguments.size(); ++i) args[i] = value(f.atom.arguments[i], binding);
        auto id = atoms.find(f.atom.predicate, args, f.atom.arguments.size());
        return id && holds(*id);
      }
      case K::Equal: return value(f.left, binding) == value(f.right, binding);
      case K::Not: return !evaluate(f.children[0], binding, variables);
      case K::And:
        for (const Formula& c : f.children) {
          if (!evaluate(c, binding, variables)) return false;
        }
        return true;
      case K::Or:
        for (const Formula& c : f.children) {
          if (evaluate(c, binding, variables)) return true;
        }
        return false;
      case K::Imply: return !evaluate(f.children[0], binding, variables) || evaluate(f.children[1], binding, variables);
      case K::Forall:
      case K::Exists: return quantify(f, 0, binding, variables, f.kind == K::Forall);
    }
    return false;
  }

  bool quantify(const Formula& f, std::size_t i, std::vector<ObjectId>& binding,
                const std::vector<htn::Variable>& variables, bool universal) {
    if (i == f.bound.size()) return evaluate(f.children[0], binding, variables);
    for (ObjectId o : objects_of_type[variables[f.bound[i]].type]) {
      binding[f.bound[i]] = o;
      if (quantify(f, i + 1, binding, variables, universal) != universal) return !universal;
    }
    return universal;
  }

  bool action_applicable(htn::ActionId a, const ObjectId* arguments) {
    const htn::Action& action = domain.actions[a];
    std::vector<ObjectId> binding(arguments, arguments + action.parameter_count);
    binding.resize(action.variables.size(), none);
    return evaluate(action.precondition, binding, action.variables);
  }

  void apply_action(htn::ActionId a, const ObjectId* arguments) {
    const htn::Action& action = domain.actions[a];
    std::vector<ObjectId> binding(arguments, arguments + action.parameter_count);
    binding.resize(action.variables.size(), none);
    // Every condition in the state before the action, then deletes, then adds.
    std::vector<std::pair<std::uint32_t, bool>> changes;  // (offset into ground arguments, add)
    std::vector<ObjectId> ground;
    std::vector<PredicateId> predicates;
    for (const htn::Effect& effect : action.effects) {
      collect_effect(action, effect, 0, binding, changes, ground, predicates);
    }
    for (int pass = 0; pass < 2; ++pass) {
      bool adding = pass == 1;
      for (std::size_t k = 0; k < changes.size(); ++k) {
        if (changes[k].second != adding) continue;
        const ObjectId* args = ground.data() + changes[k].first;
        if (adding) {
          std::uint32_t id = intern_atom(predicates[k], args);
          if (!holds(id)) flip(id);
        } else {
          auto id = atoms.find(predicates[k], args, domain.predicates[predicates[k]].parameter_types.size());
          if (id && holds(*id)) flip(*id);
        }
      }
    }
  }

  void collect_effect(const htn::Action& action, const htn::Effect& effect, std::size_t i,
                      std::vector<ObjectId>& binding, std::vector<std::pair<std::uint32_t, bool>>& changes,
                      std::vector<ObjectId>& ground, std::vector<PredicateId>& predicates) {
    if (i < effect.bound.size()) {
      for (ObjectId o : objects_of_type[action.variables[effect.bound[i]].type]) {
        binding[effect.bound[i]] = o;
        collect_effect(action, effect, i + 1, binding, changes, ground, predicates);
      }
      return;
    }
    if (effect.condition.kind != Formula::Kind::True && !evaluate(effect.condition, binding, action.variables)) return;
    changes.emplace_back(static_cast<std::uint32_t>(ground.size()), !effect.negative);
    predicates.push_back(effect.atom.predicate);
    for (const Term& t : effect.atom.arguments) ground.push_back(value(t, binding));
  }

  // ---- methods: joins on the state -------------------------------------------------------------------

  std::vector<MethodPlan> method_plans;  // the domain's methods, then the root's initial task network
  std::vector<std::vector<MethodId>> methods_of_task;
  TaskId root_task() const { return static_cast<TaskId>(domain.tasks.size()); }

  void add_literals(const Formula& f, std::uint32_t parameter_count, const std::vector<Term>* mapping,
                    MethodPlan& plan) {
    if (f.kind == Formula::Kind::And) {
      for (const Formula& c : f.children) add_literals(c, parameter_count, mapping, plan);
      return;
    }
    auto map_terms = [&](const std::vector<Term>& terms, std::vector<Term>& into) {
      for (const Term& t : terms) {
        if (t.is_variable() && t.index >= parameter_count) return false;
        into.push_back(t.is_variable() && mapping != nullptr ? (*mapping)[t.index] : t);
      }
      return true;
    };
    if (f.kind == Formula::Kind::Equal ||
        (f.kind == Formula::Kind::Not && f.children[0].kind != Formula::Kind::Or &&
         (f.children[0].kind == Formula::Kind::Atom || f.children[0].kind == Formula::Kind::Equal))) {
      const Formula& inner = f.kind == Formula::Kind::Not ? f.children[0] : f;
      Filter filter;
      bool mapped = inner.kind == Formula::Kind::Atom ? map_terms(inner.atom.arguments, filter.arguments)
                                                      : map_terms({inner.left, inner.right}, filter.arguments);
      if (!mapped) return;
      filter.kind = inner.kind == Formula::Kind::Atom ? Filter::Kind::NotAtom
                    : f.kind == Formula::Kind::Not    ? Filter::Kind::NotEqual
                                                      : Filter::Kind::Equal;
      filter.predicate = inner.kind == Formula::Kind::Atom ? inner.atom.predicate : 0;
      plan.filters.push_back(std::move(filter));
      return;
    }
    if (f.kind != Formula::Kind::Atom) return;
    JoinLiteral literal{f.atom.predicate, {}};
    for (const Term& t : f.atom.arguments) {
      if (!t.is_variable()) {
        literal.arguments.push_back(t);
      } else if (t.index >= parameter_count) {
        return;  // a quantified variable: left to the exact check
      } else {
        literal.arguments.push_back(mapping != nullptr ? (*mapping)[t.index] : t);
      }
    }
    plan.literals.push_back(std::move(literal));
  }

  void build_method_plans() {
    methods_of_task.resize(domain.tasks.size() + 1);
    auto build = [&](MethodPlan plan) {
      const htn::TaskNetwork& network = *plan.network;
      add_literals(*plan.precondition, network.parameter_count, nullptr, plan);
      if (!network.order.empty()) {
        const htn::Subtask& first = network.subtasks[network.order[0]];
        const htn::Task& task = domain.tasks[first.task];
        if (task.primitive) {
          plan.first_action = task.action;
          plan.first_action_arguments = first.arguments;
          add_literals(domain.actions[task.action].precondition, domain.actions[task.action].parameter_count,
                       &first.arguments, plan);
        }
      }
      order_literals(plan);
      place_filters(plan);
      method_plans.push_back(std::move(plan));
    };
    for (MethodId m = 0; m < domain.methods.size(); ++m) {
      const htn::Method& method = domain.methods[m];
      MethodPlan plan;
      plan.task = method.task;
      plan.task_arguments = &method.task_arguments;
      plan.network = &method.network;
      plan.precondition = &method.precondition;
      build(std::move(plan));
      methods_of_task[method.task].push_back(m);
    }
    const htn::TaskNetwork& initial = *problem.initial_network;
    MethodPlan root;
    root.network = &initial;
    root.precondition = &initial.constraints;
    build(std::move(root));
    methods_of_task[root_task()].push_back(static_cast<MethodId>(domain.methods.size()));
  }

  // The free parameters, and after which join depth each filter can be checked: depths count the literals,
  // then the free parameters, in the order they are bound.
  void place_filters(MethodPlan& plan) {
    const std::size_t variables = plan.network->variables.size();
    std::vector<std::size_t> bound_at(variables, SIZE_MAX);
    if (plan.task_arguments != nullptr) {
      for (const Term& t : *plan.task_arguments) {
        if (t.is_variable()) bound_at[t.index] = 0;
      }
    }
    for (std::size_t d = 0; d < plan.literals.size(); ++d) {
      for (const Term& t : plan.literals[d].arguments) {
        if (t.is_variable() && bound_at[t.index] == SIZE_MAX) bound_at[t.index] = d + 1;
      }
    }
    for (VariableIndex v = 0; v < plan.network->parameter_count; ++v) {
      if (bound_at[v] == SIZE_MAX) {
        plan.free.push_back(v);
        bound_at[v] = plan.literals.size() + plan.free.size();
      }
    }
    for (Filter& filter : plan.filters) {
      filter.ready = 0;
      for (const Term& t : filter.arguments) {
        if (t.is_variable()) filter.ready = std::max(filter.ready, bound_at[t.index]);
      }
    }
  }

  // Greedy: next the literal with most arguments bound (the task's arguments are bound from the start).
  void order_literals(MethodPlan& plan) {
    std::vector<char> bound(plan.network->variables.size(), 0);
    if (plan.task_arguments != nullptr) {
      for (const Term& t : *plan.task_arguments) {
        if (t.is_variable()) bound[t.index] = 1;
      }
    }
    std::vector<JoinLiteral> ordered;
    std::vector<char> used(plan.literals.size(), 0);
    for (std::size_t step = 0; step < plan.literals.size(); ++step) {
      std::size_t best = plan.literals.size();
      int best_score = std::numeric_limits<int>::min();
      for (std::size_t i = 0; i < plan.literals.size(); ++i) {
        if (used[i]) continue;
        int score = 0;
        for (const Term& t : plan.literals[i].arguments) score += (!t.is_variable() || bound[t.index]) ? 2 : 0;
        score = score * 4 - static_cast<int>(plan.literals[i].arguments.size());
        if (score > best_score) {
          best_score = score;
          best = i;
        }
      }
      used[best] = 1;
      for (const Term& t : plan.literals[best].arguments) {
        if (t.is_variable()) bound[t.index] = 1;
      }
      ordered.push_back(plan.literals[best]);
    }
    plan.literals = std::move(ordered);
  }

  // The bindings of a method's parameters for a task instance, one at a time: a backtracking join over the
  // current state with an explicit stack, so that a method with millions of bindings costs only the ones
  // the search tries. The state is the same each time the cursor resumes (the search undoes its children).
  struct Level {
    const std::vector<std::uint32_t>* candidates = nullptr;  // a literal's atoms; null for a free variable
    std::size_t count = 0;
    std::size_t next = 0;
    std::vector<VariableIndex> newly;
  };
  struct Cursor {
    MethodId method = none;
    std::vector<ObjectId> binding;
    std::vector<VariableIndex> free;  // parameters neither the task nor a literal binds
    std::vector<Level> levels;
    bool started = false;
  };

  void start_cursor(Cursor& cursor, MethodId m, const ObjectId* task_arguments) {
    const MethodPlan& plan = method_plans[m];
    cursor = Cursor{};
    cursor.method = m;
    cursor.binding.assign(plan.network->variables.size(), none);
    if (plan.task_arguments != nullptr) {
      for (std::size_t i = 0; i < plan.task_arguments->size(); ++i) {
        const Term& t = (*plan.task_arguments)[i];
        ObjectId& slot = cursor.binding[t.index];
        bool fits = !t.is_variable() ? t.index == task_arguments[i]
                    : slot == none   ? is_of_type[plan.network->variables[t.index].type][task_arguments[i]] != 0
                                     : slot == task_arguments[i];
        if (!fits) {
          cursor.started = true;  // no binding at all: levels stay empty
          return;
        }
        if (t.is_variable()) slot = task_arguments[i];
      }
    }
    cursor.free = plan.free;
    if (!filters_hold(plan, cursor.binding, 0)) cursor.started = true;  // no binding at all
  }

  bool filters_hold(const MethodPlan& plan, const std::vector<ObjectId>& binding, std::size_t depth) {
    for (const Filter& filter : plan.filters) {
      if (filter.ready != depth) continue;
      if (filter.kind == Filter::Kind::NotAtom) {
        ObjectId args[16];
        if (filter.arguments.size() > 16) continue;  // left to the exact check at the end
        for (std::size_t i = 0; i < filter.arguments.size(); ++i) args[i] = value(filter.arguments[i], binding);
        auto atom = atoms.find(filter.predicate, args, filter.arguments.size());
        if (atom && holds(*atom)) return false;
      } else {
        bool equal = value(filter.arguments[0], binding) == value(filter.arguments[1], binding);
        if (equal != (filter.kind == Filter::Kind::Equal)) return false;
      }
    }
    return true;
  }

  void open_level(Cursor& cursor, std::size_t depth) {
    const MethodPlan& plan = method_plans[cursor.method];
    Level level;
    if (depth < plan.literals.size()) {
      const JoinLiteral& literal = plan.literals[depth];
      level.candidates = &by_predicate[literal.predicate];
      for (std::size_t p = 0; p < literal.arguments.size(); ++p) {
        const Term& t = literal.arguments[p];
        ObjectId v = t.is_variable() ? cursor.binding[t.index] : t.index;
        if (v == none) continue;
        const auto& list = by_position[position_base[literal.predicate] + p * object_count + v];
        if (list.size() < level.candidates->size()) level.candidates = &list;
      }
      level.count = level.candidates->size();
    } else {
      VariableIndex v = cursor.free[depth - plan.literals.size()];
      level.count = objects_of_type[plan.network->variables[v].type].size();
    }
    cursor.levels.push_back(std::move(level));
  }

  // Binds the next choice at the deepest level; false when that level has no choice left.
  bool choose(Cursor& cursor) {
    const MethodPlan& plan = method_plans[cursor.method];
    std::size_t depth = cursor.levels.size() - 1;
    Level& level = cursor.levels.back();
    for (VariableIndex v : level.newly) cursor.binding[v] = none;
    level.newly.clear();
    if (level.candidates == nullptr) {
      VariableIndex v = cursor.free[depth - plan.literals.size()];
      if (level.next >= level.count) return false;
      ++statistics.candidates;
      cursor.binding[v] = objects_of_type[plan.network->variables[v].type][level.next++];
      level.newly.push_back(v);
      return true;
    }
    const JoinLiteral& literal = plan.literals[depth];
    while (level.next < level.count) {
      std::uint32_t atom = (*level.candidates)[level.next++];
      ++statistics.candidates;
      if (!holds(atom)) continue;
      const ObjectId* args = atoms.values(atom);
      bool consistent = true;
      for (std::size_t p = 0; p < literal.arguments.size() && consistent; ++p) {
        const Term& t = literal.arguments[p];
        if (!t.is_variable()) {
          consistent = t.index == args[p];
        } else if (cursor.binding[t.index] == none) {
          consistent = is_of_type[plan.network->variables[t.index].type][args[p]] != 0;
          if (consistent) {
            cursor.binding[t.index] = args[p];
            level.newly.push_back(t.index);
          }
        } else {
          consistent = cursor.binding[t.index] == args[p];
        }
      }
      if (consistent) return true;
      for (VariableIndex v : level.newly) cursor.binding[v] = none;
      level.newly.clear();
    }
    return false;
  }

  bool leaf_holds(Cursor& cursor) {
    const MethodPlan& plan = method_plans[cursor.method];
    if (!evaluate(*plan.precondition, cursor.binding, plan.network->variables)) return false;
    if (plan.first_action == none) return true;
    std::vector<ObjectId> args;
    for (const Term& t : plan.first_action_arguments) args.push_back(value(t, cursor.binding));
    return action_applicable(plan.first_action, args.data());
  }

  enum class Next { Found, Exhausted, Paused };

  // Work units (candidates looked at) one run() may spend: a method with millions of failing bindings then
  // pauses, and the search resumes it on its next turn instead of ignoring the time limit meanwhile.
  static constexpr std::uint64_t work_limit_ = 200'000;
  // What creating a child costs in those units, per subtask and word of goal achievers it pushes: a node
  // whose children are all dead ends (bindings of free variables) then pauses too.
  static constexpr std::uint64_t generation_work_ = 16;
  std::uint64_t work_ = 0;

  // Advances to the next binding that satisfies the method's precondition and its first action's.
  Next next_binding(Cursor& cursor) {
    const MethodPlan& plan = method_plans[cursor.method];
    std::size_t depth_total = plan.literals.size() + cursor.free.size();
    if (!cursor.started) {
      cursor.started = true;
      if (depth_total == 0) return leaf_holds(cursor) ? Next::Found : Next::Exhausted;
      open_level(cursor, 0);
    } else if (depth_total == 0 || cursor.levels.empty()) {
      return Next::Exhausted;
    }
    while (!cursor.levels.empty()) {
      if (++work_ > work_limit_) return Next::Paused;
      if (!choose(cursor)) {
        cursor.levels.pop_back();
        continue;
      }
      if (!filters_hold(plan, cursor.binding, cursor.levels.size())) continue;
      if (cursor.levels.size() < depth_total) {
        open_level(cursor, cursor.levels.size());
        continue;
      }
      if (leaf_holds(cursor)) return Next::Found;
    }
    return Next::Exhausted;
  }

  // ---- task lists, loop records, goal achievers ------------------------------------------------------

  core::SequenceSet instances;  // prefix: the task (root_task() for the root), values: its arguments
  struct Cell {
    std::uint32_t instance = 0;
    std::uint32_t next = no_cell;
    std::uint32_t record = no_cell;
    std::uint64_t hash = 0;
  };
  std::vector<Cell> cells;
  struct Record {
    std::uint32_t instance;
    std::uint64_t state_hash;
    std::uint32_t parent;
  };
  std::vector<Record> records;

  struct GoalLiteral {
    PredicateId predicate;
    std::vector<ObjectId> arguments;
    bool positive;
  };
  std::vector<GoalLiteral> goal_literals;
  std::size_t goal_words = 0;
  std::vector<std::vector<Pattern>> patterns_of_task;
  std::vector<std::uint64_t> instance_bits;  // per instance, goal_words words: the literals it can make true
  std::vector<std::uint64_t> cell_bits;      // per cell: of the whole list from it on

  std::uint64_t list_hash(std::uint32_t list) const {
    return list == no_cell ? 0x51ed270b27a4b4e1ULL : cells[list].hash;
  }

  std::uint32_t push_cell(std::uint32_t instance, std::uint32_t next, std::uint32_t record) {
    Cell cell{instance, next, record,
              core::splitmix64(instance ^ core::splitmix64(list_hash(next) + 0x632be59bd9b4e019ULL))};
    cells.push_back(cell);
    for (std::size_t w = 0; w < goal_words; ++w) {
      cell_bits.push_back(instance_bits[std::size_t(instance) * goal_words + w] |
                          (next == no_cell ? 0 : cell_bits[std::size_t(next) * goal_words + w]));
    }
    return static_cast<std::uint32_t>(cells.size() - 1);
  }

  void truncate_cells(std::uint32_t size) {
    cells.resize(size);
    cell_bits.resize(std::size_t(size) * goal_words);
  }

  void collect_goal_literals(const Formula& f) {
    if (f.kind == Formula::Kind::And) {
      for (const Formula& c : f.children) collect_goal_literals(c);
      return;
    }
    const Formula* atom = &f;
    bool positive = true;
    if (f.kind == Formula::Kind::Not) {
      atom = &f.children[0];
      positive = false;
    }
    if (atom->kind != Formula::Kind::Atom) return;
    GoalLiteral literal{atom->atom.predicate, {}, positive};
    for (const Term& t : atom->atom.arguments) {
      if (t.is_variable()) return;
      literal.arguments.push_back(t.index);
    }
    goal_literals.push_back(std::move(literal));
  }

  // Which atoms a task's refinements may add or delete, as patterns over its parameters, by a fixpoint over
  // the lifted task decomposition graph.
  void build_goal_patterns() {
    collect_goal_literals(problem.goal);
    goal_words = (goal_literals.size() + 63) / 64;
    std::vector<std::set<Pattern>> patterns(domain.tasks.size() + 1);
    for (const htn::Action& action : domain.actions) {
      for (const htn::Effect& effect : action.effects) {
        Pattern pattern{effect.atom.predicate, !effect.negative, {}};
        for (const Term& t : effect.atom.arguments) {
          pattern.arguments.push_back(!t.is_variable()                   ? constant_argument(t.index)
                                      : t.index < action.parameter_count ? std::int64_t(t.index)
                                                                         : any_argument);
        }
        patterns[action.task].insert(std::move(pattern));
      }
    }
    for (bool changed = true; changed;) {
      changed = false;
      for (const MethodPlan& plan : method_plans) {
        TaskId owner = plan.task == none ? root_task() : plan.task;
        for (const htn::Subtask& subtask : plan.network->subtasks) {
          std::vector<Pattern> from(patterns[subtask.task].begin(), patterns[subtask.task].end());
          for (const Pattern& p : from) {
            Pattern mapped{p.predicate, p.positive, {}};
            for (std::int64_t a : p.arguments) mapped.arguments.push_back(map_argument(a, subtask, plan));
            if (patterns[owner].insert(std::move(mapped)).second) changed = true;
          }
        }
      }
    }
    patterns_of_task.resize(patterns.size());
    for (std::size_t t = 0; t < patterns.size(); ++t) {
      for (const Pattern& p : patterns[t]) {
        bool relevant = std::any_of(goal_literals.begin(), goal_literals.end(), [&](const GoalLiteral& g) {
          return g.predicate == p.predicate && g.positive == p.positive;
        });
        if (relevant) patterns_of_task[t].push_back(p);
      }
    }
  }

  std::int64_t map_argument(std::int64_t argument, const htn::Subtask& subtask, const MethodPlan& plan) const {
    if (argument < 0) return argument;
    const Term& t = subtask.arguments[static_cast<std::size_t>(argument)];
    if (!t.is_variable()) return constant_argument(t.index);
    if (plan.task_arguments != nullptr) {
      for (std::size_t i = 0; i < plan.task_arguments->size(); ++i) {
        const Term& own = (*plan.task_arguments)[i];
        if (own.is_variable() && own.index == t.index) return std::int64_t(i);
      }
    }
    return any_argument;
  }

  void instance_goal_bits_for(std::uint32_t instance) {
    if (instance_bits.size() >= (std::size_t(instance) + 1) * goal_words) return;
    instance_bits.resize((std::size_t(instance) + 1) * goal_words, 0);
    TaskId task = instances.prefix(instance);
    const ObjectId* args = instances.values(instance);
    for (std::size_t g = 0; g < goal_literals.size(); ++g) {
      const GoalLiteral& literal = goal_literals[g];
      for (const Pattern& p : patterns_of_task[task]) {
        if (p.predicate != literal.predicate || p.positive != literal.positive) continue;
        bool match = true;
        for (std::size_t k = 0; k < p.arguments.size() && match; ++k) {
          std::int64_t a = p.arguments[k];
          if (a >= 0) {
            match = args[a] == literal.arguments[k];
          } else if (a != any_argument) {
            match = ObjectId(-2 - a) == literal.arguments[k];
          }
        }
        if (match) {
          instance_bits[std::size_t(instance) * goal_words + g / 64] |= std::uint64_t{1} << (g % 64);
          break;
        }
      }
    }
  }

  std::uint32_t intern_instance(TaskId task, const std::vector<ObjectId>& arguments) {
    std::uint32_t id = instances.insert(task, arguments.data(), arguments.size()).first;
    instance_goal_bits_for(id);
    return id;
  }

  bool goal_unreachable(std::uint32_t list) {
    for (std::size_t g = 0; g < goal_literals.size(); ++g) {
      const GoalLiteral& literal = goal_literals[g];
      auto atom = atoms.find(literal.predicate, literal.arguments.data(), literal.arguments.size());
      if ((atom && holds(*atom)) == literal.positive) continue;
      if (list == no_cell || ((cell_bits[std::size_t(list) * goal_words + g / 64] >> (g % 64)) & 1U) == 0) return true;
    }
    return false;
  }

  // ---- the depth-first search ------------------------------------------------------------------------

  struct Frame {
    std::uint32_t list = no_cell;
    std::uint32_t cells_mark = 0;
    std::uint32_t records_mark = 0;
    std::uint32_t record = no_cell;
    std::uint32_t next_method = 0;  // index into methods_of_task of the task
    Cursor cursor;                  // the bindings of the method being tried (cursor.method)
    std::vector<ObjectId> binding;  // the method's parameters for the current child
    bool entered = false;
    bool applied = false;
    std::uint32_t undo_mark = 0;
    std::uint64_t hash_before = 0;
  };
  std::vector<Frame> stack;
  VisitedSet visited;

  void push_frame(std::uint32_t list) {
    Frame frame;
    frame.list = list;
    frame.cells_mark = static_cast<std::uint32_t>(cells.size());
    frame.records_mark = static_cast<std::uint32_t>(records.size());
    stack.push_back(std::move(frame));
    if (stack.size() > statistics.max_depth) statistics.max_depth = stack.size();
  }

  void pop_frame() {
    Frame& frame = stack.back();
    if (frame.applied) {
      for (std::size_t i = undo.size(); i-- > frame.undo_mark;) {
        std::uint32_t atom = undo[i];
        truth[atom >> 6] ^= std::uint64_t{1} << (atom & 63);
      }
      undo.resize(frame.undo_mark);
      state_hash = frame.hash_before;
    }
    truncate_cells(frame.cells_mark);
    records.resize(frame.records_mark);
    stack.pop_back();
  }

  bool on_loop(std::uint32_t instance, std::uint32_t record) const {
    for (std::uint32_t r = record; r != no_cell; r = records[r].parent) {
      if (records[r].instance == instance && records[r].state_hash == state_hash) return true;
    }
    return false;
  }

  bool goal_holds() {
    std::vector<ObjectId> binding(problem.goal_variables.size(), none);
    return evaluate(problem.goal, binding, problem.goal_variables);
  }

  StepResult run(std::uint64_t node_budget) {
    work_ = 0;
    for (std::uint64_t spent = 0; spent < node_budget;) {
      if (stack.empty()) return StepResult::Exhausted;
      Frame& frame = stack.back();
      if (!frame.entered) {
        frame.entered = true;
        if (frame.list == no_cell) {
          if (goal_holds()) return StepResult::Solved;
          pop_frame();
          continue;
        }
        if (!visited.insert(state_hash, list_hash(frame.list))) {
          ++statistics.duplicates;
          pop_frame();
          continue;
        }
        if (goal_unreachable(frame.list)) {
          ++statistics.dead_ends;
          pop_frame();
          continue;
        }
        ++spent;
        ++statistics.expanded;
        Cell cell = cells[frame.list];
        TaskId task = instances.prefix(cell.instance);
        if (task != root_task() && domain.tasks[task].primitive) {
          const ObjectId* args = instances.values(cell.instance);
          htn::ActionId action = domain.tasks[task].action;
          if (!action_applicable(action, args)) {
            pop_frame();
            continue;
          }
          frame.undo_mark = static_cast<std::uint32_t>(undo.size());
          frame.hash_before = state_hash;
          apply_action(action, args);
          frame.applied = true;
          ++statistics.generated;
          push_frame(cell.next);
          continue;
        }
        if (on_loop(cell.instance, cell.record)) {
          ++statistics.loops;
          pop_frame();
          continue;
        }
        frame.record = static_cast<std::uint32_t>(records.size());
        records.push_back({cell.instance, state_hash, cell.record});
        frame.cells_mark = static_cast<std::uint32_t>(cells.size());
      } else if (frame.applied) {
        pop_frame();
        continue;
      }
      // A compound task: the next binding of the current method, or the first of the next method.
      Cell cell = cells[frame.list];
      TaskId task = instances.prefix(cell.instance);
      const std::vector<MethodId>& methods = methods_of_task[task];
      truncate_cells(frame.cells_mark);
      Next next = frame.cursor.method != none ? next_binding(frame.cursor) : Next::Exhausted;
      while (next == Next::Exhausted && frame.next_method < methods.size()) {
        start_cursor(frame.cursor, methods[frame.next_method++], instances.values(cell.instance));
        next = next_binding(frame.cursor);
      }
      if (next == Next::Paused) return StepResult::Continue;  // this frame resumes on the next turn
      if (next == Next::Exhausted) {
        pop_frame();
        continue;
      }
      const MethodPlan& plan = method_plans[frame.cursor.method];
      frame.binding.assign(frame.cursor.binding.begin(), frame.cursor.binding.begin() + plan.network->parameter_count);
      const std::vector<ObjectId>& binding = frame.binding;
      std::uint32_t list = cell.next;
      std::uint32_t record = frame.record;
      for (std::size_t i = plan.network->order.size(); i-- > 0;) {
        const htn::Subtask& subtask = plan.network->subtasks[plan.network->order[i]];
        std::vector<ObjectId> args;
        for (const Term& t : subtask.arguments) args.push_back(value(t, binding));
        list = push_cell(intern_instance(subtask.task, args), list, record);
      }
      ++statistics.generated;
      work_ += generation_work_ * (1 + plan.network->order.size() * goal_words);
      push_frame(list);
    }
    return StepResult::Continue;
  }

  MemoryUse memory_use() const {
    MemoryUse use;
    use.add(visited.memory_use());
    use.add_vector(atoms.memory_bytes());
    use.add_vector(instances.memory_bytes());
    use.add_vector(cells.capacity() * sizeof(Cell) + cell_bits.capacity() * 8);  // they grow together
    use.add_vector(records.capacity() * sizeof(Record));
    use.add_vector(instance_bits.capacity() * 8);
    use.add_vector(truth.capacity() * 8);
    use.add_vector(undo.capacity() * 4);
    use.add_vector(stack.capacity() * sizeof(Frame));
    return use;
  }

  plan::Plan solution() const {
    auto names = [&](const ObjectId* objects, std::size_t count) {
      std::vector<std::string> result;
      for (std::size_t i = 0; i < count; ++i) result.push_back(problem.objects[objects[i]].name);
      return result;
    };
    std::vector<RefinementStep> steps;
    for (std::size_t i = 0; i + 1 < stack.size(); ++i) {
      const Frame& frame = stack[i];
      std::uint32_t instance = cells[frame.list].instance;
      TaskId task = instances.prefix(instance);
      RefinementStep step;
      if (frame.applied) {
        step.name = domain.tasks[task].name;
        step.arguments = names(instances.values(instance), instances.length(instance));
      } else {
        const MethodPlan& plan = method_plans[frame.cursor.method];
        step.is_method = true;
        step.subtask_count = plan.network->subtasks.size();
        if (plan.task != none) {
          step.name = domain.methods[frame.cursor.method].name;
          step.transparent = domain.methods[frame.cursor.method].auxiliary;
          step.task = domain.tasks[task].name;
          step.task_arguments = names(instances.values(instance), instances.length(instance));
        }
      }
      steps.push_back(std::move(step));
    }
    return build_plan(domain.name, problem.name, steps);
  }
};

LiftedSearch::LiftedSearch(const htn::Domain& domain, const htn::Problem& problem, SearchStatistics& statistics,
                           std::size_t visited_bytes)
    : impl_(std::make_unique<Impl>(domain, problem, statistics, visited_bytes)) {}

LiftedSearch::~LiftedSearch() = default;

StepResult LiftedSearch::run(std::uint64_t node_budget) { return impl_->run(node_budget); }

plan::Plan LiftedSearch::solution() const { return impl_->solution(); }

MemoryUse LiftedSearch::memory_use() const { return impl_->memory_use(); }

}  // namespace saphari::hatp::detail
