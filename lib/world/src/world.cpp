#include "saphari/world/world.hpp"

#include <array>
#include <cmath>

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

}  // namespace

double distance(Point a, Point b) { return std::hypot(a.x - b.x, a.y - b.y); }

bool Rectangle::contains(Point p) const { return p.x >= x && p.x <= x + width && p.y >= y && p.y <= y + height; }

bool Rectangle::contains_strictly(Point p, double margin) const {
  return p.x > x + margin && p.x < x + width - margin && p.y > y + margin && p.y < y + height - margin;
}

Rectangle Rectangle::inflated(double by) const { return {x - by, y - by, width + 2 * by, height + 2 * by}; }

std::string_view to_string(HumanAction action) {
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
    case HumanAction::Leave: break;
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
