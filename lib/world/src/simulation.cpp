// The world as it runs: the robot's actions, the humans' script and situation assessment on a virtual clock.
#include "saphari/world/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "saphari/core/rng.hpp"
#include "saphari/world/actions.hpp"
#include "saphari/world/motion.hpp"

namespace saphari::world {
namespace {

// A script entry falls due when the clock is this close to its time: a clock summed from ticks of 0.01 s reaches
// 1.0 a rounding error early or late.
constexpr double clock_tolerance = 1e-9;

enum class ActionKind { Move, Pick, Place, Give, Receive, Work, Inform, Point, Domain };

struct RobotAction {
  ActionKind kind = ActionKind::Move;
  ActionStatus status = ActionStatus::Running;
  std::string failure;
  std::string object;  ///< for work: the item, empty when none
  std::string human;
  // Work only.
  WorkKind work = WorkKind::Clean;
  std::size_t slot = 0;
  double ends = 0;                     ///< the clock when the work, inform, point or domain action is done
  std::optional<DomainAction> domain;  ///< a domain action
};

struct SlotState {
  bool cleaned = false;
  bool glued = false;
  std::optional<std::size_t> bracket;  ///< the installed bracket's object index
};

enum class Holder { Nobody, Robot, Human };

// A script entry not yet due (or due this step), due earlier but waiting (for its conditions or an earlier entry
// of its human), or started.
enum class EntryState : char { Pending, Waiting, Started };

struct ObjectState {
  Point position;  ///< where it lies while nobody holds it
  Holder holder = Holder::Nobody;
  std::size_t human = 0;  ///< the holder's index when a human holds it
  /// The slot it is installed on, for a bracket attached there: it lies at the slot for good.
  std::optional<std::size_t> installed_on;
};

// What a human believes of one object (perspective taking).
struct BeliefState {
  bool known = true;  ///< false: the human does not know where the object is
  Holder holder = Holder::Nobody;
  std::size_t human = 0;  ///< the believed holder's index when a human
  Point position;         ///< where it lies, when believed held by nobody
};

struct HumanState {
  Point position;
  bool present = true;
  /// The script action being carried out; none when the human stands idle.
  std::optional<HumanAction> doing;
  std::vector<std::string> arguments;
  /// The walk still ahead (first waypoint: where the human is); empty or one waypoint when standing.
  Path walk;
  /// Where the walk leads (a take follows its object when the object moves).
  Point goal;
  /// For clean, glue and attach: the clock when the work is done, once the human is within reach of the slot.
  std::optional<double> work_ends;
  /// The domain action the human is doing (by `doing`'s motion, or by walking to its place and working there
  /// when `doing` is HumanAction::Domain); its effects follow its success.
  std::optional<DomainAction> domain;
};

std::optional<WorkKind> work_kind(HumanAction action) {
  switch (action) {
    case HumanAction::Clean: return WorkKind::Clean;
    case HumanAction::Glue: return WorkKind::Glue;
    case HumanAction::Attach: return WorkKind::Attach;
    default: break;
  }
  return std::nullopt;
}

// True when the fact the condition names has a value other than 0 (a missing fact is false), or, negated, not.
bool holds(const Condition& condition, const std::vector<Fact>& facts) {
  bool value = false;
  for (const Fact& fact : facts) {
    if (fact.property == condition.property && fact.subject == condition.subject &&
        fact.arguments == condition.arguments) {
      value = fact.value != 0;
      break;
    }
  }
  return value != condition.negated;
}

// How far a walking human keeps from the obstacles. A point would slip along a wall's side where the wall
// touches the map's edge or another obstacle (boundaries are free); a centimetre closes such zero-width gaps.
constexpr double human_clearance = 0.01;

std::string point_text(Point p) { return fmt::format("({:.2f}, {:.2f})", p.x, p.y); }

// The script as the reader guarantees it; a World built by hand may break it.
void check_script(const World& world) {
  for (const ScriptEntry& entry : world.script) {
    if (world.find_human(entry.human) == nullptr) {
      throw std::invalid_argument(fmt::format("script entry at {} s: unknown human '{}'", entry.time, entry.human));
    }
    const std::vector<ArgumentKind> kinds = argument_kinds(entry.action);
    bool good = entry.action == HumanAction::Domain || entry.arguments.size() == kinds.size();
    for (std::size_t i = 0; good && i < kinds.size(); ++i) {
      const std::string& name = entry.arguments[i];
      switch (kinds[i]) {
        case ArgumentKind::Location: good = world.find_location(name) != nullptr; break;
        case ArgumentKind::Object: good = world.find_object(name) != nullptr; break;
        case ArgumentKind::Slot: good = world.find_slot(name) != nullptr; break;
      }
    }
    if (!good) {
      throw std::invalid_argument(
          fmt::format("script entry at {} s: bad arguments for '{}'", entry.time, to_string(entry.action)));
    }
    for (const std::string& text : entry.when) {
      try {
        if (std::optional<std::string> name = unknown_name(world, parse_condition(text))) {
          throw std::invalid_argument(fmt::format("unknown name '{}' in condition '{}'", *name, text));
        }
      } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(fmt::format("script entry at {} s: {}", entry.time, error.what()));
      }
    }
  }
  if (!std::is_sorted(world.script.begin(), world.script.end(),
                      [](const ScriptEntry& a, const ScriptEntry& b) { return a.time < b.time; })) {
    throw std::invalid_argument("the script is not sorted by time");
  }
}

// The initial beliefs as the reader guarantees them.
void check_beliefs(const World& world) {
  for (std::size_t i = 0; i < world.beliefs.size(); ++i) {
    const Belief& belief = world.beliefs[i];
    if (world.find_human(belief.human) == nullptr) {
      throw std::invalid_argument(fmt::format("belief about '{}': unknown human '{}'", belief.object, belief.human));
    }
    if (world.find_object(belief.object) == nullptr) {
      throw std::invalid_argument(fmt::format("belief of '{}': unknown object '{}'", belief.human, belief.object));
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (world.beliefs[j].human == belief.human && world.beliefs[j].object == belief.object) {
        throw std::invalid_argument(fmt::format("two beliefs of '{}' about '{}'", belief.human, belief.object));
      }
    }
  }
}

}  // namespace

struct Simulation::State {
  mutable std::size_t facts_last_time = 0;  // assess()'s reservation
  // The argument `O.at(L)` of the knows facts, object-major, made once: assess() gives them every cycle.
  std::vector<std::string> object_at_location;
  World world;
  World walkers;  // the world as the humans walk it: the obstacles grown by human_clearance only
  World points;   // the same with the obstacles not grown, for walks that end on an obstacle's side
  AssessmentSettings settings;
  WorkDurations durations;
  unsigned motion_iterations = 0;
  std::uint64_t motion_seed = 0;

