"""Noun phrases of a UD parse -> mentions: what a phrase names plus its modifiers.

The rules read the surface words around a head as well as its dependents, because the
parser often gets noun phrases wrong ("living" as a verb in "living room", "red" as a
compound noun in "big red cup"): the longest run of words the lexicon knows wins, and
the words left over become colour, size and number modifiers.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, replace
from enum import StrEnum

from chatbot.nlu.parse import Sentence, Word
from chatbot.nlu.spelling import nearest_word
from chatbot.nlu.wordtests import (
    DETERMINERS,
    POSSESSIVE_SUFFIXES,
    Determiner,
    case_of,
    determiner_of,
    has_no,
    is_attribute_word,
    is_misread_recipient,
    is_possessive_token,
    number_of,
    of_complement,
)
from kb.frames import ROBOT, SPEAKER
from kb.lexicon import Lexicon, Sense, colour_of, number_value, size_of, verb_action
from kb.lexicon_words import CONTAINER_WORDS, NUMBER_WORDS, PAIRED_THINGS, QUANTITY_WORDS


class MentionKind(StrEnum):
    """What kind of phrase a mention is."""

    ENTITY = "entity"
    """A known entity: a room, a piece of furniture, a person, the robot."""
    TYPE = "type"
    """A kind of thing ("a cup", "apples")."""
    SPEAKER = "speaker"
    """me / I / my / us: the person talking."""
    PRONOUN = "pronoun"
    """it / them / her / him / there / one: resolved against earlier mentions."""
    UNKNOWN_NAME = "unknown_name"
    """A proper name the KB does not know ("Lisa")."""
    UNKNOWN = "unknown"
    """A word the lexicon does not know ("unicorn")."""


SPEAKER_WORDS = frozenset({"me", "i", "my", "us", "we", "our", "myself", "mine", "ourselves"})
ROBOT_WORDS = frozenset({"you", "your", "yourself", "robot"})
PRONOUNS = frozenset(
    {"it", "them", "they", "her", "him", "she", "he", "his", "their", "its", "there",
     "one", "ones", "this", "that", "these", "those"}
)
# Parts of speech that end a noun phrase when scanning the surface words.
_STOP_UPOS = frozenset({"DET", "ADP", "PUNCT", "CCONJ", "SCONJ", "PRON", "AUX", "PART", "INTJ"})
_NAME_TEXT = re.compile(r"^[A-Za-z][a-z]{0,30}$")


@dataclass(frozen=True)
class Mention:
    """One noun phrase: what it names and the modifiers said with it."""

    kind: MentionKind
    text: str
    sentence: int
    head: int
    name: str | None = None
    """KB name (entity id, type name, "speaker", "robot"); None until a pronoun is resolved."""
    top: str | None = None
    plural: bool = False
    gender: str | None = None
    number: int | None = None
    colour: str | None = None
    size: str | None = None
    determiner: Determiner | None = None
    negated: bool = False
    owner: Mention | None = None
    clash: tuple[str, ...] = ()
    """Two colours or two sizes said of it, as typed ("red", "blue"): which one is meant?"""

    @property
    def pronoun(self) -> str | None:
        return self.text.lower() if self.kind is MentionKind.PRONOUN else None

    def resolved(self, name: str, top: str | None, gender: str | None = None) -> Mention:
        """Return this pronoun bound to an antecedent."""
        return replace(self, name=name, top=top, gender=gender or self.gender)


def mention_at(sentence: Sentence, word: Word, lexicon: Lexicon, index: int) -> Mention:
    """Return the mention headed by ``word`` (sentence number ``index``)."""
    lower = word.text.lower()
    inner = of_complement(sentence, word)
    carried = None
    if inner is not None and (
        word.lemma.lower() in CONTAINER_WORDS or word.lemma.lower() in QUANTITY_WORDS
    ):
        # "a can of coke", "a glass of water": the noun after "of" is what is meant,
        # unless it is a word we do not know ("a cup of tea" is still a cup)
        carried = mention_at(sentence, inner, lexicon, index)
        kept = carried.top == "object" or carried.kind is MentionKind.PRONOUN
        if not kept and word.lemma.lower() not in QUANTITY_WORDS:
            carried = None  # "the cup of Mary" is Mary's cup, not Mary
    if carried is not None:
        number = number_of(sentence, word)
        if number is None:
            number = QUANTITY_WORDS.get(word.lemma.lower())
            if word.lemma.lower() == "pair" and inner is not None and (
                inner.lemma.lower() in PAIRED_THINGS
            ):
                number = None  # "a pair of socks" is one thing: the pair
        determiner = determiner_of(sentence, word)
        # "a big bottle of water", "my can of pepsi": what is said of the wrapper is
        # said of the thing in it
        wrapper = _with_attributes(
            Mention(MentionKind.UNKNOWN, word.text, index, word.id), sentence, word, (), lexicon
        )
        return replace(
            carried,
            number=number if number is not None else carried.number,
            determiner=determiner or carried.determiner,
            negated=carried.negated or has_no(sentence, word),
            size=carried.size or wrapper.size,
            colour=carried.colour or wrapper.colour,
            owner=carried.owner or wrapper.owner,
        )
    if is_possessive_token(word):
        return _owner_mention(sentence, word, lexicon, index)
    if lower in SPEAKER_WORDS:
        return Mention(MentionKind.SPEAKER, word.text, index, word.id, SPEAKER, "human")
    if lower in ROBOT_WORDS and word.upos in ("PRON", "PROPN", "NOUN"):
        return Mention(MentionKind.ENTITY, word.text, index, word.id, ROBOT, "robot")
    if lower in PRONOUNS and (word.upos in ("PRON", "ADV", "DET") or lower in ("it", "them")):
        return _with_attributes(
            Mention(MentionKind.PRONOUN, word.text, index, word.id, plural=lower in _PLURAL),
            sentence, word, (), lexicon,
        )
    chunk = _chunk(sentence, word)
    found = _longest_known(sentence, chunk, word, lexicon)
    if found is None and lower in ("one", "ones") and word.upos in ("NUM", "NOUN", "PRON"):
        # "the red one", "the big ones": a thing said before, with what tells it apart
        one = Mention(MentionKind.PRONOUN, word.text, index, word.id, plural=lower == "ones")
        leftovers = tuple(i for i in chunk if i != word.id)
        return _determiner_before(
            _with_attributes(one, sentence, word, leftovers, lexicon), sentence, chunk[0]
        )
    if found is None or (word.id not in found[0] and nearest_word(word.text, lexicon)):
        # "the kitchen tabel" is no kitchen: the head is a slip (spelling.py mends it)
        return _unknown(sentence, word, chunk, lexicon, index)
    span, sense = found
    kind = MentionKind.ENTITY if sense.is_entity else MentionKind.TYPE
    text = " ".join(sentence.word(i).text for i in span)
    mention = Mention(
        kind, text, index, word.id, sense.name, sense.top,
        plural=sense.plural or "Number=Plur" in word.feats,
        gender=lexicon.gender_of(sense.name),
    )
    if lower == "one" or (word.lemma.lower() == "one" and not sense.is_entity):
        mention = replace(mention, kind=MentionKind.PRONOUN, name=None, top=None)
    leftovers = tuple(i for i in chunk if i not in span)
    named = tuple(i for i in span if i != word.id)
    mention = _with_attributes(mention, sentence, word, leftovers, lexicon, named)
    return _determiner_before(mention, sentence, chunk[0])


def _determiner_before(mention: Mention, sentence: Sentence, start: int) -> Mention:
    """Return the mention with "the"/"some"/"no" right before it, if the parser hung it away.

    Only used when the tree gave the noun no determiner of its own.
    """
    if mention.determiner is not None or mention.negated or start <= 1:
        return mention
    before = sentence.word(start - 1)
    text = before.text.lower()
    if before.head == mention.head or before.upos not in ("DET", "PRON", "ADV", "ADJ", "X"):
        return mention
    if text == "no":
        return replace(mention, negated=True)
    if text not in DETERMINERS:
        return mention
    determiner = DETERMINERS[text]
    if text == "the" and start > 2 and sentence.word(start - 2).text.lower() in ("all", "both"):
        determiner = Determiner.ALL  # "all the apples" with "all" hung elsewhere
    return replace(mention, determiner=determiner)


_PLURAL = frozenset({"them", "they", "these", "those", "ones", "their"})


def _chunk(sentence: Sentence, head: Word) -> tuple[int, ...]:
    """Return the ids of the contiguous content words that make up the head's phrase."""
    ids = [head.id]
    left = head.id - 1
    while left >= 1:
        word = sentence.word(left)
        if is_attribute_word(word):
            # "two", "2", "red" before the noun, whatever the tagger made of them
            ids.insert(0, left)
            left -= 1
            continue
        if word.upos in _STOP_UPOS or word.deprel.startswith("nmod:poss"):
            break
        if is_possessive_token(word) or not _inside(sentence, word, head):
            break
        ids.insert(0, left)
        left -= 1
    right = head.id + 1
    while right <= len(sentence.words):
        word = sentence.word(right)
        if word.upos not in ("NOUN", "PROPN") or word.head != head.id:
            break
        if word.deprel not in ("compound", "flat", "flat:name", "obj", "dep", "appos"):
            break
        ids.append(right)
        right += 1
    return tuple(ids)


