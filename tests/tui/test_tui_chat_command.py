"""`semplan chat`: its options, and starting without or with a backend factory."""

from __future__ import annotations

import argparse
import sys
import types
from datetime import datetime
from pathlib import Path

import pytest
from tui_scripted_backend import ScriptedBackend

from chatbot.cli import main
from chatbot.commands import chat
from chatbot.session import ChatBackend, RerunMode, RerunTarget
from kb.lock import TaskLock
from kb.world import default_world_path

NOW = datetime(2026, 1, 2, 3, 4, 5)


def namespace(**given: object) -> argparse.Namespace:
    defaults: dict[str, object] = {"world": None, "kb": None, "rerun": None, "speaker": None}
    return argparse.Namespace(**{**defaults, **given})


def test_no_world_means_the_shipped_default_house() -> None:
    assert chat.resolve_options(namespace(), {}, NOW).world == default_world_path()


def test_a_missing_world_file_is_refused(tmp_path: Path) -> None:
    with pytest.raises(chat.ChatOptionError, match="no world file"):
        chat.resolve_options(namespace(world=tmp_path / "none.yaml"), {}, NOW)


def test_by_default_each_session_is_recorded_under_xdg_state_home() -> None:
    rerun = chat.resolve_options(namespace(), {"XDG_STATE_HOME": "/st"}, NOW).rerun
    assert rerun == RerunTarget(
        RerunMode.SAVE, Path("/st/semplan/recordings/session-20260102-030405.rrd")
    )


def test_rerun_spawn_is_passed_on() -> None:
    rerun = chat.resolve_options(namespace(rerun="spawn"), {}, NOW).rerun
    assert rerun == RerunTarget(RerunMode.SPAWN)


def test_a_bad_rerun_option_is_refused() -> None:
    with pytest.raises(chat.ChatOptionError, match="spawn, off or save:PATH"):
        chat.resolve_options(namespace(rerun="live"), {}, NOW)


def test_the_speaker_is_taken_as_a_lower_case_id() -> None:
    assert chat.resolve_options(namespace(speaker=" Mary "), {}, NOW).speaker == "mary"


def test_a_speaker_that_is_no_id_is_refused() -> None:
    with pytest.raises(chat.ChatOptionError, match="person's id"):
        chat.resolve_options(namespace(speaker="Mary Ann"), {}, NOW)


def test_the_recordings_folder_is_made_when_missing(tmp_path: Path) -> None:
    target = RerunTarget(RerunMode.SAVE, tmp_path / "a" / "b" / "s.rrd")
    chat.prepare_recording(target)
    assert (tmp_path / "a" / "b").is_dir()


def test_without_a_backend_module_chat_says_so_and_exits_2(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    monkeypatch.setitem(sys.modules, "chatbot.backend", None)
    assert main(["chat", "--kb", str(tmp_path / "kb.sqlite"), "--rerun", "off"]) == 2
    assert "no chat backend yet" in capsys.readouterr().err


def fake_backend_module(make_backend: object) -> types.ModuleType:
    module = types.ModuleType("chatbot.backend")
    module.make_backend = make_backend  # type: ignore[attr-defined]
    return module


def test_the_backend_factory_gets_the_resolved_options(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    seen: list[argparse.Namespace] = []
    backend = ScriptedBackend()

    def make_backend(args: argparse.Namespace) -> ChatBackend:
        seen.append(args)
        return backend

    ran: list[tuple[ChatBackend, RerunTarget]] = []
    monkeypatch.setitem(sys.modules, "chatbot.backend", fake_backend_module(make_backend))
    monkeypatch.setattr(chat, "run_app", lambda b, r: ran.append((b, r)) or 0)
    kb = str(tmp_path / "kb.sqlite")
    assert main(["chat", "--kb", kb, "--rerun", "off", "--speaker", "Jamie"]) == 0
    assert (seen[0].world, seen[0].speaker, seen[0].rerun) == (
        default_world_path(),
        "jamie",
        RerunTarget(RerunMode.OFF),
    )
    assert ran == [(backend, RerunTarget(RerunMode.OFF))]


def test_a_knowledge_base_another_process_holds_is_said_before_the_chat_opens(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    made: list[argparse.Namespace] = []
    monkeypatch.setitem(sys.modules, "chatbot.backend", fake_backend_module(made.append))
    kb = tmp_path / "kb.sqlite"
    other = TaskLock(kb)  # as another chat holds it: the lock is per open file
    other.acquire()
    try:
        assert main(["chat", "--kb", str(kb), "--rerun", "off"]) == 2
    finally:
        other.release()
    assert "is in use by" in capsys.readouterr().err and not made


def test_a_backend_that_fails_to_start_is_a_message_not_a_traceback(
    monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    def make_backend(args: argparse.Namespace) -> ChatBackend:
        raise ValueError("line 3: unknown room 'attic'")

    monkeypatch.setitem(sys.modules, "chatbot.backend", fake_backend_module(make_backend))
    assert main(["chat", "--kb", str(tmp_path / "kb.sqlite"), "--rerun", "off"]) == 2
    assert "cannot start the session: line 3: unknown room 'attic'" in capsys.readouterr().err


def test_on_exit_the_recording_is_named_when_it_was_written(tmp_path: Path) -> None:
    path = tmp_path / "s.rrd"
    path.write_bytes(b"")
    note = chat.recording_note(RerunTarget(RerunMode.SAVE, path))
    assert note == f"The session's rerun recording: {path}"


def test_on_exit_a_missing_recording_is_said(tmp_path: Path) -> None:
    note = chat.recording_note(RerunTarget(RerunMode.SAVE, tmp_path / "s.rrd"))
    assert note.startswith("No rerun recording was written")
