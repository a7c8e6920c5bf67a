#include "saphari/ltm/term.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string_view>

namespace saphari::ltm {
namespace {

bool is_symbol_char(char c) { return std::string_view("#$&*+-./:<=>?@^~\\").find(c) != std::string_view::npos; }
bool is_alnum(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'; }

// An atom reads back unquoted when it is a letter-digit name starting in lower case, a run of symbol
// characters other than a lone '.', or one of the solo atoms.
bool needs_quotes(const std::string& name) {
  if (name.empty()) return true;
  if (name == "[]" || name == "!" || name == ";" || name == "{}" || name == ",") return name == ",";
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

// A number beside '.' is bracketed: `(1).a`, since `1.5` would read as a float.
std::string operand(const Term& term, int max_priority, bool beside_dot = false) {
  std::string text = text_of(term);
  if (priority(term) > max_priority || (beside_dot && is_number(term))) return "(" + text + ")";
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
    // xfy: the left operand below 500, the right one up to 500.
    return operand(term.args[0], 499, true) + "." +
           (is_dot(term.args[1]) ? text_of(term.args[1]) : operand(term.args[1], 499, true));
  }
  if (is_minus(term)) {
    // `-1` would read as the integer: the compound is `-(1)`.
    if (is_number(term.args[0])) return "-(" + text_of(term.args[0]) + ")";
    std::string arg = operand(term.args[0], 599);
    // `- -a` must not become the atom `--`.
    return (!arg.empty() && is_symbol_char(arg[0]) ? "- " : "-") + arg;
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

Term Term::atom(std::string name) { return Term{Kind::Atom, std::move(name), 0, 0.0, {}}; }
Term Term::integer_term(std::int64_t value) { return Term{Kind::Integer, {}, value, 0.0, {}}; }
Term Term::float_term(double value) { return Term{Kind::Float, {}, 0, value, {}}; }
Term Term::string(std::string text) { return Term{Kind::String, std::move(text), 0, 0.0, {}}; }
Term Term::variable(std::string name) { return Term{Kind::Variable, std::move(name), 0, 0.0, {}}; }
Term Term::compound(std::string name, std::vector<Term> args) {
  if (args.empty()) return atom(std::move(name));
  return Term{Kind::Compound, std::move(name), 0, 0.0, std::move(args)};
}

Term Term::list(std::vector<Term> elements) {
  Term list = atom("[]");
  for (auto it = elements.rbegin(); it != elements.rend(); ++it)
    list = compound(".", {std::move(*it), std::move(list)});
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

}  // namespace saphari::ltm
