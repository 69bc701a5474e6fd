% Control knowledge for the search: constraints that cut plans with a useless or a
% mirrored step, and state invariants the actions keep. Each keeps at least one
% shortest plan, so plans stay minimal; they only spare the solver from proving the
% same thing many times over.

% Waiting: a plan shorter than the horizon ends in waits, once every goal holds, so
% one ground program serves both searches: step by step (the first horizon that has
% a plan has no wait in it) and anytime, where the planner grounds a horizon longer
% than the plan and clingo's optimisation cuts the real steps down (#minimize below).
% To find a first plan fast the planner reaches the goals one more at a time
% (part(K,t): goal K holds at t), the steps for those before fixed; the horizons past
% the last goal reached are waits (the external serial lets them wait early).
#program base.
raction(wait).
#external serial.

#program step(t).
:- occurs(wait,t), not serial, goal(K,_), not met(K,t-1).
:- occurs(wait,t-1), not occurs(wait,t).
#minimize { 1@2,t : occurs(A,t), A != wait }.

#program check(t).
#external part(K,t) : goal(K,_).
:- part(K,t), not met(K,t).
% (met shown: the planner keeps the steps up to where the goals first hold)
#show met(K,t) : met(K,t), serial.

% A give no goal wants, of a thing picked up on the way: the pickup and the give can
% both go, and the plan is two steps shorter (nothing takes a thing back from a
% person, and no goal wants it there). So only a thing in hand at the start may be
% handed to whoever stands there, to free a hand a step sooner than a putdown; and
% not goal by goal: a give cannot be undone, one that no goal wants could hand away
% what a later goal needs, and goal by goal nothing looks that far. (Not grounded:
% a third of the atoms of six goals in five rooms were gives.)
#program base.
wanted_give(O,H) :- cand(_,isHeld(O,H)), dom(human,H).
skip(give(O,H,G)) :- dom(object,O), dom(human,H), dom(gripper,G), not wanted_give(O,H),
    not held_at_start(O).  % (travel.lp)
#program step(t).
:- occurs(give(O,H,_),t), not cand(_,isHeld(O,H)), serial.

#program step(t).

% A move to a place is only worth making for what is done there: the next action
% must need the robot next to that place. (Any other next action either wipes the
% move out, as moveTo and moveIn do, or does not care, and can go first.)
acted(t) :- occurs(A,t), A != wait.
near_used(L,t) :- occurs(A,t), pre(A,isNear(robot,L)).
:- occurs(moveTo(L,_),t-1), acted(t), not near_used(L,t).

% Going through a door and straight back changes nothing a later step could need.
% (Unless the room is a waypoint, visit.lp: "go to the kitchen, then come back".)
:- occurs(moveIn(R2,R1,_),t-1), occurs(moveIn(R1,R2,_),t), not waypoint_room(R2).

% Twins are assumed instances nobody can tell apart (same type, same facts, same
% place): the first twin is always found first, so no plan is tried twice with the
% names swapped.
:- twin(I,J), occurs(findObj(J,L),t), holds(assume(isPlaced(I,L)),t-1).

% Invariants of every action (they hold after any step if they held before): the
% robot is in one room and next to one place, and a gripper holds one thing.
:- #count { R : holds(inRoom(robot,R),t) } > 1.
:- #count { L : holds(isNear(robot,L),t) } > 1.
:- dom(gripper,G), #count { O : holds(inHand(O,G),t) } > 1.

% Until a door is opened, the doors are as the problem says, so the robot goes from
% room to room along one fixed shortest path: a run of moveIns picks where it is
% heading (T) and then follows hop(R,T,Next), the planner's choice of next room on a
% shortest path from R to T through the doors open at the start. Any other way to T
% is longer or just as long: trying them all would only repeat the same proof.
opened(t) :- occurs(openDoor(_,_),t).
opened(t) :- opened(t-1).
moved_in(t) :- occurs(moveIn(_,_,_),t).
run_start(t) :- moved_in(t), not moved_in(t-1).
1 { heading(T,t) : hop(R1,T,_) } 1 :- occurs(moveIn(_,R1,_),t), run_start(t), not opened(t).
heading(T,t) :- heading(T,t-1), moved_in(t), not run_start(t).
:- occurs(moveIn(R2,R1,_),t), heading(T,t), not hop(R1,T,R2).
:- heading(T,t-1), acted(t), not moved_in(t), not opened(t), not holds(inRoom(robot,T),t-1).

