"""What "and" joins in a clause: several things, several people.

The parser often hangs the second of two conjuncts on the verb instead of on the
first ("bring me a coke and a beer", "bring Mary and James a coke"); these rules put
them back together.
"""

from __future__ import annotations

from dataclasses import replace
from itertools import pairwise

from chatbot.nlu.clauses import Clause
from chatbot.nlu.mentions import Mention, MentionKind
from chatbot.nlu.places import Argument


def joined_people(clause: Clause, recipients: list[Argument]) -> list[Argument]:
    """Return the people "and" joins on right after a recipient ("Mary and James a
    coke", "a coke to Mary and James" with James hung on the verb): more recipients.
    A person after a thing is none ("give a cup and Mary to James")."""
    ordered = sorted(clause.arguments, key=lambda a: a.mention.head)
    joined: list[Argument] = []
    for before, argument in pairwise(ordered):
        if (argument.relation == "conj" and argument.case is None
                and is_personal(argument.mention) and before in (*recipients, *joined)):
            joined.append(argument)
    return joined


def with_loose_conjuncts(core: list[Argument], every: bool = False) -> list[Argument]:
    """Return the first core argument, with later ones hung on the verb as its conjuncts.

    "bring me a coke and a beer" with "beer" a second object of the verb (it keeps its
    "and"): a coke and a beer, as if the parser had made "beer" a conj of "coke".
    """
    if not core:
        return []
    # (a later one with conjuncts of its own ends a list typed without commas: "grab me
    # an apple an orange and a pepsi")
    first, extra = core[0], [a for a in core[1:] if a.coordinated or every or a.conjuncts]
    if not extra:
        return [first]
    conjuncts = (*first.conjuncts, *(m for a in extra for m in (a.mention, *a.conjuncts)))
    places = first.places + tuple(p for a in extra for p in a.places)
    return [replace(first, conjuncts=conjuncts, places=places)]


def is_personal(mention: Mention) -> bool:
    """Return True for the speaker, a person, or a pronoun for people ("her", "them")."""
    if mention.kind is MentionKind.SPEAKER or mention.top == "human":
        return True
    # (subject forms too: "she wants a coke" is a wish for her, chatbot/nlu/verbless.py)
    return (mention.pronoun or "") in ("her", "him", "them", "us", "she", "he", "they")
