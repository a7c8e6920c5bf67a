#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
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

class TraceReplayCli : public saphari::test::CliTest {
 protected:
  ToolRun trace_replay(const std::string& arguments, const std::string& input = "") {
    return run(TRACE_REPLAY_EXECUTABLE, arguments, input);
  }
};

const char* two_trials_table =
    "trials 2 (achieved 1, time-limit 1), decisions 3\n"
    "TEST    true-positives  true-negatives  false-positives  false-negatives\n"
    "avg               1.00            0.50             0.50             0.00\n"
    "std               0.00            0.50             0.50             0.00\n"
    "min                  1               0                0                0\n"
    "max                  1               1                1                0\n"
    "TOTALS               2               1                1                0\n"
    "accuracy  precision  recall  violation  worse\n"
    "  0.7500     0.6667  1.0000     0.0000  1.0000\n";

TEST_F(TraceReplayCli, MetricsPrintsTheTableAndExitsWith0) {
  ToolRun run = trace_replay("metrics tests/data/trace/two-trials.trace");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out, two_trials_table);
}

TEST_F(TraceReplayCli, MetricsWritesTheTableToTheOutputFile) {
  ToolRun run = trace_replay("metrics tests/data/trace/two-trials.trace -o " + scratch("table.txt"));
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(read_file(scratch("table.txt")), two_trials_table);
}

TEST_F(TraceReplayCli, MetricsOfTheTrialsInSeparateFilesInAnyOrderIsTheSameTable) {
  ToolRun run = trace_replay("metrics tests/data/trace/trial-1.trace tests/data/trace/trial-0.trace");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, two_trials_table);
}

TEST_F(TraceReplayCli, MetricsReadsStandardInputAndWritesTsv) {
  ToolRun run = trace_replay("metrics --format tsv -", SAPHARI_SOURCE_DIR "/tests/data/trace/two-trials.trace");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out.rfind("metric\tvalue\ntrials\t2\nachieved\t1\nstuck\t0\ntime-limit\t1\nfailed\t0\n"
                          "other-outcomes\t0\ndecisions\t3\n",
                          0),
            0u);
  EXPECT_NE(run.out.find("\nprecision\t0.666667\n"), std::string::npos);
}

// The golden hostile run ends "failed" (plan repair gives up): its one trial is counted in the table and in the
// TSV rows, which add up to the trials.
TEST_F(TraceReplayCli, MetricsCountsTheFailedTrialOfTheHostileRunInEveryFormat) {
  const std::string trace = "traces/airbus/p1-hostile.trace";
  ToolRun text = trace_replay("metrics " + trace);
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_EQ(text.out.rfind("trials 1 (failed 1), decisions ", 0), 0u) << text.out;
  ToolRun tsv = trace_replay("metrics --format tsv " + trace);
  ASSERT_EQ(tsv.status, 0) << tsv.err;
  EXPECT_EQ(tsv.out.rfind("metric\tvalue\ntrials\t1\nachieved\t0\nstuck\t0\ntime-limit\t0\nfailed\t1\n"
                          "other-outcomes\t0\ndecisions\t",
                          0),
            0u)
      << tsv.out;
}

TEST_F(TraceReplayCli, NamesStandardInputStdinInDiagnostics) {
  ToolRun run = trace_replay("check -");
  EXPECT_EQ(run.status, 30);
  EXPECT_EQ(run.err, "<stdin>:1:1: error: empty file: expected the trace header\n");
  ToolRun good = trace_replay("check -", SAPHARI_SOURCE_DIR "/tests/data/trace/two-trials.trace");
  EXPECT_EQ(good.status, 0);
  EXPECT_EQ(good.err, "trace-replay: <stdin>: well formed and consistent (2 trials, 25 events)\n");
}

