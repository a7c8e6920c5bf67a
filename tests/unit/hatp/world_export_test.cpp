// The world file that `hatp-plan DOMAIN PROBLEM --emit-world` writes for wm-run, as text. That it loads through
// the world reader is tested where lib/world can be linked: tests/unit/wm/world_export_test.cpp.
//
// tests/data/kitchen/p1.emitted.world.toml is the golden world of the kitchen. After a deliberate change of the
// output (or of tests/data/kitchen), regenerate it from the repository root with the hatp-plan of any build:
//
//   hatp-plan tests/data/kitchen/domain.hddl tests/data/kitchen/p1.hddl --emit-world -o OUT
//
// with OUT = tests/data/kitchen/p1.emitted.world.toml, and read its diff before committing it.
#include "saphari/hatp/world_export.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "saphari/core/file_header.hpp"
#include "saphari/hatp/command.hpp"
#include "saphari/hatp/planner.hpp"
#include "saphari/htn/hddl.hpp"
#include "saphari/plan/reader.hpp"
#include "scratch_test.hpp"
#include "test_paths.hpp"
#include "text_assertions.hpp"

namespace saphari::hatp {
namespace {

namespace fs = std::filesystem;

using test::contains;
using test::lacks;
std::string read_file(const fs::path& path) { return test::file_text(path); }

struct Instance {
  htn::Domain domain;
  htn::Problem problem;
};

Instance read_files(const std::string& domain, const std::string& problem) {
  Instance instance{htn::read_domain_file(test::source_path(domain)), {}};
  instance.problem = htn::read_problem_file(test::source_path(problem), instance.domain);
  return instance;
}

Instance read_texts(const std::string& domain, const std::string& problem) {
  Instance instance{htn::read_domain(domain, "domain.hddl"), {}};
  instance.problem = htn::read_problem(problem, "problem.hddl", instance.domain);
  return instance;
}

std::string world_of(const Instance& instance, const plan::Plan* plan, const WorldOptions& options = {}) {
  std::ostringstream out;
  write_world(out, instance.domain, instance.problem, plan, options);
  return out.str();
}

std::vector<std::string> names(const Instance& instance, const std::vector<htn::ObjectId>& objects) {
  std::vector<std::string> result;
  for (htn::ObjectId o : objects) result.push_back(instance.problem.objects[o].name);
  return result;
}

std::string name(const Instance& instance, htn::ObjectId o) {
  return o == htn::none ? "(none)" : instance.problem.objects[o].name;
}

// The robot is not the first agent, a human starts nowhere, one object is held by an agent at a location and one
// by the agent that is nowhere, and one thing is neither at a location nor held.
const char* const workshop_domain = R"(
(define (domain workshop)
  (:requirements :hierarchy :typing)
  (:types person robot - agent
          arm - robot
          tool ticket - thing
          room)
  (:predicates (at ?x - object ?r - room) (holding ?a - agent ?t - thing) (done))
  (:action finish :parameters (?a - agent) :precondition () :effect (done)))
)";
const char* const workshop_problem = R"(
(define (problem workshop-1)
  (:domain workshop)
  (:objects alice bob - person arm1 - arm hammer - tool ticket1 note - ticket hall lab - room)
  (:init (at alice hall) (holding alice hammer) (at arm1 lab) (holding bob ticket1))
  (:goal (done)))
)";

TEST(WorldThings, TakesTheKitchensLocationsFromAtItsAgentsFromTheAgentTypeAndItsObjectsFromWhereInitPutsThem) {
  const Instance kitchen = read_files("tests/data/kitchen/domain.hddl", "tests/data/kitchen/p1.hddl");
  const WorldThings things = world_things(kitchen.domain, kitchen.problem);
  EXPECT_EQ(names(kitchen, things.locations), (std::vector<std::string>{"shelf", "counter", "drawer"}));
  ASSERT_EQ(things.agents.size(), 2u);
  EXPECT_EQ(name(kitchen, things.agents[0].object), "robot1");
  EXPECT_EQ(name(kitchen, things.agents[0].location), "shelf");
  EXPECT_EQ(name(kitchen, things.agents[1].object), "human1");
  EXPECT_EQ(name(kitchen, things.agents[1].location), "counter");
  ASSERT_EQ(things.objects.size(), 2u);
  EXPECT_EQ(name(kitchen, things.objects[0].object), "cup1");
  EXPECT_EQ(name(kitchen, things.objects[0].location), "shelf");
  EXPECT_EQ(name(kitchen, things.objects[1].object), "teabag");
  EXPECT_EQ(name(kitchen, things.objects[1].location), "drawer");
  EXPECT_TRUE(things.left_out.empty());
}

