#pragma once
// Terms of the LTM as the executive matches them: unification of a schema's sub-schemata with a plan's
// subtasks (variables by name, no occurs check: LTM terms are small and acyclic), substitution, and the
// term of a plan action.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "saphari/ltm/term.hpp"

namespace saphari::wm {

using Bindings = std::map<std::string, ltm::Term>;

/// Unifies x and y under `bindings`, extending them; false (bindings partly extended) when they do not unify.
bool unify(const ltm::Term& x, const ltm::Term& y, Bindings& bindings);
/// `t` with its bound variables replaced by their values.
ltm::Term substitute(const ltm::Term& t, const Bindings& bindings);
/// name(a1, ..., an) with atoms for arguments: a plan action or task as an LTM instance.
ltm::Term action_term(const std::string& name, const std::vector<std::string>& arguments);
/// An atom's or string's text, any other term's LTM text.
std::string atom_text(const ltm::Term& t);
std::optional<double> number_of(const ltm::Term& t);

}  // namespace saphari::wm
