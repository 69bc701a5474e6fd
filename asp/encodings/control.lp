% Control knowledge for the search: constraints that cut plans with a useless or a
% mirrored step, and state invariants the actions keep. Each keeps at least one
% shortest plan, so plans stay minimal; they only spare the solver from proving the
% same thing many times over.

#program step(t).
% A move to a place is only worth making for what is done there: the next action
% must need the robot next to that place. (Any other next action either wipes the
% move out, as moveTo and moveIn do, or does not care, and can go first.)
near_used(L,t) :- occurs(A,t), pre(A,isNear(robot,L)).
:- occurs(moveTo(L,_),t-1), not near_used(L,t), occurs(_,t).

% Going through a door and straight back changes nothing a later step could need.
:- occurs(moveIn(R2,R1,_),t-1), occurs(moveIn(R1,R2,_),t).

% Twins are assumed instances nobody can tell apart (same type, same facts, same
% place): the first twin is always found first, so no plan is tried twice with the
% names swapped.
:- twin(I,J), occurs(findObj(J,L),t), holds(assume(isPlaced(I,L)),t-1).

% Invariants of every action (they hold after any step if they held before): the
% robot is in one room and next to one place, and a gripper holds one thing.
:- holds(inRoom(robot,R1),t), holds(inRoom(robot,R2),t), R1 < R2.
:- holds(isNear(robot,L1),t), holds(isNear(robot,L2),t), L1 < L2.
:- holds(inHand(O1,G),t), holds(inHand(O2,G),t), O1 < O2.
