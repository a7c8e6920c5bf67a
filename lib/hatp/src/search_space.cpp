#include "search_space.hpp"

#include <algorithm>
#include <limits>

#include "saphari/core/rng.hpp"

namespace saphari::hatp::detail {
namespace {

std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
  return core::splitmix64(a ^ core::splitmix64(b + 0x632be59bd9b4e019ULL));
}

void merge_sorted(std::vector<FactId>& into, const std::vector<FactId>& from) {
  std::vector<FactId> merged;
  std::set_union(into.begin(), into.end(), from.begin(), from.end(), std::back_inserter(merged));
  into = std::move(merged);
}

// Per-task bitsets of `words` words: each task gets the union of its subtasks' bits, over every method, to a
// fixpoint (the decomposition graph may have cycles).
void unite_over_decompositions(const htn::GroundModel& model, std::size_t words, std::vector<std::uint64_t>& bits) {
  for (bool changed = true; changed;) {
    changed = false;
    for (const htn::GroundMethod& method : model.methods) {
      std::uint64_t* into = bits.data() + std::size_t(method.task) * words;
      for (GroundTaskId s : method.subtasks) {
        const std::uint64_t* from = bits.data() + std::size_t(s) * words;
        for (std::size_t w = 0; w < words; ++w) {
          if ((from[w] & ~into[w]) != 0) {
            into[w] |= from[w];
            changed = true;
          }
        }
      }
    }
  }
}

}  // namespace

void SearchModel::goal_literals_and_achievers(const htn::GroundModel& model) {
  for (FactId f : model.goal.positive) goal_literals.emplace_back(f, true);
  for (FactId f : model.goal.negative) goal_literals.emplace_back(f, false);
  goal_words = (goal_literals.size() + 63) / 64;
  goal_achievers.assign(model.tasks.size() * goal_words, 0);
  if (goal_words == 0) return;
  std::vector<std::uint32_t> literal_of_add(model.facts.size(), htn::none);
  std::vector<std::uint32_t> literal_of_del(model.facts.size(), htn::none);
  for (std::uint32_t i = 0; i < goal_literals.size(); ++i) {
    (goal_literals[i].second ? literal_of_add : literal_of_del)[goal_literals[i].first] = i;
  }
  auto bits = [&](GroundTaskId t) { return goal_achievers.data() + std::size_t(t) * goal_words; };
  auto mark = [&](GroundTaskId t, std::uint32_t literal) {
    if (literal != htn::none) bits(t)[literal >> 6] |= std::uint64_t{1} << (literal & 63);
  };
  for (GroundTaskId t = 0; t < model.tasks.size(); ++t) {
    if (!model.tasks[t].primitive) continue;
    const htn::GroundAction& action = model.actions[model.tasks[t].action];
    for (FactId f : action.add) mark(t, literal_of_add[f]);
    for (FactId f : action.del) mark(t, literal_of_del[f]);
    for (const htn::ConditionalEffect& e : action.conditional)
      mark(t, (e.add ? literal_of_add : literal_of_del)[e.fact]);
  }
  unite_over_decompositions(model, goal_words, goal_achievers);
}

SearchModel::SearchModel(const htn::GroundModel& model)
    : ground(model), goal_support(model, std::max<std::size_t>(std::size_t{16} << 20, model.memory_bytes() / 2)) {
  state_words = (model.facts.size() + 63) / 64;
  zobrist.resize(model.facts.size());
  for (FactId f = 0; f < model.facts.size(); ++f) zobrist[f] = core::splitmix64(0x5a9ba41ULL + f);

  method_condition.reserve(model.methods.size());
  for (const htn::GroundMethod& method : model.methods) {
    htn::GroundCondition condition = method.precondition;
    if (!method.subtasks.empty() && model.tasks[method.subtasks[0]].primitive) {
      const htn::GroundCondition& first = model.actions[model.tasks[method.subtasks[0]].action].precondition;
      merge_sorted(condition.positive, first.positive);
      merge_sorted(condition.negative, first.negative);
      if (condition.residual == htn::none) condition.residual = first.residual;
    }
    method_condition.push_back(std::move(condition));
  }

  goal_literals_and_achievers(model);

  // Bellman-Ford style fixpoint: the graph is small and usually shallow.
  constexpr std::uint32_t infinite = std::numeric_limits<std::uint32_t>::max() / 4;
  min_actions.assign(model.tasks.size(), infinite);
  for (GroundTaskId t = 0; t < model.tasks.size(); ++t) {
    if (model.tasks[t].primitive) min_actions[t] = 1;
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (const htn::GroundMethod& method : model.methods) {
      std::uint64_t sum = 0;
      for (GroundTaskId s : method.subtasks) sum += min_actions[s];
      if (sum < min_actions[method.task]) {
        min_actions[method.task] = static_cast<std::uint32_t>(sum);
        changed = true;
      }
    }
  }
}