% A door is opened to be passed, and at once: whatever comes between could come first
% (nothing else needs it open), and a door opened at the end is a step for nothing.
:- occurs(openDoor(D,R),t-1), not occurs(moveIn(_,R,D),t).
#program check(t).
:- query(t), occurs(openDoor(_,_),t).
#program step(t).

% Looking for an object is only worth doing right before picking it up (unless where
% it is makes part of the goal): it can always wait until then, nothing else needs it.
:- occurs(findObj(O,L),t-1), acted(t), not occurs(pickup(O,L,_),t), not place_goal(O).

% Twins found at the same place are picked up in order too.
:- twin(I,J), occurs(pickup(J,L,_),t), holds(isPlaced(I,L),t-1).

% The grippers are alike: whatever one holds, another could hold the same way from
% then on. So a pickup takes the first empty gripper (by id), and no plan is tried
% again with the grippers swapped; unless a goal says which gripper holds what.
:- occurs(pickup(_,_,G),t), dom(gripper,G2), G2 < G, holds(empty(G2),t-1), not gripper_goal.
#program base.
gripper_goal :- cand(_,inHand(_,_)).

#program base.
place_goal(O) :- cand(_,isPlaced(O,_)).
place_goal(O) :- cand(_,inRoom(O,_)).

% A lower bound on the steps still needed at t, for deliveries to people (and puts on
% furniture, or into a room) where every candidate is needed (A* style: a horizon
% that leaves too few steps is cut at once, not after trying every order of the
% deliveries). Each term counts one kind of
% action the rest of any plan must contain, so the sum never overestimates:
% a give per item still to deliver, a pickup per item not in hand, a findObj per
% item not seen, a moveTo per place still to stand at, and as many moveIns as the
% rooms still to enter, or as the longest trip an item still needs (from here to
% where it is, then on to its person), whichever is more. dist/3 counts doors open
% or not, so opening one never makes a trip shorter than it says; travelling room to
% room (travel.lp) a trip to a place is one step with its moveTo, and there is no dist/3
% (nothing but the moveTo steps is counted for moving). The
% planner asks for the bound at every step (estimate) only where it pays, with three
% deliveries or more; at the start (start_bound) always, so that it can ground the
% first horizon worth solving in one go instead of one step at a time.
#program base.
estimate_at(0) :- start_bound.
fixed_room(L,R) :- dom(furniture,L), holds(inRoom(L,R),0).
all_needed(K) :- goal(K,N), N = #count { F : cand(K,F) }.
needed(X,H) :- all_needed(K), cand(K,isHeld(X,H)), dom(human,H).
% A put ("put the cup on the kitchen table") counts as a delivery to that table: a
% pickup, a putdown (counted as the give), a stand there and a trip to its room.
needed_on(X,L) :- all_needed(K), cand(K,isPlaced(X,L)), dom(furniture,L).
% A thing to bring into a room ("bring five pepsis to the living room") is put down
% on a placement there (its goal spot): a delivery to the room, as a put is to a table.
needed_in(X,R) :- all_needed(K), cand(K,inRoom(X,R)), dom(object,X), dom(room,R).
goal_spot(L,R) :- needed_in(_,R), fixed_room(L,R), fact(placement(L)).
goal_spot(L,R) :- chooser(_,R), dom(room,R), fixed_room(L,R), fact(placement(L)).
% A choice ("give Alex a book", "put three cups on the table", "bring two pepsis to
% the living room": any N of the candidates) for one person, table or room: N gives
% (or putdowns) and N pickups at least, whichever items they are.
choice_cand(K,X,H) :- cand(K,isHeld(X,H)), dom(human,H).
choice_cand(K,X,L) :- cand(K,isPlaced(X,L)), dom(furniture,L).
choice_cand(K,X,R) :- cand(K,inRoom(X,R)), dom(object,X), dom(room,R).
given_cand(K,isHeld(X,H)) :- choice_cand(K,X,H), cand(K,isHeld(X,H)).
given_cand(K,isPlaced(X,L)) :- choice_cand(K,X,L), cand(K,isPlaced(X,L)).
given_cand(K,inRoom(X,R)) :- choice_cand(K,X,R), cand(K,inRoom(X,R)).
other_cand(K) :- cand(K,F), not given_cand(K,F).
chooser(K,H) :- goal(K,_), not all_needed(K), not other_cand(K), choice_cand(K,_,H),
    1 = #count { H2 : choice_cand(K,_,H2) }.

#program state(t).
estimate_at(t) :- estimate.
todo(X,H,t) :- estimate_at(t), needed(X,H), not holds(isHeld(X,H),t).
% A thing only assumed at its goal spot may be met by looking (findObj) alone: a
% look it needs at least, nothing more.
found_there(X,L,t) :- estimate_at(t), needed_on(X,L), holds(assume(isPlaced(X,L)),t).
found_there(X,R,t) :- estimate_at(t), needed_in(X,R), holds(assume(isPlaced(X,L)),t),
    goal_spot(L,R).
todo(X,L,t) :- estimate_at(t), needed_on(X,L), not holds(isPlaced(X,L),t), not found_there(X,L,t).
todo(X,R,t) :- estimate_at(t), needed_in(X,R), not holds(inRoom(X,R),t), not found_there(X,R,t).
carried(X,t) :- todo(X,_,t), holds(isHeld(X,robot),t).
% (a thing only assumed at the table or in the room is met by a look, counted as met)
choice_given(K,N-D,t) :- estimate_at(t), chooser(K,H), goal(K,N),
    D = #count { X : cand(K,isHeld(X,H)), holds(isHeld(X,H),t);
                 X : cand(K,isPlaced(X,H)), holds(isPlaced(X,H),t);
                 X : cand(K,isPlaced(X,H)), holds(assume(isPlaced(X,H)),t);
                 X : cand(K,inRoom(X,H)), holds(inRoom(X,H),t);
                 X : cand(K,inRoom(X,H)), holds(assume(isPlaced(X,L)),t), goal_spot(L,H) },
    D < N.