  double time = 0;
  Point robot;
  Path path;                     // what is left of the running move
  std::optional<ActionId> move;  // the running move
  std::uint64_t moves = 0;       // move_to calls so far: each plans with its own seed
  double driven = 0;
  std::vector<ObjectState> objects;    // in the world's order
  std::vector<std::string> held;       // by the robot, in pick order
  std::vector<HumanState> humans;      // in the world's order
  std::vector<SlotState> slots;        // in the world's order
  std::optional<ActionId> working;     // the robot's running work
  std::optional<ActionId> telling;     // the robot's running inform or point
  std::optional<ActionId> performing;  // the robot's running domain action
  // Domain actions (actions.hpp): the model, and the facts the world keeps that are not geometry (the problem's
  // initial atoms, then what domain actions made true or false), in the order they first appeared.
  std::shared_ptr<const ActionModel> model;
  std::vector<Fact> kept;
  std::unordered_map<std::string, std::size_t> kept_index;  // fact_key() -> its index in `kept`
  std::vector<std::optional<DomainAction>> entry_actions;   // per script entry: its domain action, resolved
  // Perspective taking: per human, per object (world order), the belief, and its value and divergence as step()
  // last reported them (the baseline of the belief events).
  std::vector<std::vector<BeliefState>> beliefs;
  std::vector<std::vector<std::string>> reported_values;
  std::vector<std::vector<bool>> reported_divergences;
  std::size_t next_entry = 0;  // the first script entry not yet started
  // Per script entry: its human's index, its parsed `when`, how far it is (entries after next_entry may have
  // started while an earlier one of another human waits for its conditions).
  std::vector<std::size_t> entry_humans;
  std::vector<std::vector<Condition>> conditions;
  std::vector<EntryState> entries;
  std::vector<bool> held_back;       // per human, in step(): an earlier entry of the human is waiting
  std::vector<RobotAction> actions;  // ActionId n is actions[n - 1]

  template <typename Named>
  static std::optional<std::size_t> index_of(const std::vector<Named>& items, std::string_view name) {
    for (std::size_t i = 0; i < items.size(); ++i) {
      if (items[i].name == name) return i;
    }
    return std::nullopt;
  }
  std::optional<std::size_t> object_index(std::string_view name) const { return index_of(world.objects, name); }
  std::optional<std::size_t> human_index(std::string_view name) const { return index_of(world.humans, name); }
  std::optional<std::size_t> location_index(std::string_view name) const { return index_of(world.locations, name); }
  std::optional<std::size_t> slot_index(std::string_view name) const { return index_of(world.slots, name); }

  Point object_position(std::size_t i) const {
    const ObjectState& object = objects[i];
    switch (object.holder) {
      case Holder::Robot: return robot;
      case Holder::Human: return humans[object.human].position;
      case Holder::Nobody: break;
    }
    return object.position;
  }
  bool human_holds(std::size_t h, std::size_t o) const {
    return objects[o].holder == Holder::Human && objects[o].human == h;
  }
  Point location(const std::string& name) const { return world.locations[*location_index(name)].position; }

  ActionId add(ActionKind kind, std::string object = {}, std::string human = {}) {
    actions.push_back({kind, ActionStatus::Running, {}, std::move(object), std::move(human), {}, 0, 0, {}});
    return actions.size();
  }
  const RobotAction& action(ActionId id) const {
    if (id == 0 || id > actions.size()) throw std::out_of_range(fmt::format("no robot action {}", id));
    return actions[id - 1];
  }
  ActionId finish(ActionId id, ActionStatus status, std::string failure = {}) {
    actions[id - 1].status = status;
    actions[id - 1].failure = std::move(failure);
    return id;
  }
  void stop_moving() {
    if (move) finish(*move, ActionStatus::Failed, "cancelled");
    move.reset();
    path = Path{0.0, {robot}};
  }

  // ---- work on the slots ----

  double duration(WorkKind kind) const {
    switch (kind) {
      case WorkKind::Clean: return durations.clean;
      case WorkKind::Glue: return durations.glue;
      case WorkKind::Attach: break;
    }
    return durations.attach;
  }
  // Why the slot's state forbids the work, or "" when it allows it: glue needs a cleaned slot, attach a glued
  // slot without a bracket.
  std::string slot_refusal(WorkKind kind, std::size_t slot) const {
    const SlotState& state = slots[slot];
    const std::string& name = world.slots[slot].name;
    if (kind == WorkKind::Glue && !state.cleaned) return fmt::format("{} is not cleaned", name);
    if (kind == WorkKind::Attach && state.bracket) return fmt::format("{} already has a bracket", name);
    if (kind == WorkKind::Attach && !state.glued) return fmt::format("{} is not glued", name);
    return {};
  }
  // Why the robot cannot do the work now, or "" when it can.
  std::string robot_refusal(WorkKind kind, std::size_t slot, const std::string& item) const {
    const Slot& where = world.slots[slot];
    if (distance(robot, where.position) > settings.reach) return fmt::format("{} is out of reach", where.name);
    if (!item.empty() && objects[*object_index(item)].holder != Holder::Robot) {
      return fmt::format("{} does not hold {}", world.robot.name, item);
    }
    return slot_refusal(kind, slot);
  }
  void apply_work(WorkKind kind, std::size_t slot, std::optional<std::size_t> bracket) {
    SlotState& state = slots[slot];
    switch (kind) {
      case WorkKind::Clean: state.cleaned = true; break;
      case WorkKind::Glue: state.glued = true; break;
      case WorkKind::Attach:
        put_down(*bracket, world.slots[slot].position);
        objects[*bracket].installed_on = slot;
        state.bracket = *bracket;
        break;
    }
  }
  void finish_work(ActionId id) {
    const RobotAction& action = actions[id - 1];
    if (time < action.ends - clock_tolerance) return;
    if (working == id) working.reset();
    std::string refusal = robot_refusal(action.work, action.slot, action.object);
    if (!refusal.empty()) {
      finish(id, ActionStatus::Failed, std::move(refusal));
      return;
    }
    std::optional<std::size_t> item;
    if (!action.object.empty()) item = object_index(action.object);
    apply_work(action.work, action.slot, item);
    finish(id, ActionStatus::Done);
  }
  // Nobody holds the object and it is not installed on a slot.
  bool takeable(std::size_t o) const { return objects[o].holder == Holder::Nobody && !objects[o].installed_on; }

  void hand_to_robot(std::size_t o) {
    objects[o].holder = Holder::Robot;
    held.push_back(world.objects[o].name);
  }
  void put_down(std::size_t o, Point where) {
    if (objects[o].holder == Holder::Robot) std::erase(held, world.objects[o].name);
    objects[o].holder = Holder::Nobody;
    objects[o].position = where;
  }

  // ---- perspective taking ----

