#pragma once
// A behaviour instance's arguments resolved against the world, by the roles its behaviour declares.

#include <optional>
#include <string>
#include <vector>

#include "saphari/behaviour/table.hpp"
#include "saphari/ltm/term.hpp"
#include "saphari/world/world.hpp"

namespace saphari::wm {

struct Resolved {
  const behaviour::BehaviourSpec* spec = nullptr;
  behaviour::BehaviourKind kind = behaviour::BehaviourKind::Wait;  // what the robot does: a handover is give or receive
  std::string agent;     // Robot / Agent role: who does it (the robot unless a human is named)
  std::string object;    // Object role (or the object of a colour)
  std::string human;     // Human role
  std::string location;  // Location role
  std::string slot;
  std::string colour;
  std::vector<double> numbers;
  bool robot_does_it = true;
  bool onto = false;  // a domain action that needs its actor at its place (`location`), not only within reach
};

/// Resolves `term`'s arguments by `spec`'s roles into `out`. Returns why when one names nothing of the world.
std::optional<std::string> resolve_arguments(const behaviour::BehaviourSpec& spec, const ltm::Term& term,
                                             const world::World& world, Resolved& out);

}  // namespace saphari::wm