choice_carried(K,C,t) :- choice_given(K,_,t), chooser(K,H),
    C = #count { X : choice_cand(K,X,H), holds(isHeld(X,robot),t) }.
% G gives and P pickups still to do
choice_left(K,G,G-C,t) :- choice_given(K,G,t), choice_carried(K,C,t), C <= G.
choice_left(K,G,0,t) :- choice_given(K,G,t), choice_carried(K,C,t), C > G.
wants(H,t) :- todo(_,H,t).
wants(H,t) :- choice_left(K,_,_,t), chooser(K,H).
% A room things go into is a stop (a moveTo to any goal spot there) that the robot
% has made already if it stands at one. (The rules below take rooms in beside people
% and tables as literals and rules of their own: for a problem with no room to fill
% they ground to the very program they did before, and the solver's choices stay.)
at_spot(R,t) :- wants(R,t), dom(room,R), holds(isNear(robot,L),t), goal_spot(L,R).
seen_at(X,L,t) :- todo(X,_,t), not carried(X,t), holds(isPlaced(X,L),t).
unseen(X,t) :- todo(X,_,t), not carried(X,t), not seen_at(X,_,t).
stand(L,t) :- seen_at(X,L,t).
stand(H,t) :- wants(H,t).
enter(R,t) :- seen_at(_,L,t), fixed_room(L,R).
enter(R,t) :- wants(H,t), holds(inRoom(H,R),t).
enter(R,t) :- wants(R,t), dom(room,R).
lower(t) :- estimate_at(t).
lb(t,give,X) :- todo(X,_,t).
lb(t,pickup,X) :- todo(X,_,t), not carried(X,t).
lb(t,find,X) :- unseen(X,t).
lb(t,find,X) :- found_there(X,_,t).
lb(t,moveTo,L) :- stand(L,t), not holds(isNear(robot,L),t), not at_spot(L,t).
% A person nobody has seen yet must be found (only findPerson puts a person in a
% room), and something must be looked for from a place it is assumed at: if none of
% those places is already a place to stand at, that is one more moveTo at least.
unlocated(H,t) :- wants(H,t), not holds(inRoom(H,_),t), not dom(room,H).
lb(t,findPerson,H) :- unlocated(H,t).
search_at(X,L,t) :- unseen(X,t), holds(assume(isPlaced(X,L)),t).
search_at(H,L,t) :- unlocated(H,t), holds(assume(isNear(H,L)),t).
search_covered(X,t) :- search_at(X,L,t), stand(L,t).
search_covered(X,t) :- search_at(X,L,t), holds(isNear(robot,L),t).
lb(t,moveTo,search) :- search_at(X,_,t), not search_covered(X,t).
person_room(H,R,t) :- todo(_,H,t), holds(inRoom(H,R),t).
person_room(R,R,t) :- todo(_,R,t), dom(room,R).
person_room(H,R,t) :- todo(_,H,t), not holds(inRoom(H,_),t), holds(assume(isNear(H,L)),t), fixed_room(L,R).
item_room(X,R,t) :- seen_at(X,L,t), fixed_room(L,R).
item_room(X,R,t) :- unseen(X,t), holds(assume(isPlaced(X,L)),t), fixed_room(L,R).
trip(X,D1+D2,t) :- item_room(X,R1,t), todo(X,H,t), person_room(H,R2,t),
    holds(inRoom(robot,R0),t), dist(R0,R1,D1), dist(R1,R2,D2).
trip(X,D,t) :- carried(X,t), todo(X,H,t), person_room(H,R,t), holds(inRoom(robot,R0),t), dist(R0,R,D).
shortest_trip(X,D,t) :- todo(X,_,t), D = #min { E : trip(X,E,t) }, D < #sup.
rooms_left(C,t) :- C = #count { R : enter(R,t), not holds(inRoom(robot,R),t) }.
% With one gripper every door an item still has to pass is a moveIn with that item
% in hand, and the robot goes empty-handed to each item it has still to fetch (from
% where it is, or from a room it still has to deliver to): those moveIns add up.
carry(X,D,t) :- todo(X,H,t), not carried(X,t),
    D = #min { E,R1,R2 : item_room(X,R1,t), person_room(H,R2,t), dist(R1,R2,E) }, D < #sup.
carry(X,D,t) :- carried(X,t), todo(X,H,t),
    D = #min { E,R : person_room(H,R,t), holds(inRoom(robot,R0),t), dist(R0,R,E) }, D < #sup.
from_room(R,t) :- todo(_,_,t), holds(inRoom(robot,R),t).
from_room(R,t) :- todo(_,H,t), person_room(H,R,t).
arrive(X,D,t) :- todo(X,_,t), not carried(X,t),
    D = #min { E,R,R1 : from_room(R,t), item_room(X,R1,t), dist(R,R1,E) }, D < #sup.
% A choice ("give Mary an apple" and "Alex too": one of the same two apples each) is
% carried and fetched the same way: each of the P things it still has to pick up is
% carried from a room some candidate is in to the room it goes to, and reached
% empty-handed from a room a trip may start from (after a handover to its person
% too); at least the nearest, P times.
choice_done(K,X,t) :- one_gripper, choice_left(K,_,_,t), chooser(K,H), choice_cand(K,X,H),
    holds(isPlaced(X,H),t).
choice_done(K,X,t) :- one_gripper, choice_left(K,_,_,t), chooser(K,H), choice_cand(K,X,H),
    holds(assume(isPlaced(X,H)),t).
choice_done(K,X,t) :- one_gripper, choice_left(K,_,_,t), chooser(K,R), choice_cand(K,X,R),
    holds(assume(isPlaced(X,L)),t), goal_spot(L,R).
choice_room(K,R,t) :- one_gripper, choice_left(K,_,P,t), P > 0, chooser(K,H), choice_cand(K,X,H),
    holds(isPlaced(X,L),t), fixed_room(L,R), not choice_done(K,X,t).
choice_room(K,R,t) :- one_gripper, choice_left(K,_,P,t), P > 0, chooser(K,H), choice_cand(K,X,H),
    holds(assume(isPlaced(X,L)),t), fixed_room(L,R), not choice_done(K,X,t).
choice_dest(K,R,t) :- one_gripper, choice_left(K,_,_,t), chooser(K,H), dom(human,H),
    holds(inRoom(H,R),t).
choice_dest(K,R,t) :- one_gripper, choice_left(K,_,_,t), chooser(K,H), dom(human,H),
    not holds(inRoom(H,_),t), holds(assume(isNear(H,L)),t), fixed_room(L,R).
choice_dest(K,R,t) :- one_gripper, choice_left(K,_,_,t), chooser(K,L), fixed_room(L,R).
choice_dest(K,R,t) :- one_gripper, choice_left(K,_,_,t), chooser(K,R), dom(room,R).
from_room(R,t) :- choice_dest(_,R,t).
from_room(R,t) :- one_gripper, choice_left(_,_,_,t), holds(inRoom(robot,R),t).
% A choice's things only assumed somewhere are looked for before they are picked up:
% as many looks as it has pickups left beyond the candidates seen. (These terms are
% counted with one gripper only, as the alternation is: with more, the goal-by-goal
% search weighs the bound's first variant, and on benchmarks/hard_plan_bench.py the
% new terms made its plans longer.)
choice_seen(K,S,t) :- one_gripper, choice_left(K,_,P,t), P > 0, chooser(K,H),
    S = #count { X : choice_cand(K,X,H), holds(isPlaced(X,_),t), not choice_done(K,X,t) }.
choice_carry(K,P*D,t) :- one_gripper, choice_left(K,_,P,t), P > 0,
    D = #min { E,R1,R2 : choice_room(K,R1,t), choice_dest(K,R2,t), dist(R1,R2,E) }, D < #sup.
choice_arrive(K,P*D,t) :- one_gripper, choice_left(K,_,P,t), P > 0,
    D = #min { E,R,R1 : from_room(R,t), choice_room(K,R1,t), dist(R,R1,E) }, D < #sup.
% Only the first of those empty-handed trips starts where the robot is now: each
% later one starts where a thing was handed over or put down (a room a goal delivers
% to), and with a thing in hand the first does too. Where every thing still to fetch
% has both distances, the trips count the later distance each, and the first the
% difference for the thing fetched first (the least over them), instead.
later_room(R,t) :- one_gripper, todo(_,H,t), person_room(H,R,t).
later_room(R,t) :- choice_dest(_,R,t).
later_arrive(X,D,t) :- one_gripper, arrive(X,_,t),
    D = #min { E,R,R1 : later_room(R,t), item_room(X,R1,t), dist(R,R1,E) }, D < #sup.
first_arrive(X,D,t) :- one_gripper, arrive(X,_,t), holds(inRoom(robot,R0),t),
    D = #min { E,R1 : item_room(X,R1,t), dist(R0,R1,E) }, D < #sup.
choice_later(K,D,t) :- choice_arrive(K,_,t),
    D = #min { E,R,R1 : later_room(R,t), choice_room(K,R1,t), dist(R,R1,E) }, D < #sup.
choice_first(K,D,t) :- choice_arrive(K,_,t), holds(inRoom(robot,R0),t),
    D = #min { E,R1 : choice_room(K,R1,t), dist(R0,R1,E) }, D < #sup.
unordered_fetch(t) :- one_gripper, todo(X,_,t), not carried(X,t), not later_arrive(X,_,t).
unordered_fetch(t) :- one_gripper, todo(X,_,t), not carried(X,t), not first_arrive(X,_,t).
unordered_fetch(t) :- one_gripper, choice_left(K,_,P,t), P > 0, not choice_later(K,_,t).
unordered_fetch(t) :- one_gripper, choice_left(K,_,P,t), P > 0, not choice_first(K,_,t).
in_hand(t) :- one_gripper, carried(_,t).
in_hand(t) :- one_gripper, choice_carried(_,C,t), C > 0.
ordered_fetch(t) :- lower(t), one_gripper, not unordered_fetch(t).
first_fetch(M,t) :- ordered_fetch(t), not in_hand(t),
    M = #min { F-D,X : first_arrive(X,F,t), later_arrive(X,D,t);
               F-D,K : choice_first(K,F,t), choice_later(K,D,t) }, M < #sup.
