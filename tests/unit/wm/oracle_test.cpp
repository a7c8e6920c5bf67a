#include "saphari/wm/oracle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "saphari/world/geometry.hpp"
#include "test_paths.hpp"

namespace saphari::wm {
using behaviour::BehaviourKind;
namespace {

using world::Point;

// The two four-step plans of the multiple-plans experiment.
std::vector<std::vector<OracleStep>> two_carry_plans() {
  auto carry = [](const std::string& cube, const std::string& spot) {
    return std::vector<OracleStep>{{BehaviourKind::Go, "", spot},
                                   {BehaviourKind::Pick, cube, spot},
                                   {BehaviourKind::Go, "", "base"},
                                   {BehaviourKind::Place, cube, "base"}};
  };
  return {carry("red-cube", "spot-red"), carry("blue-cube", "spot-blue")};
}

OracleState start_state(const world::World& w) {
  OracleState state;
  state.robot = w.robot.start;
  for (const world::Object& o : w.objects) state.objects.emplace_back(o.name, o.position);
  state.plans = two_carry_plans();
  state.done = {std::vector<bool>(4, false), std::vector<bool>(4, false)};
  return state;
}

// Every interleaving of the two plans that keeps each plan's order, simulated step by step here without the
// oracle's search: the least total path of those whose steps are all possible.
double brute_force_optimum(const world::World& w) {
  double best = no_completion;
  const std::vector<std::vector<OracleStep>> plans = two_carry_plans();
  for (unsigned mask = 0; mask < 256; ++mask) {
    if (__builtin_popcount(mask) != 4) continue;  // bit i set: the i-th step taken is the blue plan's
    Point robot = w.robot.start;
    std::map<std::string, Point> lying;
    for (const world::Object& o : w.objects) lying[o.name] = o.position;
    std::vector<std::string> held;
    std::size_t next[2] = {0, 0};
    double length = 0;
    bool possible = true;
    for (int i = 0; i < 8 && possible; ++i) {
      int plan = (mask >> i) & 1;
      const OracleStep& step = plans[plan][next[plan]++];
      Point target = step.location.empty() ? robot : w.find_location(step.location)->position;
      switch (step.kind) {
        case BehaviourKind::Go: {
          std::optional<world::Path> path = world::shortest_path(w, robot, target);
          possible = path.has_value();
          if (possible) length += path->length;
          robot = target;
          break;
        }
        case BehaviourKind::Pick:
          possible = world::distance(lying[step.object], robot) < 1e-6 && world::distance(robot, target) < 1e-6;
          if (possible) held.push_back(step.object);
          break;
        default:
          possible =
              std::find(held.begin(), held.end(), step.object) != held.end() && world::distance(robot, target) < 1e-6;
          lying[step.object] = robot;
          break;
      }
    }
    if (possible) best = std::min(best, length);
  }
  return best;
}

TEST(CompletionOracle, FindsTheLeastTotalPathOfEveryOrderRespectingInterleaving) {
  world::World base = world::read_world_file(test::source_path("domains/pick-carry-place/world.toml"));
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    world::World w = base;
    world::place_randomly(w, seed);
    CompletionOracle oracle(w);
    double expected = brute_force_optimum(w);
    ASSERT_TRUE(std::isfinite(expected));
    EXPECT_NEAR(oracle.optimum(start_state(w)), expected, 1e-9) << "seed " << seed;
  }
}

TEST(CompletionOracle, TheBestFirstStepReachesTheOptimumAndAnImpossibleStepNone) {
  world::World w = world::read_world_file(test::source_path("domains/pick-carry-place/world.toml"));
  world::place_randomly(w, 3);
  CompletionOracle oracle(w);
  OracleState state = start_state(w);
  double optimum = oracle.optimum(state);
  double red_first = oracle.after(state, {0, 0});
  double blue_first = oracle.after(state, {1, 0});
  EXPECT_NEAR(std::min(red_first, blue_first), optimum, 1e-9);
  EXPECT_GE(std::max(red_first, blue_first), optimum);
  EXPECT_EQ(oracle.after(state, {0, 1}), no_completion) << "picking the red cube from the start is impossible";
}

TEST(CompletionOracle, WithACubeInHandFetchingTheOtherNeverDrivesFarther) {
  world::World base = world::read_world_file(test::source_path("domains/pick-carry-place/world.toml"));
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    world::World w = base;
    world::place_randomly(w, seed);
    CompletionOracle oracle(w);
    OracleState state = start_state(w);
    state.robot = w.find_location("spot-red")->position;
    state.held = {"red-cube"};
    std::erase_if(state.objects, [](const auto& o) { return o.first == "red-cube"; });  // in hand
    state.done[0][0] = state.done[0][1] = true;
    EXPECT_LE(oracle.after(state, {1, 0}), oracle.after(state, {0, 2}) + 1e-9) << "seed " << seed;
  }
}

TEST(CompletionOracle, CompletedPlansCostNothing) {
  world::World w = world::read_world_file(test::source_path("domains/pick-carry-place/world.toml"));
  world::place_randomly(w, 1);
  CompletionOracle oracle(w);
  OracleState state = start_state(w);
  state.done = {std::vector<bool>(4, true), std::vector<bool>(4, true)};
  EXPECT_EQ(oracle.optimum(state), 0);
}

}  // namespace
}  // namespace saphari::wm
