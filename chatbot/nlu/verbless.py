"""Sentences with no action verb that still ask for something.

"I need a coke" and "can I have the remote" ask for a thing (bring); "where is Mary?"
asks to find someone. The clause rules find no action verb in them, so these readings
are tried only when a sentence gave no clause at all.
"""

from __future__ import annotations

from dataclasses import replace

from chatbot.nlu.clauses import REQUEST_VERBS, Clause, clause_at, lemma_of
from chatbot.nlu.mentions import Mention, MentionKind, mention_at
from chatbot.nlu.parse import Sentence, Word
from chatbot.nlu.places import Argument
from chatbot.nlu.repairs import NEGATIONS
from chatbot.nlu.statement_words import RELATIONS
from chatbot.nlu.wordtests import Determiner
from kb.frames import Action
from kb.lexicon import Lexicon
from kb.lexicon_words import NEED_WORDS

# Prepositions of where a thing is put ("on the table", "next to the sofa").
_PUT_CASES = frozenset(
    {"on", "onto", "in", "into", "inside", "at", "by", "near", "next", "beside", "under", "upon"}
)


def verbless_clause(sentence: Sentence, index: int, lexicon: Lexicon) -> Clause | None:
    """Return the request or where-question a verbless sentence makes, if any."""
    return (
        _request(sentence, index, lexicon)
        or _where_question(sentence, index, lexicon)
        or _need(sentence, index, lexicon)
    )


def _need(sentence: Sentence, index: int, lexicon: Lexicon) -> Clause | None:
    """Return "I'm thirsty" / "we are so hungry" as a request for a thing that meets it."""
    root = sentence.root()
    if root is None or root.text.lower() not in NEED_WORDS:
        return None
    subjects = [c for c in sentence.children(root.id) if c.deprel.startswith("nsubj")]
    speaker = any(c.text.lower() in ("i", "we") for c in subjects)
    # "Alex is thirsty": a need of someone else's is met the same way, for them
    needy = None if speaker else _person_wishing(sentence, root, subjects, lexicon, index, True)
    if not speaker and needy is None:
        return None
    if any(lemma_of(c) in NEGATIONS for c in sentence.children(root.id)):
        return None  # "I'm not hungry" asks for nothing
    kind = NEED_WORDS[root.text.lower()]
    sense = lexicon.sense(kind)
    if sense is None:
        return None  # a hierarchy with no such kind: nothing to offer
    wanted = Mention(
        MentionKind.TYPE, kind, index, root.id, sense.name, sense.top,
        determiner=Determiner.INDEFINITE,
    )
    return Clause(
        sentence=index,
        verb=root,
        lemma=root.text.lower(),
        action=Action.BRING,
        particle=None,
        negated=False,
        arguments=(
            *(() if needy is None else (Argument(needy, None, "iobj"),)),
            Argument(wanted, None, "obj"),
        ),
        speaker_subject=speaker,
        request=True,
        need=True,
    )


def more_wishes(
    sentence: Sentence, index: int, lexicon: Lexicon, first: Clause
) -> tuple[Clause, ...]:
    """Return the wishes joined to the first ("I'd like a coke, and James wants one
    too": James's too), each a request of its own."""
    joined = [w for w in sentence.children(first.verb.id)
              if w.deprel.split(":")[0] in ("conj", "parataxis") and w.upos == "VERB"
              and lemma_of(w) in REQUEST_VERBS and not _negated(sentence, w)]
    found = (_request(sentence, index, lexicon, verb) for verb in joined)
    return tuple(c for c in found if c is not None)


def _request(
    sentence: Sentence, index: int, lexicon: Lexicon, verb: Word | None = None
) -> Clause | None:
    """Return "I need a coke" / "can I have the remote" as a clause with no action yet,
    and "Mary wants a coke" / "he'd like an apple" as one for that person (``verb``:
    the verb of wishing, else the one heading the sentence)."""
    root = verb if verb is not None else _wish_verb(sentence)
    if root is None:
        return None
    subjects = [c for c in sentence.children(root.id) if c.deprel.startswith("nsubj")]
    speaker = any(c.text.lower() in ("i", "we") for c in subjects)
    wisher = None if speaker else _person_wishing(sentence, root, subjects, lexicon, index)
    if not speaker and wisher is None:
        return None
    clause = clause_at(sentence, index, root, {root.id}, lexicon)
    clause = replace(clause, arguments=tuple(
        # "I'd like an orange" with "orange" read as a colour, the complement of "like"
        replace(a, relation="obj") if a.relation == "xcomp" and a.case is None
        and a.mention.top == "object" else a
        for a in clause.arguments
    ))
    objects = [a for a in clause.arguments if a.case is None and a.relation == "obj"]
    if not objects or objects[0].mention.kind is MentionKind.SPEAKER:
        return None
    wished_for = () if wisher is None else (Argument(wisher, None, "iobj"),)
    arguments = _with_wanted_place(clause.arguments)
    return Clause(
        sentence=index,
        verb=root,
        lemma=clause.lemma,
        action=Action.PUT if _wanted_on_furniture(arguments) else Action.BRING,
        particle=None,
        negated=clause.negated,
        arguments=(*wished_for, *arguments),
        adverbs=clause.adverbs,
        speaker_subject=speaker,
        request=True,
    )


