#pragma once
/// The world as it runs: the robot driving OMPL paths, carrying objects, the humans following their script, on a
/// virtual clock advanced by the executive (lib/wm), and situation assessment turning it into facts.
///
/// The executive owns the clock: it calls step(dt) once per cycle, starts robot actions (move_to, pick, place,
/// give, receive) when it dispatches a behaviour, polls their status, and reads assess() to update its
/// working-memory variables. Nothing here is random but the motion planner, which draws on the seed's stream
/// `world.motion` (one plan_path call per move, its seed derived from the seed and the move's number), so the
/// same world, seed and calls give the same states.
///
///     world::Simulation sim(world, seed);               // world already placed (place_randomly)
///     world::ActionId go = sim.move_to(sim.location_position("base"));
///     while (sim.status(go) == world::ActionStatus::Running) sim.step(0.01);
///     for (const world::Fact& fact : sim.assess()) wmv.set(name_of(fact), fact.value);

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "saphari/world/geometry.hpp"
#include "saphari/world/world.hpp"

namespace saphari::world {

/// One fact of situation assessment. Its working-memory name is built by lib/wm in the LTM's syntax:
/// subject and property joined by '.' when subject is not empty (`red-cube.present`, `hand.red-cube`,
/// `robot1.at(spot-red)`), else the property alone (`dist(robot1,human1)`); arguments go in parentheses after
/// the property. value is 1/0 for truths, metres for distances.
struct Fact {
  std::string subject;
  std::string property;
  std::vector<std::string> arguments;
  double value = 0;
  friend bool operator==(const Fact&, const Fact&) = default;
};

/// Distances that decide the truth facts, in metres; the executive's Parameters hold the user's values.
struct AssessmentSettings {
  double at_tolerance = 0.05;  ///< an agent or object is `at` a location within this distance of it
  double near_distance = 0.6;  ///< `X.near`: the robot's centre within this of X
  double reach = 0.6;          ///< the robot can pick, place, give or receive within this distance
};

enum class ActionStatus { Running, Done, Failed };

using ActionId = std::uint64_t;

/// What the humans did by themselves during the last step() (for the trace).
struct HumanEvent {
  double time = 0;
  std::string human;
  std::string what;  ///< the script action (`move`, `take`, ...), `arrived`, `left`
  std::vector<std::string> arguments;
};

class Simulation {
 public:
  /// Copies the world (its random positions must be placed already). `motion_iterations` bounds each
  /// RRTConnect call (motion.hpp).
  Simulation(World world, std::uint64_t seed, AssessmentSettings settings = {}, unsigned motion_iterations = 20000);

  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  double time() const;
  /// Advances the clock by dt > 0: the robot moves along its current path at its speed, the humans start the
  /// script entries that fall due and move, pending hand-overs complete. Returns what the humans did.
  std::vector<HumanEvent> step(double dt);

  /// Starts driving to `target` (cancels a move in progress). Failed at once when OMPL finds no path.
  ActionId move_to(Point target);
  /// Picks `object` (completes at once when it lies within reach and is not held; Failed otherwise).
  ActionId pick(const std::string& object);
  /// Puts a held object down at the robot's position, or at `location` when given and within reach.
  ActionId place(const std::string& object, const std::optional<std::string>& location);
  /// Offers a held object to a human: Running until the human, within reach, is receiving (script `receive`),
  /// then Done and the human holds it; Failed when the robot does not hold it.
  ActionId give(const std::string& object, const std::string& human);
  /// Waits for a human, within reach, to hand `object` over (script `give`): Done when the robot holds it.
  ActionId receive(const std::string& human, const std::string& object);
  /// Stops an action in progress (a move stops where the robot is); no effect on a finished one.
  void cancel(ActionId action);
  ActionStatus status(ActionId action) const;
  /// Why an action failed, for the trace ("no path to (3.2, 4.1)", "red-cube is out of reach").
  std::string failure(ActionId action) const;

  /// Every fact, in a fixed order (robot, then objects, then humans, then locations, each in file order): for
  /// each object O `O.present` (in the workspace and not held by a human), `O.at(L)` for each location L,
  /// `O.near`, `dist(robot,O)`, `hand.O` (the robot holds it), `O.H` (human H holds it), `L.O` (O lies at L);
  /// `robot.at(L)` for each location; for each human H `H.present`, `dist(robot,H)`, `H.near`, `H.at(L)`;
  /// `robot.moving`. Distances are straight-line metres.
  std::vector<Fact> assess() const;

  Point robot_position() const;
  /// Metres the robot has driven so far.
  double distance_driven() const;
  std::vector<std::string> held_objects() const;  ///< by the robot, in pick order
  /// Where an object is now (the robot's or a human's position while held). Throws std::out_of_range.
  Point object_position(const std::string& object) const;
  Point location_position(const std::string& location) const;
  Point human_position(const std::string& human) const;
  const World& world() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace saphari::world
