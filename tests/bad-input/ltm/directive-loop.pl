% A directive that never ends: refused unrun.
loop :- loop.
:- loop.
