"""UD sentences -> clauses: one action verb each, with its nominal arguments.

Every word that names an action counts as a clause head wherever the parser hung it
(conj, but also dep, parataxis, xcomp, or under a vocative taken as the root), so a
verb attached wrongly still gets its own frame. Polite wrappers ("could you", "I want
you to") are looked through; "I need a coke" is a clause of its own (a request).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from chatbot.nlu.clause_words import (
    and_after,
    has_core_child,
    inside_relative,
    is_vocative,
    negated_before,
    noun_after,
    starts_known_phrase,
)
from chatbot.nlu.coordination_words import (
    LIST_SEPARATORS,
    is_list_item,
    is_refinement,
    items_under_discourse,
    nominal_conjuncts,
    refined,
)
from chatbot.nlu.descriptions import (
    WRAPPERS,
    helps_another,
    person_descriptions,
    untagged_imperative,
    without_descriptions,
)
from chatbot.nlu.mentions import (
    SPEAKER_WORDS,
    Mention,
    MentionKind,
    looks_like_name,
    mention_at,
)
from chatbot.nlu.parse import Sentence, Word
from chatbot.nlu.places import (
    NOMINAL_UPOS,
    RELATIONAL_NOUNS,
    Argument,
    case_words,
    is_relative_place,
    of_nominal,
    places_of,
)
from chatbot.nlu.repairs import (
    NEGATIONS,
    PARTICLES,
    dependents_by_verb,
    is_misread_word,
    of_phrases,
    particles_as_core,
    starts_clause,
    with_numbers,
)
from chatbot.nlu.reported import is_report, names_who_follows
from chatbot.nlu.verb_senses import company_action
from chatbot.nlu.wordtests import is_misread_recipient, is_possessive_token, of_complement
from kb.frames import Action
from kb.lexicon import Lexicon, number_value, verb_action
from kb.lexicon_words import (
    CONTAINER_WORDS,
    COURTESY_WORDS,
    NEED_WORDS,
    PLACEHOLDER_WORDS,
    QUANTITY_WORDS,
)

CLAUSE_RELATIONS = frozenset(
    {"root", "conj", "parataxis", "dep", "xcomp", "ccomp", "advcl", "appos", "list", "vocative"}
)
# Requests with no action verb: "I need a coke", "can I have the remote".
REQUEST_VERBS = frozenset({"want", "need", "like", "love", "wish", "have", "prefer"})
_ORDER_ONLY = frozenset({"first", "firstly", "last", "lastly", "afterwards", "later", "next"})
"""Words of order the models take for a noun or an adjective hung on the verb."""
PLACE_ADVERBS = frozenset({"here", "there", "back", "home", "inside", "upstairs", "downstairs"})
_ARGUMENT_RELATIONS = frozenset(
    {"obj", "iobj", "obl", "nmod", "dep", "appos", "xcomp", "nsubj", "ccomp", "advcl",
     "parataxis", "acl", "compound", "conj", "list", "orphan"}
)


@dataclass(frozen=True)
class Clause:
    """One action verb of a sentence and what hangs on it."""

    sentence: int
    verb: Word
    lemma: str
    action: Action | None
    """None for a verb that is not one of the robot's actions (reported, never guessed)."""
    particle: str | None
    negated: bool
    arguments: tuple[Argument, ...]
    adverbs: tuple[str, ...] = ()
    """Place adverbs: here, there, back."""
    speaker_subject: bool = False
    """True when the speaker is the subject ("can I get a coke"): a request."""
    end: int = 10_000
    """Word id where the next clause starts: places said after it are not this clause's."""
    request: bool = False
    """True for "I need / want / would like X" with no action verb."""
    need: bool = False
    """True for "I'm thirsty": a request only when nothing else is asked."""


def lemma_of(word: Word) -> str:
    """Return the lower-case lemma, falling back on the text when the lemma is missing."""
    return word.lemma.lower() if word.lemma and word.lemma != "_" else word.text.lower()


def particle_of(sentence: Sentence, verb: Word) -> str | None:
    """Return the verb particle ("up" in "pick up") or the "for" of "look for"."""
    for child in sentence.children(verb.id):
        if child.deprel == "compound:prt" or (child.upos == "ADP" and child.xpos == "RP"):
            return child.text.lower()
    for child in sentence.children(verb.id):
        looks_for = child.deprel.startswith("obl") and case_words(sentence, child) == "for"
        if looks_for and verb_action(lemma_of(verb), "for") is not None:
            return "for"
    return None