TEST_F(TraceReplayCli, MetricsRefusesATrialInTwoInputsWith30NamingBoth) {
  ToolRun run = trace_replay("metrics tests/data/trace/two-trials.trace tests/data/trace/trial-1.trace -o " +
                             scratch("table.txt"));
  EXPECT_EQ(run.status, 30);
  EXPECT_EQ(run.err,
            "tests/data/trace/trial-1.trace:2:1: error: trial 1 is also in tests/data/trace/two-trials.trace: each "
            "trial may be in one input only\n"
            "tests/data/trace/two-trials.trace:21:1: note: trial 1 is here\n");
  EXPECT_FALSE(fs::exists(scratch("table.txt")));
}

TEST_F(TraceReplayCli, EveryBadInputExitsWith30WithItsExactDiagnosticAndLeavesNoOutputFile) {
  fs::path folder = fs::path(SAPHARI_SOURCE_DIR) / "tests/data/trace/bad";
  int cases = 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() != ".trace") continue;
    std::string stem = entry.path().stem().string();
    std::string input = "tests/data/trace/bad/" + stem + ".trace";
    std::string expected = read_file(folder / (stem + ".expected"));
    // A good trace first: the error comes after part of the table's input was read.
    ToolRun metrics =
        trace_replay("metrics tests/data/trace/trial-42.trace " + input + " -o " + scratch(stem + ".txt"));
    EXPECT_EQ(metrics.status, 30) << stem;
    EXPECT_EQ(metrics.err, expected) << stem;
    EXPECT_FALSE(fs::exists(scratch(stem + ".txt"))) << stem << ": no output file on bad input";
    ToolRun check = trace_replay("check -q " + input);
    EXPECT_EQ(check.status, 30) << stem;
    EXPECT_EQ(check.err, expected) << stem;
    ToolRun summary =
        trace_replay("summary tests/data/trace/trial-42.trace " + input + " -o " + scratch(stem + ".summary"));
    EXPECT_EQ(summary.status, 30) << stem;
    EXPECT_EQ(summary.err, expected) << stem;
    EXPECT_FALSE(fs::exists(scratch(stem + ".summary"))) << stem << ": no summary on bad input";
    ++cases;
  }
  EXPECT_GE(cases, 20);
  EXPECT_EQ(std::distance(fs::directory_iterator(scratch_), fs::directory_iterator()), 3)
      << "only stdin, stdout and stderr";
}

TEST_F(TraceReplayCli, BadInputLeavesAnExistingOutputFileAsItWas) {
  std::ofstream(scratch("table.txt")) << "old table\n";
  ToolRun run = trace_replay("metrics tests/data/trace/bad/trial-without-end.trace -o " + scratch("table.txt"));
  EXPECT_EQ(run.status, 30);
  EXPECT_EQ(read_file(scratch("table.txt")), "old table\n");
}

TEST_F(TraceReplayCli, CheckOfAConsistentTraceExitsWith0) {
  ToolRun run = trace_replay("check tests/data/trace/two-trials.trace");
  EXPECT_EQ(run.status, 0);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err,
            "trace-replay: tests/data/trace/two-trials.trace: well formed and consistent (2 trials, 25 "
            "events)\n");
  EXPECT_EQ(trace_replay("-q check tests/data/trace/two-trials.trace").err, "");
}

TEST_F(TraceReplayCli, CheckReportsEveryInconsistencyAndExitsWith30) {
  std::string expected = read_file(fs::path(SAPHARI_SOURCE_DIR) / "tests/data/trace/inconsistent.check.expected");
  ToolRun quiet = trace_replay("check -q tests/data/trace/inconsistent.trace");
  EXPECT_EQ(quiet.status, 30);
  EXPECT_EQ(quiet.err, expected);
  ToolRun run = trace_replay("check tests/data/trace/inconsistent.trace tests/data/trace/two-trials.trace");
  EXPECT_EQ(run.status, 30);
  EXPECT_EQ(run.err, expected +
                         "trace-replay: tests/data/trace/inconsistent.trace: inconsistent (6 errors)\n"
                         "trace-replay: tests/data/trace/two-trials.trace: well formed and consistent (2 trials, 25 "
                         "events)\n");
}

