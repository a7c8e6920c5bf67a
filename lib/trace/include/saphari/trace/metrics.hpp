#pragma once
/// The decision metrics of the seed's Figures 6 and 7 (DESIGN §5), from the Decision events of one or many traces.
///
///     trace::Metrics m = trace::metrics({trace::read_trace_file("a.trace"), trace::read_trace_file("b.trace")});
///     trace::write_metrics(std::cout, m, trace::TableFormat::Text);
///
/// Per decision, with s its selected action and B its best set (the candidates with best = true):
///   - s in B: one true positive (TP); otherwise one false positive (FP);
///   - every other candidate c (c.action != s) that is stimulated: a true negative (TN) when c is not in B; a false
///     negative (FN) when c is in B and s is not. When both c and s are in B it is a tie: no count.
/// The wrong events are FP + FN; each is judged by its decision's flags: violation is the share of wrong events
/// whose decision has `violation`, worse the share whose decision has `worse` (both 0 without wrong events).
/// accuracy = (TP + TN) / (TP + TN + FP + FN), precision = TP / (TP + FP), recall = TP / (TP + FN), where 0/0 is
/// 1 (nothing was asked, nothing was missed).
///
/// Counts are per trial (TrialBegin.trial); avg and std are over the trials (std the population deviation: the
/// sum of squares divided by the number of trials n, not n - 1), with min, max and the totals. Trials are keyed
/// by number and processed in increasing order, so that a batch split over files in any way, given in any
/// order, gives the same table to the last bit. A trial number in two inputs is an error.

#include <cstdint>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "saphari/trace/events.hpp"
#include "saphari/trace/reader.hpp"

namespace saphari::trace {

/// The counts of one trial.
struct TrialCounts {
  std::uint64_t trial = 0;
  std::string outcome;  ///< TrialEnd.outcome: one of trial_outcomes, or another the reader let through
  std::uint64_t decisions = 0;
  std::uint64_t true_positives = 0;
  std::uint64_t true_negatives = 0;
  std::uint64_t false_positives = 0;
  std::uint64_t false_negatives = 0;
  std::uint64_t wrong_with_violation = 0;  ///< wrong events (FP + FN) whose decision broke its plan's order
  std::uint64_t wrong_with_worse = 0;      ///< wrong events whose decision made the best completion longer

  bool operator==(const TrialCounts&) const = default;
};

/// One count (TP, TN, FP or FN) over the trials.
struct CountStatistics {
  double average = 0;
  double deviation = 0;  ///< population standard deviation (divided by n)
  std::uint64_t min = 0;
  std::uint64_t max = 0;
  std::uint64_t total = 0;

  bool operator==(const CountStatistics&) const = default;
};

struct Metrics {
  std::vector<TrialCounts> trials;                ///< in increasing trial number
  std::map<std::string, std::uint64_t> outcomes;  ///< trials per TrialEnd.outcome
  std::uint64_t decisions = 0;
  CountStatistics true_positives;
  CountStatistics true_negatives;
  CountStatistics false_positives;
  CountStatistics false_negatives;
  std::uint64_t wrong = 0;  ///< FP + FN
  std::uint64_t wrong_with_violation = 0;
  std::uint64_t wrong_with_worse = 0;
  double accuracy = 1;
  double precision = 1;
  double recall = 1;
  double violation = 0;
  double worse = 0;

  bool operator==(const Metrics&) const = default;
};

/// The counts of one decision (its trial, outcome and decisions left 0).
TrialCounts count_decision(const Decision& decision);

/// Gathers trials from events, one input after another (streamed or in memory), and computes the table.
class MetricsBuilder {
 public:
  /// Adds one event of the input `file` at `line`. The events of an input must be structured as the reader
  /// guarantees (trials that begin and end); std::invalid_argument otherwise. Throws core::InputError when a
  /// trial's number was already given by an input (naming both places).
  void add(const Event& event, const std::string& file, std::uint32_t line);
  /// Adds every event of `trace`.
  void add(const Trace& trace);
  /// The table of every trial added so far.
  Metrics result() const;

 private:
  struct Place {
    std::string file;
    std::uint32_t line = 0;
  };
  std::map<std::uint64_t, TrialCounts> trials_;
  std::map<std::uint64_t, Place> places_;
  std::optional<std::uint64_t> open_;  // the trial whose events are being added
};

/// The table over several traces. Throws core::InputError when two traces hold the same trial.
Metrics metrics(const std::vector<Trace>& traces);

/// The table over trace files, streamed (constant memory per file). Throws core::InputError.
Metrics metrics_of_files(const std::vector<std::string>& paths);

enum class TableFormat {
  Text,  ///< the seed's table, aligned, for people
  Tsv,   ///< "metric<TAB>value" rows under one header row, for scripts
};

/// Writes the table. Text: the trials line (the trials of each outcome that occurs: those of trial_outcomes in
/// their order, then any other by name), the count table (avg, std with 2 decimals; min, max, TOTALS as integers)
/// and the ratios with 4 decimals. Tsv: one row per value, numbers as the trace writer writes them; one row per
/// outcome of trial_outcomes, 0 included, then `other-outcomes` (trials whose outcome the format does not know),
/// so that the outcome rows always add up to `trials`.
void write_metrics(std::ostream& out, const Metrics& metrics, TableFormat format);

}  // namespace saphari::trace
