// The LTM loader's diagnostics on the hostile files of tests/bad-input/ltm, compared word for word.
//
// Each case is `NAME.pl` with `NAME.pl.expected`: the exact text the loader reports, as core::format(diagnostic)
// plus a newline, the file named as here (relative to the repository root). Most were found by fuzz/ltm_fuzz.cpp;
// before the fix each crashed or stopped the process, so a case that fails here may fail by not returning.
// Cases are found in the folder when the test starts, so adding one takes no code.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "saphari/core/diagnostic.hpp"
#include "saphari/ltm/memory.hpp"
#include "test_names.hpp"
#include "test_paths.hpp"

namespace saphari::ltm {
namespace {

namespace fs = std::filesystem;

constexpr const char* cases_folder = "tests/bad-input/ltm";

std::vector<std::string> case_files() { return test::files_in_source_folder(cases_folder); }

std::vector<std::string> case_names() {
  std::vector<std::string> names;
  for (const std::string& file : case_files()) {
    if (file.ends_with(".pl")) names.push_back(file.substr(0, file.size() - 3));
  }
  return names;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(fs::path(SAPHARI_SOURCE_DIR) / path, std::ios::binary);
  std::ostringstream contents;
  contents << in.rdbuf();
  return contents.str();
}

class LtmBadInput : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { fs::current_path(SAPHARI_SOURCE_DIR); }
};

TEST_P(LtmBadInput, LoaderReportsTheExpectedDiagnostic) {
  const std::string file = std::string(cases_folder) + "/" + GetParam() + ".pl";
  const std::string expected = read_bytes(file + ".expected");
  std::string reported;
  Memory memory;
  try {
    memory.load_file(file);
  } catch (const core::InputError& error) {
    reported = core::format(error.diagnostic()) + "\n";
  }
  ASSERT_FALSE(reported.empty()) << file << " loaded, expected\n" << expected;
  EXPECT_EQ(reported, expected) << file;
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) { return test::case_identifier(info.param); }

INSTANTIATE_TEST_SUITE_P(Ltm, LtmBadInput, ::testing::ValuesIn(case_names()), test_name);

TEST(LtmBadInputFolder, EveryFileBelongsToACaseWithAnExpectedDiagnostic) {
  std::vector<std::string> files = case_files();
  std::set<std::string> present(files.begin(), files.end());
  for (const std::string& file : files) {
    if (file.ends_with(".pl")) {
      EXPECT_TRUE(present.contains(file + ".expected")) << file << " has no .expected file";
    } else if (file.ends_with(".pl.expected")) {
      EXPECT_TRUE(present.contains(file.substr(0, file.size() - 9))) << file << " has no .pl file";
    } else {
      ADD_FAILURE() << file << " is neither NAME.pl nor NAME.pl.expected";
    }
  }
}

}  // namespace
}  // namespace saphari::ltm
