#pragma once
/// The long-term memory (LTM) implied by an HTN domain: the Prolog schemata that wm-run loads (DESIGN §4,
/// Figure 12 of the seed), written as a draft for a user to refine by hand.
///
/// One `schema(Task, SubList) :- Body.` clause per method, the methods of a task being its alternatives; one
/// `[SubTask, 1, ["TRUE"]]` per subtask, in the method's order, with emphasis 1 and the always-true releaser
/// for the user to tune; the body binds the variables the task does not, from the method's precondition.
/// One `primitive(Action).` fact per action and one `goal(Action, Atoms).` per action, its unconditional adds:
///
///     % method clean-slot-by
///     schema('clean-slot'(S),[
///         ['go-to'(A,L),1,["TRUE"]],
///         [clean(A,S,L),1,["TRUE"]]]) :-
///         at(S,L),
///         reachable(A,L).
///     primitive(clean(_A,_S,_L)).
///     goal(clean(_A,S,_L),[cleaned(S)]).
///
/// The file opens with the header line `% saphari-ltm 1 hatp-plan VERSION seed=N` and is meant for SWI-Prolog
/// in traditional mode, after its own `:- op(500, xfy, '.')` and `:- op(600, fx, '-')`. What a Prolog body
/// cannot say (forall, exists, or, imply) and the conditional effects are left out, each named in a comment.
///
///     hatp::write_ltm(out, domain, {.seed = 0});
///
/// It does not check that the LTM is complete: the bodies call the domain's predicates, which the user
/// defines (or maps to working-memory variables) when refining.

#include <cstdint>
#include <ostream>
#include <string_view>

#include "saphari/htn/model.hpp"

namespace saphari::hatp {

/// The format name and version in the LTM file's header line.
inline constexpr std::string_view ltm_format = "saphari-ltm";
inline constexpr int ltm_format_version = 2;

struct LtmOptions {
  std::uint64_t seed = 0;  ///< recorded in the header line; nothing is random
};

/// Writes the LTM of `domain`, which is the domain as read: its auxiliary methods (htn/factoring.hpp) are left
/// out, but the subtasks of the others are written as they are. Same domain and options, same bytes. The
/// comment that names the source gives the domain's name and the base name of its file, nothing
/// machine-specific.
void write_ltm(std::ostream& out, const htn::Domain& domain, const LtmOptions& options = {});

}  // namespace saphari::hatp
