#include "saphari/world/motion.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace saphari::world {
namespace {

constexpr double length_tolerance = 1e-9;
constexpr unsigned iterations = 5000;

// A wall with a gap at the top: from left to right the robot must go up and around.
World wall_world() {
  World world;
  world.width = 10;
  world.height = 8;
  world.robot.speed = 0.5;
  world.robot.radius = 0.25;
  world.obstacles.push_back({"wall", {4.5, 0, 1, 6}});
  world.obstacles.push_back({"block", {7, 3, 1, 1}});
  return world;
}

TEST(PlanPath, FindsACollisionFreePathAroundTheWall) {
  World world = wall_world();
  MotionPlan plan = plan_path(world, {1, 1}, {9, 1}, 1, iterations);
  ASSERT_EQ(plan.status, MotionStatus::Found);
  ASSERT_GE(plan.path.waypoints.size(), 3u);
  EXPECT_EQ(plan.path.waypoints.front(), (Point{1, 1}));
  EXPECT_EQ(plan.path.waypoints.back(), (Point{9, 1}));
  for (std::size_t i = 1; i < plan.path.waypoints.size(); ++i) {
    EXPECT_TRUE(is_free_segment(world, plan.path.waypoints[i - 1], plan.path.waypoints[i])) << "segment " << i;
  }
  EXPECT_NEAR(plan.path.length, path_length(plan.path.waypoints), length_tolerance);
  // Never shorter than the exact shortest path.
  EXPECT_GE(plan.path.length, shortest_path(world, {1, 1}, {9, 1})->length - length_tolerance);
}

TEST(PlanPath, GivesTheSameWaypointsForTheSameSeedWhateverWasPlannedBefore) {
  World world = wall_world();
  MotionPlan first = plan_path(world, {1, 1}, {9, 1}, 7, iterations);
  MotionPlan other = plan_path(world, {1, 1}, {9, 1}, 8, iterations);
  MotionPlan again = plan_path(world, {1, 1}, {9, 1}, 7, iterations);
  ASSERT_EQ(first.status, MotionStatus::Found);
  ASSERT_EQ(other.status, MotionStatus::Found);
  EXPECT_EQ(first.path.waypoints, again.path.waypoints);
  EXPECT_EQ(first.path.length, again.path.length);
}

TEST(PlanPath, IsTheStraightSegmentWhenItIsFree) {
  MotionPlan plan = plan_path(wall_world(), {1, 1}, {3, 7}, 1, iterations);
  ASSERT_EQ(plan.status, MotionStatus::Found);
  EXPECT_EQ(plan.path.waypoints, (std::vector<Point>{{1, 1}, {3, 7}}));
  EXPECT_NEAR(plan.path.length, std::sqrt(40.0), length_tolerance);
}

TEST(PlanPath, RejectsAnEndInsideAnObstacle) {
  EXPECT_EQ(plan_path(wall_world(), {1, 1}, {5, 2}, 1, iterations).status, MotionStatus::InvalidEnds);
  EXPECT_EQ(plan_path(wall_world(), {-1, 1}, {9, 1}, 1, iterations).status, MotionStatus::InvalidEnds);
}

TEST(PlanPath, ReachesItsLimitWhenTheGoalIsWalledOff) {
  World world = wall_world();
  world.obstacles.push_back({"lid", {4.5, 6, 1, 2}});
  MotionPlan plan = plan_path(world, {1, 1}, {9, 1}, 1, 200);
  EXPECT_EQ(plan.status, MotionStatus::LimitReached);
  EXPECT_TRUE(plan.path.waypoints.empty());
}

TEST(Advance, MovesAlongTheLegsAndDropsThePassedWaypoints) {
  Path path{7.0, {{0, 0}, {3, 0}, {3, 4}}};
  EXPECT_NEAR(advance(path, 1.0), 1.0, length_tolerance);
  EXPECT_EQ(path.waypoints, (std::vector<Point>{{1, 0}, {3, 0}, {3, 4}}));
  EXPECT_NEAR(path.length, 6.0, length_tolerance);
  EXPECT_NEAR(advance(path, 3.0), 3.0, length_tolerance);
  ASSERT_EQ(path.waypoints.size(), 2u);
  EXPECT_NEAR(path.waypoints[0].x, 3.0, length_tolerance);
  EXPECT_NEAR(path.waypoints[0].y, 1.0, length_tolerance);
  EXPECT_NEAR(path.length, 3.0, length_tolerance);
}

TEST(Advance, StopsAtTheEndAndSaysHowFarItWent) {
  Path path{5.0, {{0, 0}, {3, 4}}};
  EXPECT_NEAR(advance(path, 10.0), 5.0, length_tolerance);
  EXPECT_EQ(path.waypoints, (std::vector<Point>{{3, 4}}));
  EXPECT_EQ(path.length, 0.0);
  EXPECT_EQ(advance(path, 1.0), 0.0);
}

}  // namespace
}  // namespace saphari::world
