"""Noun phrases with gold UD structure: things, places, people, pronouns.

Each builder returns a Phrase whose words are linked among themselves; the caller
attaches the phrase head to the verb.  Attachments follow UD English EWT v2.15.
"""

from __future__ import annotations

import random

from chatbot.nlu.training import vocab
from chatbot.nlu.training.words import (
    Node,
    Phrase,
    adj,
    adp,
    adv,
    aux,
    det,
    noun,
    num,
    ordinal,
    pron,
    propn,
    wh_pron,
)

Rng = random.Random
GESTURE_LEMMAS = {"waving": "wave", "sitting": "sit", "standing": "stand", "lying": "lie",
                  "pointing": "point", "smiling": "smile"}


def chance(rng: Rng, p: float) -> bool:
    return rng.random() < p


def compound_noun(name: str, plural: bool = False) -> list[Node]:
    """Return the words of "living room" / "kitchen table": compounds on the last word."""
    parts = name.split()
    head_form = parts[-1]
    head = noun(head_form, plural, lemma=_singular_lemma(head_form) if plural else None)
    words = [noun(p) for p in parts[:-1]]
    for w in words:
        w.attach(head, "compound")
    return [*words, head]


def _singular_lemma(plural: str) -> str:
    for sing, plur in (*vocab.THINGS, *vocab.PERSON_NOUNS):
        if plur == plural:
            return sing
    return plural.removesuffix("es") if plural.endswith("xes") else plural.removesuffix("s")


def with_determiner(rng: Rng, words: list[Node], plural: bool, mass: bool) -> list[Node]:
    """Prefix a determiner, a number, a possessive, or nothing, linked to the head."""
    head = words[-1]
    roll = rng.random()
    if plural:
        if roll < 0.45:
            n = num(rng.choice([x for x in vocab.NUMBERS if x != "one"]))
            return [n.attach(head, "nummod"), *words]
        if roll < 0.6:
            return [det(rng.choice(("the", "these", "those", "some", "all", "any"))
                        ).attach(head, "det"), *words]
        if roll < 0.7:
            # "all the cups": all is det:predet in EWT
            return [det("all").attach(head, "det:predet"), det("the").attach(head, "det"),
                    *words]
        if roll < 0.8:
            return [pron(rng.choice(("my", "your", "his", "her_gen", "our"))
                         ).attach(head, "nmod:poss"), *words]
        if roll < 0.9:
            return words  # bare plural
        return [det("the").attach(head, "det"), *words]
    choices: tuple[str, ...]
    if mass:
        choices = ("the", "some", "any", "this", "that", "")
    else:
        choices = ("the", "the", "the", "a", "a", "this", "that", "any", "another",
                   "every", "my", "your", "her_gen", "his", "each")
    choice = rng.choice(choices)
    if not choice:
        return words
    if choice in ("my", "your", "her_gen", "his"):
        return [pron(choice).attach(head, "nmod:poss"), *words]
    if choice == "a" and words[0].form[0] in "aeiou":
        choice = "an"
    return [det(choice).attach(head, "det"), *words]


def modifiers(rng: Rng, head: Node, allow: bool = True) -> list[Node]:
    """Return prenominal adjectives (ordinal, superlative, size, colour) linked to head."""
    if not allow:
        return []
    mods: list[Node] = []
    if chance(rng, 0.08):
        mods.append(ordinal(rng.choice(vocab.ORDINALS)))
    elif chance(rng, 0.06):
        form, lemma = rng.choice(vocab.SUPERLATIVES)
        mods.append(adj(form, lemma))
    elif chance(rng, 0.06):
        mods.append(adj("other"))
    if chance(rng, 0.3):
        mods.append(adj(rng.choice(vocab.SIZES)))
    if chance(rng, 0.35):
        mods.append(adj(rng.choice(vocab.COLOURS)))
    for m in mods:
        m.attach(head, "amod")
    return mods


def thing(rng: Rng, allow_plural: bool = True, allow_adjectives: bool = True) -> Phrase:
    """Return a thing: "the big red cup", "two apples", "a can of pepsi", "some water"."""
    if chance(rng, 0.12):
        return container_of(rng)
    if chance(rng, 0.12):
        name, plural_name = rng.choice(vocab.COMPOUND_THINGS)
    else:
        name, plural_name = rng.choice(vocab.THINGS)
    plural = allow_plural and plural_name is not None and chance(rng, 0.25)
    mass = plural_name is None
    words = compound_noun(plural_name if plural and plural_name else name, plural)
    head = words[-1]
    words = [*modifiers(rng, head, allow_adjectives), *words]
    words = with_determiner(rng, words, plural, mass)
    return Phrase(words, head, "Plur" if plural or name.endswith("s") else "Sing")


