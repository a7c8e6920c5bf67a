#pragma once
/// The long-term memory (LTM) implied by an HTN domain: the Prolog clauses that wm-run loads (DESIGN §4,
/// Figure 12 of the seed), which it runs unchanged with the domain and a problem, and which a user may refine.
///
/// One `method(Name, Task, SubList) :- Body.` clause per method, the methods of a task being its alternatives
/// (wm-run follows the one a plan names); one `[SubTask, 1, Releaser]` per subtask, in the method's order, a
/// primitive subtask released by the fluent literals of its action's precondition, a compound one by
/// ["TRUE"]; the body binds the variables the task does not, through holds/1 from the method's precondition,
/// and by object/2 those no atom binds. One `primitive(Action).` per action, one `goal(Action, Variables).`
/// per action (its unconditional additions, or its deletions negated), one holds/1 clause per predicate, and
/// believes/2 for a domain with perspective taking. Atoms are working-memory variables by saphari/vocabulary:
///
///     % method deliver-handover
///     method('deliver-handover',deliver(C,H,L),[
///         [go(R,From),1,["TRUE"]],
///         [take(R,C,From),1,[R.at(From),C.at(From),free(R),-closed(From)]],
///         [go(R,L),1,["TRUE"]],
///         [handover(R,C,H),1,[C.R,free(H)]]]) :-
///         holds(at(C,From)),
///         object(R,robot).
///     goal(take(A,T,_L),[T.A]).
///     holds(holding(X1,X2)) :- wmv(X2.X1), object(X1,agent), object(X2,thing).
///
/// The file opens with the header line `% saphari-ltm 2 hatp-plan VERSION seed=N` and is meant for SWI-Prolog
/// in traditional mode, after its own `:- op(500, xfy, '.')` and `:- op(600, fx, '-')`. What a Prolog body
/// cannot say (forall, exists, or, imply) and the conditional effects are left out, each named in a comment.
///
///     hatp::write_ltm(out, domain, {.seed = 0});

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