one_gripper :- 1 = #count { G : dom(gripper,G) }.
% Room to room (travel.lp) the trips are the moveTo steps counted above: no moveIns.
moves_left(M,t) :- not room_travel,
    M = #max { C : rooms_left(C,t); D : shortest_trip(_,D,t) },
    M > 0, M < #sup.
lb(t,moveIn,M) :- moves_left(M,t).

lower(t) :- choice_left(_,_,_,t).
% The bound is the greatest of a few sums (variants), each of terms in groups
% (bterm(t,Group,Weight,Id)); the check below cuts a horizon any of them rules out.
% (One constraint a variant: a steps_left(t,S) atom for every sum S it might take
% cost four times the grounding.) The actions other than moving, and every stop
% and moveIn counted one by one:
variant(t,all) :- lower(t).
bterm(t,acts,1,(A,Y)) :- lb(t,A,Y), A != moveIn, A != moveTo.
bterm(t,acts,G,(give,K)) :- choice_left(K,G,_,t).
bterm(t,acts,P,(pickup,K)) :- choice_left(K,_,P,t).
bterm(t,acts,P-S,(find,K)) :- choice_left(K,_,P,t), choice_seen(K,S,t), P > S.
bterm(t,stands,1,(moveTo,Y)) :- lb(t,moveTo,Y).
bterm(t,doors,M,moveIn) :- lb(t,moveIn,M).
% With one gripper the robot stands at a pickup place and at a person in turn, one
% item after another, so each pickup and each give needs a moveTo of its own, but
% the first if the robot already stands where it can pick something up, or next to
% a person it carries something for.
handovers(C,t) :- lower(t), one_gripper,
    C = #sum { 1,X,pickup : lb(t,pickup,X); 1,X,give : lb(t,give,X);
               G,K,give : choice_left(K,G,_,t); P,K,pickup : choice_left(K,_,P,t) }.