TEST_F(TraceReplayCli, BadUsageExitsWith31) {
  EXPECT_EQ(trace_replay("").status, 31) << "no subcommand";
  EXPECT_EQ(trace_replay("metrics").status, 31) << "no trace";
  EXPECT_EQ(trace_replay("frobnicate x.trace").status, 31);
  EXPECT_EQ(trace_replay("metrics --bogus tests/data/trace/two-trials.trace").status, 31);
  EXPECT_EQ(trace_replay("metrics --format xml tests/data/trace/two-trials.trace").status, 31);
  ToolRun twice = trace_replay("metrics - -");
  EXPECT_EQ(twice.status, 31);
  EXPECT_EQ(twice.err, "trace-replay: error: standard input ('-') can be read once only\n");
}

TEST_F(TraceReplayCli, AnOutputThatCannotBeWrittenExitsWith31BeforeReading) {
  ToolRun run = trace_replay("metrics tests/data/trace/two-trials.trace -o " + scratch("no/such/dir/t.txt"));
  EXPECT_EQ(run.status, 31);
  EXPECT_EQ(run.err.rfind("trace-replay: error: cannot write '", 0), 0u) << run.err;
}

TEST_F(TraceReplayCli, SummaryPrintsOneBlockPerTrialAndExitsWith0) {
  ToolRun run = trace_replay("summary tests/data/trace/summary.trace");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out, read_file(fs::path(SAPHARI_SOURCE_DIR) / "tests/data/trace/summary.expected"));
}

TEST_F(TraceReplayCli, SummaryWritesTheOutputFileAndReadsStandardInput) {
  ToolRun run =
      trace_replay("summary - -o " + scratch("summary.txt"), SAPHARI_SOURCE_DIR "/tests/data/trace/summary.trace");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(read_file(scratch("summary.txt")),
            read_file(fs::path(SAPHARI_SOURCE_DIR) / "tests/data/trace/summary.expected"));
}

TEST_F(TraceReplayCli, SummaryOfSeveralInputsNamesEachAndCountsEveryTrial) {
  ToolRun run = trace_replay("summary tests/data/trace/summary.trace traces/airbus/p2-handover-to-place.trace");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out.rfind("tests/data/trace/summary.trace: trial 0 (seed 3): achieved at 10.10 s", 0), 0u) << run.out;
  EXPECT_NE(run.out.find("\n\ntraces/airbus/p2-handover-to-place.trace: trial 0 (seed 1): achieved at 46.37 s, 12 "
                         "dispatches, robot drove 15.61 m\n"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("\n\n3 trials: achieved 2, stuck 1, time-limit 0\n"), std::string::npos) << run.out;
}

TEST_F(TraceReplayCli, SummaryEntriesLimitsEachListAndZeroShowsAll) {
  ToolRun some = trace_replay("summary --entries 1 tests/data/trace/summary.trace");
  EXPECT_EQ(some.status, 0) << some.err;
  EXPECT_NE(some.out.find("  timeline: 0.03 take(robot1,glue,table) \u00b7 ... and 4 more\n"), std::string::npos)
      << some.out;
  ToolRun all = trace_replay("summary --entries 0 traces/airbus/p2-handover-to-place.trace");
  EXPECT_EQ(all.status, 0) << all.err;
  EXPECT_EQ(all.out.find("more"), std::string::npos) << all.out;
}

TEST_F(TraceReplayCli, SummaryBadUsageExitsWith31AndLeavesAnExistingOutputOnBadInput) {
  EXPECT_EQ(trace_replay("summary").status, 31) << "no trace";
  EXPECT_EQ(trace_replay("summary --entries -1 tests/data/trace/summary.trace").status, 31);
  EXPECT_EQ(trace_replay("summary --format tsv tests/data/trace/summary.trace").status, 31);
  EXPECT_EQ(trace_replay("summary - -").status, 31);
  ToolRun unwritable = trace_replay("summary tests/data/trace/summary.trace -o " + scratch("no/such/dir/s.txt"));
  EXPECT_EQ(unwritable.status, 31);
  EXPECT_EQ(unwritable.err.rfind("trace-replay: error: cannot write '", 0), 0u) << unwritable.err;
  std::ofstream(scratch("summary.txt")) << "old summary\n";
  ToolRun bad = trace_replay("summary tests/data/trace/bad/trial-without-end.trace -o " + scratch("summary.txt"));
  EXPECT_EQ(bad.status, 30);
  EXPECT_EQ(read_file(scratch("summary.txt")), "old summary\n");
}

