#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_test.hpp"
#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using saphari::test::read_file;
using saphari::test::ToolRun;

class HatpPlanCli : public saphari::test::CliTest {
 protected:
  ToolRun hatp_plan(const std::string& arguments) { return run(HATP_PLAN_EXECUTABLE, arguments); }
};

const char* airbus = "domains/airbus/domain.hddl problems/airbus/p1.hddl";

TEST_F(HatpPlanCli, EveryBadInputCaseExitsWith30WithItsExactDiagnosticAndWritesNothing) {
  fs::path folder = fs::path(SAPHARI_SOURCE_DIR) / "tests/bad-input/hddl";
  int cases = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    std::string name = entry.path().filename().string();
    if (!name.ends_with(".expected")) continue;
    std::string stem = name.substr(0, name.size() - 9);
    std::string domain = "tests/bad-input/hddl/" + stem + ".domain.hddl";
    std::string problem = "tests/bad-input/hddl/" + stem + ".problem.hddl";
    if (!fs::exists(fs::path(SAPHARI_SOURCE_DIR) / problem)) problem = "problems/transport-mini/p01.hddl";
    std::string plan = scratch(stem + ".plan");
    ToolRun run = hatp_plan(domain + " " + problem + " -o " + plan);
    EXPECT_EQ(run.status, 30) << stem;
    EXPECT_EQ(run.err, read_file(entry.path())) << stem;
    EXPECT_FALSE(fs::exists(plan)) << stem << ": no output file on bad input";
    ++cases;
  }
  EXPECT_GE(cases, 15);
  EXPECT_EQ(std::distance(fs::directory_iterator(scratch_), fs::directory_iterator()), 3)
      << "only stdin, stdout and stderr";
}

TEST_F(HatpPlanCli, WritesAPlanAndExitsWith0) {
  ToolRun run = hatp_plan(std::string(airbus) + " -o " + scratch("p1.plan"));
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");
  std::string plan = read_file(scratch("p1.plan"));
  EXPECT_EQ(plan.rfind(";; saphari-plan 2 hatp-plan ", 0), 0u);
  EXPECT_NE(plan.find("\naction 0 "), std::string::npos);
}

TEST_F(HatpPlanCli, GivesTheSameBytesOnTwoRuns) {
  for (const char* format : {"native", "json", "ipc"}) {
    ToolRun first =
        hatp_plan("domains/airbus/domain.hddl problems/airbus/p3.hddl --seed 7 --format " + std::string(format));
    ToolRun second =
        hatp_plan("domains/airbus/domain.hddl problems/airbus/p3.hddl --seed 7 --format " + std::string(format));
    EXPECT_EQ(first.status, 0);
    EXPECT_FALSE(first.out.empty());
    EXPECT_EQ(first.out, second.out) << format;
  }
}

TEST_F(HatpPlanCli, ValidatesItsOwnPlanAndRefusesATamperedOneWith30) {
  ASSERT_EQ(hatp_plan(std::string(airbus) + " -o " + scratch("p1.plan")).status, 0);
  ToolRun valid = hatp_plan(std::string(airbus) + " --validate " + scratch("p1.plan"));
  EXPECT_EQ(valid.status, 0) << valid.err;
  // Swap what actions 0 and 1 do, keeping their ids: the file still reads, but the plan is wrong.
  std::string plan = read_file(scratch("p1.plan"));
  std::size_t first = plan.find("\naction 0 ") + 1;
  std::size_t second = plan.find("\naction 1 ") + 1;
  std::size_t first_end = plan.find('\n', first);
  std::size_t second_end = plan.find('\n', second);
  std::string first_what = plan.substr(first + 9, first_end - first - 9);
  std::string second_what = plan.substr(second + 9, second_end - second - 9);
  std::string tampered =
      plan.substr(0, first + 9) + second_what + "\n" + plan.substr(second, 9) + first_what + plan.substr(second_end);
  std::ofstream(scratch("tampered.plan")) << tampered;
  ToolRun invalid = hatp_plan(std::string(airbus) + " --validate " + scratch("tampered.plan"));
  EXPECT_EQ(invalid.status, 30);
  EXPECT_NE(invalid.err.find(": error: "), std::string::npos) << invalid.err;
  EXPECT_NE(invalid.err.find("the plan is not valid"), std::string::npos) << invalid.err;
}