def container_of(rng: Rng) -> Phrase:
    """Return "a can of pepsi": the container heads, the content is nmod with case "of"."""
    container = noun(rng.choice(vocab.CONTAINERS))
    words = [*modifiers(rng, container, chance(rng, 0.3)), container]
    words = with_determiner(rng, words, plural=False, mass=False)
    of = adp("of")
    content_words = compound_noun(rng.choice(vocab.CONTENTS))
    content_words[-1].attach(container, "nmod")
    of.attach(content_words[-1], "case")
    return Phrase([*words, of, *content_words], container)


def place(rng: Rng, kind: str | None = None) -> Phrase:
    """Return a room or a piece of furniture: "the living room", "the kitchen table"."""
    kind = kind or rng.choice(("room", "furniture"))
    name = rng.choice(vocab.ROOMS if kind == "room" else vocab.FURNITURE)
    words = compound_noun(name)
    head = words[-1]
    if kind == "furniture" and chance(rng, 0.15):
        words = [*modifiers(rng, head), *words]
    roll = rng.random()
    # "Mary's bedroom" reads well; "Mary's fridge" less so, so owners go with rooms
    if roll < 0.08 and kind == "room":
        owner = person_name(rng)
        return Phrase([*possessive(owner, head), *words], head)
    if roll < 0.14:
        return Phrase([pron(rng.choice(("my", "your", "her_gen", "his"))).attach(
            head, "nmod:poss"), *words], head)
    article = "the" if roll < 0.94 else rng.choice(("this", "that", "a"))
    return Phrase([det(article).attach(head, "det"), *words], head, extra={"kind": kind})


def possessive(owner: Phrase, possessed: Node) -> list[Node]:
    """Return "Mary 's" linked as EWT does: owner nmod:poss, 's its case (one token)."""
    clitic = Node("'s", "'s", "PART", "POS")
    clitic.attach(owner.head, "case")
    owner.words[-1].joined = True
    owner.head.attach(possessed, "nmod:poss")
    return [*owner.words, clitic]


def person_name(rng: Rng) -> Phrase:
    name = propn(rng.choice(vocab.PEOPLE))
    return Phrase([name], name)


def person(rng: Rng, allow_pronoun: bool = True) -> Phrase:
    """Return a person: a name, "me", "her", "the man in the kitchen", "my mother"."""
    roll = rng.random()
    if roll < 0.5:
        return person_name(rng)
    if allow_pronoun and roll < 0.62:
        key = rng.choice(("me", "me", "her", "him", "them", "us"))
        word = pron(key)
        return Phrase([word], word)
    singular, plural_form = rng.choice(vocab.PERSON_NOUNS)
    head = noun(singular)
    if plural_form is None:
        words = [pron(rng.choice(("my", "your", "her_gen", "his", "our"))).attach(
            head, "nmod:poss"), head]
        if chance(rng, 0.3):
            owner = person_name(rng)
            words = [*possessive(owner, head), head]
        return Phrase(words, head)
    words = [det(rng.choice(("the", "the", "a", "that", "this"))).attach(head, "det")]
    if chance(rng, 0.15):
        gesture = rng.choice(vocab.PERSON_GESTURES)
        words.append(Node(gesture, GESTURE_LEMMAS[gesture], "VERB", "VBG",
                          "Tense=Pres|VerbForm=Part").attach(head, "amod"))
    elif chance(rng, 0.2):
        words.append(adj(rng.choice(("tall", "old", "young", "short", "other")))
                     .attach(head, "amod"))
    words.append(head)
    phrase = Phrase(words, head)
    roll = rng.random()
    if roll < 0.25:
        phrase.words += located_modifier(rng, head)
    elif roll < 0.35:
        phrase.words += wearing(rng, head)
    elif roll < 0.42:
        phrase.words += relative_location(rng, head, "who")
    elif roll < 0.52:
        phrase.words += relative_activity(rng, head)
    return phrase


