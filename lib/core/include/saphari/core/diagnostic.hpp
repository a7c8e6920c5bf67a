#pragma once
/// Diagnostics: the one way every saphari module reports bad input.
///
/// A Diagnostic is a located message (`file:line:col: error: text`) with optional notes that point at
/// related places. Libraries throw InputError carrying one; only `main()` turns it into an exit status.
/// Expected outcomes (no plan, a limit reached) are values, never exceptions.
///
///     throw core::InputError({{"p1.hddl", 4, 7}, "unknown task 'pick-part'"});
///
/// Text produced by format() is part of the interface: tests compare it word for word.

#include <cstdint>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace saphari::core {

/// A place in an input file; line and column count from 1, 0 means unknown.
struct SourceLocation {
  std::string file;
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

enum class Severity { Error, Warning, Note };

/// A message about a place, e.g. pointing at the declaration a use conflicts with.
struct DiagnosticNote {
  SourceLocation location;
  std::string message;
};

struct Diagnostic {
  SourceLocation location;
  std::string message;
  std::vector<DiagnosticNote> notes;
  Severity severity = Severity::Error;
};

/// `file:line:col: error: message` followed by one `file:line:col: note: ...` line per note.
/// Parts of the location that are unknown are left out (`file: error: ...`).
std::string format(const Diagnostic& diagnostic);

/// Writes format(diagnostic) and a newline.
void report(std::ostream& out, const Diagnostic& diagnostic);

/// Thrown by libraries for input that is malformed or inconsistent; main() maps it to ExitCode::BadInput.
class InputError : public std::runtime_error {
 public:
  explicit InputError(Diagnostic diagnostic);
  InputError(SourceLocation location, std::string message);
  const Diagnostic& diagnostic() const noexcept { return diagnostic_; }
  Diagnostic& diagnostic() noexcept { return diagnostic_; }

 private:
  Diagnostic diagnostic_;
};

}  // namespace saphari::core
