#include "saphari/trace/check.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

#include "saphari/trace/writer.hpp"

namespace saphari::trace {
namespace {

class Checker {
 public:
  Checker(std::string file, std::size_t max_errors) : file_(std::move(file)), max_errors_(max_errors) {}

  void accept(const Event& event, std::uint32_t line) {
    if (report_.truncated) return;
    ++report_.events;
    line_ = line;
    std::visit([&](const auto& e) { on(e); }, event);
  }

  CheckReport take() { return std::move(report_); }

 private:
  struct NodeState {
    std::uint32_t allocated_line = 0;
    std::uint32_t removed_line = 0;  // 0 while alive
  };
  struct PendingDispatch {
    std::string behaviour;
    std::uint32_t line = 0;
  };

  void error(std::string message, std::uint32_t note_line = 0, std::string note = {}) {
    if (report_.truncated) return;
    if (report_.errors.size() >= max_errors_) {
      report_.truncated = true;
      return;
    }
    core::Diagnostic diagnostic{{file_, line_, line_ == 0 ? 0u : 1u}, std::move(message), {}, core::Severity::Error};
    if (note_line != 0) diagnostic.notes.push_back({{file_, note_line, 1}, std::move(note)});
    report_.errors.push_back(std::move(diagnostic));
  }

  void time(double t) {
    if (t < last_t_) {
      error(fmt::format("time goes back: t {} after t {}", format_number(t), format_number(last_t_)), last_t_line_,
            fmt::format("t {} here", format_number(last_t_)));
      return;
    }
    last_t_ = t;
    last_t_line_ = line_;
  }

  // Whether `node` is alive; reports the error otherwise. `what` names the referring event in messages.
  bool alive(std::uint64_t node, const std::string& what) {
    auto it = nodes_.find(node);
    if (it == nodes_.end()) {
      error(fmt::format("{} names node {}, which was not allocated", what, node));
      return false;
    }
    if (it->second.removed_line != 0) {
      error(fmt::format("{} names node {}, which was removed", what, node), it->second.removed_line,
            fmt::format("node {} is removed here", node));
      return false;
    }
    return true;
  }

  void on(const Header&) {}

  void on(const TrialBegin& e) {
    ++report_.trials;
    plans_.clear();
    nodes_.clear();
    step_of_node_.clear();
    finished_.clear();
    pending_.clear();
    last_node_ = 0;
    last_t_ = e.t;
    last_t_line_ = line_;
  }

  void on(const Placement& e) { time(e.t); }
  void on(const WmvChange& e) { time(e.t); }
  void on(const WorldEvent& e) { time(e.t); }
  // Plans: a "goal" event announces one ("plan NAME (N steps)"), "plan-done" ends it, "plan-repair" replaces
  // every plan so far; a plan step a dispatch or an observation names must be one of its announced plan's.
  void on(const Supervision& e) {
    time(e.t);
    if (e.kind == "goal" && e.detail.rfind("plan ", 0) == 0) {
      const std::size_t open = e.detail.rfind(" (");
      std::uint64_t steps = 0;
      if (open != std::string::npos && std::sscanf(e.detail.c_str() + open, " (%lu steps)", &steps) == 1) {
        plans_[e.detail.substr(5, open - 5)] = {line_, steps, false, false};
      }
    } else if (e.kind == "plan-done") {
      if (auto it = plans_.find(e.detail); it != plans_.end()) {
        it->second.done = true;
        // Every step must be finished first: completed, observed, implied or substituted (its node removed as
        // accomplished, or an observation implied it).
        for (std::uint64_t k = 1; k <= it->second.steps; ++k) {
          if (!finished_.contains(fmt::format("{}:{}", e.detail, k))) {
            error(fmt::format("plan {} is done before its step {}:{} is finished (completed, observed, implied or "
                              "substituted)",
                              e.detail, e.detail, k),
                  it->second.line, fmt::format("plan {} is announced here", e.detail));
            break;
          }
        }
      } else {
        error(fmt::format("plan-done of plan {}, which no goal event announced", e.detail));
      }
    } else if (e.kind == "plan-repair") {
      for (auto& [name, plan] : plans_) plan.replaced = true;
    } else if (e.kind == "observed") {
      // "ACTION node N PLAN:K" or "ACTION node N PLAN:K, implied by ACTION".
      const std::size_t implied = e.detail.find(", implied by ");
      const std::string named = e.detail.substr(0, implied);
      const std::size_t space = named.rfind(' ');
      if (space != std::string::npos && named.find(':', space) != std::string::npos) {
        plan_step(named.substr(space + 1), "an observed action");
        if (implied != std::string::npos) finished_.insert(named.substr(space + 1));
      }
    }
  }

