"""Word-level tests for lists: is this word the next item of a list said with commas?

The parser hangs the items of "a coke, a beer, a cup" on the verb as vocatives,
parataxis or appositions; these tests tell such an item from a real vocative
("bring me a coke, James"), so no item of a list is dropped.
"""

from __future__ import annotations

from dataclasses import replace

from chatbot.nlu.mentions import mention_at
from chatbot.nlu.parse import Sentence, Word
from chatbot.nlu.places import NOMINAL_UPOS, Argument, places_of
from kb.lexicon import Lexicon

_NOMINAL = frozenset({"NOUN", "PROPN", "NUM", "X"})
LIST_SEPARATORS = frozenset({",", ";"})


def is_list_item(sentence: Sentence, word: Word, verb: Word, lexicon: Lexicon) -> bool:
    """Return True for a nominal after the verb that a comma joins to the phrase before.

    A thing is never addressed, so a thing after a comma is always an item; a person
    is an item only when more items follow ("Mary, James and Alex"), else the person
    is spoken to ("bring me a coke, James").
    """
    if word.id <= verb.id or word.upos not in _NOMINAL or not _comma_before(sentence, word):
        return False
    if word.text.lower() in ("one", "ones"):
        return False  # "the cup, the red one": the same cup, said better (refined())
    sense = lexicon.sense(word.text)
    if sense is not None and sense.top in ("object", "room", "furniture"):
        return True
    if sense is not None and sense.top != "human":
        return False  # "bring me a coke, robot"
    after = sentence.words[_phrase_end(sentence, word) :]
    return bool(after) and after[0].text.lower() in (",", "and", "or")


def _comma_before(sentence: Sentence, word: Word) -> bool:
    """Return True when a comma (or ";") comes right before the word's phrase ("..., a beer")."""
    start = word.id - 1
    while start >= 1 and sentence.word(start).head == word.id and not _separates(sentence, start):
        start -= 1  # over "a", "two", "red" of the item
    return start >= 1 and _separates(sentence, start)


def _separates(sentence: Sentence, word_id: int) -> bool:
    return sentence.word(word_id).text in LIST_SEPARATORS


def _phrase_end(sentence: Sentence, word: Word) -> int:
    """Return the id of the last word of the flat phrase ``word`` heads on the right."""
    end = word.id
    while end < len(sentence.words) and sentence.word(end + 1).head == word.id and sentence.word(
        end + 1
    ).upos in ("NOUN", "PROPN"):
        end += 1
    return end


def items_under_discourse(sentence: Sentence, kids: tuple[Word, ...]) -> tuple[Word, ...]:
    """Return the last items of a list the parser hung on a closing "please"
    ("a cup, a bowl and an apple please" with "apple" the subject of "please")."""
    return tuple(
        item
        for kid in kids
        if kid.deprel.split(":")[0] == "discourse"
        for item in sentence.children(kid.id)
        if item.upos in NOMINAL_UPOS and item.id < kid.id and _joined_before(sentence, item)
    )


def _joined_before(sentence: Sentence, item: Word) -> bool:
    """Return True when "and", "or" or a comma comes right before the item's phrase."""
    start = item.id - 1
    while start >= 1 and sentence.word(start).head == item.id:
        if sentence.word(start).text.lower() in (",", "and", "or"):
            return True
        start -= 1  # over "an" of "and an orange"
    return start >= 1 and sentence.word(start).text.lower() in (",", "and", "or")


def nominal_conjuncts(
    sentence: Sentence, word: Word, verb_ids: set[int], lexicon: Lexicon
) -> list[Word]:
    """Return the nominal conjuncts of a word, and theirs: "a cup, a bowl and a book"
    with "book" a conjunct of "bowl", or "a beer, a cup" with "cup" its apposition."""
    found: list[Word] = []
    for child in sentence.children(word.id):
        nominal = child.upos in NOMINAL_UPOS and child.id not in verb_ids
        if nominal and (child.deprel.startswith("conj") or _listed_thing(sentence, child, lexicon)):
            found += [child, *nominal_conjuncts(sentence, child, verb_ids, lexicon)]
    return found


def _listed_thing(sentence: Sentence, word: Word, lexicon: Lexicon) -> bool:
    """Return True for a thing after a comma hung as an apposition ("a beer, a cup")."""
    if word.deprel.split(":")[0] not in ("appos", "list") or word.text.lower() in ("one", "ones"):
        return False
    sense = lexicon.sense(word.text)
    return sense is not None and sense.top == "object" and _comma_before(sentence, word)


def is_refinement(sentence: Sentence, word: Word, verb: Word) -> bool:
    """Return True for "(,) the red one" after a thing: the thing before it, said better.

    "and the other one" is another thing, not this one said better.
    """
    children = sentence.children(word.id)
    if word.id <= verb.id or any(c.deprel == "cc" for c in children):
        return False
    if word.text.lower() in ("one", "ones"):
        return True
    # "a book, any book": the same kind said again to leave the choice open, not a
    # second thing
    any_such = any(c.text.lower() in ("any", "whichever") for c in children)
    said_before = any(
        w.id < word.id and w.upos == "NOUN" and w.lemma.lower() == word.lemma.lower()
        for w in sentence.words
    )
    return any_such and said_before and _comma_before(sentence, word)


def refined(
    thing: Argument, sentence: Sentence, index: int, word: Word, lexicon: Lexicon,
    verb_ids: set[int],
) -> Argument:
    """Return ``thing`` with the colour, size and places of "the red one (on the sofa)".

    A colour or size that differs from the one said first is a clash to ask about.
    """
    one = mention_at(sentence, word, lexicon, index)
    first = thing.mention
    clash = first.clash
    if not clash and first.colour and one.colour and first.colour != one.colour:
        clash = (first.colour, one.colour)
    if not clash and first.size and one.size and first.size != one.size:
        clash = (first.size, one.size)
    mention = replace(
        first, colour=first.colour or one.colour, size=first.size or one.size, clash=clash
    )
    places = places_of(sentence, index, word, lexicon, verb_ids, depth=0)
    return replace(thing, mention=mention, places=thing.places + places)
