"""Imperative clauses with gold UD trees: one builder per kind of robot behaviour.

A builder returns a Phrase headed by its verb; ``finite`` picks the imperative form
(``Mood=Imp``) or the infinitive one used after "want you to" / "could you".
"""

from __future__ import annotations

import random
from collections.abc import Callable

from chatbot.nlu.training import phrases, vocab
from chatbot.nlu.training.phrases import chance
from chatbot.nlu.training.words import (
    Node,
    Phrase,
    Verb,
    adj,
    adp,
    adv,
    aux,
    det,
    noun,
    particle,
    pron,
    to_part,
    wh_adv,
    wh_pron,
)

Rng = random.Random
ClauseBuilder = Callable[[Rng, bool], Phrase]


def verb_node(v: Verb, finite: bool) -> Node:
    return v.imperative() if finite else v.infinitive()


def pick(rng: Rng, table: dict[str, Verb]) -> Verb:
    return table[rng.choice(sorted(table))]


def oblique(rng: Rng, head: Node, preposition: str, target: Phrase) -> list[Node]:
    """Attach "PREP target" to ``head`` as obl and return its words."""
    case = adp(preposition)
    target.attach(head, "obl")
    case.attach(target.head, "case")
    return [case, *target.words]


def place_or_person(rng: Rng) -> Phrase:
    return phrases.person(rng) if chance(rng, 0.25) else phrases.place(rng)


def some_thing(rng: Rng, pronoun_p: float = 0.12) -> Phrase:
    if chance(rng, pronoun_p):
        return phrases.thing_pronoun(rng)
    return phrases.described_thing(rng)


def ditransitive(rng: Rng, finite: bool) -> Phrase:
    """"give Mary two apples", "bring me a coke from the kitchen": recipient is iobj."""
    v = verb_node(pick(rng, vocab.DITRANSITIVE), finite)
    recipient = phrases.person(rng)
    recipient.attach(v, "iobj")
    obj = phrases.described_thing(rng)
    obj.attach(v, "obj")
    words = [v, *recipient.words, *obj.words]
    if chance(rng, 0.25):
        words += oblique(rng, v, "from", phrases.place(rng))
    return Phrase(words, v)


def dative(rng: Rng, finite: bool) -> Phrase:
    """"give the cup to Mary", "bring it to me": recipient is obl with case "to"."""
    v = verb_node(pick(rng, vocab.TRANSPORT), finite)
    obj = some_thing(rng, 0.3)
    obj.attach(v, "obj")
    words = [v, *obj.words]
    if chance(rng, 0.2):
        words += oblique(rng, v, "from", phrases.place(rng))
    words += oblique(rng, v, "to", phrases.person(rng))
    if chance(rng, 0.15):
        words += oblique(rng, v, rng.choice(("in", "at")), phrases.place(rng, "room"))
    return Phrase(words, v)


def transport(rng: Rng, finite: bool) -> Phrase:
    """"take the cup to the kitchen", "bring the apple from the table to the sofa"."""
    v = verb_node(pick(rng, vocab.TRANSPORT), finite)
    obj = some_thing(rng, 0.25)
    obj.attach(v, "obj")
    words = [v, *obj.words]
    if chance(rng, 0.35):
        words += oblique(rng, v, "from", phrases.place(rng))
    target = rng.choice(("to", "to", "to", "into", "onto", "here", "there", "back"))
    if target in ("here", "there", "back"):
        words.append(adv(target).attach(v, "advmod"))
    else:
        words += oblique(rng, v, target, phrases.place(rng))
    return Phrase(words, v)


def grasp(rng: Rng, finite: bool) -> Phrase:
    """"grasp a cup", "pick up the apple from the table", "pick it up"."""
    if chance(rng, 0.4):
        base, part = rng.choice(vocab.PARTICLE_VERBS)
        v = verb_node(_verb_for(base), finite)
        prt = particle(part).attach(v, "compound:prt")
        obj = some_thing(rng, 0.2)
        obj.attach(v, "obj")
        # a pronoun object goes before the particle: "pick it up"
        if obj.head.upos == "PRON" or chance(rng, 0.2):
            words = [v, *obj.words, prt]
        else:
            words = [v, prt, *obj.words]
    else:
        v = verb_node(pick(rng, vocab.GRASP), finite)
        obj = some_thing(rng, 0.15)
        obj.attach(v, "obj")
        words = [v, *obj.words]
    if chance(rng, 0.3):
        words += oblique(rng, v, rng.choice(("from", "from", "off")), phrases.place(rng))
    return Phrase(words, v)


def _verb_for(base: str) -> Verb:
    for table in (vocab.GRASP, vocab.PLACE, vocab.TRANSPORT, vocab.ACT_ON, vocab.DITRANSITIVE):
        if base in table:
            return table[base]
    return {"pick": vocab.verb("pick")}.get(base) or vocab.verb(base)


