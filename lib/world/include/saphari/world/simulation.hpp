#pragma once
/// The world as it runs: the robot driving OMPL paths, carrying objects, the humans following their script, on a
/// virtual clock advanced by the executive (lib/wm), and situation assessment turning it into facts.
///
/// The executive owns the clock: it calls step(dt) once per cycle, starts robot actions (move_to, pick, place,
/// give, receive, work, inform, point) when it dispatches a behaviour, polls their status, and reads assess() to update
/// its working-memory variables. Nothing here is random but the motion planner, which draws on the seed's stream
/// `world.motion` (one plan_path call per move, its seed derived from the seed and the move's number), so the
/// same world, seed and calls give the same states.
///
///     world::Simulation sim(world, seed);               // world already placed (place_randomly)
///     world::ActionId go = sim.move_to(sim.location_position("base"));
///     while (sim.status(go) == world::ActionStatus::Running) sim.step(0.01);
///     for (const world::Fact& fact : sim.assess()) wmv.set(name_of(fact), fact.value);
///
/// Deliberately left out: collisions between the agents (they pass through each other), beliefs of the robot (its
/// facts are the world's truth within its sensing range), beliefs about anything but where the objects are (the
/// humans know where the agents are and how the slots stand), and durations of pick, place and hand-overs (each
/// takes effect at once, a hand-over in the step that finds both sides ready).
///
/// The robot. A move plans one path with plan_path() from where the robot is and drives it at the robot's speed,
/// speed x dt per step; the n-th move_to call plans with seed splitmix64(S ^ splitmix64(n)), S being
/// core::RandomStreams(seed).stream_seed("world.motion"). pick and place are done or failed at once; give and
/// receive are hand-overs, Running until a later step() finds the human ready for them and the robot's centre
/// within `reach` of the human's. An object the robot holds moves with it; one a human holds moves with the human.
///
/// Work on the slots (World::slots, the Airbus co-working case): a slot is cleaned, then glued (`pasted`, as the
/// seed's LTM says), then a bracket is attached, which installs it. work() checks at once and again when the
/// kind's duration (WorkDurations) has passed that the robot's centre is within `reach` of the slot, that it holds
/// the item (the glue bottle for glue, the bracket for attach; any held object serves, nothing checks its kind)
/// and that the slot allows the work: glue needs a cleaned slot, attach a glued slot without a bracket. Cleaning
/// or gluing again is allowed and changes nothing. An attached bracket leaves the hand and lies at the slot for
/// good: nobody can pick or take it any more. The robot does one work at a time: a new work() cancels the one in
/// progress; a move does not, but a robot that drives out of reach or puts its item down meanwhile fails at the end.
///
/// The humans' script (World::script). When the clock reaches an entry's time, its human starts the action,
/// dropping whatever it was doing (a walk stops where it is). An entry with conditions (`when`, world.hpp) starts
/// at the first step at which its time has come and every condition holds in the facts of assess() as the
/// previous step left them (computed once per step, and only when a due entry has conditions); until then it
/// holds back the later entries of its human, not those of the others. Entries that start in the same step start
/// in script order, so one that waited may be replaced at once by a later entry of its human that is due too. Humans
/// walk at their speed along the shortest path among the obstacles themselves, keeping 1 cm from them (the straight
/// line when it is free).
/// - `idle`: stands still.
/// - `move L`: walks to location L; `arrived` [L] there.
/// - `take O`: walks towards O and takes it once within `reach` (`took` [O]); nothing when the robot or a
///   human holds O, at the start or on the way. With perspective taking (below) the human walks towards where it
///   believes O is (re-read every step; towards the agent it believes holds O, whom it follows until it perceives
///   O elsewhere), and the take is dropped (`blocked` [O]) when it does not know where O is, at the start or on
///   the way (having come in sight of where O was and not found it there); it takes O once O is truly within
///   reach, and does nothing when O is truly held, as without beliefs.
/// - `give O`: offers a held O (nothing when it does not hold O); a robot `receive` completes it (`gave` [O]).
/// - `receive O`: stands ready for O; a robot `give` of O completes it (`received` [O]), the human holds O.
/// - `place O L`: walks to L holding O (nothing when it does not hold O), `arrived` [L], puts O there (`placed`
///   [O, L]).
/// - `leave`: walks out of the workspace at once (`left`); the human and what it holds are no longer seen, and
///   later entries of that human are ignored.
/// - `clean S`, `glue S`, `attach B S`: walks towards slot S until within `reach` of it (as for take), works there
///   for the kind's duration, then the effect as for the robot's work (`worked` with the action's arguments);
///   the human needs no item to glue but must hold the bracket B to attach it. `blocked` at the start, and at the
///   end instead of `worked`, when the slot does not allow the work or the human does not hold B.
/// When no walk leads to the goal the action is dropped (`blocked`, with the action's arguments).
///
/// Perspective taking (World::perspective_taking: the world file has `[beliefs]` or `[[belief]]`). Each human
/// believes, of each object, either where it lies, or who holds it (the robot, a human or itself; the object is
/// then where that agent is), or nothing (it does not know where the object is). The beliefs start as the truth,
/// replaced by World::beliefs, then perceived; perception runs at construction and at the end of every step, for
/// each human in the workspace, humans then objects in world order. A human perceives an object it holds, and an
/// object it can see (can_see(): within World::view_range of it, 0 meaning any distance, and the straight segment
/// between them crossing no obstacle's interior, the boxes as the file gives them; touching a side or a corner
/// does not block); an object held by an agent is where the agent is, one held by a human who has left is out of
/// the workspace and nobody perceives it. Perceiving sets the belief to the truth. A human who does not perceive
/// an object it believes lies at a point it can see finds it is not there: the belief becomes unknown; so does
/// a belief that an agent holds the object when the human sees that agent (in the workspace) without it. The robot
/// changes beliefs by inform() and point(). Beliefs stop changing when their human leaves. Without perspective taking
/// the humans are omniscient: no beliefs, no belief events, no belief facts; inform() and point() complete as they
/// would but change nothing.
///
/// A belief's symbolic value W is the first location (file order) within at_tolerance of the believed position
/// of an object believed lying, the holder's name for one believed held, `elsewhere` for a position at no
/// location, or `unknown`. A belief diverges from the truth when it is unknown while the object is in the
/// workspace, when it names another holder than the true one (nobody included), or when both say the object lies
/// and the positions are farther apart than at_tolerance. step() reports the changes of the beliefs of the
/// humans in the workspace, against the state the previous step (or the construction) left: `believes` [O, W]
/// when W changes, then `diverges` [O] or `agrees` [O] when the belief starts or stops diverging, humans then
/// objects in world order, at the end of the step (after the robot's actions, so an inform or a point that
/// completes in a step is reported in it, one that completes at once in the next).

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "saphari/world/actions.hpp"
#include "saphari/world/geometry.hpp"
#include "saphari/world/world.hpp"

