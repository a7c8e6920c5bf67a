// The world that `hatp-plan --emit-world` writes (hatp/world_export.hpp) loads through the real world reader with
// the domain's names, as wm-run reads it: for a user's domain (the kitchen), the Airbus problems, and a
// competition problem without agents; and, with its human script uncommented, it loads too. Its text is tested
// in tests/unit/hatp/world_export_test.cpp.
#include "saphari/hatp/world_export.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "saphari/hatp/command.hpp"
#include "saphari/hatp/planner.hpp"
#include "saphari/htn/hddl.hpp"
#include "saphari/plan/reader.hpp"
#include "saphari/wm/domain_actions.hpp"
#include "saphari/wm/executive.hpp"
#include "saphari/world/world.hpp"
#include "test_paths.hpp"

namespace saphari::wm {
namespace {

struct Emitted {
  std::shared_ptr<htn::Domain> domain;
  std::shared_ptr<htn::Problem> problem;
  std::string text;
};

enum class Script { Planned, None };

// The world of the problem: with the script of `plan_file` (a golden plan); or, without one, of the plan the
// planner finds (Script::Planned) or of none (Script::None).
Emitted emit(const std::string& domain_path, const std::string& problem_path, const std::string& plan_file = "",
             Script script = Script::Planned) {
  Emitted emitted;
  emitted.domain = std::make_shared<htn::Domain>(htn::read_domain_file(domain_path));
  emitted.problem = std::make_shared<htn::Problem>(htn::read_problem_file(problem_path, *emitted.domain));
  std::optional<plan::Plan> plan;
  if (!plan_file.empty()) {
    plan = plan::read_plan_file(plan_file);
  } else if (script == Script::Planned) {
    hatp::PlanningResult result = hatp::plan(*emitted.domain, *emitted.problem, {});
    EXPECT_EQ(result.status, hatp::PlanningStatus::Solved) << problem_path;
    plan = std::move(result.plan);
  }
  std::ostringstream out;
  hatp::write_world(out, *emitted.domain, *emitted.problem, plan ? &*plan : nullptr);
  emitted.text = out.str();
  return emitted;
}

world::World load(const Emitted& emitted, const std::string& text) {
  const world::DomainNames names = domain_names(emitted.domain, emitted.problem);
  world::World world = world::read_world(text, "emitted.world.toml", &names);
  // The executive's model of the domain's actions takes the world as it is.
  DomainActions actions(emitted.domain, emitted.problem, world);
  (void)actions;
  return world;
}

// The text with every commented [[script]] entry uncommented: the block from `# [[script]]` to the first line
// that is no commented key.
std::string uncomment_script(const std::string& text) {
  std::istringstream in(text);
  std::string result;
  bool in_entry = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "# [[script]]") {
      in_entry = true;
    } else if (in_entry && !(line.starts_with("# ") && line.find(" = ") != std::string::npos)) {
      in_entry = false;
    }
    result += (in_entry ? line.substr(2) : line) + "\n";
  }
  return result;
}

std::vector<std::string> location_names(const world::World& world) {
  std::vector<std::string> names;
  for (const world::Location& l : world.locations) names.push_back(l.name);
  return names;
}

TEST(EmittedWorld, LoadsForTheKitchenWithEveryLocationObjectAgentAndHumanOfTheProblem) {
  const Emitted kitchen =
      emit(test::source_path("tests/data/kitchen/domain.hddl"), test::source_path("tests/data/kitchen/p1.hddl"));
  const world::World world = load(kitchen, kitchen.text);
  EXPECT_EQ(location_names(world), (std::vector<std::string>{"shelf", "counter", "drawer"}));
  ASSERT_EQ(world.objects.size(), 2u);
  EXPECT_EQ(world.objects[0].name, "cup1");
  EXPECT_EQ(world.objects[0].location, "shelf");
  EXPECT_EQ(world.objects[1].name, "teabag");
  EXPECT_EQ(world.objects[1].location, "drawer");
  EXPECT_EQ(world.robot.name, "robot1");
  EXPECT_EQ(world.robot.start, world.find_location("shelf")->position);
  EXPECT_DOUBLE_EQ(world.robot.speed, 0.5);
  EXPECT_DOUBLE_EQ(world.robot.radius, 0.25);
  ASSERT_EQ(world.humans.size(), 1u);
  EXPECT_EQ(world.humans[0].name, "human1");
  EXPECT_EQ(world.humans[0].position, world.find_location("counter")->position);
  EXPECT_TRUE(world.script.empty());  // commented: the user uncomments what the human does
}

TEST(EmittedWorld, LoadsForTheKitchenWithItsHumanScriptUncommentedAsDomainActions) {
  const Emitted kitchen =
      emit(test::source_path("tests/data/kitchen/domain.hddl"), test::source_path("tests/data/kitchen/p1.hddl"));
  const world::World world = load(kitchen, uncomment_script(kitchen.text));
  ASSERT_EQ(world.script.size(), 2u);
  EXPECT_EQ(world.script[0].action, world::HumanAction::Domain);
  EXPECT_EQ(world.script[0].domain_action, "handover");
  EXPECT_EQ(world.script[0].arguments, (std::vector<std::string>{"robot1", "cup1", "human1"}));
  EXPECT_EQ(world.script[1].domain_action, "pour");
  EXPECT_EQ(world.script[1].human, "human1");
  EXPECT_EQ(world.script[1].when, (std::vector<std::string>{"teabag.at(counter)"}));
}

