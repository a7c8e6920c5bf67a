// The world file reader: toml++ parses, this file checks the schema of world.hpp and the geometry of the places.
#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "saphari/core/edit_distance.hpp"
#include "saphari/core/toml_table.hpp"
#include "saphari/world/world.hpp"

namespace saphari::world {
namespace {

using core::TomlTable;

// The names of `things`, for a "did you mean" among them.
template <typename Named>
std::vector<std::string_view> names_of(const std::vector<Named>& things) {
  std::vector<std::string_view> names;
  for (const Named& thing : things) names.push_back(thing.name);
  return names;
}

class WorldReader {
 public:
  WorldReader(const core::TomlDocument& document, const DomainNames* domain)
      : top_(document.root({"the world file",
                            {"map", "obstacle", "location", "object", "slot", "robot", "human", "beliefs", "belief",
                             "script", "observation"}})),
        file_(document.file()),
        domain_(domain) {}

  World read() {
    world_.file = file_;
    read_map();
    for (const TomlTable& table : top_.tables("obstacle", {"[[obstacle]]", {"name", "x", "y", "width", "height"}})) {
      read_obstacle(table);
    }
    for (const TomlTable& table : top_.tables("location", {"[[location]]", {"name", "x", "y", "random"}})) {
      read_location(table);
    }
    for (const TomlTable& table :
         top_.tables("object", {"[[object]]", {"name", "colour", "location", "x", "y", "random"}})) {
      read_object(table);
    }
    read_robot();
    for (const TomlTable& table : top_.tables("human", {"[[human]]", {"name", "x", "y", "speed"}})) read_human(table);
    // After the robot and the humans: a slot's name must differ from theirs too.
    for (const TomlTable& table :
         top_.tables("slot", {"[[slot]]", {"name", "location", "x", "y", "cleaned", "glued"}})) {
      read_slot(table);
    }
    read_beliefs();
    for (const TomlTable& table :
         top_.tables("belief", {"[[belief]]", {"human", "object", "location", "x", "y", "unknown"}})) {
      read_belief(table);
    }
    for (const TomlTable& table :
         top_.tables("script", {"[[script]]", {"time", "human", "action", "arguments", "when"}})) {
      read_script(table);
    }
    for (const TomlTable& table :
         top_.tables("observation", {"[[observation]]", {"time", "channel", "value", "confidence"}})) {
      read_observation(table);
    }
    std::stable_sort(world_.script.begin(), world_.script.end(),
                     [](const ScriptEntry& a, const ScriptEntry& b) { return a.time < b.time; });
    std::stable_sort(world_.observations.begin(), world_.observations.end(),
                     [](const Observation& a, const Observation& b) { return a.time < b.time; });
    return std::move(world_);
  }

 private:
  void read_map() {
    const TomlTable map = top_.table("map", {"[map]", {"width", "height"}});
    world_.width = map.number("width");
    if (world_.width <= 0) map.fail("width", "the map's width must be positive");
    world_.height = map.number("height");
    if (world_.height <= 0) map.fail("height", "the map's height must be positive");
  }

  std::string obstacle_name(std::size_t index) const {
    const Obstacle& obstacle = world_.obstacles[index];
    return obstacle.name.empty() ? fmt::format("obstacle {}", index + 1) : fmt::format("obstacle '{}'", obstacle.name);
  }

  // A place given by the file must be on the map and outside every obstacle.
  void check_place(const TomlTable& table, std::string_view key, std::string_view what, Point p) const {
    if (p.x < 0 || p.y < 0 || p.x > world_.width || p.y > world_.height) {
      table.fail(
          key, fmt::format("{} at ({}, {}) lies outside the {} x {} map", what, p.x, p.y, world_.width, world_.height));
    }
    for (std::size_t i = 0; i < world_.obstacles.size(); ++i) {
      if (world_.obstacles[i].box.contains_strictly(p)) {
        table.fail(key, fmt::format("{} at ({}, {}) lies inside {}", what, p.x, p.y, obstacle_name(i)));
      }
    }
  }

  Point point(const TomlTable& table) const { return {table.number("x"), table.number("y")}; }

  template <typename Named>
  void check_unique(const std::vector<Named>& existing, const TomlTable& table, std::string_view kind,
                    const std::string& name) {
    for (const Named& other : existing) {
      if (other.name == name) table.fail("name", fmt::format("duplicate {} '{}'", kind, name));
    }
  }

  void read_obstacle(const TomlTable& table) {
    Obstacle obstacle;
    obstacle.name = table.optional_string("name").value_or("");
    obstacle.box = {table.number("x"), table.number("y"), table.number("width"), table.number("height")};
    if (obstacle.box.width <= 0) table.fail("width", "an obstacle's width must be positive");
    if (obstacle.box.height <= 0) table.fail("height", "an obstacle's height must be positive");
    world_.obstacles.push_back(std::move(obstacle));
  }

