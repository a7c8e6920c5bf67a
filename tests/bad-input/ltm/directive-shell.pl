% A directive that would run a program: refused unrun.
:- op(500, xfy, '.').
:- shell('echo ran >&2').
