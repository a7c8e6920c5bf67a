#include "saphari/hatp/planner.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <stdexcept>

#include "instance.hpp"
#include "saphari/core/atomic_file.hpp"
#include "saphari/core/diagnostic.hpp"
#include "saphari/htn/hddl.hpp"
#include "saphari/plan/validator.hpp"
#include "saphari/plan/writer.hpp"
#include "test_paths.hpp"

namespace saphari::hatp {
namespace {

using test_support::Instance;
using test_support::load;

std::string validation_errors(const Instance& instance, const plan::Plan& plan) {
  std::string text;
  for (const core::Diagnostic& d : plan::validate(instance.domain, instance.problem, plan).diagnostics) {
    text += core::format(d) + "\n";
  }
  return text;
}

PlanningResult plan_with(const Instance& instance, SearchStrategy strategy) {
  PlannerOptions options;
  options.strategy = strategy;
  return plan(instance.domain, instance.problem, options);
}

struct ProjectProblem {
  const char* domain;
  const char* problem;
};

class PlannerOnProjectProblems : public ::testing::TestWithParam<std::tuple<ProjectProblem, SearchStrategy>> {};

TEST_P(PlannerOnProjectProblems, FindsAPlanThatTheValidatorAccepts) {
  auto [files, strategy] = GetParam();
  Instance instance = load(files.domain, files.problem);
  PlannerOptions options;
  options.strategy = strategy;
  options.timeout_seconds = 60;
  PlanningResult result = plan(instance.domain, instance.problem, options);
  ASSERT_EQ(result.status, PlanningStatus::Solved) << result.explanation;
  ASSERT_TRUE(result.plan);
  EXPECT_FALSE(result.plan->actions.empty());
  plan::ValidationReport report = plan::validate(instance.domain, instance.problem, *result.plan);
  EXPECT_TRUE(report.valid()) << validation_errors(instance, *result.plan);
}

// problems/airbus/p1.hddl with SearchStrategy::Lifted -> airbus_p1_Lifted
std::string project_test_name(const ::testing::TestParamInfo<std::tuple<ProjectProblem, SearchStrategy>>& param) {
  static const char* strategies[] = {"Portfolio", "DepthFirst", "BestFirst", "Lifted"};
  std::string name = std::get<0>(param.param).problem;
  name = name.substr(9, name.size() - 14);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name + "_" + strategies[static_cast<int>(std::get<1>(param.param))];
}

INSTANTIATE_TEST_SUITE_P(
    EveryStrategy, PlannerOnProjectProblems,
    ::testing::Combine(
        ::testing::Values(ProjectProblem{"domains/airbus/domain.hddl", "problems/airbus/p1.hddl"},
                          ProjectProblem{"domains/airbus/domain.hddl", "problems/airbus/p2.hddl"},
                          ProjectProblem{"domains/airbus/domain.hddl", "problems/airbus/p3.hddl"},
                          ProjectProblem{"domains/transport-mini/domain.hddl", "problems/transport-mini/p01.hddl"},
                          ProjectProblem{"domains/transport-mini/domain.hddl", "problems/transport-mini/p02.hddl"},
                          ProjectProblem{"domains/transport-mini/domain.hddl", "problems/transport-mini/p03.hddl"}),
        ::testing::Values(SearchStrategy::Portfolio, SearchStrategy::DepthFirst, SearchStrategy::BestFirst,
                          SearchStrategy::Lifted)),
    project_test_name);

// problems/airbus/p1.hddl without the human's speed: the human's moves need it for their duration, although the
// first plan the lifted search finds has none of them.
TEST(Planner, RefusesAMissingFunctionValueThatAReachableActionNeedsWhateverTheSearchAndMode) {
  htn::Domain domain = htn::read_domain(core::read_text_file(test::source_path("domains/airbus/domain.hddl")),
                                        "domains/airbus/domain.hddl");
  std::string text = core::read_text_file(test::source_path("problems/airbus/p1.hddl"));
  const std::string speed = " (= (speed human1) 1)";
  ASSERT_NE(text.find(speed), std::string::npos);
  text.erase(text.find(speed), speed.size());
  htn::Problem problem = htn::read_problem(text, "p1.hddl", domain);
  for (SearchStrategy strategy :
       {SearchStrategy::Portfolio, SearchStrategy::DepthFirst, SearchStrategy::BestFirst, SearchStrategy::Lifted}) {
    for (SearchMode mode : {SearchMode::First, SearchMode::Optimal}) {
      if (strategy == SearchStrategy::Lifted && mode == SearchMode::Optimal) continue;  // refused as misuse
      PlannerOptions options;
      options.strategy = strategy;
      options.mode = mode;
      try {
        plan(domain, problem, options);
        ADD_FAILURE() << "planned without (speed human1), strategy " << int(strategy) << ", mode " << int(mode);
      } catch (const core::InputError& error) {
        EXPECT_EQ(core::format(error.diagnostic()),
                  "p1.hddl:17:3: error: ':init' gives no value for (speed human1), which the duration of (move "
                  "human1 table work1) needs\n"
                  "domains/airbus/domain.hddl:221:39: note: the domain uses (speed ?a) here");
      }
    }
  }
}

TEST(Planner, RefusesTheLiftedSearchInTheModesThatSeekTheLeastCost) {
  Instance instance = load("domains/airbus/domain.hddl", "problems/airbus/p1.hddl");
  for (SearchMode mode : {SearchMode::Optimal, SearchMode::Anytime}) {
    PlannerOptions options;
    options.strategy = SearchStrategy::Lifted;
    options.mode = mode;
    EXPECT_THROW(plan(instance.domain, instance.problem, options), std::invalid_argument);
  }
}

TEST(Planner, GivesTheSamePlanBytesOnEveryRun) {
  Instance instance = load("domains/airbus/domain.hddl", "problems/airbus/p3.hddl");
  PlannerOptions options;
  options.seed = 42;
  std::string first =
      plan::plan_to_string(*plan(instance.domain, instance.problem, options).plan, plan::PlanFormat::Native);
  std::string second =
      plan::plan_to_string(*plan(instance.domain, instance.problem, options).plan, plan::PlanFormat::Native);
  EXPECT_EQ(first, second);
  EXPECT_NE(first.find("seed=42"), std::string::npos);
}

TEST(Planner, ProvesByReachabilityAloneThatACutOffDestinationHasNoPlan) {
  Instance instance = load("domains/transport-mini/domain.hddl", "tests/data/hatp/island.hddl");
  for (SearchStrategy strategy : {SearchStrategy::Portfolio, SearchStrategy::DepthFirst, SearchStrategy::BestFirst}) {
    PlanningResult result = plan_with(instance, strategy);
    EXPECT_EQ(result.status, PlanningStatus::Unsolvable);
    // The portfolio's lifted search takes a first look (at most 2,048 nodes) before anything is ground.
    EXPECT_LE(result.statistics.expanded, strategy == SearchStrategy::Portfolio ? 2048U : 0U)
        << "reachability must decide before the search goes on";
    EXPECT_EQ(result.explanation,
              "reachability analysis proves that the initial task network cannot be refined into actions");
  }
}

TEST(Planner, ProvesBySearchThatTwoActionsNeedingOneResourceHaveNoPlan) {
  Instance instance = load("tests/data/hatp/one-shot-domain.hddl", "tests/data/hatp/one-shot-both.hddl");
  for (SearchStrategy strategy : {SearchStrategy::Portfolio, SearchStrategy::BestFirst}) {
    PlanningResult result = plan_with(instance, strategy);
    EXPECT_EQ(result.status, PlanningStatus::Unsolvable);
    EXPECT_GT(result.statistics.expanded, 0u);
    EXPECT_EQ(result.explanation,
              "the search space is exhausted: no refinement of the initial task network is executable");
  }
}

TEST(Planner, BacktracksOverAMethodThatCannotReachTheGoal) {
  Instance instance = load("tests/data/hatp/one-shot-domain.hddl", "tests/data/hatp/one-shot-goal.hddl");
  for (SearchStrategy strategy : {SearchStrategy::DepthFirst, SearchStrategy::Lifted}) {
    PlanningResult result = plan_with(instance, strategy);
    ASSERT_EQ(result.status, PlanningStatus::Solved);
    ASSERT_EQ(result.plan->actions.size(), 1u);
    EXPECT_EQ(result.plan->actions[0].name, "b");
    ASSERT_EQ(result.plan->decompositions.size(), 1u);
    EXPECT_EQ(result.plan->decompositions[0].method, "either-b");
  }
}

TEST(Planner, StopsAtTheNodeLimitAndSaysSo) {
  Instance instance = load("domains/airbus/domain.hddl", "problems/airbus/p3.hddl");
  PlannerOptions options;
  options.max_nodes = 5;
  PlanningResult result = plan(instance.domain, instance.problem, options);
  EXPECT_EQ(result.status, PlanningStatus::LimitReached);
  EXPECT_TRUE(result.node_limit);
  EXPECT_FALSE(result.plan);
  EXPECT_EQ(result.statistics.expanded, 5u);
  EXPECT_EQ(result.explanation, "stopped by the node limit");
}

TEST(Planner, StopsAtAnInterruptRequest) {
  Instance instance = load("domains/airbus/domain.hddl", "problems/airbus/p3.hddl");
  core::request_stop();
  PlanningResult result = plan(instance.domain, instance.problem, {});
  core::clear_stop_request();
  EXPECT_EQ(result.status, PlanningStatus::LimitReached);
  EXPECT_EQ(result.stop_reason, core::StopReason::Interrupted);
}

TEST(Planner, NumbersActionsInExecutionOrderThenTasks) {
  Instance instance = load("domains/transport-mini/domain.hddl", "problems/transport-mini/p01.hddl");
  plan::Plan found = *plan(instance.domain, instance.problem, {}).plan;
  for (std::size_t i = 0; i < found.actions.size(); ++i) EXPECT_EQ(found.actions[i].id, i);
  for (const plan::Decomposition& d : found.decompositions) EXPECT_GE(d.id, found.actions.size());
  EXPECT_EQ(found.domain, "transport-mini");
  EXPECT_EQ(found.problem, "transport-mini-p01");
}

TEST(LiftedSearch, JoinsEveryLiteralOfAMethodSoThatBindingCostsOneScanPerParameter) {
  Instance instance = load("tests/data/hatp/catering-domain.hddl", "tests/data/hatp/catering-p40.hddl");
  PlanningResult result = plan_with(instance, SearchStrategy::Lifted);
  ASSERT_EQ(result.status, PlanningStatus::Solved);
  EXPECT_EQ(validation_errors(instance, *result.plan), "");
  // Guest k takes the first clean plate and the first dish in the kitchen, each found after the k - 1 used
  // ones, and its own (hungry g): 2 * (1 + ... + 40) + 40 candidates. Joined in a bad order, the plates and
  // dishes are tried in pairs (about twenty times as many).
  EXPECT_LE(result.statistics.candidates, 2U * (40 * 41 / 2) + 40);
}

TEST(Planner, PrunesAPartPaintedTheWrongColourAsSoonAsItsPrimerIsUsedUp) {
  Instance instance = load("tests/data/hatp/coating-domain.hddl", "tests/data/hatp/coating-p10.hddl");
  for (SearchStrategy strategy : {SearchStrategy::DepthFirst, SearchStrategy::BestFirst}) {
    PlannerOptions options;
    options.strategy = strategy;
    // Six colours tried per part: about 6 x 10 wrong coats of 4 nodes each when each is pruned at once; a
    // search that notices only at the end of the plan needs millions of nodes.
    options.max_nodes = 1000;
    PlanningResult result = plan(instance.domain, instance.problem, options);
    ASSERT_EQ(result.status, PlanningStatus::Solved) << result.explanation;
    EXPECT_EQ(validation_errors(instance, *result.plan), "");
    EXPECT_EQ(result.plan->actions.size(), 20u);
  }
}

TEST(Planner, ShowsNoAuxiliaryTaskOfTheFactoredDomainInItsPlans) {
  Instance instance = load("tests/data/hatp/workshop-domain.hddl", "tests/data/hatp/workshop-p1.hddl");
  for (SearchStrategy strategy : {SearchStrategy::DepthFirst, SearchStrategy::BestFirst}) {
    PlanningResult result = plan_with(instance, strategy);
    ASSERT_EQ(result.status, PlanningStatus::Solved);
    EXPECT_EQ(validation_errors(instance, *result.plan), "") << "a decomposition by the domain as written";
    std::string text = plan::plan_to_string(*result.plan, plan::PlanFormat::Native);
    EXPECT_EQ(text.find("__"), std::string::npos) << text;
    EXPECT_NE(text.find("-> finish-and-polish-another"), std::string::npos) << text;
  }
}

}  // namespace
}  // namespace saphari::hatp
