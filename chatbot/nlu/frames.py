"""Clauses -> action frames (paper section IV-B): roles, pronouns, modifiers, defaults.

How verbs and prepositions become frames:
- bring/give put the recipient (iobj, "to"/"for" a person) in Goal; with no recipient
  the goal is the speaker ("bring a coke").
- get-verbs (take, grab, pick up, get) hold the object; with a recipient or a room as
  goal they become bring, with furniture as goal they become put: "take this book from
  the table to the bookshelf" -> put(book, source table, goal bookshelf). "move X" with
  a movable X follows the same rule.
- move/go/enter: the place or person reached is the Goal ("come here" -> speaker).
- find/look for/search: the thing sought is the Object, where to look the Source.
- put/place: "on/in/into/onto X" is the Goal.
- from/off/out of X is the Source; on/in/at X said of the object ("the cup on the
  table") is its Source too.
Determiners are kept for kinds ("a cup", "the table"), not for named entities.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from chatbot.nlu.clauses import Clause, clauses_of, lemma_of, unknown_predicates
from chatbot.nlu.conflicts import contradiction, joined_places, moved_twice, two_goals
from chatbot.nlu.coordination import is_personal, joined_people, with_loose_conjuncts
from chatbot.nlu.coref import Discourse, Role, bind_slots
from chatbot.nlu.drafts import Draft, expand, things_of
from chatbot.nlu.mentions import Mention, MentionKind
from chatbot.nlu.parse import Parse
from chatbot.nlu.places import Argument, goes_with_someone
from chatbot.nlu.sequence import order_between, said_after
from chatbot.nlu.slots import (
    Problem,
    ProblemKind,
    SlotMentions,
    check_frame,
    frame_modifiers,
    slot_name,
)
from chatbot.nlu.spelling import VERB_WORDS, nearest_word
from chatbot.nlu.verb_senses import is_stay_verb
from chatbot.nlu.verbless import more_wishes, verbless_clause
from kb.frames import ROBOT, SPEAKER, Action, Frame
from kb.lexicon import Lexicon
from kb.lexicon_words import HANDING_VERBS, MEETING_VERBS, PLACEHOLDER_WORDS, UNNAMED_THINGS

FROM_CASES = frozenset({"from", "off", "out of", "off of", "away from", "from off", "out"})
TO_CASES = frozenset({"to", "into", "onto", "towards", "toward", "in to", "on to", "up to"})
LOCATION_CASES = frozenset(
    {
        "on",
        "in",
        "at",
        "inside",
        "under",
        "near",
        "by",
        "beside",
        "next to",
        "in front of",
        "behind",
        "on top of",
        "inside of",
        "within",
        "above",
        "over",
        "underneath",
        "beneath",
        "close to",
        "around",
        "in the middle of",
        "upon",
    }
)
@dataclass(frozen=True)
class Reading:
    """The frames of an utterance, the mentions behind each, and what is wrong with it."""

    frames: tuple[Frame, ...] = ()
    mentions: tuple[SlotMentions, ...] = ()
    problems: tuple[Problem, ...] = ()
    wished: tuple[SlotMentions, ...] = ()
    """The things of wishes a command took up ("I want an apple, bring me one"): read,
    though no frame is theirs."""


def read_parse(parse: Parse, lexicon: Lexicon, discourse: Discourse) -> Reading:
    """Return the frames of a parse, resolving pronouns against ``discourse`` (updated)."""
    problems: list[Problem] = []
    clauses: list[Clause] = []
    wishes: list[Clause] = []
    for index, sentence in enumerate(parse.sentences):
        for verb in unknown_predicates(sentence, lexicon):
            if nearest_word(verb.text, lexicon) in VERB_WORDS:
                # "brign me a coke": a slip from a verb, mended like one in a noun
                problems.append(Problem(ProblemKind.UNKNOWN_WORD, verb.text))
                continue
            problems.append(Problem(ProblemKind.UNSUPPORTED_VERB, lemma_of(verb), detail=verb.text))
        found = clauses_of(sentence, index, lexicon)
        verbless = verbless_clause(sentence, index, lexicon)
        if found and verbless is not None and verbless.request and all(c.negated for c in found):
            found = (*found, verbless)  # "don't bring me an apple, I want an orange"
        elif found and verbless is not None and verbless.request:
            wishes.append(verbless)  # "I want an apple, bring me one"
        if not found and verbless is not None and verbless.request:
            found = (verbless, *more_wishes(sentence, index, lexicon, verbless))
        clauses.extend(found if found or verbless is None else (verbless,))
    if any(not c.need for c in clauses):
        # "I'm thirsty. Bring me a coke": the command says what meets the need
        clauses = [c for c in clauses if not c.need]
    clauses, wishes = _wishes_taken_up(clauses, wishes)
    wished = tuple(
        SlotMentions(object=_owner_bound(a.mention, wish, discourse))
        for wish in wishes for a in wish.arguments if a.relation == "obj" and a.case is None
    )
    for slots in wished:
        assert slots.object is not None
        discourse.remember(slots.object)
    frames: list[Frame] = []
    mentions: list[SlotMentions] = []
    defaulted: set[int] = set()
    previous: Clause | None = None
    for position, clause in enumerate(clauses):
        if _only_leads_in(clause, clauses[position + 1 :]):
            continue
        then, previous = said_after(clause, previous, parse), clause
        if is_stay_verb(clause.verb) and not _has_own_place(clause):
            if not any(c is not clause and c.action is not None for c in clauses):
                if not clause.adverbs and not clause.arguments:
                    problems.append(Problem(ProblemKind.UNSUPPORTED_VERB, clause.lemma))
                    continue  # a bare "wait": no task
            else:
                continue  # "meet James at the counter and wait there": stays where it went
        if clause.action is None:
            problems.append(Problem(ProblemKind.UNSUPPORTED_VERB, clause.lemma))
            continue
        if clause.action is Action.MOVE and goes_with_someone(clause.arguments):
            # "go with Robin", "come with me": following or guiding, not a move
            problems.append(Problem(ProblemKind.UNSUPPORTED_VERB, f"{clause.lemma} with"))
            continue
        legs = _legs(_roles(clause), parse)
        draft = legs[0]
        either = _either_place(draft, parse, len(frames))
        first_place = draft.goal
        if either is not None and first_place is not None:  # "the kitchen or the study"?
            problems.append(either)
            draft = replace(draft, goal=replace(first_place, conjuncts=()))
            legs = [draft]
        things = things_of(draft)
        people = sorted(draft.recipients, key=lambda m: m.head)
        twice = two_goals(draft.action, things, draft.goals, people, len(frames))
        if twice is not None:
            problems.append(twice)
        last_thing: int | None = None  # the head of the clause's previous object
        for part, slots in (
            (leg, slots) for leg in legs for slots in expand(leg, one=twice is not None)
        ):
            if part is not draft:
                draft, then = part, True  # "go to the kitchen, then the bedroom"
            resolved = _one_of_nothing_unsaid(bind_slots(slots, draft.action, discourse))
            frame_index = len(frames)
            frame, slot_problems = _frame(draft, resolved, frame_index)
            thing = slots.object.head if slots.object is not None else None
            if thing is not None and last_thing is not None and order_between(
                parse.sentences[clause.sentence], last_thing, thing, clause.verb.id
            ):
                then = True  # "bring me the water and then the apple"
            last_thing = thing if thing is not None else last_thing
            if then and frames:
                # "..., then give me the apple": its first frame comes after all before
                frame, then = replace(frame, then=True), False
            if resolved.goal is None and draft.adverb_goal is None and frame.goal == SPEAKER and (
                not clause.request
            ):  # "I'd like a coke" says whom it is for: no default to fetch for another
                defaulted.add(frame_index)
            frames.append(frame)
            mentions.append(resolved)
            problems.extend(slot_problems)
    if not frames and not problems:
        problems.append(Problem(ProblemKind.NO_ACTION, parse.text))
    if any(w.speaker_subject for w in wishes):
        # "I need the book, can you get it": got for the one who wished for it
        frames = [replace(f, action=Action.BRING, goal=SPEAKER)
                  if f.action is Action.GET and f.goal is None else f for f in frames]
    frames = _fetch_before_delivery(frames, defaulted)
    for conflict in (contradiction(frames), moved_twice(frames, mentions)):
        if conflict is not None:
            problems.append(conflict)
    return Reading(tuple(frames), tuple(mentions), tuple(problems), wished)


def _legs(draft: Draft, parse: Parse) -> list[Draft]:
    """Return a move to several places said in turn as one move to each, in word order
    ("go to the bedroom, then the guest bedroom", "go to the sofa then to the bed"):
    the robot passes each (asp/goals.py makes the earlier ones waypoints). Places
    joined by "or" stay one move, and its question."""
    if draft.action is not Action.MOVE or draft.objects:
        return [draft]
    places = sorted(
        {id(a): a for a in (draft.goal, *draft.goals) if a is not None and a.case != "there"
         and a.mention.top in ("room", "furniture", "human")}.values(),
        key=lambda a: a.mention.head,
    )
    if len(places) < 2 or len({a.mention.name for a in places}) < len(places):
        return [draft]
    sentence = parse.sentences[draft.clause.sentence]
    for before, after in zip(places, places[1:], strict=False):
        span = range(before.mention.head, after.mention.head)
        said = {sentence.word(i).text.lower() for i in span}
        if "or" in said or not said & _NEXT_LEG or (after.case or "to") not in ("to", "into"):
            return [draft]  # "go to Mary in the bedroom": where she is, no second leg
    return [replace(draft, goal=place, goals=[place]) for place in places]


# Words between the places of one move that say it goes on to the next.
_NEXT_LEG = frozenset({"then", "and", ",", "after", "afterwards", "next", "finally"})


def _either_place(draft: Draft, parse: Parse, index: int) -> Problem | None:
    """Return the question of a move to one place or another, None if it is no such."""
    goal = draft.goal
    if draft.action is not Action.MOVE or goal is None or not goal.conjuncts:
        return None
    sentence = parse.sentences[draft.clause.sentence]
    between = range(goal.mention.head, goal.conjuncts[-1].head)
    if not any(sentence.word(i).text.lower() == "or" for i in between):
        return None
    places = " or ".join(f"to the {m.text}" for m in (goal.mention, *goal.conjuncts))
    return Problem(ProblemKind.TWO_GOALS, "", index, "route", places)


def _owner_bound(thing: Mention, wish: Clause, discourse: Discourse) -> Mention:
    """Return the wished-for thing with its owner pronoun bound ("Alex wants *his* cup,
    bring it to him": the one wishing, else whom the discourse says)."""
    owner = thing.owner
    if owner is None or owner.kind is not MentionKind.PRONOUN:
        return thing
    wisher = next((a.mention for a in wish.arguments if a.relation == "iobj"), None)
    if wisher is not None and wisher.kind is not MentionKind.PRONOUN and wisher.name:
        scratch = Discourse([wisher])
        bound = scratch.resolve(owner, Role.PERSON)
        if bound is not None:
            return replace(thing, owner=bound)
    bound = discourse.resolve(owner, Role.PERSON)
    return replace(thing, owner=bound) if bound is not None else thing


def _wishes_taken_up(
    clauses: list[Clause], wishes: list[Clause]
) -> tuple[list[Clause], list[Clause]]:
    """Return the clauses without the wishes a later command takes up, and all wishes.

    "I want an apple, bring me one", "I'd like a coke. Can you get me one?": the wish
    names the thing the command's "one" or "it" stands for, and the command says what
    to do with it, so the wish is no task of its own; its thing is the antecedent."""
    kept: list[Clause] = []
    for position, clause in enumerate(clauses):
        later = clauses[position + 1 :]
        if clause.request and not clause.need and any(_takes_up(c) for c in later):
            wishes = [*wishes, clause]
        else:
            kept.append(clause)
    return kept, wishes


def _takes_up(clause: Clause) -> bool:
    """Return True for a command whose thing is "one", "it" or "them": said before."""
    return not clause.request and any(
        a.relation == "obj" and a.case is None and a.mention.kind is MentionKind.PRONOUN
        and a.mention.text.lower() in ("one", "ones", "it", "them", "some")
        for a in clause.arguments
    )


def _only_leads_in(clause: Clause, later: list[Clause]) -> bool:
    """Return True for the bare "go" of "go and get me a coke" / "go find Mary"."""
    return (
        clause.lemma in ("go", "come")
        and not clause.arguments
        and not clause.adverbs
        and any(c.sentence == clause.sentence and c.action is not None for c in later)
    )


def _one_of_nothing_unsaid(slots: SlotMentions) -> SlotMentions:
    """Return the slots with a "one" that refers to nothing said before left out: "give
    James one" then asks what to give, as "give James something" does."""
    thing = slots.object
    if thing is None or thing.name is not None or thing.text.lower() not in ("one", "ones", "some"):
        return slots
    return replace(slots, object=None)


def _has_own_place(clause: Clause) -> bool:
    """Return True for a place said with a preposition ("wait *in the kitchen*")."""
    return any(a.case is not None and a.case != "there" for a in clause.arguments)


def _fetch_before_delivery(frames: list[Frame], defaulted: set[int]) -> list[Frame]:
    """Return the frames with "fetch X and give it to Mary" as get + give, not two deliveries.

    A bring whose goal was only the default (the speaker) is a get when a later frame of
    the same utterance does something else with the same object.
    """
    out = list(frames)
    for index in sorted(defaulted):
        frame = out[index]
        later = any(f.object == frame.object for f in out[index + 1 :])
        if frame.action is Action.BRING and frame.object is not None and later:
            out[index] = replace(frame, action=Action.GET, goal=None)
    return out


def _roles(clause: Clause) -> Draft:
    """Return the clause's arguments sorted into object, source and goal."""
    action = clause.action
    assert action is not None
    draft = Draft(clause, action)
    arguments = joined_places(clause.arguments)
    core = [a for a in arguments if a.case is None and not a.relative]
    cased = [a for a in arguments if a.case is not None or a.relative]
    recipient: Argument | None = None
    if action in (Action.GIVE, Action.BRING, Action.GET):
        # "give it to Mary" with "it" read as iobj: a thing is never the recipient
        indirect = [a for a in core if a.relation == "iobj" and is_personal(a.mention)]
        if indirect:
            # "bring Mary, James and Alex a coke" with only Alex read as iobj
            before = [a for a in core if a.mention.head < indirect[0].mention.head]
            if not all(is_personal(a.mention) for a in before):
                before = []
            indirect = [*before, *indirect]
            recipient = indirect[0]
        elif len(core) >= 2 and is_personal(core[0].mention):
            recipient = core[0]  # "give Mary two apples" with Mary parsed as obj
        elif len(core) == 1 and core[0].mention.kind is MentionKind.SPEAKER and not cased:
            recipient = core[0]  # "can you bring me": for the speaker, the thing unsaid
        said_for = [a for a in cased if _case_kind(a) in ("to", "for") and is_personal(a.mention)]
        people = [a for a in (recipient, *indirect[1:]) if a is not None]
        people += [a for a in joined_people(clause, [*people, *said_for]) if a not in people]
        draft.recipients = [m for a in people for m in (a.mention, *a.conjuncts)]
        rest = [a for a in core if a is not recipient and a not in people]
        # with a thing for each person ("Mary a coke and James a beer") every thing counts
        draft.objects = with_loose_conjuncts(rest, every=len(draft.recipients) > 1)
        if draft.recipients and draft.objects and not is_personal(draft.objects[0].mention):
            # "bring her an apple, and James as well": James is someone else to get one
            thing = draft.objects[0]
            people_too = [m for m in thing.conjuncts if m.top == "human" and m.name]
            if people_too:
                draft.recipients += people_too
                draft.objects = [replace(thing, conjuncts=tuple(
                    m for m in thing.conjuncts if m not in people_too))]
    elif action is Action.MOVE:
        for argument in core:
            if argument.mention.top == "object" and not draft.objects:
                draft.objects = [argument]
            elif draft.goal is None:
                draft.goal = argument
    elif action is Action.FIND:
        # "find me a knife": the person it is found for is not what is sought
        things = [a for a in core if not (a.relation == "iobj" and is_personal(a.mention))]
        draft.objects = with_loose_conjuncts(things or core)  # "find the remote, the book"
        # "look for Mary"; "meet up with Mary": whom to meet
        sought = [a for a in cased if a.case == "for" or (
            clause.lemma in MEETING_VERBS and (a.case or "").endswith("with")
            and is_personal(a.mention)
        )]
        if sought and (not draft.objects or draft.objects[0].mention.top in ("room", "furniture")):
            draft.source = draft.objects[0] if draft.objects else None
            draft.objects = sought[:1]
            cased = [a for a in cased if a is not sought[0]]
    else:
        draft.objects = with_loose_conjuncts(core)
    for argument in cased:
        kind = _case_kind(argument)
        if kind == "from":
            draft.source = draft.source or argument
            draft.sources.append(argument)
        elif kind == "to" or (kind == "for" and action is not Action.FIND):
            if is_personal(argument.mention) and action in (Action.GIVE, Action.BRING, Action.GET):
                recipient = recipient or argument
                draft.recipients += [argument.mention, *argument.conjuncts]
            elif kind == "to" or argument.mention.top == "furniture" and action in (
                Action.BRING, Action.GET
            ):  # "fetch four cups for the dining table": to be put there
                draft.goal = draft.goal or argument
                draft.goals.append(argument)
        elif kind == "there":
            # "go there", "bring it there": the goal; "bring me the cup there": its place
            to_there = action in (Action.MOVE, Action.PUT) or (
                action in (Action.BRING, Action.GIVE) and recipient is None and not draft.goal
            )
            if to_there:
                draft.goal = draft.goal or argument
                draft.goals.append(argument)
            else:
                draft.source = draft.source or argument
        elif kind == "location":
            if _says_where_the_person_is(argument, recipient):
                continue  # "give the chips to Alex in the bedroom"
            if action in (Action.PUT, Action.MOVE):
                draft.goal = draft.goal or argument
                draft.goals.append(argument)
            else:
                draft.source = draft.source or argument
    said_to = [m for m in draft.recipients if not m.negated]
    if said_to and (recipient is None or not recipient.mention.negated):
        draft.recipients = said_to  # "to Mary, not to James": James gets nothing
    _nested_places(draft, action)
    # "bring Alex something (from the kitchen)": a recipient and a place, but no thing
    draft.objects = [a for a in draft.objects
                     if a.mention.text.lower() not in PLACEHOLDER_WORDS | UNNAMED_THINGS]
    if recipient is not None and draft.goal is None:
        draft.goal = recipient
    elif recipient is not None and action in (Action.GIVE, Action.BRING, Action.GET):
        draft.goal = recipient  # the person wins over a place: "bring Mary a cup to the sofa"
    draft.adverb_goal = _adverb_goal(clause, action)
    draft.action = _final_action(draft, clause)
    place = _where_the_speaker_is_met(draft, clause)
    if place is not None:
        # "meet me in the dining room": the speaker comes there; the robot goes, it does
        # not look for the speaker
        draft.action, draft.goal, draft.goals = Action.MOVE, place, [place]
        draft.objects, draft.source, draft.sources = [], None, []
    return draft


def _where_the_speaker_is_met(draft: Draft, clause: Clause) -> Argument | None:
    """Return the room or furniture of "meet me in/at ...", None for any other clause."""
    place = draft.source
    meets_the_speaker = (
        clause.lemma in MEETING_VERBS
        and draft.action is Action.FIND
        and len(draft.objects) == 1
        and draft.objects[0].mention.kind is MentionKind.SPEAKER
    )
    if not meets_the_speaker or place is None or place.mention.top not in ("room", "furniture"):
        return None
    return place


def _says_where_the_person_is(argument: Argument, recipient: Argument | None) -> bool:
    return (
        recipient is not None
        and recipient.case is not None
        and argument.mention.head > recipient.mention.head
        and argument.mention.top in ("room", "furniture")
    )


def _nested_places(draft: Draft, action: Action) -> None:
    """Use places said on the object or source: "the cup on the table", "from X to Y"."""
    holders = [*draft.objects, *([draft.source] if draft.source else [])]
    for holder in holders:
        for place in holder.places:
            if place.mention.head >= draft.clause.end:
                continue  # "from the counter and deliver it *to Mary*" hung on "counter"
            kind = _case_kind(place)
            if kind == "to" and holder is draft.source:
                draft.goal = draft.goal or place
            elif kind == "to" and place.mention.top in ("room", "furniture"):
                # "take a coke, a beer and a water to the living room" under "water"
                draft.goal = draft.goal or place
                draft.goals.append(place)
            elif kind in ("for", "to") and is_personal(place.mention) and action in (
                Action.GIVE, Action.BRING, Action.GET
            ):
                draft.goal = draft.goal or place  # "get the cup *for Alex* from the table"
            elif kind == "location" and holder is not draft.source and action in (
                Action.PUT, Action.MOVE
            ):
                # "put the cup, the bowl and the remote on the desk" with "desk" under
                # "remote", "... and the bowl on the bed": where it goes, not where it is
                draft.goal = draft.goal or place
                draft.goals.append(place)
            elif kind in ("from", "location") and holder is not draft.source:
                if action is Action.MOVE:
                    continue
                draft.source = draft.source or place


def _case_kind(argument: Argument) -> str | None:
    if argument.relative:
        return "location"
    case = argument.case or ""
    if case == "there":
        return "there"
    if case in FROM_CASES or case.startswith("from "):
        return "from"
    if case in TO_CASES:
        return "to"
    if case == "for":
        return "for"
    if case in LOCATION_CASES or case.split(" ")[0] in ("on", "in", "at", "inside"):
        return "location"
    return None


def _adverb_goal(clause: Clause, action: Action) -> str | None:
    """Return "speaker" for "here" and "back" when they say where to."""
    for adverb in clause.adverbs:
        if adverb in ("here", "back") and action in (
            Action.MOVE,
            Action.BRING,
            Action.GIVE,
            Action.GET,
        ):
            return SPEAKER
    return None


def _final_action(draft: Draft, clause: Clause) -> Action:
    action = draft.action
    goal_top = draft.goal.mention.top if draft.goal else None
    moves_thing = action is Action.MOVE and bool(draft.objects)
    has_goal = draft.goal is not None or draft.adverb_goal is not None
    if action is Action.GET and not draft.objects and has_goal and not draft.recipients:
        return Action.MOVE  # "get over to the dining table", "get back here": no thing to get
    if action is Action.BRING and goal_top == "furniture" and not draft.recipients:
        return Action.PUT  # "bring the cups to (for) the dining table": to be put there
    if action is Action.GET or moves_thing:
        if goal_top == "furniture":
            return Action.PUT
        if has_goal or clause.speaker_subject:
            return Action.BRING
        return Action.PUT if moves_thing else Action.GET
    return action


def _frame(draft: Draft, slots: SlotMentions, index: int) -> tuple[Frame, list[Problem]]:
    problems: list[Problem] = []
    names: dict[str, str | None] = {}
    for slot in ("object", "source", "goal"):
        mention = getattr(slots, slot)
        names[slot] = slot_name(mention, slot, index, problems)
    if names["goal"] is None and draft.adverb_goal == SPEAKER:
        names["goal"] = SPEAKER
    action = draft.action
    if action in (Action.BRING, Action.GIVE) and names["goal"] is None and slots.goal is None:
        names["goal"] = SPEAKER
    if action is Action.MOVE and names["goal"] is None and draft.clause.lemma == "come":
        names["goal"] = SPEAKER
    check_frame(draft.action, draft.clause.verb.text, slots, names, index, problems)
    handed_to = slots.goal.top if slots.goal is not None else None
    if draft.clause.lemma in HANDING_VERBS and handed_to in ("furniture", "room"):
        # "give the apple to the sofa": a place takes nothing from the robot's hand
        assert slots.goal is not None
        problems.append(
            Problem(ProblemKind.IMPOSSIBLE, slots.goal.text, index, "goal", "not a person")
        )
    modifiers = frame_modifiers(draft.clause.negated, slots, names, problems, index)
    frame = Frame(
        action=action,
        actor=ROBOT,
        object=names["object"],
        source=names["source"],
        goal=names["goal"],
        modifiers=tuple(modifiers),
    )
    return frame, problems


