"""Goal by goal, a window whose first plan came late is bettered only a little
(asp/serial.py: SERIAL_CONFLICTS past the first model, not FIRST_MODEL_CONFLICTS)."""

from __future__ import annotations

from types import SimpleNamespace

import clingo

from asp.serial import _solve_under, configure

PROGRAM = """
{ a; b; c }.
#minimize { 1,a : not a; 1,b : not b; 1,c : not c }.
#show a/0. #show b/0. #show c/0.
"""
"""Models of costs 3 down to 0: the solver's first (every atom false) is its worst."""


def search() -> SimpleNamespace:
    control = clingo.Control(["--warn=none"])
    control.add("base", [], PROGRAM)
    control.ground([("base", [])])
    configure(control, models="0", opt_mode="opt")
    return SimpleNamespace(
        ctl=control, solve_s=0.0, clock=lambda: 0.0, interrupted=lambda: False
    )


def test_the_first_model_is_kept_as_found_when_asked_for_the_first_only() -> None:
    first, _, first_cost = _solve_under(search(), [], None, first_only=True)
    best, _, best_cost = _solve_under(search(), [], None)
    assert first is not None and best is not None
    assert first_cost > best_cost == [0]
