#pragma once
// Depth-first refinement in SHOP's order, resumable so that the portfolio can interleave it.

#include <limits>
#include <unordered_map>

#include "search_space.hpp"

namespace saphari::hatp::detail {

/// Branch and bound on the plan's cost (`--mode optimal|anytime`): nodes whose cost so far plus the least
/// cost the rest of their list needs (SearchModel::min_cost) is not below the bound are pruned; after each
/// solution the caller lowers the bound and the search goes on. `states_dominate`: a node that reaches a
/// (state, task list) pair already reached at no higher cost is pruned, which is sound when the cost of the
/// rest depends on the pair alone (action costs; not social rules, which look at the whole plan).
struct CostBound {
  bool enabled = false;
  bool states_dominate = true;
};

class DepthFirstSearch {
 public:
  /// visited_bytes: the most the visited set may hold (0: no limit).
  DepthFirstSearch(const SearchModel& model, SearchStatistics& statistics, std::size_t visited_bytes,
                   CostBound cost_bound = {});
  /// Expands up to `node_budget` nodes.
  StepResult run(std::uint64_t node_budget);
  /// The decisions from the root to the solution, after run() returned Solved.
  std::vector<Decision> solution() const;
  /// The sum of the action costs of the solution run() returned.
  double solution_cost() const { return stack_.back().cost; }
  /// With a cost bound: goes on after a solution, looking for plans that cost less than `bound`.
  void continue_below(double bound);
  MemoryUse memory_use() const;

 private:
  struct Frame {
    std::uint32_t list = no_cell;
    std::uint32_t cells_mark = 0;    // the task-list arena's size before this frame's children were built
    std::uint32_t records_mark = 0;  // the records' size before this frame's own record
    std::uint32_t record = no_cell;  // this frame's loop-detection record, for a compound task
    std::uint32_t next_method = 0;
    std::uint32_t undo_mark = 0;  // where this frame's changes start in the undo log (an action)
    std::uint64_t hash_before = 0;
    Decision decision;
    bool entered = false;
    bool applied = false;  // an action was applied: pop() undoes it
    double cost = 0;       // of the actions applied on the way here
  };
  struct Record {
    GroundTaskId task;
    std::uint64_t state_hash;
    std::uint32_t parent;
  };

  void push(std::uint32_t list, double cost);
  // Whether the bound prunes the node on top, or another path reached its (state, list) pair at no more cost.
  bool bounded_out(const Frame& frame);
  void pop();
  bool on_loop(GroundTaskId task, std::uint32_t record) const;

  const SearchModel& model_;
  SearchStatistics& statistics_;
  State state_;
  std::uint64_t hash_ = 0;
  TaskLists lists_;
  std::vector<Record> records_;
  std::vector<Frame> stack_;
  std::vector<FactId> undo_;
  std::vector<FactId> changed_;
  VisitedSet visited_;
  std::vector<std::uint64_t> support_scratch_;
  CostBound cost_bound_;
  double bound_ = std::numeric_limits<double>::infinity();
  struct PairHash {
    std::size_t operator()(const std::pair<std::uint64_t, std::uint64_t>& key) const noexcept {
      return static_cast<std::size_t>(key.first ^ (key.second * 0x9e3779b97f4a7c15ULL));
    }
  };
  std::unordered_map<std::pair<std::uint64_t, std::uint64_t>, double, PairHash> cheapest_;  // (state, list) -> cost
};

}  // namespace saphari::hatp::detail
