#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "saphari/behaviour/table.hpp"
#include "saphari/core/diagnostic.hpp"
#include "saphari/dialogue/manager.hpp"
#include "saphari/htn/hddl.hpp"
#include "saphari/plan/reader.hpp"
#include "saphari/wm/domain_actions.hpp"
#include "saphari/wm/executive.hpp"
#include "terms.hpp"

namespace saphari::wm {
using behaviour::BehaviourSpec;
using behaviour::find_behaviour;
using behaviour::Role;
using behaviour::to_string;
namespace {

ltm::Term action_term(const plan::Action& a) { return wm::action_term(a.name, a.arguments); }

// A note at a whole file, set field by field: GCC 12 at -O3 warns of a maybe-uninitialized member in the braced
// temporary (a false positive).
core::DiagnosticNote note_at(const std::string& file, std::string message) {
  core::DiagnosticNote note;
  note.location.file = file;
  note.message = std::move(message);
  return note;
}

// The world names a plan action's arguments must have, by the behaviour's roles.
void check_arguments(const BehaviourSpec& spec, const plan::Action& a, const world::World& world,
                     const std::string& file) {
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const std::string& name = a.arguments[i];
    std::string missing;
    switch (spec.parameters[i]) {
      case Role::Robot:
      case Role::Agent:
        if (name != world.robot.name && world.find_human(name) == nullptr) missing = "the robot or a human";
        break;
      case Role::Human:
        if (world.find_human(name) == nullptr) missing = "a human";
        break;
      case Role::Object:
        if (world.find_object(name) == nullptr) missing = "an object";
        break;
      case Role::Location:
      case Role::FromLocation:
        if (world.find_location(name) == nullptr) missing = "a location";
        break;
      default: break;
    }
    if (!missing.empty()) {
      throw core::InputError(a.location.file.empty() ? core::SourceLocation{file, 0, 0} : a.location,
                             fmt::format("action {}: '{}' (argument {}, {}) is not {} of the world {}", a.name, name,
                                         i + 1, to_string(spec.parameters[i]), missing, world.file));
    }
  }
}

// The plan names the domain and the problem it solves in its header (an IPC plan names none).
void check_plan_is_for(const plan::Plan& plan, const std::string& file, const htn::Domain* domain,
                       const htn::Problem* problem) {
  core::SourceLocation at{file, 2, 1};
  if (domain != nullptr && !plan.domain.empty() && plan.domain != domain->name) {
    core::Diagnostic d{at, fmt::format("the plan is for domain '{}', not '{}'", plan.domain, domain->name), {}};
    d.notes.push_back(note_at(domain->file, fmt::format("domain '{}' is defined here", domain->name)));
    throw core::InputError(std::move(d));
  }
  if (problem != nullptr && !plan.problem.empty() && plan.problem != problem->name) {
    core::Diagnostic d;  // field by field: GCC 12 at -O3 sees a braced location as maybe uninitialized
    d.location.file = file;
    d.location.line = 3;
    d.location.column = 1;
    d.message = fmt::format("the plan is for problem '{}', not '{}'", plan.problem, problem->name);
    d.notes.push_back(note_at(problem->file, fmt::format("problem '{}' is defined here", problem->name)));
    throw core::InputError(std::move(d));
  }
}

// Every thing of the world must be an object of the problem, so that a replan can speak of it.
void check_world_against(const world::World& world, const htn::Problem& problem) {
  auto check = [&](const std::string& name, const char* what, const core::SourceLocation& where) {
    if (problem.find_object(name)) return;
    core::SourceLocation at = where.file.empty() ? core::SourceLocation{world.file, 0, 0} : where;
    core::Diagnostic d{at, fmt::format("{} '{}' is not an object of problem '{}'", what, name, problem.name), {}};
    d.notes.push_back(note_at(problem.file, fmt::format("problem '{}' is defined here", problem.name)));
    throw core::InputError(std::move(d));
  };
  for (const world::Location& l : world.locations) check(l.name, "location", l.source);
  for (const world::Object& o : world.objects) check(o.name, "object", o.source);
  for (const world::Slot& sl : world.slots) check(sl.name, "slot", sl.source);
  check(world.robot.name, "robot", {});
  for (const world::Human& h : world.humans) check(h.name, "human", {});
}

bool has_schema(const Scenario& scenario, const ltm::Term& task) {
  const std::size_t arity = task.kind == ltm::Term::Kind::Compound ? task.args.size() : 0;
  if (find_behaviour(task.name, arity) != nullptr || scenario.ltm->has_schema(task)) return true;
  const htn::Action* action = scenario.actions ? scenario.actions->find(task.name) : nullptr;
  return action != nullptr && action->parameter_count == arity;
}

// The channel or value of a world observation that the dialogue does not know, as a message; empty when known.
std::string unknown_percept(const dialogue::Model& model, const world::Observation& observation) {
  if (observation.channel == "reply") {
    if (observation.value == "yes" || observation.value == "no") return "";
    return fmt::format("a reply is 'yes' or 'no', not '{}'", observation.value);
  }
  for (const dialogue::Channel& channel : model.channels) {
    if (channel.name != observation.channel) continue;
    for (const std::string& value : channel.values)
      if (value == observation.value) return "";
    return fmt::format("channel '{}' of the dialogue has no value '{}'", channel.name, observation.value);
  }
  return fmt::format("the dialogue has no channel '{}'", observation.channel);
}

void load_dialogue(Scenario& scenario, const ScenarioFiles& files) {
  auto model = std::make_shared<dialogue::Model>(dialogue::read_dialogue_file(files.dialogue));
  for (const dialogue::Intent& intent : model->intents) {
    if (!intent.task || intent.task->is_stop()) continue;
    const ltm::Term task = ltm::parse_term(intent.task->to_text(), files.dialogue);
    if (has_schema(scenario, task)) continue;
    core::Diagnostic d{intent.source,
                       fmt::format("intent '{}' executes {}, which no schema/2 clause of the LTM matches and no "
                                   "behaviour is",
                                   intent.name, task.to_text()),
                       {}};
    for (const std::string& file : files.ltm) d.notes.push_back(note_at(file, "the LTM read"));
    throw core::InputError(std::move(d));
  }
  auto policy = std::make_shared<pomdp::Policy>(pomdp::read_policy_file(files.policy));
  pomdp::check_policy_matches(*policy, model->pomdp, files.policy);
  // The world's observations, a turn per time: each must be something the dialogue can hear.
  const std::vector<world::Observation>& observations = scenario.world.observations;
  for (std::size_t i = 0; i < observations.size();) {
    std::size_t end = i;
    std::vector<dialogue::Percept> percepts;
    while (end < observations.size() && observations[end].time == observations[i].time) {
      const world::Observation& o = observations[end];
      const std::string unknown = unknown_percept(*model, o);
      if (!unknown.empty()) {
        core::Diagnostic d{o.location, unknown, {note_at(files.dialogue, "the dialogue read")}};
        throw core::InputError(std::move(d));
      }
      percepts.push_back({o.channel, o.value, o.confidence});
      ++end;
    }
    const std::optional<std::size_t> heard = dialogue::observation_of_turn(*model, percepts);
    if (!heard)
      throw core::InputError(observations[i].location,
                             percepts.size() > 1 && std::any_of(percepts.begin(), percepts.end(),
                                                                [](const auto& p) { return p.channel == "reply"; })
                                 ? "a reply is a turn of its own: nothing else may be heard at its time"
                                 : "a channel is heard twice at this time");
    scenario.dialogue_turns.emplace_back(observations[i].time, *heard);
    i = end;
  }
  scenario.dialogue = std::move(model);
  scenario.policy = std::move(policy);
  scenario.policy_file = files.policy;
}

}  // namespace

