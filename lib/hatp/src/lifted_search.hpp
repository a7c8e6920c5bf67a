#pragma once
// Lifted depth-first refinement: SHOP's search without grounding, for problems whose ground model is too large
// to build (Childsnack's serve methods bind a sandwich, a bread, a filling and a tray each: millions of ground
// methods, of which the search needs a few hundred).
//
// Method variables are bound when the method is tried, by joining its precondition (and that of its first
// subtask, when an action) against the current state; variables still free range over their type. The same
// loop detection, memoisation of (state, task list) and goal-achievability pruning as the ground depth-first
// search, the last with achiever patterns computed on the lifted task decomposition graph.

#include <memory>

#include "saphari/core/sequence_set.hpp"
#include "search_space.hpp"

namespace saphari::hatp::detail {

class LiftedSearch {
 public:
  /// visited_bytes: the most the visited set may hold (0: no limit).
  LiftedSearch(const htn::Domain& domain, const htn::Problem& problem, SearchStatistics& statistics,
               std::size_t visited_bytes);
  ~LiftedSearch();
  StepResult run(std::uint64_t node_budget);
  plan::Plan solution() const;
  /// What the search's own structures hold (visited set, task lists, interned atoms and instances).
  MemoryUse memory_use() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace saphari::hatp::detail
