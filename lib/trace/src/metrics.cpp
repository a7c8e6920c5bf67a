#include "saphari/trace/metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "saphari/core/diagnostic.hpp"
#include "saphari/trace/writer.hpp"

namespace saphari::trace {
namespace {

void add_counts(TrialCounts& into, const TrialCounts& counts) {
  into.true_positives += counts.true_positives;
  into.true_negatives += counts.true_negatives;
  into.false_positives += counts.false_positives;
  into.false_negatives += counts.false_negatives;
  into.wrong_with_violation += counts.wrong_with_violation;
  into.wrong_with_worse += counts.wrong_with_worse;
}

template <class Count>
CountStatistics statistics(const std::vector<TrialCounts>& trials, Count count) {
  CountStatistics s;
  if (trials.empty()) return s;
  s.min = count(trials.front());
  for (const TrialCounts& trial : trials) {
    std::uint64_t value = count(trial);
    s.total += value;
    s.min = std::min(s.min, value);
    s.max = std::max(s.max, value);
  }
  auto n = static_cast<double>(trials.size());
  s.average = static_cast<double>(s.total) / n;
  double squares = 0;
  for (const TrialCounts& trial : trials) {
    double d = static_cast<double>(count(trial)) - s.average;
    squares += d * d;
  }
  s.deviation = std::sqrt(squares / n);
  return s;
}

// 0/0 is 1: with nothing asked of it (no positive decision, no missed one) a classifier is not wrong.
double ratio(std::uint64_t numerator, std::uint64_t denominator) {
  return denominator == 0 ? 1.0 : static_cast<double>(numerator) / static_cast<double>(denominator);
}

}  // namespace

TrialCounts count_decision(const Decision& decision) {
  TrialCounts counts;
  bool selected_best = false;
  for (const DecisionCandidate& c : decision.candidates) {
    if (c.action == decision.selected && c.best) selected_best = true;
  }
  if (selected_best) {
    counts.true_positives = 1;
  } else {
    counts.false_positives = 1;
  }
  for (const DecisionCandidate& c : decision.candidates) {
    if (c.action == decision.selected || !c.stimulated) continue;
    if (!c.best) {
      ++counts.true_negatives;
    } else if (!selected_best) {
      ++counts.false_negatives;
    }
    // c best and s best: a tie between good choices, no error and no count.
  }
  std::uint64_t wrong = counts.false_positives + counts.false_negatives;
  if (decision.violation) counts.wrong_with_violation = wrong;
  if (decision.worse) counts.wrong_with_worse = wrong;
  return counts;
}

void MetricsBuilder::add(const Event& event, const std::string& file, std::uint32_t line) {
  if (const auto* begin = std::get_if<TrialBegin>(&event)) {
    if (open_) throw std::invalid_argument("trace::MetricsBuilder: a trial begins inside another");
    if (auto known = places_.find(begin->trial); known != places_.end()) {
      core::Diagnostic diagnostic{
          {file, line, line == 0 ? 0u : 1u},
          fmt::format("trial {} is also in {}: each trial may be in one input only", begin->trial, known->second.file),
          {},
          core::Severity::Error};
      diagnostic.notes.push_back({{known->second.file, known->second.line, known->second.line == 0 ? 0u : 1u},
                                  fmt::format("trial {} is here", begin->trial)});
      throw core::InputError(std::move(diagnostic));
    }
    places_[begin->trial] = Place{file, line};
    trials_[begin->trial].trial = begin->trial;
    open_ = begin->trial;
    return;
  }
  if (std::holds_alternative<Header>(event)) return;
  if (!open_) throw std::invalid_argument("trace::MetricsBuilder: an event outside a trial");
  TrialCounts& trial = trials_[*open_];
  if (const auto* decision = std::get_if<Decision>(&event)) {
    add_counts(trial, count_decision(*decision));
    ++trial.decisions;
  } else if (const auto* end = std::get_if<TrialEnd>(&event)) {
    trial.outcome = end->outcome;
    open_.reset();
  }
}

void MetricsBuilder::add(const Trace& trace) {
  for (std::size_t i = 0; i < trace.events.size(); ++i) {
    add(trace.events[i], trace.file, i < trace.lines.size() ? trace.lines[i] : 0);
  }
  if (open_) throw std::invalid_argument("trace::MetricsBuilder: a trial without its end");
}

Metrics MetricsBuilder::result() const {
  Metrics m;
  TrialCounts totals;
  for (const auto& [number, trial] : trials_) {
    m.trials.push_back(trial);
    ++m.outcomes[trial.outcome];
    m.decisions += trial.decisions;
    add_counts(totals, trial);
  }
  m.true_positives = statistics(m.trials, [](const TrialCounts& t) { return t.true_positives; });
  m.true_negatives = statistics(m.trials, [](const TrialCounts& t) { return t.true_negatives; });
  m.false_positives = statistics(m.trials, [](const TrialCounts& t) { return t.false_positives; });
  m.false_negatives = statistics(m.trials, [](const TrialCounts& t) { return t.false_negatives; });
  std::uint64_t tp = totals.true_positives;
  std::uint64_t tn = totals.true_negatives;
  std::uint64_t fp = totals.false_positives;
  std::uint64_t fn = totals.false_negatives;
  m.wrong = fp + fn;
  m.wrong_with_violation = totals.wrong_with_violation;
  m.wrong_with_worse = totals.wrong_with_worse;
  m.accuracy = ratio(tp + tn, tp + tn + fp + fn);
  m.precision = ratio(tp, tp + fp);
  m.recall = ratio(tp, tp + fn);
  m.violation = m.wrong == 0 ? 0.0 : ratio(m.wrong_with_violation, m.wrong);
  m.worse = m.wrong == 0 ? 0.0 : ratio(m.wrong_with_worse, m.wrong);
  return m;
}

Metrics metrics(const std::vector<Trace>& traces) {
  MetricsBuilder builder;
  for (const Trace& trace : traces) builder.add(trace);
  return builder.result();
}

Metrics metrics_of_files(const std::vector<std::string>& paths) {
  MetricsBuilder builder;
  for (const std::string& path : paths) {
    std::string name = input_name(path);
    read_trace_file(path, [&](const Event& event, std::uint32_t line) { builder.add(event, name, line); });
  }
  return builder.result();
}

namespace {

bool is_known_outcome(const std::string& outcome) {
  return std::find(trial_outcomes.begin(), trial_outcomes.end(), outcome) != trial_outcomes.end();
}

// The outcomes in the order people read them: those of the format first, then any other by name.
std::string outcome_summary(const Metrics& m) {
  std::vector<std::string> parts;
  for (std::string_view known : trial_outcomes) {
    if (auto it = m.outcomes.find(std::string(known)); it != m.outcomes.end())
      parts.push_back(fmt::format("{} {}", known, it->second));
  }
  for (const auto& [outcome, count] : m.outcomes) {
    if (!is_known_outcome(outcome)) {
      parts.push_back(fmt::format("{} {}", outcome.empty() ? "no outcome" : outcome, count));
    }
  }
  std::string text = fmt::format("trials {}", m.trials.size());
  if (!parts.empty()) text += " (" + fmt::format("{}", fmt::join(parts, ", ")) + ")";
  return text + fmt::format(", decisions {}", m.decisions);
}

// Rows of cells, each column as wide as its widest cell, two spaces between columns, the first column (labels)
// left-aligned, numbers right-aligned; a header row is left-aligned when `left_header`.
void write_columns(std::ostream& out, const std::vector<std::vector<std::string>>& rows, bool left_header) {
  std::vector<std::size_t> widths;
  for (const auto& row : rows) {
    widths.resize(std::max(widths.size(), row.size()));
    for (std::size_t i = 0; i < row.size(); ++i) widths[i] = std::max(widths[i], row[i].size());
  }
  for (std::size_t r = 0; r < rows.size(); ++r) {
    std::string line;
    for (std::size_t i = 0; i < rows[r].size(); ++i) {
      if (i > 0) line += "  ";
      const std::string& cell = rows[r][i];
      bool left = (i == 0 && !left_header) || (r == 0 && left_header);
      std::string padding(widths[i] - cell.size(), ' ');
      line += left ? cell + padding : padding + cell;
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << '\n';
  }
}

void write_text(std::ostream& out, const Metrics& m) {
  out << outcome_summary(m) << '\n';
  const CountStatistics* counts[] = {&m.true_positives, &m.true_negatives, &m.false_positives, &m.false_negatives};
  std::vector<std::vector<std::string>> table{
      {"TEST", "true-positives", "true-negatives", "false-positives", "false-negatives"},
      {"avg"},
      {"std"},
      {"min"},
      {"max"},
      {"TOTALS"}};
  for (const CountStatistics* s : counts) {
    table[1].push_back(fmt::format("{:.2f}", s->average));
    table[2].push_back(fmt::format("{:.2f}", s->deviation));
    table[3].push_back(fmt::format("{}", s->min));
    table[4].push_back(fmt::format("{}", s->max));
    table[5].push_back(fmt::format("{}", s->total));
  }
  write_columns(out, table, false);
  write_columns(out,
                {{"accuracy", "precision", "recall", "violation", "worse"},
                 {fmt::format("{:.4f}", m.accuracy), fmt::format("{:.4f}", m.precision),
                  fmt::format("{:.4f}", m.recall), fmt::format("{:.4f}", m.violation), fmt::format("{:.4f}", m.worse)}},
                true);
}

void write_tsv(std::ostream& out, const Metrics& m) {
  out << "metric\tvalue\n";
  out << "trials\t" << m.trials.size() << '\n';
  std::uint64_t other = 0;
  for (const auto& [outcome, count] : m.outcomes)
    if (!is_known_outcome(outcome)) other += count;
  for (std::string_view known : trial_outcomes) {
    auto it = m.outcomes.find(std::string(known));
    out << known << '\t' << (it == m.outcomes.end() ? 0 : it->second) << '\n';
  }
  // One row for the outcomes the format does not know (check refuses them; metrics reads on): a script that adds
  // up the outcome rows finds every trial, and the rows stay the same whatever the traces hold.
  out << "other-outcomes\t" << other << '\n';
  out << "decisions\t" << m.decisions << '\n';
  const std::pair<const char*, const CountStatistics*> counts[] = {{"true-positives", &m.true_positives},
                                                                   {"true-negatives", &m.true_negatives},
                                                                   {"false-positives", &m.false_positives},
                                                                   {"false-negatives", &m.false_negatives}};
  for (const auto& [name, s] : counts) {
    out << name << ".avg\t" << format_number(s->average) << '\n';
    out << name << ".std\t" << format_number(s->deviation) << '\n';
    out << name << ".min\t" << s->min << '\n';
    out << name << ".max\t" << s->max << '\n';
    out << name << ".total\t" << s->total << '\n';
  }
  out << "wrong\t" << m.wrong << '\n';
  out << "wrong-with-violation\t" << m.wrong_with_violation << '\n';
  out << "wrong-with-worse\t" << m.wrong_with_worse << '\n';
  out << "accuracy\t" << format_number(m.accuracy) << '\n';
  out << "precision\t" << format_number(m.precision) << '\n';
  out << "recall\t" << format_number(m.recall) << '\n';
  out << "violation\t" << format_number(m.violation) << '\n';
  out << "worse\t" << format_number(m.worse) << '\n';
}

}  // namespace

void write_metrics(std::ostream& out, const Metrics& metrics, TableFormat format) {
  if (format == TableFormat::Tsv) {
    write_tsv(out, metrics);
  } else {
    write_text(out, metrics);
  }
}

}  // namespace saphari::trace
