// wm-run as a user runs it: exit statuses, diagnostics on stderr, traces written or not (man/wm-run.1).

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_test.hpp"
#include "test_paths.hpp"

namespace {

namespace fs = std::filesystem;
using saphari::test::read_file;
using saphari::test::ToolRun;

// Every line of a trace but its header (which names the batch's trials): the trials' events.
std::vector<std::string> trial_lines(const std::string& trace) {
  std::vector<std::string> lines;
  std::istringstream in(trace);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (!header) lines.push_back(line);
    header = false;
  }
  return lines;
}

const std::string ltm = "domains/pick-carry-place/ltm.pl";
const std::string red = "tests/golden/plans/pick-carry-place-red.plan";
const std::string blue = "tests/golden/plans/pick-carry-place-blue.plan";
const std::string world = "domains/pick-carry-place/world.toml";
const std::string config = "domains/pick-carry-place/executive.toml";
const std::string data = "tests/data/wm-run/";

// The §3 command of the man page's first example, with other files where a test swaps one.
std::string scenario(const std::string& ltm_file = ltm, const std::string& red_plan = red,
                     const std::string& world_file = world, const std::string& config_file = config) {
  return "--ltm " + ltm_file + " --plan " + red_plan + " --plan " + blue + " --world " + world_file + " --config " +
         config_file;
}

class WmRunCli : public saphari::test::CliTest {
 protected:
  ToolRun wm_run(const std::string& arguments) { return run(WM_RUN_EXECUTABLE, arguments); }
  ToolRun trace_replay(const std::string& arguments) { return run(TRACE_REPLAY_EXECUTABLE, arguments); }

  // Exit 30, a diagnostic `file:line:col: error: ` naming `file` first (at `line:col` when given), and no trace
  // (nor a temporary) left.
  void expect_bad_input(const std::string& arguments, const std::string& file, const std::string& at = "") {
    std::string trace = scratch("run.trace");
    ToolRun result = wm_run(arguments + " --seed 1 -o " + trace);
    EXPECT_EQ(result.status, 30) << result.err;
    std::regex diagnostic("^" + std::regex_replace(file, std::regex(R"([.+])"), R"(\$&)") + ":" +
                          (at.empty() ? std::string("[1-9][0-9]*:[1-9][0-9]*") : at) + ": error: ");
    EXPECT_TRUE(std::regex_search(result.err, diagnostic))
        << "wanted " << file << ":" << (at.empty() ? "LINE:COL" : at) << ": error: ..., got\n"
        << result.err;
    EXPECT_FALSE(fs::exists(trace)) << "no trace on bad input";
    EXPECT_EQ(std::distance(fs::directory_iterator(scratch_), fs::directory_iterator()), 3)
        << "only stdin, stdout and stderr in the scratch folder";
  }
};

TEST_F(WmRunCli, ListsTheBehavioursAndExitsWith0) {
  ToolRun result = wm_run("--list-behaviours");
  EXPECT_EQ(result.status, 0) << result.err;
  for (const char* name : {"go", "pick", "place", "give", "receive", "avoid"}) {
    std::regex line(std::string("(^|\n)") + name + "[( ]");
    EXPECT_TRUE(std::regex_search(result.out, line)) << name << " is not listed:\n" << result.out;
  }
}

TEST_F(WmRunCli, PrintsItsHelpAndExitsWith0) {
  ToolRun result = wm_run("--help");
  EXPECT_EQ(result.status, 0) << result.err;
  for (const char* flag : {"--ltm", "--plan", "--world", "--trials", "--trial-range", "--events", "--metrics"}) {
    EXPECT_NE(result.out.find(flag), std::string::npos) << flag;
  }
}

