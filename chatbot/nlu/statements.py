"""Statements of fact: where things and people are, whose things are, who people are.

"Mary is reading in the study", "the apple is on the counter and the remote is on the
bed", "her bowl is in the cupboard", "Lisa is my sister, she's in the guest room",
"give Lisa a cup, she is in the bedroom". A sentence is cut into clauses; each clause
that states a fact is read word by word against the lexicon (a parser trained on
commands reads "Alex is sleeping in his room" as a command to sleep). The shape of a
clause decides, never its verb: a subject, any verbs of location or state ("is",
"went", "is waiting", "can be found"), a place preposition and a known place. What is
left is a command said with the facts. User words are only looked up, never passed on.
"""

from __future__ import annotations

import re
from dataclasses import replace

from chatbot.nlu.answers import Phrase, longest_at
from chatbot.nlu.coref import Discourse
from chatbot.nlu.mentions import Mention, MentionKind
from chatbot.nlu.statement_phrases import (
    is_new_name,
    only_trailing,
    owner_of,
    person_named,
    place_at,
    subject_at,
)
from chatbot.nlu.statement_verbs import placed as placed_at
from chatbot.nlu.statement_verbs import speaker_placed
from chatbot.nlu.statement_words import (
    ADVERBS,
    COPULAS,
    FILLERS,
    LEAD_INS,
    POSSESSIVES,
    RELATIONS,
)
from chatbot.nlu.told import (
    Statement,
    Told,
    Word,
    clause_words,
    name_mention,
    remember_told,
    with_place,
)
from kb.frames import SPEAKER
from kb.lexicon import Lexicon, Sense, plural_of, singulars_of, verb_action

_SENTENCE_END = re.compile(r"(?<=[.!?;])\s+|[.!?;]+$")
_CLAUSE_CUT = re.compile(r",\s*|\s+(?:and|but|while|whereas)\s+", re.IGNORECASE)


def statement_of(
    text: str, lexicon: Lexicon, discourse: Discourse | None = None, learning: bool = False
) -> Statement | None:
    """Return the facts a text states (and the command said with them), or None.

    ``learning``: the text is read again with the kinds it named new; learn no more."""
    scratch = Discourse(list(discourse.mentions) if discourse is not None else [])
    facts: list[Told] = []
    rest: list[str] = []
    stated = False
    said = clauses(text)
    first_clause = said[0] if said else ""
    for clause in said:
        words = clause_words(clause)
        told = _read_clause(words, lexicon, scratch)
        if not told and stated:  # "there's a beer in the fridge and two cokes on the table"
            told = _verbless(_without_lead_in(words), lexicon, scratch, facts[-1])
        if not told and stated and _THERE_IS.match(first_clause):
            # "there's a pen on the table, a charger on the nightstand": a thing never
            # heard of, said as the first was
            told = _read_clause(clause_words(f"there's {clause}"), lexicon, scratch)
        stated = bool(told)
        if told:
            facts.extend(_linked(told, facts))
        elif not all(w.lower in FILLERS for w in words):
            rest.append(clause)
            _note_mentions(words, lexicon, scratch)
    if not facts:
        return None
    kinds = tuple(dict.fromkeys(singular(f.unknown) for f in facts if f.unknown is not None))
    if kinds and not learning:
        # "my phone is on the bed": a phone is a thing, the robot just had no word for it
        again = statement_of(text, lexicon.with_kinds(kinds), discourse, learning=True)
        if again is not None and all(f.unknown is None for f in again.facts):
            return replace(again, new_kinds=kinds)
    return Statement(tuple(facts), ", ".join(rest))


def singular(word: str) -> str:
    """Return the singular of a noun the robot does not know ("towels": towel)."""
    return next((s for s in singulars_of(word)[1:] if plural_of(s) == word), word)


def _linked(told: list[Told], earlier: list[Told]) -> list[Told]:
    """ "The green cup is Alex's, it's on the nightstand": "it" is that same cup."""
    out = []
    for fact in told:
        if fact.pronoun and fact.thing is not None:
            same = [
                i for i, e in enumerate(earlier)
                if e.thing is not None and e.thing.sense.name == fact.thing.sense.name
            ]
            if same:
                fact = replace(fact, same_as=same[-1])
        out.append(fact)
    return out


