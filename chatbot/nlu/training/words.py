"""Words with EWT-style tags, and the mutable nodes the command generator links into trees.

The tags (UPOS, PTB XPOS, features) follow UD English EWT v2.15 so that the generated
commands teach the tagger and parser the same conventions as the rest of their data.
"""

from __future__ import annotations

from dataclasses import dataclass, field

ART_DEF = "Definite=Def|PronType=Art"
ART_IND = "Definite=Ind|PronType=Art"
IMPERATIVE = "Mood=Imp|VerbForm=Fin"


@dataclass(eq=False)
class Node:
    """One word while a sentence is being built; ``head`` is None only for the root.

    ``joined`` marks a word written together with the next one as one token:
    "Mary" + "'s" -> "Mary's", "do" + "n't" -> "don't" (multiword tokens in EWT).
    """

    form: str
    lemma: str
    upos: str
    xpos: str
    feats: str = "_"
    head: Node | None = None
    deprel: str = "root"
    joined: bool = False
    no_space_before: bool = False

    def attach(self, head: Node, deprel: str) -> Node:
        """Make this word a dependent of ``head`` and return it."""
        self.head, self.deprel = head, deprel
        return self


@dataclass
class Phrase:
    """Words in surface order with the word that heads them."""

    words: list[Node]
    head: Node
    number: str = "Sing"
    extra: dict[str, str] = field(default_factory=dict)

    def attach(self, head: Node, deprel: str) -> Phrase:
        self.head.attach(head, deprel)
        return self


def noun(form: str, plural: bool = False, lemma: str | None = None) -> Node:
    if plural:
        return Node(form, lemma or form, "NOUN", "NNS", "Number=Plur")
    return Node(form, lemma or form, "NOUN", "NN", "Number=Sing")


def propn(form: str) -> Node:
    return Node(form, form, "PROPN", "NNP", "Number=Sing")


def adj(form: str, lemma: str | None = None) -> Node:
    if form.endswith("est") and lemma:
        return Node(form, lemma, "ADJ", "JJS", "Degree=Sup")
    return Node(form, lemma or form, "ADJ", "JJ", "Degree=Pos")


def det(form: str) -> Node:
    feats = {
        "the": ART_DEF, "a": ART_IND, "an": ART_IND,
        "this": "Number=Sing|PronType=Dem", "that": "Number=Sing|PronType=Dem",
        "these": "Number=Plur|PronType=Dem", "those": "Number=Plur|PronType=Dem",
        "any": "PronType=Ind", "some": "PronType=Ind", "another": "PronType=Ind",
        "all": "PronType=Tot", "every": "PronType=Tot", "each": "PronType=Tot",
        "no": "PronType=Neg", "both": "PronType=Tot",
    }[form]
    lemma = {"an": "a", "these": "this", "those": "that"}.get(form, form)
    return Node(form, lemma, "DET", "DT", feats)