def _wish_verb(sentence: Sentence) -> Word | None:
    """Return the verb of wishing that heads the sentence, or one joined to its root
    ("I'm at my desk and I'd *like* an orange")."""
    root = sentence.root()
    if root is None:
        return None
    if lemma_of(root) in REQUEST_VERBS:
        return root
    return next(
        (w for w in sentence.children(root.id)
         if w.deprel.split(":")[0] == "conj" and w.upos == "VERB"
         and lemma_of(w) in REQUEST_VERBS),
        None,
    )


def _negated(sentence: Sentence, verb: Word) -> bool:
    return any(lemma_of(c) in NEGATIONS or any(lemma_of(g) in NEGATIONS
                                               for g in sentence.children(c.id))
               for c in sentence.children(verb.id) if c.deprel in ("advmod", "aux", "neg"))


# A person's wish said to the robot is a request for them: "Mary wants a coke", "James
# needs a cup", "she'd like an apple". "Mary likes apples" is a taste, not a wish: only
# with "would".
_WISHES_OF_OTHERS = frozenset({"want", "need"})
_PERSON_SUBJECTS = frozenset({"she", "he", "they"})


def _person_wishing(
    sentence: Sentence, root: Word, subjects: list[Word], lexicon: Lexicon, index: int,
    need: bool = False,
) -> Mention | None:
    """Return the person (or he / she) whose wish (or ``need``) the sentence says, if
    it says one."""
    lemma = lemma_of(root)
    would = any(
        c.deprel == "aux" and c.text.lower() in ("would", "'d", "d")
        for c in sentence.children(root.id)
    )
    wish = need or lemma in _WISHES_OF_OTHERS or (would and lemma != "have")
    if len(subjects) > 1:
        # "my cousin Peter wants a coke" with "cousin" a second subject: who Peter is
        subjects = [w for w in subjects if w.text.lower() not in RELATIONS]
    if len(subjects) != 1 or not wish:
        return None
    subject = subjects[0]
    if subject.text.lower() in _PERSON_SUBJECTS:
        return Mention(MentionKind.PRONOUN, subject.text, index, subject.id)
    mention = mention_at(sentence, subject, lexicon, index)
    if mention.top == "human" or mention.kind is MentionKind.UNKNOWN_NAME:
        return mention
    return None


def _with_wanted_place(arguments: tuple[Argument, ...]) -> tuple[Argument, ...]:
    """Return the arguments with the furniture a wished-for thing of no known instance
    is said on made a place of the wish: "I need *ten napkins on the dining table* (for
    the party)" with the place hung on the napkins says where they should be, as "I
    need ten napkins, on the dining table" does; "I need *the* cup on the table" names
    the cup that is there and stays."""
    out: list[Argument] = []
    for argument in arguments:
        mention = argument.mention
        unknown_instance = mention.determiner is not Determiner.DEFINITE and (
            mention.determiner is Determiner.INDEFINITE or mention.number is not None)
        placed = [p for p in argument.places if _is_put_place(p)]
        if argument.relation != "obj" or not unknown_instance or len(placed) != 1:
            out.append(argument)
            continue
        kept = tuple(p for p in argument.places if p is not placed[0])
        out += [replace(argument, places=kept), replace(placed[0], relation="obl")]
    return tuple(out)


def _is_put_place(argument: Argument) -> bool:
    return (
        not argument.relative and argument.mention.top == "furniture"
        and (argument.case or "").split(" ")[0] in _PUT_CASES
    )


def _wanted_on_furniture(arguments: tuple[Argument, ...]) -> bool:
    """Return True for "I need two bowls *on the kitchen table*", "I want the remote *on
    the sofa*": a place on furniture said of the wish, not of the thing, is where the
    thing should be (a put), not where it is."""
    return any(a.relation == "obl" and _is_put_place(a) for a in arguments)


def _where_question(sentence: Sentence, index: int, lexicon: Lexicon) -> Clause | None:
    """Return "where is Mary?" as a find clause."""
    where = next((w for w in sentence.words if w.text.lower() == "where"), None)
    subject = next((w for w in sentence.words if w.deprel.startswith("nsubj")), None)
    root = sentence.root()
    if subject is None and root is not None and root.upos in ("NOUN", "PROPN"):
        subject = root  # "where is Mary" with Mary as the root
    if where is None or subject is None or subject.text.lower() in ("i", "you", "we"):
        return None
    mention = mention_at(sentence, subject, lexicon, index)
    return Clause(
        sentence=index,
        verb=where,
        lemma="where",
        action=Action.FIND,
        particle=None,
        negated=False,
        arguments=(Argument(mention, None, "obj"),),
    )
