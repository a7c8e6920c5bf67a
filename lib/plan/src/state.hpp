#pragma once
// The ground layer of the validator: states as hashed sets of ground atoms, the objects of each type, and
// formula evaluation over the lifted model. Private to lib/plan; it shares nothing with the planner.

#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

#include "saphari/htn/model.hpp"

namespace saphari::plan::detail {

/// Values of a schema's variables by VariableIndex; htn::none when unbound.
using Binding = std::vector<htn::ObjectId>;

/// A set of ground atoms. A key is the predicate followed by the arguments.
class State {
 public:
  using Key = std::vector<std::uint32_t>;
  /// Also for other maps keyed by atoms (the stream analysis tracks each atom's readers and writer).
  struct KeyHash {
    std::size_t operator()(const Key& key) const noexcept;
  };

  explicit State(const std::vector<htn::GroundAtom>& init);
  bool contains(const Key& key) const { return atoms_.contains(key); }
  void insert(const Key& key) { atoms_.insert(key); }
  void erase(const Key& key) { atoms_.erase(key); }
  std::size_t size() const { return atoms_.size(); }
  const std::unordered_set<Key, KeyHash>& atoms() const { return atoms_; }

 private:
  std::unordered_set<Key, KeyHash> atoms_;
};

/// The objects of every type, computed once (the model walks the type hierarchy per query).
class TypeTable {
 public:
  TypeTable(const htn::Domain& domain, const htn::Problem& problem);
  bool has_type(htn::ObjectId object, htn::TypeId type) const { return member_[type][object] != 0; }
  const std::vector<htn::ObjectId>& objects(htn::TypeId type) const { return objects_[type]; }

 private:
  std::vector<std::vector<char>> member_;
  std::vector<std::vector<htn::ObjectId>> objects_;
};

/// A formula's context: the variable table of its schema (action, method, task network or goal).
using Variables = std::vector<htn::Variable>;

/// Evaluates formulas and applies effects in a state. Formulas nest only as deep as the HDDL reader
/// allows, so evaluation recurses over the formula; nothing here recurses over the plan.
class Evaluator {
 public:
  Evaluator(const htn::Domain& domain, const htn::Problem& problem, const TypeTable& types)
      : domain_(domain), problem_(problem), types_(types) {}

  static htn::ObjectId value(const htn::Term& term, const Binding& binding) {
    return term.is_variable() ? binding[term.index] : term.index;
  }

  /// Whether `formula` holds in `state`, its free variables bound by `binding` (left as it was).
  bool holds(const htn::Formula& formula, const Variables& variables, Binding& binding, const State& state) const;

  /// For a formula that does not hold: the smallest part that shows why, with bound variables replaced by
  /// their objects: the first false conjunct, the first false instance of a `forall`, the consequent of a
  /// false `imply`, a false literal; otherwise the formula itself.
  std::string culprit(const htn::Formula& formula, const Variables& variables, Binding& binding,
                      const State& state) const;

  /// A formula as HDDL text, bound variables replaced by their objects.
  std::string show(const htn::Formula& formula, const Variables& variables, const Binding& binding) const;
  std::string show(const htn::Term& term, const Variables& variables, const Binding& binding) const;

  /// Applies an action's effects: every condition is evaluated in the state before the action, then the
  /// deletes are applied, then the adds.
  void apply(const htn::Action& action, Binding& binding, State& state) const;

 private:
  // Calls visit() for every instance of the variables bound[k...] over the objects of their types, until
  // visit() returns false; returns false when it stopped early.
  template <typename Visit>
  bool each_instance(const std::vector<htn::VariableIndex>& bound, std::size_t k, const Variables& variables,
                     Binding& binding, const Visit& visit) const;

  // The key of a ground atom, in a buffer reused so that looking an atom up does not allocate.
  const State::Key& key(const htn::Atom& atom, const Binding& binding) const;

  const htn::Domain& domain_;
  const htn::Problem& problem_;
  const TypeTable& types_;
  mutable State::Key key_;
};

}  // namespace saphari::plan::detail