PRONOUNS = {
    # form: (lemma, xpos, feats)
    "I": ("I", "PRP", "Case=Nom|Number=Sing|Person=1|PronType=Prs"),
    "me": ("I", "PRP", "Case=Acc|Number=Sing|Person=1|PronType=Prs"),
    "you": ("you", "PRP", "Case=Nom|Person=2|PronType=Prs"),
    "you_acc": ("you", "PRP", "Case=Acc|Person=2|PronType=Prs"),
    "it": ("it", "PRP", "Case=Acc|Gender=Neut|Number=Sing|Person=3|PronType=Prs"),
    "it_nom": ("it", "PRP", "Case=Nom|Gender=Neut|Number=Sing|Person=3|PronType=Prs"),
    "them": ("they", "PRP", "Case=Acc|Number=Plur|Person=3|PronType=Prs"),
    "they": ("they", "PRP", "Case=Nom|Number=Plur|Person=3|PronType=Prs"),
    "her": ("she", "PRP", "Case=Acc|Gender=Fem|Number=Sing|Person=3|PronType=Prs"),
    "she": ("she", "PRP", "Case=Nom|Gender=Fem|Number=Sing|Person=3|PronType=Prs"),
    "him": ("he", "PRP", "Case=Acc|Gender=Masc|Number=Sing|Person=3|PronType=Prs"),
    "he": ("he", "PRP", "Case=Nom|Gender=Masc|Number=Sing|Person=3|PronType=Prs"),
    "us": ("we", "PRP", "Case=Acc|Number=Plur|Person=1|PronType=Prs"),
    "we": ("we", "PRP", "Case=Nom|Number=Plur|Person=1|PronType=Prs"),
    "my": ("my", "PRP$", "Case=Gen|Number=Sing|Person=1|Poss=Yes|PronType=Prs"),
    "your": ("your", "PRP$", "Case=Gen|Person=2|Poss=Yes|PronType=Prs"),
    "his": ("his", "PRP$", "Case=Gen|Gender=Masc|Number=Sing|Person=3|Poss=Yes|PronType=Prs"),
    "her_gen": ("her", "PRP$",
                "Case=Gen|Gender=Fem|Number=Sing|Person=3|Poss=Yes|PronType=Prs"),
    "their": ("their", "PRP$", "Case=Gen|Number=Plur|Person=3|Poss=Yes|PronType=Prs"),
    "our": ("our", "PRP$", "Case=Gen|Number=Plur|Person=1|Poss=Yes|PronType=Prs"),
    "yourself": ("yourself", "PRP",
                 "Case=Acc|Number=Sing|Person=2|PronType=Prs|Reflex=Yes"),
}


def pron(key: str) -> Node:
    """Return a personal pronoun; keys with a suffix pick a case, e.g. "her_gen"."""
    lemma, xpos, feats = PRONOUNS[key]
    return Node(key.split("_")[0], lemma, "PRON", xpos, feats)


def adp(form: str) -> Node:
    return Node(form, form, "ADP", "IN")


def particle(form: str) -> Node:
    """A verb particle ("pick *up*"), tagged like EWT: ADP RP."""
    return Node(form, form, "ADP", "RP")


def adv(form: str, feats: str = "_") -> Node:
    if form in ("here", "there", "now", "then"):
        feats = "PronType=Dem"
    return Node(form, form, "ADV", "RB", feats)


def wh_adv(form: str) -> Node:
    return Node(form, form, "ADV", "WRB", "PronType=Int")


def wh_pron(form: str, relative: bool = False) -> Node:
    xpos = "WDT" if form in ("that", "which") else "WP"
    return Node(form, form, "PRON", xpos, "PronType=Rel" if relative else "PronType=Int")


def intj(form: str) -> Node:
    feats = {"yes": "Polarity=Pos", "no": "Polarity=Neg"}.get(form.lower(), "_")
    return Node(form, form.lower(), "INTJ", "UH", feats)


def cconj(form: str) -> Node:
    return Node(form, form, "CCONJ", "CC")


def punct(form: str) -> Node:
    xpos = {",": ",", ".": ".", "?": ".", "!": "."}[form]
    return Node(form, form, "PUNCT", xpos, no_space_before=True)


def num(value: str) -> Node:
    form = "NumForm=Digit" if value.isdigit() else "NumForm=Word"
    return Node(value, value, "NUM", "CD", f"{form}|NumType=Card")


def ordinal(form: str) -> Node:
    return Node(form, form, "ADJ", "JJ", "Degree=Pos|NumType=Ord")


def to_part() -> Node:
    return Node("to", "to", "PART", "TO")