namespace saphari::world {

/// Distances that decide the truth facts, in metres; the executive's Parameters hold the user's values.
struct AssessmentSettings {
  double at_tolerance = 0.05;  ///< an agent or object is `at` a location within this distance of it
  double near_distance = 0.6;  ///< `X.near`: the robot's centre within this of X
  double reach = 0.6;          ///< the robot can pick, place, give, receive or work on a slot within this distance
  /// The robot sees objects within this distance of it (and those it holds); 0: everything. An unseen object
  /// is not `present`, not `at` anywhere, not `L.O`, and has no `dist` fact.
  double sensing_range = 0;
};

/// How long each work on a slot takes, in seconds (>= 0; 0 is done at once), for the robot and the humans alike.
struct WorkDurations {
  double clean = 3;
  double glue = 3;
  double attach = 4;
  /// How long the robot's inform() and point() take, in seconds (>= 0).
  double inform = 2;
  double point = 1;
};

/// The works on a slot, in the order a slot needs them.
enum class WorkKind { Clean, Glue, Attach };

/// `clean`, `glue`, `attach` (the script's spelling).
std::string_view to_string(WorkKind kind);

enum class ActionStatus { Running, Done, Failed };

/// What a human believes of an object (Simulation::belief()).
struct ObjectBelief {
  /// The human knows where the object is; false: it does not (position and holder are then meaningless).
  bool known = false;
  /// Where it believes the object is: where it lies, or where the believed holder is now.
  Point position;
  /// The agent it believes holds the object (the robot's or a human's name); empty: the object lies.
  std::string holder;
  /// The symbolic value W: a location's name, the holder's name, `elsewhere` or `unknown` (the class comment).
  std::string value;
  friend bool operator==(const ObjectBelief&, const ObjectBelief&) = default;
};

/// A human whose belief about an object differs from the truth.
struct Divergence {
  std::string human;
  std::string object;
  friend bool operator==(const Divergence&, const Divergence&) = default;
};

using ActionId = std::uint64_t;

/// What the humans did by themselves during the last step() (for the trace).
struct HumanEvent {
  /// The entry's time for a started action (the clock at the end of the step for an entry that could not start
  /// in the step its time came, having waited for conditions), else the clock at the end of the step.
  double time = 0;
  std::string human;
  /// The script action started (`idle`, `move`, `take`, `give`, `receive`, `place`, `leave`, `clean`, `glue`,
  /// `attach`, with the entry's arguments), or what came of it: `arrived` [L], `took` [O], `placed` [O, L], `gave`
  /// [O] (to the robot), `received` [O] (from the robot), `left`, `worked` (the work's arguments: [S] or [B, S]),
  /// `blocked` (the action's arguments), `performed` [ACTION, its arguments...] (a domain action of the script
  /// done, its effects made true: actions.hpp); a domain action starts as its name with its arguments. With
  /// perspective taking, what the human came to believe (the class comment): `believes` [O, W], `diverges` [O],
  /// `agrees` [O].
  std::string what;
  std::vector<std::string> arguments;
};

class Simulation {
 public:
  /// Copies the world (its random positions must be placed already). `motion_iterations` bounds each
  /// RRTConnect call (motion.hpp). Throws std::invalid_argument for a script that the reader would refuse
  /// (unknown names, wrong arguments, malformed conditions) or that is not sorted by time.
  Simulation(World world, std::uint64_t seed, AssessmentSettings settings = {}, unsigned motion_iterations = 20000);
  /// The same with the durations of the work on slots and of inform and point; throws std::invalid_argument for a
  /// negative duration. Both throw std::invalid_argument for initial beliefs (World::beliefs) about an unknown
  /// human or object, or two of one human about one object.
  /// `actions`, when given, lets the robot perform() and the script's humans do the domain's own actions
  /// (actions.hpp); its initial facts that are not geometry become facts of the world. Throws
  /// std::invalid_argument for a script entry of a domain action the model refuses or another agent does.
  Simulation(World world, std::uint64_t seed, AssessmentSettings settings, WorkDurations durations,
             unsigned motion_iterations = 20000, std::shared_ptr<const ActionModel> actions = nullptr);

  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  double time() const;
  /// Advances the clock by dt > 0 (std::invalid_argument otherwise), in this order: the humans start the script
  /// entries that fall due by the new time and whose conditions hold (see the class comment), the robot moves along its
  /// path at its speed, the humans walk and act (and work), pending hand-overs, the robot's work and its
  /// communication complete (in the order of their ids), the humans perceive. Returns what the humans did and
  /// came to believe, in that order.
  std::vector<HumanEvent> step(double dt);

