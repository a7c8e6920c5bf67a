#pragma once
/// Numeric expressions of the HATP extensions (action costs and durations) evaluated for one binding.
///
/// Function values come from the problem's `:init`; a FunctionTable indexes them once, so that evaluating an
/// expression for every ground action costs a hash lookup per function term.
///
///     htn::FunctionTable functions(domain, problem);
///     double cost = htn::action_cost(domain, functions, action, arguments);
///
/// An expression whose function value the problem does not give is bad input: core::InputError at the
/// problem's `:init`, naming the missing value and the ground action that needs it, with a note at the term in
/// the domain. A division by zero, or a cost or duration below zero, is bad input at the expression, naming the
/// ground action.

#include <unordered_map>
#include <vector>

#include "saphari/htn/model.hpp"

namespace saphari::htn {

class FunctionTable {
 public:
  FunctionTable(const Domain& domain, const Problem& problem);
  /// The value of f(arguments); none when the problem does not give it.
  std::optional<double> value(FunctionId function, const std::vector<ObjectId>& arguments) const;
  const Domain& domain() const { return domain_; }
  const Problem& problem() const { return problem_; }

 private:
  struct KeyHash {
    std::size_t operator()(const std::vector<std::uint32_t>& key) const noexcept;
  };
  const Domain& domain_;
  const Problem& problem_;
  std::unordered_map<std::vector<std::uint32_t>, double, KeyHash> values_;  // key: function, then arguments
};

/// The value of `expression` with the schema's variables (`variables`) bound by `binding` (VariableIndex ->
/// object). `what` names the instance in diagnostics, e.g. "the cost of (move r1 a b)".
double evaluate(const Expression& expression, const std::vector<Variable>& variables,
                const std::vector<ObjectId>& binding, const FunctionTable& functions, const std::string& what);

/// Whether some action's cost or duration reads a function value of the problem.
bool reads_function_values(const Domain& domain);

/// An action's cost for its arguments: its `increase (total-cost)` expression, or the default (0 in a domain
/// with `:action-costs`, 1 otherwise). Never negative.
double action_cost(const FunctionTable& functions, const Action& action, const std::vector<ObjectId>& arguments);

/// An action's duration for its arguments: its `:duration` expression, or 1. Never negative.
double action_duration(const FunctionTable& functions, const Action& action, const std::vector<ObjectId>& arguments);

/// The objects doing an action with these arguments (its actors' values), in the order of `Action::actors`.
std::vector<ObjectId> action_actors(const Action& action, const std::vector<ObjectId>& arguments);

/// Every agent of the problem (objects of the domain's `agent` type or a subtype), in id order; empty when the
/// domain declares no agents.
std::vector<ObjectId> agents_of(const Domain& domain, const Problem& problem);

}  // namespace saphari::htn
