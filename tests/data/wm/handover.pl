% Take an object and hand it to a human (the SAPHARI-era LTM's get/give pair, DESIGN section 5).
:- op(500, xfy, '.').
:- op(600, fx, '-').

schema(handover(X,H),[
    [take(X),1,["TRUE"]],
    [give(X,H),1,[hand.X]]]).

goal(take(X),[hand.X]).
goal(give(X,H),[X.H]).
