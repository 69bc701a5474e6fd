"""Room-to-room trips as the doors they pass (the planner's last step with room travel).

Room to room (asp/encodings/travel.lp), a plan moves the robot with goTo and travel;
the executive and the robot know only the actions of asp/actions.py, so each trip
becomes the moveIns through the doors on its route (and the moveTo it ends with).
"""

from __future__ import annotations

from asp.actions import ROBOT, fact_of
from asp.initial_state import Problem
from asp.routes import router
from kb.facts import Pred

Occurs = list[tuple[int, tuple[str, tuple[str, ...]]]]
"""(step, (action, args)) in the order of the steps."""


def door_by_door(problem: Problem, occurs: Occurs) -> Occurs:
    """Return the steps with every room-to-room trip (goTo, travel) as the moveIns
    (and the moveTo) it stands for, numbered again from 1."""
    route = router(problem)
    # a trip starts in the room the robot is in: follow it from the start
    here = next(str(f.args[1]) for f in map(fact_of, problem.init)
                if f.pred is Pred.IN_ROOM and f.args[0] == ROBOT)
    steps: list[tuple[str, tuple[str, ...]]] = []
    for _, (name, args) in occurs:
        if name == "moveIn":
            here = args[0]
        if name not in ("goTo", "travel"):
            steps.append((name, args))
            continue
        target = args[-1]
        steps += [("moveIn", (into, room, door)) for door, room, into in route(here, target)]
        if name == "travel":
            steps.append(("moveTo", (args[0], target)))
        here = target
    return list(enumerate(steps, start=1))
