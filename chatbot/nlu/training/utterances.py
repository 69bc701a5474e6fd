"""Whole utterances: commands with polite forms, vocatives and chains; statements the
dialogue needs; questions; short answers.  Each returns (words in order, root word).
"""

from __future__ import annotations

import random
from collections.abc import Callable

from chatbot.nlu.training import clauses, phrases, vocab
from chatbot.nlu.training.phrases import chance
from chatbot.nlu.training.words import (
    Node,
    Phrase,
    adj,
    adp,
    adv,
    aux,
    cconj,
    det,
    intj,
    negation,
    noun,
    pron,
    propn,
    punct,
    to_part,
    wh_adv,
    wh_pron,
)

Rng = random.Random
ROBOT_NAMES = ("robot", "robot", "robot", "Tiago", "Pepper", "HSR", "buddy", "Toyota")


def chain(rng: Rng, finite: bool) -> Phrase:
    """Return one clause or 2-3 clauses joined: "grasp a cup, go to X and give it to her"."""
    first = clauses.any_clause(rng, finite)
    count = rng.choices((1, 2, 3), (0.55, 0.3, 0.15))[0]
    words = list(first.words)
    for index in range(1, count):
        nxt = clauses.any_clause(rng, finite)
        nxt.attach(first.head, "conj")
        last = index == count - 1
        joint = rng.choice(("and", ", and", ", then", "and then", ",", ", and then")
                           if last else (",", ",", "and", ", then"))
        for piece in joint.replace(",", " , ").split():
            if piece == ",":
                words.append(punct(",").attach(nxt.head, "punct"))
            elif piece == "and":
                words.append(cconj("and").attach(nxt.head, "cc"))
            else:
                words.append(adv("then").attach(nxt.head, "advmod"))
        words += nxt.words
    return Phrase(words, first.head)


def command(rng: Rng) -> tuple[list[Node], Node, str]:
    """Return a command's words, its root and the end mark it takes ("." / "?" / "")."""
    roll = rng.random()
    end = rng.choice((".", "", "", "!")) if chance(rng, 0.9) else "."
    if roll < 0.18:
        # "could you please bring me a coke?"
        body = chain(rng, finite=False)
        modal = aux(rng.choice(("could", "can", "would", "will")))
        you = pron("you")
        front = [modal.attach(body.head, "aux"), you.attach(body.head, "nsubj")]
        if chance(rng, 0.5):
            front.append(intj("please").attach(body.head, "discourse"))
        words = address(rng, [*front, *body.words], body.head)
        return words, body.head, rng.choice(("?", "?", ""))
    if roll < 0.28:
        # "I want you to bring me a coke", "I would like you to ..."
        body = chain(rng, finite=False)
        head, front = _wish(rng)
        you = pron("you_acc").attach(head, "obj")
        body.attach(head, "xcomp")
        return [*front, you, to_part().attach(body.head, "mark"), *body.words], head, end
    body = chain(rng, finite=True)
    words = list(body.words)
    if roll < 0.36:
        # "don't put it on the table", "do not go to the kitchen"
        do = aux("do_imp")
        if chance(rng, 0.6):
            do.joined = True
            neg = negation("n't")
        else:
            neg = negation()
        words = [do.attach(body.head, "aux"), neg.attach(body.head, "advmod"), *words]
    elif roll < 0.62:
        words = [intj("please").attach(body.head, "discourse"), *words]
    elif roll < 0.68:
        words += _trailing_please(body)
    elif roll < 0.72:
        opener = adv(rng.choice(("now", "first", "then", "also", "just")))
        words = [opener.attach(body.head, "advmod"), *words]
    return address(rng, words, body.head), body.head, end


def _trailing_please(body: Phrase) -> list[Node]:
    please = intj("please").attach(body.head, "discourse")
    return [punct(",").attach(please, "punct"), please]


def _wish(rng: Rng) -> tuple[Node, list[Node]]:
    """Return the head and words of "I want" / "I need" / "I would like" / "I'd like"."""
    subject = pron("I")
    kind = rng.choice(("want", "need", "would like", "'d like"))
    if kind in ("want", "need"):
        head = vocab.WANT[kind].present(1)
        return head, [subject.attach(head, "nsubj"), head]
    head = vocab.WANT["like"].infinitive()
    modal = aux("would" if kind == "would like" else "'d")
    subject.joined = kind.startswith("'")
    return head, [subject.attach(head, "nsubj"), modal.attach(head, "aux"), head]


def wish_for_thing(rng: Rng) -> tuple[list[Node], Node, str]:
    """Return "I need a coke", "I'd like an apple", "can I have some water?"."""
    if chance(rng, 0.25):
        head = vocab.STATE_VERBS["have"].infinitive()
        modal = aux(rng.choice(("can", "could")))
        obj = phrases.described_thing(rng)
        obj.attach(head, "obj")
        words = [modal.attach(head, "aux"), pron("I").attach(head, "nsubj"), head, *obj.words]
        return words, head, rng.choice(("?", ""))
    head, words = _wish(rng)
    obj = phrases.described_thing(rng)
    obj.attach(head, "obj")
    return [*words, *obj.words], head, rng.choice((".", ""))