def clauses(text: str) -> list[str]:
    """Return the clauses of a text: sentences cut at commas and "and" / "but"."""
    out: list[str] = []
    for sentence in _SENTENCE_END.split(text.strip()):
        pieces = [p.strip() for p in _CLAUSE_CUT.split(sentence) if p and p.strip()]
        out.extend(_shared_places(_shared_predicates(_join_appositions(pieces))))
    return out


_THERE_IS = re.compile(r"^(?:there'?s|there\s+(?:is|are))\b", re.IGNORECASE)
_PLACE_TAIL = re.compile(
    r"\s(?:on|in|at|inside|under|near|by|beside|behind|next\s+to|on\s+top\s+of)\s.*$",
    re.IGNORECASE,
)


def _shared_places(pieces: list[str]) -> list[str]:
    """ "there's a red mug and a blue mug on the counter" -> "there's a red mug on the
    counter", "a blue mug on the counter": things said together share the place said
    after the last (the cut at "and" left the first without it)."""
    out = list(pieces)
    for index in range(len(out) - 2, -1, -1):
        here, after = out[index], out[index + 1]
        if not _THERE_IS.match(here) or _PLACE_TAIL.search(here):
            continue
        tail = _PLACE_TAIL.search(after)
        if tail is not None and not _THERE_IS.match(after):
            out[index] = here + tail.group()
    return out


_PLURAL_COPULAS = frozenset({"are", "'re", "were"})


def _shared_predicates(pieces: list[str]) -> list[str]:
    """ "Mary and Alex are in the living room" -> "Mary are in the living room", "Alex
    are in the living room": subjects joined by "and" before a plural verb share what
    is said of them (the cut at "and" left the first one bare)."""
    out = list(pieces)
    for index in range(len(out) - 2, -1, -1):
        words = out[index].lower().split()
        after = out[index + 1].split()
        verb = next((i for i, w in enumerate(after) if w.lower() in COPULAS), None)
        if (
            verb is not None
            and after[verb].lower() in _PLURAL_COPULAS
            and 0 < len(words) <= 3
            and not any(w in COPULAS for w in words)
        ):
            out[index] = " ".join([out[index], *after[verb:]])
    return out


def _join_appositions(pieces: list[str]) -> list[str]:
    """ "Lisa, my sister, is in the guest room" -> "Lisa is my sister", "Lisa is in ..."."""
    joined: list[str] = []
    index = 0
    while index < len(pieces):
        piece = pieces[index]
        words = piece.lower().split()
        nxt = pieces[index + 1].lower().split() if index + 1 < len(pieces) else []
        after = pieces[index + 2] if index + 2 < len(pieces) else ""
        if (
            len(words) == 1
            and len(nxt) >= 2
            and nxt[0] in POSSESSIVES | {"a", "an"}
            and nxt[1] in RELATIONS
            and after.lower().split()[:1] in ([c] for c in COPULAS)
        ):
            joined.extend((f"{piece} is {pieces[index + 1]}", f"{piece} {after}"))
            index += 3
            continue
        joined.append(piece)
        index += 1
    return joined


def _read_clause(words: list[Word], lexicon: Lexicon, scratch: Discourse) -> list[Told]:
    words = _without_lead_in(words)
    if not words or verb_action(words[0].lower) is not None and words[0].lower != "left":
        return []  # a command ("put the cup in the kitchen") or nothing
    said = " ".join(w.text for w in words)
    there = _there_is(words, lexicon, scratch, said)
    if there is not None:
        return there
    speaker = speaker_placed(words, lexicon, scratch, said)
    if speaker is not None:
        return speaker
    subject = subject_at(words, 0, lexicon, scratch)
    if subject is None:
        return []
    told, end = subject
    if end >= len(words):
        return []
    intro = _introduction(words, end, told, said)
    if intro is not None:
        remember_told(scratch, intro)
        return [intro]
    owner = _owner_clause(words, end, told, lexicon, scratch, said) or _placed_owner(
        words, end, told, lexicon, scratch, said
    )
    if owner is not None:
        remember_told(scratch, owner)
        return [owner]
    placed = placed_at(words, end, told, lexicon, scratch, said)
    if placed is None:
        met = _introduced(words, end, told, said)  # "my cousin Tom is coming over"
        if met is not None:
            remember_told(scratch, met)
        return [met] if met is not None else []
    placed = [*placed, *_companions(words, end, placed[-1], lexicon)]
    for fact in placed:
        remember_told(scratch, fact)
    return placed


