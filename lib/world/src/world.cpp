#include "saphari/world/world.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace saphari::world {
namespace {

constexpr std::array<std::pair<HumanAction, std::string_view>, 10> action_names{{
    {HumanAction::Idle, "idle"},
    {HumanAction::Move, "move"},
    {HumanAction::Take, "take"},
    {HumanAction::Give, "give"},
    {HumanAction::Receive, "receive"},
    {HumanAction::Place, "place"},
    {HumanAction::Leave, "leave"},
    {HumanAction::Clean, "clean"},
    {HumanAction::Glue, "glue"},
    {HumanAction::Attach, "attach"},
}};

template <typename Named>
const Named* find_named(const std::vector<Named>& items, std::string_view name) {
  for (const Named& item : items) {
    if (item.name == name) return &item;
  }
  return nullptr;
}

// The words of Simulation::assess() that are not names of the world's things.
constexpr std::array<std::string_view, 11> fact_words{"at",      "moving", "present",   "near",  "dist",    "hand",
                                                      "cleaned", "pasted", "installed", "knows", "diverges"};

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

// Reads the condition syntax of world.hpp by hand: the grammar is four characters and names, no regex needed.
class ConditionScanner {
 public:
  // `negatable`: a leading '-' negates; else it is part of the first name (an argument's fact).
  explicit ConditionScanner(std::string_view text, bool negatable = true) : text_(text), negatable_(negatable) {}

  Condition read() {
    Condition condition;
    if (negatable_ && !at_end() && text_[pos_] == '-') {
      condition.negated = true;
      ++pos_;
    }
    if (at_end()) fail("no fact");
    std::string first = name();
    if (!at_end() && text_[pos_] == '.') {
      ++pos_;
      condition.subject = std::move(first);
      condition.property = name();
    } else {
      condition.property = std::move(first);
    }
    if (!at_end() && text_[pos_] == '(') condition.arguments = arguments(true);
    if (!at_end()) unexpected(text_[pos_]);
    return condition;
  }

 private:
  // The parenthesised arguments, the '(' just read. With `facts`, an argument may be a fact `[subject.]property`
  // with arguments that are names (one level deep: a fact about a fact, `knows(glue-bottle.at(table))`), kept as
  // the text it spans.
  std::vector<std::string> arguments(bool facts) {
    ++pos_;
    std::vector<std::string> result;
    while (true) {
      const std::size_t start = pos_;
      name();
      if (facts && !at_end() && text_[pos_] == '.') {
        ++pos_;
        name();
      }
      if (facts && !at_end() && text_[pos_] == '(') arguments(false);  // one level only
      result.emplace_back(text_.substr(start, pos_ - start));
      if (at_end()) fail("missing ')'");
      const char c = text_[pos_++];
      if (c == ')') break;
      if (c != ',') unexpected(c);
    }
    return result;
  }

  bool at_end() const { return pos_ == text_.size(); }
  static bool ends_name(char c) { return c == '.' || c == '(' || c == ')' || c == ',' || is_space(c); }

  std::string name() {
    const std::size_t start = pos_;
    while (!at_end() && !ends_name(text_[pos_])) ++pos_;
    if (pos_ == start) {
      if (at_end()) fail("a name is missing at the end");
      if (is_space(text_[pos_])) unexpected(text_[pos_]);
      fail(fmt::format("a name is missing before '{}'", text_[pos_]));
    }
    return std::string(text_.substr(start, pos_ - start));
  }
  [[noreturn]] void unexpected(char c) const {
    fail(is_space(c) ? std::string("unexpected white space") : fmt::format("unexpected '{}'", c));
  }
  [[noreturn]] void fail(const std::string& reason) const {
    throw std::invalid_argument(fmt::format("malformed condition '{}': {}", text_, reason));
  }

  std::string_view text_;
  bool negatable_ = true;
  std::size_t pos_ = 0;
};

}  // namespace

Condition parse_condition(std::string_view text) { return ConditionScanner(text).read(); }

