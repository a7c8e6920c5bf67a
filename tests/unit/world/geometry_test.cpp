#include "saphari/world/geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "saphari/core/diagnostic.hpp"

namespace saphari::world {
namespace {

// Lengths computed by hand are compared to this tolerance (metres).
constexpr double length_tolerance = 1e-9;

World empty_world(double radius = 0.5) {
  World world;
  world.width = 10;
  world.height = 8;
  world.robot.speed = 0.5;
  world.robot.radius = radius;
  return world;
}

// One 2 x 4 box whose grown box (radius 0.5) spans x in [3.5, 6.5] and y in [1.5, 6.5].
World one_box_world() {
  World world = empty_world();
  world.obstacles.push_back({"box", {4, 2, 2, 4}});
  return world;
}

void expect_points(const std::vector<Point>& actual, const std::vector<Point>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_NEAR(actual[i].x, expected[i].x, length_tolerance) << "waypoint " << i;
    EXPECT_NEAR(actual[i].y, expected[i].y, length_tolerance) << "waypoint " << i;
  }
}

TEST(ShortestPath, IsTheStraightLineWhenNothingIsInTheWay) {
  std::optional<Path> path = shortest_path(empty_world(), {1, 1}, {4, 5});
  ASSERT_TRUE(path.has_value());
  EXPECT_NEAR(path->length, 5.0, length_tolerance);
  expect_points(path->waypoints, {{1, 1}, {4, 5}});
}

TEST(ShortestPath, IsOneWaypointBetweenAPointAndItself) {
  std::optional<Path> path = shortest_path(empty_world(), {2, 2}, {2, 2});
  ASSERT_TRUE(path.has_value());
  EXPECT_EQ(path->length, 0.0);
  expect_points(path->waypoints, {{2, 2}});
}

TEST(ShortestPath, GoesAroundOneBoxByItsNearerGrownCorners) {
  // Below the box: 1.5 sqrt 2 to the first corner, 3 along the side, 1.5 sqrt 2 from the second corner.
  std::optional<Path> path = shortest_path(one_box_world(), {2, 3}, {8, 3});
  ASSERT_TRUE(path.has_value());
  EXPECT_NEAR(path->length, 3.0 + 3.0 * std::sqrt(2.0), length_tolerance);
  expect_points(path->waypoints, {{2, 3}, {3.5, 1.5}, {6.5, 1.5}, {8, 3}});
  EXPECT_NEAR(path_length(path->waypoints), path->length, length_tolerance);
}

TEST(ShortestPath, MayRunAlongAGrownBoxsSide) {
  std::optional<Path> path = shortest_path(one_box_world(), {3.5, 0.5}, {3.5, 7.5});
  ASSERT_TRUE(path.has_value());
  EXPECT_NEAR(path->length, 7.0, length_tolerance);
  EXPECT_EQ(path->waypoints.size(), 2u);
}

TEST(ShortestPath, TakesTheOtherSideWhenABoxTouchesTheMapsEdge) {
  World world = empty_world();
  world.obstacles.push_back({"wall", {4, 0, 2, 6}});  // grown: x in [3.5, 6.5], y in [-0.5, 6.5]
  std::optional<Path> path = shortest_path(world, {2, 3}, {8, 3});
  ASSERT_TRUE(path.has_value());
  EXPECT_NEAR(path->length, 3.0 + 2.0 * std::sqrt(1.5 * 1.5 + 3.5 * 3.5), length_tolerance);
  expect_points(path->waypoints, {{2, 3}, {3.5, 6.5}, {6.5, 6.5}, {8, 3}});
}

TEST(ShortestPath, ChainsCornersOfSeveralBoxes) {
  World world = empty_world(0.0);
  // A point robot may graze the map's edge: it slips under "low" at y = 0, then past "high"'s lower corner.
  world.obstacles.push_back({"low", {2, 0, 1, 6}});
  world.obstacles.push_back({"high", {5, 2, 1, 6}});
  std::optional<Path> path = shortest_path(world, {1, 1}, {9, 7});
  ASSERT_TRUE(path.has_value());
  std::vector<Point> expected{{1, 1}, {2, 0}, {3, 0}, {6, 2}, {9, 7}};
  expect_points(path->waypoints, expected);
  EXPECT_NEAR(path->length, path_length(expected), length_tolerance);
}

TEST(ShortestPath, HasNoValueWhenAnEndIsInsideAGrownBox) {
  EXPECT_FALSE(shortest_path(one_box_world(), {3.7, 3}, {8, 3}).has_value());
  EXPECT_FALSE(shortest_path(one_box_world(), {2, 3}, {11, 3}).has_value());
}

TEST(ShortestPath, HasNoValueWhenAWallCutsTheMap) {
  World world = empty_world();
  world.obstacles.push_back({"wall", {4, 0, 1, 8}});
  EXPECT_FALSE(shortest_path(world, {2, 3}, {8, 3}).has_value());
}

World world_with_random_objects(const std::vector<std::string>& names) {
  World world = one_box_world();
  for (const std::string& name : names) {
    Object object;
    object.name = name;
    object.colour = name;
    object.random = true;
    world.objects.push_back(object);
  }
  Object fixed;
  fixed.name = "fixed";
  fixed.position = {1, 1};
  world.objects.push_back(fixed);
  return world;
}

Point position_of(const World& world, const std::string& name) { return world.find_object(name)->position; }

TEST(RandomPlacement, IsTheSameForTheSameSeed) {
  World first = world_with_random_objects({"red", "blue", "base"});
  World second = first;
  place_randomly(first, 42);
  place_randomly(second, 42);
  for (const char* name : {"red", "blue", "base"}) EXPECT_EQ(position_of(first, name), position_of(second, name));
}

TEST(RandomPlacement, DiffersBetweenSeeds) {
  World first = world_with_random_objects({"red"});
  World second = first;
  place_randomly(first, 1);
  place_randomly(second, 2);
  EXPECT_NE(position_of(first, "red"), position_of(second, "red"));
}

TEST(RandomPlacement, DoesNotDependOnTheOrderOfTheObjects) {
  World forward = world_with_random_objects({"red", "blue", "base"});
  World backward = world_with_random_objects({"base", "blue", "red"});
  place_randomly(forward, 7);
  place_randomly(backward, 7);
  for (const char* name : {"red", "blue", "base"}) EXPECT_EQ(position_of(forward, name), position_of(backward, name));
}

TEST(RandomPlacement, PutsObjectsInFreeSpaceAndLeavesFixedOnesAlone) {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    World world = world_with_random_objects({"red", "blue"});
    place_randomly(world, seed);
    for (const char* name : {"red", "blue"}) {
      Point p = position_of(world, name);
      EXPECT_TRUE(is_reachable_point(world, p)) << "seed " << seed;
      EXPECT_GE(p.x, world.robot.radius);
      EXPECT_LE(p.x, world.width - world.robot.radius);
      EXPECT_GE(p.y, world.robot.radius);
      EXPECT_LE(p.y, world.height - world.robot.radius);
    }
    EXPECT_EQ(position_of(world, "fixed"), (Point{1, 1}));
  }
}

