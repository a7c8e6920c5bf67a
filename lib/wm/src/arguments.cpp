#include "arguments.hpp"

#include <fmt/format.h>

#include "terms.hpp"

namespace saphari::wm {
using behaviour::BehaviourKind;
using behaviour::BehaviourSpec;
using behaviour::Role;
using behaviour::to_string;

// Resolves `term`'s arguments by the behaviour's roles. Returns the reason when one names nothing of the world.
std::optional<std::string> resolve_arguments(const BehaviourSpec& spec, const ltm::Term& term,
                                             const world::World& world, Resolved& out) {
  out.spec = &spec;
  out.kind = spec.kind;
  std::vector<std::string> agents;
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    const ltm::Term& arg = term.args[i];
    if (arg.kind == ltm::Term::Kind::Variable) {
      if (spec.parameters[i] == Role::FromLocation) continue;  // where the plan thought the robot was: unused
      return fmt::format("argument {} ({}) is unbound", i + 1, to_string(spec.parameters[i]));
    }
    std::string name = atom_text(arg);
    switch (spec.parameters[i]) {
      case Role::Robot:
      case Role::Agent:
        if (name != world.robot.name && world.find_human(name) == nullptr) {
          return fmt::format("'{}' is neither the robot nor a human of the world", name);
        }
        agents.push_back(name);
        break;
      case Role::Human:
        if (world.find_human(name) == nullptr) return fmt::format("'{}' is no human of the world", name);
        out.human = name;
        break;
      case Role::Object:
        if (world.find_object(name) == nullptr) return fmt::format("'{}' is no object of the world", name);
        out.object = name;
        break;
      case Role::Location:
      case Role::FromLocation:
        if (world.find_location(name) == nullptr) return fmt::format("'{}' is no location of the world", name);
        if (spec.parameters[i] == Role::Location) out.location = name;
        break;
      case Role::Colour: {
        out.colour = name;
        for (const world::Object& o : world.objects) {
          if (o.colour == name) {
            out.object = o.name;
            break;
          }
        }
        if (out.object.empty()) return fmt::format("no object of the world is {}", name);
        break;
      }
      case Role::Slot:
        if (world.find_slot(name) == nullptr) return fmt::format("'{}' is no slot of the world", name);
        out.slot = name;
        break;
      case Role::Glue:
        if (world.find_object(name) == nullptr) return fmt::format("'{}' is no object of the world", name);
        out.object = name;
        break;
      case Role::Number: {
        std::optional<double> n = number_of(arg);
        if (!n) return fmt::format("argument {} must be a number, not {}", i + 1, arg.to_text());
        out.numbers.push_back(*n);
        break;
      }
    }
  }
  if (spec.kind == BehaviourKind::Handover) {
    // handover(Giver, Object, Receiver): the robot gives, receives, or watches two humans.
    const std::string& robot = world.robot.name;
    out.robot_does_it = agents[0] == robot || agents[1] == robot;
    out.kind = agents[0] == robot ? BehaviourKind::Give : BehaviourKind::Receive;
    out.agent = out.robot_does_it ? robot : agents[0];
    out.human = agents[0] == robot ? agents[1] : agents[0];
    if (agents[0] == agents[1]) return fmt::format("'{}' cannot hand an object to itself", agents[0]);
  } else if (!agents.empty()) {
    out.agent = agents[0];
    out.robot_does_it = agents[0] == world.robot.name;
  }
  return std::nullopt;
}

}  // namespace saphari::wm