  bool perspective() const { return world.perspective_taking; }
  // An object held by a human who has left is out of the workspace: nobody perceives it.
  bool in_workspace(std::size_t o) const {
    return objects[o].holder != Holder::Human || humans[objects[o].human].present;
  }
  bool holder_in_workspace(const BeliefState& belief) const {
    return belief.holder != Holder::Human || humans[belief.human].present;
  }
  BeliefState truth(std::size_t o) const { return {true, objects[o].holder, objects[o].human, objects[o].position}; }
  Point believed_position(const BeliefState& belief) const {
    switch (belief.holder) {
      case Holder::Robot: return robot;
      case Holder::Human: return humans[belief.human].position;
      case Holder::Nobody: break;
    }
    return belief.position;
  }
  // Line of sight among the obstacles as the file gives them (`points` does not grow them), within the range.
  bool sees(std::size_t h, Point p) const {
    const HumanState& human = humans[h];
    if (!human.present) return false;
    if (world.view_range > 0 && distance(human.position, p) > world.view_range) return false;
    return is_free_segment(points, human.position, p);
  }
  bool perceives(std::size_t h, std::size_t o) const {
    return human_holds(h, o) || (in_workspace(o) && sees(h, object_position(o)));
  }
  void perceive() {
    for (std::size_t h = 0; h < humans.size(); ++h) {
      if (!humans[h].present) continue;
      for (std::size_t o = 0; o < objects.size(); ++o) {
        BeliefState& belief = beliefs[h][o];
        if (perceives(h, o)) {
          belief = truth(o);
        } else if (belief.known && belief.holder == Holder::Nobody && sees(h, belief.position)) {
          belief.known = false;  // it should be in sight there and is not
        } else if (belief.known && belief.holder != Holder::Nobody && holder_in_workspace(belief) &&
                   sees(h, believed_position(belief))) {
          belief.known = false;  // the agent it believes holds the object is in sight without it
        }
      }
    }
  }
  std::optional<std::size_t> believed_location(const BeliefState& belief) const {
    if (!belief.known || belief.holder != Holder::Nobody) return std::nullopt;
    for (std::size_t l = 0; l < world.locations.size(); ++l) {
      if (distance(belief.position, world.locations[l].position) <= settings.at_tolerance) return l;
    }
    return std::nullopt;
  }
  std::string agent_name(Holder holder, std::size_t human) const {
    return holder == Holder::Robot ? world.robot.name : world.humans[human].name;
  }
  std::string belief_value(const BeliefState& belief) const {
    if (!belief.known) return "unknown";
    if (belief.holder != Holder::Nobody) return agent_name(belief.holder, belief.human);
    if (std::optional<std::size_t> l = believed_location(belief)) return world.locations[*l].name;
    return "elsewhere";
  }
  bool diverges(std::size_t h, std::size_t o) const {
    const BeliefState& belief = beliefs[h][o];
    const ObjectState& object = objects[o];
    if (!belief.known) return in_workspace(o);
    if (belief.holder != object.holder) return true;
    if (belief.holder == Holder::Human) return belief.human != object.human;
    if (belief.holder == Holder::Robot) return false;
    return distance(belief.position, object.position) > settings.at_tolerance;
  }
  // The belief events since the last report, for the humans in the workspace.
  void report_beliefs(std::vector<HumanEvent>& events) {
    for (std::size_t h = 0; h < humans.size(); ++h) {
      if (!humans[h].present) continue;
      for (std::size_t o = 0; o < objects.size(); ++o) {
        const std::string& name = world.objects[o].name;
        std::string value = belief_value(beliefs[h][o]);
        if (value != reported_values[h][o]) {
          event(events, h, "believes", {name, value});
          reported_values[h][o] = std::move(value);
        }
        const bool differs = diverges(h, o);
        if (differs != reported_divergences[h][o]) {
          event(events, h, differs ? "diverges" : "agrees", {name});
          reported_divergences[h][o] = differs;
        }
      }
    }
  }
  void start_beliefs() {
    for (const Object& object : world.objects) {
      for (const Location& location : world.locations) {
        object_at_location.push_back(fmt::format("{}.at({})", object.name, location.name));
      }
    }
    beliefs.assign(humans.size(), {});
    for (std::vector<BeliefState>& of_human : beliefs) {
      for (std::size_t o = 0; o < objects.size(); ++o) of_human.push_back(truth(o));
    }
    for (const Belief& belief : world.beliefs) {
      BeliefState& state = beliefs[*human_index(belief.human)][*object_index(belief.object)];
      state = belief.position ? BeliefState{true, Holder::Nobody, 0, *belief.position}
                              : BeliefState{false, Holder::Nobody, 0, {}};
    }
    perceive();
    reported_values.assign(humans.size(), {});
    reported_divergences.assign(humans.size(), {});
    for (std::size_t h = 0; h < humans.size(); ++h) {
      for (std::size_t o = 0; o < objects.size(); ++o) {
        reported_values[h].push_back(belief_value(beliefs[h][o]));
        reported_divergences[h].push_back(diverges(h, o));
      }
    }
  }

  // ---- the robot's inform and point ----

  void finish_telling(ActionId id) {
    const RobotAction& action = actions[id - 1];
    if (time < action.ends - clock_tolerance) return;
    if (telling == id) telling.reset();
    const std::size_t h = *human_index(action.human);
    const std::size_t o = *object_index(action.object);
    if (!humans[h].present) {
      finish(id, ActionStatus::Failed, fmt::format("{} has left", action.human));
      return;
    }
    if (action.kind == ActionKind::Point && !sees(h, robot)) {
      finish(id, ActionStatus::Failed, fmt::format("{} cannot see {}", action.human, world.robot.name));
      return;
    }
    if (perspective()) beliefs[h][o] = truth(o);
    finish(id, ActionStatus::Done);
  }

  // inform() and point(): one communication at a time, apart from the moves and the work.
  ActionId tell(ActionKind kind, const std::string& human, const std::string& object) {
    const std::optional<std::size_t> h = human_index(human);
    if (!h) throw std::out_of_range(fmt::format("unknown human '{}'", human));
    if (!object_index(object)) throw std::out_of_range(fmt::format("unknown object '{}'", object));
    if (telling) finish(*telling, ActionStatus::Failed, "cancelled");
    telling.reset();
    const ActionId id = add(kind, object, human);
    if (!humans[*h].present) return finish(id, ActionStatus::Failed, fmt::format("{} has left", human));
    const double duration = kind == ActionKind::Inform ? durations.inform : durations.point;
    actions[id - 1].ends = time + duration;
    telling = id;
    if (duration == 0) finish_telling(id);
    return id;
  }

