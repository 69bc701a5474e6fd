"""Pronouns: the closest earlier mention that fits, across sentences and turns.

After the paper (section IV-B3): every actor, object and place mentioned is saved; a
pronoun takes the most recent saved mention that its meaning and its role allow
("it" must be movable when it is carried, "her" is a female person, "there" is a place).
A Discourse is one conversation's memory: the caller owns it and passes it in.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from enum import StrEnum

from chatbot.nlu.mentions import Mention, MentionKind
from chatbot.nlu.slots import SlotMentions
from kb.frames import ROBOT, SPEAKER, Action


class Role(StrEnum):
    """What a pronoun does in its clause, which limits what it may stand for."""

    THING = "thing"
    """Carried, given, put or found: a movable object."""
    PLACE = "place"
    """A goal or source: a room or a piece of furniture."""
    PERSON = "person"
    """A recipient or an owner."""
    ANY = "any"


_FEMALE = frozenset({"her", "she", "hers", "herself"})
_MALE = frozenset({"him", "he", "his", "himself"})
_THING = frozenset({"it", "its", "this", "that", "itself"})
_PLURAL = frozenset({"them", "they", "their", "these", "those", "themselves"})
_PLACE = frozenset({"there"})
_ONE = frozenset({"one", "ones", "some"})  # "some" alone: some of a kind said before
MAX_HISTORY = 50


@dataclass
class Discourse:
    """The mentions of one conversation, oldest first (kept to the last MAX_HISTORY)."""

    mentions: list[Mention] = field(default_factory=list)

    def remember(self, mention: Mention) -> None:
        """Save a resolved mention as a possible antecedent."""
        if mention.name is None or mention.name in (SPEAKER, ROBOT):
            return
        self.mentions.append(mention)
        del self.mentions[:-MAX_HISTORY]

    def remember_entity(self, name: str, top: str | None, gender: str | None = None) -> None:
        """Save a known thing or person spoken of outside a parse (chosen in an answer,
        asked about, remarked on) as the latest antecedent."""
        self.remember(Mention(MentionKind.ENTITY, name, 0, 0, name=name, top=top, gender=gender))

    def forget(self) -> None:
        """Drop every mention (a new conversation)."""
        self.mentions.clear()

    def resolve_other(self, pronoun: Mention, role: Role, other: str) -> Mention | None:
        """Return the pronoun bound to its closest fitting antecedent that is not
        ``other`` ("bring her Mary's book": her is not Mary), or None."""
        kept = [m for m in self.mentions if m.name != other]
        return Discourse(kept).resolve(pronoun, role)

    def resolve(self, pronoun: Mention, role: Role) -> Mention | None:
        """Return the pronoun bound to its closest fitting antecedent, or None if none fits."""
        word = (pronoun.text or "").lower()
        candidates = list(reversed(self.mentions))
        if role is Role.PLACE and word in _THING:
            # "get me an orange from it": a piece of furniture or a room before a thing,
            # which is a place only where no place was said
            candidates.sort(key=lambda m: m.top not in ("furniture", "room"))
        for candidate in candidates:
            if _fits(word, role, candidate):
                name = _name_for(word, candidate)
                bound = pronoun.resolved(name, candidate.top, candidate.gender)
                if word in _PLURAL:
                    bound = _with_count(bound, candidate)
                return _with_qualities(bound, candidate) if word in _THING | _PLURAL else bound
        return None


def _with_count(bound: Mention, candidate: Mention) -> Mention:
    """ "Pick up three cups. Put them on the nightstand": "them" are the three cups."""
    if candidate.top != "object" or bound.number is not None or candidate.number is None:
        return bound
    return replace(bound, number=candidate.number, plural=candidate.number > 1)


def _with_qualities(bound: Mention, candidate: Mention) -> Mention:
    """ "The white bowl is on the table. Put it on the desk": "it" is the white bowl, and
    "her cup ... bring it" is her cup. ("the red one" is not: "one" names its own.)"""
    if candidate.top != "object":
        return bound
    return replace(
        bound,
        colour=bound.colour or candidate.colour,
        size=bound.size or candidate.size,
        owner=bound.owner or candidate.owner,
    )


def _fits(word: str, role: Role, candidate: Mention) -> bool:
    top = candidate.top
    if word in _FEMALE or word in _MALE:
        if top != "human":
            return False
        wanted = "female" if word in _FEMALE else "male"
        return candidate.gender in (None, wanted)
    if word in _PLACE:
        return top in ("room", "furniture")
    if word in _ONE:
        return candidate.kind is MentionKind.TYPE and top in ("object", "furniture")
    if word in _PLURAL:
        if role is Role.PERSON:
            return top == "human"
        if role is Role.PLACE:
            return top in ("room", "furniture")
        return top in ("object", "human") and (candidate.plural or top == "object")
    if word in _THING:
        if role is Role.PLACE:
            return top in ("furniture", "object")
        return top == "object"
    return False


def _name_for(word: str, candidate: Mention) -> str:
    assert candidate.name is not None  # remember() keeps only named mentions
    return candidate.name


def is_pronoun_word(word: str) -> bool:
    """Return True for a word this module can resolve."""
    lower = word.lower()
    return any(lower in group for group in (_FEMALE, _MALE, _THING, _PLURAL, _PLACE, _ONE))


def bind_slots(slots: SlotMentions, action: Action, discourse: Discourse) -> SlotMentions:
    """Return the slots with pronouns bound, remembering mentions in word order."""
    roles = {
        "object": Role.PERSON if action is Action.FIND else Role.THING,
        "source": Role.PLACE,
        "goal": Role.PERSON if action in (Action.GIVE, Action.BRING) else Role.PLACE,
    }
    ordered = sorted(
        ((name, m) for name, m in vars(slots).items() if m is not None), key=lambda x: x[1].head
    )
    bound: dict[str, Mention | None] = {"object": None, "source": None, "goal": None}
    for slot, mention in ordered:
        owner = mention.owner
        if owner is not None and owner.kind is MentionKind.PRONOUN:
            owner = discourse.resolve(owner, Role.PERSON) or owner
        elif owner is not None:
            discourse.remember(owner)
        if mention.kind is MentionKind.PRONOUN:
            role = roles[slot] if mention.text.lower() in ("them", "they") else Role.THING
            if slot != "object" and role is Role.THING:
                role = Role.PLACE
            found = discourse.resolve(mention, role)
            mention = found if found is not None else mention
        else:
            discourse.remember(mention)
        if owner is not None and owner is not mention.owner:
            # the owner said wins; "bring it to her" after "Mary left her cup ..."
            # keeps the owner "it" took from the cup
            mention = replace(mention, owner=owner)
        bound[slot] = mention
    return SlotMentions(bound["object"], bound["source"], bound["goal"])
