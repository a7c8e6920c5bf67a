% An initialization goal would run once the file is loaded, and halt/0 would stop the process reading it: refused
% unrun, unless the LTM is trusted (wm-run --trust-ltm).
schema(alive, [[a,1,["TRUE"]]]).
:- initialization(halt).
