// The reader's diagnostics on the malformed inputs of tests/bad-input/hddl, compared word for word.
//
// Each case NAME is `NAME.domain.hddl`, optionally `NAME.problem.hddl` (when absent the valid problem
// default_problem is read after the domain), and `NAME.expected`: the exact text the reader reports, as
// `core::format(diagnostic)` plus a newline, with the paths as given here (relative to the repository root).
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
#include "saphari/htn/hddl.hpp"
#include "test_names.hpp"
#include "test_paths.hpp"

namespace saphari::htn {
namespace {

namespace fs = std::filesystem;

constexpr const char* cases_folder = "tests/bad-input/hddl";
constexpr const char* default_problem = "problems/transport-mini/p01.hddl";

struct BadInputCase {
  std::string name;
  std::string domain;    // relative to the repository root
  std::string problem;   // relative to the repository root
  std::string expected;  // relative to the repository root
};

// Prints the case's name in GoogleTest's messages instead of its bytes.
void PrintTo(const BadInputCase& c, std::ostream* out) { *out << c.name; }

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string stem_of(const std::string& file, const std::string& suffix) {
  return file.substr(0, file.size() - suffix.size());
}

std::vector<std::string> case_files() { return test::files_in_source_folder(cases_folder); }

std::vector<BadInputCase> discover_cases() {
  std::vector<std::string> files = case_files();
  std::set<std::string> present(files.begin(), files.end());
  std::vector<BadInputCase> cases;
  for (const std::string& file : files) {
    if (!ends_with(file, ".expected")) continue;
    std::string name = stem_of(file, ".expected");
    std::string folder = std::string(cases_folder) + "/";
    std::string problem = present.contains(name + ".problem.hddl") ? folder + name + ".problem.hddl" : default_problem;
    cases.push_back({name, folder + name + ".domain.hddl", problem, folder + file});
  }
  return cases;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(fs::path(SAPHARI_SOURCE_DIR) / path, std::ios::binary);
  std::ostringstream contents;
  contents << in.rdbuf();
  return contents.str();
}

class BadInput : public ::testing::TestWithParam<BadInputCase> {
 protected:
  // The diagnostics name files as the test passes them, relative to the repository root, so the reader must
  // run there whatever directory the test binary was started from.
  void SetUp() override { fs::current_path(SAPHARI_SOURCE_DIR); }
};

TEST_P(BadInput, ReaderReportsTheExpectedDiagnostic) {
  const BadInputCase& c = GetParam();
  ASSERT_TRUE(fs::exists(c.domain)) << c.name << ": " << c.domain << " is missing";
  std::string expected = read_bytes(c.expected);
  std::string reported;
  try {
    Domain domain = read_domain_file(c.domain);
    read_problem_file(c.problem, domain);
  } catch (const core::InputError& error) {
    reported = core::format(error.diagnostic()) + "\n";
  }
  ASSERT_FALSE(reported.empty()) << c.name << ": the reader accepted " << c.domain << " and " << c.problem
                                 << ", expected\n"
                                 << expected;
  EXPECT_EQ(reported, expected) << c.name;
}

std::string test_name(const ::testing::TestParamInfo<BadInputCase>& info) {
  return test::case_identifier(info.param.name);
}

INSTANTIATE_TEST_SUITE_P(Hddl, BadInput, ::testing::ValuesIn(discover_cases()), test_name);

// A case whose .expected file is missing would silently not run: every input file must belong to a case.
TEST(BadInputFolder, EveryInputFileBelongsToACaseWithAnExpectedDiagnostic) {
  std::vector<std::string> files = case_files();
  std::set<std::string> present(files.begin(), files.end());
  for (const std::string& file : files) {
    for (const char* suffix : {".domain.hddl", ".problem.hddl"}) {
      if (ends_with(file, suffix)) {
        EXPECT_TRUE(present.contains(stem_of(file, suffix) + ".expected")) << file << " has no .expected file";
      }
    }
    bool known = ends_with(file, ".expected") || ends_with(file, ".domain.hddl") || ends_with(file, ".problem.hddl") ||
                 file == "README.md";
    EXPECT_TRUE(known) << file << " is neither NAME.domain.hddl, NAME.problem.hddl nor NAME.expected";
  }
  for (const BadInputCase& c : discover_cases()) {
    EXPECT_TRUE(present.contains(c.name + ".domain.hddl")) << c.name << ".expected has no " << c.name << ".domain.hddl";
  }
}

TEST(BadInputFolder, HoldsAtLeastTwentyCases) { EXPECT_GE(discover_cases().size(), 20u); }

}  // namespace
}  // namespace saphari::htn
