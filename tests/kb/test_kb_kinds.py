"""Kinds of things beyond the built-in ones: declared by a world, learnt from people."""

from __future__ import annotations

from pathlib import Path

import pytest
from kb_worlds import tiny, write

from kb.store import KnowledgeBase, KnowledgeBaseError
from kb.world import WorldError, load_world, parse_world

WITH_A_PEN = tiny("seed: 3\n", "seed: 3\nkinds: {pen: object, fountain_pen: pen}\n").replace(
    "    - {id: coke1, type: coke, on: shelf}\n",
    "    - {id: coke1, type: coke, on: shelf}\n    - {id: pen1, type: fountain_pen, on: shelf}\n",
    1,
)


def test_a_world_may_declare_its_own_kinds_of_things() -> None:
    world = parse_world(WITH_A_PEN, source="w.yaml")
    assert world.kinds == (("pen", "object"), ("fountain_pen", "pen"))
    assert any(o.id == "pen1" for o in world.truth.objects)


def test_a_kind_must_be_a_kind_of_object() -> None:
    text = tiny("seed: 3\n", "seed: 3\nkinds: {throne: furniture}\n")
    with pytest.raises(WorldError, match="kind of object"):
        parse_world(text, source="w.yaml")


def test_a_kind_under_an_unknown_parent_is_refused_with_its_line() -> None:
    text = tiny("seed: 3\n", "seed: 3\nkinds: {pen: stationery}\n")
    with pytest.raises(WorldError, match="stationery") as caught:
        parse_world(text, source="w.yaml")
    assert "w.yaml:4" in str(caught.value)


def test_a_kb_seeded_from_a_world_with_kinds_knows_them_when_reopened(tmp_path: Path) -> None:
    world = load_world(write(tmp_path, WITH_A_PEN))
    path = tmp_path / "kb.sqlite"
    KnowledgeBase.from_world(world, path).close()
    with KnowledgeBase(path) as kb:
        assert kb.snapshot().types.is_a("fountain_pen", "object")


def test_a_kind_learnt_from_a_person_is_kept_in_the_file(tmp_path: Path) -> None:
    path = tmp_path / "kb.sqlite"
    with KnowledgeBase.from_world(load_world(write(tmp_path, tiny())), path) as kb:
        kb.learn_kind("towel")
        kb.add_entity("towel", assumed=True)
    with KnowledgeBase(path) as kb:
        assert "towel" in kb.types and kb.snapshot().of_type("towel")


def test_a_learnt_kind_must_be_an_id() -> None:
    with KnowledgeBase() as kb, pytest.raises(Exception, match="towel;"):
        kb.learn_kind("towel; DROP TABLE")


def test_a_damaged_kinds_row_is_refused_as_damage(tmp_path: Path) -> None:
    import sqlite3

    path = tmp_path / "kb.sqlite"
    KnowledgeBase.from_world(load_world(write(tmp_path, tiny())), path).close()
    connection = sqlite3.connect(path)
    connection.execute("INSERT INTO meta (key, value) VALUES ('kinds', 'pen:nothing')")
    connection.commit()
    connection.close()
    with pytest.raises(KnowledgeBaseError, match="kinds"):
        KnowledgeBase(path)
