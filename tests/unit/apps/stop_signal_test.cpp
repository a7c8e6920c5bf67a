// SIGINT and SIGTERM stop a long run cleanly: each tool writes what it reached, whole and atomically, and exits 20.
// The tools are started as a user starts them, signalled once they are at work, and their outputs then read.

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "cli_test.hpp"

namespace saphari {
namespace {

namespace fs = std::filesystem;

class StopSignal : public test::CliTest {
 protected:
  // Starts `executable arguments...` from the repository root, its stdout and stderr into the scratch folder.
  // Standard input is `input` when given (a FIFO the test writes), else the test's own.
  pid_t start(const std::string& executable, const std::vector<std::string>& arguments, const std::string& input = "") {
    const std::string out = scratch("stdout"), err = scratch("stderr");
    const pid_t pid = ::fork();
    if (pid == 0) {
      if (::chdir(SAPHARI_SOURCE_DIR) != 0) ::_exit(127);
      if (!input.empty()) ::dup2(::open(input.c_str(), O_RDONLY), 0);
      const int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(out_fd, 1);
      ::dup2(err_fd, 2);
      std::vector<char*> argv{const_cast<char*>(executable.c_str())};
      for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(executable.c_str(), argv.data());
      ::_exit(127);
    }
    return pid;
  }

