// A new user's own task, end to end, as the README's "Your own task" walks it (issue 21): a domain none of the
// shipped ones (tests/data/kitchen), planned, its LTM and its world written by hatp-plan, the world's human
// script uncommented, checked, run, and the trace checked and summarised; the human's pour, a domain action of
// the user's own, is done and seen done.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "cli_test.hpp"
#include "test_paths.hpp"

namespace {

using saphari::test::read_file;
using saphari::test::ToolRun;

// What the user edits: the emitted world's commented [[script]] entries, uncommented (each block runs from
// `# [[script]]` to the first line that is no `# key = value`).
std::string uncomment_script(const std::string& world) {
  std::istringstream in(world);
  std::string out;
  bool in_entry = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "# [[script]]") in_entry = true;
    const bool setting = line.rfind("# ", 0) == 0 && (line == "# [[script]]" || line.find(" = ") != std::string::npos);
    if (in_entry && setting) {
      line = line.substr(2);
    } else {
      in_entry = false;
    }
    out += line + '\n';
  }
  return out;
}

class NewUser : public saphari::test::CliTest {
 protected:
  ToolRun hatp_plan(const std::string& arguments) { return run(HATP_PLAN_EXECUTABLE, arguments); }
  ToolRun wm_run(const std::string& arguments) { return run(WM_RUN_EXECUTABLE, arguments); }
  ToolRun trace_replay(const std::string& arguments) { return run(TRACE_REPLAY_EXECUTABLE, arguments); }
};

TEST_F(NewUser, BringsTheirOwnTaskFromHddlToAnAchievedRunWithAHumanStepOfTheirOwnDomain) {
  const std::string files = "tests/data/kitchen/domain.hddl tests/data/kitchen/p1.hddl";
  ASSERT_EQ(hatp_plan(files + " -o " + scratch("p1.plan")).status, 0);
  ASSERT_EQ(hatp_plan(files + " --emit-ltm -o " + scratch("ltm.pl")).status, 0);
  ASSERT_EQ(hatp_plan(files + " --emit-world -o " + scratch("emitted.world.toml")).status, 0);
  {
    std::ofstream world(scratch("p1.world.toml"));
    world << uncomment_script(read_file(scratch("emitted.world.toml")));
  }
  const std::string scenario = "--ltm " + scratch("ltm.pl") +
                               " --domain tests/data/kitchen/domain.hddl --problem tests/data/kitchen/p1.hddl --plan " +
                               scratch("p1.plan") + " --world " + scratch("p1.world.toml");
  const ToolRun check = wm_run(scenario + " --check");
  EXPECT_EQ(check.status, 0) << check.err;
  const ToolRun run_ = wm_run(scenario + " --seed 1 -o " + scratch("run.trace"));
  ASSERT_EQ(run_.status, 0) << run_.err;
  const ToolRun checked = trace_replay("check " + scratch("run.trace"));
  EXPECT_EQ(checked.status, 0) << checked.out << checked.err;
  const ToolRun summary = trace_replay("summary " + scratch("run.trace"));
  EXPECT_EQ(summary.status, 0) << summary.err;
  EXPECT_NE(summary.out.find("achieved"), std::string::npos) << summary.out;
  EXPECT_NE(summary.out.find("open(robot1,drawer)"), std::string::npos) << "the robot's own domain action\n"
                                                                        << summary.out;
  EXPECT_NE(summary.out.find("pour(human1,cup1,teabag,counter)"), std::string::npos)
      << "the human's domain action, observed\n"
      << summary.out;
  EXPECT_NE(read_file(scratch("run.trace")).find(R"("what":"performed","arguments":["pour","human1","cup1")"),
            std::string::npos);
}

// The user forgot to uncomment the human's script: the human never takes the cup, and wm-run says so without -v.
TEST_F(NewUser, WhoRunsTheDraftWorldUneditedIsToldWhatTheRunWaitedFor) {
  const std::string files = "tests/data/kitchen/domain.hddl tests/data/kitchen/p1.hddl";
  ASSERT_EQ(hatp_plan(files + " -o " + scratch("p1.plan")).status, 0);
  ASSERT_EQ(hatp_plan(files + " --emit-ltm -o " + scratch("ltm.pl")).status, 0);
  ASSERT_EQ(hatp_plan(files + " --emit-world -o " + scratch("p1.world.toml")).status, 0);
  const ToolRun run_ = wm_run("--ltm " + scratch("ltm.pl") + " --domain tests/data/kitchen/domain.hddl --problem " +
                              "tests/data/kitchen/p1.hddl --plan " + scratch("p1.plan") + " --world " +
                              scratch("p1.world.toml") + " -o " + scratch("run.trace"));
  EXPECT_EQ(run_.status, 10);
  EXPECT_NE(run_.err.find("it waited for plan step p1:3 handover(robot1,cup1,human1): dispatched at "),
            std::string::npos)
      << run_.err;
  EXPECT_NE(run_.err.find("still running (a hand-over waits for human1 to take part)"), std::string::npos) << run_.err;
}

}  // namespace