  /// Starts driving to `target`; a move in progress is cancelled (Failed, "cancelled"). Done at once when the
  /// robot is at `target`; Failed at once when OMPL finds no path; else Running until the robot arrives.
  ActionId move_to(Point target);
  /// Picks `object`: Done at once when it lies within reach and nobody holds it; Failed at once otherwise.
  ActionId pick(const std::string& object);
  /// Puts a held object down at once: at the robot's position, or at `location`'s position when given. Failed
  /// (the object still held) when the robot does not hold it or `location` is farther than reach.
  ActionId place(const std::string& object, const std::optional<std::string>& location);
  /// Offers a held object to a human: Running until the human, within reach, is receiving it (script `receive`),
  /// then Done and the human holds it; Failed when the robot does not hold it (any more) or the human has left.
  ActionId give(const std::string& object, const std::string& human);
  /// Waits for a human, within reach, to hand `object` over (script `give`): Done when the robot holds it (at
  /// once when it does already); Failed when the human has left.
  ActionId receive(const std::string& human, const std::string& object);
  /// Cleans, glues or attaches a bracket on `slot` with `item` (the glue bottle for Glue, the bracket for Attach,
  /// required for both; optional for Clean, and then held too): Failed at once with the reason ("slot1 is out of
  /// reach", "robot1 does not hold bracket1", "slot1 is not cleaned", "slot1 is not glued", "slot1 already has a
  /// bracket", "glue on slot1 needs the glue bottle", unknown names), else Running for the kind's duration and
  /// then Done with its effect, or Failed when the checks no longer hold then (see the class comment). A work in
  /// progress is cancelled first.
  ActionId work(WorkKind kind, const std::string& slot, const std::optional<std::string>& item);
  /// Tells `human` where `object` is: Running for WorkDurations::inform seconds (Done at once for 0), then Done and
  /// the human's belief about the object is the truth at that moment; Failed at once, or at the end, when the
  /// human has left ("human1 has left"). Neither moves the robot nor cancels a move or a work; an inform or point
  /// in progress is cancelled first. Throws std::out_of_range for an unknown human or object.
  ActionId inform(const std::string& human, const std::string& object);
  /// Points at `object` for `human`: Running for WorkDurations::point seconds, then Done and the human's belief
  /// about the object is the truth when the human can see the robot's position then (can_see()); else Failed
  /// ("human1 cannot see robot1"). Failed at once when the human has left. Cancels like inform(), throws like it.
  ActionId point(const std::string& human, const std::string& object);
  /// Does a domain action (actions.hpp) with the robot as its actor, which must be at its place already (onto
  /// it or within reach, as the action needs): Failed at once when the model refuses it, another agent does it,
  /// the robot is away from its place or the precondition does not hold; else Running for its duration, then
  /// Done with its effects when the precondition still holds, Failed otherwise. A domain action in progress is
  /// cancelled first; a move or a work is not.
  ActionId perform(const std::string& action, const std::vector<std::string>& arguments);
  /// Makes the effects of a domain action true now, without checks: the robot did it by a built-in behaviour
  /// (a take, a hand-over) whose own effect is geometry, and the domain's other facts must follow. Nothing
  /// without a model; throws std::invalid_argument when the model refuses the action.
  void apply_effects(const std::string& action, const std::vector<std::string>& arguments);
  /// The domain action name(arguments) as the model resolves it; nullopt without a model or when refused.
  std::optional<DomainAction> domain_action(const std::string& action, const std::vector<std::string>& arguments) const;
  /// Stops an action in progress: it becomes Failed, "cancelled" (a move stops where the robot is); no effect
  /// on a finished one. Unknown names in an action make it Failed with the reason; an unknown ActionId throws
  /// std::out_of_range here and in status() and failure().
  void cancel(ActionId action);
  ActionStatus status(ActionId action) const;
  /// Why an action failed, for the trace ("no path to (3.20, 4.10) within 20000 iterations", "red-cube is out of
  /// reach"); empty unless Failed.
  std::string failure(ActionId action) const;