def _inside(sentence: Sentence, word: Word, head: Word) -> bool:
    """Return True if ``word`` hangs (directly or through its chain) below ``head``."""
    seen = 0
    current = word
    while current.head != 0 and seen < len(sentence.words):
        if current.head == head.id:
            return True
        current = sentence.word(current.head)
        seen += 1
    # "living" parsed as the head of "room": a left neighbour that governs the head;
    # never the verb of the command ("put napkins", "I need ten napkins": the verb is
    # no part of the thing)
    verb_of_command = verb_action(word.lemma) is not None or (
        word.upos == "VERB" and word.deprel == "root")
    return (head.head == word.id and word.upos in ("VERB", "ADJ", "NOUN", "PROPN")
            and word.id == head.id - 1 and not verb_of_command)


def _longest_known(
    sentence: Sentence, chunk: tuple[int, ...], head: Word, lexicon: Lexicon
) -> tuple[tuple[int, ...], Sense] | None:
    """Return the longest span of the chunk the lexicon names, preferring the head's."""
    limit = min(len(chunk), lexicon.max_phrase_words)
    for length in range(limit, 0, -1):
        spans = [chunk[i : i + length] for i in range(len(chunk) - length + 1)]
        spans.sort(key=lambda span: (head.id not in span, -span[-1]))
        for span in spans:
            if _is_attribute_only(sentence, span):
                continue
            # surface forms, not lemmas: the lexicon handles plurals, and lemmas of
            # names and compounds are the tagger's weakest guesses
            sense = lexicon.sense(" ".join(sentence.word(i).text for i in span))
            if sense is not None:
                return span, sense
    return None


