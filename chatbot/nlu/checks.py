"""Checks and helpers of the dialogue: vague referents, hints where to look, answers to match."""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, replace

from asp.goals import GoalError, make_goal
from asp.initial_state import Problem
from asp.result import PlanResult
from chatbot.nlu import answers
from chatbot.nlu.rewrite import fill_slot
from chatbot.nlu.sequence import FIRST_LEADS, LATER_LEADS, done_lead
from chatbot.nlu.understand import Understanding
from chatbot.nlu.wording import Clarify
from chatbot.nlu.wordtests import is_attribute_text
from kb.facts import Pred
from kb.frames import Action, Attr, Frame, Modifier
from kb.lexicon import Lexicon, Sense, verb_action
from kb.snapshot import KnowledgeSnapshot, Source


def vague_referent(
    frames: Sequence[Frame], snapshot: KnowledgeSnapshot
) -> tuple[int, str, str, tuple[str, ...]] | None:
    """Return (frame, slot, kind, entity ids) for a place or person named only by its kind."""
    for index, frame in enumerate(frames):
        for slot in ("source", "goal", "object"):
            name = getattr(frame, slot)
            if name is None or name in snapshot.entities or name not in snapshot.types:
                continue
            if snapshot.types.top(name) not in ("room", "furniture", "human"):
                continue
            if slot == "object" and frame.action not in (Action.FIND, Action.MOVE):
                continue
            # in the order the world lists them, which is how people think of the house
            options = tuple(e for e in snapshot.entities if snapshot.is_a(e, name))
            return index, slot, name, options
    return None


def source_for_all(frames: Sequence[Frame], thing: str, place: str) -> tuple[Frame, ...]:
    """Return the frames with ``place`` as the source of the first frame about ``thing``."""
    for index, frame in enumerate(frames):
        if frame.object == thing and frame.action is not Action.PUT:
            return (
                fill_slot(frames, index, "source", place) if frame.source is None else tuple(frames)
            )
    return tuple(frames)


def pick(
    text: str,
    choices: Sequence[str],
    lexicon: Lexicon,
    last: tuple[str, tuple[str, ...]] | None,
    described: Sequence[str] = (),
) -> str | None:
    """Return the choice an answer names: by name, by a distinctive word (of its id, or
    of ``described``, the words the question called each choice: "the *blue* book",
    "*Mary's* book"), or by order."""
    for phrase in answers.known_phrases(text, lexicon):
        if phrase.sense.name in choices:
            return phrase.sense.name
    words = set(answers.words_of(text))
    told = [set(answers.words_of(d.replace("'s", ""))) - _NO_TELL for d in described]
    common = set.intersection(*told) if told else set()  # "book" of every book
    shared = shared_words(choices) | common
    hits = [c for c in choices if words & (set(c.split("_")) - shared)]
    if len(hits) == 1:
        return hits[0]
    if len(described) == len(choices):
        named = set(answers.words_of(text.replace("'s", "")))  # "Mary's" -> mary
        hits = [c for c, said in zip(choices, told, strict=True) if named & (said - common)]
        if len(hits) == 1:
            return hits[0]
    for word, position in _ORDINALS.items():
        if word in words and -len(choices) <= position < len(choices):
            return choices[position]
    return None


_NO_TELL = frozenset({"the", "a", "an", "one", "ones"})
"""Words of a choice's description that tell it from no other."""

_ORDINALS = {
    "first": 0,
    "second": 1,
    "third": 2,
    "fourth": 3,
    "last": -1,
    "latter": -1,
    "former": 0,
}


def shared_words(choices: Sequence[str]) -> set[str]:
    parts = [set(c.split("_")) for c in choices]
    return set.intersection(*parts) if parts else set()


def phrase_modifiers(name: str, phrase: answers.Phrase) -> list[Modifier]:
    out = []
    if phrase.colour:
        out.append(Modifier(Attr.COLOUR, name, phrase.colour))
    if phrase.size:
        out.append(Modifier(Attr.SIZE, name, phrase.size))
    if phrase.number and phrase.number > 1:
        out.append(Modifier(Attr.NUMBER, name, phrase.number))
    return out


def is_name(question: Clarify) -> bool:
    """Return True for "Who is Lisa?" (an unknown name), not "Who do you mean by 'her'?"."""
    return question.question.startswith("Who is ")


_LEAD_INS = frozenset({"please", "robot", "now", "then", "and", "so", "ok", "okay", "oh", "ah",
                       "hmm", "um", "well", "just", "whatever", "actually", "no", "nah", "wait",
                       "sorry", "instead", "rather", "right", "fine", "alright", "never", "mind"})


