#include "saphari/wm/executive.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include "recorder.hpp"
#include "saphari/behaviour/table.hpp"
#include "saphari/core/diagnostic.hpp"
#include "saphari/ltm/memory.hpp"
#include "saphari/ltm/term.hpp"
#include "saphari/trace/writer.hpp"
#include "saphari/wm/parameters.hpp"
#include "test_paths.hpp"

namespace saphari::wm {
using behaviour::find_behaviour;
namespace {

using test::Recorder;

ScenarioFiles multiple_plans() {
  return {{test::source_path("domains/pick-carry-place/ltm.pl")},
          {test::source_path("tests/golden/plans/pick-carry-place-red.plan"),
           test::source_path("tests/golden/plans/pick-carry-place-blue.plan")},
          test::source_path("domains/pick-carry-place/world.toml"),
          {}};
}

Parameters experiment_parameters() {
  Parameters p;
  read_parameters_file(test::source_path("domains/pick-carry-place/executive.toml"), p);
  return p;
}

ScenarioFiles airbus_p1(const std::string& world) {
  return {
      {test::source_path("domains/airbus/ltm.pl")},    {test::source_path("tests/golden/plans/airbus-p1-optimal.plan")},
      test::source_path("problems/airbus/" + world),   {},
      test::source_path("domains/airbus/domain.hddl"), test::source_path("problems/airbus/p1.hddl")};
}

Parameters airbus_parameters() {
  Parameters p;
  read_parameters_file(test::source_path("domains/airbus/executive.toml"), p);
  return p;
}

// One trial of an Airbus run with domains/airbus/executive.toml, its events in `r`.
TrialResult run_airbus(const ScenarioFiles& files, Recorder& r) {
  Scenario scenario = load_scenario(files);
  return run_trial(scenario, airbus_parameters(), {0, 1}, &r);
}

TEST(Executive, TheSameScenarioAndSeedGiveTheSameEvents) {
  Scenario scenario = load_scenario(multiple_plans());
  Parameters p = experiment_parameters();
  Recorder first, second;
  run_trial(scenario, p, {0, 7}, &first);
  run_trial(scenario, p, {0, 7}, &second);
  EXPECT_EQ(first.lines, second.lines);
  Recorder other;
  run_trial(scenario, p, {0, 8}, &other);
  EXPECT_NE(first.lines, other.lines) << "another seed places the cubes elsewhere";
}

TEST(Executive, CompletesBothPlansEachInItsOrder) {
  Scenario scenario = load_scenario(multiple_plans());
  Parameters p = experiment_parameters();
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    Recorder r;
    TrialResult result = run_trial(scenario, p, {0, seed}, &r);
    EXPECT_EQ(result.outcome, "achieved") << "seed " << seed;
    std::map<std::string, int> last_step;
    std::vector<trace::Dispatch> dispatches = r.all<trace::Dispatch>();
    EXPECT_EQ(dispatches.size(), 8u);
    for (const trace::Dispatch& d : dispatches) {
      std::string plan = d.plan_step.substr(0, d.plan_step.find(':'));
      int step = std::stoi(d.plan_step.substr(d.plan_step.find(':') + 1));
      EXPECT_EQ(step, last_step[plan] + 1) << "seed " << seed << ": " << d.plan_step << " out of order";
      last_step[plan] = step;
    }
    EXPECT_EQ(r.all<trace::Decision>().size(), 8u) << "every plan step's dispatch is judged";
  }
}

TEST(Executive, PicksOnlyWhenTheReleaserHolds) {
  Scenario scenario = load_scenario(multiple_plans());
  Recorder r;
  run_trial(scenario, experiment_parameters(), {0, 3}, &r);
  // A pick is dispatched right after the go to its cube's spot completed: its releaser needs the robot there.
  std::string last_done;
  for (const trace::Event& e : r.events) {
    if (const auto* c = std::get_if<trace::Completion>(&e)) last_done = c->behaviour;
    if (const auto* d = std::get_if<trace::Dispatch>(&e); d && d->behaviour.rfind("pick(", 0) == 0) {
      std::string spot = d->behaviour.substr(d->behaviour.rfind(',') + 1);
      spot.pop_back();
      EXPECT_EQ(last_done.substr(last_done.rfind(',') + 1, spot.size()), spot)
          << d->behaviour << " after " << last_done;
    }
  }
}

TEST(Executive, AWinnerIsDispatchedAfterHoldingTheResourceForTheHoldCycles) {
  Scenario scenario = load_scenario(multiple_plans());
  for (double hold : {3.0, 12.0}) {
    Parameters p = experiment_parameters();
    p.hold_cycles = hold;
    Recorder r;
    run_trial(scenario, p, {0, 1}, &r);
    ASSERT_FALSE(r.all<trace::Dispatch>().empty());
    EXPECT_NEAR(r.all<trace::Dispatch>().front().t, hold * p.tick, 1e-9);
  }
}

TEST(Executive, EmphasisIsMuOverLambdaAndThePeriodItsClippedInverse) {
  Scenario scenario = load_scenario(multiple_plans());
  Parameters p = experiment_parameters();
  Recorder r;
  run_trial(scenario, p, {0, 2}, &r);
  std::vector<trace::Activation> activations = r.all<trace::Activation>();
  ASSERT_GT(activations.size(), 50u);
  for (const trace::Activation& a : activations) {
    EXPECT_NEAR(a.e, trace::round6(a.mu / a.lambda), 2e-6);
    EXPECT_NEAR(a.period, trace::round6(std::clamp(a.lambda / a.mu, p.period_min, p.period_max)), 2e-6);
    if (a.stimulus) {
      double expected = 0.1 + 0.9 * (*a.stimulus - p.stimulus_min) / (p.stimulus_max - p.stimulus_min);
      EXPECT_NEAR(a.lambda, trace::round6(std::clamp(expected, p.lambda_min, 1.0)), 2e-6);
    } else {
      EXPECT_EQ(a.lambda, 1);
    }
  }
}

TEST(Executive, TheNextPlanStepGainsKpThatDecaysWhileTheRobotIsFree) {
  Scenario scenario = load_scenario(multiple_plans());
  Parameters p = experiment_parameters();
  p.hold_cycles = 1000;  // nothing is dispatched for 10 s: the next steps wait with the robot free
  p.k_p = 2;
  p.plan_decay = 1;  // per second
  p.time_limit = 6;
  Recorder r;
  run_trial(scenario, p, {0, 4}, &r);
  double mu_early = 0, mu_late = 0;
  for (const trace::Activation& a : r.all<trace::Activation>()) {
    if (a.behaviour.rfind("go(robot1,start,'spot-red')", 0) != 0) continue;
    if (a.t < 0.1) mu_early = a.mu;
    if (a.t > 3.5 && a.t < 4.5) mu_late = a.mu;
  }
  EXPECT_NEAR(mu_early, 4 + 2, 1e-6) << "the LTM's fetch emphasis 4 plus k_p";
  EXPECT_NEAR(mu_late, 4, 1e-6) << "k_p is gone after 2 s at 1 per second";
}

// One trial of the tasks `tasks` from `ltm` in `world` (paths in the source tree), with default parameters and
// a time limit, its events in `r`.
TrialResult run_tasks(const std::string& ltm, const std::string& world, const std::vector<std::string>& tasks,
                      double time_limit, Recorder& r) {
  Scenario scenario = load_scenario({{test::source_path(ltm)}, {}, test::source_path(world), tasks});
  Parameters p;
  p.time_limit = time_limit;
  return run_trial(scenario, p, {0, 1}, &r);
}

TEST(Executive, RemovesNodesWithoutADefinitionAndKeepsTheBehaviours) {
  Recorder r;
  run_tasks("domains/pick-carry-place/seed-figure12.pl", "domains/pick-carry-place/world.toml", {"alive", "goto(2,3)"},
            2, r);
  std::vector<std::string> removed_without_definition, concrete;
  for (const trace::NodeEvent& n : r.all<trace::NodeEvent>()) {
    if (n.op == "removed" && n.detail == "no-definition") removed_without_definition.push_back(n.schema);
    if (n.op == "allocated" && n.kind == "concrete") concrete.push_back(n.schema);
  }
  EXPECT_EQ(removed_without_definition,
            (std::vector<std::string>{"sonarStream", "engineStream", "blobstream", "inputStream", "requestStream"}));
  EXPECT_EQ(concrete, (std::vector<std::string>{"avoid", "gotoxy(2,3)"}));
}

TEST(Executive, GotoxyArrivesAndWritesItsVariable) {
  Recorder r;
  TrialResult result = run_tasks("domains/pick-carry-place/seed-figure12.pl", "domains/pick-carry-place/world.toml",
                                 {"goto(2,3)"}, 60, r);
  EXPECT_EQ(result.outcome, "achieved");
  bool arrived = false;
  for (const trace::WmvChange& w : r.all<trace::WmvChange>())
    arrived |= w.name == "gotoxy(2,3).arrived" && w.value == 1;
  EXPECT_TRUE(arrived);
}

TEST(Executive, TakesAnObjectOutOfReachAndHandsItToTheReceivingHuman) {
  Recorder r;
  TrialResult result =
      run_tasks("tests/data/wm/handover.pl", "tests/data/wm/handover.world.toml", {"handover(bracket1,human1)"}, 60, r);
  EXPECT_EQ(result.outcome, "achieved");
  std::vector<std::string> done;
  for (const trace::Completion& c : r.all<trace::Completion>()) done.push_back(c.behaviour + " " + c.outcome);
  EXPECT_EQ(done, (std::vector<std::string>{"take(bracket1) done", "give(bracket1,human1) done"}));
  bool human_holds = false;
  for (const trace::WmvChange& w : r.all<trace::WmvChange>())
    human_holds |= w.name == "bracket1.human1" && w.value == 1;
  EXPECT_TRUE(human_holds);
  EXPECT_GT(result.path, 2.0 + 2.0) << "it drove to the table, then to the human";
}

TEST(Supervision, FollowsTheAirbusPlanWatchingTheHumanAndWaitingForItsStep) {
  ScenarioFiles files{{test::source_path("domains/airbus/ltm.pl")},
                      {test::source_path("tests/golden/plans/airbus-p1-optimal.plan")},
                      test::source_path("problems/airbus/p1-nominal.world.toml"),
                      {}};
  Recorder r;
  TrialResult result = run_airbus(files, r);
  EXPECT_EQ(result.outcome, "achieved");
  // The robot's stream in order (steps 2-9), the human's clean (step 1) observed, not dispatched.
  std::vector<std::string> steps;
  for (const trace::Dispatch& d : r.all<trace::Dispatch>())
    steps.push_back(d.plan_step.substr(d.plan_step.find(':') + 1));
  EXPECT_EQ(steps, (std::vector<std::string>{"2", "3", "4", "5", "6", "7", "8", "9"}));
  double observed = -1, glue = -1;
  for (const trace::Event& e : r.events) {
    if (const auto* s = std::get_if<trace::Supervision>(&e); s && s->kind == "observed") observed = s->t;
    if (const auto* d = std::get_if<trace::Dispatch>(&e); d && d->behaviour.rfind("glue(", 0) == 0) glue = d->t;
  }
  ASSERT_GT(observed, 0) << "the human's clean is observed through situation assessment";
  EXPECT_GT(glue, observed) << "glue waits for the human's clean (its link after=0, and its releaser S.cleaned)";
  EXPECT_NEAR(result.time, 28.3, 0.5) << "the plan's makespan is 28 s";
}

TEST(Supervision, CompletesTheThreeSlotPlanWithAHumanWhoReactsToTheRobot) {
  ScenarioFiles files{{test::source_path("domains/airbus/ltm.pl")},
                      {test::source_path("tests/golden/plans/airbus-p3-optimal.plan")},
                      test::source_path("problems/airbus/p3-nominal.world.toml"),
                      {},
                      test::source_path("domains/airbus/domain.hddl"),
                      test::source_path("problems/airbus/p3.hddl")};
  Recorder r;
  TrialResult result = run_airbus(files, r);
  EXPECT_EQ(result.outcome, "achieved");
  std::size_t observed = 0;
  for (const trace::Supervision& s : r.all<trace::Supervision>()) observed += s.kind == "observed" ? 1 : 0;
  EXPECT_EQ(observed, 9u) << "the human's stream: clean, then two rounds of move, take, move, attach";
  EXPECT_EQ(r.all<trace::Dispatch>().size(), 15u) << "the robot's stream";
  EXPECT_LT(result.time, 50.5) << "within the plan's makespan (50 s) and a few cycles";
}

TEST(Supervision, PlacesWhatItMeantToHandOverWhenTheHumanWalksAway) {
  // The seed's handover -> place (Figure 15): the robot holds the glue bottle out, the human walks away, give
  // loses the robot to place, the step is substituted and the human takes the bottle from the work place.
  ScenarioFiles files{{test::source_path("domains/airbus/ltm.pl")},
                      {test::source_path("tests/golden/plans/airbus-p2-optimal.plan")},
                      test::source_path("problems/airbus/p2-handover-to-place.world.toml"),
                      {}};
  Recorder r;
  TrialResult result = run_airbus(files, r);
  EXPECT_EQ(result.outcome, "achieved");
  double give = -1, walked_away = -1, interrupted = -1, place = -1, substituted = -1, human_took = -1;
  for (const trace::Event& e : r.events) {
    if (const auto* d = std::get_if<trace::Dispatch>(&e)) {
      if (d->behaviour == "handover(robot1,'glue-bottle',human1)") give = d->t;
      if (d->behaviour == "place(robot1,'glue-bottle',work1)") place = d->t;
    }
    if (const auto* w = std::get_if<trace::WorldEvent>(&e); w && w->what == "move" && walked_away < 0) {
      walked_away = w->t;
    }
    if (const auto* c = std::get_if<trace::Completion>(&e); c && c->outcome == "interrupted") interrupted = c->t;
    if (const auto* s = std::get_if<trace::Supervision>(&e)) {
      EXPECT_NE(s->kind, "plan-repair") << "adapting needs no replanning";
      if (s->kind == "substitution") {
        substituted = s->t;
        EXPECT_NE(s->detail.find("watching take(human1,'glue-bottle',work1)"), std::string::npos) << s->detail;
      }
      if (s->kind == "observed" && s->detail.rfind("take(human1,'glue-bottle'", 0) == 0) human_took = s->t;
    }
  }
  ASSERT_GT(give, 0) << "give wins the robot first";
  EXPECT_LT(give, walked_away);
  EXPECT_GT(interrupted, walked_away) << "then the human walks away and give loses";
  EXPECT_EQ(place, interrupted) << "to place";
  EXPECT_EQ(substituted, place);
  EXPECT_GT(human_took, place) << "the human's part became taking the bottle";
}

TEST(Supervision, SearchesWhenTheHumanStaysIdleInsteadOfHandingOver) {
  // The seed's handover -> search: the plan has the human bring the bracket and hand it over; the human stays
  // idle. The robot's receive wins first, fades as its k_p decays, loses the robot to search, which finds the
  // bracket; the robot takes it itself and fixes it, without replanning.
  ScenarioFiles files{{test::source_path("domains/airbus/ltm.pl")},
                      {test::source_path("tests/golden/plans/airbus-p4-optimal.plan")},
                      test::source_path("problems/airbus/p4-handover-to-search.world.toml"),
                      {},
                      test::source_path("domains/airbus/domain.hddl"),
                      test::source_path("problems/airbus/p4.hddl")};
  Recorder r;
  TrialResult result = run_airbus(files, r);
  EXPECT_EQ(result.outcome, "achieved");
  std::vector<std::string> order;
  for (const trace::Dispatch& d : r.all<trace::Dispatch>()) order.push_back(d.behaviour);
  EXPECT_EQ(order, (std::vector<std::string>{"handover(human1,bracket1,robot1)", "search(robot1,bracket1)",
                                             "take(robot1,bracket1)", "attach(robot1,bracket1,slot1,table)"}));
  double first_mu = -1, faded_mu = -1;
  for (const trace::Activation& a : r.all<trace::Activation>()) {
    if (a.behaviour != "handover(human1,bracket1,robot1)") continue;
    if (first_mu < 0) first_mu = a.mu;
    if (a.t < 0.82) faded_mu = a.mu;
  }
  EXPECT_LT(faded_mu, first_mu) << "receive fades before search wins";
  std::vector<std::string> repairs;
  for (const trace::Supervision& s : r.all<trace::Supervision>()) {
    EXPECT_NE(s.kind, "plan-repair");
    if (s.kind == "action-repair") repairs.push_back(s.detail);
  }
  EXPECT_EQ(repairs, (std::vector<std::string>{"search(robot1,bracket1) for get(robot1,bracket1)",
                                               "take(robot1,bracket1) for get(robot1,bracket1)"}));
}

TEST(Supervision, SearchesForABracketThatIsNotWhereThePlanTakesIt) {
  // The seed's take -> search: at the table the robot does not see the bracket, its take is not released,
  // search wins the robot, finds the bracket at the work place, and the plan goes on without replanning.
  Recorder r;
  TrialResult result = run_airbus(airbus_p1("p1-take-search.world.toml"), r);
  EXPECT_EQ(result.outcome, "achieved");
  double searched = -1, took = -1;
  for (const trace::Dispatch& d : r.all<trace::Dispatch>()) {
    if (d.behaviour == "search(robot1,bracket1)") searched = d.t;
    if (d.behaviour == "take(robot1,bracket1,table)") took = d.t;
  }
  ASSERT_GT(searched, 0);
  EXPECT_GT(took, searched) << "the take comes once search found the bracket";
  for (const trace::Supervision& s : r.all<trace::Supervision>()) {
    EXPECT_NE(s.kind, "plan-repair");
    EXPECT_NE(s.kind, "substitution") << "search makes the take possible, it does not stand for it";
  }
}

TEST(Supervision, ReplansFromTheCurrentStateWhenThePlanCanNoLongerGoOn) {
  // The human took the bracket and keeps it at the work place: the robot's take fails; the supervisor
  // replans from the current state (the human attaches it) and watches the human do it.
  Recorder r;
  TrialResult result = run_airbus(airbus_p1("p1-replan.world.toml"), r);
  EXPECT_EQ(result.outcome, "achieved");
  std::vector<std::string> repairs;
  double observed_attach = -1;
  for (const trace::Supervision& s : r.all<trace::Supervision>()) {
    if (s.kind == "plan-repair") repairs.push_back(s.detail);
    if (s.kind == "observed" && s.detail.find("attach(human1,bracket1,slot1,work1)") == 0 &&
        s.detail.find("replan1:1") != std::string::npos) {
      observed_attach = s.t;
    }
  }
  ASSERT_EQ(repairs.size(), 1u);
  EXPECT_EQ(repairs[0].rfind("a plan step failed: replan 1 of at most 3", 0), 0u) << repairs[0];
  EXPECT_GT(observed_attach, 0) << "the new plan's step, done by the human, is observed";
}

TEST(Supervision, ARepairBeyondItsNodeBudgetEndsTheTrialFailedNamingTheBudget) {
  // The budget is counted in search nodes, so the trial ends the same way on every machine.
  Scenario scenario = load_scenario(airbus_p1("p1-replan.world.toml"));
  Parameters p = airbus_parameters();
  p.replan_nodes = 10;
  Recorder first, second;
  TrialResult result = run_trial(scenario, p, {0, 1}, &first);
  run_trial(scenario, p, {0, 1}, &second);
  EXPECT_EQ(result.outcome, "failed");
  std::vector<std::string> repairs;
  for (const trace::Supervision& s : first.all<trace::Supervision>()) {
    if (s.kind == "plan-repair") repairs.push_back(s.detail);
  }
  ASSERT_EQ(repairs.size(), 1u);
  EXPECT_EQ(repairs[0],
            "a plan step failed: no plan from the current state: stopped by the node limit (--set replan_nodes=10)");
  EXPECT_EQ(first.lines, second.lines);
}

TEST(Supervision, AnotherAgentsActionWithoutAGoalIsReportedAtItsPlanLine) {
  ScenarioFiles files = airbus_p1("p1-nominal.world.toml");
  files.ltm.clear();     // no goal/2 says when the human's clean is done,
  files.domain.clear();  // nor do the effects of the domain's clean
  files.problem.clear();
  Scenario scenario = load_scenario(files);
  Recorder r;
  try {
    run_trial(scenario, airbus_parameters(), {0, 1}, &r);
    FAIL() << "no error";
  } catch (const core::InputError& error) {
    EXPECT_EQ(error.diagnostic().location.file, files.plans[0]);
    EXPECT_GT(error.diagnostic().location.line, 0u);
    EXPECT_NE(error.diagnostic().message.find("is an action of another agent and has no goal/2"), std::string::npos);
  }
}

TEST(Supervision, GivesUpAfterTheReplansAllowedWhenTheHumanKeepsTheBracket) {
  Recorder r;
  TrialResult result = run_airbus(airbus_p1("p1-hostile.world.toml"), r);
  EXPECT_EQ(result.outcome, "failed");
  std::size_t repairs = 0;
  for (const trace::Supervision& s : r.all<trace::Supervision>()) repairs += s.kind == "plan-repair" ? 1 : 0;
  EXPECT_EQ(repairs, 3u + 1u) << "three replans, then the one that says the limit is reached";
  EXPECT_LT(result.time, 4 * airbus_parameters().stuck_time + 40) << "bounded: no hang";
}

// problems/airbus/p1-beliefs.world.toml: the glue bottle is on the shelf, the human believes it is on the table.
ScenarioFiles airbus_p1_beliefs(const std::string& plan) {
  return {{test::source_path("domains/airbus/ltm.pl")},
          {test::source_path("tests/golden/plans/" + plan + ".plan")},
          test::source_path("problems/airbus/p1-beliefs.world.toml"),
          {},
          test::source_path("domains/airbus/domain.hddl"),
          test::source_path("problems/airbus/p1-beliefs.hddl")};
}

double first_time(const std::vector<trace::WorldEvent>& events, const std::string& what,
                  const std::vector<std::string>& arguments) {
  for (const trace::WorldEvent& e : events) {
    if (e.agent == "human1" && e.what == what && e.arguments == arguments) return e.t;
  }
  return -1;
}

std::size_t repairs_of(const Recorder& r) {
  std::size_t repairs = 0;
  for (const trace::Supervision& s : r.all<trace::Supervision>()) repairs += s.kind == "plan-repair" ? 1 : 0;
  return repairs;
}

TEST(PerspectiveTaking, TheRobotInformsTheHumanWhoThenFetchesTheGlueFromWhereItIs) {
  Recorder r;
  TrialResult result = run_airbus(airbus_p1_beliefs("airbus-p1-beliefs-optimal"), r);
  EXPECT_EQ(result.outcome, "achieved");
  std::vector<trace::Dispatch> dispatches = r.all<trace::Dispatch>();
  ASSERT_FALSE(dispatches.empty());
  EXPECT_EQ(dispatches[0].behaviour, "inform(robot1,human1,'glue-bottle')") << "the plan's communication step";
  EXPECT_EQ(dispatches[0].plan_step, "airbus-p1-beliefs-optimal:2");
  std::vector<trace::WorldEvent> world = r.all<trace::WorldEvent>();
  double told = first_time(world, "believes", {"glue-bottle", "shelf"});
  double took = first_time(world, "took", {"glue-bottle"});
  EXPECT_GT(told, 0);
  EXPECT_GT(took, told) << "the human goes for the bottle where it now knows it is";
  EXPECT_LT(first_time(world, "blocked", {"glue-bottle"}), 0) << "never looks in vain";
  EXPECT_EQ(repairs_of(r), 0u);
  // The human's beliefs are working-memory variables, the fact about a fact in the LTM's syntax.
  std::vector<std::pair<std::string, double>> beliefs;
  for (const trace::WmvChange& w : r.all<trace::WmvChange>()) {
    if (w.name.rfind("human1.", 0) == 0 && w.name.find("'glue-bottle'") != std::string::npos) {
      beliefs.emplace_back(w.name, w.value);
    }
  }
  // At the start it believes the bottle is on the table (every location has its variable), and it diverges;
  // told, it believes the shelf, the table's variable turns false, and it agrees.
  using Change = std::pair<std::string, double>;
  const std::vector<Change> expected{
      {"human1.knows('glue-bottle'.at(table))", 1}, {"human1.knows('glue-bottle'.at(work1))", 0},
      {"human1.knows('glue-bottle'.at(shelf))", 0}, {"human1.diverges('glue-bottle')", 1},
      {"human1.knows('glue-bottle'.at(table))", 0}, {"human1.knows('glue-bottle'.at(shelf))", 1},
      {"human1.diverges('glue-bottle')", 0}};
  ASSERT_GE(beliefs.size(), expected.size());
  EXPECT_EQ(std::vector(beliefs.begin(), beliefs.begin() + static_cast<std::ptrdiff_t>(expected.size())), expected);
}

TEST(PerspectiveTaking, UntoldTheHumanLooksWhereTheGlueWasAndTheExecutiveRecoversByReplanning) {
  Parameters no_beliefs = airbus_parameters();
  no_beliefs.beliefs = 0;
  Scenario untold = load_scenario(airbus_p1_beliefs("airbus-p1-beliefs-no-beliefs"));
  Recorder r;
  TrialResult result = run_trial(untold, no_beliefs, {0, 1}, &r);
  Recorder told_events;
  TrialResult told = run_airbus(airbus_p1_beliefs("airbus-p1-beliefs-optimal"), told_events);
  EXPECT_EQ(result.outcome, "achieved");
  std::vector<trace::WorldEvent> world = r.all<trace::WorldEvent>();
  EXPECT_GT(first_time(world, "believes", {"glue-bottle", "unknown"}), 0) << "it saw the table empty";
  EXPECT_GT(first_time(world, "blocked", {"glue-bottle"}), 0) << "the take looked on the table";
  EXPECT_LT(first_time(world, "took", {"glue-bottle"}), 0);
  EXPECT_EQ(repairs_of(r), 1u);
  for (const trace::Supervision& s : r.all<trace::Supervision>()) {
    EXPECT_EQ(s.detail.find("with the beliefs"), std::string::npos) << "a replan without beliefs: " << s.detail;
  }
  bool robot_glued = false;
  for (const trace::Dispatch& d : r.all<trace::Dispatch>()) {
    EXPECT_EQ(d.behaviour.rfind("inform", 0), std::string::npos) << "nobody tells the human";
    robot_glued = robot_glued || d.behaviour == "glue(robot1,slot1,'glue-bottle',work1)";
  }
  EXPECT_TRUE(robot_glued) << "the repaired plan has the robot fetch the bottle and glue";
  for (const trace::WmvChange& w : r.all<trace::WmvChange>()) {
    EXPECT_EQ(w.name.find(".knows("), std::string::npos) << "no beliefs in the WM with --no-beliefs: " << w.name;
    EXPECT_EQ(w.name.find(".diverges("), std::string::npos) << w.name;
  }
  EXPECT_GT(result.time, told.time + no_beliefs.stuck_time) << "recovering cost the stall and the robot's errands";
}

TEST(PerspectiveTaking, PointingDrivesToWhereTheHumanSeesTheRobotAndTellsItWhereTheObjectIs) {
  ScenarioFiles files{{test::source_path("domains/airbus/ltm.pl")},
                      {},
                      test::source_path("problems/airbus/p1-beliefs.world.toml"),
                      {"point(robot1,human1,'glue-bottle',work1)"}};
  Recorder r;
  TrialResult result = run_airbus(files, r);
  EXPECT_EQ(result.outcome, "achieved");
  std::vector<trace::Completion> completions = r.all<trace::Completion>();
  ASSERT_EQ(completions.size(), 1u);
  EXPECT_EQ(completions[0].outcome, "done");
  EXPECT_NEAR(result.path, 3 - airbus_parameters().reach, 0.05) << "it drove within reach of the work place first";
  double shown = first_time(r.all<trace::WorldEvent>(), "believes", {"glue-bottle", "shelf"});
  EXPECT_NEAR(shown, completions[0].t, 0.02);
}

TEST(Executive, AVariableSituationAssessmentNoLongerGivesBecomesUnknown) {
  // The robot sees 2 m around it: once at the work place, 3 m from the table, it no longer sees the bracket
  // left there, and the distance to it must not keep its last value.
  const std::filesystem::path ltm = std::filesystem::temp_directory_path() / "saphari-unassessed-test.pl";
  {
    std::ofstream out(ltm);
    out << ":- op(500, xfy, '.').\n"
           "schema(check, [[go(work1), 1, [\"TRUE\"]],\n"
           "               [wait(1), 1, [robot1.at(work1), dist(robot1, bracket1) < 100]]]).\n";
  }
  ScenarioFiles files{{ltm.string()}, {}, test::source_path("problems/airbus/p1-beliefs.world.toml"), {"check"}};
  Parameters p = airbus_parameters();
  p.stuck_time = 5;
  Recorder r;
  TrialResult result = run_trial(load_scenario(files), p, {0, 1}, &r);
  std::filesystem::remove(ltm);
  EXPECT_EQ(result.outcome, "stuck");
  for (const trace::Dispatch& d : r.all<trace::Dispatch>()) EXPECT_NE(d.behaviour, "wait(1)");
}

TEST(PerspectiveTaking, TheAirbusLtmTellsTheReplannerWhatTheHumanBelieves) {
  ltm::Memory memory;
  memory.load_file(test::source_path("domains/airbus/ltm.pl"));
  auto facts = [](std::initializer_list<const char*> texts) {
    std::vector<ltm::Term> terms;
    for (const char* t : texts) terms.push_back(ltm::parse_term(t, "test"));
    return terms;
  };
  memory.set_facts("object", 2,
                   facts({"object(human1,human)", "object(human1,agent)", "object('glue-bottle',item)",
                          "object(table,location)", "object(shelf,location)"}));
  memory.set_facts("init", 1, {});
  ltm::Term query = ltm::parse_term("believes(H,L)", "test");
  // Believes the bottle lies on the table; it is on the shelf.
  memory.set_facts("wmv", 1,
                   facts({"wmv(shelf.'glue-bottle')", "wmv(human1.knows('glue-bottle'.at(table)))",
                          "wmv(human1.diverges('glue-bottle'))"}));
  EXPECT_EQ(memory.find_all(query),
            facts({"believes(human1,at('glue-bottle',table))", "believes(human1,not(at('glue-bottle',shelf)))"}));
  // Looked on the table in vain: it does not know.
  memory.set_facts("wmv", 1, facts({"wmv(shelf.'glue-bottle')", "wmv(human1.diverges('glue-bottle'))"}));
  EXPECT_EQ(memory.find_all(query), facts({"believes(human1,unknown(at('glue-bottle',shelf)))"}));
  // Told: its belief is the truth, which the problem's state says already.
  memory.set_facts("wmv", 1, facts({"wmv(shelf.'glue-bottle')", "wmv(human1.knows('glue-bottle'.at(shelf)))"}));
  EXPECT_TRUE(memory.find_all(query).empty());
}

TEST(PerspectiveTaking, ARobotWithBeliefsRepairsAnUntoldPlanAsWell) {
  // The plan made without beliefs, run with perspective taking: the replan plans with what the LTM's believes/2
  // says the human believes (it does not know where the bottle is).
  Recorder r;
  TrialResult result = run_airbus(airbus_p1_beliefs("airbus-p1-beliefs-no-beliefs"), r);
  EXPECT_EQ(result.outcome, "achieved");
  EXPECT_EQ(repairs_of(r), 1u);
  EXPECT_GT(first_time(r.all<trace::WorldEvent>(), "blocked", {"glue-bottle"}), 0);
  std::string repair;
  for (const trace::Supervision& s : r.all<trace::Supervision>()) {
    if (s.kind == "plan-repair") repair = s.detail;
  }
  EXPECT_NE(repair.find("; with the beliefs human1 does not know (at glue-bottle shelf)"), std::string::npos) << repair;
}

TEST(LoadScenario, RefusesAPlanActionThatIsNoBehaviourNorPrimitive) {
  ScenarioFiles files = multiple_plans();
  files.plans = {test::source_path("tests/data/wm/unknown-action.plan")};
  try {
    load_scenario(files);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(core::format(e.diagnostic()),
              test::source_path("tests/data/wm/unknown-action.plan") +
                  ":13:1: error: action fly/3 is no behaviour of wm-run: give wm-run the plan's domain and problem "
                  "(--domain, --problem) to run it as the domain's own action (wm-run --list-behaviours lists the "
                  "behaviours)");
  }
}

TEST(LoadScenario, RefusesAPlanNamingALocationTheWorldLacks) {
  ScenarioFiles files = multiple_plans();
  files.plans = {test::source_path("tests/data/wm/unknown-location.plan")};
  EXPECT_THROW(load_scenario(files), core::InputError);
}

TEST(LoadScenario, RefusesAPlanForAnotherProblemNamingBothFiles) {
  ScenarioFiles files{{test::source_path("domains/airbus/ltm.pl")},
                      {test::source_path("tests/golden/plans/airbus-p2-optimal.plan")},
                      test::source_path("problems/airbus/p1-nominal.world.toml"),
                      {},
                      test::source_path("domains/airbus/domain.hddl"),
                      test::source_path("problems/airbus/p1.hddl")};
  try {
    load_scenario(files);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(core::format(e.diagnostic()), test::source_path("tests/golden/plans/airbus-p2-optimal.plan") +
                                                ":3:1: error: the plan is for problem 'airbus-p2', not 'airbus-p1'\n" +
                                                test::source_path("problems/airbus/p1.hddl") +
                                                ": note: problem 'airbus-p1' is defined here");
  }
}

TEST(LoadScenario, RefusesAWorldThingTheProblemDoesNotKnow) {
  ScenarioFiles files{{test::source_path("domains/airbus/ltm.pl")},
                      {test::source_path("tests/golden/plans/airbus-p1-optimal.plan")},
                      test::source_path("problems/airbus/p2-nominal.world.toml"),
                      {},
                      test::source_path("domains/airbus/domain.hddl"),
                      test::source_path("problems/airbus/p1.hddl")};
  try {
    load_scenario(files);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(core::format(e.diagnostic()),
              test::source_path("problems/airbus/p2-nominal.world.toml") +
                  ":20:1: error: location 'work2' is not an object of problem 'airbus-p1'\n" +
                  test::source_path("problems/airbus/p1.hddl") + ": note: problem 'airbus-p1' is defined here");
  }
  files.world = test::source_path("problems/airbus/p1-nominal.world.toml");
  EXPECT_NO_THROW(load_scenario(files)) << "the plan, the problem and the world agree";
}

TEST(LoadScenario, RefusesAnUnknownTask) {
  ScenarioFiles files = multiple_plans();
  files.tasks = {"juggle(red-cube)"};
  EXPECT_THROW(load_scenario(files), core::InputError);
}

TEST(Behaviours, EveryPrimitiveOfTheSeedHasABehaviour) {
  for (auto [name, arity] : std::vector<std::pair<const char*, std::size_t>>{{"goto", 1},
                                                                             {"gotoxy", 2},
                                                                             {"avoid", 0},
                                                                             {"wander", 0},
                                                                             {"search", 1},
                                                                             {"reachColor", 1},
                                                                             {"followColor", 1},
                                                                             {"take", 1},
                                                                             {"pick", 3},
                                                                             {"place", 2},
                                                                             {"give", 2},
                                                                             {"receive", 2},
                                                                             {"clean", 1},
                                                                             {"glue", 2},
                                                                             {"attach", 2},
                                                                             {"wait", 1}}) {
    EXPECT_NE(find_behaviour(name, arity), nullptr) << name << "/" << arity;
  }
  EXPECT_EQ(find_behaviour("pick", 2), nullptr);
}

}  // namespace
}  // namespace saphari::wm
