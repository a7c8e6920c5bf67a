#pragma once
/// Writes trace events as JSON Lines (the format of events.hpp and saphari-formats(5)).
///
///     trace::Writer writer(out);
///     writer.write(header);
///     writer.write(trace::TrialBegin{.t = 0, .trial = 0, .seed = 1});
///
/// Each event is one line: a JSON object without spaces, "event" first, then the struct's members in order. A
/// number is round6'ed and written in fixed point with at most 6 decimals, trailing zeros and a trailing point
/// dropped (1 not 1.0, 0.25, 0.000001, never -0 or an exponent); integer members are written as integers; an
/// absent std::optional leaves its key out. Strings are escaped as JSON requires (bytes that are not UTF-8 become
/// U+FFFD). The same events give the same bytes on every machine.

#include <ostream>
#include <string>

#include "saphari/trace/events.hpp"

namespace saphari::trace {

class Writer {
 public:
  /// Writes to `out`, which must outlive the writer.
  explicit Writer(std::ostream& out);
  /// Writes one line. Throws std::invalid_argument for a number that is not finite (JSON has no NaN).
  void write(const Event& event);

 private:
  std::ostream& out_;
  std::string line_;
};

/// One event as its line, without the newline.
std::string to_line(const Event& event);

/// A number as the writer writes it: round6, fixed point, at most 6 decimals, no trailing zeros, no -0.
/// Throws std::invalid_argument when x is not finite.
std::string format_number(double x);

}  // namespace saphari::trace
