"""The executive's half of asp: running a plan (the paper's loop, Algorithm 2).

The planner's half (goals, initial state, encoding, planner) stays in ``asp``; this
package runs what it plans: it executes each step on the robot, folds what the robot
saw into the KB, checks the rest of the plan against it and replans on a conflict.
Nothing of the planner's half imports this package.
"""
