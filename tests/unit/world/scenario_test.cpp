// The project's own world files read, placed and measured.
#include <gtest/gtest.h>

#include <string>

#include "saphari/world/geometry.hpp"
#include "saphari/world/motion.hpp"
#include "saphari/world/world.hpp"
#include "test_paths.hpp"

namespace saphari::world {
namespace {

World pick_carry_place() {
  return read_world_file(std::string(SAPHARI_SOURCE_DIR) + "/domains/pick-carry-place/world.toml");
}

TEST(PickCarryPlaceWorld, HasTheSeedsRobotHumanCubesAndBase) {
  World world = pick_carry_place();
  EXPECT_EQ(world.width, 10.0);
  EXPECT_EQ(world.height, 8.0);
  EXPECT_GE(world.obstacles.size(), 3u);
  EXPECT_EQ(world.robot.name, "robot1");
  ASSERT_EQ(world.humans.size(), 1u);
  for (const char* name : {"red-cube", "blue-cube", "base"}) {
    const Object* object = world.find_object(name);
    ASSERT_NE(object, nullptr) << name;
    EXPECT_TRUE(object->random) << name;
  }
  EXPECT_EQ(world.find_object("red-cube")->colour, "red");
  EXPECT_EQ(world.find_object("blue-cube")->colour, "blue");
}

TEST(PickCarryPlaceWorld, PlacesEveryObjectWhereTheRobotCanDriveForManySeeds) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    World world = pick_carry_place();
    place_randomly(world, seed);
    for (const Object& object : world.objects) {
      std::optional<Path> exact = shortest_path(world, world.robot.start, object.position);
      ASSERT_TRUE(exact.has_value()) << object.name << " seed " << seed;
      MotionPlan driven = plan_path(world, world.robot.start, object.position, seed, 10000);
      ASSERT_EQ(driven.status, MotionStatus::Found) << object.name << " seed " << seed;
      EXPECT_GE(driven.path.length, exact->length - 1e-9) << object.name << " seed " << seed;
    }
  }
}

TEST(SampleWorld, ReadsAndPlacesItsRandomObject) {
  World world = read_world_file(std::string(SAPHARI_SOURCE_DIR) + "/tests/data/world/sample.world.toml");
  place_randomly(world, 3);
  EXPECT_TRUE(is_reachable_point(world, world.find_object("base")->position));
}

}  // namespace
}  // namespace saphari::world
