#include "saphari/trace/summary.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <stdexcept>
#include <string_view>
#include <type_traits>

namespace saphari::trace {
namespace {

// The plan of a plan step "NAME:K" (the name may hold ':' itself, the number does not).
std::string plan_of_step(const std::string& step) {
  std::size_t colon = step.rfind(':');
  return colon == std::string::npos ? step : step.substr(0, colon);
}

bool starts_with(std::string_view text, std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; }

// "plan NAME (N steps)": the name and N; nullopt for a goal that is no plan (a task).
std::optional<std::pair<std::string, std::uint64_t>> parse_plan_goal(const std::string& detail) {
  constexpr std::string_view prefix = "plan ";
  constexpr std::string_view suffix = " steps)";
  if (!starts_with(detail, prefix) || detail.size() < prefix.size() + suffix.size() ||
      detail.compare(detail.size() - suffix.size(), suffix.size(), suffix) != 0) {
    return std::nullopt;
  }
  std::size_t open = detail.rfind(" (");
  if (open == std::string::npos || open < prefix.size()) return std::nullopt;
  std::string count = detail.substr(open + 2, detail.size() - suffix.size() - open - 2);
  if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  return std::pair{detail.substr(prefix.size(), open - prefix.size()), std::stoull(count)};
}

// "TEXT node N[ NAME:K]": the action and its plan step (empty when none).
std::pair<std::string, std::string> parse_observed(const std::string& detail) {
  std::size_t at = detail.rfind(" node ");
  if (at == std::string::npos) return {detail, ""};
  std::size_t space = detail.find(' ', at + 6);
  return {detail.substr(0, at), space == std::string::npos ? "" : detail.substr(space + 1)};
}

// "A for B (NAME:K)[; watching C]"; a detail of another form is kept whole as the substitute.
Substitution parse_substitution(double t, const std::string& detail) {
  Substitution s{.t = t};
  std::string head = detail;
  constexpr std::string_view watching = "; watching ";
  if (std::size_t w = detail.find(watching); w != std::string::npos) {
    head = detail.substr(0, w);
    s.watching = detail.substr(w + watching.size());
  }
  std::size_t for_at = head.find(" for ");
  std::size_t open = head.rfind(" (");
  if (for_at == std::string::npos || open == std::string::npos || open < for_at || head.back() != ')') {
    s.substitute = detail;
    s.watching.clear();
    return s;
  }
  s.substitute = head.substr(0, for_at);
  s.replaced = head.substr(for_at + 5, open - for_at - 5);
  s.plan_step = head.substr(open + 2, head.size() - open - 3);
  return s;
}

}  // namespace

std::uint64_t PlanSummary::left() const {
  if (!steps) return 0;
  std::uint64_t done = by_robot + by_others;
  return done >= *steps ? 0 : *steps - done;
}

PlanSummary& SummaryBuilder::plan(const std::string& name) {
  for (PlanSummary& p : open_->plans) {
    if (p.name == name) return p;
  }
  open_->plans.push_back(PlanSummary{.name = name});
  return open_->plans.back();
}

void SummaryBuilder::count_step(const std::string& plan_step, bool by_robot, bool substituted) {
  // A step counts once, by whoever did it first: the executive accomplishes a step once, but a hand-written or
  // future trace may say it twice.
  if (!steps_done_.insert(plan_step).second) return;
  PlanSummary& p = plan(plan_of_step(plan_step));
  if (by_robot) {
    ++p.by_robot;
    if (substituted) ++p.substituted;
  } else {
    ++p.by_others;
  }
}

void SummaryBuilder::add(const Event& event, const std::string& file) {
  if (std::holds_alternative<Header>(event)) return;
  if (const auto* begin = std::get_if<TrialBegin>(&event)) {
    if (open_) throw std::invalid_argument("summary: a trial begins inside another");
    open_ = TrialSummary{.file = file, .trial = begin->trial, .seed = begin->seed};
    running_.clear();
    substituting_.clear();
    steps_done_.clear();
    locations_.clear();
    return;
  }
  if (!open_) throw std::invalid_argument("summary: an event outside a trial");
  TrialSummary& trial = *open_;
  if (const auto* end = std::get_if<TrialEnd>(&event)) {
    trial.outcome = end->outcome;
    trial.end = end->t;
    trial.dispatches = end->dispatches;
    trial.path = end->path;
    summary_.trials.push_back(std::move(trial));
    open_.reset();
  } else if (const auto* dispatch = std::get_if<Dispatch>(&event)) {
    running_[dispatch->node] = trial.timeline.size();
    trial.timeline.push_back(TimelineEntry{dispatch->t, dispatch->behaviour, dispatch->plan_step, ""});
  } else if (const auto* completion = std::get_if<Completion>(&event)) {
    std::string plan_step;
    if (auto it = running_.find(completion->node); it != running_.end()) {
      trial.timeline[it->second].outcome = completion->outcome;
      plan_step = trial.timeline[it->second].plan_step;
      running_.erase(it);
    }
    if (completion->outcome == "done") {
      if (!plan_step.empty()) count_step(plan_step, true, false);
    } else if (completion->outcome == "interrupted") {
      trial.interruptions.push_back(SummaryItem{completion->t, completion->behaviour, completion->detail});
    } else {
      trial.failures.push_back(SummaryItem{completion->t, completion->behaviour, completion->detail});
    }
  } else if (const auto* placement = std::get_if<Placement>(&event)) {
    if (placement->kind == "location") locations_.insert(placement->name);
  } else if (const auto* world = std::get_if<WorldEvent>(&event)) {
    const std::vector<std::string>& args = world->arguments;
    std::string detail;
    if (world->what == "believes" && args.size() == 2) {
      if (args[1] == "unknown") {
        detail = fmt::format("does not know where {} is", args[0]);
      } else if (args[1] == "elsewhere") {
        detail = fmt::format("believes {} elsewhere", args[0]);
      } else if (locations_.count(args[1]) != 0) {
        detail = fmt::format("believes {} at {}", args[0], args[1]);
      } else {
        detail = fmt::format("believes {} holds {}", args[1], args[0]);
      }
    } else if ((world->what == "diverges" || world->what == "agrees") && args.size() == 1) {
      detail = fmt::format("{} on {}", world->what, args[0]);
    } else if (world->what == "blocked") {
      detail = fmt::format("blocked: {}", fmt::join(args, " "));
    }
    if (!detail.empty()) trial.humans.push_back(SummaryItem{world->t, world->agent, std::move(detail)});
  } else if (const auto* move = std::get_if<DialogueMove>(&event)) {
    trial.dialogue.push_back(*move);
  } else if (const auto* supervision = std::get_if<Supervision>(&event)) {
    const std::string& kind = supervision->kind;
    const std::string& detail = supervision->detail;
    if (kind == "goal") {
      if (auto goal = parse_plan_goal(detail)) {
        plan(goal->first).steps = goal->second;
      } else {
        trial.tasks.push_back(detail);
      }
    } else if (kind == "monitor") {
      ++trial.monitored;
    } else if (kind == "observed") {
      auto [action, plan_step] = parse_observed(detail);
      if (!plan_step.empty()) count_step(plan_step, false, false);
      trial.observed.push_back(SummaryItem{supervision->t, action, plan_step});
    } else if (kind == "plan-step") {
      // The step gained k_p: its dispatch is in the timeline.
    } else if (kind == "substitution") {
      Substitution s = parse_substitution(supervision->t, detail);
      if (!s.plan_step.empty()) substituting_[s.plan_step] = trial.substitutions.size();
      trial.substitutions.push_back(std::move(s));
    } else if (kind == "substituted") {
      // "NAME:K done by A"
      std::string plan_step = detail.substr(0, detail.find(" done by "));
      count_step(plan_step, true, true);
      if (auto it = substituting_.find(plan_step); it != substituting_.end()) {
        trial.substitutions[it->second].done_at = supervision->t;
      }
    } else if (kind == "plan-done") {
      plan(detail).done_at = supervision->t;
    } else if (kind == "plan-repair" || kind == "action-repair") {
      trial.repairs.push_back(SummaryItem{supervision->t, detail, kind == "plan-repair" ? "plan" : "action"});
    } else {
      trial.other[kind].push_back(SummaryItem{supervision->t, detail, ""});
    }
  }
}

Summary summarize(const Trace& trace) {
  SummaryBuilder builder;
  for (const Event& event : trace.events) builder.add(event, trace.file);
  return builder.result();
}

Summary summarize_files(const std::vector<std::string>& paths) {
  SummaryBuilder builder;
  for (const std::string& path : paths) {
    std::string name = input_name(path);
    read_trace_file(path, [&](const Event& event, std::uint32_t) { builder.add(event, name); });
  }
  return builder.result();
}

namespace {

std::string seconds(double t) { return fmt::format("{:.2f}", t); }

// Where a line may not break: "at 4.00 s" stays whole. write_wrapped prints it as a space.
constexpr char glue = '\x01';

std::string at(double t) { return fmt::format("at{}{:.2f}{}s", glue, t, glue); }

std::string unglued(std::string text) {
  std::replace(text.begin(), text.end(), glue, ' ');
  return text;
}

// Columns on a terminal: UTF-8 continuation bytes take none.
std::size_t columns(std::string_view text) {
  std::size_t n = 0;
  for (char c : text) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return n;
}

// "  LABEL: " then the pieces joined by `separator`, wrapped before `width` (a piece is never split; a line
// that breaks ends with the separator's visible part, and the next is indented under the first piece).
void write_wrapped(std::ostream& out, const std::string& label, const std::vector<std::string>& pieces,
                   std::string_view separator, std::size_t width) {
  std::string line = "  " + label + ": ";
  std::string indent(columns(line), ' ');
  std::string_view visible = separator;
  while (!visible.empty() && visible.back() == ' ') visible.remove_suffix(1);
  bool first = true;
  for (const std::string& piece : pieces) {
    if (first) {
      line += piece;
      first = false;
    } else if (columns(line) + columns(separator) + columns(piece) > width) {
      out << unglued(line) << visible << '\n';
      line = indent + piece;
    } else {
      line += separator;
      line += piece;
    }
  }
  out << unglued(line) << '\n';
}

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> result;
  std::size_t at = 0;
  while (at <= text.size()) {
    std::size_t space = text.find(' ', at);
    if (space == std::string::npos) space = text.size();
    if (space > at) result.push_back(text.substr(at, space - at));
    at = space + 1;
  }
  return result;
}

// One line per item (wrapped at spaces), "none" without any, at most max_entries then "... and N more".
void write_items(std::ostream& out, const std::string& label, const std::vector<std::string>& items,
                 const SummaryOptions& options) {
  if (items.empty()) {
    out << "  " << label << ": none\n";
    return;
  }
  std::size_t shown = options.max_entries == 0 ? items.size() : std::min(items.size(), options.max_entries);
  for (std::size_t i = 0; i < shown; ++i) write_wrapped(out, label, words(items[i]), " ", options.width);
  if (shown < items.size()) out << "  " << label << ": ... and " << items.size() - shown << " more\n";
}

// The entries joined by " · ", at most max_entries then "... and N more".
void write_list(std::ostream& out, const std::string& label, std::vector<std::string> entries,
                const SummaryOptions& options) {
  if (entries.empty()) entries.push_back("none");
  if (options.max_entries != 0 && entries.size() > options.max_entries) {
    std::size_t more = entries.size() - options.max_entries;
    entries.resize(options.max_entries);
    entries.push_back(fmt::format("... and {} more", more));
  }
  write_wrapped(out, label, entries, " \u00b7 ", options.width);
}

// "1.00 s heard H -> MOVE (BELIEF 0.55)", with ": TASK" after an execute's move and "(surprise: ...)" after
// what was heard when the belief restarted; the first move, which heard nothing, has no "heard". The time and
// the state with its probability are never split.
std::string dialogue_item(const DialogueMove& m) {
  std::string item = fmt::format("{:.2f}{}s", m.t, glue);
  if (!m.heard.empty()) item += " heard " + m.heard;
  if (m.surprise) item += " (surprise: belief restarted from b0)";
  item += " -> " + m.move;
  if (!m.task.empty()) item += ": " + m.task;
  item += fmt::format(" ({}{}{:.2f})", m.belief, glue, m.probability);
  return item;
}

std::string plural(std::uint64_t n, std::string_view one, std::string_view many) {
  return fmt::format("{} {}", n, n == 1 ? one : many);
}

void write_trial(std::ostream& out, const TrialSummary& trial, const SummaryOptions& options) {
  if (options.show_files) out << trial.file << ": ";
  out << fmt::format("trial {} (seed {}): {} at {} s, {}, robot drove {:.2f} m\n", trial.trial, trial.seed,
                     trial.outcome, seconds(trial.end), plural(trial.dispatches, "dispatch", "dispatches"), trial.path);
  for (const PlanSummary& p : trial.plans) {
    std::vector<std::string> clauses{fmt::format("{} steps", p.steps ? std::to_string(*p.steps) : "?")};
    clauses.push_back(fmt::format("{} by the robot", p.by_robot));
    if (p.substituted > 0) clauses.back() += fmt::format(" ({} substituted)", p.substituted);
    clauses.push_back(fmt::format("{} by others (observed)", p.by_others));
    if (p.steps) clauses.push_back(fmt::format("{} left", p.left()));
    if (p.done_at) clauses.push_back("done " + at(*p.done_at));
    write_wrapped(out, "plan " + p.name, clauses, ", ", options.width);
  }
  for (const std::string& task : trial.tasks) out << "  task: " << task << '\n';

  std::vector<std::string> items;
  // Only a trial with a dialogue manager has the line: the summaries of the others stay as they were.
  if (!trial.dialogue.empty()) {
    for (const DialogueMove& m : trial.dialogue) items.push_back(dialogue_item(m));
    write_items(out, "dialogue", items, options);
    items.clear();
  }
  for (const Substitution& s : trial.substitutions) {
    std::string item = s.replaced.empty()
                           ? fmt::format("{} {}", s.substitute, at(s.t))
                           : fmt::format("{} for {} ({}) {}", s.substitute, s.replaced, s.plan_step, at(s.t));
    item += s.done_at ? ", done " + at(*s.done_at) : std::string(", not done");
    if (!s.watching.empty()) item += "; watching " + s.watching;
    items.push_back(std::move(item));
  }
  write_items(out, "substituted", items, options);
  items.clear();
  for (const SummaryItem& i : trial.interruptions) {
    items.push_back(i.detail.empty() ? fmt::format("{} {}", i.what, at(i.t))
                                     : fmt::format("{} {} ({})", i.what, at(i.t), i.detail));
  }
  write_items(out, "interrupted", items, options);
  items.clear();
  for (const SummaryItem& i : trial.failures) {
    items.push_back(i.detail.empty() ? fmt::format("{} {}", i.what, at(i.t))
                                     : fmt::format("{} {} ({})", i.what, at(i.t), i.detail));
  }
  write_items(out, "failed", items, options);
  items.clear();
  for (const SummaryItem& i : trial.repairs) {
    items.push_back(fmt::format("{} {}: {}", i.detail, at(i.t), i.what));
  }
  write_items(out, "repaired", items, options);
  for (const auto& [kind, events] : trial.other) {
    items.clear();
    for (const SummaryItem& i : events) items.push_back(fmt::format("{} {}", seconds(i.t), i.what));
    write_list(out, fmt::format("supervision {} ({})", kind, events.size()), items, options);
  }

  items.clear();
  for (const TimelineEntry& e : trial.timeline) {
    std::string entry = fmt::format("{} {}", seconds(e.t), e.behaviour);
    if (e.outcome.empty()) {
      entry += " (unfinished)";
    } else if (e.outcome != "done") {
      entry += " (" + e.outcome + ")";
    }
    items.push_back(std::move(entry));
  }
  write_list(out, "timeline", items, options);
  if (trial.monitored > 0 || !trial.observed.empty()) {
    items.clear();
    for (const SummaryItem& i : trial.observed) items.push_back(fmt::format("{} {}", seconds(i.t), i.what));
    write_list(out, fmt::format("observed ({} watched)", trial.monitored), items, options);
  }
  // Only a trial whose humans have beliefs or were blocked has the line.
  if (!trial.humans.empty()) {
    items.clear();
    for (const SummaryItem& i : trial.humans) items.push_back(fmt::format("{} {} {}", seconds(i.t), i.what, i.detail));
    write_list(out, "humans", items, options);
  }
}

}  // namespace

void write_summary(std::ostream& out, const Summary& summary, const SummaryOptions& options) {
  std::map<std::string, std::uint64_t> outcomes{{"achieved", 0}, {"stuck", 0}, {"time-limit", 0}};
  for (std::size_t i = 0; i < summary.trials.size(); ++i) {
    if (i > 0) out << '\n';
    write_trial(out, summary.trials[i], options);
    ++outcomes[summary.trials[i].outcome];
  }
  if (summary.trials.size() > 1) {
    std::string line = fmt::format("\n{} trials: achieved {}, stuck {}, time-limit {}", summary.trials.size(),
                                   outcomes["achieved"], outcomes["stuck"], outcomes["time-limit"]);
    for (const auto& [outcome, count] : outcomes) {
      if (outcome != "achieved" && outcome != "stuck" && outcome != "time-limit") {
        line += fmt::format(", {} {}", outcome, count);
      }
    }
    out << line << '\n';
  }
}

}  // namespace saphari::trace
