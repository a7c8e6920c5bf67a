#include "saphari/world/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "saphari/world/geometry.hpp"

namespace saphari::world {
namespace {

// Lengths and positions computed by hand are compared to this tolerance (metres).
constexpr double length_tolerance = 1e-9;
constexpr double tick = 0.1;  // s
// Enough ticks for any walk or drive of these worlds (10 x 8 m at 0.5 m/s, around the wall).
constexpr int max_ticks = 2000;

Location location(const std::string& name, Point p) {
  Location result;
  result.name = name;
  result.position = p;
  return result;
}

Object object_at(const std::string& name, const World& world, const std::string& where) {
  Object object;
  object.name = name;
  object.colour = name.substr(0, name.find('-'));
  object.location = where;
  object.position = world.find_location(where)->position;
  return object;
}

// The robot at (1, 1) left of a wall (x in [4.5, 5.5], y in [0, 6]); the table within reach of the robot, the
// base behind the wall, the human's area at the top left; red-cube on the table, blue-cube at the base.
World small_world(Point human = {2, 7}) {
  World world;
  world.file = "small";
  world.width = 10;
  world.height = 8;
  world.obstacles.push_back({"wall", {4.5, 0, 1, 6}});
  world.locations = {location("start", {1, 1}), location("table", {1.4, 1}), location("base", {8, 1}),
                     location("human-area", {2, 7})};
  world.objects = {object_at("red-cube", world, "table"), object_at("blue-cube", world, "base")};
  world.robot = {"robot1", 0.5, 0.25, {1, 1}};
  world.humans = {{"human1", human, 1.0}};
  return world;
}

ScriptEntry entry(double time, HumanAction action, std::vector<std::string> arguments = {},
                  std::vector<std::string> when = {}, const std::string& human = "human1") {
  return {time, human, action, std::move(arguments), std::move(when), {}, {}, {}};
}

using Happening = std::pair<std::string, std::vector<std::string>>;

// Steps until `action` is no longer Running (or the ticks run out); collects what the humans did.
std::vector<HumanEvent> run_while_running(Simulation& sim, ActionId action) {
  std::vector<HumanEvent> events;
  for (int i = 0; i < max_ticks && sim.status(action) == ActionStatus::Running; ++i) {
    for (HumanEvent& event : sim.step(tick)) events.push_back(std::move(event));
  }
  return events;
}

std::vector<HumanEvent> run_until(Simulation& sim, double time) {
  std::vector<HumanEvent> events;
  while (sim.time() < time - 1e-9) {
    for (HumanEvent& event : sim.step(tick)) events.push_back(std::move(event));
  }
  return events;
}

std::vector<Happening> happenings(const std::vector<HumanEvent>& events) {
  std::vector<Happening> result;
  for (const HumanEvent& event : events) result.emplace_back(event.what, event.arguments);
  return result;
}

std::optional<double> fact_value(const std::vector<Fact>& facts, const Fact& pattern) {
  for (const Fact& fact : facts) {
    if (fact.subject == pattern.subject && fact.property == pattern.property && fact.arguments == pattern.arguments) {
      return fact.value;
    }
  }
  return std::nullopt;
}

TEST(Simulation, MoveArrivesAtTheTargetHavingDrivenAtLeastTheShortestPath) {
  Simulation sim(small_world(), 1);
  const Point target{8, 1};
  ActionId go = sim.move_to(target);
  EXPECT_EQ(sim.status(go), ActionStatus::Running);
  run_while_running(sim, go);
  ASSERT_EQ(sim.status(go), ActionStatus::Done) << sim.failure(go);
  EXPECT_EQ(sim.robot_position(), target);
  const double exact = shortest_path(sim.world(), {1, 1}, target)->length;
  EXPECT_GE(sim.distance_driven(), exact - length_tolerance);
  // At 0.5 m/s, arriving within the last tick.
  EXPECT_NEAR(sim.time(), sim.distance_driven() / 0.5, tick);
  EXPECT_EQ(sim.failure(go), "");
}

TEST(Simulation, MoveToWhereTheRobotIsIsDoneAtOnce) {
  Simulation sim(small_world(), 1);
  ActionId stay = sim.move_to({1, 1});
  EXPECT_EQ(sim.status(stay), ActionStatus::Done);
  EXPECT_EQ(sim.distance_driven(), 0.0);
}

TEST(Simulation, MoveIntoAnObstacleFailsAtOnceWithItsReason) {
  Simulation sim(small_world(), 1);
  ActionId go = sim.move_to({5, 2});
  EXPECT_EQ(sim.status(go), ActionStatus::Failed);
  EXPECT_EQ(sim.failure(go), "no path to (5.00, 2.00): the robot cannot be there");
  EXPECT_EQ(sim.robot_position(), (Point{1, 1}));
}

TEST(Simulation, SameSeedGivesTheSamePositionsAfterTheSameSteps) {
  Simulation first(small_world(), 9);
  Simulation second(small_world(), 9);
  first.move_to({8, 1});
  second.move_to({8, 1});
  for (int i = 0; i < 300; ++i) {
    if (i == 100) {
      first.move_to({7, 7});
      second.move_to({7, 7});
    }
    first.step(tick);
    second.step(tick);
    ASSERT_EQ(first.robot_position(), second.robot_position()) << "tick " << i;
  }
  EXPECT_EQ(first.distance_driven(), second.distance_driven());
  EXPECT_EQ(first.assess(), second.assess());
}

TEST(Simulation, CancelStopsAMoveWhereTheRobotIs) {
  Simulation sim(small_world(), 1);
  ActionId go = sim.move_to({3, 1});
  for (int i = 0; i < 10; ++i) sim.step(tick);
  sim.cancel(go);
  const Point stopped = sim.robot_position();
  EXPECT_NEAR(stopped.x, 1.5, length_tolerance);
  for (int i = 0; i < 10; ++i) sim.step(tick);
  EXPECT_EQ(sim.robot_position(), stopped);
  EXPECT_EQ(sim.status(go), ActionStatus::Failed);
  EXPECT_EQ(sim.failure(go), "cancelled");
  EXPECT_EQ(fact_value(sim.assess(), {"robot1", "moving", {}, 0}), 0.0);
}

TEST(Simulation, ANewMoveCancelsTheOneInProgress) {
  Simulation sim(small_world(), 1);
  ActionId first = sim.move_to({3, 1});
  sim.step(tick);
  ActionId second = sim.move_to({1, 3});
  EXPECT_EQ(sim.status(first), ActionStatus::Failed);
  EXPECT_EQ(sim.failure(first), "cancelled");
  run_while_running(sim, second);
  EXPECT_EQ(sim.status(second), ActionStatus::Done);
  EXPECT_EQ(sim.robot_position(), (Point{1, 3}));
}

TEST(Simulation, PickOutOfReachFails) {
  Simulation sim(small_world(), 1);
  ActionId pick = sim.pick("blue-cube");
  EXPECT_EQ(sim.status(pick), ActionStatus::Failed);
  EXPECT_EQ(sim.failure(pick), "blue-cube is out of reach");
  EXPECT_TRUE(sim.held_objects().empty());
  EXPECT_EQ(sim.status(sim.pick("green-cube")), ActionStatus::Failed);
}

TEST(Simulation, PickWithinReachHoldsTheObjectWhichMovesWithTheRobot) {
  Simulation sim(small_world(), 1);
  ActionId pick = sim.pick("red-cube");
  EXPECT_EQ(sim.status(pick), ActionStatus::Done);
  EXPECT_EQ(sim.held_objects(), std::vector<std::string>{"red-cube"});
  ActionId again = sim.pick("red-cube");
  EXPECT_EQ(sim.failure(again), "robot1 already holds red-cube");
  run_while_running(sim, sim.move_to({3, 3}));
  EXPECT_EQ(sim.object_position("red-cube"), (Point{3, 3}));
  std::vector<Fact> facts = sim.assess();
  EXPECT_EQ(fact_value(facts, {"hand", "red-cube", {}, 0}), 1.0);
  EXPECT_EQ(fact_value(facts, {"table", "red-cube", {}, 0}), 0.0);
}

TEST(Simulation, PlaceAtALocationPutsTheObjectThereAndOutOfReachFails) {
  Simulation sim(small_world(), 1);
  sim.pick("red-cube");
  ActionId far = sim.place("red-cube", "human-area");
  EXPECT_EQ(sim.status(far), ActionStatus::Failed);
  EXPECT_EQ(sim.failure(far), "human-area is out of reach");
  EXPECT_EQ(sim.held_objects(), std::vector<std::string>{"red-cube"});
  run_while_running(sim, sim.move_to({2, 6.6}));
  ActionId place = sim.place("red-cube", "human-area");
  EXPECT_EQ(sim.status(place), ActionStatus::Done);
  EXPECT_TRUE(sim.held_objects().empty());
  EXPECT_EQ(sim.object_position("red-cube"), (Point{2, 7}));
  EXPECT_EQ(fact_value(sim.assess(), {"human-area", "red-cube", {}, 0}), 1.0);
  EXPECT_EQ(sim.failure(sim.place("red-cube", std::nullopt)), "robot1 does not hold red-cube");
}

TEST(Simulation, PlaceWithoutALocationPutsTheObjectAtTheRobot) {
  Simulation sim(small_world(), 1);
  sim.pick("red-cube");
  run_while_running(sim, sim.move_to({2, 3}));
  EXPECT_EQ(sim.status(sim.place("red-cube", std::nullopt)), ActionStatus::Done);
  run_while_running(sim, sim.move_to({1, 1}));
  EXPECT_EQ(sim.object_position("red-cube"), (Point{2, 3}));
}

TEST(Simulation, GiveWaitsUntilTheHumanWithinReachIsReceiving) {
  World world = small_world({1.5, 1.3});  // 0.58 m from the robot
  world.script = {entry(1.0, HumanAction::Receive, {"red-cube"})};
  Simulation sim(world, 1);
  sim.pick("red-cube");
  ActionId give = sim.give("red-cube", "human1");
  run_until(sim, 0.9);
  EXPECT_EQ(sim.status(give), ActionStatus::Running);
  std::vector<HumanEvent> events = run_until(sim, 1.0);
  EXPECT_EQ(sim.status(give), ActionStatus::Done);
  EXPECT_EQ(happenings(events), (std::vector<Happening>{{"receive", {"red-cube"}}, {"received", {"red-cube"}}}));
  EXPECT_EQ(events[0].time, 1.0);
  EXPECT_TRUE(sim.held_objects().empty());
  EXPECT_EQ(sim.object_position("red-cube"), sim.human_position("human1"));
  std::vector<Fact> facts = sim.assess();
  EXPECT_EQ(fact_value(facts, {"red-cube", "human1", {}, 0}), 1.0);
  EXPECT_EQ(fact_value(facts, {"red-cube", "present", {}, 0}), 0.0);
}

TEST(Simulation, GiveWaitsUntilTheReceivingHumanIsWithinReach) {
  World world = small_world();  // the human at (2, 7)
  world.script = {entry(1.0, HumanAction::Receive, {"red-cube"})};
  Simulation sim(world, 1);
  sim.pick("red-cube");
  ActionId give = sim.give("red-cube", "human1");
  run_until(sim, 2.0);
  EXPECT_EQ(sim.status(give), ActionStatus::Running);
  sim.move_to({2, 6.6});
  run_while_running(sim, give);
  EXPECT_EQ(sim.status(give), ActionStatus::Done);
  EXPECT_LE(distance(sim.robot_position(), {2, 7}), 0.6);
  EXPECT_GT(distance(sim.robot_position(), {2, 7}), 0.6 - 0.5 * tick - length_tolerance);
}

TEST(Simulation, GiveFailsWhenTheRobotDoesNotHoldTheObjectOrTheHumanLeaves) {
  World world = small_world();
  world.script = {entry(1.0, HumanAction::Leave)};
  Simulation sim(world, 1);
  EXPECT_EQ(sim.failure(sim.give("red-cube", "human1")), "robot1 does not hold red-cube");
  sim.pick("red-cube");
  ActionId give = sim.give("red-cube", "human1");
  run_until(sim, 1.0);
  EXPECT_EQ(sim.status(give), ActionStatus::Failed);
  EXPECT_EQ(sim.failure(give), "human1 has left");
  EXPECT_EQ(sim.held_objects(), std::vector<std::string>{"red-cube"});
}

TEST(Simulation, ReceiveCompletesWhenTheHumanOffersWithinReach) {
  World world = small_world({2, 2});
  world.script = {entry(0.1, HumanAction::Take, {"red-cube"}), entry(2.0, HumanAction::Give, {"red-cube"})};
  Simulation sim(world, 1);
  ActionId receive = sim.receive("human1", "red-cube");
  run_until(sim, 3.0);
  EXPECT_EQ(sim.status(receive), ActionStatus::Running);  // offered, but 0.88 m away
  sim.move_to({1.4, 1.3});
  std::vector<HumanEvent> events = run_while_running(sim, receive);
  EXPECT_EQ(sim.status(receive), ActionStatus::Done);
  EXPECT_EQ(happenings(events), (std::vector<Happening>{{"gave", {"red-cube"}}}));
  EXPECT_EQ(sim.held_objects(), std::vector<std::string>{"red-cube"});
}

TEST(Simulation, HumanTakesMovesAndLeavesByTheScript) {
  World world = small_world();
  world.script = {entry(0.5, HumanAction::Take, {"red-cube"}), entry(10.0, HumanAction::Move, {"human-area"}),
                  entry(20.0, HumanAction::Leave)};
  Simulation sim(world, 1);
  std::vector<HumanEvent> events = run_until(sim, 9.0);
  EXPECT_EQ(happenings(events), (std::vector<Happening>{{"take", {"red-cube"}}, {"took", {"red-cube"}}}));
  // 6.03 m from (2, 7) to the table at 1 m/s, taken from 0.6 m away.
  EXPECT_NEAR(events[1].time, 0.5 + distance({2, 7}, {1.4, 1}) - 0.6, tick);
  EXPECT_NEAR(distance(sim.human_position("human1"), {1.4, 1}), 0.6, tick);
  EXPECT_EQ(sim.object_position("red-cube"), sim.human_position("human1"));
  EXPECT_EQ(sim.status(sim.pick("red-cube")), ActionStatus::Failed);

  events = run_until(sim, 19.0);
  EXPECT_EQ(happenings(events), (std::vector<Happening>{{"move", {"human-area"}}, {"arrived", {"human-area"}}}));
  EXPECT_EQ(sim.human_position("human1"), (Point{2, 7}));
  EXPECT_EQ(fact_value(sim.assess(), {"human1", "at", {"human-area"}, 0}), 1.0);

  events = run_until(sim, 21.0);
  EXPECT_EQ(happenings(events), (std::vector<Happening>{{"leave", {}}, {"left", {}}}));
  std::vector<Fact> facts = sim.assess();
  EXPECT_EQ(fact_value(facts, {"human1", "present", {}, 0}), 0.0);
  EXPECT_EQ(fact_value(facts, {"human1", "at", {"human-area"}, 0}), 0.0);
  EXPECT_FALSE(fact_value(facts, {"", "dist", {"robot1", "human1"}, 0}).has_value());
  EXPECT_FALSE(fact_value(facts, {"", "dist", {"robot1", "red-cube"}, 0}).has_value());
  EXPECT_EQ(fact_value(facts, {"red-cube", "human1", {}, 0}), 1.0);
}

TEST(Simulation, HumanTakesNothingTheRobotHolds) {
  World world = small_world();
  world.script = {entry(0.5, HumanAction::Take, {"red-cube"})};
  Simulation sim(world, 1);
  sim.pick("red-cube");
  std::vector<HumanEvent> events = run_until(sim, 5.0);
  EXPECT_EQ(happenings(events), (std::vector<Happening>{{"take", {"red-cube"}}}));
  EXPECT_EQ(sim.human_position("human1"), (Point{2, 7}));
}

TEST(Simulation, HumanWalksAroundTheWallAtItsSpeed) {
  World world = small_world({7, 1});
  world.humans[0].speed = 2.0;
  world.script = {entry(0.0, HumanAction::Move, {"table"})};
  Simulation sim(world, 1);
  std::vector<HumanEvent> events = run_until(sim, 10.0);
  ASSERT_EQ(happenings(events), (std::vector<Happening>{{"move", {"table"}}, {"arrived", {"table"}}}));
  // Over the wall's top corners (5.5, 6) and (4.5, 6), give or take the human's centimetre; not under the wall,
  // which touches the map's edge.
  const double around = distance({7, 1}, {5.5, 6}) + 1.0 + distance({4.5, 6}, {1.4, 1});
  EXPECT_NEAR(events[1].time, around / 2.0, tick);
  EXPECT_EQ(sim.human_position("human1"), (Point{1.4, 1}));
}

TEST(Simulation, HumanPlacesWhatItHoldsAtALocation) {
  World world = small_world({2, 2});
  world.script = {entry(0.0, HumanAction::Take, {"red-cube"}), entry(2.0, HumanAction::Place, {"red-cube", "start"})};
  Simulation sim(world, 1);
  std::vector<HumanEvent> events = run_until(sim, 5.0);
  EXPECT_EQ(happenings(events), (std::vector<Happening>{{"take", {"red-cube"}},
                                                        {"took", {"red-cube"}},
                                                        {"place", {"red-cube", "start"}},
                                                        {"arrived", {"start"}},
                                                        {"placed", {"red-cube", "start"}}}));
  EXPECT_EQ(sim.object_position("red-cube"), (Point{1, 1}));
  EXPECT_EQ(fact_value(sim.assess(), {"start", "red-cube", {}, 0}), 1.0);
}

// One location half a metre above the robot with an object on it, one human 5 m away.
World tiny_world() {
  World world;
  world.width = 6;
  world.height = 6;
  world.locations = {location("spot", {1, 1.5})};
  world.objects = {object_at("red-cube", world, "spot")};
  world.robot = {"r", 0.5, 0.25, {1, 1}};
  world.humans = {{"h", {4, 5}, 1.0}};
  world.script = {entry(1.0, HumanAction::Leave)};
  world.script[0].human = "h";
  return world;
}

TEST(Simulation, AssessesTheFactsOfATinyWorldInTheirFixedOrder) {
  Simulation sim(tiny_world(), 1);
  EXPECT_EQ(sim.assess(), (std::vector<Fact>{
                              {"r", "at", {"spot"}, 0},
                              {"r", "moving", {}, 0},
                              {"red-cube", "present", {}, 1},
                              {"red-cube", "at", {"spot"}, 1},
                              {"red-cube", "near", {}, 1},
                              {"", "dist", {"r", "red-cube"}, 0.5},
                              {"hand", "red-cube", {}, 0},
                              {"red-cube", "r", {}, 0},
                              {"red-cube", "h", {}, 0},
                              {"h", "present", {}, 1},
                              {"", "dist", {"r", "h"}, 5},
                              {"h", "near", {}, 0},
                              {"h", "at", {"spot"}, 0},
                              {"spot", "red-cube", {}, 1},
                          }));
  sim.pick("red-cube");
  run_while_running(sim, sim.move_to({1, 1.5}));
  run_until(sim, 1.2);  // the human has left at 1 s
  EXPECT_EQ(sim.assess(), (std::vector<Fact>{
                              {"r", "at", {"spot"}, 1},
                              {"r", "moving", {}, 0},
                              {"red-cube", "present", {}, 1},
                              {"red-cube", "at", {"spot"}, 0},  // held: with the robot, lying nowhere
                              {"red-cube", "near", {}, 1},
                              {"", "dist", {"r", "red-cube"}, 0},
                              {"hand", "red-cube", {}, 1},
                              {"red-cube", "r", {}, 1},
                              {"red-cube", "h", {}, 0},
                              {"h", "present", {}, 0},
                              {"h", "near", {}, 0},
                              {"h", "at", {"spot"}, 0},
                              {"spot", "red-cube", {}, 0},
                          }));
}

TEST(Simulation, RefusesAScriptTheReaderWouldRefuse) {
  World world = small_world();
  world.script = {entry(1.0, HumanAction::Place, {"red-cube"})};
  EXPECT_THROW(Simulation(world, 1), std::invalid_argument);
  world.script = {entry(1.0, HumanAction::Move, {"red-cube"})};
  EXPECT_THROW(Simulation(world, 1), std::invalid_argument);
  world.script = {entry(2.0, HumanAction::Idle), entry(1.0, HumanAction::Idle)};
  EXPECT_THROW(Simulation(world, 1), std::invalid_argument);
}

TEST(Simulation, RefusesANonPositiveStepAndUnknownActions) {
  Simulation sim(small_world(), 1);
  EXPECT_THROW(sim.step(0), std::invalid_argument);
  EXPECT_THROW(sim.status(1), std::out_of_range);
  EXPECT_THROW(sim.object_position("green-cube"), std::out_of_range);
}

// ---- work on the slots ----

// small_world with the glue bottle and two brackets on the table, slot1 half a metre above the robot and slot2
// behind the wall.
World work_world(Point human = {2, 7}) {
  World world = small_world(human);
  for (const char* name : {"glue", "bracket1", "bracket2"}) world.objects.push_back(object_at(name, world, "table"));
  world.slots = {{"slot1", {1, 1.5}, std::nullopt, {}}, {"slot2", {8, 3}, std::nullopt, {}}};
  return world;
}

// Runs the work to its end and expects it Done.
void expect_work_done(Simulation& sim, WorkKind kind, const std::string& slot, std::optional<std::string> item) {
  ActionId work = sim.work(kind, slot, item);
  EXPECT_EQ(sim.status(work), ActionStatus::Running) << sim.failure(work);
  run_while_running(sim, work);
  EXPECT_EQ(sim.status(work), ActionStatus::Done) << sim.failure(work);
}

double slot_fact(const Simulation& sim, const std::string& subject, const std::string& property) {
  return fact_value(sim.assess(), {subject, property, {}, 0}).value_or(-1);
}

TEST(SimulationWork, RobotCleansGluesAndAttachesABracketWhichStaysAtTheSlot) {
  Simulation sim(work_world(), 1);
  ASSERT_EQ(sim.status(sim.pick("glue")), ActionStatus::Done);
  ASSERT_EQ(sim.status(sim.pick("bracket1")), ActionStatus::Done);
  expect_work_done(sim, WorkKind::Clean, "slot1", std::nullopt);
  EXPECT_EQ(slot_fact(sim, "slot1", "cleaned"), 1.0);
  EXPECT_EQ(slot_fact(sim, "slot1", "pasted"), 0.0);
  expect_work_done(sim, WorkKind::Glue, "slot1", "glue");
  EXPECT_EQ(slot_fact(sim, "slot1", "pasted"), 1.0);
  EXPECT_EQ(slot_fact(sim, "slot1", "installed"), 0.0);
  EXPECT_EQ(slot_fact(sim, "bracket1", "installed"), -1.0);  // no fact before it is installed
  expect_work_done(sim, WorkKind::Attach, "slot1", "bracket1");
  EXPECT_NEAR(sim.time(), 3 + 3 + 4, 1e-9) << "the default durations";
  EXPECT_EQ(slot_fact(sim, "slot1", "installed"), 1.0);
  EXPECT_EQ(slot_fact(sim, "bracket1", "installed"), 1.0);
  EXPECT_EQ(slot_fact(sim, "hand", "bracket1"), 0.0);
  EXPECT_EQ(sim.held_objects(), std::vector<std::string>{"glue"});
  EXPECT_EQ(sim.object_position("bracket1"), sim.slot_position("slot1"));
  // Installed for good: it does not move with the robot and cannot be picked again.
  ActionId pick = sim.pick("bracket1");
  EXPECT_EQ(sim.failure(pick), "bracket1 is installed on slot1");
  run_while_running(sim, sim.move_to({1, 3}));
  EXPECT_EQ(sim.object_position("bracket1"), (Point{1, 1.5}));
}

TEST(SimulationWork, WorkIsRunningForItsKindsDuration) {
  Simulation sim(work_world(), 1, {}, WorkDurations{1, 2, 0.5});
  sim.pick("glue");
  sim.pick("bracket1");
  const std::vector<std::pair<WorkKind, std::optional<std::string>>> works{
      {WorkKind::Clean, std::nullopt}, {WorkKind::Glue, "glue"}, {WorkKind::Attach, "bracket1"}};
  const std::vector<int> ticks{10, 20, 5};
  for (std::size_t i = 0; i < works.size(); ++i) {
    ActionId work = sim.work(works[i].first, "slot1", works[i].second);
    for (int t = 1; t < ticks[i]; ++t) {
      sim.step(tick);
      ASSERT_EQ(sim.status(work), ActionStatus::Running) << "work " << i << ", tick " << t;
    }
    sim.step(tick);
    EXPECT_EQ(sim.status(work), ActionStatus::Done) << "work " << i << ": " << sim.failure(work);
  }
  EXPECT_EQ(slot_fact(sim, "slot1", "installed"), 1.0);
}

TEST(SimulationWork, ZeroDurationsAreDoneAtOnceAndNegativeOnesRefused) {
  Simulation sim(work_world(), 1, {}, WorkDurations{0, 0, 0});
  EXPECT_EQ(sim.status(sim.work(WorkKind::Clean, "slot1", std::nullopt)), ActionStatus::Done);
  EXPECT_EQ(slot_fact(sim, "slot1", "cleaned"), 1.0);
  EXPECT_THROW(Simulation(work_world(), 1, {}, WorkDurations{3, -1, 4}), std::invalid_argument);
}

TEST(SimulationWork, WorkOutOfReachFailsAtOnce) {
  Simulation sim(work_world(), 1);
  ActionId work = sim.work(WorkKind::Clean, "slot2", std::nullopt);
  EXPECT_EQ(sim.status(work), ActionStatus::Failed);
  EXPECT_EQ(sim.failure(work), "slot2 is out of reach");
  EXPECT_EQ(sim.failure(sim.work(WorkKind::Clean, "slot3", std::nullopt)), "unknown slot 'slot3'");
  EXPECT_EQ(sim.failure(sim.work(WorkKind::Glue, "slot1", "glu")), "unknown object 'glu'");
}

TEST(SimulationWork, GlueAndAttachFailAtOnceWithoutTheirHeldItem) {
  Simulation sim(work_world(), 1);
  expect_work_done(sim, WorkKind::Clean, "slot1", std::nullopt);
  EXPECT_EQ(sim.failure(sim.work(WorkKind::Glue, "slot1", "glue")), "robot1 does not hold glue");
  EXPECT_EQ(sim.failure(sim.work(WorkKind::Glue, "slot1", std::nullopt)), "glue on slot1 needs the glue bottle");
  sim.pick("glue");
  expect_work_done(sim, WorkKind::Glue, "slot1", "glue");
  EXPECT_EQ(sim.failure(sim.work(WorkKind::Attach, "slot1", "bracket1")), "robot1 does not hold bracket1");
  EXPECT_EQ(sim.failure(sim.work(WorkKind::Attach, "slot1", std::nullopt)), "attach on slot1 needs the bracket");
  EXPECT_EQ(slot_fact(sim, "slot1", "installed"), 0.0);
}

TEST(SimulationWork, GlueBeforeCleanAndAttachBeforeGlueFailAtOnce) {
  Simulation sim(work_world(), 1);
  sim.pick("glue");
  sim.pick("bracket1");
  ActionId glue = sim.work(WorkKind::Glue, "slot1", "glue");
  EXPECT_EQ(sim.status(glue), ActionStatus::Failed);
  EXPECT_EQ(sim.failure(glue), "slot1 is not cleaned");
  expect_work_done(sim, WorkKind::Clean, "slot1", std::nullopt);
  ActionId attach = sim.work(WorkKind::Attach, "slot1", "bracket1");
  EXPECT_EQ(sim.status(attach), ActionStatus::Failed);
  EXPECT_EQ(sim.failure(attach), "slot1 is not glued");
  EXPECT_EQ(sim.held_objects(), (std::vector<std::string>{"glue", "bracket1"}));
}

TEST(SimulationWork, ASecondBracketOnTheSameSlotFailsAtOnce) {
  Simulation sim(work_world(), 1, {}, WorkDurations{0, 0, 0});
  for (const char* name : {"glue", "bracket1", "bracket2"}) sim.pick(name);
  sim.work(WorkKind::Clean, "slot1", std::nullopt);
  sim.work(WorkKind::Glue, "slot1", "glue");
  EXPECT_EQ(sim.status(sim.work(WorkKind::Attach, "slot1", "bracket1")), ActionStatus::Done);
  ActionId second = sim.work(WorkKind::Attach, "slot1", "bracket2");
  EXPECT_EQ(sim.status(second), ActionStatus::Failed);
  EXPECT_EQ(sim.failure(second), "slot1 already has a bracket");
  EXPECT_EQ(sim.held_objects(), (std::vector<std::string>{"glue", "bracket2"}));
}

TEST(SimulationWork, CancelAndANewWorkStopTheWorkWithoutEffect) {
  Simulation sim(work_world(), 1);
  ActionId clean = sim.work(WorkKind::Clean, "slot1", std::nullopt);
  run_until(sim, 1.0);
  sim.cancel(clean);
  EXPECT_EQ(sim.status(clean), ActionStatus::Failed);
  EXPECT_EQ(sim.failure(clean), "cancelled");
  run_until(sim, 5.0);
  EXPECT_EQ(slot_fact(sim, "slot1", "cleaned"), 0.0);

  clean = sim.work(WorkKind::Clean, "slot1", std::nullopt);
  sim.pick("glue");
  ActionId glue = sim.work(WorkKind::Glue, "slot1", "glue");
  EXPECT_EQ(sim.failure(clean), "cancelled");
  EXPECT_EQ(sim.failure(glue), "slot1 is not cleaned");
}

TEST(SimulationWork, WorkFailsAtItsEndWhenTheRobotHasDrivenOutOfReach) {
  Simulation sim(work_world(), 1);
  ActionId clean = sim.work(WorkKind::Clean, "slot1", std::nullopt);
  sim.move_to({3, 1});
  run_while_running(sim, clean);
  EXPECT_EQ(sim.status(clean), ActionStatus::Failed);
  EXPECT_EQ(sim.failure(clean), "slot1 is out of reach");
  EXPECT_EQ(slot_fact(sim, "slot1", "cleaned"), 0.0);
}

TEST(SimulationWork, HumanCleansGluesAndAttachesByTheScript) {
  World world = work_world({2, 2});
  world.script = {entry(0.0, HumanAction::Take, {"bracket1"}), entry(1.0, HumanAction::Clean, {"slot1"}),
                  entry(6.0, HumanAction::Glue, {"slot1"}), entry(10.0, HumanAction::Attach, {"bracket1", "slot1"})};
  Simulation sim(world, 1);
  std::vector<HumanEvent> events = run_until(sim, 20.0);
  ASSERT_EQ(happenings(events), (std::vector<Happening>{{"take", {"bracket1"}},
                                                        {"took", {"bracket1"}},
                                                        {"clean", {"slot1"}},
                                                        {"worked", {"slot1"}},
                                                        {"glue", {"slot1"}},
                                                        {"worked", {"slot1"}},
                                                        {"attach", {"bracket1", "slot1"}},
                                                        {"worked", {"bracket1", "slot1"}}}));
  // The human walks a few centimetres to within reach of slot1 (under 0.5 s), then cleans for 3 s; it stays
  // within reach for the glue and the attach, which take their durations exactly.
  EXPECT_GT(events[3].time, 4.0);
  EXPECT_LT(events[3].time, 4.5);
  EXPECT_NEAR(events[5].time, 6.0 + 3.0, 1e-9);
  EXPECT_NEAR(events[7].time, 10.0 + 4.0, 1e-9);
  EXPECT_LE(distance(sim.human_position("human1"), sim.slot_position("slot1")), 0.6);
  EXPECT_EQ(slot_fact(sim, "slot1", "installed"), 1.0);
  EXPECT_EQ(slot_fact(sim, "bracket1", "installed"), 1.0);
  EXPECT_EQ(slot_fact(sim, "bracket1", "human1"), 0.0);
  EXPECT_EQ(sim.object_position("bracket1"), (Point{1, 1.5}));
}

TEST(SimulationWork, HumanIsBlockedWhenTheSlotOrTheBracketDoesNotAllowTheWork) {
  World world = work_world({2, 2});
  world.script = {entry(0.0, HumanAction::Glue, {"slot1"}), entry(1.0, HumanAction::Attach, {"bracket1", "slot1"}),
                  entry(2.0, HumanAction::Clean, {"slot1"}), entry(3.0, HumanAction::Idle)};
  Simulation sim(world, 1);
  std::vector<HumanEvent> events = run_until(sim, 10.0);
  EXPECT_EQ(happenings(events), (std::vector<Happening>{{"glue", {"slot1"}},
                                                        {"blocked", {"slot1"}},
                                                        {"attach", {"bracket1", "slot1"}},
                                                        {"blocked", {"bracket1", "slot1"}},
                                                        {"clean", {"slot1"}},
                                                        {"idle", {}}}));
  EXPECT_EQ(slot_fact(sim, "slot1", "cleaned"), 0.0) << "the idle entry interrupted the cleaning";
}

TEST(SimulationWork, HumanTakesNoInstalledBracket) {
  World world = work_world({2, 2});
  world.script = {entry(1.0, HumanAction::Take, {"bracket1"})};
  Simulation sim(world, 1, {}, WorkDurations{0, 0, 0});
  sim.pick("glue");
  sim.pick("bracket1");
  sim.work(WorkKind::Clean, "slot1", std::nullopt);
  sim.work(WorkKind::Glue, "slot1", "glue");
  sim.work(WorkKind::Attach, "slot1", "bracket1");
  std::vector<HumanEvent> events = run_until(sim, 3.0);
  EXPECT_EQ(happenings(events), (std::vector<Happening>{{"take", {"bracket1"}}}));
  EXPECT_EQ(sim.human_position("human1"), (Point{2, 2}));
}

TEST(SimulationWork, AssessesTheSlotsAfterTheLocations) {
  World world = tiny_world();
  world.slots = {{"s", {1, 1.5}, "spot", {}}};
  Simulation sim(world, 1, {}, WorkDurations{0, 0, 0});
  const std::vector<Fact> before = sim.assess();
  ASSERT_EQ(before.size(), 17u);
  EXPECT_EQ(std::vector<Fact>(before.end() - 4, before.end()), (std::vector<Fact>{
                                                                   {"spot", "red-cube", {}, 1},
                                                                   {"s", "cleaned", {}, 0},
                                                                   {"s", "pasted", {}, 0},
                                                                   {"s", "installed", {}, 0},
                                                               }));
  sim.pick("red-cube");
  sim.work(WorkKind::Clean, "s", std::nullopt);
  sim.work(WorkKind::Glue, "s", "red-cube");
  sim.work(WorkKind::Attach, "s", "red-cube");
  EXPECT_EQ(sim.assess(), (std::vector<Fact>{
                              {"r", "at", {"spot"}, 0},
                              {"r", "moving", {}, 0},
                              {"red-cube", "present", {}, 1},
                              {"red-cube", "at", {"spot"}, 1},
                              {"red-cube", "near", {}, 1},
                              {"", "dist", {"r", "red-cube"}, 0.5},
                              {"hand", "red-cube", {}, 0},
                              {"red-cube", "r", {}, 0},
                              {"red-cube", "h", {}, 0},
                              {"h", "present", {}, 1},
                              {"", "dist", {"r", "h"}, 5},
                              {"h", "near", {}, 0},
                              {"h", "at", {"spot"}, 0},
                              {"spot", "red-cube", {}, 1},
                              {"s", "cleaned", {}, 1},
                              {"s", "pasted", {}, 1},
                              {"s", "installed", {}, 1},
                              {"red-cube", "installed", {}, 1},
                          }));
}

TEST(SimulationWork, RefusesAScriptNamingAnUnknownSlot) {
  World world = work_world();
  world.script = {entry(1.0, HumanAction::Clean, {"slot3"})};
  EXPECT_THROW(Simulation(world, 1), std::invalid_argument);
  world.script = {entry(1.0, HumanAction::Attach, {"slot1", "bracket1"})};
  EXPECT_THROW(Simulation(world, 1), std::invalid_argument);
  EXPECT_THROW(Simulation(work_world(), 1).slot_position("slot3"), std::out_of_range);
  EXPECT_EQ(to_string(WorkKind::Glue), "glue");
}

// "human what arguments..." for each event, to tell the humans apart.
std::vector<std::string> who_did(const std::vector<HumanEvent>& events) {
  std::vector<std::string> result;
  for (const HumanEvent& event : events) {
    std::string text = event.human + " " + event.what;
    for (const std::string& argument : event.arguments) text += " " + argument;
    result.push_back(std::move(text));
  }
  return result;
}

TEST(SimulationReactions, AnEntryWaitsForItsConditionAndStartsInTheStepItHolds) {
  World world = small_world();
  world.script = {entry(0.5, HumanAction::Move, {"table"}, {"robot1.at(base)"})};
  Simulation sim(world, 1);
  ActionId go = sim.move_to(sim.location_position("base"));
  std::vector<HumanEvent> started;
  for (int i = 0; i < max_ticks && started.empty(); ++i) {
    const bool holds = fact_value(sim.assess(), {"robot1", "at", {"base"}, 0}) == 1.0;
    started = sim.step(tick);
    EXPECT_EQ(!started.empty(), holds) << "at " << sim.time() << " s";
  }
  EXPECT_EQ(sim.status(go), ActionStatus::Done);
  ASSERT_FALSE(started.empty());
  EXPECT_EQ(happenings(started).front(), (Happening{"move", {"table"}}));
  EXPECT_GT(sim.time(), 10.0);
  EXPECT_EQ(started.front().time, sim.time());  // it waited: the event bears the clock at the end of the step
}

TEST(SimulationReactions, ANegatedConditionHoldsWhileItsFactIsFalseOrMissing) {
  World world = small_world();
  world.humans.push_back({"human2", {3, 7}, 1.0});
  // robot1.near is no fact of assess(): its negation holds.
  world.script = {entry(0.5, HumanAction::Move, {"table"}, {"-robot1.moving"}),
                  entry(0.5, HumanAction::Move, {"table"}, {"-robot1.near"}, "human2")};
  Simulation sim(world, 1);
  ActionId go = sim.move_to(sim.location_position("base"));
  std::vector<HumanEvent> events = run_until(sim, 0.5);
  EXPECT_EQ(who_did(events), std::vector<std::string>{"human2 move table"});
  EXPECT_EQ(events[0].time, 0.5);
  events = run_while_running(sim, go);
  EXPECT_EQ(sim.status(go), ActionStatus::Done);
  const std::vector<std::string> meanwhile = who_did(events);
  EXPECT_EQ(std::count(meanwhile.begin(), meanwhile.end(), "human1 move table"), 0);
  events = sim.step(tick);
  EXPECT_EQ(who_did(events), std::vector<std::string>{"human1 move table"});
  EXPECT_EQ(events[0].time, sim.time());
}

TEST(SimulationReactions, AWaitingEntryHoldsBackItsHumansLaterEntriesButNotTheOtherHumans) {
  World world = small_world();
  world.humans.push_back({"human2", {3, 7}, 1.0});
  world.script = {entry(0.5, HumanAction::Move, {"table"}, {"robot1.at(base)"}),
                  entry(0.7, HumanAction::Move, {"human-area"}, {}, "human2"),
                  entry(1.0, HumanAction::Move, {"start"})};
  Simulation sim(world, 1);
  std::vector<HumanEvent> events = run_until(sim, 5.0);
  EXPECT_EQ(who_did(events), (std::vector<std::string>{"human2 move human-area", "human2 arrived human-area"}));
  EXPECT_EQ(events[0].time, 0.7);
  EXPECT_EQ(sim.human_position("human1"), (Point{2, 7}));
  events.clear();
  sim.move_to(sim.location_position("base"));
  bool at_base = false;  // before the step that starts human1's entries
  for (int i = 0; i < max_ticks && events.empty(); ++i) {
    at_base = fact_value(sim.assess(), {"robot1", "at", {"base"}, 0}) == 1.0;
    events = sim.step(tick);
  }
  EXPECT_TRUE(at_base);
  // Both of human1's entries start in the same step, in order: the later one replaces the move at once.
  EXPECT_EQ(who_did(events), (std::vector<std::string>{"human1 move table", "human1 move start"}));
  events = run_until(sim, sim.time() + 20.0);
  EXPECT_EQ(who_did(events), std::vector<std::string>{"human1 arrived start"});
}

TEST(SimulationReactions, TheHumanReceivesWhatTheRobotGivesOnceTheRobotIsNear) {
  World world = small_world();  // the human at (2, 7)
  world.script = {entry(0.0, HumanAction::Receive, {"red-cube"}, {"human1.near"})};
  Simulation sim(world, 1);
  sim.pick("red-cube");
  ActionId give = sim.give("red-cube", "human1");
  EXPECT_TRUE(run_until(sim, 2.0).empty());
  EXPECT_EQ(sim.status(give), ActionStatus::Running);
  sim.move_to({2, 6.6});
  std::vector<HumanEvent> events;
  double near_at = -1;  // the clock when the robot came near
  for (int i = 0; i < max_ticks && sim.status(give) == ActionStatus::Running; ++i) {
    if (near_at < 0 && fact_value(sim.assess(), {"human1", "near", {}, 0}) == 1.0) near_at = sim.time();
    for (HumanEvent& event : sim.step(tick)) events.push_back(std::move(event));
  }
  EXPECT_EQ(sim.status(give), ActionStatus::Done);
  ASSERT_EQ(happenings(events), (std::vector<Happening>{{"receive", {"red-cube"}}, {"received", {"red-cube"}}}));
  ASSERT_GT(near_at, 2.0);
  EXPECT_NEAR(events[0].time, near_at + tick, length_tolerance);
  EXPECT_EQ(fact_value(sim.assess(), {"red-cube", "human1", {}, 0}), 1.0);
}

TEST(SimulationReactions, RefusesAMalformedConditionOrAnUnknownName) {
  World world = small_world();
  auto refusal = [&](const std::string& condition) {
    world.script = {entry(1.0, HumanAction::Idle, {}, {condition})};
    try {
      Simulation sim(world, 1);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_EQ(refusal("robot1.at("),
            "script entry at 1 s: malformed condition 'robot1.at(': a name is missing at the end");
  EXPECT_EQ(refusal("robot1.at(nowhere)"),
            "script entry at 1 s: unknown name 'nowhere' in condition 'robot1.at(nowhere)'");
  EXPECT_EQ(refusal("-robot1.moving"), "");
}

}  // namespace
}  // namespace saphari::world
