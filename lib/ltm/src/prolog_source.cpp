#include "prolog_source.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

namespace saphari::ltm::detail {
namespace {

// In traditional mode, which the engine runs in, a backquote is neither a quote nor a symbol character: the
// reader takes it alone, as it does a comma (`. ends a clause, `/* opens a comment).
bool is_symbol_char(char c) { return std::string_view("+-*/\\^<>=~:.?@#&$").find(c) != std::string_view::npos; }
// Letters beyond ASCII (a UTF-8 byte) count as letters: SWI-Prolog reads most as the letters of a name.
bool is_alnum(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         static_cast<unsigned char>(c) >= 0x80;
}
bool is_digit(char c) { return c >= '0' && c <= '9'; }
// A byte inside a UTF-8 character, after its first.
bool is_utf8_continuation(char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; }

// Whether `c` is a digit of the base `digits` names (2 to 36, in at most two digits: 016'FF is no number), as in
// 16'FF or 2'101.
bool is_digit_in_base(char c, std::string_view digits) {
  if (digits.size() > 2) return false;
  int base = 0;
  for (char d : digits) base = base * 10 + (d - '0');
  if (base < 2 || base > 36) return false;
  int value = is_digit(c)              ? c - '0'
              : (c >= 'a' && c <= 'z') ? c - 'a' + 10
              : (c >= 'A' && c <= 'Z') ? c - 'A' + 10
                                       : 99;
  return value < base;
}

bool is_layout(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// One token of Prolog source as SWI-Prolog 9.0.4's reader splits it, as far as the checks here need: `%` to the
// end of the line and `/*` to `*/` are comments, quoted text runs to its closing quote over `\` escapes and
// doubled quotes. A quote right after digits that follow no letter belongs to a number when it makes a
// character code (`0'c` or `00'c`, with the code's character) or a number in a base of one or two digits
// (`16'FF`); after other digits it opens quoted text (`6',`, `000'x'`).
struct Token {
  enum class Kind { Layout, Comment, Quoted, Number, Name, Symbol, Open, Close, Other };
  Kind kind = Kind::Other;
  std::size_t begin = 0;
  std::size_t end = 0;
  std::size_t quote = std::string::npos;  // a quote after digits: where the reader reads them back
};

class Tokenizer {
 public:
  explicit Tokenizer(const std::string& text) : text_(text) {}

  bool next(Token& token) {
    const std::size_t n = text_.size();
    if (i_ >= n) return false;
    token = Token{Token::Kind::Other, i_, i_ + 1};
    const char c = text_[i_];
    std::string_view digits;  // before a quote
    if (is_layout(c)) {
      token.kind = Token::Kind::Layout;
    } else if (c == '%') {
      token.kind = Token::Kind::Comment;
      std::size_t end = text_.find('\n', i_);
      token.end = end == std::string::npos ? n : end;
    } else if (c == '/' && i_ + 1 < n && text_[i_ + 1] == '*') {
      token.kind = Token::Kind::Comment;
      std::size_t end = text_.find("*/", i_ + 2);
      token.end = end == std::string::npos ? n : end + 2;
    } else if (is_symbol_char(c)) {
      token.kind = Token::Kind::Symbol;
      std::size_t j = i_;
      while (j < n && is_symbol_char(text_[j])) ++j;
      token.end = j;
    } else if (c == '\'' && !(digits = digits_before(i_)).empty()) {
      // The digits before this quote make it part of a number, as the reader sees it: it looks back from each
      // quote it meets outside quoted text, whatever token the digits belong to (16'ff1'...: the 1 after f is
      // no number, 0.5'16' is 5'16 then 16'...).
      token.quote = i_;
      std::size_t j = i_ + 1;
      if (digits == "0" || digits == "00") {  // 0'c, 00'c: the next character is a code, not text
        token.kind = Token::Kind::Number;
        if (j < n && (text_[j] == '\\' || (text_[j] == '\'' && j + 1 < n && text_[j + 1] == '\''))) {
          j += 2;
        } else if (j < n) {
          j += 1;
          while (j < n && is_utf8_continuation(text_[j])) ++j;  // the rest of a UTF-8 character
        }
        token.end = j < n ? j : n;
      } else if (j < n && is_digit_in_base(text_[j], digits)) {
        token.kind = Token::Kind::Number;  // 16'FF: the digits in that base follow
      } else {
        token.kind = Token::Kind::Quoted;  // 6',5 reads as 6 then ',5...'
        token.end = end_of_quoted(i_);
      }
    } else if (c == '\'' || c == '"') {
      token.kind = Token::Kind::Quoted;
      token.end = end_of_quoted(i_);
    } else if (is_digit(c)) {
      token.kind = Token::Kind::Number;
      std::size_t j = i_;
      while (j < n && is_digit(text_[j])) ++j;
      token.end = j;
    } else if (is_alnum(c)) {
      token.kind = Token::Kind::Name;
      std::size_t j = i_;
      while (j < n && is_alnum(text_[j])) ++j;
      token.end = j;
    } else if (c == '(' || c == '[' || c == '{') {
      token.kind = Token::Kind::Open;
    } else if (c == ')' || c == ']' || c == '}') {
      token.kind = Token::Kind::Close;
    }
    i_ = token.end;
    return true;
  }

  // The digits right before `quote`, when the character before them is no letter or digit (x02'1 has none).
  std::string_view digits_before(std::size_t quote) const {
    std::size_t k = quote;
    while (k > 0 && is_digit(text_[k - 1])) --k;
    if (k > 0 && is_alnum(text_[k - 1])) return {};
    return std::string_view(text_).substr(k, quote - k);
  }

  // Where the quoted text opened at `open` ends: after its closing quote, over `\` escapes and doubled quotes.
  std::size_t end_of_quoted(std::size_t open) const {
    const char quote = text_[open];
    std::size_t j = open + 1;
    while (j < text_.size() && !(text_[j] == quote && !(j + 1 < text_.size() && text_[j + 1] == quote))) {
      j += (text_[j] == '\\' || text_[j] == quote) ? 2 : 1;  // an escape, or a doubled quote
    }
    return j + 1 < text_.size() ? j + 1 : text_.size();
  }

  // True when `token`, a Symbol, is a clause's end: a lone `.` before layout, a comment or the end of the text.
  bool is_end(const Token& token) const {
    if (token.kind != Token::Kind::Symbol || token.end - token.begin != 1 || text_[token.begin] != '.') return false;
    return token.end == text_.size() || is_layout(text_[token.end]) || text_[token.end] == '%';
  }

 private:
  const std::string& text_;
  std::size_t i_ = 0;
};

core::SourceLocation location_at(const std::string& text, const std::string& file, std::size_t offset) {
  std::uint32_t line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return {file, line, static_cast<std::uint32_t>(offset - line_start + 1)};
}

// The size at which the reader's clause buffer starts, and the sizes it doubles to.
constexpr std::size_t reader_buffer_bytes = 512;

bool is_buffer_growth(std::size_t offset) {
  if (offset < reader_buffer_bytes || offset % reader_buffer_bytes != 0) return false;
  const std::size_t blocks = offset / reader_buffer_bytes;
  return (blocks & (blocks - 1)) == 0;
}

}  // namespace

std::optional<core::SourceLocation> first_bracket_deeper_than(const std::string& text, const std::string& file,
                                                              std::size_t max_nesting) {
  Tokenizer tokenizer(text);
  Token token;
  std::size_t depth = 0;
  while (tokenizer.next(token)) {
    if (token.kind == Token::Kind::Open && ++depth > max_nesting) return location_at(text, file, token.begin);
    if (token.kind == Token::Kind::Close && depth > 0) --depth;
  }
  return std::nullopt;
}

std::string step_around_reader_buffer_growth(const std::string& text, const std::string& file) {
  struct Spaces {
    std::size_t before = 0;  // a line break (or the \r of a \r\n)
    std::size_t count = 0;
  };
  std::vector<Spaces> insertions;  // in the order of the text
  Tokenizer tokenizer(text);
  Token token;
  std::size_t clause_start = std::string::npos;  // npos: between clauses, where layout and comments are skipped
  std::size_t spaces_in_clause = 0;
  std::size_t last_line_break = std::string::npos;  // the clause's last line break outside quoted text
  // The reader keeps a comment's characters, not its bytes: a UTF-8 character beyond ASCII in a comment is one
  // byte of its buffer, not two to four.
  std::size_t comment_bytes_not_kept = 0;
  // The quotes after digits met so far in the clause: in the text, and in the reader's buffer before the spaces.
  std::vector<std::pair<std::size_t, std::size_t>> quotes_in_clause;
  // Within the token only: searched back from it to the text's start, a clause of 10^5 spaces on one line took
  // quadratic time (40 s for 600 KB).
  auto note_line_breaks = [&](const Token& t) {
    std::size_t at = std::string_view(text).substr(t.begin, t.end - t.begin).rfind('\n');
    if (at != std::string_view::npos) last_line_break = t.begin + at;
  };
  while (tokenizer.next(token)) {
    const bool is_space = token.kind == Token::Kind::Layout || token.kind == Token::Kind::Comment;
    if (clause_start == std::string::npos) {
      if (is_space) continue;
      clause_start = token.begin;
      spaces_in_clause = 0;
      last_line_break = std::string::npos;
      comment_bytes_not_kept = 0;
      quotes_in_clause.clear();
    }
    if (is_space) {
      note_line_breaks(token);
      if (token.kind == Token::Kind::Comment) {
        for (std::size_t k = token.begin; k < token.end; ++k) {
          if (is_utf8_continuation(text[k])) ++comment_bytes_not_kept;
        }
      }
    } else if (token.quote != std::string::npos) {
      const std::size_t at = token.quote - clause_start - comment_bytes_not_kept;
      if (is_buffer_growth(at + spaces_in_clause)) {
        if (last_line_break == std::string::npos) {
          throw core::InputError(
              location_at(text, file, token.quote),
              fmt::format("SWI-Prolog 9.0.4's reader misreads a number whose quote follows exactly {} bytes of its "
                          "clause; break the clause's line anywhere before it",
                          at));
        }
        // The spaces move every quote between the line break and this one as well: as many as put none of
        // them where the buffer grows (one, unless that lands another quote there).
        auto lands_one = [&](std::size_t count) {
          if (is_buffer_growth(at + spaces_in_clause + count)) return true;
          for (const auto& [quote, quote_at] : quotes_in_clause) {
            if (quote > last_line_break && is_buffer_growth(quote_at + spaces_in_clause + count)) return true;
          }
          return false;
        };
        std::size_t count = 1;
        while (lands_one(count)) ++count;
        const std::size_t before =
            last_line_break > 0 && text[last_line_break - 1] == '\r' ? last_line_break - 1 : last_line_break;
        insertions.push_back({before, count});
        spaces_in_clause += count;
      }
      quotes_in_clause.emplace_back(token.quote, at);
    } else if (tokenizer.is_end(token)) {
      clause_start = std::string::npos;
    }
  }
  if (insertions.empty()) return text;
  std::string adjusted;
  std::size_t added = 0;
  for (const Spaces& spaces : insertions) added += spaces.count;
  adjusted.reserve(text.size() + added);
  std::size_t copied = 0;
  for (const Spaces& spaces : insertions) {
    adjusted.append(text, copied, spaces.before - copied);
    adjusted.append(spaces.count, ' ');
    copied = spaces.before;
  }
  adjusted.append(text, copied, std::string::npos);
  return adjusted;
}

}  // namespace saphari::ltm::detail
