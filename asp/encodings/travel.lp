% Room-level travel for large houses (the planner adds room_travel where it pays).
% A trip is one step: travel(L,R2) takes the robot from the room it is in to place L
% in room R2, and goTo(R2) into room R2 when the goal names that room or a closed
% door is to be opened there; both go along a shortest way through the doors open at
% the start (route(R1,R2,D): D doors), and the planner expands them into D moveIns
% (and the moveTo) afterwards. Doors closed at the start are still opened and passed
% with openDoor and moveIn. (The room a trip starts from is not an argument: with it
% a 40-room house grounded places x rooms trips a step, 570 actions of 750.)
%
% A trip to a place is one step with the moveTo it ends in, so the horizon counts the
% actions other than moving, and every order of the same stops has the same number of
% steps: #minimize weighs them all by the doors they pass (a moveIn each, beyond the
% step itself), whether they change room more often or less. That keeps the plan
% shortest door by door among plans that do no extra work to save doors. The doors
% weigh as much as the steps (both at level 2: the count is the plan's door by door):
% below them, a plan took the long way round to save the two steps of passing a door
% it had opened, and goal by goal each goal's steps were the fewest room to room, not
% door by door (benchmarks/hard_plan_bench.py dev seeds: 722 steps in all, 711 so).

#program base.
goto_end(R) :- room_travel, cand(_,inRoom(robot,R)).
goto_end(R) :- room_travel, fact(door(D,R,_)), not holds(open(D),0).
trip_from(R1,R2) :- room_travel, route(R1,R2,D), D > 0, reach(inRoom(robot,R1)).
raction(goTo(R2)) :- goto_end(R2), trip_from(_,R2).
reach(inRoom(robot,R2)) :- raction(goTo(R2)).
raction(travel(L,R2)) :- room_travel, dom(place,L), reach(inRoom(L,R2)), trip_from(_,R2).
reach(inRoom(robot,R2)) :- raction(travel(L,R2)).
reach(isNear(robot,L)) :- raction(travel(L,R2)).
% A door open from the start is passed by a trip, never by a moveIn of its own.
skip(moveIn(R2,R1,D)) :- room_travel, fact(door(D,R1,R2)), holds(open(D),0).

#program step(t).
trip(R2,t) :- occurs(goTo(R2),t).
trip(R2,t) :- occurs(travel(_,R2),t).
tripped(t) :- trip(_,t).
% from the room the robot is in, along a way through doors open at the start
trip_doors(D,t) :- trip(R2,t), holds(inRoom(robot,R1),t-1), route(R1,R2,D), D > 0.
:- tripped(t), not trip_doors(_,t).
:- occurs(travel(L,R2),t), not holds(inRoom(L,R2),t-1).
holds(inRoom(robot,R2),t) :- trip(R2,t).
del(inRoom(robot,R1),t) :- tripped(t), holds(inRoom(robot,R1),t-1).
holds(isNear(robot,L),t) :- occurs(travel(L,_),t).
del(isNear(robot,L1),t) :- tripped(t), holds(isNear(robot,L1),t-1).

% A trip, like a moveTo, is only worth making for what is done at its place next.
:- occurs(travel(L,_),t-1), acted(t), not near_used(L,t).
% Two trips in a row are one trip; a trip into a room and a moveTo there are one too.
:- occurs(goTo(R),t-1), tripped(t), not waypoint_room(R).  % (unless a waypoint, visit.lp)
:- occurs(goTo(R),t-1), occurs(moveTo(_,R),t).

#minimize { D-1@2,t,doors : trip_doors(D,t); 1@2,t,travel : occurs(travel(_,_),t) }.

% Room to room, a thing is only put down where a goal wants it (or, if the robot
% holds it at the start, anywhere, to free a hand). A thing put down elsewhere is
% either never picked up again (then its pickup and putdown can both go) or picked
% up again there later; picking it up at its first place at that time instead
% costs at most the one trip there, a trip being one step however far (through the
% doors open at the start; a door opened on the way is passed by a moveIn each
% time), and saves the first pickup and the putdown. Without these putdowns a
% thing is picked up only where it is, or is assumed, at the start: each step
% grounds things x placements x grippers fewer of both (2.5x fewer actions a step
% with six goals in five rooms; half the time on benchmarks/hard_plan_bench.py).
#program base.
held_at_start(O) :- holds(inHand(O,_),0).
goal_place(O,L) :- cand(_,isPlaced(O,L)).
goal_place(O,L) :- cand(_,inRoom(O,R)), dom(furniture,L), holds(inRoom(L,R),0),
    fact(placement(L)).
skip(putdown(O,L,G)) :- room_travel, dom(object,O), dom(furniture,L), dom(gripper,G),
    not goal_place(O,L), not held_at_start(O).