stands_now(t) :- holds(isNear(robot,L),t), pick_place(L,t).
stands_now(t) :- carried(X,t), todo(X,H,t), holds(isNear(robot,H),t).
stands_now(t) :- carried(X,t), todo(X,R,t), at_spot(R,t).
stands_now(t) :- choice_left(K,_,_,t), chooser(K,H), choice_cand(K,X,H),
    holds(isHeld(X,robot),t), holds(isNear(robot,H),t).
stands_now(t) :- choice_left(K,_,_,t), chooser(K,R), choice_cand(K,X,R),
    holds(isHeld(X,robot),t), at_spot(R,t).
alternate(C-1,t) :- handovers(C,t), C > 0, stands_now(t).
alternate(C,t) :- handovers(C,t), not stands_now(t).
% Finding a person takes a stand at a place they are assumed near; unless that can be
% a place where something is picked up, or where the robot stands now, it is one
% more stop between the others (one at least, however many people).
pick_place(L,t) :- seen_at(_,L,t).
pick_place(L,t) :- choice_left(K,_,P,t), P > 0, chooser(K,H), choice_cand(K,X,H),
    holds(isPlaced(X,L),t).
pick_place(L,t) :- unseen(X,t), search_at(X,L,t).
found_on_the_way(H,t) :- unlocated(H,t), search_at(H,L,t), pick_place(L,t).
found_on_the_way(H,t) :- unlocated(H,t), search_at(H,L,t), holds(isNear(robot,L),t).
extra_stop(t) :- unlocated(H,t), not found_on_the_way(H,t).
% People each assumed at one place only, none a place to pick up or put down at: a
% stop at each of those places ("give Mary an apple and Alex one": the sofa and the bed).
lone_search(H,L,t) :- one_gripper, unlocated(H,t), not found_on_the_way(H,t), search_at(H,L,t),
    not drop_spot(L,t), 1 = #count { L2 : search_at(H,L2,t) }.
