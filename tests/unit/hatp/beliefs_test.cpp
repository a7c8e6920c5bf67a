// Planning with beliefs (HATP perspective taking) on problems/airbus/p1-beliefs.hddl: the robot put the glue
// bottle on the shelf by the human's work location while the human was away, and the human believes it is on the
// table. The cheapest plan has the human fetch it, which it only does once told.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "saphari/hatp/planner.hpp"
#include "saphari/htn/hddl.hpp"
#include "saphari/plan/validator.hpp"
#include "test_paths.hpp"

namespace saphari::hatp {
namespace {

struct GlueMoved {
  htn::Domain domain = htn::read_domain_file(test::source_path("domains/airbus/domain.hddl"));
  htn::Problem problem = htn::read_problem_file(test::source_path("problems/airbus/p1-beliefs.hddl"), domain);

  void set_cost(const std::string& function, double value) {
    for (htn::FunctionValue& v : problem.function_values) {
      if (domain.functions[v.function].name == function) v.value = value;
    }
  }
  plan::Plan optimal(bool beliefs = true) {
    PlannerOptions options;
    options.mode = SearchMode::Optimal;
    options.beliefs = beliefs;
    PlanningResult result = plan(domain, problem, options);
    EXPECT_TRUE(result.optimality_proven) << result.explanation;
    EXPECT_TRUE(result.plan.has_value()) << result.explanation;
    return result.plan.value_or(plan::Plan{});
  }
};

// The actions of the plan as "name arg1 arg2 ...", in order.
std::vector<std::string> steps(const plan::Plan& plan) {
  std::vector<std::string> result;
  for (const plan::Action& a : plan.actions) {
    std::string text = a.name;
    for (const std::string& arg : a.arguments) text += " " + arg;
    result.push_back(text);
  }
  return result;
}

std::ptrdiff_t position(const std::vector<std::string>& steps, const std::string& step) {
  auto found = std::find(steps.begin(), steps.end(), step);
  return found == steps.end() ? -1 : found - steps.begin();
}

bool communicates(const std::vector<std::string>& steps) {
  return std::any_of(steps.begin(), steps.end(),
                     [](const std::string& s) { return s.starts_with("inform ") || s.starts_with("point "); });
}

TEST(PlanningWithBeliefs, InformsTheHumanBeforeItFetchesWhatItDoesNotKnowTheWhereaboutsOf) {
  GlueMoved p;
  plan::Plan plan = p.optimal();
  std::vector<std::string> s = steps(plan);
  std::ptrdiff_t inform = position(s, "inform robot1 human1 glue-bottle");
  std::ptrdiff_t walk = position(s, "move human1 work1 shelf");
  ASSERT_GE(inform, 0) << testing::PrintToString(s);
  ASSERT_GE(walk, 0) << testing::PrintToString(s);
  EXPECT_LT(inform, walk);
  EXPECT_GE(position(s, "take human1 glue-bottle shelf"), 0);
  // The communication action stands outside the decomposition, which the validator accepts.
  EXPECT_TRUE(plan::validate(p.domain, p.problem, plan).valid());
}

TEST(PlanningWithBeliefs, HasTheRobotFetchTheBottleWhenInformingCostsMoreThanWalking) {
  GlueMoved p;
  p.set_cost("inform-cost", 20);
  p.set_cost("point-cost", 20);
  std::vector<std::string> s = steps(p.optimal());
  EXPECT_FALSE(communicates(s)) << testing::PrintToString(s);
  EXPECT_GE(position(s, "take robot1 glue-bottle shelf"), 0) << testing::PrintToString(s);
  EXPECT_EQ(position(s, "take human1 glue-bottle shelf"), -1);
}

TEST(PlanningWithBeliefs, FlipsFromInformingToActingAsTheCostOfInformingRises) {
  // Between the two, the cost at which the robot's walk becomes cheaper: measured, not assumed.
  bool informed_before = true;
  int flips = 0;
  for (double cost : {0.5, 1.0, 2.0, 4.0, 8.0, 16.0}) {
    GlueMoved p;
    p.set_cost("inform-cost", cost);
    p.set_cost("point-cost", cost);
    bool informed = communicates(steps(p.optimal()));
    if (informed != informed_before) ++flips;
    EXPECT_FALSE(informed && !informed_before) << "informing came back at cost " << cost;
    informed_before = informed;
  }
  EXPECT_EQ(flips, 1);
  EXPECT_FALSE(informed_before);
}

TEST(PlanningWithBeliefs, PlansAsIfTheHumanKnewWithoutBeliefs) {
  GlueMoved p;
  std::vector<std::string> s = steps(p.optimal(false));
  EXPECT_FALSE(communicates(s)) << testing::PrintToString(s);
  EXPECT_GE(position(s, "take human1 glue-bottle shelf"), 0) << testing::PrintToString(s);
}

TEST(PlanningWithBeliefs, NeedsNoCommunicationWhenTheHumanSawTheBottleMove) {
  GlueMoved p;
  p.problem.beliefs.clear();
  PlannerOptions options;
  options.mode = SearchMode::Optimal;
  PlanningResult without = plan(p.domain, p.problem, options);
  GlueMoved q;
  q.problem.beliefs.front().literals.clear();  // a belief state equal to the truth
  PlanningResult with = plan(q.domain, q.problem, options);
  ASSERT_TRUE(without.plan && with.plan);
  EXPECT_EQ(steps(*with.plan), steps(*without.plan));
  EXPECT_DOUBLE_EQ(with.plan->cost, without.plan->cost);
}

TEST(PlanningWithBeliefs, FindsABelievedPlanWithEveryGroundSearch) {
  for (SearchStrategy strategy : {SearchStrategy::Portfolio, SearchStrategy::DepthFirst, SearchStrategy::BestFirst}) {
    GlueMoved p;
    PlannerOptions options;
    options.strategy = strategy;
    PlanningResult result = plan(p.domain, p.problem, options);
    ASSERT_EQ(result.status, PlanningStatus::Solved) << result.explanation;
    plan::ValidationReport report = plan::validate(p.domain, p.problem, *result.plan);
    EXPECT_TRUE(report.valid()) << (report.diagnostics.empty() ? "" : report.diagnostics.front().message);
    EXPECT_GT(result.statistics.beliefs.belief_facts, 0u);
  }
}

TEST(PlanningWithBeliefs, RefusesTheLiftedSearch) {
  GlueMoved p;
  PlannerOptions options;
  options.strategy = SearchStrategy::Lifted;
  EXPECT_THROW(plan(p.domain, p.problem, options), std::invalid_argument);
  options.beliefs = false;
  EXPECT_EQ(plan(p.domain, p.problem, options).status, PlanningStatus::Solved);
}

// A press the human believes switched off, with nothing that lets the human see it is on.
constexpr const char* workshop_domain = R"(
(define (domain workshop)
  (:requirements :hierarchy :typing :negative-preconditions)
  (:types robot human - agent machine)
  (:predicates (powered ?m - machine) (used ?m - machine))
  (:task use :parameters (?a - agent ?m - machine))
  (:method use-it :parameters (?a - agent ?m - machine) :task (use ?a ?m) :ordered-subtasks (operate ?a ?m))
  (:action operate :parameters (?a - agent ?m - machine) :precondition (powered ?m) :effect (used ?m))
  (:action tell :parameters (?r - robot ?h - human ?m - machine) :informs (?h ?m)))
)";
constexpr const char* workshop_problem = R"(
(define (problem press) (:domain workshop)
  (:objects robot1 - robot human1 - human press1 - machine)
  (:htn :parameters () :subtasks (and (t0 (use human1 press1))))
  (:init (powered press1))
  (:beliefs human1 (not (powered press1))))
)";

