#pragma once
// Running a saphari executable as a user does, for the command-line tests: from the repository root (so that
// diagnostics name files as the tests give them), standard output and error captured, standard input an empty
// file of the test's own (/dev/null is not always the device it should be), in a scratch folder named after the
// process and the test, so that two test runs at once never share files.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace saphari::test {

struct ToolRun {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scratch_ = std::filesystem::temp_directory_path() /
               ("saphari-cli-" + std::to_string(::getpid()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(scratch_);
    std::filesystem::create_directories(scratch_);
    std::ofstream(scratch_ / "stdin").flush();
  }
  void TearDown() override { std::filesystem::remove_all(scratch_); }

  /// Runs `executable arguments` with `input` (default: the empty stdin) as standard input.
  ToolRun run(const std::string& executable, const std::string& arguments, const std::string& input = "") const {
    std::filesystem::path out = scratch_ / "stdout";
    std::filesystem::path err = scratch_ / "stderr";
    std::string in = input.empty() ? (scratch_ / "stdin").string() : input;
    std::string command = "cd '" + std::string(SAPHARI_SOURCE_DIR) + "' && '" + executable + "' " + arguments + " > '" +
                          out.string() + "' 2> '" + err.string() + "' < '" + in + "'";
    int raw = std::system(command.c_str());
    ToolRun result;
    result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    result.out = read_file(out);
    result.err = read_file(err);
    return result;
  }

  std::string scratch(const std::string& name) const { return (scratch_ / name).string(); }

  /// The scratch folder holds stdin, stdout and stderr besides what a test writes there.
  std::filesystem::path scratch_;
};

}  // namespace saphari::test