void SearchModel::compute_min_cost() {
  min_cost.assign(ground.tasks.size(), std::numeric_limits<double>::infinity());
  for (GroundTaskId t = 0; t < ground.tasks.size(); ++t) {
    if (ground.tasks[t].primitive) min_cost[t] = ground.action_cost(ground.tasks[t].action);
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (const htn::GroundMethod& method : ground.methods) {
      double sum = 0;
      for (GroundTaskId s : method.subtasks) sum += min_cost[s];
      // Strictly lower by more than rounding, so that zero-cost cycles end.
      if (sum < min_cost[method.task] - 1e-12) {
        min_cost[method.task] = sum;
        changed = true;
      }
    }
  }
}

bool satisfied(const SearchModel& model, const htn::GroundCondition& condition, const State& state) {
  return htn::satisfied(model.ground, condition, [&](FactId f) { return holds(state, f); });
}

State initial_state(const SearchModel& model, std::uint64_t& hash) {
  State state(model.state_words, 0);
  hash = 0;
  for (FactId f : model.ground.initial_state) {
    state[f >> 6] |= std::uint64_t{1} << (f & 63);
    hash ^= model.zobrist[f];
  }
  return state;
}

void apply(const SearchModel& model, const htn::GroundAction& action, State& state, std::uint64_t& hash,
           std::vector<FactId>& changed) {
  changed.clear();
  // Conditions first, all in the state before the action.
  std::vector<const htn::ConditionalEffect*> firing;
  for (const htn::ConditionalEffect& effect : action.conditional) {
    if (satisfied(model, effect.condition, state)) firing.push_back(&effect);
  }
  auto set = [&](FactId f, bool value) {
    if (holds(state, f) == value) return;
    state[f >> 6] ^= std::uint64_t{1} << (f & 63);
    hash ^= model.zobrist[f];
    changed.push_back(f);
  };
  for (FactId f : action.del) set(f, false);
  for (const auto* effect : firing) {
    if (!effect->add) set(effect->fact, false);
  }
  for (FactId f : action.add) set(f, true);
  for (const auto* effect : firing) {
    if (effect->add) set(effect->fact, true);
  }
}

std::uint32_t TaskLists::push(const SearchModel& model, GroundTaskId task, std::uint32_t next, std::uint32_t record) {
  Cell cell;
  cell.task = task;
  cell.next = next;
  cell.record = record;
  cell.min_actions = model.min_actions[task] + min_actions(next);
  cell.hash = mix(task, hash(next));
  *cells_.append() = cell;
  const std::uint64_t* own = model.goal_achievers.data() + std::size_t(task) * goal_words_;
  const std::uint64_t* rest = goal_bits(next);
  std::uint64_t* bits = goal_bits_.append();
  for (std::size_t w = 0; w < goal_words_; ++w) bits[w] = own[w] | (rest != nullptr ? rest[w] : 0);
  return static_cast<std::uint32_t>(cells_.size() - 1);
}

bool goal_unreachable(const SearchModel& model, const TaskLists& lists, std::uint32_t list, const State& state) {
  const std::uint64_t* achievable = lists.goal_bits(list);
  for (std::uint32_t i = 0; i < model.goal_literals.size(); ++i) {
    auto [fact, positive] = model.goal_literals[i];
    if (holds(state, fact) == positive) continue;
    if (achievable == nullptr || ((achievable[i >> 6] >> (i & 63)) & 1U) == 0) return true;
  }
  return false;
}