def address(rng: Rng, words: list[Node], root: Node) -> list[Node]:
    """Add "Robot," / "hey robot," in front or ", robot" at the end, when the dice say so."""
    roll = rng.random()
    if roll > 0.3:
        return words
    name = rng.choice(ROBOT_NAMES)
    vocative = propn(name) if name[0].isupper() else noun(name)
    vocative.attach(root, "vocative")
    if roll < 0.1:
        return [*words, punct(",").attach(vocative, "punct"), vocative]
    front: list[Node] = []
    if roll < 0.2:
        front.append(intj(rng.choice(("hey", "hi", "hello", "ok", "okay"))).attach(
            root, "discourse"))
    front.append(vocative)
    if chance(rng, 0.9):
        front.append(punct(",").attach(vocative, "punct"))
    return [*front, *words]


def location_statement(rng: Rng) -> tuple[list[Node], Node, str]:
    """Return "the coke is in the kitchen", "it's on the table", "Mary isn't in the study"."""
    roll = rng.random()
    if roll < 0.35:
        subject = phrases.thing(rng, allow_plural=True)
    elif roll < 0.6:
        subject = phrases.person_name(rng)
    else:
        key = rng.choice(("it_nom", "it_nom", "they", "I", "she", "he", "we"))
        word = pron(key)
        subject = Phrase([word], word, "Plur" if key in ("they", "we") else "Sing")
    where = phrases.place(rng)
    preposition = adp(rng.choice(("in", "in", "on", "at", "under", "near", "behind", "inside")))
    plural = subject.number == "Plur"
    form = {"I": "am", "we": "are2"}.get(subject.head.form, "are" if plural else "is")
    copula = aux(form)
    subject.attach(where.head, "nsubj")
    copula.attach(where.head, "cop")
    preposition.attach(where.head, "case")
    if form in ("is", "am") and subject.head.upos == "PRON" and chance(rng, 0.5):
        subject.words[-1].joined = True
        copula = aux("'s" if form == "is" else "'m")
        copula.attach(where.head, "cop")
    words = [*subject.words, copula]
    if chance(rng, 0.12):
        words.append(negation().attach(where.head, "advmod"))
    elif chance(rng, 0.1):
        words.append(adv(rng.choice(("now", "still", "probably", "usually"))).attach(
            where.head, "advmod"))
    return [*words, preposition, *where.words], where.head, rng.choice((".", ""))


def there_is(rng: Rng) -> tuple[list[Node], Node, str]:
    """Return "there is a cup on the table": be is the root verb, there its expl."""
    obj = phrases.thing(rng)
    plural = obj.number == "Plur"
    be = Node("are" if plural else "is", "be", "VERB", "VBP" if plural else "VBZ",
              aux("are" if plural else "is").feats)
    there = Node("there", "there", "PRON", "EX").attach(be, "expl")
    obj.attach(be, "nsubj")
    words = [there, be, *obj.words]
    words += clauses.oblique(rng, be, rng.choice(("in", "on", "at", "under")), phrases.place(rng))
    return words, be, rng.choice((".", ""))


def fact_statement(rng: Rng) -> tuple[list[Node], Node, str]:
    """Return "Mary likes coke", "my name is Jamie", "the cup is red", "I am Mary"."""
    roll = rng.random()
    if roll < 0.4:
        speaker = pron("I")
        subject = phrases.person_name(rng) if chance(rng, 0.6) else Phrase([speaker], speaker)
        v = rng.choice(sorted(vocab.STATE_VERBS))
        head = vocab.STATE_VERBS[v].present(3 if subject.head.upos == "PROPN" else 1)
        subject.attach(head, "nsubj")
        obj = phrases.thing(rng)
        obj.attach(head, "obj")
        return [*subject.words, head, *obj.words], head, rng.choice((".", ""))
    if roll < 0.65:
        name = propn(rng.choice(vocab.PEOPLE))
        if chance(rng, 0.5):
            owner = pron(rng.choice(("my", "her_gen", "his", "your")))
            subject_head = noun("name")
            owner.attach(subject_head, "nmod:poss")
            words = [owner, subject_head]
        else:
            subject_head = pron("I") if chance(rng, 0.5) else Node(
                "this", "this", "PRON", "DT", "Number=Sing|PronType=Dem")
            words = [subject_head]
        subject_head.attach(name, "nsubj")
        copula = aux("am" if subject_head.form == "I" else "is").attach(name, "cop")
        return [*words, copula, name], name, rng.choice((".", ""))
    subject = phrases.thing(rng, allow_plural=False, allow_adjectives=False)
    quality = adj(rng.choice((*vocab.COLOURS, *vocab.SIZES)))
    subject.attach(quality, "nsubj")
    copula = aux("is").attach(quality, "cop")
    return [*subject.words, copula, quality], quality, rng.choice((".", ""))


