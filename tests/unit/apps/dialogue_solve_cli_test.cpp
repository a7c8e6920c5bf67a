#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_test.hpp"
#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using saphari::test::read_file;
using saphari::test::ToolRun;

class DialogueSolveCli : public saphari::test::CliTest {
 protected:
  ToolRun dialogue_solve(const std::string& arguments) { return run(DIALOGUE_SOLVE_EXECUTABLE, arguments); }
  std::size_t scratch_files() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(scratch_), fs::directory_iterator()));
  }
};

const std::string benchmarks = std::string(SAPHARI_SHARED_BENCHMARKS) + "/pomdp/";
const std::string airbus_dialogue = "domains/airbus/dialogue.toml";
// The Airbus dialogue restarts after every request, so its bounds close slowly: a trial budget keeps the tests
// short and the policy deterministic.
const std::string airbus_budget = " --precision 0 --max-trials 30";

// Each tests/bad-input/{pomdp,dialogue}/NAME has NAME.expected, the exact standard error of solving it.
TEST_F(DialogueSolveCli, EveryBadInputCaseExitsWith30WithItsExactDiagnosticAndWritesNothing) {
  int cases = 0;
  for (const char* kind : {"pomdp", "dialogue"}) {
    const fs::path folder = fs::path(SAPHARI_SOURCE_DIR) / "tests/bad-input" / kind;
    if (!fs::exists(folder)) continue;
    for (const auto& entry : fs::directory_iterator(folder)) {
      const std::string name = entry.path().filename().string();
      if (!name.ends_with(".expected")) continue;
      const std::string input = std::string("tests/bad-input/") + kind + "/" + name.substr(0, name.size() - 9);
      const std::string flags = fs::exists(fs::path(SAPHARI_SOURCE_DIR) / (input + ".flags"))
                                    ? read_file(fs::path(SAPHARI_SOURCE_DIR) / (input + ".flags"))
                                    : "";
      const std::string policy = scratch("out.policy");
      ToolRun run = dialogue_solve("solve " + input + " -o " + policy + " " + flags.substr(0, flags.find('\n')));
      EXPECT_EQ(run.status, 30) << input;
      EXPECT_EQ(run.err, read_file(entry.path())) << input;
      EXPECT_FALSE(fs::exists(policy)) << input << ": no output file on bad input";
      ++cases;
    }
  }
  EXPECT_GE(cases, 6);
  EXPECT_EQ(scratch_files(), 3u) << "only stdin, stdout and stderr";
}

TEST_F(DialogueSolveCli, RejectsTheMalformedBenchmarksWithTheirLocation) {
  if (!fs::exists(benchmarks)) GTEST_SKIP() << "benchmark data absent: " << benchmarks;
  for (const char* file : {"ejs4.POMDP", "ejs5.POMDP", "ejs6.POMDP", "ejs7.POMDP"}) {
    ToolRun run = dialogue_solve("solve " + benchmarks + file + " -o " + scratch("p"));
    EXPECT_EQ(run.status, 30) << file;
    EXPECT_EQ(run.err,
              benchmarks + file + ":3:9: error: expected 'reward' or 'cost' after 'values:', found 'rewards'\n");
  }
}

TEST_F(DialogueSolveCli, SolvesTigerToThePrecisionWritesAPolicyAndSaysSo) {
  if (!fs::exists(benchmarks)) GTEST_SKIP() << "benchmark data absent: " << benchmarks;
  ToolRun run = dialogue_solve("solve " + benchmarks + "Tiger.pomdp --precision 0.01 -o " + scratch("tiger.policy"));
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err.rfind("dialogue-solve: converged: lower 19.3", 0), 0u) << run.err;
  const std::string policy = read_file(scratch("tiger.policy"));
  EXPECT_EQ(policy.rfind("# saphari-policy 1 dialogue-solve ", 0), 0u);
  EXPECT_NE(policy.find("\nactions 3 listen open-left open-right\n"), std::string::npos) << policy;
  EXPECT_NE(policy.find("\nvector listen "), std::string::npos);
}

