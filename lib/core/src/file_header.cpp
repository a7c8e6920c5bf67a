#include "saphari/core/file_header.hpp"

#include <fmt/format.h>

#include <charconv>
#include <sstream>
#include <vector>

#include "saphari_version.hpp"

namespace saphari::core {

std::string_view saphari_version() { return SAPHARI_VERSION_STRING; }

std::string header_line(const FileHeader& header, std::string_view comment) {
  return fmt::format("{} {} {} {} {} seed={}", comment, header.format, header.format_version, header.tool,
                     header.tool_version, header.seed);
}

FileHeader parse_header_line(std::string_view line, std::string_view expected_format, int newest_version,
                             const SourceLocation& where, std::string_view comment) {
  std::istringstream words{std::string(line)};
  std::vector<std::string> fields;
  for (std::string word; words >> word;) fields.push_back(word);
  auto fail = [&](const std::string& message) -> FileHeader { throw InputError(where, message); };
  if (fields.size() != 6 || (fields[0] != ";;" && fields[0] != "#" && fields[0] != "%") ||
      fields[5].rfind("seed=", 0) != 0) {
    return fail(fmt::format("expected a '{}' header line ({} {} VERSION TOOL TOOL-VERSION seed=N)", expected_format,
                            comment, expected_format));
  }
  FileHeader header;
  header.format = fields[1];
  if (header.format != expected_format) {
    return fail(fmt::format("this is a '{}' file, expected '{}'", header.format, expected_format));
  }
  auto parse_number = [&](const std::string& text, auto& value, const char* what) {
    auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) {
      fail(fmt::format("bad {} '{}' in the header line", what, text));
    }
  };
  parse_number(fields[2], header.format_version, "format version");
  if (header.format_version < 1 || header.format_version > newest_version) {
    return fail(fmt::format("unsupported {} format version {} (this saphari {} reads versions 1 to {})", header.format,
                            header.format_version, saphari_version(), newest_version));
  }
  header.tool = fields[3];
  header.tool_version = fields[4];
  parse_number(fields[5].substr(5), header.seed, "seed");
  return header;
}

}  // namespace saphari::core