  void read_location(const TomlTable& table) {
    Location location;
    location.source = table.where();
    location.name = table.string("name");
    check_unique(world_.locations, table, "location", location.name);
    location.random = table.optional_boolean("random").value_or(false);
    const bool coordinates = table.has("x") || table.has("y");
    if (location.random == coordinates) {
      throw core::InputError(table.where(), fmt::format("location '{}' needs exactly one of 'x' and 'y', or 'random = "
                                                        "true'",
                                                        location.name));
    }
    if (!location.random) {
      location.position = point(table);
      check_place(table, "x", fmt::format("location '{}'", location.name), location.position);
    }
    world_.locations.push_back(std::move(location));
  }

  // Where a thing given by `location = NAME` or by `x`/`y` is: the location's position (a location that must
  // exist), or the point (which must be free).
  Point placed(const TomlTable& table, const std::optional<std::string>& location_name, const std::string& what) {
    if (location_name) {
      const Location* location = world_.find_location(*location_name);
      if (location == nullptr) {
        table.fail("location", fmt::format("unknown location '{}'{}", *location_name,
                                           core::did_you_mean(*location_name, names_of(world_.locations))));
      }
      return location->position;
    }
    Point position = point(table);
    check_place(table, "x", what, position);
    return position;
  }

  void read_object(const TomlTable& table) {
    Object object;
    object.source = table.where();
    object.name = table.string("name");
    check_unique(world_.objects, table, "object", object.name);
    object.colour = table.string("colour");
    object.random = table.optional_boolean("random").value_or(false);
    object.location = table.optional_string("location");
    bool coordinates = table.has("x") || table.has("y");
    int ways = (object.random ? 1 : 0) + (object.location ? 1 : 0) + (coordinates ? 1 : 0);
    if (ways != 1) {
      throw core::InputError(
          table.where(),
          fmt::format("object '{}' needs exactly one of 'location', 'x' and 'y', or 'random = true'", object.name));
    }
    if (object.location || coordinates) {
      object.position = placed(table, object.location, fmt::format("object '{}'", object.name));
    }
    world_.objects.push_back(std::move(object));
  }

  void read_slot(const TomlTable& table) {
    Slot slot;
    slot.source = table.where();
    slot.name = table.string("name");
    check_unique(world_.slots, table, "slot", slot.name);
    if (world_.find_location(slot.name) != nullptr) {
      table.fail("name", fmt::format("slot '{}' has the name of a location", slot.name));
    }
    if (world_.find_object(slot.name) != nullptr) {
      table.fail("name", fmt::format("slot '{}' has the name of an object", slot.name));
    }
    if (slot.name == world_.robot.name) table.fail("name", fmt::format("slot '{}' has the robot's name", slot.name));
    if (world_.find_human(slot.name) != nullptr) {
      table.fail("name", fmt::format("slot '{}' has the name of a human", slot.name));
    }
    slot.location = table.optional_string("location");
    const bool coordinates = table.has("x") || table.has("y");
    if (slot.location.has_value() == coordinates) {
      throw core::InputError(table.where(), fmt::format("slot '{}' needs either 'location' or 'x' and 'y'", slot.name));
    }
    slot.position = placed(table, slot.location, fmt::format("slot '{}'", slot.name));
    slot.cleaned = table.optional_boolean("cleaned").value_or(false);
    slot.glued = table.optional_boolean("glued").value_or(false);
    if (slot.glued && !slot.cleaned) table.fail("glued", fmt::format("slot '{}' is glued but not cleaned", slot.name));
    world_.slots.push_back(std::move(slot));
  }

  void read_robot() {
    const TomlTable table = top_.table("robot", {"[robot]", {"name", "speed", "radius", "x", "y"}});
    Robot& robot = world_.robot;
    robot.name = table.optional_string("name").value_or("robot");
    robot.speed = table.number("speed");
    if (robot.speed <= 0) table.fail("speed", "the robot's speed must be positive");
    robot.radius = table.number("radius");
    if (robot.radius < 0) table.fail("radius", "the robot's radius must not be negative");
    robot.start = point(table);
    check_place(table, "x", fmt::format("robot '{}'", robot.name), robot.start);
    // The robot is a disc: its start must leave room for it, or it could never move.
    for (std::size_t i = 0; i < world_.obstacles.size(); ++i) {
      if (world_.obstacles[i].box.inflated(robot.radius).contains_strictly(robot.start)) {
        table.fail("x", fmt::format("robot '{}' at ({}, {}) overlaps {} (radius {})", robot.name, robot.start.x,
                                    robot.start.y, obstacle_name(i), robot.radius));
      }
    }
  }

