#pragma once
// The progression search space shared by the searches: compiled conditions, states as bitsets with Zobrist
// hashes, task lists as cons cells with shared tails, loop-detection records and a visited set.

#include <algorithm>
#include <cstdint>
#include <memory>
#include <vector>

#include "saphari/hatp/planner.hpp"
#include "saphari/htn/grounding.hpp"

namespace saphari::hatp::detail {

using htn::FactId;
using htn::GroundTaskId;

inline constexpr std::uint32_t no_cell = UINT32_MAX;

/// A refinement step: the action applied, or the method that replaced the first task.
struct Decision {
  bool is_method = false;
  std::uint32_t id = 0;
};

using State = std::vector<std::uint64_t>;

inline bool holds(const State& state, FactId fact) { return (state[fact >> 6] >> (fact & 63)) & 1U; }

class TaskLists;

/// A stronger dead-end test than goal_unreachable, for goals with positive facts. A positive goal fact false
/// in the state needs an action that adds it, and that action needs its positive preconditions: each must be
/// true now or added by some action below a task of the list (all later actions come from refining the list).
/// When every achiever of the fact lacks one, the node is a dead end. Woodworking needs it: a method of one
/// part's task may colour any part, so the achievers alone say that a part glazed the wrong colour can still
/// be recoloured, although only its own task can make it untreated again, which glazing requires.
///
/// Only the facts that are preconditions of some goal fact's achiever are followed (the supports), so the
/// per-task table is small; a model whose table would outgrow `max_bytes` goes without the test.
class GoalSupport {
 public:
  GoalSupport(const htn::GroundModel& model, std::size_t max_bytes);
  bool enabled() const { return enabled_; }
  /// Whether some positive goal fact false in `state` has no achiever whose preconditions can all hold.
  /// `scratch` is the caller's, so that searches can share one GoalSupport.
  bool unreachable(const TaskLists& lists, std::uint32_t list, const State& state,
                   std::vector<std::uint64_t>& scratch) const;
  std::size_t memory_bytes() const { return task_bits_.capacity() * 8 + support_index_.capacity() * 4; }

 private:
  const htn::GroundModel& model_;
  bool enabled_ = false;
  std::vector<std::vector<htn::GroundActionId>> achievers_;  // per positive goal fact
  std::vector<std::uint32_t> support_index_;                 // per fact: its bit, or none
  std::size_t words_ = 0;
  std::vector<std::uint64_t> task_bits_;  // per task, words_ words: the supports an action below it adds
};

/// The ground model compiled for successor generation.
class SearchModel {
 public:
  explicit SearchModel(const htn::GroundModel& model);

  const htn::GroundModel& ground;
  std::size_t state_words = 0;
  std::vector<std::uint64_t> zobrist;  ///< per fact
  /// A method's precondition together with that of its first subtask when it is an action: nothing happens
  /// between choosing the method and applying that action, so a method whose first action cannot be applied
  /// is a dead choice, pruned at once (HyperTensioN's precondition lifting, on ground methods).
  std::vector<htn::GroundCondition> method_condition;
  /// The fewest actions any refinement of the task needs (from the task decomposition graph, ignoring state).
  std::vector<std::uint32_t> min_actions;
  /// The least sum of action costs any refinement of the task has (the same fixpoint, with costs); empty
  /// until compute_min_cost(), which only the cost-bounded searches need.
  std::vector<double> min_cost;
  void compute_min_cost();

  /// The goal's literals, and for each task which of them some action below it in the task decomposition
  /// graph can make true (adds the fact of a positive literal, deletes that of a negative one), as bitsets
  /// of goal_words words. A goal literal false now that no task left can make true is a dead end, found
  /// at once instead of at the end of the plan.
  std::vector<std::pair<FactId, bool>> goal_literals;
  std::size_t goal_words = 0;
  std::vector<std::uint64_t> goal_achievers;  ///< task t's bits at [t * goal_words, (t + 1) * goal_words)
  GoalSupport goal_support;

 private:
  void goal_literals_and_achievers(const htn::GroundModel& model);
};

bool satisfied(const SearchModel& model, const htn::GroundCondition& condition, const State& state);

/// The initial state and its hash.
State initial_state(const SearchModel& model, std::uint64_t& hash);

/// Applies an action to `state` in place, updating `hash`. Conditions of conditional effects are evaluated
/// in the state before the action; deletes happen before adds. `changed` receives the facts that flipped.
void apply(const SearchModel& model, const htn::GroundAction& action, State& state, std::uint64_t& hash,
           std::vector<FactId>& changed);

/// Task lists: a list is the index of its first cell; cells share tails, so pushing a method's subtasks in
/// front of a list costs one cell per subtask.
struct Cell {
  GroundTaskId task = 0;
  std::uint32_t next = no_cell;
  std::uint32_t record = no_cell;  ///< the loop-detection record of the refinement that put it here
  std::uint32_t min_actions = 0;   ///< of the whole list from this cell on
  std::uint64_t hash = 0;          ///< of the whole list's contents, not of the cells
};

/// What a search's structures hold, counted from their sizes (the same inputs give the same figures, so that
/// decisions taken on them keep the output deterministic): what has been touched, which is what is resident
/// (an append-only vector's size, a truncated one's capacity, a hash table's whole table); and the most that
/// growing one of them may add at once: a vector that reallocates touches a copy of its contents before
/// freeing the old buffer (its size again; vectors that grow in step count as one); a hash table that doubles
/// touches all of its new table (twice its size).
struct MemoryUse {
  std::size_t held = 0;
  std::size_t largest_growth = 0;
  void add_vector(std::size_t bytes) { add(bytes, bytes); }
  void add_table(std::size_t bytes, bool can_grow) { add(bytes, can_grow ? 2 * bytes : 0); }
  void add_blocks(std::size_t bytes, std::size_t block_bytes) { add(bytes, block_bytes); }
  void add(const MemoryUse& part) { add(part.held, part.largest_growth); }
  /// The most held while the structure that would add most grows.
  std::size_t peak() const { return held + largest_growth; }