TEST_F(HatpPlanCli, RefusesAPlanWhoseStatedCostItsActionsDoNotAddUpToWith30) {
  ASSERT_EQ(hatp_plan(std::string(airbus) + " --mode optimal -o " + scratch("p1.plan")).status, 0);
  std::string plan = read_file(scratch("p1.plan"));
  std::size_t cost = plan.find("\ncost 23.6\n");
  ASSERT_NE(cost, std::string::npos) << plan;
  std::ofstream(scratch("edited.plan")) << plan.replace(cost, 11, "\ncost 1\n");
  ToolRun run = hatp_plan(std::string(airbus) + " --validate " + scratch("edited.plan"));
  EXPECT_EQ(run.status, 30);
  EXPECT_EQ(run.err, scratch("edited.plan") +
                         ":5:1: error: the plan states cost 1 but its actions and penalties cost 23.6\n"
                         "hatp-plan: " +
                         scratch("edited.plan") + ": the plan is not valid (1 error)\n");
}

TEST_F(HatpPlanCli, ExitsWith10WhenReachabilityProvesThereIsNoPlan) {
  ToolRun run =
      hatp_plan("domains/transport-mini/domain.hddl tests/data/hatp/island.hddl -o " + scratch("island.plan"));
  EXPECT_EQ(run.status, 10);
  EXPECT_EQ(run.err,
            "hatp-plan: tests/data/hatp/island.hddl: no plan: reachability analysis proves that the initial task "
            "network cannot be refined into actions\n");
  EXPECT_FALSE(fs::exists(scratch("island.plan")));
}

