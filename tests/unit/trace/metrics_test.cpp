#include "saphari/trace/metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "sample_events.hpp"
#include "saphari/core/diagnostic.hpp"

namespace saphari::trace {
namespace {

// A tolerance for the seed's ratios, which it prints with 4 decimals.
constexpr double published_precision = 0.5e-4;

DecisionCandidate candidate(const std::string& action, bool stimulated, bool best) {
  return {.action = action, .plan_step = action + ":1", .emphasis = 1, .stimulated = stimulated, .best = best};
}

// A decision that selects "s", with `negatives` stimulated candidates outside the best set.
Decision right_decision(int negatives, bool tie = false) {
  Decision d{.t = 1, .selected = "s"};
  d.candidates.push_back(candidate("s", true, true));
  for (int i = 0; i < negatives; ++i) d.candidates.push_back(candidate("n" + std::to_string(i), true, false));
  if (tie) d.candidates.push_back(candidate("also-best", true, true));
  d.candidates.push_back(candidate("quiet", false, false));  // not stimulated: never counted
  return d;
}

// The events of trials [first, last) of a batch whose totals are the seed's Figure 6: 10 trials of 8 decisions,
// TP 75, TN 26, FP 5, FN 1; 6 wrong events, 5 of them in decisions that broke their plan's order, 2 in decisions
// that made the completion longer.
std::vector<Event> figure6_trials(std::uint64_t first, std::uint64_t last) {
  std::vector<Event> events;
  for (std::uint64_t trial = first; trial < last; ++trial) {
    events.push_back(TrialBegin{.t = 0, .trial = trial, .seed = 100 + trial});
    int negatives = trial < 6 ? 3 : 2;  // 6 * 3 + 4 * 2 = 26 true negatives
    for (int k = 0; k < 8; ++k) {
      if (trial < 5 && k == 0) {
        // The wrong choice of trials 0-4: s is not best. In trial 0 a best candidate was stimulated too (FN).
        Decision d{.t = 1, .selected = "s"};
        d.candidates.push_back(candidate("s", true, false));
        d.candidates.push_back(candidate("b", trial == 0, true));
        d.violation = trial < 4;
        d.worse = trial == 0;
        events.push_back(d);
      } else {
        // Ties (another best candidate stimulated) are no count: one in every trial.
        events.push_back(right_decision(k == 1 ? negatives : 0, k == 2));
      }
    }
    events.push_back(TrialEnd{.t = 9, .trial = trial, .outcome = "achieved", .dispatches = 8});
  }
  return events;
}

Trace figure6_trace(std::uint64_t first, std::uint64_t last, const std::string& file) {
  Trace trace;
  trace.header = test::sample_header(first, last - first);
  trace.events = figure6_trials(first, last);
  trace.file = file;
  return trace;
}

TEST(TraceMetrics, CountsTheSeedsFigure6AndGivesItsRatiosTo4Decimals) {
  Metrics m = metrics({figure6_trace(0, 10, "batch.trace")});
  EXPECT_EQ(m.trials.size(), 10u);
  EXPECT_EQ(m.decisions, 80u);
  EXPECT_EQ(m.true_positives.total, 75u);
  EXPECT_EQ(m.true_negatives.total, 26u);
  EXPECT_EQ(m.false_positives.total, 5u);
  EXPECT_EQ(m.false_negatives.total, 1u);
  EXPECT_EQ(m.wrong, 6u);
  EXPECT_EQ(m.wrong_with_violation, 5u);
  EXPECT_EQ(m.wrong_with_worse, 2u);
  EXPECT_NEAR(m.accuracy, 0.9439, published_precision);
  EXPECT_NEAR(m.precision, 0.9375, published_precision);
  EXPECT_NEAR(m.recall, 0.9868, published_precision);
  EXPECT_NEAR(m.violation, 0.8333, published_precision);
  EXPECT_NEAR(m.worse, 0.3333, published_precision);
}

TEST(TraceMetrics, GivesAveragePopulationDeviationMinAndMaxPerTrial) {
  Metrics m = metrics({figure6_trace(0, 10, "batch.trace")});
  EXPECT_DOUBLE_EQ(m.true_positives.average, 7.5);
  EXPECT_DOUBLE_EQ(m.true_positives.deviation, 0.5);  // 7 in five trials, 8 in five: divided by n, not n - 1
  EXPECT_EQ(m.true_positives.min, 7u);
  EXPECT_EQ(m.true_positives.max, 8u);
  EXPECT_DOUBLE_EQ(m.true_negatives.average, 2.6);
  EXPECT_NEAR(m.true_negatives.deviation, std::sqrt(0.24), 1e-12);
  EXPECT_DOUBLE_EQ(m.false_positives.average, 0.5);
  EXPECT_DOUBLE_EQ(m.false_negatives.average, 0.1);
  EXPECT_NEAR(m.false_negatives.deviation, 0.3, 1e-12);
  EXPECT_EQ(m.false_negatives.min, 0u);
  EXPECT_EQ(m.false_negatives.max, 1u);
}

TEST(TraceMetrics, PrintsTheSeedsTable) {
  std::ostringstream out;
  write_metrics(out, metrics({figure6_trace(0, 10, "batch.trace")}), TableFormat::Text);
  EXPECT_EQ(out.str(),
            "trials 10 (achieved 10), decisions 80\n"
            "TEST    true-positives  true-negatives  false-positives  false-negatives\n"
            "avg               7.50            2.60             0.50             0.10\n"
            "std               0.50            0.49             0.50             0.30\n"
            "min                  7               2                0                0\n"
            "max                  8               3                1                1\n"
            "TOTALS              75              26                5                1\n"
            "accuracy  precision  recall  violation  worse\n"
            "  0.9439     0.9375  0.9868     0.8333  0.3333\n");
}

TEST(TraceMetrics, PrintsOneTsvRowPerValue) {
  std::ostringstream out;
  write_metrics(out, metrics({figure6_trace(0, 10, "batch.trace")}), TableFormat::Tsv);
  std::string text = out.str();
  EXPECT_EQ(
      text.rfind("metric\tvalue\ntrials\t10\nachieved\t10\nstuck\t0\ntime-limit\t0\nfailed\t0\nother-outcomes\t0\n"
                 "decisions\t80\n",
                 0),
      0u);
  EXPECT_NE(text.find("\ntrue-negatives.avg\t2.6\n"), std::string::npos);
  EXPECT_NE(text.find("\ntrue-negatives.std\t0.489898\n"), std::string::npos);
  EXPECT_NE(text.find("\nfalse-negatives.total\t1\n"), std::string::npos);
  EXPECT_NE(text.find("\naccuracy\t0.943925\n"), std::string::npos);
  EXPECT_EQ(text.substr(text.size() - 16), "\nworse\t0.333333\n");
}

TEST(TraceMetrics, CountsAStimulatedBestCandidateBesideABestSelectionAsATieNotAnError) {
  TrialCounts counts = count_decision(right_decision(1, true));
  EXPECT_EQ(counts.true_positives, 1u);
  EXPECT_EQ(counts.true_negatives, 1u);
  EXPECT_EQ(counts.false_positives, 0u);
  EXPECT_EQ(counts.false_negatives, 0u);
}

TEST(TraceMetrics, CountsAStimulatedBestCandidateBesideAWrongSelectionAsAFalseNegative) {
  Decision d{.t = 0, .selected = "s", .violation = true};
  d.candidates = {candidate("s", true, false), candidate("b", true, true), candidate("c", true, true),
                  candidate("n", true, false), candidate("q", false, true)};
  TrialCounts counts = count_decision(d);
  EXPECT_EQ(counts.false_positives, 1u);
  EXPECT_EQ(counts.false_negatives, 2u);  // b and c; q is not stimulated
  EXPECT_EQ(counts.true_negatives, 1u);
  EXPECT_EQ(counts.wrong_with_violation, 3u);
  EXPECT_EQ(counts.wrong_with_worse, 0u);
}

TEST(TraceMetrics, CountsASelectionOutsideTheCandidatesAsAFalsePositive) {
  Decision d{.t = 0, .selected = "elsewhere"};
  d.candidates = {candidate("a", false, true)};
  EXPECT_EQ(count_decision(d).false_positives, 1u);
}

TEST(TraceMetrics, DefinesEmptyRatiosAsOneAndSharesOfNoWrongEventAsZero) {
  Trace trace;
  trace.file = "empty.trace";
  trace.events = {TrialBegin{.trial = 0}, TrialEnd{.trial = 0, .outcome = "stuck"}};
  Metrics m = metrics({trace});
  EXPECT_EQ(m.trials.size(), 1u);
  EXPECT_EQ(m.outcomes.at("stuck"), 1u);
  EXPECT_EQ(m.accuracy, 1.0);
  EXPECT_EQ(m.precision, 1.0);
  EXPECT_EQ(m.recall, 1.0);
  EXPECT_EQ(m.violation, 0.0);
  EXPECT_EQ(m.worse, 0.0);
  std::ostringstream out;
  write_metrics(out, metrics({}), TableFormat::Text);
  EXPECT_EQ(out.str().substr(0, out.str().find('\n')), "trials 0, decisions 0");
}

TEST(TraceMetrics, GivesTheSameTableForABatchSplitInAnyWayAndOrder) {
  Metrics whole = metrics({figure6_trace(0, 10, "all.trace")});
  Metrics halves = metrics({figure6_trace(0, 5, "a.trace"), figure6_trace(5, 10, "b.trace")});
  Metrics shuffled =
      metrics({figure6_trace(8, 10, "c.trace"), figure6_trace(0, 3, "a.trace"), figure6_trace(3, 8, "b.trace")});
  EXPECT_EQ(halves, whole);
  EXPECT_EQ(shuffled, whole);
  std::ostringstream a;
  std::ostringstream b;
  write_metrics(a, whole, TableFormat::Tsv);
  write_metrics(b, shuffled, TableFormat::Tsv);
  EXPECT_EQ(a.str(), b.str());
}

TEST(TraceMetrics, CountsTrialsByOutcome) {
  Trace trace = figure6_trace(0, 3, "a.trace");
  std::get<TrialEnd>(trace.events[9]).outcome = "time-limit";  // trial 0's end
  std::get<TrialEnd>(trace.events[19]).outcome = "stuck";      // trial 1's end
  Metrics m = metrics({trace});
  EXPECT_EQ(m.outcomes.at("achieved"), 1u);
  EXPECT_EQ(m.outcomes.at("stuck"), 1u);
  EXPECT_EQ(m.outcomes.at("time-limit"), 1u);
  std::ostringstream out;
  write_metrics(out, m, TableFormat::Text);
  EXPECT_EQ(out.str().substr(0, out.str().find('\n')), "trials 3 (achieved 1, stuck 1, time-limit 1), decisions 24");
}

// Every trial is counted under its outcome in both formats: the four of the format, and one it does not know.
TEST(TraceMetrics, CountsEveryOutcomeInEveryFormat) {
  Trace trace = figure6_trace(0, 5, "a.trace");
  std::get<TrialEnd>(trace.events[9]).outcome = "failed";
  std::get<TrialEnd>(trace.events[19]).outcome = "stuck";
  std::get<TrialEnd>(trace.events[29]).outcome = "time-limit";
  std::get<TrialEnd>(trace.events[39]).outcome = "aborted";
  Metrics m = metrics({trace});
  std::ostringstream text;
  write_metrics(text, m, TableFormat::Text);
  EXPECT_EQ(text.str().substr(0, text.str().find('\n')),
            "trials 5 (achieved 1, stuck 1, time-limit 1, failed 1, aborted 1), decisions 40");
  std::ostringstream tsv;
  write_metrics(tsv, m, TableFormat::Tsv);
  EXPECT_EQ(tsv.str().rfind("metric\tvalue\ntrials\t5\nachieved\t1\nstuck\t1\ntime-limit\t1\nfailed\t1\n"
                            "other-outcomes\t1\ndecisions\t40\n",
                            0),
            0u)
      << tsv.str();
}

TEST(TraceMetrics, RefusesTheSameTrialInTwoInputsNamingBoth) {
  Trace a = figure6_trace(0, 5, "a.trace");
  Trace b = figure6_trace(4, 6, "b.trace");
  for (std::size_t i = 0; i < a.events.size(); ++i) a.lines.push_back(static_cast<std::uint32_t>(i + 2));
  for (std::size_t i = 0; i < b.events.size(); ++i) b.lines.push_back(static_cast<std::uint32_t>(i + 2));
  try {
    metrics({a, b});
    FAIL() << "no error";
  } catch (const core::InputError& error) {
    EXPECT_EQ(core::format(error.diagnostic()),
              "b.trace:2:1: error: trial 4 is also in a.trace: each trial may be in one input only\n"
              "a.trace:42:1: note: trial 4 is here");
  }
}

}  // namespace
}  // namespace saphari::trace