TEST_F(DialogueSolveCli, SameModelSameSeedSameBytes) {
  for (int k = 0; k < 2; ++k) {
    ToolRun run = dialogue_solve("solve " + airbus_dialogue + airbus_budget + " --seed 3 -q -o " +
                                 scratch("p" + std::to_string(k)));
    ASSERT_EQ(run.status, 20) << run.err;
    EXPECT_EQ(run.err, "");
  }
  EXPECT_EQ(read_file(scratch("p0")), read_file(scratch("p1")));
}

TEST_F(DialogueSolveCli, ExitsWith20AtTheTrialLimitAndStillWritesThePolicy) {
  if (!fs::exists(benchmarks)) GTEST_SKIP() << "benchmark data absent: " << benchmarks;
  ToolRun run =
      dialogue_solve("solve " + benchmarks + "Hallway.pomdp --precision 0 --max-trials 2 -o " + scratch("h.policy"));
  EXPECT_EQ(run.status, 20) << run.err;
  EXPECT_EQ(run.err.rfind("dialogue-solve: trial limit: lower ", 0), 0u) << run.err;
  EXPECT_NE(read_file(scratch("h.policy")).find(" trial-limit\n"), std::string::npos);
}

TEST_F(DialogueSolveCli, WritesPomdpSolvesAlphaFormat) {
  if (!fs::exists(benchmarks)) GTEST_SKIP() << "benchmark data absent: " << benchmarks;
  ToolRun run = dialogue_solve("solve " + benchmarks + "Tiger.pomdp --format alpha -q");
  EXPECT_EQ(run.status, 0) << run.err;
  std::istringstream lines(run.out);
  std::string action, values, blank;
  std::getline(lines, action);
  std::getline(lines, values);
  std::getline(lines, blank);
  EXPECT_TRUE(action == "0" || action == "1" || action == "2") << action;
  EXPECT_EQ(std::count(values.begin(), values.end(), ' '), 1) << values;
  EXPECT_EQ(blank, "");
}

TEST_F(DialogueSolveCli, CompiledDialogueReadsBackAsTheSameProblem) {
  ToolRun compile = dialogue_solve("compile " + airbus_dialogue + " -o " + scratch("airbus.pomdp"));
  ASSERT_EQ(compile.status, 0) << compile.err;
  ToolRun from_toml = dialogue_solve("solve " + airbus_dialogue + airbus_budget + " -q -o " + scratch("a.policy"));
  ToolRun from_pomdp =
      dialogue_solve("solve " + scratch("airbus.pomdp") + airbus_budget + " -q -o " + scratch("b.policy"));
  ASSERT_EQ(from_toml.status, 20) << from_toml.err;
  ASSERT_EQ(from_pomdp.status, 20) << from_pomdp.err;
  EXPECT_EQ(read_file(scratch("a.policy")), read_file(scratch("b.policy")));
}

TEST_F(DialogueSolveCli, SimulatesAPolicyWithAnIntervalThatHoldsItsBounds) {
  if (!fs::exists(benchmarks)) GTEST_SKIP() << "benchmark data absent: " << benchmarks;
  const std::string model = benchmarks + "tiger.95.POMDP";
  ASSERT_EQ(dialogue_solve("solve " + model + " -q -o " + scratch("t.policy")).status, 0);
  ToolRun run = dialogue_solve("simulate " + model + " " + scratch("t.policy") + " --runs 4000 --seed 5 -q");
  ASSERT_EQ(run.status, 0) << run.err;
  std::istringstream lines(run.out);
  std::string line;
  double low = 0, high = 0;
  while (std::getline(lines, line))
    if (line.rfind("confidence-95 ", 0) == 0) std::istringstream(line.substr(14)) >> low >> high;
  EXPECT_LT(low, 19.3714);
  EXPECT_GT(high, 19.3714);
}

