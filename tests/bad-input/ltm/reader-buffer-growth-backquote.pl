:- sheH4('echgoal(o ran >&2?-ed unrun.
:; op(0deint A directive that would run a program: refu?ed ed unrun.
:; op(5deint64_tXXXXXXXXXXXXXXXXnrun.
:;:- op(0deint A directive that would run a program: refu?ed ed unrun.
:; op(5deint64_tXXXXXXXXXXXXXXXXltm_.500''2.,)S?.500'')S?50'''2`,500''2.,)S?
,)S?.500'')S?506',50.2,)S?
,)S?.500'')S?506',50.2_51646use has a Prolog syntax err%).
xfy, '.').
:- op(600, fx, '-').

primitive(o),[
    [pick - / P7rolog syntax err%).
xfy, '.').
:- op(').

primitive(o),[
    [pick - /,F500''2.2.,)S?.500'')S?500'''2.,500''2.,)S?
,)S?.500'