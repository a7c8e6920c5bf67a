% A directive that would stop the process loading the file: refused unrun.
schema(alive, [[a,1,["TRUE"]]]).
:- halt.