TEST(RandomPlacement, ReportsAnObjectWithNoFreePlace) {
  World world = world_with_random_objects({"red"});
  world.obstacles.push_back({"everything", {0, 0, 10, 8}});
  world.objects[0].source = {"w.toml", 3, 1};
  try {
    place_randomly(world, 1);
    FAIL() << "no error";
  } catch (const core::InputError& error) {
    EXPECT_EQ(core::format(error.diagnostic()),
              "w.toml:3:1: error: no free place for object 'red' after 100000 random draws");
  }
}

// Three random spots, one object at each of two, the robot at (1, 1); on a map small enough that draws collide.
World world_with_random_spots(double width, double height) {
  World world = empty_world(0.25);
  world.width = width;
  world.height = height;
  world.robot.start = {1, 1};
  for (const char* name : {"spot-red", "spot-blue", "base"}) {
    Location location;
    location.name = name;
    location.random = true;
    world.locations.push_back(location);
  }
  world.locations.push_back({"start", {1, 1}, false, {}});
  for (const char* name : {"red-cube", "blue-cube"}) {
    Object object;
    object.name = name;
    object.location = name == std::string("red-cube") ? "spot-red" : "spot-blue";
    world.objects.push_back(object);
  }
  return world;
}

TEST(RandomPlacement, KeepsRandomThingsTwoRadiiApartAndFromTheRobotsStartForManySeeds) {
  for (std::uint64_t seed = 0; seed < 500; ++seed) {
    World world = world_with_random_spots(2.5, 2.5);
    place_randomly(world, seed);
    std::vector<Point> points{world.robot.start};
    for (const Location& location : world.locations) {
      if (location.random) points.push_back(location.position);
    }
    ASSERT_EQ(points.size(), 4u);
    for (std::size_t i = 0; i < points.size(); ++i) {
      for (std::size_t j = i + 1; j < points.size(); ++j) {
        EXPECT_GE(distance(points[i], points[j]), 2 * world.robot.radius) << "seed " << seed << " " << i << "-" << j;
      }
    }
  }
}

TEST(RandomPlacement, MovesAnObjectToItsRandomLocation) {
  World world = world_with_random_spots(10, 8);
  place_randomly(world, 5);
  EXPECT_EQ(world.find_object("red-cube")->position, world.find_location("spot-red")->position);
  EXPECT_EQ(world.find_object("blue-cube")->position, world.find_location("spot-blue")->position);
  EXPECT_NE(world.find_location("spot-red")->position, world.find_location("spot-blue")->position);
  EXPECT_EQ(world.find_location("start")->position, (Point{1, 1}));
}

TEST(RandomPlacement, MovesASlotToItsRandomLocationAndDrawsTheSameAsWithoutIt) {
  World world = world_with_random_spots(10, 8);
  world.slots = {{"slot1", {}, "base", {}}, {"slot2", {3, 3}, std::nullopt, {}}};
  World without = world_with_random_spots(10, 8);
  place_randomly(world, 5);
  place_randomly(without, 5);
  EXPECT_EQ(world.find_slot("slot1")->position, world.find_location("base")->position);
  EXPECT_EQ(world.find_slot("slot2")->position, (Point{3, 3}));
  EXPECT_EQ(world.find_location("base")->position, without.find_location("base")->position);
}

TEST(RandomPlacement, DrawsLocationsFromTheirOwnStreamsWhateverTheirOrder) {
  World forward = world_with_random_spots(10, 8);
  World backward = forward;
  std::reverse(backward.locations.begin(), backward.locations.end());
  place_randomly(forward, 11);
  place_randomly(backward, 11);
  for (const char* name : {"spot-red", "spot-blue", "base"}) {
    EXPECT_EQ(forward.find_location(name)->position, backward.find_location(name)->position) << name;
  }
}

TEST(RandomPlacement, ReportsALocationWithNoFreePlace) {
  World world = world_with_random_spots(10, 8);
  world.obstacles.push_back({"everything", {0, 0, 10, 8}});
  world.locations[2].source = {"w.toml", 7, 1};  // base, drawn first by name
  try {
    place_randomly(world, 1);
    FAIL() << "no error";
  } catch (const core::InputError& error) {
    EXPECT_EQ(core::format(error.diagnostic()),
              "w.toml:7:1: error: no free place for location 'base' after 100000 random draws");
  }
}

}  // namespace
}  // namespace saphari::world