TEST_F(HatpPlanCli, ExitsWith20AtTheNodeLimitSayingWhatWasExploredAndWritesNoPlan) {
  ToolRun run = hatp_plan("domains/airbus/domain.hddl problems/airbus/p3.hddl --max-nodes 3 -o " + scratch("p3.plan"));
  EXPECT_EQ(run.status, 20);
  EXPECT_NE(run.err.find("stopped by the node limit after"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("explored 3 nodes"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(scratch("p3.plan")));
}

TEST_F(HatpPlanCli, ProvesTheOptimumWithModeOptimalAndSaysSoInTheHeader) {
  ToolRun run = hatp_plan(std::string(airbus) + " --mode optimal -o " + scratch("p1.plan"));
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "hatp-plan: problems/airbus/p1.hddl: plan of cost 23.6, proven optimal\n");
  EXPECT_NE(read_file(scratch("p1.plan")).find("\noptimality proven\n"), std::string::npos);
}

TEST_F(HatpPlanCli, WritesTheBestPlanWithExit20WhenALimitStopsTheOptimalSearch) {
  // The first plan of the 3-slot problem comes within 2,000 nodes; the proof needs over a million.
  ToolRun run = hatp_plan("domains/airbus/domain.hddl problems/airbus/p3.hddl --mode optimal --max-nodes 2000 -o " +
                          scratch("p3.plan"));
  EXPECT_EQ(run.status, 20) << run.err;
  std::string plan = read_file(scratch("p3.plan"));
  EXPECT_NE(plan.find("\noptimality not proven: stopped by the node limit\n"), std::string::npos) << plan;
  EXPECT_NE(run.err.find("best found, optimality not proven: stopped by the node limit"), std::string::npos) << run.err;
}

TEST_F(HatpPlanCli, PrintsEveryBetterPlanInModeAnytimeAndExits20AtTheLimit) {
  ToolRun run = hatp_plan("domains/airbus/domain.hddl problems/airbus/p3.hddl --mode anytime --max-nodes 200000 -o " +
                          scratch("p3.plan"));
  EXPECT_EQ(run.status, 20) << run.err;
  std::istringstream lines(run.err);
  std::vector<double> costs;
  for (std::string line; std::getline(lines, line);) {
    if (line.starts_with("hatp-plan: plan of cost ")) costs.push_back(std::stod(line.substr(24)));
  }
  ASSERT_GE(costs.size(), 2u) << run.err;
  for (std::size_t i = 1; i < costs.size(); ++i) EXPECT_LT(costs[i], costs[i - 1]) << "each one better";
  std::string plan = read_file(scratch("p3.plan"));
  std::size_t cost = plan.find("\ncost ");
  ASSERT_NE(cost, std::string::npos);
  EXPECT_EQ(std::stod(plan.substr(cost + 6)), costs.back()) << "the best one is written";
}

TEST_F(HatpPlanCli, RefusesACostThatTheProblemsValuesMakeNegativeWith30) {
  ToolRun run = hatp_plan("tests/data/hatp/refund-domain.hddl tests/data/hatp/refund-p1.hddl -o " + scratch("p.plan"));
  EXPECT_EQ(run.status, 30);
  EXPECT_EQ(run.err,
            "tests/data/hatp/refund-domain.hddl:15:73: error: the cost of (drive r1 a b) is -0.5: it must not be "
            "negative\n");
  EXPECT_FALSE(fs::exists(scratch("p.plan")));
}

TEST_F(HatpPlanCli, RefusesAMissingFunctionValueWith30AsModeOptimalDoes) {
  // The human's moves need its speed; the first plan found has none of them.
  std::string problem = read_file(fs::path(SAPHARI_SOURCE_DIR) / "problems/airbus/p1.hddl");
  const std::string speed = " (= (speed human1) 1)";
  ASSERT_NE(problem.find(speed), std::string::npos);
  std::ofstream(scratch("p1.hddl")) << problem.erase(problem.find(speed), speed.size());
  const std::string expected = scratch("p1.hddl") +
                               ":17:3: error: ':init' gives no value for (speed human1), which the duration of "
                               "(move human1 table work1) needs\n"
                               "domains/airbus/domain.hddl:221:39: note: the domain uses (speed ?a) here\n";
  for (const char* mode : {"first", "optimal"}) {
    ToolRun run =
        hatp_plan("domains/airbus/domain.hddl " + scratch("p1.hddl") + " --mode " + mode + " -o " + scratch("p1.plan"));
    EXPECT_EQ(run.status, 30) << mode;
    EXPECT_EQ(run.err, expected) << mode;
    EXPECT_FALSE(fs::exists(scratch("p1.plan"))) << mode;
  }
}

TEST_F(HatpPlanCli, RefusesTheLiftedSearchInModeOptimalOrAnytimeWith31) {
  for (const char* mode : {"optimal", "anytime"}) {
    ToolRun run = hatp_plan(std::string(airbus) + " --search lifted --mode " + mode + " -o " + scratch("p1.plan"));
    EXPECT_EQ(run.status, 31) << mode;
    EXPECT_EQ(run.err, "hatp-plan: error: --search lifted cannot seek the least costly plan: --mode " +
                           std::string(mode) +
                           " runs a branch and bound over the ground model; leave out --search (or give "
                           "depth-first), or use --mode first with the lifted search\n");
    EXPECT_FALSE(fs::exists(scratch("p1.plan"))) << mode;
  }
  EXPECT_EQ(hatp_plan(std::string(airbus) + " --search lifted --mode first -o " + scratch("p1.plan")).status, 0);
}

TEST_F(HatpPlanCli, RefusesUnknownFlagsAndBadValuesWith31) {
  EXPECT_EQ(hatp_plan(std::string(airbus) + " --colour red").status, 31);
  EXPECT_EQ(hatp_plan(std::string(airbus) + " --format xml").status, 31);
  EXPECT_EQ(hatp_plan(std::string(airbus) + " --timeout -1").status, 31);
  EXPECT_EQ(hatp_plan(std::string(airbus) + " --max-nodes many").status, 31);
  EXPECT_EQ(hatp_plan("domains/airbus/domain.hddl").status, 31);
  ToolRun run = hatp_plan(std::string(airbus) + " --search sideways");
  EXPECT_EQ(run.status, 31);
  EXPECT_NE(run.err.find("--search"), std::string::npos) << run.err;
}

TEST_F(HatpPlanCli, EmitsTheWorldInsteadOfThePlanAndRefusesItWithTheLtmTheFormatOrValidation) {
  const std::string kitchen = "tests/data/kitchen/domain.hddl tests/data/kitchen/p1.hddl";
  ToolRun run = hatp_plan(kitchen + " --emit-world -o " + scratch("k.toml"));
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(read_file(scratch("k.toml")).rfind("# saphari-world 1 hatp-plan ", 0), 0u);
  for (const char* other : {" --emit-ltm", " --format json", " --validate p1.plan"}) {
    run = hatp_plan(kitchen + " --emit-world" + other + " -o " + scratch("w.toml"));
    EXPECT_EQ(run.status, 31) << other;
    EXPECT_NE(run.err.find("excludes"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(scratch("w.toml"))) << other;
  }
}

TEST_F(HatpPlanCli, RefusesAnOutputItCannotWriteWith31BeforePlanning) {
  ToolRun run = hatp_plan(std::string(airbus) + " -o /nonexistent/dir/p1.plan");
  EXPECT_EQ(run.status, 31);
  EXPECT_EQ(run.err, "hatp-plan: error: cannot write '/nonexistent/dir/p1.plan': No such file or directory\n");
}

TEST_F(HatpPlanCli, ReportsAMissingInputFileWith30) {
  ToolRun run = hatp_plan("domains/airbus/nothing.hddl problems/airbus/p1.hddl");
  EXPECT_EQ(run.status, 30);
  EXPECT_EQ(run.err, "domains/airbus/nothing.hddl: error: cannot open file: No such file or directory\n");
}

TEST_F(HatpPlanCli, PrintsItsVersion) {
  ToolRun run = hatp_plan("--version");
  EXPECT_EQ(run.status, 0);
  EXPECT_EQ(run.out.rfind("hatp-plan 0.", 0), 0u) << run.out;
}

}  // namespace
