#include "saphari/core/rng.hpp"

#include <gtest/gtest.h>

namespace saphari::core {
namespace {

TEST(RandomStreams, SameSeedAndNameGiveTheSameNumbers) {
  auto a = RandomStreams(42).stream("world.placement");
  auto b = RandomStreams(42).stream("world.placement");
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a(), b());
}

TEST(RandomStreams, StreamsOfOneSeedAreIndependent) {
  RandomStreams streams(42);
  EXPECT_NE(streams.stream("world.placement")(), streams.stream("world.motion")());
  EXPECT_NE(RandomStreams(42).stream("x")(), RandomStreams(43).stream("x")());
}

TEST(RandomStreams, StreamSeedsAreStableAcrossBuilds) {
  // Golden value: a change here changes every seeded output file of the project.
  EXPECT_EQ(stable_hash("saphari"), 0x2d3ddcef010ae9e5ULL);  // FNV-1a, computed independently
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafULL);
}

}  // namespace
}  // namespace saphari::core