  void read_human(const TomlTable& table) {
    Human human;
    human.name = table.string("name");
    check_unique(world_.humans, table, "human", human.name);
    if (human.name == world_.robot.name) table.fail("name", fmt::format("human '{}' has the robot's name", human.name));
    human.position = point(table);
    check_place(table, "x", fmt::format("human '{}'", human.name), human.position);
    human.speed = table.optional_number("speed").value_or(1.0);
    if (human.speed <= 0) table.fail("speed", "a human's speed must be positive");
    world_.humans.push_back(std::move(human));
  }

  void read_beliefs() {
    const std::optional<TomlTable> beliefs = top_.optional_table("beliefs", {"[beliefs]", {"view_range"}});
    if (!beliefs) return;
    const TomlTable& table = *beliefs;
    world_.perspective_taking = true;
    world_.view_range = table.optional_number("view_range").value_or(0.0);
    if (world_.view_range < 0) table.fail("view_range", "the view range must not be negative");
  }

  // The human a table names by `human`, or the only human when it names none.
  std::string human_of(const TomlTable& table, std::string_view context) const {
    if (std::optional<std::string> human = table.optional_string("human")) {
      if (world_.find_human(*human) == nullptr) {
        table.fail("human",
                   fmt::format("unknown human '{}'{}", *human, core::did_you_mean(*human, names_of(world_.humans))));
      }
      return *human;
    }
    if (world_.humans.size() == 1) return world_.humans.front().name;
    throw core::InputError(table.where(), fmt::format("missing key 'human' in {}: the world has {} humans", context,
                                                      world_.humans.size()));
  }

  void read_belief(const TomlTable& table) {
    world_.perspective_taking = true;
    Belief belief;
    belief.source = table.where();
    belief.human = human_of(table, "[[belief]]");
    belief.object = table.string("object");
    if (world_.find_object(belief.object) == nullptr) {
      table.fail("object", fmt::format("unknown object '{}'{}", belief.object,
                                       core::did_you_mean(belief.object, names_of(world_.objects))));
    }
    for (const Belief& other : world_.beliefs) {
      if (other.human == belief.human && other.object == belief.object) {
        core::Diagnostic diagnostic{
            table.at("object"),
            fmt::format("a second belief of human '{}' about object '{}'", belief.human, belief.object),
            {}};
        diagnostic.notes.push_back({other.source, "the first is here"});
        throw core::InputError(std::move(diagnostic));
      }
    }
    const std::string what = fmt::format("the belief of human '{}' about object '{}'", belief.human, belief.object);
    const std::optional<bool> unknown = table.optional_boolean("unknown");
    if (unknown == false) table.fail("unknown", fmt::format("{} may only say 'unknown = true'", what));
    belief.location = table.optional_string("location");
    const bool coordinates = table.has("x") || table.has("y");
    const int ways = (unknown ? 1 : 0) + (belief.location ? 1 : 0) + (coordinates ? 1 : 0);
    if (ways != 1) {
      throw core::InputError(table.where(),
                             fmt::format("{} needs exactly one of 'location', 'x' and 'y', or 'unknown = true'", what));
    }
    if (!unknown) belief.position = placed(table, belief.location, what);
    world_.beliefs.push_back(std::move(belief));
  }

  void read_script(const TomlTable& table) {
    ScriptEntry entry;
    entry.source = table.where();
    entry.time = table.number("time");
    if (entry.time < 0) table.fail("time", "a script entry's time must not be negative");
    entry.human = human_of(table, "[[script]]");
    std::string action = table.string("action");
    entry.action_source = table.at("action");
    std::vector<core::SourceLocation> places;
    for (core::TomlString& argument : table.optional_strings("arguments")) {
      entry.arguments.push_back(std::move(argument.text));
      places.push_back(argument.where);
    }
    std::optional<HumanAction> parsed = parse_human_action(action);
    // The script's own action when it has the script's arguments; else an action of the domain, with all its
    // arguments (a domain's take(?a ?o ?l) takes three where the script's take takes one).
    const bool own =
        parsed && *parsed != HumanAction::Domain &&
        (domain_ == nullptr || !is_domain_action(action) || argument_kinds(*parsed).size() == entry.arguments.size());
    if (own) {
      entry.action = *parsed;
      check_arguments(table, entry, places);
    } else if (domain_ != nullptr && is_domain_action(action)) {
      entry.action = HumanAction::Domain;
      entry.domain_action = action;
      check_domain_action(table, entry, places);
    } else {
      std::string known = "idle, move, take, give, receive, place, leave, clean, glue or attach";
      if (domain_ != nullptr) known += fmt::format(", or an action of domain {}", domain_->domain);
      std::vector<std::string> candidates{"idle",  "move",  "take",  "give", "receive",
                                          "place", "leave", "clean", "glue", "attach"};
      if (domain_ != nullptr) candidates.insert(candidates.end(), domain_->actions.begin(), domain_->actions.end());
      table.fail("action",
                 fmt::format("unknown action '{}' ({}){}", action, known, core::did_you_mean(action, candidates)));
    }
    const std::vector<core::TomlString> conditions = table.optional_strings("when");
    for (const core::TomlString& condition : conditions) check_condition(condition.text, condition.where);
    for (const core::TomlString& condition : conditions) entry.when.push_back(condition.text);
    world_.script.push_back(std::move(entry));
  }