TEST(WorldThings, TheRobotIsTheAgentOfATypeDescendingFromRobotAndTheOtherAgentsAreTheHumans) {
  const Instance workshop = read_texts(workshop_domain, workshop_problem);
  const WorldThings things = world_things(workshop.domain, workshop.problem);
  ASSERT_EQ(things.agents.size(), 3u);
  EXPECT_EQ(name(workshop, things.agents[0].object), "arm1");
  EXPECT_EQ(name(workshop, things.agents[1].object), "alice");
  EXPECT_EQ(name(workshop, things.agents[2].object), "bob");
  EXPECT_EQ(things.agents[2].location, htn::none);
}

TEST(WorldThings, KeepsWhatAnAgentHoldsAtTheStartAtTheHoldersPlaceAndLeavesOutWhatIsNeitherAtALocationNorHeld) {
  const Instance workshop = read_texts(workshop_domain, workshop_problem);
  const WorldThings things = world_things(workshop.domain, workshop.problem);
  EXPECT_EQ(names(workshop, things.locations), (std::vector<std::string>{"hall", "lab"}));
  ASSERT_EQ(things.objects.size(), 2u);
  EXPECT_EQ(name(workshop, things.objects[0].object), "hammer");
  EXPECT_EQ(name(workshop, things.objects[0].holder), "alice");
  EXPECT_EQ(name(workshop, things.objects[0].location), "hall");
  EXPECT_EQ(name(workshop, things.objects[1].object), "ticket1");
  EXPECT_EQ(name(workshop, things.objects[1].holder), "bob");
  EXPECT_EQ(things.objects[1].location, htn::none);
  EXPECT_EQ(names(workshop, things.left_out), (std::vector<std::string>{"note"}));
}

TEST(WorldThings, WithAnUntypedAtTakesTheLocationsFromWhatInitPutsThingsAt) {
  const Instance untyped = read_texts(
      "(define (domain flat) (:requirements :hierarchy) (:predicates (at ?x ?l) (open ?l)))",
      "(define (problem flat-1) (:domain flat) (:objects a b here there) (:init (at b there) (open here) (at a "
      "here)) (:goal (open here)))");
  const WorldThings things = world_things(untyped.domain, untyped.problem);
  EXPECT_EQ(names(untyped, things.locations), (std::vector<std::string>{"here", "there"}));
  ASSERT_EQ(things.objects.size(), 2u);
  EXPECT_EQ(name(untyped, things.objects[0].object), "a");
  EXPECT_EQ(name(untyped, things.objects[1].object), "b");
}

TEST(WorldExport, OpensWithTheHeaderLineAndHowToRunIt) {
  const Instance kitchen = read_files("tests/data/kitchen/domain.hddl", "tests/data/kitchen/p1.hddl");
  const std::string world = world_of(kitchen, nullptr, {.seed = 7, .no_plan = ""});
  const std::string first = world.substr(0, world.find('\n'));
  const core::FileHeader header =
      core::parse_header_line(first, world_format, world_format_version, {"w.toml", 1, 1}, "#");
  EXPECT_EQ(header.format, "saphari-world");
  EXPECT_EQ(header.format_version, 1);
  EXPECT_EQ(header.tool, "hatp-plan");
  EXPECT_EQ(header.seed, 7u);
  EXPECT_TRUE(contains(world, "# The world of problem kitchen-p1 (p1.hddl) of domain kitchen (domain.hddl)"));
  EXPECT_TRUE(contains(world,
                       "\n#   wm-run --ltm L.pl --domain DOMAIN --problem PROBLEM --plan P.plan --world "
                       "THIS.toml\n"));
}