search_stops(C,t) :- one_gripper, extra_stop(t), C = #count { L : lone_search(_,L,t) }, C > 1.
% A thing still to pick up that lies (or is assumed) where something is put down may
% be picked up right after that putdown: one stop fewer for each. (A thing set down
% there only to be picked up again saves at most a stop for each of its two extra
% steps.) A choice with a candidate there may pick up all it needs there: no alternation.
drop_spot(L,t) :- todo(_,L,t), dom(furniture,L).
drop_spot(L,t) :- todo(_,R,t), dom(room,R), goal_spot(L,R).
drop_spot(L,t) :- choice_left(K,_,_,t), chooser(K,L), dom(furniture,L).
drop_spot(L,t) :- choice_left(K,_,_,t), chooser(K,R), dom(room,R), goal_spot(L,R).
picked_at_drop(X,t) :- lb(t,pickup,X), seen_at(X,L,t), drop_spot(L,t).
picked_at_drop(X,t) :- lb(t,pickup,X), unseen(X,t), holds(assume(isPlaced(X,L)),t), drop_spot(L,t).
put_left(t) :- choice_left(K,_,P,t), P > 0, chooser(K,H), choice_cand(K,X,H),
    holds(isPlaced(X,L),t), drop_spot(L,t).
put_left(t) :- choice_left(K,_,P,t), P > 0, chooser(K,H), choice_cand(K,X,H),
    holds(assume(isPlaced(X,L)),t), drop_spot(L,t).
