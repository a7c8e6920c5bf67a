#include "saphari/pomdp/policy.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "saphari/core/file_header.hpp"
#include "tiger.hpp"

namespace saphari::pomdp {
namespace {

using testing::tiger;
using testing::tiger_value;

const std::string header = core::header_line({"saphari-policy", 1, "dialogue-solve", "0.1.0", 7}, "#");

Policy solved_tiger() { return make_policy(tiger(), solve(tiger(), {.precision = 1e-3})); }

std::string written(const Policy& policy) {
  std::ostringstream out;
  write_policy(out, policy, header);
  return out.str();
}

std::string read_error(const std::string& text) {
  std::istringstream in(text);
  try {
    read_policy(in, "p.policy");
  } catch (const core::InputError& error) {
    return core::format(error.diagnostic());
  }
  return "no error";
}

TEST(Policy, WritesTheHeaderNamesBoundsAndOneLabelledLinePerVector) {
  const Policy policy = solved_tiger();
  const std::string text = written(policy);
  std::istringstream lines(text);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "# saphari-policy 1 dialogue-solve 0.1.0 seed=7");
  std::getline(lines, line);
  EXPECT_EQ(line, "states 2 tiger-left tiger-right");
  std::getline(lines, line);
  EXPECT_EQ(line, "actions 3 listen open-left open-right");
  std::getline(lines, line);
  EXPECT_EQ(line, "observations 2 tiger-left tiger-right");
  std::getline(lines, line);
  EXPECT_EQ(line, "discount 0.95");
  std::getline(lines, line);
  EXPECT_EQ(line.rfind("bounds 19.37", 0), 0u) << line;
  EXPECT_NE(line.find(" converged"), std::string::npos) << line;
  std::getline(lines, line);
  EXPECT_EQ(line, "vectors " + std::to_string(policy.vectors.size()));
  std::size_t vector_lines = 0;
  while (std::getline(lines, line)) vector_lines += line.rfind("vector ", 0) == 0;
  EXPECT_EQ(vector_lines, policy.vectors.size());
}

TEST(Policy, ReadsBackWhatItWrites) {
  const Policy policy = solved_tiger();
  std::istringstream in(written(policy));
  const Policy read = read_policy(in, "tiger.policy");
  EXPECT_EQ(read.states, policy.states);
  EXPECT_EQ(read.actions, policy.actions);
  ASSERT_EQ(read.vectors.size(), policy.vectors.size());
  for (std::size_t i = 0; i < read.vectors.size(); ++i) {
    EXPECT_EQ(read.vectors[i].action, policy.vectors[i].action);
    EXPECT_TRUE(read.vectors[i].values.isApprox(policy.vectors[i].values, 1e-9));
  }
  EXPECT_NEAR(read.lower, policy.lower, 1e-8);
  EXPECT_EQ(written(read), written(policy));
}

TEST(Policy, ListensFirstAndOpensTheDoorAwayFromASureTiger) {
  const Policy policy = solved_tiger();
  EXPECT_EQ(policy.actions[policy.action(Vector::Constant(2, 0.5))], "listen");
  Vector surely_left(2);
  surely_left << 0.99, 0.01;
  EXPECT_EQ(policy.actions[policy.action(surely_left)], "open-right");
}

TEST(Policy, WritesPomdpSolvesAlphaFormat) {
  Policy policy = solved_tiger();
  policy.vectors.resize(1);
  policy.vectors[0].values << 1.5, -2;
  policy.vectors[0].action = 2;
  std::ostringstream out;
  write_alpha(out, policy);
  EXPECT_EQ(out.str(), "2\n1.5 -2\n\n");
}

TEST(Policy, RefusesAnotherFormatWithItsLocation) {
  EXPECT_EQ(read_error(";; saphari-plan 2 hatp-plan 0.1.0 seed=0\n").substr(0, 20), "p.policy:1:1: error:");
}

TEST(Policy, ReportsAnUnknownActionAtItsColumn) {
  std::string text = written(solved_tiger());
  const std::size_t at = text.find("vector listen");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 13, "vector jump");
  const std::size_t line =
      static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n')) + 1;
  EXPECT_EQ(read_error(text), "p.policy:" + std::to_string(line) + ":8: error: unknown action 'jump'");
}

