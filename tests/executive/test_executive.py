"""The executive over a scripted robot: replanning, assumptions, retries, faults, stop."""

from __future__ import annotations

import threading
from collections.abc import Iterator

import pytest
from exec_fake_robot import FakeRobot
from exec_worlds import SIDE_DOOR, kb_of, world

from asp.initial_state import Problem
from asp.planner import Planner
from asp.result import PlanResult
from asp.run import events as ev
from asp.run.executive import Executive, Limits
from kb.frames import Action, Attr, Frame, Modifier
from kb.store import KnowledgeBase, KnowledgeBaseError
from kb.worldspec import WorldSpec

BRING_COKE = [Frame(Action.BRING, object="coke", goal="speaker")]
BRING_COKE_FROM_KITCHEN = [Frame(Action.BRING, object="coke", source="kitchen", goal="speaker")]
BRING_BOWL = [Frame(Action.BRING, object="bowl", goal="speaker")]


@pytest.fixture(scope="module")
def planner() -> Iterator[Planner]:
    yield Planner(time_limit_s=20.0)


class Run:
    """One executive over a fake robot, recording every event."""

    def __init__(
        self, spec: WorldSpec, planner: Planner, limits: Limits | None = None, **faults: object
    ):
        self.kb = kb_of(spec)
        self.robot = FakeRobot(spec, **faults)  # type: ignore[arg-type]
        self.events: list[ev.ExecutiveEvent] = []
        self.executive = Executive(self.kb, self.robot, planner, [self.events.append], limits)

    def of(self, kind: type[ev.ExecutiveEvent]) -> list[ev.ExecutiveEvent]:
        return [e for e in self.events if isinstance(e, kind)]

    def actions(self) -> list[str]:
        return [f"{s.action}({','.join(s.args)})" for s in self.robot.executed]


def test_a_conflict_on_a_later_step_is_caught_before_the_robot_gets_there(planner: Planner) -> None:
    # The KB believes a coke in the cupboard; it is gone. Entering the kitchen the robot
    # sees the cupboard is empty, before it goes to look there.
    spec = world(known="    - {id: coke1, type: coke, on: cupboard}")
    run = Run(spec, planner)
    run.executive.run(BRING_COKE)
    conflict = run.of(ev.Conflict)[0]
    assert isinstance(conflict, ev.Conflict) and conflict.later
    assert f"{conflict.step.action}({','.join(conflict.step.args)})" not in run.actions()


def test_a_missing_object_makes_the_robot_replan(planner: Planner) -> None:
    spec = world(
        truth="    - {id: coke9, type: coke, on: dining_table}",
        known="    - {id: coke1, type: coke, on: cupboard}",
    )
    run = Run(spec, planner)
    outcome = run.executive.run(BRING_COKE)
    assert outcome.replans >= 1 and run.of(ev.Replanned)


def test_each_new_assumption_goes_to_another_place(planner: Planner) -> None:
    spec = world(truth="    - {id: coke1, type: coke, on: dining_table}")
    run = Run(spec, planner)
    outcome = run.executive.run(BRING_COKE)
    places = [e.place for e in run.of(ev.Assumed) if isinstance(e, ev.Assumed)]
    assert outcome.ok and len(places) == len(set(places)) >= 2


def test_a_coke_told_in_the_kitchen_is_looked_for_on_the_table_first(planner: Planner) -> None:
    spec = world(truth="    - {id: coke1, type: coke, on: cupboard}")
    run = Run(spec, planner)
    run.executive.run(BRING_COKE_FROM_KITCHEN)
    first = run.of(ev.Assumed)[0]
    assert isinstance(first, ev.Assumed) and first.place == "kitchen_table"


def test_the_found_coke_is_brought_to_the_speaker(planner: Planner) -> None:
    spec = world(truth="    - {id: coke1, type: coke, on: cupboard}")
    run = Run(spec, planner)
    outcome = run.executive.run(BRING_COKE_FROM_KITCHEN)
    assert (
        outcome.ok
        and run.actions()[-1].startswith("give(")
        and run.actions()[-1].endswith(",jamie,hand)")
    )


