// The project's own world files read, placed, measured and driven.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "saphari/world/geometry.hpp"
#include "saphari/world/motion.hpp"
#include "saphari/world/simulation.hpp"
#include "saphari/world/world.hpp"
#include "test_paths.hpp"

namespace saphari::world {
namespace {

World pick_carry_place() {
  return read_world_file(std::string(SAPHARI_SOURCE_DIR) + "/domains/pick-carry-place/world.toml");
}

std::string text_of(const std::string& path) {
  std::ifstream in(std::string(SAPHARI_SOURCE_DIR) + "/" + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(PickCarryPlaceWorld, HasTheSeedsRobotHumanCubesAndBase) {
  World world = pick_carry_place();
  EXPECT_EQ(world.width, 10.0);
  EXPECT_EQ(world.height, 8.0);
  EXPECT_GE(world.obstacles.size(), 3u);
  EXPECT_EQ(world.robot.name, "robot1");
  EXPECT_EQ(world.robot.start, (Point{1, 1}));
  EXPECT_EQ(world.find_location("start")->position, world.robot.start);
  ASSERT_EQ(world.humans.size(), 1u);
  EXPECT_EQ(world.humans[0].name, "human1");
  EXPECT_EQ(world.humans[0].position, world.find_location("human-area")->position);
  for (const char* name : {"spot-red", "spot-blue", "base"}) {
    const Location* location = world.find_location(name);
    ASSERT_NE(location, nullptr) << name;
    EXPECT_TRUE(location->random) << name;
  }
  EXPECT_EQ(world.find_object("red-cube")->colour, "red");
  EXPECT_EQ(world.find_object("red-cube")->location, "spot-red");
  EXPECT_EQ(world.find_object("blue-cube")->colour, "blue");
  EXPECT_EQ(world.find_object("blue-cube")->location, "spot-blue");
}

TEST(PickCarryPlaceWorld, NamesWhatTheHddlProblemsName) {
  World world = pick_carry_place();
  for (const char* problem : {"red", "blue", "both"}) {
    const std::string text = text_of(std::string("problems/pick-carry-place/") + problem + ".hddl");
    ASSERT_FALSE(text.empty()) << problem;
    for (const char* name : {"robot1", "human1", "start", "spot-red", "spot-blue", "base", "red-cube", "blue-cube"}) {
      EXPECT_NE(text.find(std::string(" ") + name + " "), std::string::npos) << name << " in " << problem;
    }
  }
  for (const char* location : {"start", "spot-red", "spot-blue", "base"}) {
    EXPECT_NE(world.find_location(location), nullptr) << location;
  }
}

TEST(PickCarryPlaceWorld, PlacesEverySpotApartWhereTheRobotCanDriveForManySeeds) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    World world = pick_carry_place();
    place_randomly(world, seed);
    for (const char* name : {"spot-red", "spot-blue", "base"}) {
      const Point spot = world.find_location(name)->position;
      EXPECT_GE(distance(spot, world.robot.start), 2 * world.robot.radius) << name << " seed " << seed;
      std::optional<Path> exact = shortest_path(world, world.robot.start, spot);
      ASSERT_TRUE(exact.has_value()) << name << " seed " << seed;
      MotionPlan driven = plan_path(world, world.robot.start, spot, seed, 10000);
      ASSERT_EQ(driven.status, MotionStatus::Found) << name << " seed " << seed;
      EXPECT_GE(driven.path.length, exact->length - 1e-9) << name << " seed " << seed;
    }
    EXPECT_EQ(world.find_object("red-cube")->position, world.find_location("spot-red")->position);
    EXPECT_EQ(world.find_object("blue-cube")->position, world.find_location("spot-blue")->position);
  }
}

// Drives to `location` and waits until the move ends; true when the robot got there.
bool drive_to(Simulation& sim, const std::string& location) {
  ActionId go = sim.move_to(sim.location_position(location));
  for (int i = 0; i < 5000 && sim.status(go) == ActionStatus::Running; ++i) sim.step(0.1);
  return sim.status(go) == ActionStatus::Done;
}

TEST(PickCarryPlaceWorld, TheRobotCarriesTheRedCubeToTheBase) {
  World world = pick_carry_place();
  place_randomly(world, 3);
  Simulation sim(world, 3);
  ASSERT_TRUE(drive_to(sim, "spot-red"));
  ASSERT_EQ(sim.status(sim.pick("red-cube")), ActionStatus::Done);
  ASSERT_TRUE(drive_to(sim, "base"));
  ASSERT_EQ(sim.status(sim.place("red-cube", "base")), ActionStatus::Done);
  const Point red = world.find_location("spot-red")->position;
  const Point base = world.find_location("base")->position;
  EXPECT_GE(sim.distance_driven(),
            shortest_path(world, world.robot.start, red)->length + shortest_path(world, red, base)->length - 1e-9);
  const std::vector<Fact> facts = sim.assess();
  EXPECT_NE(std::find(facts.begin(), facts.end(), Fact{"base", "red-cube", {}, 1}), facts.end());
  EXPECT_NE(std::find(facts.begin(), facts.end(), Fact{"robot1", "at", {"base"}, 1}), facts.end());
  EXPECT_NE(std::find(facts.begin(), facts.end(), Fact{"spot-blue", "blue-cube", {}, 1}), facts.end());
}

TEST(SampleWorld, ReadsAndPlacesItsRandomObjectAndLocation) {
  World world = read_world_file(std::string(SAPHARI_SOURCE_DIR) + "/tests/data/world/sample.world.toml");
  place_randomly(world, 3);
  EXPECT_TRUE(is_reachable_point(world, world.find_object("base")->position));
  EXPECT_TRUE(is_reachable_point(world, world.find_location("drop")->position));
}

TEST(SlotsWorld, TheRobotAndTheHumanEachInstallABracket) {
  World world = read_world_file(std::string(SAPHARI_SOURCE_DIR) + "/tests/data/world/slots.world.toml");
  ASSERT_EQ(world.slots.size(), 3u);
  EXPECT_EQ(world.slots[0].position, world.find_location("wall-left")->position);
  place_randomly(world, 3);
  Simulation sim(world, 3);
  constexpr double tick = 0.1;
  std::vector<std::string> what;  // what the human did meanwhile
  auto step = [&] {
    for (const HumanEvent& event : sim.step(tick)) what.push_back(event.what);
  };
  auto run = [&](ActionId action) {
    for (int i = 0; i < 1000 && sim.status(action) == ActionStatus::Running; ++i) step();
    return sim.status(action);
  };
  ASSERT_EQ(sim.status(sim.pick("glue-bottle")), ActionStatus::Done);
  ASSERT_EQ(sim.status(sim.pick("bracket1")), ActionStatus::Done);
  ASSERT_EQ(run(sim.move_to({2.5, 4.6})), ActionStatus::Done);
  EXPECT_EQ(run(sim.work(WorkKind::Clean, "slot1", std::nullopt)), ActionStatus::Done);
  EXPECT_EQ(run(sim.work(WorkKind::Glue, "slot1", "glue-bottle")), ActionStatus::Done);
  EXPECT_EQ(run(sim.work(WorkKind::Attach, "slot1", "bracket1")), ActionStatus::Done);
  while (sim.time() < 30.0) step();
  EXPECT_EQ(what, (std::vector<std::string>{"take", "took", "clean", "worked", "glue", "worked", "attach", "worked"}));
  const std::vector<Fact> facts = sim.assess();
  auto value = [&](const std::string& subject, const std::string& property) {
    for (const Fact& fact : facts) {
      if (fact.subject == subject && fact.property == property && fact.arguments.empty()) return fact.value;
    }
    return -1.0;
  };
  EXPECT_EQ(value("slot1", "installed"), 1.0);
  EXPECT_EQ(value("slot2", "installed"), 0.0);
  EXPECT_EQ(value("slot3", "installed"), 1.0);
  EXPECT_EQ(value("bracket1", "installed"), 1.0);
  EXPECT_EQ(value("bracket2", "installed"), 1.0);
}

TEST(ReactionsWorld, TheHumanGluesAndAttachesWithWhatTheRobotHandsOverWhenItComes) {
  World world = read_world_file(std::string(SAPHARI_SOURCE_DIR) + "/tests/data/world/reactions.world.toml");
  ASSERT_EQ(world.script.size(), 5u);
  EXPECT_EQ(world.script[1].when, (std::vector<std::string>{"human1.near", "slot1.cleaned"}));
  place_randomly(world, 3);
  Simulation sim(world, 3);
  constexpr double tick = 0.1;
  std::vector<std::string> what;  // what the human did meanwhile
  auto step = [&] {
    for (const HumanEvent& event : sim.step(tick)) what.push_back(event.what);
  };
  auto run = [&](ActionId action) {
    for (int i = 0; i < 1000 && sim.status(action) == ActionStatus::Running; ++i) step();
    return sim.status(action);
  };
  ASSERT_EQ(sim.status(sim.pick("glue-bottle")), ActionStatus::Done);
  ASSERT_EQ(sim.status(sim.pick("bracket1")), ActionStatus::Done);
  // Far from the robot the human cleans, then waits for it.
  while (sim.time() < 6.0) step();
  EXPECT_EQ(what, (std::vector<std::string>{"clean", "worked"}));
  ASSERT_EQ(run(sim.move_to({2.5, 4.2})), ActionStatus::Done);
  EXPECT_EQ(run(sim.give("glue-bottle", "human1")), ActionStatus::Done);
  EXPECT_EQ(run(sim.give("bracket1", "human1")), ActionStatus::Done);
  while (sim.time() < 30.0) step();
  EXPECT_EQ(what, (std::vector<std::string>{"clean", "worked", "receive", "received", "glue", "worked", "receive",
                                            "received", "attach", "worked"}));
  bool installed = false;
  for (const Fact& fact : sim.assess()) {
    if (fact.subject == "slot1" && fact.property == "installed") installed = fact.value == 1.0;
  }
  EXPECT_TRUE(installed);
}

}  // namespace
}  // namespace saphari::world
