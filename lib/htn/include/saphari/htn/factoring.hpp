#pragma once
/// Factoring a method's private parameters out of it, before grounding.
///
/// A parameter is private to a subtask when that subtask is the only place it appears: not in the method's
/// task, not in its precondition, not in another subtask. Ground, a method then has one instance per
/// combination of every subtask's private values, although each subtask's choice is independent of the
/// others': Woodworking's methods multiply to millions of instances this way. Factored, the subtask becomes
/// an auxiliary compound task over its other arguments, with one auxiliary method that binds the private
/// parameters and has the subtask as its only subtask. The choices then add instead of multiplying, and are
/// made later, when the subtask comes first, which loses no plan in a totally ordered network (nothing else
/// constrains them). A subtask is left alone when it is the only one with private parameters and names every
/// other parameter: factoring would not reduce the instances. The initial task network is factored the same way.
///
///     htn::FactoredModel factored = htn::factor_private_parameters(domain, problem);
///     htn::GroundModel ground = htn::ground(factored.domain, factored.problem);
///
/// Auxiliary tasks and methods are marked `auxiliary`: a plan shows the subtask in the auxiliary task's
/// place, so that it is a decomposition by the original domain's methods.

#include <cstddef>

#include "saphari/htn/model.hpp"

namespace saphari::htn {

struct FactoredModel {
  Domain domain;    ///< the original's types, predicates, actions and tasks with the same ids, then auxiliaries
  Problem problem;  ///< the original with its initial task network factored
  std::size_t auxiliary_methods = 0;
};

FactoredModel factor_private_parameters(const Domain& domain, const Problem& problem);

}  // namespace saphari::htn
