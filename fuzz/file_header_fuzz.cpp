// core::parse_header_line on arbitrary bytes, as every versioned reader (plan, policy, trace) reads its first
// line; a header read is written back by header_line and must parse to the same fields.
#include "fuzz_input.hpp"
#include "saphari/core/file_header.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace saphari;
  core::FileHeader header;
  try {
    header = core::parse_header_line(fuzz::text_of(data, size), "saphari-plan", 1, {"fuzz.plan", 1, 1});
  } catch (const core::InputError& error) {
    fuzz::check_located(error, "fuzz.plan");
    return 0;
  }
  std::string line = core::header_line(header, "#");
  try {
    core::FileHeader again = core::parse_header_line(line, "saphari-plan", 1, {"written", 1, 1});
    if (again.format != header.format || again.format_version != header.format_version || again.tool != header.tool ||
        again.tool_version != header.tool_version || again.seed != header.seed)
      fuzz::disagree("header_line() reads back as another header: " + line);
  } catch (const core::InputError& error) {
    fuzz::disagree("header_line() does not read back: " + line + ": " + core::format(error.diagnostic()));
  }
  return 0;
}
