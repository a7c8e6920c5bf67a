#pragma once
// A test with a folder of its own for the files it writes: named after the process, the suite and the test, so
// that two test runs at once never share files; made empty before the test and removed after it.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace saphari::test {

class ScratchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    scratch_ = std::filesystem::temp_directory_path() /
               ("saphari-" + std::to_string(::getpid()) + "-" + test->test_suite_name() + "-" + test->name());
    std::filesystem::remove_all(scratch_);
    std::filesystem::create_directories(scratch_);
  }
  void TearDown() override { std::filesystem::remove_all(scratch_); }

  /// The path of `name` in the test's folder.
  std::string scratch(const std::string& name) const { return (scratch_ / name).string(); }

  std::filesystem::path scratch_;
};

}  // namespace saphari::test
