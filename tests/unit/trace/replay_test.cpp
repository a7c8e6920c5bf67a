#include "saphari/trace/replay.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

#include "test_paths.hpp"

namespace saphari::trace {
namespace {

// A frozen copy of the handover -> place run (traces/airbus/p2-handover-to-place.trace as it was): these tests
// edit it line by line, so it must not move with the golden trace.
const std::string handover = test::source_path("tests/data/trace/handover-to-place.trace");

// The golden trace with `from` replaced by `to` on line `changed` and the lines `dropped` left out, written beside
// the test's binary.
std::string edited_copy(const std::string& name, std::size_t changed, const std::string& from, const std::string& to,
                        const std::vector<std::size_t>& dropped = {}) {
  const std::string path = test::binary_path("replay-" + name + "-" + std::to_string(::getpid()) + ".trace");
  std::ifstream in(handover);
  std::ofstream out(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) {
    ++n;
    if (std::find(dropped.begin(), dropped.end(), n) != dropped.end()) continue;
    if (n == changed) line.replace(line.find(from), from.size(), to);
    out << line << '\n';
  }
  return path;
}

TEST(Replay, EveryGoldenTraceFollowsItsOwnActions) {
  std::size_t traces = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(test::source_path("traces"))) {
    if (entry.path().extension() != ".trace") continue;
    const ReplayReport report = replay_file(entry.path().string());
    EXPECT_TRUE(report.consistent()) << entry.path() << ": " << core::format(report.errors.front());
    EXPECT_GT(report.checked, 0u) << entry.path();
    ++traces;
  }
  EXPECT_GE(traces, 10u);
}

TEST(Replay, ReportsARecordedHoldingTheActionsDoNotExplain) {
  // The robot's hand said empty after it took bracket 1: the take (line 982) says otherwise.
  const std::string path = edited_copy("flipped", 940, "\"value\":1", "\"value\":0");
  const ReplayReport report = replay_file(path);
  ASSERT_FALSE(report.consistent());
  EXPECT_EQ(core::format(report.errors.front()),
            path +
                ":940:1: error: the trace records hand.bracket1 = 0, but replaying its actions robot1 holds "
                "bracket1\n" +
                path + ":982:1: note: the last action that changed it");
  std::filesystem::remove(path);
}

TEST(Replay, ReportsAHoldingWhoseActionIsMissing) {
  // Without the take (its dispatch, line 939, and its completion, line 982), nothing explains the bracket in the
  // robot's hand.
  const std::string path = edited_copy("dropped", 0, "", "", {939, 982});
  const ReplayReport report = replay_file(path);
  ASSERT_FALSE(report.consistent());
  EXPECT_NE(core::format(report.errors.front()).find("error: the trace records "), std::string::npos);
  EXPECT_NE(core::format(report.errors.front()).find("but replaying its actions nobody holds bracket1"),
            std::string::npos)
      << core::format(report.errors.front());
  std::filesystem::remove(path);
}

TEST(Replay, ReportsASlotFlagTheHumansWorkContradicts) {
  // The human glued slot 1 (its glue entry, line 1082, ended by worked on line 1179), yet the trace says unglued.
  const std::string path = edited_copy("slot", 1180, "\"value\":1", "\"value\":0");
  const ReplayReport report = replay_file(path);
  ASSERT_EQ(report.errors.size(), 1u);
  EXPECT_EQ(core::format(report.errors.front()),
            path + ":1180:1: error: the trace records slot1.pasted = 0, but replaying its actions slot1 is pasted\n" +
                path + ":1179:1: note: the last action that changed it");
  std::filesystem::remove(path);
}

TEST(Replay, ReportsASlotFlagNoActionExplains) {
  // Without the human's glue (its script entry and its end), nothing pasted slot 1.
  const std::string path = edited_copy("unglued", 0, "", "", {1082, 1179});
  const ReplayReport report = replay_file(path);
  ASSERT_FALSE(report.consistent());
  EXPECT_NE(
      core::format(report.errors.front())
          .find(":1178:1: error: the trace records slot1.pasted = 1, but replaying its actions slot1 is not pasted"),
      std::string::npos)
      << core::format(report.errors.front());
  std::filesystem::remove(path);
}

TEST(Replay, ReportsARobotThatIsNotWhereItsFinishedMoveLeftIt) {
  // The move to work1 is done on line 1165, yet the trace says the robot never got to work1.
  const std::string path = edited_copy("place", 1157, "\"value\":1", "\"value\":0");
  const ReplayReport report = replay_file(path);
  ASSERT_FALSE(report.consistent());
  EXPECT_EQ(core::format(report.errors.front()),
            path + ":1157:1: error: the trace records robot1.at(work1) = 0, but replaying its actions robot1 is at " +
                "work1\n" + path + ":1165:1: note: the last action that changed it");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace saphari::trace