  void plan_step(const std::string& step, const std::string& what) {
    const std::size_t colon = step.rfind(':');
    std::uint64_t k = 0;
    if (colon == std::string::npos || std::sscanf(step.c_str() + colon + 1, "%lu", &k) != 1) {
      error(fmt::format("{} names plan step \"{}\", which is not PLAN:STEP", what, step));
      return;
    }
    // A plan no goal event announced (a hand-written trace) is not known well enough to check.
    auto it = plans_.find(step.substr(0, colon));
    if (it != plans_.end() && (k < 1 || k > it->second.steps)) {
      error(fmt::format("{} names plan step {}, but plan {} has {} steps", what, step, it->first, it->second.steps),
            it->second.line, fmt::format("plan {} is announced here", it->first));
    }
  }

  void on(const NodeEvent& e) {
    time(e.t);
    std::string what = fmt::format("a \"node\" event ({})", e.op);
    if (e.op == "allocated") {
      if (auto it = nodes_.find(e.node); it != nodes_.end()) {
        error(fmt::format("node {} is allocated again: ids are never reused", e.node), it->second.allocated_line,
              fmt::format("node {} is allocated here", e.node));
        return;
      }
      if (e.node == 0) {
        error("node 0 is allocated: ids count from 1 (0 means none)");
        return;
      }
      if (e.node < last_node_) {
        error(fmt::format("node {} is allocated after node {}: ids are allocated in increasing order", e.node,
                          last_node_));
      }
      if (e.parent != 0) alive(e.parent, fmt::format("the allocation of node {}", e.node));
      nodes_[e.node] = NodeState{line_, 0};
      // A plan step's node is allocated with its step, PLAN:K, for detail.
      if (e.detail.find(':') != std::string::npos && e.detail.find(' ') == std::string::npos) {
        step_of_node_[e.node] = e.detail;
      }
      last_node_ = std::max(last_node_, e.node);
    } else if (e.op == "expanded" || e.op == "goal-bonus") {
      alive(e.node, what);
    } else if (e.op == "removed") {
      if (alive(e.node, what)) nodes_[e.node].removed_line = line_;
      auto step = step_of_node_.find(e.node);
      if (step != step_of_node_.end() && (e.detail == "accomplished" || e.detail == "parent-accomplished")) {
        finished_.insert(step->second);
      }
    } else {
      error(fmt::format("unknown node op \"{}\" (allocated, expanded, removed, goal-bonus)", e.op));
    }
  }

  void on(const Activation& e) {
    time(e.t);
    if (e.node != 0) alive(e.node, fmt::format("the activation of {}", e.behaviour));
  }

  void on(const Contention& e) {
    time(e.t);
    bool winner_found = e.winner.empty();
    for (const Candidate& c : e.candidates) {
      alive(c.node, fmt::format("contention candidate {}", c.behaviour));
      winner_found = winner_found || c.behaviour == e.winner;
    }
    if (!winner_found) error(fmt::format("contention won by {}, which is not among its candidates", e.winner));
  }

