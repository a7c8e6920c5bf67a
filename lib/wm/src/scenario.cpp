#include <fmt/format.h>

#include <filesystem>

#include "saphari/core/diagnostic.hpp"
#include "saphari/htn/hddl.hpp"
#include "saphari/plan/reader.hpp"
#include "saphari/wm/behaviours.hpp"
#include "saphari/wm/executive.hpp"
#include "terms.hpp"

namespace saphari::wm {
namespace {

ltm::Term action_term(const plan::Action& a) { return wm::action_term(a.name, a.arguments); }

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
    d.notes.push_back({{domain->file, 0, 0}, fmt::format("domain '{}' is defined here", domain->name)});
    throw core::InputError(std::move(d));
  }
  if (problem != nullptr && !plan.problem.empty() && plan.problem != problem->name) {
    core::Diagnostic d{
        {file, 3, 1}, fmt::format("the plan is for problem '{}', not '{}'", plan.problem, problem->name), {}};
    d.notes.push_back({{problem->file, 0, 0}, fmt::format("problem '{}' is defined here", problem->name)});
    throw core::InputError(std::move(d));
  }
}

// Every thing of the world must be an object of the problem, so that a replan can speak of it.
void check_world_against(const world::World& world, const htn::Problem& problem) {
  auto check = [&](const std::string& name, const char* what, const core::SourceLocation& where) {
    if (problem.find_object(name)) return;
    core::SourceLocation at = where.file.empty() ? core::SourceLocation{world.file, 0, 0} : where;
    core::Diagnostic d{at, fmt::format("{} '{}' is not an object of problem '{}'", what, name, problem.name), {}};
    d.notes.push_back({{problem.file, 0, 0}, fmt::format("problem '{}' is defined here", problem.name)});
    throw core::InputError(std::move(d));
  };
  for (const world::Location& l : world.locations) check(l.name, "location", l.source);
  for (const world::Object& o : world.objects) check(o.name, "object", o.source);
  for (const world::Slot& sl : world.slots) check(sl.name, "slot", sl.source);
  check(world.robot.name, "robot", {});
  for (const world::Human& h : world.humans) check(h.name, "human", {});
}

}  // namespace

Scenario load_scenario(const ScenarioFiles& files) {
  Scenario scenario;
  scenario.ltm = std::make_shared<ltm::Memory>();
  for (const std::string& file : files.ltm) scenario.ltm->load_file(file);
  scenario.world = world::read_world_file(files.world);
  if (!files.domain.empty()) {
    auto domain = std::make_shared<htn::Domain>(htn::read_domain_file(files.domain));
    scenario.domain = domain;
    if (!files.problem.empty()) {
      scenario.problem = std::make_shared<htn::Problem>(htn::read_problem_file(files.problem, *domain));
    }
  } else if (!files.problem.empty()) {
    throw core::InputError({files.problem, 0, 0}, "a problem needs its domain (--domain)");
  }
  if (scenario.problem) check_world_against(scenario.world, *scenario.problem);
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
      if (spec == nullptr) {
        bool primitive = scenario.ltm->primitive(action_term(a));
        throw core::InputError(
            where, primitive ? fmt::format("action {}/{} is a primitive of the LTM but no behaviour of wm-run "
                                           "(wm-run --list-behaviours lists them)",
                                           a.name, a.arguments.size())
                             : fmt::format("action {}/{} is neither a behaviour of wm-run nor a primitive of the "
                                           "LTM (wm-run --list-behaviours lists the behaviours)",
                                           a.name, a.arguments.size()));
      }
      check_arguments(*spec, a, scenario.world, file);
    }
    scenario.plans.push_back(std::move(input));
  }
  for (const std::string& text : files.tasks) {
    ltm::Term task = ltm::parse_term(text, "--task");
    std::size_t arity = task.kind == ltm::Term::Kind::Compound ? task.args.size() : 0;
    if (find_behaviour(task.name, arity) == nullptr && scenario.ltm->schemata(task).empty()) {
      throw core::InputError({"--task", 1, 1},
                             fmt::format("unknown schema {}: no schema/2 clause of the LTM matches it and it is no "
                                         "behaviour",
                                         task.to_text()));
    }
    scenario.tasks.push_back(std::move(task));
  }
  return scenario;
}

}  // namespace saphari::wm
