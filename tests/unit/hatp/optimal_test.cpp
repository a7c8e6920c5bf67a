// --mode optimal against exhaustive enumeration: every plan of a small problem, each costed with its social
// rules, and the least cost compared with what branch and bound proves.
#include <gtest/gtest.h>

#include <limits>

#include "depth_first.hpp"
#include "instance.hpp"
#include "saphari/hatp/planner.hpp"
#include "saphari/htn/factoring.hpp"
#include "saphari/htn/grounding.hpp"
#include "saphari/htn/hddl.hpp"
#include "saphari/plan/streams.hpp"
#include "saphari/plan/validator.hpp"
#include "test_paths.hpp"

namespace saphari::hatp {
namespace {

using test_support::Instance;
using test_support::load;

struct Enumeration {
  std::size_t plans = 0;
  double least = std::numeric_limits<double>::infinity();
};

// Every plan the depth-first refinement can produce (loop pruning aside), with no bound and no pruning of
// revisited states: the bound is never lowered below infinity.
Enumeration enumerate_plans(const Instance& instance, std::size_t max_plans) {
  htn::FactoredModel factored = htn::factor_private_parameters(instance.domain, instance.problem);
  htn::GroundModel ground = htn::ground(factored.domain, factored.problem);
  detail::SearchModel model(ground);
  model.compute_min_cost();
  SearchStatistics statistics;
  detail::DepthFirstSearch search(model, statistics, 0, {true, false});
  Enumeration result;
  while (search.run(1 << 20) == detail::StepResult::Solved) {
    plan::Plan plan = detail::extract_plan(model, search.solution());
    plan::annotate_streams(instance.domain, instance.problem, plan);
    result.least = std::min(result.least, plan.cost);
    if (++result.plans >= max_plans) break;
    search.continue_below(std::numeric_limits<double>::infinity());
  }
  return result;
}

struct SmallProblem {
  const char* domain;
  const char* problem;
};

class OptimalMode : public ::testing::TestWithParam<SmallProblem> {};

TEST_P(OptimalMode, FindsTheLeastCostOfEveryPlanTheRefinementCanProduce) {
  Instance instance = load(GetParam().domain, GetParam().problem);
  constexpr std::size_t max_plans = 200'000;
  Enumeration all = enumerate_plans(instance, max_plans);
  ASSERT_LT(all.plans, max_plans) << "too many plans to enumerate: pick a smaller problem";
  ASSERT_GT(all.plans, 1u) << "a problem with a single plan checks nothing";
  PlannerOptions options;
  options.mode = SearchMode::Optimal;
  PlanningResult result = plan(instance.domain, instance.problem, options);
  ASSERT_EQ(result.status, PlanningStatus::Solved) << result.explanation;
  EXPECT_TRUE(result.optimality_proven);
  EXPECT_EQ(result.plan->optimality, "proven");
  EXPECT_NEAR(result.plan->cost, all.least, 1e-9) << all.plans << " plans enumerated";
  RecordProperty("plans_enumerated", static_cast<int>(all.plans));
  EXPECT_TRUE(plan::validate(instance.domain, instance.problem, *result.plan).valid());
}

INSTANTIATE_TEST_SUITE_P(
    SmallProblems, OptimalMode,
    ::testing::Values(SmallProblem{"tests/data/plan/workcell-domain.hddl", "tests/data/plan/workcell-p1.hddl"},
                      SmallProblem{"domains/airbus/domain.hddl", "problems/airbus/p1.hddl"},
                      SmallProblem{"domains/transport-mini/domain.hddl", "problems/transport-mini/p02.hddl"},
                      SmallProblem{"domains/transport-mini/domain.hddl", "problems/transport-mini/p03.hddl"},
                      SmallProblem{"domains/airbus/domain.hddl", "problems/airbus/p2.hddl"}),
    [](const ::testing::TestParamInfo<SmallProblem>& param) {
      std::string name = param.param.problem;
      name = name.substr(name.find('/') + 1);
      for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return name;
    });

}  // namespace
}  // namespace saphari::hatp