  void on(const Dispatch& e) {
    time(e.t);
    alive(e.node, fmt::format("the dispatch of {}", e.behaviour));
    if (!e.plan_step.empty()) plan_step(e.plan_step, fmt::format("the dispatch of {}", e.behaviour));
    pending_[e.node].push_back({e.behaviour, line_});
  }

  void on(const Completion& e) {
    time(e.t);
    // A completion without its dispatch is one error, whatever its node; with it, the node must still be alive.
    auto it = pending_.find(e.node);
    if (it == pending_.end() || it->second.empty()) {
      error(fmt::format("completion of {} (node {}), which was not dispatched", e.behaviour, e.node));
      return;
    }
    PendingDispatch dispatch = it->second.front();
    it->second.erase(it->second.begin());
    if (it->second.empty()) pending_.erase(it);
    if (dispatch.behaviour != e.behaviour) {
      error(fmt::format("completion of {} for node {}, which was dispatched as {}", e.behaviour, e.node,
                        dispatch.behaviour),
            dispatch.line, "the dispatch is here");
    }
    alive(e.node, fmt::format("the completion of {}", e.behaviour));
  }

  void on(const Decision& e) {
    time(e.t);
    bool found = false;
    for (const DecisionCandidate& c : e.candidates) found = found || c.action == e.selected;
    if (!found) error(fmt::format("decision selects {}, which is not among its candidates", e.selected));
  }

  void on(const DialogueMove& e) {
    time(e.t);
    if (!e.task.empty() && e.move.rfind("execute/", 0) != 0) {
      error(fmt::format("dialogue move {} allocates task {}: only an execute/ move allocates one", e.move, e.task));
    }
  }

  void on(const TrialEnd& e) {
    time(e.t);
    if (std::find(trial_outcomes.begin(), trial_outcomes.end(), e.outcome) == trial_outcomes.end()) {
      error(fmt::format("unknown trial outcome \"{}\" ({})", e.outcome, fmt::join(trial_outcomes, ", ")));
    }
    if (e.outcome != "achieved") return;
    for (const auto& [name, plan] : plans_) {
      if (plan.done || plan.replaced) continue;
      error(fmt::format("trial {} ends \"achieved\" while plan {} is neither done nor replaced", e.trial, name),
            plan.line, fmt::format("plan {} is announced here", name));
    }
    for (const auto& [node, dispatches] : pending_) {
      for (const PendingDispatch& d : dispatches) {
        error(fmt::format("trial {} ends \"{}\" while {} (node {}) has no completion", e.trial, e.outcome, d.behaviour,
                          node),
              d.line, "it is dispatched here");
      }
    }
  }

  std::string file_;
  std::size_t max_errors_;
  CheckReport report_;
  std::uint32_t line_ = 0;
  double last_t_ = 0;
  std::uint32_t last_t_line_ = 0;
  std::uint64_t last_node_ = 0;
  std::map<std::uint64_t, NodeState> nodes_;
  std::map<std::uint64_t, std::string> step_of_node_;              // a plan step's node -> PLAN:K
  std::set<std::string> finished_;                                 // the plan steps finished, PLAN:K
  std::map<std::uint64_t, std::vector<PendingDispatch>> pending_;  // node -> its dispatches without completion
  struct PlanState {
    std::uint32_t line = 0;  // of its goal event
    std::uint64_t steps = 0;
    bool done = false;
    bool replaced = false;
  };
  std::map<std::string, PlanState> plans_;  // by name, in the current trial
};

}  // namespace

CheckReport check(const Trace& trace, std::size_t max_errors) {
  Checker checker(trace.file, max_errors);
  for (std::size_t i = 0; i < trace.events.size(); ++i) {
    checker.accept(trace.events[i], i < trace.lines.size() ? trace.lines[i] : 0);
  }
  return checker.take();
}

CheckReport check_file(const std::string& path, std::size_t max_errors) {
  Checker checker(input_name(path), max_errors);
  read_trace_file(path, [&](const Event& event, std::uint32_t line) { checker.accept(event, line); });
  return checker.take();
}

}  // namespace saphari::trace
