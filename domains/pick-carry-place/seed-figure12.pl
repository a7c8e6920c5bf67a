% Figure 12 of the seed (SAPHARI D7.5.2, seed/000_cbb91328575bf02b.txt, section 5, "Prolog-based
% representation of schemata in the LTM"), its clauses copied as printed. The text extraction of the
% figure puts a stray '|' after the first clause (`]]]).|`, a text cursor in the picture), which is no
% Prolog and is left out; the blank lines the extraction puts between the printed lines are left out too.
%
% lib/ltm reads it in SWI-Prolog's traditional mode with op(500, xfy, '.') and op(600, fx, '-'), so that
% X.present and -Color.present are terms. pickup/1's body calls color/2, which the figure does not define.

schema(alive,[
    [sonarStream,1,["TRUE"]],
    [engineStream,1,["TRUE"]],
    [blobstream,1,["TRUE"]],
    [inputStream,1,["TRUE"]],
    [requestStream,1,["TRUE"]]]).
schema(goto(X,Y),[
    [avoid,1,["TRUE"]],
    [gotoxy(X,Y),1,["TRUE"]]]).
schema(followColor(Color),[
    [avoid,1,["TRUE"]],
    [reachColor(Color),1,["TRUE"]]]).
schema(searchColor(X),[
    [avoid,1,["X.near"]],
    [wander,1,["X.present"]],
    [reachColor(X),1,["X.present"]]]).
schema(explorexy(X,Y),[
    [avoid,1,["TRUE"]],
    [gotoxy(X,Y),1,["TRUE"]],
    [wander,1,[gotoxy(X,Y).arrived]]]).
schema(gotoColor(X,Y,Color),[
    [explorexy(X,Y),1,[-Color.present]],
    [followColor(Color),1,[Color.present]]]).
schema(pickup(Obj),[
    [place(Obj,C,knapsack),1,["TRUE"]]]):-color(Obj,C).
