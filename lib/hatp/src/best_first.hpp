#pragma once
// Greedy best-first progression search, resumable so that the portfolio can interleave it.

#include <queue>
#include <unordered_map>

#include "search_space.hpp"

namespace saphari::hatp::detail {

/// States interned in one arena: a state shared by many nodes (only their task lists differ) is stored once,
/// as the sorted list of its true facts. States are sparse (Transport's hold 130 of 11,640 facts), so the
/// list is a few times smaller than the bitset; the open list holds hundreds of thousands of them.
class StateStore {
 public:
  explicit StateStore(std::size_t words) : words_(words) {}
  std::uint32_t intern(const State& state, std::uint64_t hash);
  void load(std::uint32_t id, State& into) const;
  std::uint64_t hash(std::uint32_t id) const { return hashes_[id]; }
  MemoryUse memory_use() const {
    MemoryUse use;
    use.add_vector(arena_.size() * 4);
    use.add_vector(starts_.size() * 8 + hashes_.size() * 8);  // they grow together
    use.add_vector(index_.size() * 32 + index_.bucket_count() * 8);
    return use;
  }

 private:
  std::size_t words_;
  std::vector<FactId> arena_;  // state i's true facts are arena_[starts_[i], starts_[i + 1])
  std::vector<std::size_t> starts_{0};
  std::vector<std::uint64_t> hashes_;
  std::unordered_multimap<std::uint64_t, std::uint32_t> index_;
  std::vector<FactId> scratch_;
};

class BestFirstSearch {
 public:
  /// visited_bytes: the most the visited set may hold (0: no limit).
  BestFirstSearch(const SearchModel& model, SearchStatistics& statistics, std::size_t visited_bytes);
  StepResult run(std::uint64_t node_budget);
  std::vector<Decision> solution() const;
  MemoryUse memory_use() const;

 private:
  struct Node {
    std::uint32_t parent = htn::none;
    Decision decision;
    std::uint32_t state = 0;
    std::uint32_t list = no_cell;
    std::uint32_t depth = 0;
  };
  struct Entry {
    std::uint32_t h;
    std::uint32_t order;
    std::uint32_t node;
    // The queue's top is the lowest h, and among equals the newest node (depth first on plateaus).
    bool operator<(const Entry& other) const { return h != other.h ? h > other.h : order < other.order; }
  };

  void add_child(std::uint32_t parent, Decision decision, const State& state, std::uint64_t hash, std::uint32_t list);

  const SearchModel& model_;
  SearchStatistics& statistics_;
  StateStore states_;
  TaskLists lists_;
  std::vector<Node> nodes_;
  // The standard queue, with the capacity of its vector in sight: its memory is counted from it.
  struct OpenList : std::priority_queue<Entry> {
    std::size_t capacity() const { return c.capacity(); }
  };
  OpenList open_;
  VisitedSet visited_;
  std::vector<std::uint64_t> support_scratch_;
  std::uint32_t order_ = 0;
  std::uint32_t solution_ = htn::none;
  State scratch_;
  std::vector<FactId> changed_;
};

}  // namespace saphari::hatp::detail