def test_a_failed_grasp_is_tried_once_more_then_reported(planner: Planner) -> None:
    spec = world(
        truth="    - {id: bowl1, type: bowl, on: kitchen_table}",
        known="    - {id: bowl1, type: bowl, on: kitchen_table}",
    )
    run = Run(spec, planner, fail_grasps={"bowl1": 2})
    outcome = run.executive.run(BRING_BOWL)
    assert run.actions().count("pickup(bowl1,kitchen_table,hand)") == 2
    assert outcome.status is ev.OutcomeStatus.FAILED and "pick up the bowl" in outcome.reason


def test_after_a_failed_grasp_the_robot_goes_back_to_the_speaker(planner: Planner) -> None:
    spec = world(
        truth="    - {id: bowl1, type: bowl, on: kitchen_table}",
        known="    - {id: bowl1, type: bowl, on: kitchen_table}",
    )
    run = Run(spec, planner, fail_grasps={"bowl1": 2})
    run.executive.run(BRING_BOWL)
    assert run.actions()[-1] == "moveTo(jamie,study)"


def test_a_grasp_that_slips_once_succeeds_on_the_second_try(planner: Planner) -> None:
    spec = world(
        truth="    - {id: bowl1, type: bowl, on: kitchen_table}",
        known="    - {id: bowl1, type: bowl, on: kitchen_table}",
    )
    run = Run(spec, planner, fail_grasps={"bowl1": 1})
    assert run.executive.run(BRING_BOWL).ok


def test_a_better_instance_seen_on_the_way_gives_a_shorter_plan(planner: Planner) -> None:
    # Believed: a coke on the dining table. Entering the kitchen the robot sees one on
    # the kitchen table, which is nearer.
    spec = world(
        truth="    - {id: coke1, type: coke, on: dining_table}\n"
        "    - {id: coke2, type: coke, on: kitchen_table}",
        known="    - {id: coke1, type: coke, on: dining_table}",
    )
    run = Run(spec, planner)
    outcome = run.executive.run(BRING_COKE)
    chance = run.of(ev.Opportunity)[0]
    assert isinstance(chance, ev.Opportunity) and chance.adopted
    assert outcome.ok and not any("dining" in a for a in run.actions())


def test_a_better_instance_seen_is_said_in_plain_words(planner: Planner) -> None:
    spec = world(
        truth="    - {id: coke1, type: coke, on: dining_table}\n"
        "    - {id: coke2, type: coke, on: kitchen_table}",
        known="    - {id: coke1, type: coke, on: dining_table}",
    )
    run = Run(spec, planner)
    run.executive.run(BRING_COKE)
    chance = run.of(ev.Opportunity)[0]
    assert isinstance(chance, ev.Opportunity) and chance.words == "a coke on the kitchen table"
    reasons = [e.reason for e in run.of(ev.Replanned) if isinstance(e, ev.Replanned)]
    assert any(r.startswith("I'll take a coke on the kitchen table I just saw rather than")
               for r in reasons)
    assert not any("assumptions" in r or "_" in r for r in reasons)


def test_a_skill_that_hangs_is_cut_off_and_reported(planner: Planner) -> None:
    spec = world(known="    - {id: coke1, type: coke, on: cupboard}")
    limits = Limits(step_timeout_s=0.2, watchdog_grace_s=0.1)
    run = Run(spec, planner, limits, hang_on="moveIn")
    outcome = run.executive.run(BRING_COKE)
    assert outcome.status is ev.OutcomeStatus.TIMEOUT and "stopped answering" in outcome.reason


def test_a_stop_request_ends_the_task_between_steps(planner: Planner) -> None:
    spec = world(
        truth="    - {id: coke1, type: coke, on: cupboard}",
        known="    - {id: coke1, type: coke, on: cupboard}",
    )
    run = Run(spec, planner)
    run.executive.listeners.append(
        lambda e: run.executive.request_stop() if isinstance(e, ev.StepDone) else None
    )
    outcome = run.executive.run(BRING_COKE)
    assert outcome.status is ev.OutcomeStatus.STOPPED and len(run.robot.executed) == 1


