#include "saphari/behaviour/table.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace saphari::behaviour {

const std::vector<BehaviourSpec>& behaviour_table() {
  using K = BehaviourKind;
  using R = Role;
  constexpr std::string_view to_target = "distance robot-target";
  constexpr std::string_view to_human = "distance robot-human";
  static const std::vector<BehaviourSpec> table{
      {"attach", K::Attach, {R::Object, R::Slot}, "", true, false, "attach a bracket to a slot (SLOT.installed)"},
      {"attach", K::Attach, {R::Agent, R::Object, R::Slot, R::Location}, "", true, false, "as attach/2, at a location"},
      {"attachbracket", K::Attach, {R::Object, R::Slot}, "", true, false, "as attach/2"},
      {"avoid", K::Avoid, {}, "", false, false, "obstacle avoidance, beside the other behaviours"},
      {"clean", K::Clean, {R::Slot}, "", true, false, "clean a slot (SLOT.cleaned)"},
      {"clean", K::Clean, {R::Agent, R::Slot, R::Location}, "", true, false, "as clean/1, at a location"},
      {"followColor", K::Follow, {R::Colour}, to_target, true, true, "keep reaching the object of a colour"},
      {"give", K::Give, {R::Object, R::Human}, to_human, true, true, "hold an object out until the human takes it"},
      {"give", K::Give, {R::Agent, R::Object, R::Human}, to_human, true, true, "as give/2"},
      {"glue", K::Glue, {R::Glue, R::Slot}, "", true, false, "glue a slot (SLOT.pasted)"},
      {"glue", K::Glue, {R::Agent, R::Slot, R::Glue, R::Location}, "", true, false, "as glue/2, at a location"},
      {"go", K::Go, {R::Location}, to_target, true, false, "drive to a location"},
      {"go",
       K::Go,
       {R::Agent, R::FromLocation, R::Location},
       to_target,
       true,
       false,
       "drive to the last location (the first is where the plan expected the robot)"},
      {"handover",
       K::Handover,
       {R::Agent, R::Object, R::Agent},
       to_human,
       true,
       true,
       "the giver hands an object to the receiver: give or receive, as the robot is either"},
      {"inform",
       K::Inform,
       {R::Human, R::Object},
       to_human,
       true,
       false,
       "tell a human where an object is (the human's belief of it becomes the truth)"},
      {"inform", K::Inform, {R::Agent, R::Human, R::Object}, to_human, true, false, "as inform/2"},
      {"look",
       K::Look,
       {R::Agent, R::Location},
       to_target,
       true,
       false,
       "drive to a location and look around it (LOCATION.searched)"},
      {"move",
       K::Go,
       {R::Agent, R::FromLocation, R::Location},
       to_target,
       true,
       false,
       "as go/3: drive to the last location"},
      {"goto", K::Go, {R::Location}, to_target, true, false, "drive to a location"},
      {"gotoxy", K::GotoXY, {R::Number, R::Number}, to_target, true, false, "drive to a point (writes ARGS.arrived)"},
      {"pick", K::Pick, {R::Object}, to_target, true, false, "take an object within reach into the gripper"},
      {"pick", K::Pick, {R::Agent, R::Object, R::Location}, to_target, true, false, "as pick/1"},
      {"place", K::Place, {R::Object}, "", true, false, "put a held object down where the robot is"},
      {"place", K::Place, {R::Object, R::Location}, to_target, true, false, "put a held object at a location"},
      {"place", K::Place, {R::Agent, R::Object, R::Location}, to_target, true, false, "as place/2"},
      {"point",
       K::Point,
       {R::Human, R::Object},
       to_target,
       true,
       false,
       "point at an object for a human who can see the robot (as inform/2, by gesture)"},
      {"point",
       K::Point,
       {R::Agent, R::Human, R::Object, R::Location},
       to_target,
       true,
       false,
       "as point/2, from a location (driven to first)"},
      {"reachColor", K::Reach, {R::Colour}, to_target, true, false, "drive to the object of a colour"},
      {"receive", K::Receive, {R::Human, R::Object}, to_human, true, true, "wait for the human to hand it over"},
      {"receive", K::Receive, {R::Agent, R::Human, R::Object}, to_human, true, true, "as receive/2"},
      {"search", K::Search, {R::Object}, "", true, true, "visit the locations until the object is near"},
      {"search", K::Search, {R::Agent, R::Object}, "", true, true, "as search/1"},
      {"searchColor", K::Search, {R::Colour}, "", true, true, "visit the locations until the colour is near"},
      {"take", K::Pick, {R::Object}, to_target, true, false, "as pick/1"},
      {"take", K::Pick, {R::Agent, R::Object}, to_target, true, false, "as pick/1"},
      {"take", K::Pick, {R::Agent, R::Object, R::Location}, to_target, true, false, "as pick/1, at a location"},
      {"wait", K::Wait, {}, "", true, true, "let time pass, until another behaviour wins"},
      {"wait", K::Wait, {R::Number}, "", true, true, "let seconds pass"},
      {"wander", K::Wander, {}, "", true, true, "drive to random free points"},
  };
  return table;
}

const BehaviourSpec* find_behaviour(std::string_view name, std::size_t arity) {
  for (const BehaviourSpec& spec : behaviour_table()) {
    if (spec.name == name && spec.parameters.size() == arity) return &spec;
  }
  return nullptr;
}

const BehaviourSpec& domain_action_behaviour() {
  static const BehaviourSpec spec{
      "(domain action)",
      BehaviourKind::Act,
      {},
      "distance robot-place",
      true,
      false,
      "any other action of the domain (--domain): go to its place, work its :duration, then its effects"};
  return spec;
}

std::string_view to_string(Role role) {
  switch (role) {
    case Role::Robot: return "robot";
    case Role::Agent: return "agent";
    case Role::Human: return "human";
    case Role::Object: return "object";
    case Role::Location: return "location";
    case Role::FromLocation: return "from";
    case Role::Slot: return "slot";
    case Role::Colour: return "colour";
    case Role::Glue: return "glue";
    case Role::Number: return "number";
  }
  return "?";
}

void write_behaviour_list(std::ostream& out) {
  out << "behaviour                               stimulus               does\n";
  for (const BehaviourSpec& spec : behaviour_table()) {
    std::string signature(spec.name);
    if (!spec.parameters.empty()) {
      signature += '(';
      for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
        if (i > 0) signature += ',';
        signature += to_string(spec.parameters[i]);
      }
      signature += ')';
    }
    std::string stimulus = spec.stimulus.empty() ? "-" : std::string(spec.stimulus);
    std::string does(spec.does);
    if (!spec.competes) does += " [no resource]";
    if (spec.interruptible) does += " [interruptible]";
    out << fmt::format("{:<39} {:<22} {}\n", signature, stimulus, does);
  }
  const BehaviourSpec& act = domain_action_behaviour();
  out << fmt::format("{:<39} {:<22} {}\n", "ACTION(args) of the domain", act.stimulus, act.does);
}

}  // namespace saphari::behaviour
