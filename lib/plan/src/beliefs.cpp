#include "beliefs.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "saphari/htn/expression.hpp"

namespace saphari::plan::detail {

using htn::Formula;

BeliefTracker::BeliefTracker(const htn::Domain& domain, const htn::Problem& problem, const TypeTable& types,
                             const State& state)
    : domain_(domain), problem_(problem), types_(types), initial_(problem.init) {
  for (const htn::BeliefState& belief_state : problem.beliefs) {
    believers_.push_back(belief_state.agent);
    auto& learned = learned_.emplace_back();
    for (const htn::BeliefLiteral& literal : belief_state.literals) {
      State::Key k{literal.atom.predicate};
      k.insert(k.end(), literal.atom.arguments.begin(), literal.atom.arguments.end());
      learned[k] = literal.value == htn::BeliefLiteral::Value::True    ? Value::True
                   : literal.value == htn::BeliefLiteral::Value::False ? Value::False
                                                                       : Value::Unknown;
    }
  }
  perceive(state);
}

BeliefTracker::Value BeliefTracker::belief(std::size_t b, const State::Key& k) const {
  auto found = learned_[b].find(k);
  if (found != learned_[b].end()) return found->second;
  return initial_.contains(k) ? Value::True : Value::False;
}

State::Key BeliefTracker::key(const htn::Atom& atom, const Binding& binding) const {
  State::Key k{atom.predicate};
  for (const htn::Term& t : atom.arguments) k.push_back(t.is_variable() ? binding[t.index] : t.index);
  return k;
}

std::string BeliefTracker::show(const State::Key& k) const {
  std::string text = "(" + domain_.predicates[k[0]].name;
  for (std::size_t i = 1; i < k.size(); ++i) text += " " + problem_.objects[k[i]].name;
  return text + ")";
}

template <typename Visit>
void BeliefTracker::each_instance(const std::vector<htn::VariableIndex>& bound, std::size_t k,
                                  const Variables& variables, Binding& binding, const Visit& visit) const {
  if (k == bound.size()) {
    visit();
    return;
  }
  for (htn::ObjectId o : types_.objects(variables[bound[k]].type)) {
    binding[bound[k]] = o;
    each_instance(bound, k + 1, variables, binding, visit);
  }
  binding[bound[k]] = htn::none;
}

bool BeliefTracker::believes(std::size_t b, const Formula& formula, const Variables& variables, Binding& binding,
                             bool positive) const {
  auto value = [&](const htn::Term& t) { return t.is_variable() ? binding[t.index] : t.index; };
  switch (formula.kind) {
    case Formula::Kind::True: return positive;
    case Formula::Kind::Atom: return belief(b, key(formula.atom, binding)) == (positive ? Value::True : Value::False);
    case Formula::Kind::Equal: return (value(formula.left) == value(formula.right)) == positive;
    case Formula::Kind::Not: return believes(b, formula.children[0], variables, binding, !positive);
    case Formula::Kind::And:
    case Formula::Kind::Or: {
      bool all = (formula.kind == Formula::Kind::And) == positive;
      for (const Formula& child : formula.children) {
        if (believes(b, child, variables, binding, positive) != all) return !all;
      }
      return all;
    }
    case Formula::Kind::Imply:
      // (or (not A) B)
      if (positive) {
        return believes(b, formula.children[0], variables, binding, false) ||
               believes(b, formula.children[1], variables, binding, true);
      }
      return believes(b, formula.children[0], variables, binding, true) &&
             believes(b, formula.children[1], variables, binding, false);
    case Formula::Kind::Forall:
    case Formula::Kind::Exists: {
      bool all = (formula.kind == Formula::Kind::Forall) == positive;
      bool result = all;
      each_instance(formula.bound, 0, variables, binding, [&] {
        if (result == all && believes(b, formula.children[0], variables, binding, positive) != all) result = !all;
      });
      return result;
    }
  }
  return false;
}

std::string BeliefTracker::first_wrong(std::size_t b, const Formula& formula, const Variables& variables,
                                       Binding& binding, bool positive) const {
  switch (formula.kind) {
    case Formula::Kind::Atom: {
      State::Key k = key(formula.atom, binding);
      Value v = belief(b, k);
      if (v == (positive ? Value::True : Value::False)) return {};
      return v == Value::Unknown ? "does not know " + show(k)
             : v == Value::True  ? "believes " + show(k)
                                 : "believes not " + show(k);
    }
    case Formula::Kind::Not: return first_wrong(b, formula.children[0], variables, binding, !positive);
    case Formula::Kind::And:
    case Formula::Kind::Or:
    case Formula::Kind::Imply:
      for (const Formula& child : formula.children) {
        bool child_positive =
            formula.kind == Formula::Kind::Imply && &child == &formula.children[0] ? !positive : positive;
        if (believes(b, child, variables, binding, child_positive)) continue;
        std::string found = first_wrong(b, child, variables, binding, child_positive);
        if (!found.empty()) return found;
      }
      return {};
    case Formula::Kind::Forall:
    case Formula::Kind::Exists: {
      std::string found;
      each_instance(formula.bound, 0, variables, binding, [&] {
        if (found.empty() && !believes(b, formula.children[0], variables, binding, positive)) {
          found = first_wrong(b, formula.children[0], variables, binding, positive);
        }
      });
      return found;
    }
    default: return {};
  }
}

std::size_t BeliefTracker::believer(htn::ObjectId agent) const {
  auto found = std::find(believers_.begin(), believers_.end(), agent);
  return found == believers_.end() ? no_believer : static_cast<std::size_t>(found - believers_.begin());
}

std::string BeliefTracker::unbelieved(std::size_t b, const Formula& formula, const Variables& variables,
                                      Binding& binding) const {
  if (believes(b, formula, variables, binding, true)) return {};
  std::string why = first_wrong(b, formula, variables, binding, true);
  return fmt::format("{} {}", problem_.objects[believers_[b]].name,
                     why.empty() ? std::string("does not believe it holds") : why);
}

std::string BeliefTracker::unbelieved(const htn::Action& action, Binding& binding) const {
  if (action.communication) return {};
  std::vector<htn::ObjectId> arguments(binding.begin(), binding.begin() + action.parameter_count);
  for (htn::ObjectId agent : htn::action_actors(action, arguments)) {
    std::size_t b = believer(agent);
    if (b == no_believer) continue;
    if (std::string why = unbelieved(b, action.precondition, action.variables, binding); !why.empty()) return why;
  }
  return {};
}

void BeliefTracker::after(const htn::Action& action, Binding& binding, const State& now) {
  std::vector<htn::ObjectId> arguments(binding.begin(), binding.begin() + action.parameter_count);
  // The actors see the atoms their action's effects name, whether the effects changed them or not.
  std::vector<State::Key> changed;
  for (const htn::Effect& effect : action.effects) {
    each_instance(effect.bound, 0, action.variables, binding, [&] { changed.push_back(key(effect.atom, binding)); });
  }
  for (htn::ObjectId agent : htn::action_actors(action, arguments)) {
    auto found = std::find(believers_.begin(), believers_.end(), agent);
    if (found == believers_.end()) continue;
    auto b = static_cast<std::size_t>(found - believers_.begin());
    for (const State::Key& k : changed) learned_[b][k] = now.contains(k) ? Value::True : Value::False;
  }
  if (action.communication) {
    htn::ObjectId hearer = arguments[action.communication->hearer];
    htn::ObjectId about = arguments[action.communication->about];
    auto found = std::find(believers_.begin(), believers_.end(), hearer);
    if (found != believers_.end()) {
      auto b = static_cast<std::size_t>(found - believers_.begin());
      std::vector<State::Key> named;
      auto names = [&](const State::Key& k) { return std::find(k.begin() + 1, k.end(), about) != k.end(); };
      for (const State::Key& k : now.atoms()) {
        if (names(k)) named.push_back(k);
      }
      for (const State::Key& k : initial_.atoms()) {
        if (names(k)) named.push_back(k);
      }
      for (const auto& [k, v] : learned_[b]) {
        if (names(k)) named.push_back(k);
      }
      for (const State::Key& k : named) learned_[b][k] = now.contains(k) ? Value::True : Value::False;
    }
  }
  perceive(now);
}

void BeliefTracker::perceive(const State& now) {
  for (const htn::ObservationRule& rule : domain_.observations) {
    Binding binding(rule.variables.size(), htn::none);
    std::vector<htn::VariableIndex> others;
    for (htn::VariableIndex v = 0; v < rule.parameter_count; ++v) {
      if (v != rule.observer) others.push_back(v);
    }
    for (std::size_t b = 0; b < believers_.size(); ++b) {
      if (!types_.has_type(believers_[b], rule.variables[rule.observer].type)) continue;
      binding[rule.observer] = believers_[b];
      Evaluator evaluator(domain_, problem_, types_);
      each_instance(others, 0, rule.variables, binding, [&] {
        if (!evaluator.holds(rule.condition, rule.variables, binding, now)) return;
        State::Key k = key(rule.fact, binding);
        learned_[b][k] = now.contains(k) ? Value::True : Value::False;
      });
    }
  }
}

}  // namespace saphari::plan::detail