def test_a_fault_while_recording_a_step_leaves_the_kb_as_before_it(
    planner: Planner, monkeypatch: pytest.MonkeyPatch
) -> None:
    spec = world(
        truth="    - {id: coke1, type: coke, on: cupboard}",
        known="    - {id: coke1, type: coke, on: cupboard}",
    )
    run = Run(spec, planner)
    before: list[object] = []
    run.executive.listeners.append(
        lambda e: (
            before.append(run.kb.beliefs())
            if isinstance(e, ev.StepStarted) and not before
            else None
        )
    )

    def full(self: KnowledgeBase, place: str) -> None:
        raise KnowledgeBaseError("the disk is full")

    monkeypatch.setattr(KnowledgeBase, "mark_searched", full)
    outcome = run.executive.run(BRING_COKE)
    assert outcome.status is ev.OutcomeStatus.FAILED and run.kb.beliefs() == before[0]


def test_explain_names_the_step_the_goal_and_the_assumptions(planner: Planner) -> None:
    spec = world(truth="    - {id: coke1, type: coke, on: kitchen_table}")
    run = Run(spec, planner)
    said: list[str] = []
    run.executive.listeners.append(
        lambda e: said.append(run.executive.explain()) if isinstance(e, ev.StepStarted) else None
    )
    run.executive.run(BRING_COKE_FROM_KITCHEN)
    assert "go into the kitchen" in said[0]
    assert "bring a coke to Jamie" in said[0]
    assert "the coke is on the kitchen table" in said[0]


def test_explain_when_idle_says_so(planner: Planner) -> None:
    run = Run(world(), planner)
    assert run.executive.explain() == "I am not doing anything at the moment."


class HeldPlanner:
    """A planner that makes its first plan only when released, as a slow one would."""

    def __init__(self, planner: Planner) -> None:
        self.planner = planner
        self.asked = threading.Event()
        self.release = threading.Event()

    def plan(self, problem: Problem) -> PlanResult:
        self.asked.set()
        self.release.wait(30)
        return self.planner.plan(problem)

    def __getattr__(self, name: str) -> object:
        return getattr(self.planner, name)


def test_why_while_the_first_plan_is_made_is_answered_with_its_first_step(
    planner: Planner,
) -> None:
    spec = world(truth="    - {id: coke1, type: coke, on: kitchen_table}")
    held = HeldPlanner(planner)
    run = Run(spec, held)  # type: ignore[arg-type]
    task = threading.Thread(target=run.executive.run, args=(BRING_COKE_FROM_KITCHEN,))
    task.start()
    assert held.asked.wait(30)
    assert run.executive.explain(wait_s=0.01).startswith("I am working out a plan to bring")
    threading.Timer(0.2, held.release.set).start()
    answer = run.executive.explain(wait_s=30)
    task.join(60)
    assert answer.startswith("I am about to go into the kitchen (step 1 of")


def test_a_failure_report_names_the_false_premise(planner: Planner) -> None:
    run = Run(world(), planner)
    outcome = run.executive.run(BRING_COKE_FROM_KITCHEN)
    assert outcome.status is ev.OutcomeStatus.FAILED
    assert outcome.reason.startswith("there was no coke in the kitchen")
    assert "I searched the kitchen table, the cupboard" in outcome.reason


def test_a_failure_report_names_the_thing_as_asked_for(planner: Planner) -> None:
    run = Run(world(), planner)
    red = Modifier(Attr.COLOUR, "coke", "red")
    frame = Frame(Action.BRING, object="coke", source="kitchen", goal="speaker", modifiers=(red,))
    outcome = run.executive.run([frame])
    assert outcome.reason.startswith("there was no red coke in the kitchen")


def test_a_command_that_cannot_be_a_goal_is_rejected_with_its_reason(planner: Planner) -> None:
    run = Run(world(), planner)
    outcome = run.executive.run([Frame(Action.BRING, object="unicorn", goal="speaker")])
    assert outcome.status is ev.OutcomeStatus.REJECTED and "unicorn" in outcome.reason


