% More of the lower bound on the steps left (control.lp has its first part): the
% goals that are not deliveries (find a thing, find a person, go to a room or a
% place), a choice's place to pick up from, closed doors to open, and the stops of a
% robot with more than one gripper. Like control.lp's, every term counts actions
% that the rest of ANY plan must contain (a plan may put things down on the way,
% give with any hand, or go round), so the bound never overestimates and the plan
% found stays a shortest one. The planner grounds these parts (bound_base,
% bound_state(t)) only for problems that have what they count (asp/instance.py,
% more_bound): on one delivery in the default house they cost a third of the plan.

#program bound_base.
% "Find the milk": one thing on any of several places (any placement, or one in a
% room); "find Mary": one person near any place.
find_goal(K,X) :- goal(K,1), cand(K,isPlaced(X,_)), not all_needed(K),
    C = #count { F : cand(K,F) }, C = #count { L : cand(K,isPlaced(X,L)) }.
seek_goal(K,H) :- goal(K,1), cand(K,isNear(H,_)), dom(human,H),
    C = #count { F : cand(K,F) }, C = #count { L : cand(K,isNear(H,L)) }.
% Where the robot must end: in a room, or next to a place.
robot_room_goal(R) :- goal(K,1), cand(K,inRoom(robot,R)), 1 = #count { F : cand(K,F) }.
robot_near_goal(L) :- goal(K,1), cand(K,isNear(robot,L)), 1 = #count { F : cand(K,F) }.
grippers(N) :- N = #count { G : dom(gripper,G) }, N > 0.
% loads at most: every delivery and every thing of a choice, one hand each
most_loads(M) :- M = #sum { 1,X,H : needed(X,H); 1,X,L : needed_on(X,L); 1,X,R : needed_in(X,R);
    N,K : chooser(K,_), goal(K,N) }.

#program bound_state(t).
% A thing to find that is on no place and in no hand is only assumed: it must be
% looked for (findObj) from a place it is assumed at, a stop of its own unless that
% is a stop anyway (control.lp's search_at and lb(t,moveTo,search)).
on_a_place(X,t) :- find_goal(_,X), estimate_at(t), holds(isPlaced(X,_),t).
in_a_hand(X,t) :- find_goal(_,X), estimate_at(t), holds(isHeld(X,_),t).
unseen(X,t) :- find_goal(_,X), estimate_at(t), not on_a_place(X,t), not in_a_hand(X,t).
% A person to find who is near no place must be found (findPerson) the same way.
placed_person(H,t) :- seek_goal(_,H), estimate_at(t), holds(isNear(H,_),t).
unlocated(H,t) :- seek_goal(_,H), estimate_at(t), not placed_person(H,t).
stand(L,t) :- estimate_at(t), robot_near_goal(L).
% Looked for in one room only: that room is entered.
search_room(X,R,t) :- search_at(X,L,t), fixed_room(L,R).
enter(R,t) :- search_room(X,R,t), 1 = #count { R2 : search_room(X,R2,t) }.
enter(R,t) :- estimate_at(t), robot_room_goal(R).
enter(R,t) :- estimate_at(t), robot_near_goal(L), fixed_room(L,R).

% A choice ("two of these three apples") still to pick up from is picked up at a
% place one of its candidates is on (or assumed on): one more stop, unless one of
% those places is a stop anyway or the robot stands at one.
choice_place(K,L,t) :- choice_left(K,_,P,t), P > 0, chooser(K,H), choice_cand(K,X,H),
    holds(isPlaced(X,L),t).
choice_place(K,L,t) :- choice_left(K,_,P,t), P > 0, chooser(K,H), choice_cand(K,X,H),
    holds(assume(isPlaced(X,L)),t).
pick_place(L,t) :- choice_place(_,L,t).
visited(L,t) :- stand(L,t).
visited(L,t) :- estimate_at(t), holds(isNear(robot,L),t).
% Enough candidates at places visited anyway: no stop of the choice's own. Enough
% with those of one other place: one stop; else two (no more are counted).
% (Conditions, not counts: a count's every possible value would be an atom.)
choice_covered(K,t) :- choice_left(K,_,P,t), P > 0, chooser(K,H),
    #count { X : choice_cand(K,X,H), holds(isPlaced(X,L),t), visited(L,t);
             X : choice_cand(K,X,H), holds(assume(isPlaced(X,L)),t), visited(L,t) } >= P.
one_more_stop(K,t) :- choice_place(K,L2,t), not visited(L2,t), choice_left(K,_,P,t), chooser(K,H),
    #count { X : choice_cand(K,X,H), holds(isPlaced(X,L),t), visited(L,t);
             X : choice_cand(K,X,H), holds(assume(isPlaced(X,L)),t), visited(L,t);
             X : choice_cand(K,X,H), holds(isPlaced(X,L2),t);
             X : choice_cand(K,X,H), holds(assume(isPlaced(X,L2)),t) } >= P.