def looks_like_command(text: str, lexicon: Lexicon, *, after_first: bool = False) -> bool:
    """Return True if a sentence of a reply starts with an action verb: a new command, not
    an answer ("hmm. go to the kitchen", "Ah, whatever. Bring James a pepsi."); with
    ``after_first``, only a sentence after the first counts (the reply moved on)."""
    sentences = [s for s in re.split(r"[.?!;]+", text) if s.strip()]
    for said in sentences[1:] if after_first else sentences:
        words = [w for w in answers.words_of(said) if w not in _LEAD_INS]
        if words and verb_action(words[0]) is not None:
            return True
    return False


def reworded(question: Clarify) -> Clarify:
    prefix = "Sorry, I didn't get that. "
    text = question.question.removeprefix(prefix)
    return Clarify(
        prefix + text,
        question.kind,
        question.about,
        question.candidates,
        question.frame,
        question.slot,
    )


def sentence(message: str) -> str:
    """Return a message as a sentence: capital first letter, final full stop."""
    text = message.strip()
    if not text:
        return "I can't do that."
    text = text[0].upper() + text[1:]
    return text if text.endswith((".", "?", "!")) else text + "."


@dataclass(frozen=True)
class Sought:
    """Something the planned task looks for at a guessed place: a kind or a person."""

    name: str
    """The kind ("pepsi") of assumed instances, or the id of a known thing or person."""
    person: bool
    count: int = 1


@dataclass(frozen=True)
class Hint:
    """A hint like "it's in the cupboard" or "try the bedroom": where to look for what is sought."""

    sought: tuple[Sought, ...]
    place: Sense
    preposition: str
    fallback: bool
    """"if it's not there, try ...": a place to look next, not instead."""


def guessed_places(problem: Problem, result: PlanResult) -> tuple[tuple[Sought, str], ...]:
    """Return what the plan looks for at a guessed place, with the first such place.

    The plan's own assumptions say it (Algorithm 1): an assumed instance of a kind the
    robot knows nowhere, or a known thing or person, put at the likeliest place.
    """
    minted = {e.id: e.type for e in problem.assumed}
    found: dict[str, tuple[bool, int, str]] = {}
    for assumption in result.assumptions:
        fact = assumption.fact
        if assumption.source is not Source.GUESSED or len(fact.args) != 2:
            continue
        if fact.pred not in (Pred.IS_PLACED, Pred.IS_NEAR):
            continue
        thing, place = str(fact.args[0]), str(fact.args[1])
        name = minted.get(thing, thing)
        person, count, first = found.get(name, (fact.pred is Pred.IS_NEAR, 0, place))
        found[name] = (person, count + 1, first)
    return tuple(
        (Sought(name, person, count), place) for name, (person, count, place) in found.items()
    )


_HINT_VERBS = frozenset({"try", "check", "look", "search"})
_MORE_OF_IT = frozenset({"another", "more", "second"})
"""Verbs that point at a place in a reply: "try the fridge", "look in the cupboard"."""
_HINT_PREPOSITIONS = frozenset({"in", "on", "at", "inside", "near", "by", "under", "next", "from"})
_THING_PRONOUNS = frozenset({"it", "it's", "its", "they", "they're", "them", "those", "these"})
_PERSON_PRONOUNS = frozenset({"he", "she", "he's", "she's", "him", "her"})


def place_hint(text: str, lexicon: Lexicon, sought: Sequence[Sought]) -> Hint | None:
    """Return the hint a reply gives about where to look for what the task seeks.

    A hint names a place after a preposition or a verb that points ("in the cupboard",
    "try the bedroom") and nothing else but what is sought; a verb of its own ("go to
    the bedroom") makes the reply a new command, another thing a statement about it.
    """
    if not sought:
        return None
    words = answers.words_of(text)
    if any(verb_action(w) is not None and w not in _HINT_VERBS for w in words):
        return None
    if any(a in _HINT_VERBS and b == "for" for a, b in zip(words, words[1:], strict=False)):
        return None  # "look for a cup in the kitchen" asks for something
    if _MORE_OF_IT & set(words):
        return None  # "and another on the kitchen table": one more, put there
    phrases = answers.known_phrases(text, lexicon)
    places = [p for p in phrases if p.sense.top in ("room", "furniture")]
    named = [p for p in phrases if p not in places]
    if any(not p.sense.is_entity for p in places):
        return None  # "in his room": a kind of place, no place to look (which room?)
    if not places or any(not any(s.name == p.sense.name for s in sought) for p in named):
        return None
    if _said_of_someone_else(words, lexicon):
        return None  # "Lisa is in the guest room": where she is, not where to look
    pointed = [p for p in places if _pointed_at(words, p.start)]
    if not pointed and len(places) == 1 and _only_a_place(words, places[0].sense, lexicon):
        pointed = places  # "the cupboard": a place said alone, right after the plan
    if not pointed:
        return None  # "the cupboard is open" says nothing about where to look
    furniture = [p for p in pointed if p.sense.top == "furniture"]
    place = (furniture or pointed)[0]
    return Hint(
        _about(words, named, sought),
        place.sense,
        _preposition_before(words, place),
        # "if it's not there, try ...", "or maybe the living room": a place to look next
        any(w in ("not", "otherwise", "else") for w in words) or words[:1] == ["or"],
    )


