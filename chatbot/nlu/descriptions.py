"""Words that describe a person or name an unknown task rather than an action's argument.

GPSR-style commands point at people by what they do: "the person raising their left
arm", "the woman sitting on the sofa", "the person pointing to the left". The
participle and its words are a description the robot cannot check; they are neither
an unsupported verb ("raise") nor things to fetch ("arm", "left"). Where the person is
("in the kitchen", "on the sofa") stays outside the description: the frame rules
read it as the person's whereabouts.
"""

from __future__ import annotations

from dataclasses import dataclass

from chatbot.nlu.parse import Sentence, Word
from chatbot.nlu.repairs import is_misread_word
from kb.lexicon import Lexicon, verb_action

# Verbs that only wrap the request ("I want you to ...", "please ...").
WRAPPERS = frozenset(
    {"want", "need", "like", "love", "wish", "mind", "try", "ask", "request", "require",
     "please", "let", "help", "have", "would", "prefer", "be", "do", "can", "could", "will",
     "may", "must", "shall", "should", "thank", "thanks", "excuse", "hey", "hello"}
)
_HELPED_SPEAKER = frozenset({"me", "us"})
_PLACE_TOPS = ("room", "furniture")
_ENDS = ("PUNCT", "CCONJ", "SCONJ")
_PEOPLE_PRONOUNS = frozenset({"he", "she", "they", "i", "we"})


@dataclass(frozen=True)
class Descriptions:
    """The participles that describe people, and the words after them they govern."""

    participles: frozenset[int]
    words: frozenset[int]

    def __contains__(self, word_id: object) -> bool:
        return word_id in self.participles or word_id in self.words


def person_descriptions(sentence: Sentence, lexicon: Lexicon) -> Descriptions:
    """Return the descriptions in a sentence: "-ing" words right after a person noun.

    A description runs to a comma or conjunction, an action verb, or a preposition
    before a known room or piece of furniture ("... pointing to the left | in the kitchen").
    """
    participles: set[int] = set()
    words: set[int] = set()
    for word in sentence.words:
        if not _describes_person(sentence, word, lexicon):
            continue
        participles.add(word.id)
        for after in sentence.words[word.id :]:
            if after.upos in _ENDS or _is_action(after) or _place_follows(sentence, after, lexicon):
                break
            words.add(after.id)
    return Descriptions(frozenset(participles), frozenset(words))


def without_descriptions(
    sentence: Sentence, children: tuple[Word, ...], described: Descriptions
) -> tuple[Word, ...]:
    """Return a verb's dependents less the words describing a person.

    What a describing participle governs past the description ("raising their arm *in
    the kitchen*") says where the person is, so it goes to the verb.
    """
    kept = [w for w in children if w.id not in described.words]
    for word in children:
        if word.id in described.participles and word.upos in ("VERB", "AUX"):
            kept.extend(c for c in sentence.children(word.id) if c.id not in described)
    return tuple(sorted(kept, key=lambda w: w.id))


def _describes_person(sentence: Sentence, word: Word, lexicon: Lexicon) -> bool:
    text = word.text.lower()
    if word.id == 1 or not text.endswith("ing") or len(text) < 5:
        return False  # action words too: "the person carrying a cup"
    if word.id < len(sentence.words):
        following = sentence.word(word.id + 1).text
        if lexicon.sense(f"{text} {following}") is not None:
            return False  # "living" of "living room"
    before = sentence.word(word.id - 1)
    sense = lexicon.sense(before.text)
    return (sense is not None and sense.top == "human") or _person_doing(sentence, word, lexicon)


def _person_doing(sentence: Sentence, word: Word, lexicon: Lexicon) -> bool:
    """Return True for "Mary is sitting on the sofa": what a person is doing, said of
    them (where they are, at most), not a task ("..., bring her a coke")."""
    if _is_action(word):
        return False  # "Mary is bringing ...": no description the rules may skip
    children = sentence.children(word.id)
    if not any(c.deprel == "aux" and c.lemma.lower() == "be" for c in children):
        return False
    subjects = [c for c in children if c.deprel.startswith("nsubj")]
    if not subjects:
        return False
    subject = subjects[0]
    if subject.text.lower() in _PEOPLE_PRONOUNS:
        return True
    sense = lexicon.sense(subject.text)
    return sense is not None and sense.top == "human"


def _is_action(word: Word) -> bool:
    return verb_action(word.lemma.lower()) is not None or verb_action(word.text.lower()) is not None


def _place_follows(sentence: Sentence, word: Word, lexicon: Lexicon) -> bool:
    """Return True if ``word`` is a preposition before a known room or furniture phrase."""
    if word.upos != "ADP":
        return False
    start = word.id + 1
    while start <= len(sentence.words) and sentence.word(start).upos == "DET":
        start += 1
    for length in range(min(3, len(sentence.words) - start + 1), 0, -1):
        phrase = " ".join(sentence.word(i).text for i in range(start, start + length))
        sense = lexicon.sense(phrase)
        if sense is not None and sense.top in _PLACE_TOPS:
            return True
    return False


def untagged_imperative(sentence: Sentence, word: Word, lexicon: Lexicon) -> bool:
    """Return True for an unknown first word heading the sentence: a verb tagged a name.

    "Salute Axel in the study and ..." comes back as PROPN root; a command's first word
    is its verb unless it is a known word, a polite wrapper or a vocative ("Lisa, ...").
    """
    if word.id != 1 or word.upos not in ("PROPN", "NOUN", "ADJ"):
        return False
    if word.deprel != "root":
        # "Follow Alex" read as one name: the verb hung on the known name after it
        head = sentence.word(word.head) if word.head else None
        return (
            head is not None and head.deprel == "root" and head.id == 2
            and word.deprel in ("compound", "amod", "flat", "nmod")
            and lexicon.sense(head.text) is not None and _unknown_word(word, lexicon)
        )
    if len(sentence.words) < 2 or sentence.word(2).text in (",", ":", "!"):
        return False
    if not _unknown_word(word, lexicon):
        return False
    # a verb has an object or clauses after it, and a command names something we know
    # ("... in the study"); a run of unknown words is gibberish, not a task
    has_argument = any(c.deprel.split(":")[0] in ("flat", "obj", "conj", "appos", "nmod")
                       for c in sentence.children(word.id))
    return has_argument and any(
        lexicon.sense(w.text) is not None or _is_action(w) for w in sentence.words[1:]
    )


def _unknown_word(word: Word, lexicon: Lexicon) -> bool:
    """Return True for a word that is no action, wrapper, name, number or known thing."""
    text = word.text.lower()
    if _is_action(word) or text in WRAPPERS or word.lemma.lower() in WRAPPERS:
        return False
    return text.isalpha() and not is_misread_word(word, lexicon)


def helps_another(sentence: Sentence, verb: Word) -> bool:
    """Return True for "help" with someone other than the speaker as its object.

    "help me find the keys" wraps a find; "help Michael get to bed" is helping a person.
    """
    if verb.lemma.lower() != "help":
        return False
    objects = [c for c in sentence.children(verb.id) if c.deprel.split(":")[0] == "obj"]
    return any(c.text.lower() not in _HELPED_SPEAKER for c in objects)