def is_action_verb(sentence: Sentence, word: Word, lexicon: Lexicon) -> bool:
    """Return True if ``word`` heads a clause the robot could act on."""
    lemma = lemma_of(word)
    named = verb_action(lemma) or verb_action(word.text.lower()) or company_action(sentence, word)
    if named is None:
        return False
    if starts_known_phrase(sentence, word, lexicon):
        return False  # "living" of "living room" tagged VERB
    if inside_relative(sentence, word):
        return False  # "the cup that I left on the table"
    if is_report(sentence, word):
        return False  # "Mary left her book on my desk(, take it to her)"
    base = word.deprel.split(":")[0]
    if word.upos == "VERB":
        return base not in ("amod", "compound") or has_core_child(sentence, word)
    clause_like = base in CLAUSE_RELATIONS and word.upos not in ("DET", "ADP", "PRON", "NUM")
    if clause_like and (has_core_child(sentence, word) or base == "root"):
        return True  # an imperative tagged as a noun ("Place the cup ...")
    # "... and bring it to me" with "bring" tagged a noun and hung on the first verb:
    # an action word the lexicon does not know as a thing, where a clause starts
    return lexicon.sense(word.text) is None and starts_clause(sentence, word)


def unknown_predicates(sentence: Sentence, lexicon: Lexicon) -> tuple[Word, ...]:
    """Return verbs heading a clause that are neither actions nor polite wrappers."""
    found = []
    described = person_descriptions(sentence, lexicon)
    for word in sentence.words:
        base = word.deprel.split(":")[0]
        if word.id in described:
            continue  # "the person raising their arm": a description, not a task
        if word.upos != "VERB" or base not in CLAUSE_RELATIONS:
            if untagged_imperative(sentence, word, lexicon):
                found.append(word)
            continue
        lemma = lemma_of(word)
        if helps_another(sentence, word):
            found.append(word)  # "help Michael get to bed": a task for a person
            continue
        if verb_action(lemma) is not None or lemma in WRAPPERS or word.text.lower() in WRAPPERS:
            continue
        if company_action(sentence, word) is not None or word.text.lower() in NEED_WORDS:
            continue  # "go *see* Mary", "go and *wait* in the kitchen", "I'm *starving*"
        if lemma in COURTESY_WORDS:
            continue  # "I was *wondering* if you could bring me a beer"
        if starts_known_phrase(sentence, word, lexicon) or inside_relative(sentence, word):
            continue
        if is_misread_word(word, lexicon):
            continue  # "Mary", "two", "some" tagged as verbs
        found.append(word)
    return tuple(found)


def clauses_of(sentence: Sentence, index: int, lexicon: Lexicon) -> tuple[Clause, ...]:
    """Return the clauses of one sentence in word order."""
    described = person_descriptions(sentence, lexicon)
    verbs = [
        w for w in sentence.words
        if w.id not in described and is_action_verb(sentence, w, lexicon)
    ]
    verb_ids = {v.id for v in verbs}
    owned = dependents_by_verb(sentence, verbs)
    clauses = [
        replace(
            clause_at(
                sentence, index, verb, verb_ids, lexicon,
                without_descriptions(sentence, owned.get(verb.id, ()), described),
            ),
            end=min([v.id for v in verbs if v.id > verb.id], default=10_000),
        )
        for verb in verbs
    ]
    return tuple(_move_stray_places(clauses))


def _move_stray_places(clauses: list[Clause]) -> list[Clause]:
    """Return the clauses with places hung past a clause's end given to the clause there.

    "pick up the apple from the counter and deliver it to Mary" with "to Mary" under
    "counter": Mary is where the apple is delivered, not where it is picked up.
    """
    out = list(clauses)
    for clause in clauses:
        for argument in clause.arguments:
            for place in argument.places:
                if place.mention.head < clause.end:
                    continue
                for index, other in enumerate(out):
                    if other.verb.id < place.mention.head < other.end:
                        moved = Argument(place.mention, place.case, "obl", places=place.places)
                        out[index] = replace(other, arguments=(*other.arguments, moved))
    return out


