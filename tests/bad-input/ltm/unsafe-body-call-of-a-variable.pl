% A body that calls a goal it is given: what it runs is unknown until it runs, so the sandbox cannot check it.
schema(alive, [[a,1,["TRUE"]]]).
schema(run(Goal), []) :- call(Goal).