def relative_activity(rng: Rng, head: Node) -> list[Node]:
    """Return "who is waving" / "who is sitting on the sofa" / "that is wearing a hat"."""
    relative = wh_pron(rng.choice(("who", "who", "that")), relative=True)
    gesture = rng.choice((*vocab.PERSON_GESTURES, "wearing", "raising", "holding"))
    lemma = {"wearing": "wear", "raising": "raise", "holding": "hold"}.get(
        gesture, GESTURE_LEMMAS.get(gesture, gesture))
    verb_node = Node(gesture, lemma, "VERB", "VBG", "Tense=Pres|VerbForm=Part")
    verb_node.attach(head, "acl:relcl")
    words = [relative.attach(verb_node, "nsubj"), aux("is").attach(verb_node, "aux"), verb_node]
    if gesture == "wearing":
        words += clothing(rng, verb_node)
    elif gesture in ("raising", "holding"):
        limb = noun(rng.choice(("arm", "hand")) if gesture == "raising" else
                    rng.choice(("cup", "book", "bottle", "bag", "phone")))
        limb.attach(verb_node, "obj")
        words.append(pron(rng.choice(("their", "her_gen", "his"))).attach(limb, "nmod:poss")
                     if gesture == "raising" else det("a").attach(limb, "det"))
        if gesture == "raising" and chance(rng, 0.6):
            words.append(adj(rng.choice(("left", "right"))).attach(limb, "amod"))
        words.append(limb)
    elif chance(rng, 0.5) and gesture in ("sitting", "standing", "lying"):
        where = place(rng, "furniture")
        where.attach(verb_node, "obl")
        words += [adp(rng.choice(("on", "near", "at", "by"))).attach(where.head, "case"),
                  *where.words]
    return words


def wearing(rng: Rng, head: Node) -> list[Node]:
    """Return "wearing a red shirt" as an acl of the person."""
    verb_node = Node("wearing", "wear", "VERB", "VBG", "Tense=Pres|VerbForm=Part")
    verb_node.attach(head, "acl")
    return [verb_node, *clothing(rng, verb_node)]


def clothing(rng: Rng, verb_node: Node) -> list[Node]:
    """Return "a red shirt" as the object of ``verb_node``."""
    cloth = noun(rng.choice(vocab.CLOTHES))
    cloth.attach(verb_node, "obj")
    words = [det("a").attach(cloth, "det")]
    if chance(rng, 0.8):
        words.append(adj(rng.choice(vocab.COLOURS)).attach(cloth, "amod"))
    return [*words, cloth]


def located_modifier(rng: Rng, head: Node) -> list[Node]:
    """Return "in the kitchen" / "on the table" as an nmod of a noun."""
    preposition = adp(rng.choice(("in", "on", "at", "near", "from", "under", "behind")))
    where = place(rng)
    where.attach(head, "nmod")
    preposition.attach(where.head, "case")
    return [preposition, *where.words]


def relative_location(rng: Rng, head: Node, pronoun: str = "that") -> list[Node]:
    """Return "that is on the table": an acl:relcl headed by the place noun (copula)."""
    relative = wh_pron(pronoun, relative=True)
    where = place(rng)
    where.attach(head, "acl:relcl")
    copula = aux("is")
    relative.attach(where.head, "nsubj")
    copula.attach(where.head, "cop")
    preposition = adp(rng.choice(("on", "in", "at", "near", "under", "behind")))
    preposition.attach(where.head, "case")
    words = [relative, copula]
    if chance(rng, 0.1):
        words.append(adv("still").attach(where.head, "advmod"))
    return [*words, preposition, *where.words]


def described_thing(rng: Rng, allow_plural: bool = True) -> Phrase:
    """Return a thing that may say where it is: "the apple on the table", "... that is in"."""
    phrase = thing(rng, allow_plural)
    roll = rng.random()
    if roll < 0.18:
        phrase.words += located_modifier(rng, phrase.head)
    elif roll < 0.28:
        phrase.words += relative_location(rng, phrase.head, rng.choice(("that", "which")))
    return phrase


def thing_pronoun(rng: Rng) -> Phrase:
    """Return "it" / "them", or a demonstrative pronoun "this" / "that"."""
    key = rng.choice(("it", "it", "it", "them", "this", "that"))
    if key in ("this", "that"):
        word = Node(key, key, "PRON", "DT", "Number=Sing|PronType=Dem")
    else:
        word = pron(key)
    return Phrase([word], word)


def one_phrase(rng: Rng) -> Phrase:
    """Return "the red one", "the one in the kitchen", "the other one", "that one"."""
    head = noun("one")
    words: list[Node] = [det(rng.choice(("the", "the", "that", "this"))).attach(head, "det")]
    if words[0].form == "the" and chance(rng, 0.6):
        words += modifiers(rng, head) or [adj(rng.choice(vocab.COLOURS)).attach(head, "amod")]
    words.append(head)
    phrase = Phrase(words, head)
    if words[0].form == "the" and len(words) == 2:
        phrase.words += (relative_location(rng, head) if chance(rng, 0.3)
                         else located_modifier(rng, head))
    return phrase