TEST(EmittedWorld, LoadsForAirbusP1WithTheSlotsAsThingsAtTheirWorkPlaces) {
  const Emitted airbus =
      emit(test::source_path("domains/airbus/domain.hddl"), test::source_path("problems/airbus/p1.hddl"));
  const world::World world = load(airbus, uncomment_script(airbus.text));
  EXPECT_EQ(location_names(world), (std::vector<std::string>{"table", "work1"}));
  ASSERT_NE(world.find_object("slot1"), nullptr);
  EXPECT_EQ(world.find_object("slot1")->location, "work1");
  ASSERT_NE(world.find_object("glue-bottle"), nullptr);
  EXPECT_EQ(world.find_object("glue-bottle")->location, "table");
  EXPECT_EQ(world.robot.name, "robot1");
  ASSERT_EQ(world.humans.size(), 1u);
  EXPECT_TRUE(world.script.empty());  // the first plan gives the human nothing to do
}

TEST(EmittedWorld, LoadsForAirbusP3WithTheHumansStepsOfTheOptimalPlanUncommented) {
  const Emitted airbus =
      emit(test::source_path("domains/airbus/domain.hddl"), test::source_path("problems/airbus/p3.hddl"),
           test::source_path("tests/golden/plans/airbus-p3-optimal.plan"));
  EXPECT_TRUE(load(airbus, airbus.text).script.empty());
  const world::World world = load(airbus, uncomment_script(airbus.text));
  EXPECT_EQ(location_names(world), (std::vector<std::string>{"table", "work1", "work2", "work3", "shelf"}));
  EXPECT_EQ(world.objects.size(), 7u);  // 3 slots, the glue bottle, 3 brackets
  ASSERT_EQ(world.script.size(), 9u);   // human1's stream
  for (const world::ScriptEntry& entry : world.script) {
    EXPECT_EQ(entry.human, "human1");
    EXPECT_EQ(entry.action, world::HumanAction::Domain) << entry.domain_action;
  }
}

TEST(EmittedWorld, LoadsForACompetitionProblemWithoutAgentsWithAPlaceholderRobot) {
  const std::string domain = test::benchmark_path("hddl/Transport/domain.hddl");
  if (domain.empty()) GTEST_SKIP() << "../shared/benchmarks is absent: this test needs the IPC benchmark data";
  const Emitted transport = emit(domain, test::benchmark_path("hddl/Transport/pfile01.hddl"));
  const world::World world = load(transport, uncomment_script(transport.text));
  EXPECT_EQ(location_names(world), (std::vector<std::string>{"city_loc_0", "city_loc_1", "city_loc_2"}));
  ASSERT_EQ(world.objects.size(), 3u);  // two packages and the truck; the capacities are left out
  EXPECT_EQ(world.find_object("truck_0")->location, "city_loc_2");
  EXPECT_EQ(world.robot.name, "robot");
  EXPECT_TRUE(world.humans.empty());
  EXPECT_TRUE(world.script.empty());
}

TEST(EmittedWorld, LoadsWithoutAPlanToo) {
  // Reachability proves the island unsolvable: hatp-plan --emit-world writes its world without a script.
  const Emitted island = emit(test::source_path("domains/transport-mini/domain.hddl"),
                              test::source_path("tests/data/hatp/island.hddl"), "", Script::None);
  const world::World world = load(island, uncomment_script(island.text));
  EXPECT_EQ(location_names(world), (std::vector<std::string>{"depot", "market", "harbour"}));
  EXPECT_EQ(world.objects.size(), 2u);
  EXPECT_TRUE(world.script.empty());
}

// wm-run's whole way with what hatp-plan writes, nothing edited but the script uncommented: the plan, the LTM
// and the world of the kitchen, loaded as wm-run loads them (the world's things checked against the problem too).
class EmittedScenario : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_ =
        std::filesystem::temp_directory_path() / ("saphari-emitted-world-" + std::to_string(::getpid()) + "-" +
                                                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(scratch_);
  }
  void TearDown() override { std::filesystem::remove_all(scratch_); }

  // hatp-plan on the kitchen, writing `name`: the plan, or with `emit` set the LTM or the world.
  std::string hatp(const std::string& name, bool hatp::CommandOptions::*emit = nullptr) {
    hatp::CommandOptions options;
    options.domain_path = test::source_path("tests/data/kitchen/domain.hddl");
    options.problem_path = test::source_path("tests/data/kitchen/p1.hddl");
    options.output_path = (scratch_ / name).string();
    if (emit != nullptr) options.*emit = true;
    std::ostringstream err;
    EXPECT_EQ(hatp::run_command(options, err), core::ExitCode::Success) << err.str();
    return options.output_path;
  }

  std::filesystem::path scratch_;
};

TEST_F(EmittedScenario, TheKitchenRunsToTheGoalWithTheEmittedWorldItsScriptUncommented) {
  const std::string world_path = hatp("kitchen.world.toml", &hatp::CommandOptions::emit_world);
  std::stringstream text;
  text << std::ifstream(world_path).rdbuf();
  std::ofstream(world_path) << uncomment_script(text.str());
  ScenarioFiles files{{hatp("kitchen.pl", &hatp::CommandOptions::emit_ltm)},
                      {hatp("p1.plan")},
                      world_path,
                      {},
                      test::source_path("tests/data/kitchen/domain.hddl"),
                      test::source_path("tests/data/kitchen/p1.hddl")};
  const Scenario scenario = load_scenario(files);
  const TrialResult result = run_trial(scenario, Parameters{}, {0, 1}, nullptr);
  EXPECT_EQ(result.outcome, "achieved");
}

}  // namespace
}  // namespace saphari::wm
