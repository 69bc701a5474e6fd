"""Words -> KB names: types, entities, action primitives, numbers, colours and sizes.

A lexicon is built from a type hierarchy plus the entities a world or KB knows, so a
new world's furniture, rooms and people are understood without code changes. Lookups
return None for words it does not know: unknown words are reported by the caller,
never turned into names here.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from types import MappingProxyType

from kb.facts import Pred
from kb.frames import Action
from kb.kinds import NEW_KIND_PARENT
from kb.lexicon_words import (
    COLOURS,
    DIGITS,
    ENTITY_SYNONYMS,
    IRREGULAR_PLURALS,
    MULTIPLIERS,
    NUMBER_WORDS,
    PHRASAL_VERBS,
    PLURALS_OF_THEIR_OWN,
    SIZES,
    TYPE_SYNONYMS,
    VERBS,
)
from kb.snapshot import Entity, KnowledgeSnapshot
from kb.types import TypeHierarchy


def phrase_of(name: str) -> str:
    """Return the words of a KB id ("kitchen_table" -> "kitchen table")."""
    return name.replace("_", " ")


def normalise(text: str) -> str:
    """Return lower case words separated by single spaces."""
    return " ".join(text.lower().replace("_", " ").split())


def plural_of(word: str) -> str:
    """Return the regular English plural of one noun."""
    if word.endswith(("s", "x", "z", "ch", "sh")):
        return word + "es"
    if word.endswith("y") and len(word) > 1 and word[-2] not in "aeiou":
        return word[:-1] + "ies"
    if word.endswith("f") and not word.endswith("ff"):
        return word[:-1] + "ves"
    return word + "s"


def singulars_of(word: str) -> tuple[str, ...]:
    """Return the candidate singular forms of a possibly plural noun, the word first."""
    out = [word]
    if word in PLURALS_OF_THEIR_OWN:
        return (word,)
    if word in IRREGULAR_PLURALS:
        out.append(IRREGULAR_PLURALS[word])
    if word.endswith("ies") and len(word) > 3:
        out.append(word[:-3] + "y")
    if word.endswith("ves"):
        out.extend((word[:-3] + "f", word[:-3] + "fe"))
    if word.endswith("es"):
        out.append(word[:-2])
    if word.endswith("s") and not word.endswith("ss"):
        out.append(word[:-1])
    return tuple(dict.fromkeys(out))


@dataclass(frozen=True)
class Sense:
    """What a noun phrase names: an entity id or a type name, with its top type."""

    name: str
    top: str
    is_entity: bool
    plural: bool = False


def _kind_words_to_the_kind(
    entity_words: dict[str, str], type_words: Mapping[str, str], entities: Iterable[Entity],
    rooms: Mapping[str, str],
) -> frozenset[str]:
    """Let a word that names a piece of furniture and its kind name the kind where the
    house has several of that kind ("the bed" of the bed and the guest bed: which one?),
    the piece then named with its room ("the bedroom bed")."""
    named = set(entity_words.values())
    furniture = [e for e in entities if e.id in named]
    shared: set[str] = set()
    by_kind: dict[str, list[Entity]] = {}
    for entity in furniture:
        by_kind.setdefault(entity.type, []).append(entity)
    for kind, alike in by_kind.items():
        if len(alike) < 2:
            continue
        for entity in alike:
            word = phrase_of(entity.id)
            if type_words.get(word) != kind or entity_words.get(word) != entity.id:
                continue
            del entity_words[word]
            shared.add(kind)
            room = rooms.get(entity.id)
            if room is not None:
                entity_words.setdefault(f"{phrase_of(room)} {word}", entity.id)
    return frozenset(shared)


@dataclass(frozen=True)
class Lexicon:
    """Phrase tables from one type hierarchy and one set of known entities."""

    types: TypeHierarchy
    type_words: Mapping[str, str]
    """Singular phrase -> type name."""
    entity_words: Mapping[str, str]
    """Phrase -> entity id (rooms, furniture, people, the robot)."""
    entity_tops: Mapping[str, str]
    """Entity id -> top type."""
    genders: Mapping[str, str] = field(default_factory=lambda: MappingProxyType({}))
    """Person id -> "female" / "male" where known."""
    rooms: Mapping[str, str] = field(default_factory=lambda: MappingProxyType({}))
    """Furniture id -> the room it stands in, where known ("the table by the sofa")."""
    max_phrase_words: int = 4
    shared_kinds: frozenset[str] = frozenset()
    """Kinds named as one of their pieces is ("bed"), which the house has several of: the
    word is the kind, and "the bed" asks which."""

    @staticmethod
    def build(
        types: TypeHierarchy,
        entities: Iterable[Entity] = (),
        genders: Mapping[str, str] | None = None,
        rooms: Mapping[str, str] | None = None,
    ) -> Lexicon:
        """Return the lexicon of a hierarchy plus the named entities (objects excluded)."""
        type_words: dict[str, str] = {}
        for name in types:
            type_words[phrase_of(name)] = name
        for word, name in TYPE_SYNONYMS.items():
            if name in types:
                type_words.setdefault(normalise(word), name)
        entity_words: dict[str, str] = {}
        entity_tops: dict[str, str] = {}
        people_genders = dict(genders or {})
        for entity in entities:
            top = types.top(entity.type)
            if top == "object":
                continue  # objects are named by their type and modifiers
            entity_tops[entity.id] = top
            entity_words.setdefault(phrase_of(entity.id), entity.id)
            if entity.name:
                entity_words.setdefault(normalise(entity.name), entity.id)
            if top == "human" and entity.type in ("female", "male"):
                people_genders.setdefault(entity.id, entity.type)
        for word, entity_id in ENTITY_SYNONYMS.items():
            if entity_id in entity_tops:
                entity_words.setdefault(normalise(word), entity_id)
        shared = _kind_words_to_the_kind(entity_words, type_words, entities, rooms or {})
        return Lexicon(
            types=types,
            type_words=MappingProxyType(type_words),
            entity_words=MappingProxyType(entity_words),
            entity_tops=MappingProxyType(entity_tops),
            genders=MappingProxyType(people_genders),
            rooms=MappingProxyType({k: v for k, v in (rooms or {}).items()
                                    if entity_tops.get(k) == "furniture"}),
            max_phrase_words=max([len(p.split()) for p in [*type_words, *entity_words]] or [1]),
            shared_kinds=shared,
        )

    @staticmethod
    def from_snapshot(snapshot: KnowledgeSnapshot) -> Lexicon:
        """Return the lexicon of what a KB snapshot knows (genders from gender facts)."""
        facts = (*snapshot.believed_facts(), *snapshot.assumed_facts())
        genders = {str(f.args[0]): str(f.args[1]) for f in facts if f.pred is Pred.GENDER}
        rooms = {str(f.args[0]): str(f.args[1])
                 for f in snapshot.believed_facts() if f.pred is Pred.IN_ROOM}
        return Lexicon.build(snapshot.types, snapshot.entities.values(), genders, rooms)

    def sense(self, phrase: str) -> Sense | None:
        """Return what a noun phrase names, entity before type; None if unknown.

        The last word may be plural ("apples", "kitchen tables").
        """
        words = normalise(phrase).split()
        if not words:
            return None
        *rest, last = words
        for index, singular in enumerate(singulars_of(last)):
            key = " ".join([*rest, singular])
            plural = index > 0 and key != " ".join(words)
            if key in self.entity_words:
                entity_id = self.entity_words[key]
                return Sense(entity_id, self.entity_tops[entity_id], True, plural)
            if key in self.type_words:
                name = self.type_words[key]
                if name in self.entity_tops and not plural and name not in self.shared_kinds:
                    # "refrigerator" -> fridge, and the house has one thing called fridge
                    return Sense(name, self.entity_tops[name], True, plural)
                return Sense(name, self.types.top(name), False, plural)
        return None

    def top_of(self, name: str) -> str | None:
        """Return the top type of an entity id or type name, None if unknown."""
        if name in self.entity_tops:
            return self.entity_tops[name]
        if name in self.types:
            return self.types.top(name)
        return None

    def gender_of(self, name: str) -> str | None:
        """Return "female"/"male" for a person id or gendered type, else None."""
        if name in self.genders:
            return self.genders[name]
        if name in self.types and self.types.top(name) == "human":
            ancestry = self.types.ancestors(name)
            return next((g for g in ("female", "male") if g in ancestry), None)
        return None

    def with_kinds(self, kinds: Iterable[str]) -> Lexicon:
        """Return a copy that also knows kinds of things a person named ("pen")."""
        fresh = [k for k in kinds if k not in self.types]
        if not fresh:
            return self
        words = {**self.type_words, **{phrase_of(k): k for k in fresh}}
        return replace(
            self,
            types=self.types.with_kinds({k: NEW_KIND_PARENT for k in fresh}),
            type_words=MappingProxyType(words),
        )

    def with_entity(self, entity: Entity, gender: str | None = None) -> Lexicon:
        """Return a copy that also knows one more entity (a person the user introduced)."""
        top = self.types.top(entity.type)
        words = dict(self.entity_words)
        words.setdefault(phrase_of(entity.id), entity.id)
        if entity.name:
            words.setdefault(normalise(entity.name), entity.id)
        tops = {**self.entity_tops, entity.id: top}
        genders = dict(self.genders)
        if gender in ("female", "male"):
            genders[entity.id] = gender
        elif entity.type in ("female", "male"):
            genders[entity.id] = entity.type
        return Lexicon(
            types=self.types,
            type_words=self.type_words,
            entity_words=MappingProxyType(words),
            entity_tops=MappingProxyType(tops),
            genders=MappingProxyType(genders),
            rooms=self.rooms,
            max_phrase_words=max(self.max_phrase_words, len(phrase_of(entity.id).split())),
        )


def verb_action(lemma: str, particle: str | None = None) -> Action | None:
    """Return the primitive of a verb lemma (with its particle), None if not an action."""
    lemma = lemma.lower()
    if particle is not None:
        found = PHRASAL_VERBS.get((lemma, particle.lower()))
        if found is not None:
            return found
    return VERBS.get(lemma)


def number_value(words: Iterable[str]) -> int | None:
    """Return the number a run of number words spells ("two hundred" -> 200), or None.

    Digits ("12", "1,000") count; "a"/"an" before a multiplier is one ("a dozen").
    """
    total, current, seen = 0, 0, False
    for raw in words:
        word = raw.lower().replace(",", "")
        if word in ("a", "an", "and"):
            continue  # "a dozen", "a hundred and two": the multiplier counts the one
        if DIGITS.match(word):
            current += int(word)
        elif word in NUMBER_WORDS:
            current += NUMBER_WORDS[word]
        elif word in MULTIPLIERS:
            current = max(current, 1) * MULTIPLIERS[word]
            if MULTIPLIERS[word] >= 1000:
                total, current = total + current, 0
        else:
            return None
        seen = True
    return total + current if seen else None


def colour_of(word: str) -> str | None:
    """Return the KB colour name of an adjective, None if it is not a colour."""
    return COLOURS.get(word.lower())


def size_of(word: str) -> str | None:
    """Return the KB size name of an adjective, None if it is not a size."""
    return SIZES.get(word.lower())
