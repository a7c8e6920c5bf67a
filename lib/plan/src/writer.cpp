#include "saphari/plan/writer.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "saphari/core/file_header.hpp"

namespace saphari::plan {
namespace {

std::string header(const Plan& plan) {
  return core::header_line(
      {"saphari-plan", plan_format_version, "hatp-plan", std::string(core::saphari_version()), plan.seed});
}

void check_name(std::string_view name, std::string_view what) {
  if (!is_plan_name(name)) {
    throw std::invalid_argument(fmt::format("cannot write a plan with {} '{}': not a plan name", what, name));
  }
}

// Checks every name before anything is written, so that a refused plan writes nothing.
void check_names(const Plan& plan) {
  if (!plan.domain.empty()) check_name(plan.domain, "domain name");
  if (!plan.problem.empty()) check_name(plan.problem, "problem name");
  for (const Action& action : plan.actions) {
    check_name(action.name, "action name");
    for (const std::string& argument : action.arguments) check_name(argument, "argument");
    for (const std::string& actor : action.actors) check_name(actor, "actor");
  }
  for (const RulePenalty& p : plan.penalties) check_name(p.rule, "rule name");
  for (const Decomposition& d : plan.decompositions) {
    check_name(d.task, "task name");
    check_name(d.method, "method name");
    for (const std::string& argument : d.arguments) check_name(argument, "argument");
  }
}

void append_words(std::string& line, const std::vector<std::string>& words) {
  for (const std::string& word : words) {
    line += ' ';
    line += word;
  }
}

void append_ids(std::string& line, const std::vector<StepId>& ids) {
  for (StepId id : ids) fmt::format_to(std::back_inserter(line), " {}", id);
}

std::string action_body(const Action& action) {
  std::string line = fmt::format("{} {}", action.id, action.name);
  append_words(line, action.arguments);
  return line;
}

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : ",") + w;
  return text;
}

std::string joined(const std::vector<StepId>& ids) {
  std::string text;
  for (StepId id : ids) text += fmt::format("{}{}", text.empty() ? "" : ",", id);
  return text;
}

std::string annotated_action(const Action& action) {
  std::string line = action_body(action);
  if (!action.actors.empty()) line += " actors=" + joined(action.actors);
  line += fmt::format(" cost={} duration={} start={} end={}", format_number(action.cost),
                      format_number(action.duration), format_number(action.start), format_number(action.end));
  if (!action.after.empty()) line += " after=" + joined(action.after);
  return line;
}

std::string decomposition_body(const Decomposition& d) {
  std::string line = fmt::format("{} {}", d.id, d.task);
  append_words(line, d.arguments);
  line += " -> ";
  line += d.method;
  append_ids(line, d.subtasks);
  return line;
}

std::string root_line(const Plan& plan) {
  std::string line = "root";
  append_ids(line, plan.root);
  return line;
}

void write_native(std::ostream& out, const Plan& plan) {
  std::string text = header(plan) + '\n';
  if (!plan.domain.empty()) text += "domain " + plan.domain + '\n';
  if (!plan.problem.empty()) text += "problem " + plan.problem + '\n';
  text += fmt::format("length {}\n", plan.actions.size());
  if (plan.annotated) {
    text += "cost " + format_number(plan.cost) + '\n';
    text += "action-cost " + format_number(plan.action_cost) + '\n';
    for (const RulePenalty& p : plan.penalties) text += "penalty " + p.rule + ' ' + format_number(p.penalty) + '\n';
    text += "makespan " + format_number(plan.makespan) + '\n';
    if (!plan.optimality.empty()) text += "optimality " + plan.optimality + '\n';
    for (const Stream& stream : plan.streams) {
      text += "stream " + stream.agent;
      append_ids(text, stream.actions);
      text += '\n';
    }
  }
  for (const Action& action : plan.actions) {
    text += "action " + (plan.annotated ? annotated_action(action) : action_body(action)) + '\n';
  }
  text += root_line(plan) + '\n';
  for (const Decomposition& d : plan.decompositions) text += "task " + decomposition_body(d) + '\n';
  out << text;
}