def aux(form: str) -> Node:
    """Return an auxiliary or copula form with EWT's lemma and features."""
    table = {
        "can": ("can", "MD", "VerbForm=Fin"), "could": ("could", "MD", "VerbForm=Fin"),
        "would": ("would", "MD", "VerbForm=Fin"), "will": ("will", "MD", "VerbForm=Fin"),
        "'d": ("would", "MD", "VerbForm=Fin"),
        "is": ("be", "VBZ", "Mood=Ind|Number=Sing|Person=3|Tense=Pres|VerbForm=Fin"),
        "'s": ("be", "VBZ", "Mood=Ind|Number=Sing|Person=3|Tense=Pres|VerbForm=Fin"),
        "are": ("be", "VBP", "Mood=Ind|Number=Plur|Person=3|Tense=Pres|VerbForm=Fin"),
        "are2": ("be", "VBP", "Mood=Ind|Number=Sing|Person=2|Tense=Pres|VerbForm=Fin"),
        "am": ("be", "VBP", "Mood=Ind|Number=Sing|Person=1|Tense=Pres|VerbForm=Fin"),
        "'m": ("be", "VBP", "Mood=Ind|Number=Sing|Person=1|Tense=Pres|VerbForm=Fin"),
        "was": ("be", "VBD", "Mood=Ind|Number=Sing|Person=3|Tense=Past|VerbForm=Fin"),
        "do": ("do", "VBP", "Mood=Ind|Number=Sing|Person=2|Tense=Pres|VerbForm=Fin"),
        "do_imp": ("do", "VB", IMPERATIVE),
        "did": ("do", "VBD", "Mood=Ind|Number=Sing|Person=2|Tense=Past|VerbForm=Fin"),
        "does": ("do", "VBZ", "Mood=Ind|Number=Sing|Person=3|Tense=Pres|VerbForm=Fin"),
    }
    lemma, xpos, feats = table[form]
    return Node(form.split("_")[0].rstrip("2"), lemma, "AUX", xpos, feats)


def negation(form: str = "not") -> Node:
    return Node(form, "not", "PART", "RB", "Polarity=Neg")


@dataclass(frozen=True)
class Verb:
    """A verb's forms: base (imperative / infinitive), 3rd singular, gerund, past."""

    base: str
    third: str
    gerund: str
    past: str

    def imperative(self) -> Node:
        return Node(self.base, self.base, "VERB", "VB", IMPERATIVE)

    def infinitive(self) -> Node:
        return Node(self.base, self.base, "VERB", "VB", "VerbForm=Inf")

    def present(self, person: int = 1, plural: bool = False) -> Node:
        if person == 3 and not plural:
            feats = "Mood=Ind|Number=Sing|Person=3|Tense=Pres|VerbForm=Fin"
            return Node(self.third, self.base, "VERB", "VBZ", feats)
        number = "Plur" if plural else "Sing"
        feats = f"Mood=Ind|Number={number}|Person={person}|Tense=Pres|VerbForm=Fin"
        return Node(self.base, self.base, "VERB", "VBP", feats)

    def gerund_form(self) -> Node:
        return Node(self.gerund, self.base, "VERB", "VBG", "Tense=Pres|VerbForm=Part")

    def past_form(self) -> Node:
        feats = "Mood=Ind|Number=Sing|Person=2|Tense=Past|VerbForm=Fin"
        return Node(self.past, self.base, "VERB", "VBD", feats)


def verb(base: str, past: str | None = None) -> Verb:
    """Return a regular verb's forms unless ``past`` says otherwise; spelling rules of -ing."""
    if base.endswith("e") and not base.endswith(("ee", "ye")):
        gerund = base[:-1] + "ing"
    elif base in ("put", "get", "set", "drop", "grab", "stop", "hit", "shop", "plan"):
        gerund = base + base[-1] + "ing"
    else:
        gerund = base + "ing"
    third = base + "es" if base.endswith(("s", "sh", "ch", "x", "o")) else base + "s"
    if base.endswith("y") and base[-2] not in "aeiou":
        third = base[:-1] + "ies"
    regular = base + "d" if base.endswith("e") else base + "ed"
    return Verb(base, third, gerund, past or regular)
