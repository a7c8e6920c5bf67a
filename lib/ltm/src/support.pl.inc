R"PROLOG(
:- module(saphari_ltm, []).

% The loader and query driver of lib/ltm, read in traditional mode with the LTM operators.
% Each ltm::Memory has a module ltm_N of its own; its clauses are asserted, never consulted, so two
% memories loading the same file do not share clauses. schema/2, method/3 and goal/2 clauses are stored as
% '$ltm_schema'(Instance, List, Names, Pos) ('$ltm_method'(Name, Instance, List, Names, Pos), '$ltm_goal'/4)
% with the clause's variable names and position, and every
% goal of their bodies is wrapped so that an exception names the clause.
%
% A memory is sandboxed unless it trusts its files (ltm_trusted/1): every clause's body is checked by SWI-Prolog's
% library(sandbox) before it is asserted, and its directives may only declare. See ltm_check_clause/3.

:- use_module(library(sandbox), [safe_goal/1]).

% A memory's module: a spare one that an earlier memory left clean, or a new ltm_N. A module cannot be deleted,
% so without reuse every memory would keep its module's tables for the rest of the process.
:- dynamic ltm_spare_module/1.

:- dynamic ltm_trusted/1.

ltm_new_module(M, Trust) :-
    (   retract(ltm_spare_module(M))
    ->  true
    ;   flag(saphari_ltm_modules, N, N+1),
        atom_concat(ltm_, N, M)
    ),
    (   Trust == trusted
    ->  assertz(ltm_trusted(M))
    ;   true
    ),
    set_prolog_flag(M:double_quotes, string),
    set_prolog_flag(M:unknown, error),
    dynamic(M:('$ltm_schema'/4)),
    dynamic(M:('$ltm_method'/5)),
    dynamic(M:('$ltm_goal'/4)),
    dynamic(M:(primitive/1)),
    % What the executive tells the LTM (set_facts): known before it first does, so that a body reading them
    % fails instead of throwing.
    dynamic(M:(wmv/1)),
    dynamic(M:(object/2)),
    dynamic(M:(init/1)),
    % A method(Name, Task, List) clause is a schema of Task too, ahead of the schema/2 clauses; its head alone
    % (without running its body) is what a plan that names the method asks for.
    assertz(M:('$ltm_schema'(I, L, Names, Pos) :- '$ltm_method'(_, I, L, Names, Pos))),
    % (Not N, which holds the module's number here.)
    assertz(M:('$ltm_method_head'(Name-I, L, Names, Pos) :- clause('$ltm_method'(Name, I, L, Names, Pos), _))),
    % Every schema/2, method/3 and goal/2 clause as written, its body not run, for wm-run --check.
    assertz(M:('$ltm_head'(schema-I, L, Names, Pos) :-
                   clause('$ltm_schema'(I, L, Names, Pos), B), B \= '$ltm_method'(_, _, _, _, _))),
    assertz(M:('$ltm_head'(method-I, L, Names, Pos) :- clause('$ltm_method'(_, I, L, Names, Pos), _))),
    assertz(M:('$ltm_head'(goal-I, L, Names, Pos) :- clause('$ltm_goal'(I, L, Names, Pos), _))),
    assertz(M:(schema(I, L) :- '$ltm_schema'(I, L, _, _))),
    assertz(M:(method(Name, I, L) :- '$ltm_method'(Name, I, L, _, _))),
    assertz(M:(goal(I, L) :- '$ltm_goal'(I, L, _, _))).

% Forgets everything a memory defined: its module's own predicates are abolished, its own operators removed. The
% module is spared for the next memory only when nothing else of this one is left in it: an import (use_module,
% an autoloaded library predicate) or an operator it hid would change how the next memory's files read and run.
% A trusted memory's module is never spared: its directives may have changed it in ways not looked for here.
ltm_drop_module(M) :-
    forall(( current_predicate(M:Name/Arity),
             functor(H, Name, Arity),
             \+ predicate_property(M:H, imported_from(_)) ),
           catch(abolish(M:Name/Arity), _, true)),
    forall(ltm_own_op(M, _, Type, Op), catch(op(0, Type, M:Op), _, true)),
    (   retract(ltm_trusted(M))
    ->  true
    ;   ltm_left_clean(M)
    ->  assertz(ltm_spare_module(M))
    ;   true
    ).

ltm_left_clean(M) :-
    \+ ( current_predicate(M:Name/Arity),
         functor(H, Name, Arity),
         predicate_property(M:H, imported_from(_)) ),
    \+ ltm_own_op(M, _, _, _),
    \+ ( current_op(P, T, user:Op), \+ current_op(P, T, M:Op) ).

ltm_own_op(M, P, T, Op) :- current_op(P, T, M:Op), \+ current_op(P, T, user:Op).

% The initialization/1,2 goals of a trusted file, run once its clauses are in, as consult/1 runs them.
:- dynamic ltm_pending_initialization/3.

ltm_load_text(M, Text, File) :-
    retractall(ltm_pending_initialization(M, _, _)),
    catch(setup_call_cleanup(open_string(Text, S),
                             ltm_load_terms(M, S, File, [], Refs),
                             close(S)),
          E,
          (retractall(ltm_pending_initialization(M, _, _)), throw(E))),
    findall(G-Pos, retract(ltm_pending_initialization(M, G, Pos)), Initializations),
    catch(forall(member(G-pos(_, Line, Col), Initializations), ltm_initialize(M, G, Line, Col)),
          E2,
          (ltm_erase(Refs), throw(E2))).

ltm_initialize(M, G, Line, Col) :-
    (   catch(M:G, E, ltm_load_error(Line, Col, E))
    ->  true
    ;   ltm_goal_text(G, Text),
        format(string(Msg), 'initialization goal failed: ~w', [Text]),
        throw(ltm_error(Line, Col, Msg))
    ).

ltm_load_terms(M, S, File, Refs0, Refs) :-
    catch(ltm_read(M, S, Term, Names, Line, Col), E, (ltm_erase(Refs0), throw(E))),
    (   Term == end_of_file
    ->  Refs = Refs0
    ;   ltm_deep(Term, 1000)
    ->  ltm_erase(Refs0),
        throw(ltm_error(Line, Col, 'nesting deeper than 1000 levels'))
    ;   catch(ltm_handle(M, Term, Names, pos(File, Line, Col), Refs0, Refs1), E2,
              (ltm_erase(Refs0), throw(E2))),
        ltm_load_terms(M, S, File, Refs1, Refs)
    ).

% True when Term nests deeper than Max levels. SWI-Prolog compiles and writes terms by recursion on the C stack,
% which the embedded engine does not guard (see memory.cpp); this walk is on Prolog's own stacks and stops at Max.
% A list's elements are siblings, one level below the list: its n cells are nested '.'/2 terms, but SWI-Prolog
% (assertz, findall, write) and lib/ltm (memory.cpp, term.hpp) follow a tail in a loop, and a schema of 10,000
% sub-schemata is a list of 10,000 cells. In traditional mode X.a.b is the same chain of cells, walked alike.
ltm_deep(Term, Max) :- \+ ltm_within(Term, Max).

ltm_within(T, D) :-
    (   compound(T)
    ->  D > 0,
        D1 is D - 1,
        (   compound_name_arity(T, '.', 2)
        ->  arg(1, T, Head),
            ltm_within(Head, D1),
            arg(2, T, Tail),
            ltm_within(Tail, D)  % the next cell, at the list's own level (a last call: no stack)
        ;   compound_name_arity(T, _, N),
            ltm_args_within(N, T, D1)
        )
    ;   true
    ).

ltm_args_within(0, _, _) :- !.
ltm_args_within(I, T, D) :- arg(I, T, A), ltm_within(A, D), I1 is I - 1, ltm_args_within(I1, T, D).

ltm_erase(Refs) :- forall(member(R, Refs), erase(R)).

ltm_read(M, S, Term, Names, Line, Col) :-
    catch(read_term(S, Term, [module(M), syntax_errors(error), variable_names(Names), term_position(P)]),
          error(syntax_error(What), Ctx),
          ltm_syntax_error(What, Ctx)),
    (   Term == end_of_file
    ->  Line = 0, Col = 0
    ;   stream_position_data(line_count, P, Line),
        stream_position_data(line_position, P, Col0),
        Col is Col0 + 1
    ).

ltm_syntax_error(What, Ctx) :-
    (   Ctx = stream(_, Line, LinePos, _) -> true
    ;   Ctx = file(_, Line, LinePos, _) -> true
    ;   Line = 0, LinePos = -1
    ),
    Col is LinePos + 1,
    message_to_string(error(syntax_error(What), _), S0),
    (   sub_string(S0, 0, _, After, 'Syntax error: ')
    ->  sub_string(S0, _, After, 0, S1)
    ;   S1 = S0
    ),
    ltm_lower_first(S1, S2),
    string_concat('syntax error: ', S2, Msg),
    throw(ltm_error(Line, Col, Msg)).

ltm_handle(M, (:- Goal), _, Pos, Refs, Refs) :- !, ltm_directive(M, Goal, Pos).
ltm_handle(M, (?- Goal), _, Pos, Refs, Refs) :- !, ltm_directive(M, Goal, Pos).
ltm_handle(M, Term, Names, Pos, Refs0, Refs) :-
    Pos = pos(_, Line, Col),
    catch(M:expand_term(Term, Expanded), E, ltm_load_error(Line, Col, E)),
    (   is_list(Expanded) -> Clauses = Expanded ; Clauses = [Expanded] ),
    ltm_add_all(Clauses, M, Names, Pos, Refs0, Refs).

ltm_add_all([], _, _, _, Refs, Refs).
ltm_add_all([C|Cs], M, Names, Pos, Refs0, Refs) :-
    ltm_check_clause(M, C, Pos),
    ltm_stored(C, M, Names, Pos, Stored),
    Pos = pos(_, Line, Col),
    catch(assertz(M:Stored, Ref), E, ltm_load_error(Line, Col, E)),
    ltm_add_all(Cs, M, Names, Pos, [Ref|Refs0], Refs).

ltm_stored((H :- B), M, Names, Pos, Stored) :- !, ltm_stored(H, B, M, Names, Pos, Stored).
ltm_stored(H, M, Names, Pos, Stored) :- ltm_stored(H, true, M, Names, Pos, Stored).

ltm_stored(H, B, M, Names, Pos, Stored) :-
    (   nonvar(H), H = _:_
    ->  % Asserted as written, it would land in another module: user's hooks, another memory's clauses.
        Pos = pos(_, Line, Col),
        ltm_goal_text(H, Text),
        format(string(Msg), 'a clause may not name a module: ~w', [Text]),
        throw(ltm_error(Line, Col, Msg))
    ;   nonvar(H), H = schema(I, L)
    ->  ltm_wrap(B, M, Pos, WB), Stored = ('$ltm_schema'(I, L, Names, Pos) :- WB)
    ;   nonvar(H), H = method(N, I, L)
    ->  ltm_wrap(B, M, Pos, WB), Stored = ('$ltm_method'(N, I, L, Names, Pos) :- WB)
    ;   nonvar(H), H = goal(I, L)
    ->  ltm_wrap(B, M, Pos, WB), Stored = ('$ltm_goal'(I, L, Names, Pos) :- WB)
    ;   Stored = (H :- B)
    ).

% Control constructs stay (a cut keeps its meaning); every other goal runs under catch/3.
ltm_wrap(G, M, Pos, saphari_ltm:ltm_call(M:G, Pos)) :- var(G), !.
ltm_wrap(true, _, _, true) :- !.
ltm_wrap(!, _, _, !) :- !.
ltm_wrap((A, B), M, Pos, (WA, WB)) :- !, ltm_wrap(A, M, Pos, WA), ltm_wrap(B, M, Pos, WB).
ltm_wrap((A ; B), M, Pos, (WA ; WB)) :- !, ltm_wrap(A, M, Pos, WA), ltm_wrap(B, M, Pos, WB).
ltm_wrap((A -> B), M, Pos, (WA -> WB)) :- !, ltm_wrap(A, M, Pos, WA), ltm_wrap(B, M, Pos, WB).
ltm_wrap((A *-> B), M, Pos, (WA *-> WB)) :- !, ltm_wrap(A, M, Pos, WA), ltm_wrap(B, M, Pos, WB).
ltm_wrap(\+ A, M, Pos, \+ WA) :- !, ltm_wrap(A, M, Pos, WA).
ltm_wrap(G, M, Pos, saphari_ltm:ltm_call(M:G, Pos)).

% The sandbox. A clause of a sandboxed memory is asserted only when library(sandbox)'s safe_goal/1 finds its body
% safe: every predicate it can reach is one the library lists as safe (no shell/1, halt/0, open/3, assert of a
% rule, ...) and no goal is left unknown until it runs (call(G) of an unbound G). Checking each clause once, as it
% is loaded, is sound with one rule added to the library's (ltm_own_predicate/2): a call of a predicate of the
% memory's own module is safe, because every clause that module can hold was checked the same way when it came in
% (set_facts/4 adds only facts, and the sandbox lets a body assert only facts). So a query never needs checking:
% the goal of wm-run's every WM expansion (schema/2) costs nothing more. A predicate of the module that is not
% defined yet counts as its own (a later clause or file defines it, or calling it raises an existence error),
% unless a library defines it, which the check then loads and checks as SWI-Prolog would on the call.
%
% That is also why a sandboxed file may not import (use_module/1,2): an import made after a clause was checked
% could turn a predicate that clause took for the module's own into a library's unchecked one.
ltm_check_clause(M, _, _) :- ltm_trusted(M), !.
ltm_check_clause(M, Clause, pos(_, Line, Col)) :-
    (   nonvar(Clause), Clause = (_ :- Body)
    ->  true
    ;   Body = true
    ),
    (   Body == true
    ->  true
    ;   catch(ltm_safe(M, Body), E, true),
        (   var(E)
        ->  true
        ;   ltm_refusal(M, E, clause, Msg),
            throw(ltm_error(Line, Col, Msg))
        )
    ).

ltm_safe(M, Goal) :-
    b_setval(saphari_ltm_sandboxed, M),
    safe_goal(M:Goal),
    b_setval(saphari_ltm_sandboxed, []).

% A clause `sandbox:safe_primitive(G) :- Body` would go through library(sandbox)'s own term_expansion, which
% wants a goal, not a pattern: written as sandbox:(Head :- Body), it is an ordinary clause of that multifile
% predicate. It holds only while ltm_safe/2 checks the module's own clause, never for another memory's module.
:- multifile sandbox:safe_primitive/1.
sandbox:(safe_primitive(M:G) :- saphari_ltm:ltm_own_predicate(M, G)).

ltm_own_predicate(M, G) :-
    atom(M),
    callable(G),
    nb_current(saphari_ltm_sandboxed, Checked),
    Checked == M,
    predicate_property(M:G, implementation_module(M)).

% What the sandbox refused, for the message: the goal of the memory's own clause that leads to it (shell/1 rather
% than the '$syspreds':shell/2 it calls), else the refused goal itself.
ltm_refusal(M, error(instantiation_error, sandbox(_, Parents)), What, Msg) :- !,
    (   ltm_refused_goal(M, Parents, Goal)
    ->  true
    ;   Parents = [Goal0|_], nonvar(Goal0)
    ->  Goal = Goal0
    ;   Goal = call(_)
    ),
    ltm_indicator(M, Goal, PI),
    format(string(Msg), 'unsafe ~w: it calls ~w with a goal unknown until it runs, which the LTM sandbox \c
                         cannot check (only a trusted LTM may)', [What, PI]).
ltm_refusal(M, error(permission_error(call, sandboxed, Culprit), sandbox(Goal0, Parents)), What, Msg) :- !,
    (   ltm_refused_goal(M, [Goal0|Parents], Goal)
    ->  true
    ;   Goal = Culprit
    ),
    ltm_indicator(M, Goal, PI),
    format(string(Msg), 'unsafe ~w: it calls ~w, which the LTM sandbox refuses (only a trusted LTM may)',
           [What, PI]).
ltm_refusal(_, E, What, Msg) :-
    ltm_error_text(E, Text),
    format(string(Msg), 'unsafe ~w: ~w', [What, Text]).

ltm_refused_goal(M, [G|Gs], Goal) :-
    (   nonvar(G), G = Q:Goal0, Q == M, callable(Goal0)
    ->  Goal = Goal0
    ;   ltm_refused_goal(M, Gs, Goal)
    ).

ltm_indicator(M, Goal, PI) :-
    (   nonvar(Goal), Goal = Q:G, nonvar(Q), Q \== M, callable(G)
    ->  functor(G, N, A), format(string(PI), '~q:~q/~w', [Q, N, A])
    ;   nonvar(Goal), Goal = _:G, callable(G)
    ->  functor(G, N, A), format(string(PI), '~q/~w', [N, A])
    ;   callable(Goal)
    ->  functor(Goal, N, A), format(string(PI), '~q/~w', [N, A])
    ;   PI = "a goal"
    ).

% A query (find_all/1's goal, which the caller gives) is checked as a clause's body is, at every call: a goal of the
% memory's own predicates (holds/1) is found safe at once, and nothing else is asked on a hot path.
ltm_check_query(M, _) :- ltm_trusted(M), !.
% Whether the memory defines a predicate (lib/wm asks before it asks believes/2): the sandbox refuses
% current_predicate/1 in general (it enumerates modules), but a ground name and arity only looks.
ltm_check_query(_, current_predicate(Name/Arity)) :- atom(Name), integer(Arity), !.
ltm_check_query(M, Goal) :-
    catch(ltm_safe(M, Goal), E, true),
    (   var(E)
    ->  true
    ;   ltm_refusal(M, E, goal, Msg),
        throw(ltm_clause_error(pos('', 0, 0), Msg))
    ).

ltm_primitive(M, I) :-
    catch(once(M:primitive(I)), E, (ltm_error_text(E, Msg), throw(ltm_clause_error(pos('', 0, 0), Msg)))).

% Replaces the facts of Name/Arity in the memory's module by those of the list: what the executive tells the
% LTM about the world (its working-memory variables, the problem's objects), for rules such as holds/1.
ltm_set_facts(M, Name, Arity, Facts) :-
    functor(H, Name, Arity),
    dynamic(M:Name/Arity),
    retractall(M:H),
    forall(member(F, Facts), assertz(M:F)).

% Every solution of Goal in the memory's module, as instances of Goal, in order.
ltm_find_all(M, Goal, List) :-
    ltm_check_query(M, Goal),
    catch(findall(Goal, M:Goal, List), E, ltm_rethrow(E, pos('', 0, 0))).

ltm_call(G, Pos) :- catch(G, E, ltm_rethrow(E, Pos)).

ltm_rethrow(E, _) :- var(E), !, throw(E).
ltm_rethrow(E, _) :- E = ltm_clause_error(_, _), !, throw(E).
ltm_rethrow('$aborted', _) :- !, throw('$aborted').
ltm_rethrow(E, Pos) :- ltm_error_text(E, Msg), throw(ltm_clause_error(Pos, Msg)).

% A directive runs while the file loads, so a sandboxed file's directives may only declare: any other goal (halt/0, shell/1, a
% loop, an initialization/1 goal) would let an LTM file stop, hang or change the process that reads it, and an
% import would undo the sandbox's reasoning (ltm_check_clause/3). A trusted file's directives run, its
% initialization/1,2 goals after its clauses. No directive may name another module, trusted or not: the memory's
% clauses and operators are its own.
ltm_directive(M, Goal, pos(_, Line, Col)) :-
    (   \+ callable(Goal)
    ->  ltm_directive_refused(Goal, Line, Col, 'not a goal')
    ;   sub_term(T, Goal), compound(T), T = _:_
    ->  ltm_directive_refused(Goal, Line, Col, 'a directive may not name a module')
    ;   ltm_trusted(M)
    ->  true
    ;   ltm_declaration(Goal)
    ->  true
    ;   ltm_directive_refused(Goal, Line, Col,
                              'a sandboxed LTM file may only declare op/3, dynamic/1 and discontiguous/1')
    ),
    (   ltm_trusted(M), ( Goal = initialization(G) ; Goal = initialization(G, _) )
    ->  assertz(ltm_pending_initialization(M, G, pos('', Line, Col)))
    ;   ltm_directive_run(M, Goal, Line, Col)
    ).

ltm_directive_refused(Goal, Line, Col, Why) :-
    ltm_goal_text(Goal, Text),
    format(string(Msg), 'directive not allowed: ~w (~w)', [Text, Why]),
    throw(ltm_error(Line, Col, Msg)).

ltm_directive_run(M, Goal, Line, Col) :-
    ltm_local_goal(Goal, M, Local),
    (   catch(M:Local, E, ltm_load_error(Line, Col, E))
    ->  true
    ;   ltm_goal_text(Goal, Text),
        format(string(Msg), 'directive failed: ~w', [Text]),
        throw(ltm_error(Line, Col, Msg))
    ).

% op/3 outside the loading of a module file declares its operators in module user, for every memory after this
% one and every later read: qualified with the memory's module, they are the memory's own.
ltm_local_goal(op(P, T, Names), M, op(P, T, M:Names)) :- !.
ltm_local_goal(Goal, _, Goal).

% What a sandboxed file may declare: none of these runs code of the file's or loads a file (library predicates
% need no use_module/1: a call autoloads them, and the sandbox checks them as it does built-ins).
ltm_declaration(op(_, _, _)).
ltm_declaration(dynamic(_)).
ltm_declaration(discontiguous(_)).

ltm_load_error(_, _, E) :- E = ltm_error(_, _, _), !, throw(E).
ltm_load_error(Line, Col, E) :- ltm_error_text(E, Msg), throw(ltm_error(Line, Col, Msg)).

% Variables as A, B, ...: their internal names (_123) would differ from run to run.
ltm_goal_text(Goal, Text) :-
    copy_term(Goal, Copy),
    numbervars(Copy, 0, _),
    with_output_to(string(Text),
                   write_term(Copy, [quoted(true), numbervars(true), max_depth(10), portray(false)])).

% Prolog's own message for an exception, without the module of the memory and lower case first.
ltm_error_text(E, Msg) :-
    ltm_strip_module(E, E1),
    message_to_string(E1, S0),
    split_string(S0, '\n', '', [First|_]),
    ltm_lower_first(First, Msg).

ltm_strip_module(T, T) :- var(T), !.
ltm_strip_module(context(system:catch/3, Msg), context(_, Msg)) :- !.  % our wrapper, not the user's call
ltm_strip_module(M:T, S) :- atom(M), sub_atom(M, 0, _, _, ltm_), !, ltm_strip_module(T, S).
ltm_strip_module(T, S) :- compound(T), !, T =.. [F|As], maplist(ltm_strip_module, As, Bs), S =.. [F|Bs].
ltm_strip_module(T, T).

ltm_lower_first(S, L) :-
    (   sub_string(S, 0, 1, After, C), sub_string(S, 1, After, 0, Rest)
    ->  string_lower(C, LC), string_concat(LC, Rest, L)
    ;   L = S
    ).
)PROLOG"
