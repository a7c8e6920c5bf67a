#pragma once
// Depth-first refinement in SHOP's order, resumable so that the portfolio can interleave it.

#include "search_space.hpp"

namespace saphari::hatp::detail {

class DepthFirstSearch {
 public:
  /// visited_bytes: the most the visited set may hold (0: no limit).
  DepthFirstSearch(const SearchModel& model, SearchStatistics& statistics, std::size_t visited_bytes);
  /// Expands up to `node_budget` nodes.
  StepResult run(std::uint64_t node_budget);
  /// The decisions from the root to the solution, after run() returned Solved.
  std::vector<Decision> solution() const;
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
  };
  struct Record {
    GroundTaskId task;
    std::uint64_t state_hash;
    std::uint32_t parent;
  };

  void push(std::uint32_t list);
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
};

}  // namespace saphari::hatp::detail
