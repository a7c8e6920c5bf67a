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

}  // namespace

std::string format(const Diagnostic& diagnostic) {
  std::string text =
      format_location(diagnostic.location) + severity_word(diagnostic.severity) + ": " + diagnostic.message;
  for (const DiagnosticNote& note : diagnostic.notes) {
    text += "\n" + format_location(note.location) + "note: " + note.message;
  }
  return text;
}

void report(std::ostream& out, const Diagnostic& diagnostic) { out << format(diagnostic) << '\n'; }

InputError::InputError(Diagnostic diagnostic)
    : std::runtime_error(format(diagnostic)), diagnostic_(std::move(diagnostic)) {}

InputError::InputError(SourceLocation location, std::string message)
    : InputError(Diagnostic{std::move(location), std::move(message), {}, Severity::Error}) {}

}  // namespace saphari::core
