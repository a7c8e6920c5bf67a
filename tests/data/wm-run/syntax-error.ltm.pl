% An LTM whose second clause has a Prolog syntax error (an unclosed list).
:- op(500, xfy, '.').
:- op(600, fx, '-').

primitive(go(_,_,_)).
schema(carry(C,To),[
    [pick(R,C,From),4,[R.at(From)]).