TEST_F(WmRunCli, WithoutAWorldIsBadUsage31) {
  ToolRun result = wm_run("--ltm " + ltm + " --plan " + red + " -o " + scratch("run.trace"));
  EXPECT_EQ(result.status, 31) << result.err;
  EXPECT_NE(result.err.find("--world"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(scratch("run.trace")));
}

TEST_F(WmRunCli, AnUnknownParameterOfSetIsBadUsage31NamingTheNearest) {
  ToolRun result = wm_run(scenario() + " --set plan_ordr=0.5 -o " + scratch("run.trace"));
  EXPECT_EQ(result.status, 31) << result.err;
  EXPECT_EQ(result.err, "wm-run: unknown parameter 'plan_ordr' (did you mean 'plan_order'?)\n");
  EXPECT_FALSE(fs::exists(scratch("run.trace")));
}

TEST_F(WmRunCli, GivesTheSameBytesOnTwoRunsWithTheSameSeed) {
  ToolRun first = wm_run(scenario() + " --trials 2 --seed 1 -o " + scratch("first.trace"));
  ToolRun second = wm_run(scenario() + " --trials 2 --seed 1 -o " + scratch("second.trace"));
  ASSERT_EQ(first.status, 0) << first.err;
  ASSERT_EQ(second.status, 0) << second.err;
  std::string trace = read_file(scratch("first.trace"));
  EXPECT_EQ(trace.rfind("{\"event\":\"header\",\"format\":\"saphari-trace\"", 0), 0u);
  EXPECT_NE(trace.find("\"event\":\"decision\""), std::string::npos);
  EXPECT_EQ(trace, read_file(scratch("second.trace")));
}

TEST_F(WmRunCli, ABatchSplitByTrialRangeEqualsTheWholeBatch) {
  const std::string run = scenario() + " --seed 1 --events decisions";
  ASSERT_EQ(wm_run(run + " --trials 4 -o " + scratch("whole.trace")).status, 0);
  ASSERT_EQ(wm_run(run + " --trial-range 0:2 -o " + scratch("a.trace")).status, 0);
  ASSERT_EQ(wm_run(run + " --trial-range 2:4 -o " + scratch("b.trace")).status, 0);

  std::vector<std::string> whole = trial_lines(read_file(scratch("whole.trace")));
  std::vector<std::string> parts = trial_lines(read_file(scratch("a.trace")));
  std::vector<std::string> b = trial_lines(read_file(scratch("b.trace")));
  parts.insert(parts.end(), b.begin(), b.end());
  EXPECT_FALSE(whole.empty());
  EXPECT_EQ(whole, parts);

  ToolRun whole_table = trace_replay("metrics " + scratch("whole.trace"));
  ToolRun parts_table = trace_replay("metrics " + scratch("b.trace") + " " + scratch("a.trace"));
  EXPECT_EQ(whole_table.status, 0) << whole_table.err;
  EXPECT_EQ(parts_table.status, 0) << parts_table.err;
  EXPECT_NE(whole_table.out.find("accuracy"), std::string::npos) << whole_table.out;
  EXPECT_EQ(whole_table.out, parts_table.out);
}

TEST_F(WmRunCli, PrintsTheMetricsTableWithMetrics) {
  ToolRun result = wm_run(scenario() + " --trials 2 --seed 1 --events decisions --metrics -o " + scratch("run.trace"));
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_NE(result.out.find("accuracy"), std::string::npos) << result.out;
  EXPECT_TRUE(fs::exists(scratch("run.trace")));
  // The table is the one trace-replay computes from the trace.
  ToolRun replayed = trace_replay("metrics " + scratch("run.trace"));
  EXPECT_EQ(replayed.status, 0) << replayed.err;
  EXPECT_EQ(result.out, replayed.out);
}

TEST_F(WmRunCli, RefusesAPlanForAnotherProblemNamingBothFiles) {
  const std::string airbus =
      "--ltm domains/airbus/ltm.pl --domain domains/airbus/domain.hddl --problem "
      "problems/airbus/p1.hddl --world problems/airbus/p1-nominal.world.toml";
  expect_bad_input(airbus + " --plan tests/golden/plans/airbus-p2-optimal.plan",
                   "tests/golden/plans/airbus-p2-optimal.plan", "3:1");
  ToolRun result = wm_run(airbus + " --plan tests/golden/plans/airbus-p2-optimal.plan -o " + scratch("x.trace"));
  EXPECT_NE(result.err.find("problems/airbus/p1.hddl: note: problem 'airbus-p1' is defined here"), std::string::npos)
      << result.err;
}

TEST_F(WmRunCli, RefusesAWorldThingTheProblemDoesNotKnow) {
  expect_bad_input(
      "--ltm domains/airbus/ltm.pl --domain domains/airbus/domain.hddl --problem problems/airbus/p1.hddl "
      "--world problems/airbus/p2-nominal.world.toml --plan tests/golden/plans/airbus-p1-optimal.plan",
      "problems/airbus/p2-nominal.world.toml", "20:1");
}

TEST_F(WmRunCli, RefusesMalformedTomlInTheWorldAtTomlsLocation) {
  expect_bad_input(scenario(ltm, red, data + "malformed.world.toml"), data + "malformed.world.toml", "2:5");
}

TEST_F(WmRunCli, RefusesAWorldObjectOutsideTheMap) {
  expect_bad_input("--ltm " + ltm + " --world " + data + "outside-map.world.toml", data + "outside-map.world.toml",
                   "14:5");
}

TEST_F(WmRunCli, RefusesAnLtmWithAPrologSyntaxError) {
  expect_bad_input(scenario(data + "syntax-error.ltm.pl"), data + "syntax-error.ltm.pl", "7:34");
}

TEST_F(WmRunCli, RefusesAPlanActionThatIsNeitherABehaviourNorAnLtmPrimitive) {
  expect_bad_input(scenario(ltm, data + "unknown-action.plan"), data + "unknown-action.plan", "12:1");
  EXPECT_NE(read_file(scratch("stderr")).find("grab"), std::string::npos);
}

TEST_F(WmRunCli, RefusesAPlanActionNamingALocationTheWorldLacks) {
  expect_bad_input(scenario(ltm, data + "unknown-location.plan"), data + "unknown-location.plan", "13:1");
  EXPECT_NE(read_file(scratch("stderr")).find("'dock'"), std::string::npos);
}

TEST_F(WmRunCli, RefusesAnExecutiveValueThatIsNoNumber) {
  expect_bad_input(scenario(ltm, red, world, data + "bad-value.executive.toml"), data + "bad-value.executive.toml",
                   "3:7");
  EXPECT_NE(read_file(scratch("stderr")).find("k_p"), std::string::npos);
}

// The releaser is read when its node is allocated, at the start of a trial, after the trace was opened: it must
// still vanish.
TEST_F(WmRunCli, RefusesANumberAsReleaserInAnLtmSchemaWith30AndWritesNoTrace) {
  std::string trace = scratch("run.trace");
  ToolRun result = wm_run(scenario(data + "bad-releaser.ltm.pl") + " --seed 1 -o " + trace);
  EXPECT_EQ(result.status, 30) << result.err;
  EXPECT_NE(result.err.find("error: malformed releaser literal 3"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(trace));
  EXPECT_EQ(std::distance(fs::directory_iterator(scratch_), fs::directory_iterator()), 3);
}

TEST_F(WmRunCli, RefusesANumberAsReleaserInAnLtmSchemaAtItsFileAndLine) {
  // The sub-schema is on line 19 of its clause at line 18: either position names the file at fault.
  expect_bad_input(scenario(data + "bad-releaser.ltm.pl"), data + "bad-releaser.ltm.pl");
}

// The dialogue (domains/airbus/dialogue.toml) and its golden policy, in the Airbus world.
const std::string dialogue_run =
    "--ltm domains/airbus/ltm.pl --config domains/airbus/executive.toml --dialogue domains/airbus/dialogue.toml "
    "--policy tests/golden/policies/airbus-dialogue.policy";

std::vector<std::string> lines_with(const std::string& text, const std::string& what) {
  std::vector<std::string> found;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.find(what) != std::string::npos) found.push_back(line);
  return found;
}

TEST_F(WmRunCli, AClarificationQuestionLeadsToTheRightTaskWhichTheRobotDoes) {
  ToolRun result =
      wm_run(dialogue_run + " --world problems/airbus/dialogue-clarify.world.toml --seed 1 -o " + scratch("run.trace"));
  ASSERT_EQ(result.status, 0) << result.err;
  const std::string trace = read_file(scratch("run.trace"));
  const std::vector<std::string> moves = lines_with(trace, "\"event\":\"dialogue\"");
  ASSERT_EQ(moves.size(), 4u) << trace;
  // Unclear speech: the policy asks rather than guess between the two brackets.
  EXPECT_NE(moves[1].find("\"heard\":\"speech=bring-bracket-1,conf=low,point=none\""), std::string::npos);
  EXPECT_NE(moves[1].find("\"move\":\"ask\""), std::string::npos) << moves[1];
  // Said again clearly, with pointing: executed, and the task is in the WM.
  EXPECT_NE(moves[2].find("\"move\":\"execute/bring-bracket-1\",\"task\":\"bring(bracket1,human1)\""),
            std::string::npos)
      << moves[2];
  EXPECT_EQ(lines_with(trace, "\"kind\":\"goal\",\"detail\":\"bring(bracket1,human1)\"").size(), 1u);
  EXPECT_EQ(lines_with(trace, "\"event\":\"dispatch\"").size(), 2u);
  EXPECT_EQ(lines_with(trace, "give(bracket1,human1)").empty(), false);
  EXPECT_NE(trace.find("\"outcome\":\"achieved\""), std::string::npos);
  ToolRun check = trace_replay("check " + scratch("run.trace"));
  EXPECT_EQ(check.status, 0) << check.err;
}

TEST_F(WmRunCli, StopHeardInTheDialogueRemovesTheTaskItAskedFor) {
  ToolRun result =
      wm_run(dialogue_run + " --world " + data + "dialogue-stop.world.toml --seed 1 -o " + scratch("run.trace"));
  ASSERT_EQ(result.status, 0) << result.err;
  const std::string trace = read_file(scratch("run.trace"));
  EXPECT_EQ(lines_with(trace, "\"move\":\"execute/stop\"").size(), 1u) << trace;
  const std::vector<std::string> removed = lines_with(trace, "stopped by the dialogue");
  ASSERT_FALSE(removed.empty()) << trace;
  EXPECT_NE(removed[0].find("bring('glue-bottle',human1)"), std::string::npos) << removed[0];
}

TEST_F(WmRunCli, RefusesAWorldTurnOnAChannelTheDialogueLacksAtTheEntry) {
  expect_bad_input(dialogue_run + " --world " + data + "unknown-channel.world.toml",
                   data + "unknown-channel.world.toml", "62:1");
  EXPECT_NE(read_file(scratch("stderr")).find("error: the dialogue has no channel 'gaze'"), std::string::npos);
}

TEST_F(WmRunCli, RefusesAWorldTurnWithAValueTheDialogueCannotHear) {
  expect_bad_input(dialogue_run + " --world " + data + "unknown-value.world.toml", data + "unknown-value.world.toml",
                   "62:1");
  EXPECT_NE(read_file(scratch("stderr")).find("error: channel 'speech' of the dialogue has no value 'bring-coffee'"),
            std::string::npos);
}

TEST_F(WmRunCli, RefusesAPolicyOfAnotherModel) {
  expect_bad_input(
      "--ltm domains/airbus/ltm.pl --dialogue domains/airbus/dialogue.toml --policy tests/golden/policies/tiger.policy "
      "--world problems/airbus/dialogue-clarify.world.toml",
      "tests/golden/policies/tiger.policy", "");
}

TEST_F(WmRunCli, RefusesAnIntentWhoseTaskTheLtmCannotDoAtTheIntent) {
  expect_bad_input(
      "--ltm domains/airbus/ltm.pl --dialogue tests/bad-input/dialogue/unknown-task.toml --policy "
      "tests/golden/policies/tiger.policy --world problems/airbus/dialogue-clarify.world.toml",
      "tests/bad-input/dialogue/unknown-task.toml", "23:1");
  EXPECT_NE(read_file(scratch("stderr"))
                .find("error: intent 'clean' executes 'clean-slots'(slot2), which no schema/2 "
                      "clause of the LTM matches and no behaviour is"),
            std::string::npos)
      << read_file(scratch("stderr"));
}

// The Airbus run whose human keeps the bracket, as the golden trace has it (three replans, then failed).
const std::string hostile =
    "--ltm domains/airbus/ltm.pl --domain domains/airbus/domain.hddl --problem problems/airbus/p1.hddl --plan "
    "tests/golden/plans/airbus-p1-optimal.plan --world problems/airbus/p1-hostile.world.toml --config "
    "domains/airbus/executive.toml";

TEST_F(WmRunCli, CheckReadsEveryFileRunsNothingAndExits0) {
  ToolRun result = wm_run(scenario() + " --check -o " + scratch("run.trace"));
  EXPECT_EQ(result.status, 0) << result.err;
  EXPECT_EQ(result.err,
            "wm-run: the files read and agree: 1 LTM file, 2 plans, world domains/pick-carry-place/world.toml\n");
  EXPECT_FALSE(fs::exists(scratch("run.trace"))) << "nothing runs";
  EXPECT_EQ(wm_run(hostile + " --check").status, 0);
}

TEST_F(WmRunCli, CheckNamesEachReleaserVariableNothingWritesAtItsClauseWithTheNearestName) {
  const std::string file = data + "misspelt-variables.ltm.pl";
  ToolRun result = wm_run(scenario(file) + " --check");
  EXPECT_EQ(result.status, 30);
  EXPECT_EQ(result.err,
            file +
                ":19:1: error: the releaser of pick(R,C,From) in the schema of carry(C,To) names C.ta(From), which "
                "nothing writes: no situation assessment and no behaviour writes a variable with 'ta' (did you "
                "mean 'at'?)\n" +
                file +
                ":19:1: error: the releaser of place(R,C,To) in the schema of carry(C,To) names hnad.C, which "
                "nothing writes: no situation assessment and no behaviour writes a variable with 'hnad' (did "
                "you mean 'hand'?)\n");
}

TEST_F(WmRunCli, ListVariablesPrintsWhatSituationAssessmentWritesAndTheDomainsFacts) {
  ToolRun result = wm_run(
      "--list-variables --world problems/airbus/p1-nominal.world.toml --domain domains/airbus/domain.hddl "
      "--problem problems/airbus/p1.hddl");
  EXPECT_EQ(result.status, 0) << result.err;
  for (const char* line : {"\nrobot1.at(table) 1\n", "\n'glue-bottle'.robot1 0\n", "\nhuman1.at(work1) 1\n",
                           "\nreachable(robot1,work1) 1\n", "\ncleaned(?a-slot)    ; (cleaned ?a-slot)\n",
                           "\n?b-item.?a-agent    ; (holding ?a-agent ?b-item)\n", "\nwork1.searched\n"}) {
    EXPECT_NE(result.out.find(line), std::string::npos) << line << " in\n" << result.out;
  }
  EXPECT_EQ(wm_run("--list-variables").status, 31) << "it needs the world";
}

TEST_F(WmRunCli, ATrialThatFailsSaysWhatItWaitedForWithoutVerbose) {
  ToolRun result = wm_run(hostile + " -o " + scratch("run.trace"));
  EXPECT_EQ(result.status, 10);
  EXPECT_NE(result.err.find("wm-run: trial 0 ended failed at t="), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("; it waited for plan step replan3:1 attach(human1,bracket1,slot1,work1)"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(wm_run(hostile + " -q -o " + scratch("quiet.trace")).err, "") << "-q: errors only";
}

TEST_F(WmRunCli, ADialogueWithoutItsPolicyIsBadUsage31) {
  ToolRun result = wm_run(
      "--ltm domains/airbus/ltm.pl --dialogue domains/airbus/dialogue.toml --world "
      "problems/airbus/dialogue-clarify.world.toml -o " +
      scratch("run.trace"));
  EXPECT_EQ(result.status, 31);
  EXPECT_EQ(result.err, "wm-run: error: --dialogue and --policy go together: the policy must be the dialogue's\n");
}

}  // namespace
