"""`semplan parse`: JSON only on stdout, one line per input line, errors as JSON."""

from __future__ import annotations

import argparse
import io
import json
import sys

import pytest

from chatbot.cli import main
from chatbot.commands import parse as parse_command
from chatbot.nlu.conllu import parse_from_conllu
from chatbot.nlu.parse import Parse

PARSES = {
    "bring me a coke": """
1 bring bring VERB VB _ 0 root
2 me I PRON PRP _ 1 iobj
3 a a DET DT _ 4 det
4 coke coke NOUN NN _ 1 obj
""",
    "find Mary": """
1 find find VERB VB _ 0 root
2 Mary Mary PROPN NNP _ 1 obj
""",
    "give her the apple": """
1 give give VERB VB _ 0 root
2 her she PRON PRP _ 1 iobj
3 the the DET DT _ 4 det
4 apple apple NOUN NN _ 1 obj
""",
}


class TableParser:
    """Parses the few sentences it knows; anything else makes it fail loudly."""

    def parse(self, text: str) -> Parse:
        if text == "crash":
            raise RuntimeError("boom")
        return parse_from_conllu(PARSES[text], text)


def _args(**given: object) -> argparse.Namespace:
    defaults = {"text": None, "jsonl": False, "world": None, "models": None,
                "official": False, "context": False}
    return argparse.Namespace(**{**defaults, **given})


def _stdin(monkeypatch: pytest.MonkeyPatch, text: bytes) -> None:
    monkeypatch.setattr(sys, "stdin", io.TextIOWrapper(io.BytesIO(text)))


def test_text_prints_one_json_object_with_the_frames(capsys: pytest.CaptureFixture[str]) -> None:
    status = parse_command.run(_args(text="bring me a coke"), load=lambda a: TableParser())
    data = json.loads(capsys.readouterr().out)
    assert status == 0 and data["frames"][0]["object"] == "coke" and data["error"] is None


def test_jsonl_prints_exactly_one_line_per_input_line_errors_included(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    _stdin(monkeypatch, b"bring me a coke\n\ncrash\nfind Mary\n")
    parse_command.run(_args(jsonl=True), load=lambda a: TableParser())
    lines = capsys.readouterr().out.splitlines()
    results = [json.loads(line) for line in lines]
    assert len(lines) == 4
    assert [r["error"] is None for r in results] == [True, False, False, True]


def test_invalid_utf8_on_stdin_is_a_reply_not_a_crash(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    _stdin(monkeypatch, b"\xff\xfe\n")
    parse_command.run(_args(jsonl=True), load=lambda a: TableParser())
    (line,) = capsys.readouterr().out.splitlines()
    assert json.loads(line)["error"] is not None


def test_lines_are_independent_unless_context_is_asked_for(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    _stdin(monkeypatch, b"find Mary\ngive her the apple\n")
    parse_command.run(_args(jsonl=True), load=lambda a: TableParser())
    second = json.loads(capsys.readouterr().out.splitlines()[1])
    assert second["clarify"]["question"] == "Who do you mean by 'her'?"


def test_context_links_pronouns_across_lines(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    _stdin(monkeypatch, b"find Mary\ngive her the apple\n")
    parse_command.run(_args(jsonl=True, context=True), load=lambda a: TableParser())
    second = json.loads(capsys.readouterr().out.splitlines()[1])
    assert second["frames"][0]["goal"] == "mary"


def test_without_jsonl_stdin_gives_one_json_list(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    _stdin(monkeypatch, b"bring me a coke\nfind Mary\n")
    parse_command.run(_args(), load=lambda a: TableParser())
    assert [r["text"] for r in json.loads(capsys.readouterr().out)] == ["bring me a coke",
                                                                        "find Mary"]


def test_missing_models_print_a_json_error_and_exit_2(
    capsys: pytest.CaptureFixture[str], tmp_path: object
) -> None:
    status = main(["parse", "--models", str(tmp_path), "bring me a coke"])
    data = json.loads(capsys.readouterr().out)
    assert status == 2 and "models missing" in data["error"]


def test_a_bad_world_file_prints_a_json_error_and_exit_2(
    capsys: pytest.CaptureFixture[str], tmp_path: object
) -> None:
    status = main(["parse", "--world", "/nonexistent/world.yaml", "bring me a coke"])
    data = json.loads(capsys.readouterr().out)
    assert status == 2 and data["error"]


def test_a_parser_that_cannot_load_still_answers_each_stdin_line(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], tmp_path: object
) -> None:
    _stdin(monkeypatch, b"bring me a coke\nfind Mary\n")
    status = main(["parse", "--jsonl", "--models", str(tmp_path)])
    lines = capsys.readouterr().out.splitlines()
    texts = [json.loads(x)["text"] for x in lines]
    assert status == 2 and texts == ["bring me a coke", "find Mary"]