def clause_at(
    sentence: Sentence, index: int, verb: Word, verb_ids: set[int], lexicon: Lexicon,
    children: tuple[Word, ...] | None = None,
) -> Clause:
    particle = particle_of(sentence, verb)
    lemma = lemma_of(verb)
    action = (
        verb_action(lemma, particle)
        or verb_action(verb.text.lower(), particle)
        or company_action(sentence, verb)
    )
    arguments: list[Argument] = []
    adverbs: list[str] = []
    negated = False
    speaker_subject = False
    stray_numbers: list[Word] = []
    kin_case: dict[int, str | None] = {}
    kids = sentence.children(verb.id) if children is None else children
    lifted = items_under_discourse(sentence, kids)
    for child in sorted((*kids, *lifted), key=lambda w: w.id):
        base = "conj" if child in lifted else child.deprel.split(":")[0]
        text = child.text.lower()
        if child.id in verb_ids or base in ("punct", "cc", "mark", "cop", "discourse"):
            continue
        stands_alone = not sentence.children(child.id) and not noun_after(sentence, child)
        if (text == "one" or (text == "some" and base == "obj")) and stands_alone:
            # "give James one": a pronoun for a thing said before, or a thing not said;
            # "bring me some too": some of what was said before ("some water")
            one = Mention(MentionKind.PRONOUN, child.text, index, child.id)
            arguments.append(Argument(one, None, "obj"))
            continue
        if arguments and is_refinement(sentence, child, verb):
            arguments[-1] = refined(arguments[-1], sentence, index, child, lexicon, verb_ids)
            continue
        if text in COURTESY_WORDS and child.upos not in ("PROPN",):
            continue  # "give her a coke, thanks" with "thanks" read as a second object
        if names_who_follows(sentence, child):
            # "bring my friend Ben a coke": Ben is served, not his friend; "to my
            # friend Ben": the "to" is Ben's
            kin_case[child.id + 1] = case_words(sentence, child)
            continue
        if text in PLACEHOLDER_WORDS and base not in ("nsubj", "advmod"):
            # "bring Alex something" with "something" tagged a verb: the thing is not said
            unsaid = Mention(MentionKind.UNKNOWN, child.text, index, child.id)
            said: list[Argument | None] = [Argument(unsaid, None, "obj")]
            said += [  # "something *from the kitchen*", hung on "something" as on a verb
                _argument(sentence, index, g, "obl", lexicon, verb_ids)
                for g in sentence.children(child.id) if g.deprel.startswith("obl")
            ]
            arguments.extend(a for a in said if a is not None)
            continue
        if base in ("vocative", "parataxis", "appos", "list", "nsubj") and is_list_item(
            sentence, child, verb, lexicon
        ):
            base = "conj"  # "a coke, a beer, a cup" with "beer" taken for a vocative or subject
        if base == "vocative":
            if not and_after(sentence, child, verb):
                continue
            base = "conj"  # "to Mary and James" with "James" taken for a vocative
        if text in NEGATIONS or (base == "advmod" and lemma_of(child) in NEGATIONS):
            negated = True
            continue
        if base == "aux":
            negated = negated or any(
                lemma_of(g) in NEGATIONS for g in sentence.children(child.id)
            )
            continue
        if text == "there" and child.upos in ("ADV", "PRON"):
            there = Mention(MentionKind.PRONOUN, child.text, index, child.id)
            arguments.append(Argument(there, "there", "advmod"))
            continue
        if text in PLACE_ADVERBS and child.upos in ("ADV", "ADP", "PRON", "NOUN"):
            adverbs.append(text)
            continue
        if base == "nsubj":
            speaker_subject = speaker_subject or text in ("i", "we")
            continue
        if child.upos not in NOMINAL_UPOS and number_value([text]) is not None:
            stray_numbers.append(child)  # "give Mary two apples" with "two" a verb
            continue
        if text in PARTICLES and not sentence.children(child.id):
            continue  # "put it down" with "down" read as a noun
        misread_noun = child.upos not in NOMINAL_UPOS and (
            starts_known_phrase(sentence, child, lexicon)
            or lexicon.sense(text) is not None
            or text in SPEAKER_WORDS
            or text in ("it", "them", "her", "him")
            or (child.id > 1 and looks_like_name(child))
        )
        if base not in _ARGUMENT_RELATIONS or (
            child.upos not in NOMINAL_UPOS and not misread_noun
        ):
            continue
        if is_vocative(child, verb):
            continue
        argument = _argument(sentence, index, child, base, lexicon, verb_ids)
        if argument is not None and argument.case is None and kin_case.get(child.id):
            argument = replace(argument, case=kin_case[child.id], relation="obl")
        if argument is not None and child in lifted:
            argument = replace(argument, coordinated=True)  # its "and" hangs on "please"
        if argument is not None:
            arguments.extend(_split_recipient(sentence, index, argument, lexicon, verb_ids))
    negated = negated or negated_before(sentence, verb)
    return Clause(
        sentence=index,
        verb=verb,
        lemma=lemma,
        action=action,
        particle=particle,
        negated=negated,
        arguments=particles_as_core(of_phrases(with_numbers(arguments, stray_numbers))),
        adverbs=tuple(adverbs),
        speaker_subject=speaker_subject,
    )