std::string to_string(const Condition& condition) {
  std::string text = condition.negated ? "-" : "";
  if (!condition.subject.empty()) text += condition.subject + ".";
  text += condition.property;
  if (!condition.arguments.empty()) text += fmt::format("({})", fmt::join(condition.arguments, ","));
  return text;
}

std::vector<std::string> assessment_words() { return {fact_words.begin(), fact_words.end()}; }

std::optional<std::string> unknown_name(const World& world, const Condition& condition, const DomainNames* domain) {
  auto known = [&](const std::string& name) {
    return std::find(fact_words.begin(), fact_words.end(), name) != fact_words.end() || name == world.robot.name ||
           world.find_object(name) != nullptr || world.find_location(name) != nullptr ||
           world.find_slot(name) != nullptr || world.find_human(name) != nullptr ||
           (domain != nullptr && std::find(domain->words.begin(), domain->words.end(), name) != domain->words.end());
  };
  if (!condition.subject.empty() && !known(condition.subject)) return condition.subject;
  if (!known(condition.property)) return condition.property;
  for (const std::string& argument : condition.arguments) {
    if (argument.find_first_of(".(") == std::string::npos) {
      if (!known(argument)) return argument;
      continue;
    }
    // A fact as an argument has its names checked the same way; its '-' is a name's, not a negation. Read from
    // parse_condition() it is well formed; a Condition built by hand may hold anything, then the whole is unknown.
    Condition fact;
    try {
      fact = ConditionScanner(argument, false).read();
    } catch (const std::invalid_argument&) {
      return argument;
    }
    if (std::optional<std::string> name = unknown_name(world, fact, domain)) return name;
  }
  return std::nullopt;
}

double distance(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

bool Rectangle::contains(Point p) const { return p.x >= x && p.x <= x + width && p.y >= y && p.y <= y + height; }

bool Rectangle::contains_strictly(Point p, double margin) const {
  return p.x > x + margin && p.x < x + width - margin && p.y > y + margin && p.y < y + height - margin;
}

Rectangle Rectangle::inflated(double by) const { return {x - by, y - by, width + 2 * by, height + 2 * by}; }

std::string_view to_string(HumanAction action) {
  if (action == HumanAction::Domain) return "domain";
  for (const auto& [value, name] : action_names) {
    if (value == action) return name;
  }
  return "idle";
}

std::optional<HumanAction> parse_human_action(std::string_view text) {
  for (const auto& [value, name] : action_names) {
    if (name == text) return value;
  }
  return std::nullopt;
}

std::vector<ArgumentKind> argument_kinds(HumanAction action) {
  switch (action) {
    case HumanAction::Move: return {ArgumentKind::Location};
    case HumanAction::Take:
    case HumanAction::Give:
    case HumanAction::Receive: return {ArgumentKind::Object};
    case HumanAction::Place: return {ArgumentKind::Object, ArgumentKind::Location};
    case HumanAction::Clean:
    case HumanAction::Glue: return {ArgumentKind::Slot};
    case HumanAction::Attach: return {ArgumentKind::Object, ArgumentKind::Slot};
    case HumanAction::Idle:
    case HumanAction::Leave:
    case HumanAction::Domain: break;  // the domain says
  }
  return {};
}

const Location* World::find_location(std::string_view name) const { return find_named(locations, name); }
const Object* World::find_object(std::string_view name) const { return find_named(objects, name); }
const Human* World::find_human(std::string_view name) const { return find_named(humans, name); }
const Slot* World::find_slot(std::string_view name) const { return find_named(slots, name); }

std::vector<Rectangle> World::inflated_obstacles() const {
  std::vector<Rectangle> boxes;
  boxes.reserve(obstacles.size());
  for (const Obstacle& obstacle : obstacles) boxes.push_back(obstacle.box.inflated(robot.radius));
  return boxes;
}

bool World::is_free(Point p) const {
  if (p.x < 0 || p.y < 0 || p.x > width || p.y > height) return false;
  for (const Obstacle& obstacle : obstacles) {
    if (obstacle.box.contains_strictly(p)) return false;
  }
  return true;
}

}  // namespace saphari::world