_BARE = frozenset({"the", "a", "an", "maybe", "probably", "perhaps", "or", "hmm", "um", "well"})
_COPULAS = frozenset({"is", "are", "'s", "was", "were", "sits", "lives", "stays"})
_HINT_SUBJECTS = frozenset({"it", "they", "them", "that", "this", "these", "those", "one", "ones",
                            "the", "a", "an", "some", "both", "oh", "and", "well", "i", "think",
                            "maybe", "probably", "perhaps", "it's", "they're", "there", "hmm",
                            "he", "she", "he's", "she's", "his", "her", "their", "my", "your",
                            "its", "'s", "'re", "you", "we", "now", "still", "usually", "often",
                            "sometimes", "always", "just", "right", "yes", "no", "yeah",
                            "if", "when", "otherwise", "else", "or", "but", "so", "because",
                            "in", "on", "at", "not", "none", "any", "anything", "what", "where"})


def _said_of_someone_else(words: Sequence[str], lexicon: Lexicon) -> bool:
    """Return True when the words before "is" name someone or something the lexicon does
    not know (a stranger's name): what is said is where they are, not a hint."""
    at = next((i for i, w in enumerate(words) if w in _COPULAS), None)
    if at is None:
        return False
    return any(w.isalpha() and w not in _HINT_SUBJECTS and lexicon.sense(w) is None
               and not is_attribute_text(w) for w in words[:at])


def _only_a_place(words: Sequence[str], place: Sense, lexicon: Lexicon) -> bool:
    """Return True if the reply is the place and nothing more ("maybe the cupboard")."""
    said = " ".join(w for w in words if w not in _BARE)
    sense = lexicon.sense(said)
    return sense is not None and sense.name == place.name


def _pointed_at(words: Sequence[str], start: int) -> bool:
    """Return True if a preposition or a pointing verb comes before the phrase at ``start``."""
    before = [w for w in words[max(0, start - 3) : start] if w not in ("the", "a", "an", "to")]
    return any(w in _HINT_PREPOSITIONS or w in _HINT_VERBS for w in before)


def _about(
    words: Sequence[str], named: Sequence[answers.Phrase], sought: Sequence[Sought]
) -> tuple[Sought, ...]:
    """Return what a hint is about: what it names, else what its pronoun fits."""
    if named:
        names = {p.sense.name for p in named}
        return tuple(s for s in sought if s.name in names)
    people = tuple(s for s in sought if s.person)
    things = tuple(s for s in sought if not s.person)
    if any(w in _PERSON_PRONOUNS for w in words):
        return people[:1]  # "she is on the sofa" is never where a thing is
    if any(w in _THING_PRONOUNS for w in words) and things:
        return things
    # no name and no pronoun ("in the kitchen"): it answers all the robot said it seeks
    return tuple(sought)


def _preposition_before(words: Sequence[str], place: answers.Phrase) -> str:
    """Return the preposition said before the place ("in the cupboard"), "on" if none."""
    if place.sense.top == "room":
        return "in"
    before = words[max(0, place.start - 3) : place.start]
    said = [w for w in before if w in ("in", "on", "inside", "under", "near", "by")]
    return said[-1] if said else "on"


def frame_of(name: str, frames: Sequence[Frame]) -> Frame | None:
    """Return the first frame about ``name`` (its modifiers say how it was asked for)."""
    return next((f for f in frames if f.object == name), None)


def qualities_of(
    kind: str, frames: Sequence[Frame], snapshot: KnowledgeSnapshot
) -> tuple[tuple[Pred, str], ...]:
    """Return the colour, size and owner the task asks of ``kind``, as the goal reads them
    (a told one must have them, or the planner could not take it for the one asked)."""
    try:
        goal = make_goal(frames, snapshot)
    except GoalError:
        return ()
    wanted = next((w for w in goal.wanted if w.entity is None and w.type == kind), None)
    return wanted.constraints if wanted is not None else ()


