#pragma once
/// The scripted 2D world of wm-run: a rectangular map with rectangular obstacles, named locations, coloured objects,
/// slots to work on (clean, glue, attach a bracket), one robot and the humans, the humans' timed script, the
/// dialogue observations and, with perspective taking, the humans' initial beliefs about where the objects are.
///
/// A World is read from a `*.world.toml` file; positions drawn at random (`random = true`, for locations and
/// objects) are filled in later from a seed by place_randomly() (geometry.hpp), which also moves an object that
/// starts at a random location to that location's place. Geometry lives in geometry.hpp (exact shortest paths) and
/// motion.hpp (OMPL paths); the world as it runs (clock, actions, the script, situation assessment) in
/// simulation.hpp. This header only describes the world as the file gives it.
///
///     world::World world = world::read_world_file("domains/pick-carry-place/world.toml");
///     world::place_randomly(world, seed);
///
/// The file (metres, seconds; every key below is the whole set a table accepts, any other key is an error):
///
///     [map]                       # required
///     width = 10.0                # > 0
///     height = 8.0                # > 0
///
///     [[obstacle]]                # any number; axis-aligned, (x, y) is the lower-left corner
///     name = "shelf"              # optional
///     x = 2.0
///     y = 1.0
///     width = 0.5                 # > 0
///     height = 3.0                # > 0
///
///     [[location]]                # any number; names are unique
///     name = "table"
///     x = 1.0                     # exactly one of: x = .., y = .. | random = true
///     y = 6.5
///
///     [[object]]                  # any number; names are unique
///     name = "red-cube"
///     colour = "red"
///     location = "table"          # exactly one of: location = NAME | x = .., y = .. | random = true
///
///     [[slot]]                    # any number; where a bracket is fixed (Airbus co-working); slots never move
///     name = "slot1"              # unique among the slots, objects, locations, the robot and the humans
///     location = "fuselage"       # exactly one of: location = NAME | x = .., y = ..
///     cleaned = true              # optional, default false: the slot starts cleaned
///     glued = true                # optional, default false: it starts glued (it must be cleaned too)
///
///     [robot]                     # required
///     name = "robot"              # optional, default "robot"
///     speed = 0.5                 # m/s, > 0
///     radius = 0.25               # m, >= 0; obstacles are inflated by it
///     x = 1.0                     # start position
///     y = 1.0
///
///     [[human]]                   # any number; names are unique and differ from the robot's
///     name = "human"
///     x = 8.0
///     y = 6.0
///     speed = 1.0                 # m/s walking, > 0; optional, default 1.0
///
///     [[script]]                  # the humans' timed actions, in any order (kept sorted by time, stably)
///     time = 2.0                  # s, >= 0
///     human = "human"             # optional when there is exactly one human
///     action = "move"             # idle | move | take | give | receive | place | leave | clean | glue | attach
///     arguments = ["table"]       # strings, as the action needs (below); optional when it needs none
///     when = ["human1.near"]      # optional: facts that must hold for the entry to start (below)
///
///     [beliefs]                   # optional: the humans have beliefs (perspective taking, below)
///     view_range = 5.0            # m, >= 0; optional, default 0: a human sees at any distance
///
///     [[belief]]                  # any number: a human's belief about an object at the start, where it differs
///     human = "human"             # optional when there is exactly one human
///     object = "glue-bottle"      # one belief per human and object
///     location = "table"          # exactly one of: location = NAME | x = .., y = .. | unknown = true
///
///     [[observation]]             # dialogue observations, in any order (kept sorted by time, stably)
///     time = 1.0                  # s, >= 0
///     channel = "speech"          # what perceived it: "speech", "point", "reply", ...
///     value = "bring-glue"        # what it perceived: "bring-glue", "bracket1", "yes", ...
///     confidence = 0.8            # optional, default 1; in [0, 1]: the recogniser's confidence
///
/// The observations at the same time form one dialogue turn (say "bring that" while pointing at bracket1: a
/// "speech" and a "point" entry with one time); the turns come in the order of their times. The reader checks
/// neither channel nor value against a dialogue model: each observation keeps the place of its table, where such a
/// check reports an unknown channel or value.
///
/// The script's arguments: `idle` and `leave` take none; `move` a location; `take`, `give` and `receive` an
/// object; `place` an object and a location; `clean` and `glue` a slot; `attach` an object (the bracket) and a
/// slot (simulation.hpp says what each does). The number of arguments and every name are checked: an unknown
/// location, object or slot is reported at the argument.
///
/// The script's reactions. Each string of `when` is a fact as Simulation::assess() gives it, spelled as lib/wm
/// names it: `subject.property`, `subject.property(arg1,arg2)`, or `property(arg1,arg2)` for an empty subject
/// ("glue-bottle.human1", "slot1.pasted", "robot1.at(work1)", "dist(robot1,human1)"), optionally negated by a
/// leading `-` ("-robot1.moving"). An argument is a name or, one level deep, a fact spelled the same way without
/// negation whose own arguments are names ("human1.knows(glue-bottle.at(table))"). A name is a non-empty run of
/// characters other than `.`, `(`, `)`, `,` and white space; there is no white space anywhere. Every name, those of
/// an argument's fact too, must be an object, location, slot, human, the robot or a word of assess() (`at`,
/// `moving`, `present`, `near`, `dist`, `hand`, `cleaned`, `pasted`, `installed`, `knows`, `diverges`); a malformed
/// string or an unknown name is reported at the string. An entry starts at the first step at which its time has
/// come and every condition holds in the facts (a fact holds when its value is not 0; a fact that assess() does
/// not give is false, its negation true). The entries of one human keep their order: a later entry of that human
/// never starts before an earlier one has started, so an entry waiting for its conditions holds back that human's
/// later entries (which then start, in order, in the step it starts, when their time has come: an entry without
/// `when` still replaces what the human does). The humans do not wait for each other.
///
/// Perspective taking. A world with a `[beliefs]` table or at least one `[[belief]]` table gives each human a
/// belief about each object (where it lies, or who holds it, or that the human does not know): it starts as the
/// truth, a `[[belief]]` entry replaces it (the object lies at the location or the point, or `unknown = true`: the
/// human does not know where it is), and then what the human perceives applies (simulation.hpp: line of sight
/// among the obstacles within `view_range`, and what the robot tells or shows). A world with neither has
/// omniscient humans, as if the feature did not exist. A belief's point must be free as every other position,
/// and `unknown` can only be true.
///
/// Every position given by the file (locations, fixed objects, slots, the robot, the humans) must lie in the map
/// and outside every obstacle; a location named by an object or a slot must exist. A slot at a random location
/// takes its position when place_randomly() has run. Bad input throws core::InputError located at
/// the key or value at fault (`world.toml:12:5: error: ...`), at the table when a key is missing; an unknown key
/// or name is followed by the nearest known one (`unknown location 'tabel' (did you mean 'table'?)`). Strings,
/// and the strings of arrays, must not be empty.

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "saphari/core/diagnostic.hpp"