variant(t,one) :- lower(t), one_gripper, not put_left(t).
bterm(t,alternation,-1,(picked_at_drop,X)) :- picked_at_drop(X,t).
bterm(t,alternation,M,alternate) :- alternate(M,t).
bterm(t,alternation,1,extra_stop) :- extra_stop(t).
bterm(t,alternation,C-1,more_search_stops) :- search_stops(C,t).
bterm(t,alternation,D,(carry,X)) :- carry(X,D,t).
bterm(t,alternation,D,(arrive,X)) :- arrive(X,D,t), not ordered_fetch(t).
bterm(t,alternation,D,(choice_carry,K)) :- choice_carry(K,D,t).
bterm(t,alternation,D,(choice_arrive,K)) :- choice_arrive(K,D,t), not ordered_fetch(t).
bterm(t,alternation,D,(arrive,X)) :- later_arrive(X,D,t), ordered_fetch(t).
bterm(t,alternation,P*D,(choice_arrive,K)) :- choice_later(K,D,t), ordered_fetch(t),
    choice_left(K,_,P,t).
bterm(t,alternation,M,first_fetch) :- first_fetch(M,t).
% the bound at the start, which the planner reads to skip the horizons it rules out
steps_left(t,S) :- t = 0, variant(t,V), S = #sum { W,G,I : bterm(t,G,W,I), uses(V,G) }.

#program base.
uses(all,acts). uses(all,stands). uses(all,doors).
uses(one,acts). uses(one,alternation).

% (A program of its own, which the planner grounds only for the horizons it will
% query: those the start bound rules out would only cost grounding, T x t sums.)
#program limit(t).
:- query(t), variant(T,V), T < t, #sum { W,G,I : bterm(T,G,W,I), uses(V,G) } > t - T.
