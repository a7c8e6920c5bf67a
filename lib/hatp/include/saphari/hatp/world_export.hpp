#pragma once
/// A world file for wm-run (`*.world.toml`, the format of saphari/world/world.hpp) drafted from an HDDL problem
/// and its plan: the start of a new scenario, which loads as it is and which a user edits (positions, colours,
/// obstacles) and whose humans' script the user uncomments.
///
/// The problem's things, decided from the domain's declarations alone (world_things()):
///   - locations: the objects of the type of the second parameter of `at/2` when the domain has `at/2` (those
///     that the problem's `:init` puts something at, when that type is the untyped `object`); else the objects of
///     a type named `location` or of a subtype; else none;
///   - agents: the objects of the domain's agent type (htn::Domain::agent_type); the robot is the first whose
///     type is or descends from a type named `robot`, else the first agent; the other agents are the humans;
///   - objects: the other objects that `:init` puts at a location (`at/2`), and those an agent holds at the start
///     (`holding/2`), laid at the holder's place since a world file cannot say that an object starts held;
///   - the rest (slots nothing is at, abstract items, numbers) stays out of the world: facts of the problem,
///     which wm-run reads with the world.
/// Locations (and agents that `:init` puts nowhere) lie on a grid, 2 m apart, in the problem's order, on a map
/// with a 1 m margin; an object or an agent lies at its location. A problem without agents gets a placeholder
/// robot, since a world needs one.
///
///     hatp::write_world(out, domain, problem, &*result.plan, {.seed = 0});
///
/// The file opens with the header line `# saphari-world 1 hatp-plan VERSION seed=N` and a comment on how to run
/// it. Each human's steps in the plan, in its stream's order, follow as commented `[[script]]` entries (time 0,
/// the plan's action and arguments, `when` the facts that the other agents' linked steps add and the step
/// needs, spelled by saphari/vocabulary); without a plan, a comment says why there is none. Defaults to edit
/// (speeds, the robot's radius, the objects' colours) are said to be so in comments.
///
/// It writes text only: it does not read the world back (lib/hatp does not link lib/world); the tests of
/// lib/wm load what it writes with the world reader and the domain's names.

#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "saphari/htn/model.hpp"
#include "saphari/plan/plan.hpp"

namespace saphari::hatp {

/// The format name and version in the world file's header line.
inline constexpr std::string_view world_format = "saphari-world";
inline constexpr int world_format_version = 1;

/// The problem's objects as the world file places them (see the overview above), each list in the problem's
/// order.
struct WorldThings {
  struct Placed {
    htn::ObjectId object = 0;
    /// Where it starts: its `at/2` location in `:init` (for an object held at the start, its holder's); none
    /// when `:init` gives none.
    htn::ObjectId location = htn::none;
    /// The agent that holds it at the start (`holding/2`), for an object at no location; none otherwise.
    htn::ObjectId holder = htn::none;
  };
  std::vector<htn::ObjectId> locations;
  std::vector<Placed> agents;   ///< the robot first, then the humans; empty when the domain has no agents
  std::vector<Placed> objects;  ///< the movable things
  std::vector<htn::ObjectId> left_out;
};

WorldThings world_things(const htn::Domain& domain, const htn::Problem& problem);

struct WorldOptions {
  std::uint64_t seed = 0;  ///< recorded in the header line; nothing is random
  /// Why there is no plan, when write_world() is given none: the planner's explanation ("stopped by the node
  /// limit"), written in the comment that says no plan was found; may be empty.
  std::string no_plan;
};

/// Writes the world of `problem`, and the humans' script from `plan` (nullptr: the planner found none). The plan
/// must be annotated (plan::annotate_streams) for its streams to give a script; a plan of a domain without agents
/// gives none. Same inputs, same bytes; the sources are named by the domain's and problem's names and the base
/// names of their files, nothing machine-specific.
void write_world(std::ostream& out, const htn::Domain& domain, const htn::Problem& problem, const plan::Plan* plan,
                 const WorldOptions& options = {});

}  // namespace saphari::hatp