namespace saphari::world {

/// A point of the map, in metres; (0, 0) is the map's lower-left corner.
struct Point {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Point&, const Point&) = default;
};

/// Euclidean distance, in metres.
double distance(Point a, Point b);

/// An axis-aligned rectangle: (x, y) is its lower-left corner, width and height are positive.
struct Rectangle {
  double x = 0.0;
  double y = 0.0;
  double width = 0.0;
  double height = 0.0;
  /// True for points on the boundary too.
  bool contains(Point p) const;
  /// True only strictly inside (more than `margin` away from every side).
  bool contains_strictly(Point p, double margin = 0.0) const;
  /// The rectangle grown by `by` on every side.
  Rectangle inflated(double by) const;
  friend bool operator==(const Rectangle&, const Rectangle&) = default;
};

struct Obstacle {
  std::string name;  ///< may be empty
  Rectangle box;
};

struct Location {
  std::string name;
  /// Where the location is; meaningless for a random location until place_randomly() has run.
  Point position;
  /// Drawn by place_randomly() instead of given by the file.
  bool random = false;
  /// Where the location's table starts in the file (for diagnostics about it).
  core::SourceLocation source;
};

struct Object {
  std::string name;
  std::string colour;
  /// The location the object starts at, when the file names one (its position is then the location's, once
  /// place_randomly() has run when the location is random).
  std::optional<std::string> location;
  /// Where the object is; meaningless for a random object until place_randomly() has run.
  Point position;
  /// Drawn by place_randomly() instead of given by the file.
  bool random = false;
  /// Where the object's table starts in the file (for diagnostics about it).
  core::SourceLocation source;
};