  std::vector<Fact> facts() const {
    const State& s = *this;
    const std::string& robot_name = world.robot.name;
    std::vector<Fact> facts;
    // As many facts as last time, give or take a human who left: one allocation, no regrowth (this runs every
    // cycle of the executive).
    facts.reserve(s.facts_last_time + 8);
    auto truth = [&](std::string subject, std::string property, std::vector<std::string> arguments, bool value) {
      facts.push_back({std::move(subject), std::move(property), std::move(arguments), value ? 1.0 : 0.0});
    };
    auto at = [&](Point p, const Location& location) {
      return distance(p, location.position) <= settings.at_tolerance;
    };

    for (const Location& location : world.locations) truth(robot_name, "at", {location.name}, at(s.robot, location));
    truth(robot_name, "moving", {}, s.move.has_value());

    for (std::size_t o = 0; o < world.objects.size(); ++o) {
      const std::string& name = world.objects[o].name;
      const ObjectState& object = s.objects[o];
      // An object that left with a human cannot be seen: its truths are false and its distance unknown.
      const Point p = s.object_position(o);
      // The robot sees what lies within its sensing range (all of it when the range is 0) and what it holds.
      const bool in_range = settings.sensing_range <= 0 || object.holder == Holder::Robot ||
                            distance(s.robot, p) <= settings.sensing_range;
      const bool seen = (object.holder != Holder::Human || s.humans[object.human].present) && in_range;
      truth(name, "present", {}, object.holder != Holder::Human && in_range);
      // (at O L) is that O lies at L: a held object is with its holder, at no location (as L.O).
      const bool lies = object.holder == Holder::Nobody;
      for (const Location& location : world.locations) {
        truth(name, "at", {location.name}, seen && lies && at(p, location));
      }
      truth(name, "near", {}, seen && distance(s.robot, p) <= settings.near_distance);
      if (seen) facts.push_back({"", "dist", {robot_name, name}, distance(s.robot, p)});
      truth("hand", name, {}, object.holder == Holder::Robot);
      truth(name, robot_name, {}, object.holder == Holder::Robot);  // O.A for every agent A, the robot included
      for (std::size_t h = 0; h < world.humans.size(); ++h) truth(name, world.humans[h].name, {}, s.human_holds(h, o));
    }

    for (std::size_t h = 0; h < world.humans.size(); ++h) {
      const std::string& name = world.humans[h].name;
      const HumanState& human = s.humans[h];
      truth(name, "present", {}, human.present);
      if (human.present) facts.push_back({"", "dist", {robot_name, name}, distance(s.robot, human.position)});
      truth(name, "near", {}, human.present && distance(s.robot, human.position) <= settings.near_distance);
      for (const Location& location : world.locations) {
        truth(name, "at", {location.name}, human.present && at(human.position, location));
      }
      if (!s.perspective()) continue;
      // Every location gets its fact, 0 or 1, as O.at(L) does: a belief that moves on or is lost must turn the
      // old fact false, not leave it unsaid (a reader keeps the last value it was told). A human who has left is
      // not seen: its facts are 0.
      for (std::size_t o = 0; o < world.objects.size(); ++o) {
        const std::string& object = world.objects[o].name;
        const std::optional<std::size_t> believed =
            human.present ? s.believed_location(s.beliefs[h][o]) : std::optional<std::size_t>();
        for (std::size_t l = 0; l < world.locations.size(); ++l) {
          truth(name, "knows", {s.object_at_location[o * world.locations.size() + l]}, believed == l);
        }
        truth(name, "diverges", {object}, human.present && s.diverges(h, o));
      }
    }

    for (const Location& location : world.locations) {
      for (std::size_t o = 0; o < world.objects.size(); ++o) {
        const Point p = s.objects[o].position;
        const bool in_range = settings.sensing_range <= 0 || distance(s.robot, p) <= settings.sensing_range;
        truth(location.name, world.objects[o].name, {},
              s.objects[o].holder == Holder::Nobody && in_range && at(p, location));
      }
    }

    for (std::size_t i = 0; i < world.slots.size(); ++i) {
      const std::string& name = world.slots[i].name;
      const SlotState& slot = s.slots[i];
      truth(name, "cleaned", {}, slot.cleaned);
      truth(name, "pasted", {}, slot.glued);  // the seed's LTM says pasted for glued
      truth(name, "installed", {}, slot.bracket.has_value());
      if (slot.bracket) truth(world.objects[*slot.bracket].name, "installed", {}, true);
    }
    // The facts the world keeps (actions.hpp), last, in the order they first appeared.
    facts.insert(facts.end(), s.kept.begin(), s.kept.end());
    s.facts_last_time = facts.size();
    return facts;
  }

  // ---- domain actions (actions.hpp) ----

  std::optional<std::size_t> agent_holder(const std::string& name, Holder& holder) const {
    if (name == world.robot.name) {
      holder = Holder::Robot;
      return 0;
    }
    holder = Holder::Human;
    return human_index(name);
  }
  Point agent_position(Holder holder, std::size_t h) const {
    return holder == Holder::Robot ? robot : humans[h].position;
  }

  // Whether a fact is geometry, which assessment computes (actions.hpp): (holding A O) as O.A, (at X L) as
  // X.at(L), for the world's objects, agents and locations.
  bool is_geometry(const Fact& fact) const {
    Holder holder = Holder::Nobody;
    if (fact.property == "at" && fact.arguments.size() == 1 && location_index(fact.arguments[0])) {
      return object_index(fact.subject) || agent_holder(fact.subject, holder);
    }
    return fact.arguments.empty() && object_index(fact.subject) && agent_holder(fact.property, holder);
  }

  // Applies an effect that is geometry and returns true; false for any other fact, which the world keeps.
  bool apply_geometry(const Fact& fact) {
    const std::optional<std::size_t> o = object_index(fact.subject);
    if (fact.property == "at" && fact.arguments.size() == 1 && location_index(fact.arguments[0])) {
      if (o) {
        if (fact.value != 0) put_down(*o, location(fact.arguments[0]));
        return true;
      }
      Holder holder = Holder::Nobody;
      return agent_holder(fact.subject, holder).has_value();  // an agent walked there: nothing to change
    }
    if (!o || !fact.arguments.empty()) return false;
    Holder holder = Holder::Nobody;
    const std::optional<std::size_t> h = agent_holder(fact.property, holder);
    if (!h) return false;
    const bool holds = objects[*o].holder == holder && (holder == Holder::Robot || objects[*o].human == *h);
    if (fact.value != 0 && !holds) {
      put_down(*o, objects[*o].position);  // from whoever held it
      if (holder == Holder::Robot) {
        hand_to_robot(*o);
      } else {
        objects[*o].holder = Holder::Human;
        objects[*o].human = *h;
      }
    } else if (fact.value == 0 && holds) {
      put_down(*o, agent_position(holder, *h));
    }
    return true;
  }

  void keep(const Fact& fact) {
    const std::string key = fact_key(fact.subject, fact.property, fact.arguments);
    auto [it, inserted] = kept_index.try_emplace(key, kept.size());
    if (inserted) {
      kept.push_back(fact);
    } else {
      kept[it->second].value = fact.value;
    }
  }

  // Deletions first, then additions: HDDL adds what an action both deletes and adds.
  void apply_effects(const std::vector<Fact>& effects) {
    for (int pass = 0; pass < 2; ++pass) {
      for (const Fact& fact : effects) {
        if ((fact.value != 0) != (pass == 1)) continue;
        if (!apply_geometry(fact)) keep(fact);
      }
    }
  }

  // Why the action cannot be done now, or "": its precondition in the facts of now.
  std::string domain_refusal(const DomainAction& action, const std::vector<Fact>& facts) const {
    return model->refusal(action, FactTable(facts));
  }

  void finish_domain(ActionId id, const std::vector<Fact>& facts) {
    RobotAction& action = actions[id - 1];
    if (time < action.ends - clock_tolerance) return;
    if (performing == id) performing.reset();
    std::string refusal = domain_refusal(*action.domain, facts);
    if (!refusal.empty()) {
      finish(id, ActionStatus::Failed, std::move(refusal));
      return;
    }
    apply_effects(model->effects(*action.domain, FactTable(facts)));
    finish(id, ActionStatus::Done);
  }

  // ---- the humans ----

  void event(std::vector<HumanEvent>& events, std::size_t h, std::string what, std::vector<std::string> arguments,
             std::optional<double> at = std::nullopt) const {
    events.push_back({at.value_or(time), world.humans[h].name, std::move(what), std::move(arguments)});
  }

  // Sets the human walking to `goal`; false (and the action dropped, reported) when no walk leads there.
  bool walk_to(std::size_t h, Point goal, std::vector<HumanEvent>& events) {
    HumanState& human = humans[h];
    std::optional<Path> route = shortest_path(walkers, human.position, goal);
    if (!route) route = shortest_path(points, human.position, goal);
    if (!route) {
      event(events, h, "blocked", human.arguments);
      human.doing.reset();
      human.walk = {};
      return false;
    }
    human.walk = std::move(*route);
    human.goal = goal;
    return true;
  }

