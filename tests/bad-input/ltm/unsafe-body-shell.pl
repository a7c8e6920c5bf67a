% A schema whose body runs a program when the schema is asked for: refused at the clause when the LTM loads,
% unless the LTM is trusted (wm-run --trust-ltm).
:- op(500, xfy, '.').

schema(alive, [[a,1,["TRUE"]]]).
schema(tidy(Obj), [[take(Obj),1,[Obj.present]]]) :-
    shell('true'),
    Obj \== none.
