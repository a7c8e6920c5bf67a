#include <nlohmann/json.hpp>

#include "saphari/trace/summary.hpp"

namespace saphari::trace {
namespace {

using Json = nlohmann::ordered_json;

Json items(const std::vector<SummaryItem>& list) {
  Json out = Json::array();
  for (const SummaryItem& item : list)
    out.push_back({{"t", round6(item.t)}, {"what", item.what}, {"detail", item.detail}});
  return out;
}

Json optional_number(const std::optional<double>& value) { return value ? Json(round6(*value)) : Json(nullptr); }

Json trial_json(const TrialSummary& trial) {
  Json plans = Json::array();
  for (const PlanSummary& plan : trial.plans)
    plans.push_back({{"name", plan.name},
                     {"steps", plan.steps ? Json(*plan.steps) : Json(nullptr)},
                     {"by_robot", plan.by_robot},
                     {"substituted", plan.substituted},
                     {"by_others", plan.by_others},
                     {"left", plan.left()},
                     {"done_at", optional_number(plan.done_at)}});
  Json dialogue = Json::array();
  for (const DialogueMove& move : trial.dialogue)
    dialogue.push_back({{"t", round6(move.t)},
                        {"heard", move.heard},
                        {"belief", move.belief},
                        {"probability", round6(move.probability)},
                        {"move", move.move},
                        {"task", move.task},
                        {"surprise", move.surprise}});
  Json substitutions = Json::array();
  for (const Substitution& s : trial.substitutions)
    substitutions.push_back({{"t", round6(s.t)},
                             {"substitute", s.substitute},
                             {"replaced", s.replaced},
                             {"plan_step", s.plan_step},
                             {"watching", s.watching},
                             {"done_at", optional_number(s.done_at)}});
  Json timeline = Json::array();
  for (const TimelineEntry& entry : trial.timeline)
    timeline.push_back({{"t", round6(entry.t)},
                        {"behaviour", entry.behaviour},
                        {"plan_step", entry.plan_step},
                        {"outcome", entry.outcome}});
  Json other = Json::object();
  for (const auto& [kind, list] : trial.other) other[kind] = items(list);
  return {{"file", trial.file},
          {"trial", trial.trial},
          {"seed", trial.seed},
          {"outcome", trial.outcome},
          {"end", round6(trial.end)},
          {"dispatches", trial.dispatches},
          {"path", round6(trial.path)},
          {"tasks", trial.tasks},
          {"plans", plans},
          {"dialogue", dialogue},
          {"substitutions", substitutions},
          {"interruptions", items(trial.interruptions)},
          {"failures", items(trial.failures)},
          {"repairs", items(trial.repairs)},
          {"timeline", timeline},
          {"monitored", trial.monitored},
          {"observed", items(trial.observed)},
          {"humans", items(trial.humans)},
          {"other", other}};
}

}  // namespace

void write_summary_json(std::ostream& out, const Summary& summary) {
  Json trials = Json::array();
  for (const TrialSummary& trial : summary.trials) trials.push_back(trial_json(trial));
  Json document = {{"format", "saphari-summary"}, {"version", 1}, {"trials", trials}};
  out << document.dump() << '\n';
}

}  // namespace saphari::trace