  // Starts the entry; its event bears the clock `at`. `domain` is the entry's domain action, resolved.
  void start(const ScriptEntry& entry, double at, std::vector<HumanEvent>& events,
             const std::optional<DomainAction>& domain) {
    const std::size_t h = *human_index(entry.human);  // the reader checked the names
    HumanState& human = humans[h];
    if (!human.present) return;  // who has left does nothing more
    const bool own = entry.action != HumanAction::Domain;
    event(events, h, own ? std::string(to_string(entry.action)) : entry.domain_action, entry.arguments, at);
    // A domain action done by one of the script's motions runs as that motion, its effects after it.
    const HumanAction action = own ? entry.action : domain->motion.value_or(HumanAction::Domain);
    human.doing = action;
    human.arguments = own || !domain->motion ? entry.arguments : domain->motion_arguments;
    human.domain = own ? std::nullopt : domain;
    human.walk = {};
    human.work_ends.reset();
    switch (action) {
      case HumanAction::Domain:
        if (human.domain->place) {
          walk_to(h, domain_place(*human.domain), events);
        } else {
          human.walk = {};
        }
        break;
      case HumanAction::Idle: human.doing.reset(); break;
      case HumanAction::Leave:
        human.doing.reset();
        human.present = false;
        event(events, h, "left", {});
        break;
      case HumanAction::Move: walk_to(h, location(human.arguments[0]), events); break;
      case HumanAction::Take: {
        const std::size_t o = *object_index(human.arguments[0]);
        if (!takeable(o)) {
          human.doing.reset();  // the robot or a human has it, or it is installed: nothing to take
        } else if (!perspective()) {
          walk_to(h, object_position(o), events);
        } else if (!beliefs[h][o].known) {
          event(events, h, "blocked", human.arguments);  // it does not know where to look
          human.doing.reset();
        } else {
          walk_to(h, believed_position(beliefs[h][o]), events);
        }
        break;
      }
      case HumanAction::Place:
        if (!human_holds(h, *object_index(human.arguments[0]))) {
          human.doing.reset();
        } else {
          walk_to(h, location(human.arguments[1]), events);
        }
        break;
      case HumanAction::Give:
        if (!human_holds(h, *object_index(human.arguments[0]))) human.doing.reset();
        break;
      case HumanAction::Receive: break;  // stands ready until a robot give completes or the script moves on
      case HumanAction::Clean:
      case HumanAction::Glue:
      case HumanAction::Attach: {
        human.work_ends.reset();
        const std::size_t slot = *slot_index(human.arguments.back());
        const bool holds = action != HumanAction::Attach || human_holds(h, *object_index(human.arguments[0]));
        if (!holds || !slot_refusal(*work_kind(action), slot).empty()) {
          event(events, h, "blocked", human.arguments);
          human.doing.reset();
        } else {
          walk_to(h, world.slots[slot].position, events);
        }
        break;
      }
    }
  }

  void walk(std::size_t h, double dt) {
    HumanState& human = humans[h];
    advance(human.walk, world.humans[h].speed * dt);
    if (!human.walk.waypoints.empty()) human.position = human.walk.waypoints.front();
  }
  bool arrived(std::size_t h) const { return humans[h].walk.waypoints.size() <= 1; }

  // Takes the object when it lies within reach; true when taken.
  bool try_take(std::size_t h, std::size_t o, std::vector<HumanEvent>& events) {
    HumanState& human = humans[h];
    if (distance(human.position, object_position(o)) > settings.reach) return false;
    objects[o].holder = Holder::Human;
    objects[o].human = h;
    human.doing.reset();
    human.walk = {};
    event(events, h, "took", {world.objects[o].name});
    performed(h, events);
    return true;
  }

  void act(std::size_t h, double dt, std::vector<HumanEvent>& events) {
    HumanState& human = humans[h];
    if (!human.present || !human.doing) return;
    switch (*human.doing) {
      case HumanAction::Move:
        walk(h, dt);
        if (arrived(h)) {
          event(events, h, "arrived", human.arguments);
          human.doing.reset();
          performed(h, events);
        }
        break;
      case HumanAction::Place:
        walk(h, dt);
        if (arrived(h)) {
          const std::vector<std::string> arguments = human.arguments;
          event(events, h, "arrived", {arguments[1]});
          human.doing.reset();
          const std::size_t o = *object_index(arguments[0]);
          if (human_holds(h, o)) {
            put_down(o, location(arguments[1]));
            event(events, h, "placed", arguments);
            performed(h, events);
          }
        }
        break;
      case HumanAction::Take: {
        const std::size_t o = *object_index(human.arguments[0]);
        if (!takeable(o)) {
          human.doing.reset();  // taken by someone else, or installed, on the way
          human.walk = {};
          break;
        }
        if (try_take(h, o, events)) break;
        Point goal = object_position(o);
        if (perspective()) {
          // Perception at the end of the last step has made the belief unknown when the human came where it
          // believed O was and did not find it there.
          if (!beliefs[h][o].known) {
            event(events, h, "blocked", human.arguments);
            human.doing.reset();
            human.walk = {};
            break;
          }
          goal = believed_position(beliefs[h][o]);
        }
        if (goal != human.goal && !walk_to(h, goal, events)) break;
        walk(h, dt);
        try_take(h, o, events);
        break;
      }
      case HumanAction::Clean:
      case HumanAction::Glue:
      case HumanAction::Attach: work(h, dt, events); break;
      case HumanAction::Domain: domain_work(h, dt, events); break;
      case HumanAction::Idle:
      case HumanAction::Give:
      case HumanAction::Receive:
      case HumanAction::Leave: break;
    }
  }

  // A human's clean, glue or attach: walks to within reach of the slot, works there for the kind's duration, then
  // the effect, or `blocked` when the slot or the bracket no longer allows it.
  void work(std::size_t h, double dt, std::vector<HumanEvent>& events) {
    HumanState& human = humans[h];
    const WorkKind kind = *work_kind(*human.doing);
    const std::size_t slot = *slot_index(human.arguments.back());
    const Point where = world.slots[slot].position;
    if (!human.work_ends) {
      if (distance(human.position, where) > settings.reach) walk(h, dt);
      if (distance(human.position, where) > settings.reach) {
        if (arrived(h)) {  // cannot happen for a slot on the map, kept for a World built by hand
          event(events, h, "blocked", human.arguments);
          human.doing.reset();
        }
        return;
      }
      human.walk = {};
      human.work_ends = time + duration(kind);
    }
    if (time < *human.work_ends - clock_tolerance) return;
    const std::vector<std::string> arguments = human.arguments;
    human.doing.reset();
    human.work_ends.reset();
    std::optional<std::size_t> bracket;
    if (kind == WorkKind::Attach) bracket = object_index(arguments[0]);
    if ((bracket && !human_holds(h, *bracket)) || !slot_refusal(kind, slot).empty()) {
      event(events, h, "blocked", arguments);
      return;
    }
    apply_work(kind, slot, bracket);
    event(events, h, "worked", arguments);
  }

  // Where a domain action is done: its place.
  Point domain_place(const DomainAction& action) const { return location(*action.place); }

  // The domain action a human did by one of the script's motions succeeded: its effects, `performed`.
  void performed(std::size_t h, std::vector<HumanEvent>& events) {
    HumanState& human = humans[h];
    if (!human.domain) return;
    const DomainAction action = std::move(*human.domain);
    human.domain.reset();
    const std::vector<Fact> now = facts();
    apply_effects(model->effects(action, FactTable(now)));
    std::vector<std::string> arguments{action.name};
    arguments.insert(arguments.end(), action.arguments.begin(), action.arguments.end());
    event(events, h, "performed", std::move(arguments));
  }

