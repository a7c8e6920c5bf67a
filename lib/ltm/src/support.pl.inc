R"PROLOG(
:- module(saphari_ltm, []).

% The loader and query driver of lib/ltm, read in traditional mode with the LTM operators.
% Each ltm::Memory is a fresh module ltm_N; its clauses are asserted, never consulted, so two
% memories loading the same file do not share clauses. schema/2 and goal/2 clauses are stored as
% '$ltm_schema'(Instance, List, Names, Pos) with the clause's variable names and position, and every
% goal of their bodies is wrapped so that an exception names the clause.

ltm_new_module(M) :-
    flag(saphari_ltm_modules, N, N+1),
    atom_concat(ltm_, N, M),
    set_prolog_flag(M:double_quotes, string),
    set_prolog_flag(M:unknown, error),
    dynamic(M:('$ltm_schema'/4)),
    dynamic(M:('$ltm_goal'/4)),
    dynamic(M:(primitive/1)),
    assertz(M:(schema(I, L) :- '$ltm_schema'(I, L, _, _))),
    assertz(M:(goal(I, L) :- '$ltm_goal'(I, L, _, _))).

% Forgets everything a memory defined: its module's own predicates are abolished.
ltm_drop_module(M) :-
    forall(( current_predicate(M:Name/Arity),
             functor(H, Name, Arity),
             \+ predicate_property(M:H, imported_from(_)) ),
           catch(abolish(M:Name/Arity), _, true)).

ltm_load_text(M, Text, File) :-
    setup_call_cleanup(open_string(Text, S),
                       ltm_load_terms(M, S, File, []),
                       close(S)).

ltm_load_terms(M, S, File, Refs0) :-
    catch(ltm_read(M, S, Term, Names, Line, Col), E, (ltm_erase(Refs0), throw(E))),
    (   Term == end_of_file
    ->  true
    ;   catch(ltm_handle(M, Term, Names, pos(File, Line, Col), Refs0, Refs1), E2,
              (ltm_erase(Refs0), throw(E2))),
        ltm_load_terms(M, S, File, Refs1)
    ).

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
    ltm_stored(C, M, Names, Pos, Stored),
    Pos = pos(_, Line, Col),
    catch(assertz(M:Stored, Ref), E, ltm_load_error(Line, Col, E)),
    ltm_add_all(Cs, M, Names, Pos, [Ref|Refs0], Refs).

ltm_stored((H :- B), M, Names, Pos, Stored) :- !, ltm_stored(H, B, M, Names, Pos, Stored).
ltm_stored(H, M, Names, Pos, Stored) :- ltm_stored(H, true, M, Names, Pos, Stored).

ltm_stored(H, B, M, Names, Pos, Stored) :-
    (   nonvar(H), H = schema(I, L)
    ->  ltm_wrap(B, M, Pos, WB), Stored = ('$ltm_schema'(I, L, Names, Pos) :- WB)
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
    catch(findall(Goal, M:Goal, List), E, ltm_rethrow(E, pos('', 0, 0))).

ltm_call(G, Pos) :- catch(G, E, ltm_rethrow(E, Pos)).

ltm_rethrow(E, _) :- var(E), !, throw(E).
ltm_rethrow(E, _) :- E = ltm_clause_error(_, _), !, throw(E).
ltm_rethrow('$aborted', _) :- !, throw('$aborted').
ltm_rethrow(E, Pos) :- ltm_error_text(E, Msg), throw(ltm_clause_error(Pos, Msg)).

ltm_directive(M, Goal, pos(_, Line, Col)) :-
    (   catch(M:Goal, E, ltm_load_error(Line, Col, E))
    ->  true
    ;   ltm_goal_text(Goal, Text),
        format(string(Msg), 'directive failed: ~w', [Text]),
        throw(ltm_error(Line, Col, Msg))
    ).

ltm_load_error(_, _, E) :- E = ltm_error(_, _, _), !, throw(E).
ltm_load_error(Line, Col, E) :- ltm_error_text(E, Msg), throw(ltm_error(Line, Col, Msg)).

ltm_goal_text(Goal, Text) :-
    with_output_to(string(Text), write_term(Goal, [quoted(true), max_depth(10), portray(false)])).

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
