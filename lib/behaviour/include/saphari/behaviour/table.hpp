#pragma once
/// The concrete behaviours: the primitive schemata of the seed that the executive can run (DESIGN §4). A WM node
/// is concrete when its instance's name and arity are listed here; its behaviour samples a stimulus (bottom-up,
/// a distance), competes for a resource, and acts on the world when it wins. The table is its own module because
/// two readers need it: the executive (lib/wm) runs behaviours by it, and `trace-replay replay` (lib/trace) reads
/// a trace's completed behaviours by it, kind and argument roles, without linking the executive.
///
/// `wm-run --list-behaviours` prints this table. Arguments name things of the world file: robot and humans by
/// name, locations, objects; a colour is an object's colour; a slot is any name (its facts live in WMV).

#include <cstddef>
#include <ostream>
#include <string_view>
#include <vector>

namespace saphari::behaviour {

enum class BehaviourKind {
  Go,        ///< drive to a location
  GotoXY,    ///< drive to a point
  Avoid,     ///< obstacle avoidance: a reflex that runs beside the others (the paths already avoid obstacles)
  Wander,    ///< drive to a point drawn at random in free space
  Search,    ///< visit the locations in turn until the object or colour is near
  Reach,     ///< drive to the object of a colour
  Follow,    ///< keep reaching the object of a colour
  Pick,      ///< take an object within reach into the gripper
  Place,     ///< put a held object down at a location within reach, or where the robot is
  Give,      ///< hold an object out to a human until the human takes it
  Receive,   ///< wait for a human to hand an object over
  Clean,     ///< clean a slot at the robot's place: writes SLOT.cleaned
  Glue,      ///< glue a slot: writes SLOT.pasted
  Attach,    ///< attach a bracket to a slot: writes SLOT.installed
  Wait,      ///< let time pass
  Handover,  ///< a joint action: give when the robot is the giver, receive when it is the receiver
  Look,      ///< drive to a location and look around it: writes LOCATION.searched
  Inform,    ///< tell a human where an object is: the human's belief of it becomes the truth
  Point,     ///< point at an object for a human who can see the robot: the same, by gesture
  Act,       ///< any other action of the user's domain: go to its place, work its duration, its effects
};

/// What an argument names.
enum class Role { Robot, Agent, Human, Object, Location, FromLocation, Slot, Colour, Glue, Number };

struct BehaviourSpec {
  std::string_view name;
  BehaviourKind kind;
  std::vector<Role> parameters;  ///< its arity and what each argument names
  std::string_view stimulus;     ///< the distance lambda comes from, empty when none (lambda = 1)
  bool competes;                 ///< writes robot.action (every behaviour but avoid)
  bool interruptible;            ///< a better winner may take the resource while it runs
  std::string_view does;
};

/// Every behaviour instance signature, by name then arity.
const std::vector<BehaviourSpec>& behaviour_table();

/// The behaviour of an instance `name(args...)` with `arity` arguments; nullptr when there is none.
const BehaviourSpec* find_behaviour(std::string_view name, std::size_t arity);

/// The behaviour of every action of a user's domain that the table does not list (issue 21): the robot drives
/// to the action's place (onto it, or within reach), works there for the action's `:duration`, and the world
/// makes its effects true (world/actions.hpp). Its stimulus is the distance to the place; it has no fixed
/// parameters (the domain gives them).
const BehaviourSpec& domain_action_behaviour();

/// The table as `wm-run --list-behaviours` prints it: one line per signature, its stimulus and what it does.
void write_behaviour_list(std::ostream& out);

std::string_view to_string(Role role);

}  // namespace saphari::behaviour
