#include "saphari/hatp/progress.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "saphari/hatp/command.hpp"
#include "test_paths.hpp"

namespace saphari::hatp {
namespace {

TEST(ProgressText, SaysTheTimeTheNodesAndTheBestCostWhenThereIsOne) {
  EXPECT_EQ(progress_text({12.4, 1520000, 3041000, std::nullopt}),
            "hatp-plan: 12 s, 1520000 nodes expanded, 3041000 generated");
  EXPECT_EQ(progress_text({3, 512, 900, 23.6}), "hatp-plan: 3 s, 512 nodes expanded, 900 generated, best cost 23.6");
}

TEST(ProgressLine, RewritesItsLineInPlaceAndBlanksWhatALongerOneLeft) {
  std::ostringstream out;
  {
    ProgressLine line(out);
    line.update("abc");
    line.update("a");
    line.clear();
    line.clear();  // nothing drawn any more: nothing written
    line.update("xy");
  }  // destroyed: blanked
  EXPECT_EQ(out.str(), "\rabc\ra  \r \r\rxy\r  \r");
}

TEST(ProgressLine, WritesNothingWhenNothingWasDrawn) {
  std::ostringstream out;
  { ProgressLine line(out); }
  EXPECT_EQ(out.str(), "");
}

// run_command as hatp-plan runs it, with a report every turn (interval 0) so that no timing decides the test.
struct CommandRun {
  std::string err;
  std::string plan;
};

CommandRun run_planner(bool terminal, const std::string& output) {
  CommandOptions options;
  options.domain_path = test::source_path("domains/airbus/domain.hddl");
  options.problem_path = test::source_path("problems/airbus/p3.hddl");
  options.output_path = output;
  options.planner.progress_interval_seconds = 0;
  options.progress_on_terminal = terminal;
  std::ostringstream err;
  EXPECT_EQ(run_command(options, err), core::ExitCode::Success);
  std::ostringstream plan;
  plan << std::ifstream(output).rdbuf();
  return {err.str(), plan.str()};
}

TEST(ProgressLine, IsDrawnOnlyOnATerminalAndChangesNothingElse) {
  std::string output = (std::filesystem::temp_directory_path() / "saphari-progress-test.plan").string();
  CommandRun off = run_planner(false, output);
  CommandRun on = run_planner(true, output);
  std::filesystem::remove(output);
  EXPECT_EQ(off.err, "");  // not a terminal: the same bytes as before progress existed
  ASSERT_NE(on.err.find("\rhatp-plan: 0 s, "), std::string::npos) << on.err;
  EXPECT_EQ(on.err.back(), '\r') << "the line is blanked at the end";
  EXPECT_EQ(on.err.find('\n'), std::string::npos);
  EXPECT_EQ(on.plan, off.plan);
  EXPECT_FALSE(on.plan.empty());
}

}  // namespace
}  // namespace saphari::hatp