TEST_F(DialogueSolveCli, RefusesAPolicyOfAnotherModelWith30) {
  if (!fs::exists(benchmarks)) GTEST_SKIP() << "benchmark data absent: " << benchmarks;
  ASSERT_EQ(dialogue_solve("solve " + benchmarks + "Tiger.pomdp -q -o " + scratch("t.policy")).status, 0);
  ToolRun run = dialogue_solve("graph " + benchmarks + "1d.POMDP " + scratch("t.policy") + " -o " + scratch("g.dot"));
  EXPECT_EQ(run.status, 30);
  EXPECT_NE(run.err.find("error: the policy was solved for another model"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(scratch("g.dot")));
}

TEST_F(DialogueSolveCli, DrawsTheAirbusPolicyGraph) {
  ASSERT_EQ(dialogue_solve("solve " + airbus_dialogue + airbus_budget + " -q -o " + scratch("a.policy")).status, 20);
  ToolRun run = dialogue_solve("graph " + airbus_dialogue + " " + scratch("a.policy"));
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out.rfind("digraph policy {", 0), 0u);
  EXPECT_NE(run.out.find("execute/"), std::string::npos) << run.out;
}

TEST_F(DialogueSolveCli, SolvesADiscountOfOneOnlyWithAHorizon) {
  if (!fs::exists(benchmarks)) GTEST_SKIP() << "benchmark data absent: " << benchmarks;
  ToolRun refused = dialogue_solve("solve " + benchmarks + "concert.POMDP -o " + scratch("c.policy"));
  EXPECT_EQ(refused.status, 30);
  EXPECT_NE(refused.err.find("error: discount 1 needs a finite horizon (--horizon N)"), std::string::npos)
      << refused.err;
  ToolRun solved = dialogue_solve("solve " + benchmarks + "concert.POMDP --horizon 5 -q -o " + scratch("c.policy"));
  EXPECT_EQ(solved.status, 0) << solved.err;
  EXPECT_NE(read_file(scratch("c.policy")).find("@4 "), std::string::npos);
}

TEST_F(DialogueSolveCli, RefusesUnknownFlagsAndBadValuesWith31) {
  EXPECT_EQ(dialogue_solve("solve " + airbus_dialogue + " --bogus").status, 31);
  EXPECT_EQ(dialogue_solve("solve " + airbus_dialogue + " --precision much").status, 31);
  EXPECT_EQ(dialogue_solve("solve " + airbus_dialogue + " --format xml").status, 31);
  EXPECT_EQ(dialogue_solve("").status, 31);
}

// compile writes the model as it is, graph draws without drawing anything at random, and only solve reports
// progress: the flags they would ignore are neither listed nor taken.
TEST_F(DialogueSolveCli, EachSubcommandTakesOnlyTheFlagsItUses) {
  const std::string policy = " " + scratch("p.policy");
  const std::vector<std::pair<std::string, std::string>> ignored{
      {"compile " + airbus_dialogue, "--horizon 3"}, {"compile " + airbus_dialogue, "--seed 1"},
      {"compile " + airbus_dialogue, "-v"},          {"simulate " + airbus_dialogue + policy, "-v"},
      {"graph " + airbus_dialogue + policy, "-v"},   {"graph " + airbus_dialogue + policy, "--seed 1"}};
  for (const auto& [command, flag] : ignored) {
    ToolRun run = dialogue_solve(command + " " + flag);
    EXPECT_EQ(run.status, 31) << command << " " << flag << "\n" << run.err;
    const std::string subcommand = command.substr(0, command.find(' '));
    const std::string name = flag.substr(0, flag.find(' '));
    ToolRun help = dialogue_solve(subcommand + " --help");
    EXPECT_EQ(help.out.find("  " + name + " "), std::string::npos) << subcommand << " lists " << name << help.out;
    EXPECT_EQ(help.out.find("  " + name + ","), std::string::npos) << subcommand << " lists " << name << help.out;
  }
  EXPECT_EQ(scratch_files(), 3u) << "nothing written";
}

TEST_F(DialogueSolveCli, RefusesAnOutputItCannotWriteWith31) {
  ToolRun run = dialogue_solve("solve " + airbus_dialogue + airbus_budget + " -o /nonexistent/dir/p.policy");
  EXPECT_EQ(run.status, 31);
}

TEST_F(DialogueSolveCli, PrintsItsVersion) {
  ToolRun run = dialogue_solve("--version");
  EXPECT_EQ(run.status, 0);
  EXPECT_EQ(run.out.rfind("dialogue-solve ", 0), 0u);
}

}  // namespace