def _argument(
    sentence: Sentence, index: int, word: Word, relation: str, lexicon: Lexicon,
    verb_ids: set[int],
) -> Argument | None:
    case = case_words(sentence, word)
    relative = is_relative_place(sentence, word)
    if relation in ("ccomp", "advcl", "parataxis", "acl") and not relative and case is None:
        return None
    if case is None and word.text.lower() in _ORDER_ONLY and not sentence.children(word.id):
        return None  # "go to the guest room first and then ...": when, not what
    if word.lemma.lower() in RELATIONAL_NOUNS:
        inner = of_nominal(sentence, word)
        if inner is not None:
            case = f"{case} {word.lemma.lower()} of" if case else f"{word.lemma.lower()} of"
            word = inner
    mention = mention_at(sentence, word, lexicon, index)
    joined = nominal_conjuncts(sentence, word, verb_ids, lexicon)
    inner_thing = of_complement(sentence, word)
    if inner_thing is not None and (
        word.lemma.lower() in CONTAINER_WORDS or word.lemma.lower() in QUANTITY_WORDS
    ):
        # "a couple of apples and an orange": the orange hangs on the apples
        joined += nominal_conjuncts(sentence, inner_thing, verb_ids, lexicon)
    conjuncts = tuple(mention_at(sentence, c, lexicon, index) for c in joined)
    places = places_of(sentence, index, word, lexicon, verb_ids, depth=0)
    for child in sentence.children(word.id):
        if child.deprel.startswith("conj") and child.upos in NOMINAL_UPOS:
            # "a coke and a beer from the cupboard": the place may hang on the last one
            places += places_of(sentence, index, child, lexicon, verb_ids, depth=0)
    # a comma before it makes it the next item of a list ("a coke, a beer and a cup");
    # "but no cup" is said of the same thing, to be weighed against it
    coordinated = any(
        (c.deprel == "cc" and c.text.lower() in ("and", "or", "but"))
        or (c.deprel == "punct" and c.text in LIST_SEPARATORS and c.id < word.id)
        for c in sentence.children(word.id)
    )
    return Argument(mention, case, relation, conjuncts, relative, places, coordinated)


def _split_recipient(
    sentence: Sentence, index: int, argument: Argument, lexicon: Lexicon, verb_ids: set[int]
) -> list[Argument]:
    """Return [recipient, thing] when the parser hung one on the other.

    "bring me a coke" with "coke" under "me" (appos, dep), or "give Mary apples" with
    "Mary" a compound of "apples": two core arguments, the person first.
    """
    if argument.case is not None:
        return [argument]
    mention = argument.mention
    head = sentence.word(mention.head)
    personal = mention.kind is MentionKind.SPEAKER or mention.top == "human"
    for child in sentence.children(head.id):
        if not personal and is_misread_recipient(sentence, child):
            recipient = mention_at(sentence, child, lexicon, index)
            return [Argument(recipient, None, "iobj"), argument]
        base = child.deprel.split(":")[0]
        if child.id in verb_ids or child.upos not in ("NOUN", "PROPN", "PRON"):
            continue
        if case_words(sentence, child) is not None:
            continue
        if personal and base in ("appos", "dep", "obj", "nmod", "compound") and child.id > head.id:
            thing = _argument(sentence, index, child, "obj", lexicon, verb_ids)
            person = replace(argument, relation="iobj")
            return [person, thing] if thing is not None else [argument]
        if not personal and base in ("compound", "flat") and child.id < head.id:
            if is_possessive_token(child) or starts_known_phrase(sentence, child, lexicon):
                continue  # "the Energy drink": one known phrase, not a person's drink
            person_mention = mention_at(sentence, child, lexicon, index)
            if person_mention.top == "human" and person_mention.kind is not MentionKind.TYPE:
                return [Argument(person_mention, None, "iobj"), argument]
    return [argument]
