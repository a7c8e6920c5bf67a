// OMPL stays here: the header exposes only Points and Paths.
#include "saphari/world/motion.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <random>

#include "saphari/core/rng.hpp"

namespace saphari::world {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// OMPL's global generator hands every RNG object the next seed of one process-wide sequence and can be seeded
// only once, so it cannot make two plans in one process repeat. It is seeded (and the console silenced) before
// the first OMPL object exists; the planner's samples come from PlaneSampler, whose generator each plan owns.
void prepare_ompl(std::uint64_t seed) {
  static std::once_flag once;
  std::call_once(once, [seed] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const auto ompl_seed = static_cast<std::uint_fast32_t>(core::splitmix64(seed) & 0x7fffffffU);
    ompl::RNG::setSeed(ompl_seed == 0 ? 1 : ompl_seed);
  });
}

Point to_point(const ob::State* state) {
  const auto* vector = state->as<ob::RealVectorStateSpace::StateType>();
  return {vector->values[0], vector->values[1]};
}

double unit_interval(std::mt19937_64& generator) { return static_cast<double>(generator() >> 11) * 0x1.0p-53; }

// Uniform samples of the map from the plan's own generator (OMPL's samplers draw on the global sequence).
class PlaneSampler : public ob::StateSampler {
 public:
  PlaneSampler(const ob::StateSpace* space, std::shared_ptr<std::mt19937_64> generator, double width, double height)
      : ob::StateSampler(space), generator_(std::move(generator)), width_(width), height_(height) {}

  void sampleUniform(ob::State* state) override { set(state, width_ * draw(), height_ * draw()); }

  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    Point centre = to_point(near);
    set(state, centre.x + distance * (2 * draw() - 1), centre.y + distance * (2 * draw() - 1));
  }

  void sampleGaussian(ob::State* state, const ob::State* mean, double deviation) override {
    // Box-Muller, from the same generator.
    Point centre = to_point(mean);
    const double radius = deviation * std::sqrt(-2.0 * std::log(1.0 - draw()));
    const double angle = 2.0 * std::numbers::pi * draw();
    set(state, centre.x + radius * std::cos(angle), centre.y + radius * std::sin(angle));
  }

 private:
  double draw() { return unit_interval(*generator_); }
  void set(ob::State* state, double x, double y) const {
    auto* vector = state->as<ob::RealVectorStateSpace::StateType>();
    vector->values[0] = std::clamp(x, 0.0, width_);
    vector->values[1] = std::clamp(y, 0.0, height_);
  }

  std::shared_ptr<std::mt19937_64> generator_;
  double width_;
  double height_;
};

// Motions checked exactly against the grown boxes rather than at a sampling resolution.
class SegmentValidator : public ob::MotionValidator {
 public:
  SegmentValidator(const ob::SpaceInformationPtr& information, const World& world)
      : ob::MotionValidator(information), world_(world) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    if (!is_reachable_point(world_, to_point(s2)) || !is_free_segment(world_, to_point(s1), to_point(s2))) {
      ++invalid_;
      return false;
    }
    ++valid_;
    return true;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    // The last free point, to a hundredth of the motion.
    const Point a = to_point(s1);
    const Point b = to_point(s2);
    double t = 0.0;
    constexpr int steps = 100;
    for (int i = 1; i <= steps; ++i) {
      const double next = static_cast<double>(i) / steps;
      if (!is_free_segment(world_, a, {a.x + next * (b.x - a.x), a.y + next * (b.y - a.y)})) break;
      t = next;
    }
    if (last_valid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, t, last_valid.first);
    last_valid.second = t;
    return false;
  }

 private:
  const World& world_;
};

// Greedy shortcut: from each kept waypoint, the farthest later one in straight sight. Deterministic, unlike
// og::PathSimplifier, which draws on OMPL's global generator.
std::vector<Point> shortcut(const World& world, const std::vector<Point>& points) {
  std::vector<Point> kept{points.front()};
  std::size_t current = 0;
  while (current + 1 < points.size()) {
    std::size_t next = points.size() - 1;
    while (next > current + 1 && !is_free_segment(world, points[current], points[next])) --next;
    kept.push_back(points[next]);
    current = next;
  }
  return kept;
}

}  // namespace

MotionPlan plan_path(const World& world, Point from, Point to, std::uint64_t seed, unsigned max_iterations) {
  MotionPlan plan;
  if (!is_reachable_point(world, from) || !is_reachable_point(world, to)) {
    plan.status = MotionStatus::InvalidEnds;
    return plan;
  }
  if (is_free_segment(world, from, to)) {
    plan.status = MotionStatus::Found;
    plan.path.waypoints = from == to ? std::vector<Point>{from} : std::vector<Point>{from, to};
    plan.path.length = distance(from, to);
    return plan;
  }
  prepare_ompl(seed);

  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, 0.0);
  bounds.setHigh(0, world.width);
  bounds.setLow(1, 0.0);
  bounds.setHigh(1, world.height);
  space->setBounds(bounds);
  auto generator = std::make_shared<std::mt19937_64>(core::RandomStreams(seed).stream_seed("world.motion"));
  space->setStateSamplerAllocator([generator, &world](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<PlaneSampler>(s, generator, world.width, world.height);
  });

  auto information = std::make_shared<ob::SpaceInformation>(space);
  information->setStateValidityChecker(
      [&world](const ob::State* state) { return is_reachable_point(world, to_point(state)); });
  information->setMotionValidator(std::make_shared<SegmentValidator>(information, world));
  information->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start(space);
  start[0] = from.x;
  start[1] = from.y;
  ob::ScopedState<ob::RealVectorStateSpace> goal(space);
  goal[0] = to.x;
  goal[1] = to.y;
  auto problem = std::make_shared<ob::ProblemDefinition>(information);
  problem->setStartAndGoalStates(start, goal);

  auto planner = std::make_shared<og::RRTConnect>(information);
  planner->setProblemDefinition(problem);
  planner->setup();
  ob::IterationTerminationCondition iterations(max_iterations);
  const ob::PlannerStatus status = planner->solve(iterations);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    plan.status = MotionStatus::LimitReached;
    return plan;
  }
  auto* found = problem->getSolutionPath()->as<og::PathGeometric>();
  std::vector<Point> points;
  for (const ob::State* state : found->getStates()) points.push_back(to_point(state));
  // The planner's ends are the given ones; set them exactly so that the path starts and ends where asked.
  points.front() = from;
  points.back() = to;
  plan.status = MotionStatus::Found;
  plan.path.waypoints = shortcut(world, points);
  plan.path.length = path_length(plan.path.waypoints);
  return plan;
}

double advance(Path& path, double distance_to_move) {
  double moved = 0.0;
  while (path.waypoints.size() > 1 && moved < distance_to_move) {
    const Point here = path.waypoints[0];
    const Point next = path.waypoints[1];
    const double leg = distance(here, next);
    const double left = distance_to_move - moved;
    if (leg <= left) {
      moved += leg;
      path.waypoints.erase(path.waypoints.begin());
    } else {
      const double t = left / leg;
      path.waypoints[0] = {here.x + t * (next.x - here.x), here.y + t * (next.y - here.y)};
      moved = distance_to_move;
    }
  }
  path.length = path_length(path.waypoints);
  return moved;
}

}  // namespace saphari::world
