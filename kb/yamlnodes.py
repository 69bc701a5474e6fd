"""Read YAML through its node tree, so every value keeps the line it came from.

PyYAML's composed nodes carry marks; the readers here turn them into plain values and
raise WorldError naming the file and the line of the offending value. Keys and ids are
taken as the text written (``on:`` is a key, not YAML 1.1's boolean true). Documents are
composed by kb.safeload, which refuses aliases, deep nesting and huge files first, so
the recursion here stays shallow.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import yaml
from yaml.constructor import SafeConstructor
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from kb.facts import FactError, check_id
from kb.safeload import compose_yaml
from kb.worldspec import WorldError

_NULL = "tag:yaml.org,2002:null"
_BOOL = "tag:yaml.org,2002:bool"
_INT = "tag:yaml.org,2002:int"
_FLOAT = "tag:yaml.org,2002:float"
_STR = "tag:yaml.org,2002:str"


def plain_value(node: Node, source: str = "<yaml>") -> Any:
    """Return a node as plain values, keys always as the text written (`on:` stays 'on').

    A scalar that cannot be a value (a 5,000-digit number, the date 2024-13-45) raises
    WorldError at its line, naming ``source``.
    """
    constructor = SafeConstructor()

    def value_of(node: Node) -> Any:
        if isinstance(node, MappingNode):
            return {str(key.value): value_of(value) for key, value in node.value}
        if isinstance(node, SequenceNode):
            return [value_of(item) for item in node.value]
        return _construct(constructor, node, source)

    return value_of(node)


def _construct(constructor: SafeConstructor, node: Node, source: str) -> Any:
    """Return a scalar's value; what Python cannot make of it is a WorldError at its line."""
    try:
        return constructor.construct_object(node)
    except (ValueError, KeyError, yaml.YAMLError) as error:
        # Python refuses ints of over 4,300 digits (its guard against a quadratic parse),
        # dates like 2024-13-45 and `!!bool maybe`; none of its messages is for a person.
        text = str(node.value)
        shown = text if len(text) <= 20 else f"{text[:20]}... ({len(text)} characters)"
        kind = str(node.tag).rsplit(":", 1)[-1]
        if "digits" in str(error):
            reason = "the number is too long"
        elif kind == "timestamp":
            reason = f"not a date ({error})"
        else:
            reason = f"not a valid {kind}"
        raise WorldError(
            f"cannot read the value {shown}: {reason}", source=source, line=line_of(node)
        ) from None


def line_of(node: Node) -> int:
    """Return the 1-based line a node starts on."""
    return int(node.start_mark.line) + 1


class Reader:
    """Turns nodes of one document into values; knows the document's name for errors."""

    def __init__(self, source: str) -> None:
        self.source = source
        self._constructor = SafeConstructor()

    def error(self, node: Node | None, message: str) -> WorldError:
        """Return a WorldError at the node's line (or the file, if no node)."""
        return WorldError(message, source=self.source, line=None if node is None else line_of(node))

    def compose(self, text: str) -> Node | None:
        """Return the root node of the text, or None for an empty document.

        Raises DocumentError (a WorldError) for invalid YAML, aliases, deep nesting.
        """
        return compose_yaml(text, self.source)

    def mapping(self, node: Node, what: str, allowed: frozenset[str]) -> Mapping_:
        """Return a reader for a mapping whose keys must all be in ``allowed``."""
        if not isinstance(node, MappingNode):
            raise self.error(node, f"{what} must be a mapping (key: value)")
        return Mapping_(self, node, what, allowed)

    def sequence(self, node: Node, what: str) -> tuple[Node, ...]:
        if not isinstance(node, SequenceNode):
            raise self.error(node, f"{what} must be a list")
        return tuple(node.value)

    def is_int(self, node: Node) -> bool:
        return isinstance(node, ScalarNode) and node.tag == _INT

    def is_null(self, node: Node) -> bool:
        return isinstance(node, ScalarNode) and node.tag == _NULL

    def text(self, node: Node, what: str) -> str:
        """Return a scalar as the text written."""
        if not isinstance(node, ScalarNode) or node.tag == _NULL:
            raise self.error(node, f"{what} must be a single value")
        return str(node.value)

    def ident(self, node: Node, what: str) -> str:
        """Return a scalar that must be a valid KB id."""
        value = self.text(node, what)
        try:
            return check_id(value)
        except FactError:
            raise self.error(
                node, f"{what} {value!r} is not a valid id (lower case letters, digits, _)"
            ) from None

    def boolean(self, node: Node, what: str) -> bool:
        if not isinstance(node, ScalarNode) or node.tag != _BOOL:
            raise self.error(node, f"{what} must be true or false")
        return bool(_construct(self._constructor, node, self.source))

    def integer(self, node: Node, what: str) -> int:
        if not isinstance(node, ScalarNode) or node.tag != _INT:
            raise self.error(node, f"{what} must be a whole number")
        return int(_construct(self._constructor, node, self.source))

    def number(self, node: Node, what: str) -> float:
        if not isinstance(node, ScalarNode) or node.tag not in (_INT, _FLOAT):
            raise self.error(node, f"{what} must be a number")
        value = float(_construct(self._constructor, node, self.source))
        if value != value or value in (float("inf"), float("-inf")):
            raise self.error(node, f"{what} must be a finite number")
        return value

    def numbers(self, node: Node, what: str, count: int) -> tuple[float, ...]:
        """Return a list of exactly ``count`` numbers."""
        if not isinstance(node, SequenceNode) or len(node.value) != count:
            raise self.error(node, f"{what} must be a list of {count} numbers")
        return tuple(self.number(item, what) for item in node.value)