TEST(WorldExport, LaysTheLocationsOnAGridTwoMetresApartInTheProblemsOrderWithAMargin) {
  // airbus p3: the constant table, then work1, work2, work3 and shelf: 3 columns, 2 rows.
  const Instance airbus = read_files("domains/airbus/domain.hddl", "problems/airbus/p3.hddl");
  const std::string world = world_of(airbus, nullptr);
  EXPECT_TRUE(contains(world, "[map]\nwidth = 6.0\nheight = 4.0\n"));
  EXPECT_TRUE(contains(world, "[[location]]\nname = \"table\"\nx = 1.0\ny = 1.0\n"));
  EXPECT_TRUE(contains(world, "[[location]]\nname = \"work2\"\nx = 5.0\ny = 1.0\n"));
  EXPECT_TRUE(contains(world, "[[location]]\nname = \"work3\"\nx = 1.0\ny = 3.0\n"));
  EXPECT_TRUE(contains(world, "[[location]]\nname = \"shelf\"\nx = 3.0\ny = 3.0\n"));
  // The slots, which :init puts at their work places, are things of the world too.
  EXPECT_TRUE(contains(world, "[[object]]\nname = \"slot3\"\n"));
  EXPECT_TRUE(contains(world,
                       "[[object]]\nname = \"bracket3\"\ncolour = \"grey\"  # a placeholder: the problem "
                       "gives no colour\nlocation = \"shelf\"\n"));
  EXPECT_TRUE(contains(world,
                       "[robot]\nname = \"robot1\"\nspeed = 0.5  # m/s, a default to edit\nradius = 0.25  # "
                       "m, a default to edit\nx = 1.0\ny = 1.0\n"));
  EXPECT_TRUE(contains(world,
                       "[[human]]\nname = \"human1\"\nx = 3.0\ny = 1.0\nspeed = 1.0  # m/s, a default to "
                       "edit\n"));
}

TEST(WorldExport, GivesAnAgentThatInitPutsNowhereACellOfItsOwnAndSaysWhatStartsHeld) {
  const Instance workshop = read_texts(workshop_domain, workshop_problem);
  const std::string world = world_of(workshop, nullptr);
  // hall, lab and bob: 2 columns, 2 rows.
  EXPECT_TRUE(contains(world, "[map]\nwidth = 4.0\nheight = 4.0\n"));
  EXPECT_TRUE(contains(world,
                       "# The problem's :init puts bob at no location: a cell of its own.\n[[human]]\nname = "
                       "\"bob\"\nx = 1.0\ny = 3.0\n"));
  EXPECT_TRUE(contains(world,
                       "# alice holds hammer at the start (hammer.alice): a world file cannot say that an "
                       "object starts held, so the world\n# starts it lying at alice's place.\n[[object]]\n"
                       "name = \"hammer\"\n"));
  EXPECT_TRUE(contains(world,
                       "name = \"ticket1\"\ncolour = \"grey\"  # a placeholder: the problem gives no "
                       "colour\nx = 1.0\ny = 3.0\n"));
  EXPECT_TRUE(contains(world,
                       "# Not in the world, as the problem's :init puts them at no location and no agent "
                       "holds them"));
  EXPECT_TRUE(contains(world, "numbers): note. They stay facts of the problem"));
  EXPECT_TRUE(contains(world, "[robot]\nname = \"arm1\"\n"));
}

TEST(WorldExport, GivesADomainWithoutAgentsAPlaceholderRobotNamedApartFromTheProblemsObjects) {
  const Instance boxes = read_texts(
      "(define (domain boxes) (:requirements :hierarchy :typing) (:types box place)"
      " (:predicates (at ?b - box ?p - place)))",
      "(define (problem boxes-1) (:domain boxes) (:objects robot - box p1 p2 - place) (:init (at robot p2)) (:goal (at "
      "robot p1)))");
  const std::string world = world_of(boxes, nullptr);
  EXPECT_TRUE(contains(world, "# The domain has no agents: a placeholder robot, since a world needs one."));
  EXPECT_TRUE(contains(world, "rename the robot after one.\n[robot]\nname = \"robot-2\"\n"));
  EXPECT_TRUE(contains(world, "[[object]]\nname = \"robot\"\n"));
  EXPECT_TRUE(contains(world, "# The problem has no humans: no [[script]]; no plan was found either.\n"));
  EXPECT_TRUE(lacks(world, "[[human]]"));
}