GoalSupport::GoalSupport(const htn::GroundModel& model, std::size_t max_bytes) : model_(model) {
  const std::vector<FactId>& goal = model.goal.positive;
  if (goal.empty()) return;
  std::vector<std::uint32_t> goal_index(model.facts.size(), htn::none);
  for (std::uint32_t i = 0; i < goal.size(); ++i) goal_index[goal[i]] = i;
  achievers_.resize(goal.size());
  support_index_.assign(model.facts.size(), htn::none);
  std::uint32_t supports = 0;
  auto achieves = [&](htn::GroundActionId a, FactId f) {
    if (goal_index[f] == htn::none) return;
    std::vector<htn::GroundActionId>& list = achievers_[goal_index[f]];
    if (!list.empty() && list.back() == a) return;
    list.push_back(a);
    for (FactId p : model.actions[a].precondition.positive) {
      if (support_index_[p] == htn::none) support_index_[p] = supports++;
    }
  };
  for (htn::GroundActionId a = 0; a < model.actions.size(); ++a) {
    for (FactId f : model.actions[a].add) achieves(a, f);
    for (const htn::ConditionalEffect& effect : model.actions[a].conditional) {
      if (effect.add) achieves(a, effect.fact);
    }
  }
  words_ = (supports + 63) / 64;
  if (words_ == 0 || model.tasks.size() * words_ * 8 > max_bytes) return;
  enabled_ = true;
  task_bits_.assign(model.tasks.size() * words_, 0);
  auto bits = [&](GroundTaskId t) { return task_bits_.data() + std::size_t(t) * words_; };
  auto mark = [&](GroundTaskId t, FactId f) {
    if (support_index_[f] != htn::none) bits(t)[support_index_[f] >> 6] |= std::uint64_t{1} << (support_index_[f] & 63);
  };
  for (GroundTaskId t = 0; t < model.tasks.size(); ++t) {
    if (!model.tasks[t].primitive) continue;
    const htn::GroundAction& action = model.actions[model.tasks[t].action];
    for (FactId f : action.add) mark(t, f);
    for (const htn::ConditionalEffect& effect : action.conditional) {
      if (effect.add) mark(t, effect.fact);
    }
  }
  unite_over_decompositions(model, words_, task_bits_);
}

bool GoalSupport::unreachable(const TaskLists& lists, std::uint32_t list, const State& state,
                              std::vector<std::uint64_t>& scratch) const {
  if (!enabled_) return false;
  const std::vector<FactId>& goal = model_.goal.positive;
  bool united = false;
  for (std::size_t i = 0; i < goal.size(); ++i) {
    if (holds(state, goal[i])) continue;
    if (!united) {  // the supports the list can add, once per node and only when a goal fact is false
      scratch.assign(words_, 0);
      for (std::uint32_t c = list; c != no_cell; c = lists[c].next) {
        const std::uint64_t* from = task_bits_.data() + std::size_t(lists[c].task) * words_;
        for (std::size_t w = 0; w < words_; ++w) scratch[w] |= from[w];
      }
      united = true;
    }
    auto possible = [&](FactId p) {
      std::uint32_t bit = support_index_[p];
      return holds(state, p) || ((scratch[bit >> 6] >> (bit & 63)) & 1U) != 0;
    };
    bool supported = std::any_of(achievers_[i].begin(), achievers_[i].end(), [&](htn::GroundActionId a) {
      const std::vector<FactId>& pre = model_.actions[a].precondition.positive;
      return std::all_of(pre.begin(), pre.end(), possible);
    });
    if (!supported) return true;
  }
  return false;
}

VisitedSet::VisitedSet(std::size_t max_bytes) : slots_(1 << 10) {  // small: most searches are short
  if (max_bytes > 0) max_slots_ = std::max<std::size_t>(slots_.size(), max_bytes / sizeof(Slot));
}

bool VisitedSet::insert(std::uint64_t state_hash, std::uint64_t list_hash) {
  // (0, 0) marks an empty slot; a real key that happens to be (0, 0) is moved aside.
  std::uint64_t a = state_hash;
  std::uint64_t b = list_hash == 0 && a == 0 ? 1 : list_hash;
  bool full = (size_ + 1) * 10 > slots_.size() * 7;
  if (full && (max_slots_ == 0 || slots_.size() * 2 <= max_slots_)) {
    grow();
    full = false;
  }
  std::size_t mask = slots_.size() - 1;
  for (std::size_t i = mix(a, b) & mask;; i = (i + 1) & mask) {
    Slot& slot = slots_[i];
    if (slot.a == 0 && slot.b == 0) {
      if (full) return true;  // at its limit: the keys it has are still found, new ones are not kept
      slot = {a, b};
      ++size_;
      return true;
    }
    if (slot.a == a && slot.b == b) return false;
  }
}

void VisitedSet::grow() {
  std::vector<Slot> old = std::move(slots_);
  slots_.assign(old.size() * 2, Slot{});
  std::size_t mask = slots_.size() - 1;
  for (const Slot& slot : old) {
    if (slot.a == 0 && slot.b == 0) continue;
    std::size_t i = mix(slot.a, slot.b) & mask;
    while (slots_[i].a != 0 || slots_[i].b != 0) i = (i + 1) & mask;
    slots_[i] = slot;
  }
}