class Mapping_:
    """One YAML mapping with its keys checked against the allowed set."""

    def __init__(self, reader: Reader, node: MappingNode, what: str, allowed: frozenset[str]):
        self.reader = reader
        self.node = node
        self.what = what
        self._values: dict[str, Node] = {}
        for key_node, value_node in node.value:
            key = reader.text(key_node, f"a key in {what}")
            if key not in allowed:
                known = ", ".join(sorted(allowed))
                raise reader.error(key_node, f"unknown key {key!r} in {what} (known: {known})")
            if key in self._values:
                raise reader.error(key_node, f"key {key!r} appears twice in {what}")
            self._values[key] = value_node

    @property
    def line(self) -> int:
        return line_of(self.node)

    def error(self, message: str, key: str | None = None) -> WorldError:
        """Return a WorldError at the key's value, or at the mapping if absent."""
        node = self._values.get(key) if key is not None else None
        return self.reader.error(node or self.node, message)

    def node_of(self, key: str) -> Node | None:
        """Return the value node of a key, or None if absent or null."""
        node = self._values.get(key)
        return None if node is None or self.reader.is_null(node) else node

    def require(self, key: str) -> Node:
        node = self.node_of(key)
        if node is None:
            raise self.reader.error(self.node, f"{self.what} needs {key!r}")
        return node

    def ident(self, key: str) -> str:
        return self.reader.ident(self.require(key), f"{key} of {self.what}")

    def optional_ident(self, key: str) -> str | None:
        node = self.node_of(key)
        return None if node is None else self.reader.ident(node, f"{key} of {self.what}")

    def optional_text(self, key: str) -> str | None:
        node = self.node_of(key)
        return None if node is None else self.reader.text(node, f"{key} of {self.what}")

    def boolean(self, key: str, default: bool) -> bool:
        node = self.node_of(key)
        return default if node is None else self.reader.boolean(node, f"{key} of {self.what}")

    def integer(self, key: str, default: int) -> int:
        node = self.node_of(key)
        return default if node is None else self.reader.integer(node, f"{key} of {self.what}")

    def pair(self, key: str) -> tuple[float, float]:
        first, second = self.reader.numbers(self.require(key), f"{key} of {self.what}", 2)
        return (first, second)

    def optional_pair(self, key: str) -> tuple[float, float] | None:
        return None if self.node_of(key) is None else self.pair(key)

    def triple(self, key: str) -> tuple[float, float, float]:
        a, b, c = self.reader.numbers(self.require(key), f"{key} of {self.what}", 3)
        return (a, b, c)

    def items(self, key: str) -> Iterator[Node]:
        """Yield the entries of an optional list-valued key."""
        node = self.node_of(key)
        if node is not None:
            yield from self.reader.sequence(node, f"{key} of {self.what}")

    def section(self, key: str, allowed: frozenset[str]) -> Mapping_:
        """Return a reader for a required nested mapping."""
        return self.reader.mapping(self.require(key), repr(key), allowed)

    def optional_section(self, key: str, allowed: frozenset[str]) -> Mapping_ | None:
        """Return a reader for a nested mapping, or None if it is absent."""
        node = self.node_of(key)
        return None if node is None else self.reader.mapping(node, repr(key), allowed)