 private:
  void add(std::size_t bytes, std::size_t growth) {
    held += bytes;
    largest_growth = std::max(largest_growth, growth);
  }
};

/// An array of fixed-size elements (`group` values each) that grows by blocks instead of by reallocation:
/// growing never copies, so a structure of hundreds of MiB never holds two copies of itself for a moment
/// (Transport 38's task lists went from 256 to 512 MiB at once that way). Truncating keeps the blocks.
template <typename T>
class BlockArray {
 public:
  explicit BlockArray(std::size_t group = 1) : group_(group) {}
  /// Appends an element, its values left as they were (the caller writes them all); returns its first value.
  T* append() {
    if (size_ == blocks_.size() * block_elements)
      blocks_.push_back(std::make_unique_for_overwrite<T[]>(block_elements * group_));
    return element(size_++);
  }
  T* element(std::size_t i) { return blocks_[i >> block_shift].get() + (i & (block_elements - 1)) * group_; }
  const T* element(std::size_t i) const {
    return blocks_[i >> block_shift].get() + (i & (block_elements - 1)) * group_;
  }
  std::size_t size() const { return size_; }
  void truncate(std::size_t size) { size_ = std::min(size_, size); }
  std::size_t memory_bytes() const { return blocks_.size() * block_bytes() + blocks_.capacity() * sizeof(void*); }
  std::size_t block_bytes() const { return block_elements * group_ * sizeof(T); }

 private:
  static constexpr std::size_t block_shift = 15;
  static constexpr std::size_t block_elements = std::size_t{1} << block_shift;
  std::size_t group_;
  std::size_t size_ = 0;
  std::vector<std::unique_ptr<T[]>> blocks_;
};

class TaskLists {
 public:
  explicit TaskLists(const SearchModel& model) : goal_words_(model.goal_words), goal_bits_(model.goal_words) {}
  std::uint32_t push(const SearchModel& model, GroundTaskId task, std::uint32_t next, std::uint32_t record);
  const Cell& operator[](std::uint32_t cell) const { return *cells_.element(cell); }
  std::uint64_t hash(std::uint32_t list) const { return list == no_cell ? 0x51ed270b27a4b4e1ULL : (*this)[list].hash; }
  std::uint32_t min_actions(std::uint32_t list) const { return list == no_cell ? 0 : (*this)[list].min_actions; }
  std::uint32_t size() const { return static_cast<std::uint32_t>(cells_.size()); }
  void truncate(std::uint32_t size) {
    cells_.truncate(size);
    goal_bits_.truncate(size);
  }
  MemoryUse memory_use() const {
    MemoryUse use;
    use.add_blocks(cells_.memory_bytes() + goal_bits_.memory_bytes(), cells_.block_bytes() + goal_bits_.block_bytes());
    return use;
  }
  /// Which goal literals some task of the list can make true (goal_words words; null for the empty list).
  const std::uint64_t* goal_bits(std::uint32_t list) const {
    return list == no_cell ? nullptr : goal_bits_.element(list);
  }

 private:
  std::size_t goal_words_;
  BlockArray<Cell> cells_;
  BlockArray<std::uint64_t> goal_bits_;  // goal_words_ per cell
};

/// Whether some goal literal is false in `state` and no task of `list` can make it true.
bool goal_unreachable(const SearchModel& model, const TaskLists& lists, std::uint32_t list, const State& state);

/// A set of 128-bit keys (state hash, task-list hash), open addressing with linear probing. With a memory
/// limit it stops growing there: new keys are then forgotten, which costs duplicate work, never a plan.
class VisitedSet {
 public:
  explicit VisitedSet(std::size_t max_bytes = 0);
  /// False when the key was already there.
  bool insert(std::uint64_t state_hash, std::uint64_t list_hash);
  std::size_t size() const { return size_; }
  MemoryUse memory_use() const {
    MemoryUse use;
    use.add_table(slots_.capacity() * sizeof(Slot), max_slots_ == 0 || slots_.size() < max_slots_);
    return use;
  }

 private:
  struct Slot {
    std::uint64_t a = 0;
    std::uint64_t b = 0;
  };
  void grow();
  std::vector<Slot> slots_;
  std::size_t size_ = 0;
  std::size_t max_slots_ = 0;  // 0: no limit
};

enum class StepResult { Continue, Solved, Exhausted };

/// One refinement of the first task, in names: an action applied, or a method (the first step is the root's,
/// whose subtasks are the initial task network) with its task and how many subtasks it put in front.
struct RefinementStep {
  bool is_method = false;
  std::string name;  ///< the action's or the method's name
  std::vector<std::string> arguments;
  std::string task;
  std::vector<std::string> task_arguments;
  std::size_t subtask_count = 0;
  bool transparent = false;  ///< an auxiliary method (htn/factoring.hpp): its one subtask takes its place
  /// A method of htn::compile_beliefs: Wrapper, its last subtask (the action) takes its place and the check
  /// before it is no task of the plan; Check, its subtasks (a communication action, then a check) stand alone.
  htn::BeliefRole belief_role = htn::BeliefRole::None;
};

/// The plan file's model (actions, root, decompositions) of the refinements from the root, in order.
plan::Plan build_plan(const std::string& domain, const std::string& problem, const std::vector<RefinementStep>& steps);

/// build_plan for the ground searches' decisions.
plan::Plan extract_plan(const SearchModel& model, const std::vector<Decision>& decisions);

}  // namespace saphari::hatp::detail