TEST(WorldExport, WritesEachHumanStepOfThePlanAsACommentedScriptEntryWaitingForWhatItsLinksSupply) {
  const Instance kitchen = read_files("tests/data/kitchen/domain.hddl", "tests/data/kitchen/p1.hddl");
  const PlanningResult result = plan(kitchen.domain, kitchen.problem, {});
  ASSERT_EQ(result.status, PlanningStatus::Solved);
  const std::string world = world_of(kitchen, &*result.plan);
  EXPECT_TRUE(contains(world,
                       "#\n# Step 2, handover robot1 cup1 human1: a joint action with robot1.\n# [[script]]\n"
                       "# time = 0.0\n# human = \"human1\"\n# action = \"handover\"\n# arguments = "
                       "[\"robot1\", \"cup1\", \"human1\"]\n"));
  // place adds (free robot1) and (at teabag counter); pour needs the latter.
  EXPECT_TRUE(contains(world,
                       "# Step 8, pour human1 cup1 teabag counter: after step 7 of robot1 (place robot1 teabag "
                       "counter).\n# [[script]]\n# time = 0.0\n# human = \"human1\"\n# action = \"pour\"\n"
                       "# arguments = [\"human1\", \"cup1\", \"teabag\", \"counter\"]\n"
                       "# when = [\"teabag.at(counter)\"]\n"));
  EXPECT_TRUE(contains(world, "# human1: 2 steps. None is a move.\n"));
  EXPECT_TRUE(lacks(world, "\n[[script]]"));
}

TEST(WorldExport, NamesTheHumansMovesWhichWmRunObservesWithTheirNextStep) {
  const Instance airbus = read_files("domains/airbus/domain.hddl", "problems/airbus/p3.hddl");
  const plan::Plan optimal = plan::read_plan_file(test::source_path("tests/golden/plans/airbus-p3-optimal.plan"));
  const std::string world = world_of(airbus, &optimal);
  EXPECT_TRUE(contains(world,
                       "# human1: 9 steps. Its moves (steps 4, 6, 11, 13): wm-run observes a human's move with "
                       "its next step"));
  EXPECT_TRUE(contains(world, "#\n# Step 4, move human1 work1 table.\n# [[script]]\n"));
  EXPECT_TRUE(contains(world,
                       "# action = \"attach\"\n# arguments = [\"human1\", \"bracket1\", \"slot1\", "
                       "\"work1\"]\n# when = [\"glued(slot1)\"]\n"));
}

TEST(WorldExport, SaysThatAHumanHasNoStepWhenThePlanGivesItNone) {
  const Instance airbus = read_files("domains/airbus/domain.hddl", "problems/airbus/p1.hddl");
  const PlanningResult result = plan(airbus.domain, airbus.problem, {});
  ASSERT_EQ(result.status, PlanningStatus::Solved);
  EXPECT_TRUE(contains(world_of(airbus, &*result.plan), "#\n# human1 has no step in the plan.\n"));
}

TEST(WorldExport, WithoutAPlanWritesTheWorldAndSaysWhyThereIsNoScript) {
  const Instance kitchen = read_files("tests/data/kitchen/domain.hddl", "tests/data/kitchen/p1.hddl");
  const std::string world = world_of(kitchen, nullptr, {.seed = 0, .no_plan = "stopped by the node limit"});
  EXPECT_TRUE(contains(world,
                       "\n# No human script: no plan was found (stopped by the node limit). Plan the problem "
                       "with hatp-plan"));
  EXPECT_TRUE(contains(world, "[[human]]\nname = \"human1\"\n"));
  EXPECT_TRUE(lacks(world, "[[script]]\n# time"));
}

