#pragma once
// The progression search space shared by the searches: compiled conditions, states as bitsets with Zobrist
// hashes, task lists as cons cells with shared tails, loop-detection records and a visited set.

#include <cstdint>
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

  /// The goal's literals, and for each task which of them some action below it in the task decomposition
  /// graph can make true (adds the fact of a positive literal, deletes that of a negative one), as bitsets
  /// of goal_words words. A goal literal false now that no task left can make true is a dead end, found
  /// at once instead of at the end of the plan.
  std::vector<std::pair<FactId, bool>> goal_literals;
  std::size_t goal_words = 0;
  std::vector<std::uint64_t> goal_achievers;  ///< task t's bits at [t * goal_words, (t + 1) * goal_words)

 private:
  void goal_literals_and_achievers(const htn::GroundModel& model);
};

using State = std::vector<std::uint64_t>;

inline bool holds(const State& state, FactId fact) { return (state[fact >> 6] >> (fact & 63)) & 1U; }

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

class TaskLists {
 public:
  explicit TaskLists(const SearchModel& model) : goal_words_(model.goal_words) {}
  std::uint32_t push(const SearchModel& model, GroundTaskId task, std::uint32_t next, std::uint32_t record);
  const Cell& operator[](std::uint32_t cell) const { return cells_[cell]; }
  std::uint64_t hash(std::uint32_t list) const { return list == no_cell ? 0x51ed270b27a4b4e1ULL : cells_[list].hash; }
  std::uint32_t min_actions(std::uint32_t list) const { return list == no_cell ? 0 : cells_[list].min_actions; }
  std::uint32_t size() const { return static_cast<std::uint32_t>(cells_.size()); }
  void truncate(std::uint32_t size) {
    cells_.resize(size);
    goal_bits_.resize(std::size_t(size) * goal_words_);
  }
  std::size_t memory_bytes() const { return cells_.capacity() * sizeof(Cell) + goal_bits_.capacity() * 8; }
  /// Which goal literals some task of the list can make true (goal_words words; null for the empty list).
  const std::uint64_t* goal_bits(std::uint32_t list) const {
    return list == no_cell ? nullptr : goal_bits_.data() + std::size_t(list) * goal_words_;
  }

 private:
  std::size_t goal_words_;
  std::vector<Cell> cells_;
  std::vector<std::uint64_t> goal_bits_;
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
  std::size_t memory_bytes() const { return slots_.capacity() * sizeof(Slot); }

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
};

/// The plan file's model (actions, root, decompositions) of the refinements from the root, in order.
plan::Plan build_plan(const std::string& domain, const std::string& problem, const std::vector<RefinementStep>& steps);

/// build_plan for the ground searches' decisions.
plan::Plan extract_plan(const SearchModel& model, const std::vector<Decision>& decisions);

}  // namespace saphari::hatp::detail