/// A place where a bracket is fixed: cleaned, then glued, then the bracket attached (simulation.hpp).
struct Slot {
  std::string name;
  /// Where the slot is; a slot at a random location has its position once place_randomly() has run.
  Point position;
  /// The location the slot lies at, when the file names one.
  std::optional<std::string> location;
  /// Where the slot's table starts in the file (for diagnostics about it).
  core::SourceLocation source;
  /// How the slot starts: already cleaned, already glued (glued needs cleaned).
  bool cleaned = false;
  bool glued = false;
};

struct Robot {
  std::string name = "robot";
  double speed = 0.0;   ///< m/s
  double radius = 0.0;  ///< m
  Point start;
};

struct Human {
  std::string name;
  Point position;      ///< where the human starts
  double speed = 1.0;  ///< m/s, walking
};

struct World;

/// What a human does in the script: one of the script's own actions, or an action of the domain (issue 21),
/// named by ScriptEntry::domain_action.
enum class HumanAction { Idle, Move, Take, Give, Receive, Place, Leave, Clean, Glue, Attach, Domain };

/// The script's spelling of an action (`idle`, `move`, ...).
std::string_view to_string(HumanAction action);
/// The action spelled `text`, if any.
std::optional<HumanAction> parse_human_action(std::string_view text);

/// What a script argument names.
enum class ArgumentKind { Location, Object, Slot };

/// The arguments an action takes, in order: `move` a location; `take`, `give` and `receive` an object; `place` an
/// object and a location; `clean` and `glue` a slot; `attach` an object (the bracket) and a slot; `idle` and
/// `leave` none.
std::vector<ArgumentKind> argument_kinds(HumanAction action);

struct ScriptEntry {
  double time = 0.0;  ///< s from the start of the run
  std::string human;
  HumanAction action = HumanAction::Idle;
  std::vector<std::string> arguments;
  /// The conditions for the entry to start, as the file spells them (parse_condition() reads each); all must hold.
  std::vector<std::string> when;
  /// For HumanAction::Domain: the domain action's name (its arguments are `arguments`, all of them, the human's
  /// own name too).
  std::string domain_action;
  /// Where the entry's table starts in the file; its `action` key (for diagnostics).
  core::SourceLocation source;
  core::SourceLocation action_source;
};

/// One condition of a script entry's `when`: a fact of Simulation::assess() (same subject, property and
/// arguments) whose value is not 0, or is 0 or missing when negated.
struct Condition {
  bool negated = false;
  std::string subject;  ///< empty for facts such as `dist(robot1,human1)`
  std::string property;
  std::vector<std::string> arguments;
  friend bool operator==(const Condition&, const Condition&) = default;
};

/// Reads a condition spelled `[-][subject.]property[(arg1,arg2,...)]` (see the file's schema above); an argument
/// that is a fact (`glue-bottle.at(table)`) is kept as one string, spelled as written. Throws
/// std::invalid_argument for bad syntax, its message "malformed condition 'TEXT': REASON".
Condition parse_condition(std::string_view text);

/// The condition spelled as parse_condition() reads it.
std::string to_string(const Condition& condition);

