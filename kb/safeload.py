"""Read the YAML and JSON files a person gives us without letting a file take us down.

Every world, transcript, events file and frames JSON comes in through here. Before any
Python object is built, the raw text is checked for what would otherwise hang or crash
the process:

- size: at most MAX_BYTES, checked before the file is read;
- YAML aliases and anchors (``&a`` / ``*a``): refused, since nine nested aliases of nine
  items each ("billion laughs") expand a 500-byte file to 10**9 values;
- nesting: at most MAX_DEPTH levels, counted on libyaml's event stream or on a scan of
  JSON's brackets. Both the YAML composer and ``json.loads`` recurse once per level, so
  5,000 levels raise RecursionError and 50,000 overflow the C stack (a segfault);
- YAML nodes: at most MAX_NODES, so a flat list of millions of items is refused too;
- YAML tags other than the plain core ones (``!!python/object`` and the like).

Each problem is a DocumentError (a WorldError, so every caller that reports a bad world
or transcript reports these too) naming the file and, where there is one, the line.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import yaml
from yaml.events import (
    AliasEvent,
    CollectionEndEvent,
    CollectionStartEvent,
    NodeEvent,
)
from yaml.nodes import Node

from kb.worldspec import WorldError

MAX_BYTES = 4 * 1024 * 1024
"""The largest file read: the default house is 8 kB, a 100-room world well under 1 MB."""
MAX_DEPTH = 64
"""The deepest nesting of lists and mappings: our formats need fewer than ten levels."""
MAX_NODES = 200_000
"""The most values in one YAML document: a world of 20,000 things needs about 120,000."""

# libyaml's parser where it is built in (ten times faster); both keep line marks. Its
# parser keeps its own stack, so reading events never recurses, however deep the text.
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)

_PLAIN_TAGS = frozenset(
    f"tag:yaml.org,2002:{name}" for name in ("str", "int", "float", "bool", "null", "seq", "map")
) | {"!"}

# A JSON string (possibly unclosed: it then runs to the end, so the scan stays linear) or
# a bracket. Brackets inside strings are text, not nesting.
_JSON_TOKEN = re.compile(r'"(?:[^"\\]|\\.)*+(?:"|\\?\Z)|[\[\]{}]', re.DOTALL)
_LONG_NUMBER = re.compile(r"\d{4301,}")


class DocumentError(WorldError):
    """A YAML or JSON file that cannot be read safely or at all; names file and line."""


def read_document(path: str | Path) -> str:
    """Return the text of a UTF-8 file of at most MAX_BYTES, or raise DocumentError."""
    source = str(path)
    try:
        with Path(path).open("rb") as file:
            # A FIFO or /dev/zero reports size 0, so the cap is kept by the read itself.
            data = file.read(MAX_BYTES + 1)
    except OSError as error:
        raise DocumentError(f"cannot read it: {error.strerror or error}", source=source) from None
    if len(data) > MAX_BYTES:
        size = _megabytes(Path(path).stat().st_size if Path(path).is_file() else len(data))
        raise DocumentError(
            f"the file is {size}, more than the {_megabytes(MAX_BYTES)} a file may have",
            source=source,
        )
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as error:
        line = data.count(b"\n", 0, error.start) + 1
        raise DocumentError("not a UTF-8 text file", source=source, line=line) from None


def compose_yaml(text: str, source: str) -> Node | None:
    """Return the root node of one YAML document (None if empty), checked first for safety."""
    _check_size(text, source)
    try:
        _check_yaml_events(text, source)
        return yaml.compose(text, Loader=_LOADER)
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        line = None if mark is None else int(mark.line) + 1
        problem = error.problem or error.context or "malformed YAML"
        if error.context and problem.startswith("but "):  # "but found another document"
            problem = f"{error.context}, {problem}"
        raise DocumentError(f"not valid YAML: {problem}", source=source, line=line) from None
    except yaml.YAMLError as error:
        raise DocumentError(f"not valid YAML: {error}", source=source) from None


def load_json(text: str, source: str) -> Any:
    """Return the value of a JSON text, its size and nesting checked before it is parsed."""
    _check_size(text, source)
    _check_json_depth(text, source)
    try:
        return json.loads(text)
    except json.JSONDecodeError as error:
        raise DocumentError(
            f"not valid JSON: {error.msg} (column {error.colno})",
            source=source,
            line=error.lineno,
        ) from None
    except ValueError:
        # Python refuses to read an integer of more than 4,300 digits (a quadratic parse).
        long_number = _LONG_NUMBER.search(text)
        line = None if long_number is None else text.count("\n", 0, long_number.start()) + 1
        raise DocumentError(
            "not valid JSON: a number is too long", source=source, line=line
        ) from None


def _check_yaml_events(text: str, source: str) -> None:
    depth = nodes = 0
    for event in yaml.parse(text, Loader=_LOADER):
        if isinstance(event, CollectionEndEvent):
            depth -= 1
        elif isinstance(event, NodeEvent):  # not the stream's or a document's start or end
            _check_node(event, source)
            nodes += 1
            if nodes > MAX_NODES:
                raise _refused(event, source, f"more than {MAX_NODES:,} values in one file")
            if isinstance(event, CollectionStartEvent):
                depth += 1
                if depth > MAX_DEPTH:
                    message = f"lists and mappings nest more than {MAX_DEPTH} levels deep"
                    raise _refused(event, source, message)


def _check_node(event: NodeEvent, source: str) -> None:
    """Refuse an alias, an anchor or a tag that would build more than plain values."""
    if isinstance(event, AliasEvent):
        message = f"aliases (*{event.anchor}) are not allowed: write the value out in full"
        raise _refused(event, source, message)
    if event.anchor is not None:
        message = f"anchors (&{event.anchor}) and aliases are not allowed: write values out"
        raise _refused(event, source, message)
    tag = getattr(event, "tag", None)
    if tag is not None and tag not in _PLAIN_TAGS:
        shown = tag.replace("tag:yaml.org,2002:", "!!")
        raise _refused(event, source, f"the tag {shown} is not allowed here")


def _check_json_depth(text: str, source: str) -> None:
    if text.count("[") + text.count("{") <= MAX_DEPTH:
        return  # too few brackets to nest too deep: the usual case, told in microseconds
    depth = 0
    for token in _JSON_TOKEN.finditer(text):
        bracket = token.group()
        if bracket in ("[", "{"):
            depth += 1
            if depth > MAX_DEPTH:
                line = text.count("\n", 0, token.start()) + 1
                raise DocumentError(
                    f"lists and objects nest more than {MAX_DEPTH} levels deep",
                    source=source,
                    line=line,
                )
        elif bracket in ("]", "}"):
            # Stray closers are json.loads's to report; they never make the text deeper.
            depth = max(depth - 1, 0)


def _check_size(text: str, source: str) -> None:
    # len() counts characters; a character is at least one byte, so this never
    # refuses a text that a file of MAX_BYTES could hold.
    if len(text) > MAX_BYTES:
        raise DocumentError(
            f"the text is {_megabytes(len(text))}, more than the {_megabytes(MAX_BYTES)} "
            "a file may have",
            source=source,
        )


def _refused(event: NodeEvent | AliasEvent, source: str, message: str) -> DocumentError:
    mark = event.start_mark
    return DocumentError(message, source=source, line=None if mark is None else mark.line + 1)


def _megabytes(size: int) -> str:
    return f"{size / (1024 * 1024):.1f} MB"