  /// Every fact, in a fixed order (robot, then objects, then humans, then locations, then slots, each in file
  /// order; then the facts the world keeps for a domain, actions.hpp, in the order they first appeared; R is the
  /// robot's name):
  /// - `R.at(L)` for each location L, `R.moving` (a move is running);
  /// - for each object O: `O.present` (not held by a human), `O.at(L)` for each L (O lies there, held by nobody:
  ///   HDDL's (at O L)), `O.near`, `dist(R,O)`,
  ///   `hand.O` and `O.R` (the robot R holds it), `O.H` for each human H (H holds it);
  /// - for each human H: `H.present`, `dist(R,H)`, `H.near`, `H.at(L)` for each L;
  /// - for each location L: `L.O` for each object O (O lies at L, held by nobody);
  /// - for each slot S: `S.cleaned`, `S.pasted` (glued), `S.installed` (a bracket is attached), then `B.installed`
  ///   (1) when bracket B is attached to S. An installed bracket is otherwise an object lying at the slot.
  /// `at` is within at_tolerance, `near` the robot's centre within near_distance; distances are straight-line
  /// metres between centres. A human who has left, and an object it holds, cannot be seen: their truths are 0
  /// (but `O.H`: the object left with H) and their `dist` facts are left out. The same state gives the same facts.
  /// With perspective taking (the class comment), each human H has after its `H.at(L)` facts, for each object O:
  /// `H.knows(O.at(L))` for each location L (1 when H believes O lies at L, the belief's value W being L; else 0),
  /// then `H.diverges(O)` (1 when H's belief diverges from the truth, else 0); all 0 for a human who has left. The
  /// argument of `knows` is the one string `O.at(L)`.
  std::vector<Fact> assess() const;

  Point robot_position() const;
  /// Metres the robot has driven so far.
  double distance_driven() const;
  std::vector<std::string> held_objects() const;  ///< by the robot, in pick order
  /// Where an object is now (the robot's or a human's position while held). These three throw
  /// std::out_of_range for an unknown name.
  Point object_position(const std::string& object) const;
  Point location_position(const std::string& location) const;
  /// Where a slot is; throws std::out_of_range for an unknown name.
  Point slot_position(const std::string& slot) const;
  /// Where a human is (where it was when it left, once it has left).
  Point human_position(const std::string& human) const;
  const World& world() const;

  /// True when the world has perspective taking (World::perspective_taking).
  bool perspective_taking() const;
  /// What `human` believes of `object` now; nullopt without perspective taking. Throws std::out_of_range for an
  /// unknown name.
  std::optional<ObjectBelief> belief(const std::string& human, const std::string& object) const;
  /// True when `human` is in the workspace and sees p: within World::view_range (0: any distance) and no
  /// obstacle's interior on the segment between them. Geometry only: it holds with or without perspective taking.
  /// Throws std::out_of_range for an unknown human.
  bool can_see(const std::string& human, Point p) const;
  /// The beliefs of the humans in the workspace that diverge from the truth now, humans then objects in world
  /// order (after construction: the initial divergences, which step() does not report); empty without perspective
  /// taking.
  std::vector<Divergence> divergences() const;

 private:
  struct State;
  // Starts the script entries whose time has come and whose conditions hold (step()'s first part).
  void start_script_entries(std::vector<HumanEvent>& events);
  std::unique_ptr<State> state_;
};

}  // namespace saphari::world
