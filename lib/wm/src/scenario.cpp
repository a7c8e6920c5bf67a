#include <fmt/format.h>

#include <filesystem>

#include "saphari/core/diagnostic.hpp"
#include "saphari/plan/reader.hpp"
#include "saphari/wm/behaviours.hpp"
#include "saphari/wm/executive.hpp"

namespace saphari::wm {
namespace {

ltm::Term action_term(const plan::Action& a) {
  std::vector<ltm::Term> args;
  for (const std::string& x : a.arguments) args.push_back(ltm::Term::atom(x));
  return ltm::Term::compound(a.name, std::move(args));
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

}  // namespace

Scenario load_scenario(const ScenarioFiles& files) {
  Scenario scenario;
  scenario.ltm = std::make_shared<ltm::Memory>();
  for (const std::string& file : files.ltm) scenario.ltm->load_file(file);
  scenario.world = world::read_world_file(files.world);
  for (const std::string& file : files.plans) {
    PlanInput input;
    input.plan = plan::read_plan_file(file);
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
