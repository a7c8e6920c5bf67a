#include "saphari/wm/oracle.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <unordered_map>

#include "saphari/world/geometry.hpp"

namespace saphari::wm {
using behaviour::BehaviourKind;

struct CompletionOracle::Impl {
  world::World world;
  double at_tolerance;
  mutable std::map<std::pair<std::pair<double, double>, std::pair<double, double>>, double> distances;

  double distance(world::Point a, world::Point b) const {
    if (world::distance(a, b) <= at_tolerance) return 0;
    auto key = std::make_pair(std::make_pair(a.x, a.y), std::make_pair(b.x, b.y));
    auto found = distances.find(key);
    if (found != distances.end()) return found->second;
    std::optional<world::Path> path = world::shortest_path(world, a, b);
    double length = path ? path->length : no_completion;
    distances.emplace(key, length);
    return length;
  }
};

namespace {

// The search's view: places are indices into `points`; an object is at a place or held (-1).
struct Search {
  const CompletionOracle::Impl& impl;
  std::vector<world::Point> points;
  std::vector<std::string> object_names;
  std::vector<std::vector<OracleStep>> plans;
  std::vector<std::vector<int>> step_target;  // the place a step names, -1 when none
  std::vector<std::vector<int>> step_object;  // the object a step names, -1 when none
  std::vector<std::size_t> offsets;           // first bit of each plan in the done mask
  std::unordered_map<std::string, double> memo;

  struct Node {
    std::uint64_t done = 0;
    int robot = 0;
    std::vector<int> objects;
  };

  int place_of(world::Point p) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (world::distance(points[i], p) <= impl.at_tolerance) return static_cast<int>(i);
    }
    points.push_back(p);
    return static_cast<int>(points.size() - 1);
  }

  int object_index(const std::string& name) {
    auto found = std::find(object_names.begin(), object_names.end(), name);
    if (found != object_names.end()) return static_cast<int>(found - object_names.begin());
    object_names.push_back(name);
    return static_cast<int>(object_names.size() - 1);
  }

  Search(const CompletionOracle::Impl& oracle, const OracleState& state, Node& start) : impl(oracle) {
    for (const world::Location& location : impl.world.locations) points.push_back(location.position);
    plans = state.plans;
    std::size_t bits = 0;
    for (const auto& plan : plans) {
      offsets.push_back(bits);
      bits += plan.size();
    }
    if (bits > 64) throw std::invalid_argument("the oracle handles at most 64 plan steps");
    start.robot = place_of(state.robot);
    for (const auto& [name, position] : state.objects) {
      int index = object_index(name);
      if (static_cast<int>(start.objects.size()) <= index) start.objects.resize(index + 1, -2);
      start.objects[index] = place_of(position);
    }
    for (const std::string& name : state.held) {
      int index = object_index(name);
      if (static_cast<int>(start.objects.size()) <= index) start.objects.resize(index + 1, -2);
      start.objects[index] = -1;
    }
    for (std::size_t p = 0; p < plans.size(); ++p) {
      step_target.emplace_back();
      step_object.emplace_back();
      for (std::size_t s = 0; s < plans[p].size(); ++s) {
        const OracleStep& step = plans[p][s];
        int target = -1;
        if (!step.location.empty()) {
          const world::Location* location = impl.world.find_location(step.location);
          if (location == nullptr) throw std::invalid_argument("the oracle does not know location " + step.location);
          target = place_of(location->position);
        }
        step_target[p].push_back(target);
        int object = step.object.empty() ? -1 : object_index(step.object);
        step_object[p].push_back(object);
        if (state.done[p][s]) start.done |= std::uint64_t{1} << (offsets[p] + s);
      }
    }
    start.objects.resize(object_names.size(), -2);  // -2: an object the state does not place (unknown)
  }

  // Takes step (p, s) from `node` when it is possible: returns its path length, or nullopt.
  std::optional<double> apply(Node& node, std::size_t p, std::size_t s) const {
    const OracleStep& step = plans[p][s];
    int target = step_target[p][s];
    int object = step_object[p][s];
    double cost = 0;
    switch (step.kind) {
      case BehaviourKind::Go:
        cost = impl.distance(points[node.robot], points[target]);
        if (cost == no_completion) return std::nullopt;
        node.robot = target;
        break;
      case BehaviourKind::Pick:
        if (node.objects[object] != node.robot) return std::nullopt;
        if (target >= 0 && target != node.robot) return std::nullopt;
        node.objects[object] = -1;
        break;
      case BehaviourKind::Place:
        if (node.objects[object] != -1) return std::nullopt;
        if (target >= 0 && target != node.robot) return std::nullopt;
        node.objects[object] = node.robot;
        break;
      default: return std::nullopt;
    }
    node.done |= std::uint64_t{1} << (offsets[p] + s);
    return cost;
  }

  std::string key(const Node& node) const {
    std::string k(reinterpret_cast<const char*>(&node.done), sizeof node.done);
    k.append(reinterpret_cast<const char*>(&node.robot), sizeof node.robot);
    k.append(reinterpret_cast<const char*>(node.objects.data()), node.objects.size() * sizeof(int));
    return k;
  }

  // The first step of plan p not yet done, if any.
  std::optional<std::size_t> next_step(const Node& node, std::size_t p) const {
    for (std::size_t s = 0; s < plans[p].size(); ++s) {
      if (!(node.done >> (offsets[p] + s) & 1)) return s;
    }
    return std::nullopt;
  }

  double best(const Node& node) {
    std::string k = key(node);
    if (auto found = memo.find(k); found != memo.end()) return found->second;
    double result = no_completion;
    bool finished = true;
    for (std::size_t p = 0; p < plans.size(); ++p) {
      std::optional<std::size_t> s = next_step(node, p);
      if (!s) continue;
      finished = false;
      Node next = node;
      std::optional<double> cost = apply(next, p, *s);
      if (!cost) continue;
      result = std::min(result, *cost + best(next));
    }
    if (finished) result = 0;
    memo.emplace(std::move(k), result);
    return result;
  }
};

}  // namespace

CompletionOracle::CompletionOracle(world::World world, double at_tolerance)
    : impl_(std::make_shared<Impl>(Impl{std::move(world), at_tolerance, {}})) {}

bool CompletionOracle::models(BehaviourKind kind) {
  return kind == BehaviourKind::Go || kind == BehaviourKind::Pick || kind == BehaviourKind::Place;
}

double CompletionOracle::optimum(const OracleState& state) const {
  Search::Node start;
  Search search(*impl_, state, start);
  return search.best(start);
}

double CompletionOracle::after(const OracleState& state, StepRef step) const {
  Search::Node start;
  Search search(*impl_, state, start);
  if (step.plan >= search.plans.size() || step.step >= search.plans[step.plan].size()) return no_completion;
  if (start.done >> (search.offsets[step.plan] + step.step) & 1) return no_completion;
  std::optional<double> cost = search.apply(start, step.plan, step.step);
  if (!cost) return no_completion;
  return *cost + search.best(start);
}

double CompletionOracle::distance(world::Point from, world::Point to) const { return impl_->distance(from, to); }

}  // namespace saphari::wm