lb(t,moveTo,search) :- choice_left(K,_,P,t), P > 0, not choice_covered(K,t).
two_choice_stops(t) :- choice_left(K,_,P,t), P > 0, not choice_covered(K,t), not one_more_stop(K,t).
lb(t,moveTo,second_choice) :- two_choice_stops(t).

% Room to room, a goal room with no stop in it is one more trip at the end (a goTo,
% or a travel to some place there), unless the robot is there with nothing to do.
% (Door by door, not if walled_part below counts the moveIn into a part of the house
% that has the room: that moveIn may be the way in.)
stand_room(R,t) :- stand(L,t), fixed_room(L,R).
stand_room(R,t) :- stand(H,t), dom(human,H), holds(inRoom(H,R),t).
stand_room(R,t) :- stand(R,t), dom(room,R).
stand_room(R,t) :- search_at(_,L,t), fixed_room(L,R).
stand_room(R,t) :- choice_place(_,L,t), fixed_room(L,R).
roomless_stand(t) :- stand(H,t), dom(human,H), not holds(inRoom(H,_),t).
stops_left(t) :- lb(t,moveTo,_).
elsewhere(t) :- robot_room_goal(R), estimate_at(t), not holds(inRoom(robot,R),t).
lb(t,goTo,R) :- room_travel, robot_room_goal(R), estimate_at(t), not stand_room(R,t),
    not roomless_stand(t), not goal_walled(t), 1 { stops_left(t); elsewhere(t) }.
goal_walled(t) :- robot_room_goal(R), joined(R,_,t).

% Rooms the robot must enter that no open door leads to: each part of the house
% that open doors join such a room to must have a door opened (openDoor) to join it
% to the robot's part (an opening joins two parts at most, and doors stay open).
% So one at least per part. (Door by door only: room to room a trip opens the doors
% on its way, and its step is counted as a stop. At the start only: at every step,
% with doors that may be open or not, the parts cost more grounding than the bound
% saves.)
open_way(R,t) :- t = 0, estimate_at(t), holds(inRoom(robot,R),t), not room_travel.
open_way(R2,t) :- open_way(R1,t), fact(door(D,R1,R2)), holds(open(D),t).
needed_room(R,t) :- enter(R,t).
needed_room(R,t) :- stand(L,t), fixed_room(L,R).
needed_room(R,t) :- stand(H,t), dom(human,H), holds(inRoom(H,R),t).
joined(R,R,t) :- t = 0, needed_room(R,t), not open_way(R,t), not room_travel.
joined(R,R2,t) :- joined(R,R1,t), fact(door(D,R1,R2)), holds(open(D),t).
part_of(R,C,t) :- joined(R,_,t), C = #min { R2 : joined(R,R2,t) }.
walled_part(C,t) :- part_of(_,C,t).
in_part(R2,C,t) :- part_of(R,C,t), joined(R,R2,t).
lb(t,openDoor,C) :- walled_part(C,t).
% A choice with fewer candidates than it still needs in the robot's part (and in the
% parts counted already) takes one from behind closed doors: one more part to open
% and enter, whichever candidates are taken.
counted(R,t) :- open_way(R,t).
counted(R,t) :- in_part(R,_,t).
choice_outside(K,t) :- t = 0, not room_travel, choice_left(K,_,P,t), P > 0, chooser(K,H),
    #count { X : choice_cand(K,X,H), holds(isPlaced(X,L),t), fixed_room(L,R), open_way(R,t);
             X : choice_cand(K,X,H), holds(assume(isPlaced(X,L)),t), fixed_room(L,R), open_way(R,t) } < P.
