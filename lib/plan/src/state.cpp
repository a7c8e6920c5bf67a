#include "state.hpp"

#include <fmt/format.h>

namespace saphari::plan::detail {

using htn::Formula;

State::State(const std::vector<htn::GroundAtom>& init) {
  atoms_.reserve(init.size() * 2 + 16);
  Key key;
  for (const htn::GroundAtom& atom : init) {
    key.assign(1, atom.predicate);
    key.insert(key.end(), atom.arguments.begin(), atom.arguments.end());
    atoms_.insert(key);
  }
}

std::size_t State::KeyHash::operator()(const Key& key) const noexcept {
  // FNV-1a over the 32-bit words, then a final mix so that the low bits spread well.
  std::uint64_t hash = 1469598103934665603ull;
  for (std::uint32_t word : key) {
    hash ^= word;
    hash *= 1099511628211ull;
  }
  hash ^= hash >> 29;
  hash *= 0xbf58476d1ce4e5b9ull;
  hash ^= hash >> 32;
  return static_cast<std::size_t>(hash);
}

TypeTable::TypeTable(const htn::Domain& domain, const htn::Problem& problem)
    : member_(domain.types.size(), std::vector<char>(problem.objects.size(), 0)), objects_(domain.types.size()) {
  for (htn::TypeId t = 0; t < domain.types.size(); ++t) {
    for (htn::ObjectId o = 0; o < problem.objects.size(); ++o) {
      if (htn::has_type(domain, problem, o, t)) {
        member_[t][o] = 1;
        objects_[t].push_back(o);
      }
    }
  }
}

const State::Key& Evaluator::key(const htn::Atom& atom, const Binding& binding) const {
  key_.assign(1, atom.predicate);
  for (const htn::Term& term : atom.arguments) key_.push_back(value(term, binding));
  return key_;
}

template <typename Visit>
bool Evaluator::each_instance(const std::vector<htn::VariableIndex>& bound, std::size_t k, const Variables& variables,
                              Binding& binding, const Visit& visit) const {
  if (k == bound.size()) return visit();
  htn::VariableIndex v = bound[k];
  htn::ObjectId saved = binding[v];
  bool finished = true;
  for (htn::ObjectId o : types_.objects(variables[v].type)) {
    binding[v] = o;
    if (!each_instance(bound, k + 1, variables, binding, visit)) {
      finished = false;
      break;
    }
  }
  binding[v] = saved;
  return finished;
}

bool Evaluator::holds(const Formula& formula, const Variables& variables, Binding& binding, const State& state) const {
  switch (formula.kind) {
    case Formula::Kind::True: return true;
    case Formula::Kind::Atom: return state.contains(key(formula.atom, binding));
    case Formula::Kind::Equal: return value(formula.left, binding) == value(formula.right, binding);
    case Formula::Kind::Not: return !holds(formula.children[0], variables, binding, state);
    case Formula::Kind::And:
      for (const Formula& child : formula.children) {
        if (!holds(child, variables, binding, state)) return false;
      }
      return true;
    case Formula::Kind::Or:
      for (const Formula& child : formula.children) {
        if (holds(child, variables, binding, state)) return true;
      }
      return false;
    case Formula::Kind::Imply:
      return !holds(formula.children[0], variables, binding, state) ||
             holds(formula.children[1], variables, binding, state);
    case Formula::Kind::Forall:
      return each_instance(formula.bound, 0, variables, binding,
                           [&] { return holds(formula.children[0], variables, binding, state); });
    case Formula::Kind::Exists:
      return !each_instance(formula.bound, 0, variables, binding,
                            [&] { return !holds(formula.children[0], variables, binding, state); });
  }
  return false;
}

std::string Evaluator::culprit(const Formula& formula, const Variables& variables, Binding& binding,
                               const State& state) const {
  switch (formula.kind) {
    case Formula::Kind::And:
      for (const Formula& child : formula.children) {
        if (!holds(child, variables, binding, state)) return culprit(child, variables, binding, state);
      }
      break;
    case Formula::Kind::Imply:
      if (holds(formula.children[0], variables, binding, state)) {
        return culprit(formula.children[1], variables, binding, state);
      }
      break;
    case Formula::Kind::Forall: {
      std::string found;
      each_instance(formula.bound, 0, variables, binding, [&] {
        if (holds(formula.children[0], variables, binding, state)) return true;
        found = culprit(formula.children[0], variables, binding, state);
        return false;
      });
      if (!found.empty()) return found;
      break;
    }
    default: break;
  }
  return show(formula, variables, binding);
}

std::string Evaluator::show(const htn::Term& term, const Variables& variables, const Binding& binding) const {
  if (!term.is_variable()) return problem_.objects[term.index].name;
  if (term.index < binding.size() && binding[term.index] != htn::none)
    return problem_.objects[binding[term.index]].name;
  return variables[term.index].name;
}

std::string Evaluator::show(const Formula& formula, const Variables& variables, const Binding& binding) const {
  auto children = [&](std::string_view head) {
    // Appended piece by piece: GCC 12 at -O3 warns of a false overlap in " " + std::string&& (bug 105329).
    std::string text = fmt::format("({}", head);
    for (const Formula& child : formula.children) {
      text += ' ';
      text += show(child, variables, binding);
    }
    return text + ")";
  };
  switch (formula.kind) {
    case Formula::Kind::True: return "()";
    case Formula::Kind::Atom: {
      std::string text = "(" + domain_.predicates[formula.atom.predicate].name;
      for (const htn::Term& term : formula.atom.arguments) {
        text += ' ';
        text += show(term, variables, binding);
      }
      return text + ")";
    }
    case Formula::Kind::Equal:
      return fmt::format("(= {} {})", show(formula.left, variables, binding), show(formula.right, variables, binding));
    case Formula::Kind::Not: return children("not");
    case Formula::Kind::And: return children("and");
    case Formula::Kind::Or: return children("or");
    case Formula::Kind::Imply: return children("imply");
    case Formula::Kind::Forall:
    case Formula::Kind::Exists: {
      std::string text = formula.kind == Formula::Kind::Forall ? "(forall (" : "(exists (";
      for (std::size_t i = 0; i < formula.bound.size(); ++i) {
        const htn::Variable& v = variables[formula.bound[i]];
        text += fmt::format("{}{} - {}", i == 0 ? "" : " ", v.name, domain_.types[v.type].name);
      }
      return text + ") " + show(formula.children[0], variables, binding) + ")";
    }
  }
  return "()";
}

void Evaluator::apply(const htn::Action& action, Binding& binding, State& state) const {
  std::vector<State::Key> deletes, adds;
  for (const htn::Effect& effect : action.effects) {
    each_instance(effect.bound, 0, action.variables, binding, [&] {
      if (holds(effect.condition, action.variables, binding, state)) {
        (effect.negative ? deletes : adds).push_back(key(effect.atom, binding));
      }
      return true;
    });
  }
  for (const State::Key& k : deletes) state.erase(k);
  for (const State::Key& k : adds) state.insert(k);
}

}  // namespace saphari::plan::detail
