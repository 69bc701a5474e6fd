"""The same domain and problem as PDDL text, for other planners (Fast Downward, ...).

The domain comes from the action models, as the clingo encoding does. Parameter
kinds become unary predicates (``kind_room``), assumptions ``assume_<pred>`` facts,
and a goal row "at least N of these candidates" a disjunction over N-subsets (a
conjunction when all are needed). Ids are KB ids, so they are valid PDDL names.
"""

from __future__ import annotations

from itertools import combinations
from math import comb

from asp.actions import (
    ACTIONS,
    ROBOT,
    ActionModel,
    Assumed,
    Atom,
    Kind,
    Pattern,
    When,
    fact_of,
    is_variable,
)
from asp.initial_state import Problem, Requirement
from kb.facts import ARITY, Pred

MAX_DISJUNCTS = 2000
"""A goal row with more N-subsets than this cannot be written out sensibly."""


class PddlError(ValueError):
    """A problem that has no reasonable PDDL form; the message is for a person."""


def _pred_name(pred: Pred, assumed: bool) -> str:
    return f"assume_{pred.value}" if assumed else pred.value


def _term(term: str) -> str:
    return f"?{term.lower()}" if is_variable(term) else term


def _pattern(p: Pattern) -> str:
    args = " ".join(_term(a) for a in p.args)
    return f"({_pred_name(p.pred, p.assumed)} {args})"


def _atom(atom: Atom) -> str:
    fact = atom.fact if isinstance(atom, Assumed) else atom
    args = " ".join(str(a) for a in fact.args)
    return f"({_pred_name(fact.pred, isinstance(atom, Assumed))} {args})"


def _when(w: When) -> str:
    free = sorted(w.condition.variables)
    effect = f"(not {_pattern(w.effect)})" if w.delete else _pattern(w.effect)
    body = f"(when {_pattern(w.condition)} {effect})"
    return f"(forall ({' '.join(_term(v) for v in free)}) {body})" if free else body


def _action(model: ActionModel) -> str:
    params = " ".join(_term(p.name) for p in model.params)
    pre = [f"(kind_{p.kind.value} {_term(p.name)})" for p in model.params]
    existential = set(model.existential)
    for p in model.pre:
        if p.variables & existential:
            names = " ".join(_term(v) for v in sorted(p.variables & existential))
            pre.append(f"(exists ({names}) {_pattern(p)})")
        else:
            pre.append(_pattern(p))
    pre += [f"(not {_pattern(p)})" for p in model.absent]
    eff = [_pattern(p) for p in model.add] + [f"(not {_pattern(p)})" for p in model.delete]
    eff += [_when(w) for w in model.when]
    return (
        f"  (:action {model.name}\n"
        f"    :parameters ({params})\n"
        f"    :precondition (and {' '.join(pre)})\n"
        f"    :effect (and {' '.join(eff)}))"
    )


def domain_pddl(models: tuple[ActionModel, ...] = tuple(ACTIONS.values())) -> str:
    """Return the PDDL domain of ``models``."""
    preds = [f"(kind_{k.value} ?x)" for k in Kind]
    for pred, arity in ARITY.items():
        args = " ".join(f"?a{i}" for i in range(arity))
        preds.append(f"({pred.value} {args})")
        if pred in (Pred.IS_PLACED, Pred.IS_NEAR):
            preds.append(f"(assume_{pred.value} {args})")
    actions = "\n".join(_action(m) for m in models)
    return (
        "(define (domain semplan)\n"
        "  (:requirements :adl)\n"
        f"  (:constants {ROBOT})\n"
        f"  (:predicates {' '.join(preds)})\n"
        f"{actions})\n"
    )


def _goal_row(requirement: Requirement, names: set[str]) -> str:
    # A candidate about a thing or place the problem leaves out (asp/prune.py: "find
    # the milk" may be met on any place, the planner stands at few) can never hold,
    # and PDDL has no name for it.
    candidates = sorted(
        _atom(c) for c in requirement.candidates if all(a in names for a in fact_of(c).args)
    )
    n = requirement.count
    if len(candidates) < n:
        return "(or)"  # cannot hold: too few candidates
    if n == len(candidates):
        return f"(and {' '.join(candidates)})"
    if comb(len(candidates), n) > MAX_DISJUNCTS:
        raise PddlError(f"the goal on {requirement.key} has too many ways to hold to write as PDDL")
    if n == 1:
        return f"(or {' '.join(candidates)})"
    return "(or " + " ".join(f"(and {' '.join(s)})" for s in combinations(candidates, n)) + ")"


def problem_pddl(problem: Problem, name: str = "request") -> str:
    """Return the PDDL problem: objects, initial state and goal of ``problem``."""
    names = set(problem.ids())
    for atom in problem.init:
        for arg in fact_of(atom).args:
            if isinstance(arg, int):
                raise PddlError(f"{fact_of(atom)} has a number, which PDDL objects cannot be")
            names.add(arg)
    objects = sorted(names - {ROBOT})
    init = [f"(kind_{kind.value} {i})" for kind, ids in problem.domains.items() for i in ids]
    init += sorted(_atom(a) for a in problem.init)
    goal = " ".join(_goal_row(r, names) for r in problem.requirements)
    return (
        f"(define (problem {name})\n"
        "  (:domain semplan)\n"
        f"  (:objects {' '.join(objects)})\n"
        f"  (:init {' '.join(init)})\n"
        f"  (:goal (and {goal})))\n"
    )
