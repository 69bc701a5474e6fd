"""The monitor: conflicts on the next and later steps, missing effects, chances."""

from __future__ import annotations

from asp.actions import Assumed, Atom, State
from asp.goals import Condition, Goal, Wanted
from asp.result import PlanStep
from asp.run.events import ConflictKind
from asp.run.monitor import chances, effect_violation, goal_holds, violations
from kb.facts import Fact, Pred
from kb.types import TypeHierarchy


def f(pred: str, *args: str) -> Fact:
    return Fact.of(pred, *args)


def step(
    t: int,
    action: str,
    args: tuple[str, ...],
    pre: tuple[Atom, ...] = (),
    add: tuple[Atom, ...] = (),
    delete: tuple[Atom, ...] = (),
) -> PlanStep:
    return PlanStep(
        t, action, args, frozenset(pre), frozenset(), frozenset(add), frozenset(delete), frozenset()
    )


GO_TABLE = step(
    1,
    "moveTo",
    ("table", "kitchen"),
    pre=(f("inRoom", "robot", "kitchen"),),
    add=(f("isNear", "robot", "table"),),
)
PICK = step(
    2,
    "pickup",
    ("coke1", "table", "hand"),
    pre=(
        f("isNear", "robot", "table"),
        f("isPlaced", "coke1", "table"),
        f("empty", "hand"),
        f("graspable", "coke1"),
    ),
    add=(f("inHand", "coke1", "hand"),),
    delete=(f("isPlaced", "coke1", "table"), f("empty", "hand")),
)
BELIEVED: State = frozenset(
    {f("inRoom", "robot", "kitchen"), f("isPlaced", "coke1", "table"), f("empty", "hand")}
)


def test_a_plan_that_still_fits_has_no_violations() -> None:
    assert violations(BELIEVED, [GO_TABLE, PICK]) == ()


def test_a_missing_precondition_of_a_later_step_is_reported_as_later() -> None:
    state = BELIEVED - {f("isPlaced", "coke1", "table")}
    (found,) = violations(state, [GO_TABLE, PICK])
    assert (found.index, found.later, found.atoms) == (1, True, (f("isPlaced", "coke1", "table"),))


def test_a_precondition_an_earlier_step_brings_about_is_no_violation() -> None:
    # isNear(robot, table) does not hold yet, but the moveTo before the pickup adds it.
    assert all(v.index != 1 for v in violations(BELIEVED, [GO_TABLE, PICK]))


def test_a_missing_precondition_of_the_next_step_is_not_later() -> None:
    state = BELIEVED - {f("inRoom", "robot", "kitchen")}
    (found,) = violations(state, [GO_TABLE, PICK])
    assert (found.index, found.later) == (0, False)


def test_rigid_preconditions_are_not_checked_again() -> None:
    # graspable(coke1) is not in the believed state, and that is no conflict.
    assert violations(BELIEVED | {f("isNear", "robot", "table")}, [PICK]) == ()


def test_a_dropped_assumption_breaks_the_step_that_rests_on_it() -> None:
    look = step(1, "findObj", ("coke1", "table"), pre=(Assumed(f("isPlaced", "coke1", "table")),))
    (found,) = violations(frozenset(), [look])
    assert found.atoms == (Assumed(f("isPlaced", "coke1", "table")),)


def test_an_add_effect_not_observed_is_a_missing_effect() -> None:
    state = BELIEVED | {f("isNear", "robot", "table")}
    flaw = effect_violation(state, PICK)
    assert flaw is not None and flaw.kind is ConflictKind.EFFECT
    assert f("inHand", "coke1", "hand") in flaw.atoms


def test_a_deleted_fact_still_believed_is_a_missing_effect() -> None:
    state = frozenset({f("inHand", "coke1", "hand"), f("isPlaced", "coke1", "table")})
    flaw = effect_violation(state, PICK)
    assert flaw is not None and flaw.atoms == (f("isPlaced", "coke1", "table"),)


def test_a_step_whose_effects_all_happened_has_no_effect_violation() -> None:
    state = frozenset({f("inHand", "coke1", "hand")})
    assert effect_violation(state, PICK) is None


COKE_GOAL = Goal((Wanted("coke", "coke"),), (Condition(Pred.IS_HELD, "coke", "jamie"),))
FAR_PICK = step(1, "pickup", ("coke1", "cupboard", "hand"))
TYPES = {"coke1": "coke", "coke2": "coke", "beer1": "beer"}


def test_a_new_coke_elsewhere_is_a_chance_for_a_wanted_coke() -> None:
    state = frozenset({f("isPlaced", "coke1", "cupboard"), f("isPlaced", "coke2", "table")})
    found = chances(
        ["coke2"],
        [FAR_PICK],
        COKE_GOAL,
        {"coke": ("coke1", "coke2")},
        TypeHierarchy(),
        TYPES,
        state,
    )
    assert [(c.thing, c.key, c.instead_of) for c in found] == [("coke2", "coke", "coke1")]


def test_a_new_thing_of_another_type_is_no_chance() -> None:
    state = frozenset({f("isPlaced", "beer1", "table")})
    assert (
        chances(
            ["beer1"], [FAR_PICK], COKE_GOAL, {"coke": ("coke1",)}, TypeHierarchy(), TYPES, state
        )
        == ()
    )


def test_a_new_coke_at_the_same_place_as_the_planned_one_is_no_chance() -> None:
    state = frozenset({f("isPlaced", "coke1", "cupboard"), f("isPlaced", "coke2", "cupboard")})
    assert (
        chances(
            ["coke2"], [FAR_PICK], COKE_GOAL, {"coke": ("coke1",)}, TypeHierarchy(), TYPES, state
        )
        == ()
    )


def test_a_coke_someone_holds_is_no_chance() -> None:
    state = frozenset({f("isHeld", "coke2", "jamie")})
    assert (
        chances(
            ["coke2"], [FAR_PICK], COKE_GOAL, {"coke": ("coke1",)}, TypeHierarchy(), TYPES, state
        )
        == ()
    )


def test_an_assumption_seen_to_be_true_meanwhile_is_no_violation() -> None:
    look = step(1, "findObj", ("coke1", "table"), pre=(Assumed(f("isPlaced", "coke1", "table")),))
    assert violations(frozenset({f("isPlaced", "coke1", "table")}), [look]) == ()


def test_a_goal_holds_when_enough_things_meet_its_condition() -> None:
    from exec_worlds import kb_of, world

    kb = kb_of(world(known="    - {id: coke1, type: coke, on: cupboard}"))
    kb.believe(f("isHeld", "coke1", "jamie"), 1.0)
    assert goal_holds(COKE_GOAL, kb.snapshot())


def test_a_goal_does_not_hold_while_the_thing_is_elsewhere() -> None:
    from exec_worlds import kb_of, world

    kb = kb_of(world(known="    - {id: coke1, type: coke, on: cupboard}"))
    assert not goal_holds(COKE_GOAL, kb.snapshot())