  // A human's own domain action: walks to its place (onto it, or within reach, as the action needs), works there
  // for its duration, then its effects when its precondition holds then, else `blocked`. The precondition is
  // checked on arriving too.
  void domain_work(std::size_t h, double dt, std::vector<HumanEvent>& events) {
    HumanState& human = humans[h];
    const DomainAction& action = *human.domain;
    if (!human.work_ends) {
      if (action.place) {
        const Point where = domain_place(action);
        const double close = action.onto ? settings.at_tolerance : settings.reach;
        if (distance(human.position, where) > close) walk(h, dt);
        if (distance(human.position, where) > close) {
          if (arrived(h)) {  // no walk gets within reach: cannot happen for a location on the map
            event(events, h, "blocked", human.arguments);
            human.doing.reset();
            human.domain.reset();
          }
          return;
        }
      }
      human.walk = {};
      if (!domain_refusal(action, facts()).empty()) {
        event(events, h, "blocked", human.arguments);
        human.doing.reset();
        human.domain.reset();
        return;
      }
      human.work_ends = time + action.duration;
    }
    if (time < *human.work_ends - clock_tolerance) return;
    human.work_ends.reset();
    human.doing.reset();
    if (!domain_refusal(action, facts()).empty()) {
      event(events, h, "blocked", human.arguments);
      human.domain.reset();
      return;
    }
    performed(h, events);
  }

  // ---- hand-overs between the robot and the humans ----

  void hand_over(ActionId id, std::vector<HumanEvent>& events) {
    RobotAction& action = actions[id - 1];
    const std::size_t o = *object_index(action.object);
    const std::size_t h = *human_index(action.human);
    HumanState& human = humans[h];
    const bool robot_holds = objects[o].holder == Holder::Robot;
    if (!human.present) {
      finish(id, ActionStatus::Failed, fmt::format("{} has left", action.human));
      return;
    }
    const bool in_reach = distance(robot, human.position) <= settings.reach;
    const bool offered = human.doing && !human.arguments.empty() && human.arguments[0] == action.object;
    if (action.kind == ActionKind::Give) {
      if (!robot_holds) {
        finish(id, ActionStatus::Failed, fmt::format("{} no longer holds {}", world.robot.name, action.object));
      } else if (offered && *human.doing == HumanAction::Receive && in_reach) {
        std::erase(held, action.object);
        objects[o].holder = Holder::Human;
        objects[o].human = h;
        human.doing.reset();
        finish(id, ActionStatus::Done);
        event(events, h, "received", {action.object});
        performed(h, events);
      }
      return;
    }
    if (robot_holds) {
      finish(id, ActionStatus::Done);
    } else if (offered && *human.doing == HumanAction::Give && human_holds(h, o) && in_reach) {
      hand_to_robot(o);
      human.doing.reset();
      finish(id, ActionStatus::Done);
      event(events, h, "gave", {action.object});
      performed(h, events);
    }
  }
};

std::string_view to_string(WorkKind kind) {
  switch (kind) {
    case WorkKind::Clean: return "clean";
    case WorkKind::Glue: return "glue";
    case WorkKind::Attach: break;
  }
  return "attach";
}

Simulation::Simulation(World world, std::uint64_t seed, AssessmentSettings settings, unsigned motion_iterations)
    : Simulation(std::move(world), seed, settings, WorkDurations{}, motion_iterations) {}

Simulation::Simulation(World world, std::uint64_t seed, AssessmentSettings settings, WorkDurations durations,
                       unsigned motion_iterations, std::shared_ptr<const ActionModel> actions)
    : state_(std::make_unique<State>()) {
  check_script(world);
  check_beliefs(world);
  if (!(durations.clean >= 0 && durations.glue >= 0 && durations.attach >= 0 && durations.inform >= 0 &&
        durations.point >= 0)) {
    throw std::invalid_argument(
        fmt::format("work durations must not be negative (clean {}, glue {}, attach {}, inform {}, point {})",
                    durations.clean, durations.glue, durations.attach, durations.inform, durations.point));
  }
  State& s = *state_;
  s.durations = durations;
  s.world = std::move(world);
  s.walkers = s.world;
  s.walkers.robot.radius = human_clearance;
  s.points = s.world;
  s.points.robot.radius = 0.0;
  s.settings = settings;
  s.motion_iterations = motion_iterations;
  s.motion_seed = core::RandomStreams(seed).stream_seed("world.motion");
  s.robot = s.world.robot.start;
  s.path = Path{0.0, {s.robot}};
  for (const Object& object : s.world.objects) s.objects.push_back({object.position, Holder::Nobody, 0, {}});
  for (const Human& human : s.world.humans)
    s.humans.push_back({human.position, true, std::nullopt, {}, {}, {}, {}, {}});
  s.slots.resize(s.world.slots.size());
  for (std::size_t i = 0; i < s.world.slots.size(); ++i) {
    s.slots[i].cleaned = s.world.slots[i].cleaned;
    s.slots[i].glued = s.world.slots[i].glued;
  }
  s.model = std::move(actions);
  if (s.model) {
    for (const Fact& fact : s.model->initial_facts()) {
      Fact kept = fact;
      kept.value = 1;
      if (!s.is_geometry(kept)) s.keep(kept);
    }
  }
  for (const ScriptEntry& entry : s.world.script) {
    std::optional<DomainAction> domain;
    if (entry.action == HumanAction::Domain) {
      if (!s.model) {
        throw std::invalid_argument(
            fmt::format("script entry at {} s: '{}' is no action of the script, and there is "
                        "no domain to do it",
                        entry.time, entry.domain_action));
      }
      try {
        domain = s.model->resolve(entry.domain_action, entry.arguments);
      } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(fmt::format("script entry at {} s: {}", entry.time, error.what()));
      }
      if (std::find(domain->actors.begin(), domain->actors.end(), entry.human) == domain->actors.end()) {
        throw std::invalid_argument(fmt::format("script entry at {} s: {} is done by {}, not by {}", entry.time,
                                                entry.domain_action, domain->actor, entry.human));
      }
    }
    s.entry_actions.push_back(std::move(domain));
    s.entry_humans.push_back(*s.human_index(entry.human));
    std::vector<Condition> conditions;
    for (const std::string& text : entry.when) conditions.push_back(parse_condition(text));
    s.conditions.push_back(std::move(conditions));
  }
  s.entries.assign(s.world.script.size(), EntryState::Pending);
  s.held_back.assign(s.world.humans.size(), false);
  if (s.perspective()) s.start_beliefs();
}

Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

double Simulation::time() const { return state_->time; }

std::vector<HumanEvent> Simulation::step(double dt) {
  if (!(dt > 0)) throw std::invalid_argument(fmt::format("Simulation::step: dt must be positive, not {}", dt));
  State& s = *state_;
  std::vector<HumanEvent> events;
  s.time += dt;
  start_script_entries(events);
  if (s.move) {
    s.driven += advance(s.path, s.world.robot.speed * dt);
    s.robot = s.path.waypoints.front();
    if (s.path.waypoints.size() == 1) {
      s.finish(*s.move, ActionStatus::Done);
      s.move.reset();
    }
  }
  for (std::size_t h = 0; h < s.humans.size(); ++h) s.act(h, dt, events);
  for (ActionId id = 1; id <= s.actions.size(); ++id) {
    const RobotAction& action = s.actions[id - 1];
    if (action.status != ActionStatus::Running) continue;
    if (action.kind == ActionKind::Give || action.kind == ActionKind::Receive) s.hand_over(id, events);
    if (action.kind == ActionKind::Work) s.finish_work(id);
    if (action.kind == ActionKind::Inform || action.kind == ActionKind::Point) s.finish_telling(id);
    if (action.kind == ActionKind::Domain && s.time >= action.ends - clock_tolerance) s.finish_domain(id, s.facts());
  }
  if (s.perspective()) {
    s.perceive();
    s.report_beliefs(events);
  }
  return events;
}

