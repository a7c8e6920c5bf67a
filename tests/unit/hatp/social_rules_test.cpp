// Each kind of social rule changes the plan of least cost. In the work cell (tests/data/plan), with the
// handover costing 2.5, the cheapest plan without rules has the human clean the slot and the robot put the
// bracket on the table for the human to take (7 against 7.5 for a handover). Each rule alone makes another
// plan the cheapest.
#include <gtest/gtest.h>

#include <algorithm>

#include "saphari/hatp/planner.hpp"
#include "saphari/htn/hddl.hpp"
#include "test_paths.hpp"

namespace saphari::hatp {
namespace {

struct Workcell {
  htn::Domain domain = htn::read_domain_file(test::source_path("tests/data/plan/workcell-domain.hddl"));
  htn::Problem problem = htn::read_problem_file(test::source_path("tests/data/plan/workcell-p1.hddl"), domain);

  Workcell() {
    for (htn::FunctionValue& v : problem.function_values) {
      if (domain.functions[v.function].name == "handover-cost") v.value = 2.5;
    }
  }
  // Only the named rule (none for an empty name).
  void keep_rule(const std::string& name) {
    std::erase_if(domain.rules, [&](const htn::SocialRule& rule) { return rule.name != name; });
  }
  // "by-table h1": the method for the bracket and who cleans.
  std::string optimal_choice() {
    PlannerOptions options;
    options.mode = SearchMode::Optimal;
    PlanningResult result = plan(domain, problem, options);
    EXPECT_TRUE(result.optimality_proven) << result.explanation;
    if (!result.plan) return "no plan";
    std::string method = result.plan->decompositions.at(0).method;
    auto clean = std::find_if(result.plan->actions.begin(), result.plan->actions.end(),
                              [](const plan::Action& a) { return a.name == "clean"; });
    return method + " " + clean->arguments.at(0);
  }
};

TEST(SocialRules, WithoutRulesTheCheapestActionsWin) {
  Workcell w;
  w.keep_rule("");
  EXPECT_EQ(w.optimal_choice(), "by-table h1");
}

TEST(SocialRules, AnUndesiredSequenceMakesTheRobotHandOverWhatTheNearHumanWouldTake) {
  Workcell w;
  w.keep_rule("place-what-a-near-human-could-take");
  EXPECT_EQ(w.optimal_choice(), "by-handover h1");
}

TEST(SocialRules, WastedTimeMakesTheRobotHandOverSoonerThanTheHumanCouldTake) {
  Workcell w;
  w.keep_rule("human-waits");  // the handover starts at 2, the take at 3, the human free from 1
  EXPECT_EQ(w.optimal_choice(), "by-handover h1");
}

TEST(SocialRules, EffortBalanceMakesTheRobotCleanTheSlot) {
  Workcell w;
  w.keep_rule("balance");  // robot 2 against human 5; robot 3.2 against human 4 when the robot cleans
  EXPECT_EQ(w.optimal_choice(), "by-table r1");
}

TEST(SocialRules, CrossedLinksMakeTheAgentsDependOnEachOtherLess) {
  Workcell w;
  w.keep_rule("links");
  for (htn::SocialRule& rule : w.domain.rules) rule.penalty = 1;  // a link costs more than the handover's 0.5
  EXPECT_EQ(w.optimal_choice(), "by-handover h1");
}

}  // namespace
}  // namespace saphari::hatp