plan::Plan hand_made(bool told) {
  plan::Plan plan;
  plan::StepId id = 0;
  if (told) plan.actions.push_back({id++, "tell", {"robot1", "human1", "press1"}});
  plan.actions.push_back({id++, "operate", {"human1", "press1"}});
  plan.decompositions.push_back({id, "use", {"human1", "press1"}, "use-it", {id - 1}, {}});
  plan.root = {id};
  return plan;
}

TEST(ValidatingWithBeliefs, RefusesAnActionItsActorBelievesImpossibleAndAcceptsItOnceTold) {
  htn::Domain domain = htn::read_domain(workshop_domain, "workshop.hddl");
  htn::Problem problem = htn::read_problem(workshop_problem, "press.hddl", domain);
  plan::ValidationReport untold = plan::validate(domain, problem, hand_made(false));
  ASSERT_FALSE(untold.valid());
  EXPECT_EQ(untold.diagnostics.front().message,
            "action 0 (operate human1 press1): its actor does not believe its precondition: human1 believes not "
            "(powered press1)");
  EXPECT_TRUE(plan::validate(domain, problem, hand_made(true)).valid());
  plan::ValidationOptions truth_only;
  truth_only.beliefs = false;
  EXPECT_TRUE(plan::validate(domain, problem, hand_made(false), truth_only).valid());
}

TEST(PlanningWithBeliefs, InsertsTheOneCommunicationThatMakesTheHumansActionBelieved) {
  htn::Domain domain = htn::read_domain(workshop_domain, "workshop.hddl");
  htn::Problem problem = htn::read_problem(workshop_problem, "press.hddl", domain);
  PlanningResult result = plan(domain, problem, {});
  ASSERT_EQ(result.status, PlanningStatus::Solved) << result.explanation;
  EXPECT_EQ(steps(*result.plan), (std::vector<std::string>{"tell robot1 human1 press1", "operate human1 press1"}));
  EXPECT_TRUE(result.plan->decompositions.at(0).subtasks == std::vector<plan::StepId>{1});
  PlannerOptions without;
  without.beliefs = false;
  EXPECT_EQ(steps(*plan(domain, problem, without).plan), (std::vector<std::string>{"operate human1 press1"}));
}

TEST(PlanningWithBeliefs, ACommunicationTheDomainsMethodMakesTellsTheHearerAsAnInsertedOneDoes) {
  // The method tells the human itself before it operates: no second communication is inserted.
  std::string domain_text = workshop_domain;
  const std::string subtasks = ":ordered-subtasks (operate ?a ?m))";
  domain_text.replace(domain_text.find(subtasks), subtasks.size(),
                      ":ordered-subtasks (and (tell robot1 ?a ?m) (operate ?a ?m)))");
  domain_text.replace(domain_text.find("(:types"), 0, "(:constants robot1 - robot)\n  ");
  std::string problem_text = workshop_problem;
  problem_text.replace(problem_text.find("robot1 - robot "), std::string("robot1 - robot ").size(), "");
  htn::Domain domain = htn::read_domain(domain_text, "workshop.hddl");
  htn::Problem problem = htn::read_problem(problem_text, "press.hddl", domain);
  PlanningResult result = plan(domain, problem, {});
  ASSERT_EQ(result.status, PlanningStatus::Solved) << result.explanation;
  EXPECT_EQ(steps(*result.plan), (std::vector<std::string>{"tell robot1 human1 press1", "operate human1 press1"}));
  EXPECT_TRUE(plan::validate(domain, problem, *result.plan).valid());
}

}  // namespace
}  // namespace saphari::hatp
