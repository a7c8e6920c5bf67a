#pragma once
/// The oracle of the multiple-plans experiment (DESIGN §5): the least total path the robot must drive to finish
/// every plan, each plan's remaining steps in their order, among the world's obstacles (exact shortest paths).
///
/// It models the behaviours whose effect on the world is geometric: go/goto (the robot moves to a location;
/// the cost is the shortest path's length), pick/take (the robot must be where the object lies), place (the
/// robot must hold the object and be at the location). A completion is an interleaving of the plans' remaining
/// steps that keeps each plan's order and whose every step is possible when it comes; the optimum is found by
/// a search over (steps done, robot place, objects' places) with memoisation.
///
///     wm::CompletionOracle oracle(world);   // positions placed
///     wm::OracleState now = ...;             // from the simulation
///     double best = oracle.optimum(now);
///     double if_taken = oracle.after(now, {plan, step});

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "saphari/behaviour/table.hpp"
#include "saphari/world/world.hpp"

namespace saphari::wm {

/// A plan step as the oracle sees it.
struct OracleStep {
  behaviour::BehaviourKind kind = behaviour::BehaviourKind::Go;  ///< Go, Pick or Place
  std::string object;                                            ///< Pick, Place
  std::string location;  ///< Go's target; Pick's and Place's, or empty when any place
};

/// The steps of every plan, in order, and which are done (possibly out of order).
struct OracleState {
  world::Point robot;
  std::vector<std::string> held;                              ///< objects in the robot's gripper
  std::vector<std::pair<std::string, world::Point>> objects;  ///< where the others lie
  std::vector<std::vector<OracleStep>> plans;
  std::vector<std::vector<bool>> done;  ///< same shape as plans
};

struct StepRef {
  std::size_t plan = 0;
  std::size_t step = 0;
};

inline constexpr double no_completion = std::numeric_limits<double>::infinity();

class CompletionOracle {
 public:
  /// `world` must have its random positions placed; `at_tolerance` decides when a point is a location.
  explicit CompletionOracle(world::World world, double at_tolerance = 0.05);

  /// Whether a behaviour kind is modelled (Go, Pick, Place).
  static bool models(behaviour::BehaviourKind kind);

  /// The least path that completes every plan from `state`; no_completion when none exists.
  double optimum(const OracleState& state) const;
  /// The path of taking `step` now and then completing optimally (the step's own move included);
  /// no_completion when the step is not possible now or no completion follows.
  double after(const OracleState& state, StepRef step) const;
  /// The shortest path between two points among the obstacles (memoised).
  double distance(world::Point from, world::Point to) const;

  struct Impl;  ///< opaque: the world and the memo of distances

 private:
  std::shared_ptr<const Impl> impl_;
};

}  // namespace saphari::wm