class WorldFiles : public test::ScratchTest {
 protected:
  static CommandOptions emit(const std::string& domain, const std::string& problem, const std::string& output) {
    CommandOptions options;
    options.domain_path = test::source_path(domain);
    options.problem_path = test::source_path(problem);
    options.output_path = output;
    options.emit_world = true;
    return options;
  }
};

TEST_F(WorldFiles, WritesTheGoldenWorldOfTheKitchen) {
  std::ostringstream err;
  EXPECT_EQ(run_command(emit("tests/data/kitchen/domain.hddl", "tests/data/kitchen/p1.hddl", scratch("k.toml")), err),
            core::ExitCode::Success);
  EXPECT_EQ(err.str(), "");
  EXPECT_EQ(read_file(scratch("k.toml")), read_file(test::source_path("tests/data/kitchen/p1.emitted.world.toml")))
      << "if the change is meant, regenerate tests/data/kitchen/p1.emitted.world.toml (see the top of this file)";
}

TEST_F(WorldFiles, GivesTheSameBytesTwice) {
  for (const char* name : {"first.toml", "second.toml"}) {
    std::ostringstream err;
    ASSERT_EQ(run_command(emit("domains/airbus/domain.hddl", "problems/airbus/p2.hddl", scratch(name)), err),
              core::ExitCode::Success);
  }
  const std::string first = read_file(scratch("first.toml"));
  EXPECT_TRUE(contains(first, "[[location]]"));
  EXPECT_EQ(first, read_file(scratch("second.toml")));
}

TEST_F(WorldFiles, StillWritesTheWorldWhenNoPlanExistsAndExitsAsPlanningWould) {
  // Reachability proves this problem unsolvable: planning it exits 10.
  std::ostringstream err;
  EXPECT_EQ(
      run_command(emit("domains/transport-mini/domain.hddl", "tests/data/hatp/island.hddl", scratch("t.toml")), err),
      core::ExitCode::NoResult);
  EXPECT_TRUE(contains(err.str(), "island.hddl: no plan: reachability analysis proves"));
  const std::string world = read_file(scratch("t.toml"));
  EXPECT_TRUE(contains(world, "[[location]]\nname = \"harbour\"\n"));
  EXPECT_TRUE(contains(world, "[[object]]\nname = \"parcel1\"\n"));
  EXPECT_TRUE(contains(world, "numbers): cap0, cap1, cap2, cap3. They stay facts of the problem"));
  EXPECT_TRUE(contains(world, "# The problem has no humans: no [[script]]; no plan was found (reachability "));
}

TEST_F(WorldFiles, StillWritesTheWorldWhenALimitStopsTheSearchAndExitsWith20) {
  CommandOptions options = emit("tests/data/kitchen/domain.hddl", "tests/data/kitchen/p1.hddl", scratch("k.toml"));
  options.planner.max_nodes = 1;
  std::ostringstream err;
  EXPECT_EQ(run_command(options, err), core::ExitCode::LimitReached);
  EXPECT_TRUE(contains(read_file(scratch("k.toml")),
                       "# No human script: no plan was found (stopped by the node "
                       "limit)."));
}

TEST_F(WorldFiles, ExitsWith31WhenTheOutputCannotBeWritten) {
  std::ostringstream err;
  EXPECT_EQ(
      run_command(emit("tests/data/kitchen/domain.hddl", "tests/data/kitchen/p1.hddl", scratch("no/such/dir/w.toml")),
                  err),
      core::ExitCode::BadUsage);
  EXPECT_TRUE(contains(err.str(), "hatp-plan: error: cannot write"));
}

TEST_F(WorldFiles, RefusesToEmitTheWorldWithTheLtmOrWhileValidating) {
  CommandOptions options = emit("tests/data/kitchen/domain.hddl", "tests/data/kitchen/p1.hddl", scratch("w.toml"));
  options.emit_ltm = true;
  std::ostringstream err;
  EXPECT_THROW(run_command(options, err), std::invalid_argument);
  options.emit_ltm = false;
  options.validate_path = scratch("p1.plan");
  EXPECT_THROW(run_command(options, err), std::invalid_argument);
}

}  // namespace
}  // namespace saphari::hatp