plan::Plan build_plan(const std::string& domain, const std::string& problem, const std::vector<RefinementStep>& steps) {
  plan::Plan result;
  result.domain = domain;
  result.problem = problem;
  // Provisional ids in order of creation; actions are renumbered 0..n-1 in execution order at the end and
  // decompositions after them, as the competition's plans are numbered. The stack holds the provisional ids
  // of the tasks still to refine, the next one last.
  std::uint32_t next_provisional = 0;
  std::vector<std::uint32_t> stack{next_provisional++};
  std::vector<std::uint32_t> action_order;    // provisional ids of actions, in execution order
  std::vector<std::uint32_t> compound_order;  // provisional ids of decompositions, in creation order
  std::vector<plan::Decomposition> decompositions;
  std::vector<std::uint32_t> root_children;
  bool first = true;
  for (const RefinementStep& step : steps) {
    std::uint32_t top = stack.back();
    stack.pop_back();
    if (!step.is_method) {
      action_order.push_back(top);
      plan::Action action;
      action.id = top;
      action.name = step.name;
      action.arguments = step.arguments;
      result.actions.push_back(std::move(action));
      first = false;
      continue;
    }
    if (step.transparent) {
      stack.push_back(top);  // the one subtask is refined under the auxiliary task's id
      continue;
    }
    if (step.belief_role == htn::BeliefRole::Wrapper) {  // (check, action): the action keeps the task's id
      stack.push_back(top);
      stack.push_back(next_provisional++);
      continue;
    }
    if (step.belief_role == htn::BeliefRole::Check) {  // () or (communication, check): no parent for either
      for (std::size_t i = 0; i < step.subtask_count; ++i) stack.push_back(next_provisional++);
      continue;
    }
    // A method decided by a believer refines its belief check first, a task of no decomposition.
    const std::size_t hidden = step.belief_role == htn::BeliefRole::Checked ? 1 : 0;
    std::vector<std::uint32_t> children;
    for (std::size_t i = hidden; i < step.subtask_count; ++i) children.push_back(next_provisional++);
    for (std::size_t i = children.size(); i-- > 0;) stack.push_back(children[i]);
    if (hidden == 1) stack.push_back(next_provisional++);
    if (first) {  // the root's refinement: the initial task network
      root_children = children;
      first = false;
      continue;
    }
    compound_order.push_back(top);
    plan::Decomposition decomposition;
    decomposition.id = top;
    decomposition.task = step.task;
    decomposition.arguments = step.task_arguments;
    decomposition.method = step.name;
    decomposition.subtasks.assign(children.begin(), children.end());
    decompositions.push_back(std::move(decomposition));
  }
  std::vector<std::uint32_t> final_id(next_provisional, 0);
  std::uint32_t id = 0;
  for (std::uint32_t p : action_order) final_id[p] = id++;
  for (std::uint32_t p : compound_order) final_id[p] = id++;
  for (plan::Action& action : result.actions) action.id = final_id[action.id];
  for (plan::Decomposition& d : decompositions) {
    d.id = final_id[d.id];
    for (plan::StepId& sub : d.subtasks) sub = final_id[sub];
  }
  for (std::uint32_t p : root_children) result.root.push_back(final_id[p]);
  result.decompositions = std::move(decompositions);
  return result;
}

plan::Plan extract_plan(const SearchModel& model, const std::vector<Decision>& decisions) {
  const htn::GroundModel& ground = model.ground;
  const htn::Domain& domain = *ground.domain;
  const htn::Problem& problem = *ground.problem;
  auto names = [&](const std::vector<htn::ObjectId>& objects) {
    std::vector<std::string> result;
    for (htn::ObjectId o : objects) result.push_back(problem.objects[o].name);
    return result;
  };
  std::vector<RefinementStep> steps;
  for (const Decision& decision : decisions) {
    RefinementStep step;
    step.is_method = decision.is_method;
    if (!decision.is_method) {
      const htn::GroundAction& action = ground.actions[decision.id];
      step.name = domain.actions[action.lifted].name;
      step.arguments = names(action.arguments);
    } else {
      const htn::GroundMethod& method = ground.methods[decision.id];
      step.subtask_count = method.subtasks.size();
      step.belief_role = method.belief_role;
      if (method.lifted != htn::none) {
        const htn::GroundTask& task = ground.tasks[method.task];
        step.name = domain.methods[method.lifted].name;
        step.transparent = domain.methods[method.lifted].auxiliary;
        step.task = domain.tasks[task.lifted].name;
        step.task_arguments = names(task.arguments);
      }
    }
    steps.push_back(std::move(step));
  }
  return build_plan(domain.name, problem.name, steps);
}

}  // namespace saphari::hatp::detail
