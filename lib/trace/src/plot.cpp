#include "saphari/trace/plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <utility>

#include "saphari/core/diagnostic.hpp"
#include "saphari/trace/reader.hpp"

namespace saphari::trace {
namespace {

struct Sample {
  double t = 0;
  double inverse_e = 0;
  double mu = 0;
};

struct NodeSeries {
  std::string text;
  std::vector<Sample> samples;
};

bool glob_matches(const std::string& text, const std::string& pattern) {
  // Iterative with one backtrack point (the last '*'): linear enough for node texts.
  std::size_t t = 0;
  std::size_t p = 0;
  std::size_t star = std::string::npos;
  std::size_t star_t = 0;
  while (t < text.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == text[t])) {
      ++t;
      ++p;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      star_t = t;
    } else if (star != std::string::npos) {
      p = star + 1;
      t = ++star_t;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

// Collects the chosen trial's activations, winners and dispatches as the reader streams the events.
class PlotBuilder {
 public:
  PlotBuilder(const PlotOptions& options, std::string file) : options_(options), file_(std::move(file)) {}

  void add(const Event& event, std::uint32_t line) {
    if (const auto* begin = std::get_if<TrialBegin>(&event)) {
      if (!trial_ && (!options_.trial || *options_.trial == begin->trial)) {
        trial_ = begin->trial;
        seed_ = begin->seed;
        in_trial_ = true;
      }
      return;
    }
    if (!in_trial_) return;
    if (std::holds_alternative<TrialEnd>(event)) {
      in_trial_ = false;
    } else if (const auto* node = std::get_if<NodeEvent>(&event)) {
      if (node->op == "allocated") nodes_[node->node].text = node->schema;
    } else if (const auto* activation = std::get_if<Activation>(&event)) {
      add_activation(*activation, line);
    } else if (const auto* contention = std::get_if<Contention>(&event)) {
      for (const Candidate& candidate : contention->candidates) {
        if (candidate.behaviour == contention->winner && won_.insert(candidate.node).second) {
          winners_.push_back(candidate.node);
        }
      }
    } else if (const auto* dispatch = std::get_if<Dispatch>(&event)) {
      if (dispatch->behaviour != last_dispatch_) markers_.push_back({.x = dispatch->t, .label = dispatch->behaviour});
      last_dispatch_ = dispatch->behaviour;
    }
  }

  TracePlot result() const {
    if (!trial_) {
      throw core::InputError({file_, 0, 0}, options_.trial
                                                ? fmt::format("trial {} is not in the trace", *options_.trial)
                                                : std::string("the trace has no trial"));
    }
    TracePlot plot;
    std::vector<std::uint64_t> chosen = chosen_nodes(plot.notes);
    plot.chart.title = fmt::format("trial {} (seed {}): {} of the chosen nodes over time", *trial_, seed_,
                                   options_.value == PlotValue::Emphasis ? "1/e"
                                   : options_.value == PlotValue::Mu     ? "\u03bc"
                                                                         : "1/e and \u03bc");
    plot.chart.x_label = "virtual time (s)";
    if (options_.value != PlotValue::Mu) {
      plot.chart.panels.push_back(panel(chosen, "1/e (1 / emphasis)", &Sample::inverse_e));
    }
    if (options_.value != PlotValue::Emphasis) {
      plot.chart.panels.push_back(panel(chosen, "\u03bc (magnitude)", &Sample::mu));
    }
    plot.chart.markers = markers_;
    return plot;
  }

 private:
  void add_activation(const Activation& activation, std::uint32_t line) {
    if (activation.node == 0) return;  // no released node carries it: nothing to plot
    if (!(activation.e > 0) || !std::isfinite(activation.e)) {
      throw core::InputError({file_, line, 1}, fmt::format("the activation of node {} has the emphasis {}, which has "
                                                           "no 1/e to plot",
                                                           activation.node, activation.e));
    }
    NodeSeries& series = nodes_[activation.node];
    if (series.text.empty()) series.text = activation.behaviour;
    series.samples.push_back({.t = activation.t, .inverse_e = 1 / activation.e, .mu = activation.mu});
  }

  void choose(std::vector<std::uint64_t>& chosen, std::uint64_t node) const {
    if (std::find(chosen.begin(), chosen.end(), node) == chosen.end()) chosen.push_back(node);
  }

  std::vector<std::uint64_t> chosen_nodes(std::vector<std::string>& notes) const {
    std::vector<std::uint64_t> chosen;
    for (std::uint64_t node : options_.nodes) {
      if (!nodes_.count(node)) {
        throw core::InputError({file_, 0, 0}, fmt::format("node {} is not allocated in trial {}", node, *trial_));
      }
      if (nodes_.at(node).samples.empty()) {
        notes.push_back(fmt::format("node {} ({}) has no activation in trial {}", node, nodes_.at(node).text, *trial_));
      }
      choose(chosen, node);
    }
    for (const std::string& pattern : options_.patterns) {
      std::size_t matched = 0;
      std::size_t plotted = 0;
      for (const auto& [node, series] : nodes_) {
        if (!text_matches(series.text, pattern)) continue;
        ++matched;
        if (series.samples.empty()) continue;
        ++plotted;
        choose(chosen, node);
      }
      if (matched == 0) {
        throw core::InputError({file_, 0, 0}, fmt::format("no node of trial {} matches '{}'", *trial_, pattern));
      }
      if (plotted == 0) {
        throw core::InputError({file_, 0, 0}, fmt::format("the {} node{} of trial {} that match '{}' have no "
                                                          "activation to plot",
                                                          matched, matched == 1 ? "" : "s", *trial_, pattern));
      }
    }
    if (options_.nodes.empty() && options_.patterns.empty()) {
      if (winners_.empty()) {
        throw core::InputError({file_, 0, 0}, fmt::format("no node won a contention in trial {}: choose nodes with "
                                                          "--nodes or --match",
                                                          *trial_));
      }
      std::size_t count = std::min(winners_.size(), options_.max_default_series);
      chosen.assign(winners_.begin(), winners_.begin() + static_cast<std::ptrdiff_t>(count));
      if (count < winners_.size()) {
        notes.push_back(
            fmt::format("plotting the first {} of the {} nodes that won a contention in trial {}; choose "
                        "others with --nodes or --match",
                        count, winners_.size(), *trial_));
      } else {
        notes.push_back(fmt::format("plotting the {} node{} that won a contention in trial {}", count,
                                    count == 1 ? "" : "s", *trial_));
      }
    }
    return chosen;
  }

  std::string label(const std::vector<std::uint64_t>& chosen, std::uint64_t node) const {
    const std::string& text = nodes_.at(node).text;
    bool shared = std::any_of(chosen.begin(), chosen.end(),
                              [&](std::uint64_t other) { return other != node && nodes_.at(other).text == text; });
    return shared ? fmt::format("{} #{}", text, node) : text;
  }

  plot::Panel panel(const std::vector<std::uint64_t>& chosen, const char* y_label, double Sample::*value) const {
    plot::Panel panel{.y_label = y_label};
    for (std::uint64_t node : chosen) {
      // trace-replay(1) promises a point at each activation: a node activated once, or twice a cycle apart, has
      // a line too short to see.
      plot::Series series{.name = label(chosen, node), .dots = true};
      for (const Sample& sample : nodes_.at(node).samples) series.points.push_back({sample.t, sample.*value});
      panel.series.push_back(std::move(series));
    }
    return panel;
  }

  const PlotOptions& options_;
  std::string file_;
  std::optional<std::uint64_t> trial_;
  std::uint64_t seed_ = 0;
  bool in_trial_ = false;
  std::map<std::uint64_t, NodeSeries> nodes_;  // ordered by id: patterns choose in id order
  std::vector<std::uint64_t> winners_;         // in the order of their first win
  std::set<std::uint64_t> won_;
  std::vector<plot::Marker> markers_;
  std::string last_dispatch_;
};

}  // namespace

bool text_matches(const std::string& text, const std::string& pattern) {
  if (pattern.find_first_of("*?") == std::string::npos) return text.find(pattern) != std::string::npos;
  return glob_matches(text, pattern);
}

TracePlot plot_trace(std::istream& in, const std::string& file, const PlotOptions& options) {
  PlotBuilder builder(options, file);
  read_trace(in, file, [&](const Event& event, std::uint32_t line) { builder.add(event, line); });
  return builder.result();
}

TracePlot plot_trace_file(const std::string& path, const PlotOptions& options) {
  PlotBuilder builder(options, input_name(path));
  read_trace_file(path, [&](const Event& event, std::uint32_t line) { builder.add(event, line); });
  return builder.result();
}

}  // namespace saphari::trace
