// A user's own domain run by the executive (issue 21): tests/data/kitchen, a domain none of the shipped ones,
// planned by hatp-plan, its LTM written by --emit-ltm and run unedited, the robot's open and the human's pour
// done as domain actions.
#include "saphari/wm/domain_actions.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "recorder.hpp"
#include "saphari/hatp/command.hpp"
#include "saphari/htn/hddl.hpp"
#include "saphari/wm/executive.hpp"
#include "saphari/world/simulation.hpp"
#include "scratch_test.hpp"
#include "test_paths.hpp"

namespace saphari::wm {
namespace {

namespace fs = std::filesystem;

const std::string kitchen = "tests/data/kitchen/";

struct Kitchen {
  std::shared_ptr<const htn::Domain> domain;
  std::shared_ptr<const htn::Problem> problem;
  world::World world;
};

Kitchen read_kitchen() {
  Kitchen k;
  auto domain = std::make_shared<htn::Domain>(htn::read_domain_file(test::source_path(kitchen + "domain.hddl")));
  k.problem = std::make_shared<htn::Problem>(htn::read_problem_file(test::source_path(kitchen + "p1.hddl"), *domain));
  k.domain = domain;
  const world::DomainNames names = domain_names(k.domain, k.problem);
  k.world = world::read_world_file(test::source_path(kitchen + "p1.world.toml"), &names);
  return k;
}

TEST(DomainActions, ResolvesTheActorThePlaceAndTheDuration) {
  const Kitchen k = read_kitchen();
  const DomainActions actions(k.domain, k.problem, k.world);
  const world::DomainAction pour = actions.resolve("pour", {"human1", "cup1", "teabag", "counter"});
  EXPECT_EQ(pour.actor, "human1");
  EXPECT_EQ(pour.place, "counter");
  EXPECT_TRUE(pour.onto) << "its precondition puts the human at the counter";
  EXPECT_EQ(pour.duration, 3);
  EXPECT_FALSE(pour.motion) << "no script motion does a pour";
  const world::DomainAction take = actions.resolve("take", {"human1", "cup1", "counter"});
  EXPECT_EQ(take.motion, world::HumanAction::Take);
  EXPECT_EQ(take.motion_arguments, std::vector<std::string>{"cup1"});
  const world::DomainAction handover = actions.resolve("handover", {"robot1", "cup1", "human1"});
  EXPECT_EQ(handover.actors, (std::vector<std::string>{"robot1", "human1"}));
  EXPECT_EQ(handover.motion, world::HumanAction::Receive) << "the human receives from the robot";
}

TEST(DomainActions, RefusesWhatIsNoGroundActionOfTheDomainSayingWhy) {
  const Kitchen k = read_kitchen();
  std::optional<std::size_t> argument;
  EXPECT_EQ(check_domain_action(*k.domain, *k.problem, "pur", {"human1"}, argument),
            "no action 'pur' in domain kitchen (did you mean 'pour'?)");
  EXPECT_EQ(check_domain_action(*k.domain, *k.problem, "pour", {"human1", "cup1"}, argument),
            "pour takes 4 arguments (?h - human ?c - cup ?t - item ?l - location), not 2");
  EXPECT_EQ(check_domain_action(*k.domain, *k.problem, "pour", {"human1", "cup9", "teabag", "counter"}, argument),
            "'cup9' (argument 2 of pour) is no object of problem kitchen-p1 (did you mean 'cup1'?)");
  EXPECT_EQ(argument, 1u);
  EXPECT_EQ(check_domain_action(*k.domain, *k.problem, "pour", {"robot1", "cup1", "teabag", "counter"}, argument),
            "'robot1' (argument 1 of pour) is no human");
}

TEST(DomainActions, ThePreconditionIsCheckedAndTheEffectsBecomeFactsOfTheWorld) {
  const Kitchen k = read_kitchen();
  auto actions = std::make_shared<DomainActions>(k.domain, k.problem, k.world);
  world::Simulation sim(k.world, 1, {}, {}, 20000, actions);
  auto fact = [&](const std::string& subject, const std::string& property, std::vector<std::string> arguments) {
    return world::FactTable(sim.assess()).value(subject, property, arguments);
  };
  EXPECT_EQ(fact("", "closed", {"drawer"}), 1) << "the problem's initial atoms that are not geometry";
  EXPECT_EQ(fact("", "free", {"robot1"}), 1);
  // The robot is at the shelf, not at the drawer: open is refused at once, saying which literal fails.
  const world::ActionId refused = sim.perform("open", {"robot1", "drawer"});
  EXPECT_EQ(sim.status(refused), world::ActionStatus::Failed);
  EXPECT_EQ(sim.failure(refused), "drawer is out of reach");
  const world::ActionId go = sim.move_to(sim.location_position("drawer"));
  while (sim.status(go) == world::ActionStatus::Running) sim.step(0.01);
  const world::ActionId open = sim.perform("open", {"robot1", "drawer"});
  EXPECT_EQ(sim.status(open), world::ActionStatus::Running) << "for its :duration, 2 s";
  for (int i = 0; i < 199; ++i) sim.step(0.01);
  EXPECT_EQ(sim.status(open), world::ActionStatus::Running);
  sim.step(0.01);
  EXPECT_EQ(sim.status(open), world::ActionStatus::Done);
  EXPECT_EQ(fact("", "closed", {"drawer"}), 0) << "its deletion";
  const world::ActionId again = sim.perform("open", {"robot1", "drawer"});
  EXPECT_EQ(sim.failure(again), "(closed drawer) does not hold");
  // A built-in take made the geometry true; the domain's other effects follow by apply_effects.
  ASSERT_EQ(sim.status(sim.pick("teabag")), world::ActionStatus::Done);
  EXPECT_EQ(fact("teabag", "robot1", {}), 1);
  EXPECT_EQ(fact("teabag", "at", {"drawer"}), 0) << "(at O L) is O lying at L: a held object lies nowhere";
  EXPECT_EQ(fact("", "free", {"robot1"}), 1) << "a pick alone knows nothing of the domain's free";
  sim.apply_effects("take", {"robot1", "teabag", "drawer"});
  EXPECT_EQ(fact("", "free", {"robot1"}), 0);
}

// The new user's whole way, from HDDL to an achieved run, with the LTM as hatp-plan writes it.
class OwnDomain : public test::ScratchTest {
 protected:
  std::string hatp(bool emit_ltm, const std::string& name) {
    hatp::CommandOptions options;
    options.domain_path = test::source_path(kitchen + "domain.hddl");
    options.problem_path = test::source_path(kitchen + "p1.hddl");
    options.output_path = scratch(name);
    options.emit_ltm = emit_ltm;
    std::ostringstream err;
    EXPECT_EQ(hatp::run_command(options, err), core::ExitCode::Success) << err.str();
    return options.output_path;
  }
};

using test::Recorder;

TEST_F(OwnDomain, RunsFromTheEmittedLtmUneditedWithTheHumansPourADomainAction) {
  ScenarioFiles files{{hatp(true, "kitchen.pl")},
                      {hatp(false, "p1.plan")},
                      test::source_path(kitchen + "p1.world.toml"),
                      {},
                      test::source_path(kitchen + "domain.hddl"),
                      test::source_path(kitchen + "p1.hddl")};
  Scenario scenario = load_scenario(files);
  Recorder r;
  const TrialResult result = run_trial(scenario, Parameters{}, {0, 1}, &r);
  EXPECT_EQ(result.outcome, "achieved");
  std::vector<std::string> dispatched;
  for (const trace::Dispatch& d : r.all<trace::Dispatch>()) dispatched.push_back(d.behaviour);
  EXPECT_NE(std::find(dispatched.begin(), dispatched.end(), "open(robot1,drawer)"), dispatched.end())
      << "the robot does the domain's own open";
  bool poured = false;
  for (const trace::WorldEvent& e : r.all<trace::WorldEvent>()) {
    poured = poured || (e.what == "performed" &&
                        e.arguments == std::vector<std::string>{"pour", "human1", "cup1", "teabag", "counter"});
  }
  EXPECT_TRUE(poured) << "the human's script does the domain's pour";
  bool observed = false, by_method = false, unmatched = false;
  for (const trace::Supervision& s : r.all<trace::Supervision>()) {
    observed = observed || (s.kind == "observed" && s.detail.find("pour(human1,cup1,teabag,counter)") == 0);
  }
  for (const trace::NodeEvent& n : r.all<trace::NodeEvent>()) {
    by_method = by_method || n.detail == "alternative 1 (plan method deliver-handover)";
    unmatched = unmatched || n.detail.find("no LTM schema matches") != std::string::npos;
  }
  EXPECT_TRUE(observed) << "the pour is seen done by its goal, poured(cup1)";
  EXPECT_TRUE(by_method) << "the plan's method names the schema";
  EXPECT_FALSE(unmatched);
}

}  // namespace
}  // namespace saphari::wm
