#include "sexpr.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <optional>

namespace saphari::htn::detail {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
bool ends_atom(char c) { return is_space(c) || c == '(' || c == ')' || c == ';'; }

// The UTF-8 byte-order mark some Windows editors write first: not text, so it takes no column.
constexpr std::string_view byte_order_mark = "\xEF\xBB\xBF";

struct Place {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

// Where a file that ends with lists open lost its ')'. Matching alone blames the outermost list (the
// `(define` at 1:1): the ')' of the list that lacks one closes its parent instead, and so on outwards.
// Indentation says more. HDDL as written indents every line inside a list deeper than the line that opened
// it, and a line that starts with ')' as deep as the line of the list it closes; a line that breaks this while
// a list is open (other than one at the top level) shows that the list should have closed before it. Such a
// line is only a candidate: generated files put a section's words at its own indentation (the competition's
// Woodworking writes `(:requirements` and each requirement on a line of its own, equally indented), and the
// tabs and spaces of a file may disagree (a tab counts one column, as in every diagnostic). So a candidate
// counts only when a ')' put before it would mend the file: no list at the top level may then close before the
// end of the file, which it does when the ')' is missing further on, past the end of a section. Of the
// candidates that count, the first is blamed, and of the lists it shows, the innermost (the one opened last).
// Measured by deleting each ')' in turn. Of the 8,154 in the competition's 31 domain files, the list blamed is
// the one that lost it (or one closed by the same run of ')', which reads the same) for 7,352, another opened
// on the same line for 323, and for 412 more one that opens before the deleted ')' with the line that shows it
// after; 54 leave nothing to judge, and 13 are blamed elsewhere (a `(domain NAME` left open on the first line
// of a file that indents its requirements flat). Of the 2,146 in the project's 34 HDDL files: 1,465, 321 and
// 155, 205 unjudged, none elsewhere. No balanced file of either is judged (hddl_reader_test.cpp checks both).
struct Suspect {
  Place open;    // the '(' whose ')' is missing
  Place before;  // the first line that shows it
};

std::optional<Suspect> suspect_by_indentation(std::string_view text, std::size_t i) {
  struct Open {
    Place at;
    std::uint32_t indentation;  // the column of the first token of the line it is opened on
  };
  struct Candidate {
    Suspect suspect;
    std::size_t offset;  // of the first token of the line that shows it
  };
  struct Close {
    std::size_t offset;
    std::size_t depth;  // the lists still open after it
  };
  std::vector<Open> open;
  std::vector<Candidate> candidates;
  std::vector<Close> closes;
  std::size_t last_token = 0;
  std::uint32_t line = 1;
  std::uint32_t column = 1;
  std::uint32_t indentation = 0;  // of the current line, 0 before its first token
  auto advance = [&] {
    if (text[i] == '\n') {
      ++line;
      column = 1;
      indentation = 0;
    } else {
      ++column;
    }
    ++i;
  };
  while (i < text.size()) {
    char c = text[i];
    if (is_space(c)) {
      advance();
      continue;
    }
    if (c == ';') {
      while (i < text.size() && text[i] != '\n') advance();
      continue;
    }
    last_token = i;
    if (indentation == 0) {
      indentation = column;
      if (c != ')') {
        for (std::size_t k = open.size(); k-- > 1;) {
          if (open[k].at.line < line && column <= open[k].indentation) {
            candidates.push_back({{open[k].at, {line, column}}, i});
            break;
          }
        }
      } else if (open.size() > 1 && open.back().at.line < line && column < open.back().indentation) {
        candidates.push_back({{open.back().at, {line, column}}, i});
      }
    }
    if (c == '(') {
      open.push_back({{line, column}, indentation});
      advance();
    } else if (c == ')') {
      if (open.empty()) return std::nullopt;  // not a missing ')': parse_sexprs reports this one
      open.pop_back();
      closes.push_back({i, open.size()});
      advance();
    } else {
      while (i < text.size() && !ends_atom(text[i])) advance();
    }
  }
  // For each close, the fewest lists open after it or any later one, the file's last token aside (a ')' put
  // earlier may leave none open after that one).
  std::vector<std::size_t> fewest(closes.size() + 1, SIZE_MAX);
  for (std::size_t k = closes.size(); k-- > 0;) {
    fewest[k] = closes[k].offset == last_token ? fewest[k + 1] : std::min(fewest[k + 1], closes[k].depth);
  }
  for (const Candidate& candidate : candidates) {
    auto later = std::lower_bound(closes.begin(), closes.end(), candidate.offset,
                                  [](const Close& close, std::size_t offset) { return close.offset < offset; });
    if (fewest[static_cast<std::size_t>(later - closes.begin())] >= 2) return candidate.suspect;
  }
  return std::nullopt;
}
}  // namespace

std::vector<SExpr> parse_sexprs(std::string_view text, const std::string& file) {
  std::vector<SExpr> top;
  // Open lists, innermost last. Built iteratively: recursion on hostile nesting would overflow the stack.
  std::vector<SExpr> open;
  std::uint32_t line = 1;
  std::uint32_t column = 1;
  const std::size_t first = text.starts_with(byte_order_mark) ? byte_order_mark.size() : 0;
  std::size_t i = first;
  auto advance = [&] {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    ++i;
  };
  auto add = [&](SExpr expression) {
    if (open.empty()) {
      top.push_back(std::move(expression));
    } else {
      open.back().items.push_back(std::move(expression));
    }
  };
  while (i < text.size()) {
    char c = text[i];
    if (is_space(c)) {
      advance();
    } else if (c == ';') {
      while (i < text.size() && text[i] != '\n') advance();
    } else if (c == '(') {
      if (open.size() >= max_nesting) {
        throw core::InputError({file, line, column}, fmt::format("nesting deeper than {} levels", max_nesting));
      }
      SExpr list;
      list.is_list = true;
      list.line = line;
      list.column = column;
      open.push_back(std::move(list));
      advance();
    } else if (c == ')') {
      if (open.empty()) throw core::InputError({file, line, column}, "unbalanced parenthesis: unexpected ')'");
      SExpr done = std::move(open.back());
      open.pop_back();
      add(std::move(done));
      advance();
    } else {
      SExpr atom;
      atom.line = line;
      atom.column = column;
      std::size_t start = i;
      while (i < text.size() && !ends_atom(text[i])) advance();
      atom.text = text.substr(start, i - start);
      add(std::move(atom));
    }
  }
  if (!open.empty()) {
    const SExpr& unclosed = open.back();
    const std::string message = "unbalanced parenthesis: '(' is never closed";
    if (std::optional<Suspect> suspect = suspect_by_indentation(text, first)) {
      throw core::InputError(
          core::Diagnostic{{file, suspect->open.line, suspect->open.column},
                           message,
                           {{{file, suspect->before.line, suspect->before.column},
                             "judging by the indentation, its ')' is missing before this line"},
                            {{file, unclosed.line, unclosed.column},
                             "matching the parentheses as written leaves this '(' open at the end of the file"}}});
    }
    throw core::InputError({file, unclosed.line, unclosed.column}, message);
  }
  if (top.empty()) throw core::InputError({file, 0, 0}, "empty file: expected '(define ...)'");
  return top;
}

}  // namespace saphari::htn::detail
