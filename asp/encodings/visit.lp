% Waypoints: places the robot passes in turn on its way to where it ends ("go to the
% kitchen, then the bedroom, then come back to me"). waypoint(V,F) says the V-th (from
% 1) is where F holds of the robot (inRoom(robot,R) or isNear(robot,L)); F need hold at
% one step only, after the waypoint before it, and not at the end. The robot's own
% goal row after_waypoints(K) counts as met only once it has passed them all, so both
% searches (step by step: query(t); goal by goal: part(K,t)) wait for them.
#program base.
#defined way_after/2.
#defined way_before/2.
last_waypoint(N) :- waypoint(N,_), not waypoint(N+1,_).
waypoint_room(R) :- waypoint(_,inRoom(robot,R)).
waypoint_place(L) :- waypoint(_,isNear(robot,L)).
% Room to room (travel.lp), a trip into a waypoint's room is one step too.
goto_end(R) :- room_travel, waypoint_room(R).

#program check(t).
% A waypoint said after a "then" is passed in the order said among the other goals
% ("take the remote to Mary, then come back to me, then put a cup on my desk"): only
% once the rows said before it hold (way_after(V,K)), and before those said after it
% do (way_before(V,K)). Rows met at the start are in neither (asp/instance.py).
unready(V,t) :- way_after(V,K), not met(K,t).
passed(1,t) :- waypoint(1,F), holds(F,t), not unready(1,t).
passed(V,t) :- waypoint(V,F), holds(F,t), passed(V-1,t-1), V > 1, not unready(V,t).
passed(V,t) :- passed(V,t-1).
:- way_before(V,K), met(K,t), not passed(V,t).
:- query(t), last_waypoint(N), not passed(N,t).
:- part(K,t), after_waypoints(K), last_waypoint(N), not passed(N,t).
#show passed(V,t) : passed(V,t), serial.
#show after_waypoints(K) : after_waypoints(K), serial.

#program step(t).
% Waiting is for after every goal, the waypoints too (control.lp).
:- occurs(wait,t), not serial, last_waypoint(N), not passed(N,t-1).
% A move to a waypoint is made for being there: whatever comes next (control.lp cuts
% a move that the next action does not use).
near_used(L,t) :- waypoint_place(L), acted(t).
% Arrived in a waypoint's room, the robot may head on at once: a new run of moveIns.
run_start(t) :- moved_in(t), moved_in(t-1), heading(T,t-1), holds(inRoom(robot,T),t-1),
    waypoint_room(T).
