"""Read YAML through its node tree, so every value keeps the line it came from.

PyYAML's composed nodes carry marks; the readers here turn them into plain values and
raise WorldError naming the file and the line of the offending value. Keys and ids are
taken as the text written (``on:`` is a key, not YAML 1.1's boolean true).
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

from kb.facts import FactError, check_id
from kb.worldspec import WorldError

# libyaml's parser where it is built in (ten times faster); both keep line marks.
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

_NULL = "tag:yaml.org,2002:null"
_BOOL = "tag:yaml.org,2002:bool"
_INT = "tag:yaml.org,2002:int"
_FLOAT = "tag:yaml.org,2002:float"
_STR = "tag:yaml.org,2002:str"


def plain_value(node: Node) -> Any:
    """Return a node as plain values, keys always as the text written (`on:` stays 'on')."""
    if isinstance(node, MappingNode):
        return {str(key.value): plain_value(value) for key, value in node.value}
    if isinstance(node, SequenceNode):
        return [plain_value(item) for item in node.value]
    return yaml.SafeLoader("").construct_object(node)


def line_of(node: Node) -> int:
    """Return the 1-based line a node starts on."""
    return int(node.start_mark.line) + 1


class Reader:
    """Turns nodes of one document into values; knows the document's name for errors."""

    def __init__(self, source: str) -> None:
        self.source = source
        self._constructor = yaml.constructor.SafeConstructor()

    def error(self, node: Node | None, message: str) -> WorldError:
        """Return a WorldError at the node's line (or the file, if no node)."""
        return WorldError(message, source=self.source, line=None if node is None else line_of(node))

    def compose(self, text: str) -> Node | None:
        """Return the root node of the text, or None for an empty document."""
        try:
            return yaml.compose(text, Loader=_LOADER)
        except yaml.MarkedYAMLError as error:
            mark = error.problem_mark or error.context_mark
            line = None if mark is None else int(mark.line) + 1
            problem = error.problem or error.context or "malformed YAML"
            raise WorldError(f"not valid YAML: {problem}", source=self.source, line=line) from None
        except yaml.YAMLError as error:
            raise WorldError(f"not valid YAML: {error}", source=self.source) from None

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
        return bool(self._constructor.construct_object(node))

    def integer(self, node: Node, what: str) -> int:
        if not isinstance(node, ScalarNode) or node.tag != _INT:
            raise self.error(node, f"{what} must be a whole number")
        return int(self._constructor.construct_object(node))

    def number(self, node: Node, what: str) -> float:
        if not isinstance(node, ScalarNode) or node.tag not in (_INT, _FLOAT):
            raise self.error(node, f"{what} must be a number")
        value = float(self._constructor.construct_object(node))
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
