#pragma once
// The validator's own account of the agents' beliefs (HATP perspective taking), on the lifted model: it
// shares nothing with htn::compile_beliefs, which the planner uses.
//
// A believer (an agent with a belief state in the problem) believes, of every ground atom, that it holds,
// that it does not, or nothing. It starts believing the initial state but for its belief state's literals;
// it then learns the truth of an atom when its own action changes it, when a perception rule's condition
// holds in the true state (the initial one too), and when a communication action tells it about an object
// the atom names.

#include <string>
#include <unordered_map>
#include <vector>

#include "state.hpp"

namespace saphari::plan::detail {

class BeliefTracker {
 public:
  /// The believers' beliefs in the initial state `state`.
  BeliefTracker(const htn::Domain& domain, const htn::Problem& problem, const TypeTable& types, const State& state);

  bool active() const { return !believers_.empty(); }

  /// For an action about to be done (its precondition holding in the true state): empty when every believer
  /// among its actors believes its precondition, else why not, e.g. "human1 believes not (at bottle shelf)".
  /// Communication actions need no belief.
  std::string unbelieved(const htn::Action& action, Binding& binding) const;

  static constexpr std::size_t no_believer = static_cast<std::size_t>(-1);
  /// The index of `agent` among the believers, no_believer when it has no belief state.
  std::size_t believer(htn::ObjectId agent) const;
  /// Whether believer b believes `formula`, its free variables bound by `binding` (left as it was).
  bool believes(std::size_t b, const htn::Formula& formula, const Variables& variables, Binding& binding) const {
    return believes(b, formula, variables, binding, true);
  }
  /// For a formula believer b does not believe: why not, as unbelieved() says it.
  std::string unbelieved(std::size_t b, const htn::Formula& formula, const Variables& variables,
                         Binding& binding) const;

  /// After the action, in the state `now` it left: what its actors saw of the atoms its effects name, what the
  /// perception rules show, and what a communication action told.
  void after(const htn::Action& action, Binding& binding, const State& now);

 private:
  enum class Value : std::uint8_t { True, False, Unknown };
  Value belief(std::size_t b, const State::Key& key) const;
  // Whether believer b believes the formula (positive) or its negation.
  bool believes(std::size_t b, const htn::Formula& formula, const Variables& variables, Binding& binding,
                bool positive) const;
  // The first atom of the formula that b believes other than the formula needs, shown as HDDL.
  std::string first_wrong(std::size_t b, const htn::Formula& formula, const Variables& variables, Binding& binding,
                          bool positive) const;
  void perceive(const State& now);
  template <typename Visit>
  void each_instance(const std::vector<htn::VariableIndex>& bound, std::size_t k, const Variables& variables,
                     Binding& binding, const Visit& visit) const;
  State::Key key(const htn::Atom& atom, const Binding& binding) const;
  std::string show(const State::Key& key) const;

  const htn::Domain& domain_;
  const htn::Problem& problem_;
  const TypeTable& types_;
  State initial_;
  std::vector<htn::ObjectId> believers_;
  std::vector<std::unordered_map<State::Key, Value, State::KeyHash>> learned_;  // per believer: what it learned
};

}  // namespace saphari::plan::detail
