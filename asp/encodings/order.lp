% Order the person stated ("give me the water, then the apple"): order(K1,K2) says goal
% K1 holds before goal K2 does. Ordered goals stay met once met (a thing handed over or
% put down; asp/goals.py orders no other), so "K2 never holds while K1 does not" is
% "K1 first". Left to itself the solver may pick either of two equally short plans.
#program check(t).
:- order(K1,K2), met(K2,t), not met(K1,t).

% The order the person said the goals in ("bring me a coke and a beer"), where nothing
% above orders them: among equally short plans the planner prefers one that meets
% them in that order (asp/said_order.py). Only where the plan found first is out of
% that order are these grounded, with said(K1,K2) facts, for the horizons searched,
% and solved once more with keep_said_order true: never grounded, they cannot sway
% the solver's other choices. (A #minimize level for the order would make every
% solve prove that level optimal too.)
#program said_base.
#external keep_said_order.
#program said_check(t).
:- keep_said_order, said(K1,K2), met(K2,t), not met(K1,t).
