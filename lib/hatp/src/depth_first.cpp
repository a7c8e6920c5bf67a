#include "depth_first.hpp"

namespace saphari::hatp::detail {

DepthFirstSearch::DepthFirstSearch(const SearchModel& model, SearchStatistics& statistics, std::size_t visited_bytes,
                                   CostBound cost_bound)
    : model_(model),
      statistics_(statistics),
      state_(initial_state(model, hash_)),
      lists_(model),
      visited_(visited_bytes),
      cost_bound_(cost_bound) {
  push(lists_.push(model_, model_.ground.root, no_cell, no_cell), 0);
}

void DepthFirstSearch::push(std::uint32_t list, double cost) {
  Frame frame;
  frame.list = list;
  frame.cost = cost;
  frame.cells_mark = lists_.size();
  frame.records_mark = static_cast<std::uint32_t>(records_.size());
  stack_.push_back(frame);
  if (stack_.size() > statistics_.max_depth) statistics_.max_depth = stack_.size();
}

void DepthFirstSearch::pop() {
  Frame& frame = stack_.back();
  if (frame.applied) {
    // Flip the action's facts back.
    for (std::size_t i = undo_.size(); i-- > frame.undo_mark;) {
      FactId f = undo_[i];
      state_[f >> 6] ^= std::uint64_t{1} << (f & 63);
    }
    undo_.resize(frame.undo_mark);
    hash_ = frame.hash_before;
  }
  // Everything this frame built for its children goes with it: the search only ever looks at the stack.
  lists_.truncate(frame.cells_mark);
  records_.resize(frame.records_mark);
  stack_.pop_back();
}

bool DepthFirstSearch::on_loop(GroundTaskId task, std::uint32_t record) const {
  for (std::uint32_t r = record; r != no_cell; r = records_[r].parent) {
    if (records_[r].task == task && records_[r].state_hash == hash_) return true;
  }
  return false;
}

// Costs are sums of a few decimals: a plan whose cost is within this of the bound is no better.
constexpr double cost_tolerance = 1e-9;

bool DepthFirstSearch::bounded_out(const Frame& frame) {
  double least = frame.cost;
  for (std::uint32_t c = frame.list; c != no_cell; c = lists_[c].next) least += model_.min_cost[lists_[c].task];
  if (least >= bound_ - cost_tolerance) return true;
  if (!cost_bound_.states_dominate) return false;
  auto [it, inserted] = cheapest_.try_emplace({hash_, lists_.hash(frame.list)}, frame.cost);
  if (inserted) return false;
  if (it->second <= frame.cost + cost_tolerance) return true;
  it->second = frame.cost;
  return false;
}

void DepthFirstSearch::continue_below(double bound) {
  bound_ = bound;
  pop();  // the solution's leaf
}

StepResult DepthFirstSearch::run(std::uint64_t node_budget) {
  const htn::GroundModel& ground = model_.ground;
  for (std::uint64_t spent = 0; spent < node_budget;) {
    if (stack_.empty()) return StepResult::Exhausted;
    Frame& frame = stack_.back();
    if (!frame.entered) {
      frame.entered = true;
      if (cost_bound_.enabled && frame.cost >= bound_ - cost_tolerance) {
        ++statistics_.bounded;
        pop();
        continue;
      }
      if (frame.list == no_cell) {
        if (satisfied(model_, ground.goal, state_)) return StepResult::Solved;
        pop();
        continue;
      }
      if (cost_bound_.enabled) {
        if (bounded_out(frame)) {
          ++statistics_.bounded;
          pop();
          continue;
        }
      } else if (!visited_.insert(hash_, lists_.hash(frame.list))) {
        ++statistics_.duplicates;
        pop();
        continue;
      }
      if (goal_unreachable(model_, lists_, frame.list, state_) ||
          model_.goal_support.unreachable(lists_, frame.list, state_, support_scratch_)) {
        ++statistics_.dead_ends;
        pop();
        continue;
      }
      ++spent;
      ++statistics_.expanded;
      const Cell& cell = lists_[frame.list];
      const htn::GroundTask& task = ground.tasks[cell.task];
      if (task.primitive) {
        const htn::GroundAction& action = ground.actions[task.action];
        if (!satisfied(model_, action.precondition, state_)) {
          pop();
          continue;
        }
        frame.decision = {false, task.action};
        frame.undo_mark = static_cast<std::uint32_t>(undo_.size());
        frame.hash_before = hash_;
        apply(model_, action, state_, hash_, changed_);
        frame.applied = true;
        undo_.insert(undo_.end(), changed_.begin(), changed_.end());
        std::uint32_t next = cell.next;
        double cost = frame.cost + ground.action_cost(task.action);
        ++statistics_.generated;
        push(next, cost);
        continue;
      }
      if (on_loop(cell.task, cell.record)) {
        ++statistics_.loops;
        pop();
        continue;
      }
      frame.record = static_cast<std::uint32_t>(records_.size());
      records_.push_back({cell.task, hash_, cell.record});
      frame.cells_mark = lists_.size();
    } else if (frame.applied) {
      // The action's only successor failed.
      pop();
      continue;
    }
    // A compound task: the next applicable method, in the domain's order.
    const Cell& cell = lists_[frame.list];
    const htn::GroundTask& task = ground.tasks[cell.task];
    lists_.truncate(frame.cells_mark);
    std::uint32_t chosen = htn::none;
    while (frame.next_method < task.methods.size()) {
      std::uint32_t m = task.methods[frame.next_method++];
      if (satisfied(model_, model_.method_condition[m], state_)) {
        chosen = m;
        break;
      }
    }
    if (chosen == htn::none) {
      pop();
      continue;
    }
    frame.decision = {true, chosen};
    const htn::GroundMethod& method = ground.methods[chosen];
    std::uint32_t list = lists_[frame.list].next;
    std::uint32_t record = frame.record;
    for (std::size_t i = method.subtasks.size(); i-- > 0;) list = lists_.push(model_, method.subtasks[i], list, record);
    ++statistics_.generated;
    push(list, frame.cost);
  }
  return StepResult::Continue;
}

std::vector<Decision> DepthFirstSearch::solution() const {
  std::vector<Decision> decisions;
  for (std::size_t i = 0; i + 1 < stack_.size(); ++i) decisions.push_back(stack_[i].decision);
  return decisions;
}

MemoryUse DepthFirstSearch::memory_use() const {
  MemoryUse use;
  use.add(visited_.memory_use());
  use.add(lists_.memory_use());
  use.add_vector(stack_.capacity() * sizeof(Frame));
  use.add_vector(records_.capacity() * sizeof(Record));
  use.add_table(cheapest_.size() * 48 + cheapest_.bucket_count() * 8, true);
  return use;
}

}  // namespace saphari::hatp::detail
