#include "sexpr.hpp"

#include <fmt/format.h>

namespace saphari::htn::detail {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
bool ends_atom(char c) { return is_space(c) || c == '(' || c == ')' || c == ';'; }

}  // namespace

std::vector<SExpr> parse_sexprs(std::string_view text, const std::string& file) {
  std::vector<SExpr> top;
  // Open lists, innermost last. Built iteratively: recursion on hostile nesting would overflow the stack.
  std::vector<SExpr> open;
  std::uint32_t line = 1;
  std::uint32_t column = 1;
  std::size_t i = 0;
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
    throw core::InputError({file, unclosed.line, unclosed.column}, "unbalanced parenthesis: '(' is never closed");
  }
  if (top.empty()) throw core::InputError({file, 0, 0}, "empty file: expected '(define ...)'");
  return top;
}

}  // namespace saphari::htn::detail
