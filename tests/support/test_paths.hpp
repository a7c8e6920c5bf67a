#pragma once
// Paths that tests use: the repository's own inputs, and the shared benchmark data when it is present.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace saphari::test {

inline std::string source_path(const std::string& relative) { return std::string(SAPHARI_SOURCE_DIR) + "/" + relative; }

inline std::string binary_path(const std::string& relative) { return std::string(SAPHARI_BINARY_DIR) + "/" + relative; }

/// The path of a file under ../shared/benchmarks, or "" when the data is absent (tests then skip).
inline std::string benchmark_path(const std::string& relative) {
  std::string path = std::string(SAPHARI_SHARED_BENCHMARKS) + "/" + relative;
  return std::filesystem::exists(path) ? path : std::string();
}

}  // namespace saphari::test

/// Skips the current test when the shared benchmark data is not beside the repository.
#define SAPHARI_REQUIRE_BENCHMARKS()                                                            \
  do {                                                                                          \
    if (!std::filesystem::exists(SAPHARI_SHARED_BENCHMARKS)) {                                  \
      GTEST_SKIP() << "../shared/benchmarks is absent: this test needs the IPC benchmark data"; \
    }                                                                                           \
  } while (false)
