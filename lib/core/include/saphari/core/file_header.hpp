#pragma once
/// The versioned first line of every saphari output file.
///
///     ;; saphari-plan 1 hatp-plan 0.1.0 seed=0
///
/// It names the format and its version, the tool and its version, and the seed; nothing machine-specific,
/// so that two runs diff clean. Readers refuse a format they do not know or a version newer than theirs,
/// the way Fast Downward's search refuses a translator output of another version.

#include <cstdint>
#include <string>
#include <string_view>

#include "saphari/core/diagnostic.hpp"

namespace saphari::core {

struct FileHeader {
  std::string format;  ///< e.g. "saphari-plan"
  int format_version = 1;
  std::string tool;          ///< e.g. "hatp-plan"
  std::string tool_version;  ///< saphari's version
  std::uint64_t seed = 0;
};

/// The line without its newline, opened by `comment` (";;", "#" or "%" for Prolog, as the format's comments
/// are written).
std::string header_line(const FileHeader& header, std::string_view comment = ";;");

/// Parses a header line written by header_line (opened by any of the three markers). Throws InputError at
/// `where` when the line is not a header (the message shows the header expected, opened by `comment`, the
/// format's own marker), names another format than `expected_format`, or has a version above `newest_version`.
FileHeader parse_header_line(std::string_view line, std::string_view expected_format, int newest_version,
                             const SourceLocation& where, std::string_view comment = ";;");

/// saphari's version, as every tool prints it for --version and in its headers.
std::string_view saphari_version();

}  // namespace saphari::core
