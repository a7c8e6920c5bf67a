#include "best_first.hpp"

#include <algorithm>

namespace saphari::hatp::detail {

std::uint32_t StateStore::intern(const State& state, std::uint64_t hash) {
  scratch_.clear();
  for (std::size_t w = 0; w < state.size(); ++w) {
    for (std::uint64_t bits = state[w]; bits != 0; bits &= bits - 1) {
      scratch_.push_back(static_cast<FactId>(w * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))));
    }
  }
  auto range = index_.equal_range(hash);
  for (auto it = range.first; it != range.second; ++it) {
    auto begin = arena_.begin() + std::ptrdiff_t(starts_[it->second]);
    auto end = arena_.begin() + std::ptrdiff_t(starts_[it->second + 1]);
    if (std::equal(scratch_.begin(), scratch_.end(), begin, end)) return it->second;
  }
  auto id = static_cast<std::uint32_t>(hashes_.size());
  arena_.insert(arena_.end(), scratch_.begin(), scratch_.end());
  starts_.push_back(arena_.size());
  hashes_.push_back(hash);
  index_.emplace(hash, id);
  return id;
}

void StateStore::load(std::uint32_t id, State& into) const {
  into.assign(words_, 0);
  for (std::size_t i = starts_[id]; i < starts_[id + 1]; ++i)
    into[arena_[i] >> 6] |= std::uint64_t{1} << (arena_[i] & 63);
}

BestFirstSearch::BestFirstSearch(const SearchModel& model, SearchStatistics& statistics, std::size_t visited_bytes)
    : model_(model), statistics_(statistics), states_(model.state_words), lists_(model), visited_(visited_bytes) {
  std::uint64_t hash = 0;
  State state = initial_state(model, hash);
  std::uint32_t list = lists_.push(model_, model_.ground.root, no_cell, no_cell);
  Node root;
  root.state = states_.intern(state, hash);
  root.list = list;
  nodes_.push_back(root);
  visited_.insert(hash, lists_.hash(list));
  open_.push({lists_.min_actions(list), order_++, 0});
}

void BestFirstSearch::add_child(std::uint32_t parent, Decision decision, const State& state, std::uint64_t hash,
                                std::uint32_t list) {
  ++statistics_.generated;
  if (!visited_.insert(hash, lists_.hash(list))) {
    ++statistics_.duplicates;
    return;
  }
  if (goal_unreachable(model_, lists_, list, state) ||
      model_.goal_support.unreachable(lists_, list, state, support_scratch_)) {
    ++statistics_.dead_ends;
    return;
  }
  Node child;
  child.parent = parent;
  child.decision = decision;
  child.state = states_.intern(state, hash);
  child.list = list;
  child.depth = nodes_[parent].depth + 1;
  if (child.depth > statistics_.max_depth) statistics_.max_depth = child.depth;
  auto id = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back(child);
  open_.push({lists_.min_actions(list), order_++, id});
}

StepResult BestFirstSearch::run(std::uint64_t node_budget) {
  const htn::GroundModel& ground = model_.ground;
  for (std::uint64_t spent = 0; spent < node_budget; ++spent) {
    if (open_.empty()) return StepResult::Exhausted;
    std::uint32_t id = open_.top().node;
    open_.pop();
    Node node = nodes_[id];
    states_.load(node.state, scratch_);
    if (node.list == no_cell) {
      if (satisfied(model_, ground.goal, scratch_)) {
        solution_ = id;
        return StepResult::Solved;
      }
      continue;
    }
    ++statistics_.expanded;
    const Cell cell = lists_[node.list];
    const htn::GroundTask& task = ground.tasks[cell.task];
    std::uint64_t hash = states_.hash(node.state);
    if (task.primitive) {
      const htn::GroundAction& action = ground.actions[task.action];
      if (!satisfied(model_, action.precondition, scratch_)) continue;
      apply(model_, action, scratch_, hash, changed_);
      add_child(id, {false, task.action}, scratch_, hash, cell.next);
      continue;
    }
    for (std::uint32_t m : task.methods) {
      if (!satisfied(model_, model_.method_condition[m], scratch_)) continue;
      const htn::GroundMethod& method = ground.methods[m];
      std::uint32_t list = cell.next;
      for (std::size_t i = method.subtasks.size(); i-- > 0;)
        list = lists_.push(model_, method.subtasks[i], list, no_cell);
      add_child(id, {true, m}, scratch_, hash, list);
    }
  }
  return StepResult::Continue;
}

std::vector<Decision> BestFirstSearch::solution() const {
  std::vector<Decision> decisions;
  for (std::uint32_t n = solution_; n != htn::none && nodes_[n].parent != htn::none; n = nodes_[n].parent) {
    decisions.push_back(nodes_[n].decision);
  }
  std::reverse(decisions.begin(), decisions.end());
  return decisions;
}

MemoryUse BestFirstSearch::memory_use() const {
  MemoryUse use;
  use.add(states_.memory_use());
  use.add(lists_.memory_use());
  use.add_vector(nodes_.size() * sizeof(Node));
  use.add_vector(open_.capacity() * sizeof(Entry));
  use.add(visited_.memory_use());
  return use;
}

}  // namespace saphari::hatp::detail