def _is_attribute_only(sentence: Sentence, span: tuple[int, ...]) -> bool:
    """Return True for a span of colour/size/number words only (never a noun on its own)."""
    if len(span) != 1:
        return False
    word = sentence.word(span[0])
    text = word.text.lower()
    if word.upos == "NUM" or text in NUMBER_WORDS:
        return True
    # "orange" is a fruit when it heads the phrase, a colour before a noun; "an orange"
    # read as an adjective with its own article is the fruit
    if word.upos != "ADJ" or (colour_of(text) is None and size_of(text) is None):
        return False
    article = any(c.deprel == "det" for c in sentence.children(word.id))
    return not article or word.deprel.startswith("amod")


def looks_like_name(word: Word) -> bool:
    """Return True for a capitalised word that could be a person's name ("Lisa")."""
    return bool(_NAME_TEXT.match(word.text)) and word.text[:1].isupper()


def _unknown(
    sentence: Sentence, word: Word, chunk: tuple[int, ...], lexicon: Lexicon, index: int
) -> Mention:
    text = " ".join(sentence.word(i).text for i in chunk)
    looks_like_name = word.upos == "PROPN" or (word.id > 1 and word.text[:1].isupper())
    if looks_like_name and _NAME_TEXT.match(word.text):
        name = word.text.lower()
        return _with_attributes(
            Mention(MentionKind.UNKNOWN_NAME, word.text, index, word.id, name, "human"),
            sentence, word, (), lexicon,
        )
    return _with_attributes(
        Mention(MentionKind.UNKNOWN, text, index, word.id), sentence, word, (), lexicon
    )


