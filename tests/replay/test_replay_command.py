"""`semplan replay`: one line per transcript, the closing tally, the exit status."""

from __future__ import annotations

from pathlib import Path

import pytest

from chatbot.cli import main


def test_a_failing_transcript_is_reported_and_the_exit_status_is_one(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    transcript = tmp_path / "wrong.yaml"
    transcript.write_text(
        "name: expects what cannot happen\n"
        "turns:\n  - user: bring me a unicorn\n    robot: '(?i)on my way'\n",
        encoding="utf-8",
    )
    status = main(["replay", str(transcript)])
    out = capsys.readouterr().out.splitlines()
    assert status == 1
    assert out[0].startswith("FAIL wrong.yaml")
    assert out[-1] == "0 passed, 1 failed"


def test_a_transcript_that_does_not_parse_names_its_file_and_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    transcript = tmp_path / "broken.yaml"
    transcript.write_text("turns:\n  - usr: hello\n", encoding="utf-8")
    assert main(["replay", str(transcript)]) == 2  # bad input, said before anything runs
    out = capsys.readouterr().out
    assert f"{transcript}:2: unknown key 'usr'" in out
    assert out.splitlines()[-1] == "0 passed, 1 failed"


def test_an_unreadable_file_is_said_without_loading_the_models(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    def no_models(_folder: object = None) -> None:
        raise AssertionError("the models were loaded for a file that cannot be read")

    monkeypatch.setattr("chatbot.nlu.pipeline.load_parser", no_models)
    missing = tmp_path / "missing.yaml"
    assert main(["replay", str(missing)]) == 2
    assert "FAIL missing.yaml: cannot be read" in capsys.readouterr().out


def test_a_transcript_that_crashes_the_replay_fails_and_the_rest_still_run(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    for name in ("crashes", "after"):
        (tmp_path / f"{name}.yaml").write_text(
            f"name: {name}\nturns:\n  - user: hello\n", encoding="utf-8")
    import chatbot.commands.replay as command

    def replay(path: Path, parser: object, host: str = "process") -> object:
        if path.stem == "crashes":
            raise ValueError("choices must differ")
        return command.ReplayResult(path.stem, path)

    monkeypatch.setattr(command, "replay", replay)
    monkeypatch.setattr("chatbot.nlu.pipeline.load_parser", lambda models=None: object())
    status = main(["replay", str(tmp_path / "crashes.yaml"), str(tmp_path / "after.yaml")])
    out = capsys.readouterr().out.splitlines()
    assert status == 1 and out[0].startswith("FAIL crashes.yaml")
    assert "choices must differ" in out[0]
    assert out[-1] == "1 passed, 1 failed"