def put(rng: Rng, finite: bool) -> Phrase:
    """"put the cup on the table", "leave it there", "place it next to the sink"."""
    v = verb_node(pick(rng, vocab.PLACE), finite)
    obj = some_thing(rng, 0.3)
    obj.attach(v, "obj")
    words = [v, *obj.words]
    roll = rng.random()
    if roll < 0.12:
        words.append(adv(rng.choice(("here", "there"))).attach(v, "advmod"))
    elif roll < 0.2:
        words.append(particle("down").attach(v, "compound:prt"))
    elif roll < 0.28:
        # "next to the sink": next is advmod of the verb, the sink obl (EWT)
        words.append(adv("next").attach(v, "advmod"))
        words += oblique(rng, v, "to", phrases.place(rng, "furniture"))
    elif roll < 0.33:
        # "in front of the door": front is obl with case "in", the door its nmod
        front = noun("front")
        words += oblique(rng, v, "in", Phrase([front], front))
        target = phrases.place(rng, "furniture")
        target.attach(front, "nmod")
        words += [adp("of").attach(target.head, "case"), *target.words]
    else:
        preposition = rng.choice(vocab.SPATIAL_PREPS)
        words += oblique(rng, v, preposition, phrases.place(rng))
    return Phrase(words, v)


def go(rng: Rng, finite: bool) -> Phrase:
    """"go to the kitchen", "come here", "go back to the living room", "go to Mary"."""
    v = verb_node(pick(rng, vocab.MOTION), finite)
    words = [v]
    if chance(rng, 0.15):
        words.append(adv("back").attach(v, "advmod"))
    roll = rng.random()
    if roll < 0.15:
        words.append(adv(rng.choice(("here", "there", "home", "away"))).attach(v, "advmod"))
    elif roll < 0.25:
        words += oblique(rng, v, rng.choice(("into", "inside", "towards")), phrases.place(rng))
    else:
        words += oblique(rng, v, "to", place_or_person(rng))
    if chance(rng, 0.1):
        # a purpose clause: "go to the kitchen to get a coke"
        purpose = grasp(rng, finite=False)
        purpose.attach(v, "advcl")
        words += [to_part().attach(purpose.head, "mark"), *purpose.words]
    return Phrase(words, v)


def enter(rng: Rng, finite: bool) -> Phrase:
    """"enter the kitchen", "leave the bedroom", "clean the living room"."""
    v = verb_node(pick(rng, vocab.ENTER), finite)
    room = phrases.place(rng, "room")
    room.attach(v, "obj")
    return Phrase([v, *room.words], v)


def find(rng: Rng, finite: bool) -> Phrase:
    """"find Mary", "locate the cup in the kitchen": where to look is an obl."""
    v = verb_node(pick(rng, vocab.FIND), finite)
    target = phrases.person(rng, allow_pronoun=False) if chance(rng, 0.4) else phrases.thing(rng)
    target.attach(v, "obj")
    words = [v, *target.words]
    if chance(rng, 0.45):
        words += oblique(rng, v, rng.choice(("in", "in", "on", "at", "near")), phrases.place(rng))
    return Phrase(words, v)


def search(rng: Rng, finite: bool) -> Phrase:
    """"look for the cup in the kitchen", "search the kitchen for a cup"."""
    v = verb_node(pick(rng, vocab.SEARCH), finite)
    target = phrases.person(rng, allow_pronoun=False) if chance(rng, 0.4) else phrases.thing(rng)
    if v.lemma == "search" and chance(rng, 0.3):
        room = phrases.place(rng, "room")
        room.attach(v, "obj")
        return Phrase([v, *room.words, *oblique(rng, v, "for", target)], v)
    words = [v, *oblique(rng, v, "for", target)]
    if chance(rng, 0.45):
        words += oblique(rng, v, rng.choice(("in", "on", "at")), phrases.place(rng))
    return Phrase(words, v)


def act_on(rng: Rng, finite: bool) -> Phrase:
    """"open the fridge", "clean the dining table", "wipe it"."""
    v = verb_node(pick(rng, vocab.ACT_ON), finite)
    obj = phrases.place(rng, "furniture") if chance(rng, 0.6) else some_thing(rng)
    obj.attach(v, "obj")
    return Phrase([v, *obj.words], v)


def people(rng: Rng, finite: bool) -> Phrase:
    """"follow Mary", "guide the man to the exit", "follow me to the kitchen"."""
    v = verb_node(pick(rng, vocab.PEOPLE_VERBS), finite)
    if v.lemma in ("tell", "ask", "remind") and chance(rng, 0.6):
        return _tell_to(rng, v)
    who = phrases.person(rng)
    who.attach(v, "obj")
    words = [v, *who.words]
    if chance(rng, 0.4):
        words += oblique(rng, v, rng.choice(("to", "to", "in", "at", "from")), phrases.place(rng))
    return Phrase(words, v)


def _tell_to(rng: Rng, v: Node) -> Phrase:
    """"tell Mary to come here", "ask him to wait": the addressee is iobj (EWT)."""
    who = phrases.person(rng)
    who.attach(v, "iobj")
    inner = rng.choice((go, wait, grasp, find))(rng, False)
    inner.attach(v, "xcomp")
    return Phrase([v, *who.words, to_part().attach(inner.head, "mark"), *inner.words], v)