void Simulation::start_script_entries(std::vector<HumanEvent>& events) {
  State& s = *state_;
  const std::vector<ScriptEntry>& script = s.world.script;
  auto due = [&](std::size_t i) { return i < script.size() && script[i].time <= s.time + clock_tolerance; };
  // The facts are those of the state the last step left, computed only when a due entry has conditions: a
  // script without `when` costs nothing here.
  std::optional<std::vector<Fact>> facts;
  for (std::size_t i = s.next_entry; due(i); ++i) {
    if (s.entries[i] != EntryState::Started && !s.conditions[i].empty()) {
      facts = assess();
      break;
    }
  }
  if (facts) std::fill(s.held_back.begin(), s.held_back.end(), false);
  for (std::size_t i = s.next_entry; due(i); ++i) {
    if (s.entries[i] == EntryState::Started) continue;
    const std::size_t h = s.entry_humans[i];
    if (facts) {
      if (s.held_back[h]) {
        s.entries[i] = EntryState::Waiting;
        continue;
      }
      const bool ready = !s.humans[h].present || std::all_of(s.conditions[i].begin(), s.conditions[i].end(),
                                                             [&](const Condition& c) { return holds(c, *facts); });
      if (!ready) {
        s.held_back[h] = true;
        s.entries[i] = EntryState::Waiting;
        continue;
      }
    }
    // An entry that could not start in the step its time came starts now, at the step's end.
    const bool late = s.entries[i] == EntryState::Waiting;
    s.entries[i] = EntryState::Started;
    s.start(script[i], late ? s.time : script[i].time, events, s.entry_actions[i]);
  }
  while (s.next_entry < script.size() && s.entries[s.next_entry] == EntryState::Started) ++s.next_entry;
}

ActionId Simulation::move_to(Point target) {
  State& s = *state_;
  s.stop_moving();
  const ActionId id = s.add(ActionKind::Move);
  ++s.moves;
  if (target == s.robot) return s.finish(id, ActionStatus::Done);
  const std::uint64_t seed = core::splitmix64(s.motion_seed ^ core::splitmix64(s.moves));
  MotionPlan plan = plan_path(s.world, s.robot, target, seed, s.motion_iterations);
  switch (plan.status) {
    case MotionStatus::Found: break;
    case MotionStatus::InvalidEnds:
      return s.finish(id, ActionStatus::Failed,
                      fmt::format("no path to {}: the robot cannot be there", point_text(target)));
    case MotionStatus::LimitReached:
      return s.finish(id, ActionStatus::Failed,
                      fmt::format("no path to {} within {} iterations", point_text(target), s.motion_iterations));
  }
  s.path = std::move(plan.path);
  s.move = id;
  return id;
}

ActionId Simulation::pick(const std::string& object) {
  State& s = *state_;
  const ActionId id = s.add(ActionKind::Pick, object);
  const std::optional<std::size_t> o = s.object_index(object);
  if (!o) return s.finish(id, ActionStatus::Failed, fmt::format("unknown object '{}'", object));
  const ObjectState& state = s.objects[*o];
  if (state.holder == Holder::Robot) {
    return s.finish(id, ActionStatus::Failed, fmt::format("{} already holds {}", s.world.robot.name, object));
  }
  if (state.holder == Holder::Human) {
    return s.finish(id, ActionStatus::Failed,
                    fmt::format("{} is held by {}", object, s.world.humans[state.human].name));
  }
  if (state.installed_on) {
    return s.finish(id, ActionStatus::Failed,
                    fmt::format("{} is installed on {}", object, s.world.slots[*state.installed_on].name));
  }
  if (distance(s.robot, state.position) > s.settings.reach) {
    return s.finish(id, ActionStatus::Failed, fmt::format("{} is out of reach", object));
  }
  s.hand_to_robot(*o);
  return s.finish(id, ActionStatus::Done);
}

ActionId Simulation::place(const std::string& object, const std::optional<std::string>& location) {
  State& s = *state_;
  const ActionId id = s.add(ActionKind::Place, object);
  const std::optional<std::size_t> o = s.object_index(object);
  if (!o) return s.finish(id, ActionStatus::Failed, fmt::format("unknown object '{}'", object));
  if (s.objects[*o].holder != Holder::Robot) {
    return s.finish(id, ActionStatus::Failed, fmt::format("{} does not hold {}", s.world.robot.name, object));
  }
  Point where = s.robot;
  if (location) {
    if (!s.location_index(*location)) {
      return s.finish(id, ActionStatus::Failed, fmt::format("unknown location '{}'", *location));
    }
    where = s.location(*location);
    if (distance(s.robot, where) > s.settings.reach) {
      return s.finish(id, ActionStatus::Failed, fmt::format("{} is out of reach", *location));
    }
  }
  s.put_down(*o, where);
  return s.finish(id, ActionStatus::Done);
}

ActionId Simulation::give(const std::string& object, const std::string& human) {
  State& s = *state_;
  const ActionId id = s.add(ActionKind::Give, object, human);
  const std::optional<std::size_t> o = s.object_index(object);
  const std::optional<std::size_t> h = s.human_index(human);
  if (!o) return s.finish(id, ActionStatus::Failed, fmt::format("unknown object '{}'", object));
  if (!h) return s.finish(id, ActionStatus::Failed, fmt::format("unknown human '{}'", human));
  if (s.objects[*o].holder != Holder::Robot) {
    return s.finish(id, ActionStatus::Failed, fmt::format("{} does not hold {}", s.world.robot.name, object));
  }
  if (!s.humans[*h].present) return s.finish(id, ActionStatus::Failed, fmt::format("{} has left", human));
  return id;
}

ActionId Simulation::receive(const std::string& human, const std::string& object) {
  State& s = *state_;
  const ActionId id = s.add(ActionKind::Receive, object, human);
  const std::optional<std::size_t> o = s.object_index(object);
  const std::optional<std::size_t> h = s.human_index(human);
  if (!o) return s.finish(id, ActionStatus::Failed, fmt::format("unknown object '{}'", object));
  if (!h) return s.finish(id, ActionStatus::Failed, fmt::format("unknown human '{}'", human));
  if (s.objects[*o].holder == Holder::Robot) return s.finish(id, ActionStatus::Done);
  if (!s.humans[*h].present) return s.finish(id, ActionStatus::Failed, fmt::format("{} has left", human));
  return id;
}

ActionId Simulation::work(WorkKind kind, const std::string& slot, const std::optional<std::string>& item) {
  State& s = *state_;
  if (s.working) cancel(*s.working);
  const ActionId id = s.add(ActionKind::Work, item.value_or(""));
  RobotAction& action = s.actions[id - 1];
  action.work = kind;
  const std::optional<std::size_t> where = s.slot_index(slot);
  if (!where) return s.finish(id, ActionStatus::Failed, fmt::format("unknown slot '{}'", slot));
  action.slot = *where;
  if (item && !s.object_index(*item))
    return s.finish(id, ActionStatus::Failed, fmt::format("unknown object '{}'", *item));
  if (!item && kind != WorkKind::Clean) {
    return s.finish(id, ActionStatus::Failed,
                    fmt::format("{} on {} needs {}", to_string(kind), slot,
                                kind == WorkKind::Glue ? "the glue bottle" : "the bracket"));
  }
  std::string refusal = s.robot_refusal(kind, *where, action.object);
  if (!refusal.empty()) return s.finish(id, ActionStatus::Failed, std::move(refusal));
  action.ends = s.time + s.duration(kind);
  s.working = id;
  if (s.duration(kind) == 0) s.finish_work(id);
  return id;
}

