#pragma once
// Checks and adjustments of LTM source text made before SWI-Prolog's reader sees it (private to lib/ltm).

#include <cstddef>
#include <optional>
#include <string>

#include "saphari/core/diagnostic.hpp"

namespace saphari::ltm::detail {

/// The place of the first bracket of `text` nested deeper than `max_nesting`, outside comments and quoted text
/// as SWI-Prolog reads them; nothing when every bracket is within the limit.
std::optional<core::SourceLocation> first_bracket_deeper_than(const std::string& text, const std::string& file,
                                                              std::size_t max_nesting);

/// `text` with a space added at the end of some lines, so that SWI-Prolog 9.0.4's reader reads it safely.
///
/// That reader keeps a clause's text in a buffer of 512 bytes that doubles as it fills. When the quote of a
/// character code (`0'a`) or radix number (`16'FF`) is the byte that makes it grow, the reader goes on reading
/// the digits before the quote from the buffer it has just freed. A space added at the end of an earlier line
/// of the same clause moves the quote off that byte and changes neither the clause nor any line or column.
/// Throws InputError at the number when its clause has no line break before it (break the line to load it).
std::string step_around_reader_buffer_growth(const std::string& text, const std::string& file);

}  // namespace saphari::ltm::detail
