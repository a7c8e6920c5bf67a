% A copy of domains/pick-carry-place/ltm.pl whose pick releaser misspells C.at(From) as C.ta(From) and
% whose place releaser names hand.C as hnad.C: wm-run --check names both at their clause.
% The long-term memory of pick, carry and place (SAPHARI D7.5.2 section 3), for wm-run. Read in SWI-Prolog's
% traditional mode with the two operators below, so that R.at(L) and hand.C are terms (DESIGN section 4).
%
% The schemata mirror the methods of domain.hddl: the plan that hatp-plan writes chooses the method, and
% wm-run matches the plan's subtasks to these sub-schemata, which bring their releasers. A releaser names
% working-memory variables that situation assessment writes: R.at(L) (the robot is at location L), C.at(L)
% (the cube lies at L), hand.C (the robot holds C), L.C (C lies at L).

:- op(500, xfy, '.').
:- op(600, fx, '-').

% Carry a cube: go where it lies, pick it, go to the destination, place it. Picking needs the robot and the
% cube at the same place; placing needs the cube in hand and the robot at the destination. The robot can hold
% several cubes, so fetching (going to the cube and picking it) is emphasised over delivering (4 against 1): with a cube in hand, going for the
% other plan's cube first and delivering both never drives farther than delivering first (the triangle
% inequality), and attention should see it so unless the destination is much nearer.
schema(carry(C,To),[
    ['go-to'(R,From),4,["TRUE"]],
    [pick(R,C,From),4,[R.at(From), C.ta(From)]],
    ['go-to'(R,To),1,["TRUE"]],
    [place(R,C,To),1,[R.at(To), hnad.C]]]).

% Going somewhere: nothing to do when the plan found the robot there already, else drive.
schema('go-to'(_R,_L),[]).
schema('go-to'(R,L),[
    [go(R,_From,L),1,["TRUE"]]]).

primitive(go(_,_,_)).
primitive(pick(_,_,_)).
primitive(place(_,_,_)).

goal(pick(_R,C,_L),[hand.C]).
goal(place(_R,C,L),[L.C]).
