#pragma once
// S-expressions with source positions: the first stage of the HDDL reader.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "saphari/core/diagnostic.hpp"

namespace saphari::htn::detail {

struct SExpr {
  bool is_list = false;
  std::string_view text;  // an atom's characters; views into the file's text, which outlives the tree
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  std::vector<SExpr> items;  // a list's elements

  bool is_atom() const { return !is_list; }
};

// Parses all top-level expressions of `text`, after a UTF-8 byte-order mark if it starts with one. Throws
// InputError for unbalanced parentheses (a missing ')' at the list that the indentation shows unclosed, with
// notes), an empty file, or nesting deeper than max_nesting (so that hostile input cannot exhaust the stack
// later).
std::vector<SExpr> parse_sexprs(std::string_view text, const std::string& file);

inline constexpr std::size_t max_nesting = 512;

}  // namespace saphari::htn::detail
