"""A tiny hand-made house and a fake parser that returns hand-written CoNLL-U parses."""

from __future__ import annotations

from chatbot.nlu.conllu import parse_from_conllu
from chatbot.nlu.coref import Discourse
from chatbot.nlu.parse import Parse
from chatbot.nlu.understand import Understander, Understanding
from kb.frames import Frame
from kb.lexicon import Lexicon
from kb.snapshot import Entity
from kb.types import TypeHierarchy

ENTITIES = (
    Entity("kitchen", "room"),
    Entity("living_room", "room"),
    Entity("bedroom", "room"),
    Entity("kitchen_table", "table"),
    Entity("dining_table", "table"),
    Entity("living_table", "table"),
    Entity("bookshelf", "bookshelf"),
    Entity("sofa", "sofa"),
    Entity("fridge", "fridge"),
    Entity("cupboard", "cupboard"),
    Entity("mary", "female", "Mary"),
    Entity("jamie", "male", "Jamie"),
    Entity("james", "male", "James"),
    Entity("cup1", "cup"),
)


def lexicon() -> Lexicon:
    return Lexicon.build(TypeHierarchy(), ENTITIES)


class FakeParser:
    """Returns the parse it was given, whatever the text (counts its calls)."""

    def __init__(self, parse: Parse | None = None) -> None:
        self.next = parse
        self.calls: list[str] = []

    def parse(self, text: str) -> Parse:
        self.calls.append(text)
        assert self.next is not None, "no parse queued"
        return self.next


def understand(conllu: str, discourse: Discourse | None = None) -> Understanding:
    """Return the understanding of one hand-made parse."""
    parse = parse_from_conllu(conllu)
    return Understander(FakeParser(parse), lexicon()).understand(parse.text, discourse)


def frames(conllu: str, discourse: Discourse | None = None) -> tuple[Frame, ...]:
    """Return the frames of a hand-made parse, failing the test on a question or error."""
    result = understand(conllu, discourse)
    assert result.error is None and result.clarify is None, result.to_json()
    return result.frames


def short(frame: Frame) -> tuple[str, str | None, str | None, str | None]:
    return (frame.action.value, frame.object, frame.source, frame.goal)


def mods(frame: Frame) -> set[tuple[str, str, object]]:
    return {(m.attr.value, m.of, m.value) for m in frame.modifiers}


def read(understander: Understander, text: str) -> Understanding:
    """Return what a fresh conversation makes of ``text``."""
    return understander.understand(text, Discourse())


def frames_of(understander: Understander, text: str) -> list[tuple[object, ...]]:
    """Return the short frames of ``text``, failing the test on a question or error."""
    result = read(understander, text)
    assert result.ok, result.to_json()
    return [short(f) for f in result.frames]
