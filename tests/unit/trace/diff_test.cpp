#include "saphari/trace/diff.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_test.hpp"
#include "saphari/core/diagnostic.hpp"
#include "test_paths.hpp"

namespace saphari::trace {
namespace {

namespace fs = std::filesystem;

// A frozen copy of the handover -> place run (traces/airbus/p2-handover-to-place.trace as it was): these tests
// edit it line by line, so it must not move with the golden trace.
const char* golden = "tests/data/trace/handover-to-place.trace";

std::string text_of(const DiffResult& result) {
  std::ostringstream out;
  write_diff(out, result);
  return out.str();
}

// The golden trace's lines, one string each.
std::vector<std::string> golden_lines() {
  std::ifstream in(test::source_path(golden));
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string replaced(std::string line, const std::string& from, const std::string& to) {
  std::size_t at = line.find(from);
  EXPECT_NE(at, std::string::npos) << from << " is not in " << line;
  if (at != std::string::npos) line.replace(at, from.size(), to);
  return line;
}

class TraceDiff : public test::CliTest {
 protected:
  // Writes `lines` to the scratch file `name` and returns its path.
  std::string write(const std::string& name, const std::vector<std::string>& lines) const {
    std::string path = scratch(name);
    std::ofstream out(path, std::ios::binary);
    for (const std::string& line : lines) out << line << '\n';
    return path;
  }

  // The golden trace with line `number` (from 1) passed through `change`.
  std::string changed(const std::string& name, std::size_t number, const std::string& from, const std::string& to) {
    std::vector<std::string> lines = golden_lines();
    lines.at(number - 1) = replaced(lines.at(number - 1), from, to);
    return write(name, lines);
  }

  DiffResult diff_with_golden(const std::string& path, const DiffOptions& options = {}) const {
    return diff_trace_files(test::source_path(golden), path, options);
  }

  // write_diff's text with the golden trace's path shortened to "a" and the other's to "b".
  std::string report(const std::string& path, const DiffOptions& options = {}) const {
    std::string text = text_of(diff_with_golden(path, options));
    for (const auto& [from, to] :
         {std::pair{test::source_path(golden), std::string("a")}, std::pair{path, std::string("b")}}) {
      for (std::size_t at; (at = text.find(from)) != std::string::npos;) text.replace(at, from.size(), to);
    }
    return text;
  }
};

TEST_F(TraceDiff, EveryGoldenTraceIsIdenticalToItself) {
  int traces = 0;
  for (const auto& entry : fs::recursive_directory_iterator(test::source_path("traces"))) {
    if (entry.path().extension() != ".trace") continue;
    DiffResult result = diff_trace_files(entry.path().string(), entry.path().string(), {});
    EXPECT_TRUE(result.identical()) << entry.path() << "\n" << text_of(result);
    EXPECT_EQ(text_of(result), "identical\n");
    EXPECT_GT(result.compared, 100u);
    ++traces;
  }
  EXPECT_GE(traces, 10);
}

TEST_F(TraceDiff, NamesTheEventAndTheKeyOfANumberChangedBeyondTheTolerance) {
  std::string b = changed("b.trace", 3, "\"x\":1,", "\"x\":1.5,");
  DiffResult result = diff_with_golden(b);
  EXPECT_FALSE(result.identical());
  EXPECT_EQ(result.differing, 1u);
  ASSERT_EQ(result.shown.size(), 1u);
  EXPECT_EQ(result.shown[0].line_a, 3u);
  EXPECT_EQ(result.shown[0].kind_a, "place");
  EXPECT_EQ(result.shown[0].keys, (std::vector<KeyDifference>{{"x", "1", "1.5"}}));
  EXPECT_EQ(report(b),
            "a:3 b:3: trial 0, t=0: place differs: x 1 vs 1.5\n"
            "1 event differs, first at a:3\n");
}

TEST_F(TraceDiff, NumbersWithinTheToleranceAreEqual) {
  EXPECT_TRUE(diff_with_golden(changed("b.trace", 3, "\"x\":1,", "\"x\":1.0000000001,")).identical());
  // Relative above 1: the robot's path, 15.605551 m, within 1e-9 of itself (1.5e-8 apart, absolutely more).
  EXPECT_TRUE(
      diff_with_golden(changed("near.trace", 1620, "\"path\":15.605551,", "\"path\":15.605551015,")).identical());
  std::string path = changed("path.trace", 1620, "\"path\":15.605551,", "\"path\":15.6055512,");
  EXPECT_FALSE(diff_with_golden(path).identical());
  EXPECT_TRUE(diff_with_golden(path, {.tolerance = 1e-7}).identical());
  EXPECT_EQ(report(path),
            "a:1620 b:1620: trial 0, t=46.37: end differs: path 15.605551 vs 15.6055512\n"
            "1 event differs, first at a:1620\n");
}

TEST_F(TraceDiff, IntegersAreComparedExactlyWhateverTheTolerance) {
  std::string b = changed("b.trace", 182, "\"node\":18,", "\"node\":19,");
  EXPECT_EQ(report(b, {.tolerance = 0.5}),
            "a:182 b:182: trial 0, t=0.03: dispatch differs: node 18 vs 19\n"
            "1 event differs, first at a:182\n");
}

TEST_F(TraceDiff, NamesAChangedStringWithBothValues) {
  std::string b = changed("b.trace", 182, "table)\"", "work1)\"");
  EXPECT_EQ(report(b),
            "a:182 b:182: trial 0, t=0.03: dispatch differs: behaviour \"take(robot1,'glue-bottle',table)\" vs "
            "\"take(robot1,'glue-bottle',work1)\"\n"
            "1 event differs, first at a:182\n");
}

TEST_F(TraceDiff, AnExtraEventAtTheEndIsReportedWithWhatFollows) {
  std::vector<std::string> lines = golden_lines();
  ASSERT_EQ(lines.size(), 1620u);
  std::string last_node = lines[lines.size() - 2];
  lines.insert(lines.end() - 1, last_node);  // a second copy of the last node event, before "end"
  std::string b = write("b.trace", lines);
  DiffResult result = diff_with_golden(b);
  ASSERT_TRUE(result.tail.has_value());
  EXPECT_FALSE(result.tail->in_a);
  EXPECT_EQ(result.tail->events, 1u);
  EXPECT_EQ(result.differing_events(), 2u);
  EXPECT_EQ(report(b),
            "a:1620 b:1620: trial 0, t=46.37: the events differ: end vs node at t=46.37\n"
            "a ends at line 1620; b goes on with 1 more event from line 1621: end at t=46.37\n"
            "2 events differ (1 only in b), first at a:1620\n");
}

TEST_F(TraceDiff, AMissingEventAtTheEndIsReportedFromTheLongerSide) {
  std::vector<std::string> lines = golden_lines();
  lines.erase(lines.end() - 4, lines.end() - 1);  // the last three node events, "end" kept
  std::string b = write("b.trace", lines);
  EXPECT_EQ(report(b),
            "a:1617 b:1617: trial 0, t=46.37: the events differ: node vs end at t=46.37\n"
            "b ends at line 1617; a goes on with 3 more events from line 1618: node at t=46.37, node at t=46.37, "
            "end at t=46.37\n"
            "4 events differ (3 only in a), first at a:1617\n");
}

TEST_F(TraceDiff, ShowsTheFirstDifferencesAndCountsThemAll) {
  std::vector<std::string> lines = golden_lines();
  for (std::size_t number : {182, 253, 488}) lines[number - 1] = replaced(lines[number - 1], "\"t\":", "\"t\":1");
  std::string b = write("b.trace", lines);
  DiffResult result = diff_with_golden(b, {.max_differences = 2});
  EXPECT_EQ(result.differing, 3u);
  EXPECT_EQ(report(b, {.max_differences = 2}),
            "a:182 b:182: trial 0, t=0.03: dispatch differs: t 0.03 vs 10.03\n"
            "a:253 b:253: trial 0, t=1.06: dispatch differs: t 1.06 vs 11.06\n"
            "3 events differ, first at a:182\n");
  EXPECT_EQ(diff_with_golden(b, {.max_differences = 0}).shown.size(), 3u);
}

TEST_F(TraceDiff, IgnoresTheToolVersion) {
  EXPECT_EQ(volatile_header_fields.size(), 1u);
  std::string b = changed("b.trace", 1, "\"tool_version\":\"0.1.0\"", "\"tool_version\":\"7.3.1-dirty\"");
  EXPECT_EQ(report(b), "identical\n");
}

TEST_F(TraceDiff, ReportsAnotherInputFileHashAsADifferentInput) {
  std::string b = changed("b.trace", 1, "\"sha256\":\"2cd76739", "\"sha256\":\"00000000");
  DiffResult result = diff_with_golden(b);
  ASSERT_EQ(result.shown.size(), 1u);
  EXPECT_EQ(result.shown[0].kind_a, "header");
  ASSERT_EQ(result.shown[0].keys.size(), 1u);
  EXPECT_EQ(result.shown[0].keys[0].key, "inputs[2].sha256");
  EXPECT_EQ(
      report(b),
      "a:1 b:1: header differs: inputs[2].sha256 "
      "\"2cd76739fe7f3e8f7b6908ccb616e0074fa7e8a3df29cf8754d23ccbd540f158\" vs "
      "\"00000000fe7f3e8f7b6908ccb616e0074fa7e8a3df29cf8754d23ccbd540f158\" (the world input "
      "problems/airbus/p2-handover-to-place.world.toml has other contents: the traces come from different inputs)\n"
      "1 event differs, first at a:1\n");
}

TEST_F(TraceDiff, ComparesTheEntriesOfNestedLists) {
  std::vector<std::string> lines = golden_lines();
  std::size_t number = 0;
  for (std::size_t i = 0; i < lines.size() && number == 0; ++i) {
    if (lines[i].starts_with("{\"event\":\"contention\"")) number = i + 1;
  }
  ASSERT_NE(number, 0u);
  lines[number - 1] = replaced(lines[number - 1], "\"stimulated\":true", "\"stimulated\":false");
  DiffResult result = diff_with_golden(write("b.trace", lines));
  ASSERT_EQ(result.shown.size(), 1u);
  EXPECT_EQ(result.shown[0].line_b, number);
  EXPECT_EQ(result.shown[0].keys, (std::vector<KeyDifference>{{"candidates[0].stimulated", "true", "false"}}));
}

TEST_F(TraceDiff, RefusesAMalformedSecondTraceAtItsLine) {
  std::string b = changed("b.trace", 253, "\"node\":25,", "\"node\":\"25\",");
  try {
    diff_with_golden(b);
    FAIL() << "a malformed trace was compared";
  } catch (const core::InputError& error) {
    EXPECT_EQ(
        core::format(error.diagnostic()),
        b + ":253:69: error: key \"node\" in the \"dispatch\" event must be a non-negative integer, not a string");
  }
}

}  // namespace
}  // namespace saphari::trace