/// What a domain adds to the names a world file may use (issue 21), given by lib/wm from the HDDL domain and
/// problem: the humans' script may do the domain's actions, and conditions may name its facts.
struct DomainNames {
  std::string domain;                ///< the domain's name, for messages
  std::vector<std::string> actions;  ///< the domain's action names
  std::vector<std::string> words;    ///< names a fact may have: the predicates and the problem's objects
  /// Checks a script entry's domain action: the reason it is wrong ("pour takes 4 arguments, not 3"), empty
  /// when right; `argument` receives the index of the argument at fault, if one is.
  std::function<std::string(const std::string& action, const std::vector<std::string>& arguments,
                            std::optional<std::size_t>& argument)>
      check_action;
};

/// The words of Simulation::assess() that are no names of things: `at`, `moving`, `present`, `near`, `dist`,
/// `hand`, `cleaned`, `pasted`, `installed`, `knows`, `diverges`.
std::vector<std::string> assessment_words();

/// The first name of `condition` (subject, property, then arguments, an argument's fact read the same way) that is
/// neither an object, location, slot or human of `world`, nor its robot, nor a word of assess() (`at`, `moving`,
/// `present`, `near`, `dist`, `hand`, `cleaned`, `pasted`, `installed`, `knows`, `diverges`), nor a word of
/// `domain` when given; nullopt when every name is known.
std::optional<std::string> unknown_name(const World& world, const Condition& condition,
                                        const DomainNames* domain = nullptr);

/// An interpreted dialogue observation (a speech intent, a gesture, a reply) with the recogniser's confidence.
/// Observations with the same time form one dialogue turn.
struct Observation {
  double time = 0.0;              ///< s from the start of the run, >= 0
  std::string channel;            ///< what perceived it: "speech", "point", "reply", ...
  std::string value;              ///< what it perceived: "bring-glue", "bracket1", "yes", ...
  double confidence = 1.0;        ///< in [0, 1]
  core::SourceLocation location;  ///< the [[observation]] table's header in the world file, for diagnostics
};

/// A human's belief about one object at the start of the run, where it differs from the truth (a `[[belief]]`
/// table); perception may replace it at once (simulation.hpp).
struct Belief {
  std::string human;
  std::string object;
  /// Where the human believes the object lies (nobody holding it); none: it does not know where the object is.
  std::optional<Point> position;
  /// The location the belief names (`location = NAME`), if any: a random location gives the position once
  /// place_randomly() has run.
  std::optional<std::string> location;
  /// Where the belief's table starts in the file (for diagnostics about it).
  core::SourceLocation source;
};

struct World {
  std::string file;  ///< as given to the reader, for diagnostics
  double width = 0.0;
  double height = 0.0;
  std::vector<Obstacle> obstacles;
  std::vector<Location> locations;
  std::vector<Object> objects;
  std::vector<Slot> slots;  ///< in file order
  Robot robot;
  std::vector<Human> humans;
  std::vector<ScriptEntry> script;        ///< sorted by time, stably
  std::vector<Observation> observations;  ///< sorted by time, stably
  /// The humans have beliefs (a `[beliefs]` or `[[belief]]` table); false: they know the truth.
  bool perspective_taking = false;
  /// How far a human sees, in metres; 0: at any distance (line of sight still applies).
  double view_range = 0.0;
  std::vector<Belief> beliefs;  ///< in file order, at most one per human and object

  const Location* find_location(std::string_view name) const;
  const Object* find_object(std::string_view name) const;
  const Human* find_human(std::string_view name) const;
  const Slot* find_slot(std::string_view name) const;
  /// The obstacles' boxes grown by the robot's radius: where the robot's centre may not be.
  std::vector<Rectangle> inflated_obstacles() const;
  /// True when p lies in the map (boundary included) and outside every obstacle (their boundaries are free).
  bool is_free(Point p) const;
};

/// Reads a world file. Throws core::InputError for a file that cannot be read and for bad input. With `domain`,
/// the humans' script may do the domain's actions and conditions may name its facts.
World read_world_file(const std::string& path, const DomainNames* domain = nullptr);

/// Reads a world from text; `file` names it in diagnostics. Throws core::InputError for bad input.
World read_world(std::string_view text, const std::string& file, const DomainNames* domain = nullptr);

}  // namespace saphari::world