def _companions(words: list[Word], start: int, fact: Told, lexicon: Lexicon) -> list[Told]:
    """ "she's in the kitchen with James": the person with her is there too."""
    if fact.place is None or fact.thing is not None and fact.thing.sense.top != "human":
        return []
    out = []
    for index in range(start, len(words) - 1):
        if words[index].lower != "with":
            continue
        word = words[index + 1]
        known = person_named(word, lexicon)
        if known is not None:
            said = Told(Phrase(Sense(known, "human", True), index + 1))
        elif is_new_name(word, lexicon):
            said = Told(None, word.text.capitalize())
        else:
            continue
        assert fact.preposition is not None
        out.append(with_place(said, fact.preposition, fact.place, fact.room, fact.words))
    return out


def _without_lead_in(words: list[Word]) -> list[Word]:
    changed = True
    while changed and words:
        changed = False
        for lead in LEAD_INS:
            size = len(lead)
            if [w.lower for w in words[:size]] == list(lead) and len(words) > size:
                words, changed = words[size:], True
                break
    return words


def _there_is(
    words: list[Word], lexicon: Lexicon, scratch: Discourse, said: str
) -> list[Told] | None:
    """ "there's a beer in the fridge", "on the dining table there is one banana"."""
    lowers = [w.lower for w in words]
    at = _there_at(lowers)
    if at is None:
        return None
    index, start = at
    if index > 0:  # the place came first
        place = place_at(words, 0, lexicon)
        if place is None or place[2] != index:
            return None
        thing = subject_at(words, start, lexicon, scratch)
        if thing is None or thing[1] != len(words):
            return None
        told = with_place(thing[0], place[0], place[1], None, said)
        remember_told(scratch, told)
        return [told]
    thing = subject_at(words, start, lexicon, scratch, named=True)
    if thing is None:
        return None
    placed = place_at(words, thing[1], lexicon)
    if placed is None or not only_trailing(words, placed[2], lexicon):
        return None
    told = with_place(thing[0], placed[0], placed[1], placed[3], said)
    remember_told(scratch, told)
    return [told]


def _there_at(lowers: list[str]) -> tuple[int, int] | None:
    """Return where "there is" / "there are" starts and ends; a slip ("ther") counts."""
    for index, word in enumerate(lowers[:-1]):
        if word in ("there", "ther", "thre") and lowers[index + 1] in COPULAS:
            return index, index + 2
        if word == "there" and lowers[index + 2 : index + 3] == ["be"] and lowers[
            index + 1
        ] in ADVERBS:  # "there should be a beer in the fridge"
            return index, index + 3
        if word in ("theres", "therere"):
            return index, index + 1
    return None


def _introduction(words: list[Word], end: int, told: Told, said: str) -> Told | None:
    """ "Lisa is my sister", "Tom is a friend of mine", "she's my daughter"."""
    lowers = [w.lower for w in words[end:]]
    if len(lowers) < 3 or lowers[0] not in COPULAS:
        return None
    if lowers[1] not in POSSESSIVES | {"a", "an", "our"} or lowers[2] not in RELATIONS:
        return None
    if any(w not in ("of", "mine", "ours", "too", "actually", "now") for w in lowers[3:]):
        return None
    if told.thing is not None and told.thing.sense.top != "human":
        return None
    gender = RELATIONS[lowers[2]] or told.gender
    return Told(told.thing, told.new_name, gender, words=said)


