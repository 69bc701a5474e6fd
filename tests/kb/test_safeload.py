"""The safe loader: bombs, deep nesting and huge files are refused with file and line."""

from __future__ import annotations

from pathlib import Path

import pytest
from kb_worlds import TINY, tiny

from kb.safeload import (
    MAX_BYTES,
    MAX_DEPTH,
    MAX_NODES,
    DocumentError,
    compose_yaml,
    load_json,
    read_document,
)
from kb.world import load_world
from kb.worldspec import WorldError
from kb.yamlnodes import plain_value


def billion_laughs(levels: int = 9) -> str:
    """Return YAML whose aliases expand to 9**levels values from a few hundred bytes."""
    lines = ["l0: &l0 [x, x, x, x, x, x, x, x, x]"]
    for level in range(1, levels):
        items = ", ".join([f"*l{level - 1}"] * 9)
        lines.append(f"l{level}: &l{level} [{items}]")
    return "\n".join(lines) + "\n"


def nested(depth: int, prefix: str = "") -> str:
    return prefix + "[" * depth + "]" * depth + "\n"


def refusal(text: str) -> DocumentError:
    with pytest.raises(DocumentError) as caught:
        compose_yaml(text, "f.yaml")
    return caught.value


def test_an_alias_bomb_is_refused_at_its_first_anchor() -> None:
    error = refusal(billion_laughs())
    assert (error.source, error.line) == ("f.yaml", 1) and "anchors" in error.reason


def test_an_alias_is_refused_at_its_line() -> None:
    error = refusal("a: [1, 2]\nb: *a\n")
    assert error.line == 2 and "aliases (*a)" in error.reason


def test_a_merge_key_needs_an_alias_and_is_refused() -> None:
    assert refusal("base: &b {x: 1}\nderived:\n  <<: *b\n").line == 1


def test_5000_levels_of_flow_nesting_are_refused_without_recursion() -> None:
    error = refusal(nested(5_000, "events: "))
    assert error.line == 1 and f"more than {MAX_DEPTH} levels" in error.reason


def test_50000_levels_of_brackets_are_refused_without_a_crash() -> None:
    assert refusal(nested(50_000)).line == 1


def test_deep_block_mappings_are_refused_at_the_line_that_goes_too_deep() -> None:
    text = "".join(" " * level + f"k{level}:\n" for level in range(MAX_DEPTH + 5))
    assert refusal(text).line == MAX_DEPTH + 1


def test_nesting_of_exactly_the_limit_is_read() -> None:
    assert compose_yaml(nested(MAX_DEPTH), "f.yaml") is not None


def test_nesting_one_past_the_limit_is_refused() -> None:
    refusal(nested(MAX_DEPTH + 1))


def test_a_python_tag_is_refused() -> None:
    error = refusal("a: 1\nb: !!python/object/apply:os.system [ls]\n")
    assert error.line == 2 and "!!python/object/apply:os.system" in error.reason


def test_a_plain_core_tag_is_read() -> None:
    node = compose_yaml("a: !!str 12\n", "f.yaml")
    assert node is not None and plain_value(node) == {"a": "12"}


def test_a_flat_list_of_too_many_values_is_refused() -> None:
    text = "[" + ", ".join(["x"] * (MAX_NODES + 1)) + "]"
    assert "values in one file" in refusal(text).reason


def test_two_documents_in_one_file_are_refused_with_both_halves_of_the_reason() -> None:
    error = refusal("a: 1\n---\nb: 2\n")
    assert error.line == 2 and "single document" in error.reason


def test_a_world_file_with_an_alias_is_a_world_error_naming_file_and_line(tmp_path: Path) -> None:
    path = tmp_path / "w.yaml"
    text = tiny("speaker: ann", "speaker: &who ann")
    path.write_text(text, encoding="utf-8")
    with pytest.raises(WorldError) as caught:
        load_world(path)
    assert str(caught.value).startswith(f"{path}:2: anchors (&who)")


def test_a_file_over_the_size_limit_is_refused_before_it_is_parsed(tmp_path: Path) -> None:
    path = tmp_path / "big.yaml"
    path.write_text(TINY + "#" * MAX_BYTES, encoding="utf-8")
    with pytest.raises(DocumentError, match=r"big\.yaml: the file is 4\.0 MB, more than"):
        read_document(path)


def test_a_file_of_exactly_the_size_limit_is_read(tmp_path: Path) -> None:
    path = tmp_path / "full.yaml"
    path.write_bytes(b"#" * MAX_BYTES)
    assert len(read_document(path)) == MAX_BYTES


def test_bytes_that_are_not_utf8_are_refused_at_their_line(tmp_path: Path) -> None:
    path = tmp_path / "latin1.yaml"
    path.write_bytes(b"a: 1\nb: caf\xe9\n")
    with pytest.raises(DocumentError) as caught:
        read_document(path)
    assert caught.value.line == 2 and "UTF-8" in caught.value.reason


def test_a_folder_is_not_readable(tmp_path: Path) -> None:
    with pytest.raises(DocumentError, match="cannot read it"):
        read_document(tmp_path)


def test_a_number_of_5000_digits_is_a_world_error_at_its_line() -> None:
    node = compose_yaml("a: 1\nb: " + "7" * 5_000 + "\n", "f.yaml")
    assert node is not None
    with pytest.raises(WorldError) as caught:
        plain_value(node, "f.yaml")
    assert str(caught.value).startswith("f.yaml:2: ") and "too long" in str(caught.value)


def test_an_impossible_date_is_a_world_error_at_its_line() -> None:
    node = compose_yaml("when: 2024-13-45\n", "f.yaml")
    assert node is not None
    with pytest.raises(WorldError, match=r"^f\.yaml:1: .*not a date"):
        plain_value(node, "f.yaml")


def test_50000_nested_json_arrays_are_refused_before_json_parses_them() -> None:
    with pytest.raises(DocumentError) as caught:
        load_json("\n" + "[" * 50_000 + "]" * 50_000, "frames.json")
    assert caught.value.line == 2 and f"more than {MAX_DEPTH} levels" in caught.value.reason


def test_an_unclosed_json_nesting_is_refused_too() -> None:
    with pytest.raises(DocumentError, match="levels deep"):
        load_json("{" + '"a":[' * 5_000, "frames.json")


def test_brackets_inside_json_strings_are_not_nesting() -> None:
    text = '[{"object": "' + "[" * 1_000 + '\\"{"}]'
    assert load_json(text, "frames.json") == [{"object": "[" * 1_000 + '"{'}]


def test_json_nesting_of_exactly_the_limit_is_read() -> None:
    assert load_json("[" * MAX_DEPTH + "]" * MAX_DEPTH, "f.json") is not None


def test_invalid_json_names_the_line_and_column() -> None:
    with pytest.raises(DocumentError, match=r"^f\.json:2: not valid JSON: .*\(column 3\)"):
        load_json("[\n  oops]", "f.json")


def test_a_json_number_of_5000_digits_is_refused_at_its_line() -> None:
    with pytest.raises(DocumentError, match=r"^f\.json:2: not valid JSON: a number is too long"):
        load_json("[\n" + "9" * 5_000 + "]", "f.json")