def _with_attributes(
    mention: Mention,
    sentence: Sentence,
    head: Word,
    leftovers: tuple[int, ...],
    lexicon: Lexicon,
    named: tuple[int, ...] = (),
) -> Mention:
    """Return the mention with the colour, size, number, owner and determiner around it.

    Words of the known phrase itself (``named``: "orange" of "orange juice") are no
    attributes of it.
    """
    colours: list[str] = []
    sizes: list[str] = []
    number_words: list[str] = []
    for i in leftovers:
        text = sentence.word(i).text.lower()
        if colour_of(text) is not None:
            colours.append(text)
        elif size_of(text) is not None:
            sizes.append(text)
        elif sentence.word(i).upos == "NUM" or number_value([text]) is not None:
            number_words.append(text)
    for child in sentence.children(head.id):
        text = child.text.lower()
        if child.id in leftovers or child.id in named:
            continue
        if child.deprel in ("amod", "compound", "nmod", "dep") and child.upos in (
            "ADJ", "NOUN", "PROPN"
        ) and colour_of(text) is not None:
            colours.append(text)
        if child.deprel in ("amod", "compound") and size_of(text) is not None:
            sizes.append(text)
    colour = colour_of(colours[0]) if colours else None
    size = size_of(sizes[0]) if sizes else None
    number = number_value(number_words) if number_words else number_of(sentence, head)
    if number is None and any(
        c.text.lower() == "both" and c.deprel.startswith("det") for c in sentence.children(head.id)
    ):
        number = 2
    owner = None
    for child in sentence.children(head.id):
        if is_misread_recipient(sentence, child) or verb_action(child.text.lower()):
            continue  # "me" of "bring me a coke", "find" of "and find the orange"
        if child.deprel.startswith("nmod:poss") or is_possessive_token(child):
            owner = _owner_mention(sentence, child, lexicon, mention.sentence)
        elif child.deprel.startswith("nmod") and case_of(sentence, child) == "of":
            of_whom = _owner_mention(sentence, child, lexicon, mention.sentence)
            if of_whom.top == "human" and of_whom.kind is not MentionKind.UNKNOWN:
                owner = of_whom  # "the book of Mary"
    return replace(
        mention,
        colour=colour,
        size=size,
        clash=_clash(colours, colour_of) or _clash(sizes, size_of),
        number=number,
        determiner=determiner_of(sentence, head),
        negated=has_no(sentence, head),
        owner=owner,
    )


def _clash(said: list[str], value_of: Callable[[str], str | None]) -> tuple[str, ...]:
    """Return the first two words said that name different values ("red", "blue")."""
    for word in said[1:]:
        if value_of(word) != value_of(said[0]):
            return (said[0], word)
    return ()


def _owner_mention(sentence: Sentence, word: Word, lexicon: Lexicon, index: int) -> Mention:
    text = word.text
    for suffix in POSSESSIVE_SUFFIXES:
        if text.endswith(suffix) and len(text) > len(suffix):
            text = text[: -len(suffix)]
            break
    lower = text.lower()
    if lower in SPEAKER_WORDS:
        return Mention(MentionKind.SPEAKER, text, index, word.id, SPEAKER, "human")
    if lower in ROBOT_WORDS:
        return Mention(MentionKind.ENTITY, text, index, word.id, ROBOT, "robot")
    if lower in ("his", "her", "their", "its"):
        return Mention(MentionKind.PRONOUN, text, index, word.id, plural=lower == "their")
    sense = lexicon.sense(lower)
    if sense is not None and sense.top == "human":
        return Mention(
            MentionKind.ENTITY, text, index, word.id, sense.name, sense.top,
            gender=lexicon.gender_of(sense.name),
        )
    if sense is not None:
        return Mention(MentionKind.UNKNOWN, text, index, word.id)  # "of the cupboard": no owner
    if _NAME_TEXT.match(text):
        return Mention(MentionKind.UNKNOWN_NAME, text, index, word.id, lower, "human")
    return Mention(MentionKind.UNKNOWN, text, index, word.id)
