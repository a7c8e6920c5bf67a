#pragma once
/// The one mapping between a domain's atoms and the working-memory variables (WMV) that situation assessment
/// writes and that releasers, goals, holds/1 and believes/2 read. Everyone who turns an HDDL atom into a
/// variable or back goes through here: hatp-plan --emit-ltm (releasers from preconditions, goals from
/// effects, holds/1), --emit-world, the world's domain actions (their effects become facts) and the
/// executive's replanning (the state from the variables).
///
/// A variable is spelled `subject.property(arguments)` as the world names its facts (`cup1.at(counter)`,
/// `cup1.robot1`, `poured(cup1)`), the subject and the arguments possibly empty. Three rules, by the
/// predicate's name and arity alone, so that a user's own predicates need no declaration:
///
///     (holding A O)   <=>  O.A           the world's "agent A holds object O"
///     (at X L)        <=>  X.at(L)       X (agent or object) is at location L
///     (p a1 ... an)   <=>  p(a1,...,an)  any other predicate; `p` alone for n = 0
///
///     vocabulary::Variable v = vocabulary::variable_of("holding", {"robot1", "cup1"});   // cup1.robot1
///     std::optional<htn::GroundAtom> a = vocabulary::atom_of(v, domain, problem);     // (holding robot1 cup1)
///
/// The inverse is typed: `X.Y` reads as (holding Y X) only when the domain has holding/2 and Y and X are of
/// its parameter types, so the world's other facts of that shape (`L.O`: O lies at L) read as no atom.
/// Deliberately not here: what the world does with a variable (lib/world decides which are geometry) and
/// how a variable prints in Prolog (lib/wm and lib/hatp quote names as the LTM's syntax needs).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "saphari/htn/model.hpp"

namespace saphari::vocabulary {

/// A working-memory variable as parts: `subject.property(arguments)`; an empty subject is left out.
struct Variable {
  std::string subject;
  std::string property;
  std::vector<std::string> arguments;
  friend bool operator==(const Variable&, const Variable&) = default;
};

/// Which rule spells a predicate's atoms.
enum class Rule {
  Holding,  ///< (holding A O) <=> O.A
  At,       ///< (at X L) <=> X.at(L)
  Plain,    ///< (p a1 ... an) <=> p(a1,...,an)
};

/// The rule for a predicate of this name and arity.
Rule rule_of(std::string_view predicate, std::size_t arity);

/// The variable of the atom (predicate arguments...). The arguments may be placeholders (a lifted atom): they
/// are put where the rule puts them.
Variable variable_of(std::string_view predicate, const std::vector<std::string>& arguments);

/// The variable of a ground atom of `problem`.
Variable variable_of(const htn::Domain& domain, const htn::Problem& problem, const htn::GroundAtom& atom);

/// The atom of `problem` that `variable` spells, if any: its predicate is the domain's, its names are objects of
/// the problem of the predicate's parameter types.
std::optional<htn::GroundAtom> atom_of(const Variable& variable, const htn::Domain& domain,
                                       const htn::Problem& problem);

/// The variable as plain text, `subject.property(a,b)`, names unquoted, as the world file's `when` conditions
/// spell facts.
std::string plain_text(const Variable& variable);

}  // namespace saphari::vocabulary
