#include "saphari/core/file_header.hpp"

#include <gtest/gtest.h>

namespace saphari::core {
namespace {

TEST(FileHeader, WritesFormatVersionToolAndSeed) {
  FileHeader header{"saphari-plan", 1, "hatp-plan", "0.1.0", 7};
  EXPECT_EQ(header_line(header), ";; saphari-plan 1 hatp-plan 0.1.0 seed=7");
  EXPECT_EQ(header_line(header, "#"), "# saphari-plan 1 hatp-plan 0.1.0 seed=7");
}

TEST(FileHeader, ReadsBackWhatItWrites) {
  FileHeader header =
      parse_header_line(";; saphari-plan 1 hatp-plan 0.1.0 seed=7", "saphari-plan", 1, {"p.plan", 1, 1});
  EXPECT_EQ(header.tool, "hatp-plan");
  EXPECT_EQ(header.seed, 7u);
}

TEST(FileHeader, ReadsTheHeaderOfAPrologFile) {
  FileHeader header = parse_header_line("% saphari-ltm 1 hatp-plan 0.1.0 seed=3", "saphari-ltm", 1, {"a.pl", 1, 1});
  EXPECT_EQ(header.tool, "hatp-plan");
  EXPECT_EQ(header.seed, 3u);
}

TEST(FileHeader, RefusesAnotherFormat) {
  try {
    parse_header_line(";; saphari-trace 1 wm-run 0.1.0 seed=0", "saphari-plan", 1, {"p.plan", 1, 1});
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(format(error.diagnostic()), "p.plan:1:1: error: this is a 'saphari-trace' file, expected 'saphari-plan'");
  }
}

TEST(FileHeader, RefusesANewerVersion) {
  try {
    parse_header_line(";; saphari-plan 9 hatp-plan 3.0.0 seed=0", "saphari-plan", 1, {"p.plan", 1, 1});
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(format(error.diagnostic()),
              std::string("p.plan:1:1: error: unsupported saphari-plan format version 9 (this saphari ") +
                  std::string(saphari_version()) + " reads versions 1 to 1)");
  }
}

TEST(FileHeader, RefusesALineThatIsNoHeader) {
  EXPECT_THROW(parse_header_line("(define (domain x))", "saphari-plan", 1, {"p.plan", 1, 1}), InputError);
  EXPECT_THROW(parse_header_line(";; saphari-plan one hatp-plan 0.1.0 seed=0", "saphari-plan", 1, {"p.plan", 1, 1}),
               InputError);
}

TEST(FileHeader, ShowsTheHeaderExpectedOpenedByTheFormatsOwnMarker) {
  try {
    parse_header_line("hello world", "saphari-policy", 1, {"a.policy", 1, 1}, "#");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(format(error.diagnostic()),
              "a.policy:1:1: error: expected a 'saphari-policy' header line (# saphari-policy VERSION TOOL "
              "TOOL-VERSION seed=N)");
  }
}

}  // namespace
}  // namespace saphari::core
