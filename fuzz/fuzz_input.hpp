#pragma once
/// What every fuzz target shares: the bytes libFuzzer hands it as text, and the rule for outcomes.
///
/// A reader given any bytes must return or throw core::InputError (the located diagnostic); any other
/// exception escapes LLVMFuzzerTestOneInput and libFuzzer reports it as a crash (it aborts on an uncaught
/// exception), as it does for sanitizer findings, timeouts and memory beyond -rss_limit_mb.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "saphari/core/diagnostic.hpp"

namespace saphari::fuzz {

inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A diagnostic must be located in the file it was given: a missing file name means a reader threw with a
/// default SourceLocation, which the user could not act on.
inline void check_located(const core::InputError& error, std::string_view file) {
  if (error.diagnostic().location.file != file) {
    std::fprintf(stderr, "unlocated diagnostic: %s\n", core::format(error.diagnostic()).c_str());
    std::abort();
  }
}

/// Two readings of one input that the interface says agree did not: a crash for libFuzzer to keep.
[[noreturn]] inline void disagree(const std::string& what) {
  std::fprintf(stderr, "readers disagree: %s\n", what.c_str());
  std::abort();
}

}  // namespace saphari::fuzz