TEST_F(TraceReplayCli, HelpAndVersionExitWith0) {
  ToolRun help = trace_replay("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("metrics"), std::string::npos);
  EXPECT_NE(help.out.find("check"), std::string::npos);
  EXPECT_NE(help.out.find("summary"), std::string::npos);
  EXPECT_EQ(trace_replay("summary --help").status, 0);
  EXPECT_EQ(trace_replay("metrics --help").status, 0);
  ToolRun version = trace_replay("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out.rfind("trace-replay ", 0), 0u);
}

TEST_F(TraceReplayCli, TreeWritesTheWmTreeAtAMomentAsDot) {
  ToolRun run = trace_replay("tree traces/airbus/p2-handover-to-place.trace --at 8 -o " + scratch("wm.dot"));
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string dot = read_file(scratch("wm.dot"));
  EXPECT_EQ(dot.rfind("digraph wm {", 0), 0u);
  EXPECT_NE(dot.find("n22 [label=\"handover(robot1,'glue-bottle',human1)\", style=\"bold\"]"), std::string::npos)
      << dot;
}

TEST_F(TraceReplayCli, TreeOfAMomentAfterTheEndIsBadInputAndWritesNothing) {
  ToolRun run = trace_replay("tree traces/airbus/p2-handover-to-place.trace --at 99 -o " + scratch("wm.dot"));
  EXPECT_EQ(run.status, 30);
  EXPECT_EQ(run.err, "traces/airbus/p2-handover-to-place.trace: error: trial 0 ended at t=46.37 s, before t=99 s\n");
  EXPECT_FALSE(std::filesystem::exists(scratch("wm.dot")));
}

TEST_F(TraceReplayCli, SummaryAsJsonHoldsEveryTrialWithItsLists) {
  ToolRun run = trace_replay("summary --format json traces/airbus/dialogue-clarify.trace");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.out.rfind("{\"format\":\"saphari-summary\",\"version\":1,\"trials\":[{\"file\":", 0), 0u) << run.out;
  EXPECT_NE(run.out.find("\"outcome\":\"achieved\""), std::string::npos);
  EXPECT_NE(run.out.find("\"move\":\"execute/bring-bracket-1\",\"task\":\"bring(bracket1,human1)\""), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("{\"t\":3.02,\"behaviour\":\"take(bracket1)\",\"plan_step\":\"\",\"outcome\":\"done\"}"),
            std::string::npos)
      << run.out;
  EXPECT_EQ(std::count(run.out.begin(), run.out.end(), '\n'), 1) << "one line";
}

// The frozen handover -> place trace (tests/data/trace) with `from` replaced by `to` on line `number`, written to
// `path`.
void write_changed_golden(const std::string& path, std::size_t number, const std::string& from, const std::string& to) {
  std::ifstream in(saphari::test::source_path("tests/data/trace/handover-to-place.trace"));
  std::ofstream out(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) {
    if (++n == number) line.replace(line.find(from), from.size(), to);
    out << line << '\n';
  }
}

TEST_F(TraceReplayCli, DiffOfATraceWithItselfPrintsIdenticalAndExitsWith0) {
  for (const char* trace : {"tests/data/trace/handover-to-place.trace", "traces/pick-carry-place-2.trace"}) {
    ToolRun run = trace_replay(std::string("diff ") + trace + " " + trace);
    EXPECT_EQ(run.status, 0) << run.err;
    EXPECT_EQ(run.out, "identical\n");
    EXPECT_EQ(run.err, "");
  }
  ToolRun quiet =
      trace_replay("-q diff traces/airbus/p1-nominal.trace - ", SAPHARI_SOURCE_DIR "/traces/airbus/p1-nominal.trace");
  EXPECT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.out, "");
}

