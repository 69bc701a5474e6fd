"""A thing just seen that serves the task better is named as the person can tell it
("the big water on the cupboard", not "some water" beside the medium one passed by)."""

from __future__ import annotations

from exec_worlds import kb_of, world

from asp.run.opportunity import seen_words
from asp.run.report import Labels

TWO_WATERS = (
    "    - {id: water1, type: water, size: medium, on: kitchen_table}\n"
    "    - {id: water2, type: water, size: big, on: cupboard}\n"
)
ONE_PEPSI = "    - {id: pepsi1, type: pepsi, colour: blue, on: cupboard}\n"


def test_a_thing_seen_beside_others_of_its_kind_is_named_by_what_tells_it_apart() -> None:
    with kb_of(world(known=TWO_WATERS)) as kb:
        assert seen_words("water2", Labels(kb.snapshot())) == "the big water on the cupboard"


def test_the_only_one_of_its_kind_is_named_by_its_kind() -> None:
    with kb_of(world(known=ONE_PEPSI)) as kb:
        assert seen_words("pepsi1", Labels(kb.snapshot())) == "a pepsi on the cupboard"
