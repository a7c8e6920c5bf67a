#include "saphari/core/diagnostic.hpp"

#include <fmt/format.h>

namespace saphari::core {
namespace {

std::string format_location(const SourceLocation& location) {
  if (location.file.empty()) return {};
  if (location.line == 0) return location.file + ": ";
  if (location.column == 0) return fmt::format("{}:{}: ", location.file, location.line);
  return fmt::format("{}:{}:{}: ", location.file, location.line, location.column);
}

const char* severity_word(Severity severity) {
  switch (severity) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}

// A message quotes the input's names and values, which hostile input can make megabytes long; a person needs only
// their beginning and end. Every run of non-blank bytes longer than long_word is cut to its first head_bytes
// and last tail_bytes around "...", at UTF-8 character boundaries.
constexpr std::size_t long_word = 200;
constexpr std::size_t head_bytes = 100;
constexpr std::size_t tail_bytes = 20;

bool is_continuation_byte(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

std::string shorten_words(const std::string& message) {
  std::string out;
  std::size_t i = 0;
  while (i < message.size()) {
    std::size_t end = message.find_first_of(" \t\n", i);
    if (end == std::string::npos) end = message.size();
    if (end - i <= long_word) {
      out.append(message, i, end - i);
    } else {
      std::size_t head = i + head_bytes;
      while (head > i && is_continuation_byte(message[head])) --head;
      std::size_t tail = end - tail_bytes;
      while (tail < end && is_continuation_byte(message[tail])) ++tail;
      out.append(message, i, head - i).append("...").append(message, tail, end - tail);
    }
    if (end < message.size()) out += message[end];
    i = end + 1;
  }
  return out;
}

}  // namespace

std::string format(const Diagnostic& diagnostic) {
  std::string text = format_location(diagnostic.location) + severity_word(diagnostic.severity) + ": " +
                     shorten_words(diagnostic.message);
  // Appended piece by piece: GCC 12 at -O3 warns of a false overlap (-Wrestrict, GCC bug 105329) in
  // "\n" + std::string&&.
  for (const DiagnosticNote& note : diagnostic.notes) {
    text += '\n';
    text += format_location(note.location);
    text += "note: ";
    text += shorten_words(note.message);
  }
  return text;
}

void report(std::ostream& out, const Diagnostic& diagnostic) { out << format(diagnostic) << '\n'; }

InputError::InputError(Diagnostic diagnostic)
    : std::runtime_error(format(diagnostic)), diagnostic_(std::move(diagnostic)) {}

InputError::InputError(SourceLocation location, std::string message)
    : InputError(Diagnostic{std::move(location), std::move(message), {}, Severity::Error}) {}

}  // namespace saphari::core