_ADDING = (("and",), ("also",), ("plus",), ("and", "also"))
_GO_ON = (*_ADDING, *LATER_LEADS)
_SAID_BEFORE_GOING_ON = frozenset({"oh", "ah", "ok", "okay", "well", "um", "uh", "erm", "hmm",
                                   "right", "alright", "so", "yes", "yeah"})
"""Words said before "and ..." that change nothing of it ("oh, and a coke for Mary")."""


def go_on_lead(text: str) -> tuple[str, ...]:
    """Return the words at the start of a line that say it is more of the task ("after
    that", "and then", "also"), past an "oh" or "ok" before them; () when none."""
    return _go_on_at(tuple(answers.words_of(text)))[1]


def only_going_on(text: str) -> bool:
    """Return True for a clause that only says more of the task comes ("after that",
    "ok then"), said apart from the command it leads ("After that, go to the hall")."""
    words = tuple(answers.words_of(text))
    start, lead = _go_on_at(words)
    return bool(lead) and start + len(lead) == len(words)


def _go_on_at(words: tuple[str, ...]) -> tuple[int, tuple[str, ...]]:
    start = 0
    while start < len(words) - 1 and words[start] in _SAID_BEFORE_GOING_ON:
        start += 1
    said = [lead for lead in _GO_ON if words[start:start + len(lead)] == lead]
    if start and said == [("then",)]:
        return start, ()  # "ok then, bring me a coke": in that case, not after it
    joined = 1 if words[start:start + 1] in (("and",), ("but",), ("then",)) else 0
    done = done_lead(words[start + joined:])  # "(and) once you've done that, ..."
    if done:
        return start, words[start : start + joined + len(done)]
    return start, max(said, key=len) if said else ()


def first_lead(text: str) -> tuple[str, ...]:
    """Return the words at the start of a line that put it before the task ("but first",
    "before that", "first of all"), past an "oh" or "ok" before them; () when none."""
    words = tuple(answers.words_of(text))
    start = 0
    while start < len(words) - 1 and words[start] in _SAID_BEFORE_GOING_ON | {"and", "wait"}:
        start += 1
    said = [lead for lead in FIRST_LEADS if words[start:start + len(lead)] == lead]
    return words[: start + len(max(said, key=len))] if said else ()


def only_leading_first(text: str) -> bool:
    """Return True for a clause that only says the next command comes first ("before
    that", "but first"), said apart from the command it leads."""
    lead = first_lead(text)
    return bool(lead) and len(lead) == len(answers.words_of(text))


def without_lead(text: str, lead: tuple[str, ...]) -> str:
    """Return the line without its first ``len(lead)`` words (and the comma after)."""
    tokens = text.split()
    words = 0
    while tokens and words < len(lead):
        words += len(answers.words_of(tokens.pop(0))) or 1
    return " ".join(tokens).lstrip(" ,;:")


def before_task(understanding: Understanding, task: Sequence[Frame]) -> Understanding:
    """Return the understanding with its frames before the task's ("but first bring me a
    coke"): the task's first part then comes after them."""
    frames = tuple(f for f in understanding.frames if f not in task)
    if not frames or not task:
        return understanding
    later = (replace(task[0], then=True), *task[1:])
    return replace(understanding, frames=(*frames, *later))


def extends_task(text: str) -> bool:
    """Return True for a command said as more of the task: "and then go to the bedroom".

    Without such a word a new command replaces the task: that is what a person means
    by "go to the bedroom" after "pick up a pepsi" when no question is pending.
    """
    return bool(go_on_lead(text))


def says_then_first(text: str) -> bool:
    """Return True for more of the task said to come after it: "then go to the bedroom"."""
    lead = go_on_lead(text)
    return bool(lead) and lead not in _ADDING


def after_task(
    understanding: Understanding, task: Sequence[Frame], ordered: bool = False
) -> Understanding:
    """Return the understanding with the task's frames first (its question renumbered);
    ``ordered``: the person said the new part comes after the task ("then ...")."""
    frames = tuple(f for f in understanding.frames if f not in task)
    if ordered and frames and task:
        frames = (replace(frames[0], then=True), *frames[1:])
    clarify = understanding.clarify
    if clarify is not None and clarify.frame is not None:
        clarify = replace(clarify, frame=clarify.frame + len(task))
    return replace(understanding, frames=(*task, *frames), clarify=clarify)