Scenario load_scenario(const ScenarioFiles& files, ltm::Trust trust) {
  Scenario scenario;
  scenario.ltm = std::make_shared<ltm::Memory>(trust);
  for (const std::string& file : files.ltm) scenario.ltm->load_file(file);
  // The domain and problem first: with both, the world's script may do the domain's own actions.
  if (!files.domain.empty()) {
    auto domain = std::make_shared<htn::Domain>(htn::read_domain_file(files.domain));
    scenario.domain = domain;
    if (!files.problem.empty()) {
      scenario.problem = std::make_shared<htn::Problem>(htn::read_problem_file(files.problem, *domain));
    }
  } else if (!files.problem.empty()) {
    throw core::InputError({files.problem, 0, 0}, "a problem needs its domain (--domain)");
  }
  if (scenario.problem) {
    const world::DomainNames names = domain_names(scenario.domain, scenario.problem);
    scenario.world = world::read_world_file(files.world, &names);
    check_world_against(scenario.world, *scenario.problem);
    scenario.actions = std::make_shared<DomainActions>(scenario.domain, scenario.problem, scenario.world);
  } else {
    scenario.world = world::read_world_file(files.world);
  }
  for (const std::string& file : files.plans) {
    PlanInput input;
    input.plan = plan::read_plan_file(file);
    check_plan_is_for(input.plan, file, scenario.domain.get(), scenario.problem.get());
    input.name = std::filesystem::path(file).stem().string();
    for (const PlanInput& other : scenario.plans) {
      if (other.name == input.name) input.name += fmt::format("#{}", scenario.plans.size() + 1);
    }
    for (const plan::Action& a : input.plan.actions) {
      const BehaviourSpec* spec = find_behaviour(a.name, a.arguments.size());
      core::SourceLocation where = a.location.file.empty() ? core::SourceLocation{file, 0, 0} : a.location;
      if (spec != nullptr) {
        check_arguments(*spec, a, scenario.world, file);
        continue;
      }
      // Any other action of the domain runs as a domain action (world/actions.hpp).
      if (scenario.actions && scenario.actions->find(a.name) != nullptr) {
        std::optional<std::size_t> argument;
        const std::string why = check_domain_action(*scenario.domain, *scenario.problem, a.name, a.arguments, argument);
        if (!why.empty()) throw core::InputError(where, why);
        continue;
      }
      const bool primitive = scenario.ltm->primitive(action_term(a));
      std::string message =
          scenario.actions ? fmt::format("action {}/{} is neither a behaviour of wm-run nor an action of domain {}",
                                         a.name, a.arguments.size(), scenario.domain->name)
                           : fmt::format(
                                 "action {}/{} is no behaviour of wm-run{}: give wm-run the plan's domain and problem "
                                 "(--domain, --problem) to run it as the domain's own action",
                                 a.name, a.arguments.size(), primitive ? ", though a primitive of the LTM" : "");
      message += " (wm-run --list-behaviours lists the behaviours)";
      throw core::InputError(where, message);
    }
    scenario.plans.push_back(std::move(input));
  }
  for (const std::string& text : files.tasks) {
    ltm::Term task = ltm::parse_term(text, "--task");
    if (!has_schema(scenario, task)) {
      throw core::InputError({"--task", 1, 1},
                             fmt::format("unknown schema {}: no schema/2 clause of the LTM matches it and it is no "
                                         "behaviour",
                                         task.to_text()));
    }
    scenario.tasks.push_back(std::move(task));
  }
  if (!files.dialogue.empty()) load_dialogue(scenario, files);
  return scenario;
}

}  // namespace saphari::wm
