% Order the person stated ("give me the water, then the apple"): order(K1,K2) says goal
% K1 holds before goal K2 does. Ordered goals stay met once met (a thing handed over or
% put down; asp/goals.py orders no other), so "K2 never holds while K1 does not" is
% "K1 first". Left to itself the solver may pick either of two equally short plans.
#program check(t).
:- order(K1,K2), met(K2,t), not met(K1,t).
