#include "terms.hpp"

namespace saphari::wm {

namespace {

const ltm::Term& resolve(const ltm::Term& t, const Bindings& b) {
  const ltm::Term* at = &t;
  while (at->kind == ltm::Term::Kind::Variable) {
    auto found = b.find(at->name);
    if (found == b.end()) break;
    at = &found->second;
  }
  return *at;
}

}  // namespace

bool unify(const ltm::Term& x, const ltm::Term& y, Bindings& b) {
  const ltm::Term& a = resolve(x, b);
  const ltm::Term& c = resolve(y, b);
  if (a.kind == ltm::Term::Kind::Variable) {
    if (c.kind == ltm::Term::Kind::Variable && c.name == a.name) return true;
    b[a.name] = c;
    return true;
  }
  if (c.kind == ltm::Term::Kind::Variable) {
    b[c.name] = a;
    return true;
  }
  if (a.kind != c.kind || a.name != c.name) return false;
  if (a.kind == ltm::Term::Kind::Integer) return a.integer == c.integer;
  if (a.kind == ltm::Term::Kind::Float) return a.real == c.real;
  if (a.args.size() != c.args.size()) return false;
  for (std::size_t i = 0; i < a.args.size(); ++i) {
    if (!unify(a.args[i], c.args[i], b)) return false;
  }
  return true;
}

ltm::Term substitute(const ltm::Term& t, const Bindings& b) {
  const ltm::Term& r = resolve(t, b);
  if (r.kind != ltm::Term::Kind::Compound) return r;
  ltm::Term out = r;
  for (ltm::Term& a : out.args) a = substitute(a, b);
  return out;
}

ltm::Term action_term(const std::string& name, const std::vector<std::string>& arguments) {
  std::vector<ltm::Term> args;
  for (const std::string& a : arguments) args.push_back(ltm::Term::atom(a));
  return ltm::Term::compound(name, std::move(args));
}

std::string atom_text(const ltm::Term& t) {
  if (t.kind == ltm::Term::Kind::Atom || t.kind == ltm::Term::Kind::String) return t.name;
  return t.to_text();
}

std::optional<double> number_of(const ltm::Term& t) {
  if (t.kind == ltm::Term::Kind::Integer) return double(t.integer);
  if (t.kind == ltm::Term::Kind::Float) return t.real;
  return std::nullopt;
}

}  // namespace saphari::wm
