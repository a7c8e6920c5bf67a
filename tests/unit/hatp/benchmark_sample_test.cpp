// The planner on the competition benchmarks beside the repository (../shared/benchmarks/hddl): every
// feature test, and the first problems of every domain, solved with plans that the validator accepts; and
// --mode optimal proving the shortest plan (unit costs) on the feature tests and the first five problems of
// Transport, Childsnack, Depots and Satellite-GTOHP, never longer than the first plan found.
// The whole suite with its timing table is bench/, not a test.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "saphari/hatp/planner.hpp"
#include "saphari/htn/hddl.hpp"
#include "saphari/plan/validator.hpp"
#include "test_paths.hpp"

namespace saphari::hatp {
namespace {

namespace fs = std::filesystem;

void expect_solved_and_valid(const std::string& domain_path, const std::string& problem_path) {
  htn::Domain domain = htn::read_domain_file(domain_path);
  htn::Problem problem = htn::read_problem_file(problem_path, domain);
  PlannerOptions options;
  options.timeout_seconds = 60;
  PlanningResult result = plan(domain, problem, options);
  ASSERT_EQ(result.status, PlanningStatus::Solved) << problem_path << ": " << result.explanation;
  plan::ValidationReport report = plan::validate(domain, problem, *result.plan);
  std::string errors;
  for (const core::Diagnostic& d : report.diagnostics) errors += core::format(d) + "\n";
  EXPECT_TRUE(report.valid()) << problem_path << "\n" << errors;
}

TEST(PlannerOnBenchmarks, SolvesEveryFeatureTestWithAValidPlan) {
  SAPHARI_REQUIRE_BENCHMARKS();
  std::string folder = test::benchmark_path("hddl/feature-tests");
  int solved = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    std::string name = entry.path().filename().string();
    if (!name.ends_with("-domain.hddl")) continue;
    fs::path problem = entry.path().parent_path() / (name.substr(0, name.size() - 12) + ".hddl");
    if (!fs::exists(problem)) continue;  // a domain without a problem (empty-methods2)
    expect_solved_and_valid(entry.path().string(), problem.string());
    ++solved;
  }
  EXPECT_EQ(solved, 9);
}

// Proves the plan optimal, valid, and no longer than the portfolio's first plan; returns its length.
std::size_t expect_proven_shortest(const std::string& domain_path, const std::string& problem_path) {
  htn::Domain domain = htn::read_domain_file(domain_path);
  htn::Problem problem = htn::read_problem_file(problem_path, domain);
  PlannerOptions options;
  options.timeout_seconds = 60;
  PlanningResult first = plan(domain, problem, options);
  options.mode = SearchMode::Optimal;
  PlanningResult optimal = plan(domain, problem, options);
  EXPECT_EQ(optimal.status, PlanningStatus::Solved) << problem_path << ": " << optimal.explanation;
  if (!optimal.plan || !first.plan) return 0;
  EXPECT_TRUE(optimal.optimality_proven) << problem_path;
  EXPECT_TRUE(plan::validate(domain, problem, *optimal.plan).valid()) << problem_path;
  EXPECT_LE(optimal.plan->actions.size(), first.plan->actions.size()) << problem_path;
  EXPECT_EQ(optimal.plan->cost, double(optimal.plan->actions.size())) << "unit costs: " << problem_path;
  return optimal.plan->actions.size();
}

TEST(OptimalModeOnBenchmarks, ProvesTheShortestPlanOfEveryFeatureTest) {
  SAPHARI_REQUIRE_BENCHMARKS();
  std::string folder = test::benchmark_path("hddl/feature-tests");
  int proven = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    std::string name = entry.path().filename().string();
    if (!name.ends_with("-domain.hddl")) continue;
    fs::path problem = entry.path().parent_path() / (name.substr(0, name.size() - 12) + ".hddl");
    if (!fs::exists(problem)) continue;
    expect_proven_shortest(entry.path().string(), problem.string());
    ++proven;
  }
  EXPECT_EQ(proven, 9);
}

TEST(OptimalModeOnBenchmarks, ProvesTheShortestPlanOfTheFirstFiveProblemsOfFourDomains) {
  SAPHARI_REQUIRE_BENCHMARKS();
  for (std::string domain : {"Transport", "Childsnack", "Depots", "Satellite-GTOHP"}) {
    std::vector<std::string> problems;
    for (const auto& entry : fs::directory_iterator(test::benchmark_path("hddl/" + domain))) {
      std::string name = entry.path().filename().string();
      if (entry.is_regular_file() && name.ends_with(".hddl") && name != "domain.hddl") problems.push_back(name);
    }
    std::sort(problems.begin(), problems.end());
    problems.resize(std::min<std::size_t>(problems.size(), 5));
    for (const std::string& problem : problems) {
      expect_proven_shortest(test::benchmark_path("hddl/" + domain + "/domain.hddl"),
                             test::benchmark_path("hddl/" + domain + "/" + problem));
    }
  }
}

class PlannerOnFirstBenchmarkProblems : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(PlannerOnFirstBenchmarkProblems, SolvesItWithAValidPlan) {
  SAPHARI_REQUIRE_BENCHMARKS();
  auto [domain, problem] = GetParam();
  expect_solved_and_valid(test::benchmark_path(std::string("hddl/") + domain),
                          test::benchmark_path(std::string("hddl/") + problem));
}

// Blocksworld-GTOHP/p14.hddl -> Blocksworld_GTOHP_p14
std::string benchmark_test_name(const ::testing::TestParamInfo<std::pair<const char*, const char*>>& param) {
  std::string name = param.param.second;
  name = name.substr(0, name.size() - 5);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(EveryDomain, PlannerOnFirstBenchmarkProblems,
                         ::testing::Values(std::pair{"Barman-BDI/domain.hddl", "Barman-BDI/pfile01.hddl"},
                                           std::pair{"Blocksworld-GTOHP/domain.hddl", "Blocksworld-GTOHP/p01.hddl"},
                                           std::pair{"Blocksworld-GTOHP/domain.hddl", "Blocksworld-GTOHP/p14.hddl"},
                                           std::pair{"Childsnack/domain.hddl", "Childsnack/p01.hddl"},
                                           std::pair{"Depots/domain.hddl", "Depots/p01.hddl"},
                                           std::pair{"Entertainment/pfile01-domain.hddl", "Entertainment/pfile01.hddl"},
                                           std::pair{"Logistics-Learned-ECAI-16/domain.hddl",
                                                     "Logistics-Learned-ECAI-16/probLOGISTICS-04-0.hddl"},
                                           std::pair{"Rover-GTOHP/domain.hddl", "Rover-GTOHP/p01.hddl"},
                                           std::pair{"Satellite-GTOHP/domain.hddl", "Satellite-GTOHP/p01.hddl"},
                                           std::pair{"Transport/domain.hddl", "Transport/pfile01.hddl"},
                                           std::pair{"Woodworking/domain.hddl", "Woodworking/01--p01-complete.hddl"}),
                         benchmark_test_name);

}  // namespace
}  // namespace saphari::hatp
