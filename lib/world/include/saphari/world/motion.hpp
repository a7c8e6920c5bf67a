#pragma once
/// The robot's motion: collision-free paths from OMPL's RRTConnect in the plane, and progress along a path.
///
/// The robot's centre lives in R^2 = [0, width] x [0, height]; a state is valid when is_reachable_point() holds
/// and a motion when is_free_segment() does (both exact, geometry.hpp). Planning is deterministic for a seed:
/// the samples come from a sampler drawing on core::RandomStreams(seed)'s stream `world.motion`, the planner stops
/// after `max_iterations` iterations (never after a time), and the path is simplified by a deterministic shortcut
/// (each waypoint joined to the farthest later one in straight sight). OMPL's console output is silenced and its
/// global generator seeded (ompl::RNG::setSeed) before the first OMPL object exists; OMPL stays inside this
/// module's sources.
///
///     world::MotionPlan plan = world::plan_path(world, world.robot.start, goal, seed, 10000);
///     if (plan.status == world::MotionStatus::Found) {
///       world::advance(plan.path, world.robot.speed * dt);   // plan.path.waypoints.front() is the robot
///     }
///
/// Unlike shortest_path(), these paths are not optimal: they are what the robot drives.

#include <cstdint>

#include "saphari/world/geometry.hpp"
#include "saphari/world/world.hpp"

namespace saphari::world {

/// Expected outcomes of planning, as values.
enum class MotionStatus {
  Found,         ///< path holds a collision-free path from `from` to `to`
  LimitReached,  ///< the iterations ran out first; path is empty
  InvalidEnds,   ///< `from` or `to` is not a reachable point; path is empty
};

struct MotionPlan {
  MotionStatus status = MotionStatus::LimitReached;
  Path path;
};

/// Plans a path for the robot's centre with RRTConnect, at most `max_iterations` iterations, seeded by `seed`.
/// The same world, ends, seed and limit give the same waypoints, whatever was planned before in the process.
/// When the straight segment is free the path is that segment.
MotionPlan plan_path(const World& world, Point from, Point to, std::uint64_t seed, unsigned max_iterations);

/// Moves `distance` metres (>= 0; e.g. speed x dt) along the path: drops the waypoints passed, makes the first
/// waypoint the new position and shortens path.length. Returns the distance moved, less than `distance` when
/// the path ends first; a path of one waypoint has arrived.
double advance(Path& path, double distance);

}  // namespace saphari::world