  bool is_domain_action(const std::string& name) const {
    return domain_ != nullptr &&
           std::find(domain_->actions.begin(), domain_->actions.end(), name) != domain_->actions.end();
  }

  void check_domain_action(const TomlTable& table, const ScriptEntry& entry,
                           const std::vector<core::SourceLocation>& places) const {
    if (!domain_->check_action) return;
    std::optional<std::size_t> argument;
    const std::string why = domain_->check_action(entry.domain_action, entry.arguments, argument);
    if (why.empty()) return;
    if (argument && *argument < places.size()) throw core::InputError(places[*argument], why);
    if (table.has("arguments")) table.fail("arguments", why);
    throw core::InputError(table.where(), why);
  }

  void check_condition(const std::string& text, const core::SourceLocation& place) const {
    Condition condition;
    try {
      condition = parse_condition(text);
    } catch (const std::invalid_argument& error) {
      throw core::InputError(place, error.what());
    }
    if (std::optional<std::string> name = unknown_name(world_, condition, domain_)) {
      throw core::InputError(place, fmt::format("unknown name '{}' in condition '{}'", *name, text));
    }
  }

  void check_arguments(const TomlTable& table, const ScriptEntry& entry,
                       const std::vector<core::SourceLocation>& places) const {
    const std::vector<ArgumentKind> kinds = argument_kinds(entry.action);
    if (entry.arguments.size() != kinds.size()) {
      std::string wanted = "no arguments";
      if (!kinds.empty()) {
        std::string what;
        for (std::size_t i = 0; i < kinds.size(); ++i) {
          if (i > 0) what += " and ";
          what += kinds[i] == ArgumentKind::Location ? "a location"
                  : kinds[i] == ArgumentKind::Object ? "an object"
                                                     : "a slot";
        }
        wanted = fmt::format("{} argument{} ({})", kinds.size(), kinds.size() == 1 ? "" : "s", what);
      }
      const std::string message =
          fmt::format("'{}' takes {}, not {}", to_string(entry.action), wanted, entry.arguments.size());
      if (table.has("arguments")) table.fail("arguments", message);
      throw core::InputError(table.where(), message);
    }
    for (std::size_t i = 0; i < kinds.size(); ++i) {
      const std::string& name = entry.arguments[i];
      if (kinds[i] == ArgumentKind::Location && world_.find_location(name) == nullptr) {
        throw core::InputError(places[i], fmt::format("unknown location '{}'{}", name,
                                                      core::did_you_mean(name, names_of(world_.locations))));
      }
      if (kinds[i] == ArgumentKind::Object && world_.find_object(name) == nullptr) {
        throw core::InputError(
            places[i], fmt::format("unknown object '{}'{}", name, core::did_you_mean(name, names_of(world_.objects))));
      }
      if (kinds[i] == ArgumentKind::Slot && world_.find_slot(name) == nullptr) {
        throw core::InputError(
            places[i], fmt::format("unknown slot '{}'{}", name, core::did_you_mean(name, names_of(world_.slots))));
      }
    }
  }

  void read_observation(const TomlTable& table) {
    Observation observation;
    observation.location = table.where();
    observation.time = table.number("time");
    if (observation.time < 0) table.fail("time", "an observation's time must not be negative");
    observation.channel = table.string("channel");
    observation.value = table.string("value");
    observation.confidence = table.optional_number("confidence").value_or(1.0);
    if (observation.confidence < 0 || observation.confidence > 1) {
      table.fail("confidence", "an observation's confidence must lie in [0, 1]");
    }
    world_.observations.push_back(std::move(observation));
  }

  const TomlTable top_;
  const std::string& file_;
  const DomainNames* domain_;
  World world_;
};

}  // namespace

World read_world(std::string_view text, const std::string& file, const DomainNames* domain) {
  const core::TomlDocument document(text, file);
  return WorldReader(document, domain).read();
}

World read_world_file(const std::string& path, const DomainNames* domain) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(core::SourceLocation{path, 0, 0}, "cannot open the world file");
  std::ostringstream text;
  text << in.rdbuf();
  return read_world(text.str(), path, domain);
}

}  // namespace saphari::world