def question(rng: Rng) -> tuple[list[Node], Node, str]:
    """Return "where is the coke?", "what are you doing?", "why?", "is Mary in the study?"."""
    roll = rng.random()
    if roll < 0.3:
        where = wh_adv("where")
        subject = phrases.thing(rng) if chance(rng, 0.6) else phrases.person_name(rng)
        subject.attach(where, "nsubj")
        copula = aux("are" if subject.number == "Plur" else "is").attach(where, "cop")
        if copula.form == "is" and chance(rng, 0.3):
            where.joined = True
            copula = aux("'s").attach(where, "cop")
        return [where, copula, *subject.words], where, "?"
    if roll < 0.45:
        verb = vocab.ACTIVITY[rng.choice(sorted(vocab.ACTIVITY))].gerund_form()
        what = wh_pron("what").attach(verb, "obj")
        return [what, aux("are2").attach(verb, "aux"), pron("you").attach(verb, "nsubj"),
                verb], verb, "?"
    if roll < 0.55:
        word = wh_adv(rng.choice(("why", "how", "where", "when")))
        return [word], word, rng.choice(("?", "?", ""))
    if roll < 0.7:
        who = wh_pron(rng.choice(("what", "who")))
        place = phrases.place(rng)
        who.attach(place.head, "nsubj")
        words = [who, aux("is").attach(place.head, "cop"),
                 adp(rng.choice(("on", "in", "at"))).attach(place.head, "case"), *place.words]
        return words, place.head, "?"
    if roll < 0.85:
        verb = vocab.FIND[rng.choice(("see", "find", "locate", "spot"))].infinitive()
        helper = aux(rng.choice(("do", "did", "can", "could")))
        obj = phrases.thing(rng) if chance(rng, 0.6) else phrases.person_name(rng)
        obj.attach(verb, "obj")
        return [helper.attach(verb, "aux"), pron("you").attach(verb, "nsubj"), verb,
                *obj.words], verb, "?"
    subject = phrases.thing(rng) if chance(rng, 0.5) else phrases.person_name(rng)
    place = phrases.place(rng)
    copula = aux("are" if subject.number == "Plur" else "is").attach(place.head, "cop")
    subject.attach(place.head, "nsubj")
    preposition = adp(rng.choice(("in", "on", "at"))).attach(place.head, "case")
    return [copula, *subject.words, preposition, *place.words], place.head, "?"


def answer(rng: Rng) -> tuple[list[Node], Node, str]:
    """Return a short answer: "the kitchen table", "the one in the kitchen", "no, the other cup"."""
    roll = rng.random()
    if roll < 0.12:
        word = intj(rng.choice(("yes", "no", "yeah", "ok", "okay", "sure", "nope", "yep")))
        if chance(rng, 0.3):
            please = intj(rng.choice(("please", "thanks")))
            please.attach(word, "discourse")
            return [word, punct(",").attach(please, "punct"), please], word, ""
        return [word], word, rng.choice((".", "", "!"))
    if roll < 0.2:
        thank = vocab.verb("thank").present(1)
        you = pron("you_acc").attach(thank, "obj")
        return [thank, you], thank, rng.choice((".", "", "!"))
    builders: tuple[Callable[[Rng], Phrase], ...] = (
        phrases.place, phrases.one_phrase, phrases.described_thing, phrases.person_name,
        phrases.one_phrase,
    )
    fragment = rng.choice(builders)(rng)
    words = list(fragment.words)
    if chance(rng, 0.2) and fragment.head.upos in ("NOUN", "PROPN"):
        preposition = adp(rng.choice(("in", "on", "to", "at", "from")))
        words = [preposition.attach(fragment.head, "case"), *words]
    if chance(rng, 0.3):
        word = intj(rng.choice(("yes", "no", "yeah", "no")))
        word.attach(fragment.head, "discourse")
        words = [word, punct(",").attach(word, "punct"), *words]
    return words, fragment.head, rng.choice((".", "", ""))


def other_cup(rng: Rng) -> tuple[list[Node], Node, str]:
    """Return "no, the other cup" / "the other one, please": a correction."""
    head = noun(rng.choice(("cup", "one", "apple", "table", "room", "bottle", "person")))
    words = [det("the").attach(head, "det"), adj("other").attach(head, "amod"), head]
    if chance(rng, 0.6):
        no = intj("no").attach(head, "discourse")
        words = [no, punct(",").attach(no, "punct"), *words]
    return words, head, rng.choice((".", ""))


UTTERANCES: tuple[tuple[Callable[[Rng], tuple[list[Node], Node, str]], float], ...] = (
    (command, 7.0), (wish_for_thing, 0.5), (location_statement, 0.9), (there_is, 0.3),
    (fact_statement, 0.4), (question, 0.6), (answer, 0.9), (other_cup, 0.1),
)


def utterance(rng: Rng) -> tuple[list[Node], Node, str]:
    """Return a random utterance's words, root word and end mark."""
    builders, weights = zip(*UTTERANCES, strict=True)
    build: Callable[[Rng], tuple[list[Node], Node, str]] = rng.choices(builders, weights)[0]
    return build(rng)
