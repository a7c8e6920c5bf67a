#include "saphari/ltm/term.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string_view>

#include "saphari/core/diagnostic.hpp"

namespace saphari::ltm {
namespace {

bool is_symbol_char(char c) { return std::string_view("#$&*+-./:<=>?@^~\\").find(c) != std::string_view::npos; }
bool is_alnum(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'; }

// An atom reads back unquoted when it is a letter-digit name starting in lower case, a run of symbol
// characters other than a lone '.', or one of the solo atoms.
bool needs_quotes(const std::string& name) {
  if (name.empty()) return true;
  // parse_term() reads no curly terms, so '{}' is quoted to read back.
  if (name == "[]" || name == "!" || name == ";" || name == "{}" || name == ",") return name == "," || name == "{}";
  if (name[0] >= 'a' && name[0] <= 'z') {
    for (char c : name) {
      if (!is_alnum(c)) return true;
    }
    return false;
  }
  if (name == ".") return true;
  for (char c : name) {
    if (!is_symbol_char(c)) return true;
  }
  return false;
}

std::string quoted(const std::string& text, char quote) {
  std::string out(1, quote);
  for (char c : text) {
    switch (c) {
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c == quote) out += '\\';
        out += c;
    }
  }
  out += quote;
  return out;
}

std::string atom_text(const std::string& name) { return needs_quotes(name) ? quoted(name, '\'') : name; }

std::string float_text(double value) {
  if (std::isnan(value)) return "1.5NaN";
  if (std::isinf(value)) return value > 0 ? "1.0Inf" : "-1.0Inf";
  std::string text = fmt::format("{}", value);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

bool is_dot(const Term& term) { return term.kind == Term::Kind::Compound && term.name == "." && term.args.size() == 2; }
bool is_minus(const Term& term) {
  return term.kind == Term::Kind::Compound && term.name == "-" && term.args.size() == 1;
}
bool is_number(const Term& term) { return term.kind == Term::Kind::Integer || term.kind == Term::Kind::Float; }

// The priority of the term as to_text() prints it: 500 for a dot chain, 600 for prefix minus, 0 otherwise.
int priority(const Term& term) {
  if (is_minus(term)) return 600;
  if (is_dot(term) && !term.list_elements()) return 500;
  return 0;
}

std::string text_of(const Term& term);

// A number beside '.' is bracketed: `(1).a`, since `1.5` would read as a float; so is an operand that begins or
// ends with a symbol character, which would run into the '.' as one atom (`'..'.a` is not `...a`).
std::string operand(const Term& term, int max_priority, bool beside_dot = false) {
  std::string text = text_of(term);
  bool merges = !text.empty() && (is_symbol_char(text.front()) || is_symbol_char(text.back()));
  if (priority(term) > max_priority || (beside_dot && (is_number(term) || merges))) return "(" + text + ")";
  return text;
}

std::string text_of(const Term& term) {
  switch (term.kind) {
    case Term::Kind::Atom: return atom_text(term.name);
    case Term::Kind::Integer: return std::to_string(term.integer);
    case Term::Kind::Float: return float_text(term.real);
    case Term::Kind::String: return quoted(term.name, '"');
    case Term::Kind::Variable: return term.name;
    case Term::Kind::Compound: break;
  }
  if (auto elements = term.list_elements()) {
    std::string text = "[";
    for (std::size_t i = 0; i < elements->size(); ++i) {
      if (i > 0) text += ',';
      text += operand((*elements)[i], 999);
    }
    return text + "]";
  }
  if (is_dot(term)) {
    // xfy: the left operand below 500, the right one up to 500, which is the rest of the chain: walked in a loop,
    // as no rest of a chain that is not a list is a list.
    std::string text;
    const Term* cell = &term;
    for (; is_dot(*cell); cell = &cell->args[1]) text += operand(cell->args[0], 499, true) + ".";
    return text + operand(*cell, 499, true);
  }
  if (is_minus(term)) {
    // `-1` would read as the integer: the compound is `-(1)`.
    if (is_number(term.args[0])) return "-(" + text_of(term.args[0]) + ")";
    std::string arg = operand(term.args[0], 599);
    // `- -a` must not become the atom `--`, nor `- (1).a` the compound `-(1)` followed by `.a` (an operand
    // bracketed whole, `-(-a)`, reads as the compound it is).
    bool bracketed_whole = arg.size() != text_of(term.args[0]).size();
    bool space = !arg.empty() && (is_symbol_char(arg[0]) || (arg[0] == '(' && !bracketed_whole));
    return (space ? "- " : "-") + arg;
  }
  std::string text = atom_text(term.name) + "(";
  for (std::size_t i = 0; i < term.args.size(); ++i) {
    if (i > 0) text += ',';
    std::string arg = text_of(term.args[i]);
    text += priority(term.args[i]) > 999 ? "(" + arg + ")" : arg;
  }
  return text + ")";
}

}  // namespace

namespace {

Term make(Term::Kind kind, std::string name, std::int64_t integer = 0, double real = 0.0) {
  Term term;
  term.kind = kind;
  term.name = std::move(name);
  term.integer = integer;
  term.real = real;
  return term;
}

// The cell '.'(head, tail). Not compound(".", {head, tail}): an initializer list is copied, and so would be the
// tail, which made a list of n elements cost n^2.
Term cons(Term head, Term tail) {
  Term cell = make(Term::Kind::Compound, ".");
  cell.args.reserve(2);
  cell.args.push_back(std::move(head));
  cell.args.push_back(std::move(tail));
  return cell;
}

// Copies every field but the arguments.
void copy_node(Term& to, const Term& from) {
  to.kind = from.kind;
  to.name = from.name;
  to.integer = from.integer;
  to.real = from.real;
}

}  // namespace

// A list's tail is its last argument: each of these three follows last arguments in a loop and recurses only into
// the others, whose depth the readers bound.
Term::Term(const Term& other) {
  copy_node(*this, other);
  Term* to = this;
  for (const Term* from = &other; !from->args.empty(); from = &from->args.back()) {
    to->args.reserve(from->args.size());
    for (std::size_t i = 0; i + 1 < from->args.size(); ++i) to->args.push_back(from->args[i]);
    to->args.emplace_back();
    to = &to->args.back();
    copy_node(*to, from->args.back());
  }
}

Term& Term::operator=(const Term& other) {
  if (this != &other) *this = Term(other);
  return *this;
}

Term::~Term() {
  // Arguments that have arguments of their own are moved out and taken apart here, so that destroying each one
  // finds only leaves: a flat term (the common case) allocates nothing.
  auto has_deep_argument = [](const Term& term) {
    return std::any_of(term.args.begin(), term.args.end(), [](const Term& arg) { return !arg.args.empty(); });
  };
  if (!has_deep_argument(*this)) return;
  std::vector<Term> pending;
  auto take_deep_arguments = [&pending](Term& term) {
    for (Term& arg : term.args) {
      if (!arg.args.empty()) pending.push_back(std::move(arg));  // leaves `arg` without arguments
    }
  };
  take_deep_arguments(*this);
  while (!pending.empty()) {
    Term term = std::move(pending.back());
    pending.pop_back();
    take_deep_arguments(term);
  }
}

bool operator==(const Term& x, const Term& y) {
  const Term* a = &x;
  const Term* b = &y;
  while (true) {
    if (a->kind != b->kind || a->name != b->name || a->integer != b->integer || a->real != b->real ||
        a->args.size() != b->args.size()) {
      return false;
    }
    if (a->args.empty()) return true;
    for (std::size_t i = 0; i + 1 < a->args.size(); ++i) {
      if (!(a->args[i] == b->args[i])) return false;
    }
    a = &a->args.back();
    b = &b->args.back();
  }
}

Term Term::atom(std::string name) { return make(Kind::Atom, std::move(name)); }
Term Term::integer_term(std::int64_t value) { return make(Kind::Integer, {}, value); }
Term Term::float_term(double value) { return make(Kind::Float, {}, 0, value); }
Term Term::string(std::string text) { return make(Kind::String, std::move(text)); }
Term Term::variable(std::string name) { return make(Kind::Variable, std::move(name)); }
Term Term::compound(std::string name, std::vector<Term> args) {
  if (args.empty()) return atom(std::move(name));
  Term term = make(Kind::Compound, std::move(name));
  term.args = std::move(args);
  return term;
}

Term Term::list(std::vector<Term> elements) {
  Term list = atom("[]");
  for (auto it = elements.rbegin(); it != elements.rend(); ++it) list = cons(std::move(*it), std::move(list));
  return list;
}

std::optional<std::vector<Term>> Term::list_elements() const {
  std::vector<Term> elements;
  const Term* cell = this;
  while (is_dot(*cell)) {
    elements.push_back(cell->args[0]);
    cell = &cell->args[1];
  }
  if (!cell->is_atom("[]")) return std::nullopt;
  return elements;
}

std::string Term::to_text() const { return text_of(*this); }

namespace {

bool is_lower(char c) { return c >= 'a' && c <= 'z'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_layout(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// A recursive-descent reader of the subset of Prolog that to_text() writes.
class Reader {
 public:
  Reader(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  Term read() {
    Term term = read_term(1200);
    skip_layout();
    if (at_end_token()) ++pos_;
    skip_layout();
    if (pos_ < text_.size()) fail("unexpected text after the term");
    return term;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    std::uint32_t line = 1;
    std::uint32_t column = 1;
    for (std::size_t i = 0; i < pos_ && i < text_.size(); ++i) {
      if (text_[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    throw core::InputError({source_, line, column}, message);
  }

  char peek(std::size_t ahead = 0) const { return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0'; }

  void skip_layout() {
    while (pos_ < text_.size()) {
      if (is_layout(text_[pos_])) {
        ++pos_;
      } else if (text_[pos_] == '%') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
  }

  // A '.' followed by layout, '%' or the end closes the term; any other '.' is the operator.
  bool at_end_token() const {
    if (peek() != '.') return false;
    char next = peek(1);
    return next == '\0' || is_layout(next) || next == '%';
  }

  bool can_start_term() {
    skip_layout();
    char c = peek();
    if (c == '\0' || c == ')' || c == ']' || c == ',' || c == '|' || c == '}') return false;
    return !at_end_token();
  }

  void expect(char c, const char* what) {
    skip_layout();
    if (peek() != c) fail(std::string("expected ") + what);
    ++pos_;
  }

  // A term is a tree that everything after the reader walks recursively (to_text, unification in lib/wm): past
  // this depth hostile input would overflow the stack. A list's elements are siblings, one level below the list:
  // its cells are walked in loops (term.hpp), and a schema may well have 10,000 sub-schemata.
  static constexpr std::size_t max_depth = 1000;

  // Counts one level of nesting for as long as it lives.
  class Level {
   public:
    explicit Level(Reader& reader) : reader_(reader) {
      if (++reader_.depth_ > max_depth) reader_.fail(fmt::format("nesting deeper than {} levels", max_depth));
    }
    ~Level() { --reader_.depth_; }
    Level(const Level&) = delete;
    Level& operator=(const Level&) = delete;

   private:
    Reader& reader_;
  };

  Term read_term(int max_priority) {
    Level level(*this);
    int priority = 0;
    Term left = read_primary(max_priority, priority);
    skip_layout();
    // '.' xfy 500: the left operand below 500, the right one up to 500.
    if (peek() == '.' && !at_end_token() && max_priority >= 500 && priority <= 499) {
      ++pos_;
      Term right = read_term(500);
      left = cons(std::move(left), std::move(right));
    }
    return left;
  }

  std::string read_quoted(char quote) {
    std::size_t start = pos_++;
    std::string out;
    while (true) {
      if (pos_ >= text_.size()) {
        pos_ = start;
        fail("unterminated quoted text");
      }
      char c = text_[pos_++];
      if (c == quote) {
        if (peek() == quote) {
          out += quote;
          ++pos_;
          continue;
        }
        return out;
      }
      if (c == '\\') {
        char e = peek();
        ++pos_;
        switch (e) {
          case 'n': out += '\n'; break;
          case 't': out += '\t'; break;
          case '\\': out += '\\'; break;
          case '\'': out += '\''; break;
          case '"': out += '"'; break;
          case '`': out += '`'; break;
          default: --pos_, fail("unknown escape sequence");
        }
        continue;
      }
      out += c;
    }
  }

  Term read_number(bool negative) {
    std::size_t start = pos_;
    while (is_digit(peek())) ++pos_;
    bool real = false;
    if (peek() == '.' && is_digit(peek(1))) {
      real = true;
      ++pos_;
      while (is_digit(peek())) ++pos_;
    }
    if ((peek() == 'e' || peek() == 'E') &&
        (is_digit(peek(1)) || ((peek(1) == '+' || peek(1) == '-') && is_digit(peek(2))))) {
      real = true;
      pos_ += 2;
      while (is_digit(peek())) ++pos_;
    }
    std::string digits(text_.substr(start, pos_ - start));
    if (negative) digits.insert(digits.begin(), '-');
    if (real) {
      double value = std::strtod(digits.c_str(), nullptr);
      // 1e999 would be infinity, which to_text() writes as SWI-Prolog's 1.0Inf: not a number of this syntax.
      if (std::isinf(value)) {
        pos_ = start;
        fail("number out of range");
      }
      return Term::float_term(value);
    }
    errno = 0;
    long long value = std::strtoll(digits.c_str(), nullptr, 10);
    if (errno == ERANGE) {
      pos_ = start;
      fail("integer out of range");
    }
    return Term::integer_term(value);
  }

  std::vector<Term> read_arguments() {
    std::vector<Term> args;
    ++pos_;  // '('
    do {
      args.push_back(read_term(999));
      skip_layout();
    } while (peek() == ',' && ++pos_);
    expect(')', "',' or ')'");
    return args;
  }

  Term name_or_compound(std::string name) {
    if (peek() == '(') return Term::compound(std::move(name), read_arguments());
    return Term::atom(std::move(name));
  }

  Term read_primary(int max_priority, int& priority) {
    skip_layout();
    char c = peek();
    if (c == '\0' || at_end_token()) fail("expected a term");
    if (is_digit(c)) return read_number(false);
    if (c == '-' && is_digit(peek(1))) {
      ++pos_;
      return read_number(true);
    }
    if (c == '(') {
      ++pos_;
      Term inner = read_term(1200);
      expect(')', "')'");
      return inner;
    }
    if (c == '[') {
      ++pos_;
      skip_layout();
      if (peek() == ']') {
        ++pos_;
        return name_or_compound("[]");
      }
      std::vector<Term> elements;
      do {
        elements.push_back(read_term(999));
        skip_layout();
      } while (peek() == ',' && ++pos_);
      Term tail = Term::atom("[]");
      if (peek() == '|') {
        ++pos_;
        tail = read_term(999);
      }
      expect(']', "',', '|' or ']'");
      for (auto it = elements.rbegin(); it != elements.rend(); ++it) {
        tail = cons(std::move(*it), std::move(tail));
      }
      return tail;
    }
    if (c == '"') return Term::string(read_quoted('"'));
    if (c == '\'') return name_or_compound(read_quoted('\''));
    if (c == '_' || (c >= 'A' && c <= 'Z')) {
      std::size_t start = pos_;
      while (is_alnum(peek())) ++pos_;
      return Term::variable(std::string(text_.substr(start, pos_ - start)));
    }
    if (is_lower(c)) {
      std::size_t start = pos_;
      while (is_alnum(peek())) ++pos_;
      return name_or_compound(std::string(text_.substr(start, pos_ - start)));
    }
    if (c == '!' || c == ';') {
      ++pos_;
      return name_or_compound(std::string(1, c));
    }
    if (is_symbol_char(c)) {
      std::size_t start = pos_;
      while (is_symbol_char(peek())) ++pos_;
      std::string name(text_.substr(start, pos_ - start));
      if (peek() == '(') return name_or_compound(std::move(name));
      // Prefix '-' fx 600: its operand below 600.
      if (name == "-" && max_priority >= 600 && can_start_term()) {
        priority = 600;
        return Term::compound("-", {read_term(599)});
      }
      return Term::atom(std::move(name));
    }
    fail(std::string("unexpected character '") + c + "'");
  }

  std::string_view text_;
  const std::string& source_;
  std::size_t pos_ = 0;
  std::size_t depth_ = 0;
};

}  // namespace

Term parse_term(std::string_view text, const std::string& source) { return Reader(text, source).read(); }

}  // namespace saphari::ltm
