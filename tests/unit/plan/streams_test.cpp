#include "saphari/plan/streams.hpp"

#include <gtest/gtest.h>

#include "saphari/htn/hddl.hpp"
#include "saphari/plan/reader.hpp"
#include "saphari/plan/writer.hpp"
#include "test_paths.hpp"

namespace saphari::plan {
namespace {

struct Workcell {
  htn::Domain domain = htn::read_domain_file(test::source_path("tests/data/plan/workcell-domain.hddl"));
  htn::Problem problem = htn::read_problem_file(test::source_path("tests/data/plan/workcell-p1.hddl"), domain);
};

Plan plan_of(const std::vector<std::vector<std::string>>& actions) {
  Plan plan;
  for (const std::vector<std::string>& words : actions) {
    Action action;
    action.id = static_cast<StepId>(plan.actions.size());
    action.name = words[0];
    action.arguments.assign(words.begin() + 1, words.end());
    plan.actions.push_back(std::move(action));
  }
  return plan;
}

// The robot places the bracket on the table, the human takes it.
Plan by_table() {
  return plan_of({{"pick", "r1", "b1", "table"},
                  {"clean", "h1", "s1"},
                  {"place", "r1", "b1", "table"},
                  {"take", "h1", "b1", "table"},
                  {"fix", "h1", "b1", "s1"}});
}

double penalty_of(const Plan& plan, const std::string& rule) {
  for (const RulePenalty& p : plan.penalties) {
    if (p.rule == rule) return p.penalty;
  }
  ADD_FAILURE() << "no penalty for " << rule;
  return -1;
}

TEST(Streams, PutsAJointActionInBothStreamsAndLinksNothingAcrossThem) {
  Workcell w;
  Plan plan = plan_of({{"pick", "r1", "b1", "table"},
                       {"clean", "h1", "s1"},
                       {"handover", "r1", "h1", "b1"},
                       {"fix", "h1", "b1", "s1"}});
  annotate_streams(w.domain, w.problem, plan);
  ASSERT_TRUE(plan.annotated);
  ASSERT_EQ(plan.streams.size(), 2u);
  EXPECT_EQ(plan.streams[0].agent, "r1");
  EXPECT_EQ(plan.streams[0].actions, (std::vector<StepId>{0, 2}));
  EXPECT_EQ(plan.streams[1].agent, "h1");
  EXPECT_EQ(plan.streams[1].actions, (std::vector<StepId>{1, 2, 3}));
  EXPECT_EQ(plan.actions[2].actors, (std::vector<std::string>{"r1", "h1"}));
  for (const Action& a : plan.actions) EXPECT_TRUE(a.after.empty()) << a.id << " shares a stream with each one";
  // pick 0-2 and clean 0-1 in parallel; the handover waits for both (2-3); fix 3-6.
  EXPECT_EQ(plan.actions[1].start, 0);
  EXPECT_EQ(plan.actions[2].start, 2);
  EXPECT_EQ(plan.actions[3].end, 6);
  EXPECT_EQ(plan.makespan, 6);
  EXPECT_EQ(plan.action_cost, 1 + 1 + 2 + 3);
  EXPECT_EQ(penalty_of(plan, "human-waits"), 2 * 1.0) << "the human waits from 1 to 2";
  EXPECT_EQ(penalty_of(plan, "balance"), 0.5 * ((1 + 2 + 3) - (1 + 2))) << "a joint action counts for both";
  EXPECT_EQ(penalty_of(plan, "links"), 0);
  EXPECT_EQ(penalty_of(plan, "place-what-a-near-human-could-take"), 0);
  EXPECT_EQ(plan.cost, 7 + 2 + 1.5);
}

TEST(Streams, LinksTheHumansTakeToTheRobotsPlaceAndChargesTheUndesiredSequence) {
  Workcell w;
  Plan plan = by_table();
  annotate_streams(w.domain, w.problem, plan);
  EXPECT_EQ(plan.actions[3].after, (std::vector<StepId>{2})) << "take reads (on b1 table), which place writes";
  // The human's take also follows the robot's pick (pick deletes what take deletes), but through place.
  EXPECT_TRUE(plan.actions[2].after.empty());
  EXPECT_TRUE(plan.actions[4].after.empty());
  EXPECT_EQ(plan.actions[3].start, 3);  // pick 0-2, place 2-3
  EXPECT_EQ(penalty_of(plan, "place-what-a-near-human-could-take"), 10);
  EXPECT_EQ(penalty_of(plan, "links"), 0.25);
  EXPECT_EQ(penalty_of(plan, "human-waits"), 2 * 2.0) << "from 1 to 3";
}

TEST(Streams, ChargesAnUndesiredSequenceOnlyWhenItsConditionHeldBeforeItsFirstStep) {
  Workcell w;
  w.problem.init.erase(
      std::remove_if(w.problem.init.begin(), w.problem.init.end(),
                     [&](const htn::GroundAtom& a) { return w.domain.predicates[a.predicate].name == "near"; }),
      w.problem.init.end());
  Plan plan = by_table();
  annotate_streams(w.domain, w.problem, plan);
  EXPECT_EQ(penalty_of(plan, "place-what-a-near-human-could-take"), 0) << "the human was not near";
}

TEST(Streams, AreWrittenAndReadBackInTheNativeAndJsonFormats) {
  Workcell w;
  Plan plan = by_table();
  plan.root = {5};
  plan.decompositions = {{5, "fix-bracket", {"b1", "s1"}, "by-table", {0, 1, 2, 3, 4}, {}}};
  annotate_streams(w.domain, w.problem, plan);
  plan.optimality = "proven";
  std::string native = plan_to_string(plan, PlanFormat::Native);
  EXPECT_NE(native.find("\ncost 22.75\naction-cost 7\npenalty place-what-a-near-human-could-take 10\n"),
            std::string::npos)
      << native;
  EXPECT_NE(native.find("\nstream r1 0 2\nstream h1 1 3 4\n"), std::string::npos) << native;
  EXPECT_NE(native.find("\naction 3 take h1 b1 table actors=h1 cost=1 duration=1 start=3 end=4 after=2\n"),
            std::string::npos)
      << native;
  for (PlanFormat format : {PlanFormat::Native, PlanFormat::Json}) {
    std::string text = plan_to_string(plan, format);
    Plan back = read_plan(text, format == PlanFormat::Json ? "p.json" : "p.plan");
    EXPECT_TRUE(back.annotated);
    EXPECT_EQ(plan_to_string(back, format), text) << "the same bytes again";
  }
}

TEST(Streams, RunsTheActionsOfADomainWithoutAgentsOneAfterAnother) {
  htn::Domain domain = htn::read_domain_file(test::source_path("domains/transport-mini/domain.hddl"));
  htn::Problem problem = htn::read_problem_file(test::source_path("problems/transport-mini/p01.hddl"), domain);
  EXPECT_FALSE(uses_hatp_extensions(domain));
  Plan plan = plan_of({{"drive", "truck1", "depot", "market"}});
  annotate_streams(domain, problem, plan);
  EXPECT_TRUE(plan.streams.empty());
  EXPECT_EQ(plan.actions[0].start, 0);
  EXPECT_EQ(plan.makespan, 1);
  EXPECT_EQ(plan.cost, 1) << "unit costs without :action-costs";
}

}  // namespace
}  // namespace saphari::plan