def test_what_a_task_assumed_and_never_saw_is_dropped_at_its_end(planner: Planner) -> None:
    run = Run(world(), planner)
    run.executive.run(BRING_COKE_FROM_KITCHEN)
    assert run.kb.assumptions() == () and not [e for e in run.kb.entities().values() if e.assumed]


def test_every_event_turns_into_json(planner: Planner) -> None:
    spec = world(truth="    - {id: coke1, type: coke, on: cupboard}")
    run = Run(spec, planner)
    run.executive.run(BRING_COKE_FROM_KITCHEN)
    kinds = {e.to_json()["event"] for e in run.events}
    assert {"planned", "step_started", "step_done", "observed", "goal_reached"} <= kinds


def test_a_coke_the_speaker_already_holds_does_not_count_for_a_new_request(
    planner: Planner,
) -> None:
    spec = world(
        truth="    - {id: coke1, type: coke, on: cupboard}",
        known="    - {id: coke9, type: coke, held_by: jamie}",
    )
    run = Run(spec, planner)
    outcome = run.executive.run(BRING_COKE)
    assert outcome.ok and outcome.steps_taken > 0 and run.actions()[-1].startswith("give(")


def test_the_robot_is_told_only_what_the_task_asks_of_a_thing(planner: Planner) -> None:
    spec = world(
        truth="    - {id: coke1, type: coke, on: cupboard, colour: red, size: small}",
        known="    - {id: coke1, type: coke, on: cupboard, colour: blue, size: small}",
    )
    run = Run(spec, planner)
    run.executive.run([Frame(Action.BRING, object="coke", goal="speaker")])
    refs = [r for s in run.robot.executed for r in s.refs]
    assert refs and all(r.colour is None and r.size is None for r in refs)


def test_a_stop_from_another_thread_interrupts_the_running_skill(planner: Planner) -> None:
    import threading

    spec = world(known="    - {id: coke1, type: coke, on: cupboard}")
    run = Run(spec, planner, hang_on="moveIn")
    started = threading.Event()
    run.executive.listeners.append(
        lambda e: started.set() if isinstance(e, ev.StepStarted) else None
    )
    stopper = threading.Thread(target=lambda: (started.wait(10), run.executive.request_stop()))
    stopper.start()
    outcome = run.executive.run(BRING_COKE)
    stopper.join()
    assert outcome.status is ev.OutcomeStatus.STOPPED


def test_no_place_is_assumed_twice_in_one_task(planner: Planner) -> None:
    run = Run(world(), planner)
    run.executive.run(BRING_COKE)
    places = [e.place for e in run.of(ev.Assumed) if isinstance(e, ev.Assumed)]
    assert places and len(places) == len(set(places))


def test_a_blocked_door_makes_the_robot_go_another_way(planner: Planner) -> None:
    spec = world(truth="    - {id: coke1, type: coke, on: kitchen_table}", doors=SIDE_DOOR)
    free = Run(spec, planner)
    free.executive.run(BRING_COKE_FROM_KITCHEN)
    taken = free.robot.executed[0].args[2]  # the door the plan goes through first
    run = Run(spec, planner, blocked={taken})
    outcome = run.executive.run(BRING_COKE_FROM_KITCHEN)
    other = ({"door_sk", "door_sk2"} - {taken}).pop()
    assert outcome.ok and f"moveIn(kitchen,study,{other})" in run.actions()


def test_a_second_task_while_one_runs_is_rejected(planner: Planner) -> None:
    spec = world(truth="    - {id: coke1, type: coke, on: cupboard}")
    run = Run(spec, planner)
    second: list[ev.Outcome] = []
    run.executive.listeners.append(
        lambda e: (
            second.append(run.executive.run(BRING_COKE)) if isinstance(e, ev.Planned) else None
        )
    )
    run.executive.run(BRING_COKE_FROM_KITCHEN)
    assert second[0].status is ev.OutcomeStatus.REJECTED and "busy" in second[0].reason