choice_walled(t) :- choice_outside(K,t), choice_left(K,_,P,t), chooser(K,H),
    #count { X : choice_cand(K,X,H), holds(isPlaced(X,L),t), fixed_room(L,R), counted(R,t);
             X : choice_cand(K,X,H), holds(assume(isPlaced(X,L)),t), fixed_room(L,R), counted(R,t) } < P.
lb(t,openDoor,choice) :- choice_walled(t).
% Stops with more than one gripper (with one, control.lp's alternation is tighter
% door by door). A stop is a moveTo or a trip to a place. Things are picked up at
% the places they are (or are assumed, or a choice's candidates are): with G hands a
% stop picks up at most G (or more only by putting things down there, each putdown
% a step no term counts), so there are at least ceil(picks/G) stops at such places,
% and at least as many as those places still to stand at. Things are handed over
% at people and put on tables: at most G a stop, and at least one stop a person or
% table. Where no table to put on (or place to end next to) is also a place to pick
% up or look at, the two kinds of stop are different stops, and they add up. The
% place the robot stands at is a stop already made.
drop(H,t) :- wants(H,t).
drop(L,t) :- todo(_,L,t), dom(furniture,L).
drop(L,t) :- estimate_at(t), robot_near_goal(L).
may_pick(L,t) :- pick_place(L,t).
may_pick(L,t) :- search_at(_,L,t).
shared_stop(t) :- drop(L,t), may_pick(L,t).
shared_stop(t) :- drop(R,t), dom(room,R), goal_spot(L,R), may_pick(L,t).
at_pick(t) :- holds(isNear(robot,L),t), may_pick(L,t).
at_drop(t) :- holds(isNear(robot,L),t), drop(L,t).
at_drop(t) :- drop(R,t), at_spot(R,t).
% the I-th load (of G things) to pick up, and to hand over; the first may be done
% where the robot stands
pick_load(I,t) :- lower(t), grippers(N), most_loads(M), I = 1..M,
    #sum { 1,X : lb(t,pickup,X); C,K : choice_left(K,_,C,t) } >= (I-1)*N+1.
drop_load(I,t) :- lower(t), grippers(N), most_loads(M), I = 1..M,
    #sum { 1,X : lb(t,give,X); C,K : choice_left(K,C,_,t) } >= (I-1)*N+1.
object_search(t) :- search_at(X,_,t), unseen(X,t), not search_covered(X,t).
object_search(t) :- choice_left(K,_,P,t), P > 0, not choice_covered(K,t).
% The four sums of the stops at places to pick up at and of those to hand over at:
% each counts its loads or its places (and the moveIns door by door and a person's
% search stop come on top); the greatest of the four holds.
variant(t,stops(P,D)) :- lower(t), not one_gripper, not shared_stop(t), side(P), side(D).
bterm(t,pick(loads),1,I) :- pick_load(I,t).
bterm(t,pick(loads),-1,here) :- pick_load(1,t), at_pick(t).
bterm(t,pick(places),1,L) :- pick_place(L,t), stand(L,t), not holds(isNear(robot,L),t).
bterm(t,pick(places),1,search) :- object_search(t).
bterm(t,pick(places),1,second) :- two_choice_stops(t).
bterm(t,drop(loads),1,I) :- drop_load(I,t).
bterm(t,drop(loads),-1,here) :- drop_load(1,t), at_drop(t).
bterm(t,drop(places),1,L) :- drop(L,t), not holds(isNear(robot,L),t), not at_spot(L,t).
bterm(t,person_search,1,extra_stop) :- extra_stop(t).

#program bound_base.
side(loads). side(places).
uses(stops(P,D),acts) :- side(P), side(D).
uses(stops(P,D),doors) :- side(P), side(D).
uses(stops(P,D),person_search) :- side(P), side(D).
uses(stops(P,D),pick(P)) :- side(P), side(D).
uses(stops(P,D),drop(D)) :- side(P), side(D).

% Goal by goal (asp/serial.py), each goal's steps are chosen with the lower bound on
% the steps left at the end of its window added to their count: a plan that reaches
% the next goal as fast but picks up on the way (a free hand, the same shelf) what a
% later goal needs leaves a smaller bound. (One variant, all: the greatest of them
% would cost an atom for every sum it might take.)
#program state(t).
#external ahead(t).
#minimize { W@2,t,G,I : bterm(t,G,W,I), uses(all,G), ahead(t) }.