TEST_F(TraceReplayCli, DiffOfTracesThatDifferPrintsTheFirstDifferencesAndExitsWith1) {
  std::string b = scratch("b.trace");
  write_changed_golden(b, 182, "table)\"", "work1)\"");
  ToolRun run = trace_replay("diff tests/data/trace/handover-to-place.trace " + b);
  EXPECT_EQ(run.status, 1) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out, "tests/data/trace/handover-to-place.trace:182 " + b +
                         ":182: trial 0, t=0.03: dispatch differs: behaviour \"take(robot1,'glue-bottle',table)\" vs "
                         "\"take(robot1,'glue-bottle',work1)\"\n"
                         "1 event differs, first at tests/data/trace/handover-to-place.trace:182\n");
  ToolRun quiet = trace_replay("diff -q tests/data/trace/handover-to-place.trace " + b);
  EXPECT_EQ(quiet.status, 1);
  EXPECT_EQ(quiet.out, "");
}

TEST_F(TraceReplayCli, DiffToleranceAndMaxDifferences) {
  std::string b = scratch("b.trace");
  write_changed_golden(b, 3, "\"x\":1,", "\"x\":1.5,");
  EXPECT_EQ(trace_replay("diff tests/data/trace/handover-to-place.trace " + b).status, 1);
  ToolRun loose = trace_replay("diff --tolerance 0.5 tests/data/trace/handover-to-place.trace " + b);
  EXPECT_EQ(loose.status, 0) << loose.err;
  EXPECT_EQ(loose.out, "identical\n");
  ToolRun shifted = trace_replay(
      "diff --max-differences 2 tests/data/trace/handover-to-place.trace "
      "traces/airbus/p2-nominal.trace");
  EXPECT_EQ(shifted.status, 1) << shifted.err;
  std::size_t lines = static_cast<std::size_t>(std::count(shifted.out.begin(), shifted.out.end(), '\n'));
  EXPECT_LE(lines, 4u) << shifted.out;  // two differences, perhaps the tail, the count
  EXPECT_TRUE(
      shifted.out.ends_with(" only in tests/data/trace/handover-to-place.trace), first at "
                            "tests/data/trace/handover-to-place.trace:1\n"))
      << shifted.out;
}

TEST_F(TraceReplayCli, DiffOfAMalformedSecondTraceExitsWith30AtItsLocation) {
  ToolRun run = trace_replay("diff tests/data/trace/handover-to-place.trace tests/data/trace/bad/malformed-json.trace");
  EXPECT_EQ(run.status, 30);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err, read_file(SAPHARI_SOURCE_DIR "/tests/data/trace/bad/malformed-json.expected"));
  ToolRun truncated =
      trace_replay("diff tests/data/trace/two-trials.trace tests/data/trace/bad/trial-without-end.trace");
  EXPECT_EQ(truncated.status, 30);
  EXPECT_EQ(truncated.err, read_file(SAPHARI_SOURCE_DIR "/tests/data/trace/bad/trial-without-end.expected"));
}

TEST_F(TraceReplayCli, DiffBadUsageExitsWith31) {
  const std::string t = "traces/airbus/p1-nominal.trace";
  EXPECT_EQ(trace_replay("diff " + t).status, 31) << "one trace";
  EXPECT_EQ(trace_replay("diff " + t + " " + t + " " + t).status, 31) << "three traces";
  EXPECT_EQ(trace_replay("diff --tolerance -1 " + t + " " + t).status, 31);
  EXPECT_EQ(trace_replay("diff --max-differences many " + t + " " + t).status, 31);
  EXPECT_EQ(trace_replay("diff - -").status, 31);
  EXPECT_EQ(trace_replay("diff --help").status, 0);
}

TEST_F(TraceReplayCli, ReplayOfAGoldenTraceSaysTheRecordedWorldFollows) {
  ToolRun run = trace_replay("replay traces/airbus/p2-handover-to-place.trace");
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(
      run.err,
      "trace-replay: traces/airbus/p2-handover-to-place.trace: the recorded world follows the actions (1 trial, 18 "
      "actions replayed, 29 recorded world facts compared)\n");
  EXPECT_EQ(trace_replay("-q replay traces/airbus/p2-handover-to-place.trace").err, "");
}

}  // namespace
