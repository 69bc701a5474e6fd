% Room-level travel for large houses (the planner adds room_travel where it pays).
% A trip is one step: travel(L,R2) takes the robot from the room it is in to place L
% in room R2, and goTo(R2) into room R2 when the goal names that room; both go along
% one of the ways route(R1,R2,I,D) (D doors) that asp/routes.py gives, which opens
% each closed door on it (route_door(R1,R2,I,C)) as the robot gets there, and the
% planner expands them into the openDoors and moveIns (and the moveTo) afterwards.
% So a door closed at the start costs the one openDoor, not steps of the horizon:
% when doors were opened and passed by steps of their own, the first horizon with a
% plan had the plans that went round, and a closed door that saved twenty moveIns
% was never opened (benchmarks/hard_plan_bench.py dev seed 14: 60 steps for 41).
% (The room a trip starts from is not an argument: with it a 40-room house grounded
% places x rooms trips a step, 570 actions of 750.)
%
% A trip to a place is one step with the moveTo it ends in, so the horizon counts the
% actions other than moving, and every order of the same stops has the same number of
% steps: #minimize weighs them all by the doors they pass and open (a moveIn or an
% openDoor each, beyond the step itself), whether they change room more often or
% less. That keeps the plan shortest door by door among plans that do no extra work
% to save doors. The doors weigh as much as the steps (both at level 2: the count is
% the plan's door by door): below them, a plan took the long way round to save the
% two steps of passing a door it had opened, and goal by goal each goal's steps were
% the fewest room to room, not door by door (benchmarks/hard_plan_bench.py dev
% seeds: 722 steps in all, 711 so).

#program base.
goto_end(R) :- room_travel, cand(_,inRoom(robot,R)).
trip_from(R1,R2) :- room_travel, route(R1,R2,_,_), reach(inRoom(robot,R1)).
reach(open(C)) :- trip_from(R1,R2), route_door(R1,R2,_,C).
raction(goTo(R2)) :- goto_end(R2), trip_from(_,R2).
reach(inRoom(robot,R2)) :- raction(goTo(R2)).
raction(travel(L,R2)) :- room_travel, dom(place,L), reach(inRoom(L,R2)), trip_from(_,R2).
reach(inRoom(robot,R2)) :- raction(travel(L,R2)).
reach(isNear(robot,L)) :- raction(travel(L,R2)).
% A door is passed by a trip, never by a moveIn of its own, and opened by one too.
skip(moveIn(R2,R1,D)) :- room_travel, fact(door(D,R1,R2)).
skip(openDoor(D,R)) :- room_travel, fact(door(D,R,_)).

#program step(t).
trip(R2,t) :- occurs(goTo(R2),t).
trip(R2,t) :- occurs(travel(_,R2),t).
tripped(t) :- trip(_,t).
% from the room the robot is in, along one of the ways from there (none: no trip)
1 { way(I,t) : route(R1,R2,I,_) } 1 :- trip(R2,t), holds(inRoom(robot,R1),t-1).
trip_doors(D,t) :- way(I,t), trip(R2,t), holds(inRoom(robot,R1),t-1), route(R1,R2,I,D).
opens(C,t) :- way(I,t), trip(R2,t), holds(inRoom(robot,R1),t-1), route_door(R1,R2,I,C),
    not holds(open(C),t-1).
holds(open(C),t) :- opens(C,t).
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

#minimize { D-1@2,t,doors : trip_doors(D,t); 1@2,t,travel : occurs(travel(_,_),t);
            1@2,t,C : opens(C,t) }.

% Room to room, a thing is only put down where a goal wants it (or, if the robot
% holds it at the start, anywhere, to free a hand). A thing put down elsewhere is
% either never picked up again (then its pickup and putdown can both go) or picked
% up again there later; picking it up at its first place at that time instead
% costs at most the one trip there, a trip being one step however far, and saves
% the first pickup and the putdown. Without these putdowns a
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