  // Waits (at most a minute) until `ready` holds; false when the process ended first or the minute passed.
  static bool wait_until(pid_t pid, const std::function<bool()>& ready) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(1);
    while (std::chrono::steady_clock::now() < deadline) {
      if (ready()) return true;
      int status = 0;
      if (::waitpid(pid, &status, WNOHANG) == pid) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

  // The signal that ended the process, or 0 when it exited.
  static int kill_and_wait(pid_t pid, int signal) {
    ::kill(pid, signal);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  }

  static int stop(pid_t pid, int signal) {
    ::kill(pid, signal);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  // The size of the temporary file an AtomicOutput writes beside `target` (0 when there is none yet).
  std::uintmax_t temporary_size(const std::string& target) const {
    for (const auto& entry : fs::directory_iterator(scratch_)) {
      if (entry.path().filename().string().rfind("." + fs::path(target).filename().string() + ".tmp.", 0) == 0) {
        return entry.file_size();
      }
    }
    return 0;
  }

  bool no_temporary_file_left() const {
    for (const auto& entry : fs::directory_iterator(scratch_)) {
      if (entry.path().filename().string().find(".tmp.") != std::string::npos) return false;
    }
    return true;
  }

  std::vector<std::string> multiple_plans(const std::string& trials, const std::string& output) const {
    return {"--ltm",    "domains/pick-carry-place/ltm.pl",
            "--plan",   "tests/golden/plans/pick-carry-place-red.plan",
            "--plan",   "tests/golden/plans/pick-carry-place-blue.plan",
            "--world",  "domains/pick-carry-place/world.toml",
            "--config", "domains/pick-carry-place/executive.toml",
            "--seed",   "1",
            "--trials", trials,
            "-o",       output};
  }
};

TEST_F(StopSignal, WmRunStoppedBySigintKeepsTheTrialsThatEndedAsARunOfJustThoseWritesThem) {
  for (const int signal : {SIGINT, SIGTERM}) {
    const std::string batch = scratch("batch.trace");
    const pid_t pid = start(WM_RUN_EXECUTABLE, multiple_plans("100000", batch));
    // A trial writes about 170 KB: wait for a few.
    ASSERT_TRUE(wait_until(pid, [&] { return temporary_size(batch) > 600'000; })) << "wm-run did not get to work";
    EXPECT_EQ(stop(pid, signal), 20) << test::read_file(scratch("stderr"));
    const std::string message = test::read_file(scratch("stderr"));
    std::smatch match;
    ASSERT_TRUE(std::regex_search(message, match,
                                  std::regex(R"(wm-run: stopped \(interrupted\) after (\d+) of 100000 trials: )"
                                             R"(the trace holds trials 0 to \d+; --trial-range \d+:100000 runs)")))
        << message;
    EXPECT_TRUE(no_temporary_file_left());

    const std::string done = match[1];
    const test::ToolRun again = run(WM_RUN_EXECUTABLE,
                                    "--ltm domains/pick-carry-place/ltm.pl "
                                    "--plan tests/golden/plans/pick-carry-place-red.plan "
                                    "--plan tests/golden/plans/pick-carry-place-blue.plan "
                                    "--world domains/pick-carry-place/world.toml "
                                    "--config domains/pick-carry-place/executive.toml --seed 1 "
                                    "--trials " +
                                        done + " -o " + scratch("just.trace"));
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_TRUE(test::read_file(batch) == test::read_file(scratch("just.trace")))
        << "the stopped batch differs from a run of its " << done << " trials";
    fs::remove(batch);
  }
}

TEST_F(StopSignal, DialogueSolveStoppedBySigtermWritesThePolicyItReached) {
  const std::string policy = scratch("airbus.policy");
  const pid_t pid =
      start(DIALOGUE_SOLVE_EXECUTABLE, {"solve", "domains/airbus/dialogue.toml", "--precision", "0", "-o", policy});
  // The solver writes its policy at the end: give it a second of work once it has opened its output.
  ASSERT_TRUE(wait_until(pid, [&] { return !no_temporary_file_left(); })) << test::read_file(scratch("stderr"));
  std::this_thread::sleep_for(std::chrono::seconds(1));
  EXPECT_EQ(stop(pid, SIGTERM), 20) << test::read_file(scratch("stderr"));
  EXPECT_TRUE(no_temporary_file_left());
  const test::ToolRun simulate =
      run(DIALOGUE_SOLVE_EXECUTABLE, "simulate domains/airbus/dialogue.toml " + policy + " --runs 20");
  EXPECT_EQ(simulate.status, 0) << "the policy written reads back: " << simulate.err;
}

TEST_F(StopSignal, DialogueSolveSimulateStoppedBySigintWritesTheRunsItDid) {
  const std::string result = scratch("simulation.txt");
  const pid_t pid = start(DIALOGUE_SOLVE_EXECUTABLE,
                          {"simulate", "domains/airbus/dialogue.toml", "tests/golden/policies/airbus-dialogue.policy",
                           "--runs", "1000000000", "-o", result});
  ASSERT_TRUE(wait_until(pid, [&] { return !no_temporary_file_left(); })) << test::read_file(scratch("stderr"));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(stop(pid, SIGINT), 20) << test::read_file(scratch("stderr"));
  EXPECT_TRUE(no_temporary_file_left());
  std::smatch runs;
  const std::string text = test::read_file(result);
  ASSERT_TRUE(std::regex_search(text, runs, std::regex(R"(\nruns (\d+)\n)"))) << text;
  EXPECT_GT(std::stoull(runs[1]), 0u);
  EXPECT_LT(std::stoull(runs[1]), 1000000000u);
  EXPECT_NE(test::read_file(scratch("stderr")).find("stopped (interrupted) after " + std::string(runs[1]) + " of"),
            std::string::npos);
}

TEST_F(StopSignal, AToolEndedByASignalLeavesNoTemporaryFileBehind) {
  // trace-replay summary waits on a pipe that stays open: the signal comes while its output is a temporary file.
  const std::string fifo = scratch("trace.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string output = scratch("summary.txt");
  const pid_t pid = start(TRACE_REPLAY_EXECUTABLE, {"summary", "-", "-o", output}, fifo);
  std::ofstream writer(fifo);
  writer << test::read_file(std::string(SAPHARI_SOURCE_DIR) + "/traces/airbus/p1-nominal.trace").substr(0, 2000)
         << std::flush;
  ASSERT_TRUE(wait_until(pid, [&] { return !no_temporary_file_left(); })) << test::read_file(scratch("stderr"));
  EXPECT_EQ(kill_and_wait(pid, SIGINT), SIGINT) << "ended by the signal, as a user expects";
  EXPECT_TRUE(no_temporary_file_left());
  EXPECT_FALSE(fs::exists(output));
}

// A transport problem far too large to prove optimal within the test: 40 parcels over a chain of 40 sites.
std::string large_transport_problem() {
  std::string locations, init =
                             "(depot L0) (depot L12) (capacity-predecessor cap0 cap1) "
                             "(capacity-predecessor cap1 cap2) (capacity-predecessor cap2 cap3)";
  for (int i = 0; i < 40; ++i) locations += " L" + std::to_string(i);
  for (int i = 0; i + 1 < 40; ++i) {
    init += " (road L" + std::to_string(i) + " L" + std::to_string(i + 1) + ") (road L" + std::to_string(i + 1) + " L" +
            std::to_string(i) + ")";
  }
  std::string parcels, tasks, goal;
  for (int p = 0; p < 40; ++p) {
    const std::string name = "p" + std::to_string(p);
    parcels += " " + name;
    init += " (at " + name + " L" + std::to_string(p * 7 % 40) + ") (destination " + name + " L" +
            std::to_string((p * 13 + 5) % 40) + ")";
    tasks += " (t" + std::to_string(p) + " (deliver " + name + " L" + std::to_string((p * 13 + 5) % 40) + "))";
    goal += " (delivered " + name + ")";
  }
  init += " (at truck1 L0) (capacity truck1 cap2) (at truck2 L12) (capacity truck2 cap2)";
  tasks += " (r1 (return-to-depot truck1)) (r2 (return-to-depot truck2))";
  goal += " (parked truck1) (parked truck2)";
  return "(define (problem large) (:domain transport-mini)\n (:objects" + locations +
         " - location truck1 truck2 - truck" + parcels + " - parcel)\n (:htn :parameters () :ordered-subtasks (and" +
         tasks + "))\n (:init " + init + ")\n (:goal (and" + goal + ")))\n";
}

TEST_F(StopSignal, HatpPlanAnytimeStoppedBySigintWritesItsBestPlan) {
  const std::string problem = scratch("large.hddl");
  std::ofstream(problem) << large_transport_problem();
  const std::string plan = scratch("large.plan");
  const pid_t pid =
      start(HATP_PLAN_EXECUTABLE, {"domains/transport-mini/domain.hddl", problem, "--mode", "anytime", "-o", plan});
  ASSERT_TRUE(wait_until(pid, [&] {
    return test::read_file(scratch("stderr")).find("hatp-plan: plan of cost ") != std::string::npos;
  })) << test::read_file(scratch("stderr"));
  EXPECT_EQ(stop(pid, SIGINT), 20) << test::read_file(scratch("stderr"));
  EXPECT_NE(test::read_file(scratch("stderr")).find("optimality not proven: interrupted by a signal"),
            std::string::npos)
      << test::read_file(scratch("stderr"));
  EXPECT_TRUE(no_temporary_file_left());
  const test::ToolRun validate =
      run(HATP_PLAN_EXECUTABLE, "domains/transport-mini/domain.hddl " + problem + " --validate " + plan);
  EXPECT_EQ(validate.status, 0) << "the plan written solves the problem: " << validate.err;
}

}  // namespace
}  // namespace saphari
