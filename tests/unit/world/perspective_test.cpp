// Perspective taking in the running world (simulation.hpp): what the humans perceive, what the robot tells and
// shows them, and scripted humans who act on what they believe.
#include <gtest/gtest.h>

#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "saphari/world/geometry.hpp"
#include "saphari/world/simulation.hpp"
#include "saphari/world/world.hpp"
#include "test_paths.hpp"

namespace saphari::world {
namespace {

constexpr double tick = 0.1;  // s
// Enough ticks for any drive or walk of the beliefs world (10 x 8 m at 0.5 m/s, around the wall).
constexpr int max_ticks = 3000;

std::string beliefs_text() {
  std::ifstream in(test::source_path("tests/data/world/beliefs.world.toml"));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// tests/data/world/beliefs.world.toml with `extra` tables after it. The human at work (1, 1) sees 3 m far: the
// red cube on the bench (2.5, 1) is in sight, the glue bottle on the table (1, 6.5) out of range, the shelf (7, 1)
// behind the wall (x in [4.5, 5.5], y in [0, 6]) and out of range. The robot starts next to the table.
World beliefs_world(const std::string& extra = "") { return read_world(beliefs_text() + extra, "beliefs.world.toml"); }

// The same world without its [beliefs] table: omniscient humans.
World omniscient_world(const std::string& extra = "") {
  std::string text = beliefs_text();
  text.erase(text.find("[beliefs]"));
  return read_world(text + extra, "omniscient.world.toml");
}

// The take that starts once the glue bottle lies on the shelf, or on `when`.
std::string take_glue(const std::string& when = "shelf.glue-bottle") {
  return "\n[[script]]\ntime = 0\naction = \"take\"\narguments = [\"glue-bottle\"]\nwhen = [\"" + when + "\"]\n";
}

using Happening = std::pair<std::string, std::vector<std::string>>;

std::vector<Happening> happenings(const std::vector<HumanEvent>& events) {
  std::vector<Happening> result;
  for (const HumanEvent& event : events) result.emplace_back(event.what, event.arguments);
  return result;
}

void collect(std::vector<HumanEvent>& into, std::vector<HumanEvent> events) {
  for (HumanEvent& event : events) into.push_back(std::move(event));
}

std::vector<HumanEvent> run_while_running(Simulation& sim, ActionId action) {
  std::vector<HumanEvent> events;
  for (int i = 0; i < max_ticks && sim.status(action) == ActionStatus::Running; ++i) collect(events, sim.step(tick));
  return events;
}

// Steps until `done` holds (or the ticks run out).
template <typename Condition>
std::vector<HumanEvent> run_until(Simulation& sim, Condition done) {
  std::vector<HumanEvent> events;
  for (int i = 0; i < max_ticks && !done(); ++i) collect(events, sim.step(tick));
  return events;
}

// The robot picks the glue bottle at the table, drives it to the shelf and puts it there; what the humans did.
std::vector<HumanEvent> carry_glue_to_shelf(Simulation& sim) {
  const ActionId pick = sim.pick("glue-bottle");
  EXPECT_EQ(sim.status(pick), ActionStatus::Done) << sim.failure(pick);
  const ActionId go = sim.move_to(sim.location_position("shelf"));
  std::vector<HumanEvent> events = run_while_running(sim, go);
  EXPECT_EQ(sim.status(go), ActionStatus::Done) << sim.failure(go);
  const ActionId put = sim.place("glue-bottle", std::string("shelf"));
  EXPECT_EQ(sim.status(put), ActionStatus::Done) << sim.failure(put);
  return events;
}

std::optional<double> fact_value(const std::vector<Fact>& facts, const std::string& subject,
                                 const std::string& property, const std::vector<std::string>& arguments) {
  for (const Fact& fact : facts) {
    if (fact.subject == subject && fact.property == property && fact.arguments == arguments) return fact.value;
  }
  return std::nullopt;
}

std::string value_of(const Simulation& sim, const std::string& object) {
  std::optional<ObjectBelief> belief = sim.belief("human1", object);
  return belief ? belief->value : "(none)";
}

TEST(PerspectiveTaking, AHumanSeesWithinItsViewRangeOnly) {
  Simulation sim(beliefs_world(), 1);
  EXPECT_TRUE(sim.perspective_taking());
  EXPECT_TRUE(sim.can_see("human1", {2.5, 1}));   // the bench, 1.5 m away
  EXPECT_TRUE(sim.can_see("human1", {1, 4}));     // exactly 3 m away
  EXPECT_FALSE(sim.can_see("human1", {1, 6.5}));  // the table, 5.5 m away
  World unlimited = beliefs_world();
  unlimited.view_range = 0;
  EXPECT_TRUE(Simulation(unlimited, 1).can_see("human1", {1, 6.5})) << "a view range of 0 is unlimited";
  EXPECT_THROW(sim.can_see("human2", {1, 1}), std::out_of_range);
}

TEST(PerspectiveTaking, AWallBlocksTheViewButTouchingItsCornerOrSideDoesNot) {
  World world = beliefs_world();
  world.humans[0].position = {4.2, 1};
  EXPECT_FALSE(Simulation(world, 1).can_see("human1", {7, 1})) << "the shelf, 2.8 m away behind the wall";
  EXPECT_TRUE(Simulation(world, 1).can_see("human1", {4.2, 3.5}));
  world.humans[0].position = {3.5, 5};
  EXPECT_TRUE(Simulation(world, 1).can_see("human1", {5.5, 7})) << "through the wall's corner (4.5, 6)";
  EXPECT_FALSE(Simulation(world, 1).can_see("human1", {5.5, 5.5}));
  world.humans[0].position = {4.5, 3};
  EXPECT_TRUE(Simulation(world, 1).can_see("human1", {4.5, 5.5})) << "along the wall's side";
  EXPECT_FALSE(Simulation(world, 1).can_see("human1", {5.5, 3}));
}

TEST(PerspectiveTaking, BeliefsStartAsTheTruthAndPerceptionKeepsThemWithinSight) {
  Simulation sim(beliefs_world(), 1);
  std::optional<ObjectBelief> cube = sim.belief("human1", "red-cube");
  ASSERT_TRUE(cube.has_value());
  EXPECT_EQ(*cube, (ObjectBelief{true, {2.5, 1}, "", "bench"}));
  EXPECT_EQ(value_of(sim, "glue-bottle"), "table") << "not seen, but the truth at the start";
  EXPECT_TRUE(sim.divergences().empty());
  EXPECT_THROW(sim.belief("human1", "blue-cube"), std::out_of_range);
  EXPECT_THROW(sim.belief("human2", "red-cube"), std::out_of_range);
}

TEST(PerspectiveTaking, AHumanPerceivesAnObjectInSightButNotOneOutOfRangeOrBehindTheWall) {
  const std::string unknown_both =
      "\n[[belief]]\nobject = \"glue-bottle\"\nunknown = true\n\n[[belief]]\nobject = \"red-cube\"\nunknown = true\n";
  Simulation sim(beliefs_world(unknown_both), 1);
  EXPECT_EQ(value_of(sim, "red-cube"), "bench") << "in sight: perceived at once";
  EXPECT_EQ(value_of(sim, "glue-bottle"), "unknown") << "out of range";
  EXPECT_EQ(sim.divergences(), (std::vector<Divergence>{{"human1", "glue-bottle"}}));

  World behind = beliefs_world(unknown_both);
  behind.humans[0].position = {4.2, 1};
  behind.objects[1].location.reset();
  behind.objects[1].position = {6.5, 1};  // the red cube 2.3 m away, behind the wall
  EXPECT_EQ(value_of(Simulation(behind, 1), "red-cube"), "unknown");
}

TEST(PerspectiveTaking, InitialBeliefsApplyUnlessTheHumanSeesOtherwise) {
  Simulation sim(beliefs_world("\n[[belief]]\nobject = \"glue-bottle\"\nlocation = \"shelf\"\n"
                               "\n[[belief]]\nobject = \"red-cube\"\nlocation = \"table\"\n"),
                 1);
  EXPECT_EQ(value_of(sim, "glue-bottle"), "shelf") << "the shelf is out of sight";
  EXPECT_EQ(sim.belief("human1", "glue-bottle")->position, (Point{7, 1}));
  EXPECT_EQ(value_of(sim, "red-cube"), "bench") << "seen on the bench";
  EXPECT_EQ(sim.divergences(), (std::vector<Divergence>{{"human1", "glue-bottle"}}));

  Simulation elsewhere(beliefs_world("\n[[belief]]\nobject = \"glue-bottle\"\nx = 8\ny = 7\n"), 1);
  EXPECT_EQ(*elsewhere.belief("human1", "glue-bottle"), (ObjectBelief{true, {8, 7}, "", "elsewhere"}));
}

TEST(PerspectiveTaking, ABeliefAtARandomLocationLiesWhereTheLocationIsPlaced) {
  World world = beliefs_world(
      "\n[[location]]\nname = \"spot\"\nrandom = true\n"
      "\n[[belief]]\nobject = \"glue-bottle\"\nlocation = \"spot\"\n");
  place_randomly(world, 3);
  ASSERT_EQ(world.beliefs.size(), 1u);
  EXPECT_EQ(world.beliefs[0].position, world.find_location("spot")->position);
}

TEST(PerspectiveTaking, RefusesInitialBeliefsAboutUnknownNamesOrTwoOfAHumanAboutAnObject) {
  auto with_belief = [](const std::string& human, const std::string& object, int times) {
    World world = beliefs_world();
    for (int i = 0; i < times; ++i) world.beliefs.push_back({human, object, std::nullopt, std::nullopt, {}});
    return world;
  };
  EXPECT_THROW(Simulation(with_belief("human2", "glue-bottle", 1), 1), std::invalid_argument);
  EXPECT_THROW(Simulation(with_belief("human1", "blue-cube", 1), 1), std::invalid_argument);
  EXPECT_THROW(Simulation(with_belief("human1", "glue-bottle", 2), 1), std::invalid_argument);
  EXPECT_NO_THROW(Simulation(with_belief("human1", "glue-bottle", 1), 1));
}

TEST(PerspectiveTaking, AHumanWhoSeesWhereItBelievesAnObjectLiesAndNotTheObjectNoLongerKnowsWhereItIs) {
  World world = beliefs_world("\n[[belief]]\nobject = \"glue-bottle\"\nlocation = \"bench\"\n");
  Simulation sim(world, 1);
  EXPECT_EQ(*sim.belief("human1", "glue-bottle"), (ObjectBelief{false, {}, "", "unknown"}));
}

TEST(PerspectiveTaking, AssessGivesWhatEachHumanKnowsAndWhetherItDiverges) {
  Simulation sim(beliefs_world("\n[[belief]]\nobject = \"glue-bottle\"\nlocation = \"shelf\"\n"), 1);
  const std::vector<Fact> facts = sim.assess();
  EXPECT_EQ(fact_value(facts, "human1", "knows", {"glue-bottle.at(shelf)"}), 1.0);
  EXPECT_EQ(fact_value(facts, "human1", "knows", {"glue-bottle.at(table)"}), 0.0);
  EXPECT_EQ(fact_value(facts, "human1", "knows", {"red-cube.at(bench)"}), 1.0);
  EXPECT_EQ(fact_value(facts, "human1", "diverges", {"glue-bottle"}), 1.0);
  EXPECT_EQ(fact_value(facts, "human1", "diverges", {"red-cube"}), 0.0);
  // After the human's H.at(L) facts, objects in world order, each with every location in file order.
  std::size_t first = 0;
  while (first < facts.size() && facts[first].property != "knows") ++first;
  ASSERT_GE(facts.size(), first + 10);
  EXPECT_EQ(facts[first - 1], (Fact{"human1", "at", {"bench"}, 0}));
  const std::vector<Fact> expected{
      {"human1", "knows", {"glue-bottle.at(table)"}, 0}, {"human1", "knows", {"glue-bottle.at(shelf)"}, 1},
      {"human1", "knows", {"glue-bottle.at(work)"}, 0},  {"human1", "knows", {"glue-bottle.at(bench)"}, 0},
      {"human1", "diverges", {"glue-bottle"}, 1},        {"human1", "knows", {"red-cube.at(table)"}, 0},
      {"human1", "knows", {"red-cube.at(shelf)"}, 0},    {"human1", "knows", {"red-cube.at(work)"}, 0},
      {"human1", "knows", {"red-cube.at(bench)"}, 1},    {"human1", "diverges", {"red-cube"}, 0}};
  EXPECT_EQ(std::vector<Fact>(facts.begin() + static_cast<std::ptrdiff_t>(first),
                              facts.begin() + static_cast<std::ptrdiff_t>(first + 10)),
            expected);
}

TEST(PerspectiveTaking, AWorldWithoutBeliefTablesGivesTheSameFactsAndEventsWithoutBeliefs) {
  Simulation omniscient(omniscient_world(), 1);
  Simulation perceiving(beliefs_world(), 1);
  EXPECT_FALSE(omniscient.perspective_taking());
  EXPECT_EQ(omniscient.belief("human1", "glue-bottle"), std::nullopt);
  EXPECT_TRUE(omniscient.divergences().empty());
  const std::vector<HumanEvent> carried = carry_glue_to_shelf(omniscient);
  EXPECT_TRUE(carried.empty()) << carried.front().what;
  carry_glue_to_shelf(perceiving);
  std::vector<Fact> without_beliefs;
  for (const Fact& fact : perceiving.assess()) {
    if (fact.property != "knows" && fact.property != "diverges") without_beliefs.push_back(fact);
  }
  EXPECT_EQ(omniscient.assess(), without_beliefs);
}

TEST(PerspectiveTaking, AnOmniscientHumanTakesTheObjectWhereItTrulyIs) {
  Simulation sim(omniscient_world(take_glue()), 1);
  std::vector<HumanEvent> events = carry_glue_to_shelf(sim);
  collect(events, run_until(sim, [&] { return sim.object_position("glue-bottle") == sim.human_position("human1"); }));
  EXPECT_EQ(happenings(events), (std::vector<Happening>{{"take", {"glue-bottle"}}, {"took", {"glue-bottle"}}}));
}

TEST(PerspectiveTaking, AHumanWhoDidNotSeeTheGlueMoveLooksForItOnTheTableAndIsBlocked) {
  Simulation sim(beliefs_world(take_glue()), 1);
  std::vector<HumanEvent> events = carry_glue_to_shelf(sim);
  EXPECT_EQ(happenings(events), (std::vector<Happening>{{"diverges", {"glue-bottle"}}}))
      << "the robot carried the glue out of the human's sight";
  EXPECT_EQ(value_of(sim, "glue-bottle"), "table");
  EXPECT_EQ(fact_value(sim.assess(), "human1", "knows", {"glue-bottle.at(table)"}), 1.0);
  EXPECT_EQ(fact_value(sim.assess(), "human1", "diverges", {"glue-bottle"}), 1.0);

  events = run_until(sim, [&] { return !sim.belief("human1", "glue-bottle")->known; });
  collect(events, sim.step(tick));
  EXPECT_EQ(happenings(events),
            (std::vector<Happening>{
                {"take", {"glue-bottle"}}, {"believes", {"glue-bottle", "unknown"}}, {"blocked", {"glue-bottle"}}}));
  // It walked towards the table until the table came in sight, 3 m before it.
  const Point stopped = sim.human_position("human1");
  EXPECT_NEAR(stopped.x, 1, 1e-9);
  EXPECT_NEAR(stopped.y, 3.5, 0.1 + 1e-9);
  EXPECT_TRUE(run_until(sim, [] { return false; }).empty()) << "the take was dropped";
  EXPECT_EQ(sim.human_position("human1"), stopped);
  EXPECT_EQ(fact_value(sim.assess(), "human1", "knows", {"glue-bottle.at(table)"}), 0.0)
      << "the old belief's fact turns false";
  EXPECT_EQ(fact_value(sim.assess(), "human1", "diverges", {"glue-bottle"}), 1.0);
}

TEST(PerspectiveTaking, AfterInformTheHumansTakeGoesToTheShelfAndTakesTheGlue) {
  Simulation sim(beliefs_world(take_glue("human1.knows(glue-bottle.at(shelf))")), 1);
  std::vector<HumanEvent> events = carry_glue_to_shelf(sim);
  EXPECT_EQ(happenings(events), (std::vector<Happening>{{"diverges", {"glue-bottle"}}}));
  const double told_at = sim.time();
  const ActionId tell = sim.inform("human1", "glue-bottle");
  EXPECT_EQ(sim.status(tell), ActionStatus::Running);
  events = run_while_running(sim, tell);
  ASSERT_EQ(sim.status(tell), ActionStatus::Done) << sim.failure(tell);
  EXPECT_NEAR(sim.time() - told_at, WorkDurations{}.inform, tick / 2);
  EXPECT_EQ(happenings(events),
            (std::vector<Happening>{{"believes", {"glue-bottle", "shelf"}}, {"agrees", {"glue-bottle"}}}));
  EXPECT_EQ(events.back().time, sim.time());

  events = run_until(sim, [&] { return sim.object_position("glue-bottle") == sim.human_position("human1"); });
  EXPECT_EQ(happenings(events),
            (std::vector<Happening>{
                {"take", {"glue-bottle"}}, {"took", {"glue-bottle"}}, {"believes", {"glue-bottle", "human1"}}}));
  EXPECT_EQ(*sim.belief("human1", "glue-bottle"),
            (ObjectBelief{true, sim.human_position("human1"), "human1", "human1"}));
  EXPECT_LE(distance(sim.human_position("human1"), sim.location_position("shelf")), AssessmentSettings{}.reach);
}

TEST(PerspectiveTaking, AHumanWhoSeesTheRobotPickTheGlueBelievesTheRobotHoldsIt) {
  World world = beliefs_world();
  world.humans[0].position = {1, 4.5};
  Simulation sim(world, 1);
  sim.pick("glue-bottle");
  EXPECT_EQ(happenings(sim.step(tick)), (std::vector<Happening>{{"believes", {"glue-bottle", "robot1"}}}));
  EXPECT_EQ(*sim.belief("human1", "glue-bottle"), (ObjectBelief{true, sim.robot_position(), "robot1", "robot1"}));
  EXPECT_TRUE(sim.divergences().empty());
}

TEST(PerspectiveTaking, AHumanWhoSeesTheAgentItBelievesHoldsAnObjectWithoutItNoLongerKnowsWhereItIs) {
  World world = beliefs_world();
  world.humans[0].position = {1, 4.5};
  Simulation sim(world, 1);
  sim.pick("glue-bottle");
  sim.step(tick);
  run_while_running(sim, sim.move_to(sim.location_position("shelf")));
  EXPECT_EQ(sim.status(sim.place("glue-bottle", std::nullopt)), ActionStatus::Done);
  std::vector<HumanEvent> events = sim.step(tick);
  EXPECT_EQ(happenings(events), (std::vector<Happening>{{"diverges", {"glue-bottle"}}}));
  EXPECT_EQ(value_of(sim, "glue-bottle"), "robot1") << "behind the wall, the robot put it down out of sight";
  events = run_while_running(sim, sim.move_to(sim.location_position("table")));
  EXPECT_EQ(value_of(sim, "glue-bottle"), "unknown") << "the robot came back in sight empty-handed";
  EXPECT_EQ(happenings(events), (std::vector<Happening>{{"believes", {"glue-bottle", "unknown"}}}));
}

TEST(PerspectiveTaking, AnObjectThatLeftWithAHumanIsBelievedWithItAndNoLongerPerceived) {
  Simulation sim(beliefs_world("\n[[human]]\nname = \"human2\"\nx = 2.5\ny = 1.5\n"
                               "\n[[script]]\ntime = 0.1\nhuman = \"human2\"\naction = \"take\"\narguments = "
                               "[\"red-cube\"]\n"
                               "\n[[script]]\ntime = 0.5\nhuman = \"human2\"\naction = \"leave\"\n"),
                 1);
  std::vector<HumanEvent> events;
  for (int i = 0; i < 10; ++i) collect(events, sim.step(tick));
  std::vector<std::pair<std::string, Happening>> who_did;
  for (const HumanEvent& event : events) who_did.push_back({event.human, {event.what, event.arguments}});
  EXPECT_EQ(who_did, (std::vector<std::pair<std::string, Happening>>{
                         {"human2", {"take", {"red-cube"}}},
                         {"human2", {"took", {"red-cube"}}},
                         {"human1", {"believes", {"red-cube", "human2"}}},
                         {"human2", {"believes", {"red-cube", "human2"}}},
                         {"human2", {"leave", {}}},
                         {"human2", {"left", {}}},
                     }));
  EXPECT_EQ(sim.belief("human1", "red-cube")->holder, "human2");
  EXPECT_FALSE(sim.can_see("human2", {2.5, 1})) << "who has left sees nothing";
  EXPECT_TRUE(sim.divergences().empty()) << "it is believed where it is, out of the workspace";
}

TEST(PerspectiveTaking, TheTakeOfAnObjectWhoseWhereaboutsTheHumanDoesNotKnowIsBlockedAtOnce) {
  Simulation sim(beliefs_world("\n[[belief]]\nobject = \"glue-bottle\"\nunknown = true\n"
                               "\n[[script]]\ntime = 0.5\naction = \"take\"\narguments = [\"glue-bottle\"]\n"),
                 1);
  std::vector<HumanEvent> events;
  for (int i = 0; i < 10; ++i) collect(events, sim.step(tick));
  EXPECT_EQ(happenings(events), (std::vector<Happening>{{"take", {"glue-bottle"}}, {"blocked", {"glue-bottle"}}}));
  EXPECT_EQ(sim.human_position("human1"), (Point{1, 1}));
}

TEST(PerspectiveTaking, PointFailsWhenTheHumanCannotSeeTheRobotAndSucceedsWhenItCan) {
  Simulation sim(beliefs_world(), 1);
  carry_glue_to_shelf(sim);
  const ActionId hidden = sim.point("human1", "glue-bottle");
  EXPECT_EQ(sim.status(hidden), ActionStatus::Running);
  run_while_running(sim, hidden);
  EXPECT_EQ(sim.status(hidden), ActionStatus::Failed);
  EXPECT_EQ(sim.failure(hidden), "human1 cannot see robot1");
  EXPECT_EQ(value_of(sim, "glue-bottle"), "table");

  const ActionId go = sim.move_to({2.5, 2.5});  // in the human's sight; the shelf is not
  run_while_running(sim, go);
  ASSERT_EQ(sim.status(go), ActionStatus::Done) << sim.failure(go);
  const double pointed_at = sim.time();
  const ActionId seen = sim.point("human1", "glue-bottle");
  const std::vector<HumanEvent> events = run_while_running(sim, seen);
  EXPECT_EQ(sim.status(seen), ActionStatus::Done) << sim.failure(seen);
  EXPECT_NEAR(sim.time() - pointed_at, WorkDurations{}.point, tick / 2);
  EXPECT_EQ(happenings(events),
            (std::vector<Happening>{{"believes", {"glue-bottle", "shelf"}}, {"agrees", {"glue-bottle"}}}));
}

TEST(PerspectiveTaking, InformAndPointNeitherMoveTheRobotNorCancelAMoveAndANewOneCancelsTheLast) {
  Simulation sim(beliefs_world(), 1);
  const ActionId go = sim.move_to({2.5, 2.5});
  const ActionId tell = sim.inform("human1", "red-cube");
  EXPECT_EQ(sim.status(go), ActionStatus::Running);
  const ActionId show = sim.point("human1", "red-cube");
  EXPECT_EQ(sim.status(tell), ActionStatus::Failed);
  EXPECT_EQ(sim.failure(tell), "cancelled");
  EXPECT_EQ(sim.status(go), ActionStatus::Running);
  sim.cancel(show);
  EXPECT_EQ(sim.status(show), ActionStatus::Failed);
  EXPECT_EQ(sim.failure(show), "cancelled");
  run_while_running(sim, go);
  EXPECT_EQ(sim.status(go), ActionStatus::Done) << sim.failure(go);

  Simulation still(beliefs_world(), 1, {}, WorkDurations{3, 3, 4, 0, 0});
  EXPECT_EQ(still.status(still.inform("human1", "glue-bottle")), ActionStatus::Done) << "a duration of 0: at once";
  EXPECT_EQ(still.status(still.point("human1", "glue-bottle")), ActionStatus::Failed);
  EXPECT_EQ(still.robot_position(), (Point{1.4, 6.5}));
  EXPECT_THROW(still.inform("human2", "glue-bottle"), std::out_of_range);
  EXPECT_THROW(still.point("human1", "blue-cube"), std::out_of_range);
  EXPECT_THROW(Simulation(beliefs_world(), 1, {}, WorkDurations{3, 3, 4, -1, 1}), std::invalid_argument);
}

TEST(PerspectiveTaking, InformFailsForAHumanWhoHasLeft) {
  Simulation sim(beliefs_world("\n[[script]]\ntime = 0.5\naction = \"leave\"\n"), 1);
  const ActionId tell = sim.inform("human1", "glue-bottle");
  std::vector<HumanEvent> events = run_while_running(sim, tell);
  EXPECT_EQ(sim.status(tell), ActionStatus::Failed);
  EXPECT_EQ(sim.failure(tell), "human1 has left");
  EXPECT_EQ(happenings(events), (std::vector<Happening>{{"leave", {}}, {"left", {}}}));
  const ActionId again = sim.inform("human1", "glue-bottle");
  EXPECT_EQ(sim.status(again), ActionStatus::Failed);
  EXPECT_EQ(sim.failure(again), "human1 has left");
  EXPECT_TRUE(sim.divergences().empty()) << "who has left has no say";
  EXPECT_EQ(fact_value(sim.assess(), "human1", "diverges", {"glue-bottle"}), 0.0) << "not seen: false";
  EXPECT_EQ(fact_value(sim.assess(), "human1", "knows", {"glue-bottle.at(table)"}), 0.0);
}

TEST(PerspectiveTaking, WithoutPerspectiveTakingInformAndPointCompleteButChangeNothing) {
  Simulation sim(omniscient_world(), 1);
  const ActionId tell = sim.inform("human1", "glue-bottle");
  std::vector<HumanEvent> events = run_while_running(sim, tell);
  EXPECT_EQ(sim.status(tell), ActionStatus::Done);
  const ActionId show = sim.point("human1", "glue-bottle");
  collect(events, run_while_running(sim, show));
  EXPECT_EQ(sim.status(show), ActionStatus::Done) << "no view range: the human at work sees the robot";
  EXPECT_TRUE(events.empty());
  EXPECT_EQ(sim.belief("human1", "glue-bottle"), std::nullopt);
}

TEST(PerspectiveTaking, SameInputsGiveTheSameBeliefEvents) {
  auto run = [] {
    Simulation sim(beliefs_world(take_glue()), 7);
    std::vector<HumanEvent> events = carry_glue_to_shelf(sim);
    collect(events, run_until(sim, [&] { return sim.time() > 40; }));
    return events;
  };
  const std::vector<HumanEvent> first = run();
  const std::vector<HumanEvent> second = run();
  ASSERT_EQ(first.size(), second.size());
  ASSERT_GE(first.size(), 4u);
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].time, second[i].time) << i;
    EXPECT_EQ(first[i].human, second[i].human) << i;
    EXPECT_EQ(first[i].what, second[i].what) << i;
    EXPECT_EQ(first[i].arguments, second[i].arguments) << i;
  }
}

}  // namespace
}  // namespace saphari::world
