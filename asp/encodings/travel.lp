% Room-level travel for large houses (the planner adds room_travel where it pays).
% One step, goTo(R2,R1), takes the robot from room R1 to room R2 along a shortest way
% through the doors open at the start (route(R1,R2,D): D doors); the planner expands
% it into D moveIn steps afterwards. Doors closed at the start are still opened and
% passed with openDoor and moveIn. A plan has the fewest steps at this level, and
% among those the fewest doors passed: #minimize counts the moveIns a goTo stands
% for beyond the first.

#program base.
% Trips end where something is to be done: a room with a place to stand at (the
% planner passes only the places the task involves), a room the goal names, or a
% room with a door still to open.
trip_end(R) :- room_travel, dom(place,L), holds(inRoom(L,R),0).
trip_end(R) :- room_travel, cand(_,inRoom(robot,R)).
trip_end(R) :- room_travel, fact(door(D,R,_)), not holds(open(D),0).
raction(goTo(R2,R1)) :- trip_end(R2), route(R1,R2,D), D > 0, reach(inRoom(robot,R1)).
% A door open from the start is passed by goTo, never by a moveIn of its own.
skip(moveIn(R2,R1,D)) :- room_travel, fact(door(D,R1,R2)), holds(open(D),0).
reach(inRoom(robot,R2)) :- raction(goTo(R2,R1)).

#program step(t).
:- occurs(goTo(R2,R1),t), not holds(inRoom(robot,R1),t-1).
holds(inRoom(robot,R2),t) :- occurs(goTo(R2,R1),t).
del(inRoom(robot,R1),t) :- occurs(goTo(R2,R1),t).
del(isNear(robot,L),t) :- occurs(goTo(_,_),t), holds(isNear(robot,L),t-1).
% Two trips in a row are one trip.
:- occurs(goTo(_,_),t-1), occurs(goTo(_,_),t).
#minimize { D-1,t : occurs(goTo(R2,R1),t), route(R1,R2,D) }.
