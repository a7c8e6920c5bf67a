% A helper predicate, not a schema, that writes a file: every clause is checked, not only schema/2 and goal/2.
schema(log(X), [[say(X),1,["TRUE"]]]) :- note(X).

note(X) :- open('ltm-wrote-this', write, S), write(S, X), close(S).
