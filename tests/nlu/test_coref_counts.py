"""A plural pronoun stands for as many things as its antecedent said."""

from __future__ import annotations

from chatbot.nlu.coref import Discourse, Role
from chatbot.nlu.mentions import Mention, MentionKind


def _three_cups() -> Discourse:
    discourse = Discourse()
    discourse.remember(
        Mention(MentionKind.TYPE, "three cups", 0, 3, "cup", "object", plural=True, number=3)
    )
    return discourse


def test_them_after_three_cups_is_three_cups() -> None:
    found = _three_cups().resolve(Mention(MentionKind.PRONOUN, "them", 1, 2), Role.THING)
    assert found is not None and (found.name, found.number) == ("cup", 3)


def test_it_after_three_cups_is_one_cup() -> None:
    found = _three_cups().resolve(Mention(MentionKind.PRONOUN, "it", 1, 2), Role.THING)
    assert found is not None and found.name == "cup" and found.number is None


def test_a_number_said_with_the_pronoun_wins() -> None:
    pronoun = Mention(MentionKind.PRONOUN, "them", 1, 2, number=2)
    found = _three_cups().resolve(pronoun, Role.THING)
    assert found is not None and found.number == 2