ActionId Simulation::inform(const std::string& human, const std::string& object) {
  return state_->tell(ActionKind::Inform, human, object);
}

ActionId Simulation::point(const std::string& human, const std::string& object) {
  return state_->tell(ActionKind::Point, human, object);
}

ActionId Simulation::perform(const std::string& action, const std::vector<std::string>& arguments) {
  State& s = *state_;
  if (s.performing) cancel(*s.performing);
  const ActionId id = s.add(ActionKind::Domain);
  if (!s.model) return s.finish(id, ActionStatus::Failed, fmt::format("no domain to do {}", action));
  DomainAction resolved;
  try {
    resolved = s.model->resolve(action, arguments);
  } catch (const std::invalid_argument& error) {
    return s.finish(id, ActionStatus::Failed, error.what());
  }
  if (std::find(resolved.actors.begin(), resolved.actors.end(), s.world.robot.name) == resolved.actors.end()) {
    return s.finish(id, ActionStatus::Failed,
                    fmt::format("{} is done by {}, not by {}", action, resolved.actor, s.world.robot.name));
  }
  if (resolved.place) {
    const double close = resolved.onto ? s.settings.at_tolerance : s.settings.reach;
    if (distance(s.robot, s.location(*resolved.place)) > close + clock_tolerance) {
      return s.finish(id, ActionStatus::Failed, fmt::format("{} is out of reach", *resolved.place));
    }
  }
  std::string refusal = s.domain_refusal(resolved, s.facts());
  if (!refusal.empty()) return s.finish(id, ActionStatus::Failed, std::move(refusal));
  RobotAction& running = s.actions[id - 1];
  running.ends = s.time + resolved.duration;
  running.domain = std::move(resolved);
  s.performing = id;
  if (running.ends <= s.time) s.finish_domain(id, s.facts());
  return id;
}

void Simulation::apply_effects(const std::string& action, const std::vector<std::string>& arguments) {
  State& s = *state_;
  if (!s.model) return;
  const DomainAction resolved = s.model->resolve(action, arguments);
  const std::vector<Fact> now = s.facts();
  s.apply_effects(s.model->effects(resolved, FactTable(now)));
}

std::optional<DomainAction> Simulation::domain_action(const std::string& action,
                                                      const std::vector<std::string>& arguments) const {
  if (!state_->model) return std::nullopt;
  try {
    return state_->model->resolve(action, arguments);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

void Simulation::cancel(ActionId action) {
  State& s = *state_;
  if (s.action(action).status != ActionStatus::Running) return;
  if (s.working == action) s.working.reset();
  if (s.telling == action) s.telling.reset();
  if (s.performing == action) s.performing.reset();
  if (s.move == action) {
    s.stop_moving();
  } else {
    s.finish(action, ActionStatus::Failed, "cancelled");
  }
}

ActionStatus Simulation::status(ActionId action) const { return state_->action(action).status; }

std::string Simulation::failure(ActionId action) const { return state_->action(action).failure; }

std::vector<Fact> Simulation::assess() const { return state_->facts(); }

Point Simulation::robot_position() const { return state_->robot; }
double Simulation::distance_driven() const { return state_->driven; }
std::vector<std::string> Simulation::held_objects() const { return state_->held; }

Point Simulation::object_position(const std::string& object) const {
  const std::optional<std::size_t> o = state_->object_index(object);
  if (!o) throw std::out_of_range(fmt::format("unknown object '{}'", object));
  return state_->object_position(*o);
}

Point Simulation::location_position(const std::string& location) const {
  const std::optional<std::size_t> l = state_->location_index(location);
  if (!l) throw std::out_of_range(fmt::format("unknown location '{}'", location));
  return state_->world.locations[*l].position;
}

Point Simulation::slot_position(const std::string& slot) const {
  const std::optional<std::size_t> i = state_->slot_index(slot);
  if (!i) throw std::out_of_range(fmt::format("unknown slot '{}'", slot));
  return state_->world.slots[*i].position;
}

Point Simulation::human_position(const std::string& human) const {
  const std::optional<std::size_t> h = state_->human_index(human);
  if (!h) throw std::out_of_range(fmt::format("unknown human '{}'", human));
  return state_->humans[*h].position;
}

const World& Simulation::world() const { return state_->world; }

bool Simulation::perspective_taking() const { return state_->perspective(); }

std::optional<ObjectBelief> Simulation::belief(const std::string& human, const std::string& object) const {
  const State& s = *state_;
  const std::optional<std::size_t> h = s.human_index(human);
  if (!h) throw std::out_of_range(fmt::format("unknown human '{}'", human));
  const std::optional<std::size_t> o = s.object_index(object);
  if (!o) throw std::out_of_range(fmt::format("unknown object '{}'", object));
  if (!s.perspective()) return std::nullopt;
  const BeliefState& belief = s.beliefs[*h][*o];
  ObjectBelief result;
  result.known = belief.known;
  if (belief.known) {
    result.position = s.believed_position(belief);
    if (belief.holder != Holder::Nobody) result.holder = s.agent_name(belief.holder, belief.human);
  }
  result.value = s.belief_value(belief);
  return result;
}

bool Simulation::can_see(const std::string& human, Point p) const {
  const std::optional<std::size_t> h = state_->human_index(human);
  if (!h) throw std::out_of_range(fmt::format("unknown human '{}'", human));
  return state_->sees(*h, p);
}

std::vector<Divergence> Simulation::divergences() const {
  const State& s = *state_;
  std::vector<Divergence> result;
  if (!s.perspective()) return result;
  for (std::size_t h = 0; h < s.humans.size(); ++h) {
    if (!s.humans[h].present) continue;
    for (std::size_t o = 0; o < s.objects.size(); ++o) {
      if (s.diverges(h, o)) result.push_back({s.world.humans[h].name, s.world.objects[o].name});
    }
  }
  return result;
}

std::string fact_key(const std::string& subject, const std::string& property,
                     const std::vector<std::string>& arguments) {
  std::string key = subject.empty() ? property : subject + "." + property;
  if (!arguments.empty()) key += fmt::format("({})", fmt::join(arguments, ","));
  return key;
}

FactTable::FactTable(const std::vector<Fact>& facts) {
  values_.reserve(facts.size());
  for (const Fact& fact : facts) values_[fact_key(fact.subject, fact.property, fact.arguments)] = fact.value;
}

std::optional<double> FactTable::value(const std::string& subject, const std::string& property,
                                       const std::vector<std::string>& arguments) const {
  auto it = values_.find(fact_key(subject, property, arguments));
  return it == values_.end() ? std::nullopt : std::optional<double>(it->second);
}

bool FactTable::holds(const std::string& subject, const std::string& property,
                      const std::vector<std::string>& arguments) const {
  std::optional<double> v = value(subject, property, arguments);
  return v && *v != 0;
}

}  // namespace saphari::world
