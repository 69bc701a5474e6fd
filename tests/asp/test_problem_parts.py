"""Pruning, PDDL text, result invariants and symbols: the parts around the solver."""

from __future__ import annotations

import pytest
from asp_worlds import coke_on, fact, snapshot, two_rooms

from asp.actions import Kind
from asp.pddl import domain_pddl, problem_pddl
from asp.request import problem_for
from asp.result import PlanResult, PlanStatus
from asp.symbols import SymbolError, atom_symbol, predicate, symbol_atom
from kb.frames import Action, Attr, Frame, Modifier
from kb.snapshot import KnowledgeSnapshot


def corridor(rooms: int) -> KnowledgeSnapshot:
    """Return rooms r0 - r1 - ... in a row, a table in each, a coke on the last table."""
    entities = [("robot", "robot"), ("jamie", "male")]
    facts = [fact("inRoom", "robot", "r0"), fact("empty", "hand"), fact("inRoom", "jamie", "r0")]
    facts.append(fact("isNear", "jamie", "t0"))
    for r in range(rooms):
        entities += [(f"r{r}", "room"), (f"t{r}", "table")]
        facts += [fact("inRoom", f"t{r}", f"r{r}"), fact("placement", f"t{r}")]
        if r:
            entities.append((f"d{r}", "door"))
            facts += [fact("door", f"d{r}", f"r{r - 1}", f"r{r}"), fact("open", f"d{r}")]
    entities.append(("side", "room"))
    entities += [("ds", "door"), ("ts", "table")]
    facts += [fact("door", "ds", "r0", "side"), fact("open", "ds"), fact("inRoom", "ts", "side")]
    e, f = coke_on(f"t{rooms - 2}", f"r{rooms - 2}")
    return snapshot(entities + e, facts + f, speaker="jamie")


def test_furniture_with_nothing_of_the_goal_is_left_out() -> None:
    problem = problem_for([Frame(Action.BRING, object="coke")], corridor(4))
    assert problem.domains[Kind.FURNITURE] == ("t0", "t2")


def test_rooms_on_no_shortest_path_are_left_out() -> None:
    problem = problem_for([Frame(Action.BRING, object="coke")], corridor(4))
    assert set(problem.domains[Kind.ROOM]) == {"r0", "r1", "r2"}


def test_with_a_closed_door_every_room_stays() -> None:
    entities, facts = coke_on("fridge", "kitchen")
    problem = problem_for(
        [Frame(Action.BRING, object="coke")], two_rooms(entities, facts, door_open=False)
    )
    assert set(problem.domains[Kind.ROOM]) == {"study", "kitchen"}


def test_the_pddl_domain_has_every_action() -> None:
    text = domain_pddl()
    for name in (
        "moveTo",
        "moveIn",
        "pickup",
        "putdown",
        "findPerson",
        "findObj",
        "give",
        "openDoor",
    ):
        assert f"(:action {name}" in text


def test_a_count_below_the_candidates_becomes_a_disjunction() -> None:
    entities, facts = coke_on("fridge", "kitchen")
    more_e, more_f = coke_on("fridge", "kitchen", coke="coke2")
    frame = Frame(Action.BRING, object="coke", modifiers=(Modifier(Attr.NUMBER, "coke", 1),))
    problem = problem_for([frame], two_rooms(entities + more_e, facts + more_f))
    assert "(or (isHeld coke1 jamie) (isHeld coke2 jamie))" in problem_pddl(problem)


def test_an_unsolved_result_needs_an_explanation() -> None:
    with pytest.raises(ValueError):
        PlanResult(PlanStatus.UNSOLVABLE)


def test_facts_and_assumptions_survive_the_trip_through_symbols() -> None:
    from asp.actions import Assumed

    for atom in (fact("isPlaced", "coke1", "fridge"), Assumed(fact("isNear", "mary", "sofa"))):
        assert symbol_atom(atom_symbol(atom)) == atom


def test_only_the_encodings_inputs_can_be_built() -> None:
    with pytest.raises(SymbolError):
        predicate("show", "x")
