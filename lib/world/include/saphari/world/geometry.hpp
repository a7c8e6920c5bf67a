#pragma once
/// Exact shortest paths for the robot among the world's obstacles, and random placements in free space.
///
/// The robot is a disc of World::robot.radius; each obstacle is grown by that radius into a larger box (a
/// conservative stand-in for the rounded Minkowski sum), so the robot's centre moves among the grown boxes. The
/// shortest path among convex polygons bends only at their corners: a visibility graph over the grown boxes'
/// corners (those on the map and not inside another box), plus the two ends, searched with Dijkstra, gives it
/// exactly. Segments may touch a box's boundary or run along its sides, never cross its interior.
///
///     std::optional<world::Path> path = world::shortest_path(world, world.robot.start, {8, 6});
///     if (path) use(path->length);   // no value: an end is not free or the free space is disconnected
///
/// The oracle of the multiple-plans experiment (DESIGN §5) compares these lengths.

#include <cstdint>
#include <optional>
#include <vector>

#include "saphari/world/world.hpp"

namespace saphari::world {

/// A polyline from its first waypoint to its last, with its length in metres.
struct Path {
  double length = 0.0;
  std::vector<Point> waypoints;
};

/// Tolerance of the geometric predicates, in metres.
inline constexpr double geometry_tolerance = 1e-9;

/// True when the robot's centre may be at p: on the map and not strictly inside a grown obstacle.
bool is_reachable_point(const World& world, Point p);

/// True when the robot's centre may move straight from a to b (no grown obstacle's interior crossed).
bool is_free_segment(const World& world, Point a, Point b);

/// The shortest path from `from` to `to` among the grown obstacles; no value when either end is not reachable
/// or no path exists. A free straight segment gives the two ends as waypoints; from == to gives one waypoint.
std::optional<Path> shortest_path(const World& world, Point from, Point to);

/// Length of a polyline, in metres.
double path_length(const std::vector<Point>& waypoints);

/// The least distance between two random placements, and between one and the robot's start: two robot radii,
/// so that two random spots never coincide and the robot standing on one does not cover another.
double placement_separation(const World& world);

/// Draws the position of every location and object with `random = true`, uniformly among the reachable points of
/// the map that lie at least the robot's radius from its edges and at least placement_separation() from the
/// robot's start and from every random position drawn before; a draw that is too close is drawn again. Each
/// draws from its own stream of core::RandomStreams(seed), named `world.placement.NAME`, and they are drawn in
/// the order of their names (a location before an object of the same name), so a position depends on the seed
/// and the names only, never on the order of the file. Then every object that starts at a location, every slot
/// at a location and every initial belief naming a location (World::beliefs) takes the location's position. Throws
/// core::InputError at the location or object when 100000 draws find no free point.
void place_randomly(World& world, std::uint64_t seed);

}  // namespace saphari::world