void write_ipc(std::ostream& out, const Plan& plan) {
  std::string text = header(plan) + "\n==>\n";
  for (const Action& action : plan.actions) text += action_body(action) + '\n';
  text += root_line(plan) + '\n';
  for (const Decomposition& d : plan.decompositions) text += decomposition_body(d) + '\n';
  text += "<==\n";
  out << text;
}

void write_json(std::ostream& out, const Plan& plan) {
  using nlohmann::ordered_json;
  ordered_json document;
  document["format"] = "saphari-plan";
  document["version"] = plan_format_version;
  document["tool"] = "hatp-plan";
  document["tool_version"] = std::string(core::saphari_version());
  document["seed"] = plan.seed;
  document["domain"] = plan.domain;
  document["problem"] = plan.problem;
  if (plan.annotated) {
    document["cost"] = plan.cost;
    document["action_cost"] = plan.action_cost;
    ordered_json penalties = ordered_json::array();
    for (const RulePenalty& p : plan.penalties) penalties.push_back({{"rule", p.rule}, {"penalty", p.penalty}});
    document["penalties"] = std::move(penalties);
    document["makespan"] = plan.makespan;
    if (!plan.optimality.empty()) document["optimality"] = plan.optimality;
    ordered_json streams = ordered_json::array();
    for (const Stream& stream : plan.streams) streams.push_back({{"agent", stream.agent}, {"actions", stream.actions}});
    document["streams"] = std::move(streams);
  }
  ordered_json actions = ordered_json::array();
  for (const Action& action : plan.actions) {
    ordered_json entry;
    entry["id"] = action.id;
    entry["name"] = action.name;
    entry["arguments"] = action.arguments;
    if (plan.annotated) {
      entry["actors"] = action.actors;
      entry["cost"] = action.cost;
      entry["duration"] = action.duration;
      entry["start"] = action.start;
      entry["end"] = action.end;
      entry["after"] = action.after;
    }
    actions.push_back(std::move(entry));
  }
  document["actions"] = std::move(actions);
  document["root"] = plan.root;
  ordered_json decompositions = ordered_json::array();
  for (const Decomposition& d : plan.decompositions) {
    ordered_json entry;
    entry["id"] = d.id;
    entry["task"] = d.task;
    entry["arguments"] = d.arguments;
    entry["method"] = d.method;
    entry["subtasks"] = d.subtasks;
    decompositions.push_back(std::move(entry));
  }
  document["decompositions"] = std::move(decompositions);
  std::string text;
  try {
    text = document.dump(2);
  } catch (const ordered_json::type_error&) {
    throw std::invalid_argument("cannot write a plan as JSON: a name is not valid UTF-8");
  }
  out << text << '\n';
}

}  // namespace

std::string format_number(double value) {
  if (value == 0) return "0";  // also -0
  std::string text = fmt::format("{:.6f}", value);
  while (text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return text == "-0" ? "0" : text;
}

std::string_view plan_format_name(PlanFormat format) {
  switch (format) {
    case PlanFormat::Native: return "native";
    case PlanFormat::Json: return "json";
    case PlanFormat::Ipc: return "ipc";
  }
  return "native";
}

std::optional<PlanFormat> parse_plan_format(std::string_view name) {
  for (PlanFormat format : {PlanFormat::Native, PlanFormat::Json, PlanFormat::Ipc}) {
    if (name == plan_format_name(format)) return format;
  }
  return std::nullopt;
}

bool is_plan_name(std::string_view name) {
  if (name.empty() || name == "->") return false;
  for (char c : name) {
    auto byte = static_cast<unsigned char>(c);
    if (byte <= 0x20 || byte == 0x7f || c == '=' || c == ';') return false;
  }
  return true;
}

void write_plan(std::ostream& out, const Plan& plan, PlanFormat format) {
  check_names(plan);
  switch (format) {
    case PlanFormat::Native: write_native(out, plan); return;
    case PlanFormat::Json: write_json(out, plan); return;
    case PlanFormat::Ipc: write_ipc(out, plan); return;
  }
}

std::string plan_to_string(const Plan& plan, PlanFormat format) {
  std::ostringstream out;
  write_plan(out, plan, format);
  return out.str();
}

}  // namespace saphari::plan
