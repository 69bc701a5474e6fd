"""A search for another of a thing someone holds says so in its report (issue 14)."""

from __future__ import annotations

from exec_fake_robot import FakeRobot
from exec_worlds import kb_of, world

from asp.planner import Planner
from asp.run import events as ev
from asp.run.executive import Executive
from kb.facts import Fact, Pred
from kb.frames import Action, Frame


def test_a_search_for_another_coke_ends_saying_who_has_the_known_one() -> None:
    spec = world(known="    - {id: coke1, type: coke, on: desk}")
    kb = kb_of(spec)
    kb.believe(Fact(Pred.IS_HELD, ("coke1", "jamie")), 1.0)
    executive = Executive(kb, FakeRobot(spec), Planner(time_limit_s=20.0))
    outcome = executive.run([Frame(Action.GET, object="coke")])
    assert outcome.status is ev.OutcomeStatus.FAILED
    assert "there was no coke where I looked: I searched" in outcome.reason
    assert "The coke I know of is with you." in outcome.reason
