#include "saphari/world/geometry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <limits>
#include <queue>
#include <string>

#include "saphari/core/rng.hpp"

namespace saphari::world {
namespace {

bool on_map(const World& world, Point p) {
  return p.x >= -geometry_tolerance && p.y >= -geometry_tolerance && p.x <= world.width + geometry_tolerance &&
         p.y <= world.height + geometry_tolerance;
}

// Liang-Barsky: the segment a + t (b - a), t in [0, 1], clipped to the closed box. The segment crosses the box's
// interior exactly when the clipped piece's midpoint is strictly inside: a chord of a convex set that is not on
// its boundary has its inner points in the interior.
bool crosses_interior(const Rectangle& box, Point a, Point b) {
  double t_enter = 0.0;
  double t_exit = 1.0;
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const std::array<double, 4> p{-dx, dx, -dy, dy};
  const std::array<double, 4> q{a.x - box.x, box.x + box.width - a.x, a.y - box.y, box.y + box.height - a.y};
  for (std::size_t i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;  // parallel to this side and outside it
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) {
      t_enter = std::max(t_enter, t);
    } else {
      t_exit = std::min(t_exit, t);
    }
    if (t_enter > t_exit) return false;
  }
  const double middle = (t_enter + t_exit) / 2;
  return box.contains_strictly({a.x + middle * dx, a.y + middle * dy}, geometry_tolerance);
}

// Uniform in [0, 1) from the top 53 bits: the same numbers on every standard library, unlike
// std::uniform_real_distribution.
double unit_interval(std::mt19937_64& generator) { return static_cast<double>(generator() >> 11) * 0x1.0p-53; }

}  // namespace

double path_length(const std::vector<Point>& waypoints) {
  double length = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) length += distance(waypoints[i - 1], waypoints[i]);
  return length;
}

bool is_reachable_point(const World& world, Point p) {
  if (!on_map(world, p)) return false;
  for (const Obstacle& obstacle : world.obstacles) {
    if (obstacle.box.inflated(world.robot.radius).contains_strictly(p, geometry_tolerance)) return false;
  }
  return true;
}

bool is_free_segment(const World& world, Point a, Point b) {
  for (const Obstacle& obstacle : world.obstacles) {
    if (crosses_interior(obstacle.box.inflated(world.robot.radius), a, b)) return false;
  }
  return true;
}

std::optional<Path> shortest_path(const World& world, Point from, Point to) {
  if (!is_reachable_point(world, from) || !is_reachable_point(world, to)) return std::nullopt;
  if (from == to) return Path{0.0, {from}};
  if (is_free_segment(world, from, to)) return Path{distance(from, to), {from, to}};

  // Nodes: 0 is from, 1 is to, then the grown boxes' corners where the robot's centre may be.
  std::vector<Point> nodes{from, to};
  for (const Rectangle& box : world.inflated_obstacles()) {
    for (Point corner : {Point{box.x, box.y}, Point{box.x + box.width, box.y},
                         Point{box.x + box.width, box.y + box.height}, Point{box.x, box.y + box.height}}) {
      if (is_reachable_point(world, corner)) nodes.push_back(corner);
    }
  }
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> best(nodes.size(), infinity);
  std::vector<std::size_t> previous(nodes.size(), nodes.size());
  std::vector<bool> done(nodes.size(), false);
  using Entry = std::pair<double, std::size_t>;  // ties broken by node index: deterministic waypoints
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  best[0] = 0.0;
  queue.push({0.0, 0});
  while (!queue.empty()) {
    auto [cost, u] = queue.top();
    queue.pop();
    if (done[u]) continue;
    done[u] = true;
    if (u == 1) break;
    for (std::size_t v = 0; v < nodes.size(); ++v) {
      if (done[v] || v == u) continue;
      const double candidate = cost + distance(nodes[u], nodes[v]);
      if (candidate >= best[v] || !is_free_segment(world, nodes[u], nodes[v])) continue;
      best[v] = candidate;
      previous[v] = u;
      queue.push({candidate, v});
    }
  }
  if (!done[1]) return std::nullopt;
  Path path;
  path.length = best[1];
  for (std::size_t v = 1; v != nodes.size(); v = previous[v]) {
    path.waypoints.push_back(nodes[v]);
    if (v == 0) break;
  }
  std::reverse(path.waypoints.begin(), path.waypoints.end());
  return path;
}

double placement_separation(const World& world) { return 2 * world.robot.radius; }

void place_randomly(World& world, std::uint64_t seed) {
  constexpr int max_draws = 100000;
  // What is drawn: a name, where the result goes, where to report a failure.
  struct Draw {
    const std::string* name;
    bool is_location;
    Point* position;
    const core::SourceLocation* source;
  };
  std::vector<Draw> draws;
  for (Location& location : world.locations) {
    if (location.random) draws.push_back({&location.name, true, &location.position, &location.source});
  }
  for (Object& object : world.objects) {
    if (object.random) draws.push_back({&object.name, false, &object.position, &object.source});
  }
  // By name, not by the file's order: reordering the file must not move anything.
  std::sort(draws.begin(), draws.end(), [](const Draw& a, const Draw& b) {
    return *a.name != *b.name ? *a.name < *b.name : a.is_location && !b.is_location;
  });

  const core::RandomStreams streams(seed);
  const double margin = world.robot.radius;
  const double separation = placement_separation(world);
  std::vector<Point> taken{world.robot.start};
  for (const Draw& draw : draws) {
    std::mt19937_64 generator = streams.stream("world.placement." + *draw.name);
    bool placed = false;
    for (int attempt = 0; attempt < max_draws && !placed && world.width > 2 * margin && world.height > 2 * margin;
         ++attempt) {
      const Point p{margin + unit_interval(generator) * (world.width - 2 * margin),
                    margin + unit_interval(generator) * (world.height - 2 * margin)};
      if (!is_reachable_point(world, p)) continue;
      if (std::any_of(taken.begin(), taken.end(), [&](Point other) { return distance(p, other) < separation; })) {
        continue;
      }
      *draw.position = p;
      taken.push_back(p);
      placed = true;
    }
    if (!placed) {
      throw core::InputError(*draw.source,
                             fmt::format("no free place for {} '{}' after {} random draws",
                                         draw.is_location ? "location" : "object", *draw.name, max_draws));
    }
  }
  for (Object& object : world.objects) {
    if (!object.location) continue;
    if (const Location* location = world.find_location(*object.location)) object.position = location->position;
  }
  for (Slot& slot : world.slots) {
    if (!slot.location) continue;
    if (const Location* location = world.find_location(*slot.location)) slot.position = location->position;
  }
  for (Belief& belief : world.beliefs) {
    if (!belief.location) continue;
    if (const Location* location = world.find_location(*belief.location)) belief.position = location->position;
  }
}

}  // namespace saphari::world
