#include "saphari/wm/releaser.hpp"

#include <fmt/format.h>

#include "saphari/core/diagnostic.hpp"

namespace saphari::wm {

VariableId Variables::intern(const std::string& name) {
  auto [it, inserted] = ids_.try_emplace(name, static_cast<VariableId>(names_.size()));
  if (inserted) {
    names_.push_back(name);
    values_.push_back(0);
    known_.push_back(0);
  }
  return it->second;
}

bool Variables::set(VariableId id, double value) {
  bool changed = !known_[id] || values_[id] != value;
  known_[id] = 1;
  values_[id] = value;
  return changed;
}

void Variables::erase(const std::string& name) {
  auto found = ids_.find(name);
  if (found != ids_.end()) known_[found->second] = 0;
}

std::optional<double> Variables::get(const std::string& name) const {
  auto found = ids_.find(name);
  if (found == ids_.end()) return std::nullopt;
  return get(found->second);
}

bool Variables::truth(const std::string& name) const {
  std::optional<double> v = get(name);
  return v && *v != 0;
}

std::size_t Variables::size() const {
  std::size_t n = 0;
  for (char k : known_) n += k ? 1 : 0;
  return n;
}

bool Literal::holds(const Variables& wmv) const {
  if (test == Test::Truth) return (id ? wmv.truth(*id) : wmv.truth(variable)) != negated;
  std::optional<double> v = id ? wmv.get(*id) : wmv.get(variable);
  if (!v) return negated;  // unknown: the comparison fails
  bool result = false;
  switch (test) {
    case Test::Equal: result = *v == constant; break;
    case Test::Less: result = *v < constant; break;
    case Test::LessOrEqual: result = *v <= constant; break;
    case Test::Greater: result = *v > constant; break;
    case Test::GreaterOrEqual: result = *v >= constant; break;
    case Test::Truth: break;
  }
  return result != negated;
}

std::string Literal::text() const {
  static constexpr const char* operators[] = {"", "==", "<", "<=", ">", ">="};
  std::string body =
      test == Test::Truth ? variable : fmt::format("{}{}{}", variable, operators[static_cast<int>(test)], constant);
  return negated ? "-" + body : body;
}

namespace {

std::optional<Literal::Test> comparison(const std::string& name) {
  if (name == "==") return Literal::Test::Equal;
  if (name == "<") return Literal::Test::Less;
  if (name == "=<" || name == "<=") return Literal::Test::LessOrEqual;
  if (name == ">") return Literal::Test::Greater;
  if (name == ">=") return Literal::Test::GreaterOrEqual;
  return std::nullopt;
}

std::optional<double> number(const ltm::Term& t) {
  if (t.kind == ltm::Term::Kind::Integer) return double(t.integer);
  if (t.kind == ltm::Term::Kind::Float) return t.real;
  if (t.kind == ltm::Term::Kind::Compound && t.name == "-" && t.args.size() == 1) {
    if (auto inner = number(t.args[0])) return -*inner;
  }
  return std::nullopt;
}

bool has_variable(const ltm::Term& t) {
  if (t.kind == ltm::Term::Kind::Variable) return true;
  for (const ltm::Term& a : t.args) {
    if (has_variable(a)) return true;
  }
  return false;
}

[[noreturn]] void refuse(const core::SourceLocation& where, const std::string& context, const ltm::Term& literal,
                         const std::string& why) {
  throw core::InputError(where, fmt::format("malformed releaser literal {}{}: {}", literal.to_text(),
                                            context.empty() ? "" : " in " + context, why));
}

}  // namespace

Releaser Releaser::from_terms(const std::vector<ltm::Term>& terms, const std::string& source) {
  return from_terms(terms, core::SourceLocation{source, 0, 0}, "");
}

Releaser Releaser::from_terms(const std::vector<ltm::Term>& terms, const core::SourceLocation& where,
                              const std::string& context) {
  Releaser releaser;
  for (const ltm::Term& original : terms) {
    const ltm::Term* t = &original;
    Literal literal;
    if (t->kind == ltm::Term::Kind::Compound && t->name == "-" && t->args.size() == 1) {
      literal.negated = true;
      t = &t->args[0];
    }
    auto fail = [&](const std::string& why) { refuse(where, context, original, why); };
    if (has_variable(*t)) fail("an unbound variable (the schema's bindings did not reach it)");
    switch (t->kind) {
      case ltm::Term::Kind::String:
        if (t->name == "TRUE") {
          if (literal.negated) fail("\"TRUE\" cannot be negated");
          continue;  // the always-true literal adds nothing to the conjunction
        }
        if (t->name.empty()) fail("an empty name");
        literal.variable = t->name;
        break;
      case ltm::Term::Kind::Atom:
      case ltm::Term::Kind::Compound:
        if (t->kind == ltm::Term::Kind::Compound && t->args.size() == 2) {
          if (auto test = comparison(t->name)) {
            std::optional<double> constant = number(t->args[1]);
            if (!constant) fail("a comparison needs a number on its right");
            literal.test = *test;
            literal.constant = *constant;
            literal.variable = t->args[0].kind == ltm::Term::Kind::String ? t->args[0].name : t->args[0].to_text();
            break;
          }
        }
        literal.variable = t->to_text();
        break;
      case ltm::Term::Kind::Variable:  // refused above
      case ltm::Term::Kind::Integer:
      case ltm::Term::Kind::Float: fail("a number is no variable");
    }
    releaser.literals_.push_back(std::move(literal));
  }
  return releaser;
}

bool Releaser::holds(const Variables& wmv) const {
  for (const Literal& literal : literals_) {
    if (!literal.holds(wmv)) return false;
  }
  return true;
}

void Releaser::bind(Variables& wmv) {
  for (Literal& literal : literals_) literal.id = wmv.intern(literal.variable);
}

std::string Releaser::text() const {
  if (literals_.empty()) return "TRUE";
  std::string text;
  for (const Literal& literal : literals_) text += (text.empty() ? "" : ", ") + literal.text();
  return text;
}

}  // namespace saphari::wm
