% The long-term memory of the Airbus co-working case (SAPHARI D7.5.2 section 6), for wm-run. Read in
% SWI-Prolog's traditional mode with the two operators below (DESIGN section 4).
%
% The schemata mirror the methods of domain.hddl, in its order (a task's methods are its alternatives): the
% plan that hatp-plan writes chooses the method, and wm-run matches the plan's subtasks to these sub-schemata,
% which bring their emphasis and releasers. The releasers and goals name working-memory variables that
% situation assessment writes: A.at(L) (agent A is at location L), O.at(L) (object O lies at L), O.A (agent A
% holds O), S.cleaned, S.pasted, S.installed (the state of slot S), L.searched (someone looked around L).

:- op(500, xfy, '.').
:- op(600, fx, '-').

schema('install-bracket'(_B,_S),[]).
schema('install-bracket'(B,S),[
    ['clean-slot'(S),1,["TRUE"]],
    ['glue-slot'(S),1,["TRUE"]],
    ['fix-bracket'(B,S),1,["TRUE"]]]).

schema('clean-slot'(_S),[]).
schema('clean-slot'(S),[
    ['go-to'(A,L),1,["TRUE"]],
    [clean(A,S,L),1,["TRUE"]]]).
% Asked for in the dialogue: the robot cleans it (its behaviour drives within reach).
schema('clean-slot'(S),[
    [clean(S),1,["TRUE"]]]).

schema('glue-slot'(_S),[]).
schema('glue-slot'(S),[
    [get(A,G),1,["TRUE"]],
    ['go-to'(A,L),1,["TRUE"]],
    [glue(A,S,G,L),1,[G.A, S.cleaned]]]).

schema('fix-bracket'(B,S),[
    [get(A,B),1,["TRUE"]],
    ['go-to'(A,L),1,["TRUE"]],
    [attach(A,B,S,L),1,[B.A, S.pasted]]]).

schema(get(A,Obj),[
    [fetch(A,Obj),1,["TRUE"]]]).
% Getting it from someone else: they fetch it and bring it. When they do not (the human stays idle), the
% robot's receive fades with its plan bonus, and searching for the object and taking it itself win the robot
% (the seed's handover -> search): 1.1 outbids a plan step whose k_p has gone.
schema(get(A,Obj),[
    [fetch(_Other,Obj),1,["TRUE"]],
    [bring(Obj,A),1,["TRUE"]],
    [search(A,Obj),1.1,[-Obj.present]],
    [take(A,Obj),1.1,[Obj.present]]]).

schema(fetch(_A,_Obj),[]).
% Taking needs the object at hand (near), wherever the plan thought it was; when it is not where the robot
% looks, search (visiting the places in turn) can take the robot instead, as the seed's take -> search.
schema(fetch(A,Obj),[
    ['free-hand'(A),1,["TRUE"]],
    ['go-to'(A,L),1,["TRUE"]],
    [take(A,Obj,L),1,[Obj.near]],
    [search(A,Obj),1,[-Obj.present]]]).
schema(fetch(A,Obj),[
    [search(A,Obj),1,["TRUE"]],
    [fetch(A,Obj),1,["TRUE"]]]).

% Bringing an object to someone: hand it over, or put it down where they are and let them take it. The
% hand-over carries the other way along, as the seed's giveTo does (give | go | place): when the receiver
% walks away, give's stimulus (the distance to them) fades with its plan bonus, place wins the robot, and the
% receiver's part becomes taking the object from where it was put.
schema(bring(Obj,To),[
    ['free-hand'(To),1,["TRUE"]],
    ['go-to'(From,L),1,["TRUE"]],
    [handover(From,Obj,To),1,["TRUE"]],
    [place(From,Obj,L),1,[From.at(L), Obj.From]],
    [take(To,Obj,L),1,[L.Obj]]]).
schema(bring(Obj,To),[
    ['go-to'(From,L),1,["TRUE"]],
    [place(From,Obj,L),1,[From.at(L), Obj.From]],
    ['free-hand'(To),1,["TRUE"]],
    [take(To,Obj,L),1,[L.Obj]]]).
% Bringing an object the operator asked for in the dialogue (domains/airbus/dialogue.toml), with no plan to say
% who goes where: the robot looks for it when it does not see it, takes it, and holds it out to the operator.
% A plan's bring matches one of the alternatives above by its subtasks, never this one.
schema(bring(Obj,To),[
    [search(Obj),1,[-Obj.present]],
    [take(Obj),1,[Obj.present]],
    [give(Obj,To),1,[hand.Obj]]]).

schema(search(_A,_Obj),[]).
schema(search(A,Obj),[
    ['go-to'(A,L),1,["TRUE"]],
    [look(A,L),1,[A.at(L)]],
    [search(A,Obj),1,["TRUE"]]]).

schema('free-hand'(_A),[]).
schema('free-hand'(A),[
    [place(A,I,L),1,[A.at(L), I.A]]]).

schema('go-to'(_A,_L),[]).
schema('go-to'(A,L),[
    [move(A,_From,L),1,["TRUE"]]]).

primitive(move(_,_,_)).
primitive(take(_,_,_)).
primitive(place(_,_,_)).
primitive(handover(_,_,_)).
primitive(look(_,_)).
primitive(clean(_,_,_)).
primitive(glue(_,_,_,_)).
primitive(attach(_,_,_,_)).
primitive(inform(_,_,_)).
primitive(point(_,_,_,_)).

% What each action achieves, which is how the supervisor observes another agent's action.
goal(move(A,_From,L),[A.at(L)]).
goal(take(A,I,_L),[I.A]).
goal(take(A,I),[I.A]).
goal(get(A,I),[I.A]).
goal(place(_A,I,L),[L.I]).
goal(handover(_A,I,To),[I.To]).
goal(look(_A,L),[L.searched]).
goal(clean(_A,S,_L),[S.cleaned]).
goal(glue(_A,S,_G,_L),[S.pasted]).
goal(attach(_A,B,S,_L),[S.installed, B.installed]).
goal(bring(Obj,To),[Obj.To]).
% Communication, which planning with beliefs inserts: done when the human's belief of the object is the truth
% (with perspective taking situation assessment writes H.diverges(O); without it the robot assumes the human
% knows, and the goal holds at once).
goal(inform(_R,H,O),[-H.diverges(O)]).
goal(point(_R,H,O,_L),[-H.diverges(O)]).

% The planner's state, for plan-level repair: when wm-run replans it tells the LTM every true working-memory
% variable (wmv/1), the problem's objects with their types (object/2) and its initial atoms (init/1), and asks
% holds/1 for the domain's fluents. What no action changes (reachable) comes from the problem as it is.
holds(at(A,L)) :- object(A,agent), object(L,location), wmv(A.at(L)).
holds(at(I,L)) :- object(I,item), object(L,location), wmv(L.I).
holds(at(S,L)) :- object(S,slot), init(at(S,L)).
holds(holding(A,I)) :- object(A,agent), object(I,item), wmv(I.A).
holds('hand-empty'(A)) :- object(A,agent), \+ (object(I,item), wmv(I.A)).
holds(located(I)) :- object(I,item).
holds(searched(L)) :- object(L,location), wmv(L.searched).
holds(cleaned(S)) :- object(S,slot), wmv(S.cleaned).
holds(glued(S)) :- object(S,slot), wmv(S.pasted).
holds(installed(B,S)) :- object(B,bracket), object(S,slot), init(at(S,L)), wmv(B.installed), wmv(L.B).

% The humans' beliefs, for plan-level repair with perspective taking (believes/2 gives the problem's :beliefs):
% situation assessment writes H.knows(I.at(L)) when human H believes item I lies at L and H.diverges(I) when
% that belief is not the truth. A human who believes the item lies elsewhere does not believe it is where it
% is; one who believes nothing of where it lies does not know.
believes(H,at(I,L)) :-
    object(H,human), object(I,item), wmv(H.diverges(I)), object(L,location), wmv(H.knows(I.at(L))).
believes(H,not(at(I,L))) :-
    object(H,human), object(I,item), wmv(H.diverges(I)), holds(at(I,L)),
    object(L2,location), wmv(H.knows(I.at(L2))).
believes(H,unknown(at(I,L))) :-
    object(H,human), object(I,item), wmv(H.diverges(I)), holds(at(I,L)),
    \+ (object(L2,location), wmv(H.knows(I.at(L2)))).