def _introduced(words: list[Word], end: int, told: Told, said: str) -> Told | None:
    """ "My cousin Tom is coming over", "my sister Lisa is staying with us": a new person
    said with who they are to the speaker is met, wherever they are (said or not)."""
    if told.new_name is None or end >= len(words):
        return None
    if [w.lower for w in words[end:end + 2]] in _LIVING_HERE:
        return Told(None, told.new_name, told.gender, words=said)  # "Lisa lives here too"
    if words[0].lower not in POSSESSIVES:
        return None
    if words[1].lower not in RELATIONS or words[end].lower not in COPULAS | {"'ll", "will"}:
        return None
    return Told(None, told.new_name, told.gender, words=said)


# A new person said to live or stay in the house ("Lisa lives here", "Tom is staying").
_LIVING_HERE = (["lives", "here"], ["lives", "with"], ["is", "staying"], ["'s", "staying"],
                ["is", "visiting"], ["'s", "visiting"], ["lives"], ["is", "living"])


def _owner_clause(
    words: list[Word], end: int, told: Told, lexicon: Lexicon, scratch: Discourse, said: str
) -> Told | None:
    """ "The green cup is Alex's", "that one is mine"."""
    lowers = [w.lower for w in words[end:]]
    if told.thing is None or told.thing.sense.top != "object" or len(lowers) < 2:
        return None
    if lowers[0] not in COPULAS:
        return None
    owner: str | None = None
    if lowers[1:] in (["mine"], ["my", "one"]):
        owner = SPEAKER
    elif len(lowers) == 3 and lowers[2] == "'s":
        owner = person_named(words[end + 1], lexicon)
    elif lowers[1:] in (["hers"], ["his"]):
        owner = owner_of("her" if lowers[1] == "hers" else "his", lexicon, scratch)
    if owner is None:
        return None
    return Told(told.thing, owner=owner, words=said)


def _placed_owner(
    words: list[Word], end: int, told: Told, lexicon: Lexicon, scratch: Discourse, said: str
) -> Told | None:
    """ "the cup on the nightstand is Alex's": whose it is, and where it is."""
    place = place_at(words, end, lexicon)
    if place is None:
        return None
    owned = _owner_clause(words, place[2], told, lexicon, scratch, said)
    if owned is None:
        return None
    return with_place(owned, place[0], place[1], place[3], said)


def _verbless(
    words: list[Word], lexicon: Lexicon, scratch: Discourse, before: Told
) -> list[Told]:
    """ "and two cokes on the dining table" after a statement: its verb left out; "and
    some oranges": its place too (the place of the fact before)."""
    if any(verb_action(w.lower) is not None for w in words[:2]):
        return []  # "take her one as well": a command, its verb said
    subject = subject_at(words, 0, lexicon, scratch, named=True)
    if subject is None or subject[0].thing is None or subject[0].thing.sense.top != "object":
        return []
    said = " ".join(w.text for w in words)
    if only_trailing(words, subject[1], lexicon) and before.place is not None:
        assert before.preposition is not None
        told = with_place(subject[0], before.preposition, before.place, before.room, said)
        remember_told(scratch, told)
        return [told]
    place = place_at(words, subject[1], lexicon)
    if place is None or not only_trailing(words, place[2], lexicon):
        return []
    told = with_place(subject[0], place[0], place[1], place[3], said)
    remember_told(scratch, told)
    return [told]


def _note_mentions(words: list[Word], lexicon: Lexicon, scratch: Discourse) -> None:
    """Remember the people and things of a command clause, for the facts after it."""
    lowers = [w.lower for w in words]
    index = 0
    while index < len(words):
        match = longest_at(lowers, index, lexicon)
        if match is not None:
            length, sense = match
            kind = MentionKind.ENTITY if sense.is_entity else MentionKind.TYPE
            gender = lexicon.gender_of(sense.name)
            scratch.remember(Mention(kind, sense.name, 0, index, sense.name, sense.top,
                                     sense.plural, gender))
            index += length
            continue
        if index > 0 and is_new_name(words[index], lexicon):
            scratch.remember(name_mention(words[index].text.capitalize(), None))
        index += 1

def note_mentions(text: str, lexicon: Lexicon, discourse: Discourse) -> None:
    """Remember the people and things a remark names ("James looks tired": "him")."""
    _note_mentions(clause_words(text), lexicon, discourse)


__all__ = ["Statement", "Told", "clauses", "note_mentions", "statement_of"]