def tell_me(rng: Rng, finite: bool) -> Phrase:
    """"tell me the name of the person in the kitchen", "say hello to Mary"."""
    v = verb_node(vocab.SAY["tell"] if chance(rng, 0.7) else vocab.SAY["say"], finite)
    if v.lemma == "say":
        hello = Node(rng.choice(("hello", "hi", "goodbye")), "hello", "INTJ", "UH")
        hello.lemma = hello.form
        hello.attach(v, "obj")
        return Phrase([v, hello, *oblique(rng, v, "to", phrases.person(rng))], v)
    listener = phrases.person(rng)
    listener.attach(v, "iobj")
    if chance(rng, 0.45):
        question = embedded_question(rng)
        question.attach(v, "ccomp")
        return Phrase([v, *listener.words, *question.words], v)
    topic = noun(rng.choice(("name", "time", "color", "colour", "size", "number")))
    topic.attach(v, "obj")
    words = [v, *listener.words, det("the").attach(topic, "det"), topic]
    if chance(rng, 0.7):
        of_what = phrases.person(rng, allow_pronoun=False) if topic.form == "name" \
            else phrases.thing(rng)
        of_what.attach(topic, "nmod")
        words += [adp("of").attach(of_what.head, "case"), *of_what.words]
    return Phrase(words, v)


def embedded_question(rng: Rng) -> Phrase:
    """Return "how many apples are in the kitchen", "what is on the table", "where X is"."""
    roll = rng.random()
    if roll < 0.35:
        where = wh_adv("where")
        subject = phrases.thing(rng) if chance(rng, 0.6) else phrases.person_name(rng)
        subject.attach(where, "nsubj")
        copula = aux("are" if subject.number == "Plur" else "is").attach(where, "cop")
        return Phrase([where, *subject.words, copula], where)
    place = phrases.place(rng)
    case = adp(rng.choice(("in", "on", "at"))).attach(place.head, "case")
    if roll < 0.7:
        name, plural = rng.choice([t for t in vocab.THINGS if t[1]] + list(vocab.PERSON_NOUNS[:6]))
        counted = noun(plural or name, plural=True, lemma=name)
        many = adj("many").attach(counted, "amod")
        how = wh_adv("how").attach(many, "advmod")
        counted.attach(place.head, "nsubj")
        copula = aux("are").attach(place.head, "cop")
        return Phrase([how, many, counted, copula, case, *place.words], place.head)
    what = wh_pron("what").attach(place.head, "nsubj")
    copula = aux("is").attach(place.head, "cop")
    return Phrase([what, copula, case, *place.words], place.head)


def wait(rng: Rng, finite: bool) -> Phrase:
    """"wait here", "stop", "wait for me in the kitchen", "come with me"."""
    v = verb_node(pick(rng, vocab.INTRANSITIVE), finite)
    words = [v]
    roll = rng.random()
    if roll < 0.25:
        words.append(adv(rng.choice(("here", "there", "now", "outside"))).attach(v, "advmod"))
    elif roll < 0.45:
        words += oblique(rng, v, rng.choice(("for", "with")), phrases.person(rng))
    elif roll < 0.6:
        words += oblique(rng, v, rng.choice(("in", "at", "by", "near")), phrases.place(rng))
    return Phrase(words, v)


def introduce(rng: Rng, finite: bool) -> Phrase:
    """"introduce yourself to Mary", "answer a question", "count the cups"."""
    roll = rng.random()
    if roll < 0.35:
        v = verb_node(vocab.PEOPLE_VERBS["introduce"], finite)
        self_word = pron("yourself").attach(v, "obj")
        return Phrase([v, self_word, *oblique(rng, v, "to", phrases.person(rng))], v)
    if roll < 0.6:
        v = verb_node(vocab.verb("answer"), finite)
        question = noun(rng.choice(("question", "questions")), plural=False)
        if question.form.endswith("s"):
            question = noun("questions", plural=True, lemma="question")
        question.attach(v, "obj")
        first = det("a") if question.feats == "Number=Sing" else det("some")
        return Phrase([v, first.attach(question, "det"), question], v)
    v = verb_node(vocab.FIND["count"], finite)
    things = phrases.thing(rng)
    things.attach(v, "obj")
    words = [v, *things.words]
    if chance(rng, 0.6):
        words += oblique(rng, v, rng.choice(("in", "on")), phrases.place(rng))
    return Phrase(words, v)


# builders with weights: what robots are told most often comes most often
CLAUSES: tuple[tuple[ClauseBuilder, float], ...] = (
    (ditransitive, 3.0), (dative, 2.0), (transport, 2.0), (grasp, 2.5), (put, 2.0),
    (go, 2.5), (enter, 0.6), (find, 2.0), (search, 1.0), (act_on, 0.8), (people, 1.2),
    (tell_me, 0.6), (wait, 0.6), (introduce, 0.4),
)


def any_clause(rng: Rng, finite: bool) -> Phrase:
    builders, weights = zip(*CLAUSES, strict=True)
    build: Callable[[Rng, bool], Phrase] = rng.choices(builders, weights)[0]
    return build(rng, finite)