TEST(Policy, ReportsAVectorOfTheWrongLength) {
  const std::string text = header +
                           "\nstates 2 a b\nactions 1 x\nobservations 1 o\ndiscount 0.9\nbounds 1 2 converged\n"
                           "vectors 1\nvector x 1 2 3\n";
  EXPECT_EQ(read_error(text), "p.policy:8:14: error: a vector needs 2 values, one per state; this one has 3");
}

TEST(Policy, ReportsATruncatedFile) {
  const std::string text =
      header +
      "\nstates 2 a b\nactions 1 x\nobservations 1 o\ndiscount 0.9\nbounds 1 2 converged\nvectors 2\nvector x 1 2\n";
  EXPECT_EQ(read_error(text), "p.policy:9:1: error: the policy ends before its 'vector' line");
}

TEST(Policy, RefusesACountLargerThanTheFile) {
  const std::string text = header + "\nstates 99999999999 a b\n";
  EXPECT_EQ(read_error(text),
            "p.policy:2:8: error: the count 99999999999 is larger than " + std::to_string((text.size()) / 2 + 1));
}

TEST(Policy, RefusesAPolicyForAnotherModel) {
  Policy policy = solved_tiger();
  policy.actions[1] = "open-door";
  try {
    check_policy_matches(policy, tiger(), "tiger.policy");
    FAIL() << "no error";
  } catch (const core::InputError& error) {
    EXPECT_EQ(error.diagnostic().message,
              "the policy was solved for another model: its actions 1 is 'open-door', the model's is 'open-left'");
  }
}

TEST(Simulation, MeanDiscountedRewardOfTheTigerPolicyBracketsItsValue) {
  const Policy policy = solved_tiger();
  const SimulationResult result = simulate(tiger(), policy, {.runs = 4000, .seed = 3});
  EXPECT_EQ(result.runs, 4000u);
  EXPECT_LT(result.confidence_low, tiger_value);
  EXPECT_GT(result.confidence_high, tiger_value);
  EXPECT_LT(result.confidence_high - result.confidence_low, 2.0);
}

TEST(Simulation, SameSeedSameResultAndAnotherSeedAnother) {
  const Policy policy = solved_tiger();
  const SimulationResult a = simulate(tiger(), policy, {.runs = 200, .seed = 1});
  const SimulationResult b = simulate(tiger(), policy, {.runs = 200, .seed = 1});
  const SimulationResult c = simulate(tiger(), policy, {.runs = 200, .seed = 2});
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_NE(a.mean, c.mean);
}

TEST(PolicyGraph, ListensUntilSureThenOpensTheOtherDoor) {
  std::ostringstream out;
  write_policy_graph(out, tiger(), solved_tiger(), {});
  const std::string dot = out.str();
  EXPECT_EQ(dot.rfind("digraph policy {", 0), 0u);
  EXPECT_NE(dot.find("n0 [label=\"listen\", penwidth=2];"), std::string::npos) << dot;
  EXPECT_NE(dot.find("[label=\"open-left\"]"), std::string::npos) << dot;
  EXPECT_NE(dot.find("[label=\"open-right\"]"), std::string::npos) << dot;
  EXPECT_NE(dot.find("n0 -> n"), std::string::npos) << dot;
}

// After an open, both observations lead back to listening: one edge carries both, one per line of its label.
// In a quoted DOT string \n is a line break; \\n (the backslash escaped) is drawn as the characters \ and n.
TEST(PolicyGraph, LabelsAMergedEdgeWithOneObservationPerLine) {
  std::ostringstream out;
  write_policy_graph(out, tiger(), solved_tiger(), {});
  const std::string dot = out.str();
  EXPECT_NE(dot.find(" [label=\"tiger-left\\ntiger-right\"];"), std::string::npos) << dot;
  EXPECT_EQ(dot.find("\\\\"), std::string::npos) << "no escaped backslash in the labels:\n" << dot;
}

}  // namespace
}  // namespace saphari::pomdp
