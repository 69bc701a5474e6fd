"""`semplan chat`: talk to the simulated robot in a terminal chat (the README's first step).

The options are checked and normalised here, then handed to the backend factory
``chatbot.backend.make_backend(args)`` as the same Namespace, with
``world: Path``, ``kb: Path | None``, ``rerun: RerunTarget`` and ``speaker: str | None``.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Callable, Mapping
from datetime import datetime
from pathlib import Path
from typing import Any

from chatbot.session import (
    ChatBackend,
    RerunMode,
    RerunTarget,
    default_recordings_dir,
    default_state_dir,
    describe_error,
    parse_rerun_option,
    session_recording_target,
)
from kb.facts import check_id

SHUTDOWN_TIMEOUT_S = 5.0


class ChatOptionError(ValueError):
    """An option of `semplan chat` that cannot be used, said for a person."""


def register(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "chat",
        help="talk to the robot in a terminal chat",
        description="Talk to the simulated robot: type commands, answer its questions, "
        "watch its plan. Works offline with the shipped models.",
    )
    parser.add_argument(
        "--world", type=Path, metavar="FILE", help="world file (default: the default house)"
    )
    parser.add_argument(
        "--kb",
        type=Path,
        metavar="PATH",
        help="knowledge store kept between sessions (default: $SEMPLAN_KB or "
        "$XDG_DATA_HOME/semplan/kb.sqlite; it is reset when the world changes)",
    )
    parser.add_argument(
        "--models", type=Path, metavar="DIR", help="stanza models folder (default: shipped)"
    )
    parser.add_argument(
        "--rerun",
        metavar="spawn|save:PATH|off",
        help="rerun stream: a live viewer, a .rrd file, or none (default: one recording per "
        "session in $XDG_STATE_HOME/semplan/recordings, here "
        f"{default_recordings_dir(os.environ)})",
    )
    parser.add_argument(
        "--speaker", metavar="NAME", help="who is talking to the robot (default: the world's)"
    )
    parser.set_defaults(run=run_chat)


def resolve_options(
    args: argparse.Namespace, environ: Mapping[str, str], now: datetime
) -> argparse.Namespace:
    """Return ``args`` with world, rerun and speaker made concrete; ChatOptionError if bad."""
    from kb.world import default_world_path  # loaded on use: `semplan --help` stays light

    world = default_world_path() if args.world is None else args.world.expanduser()
    if not world.is_file():
        raise ChatOptionError(f"there is no world file at {world}")
    check_world(world)
    try:
        rerun = (
            session_recording_target(environ, now)
            if args.rerun is None
            else parse_rerun_option(args.rerun)
        )
    except ValueError as error:
        raise ChatOptionError(str(error)) from None
    speaker = None if args.speaker is None else args.speaker.strip().lower()
    if speaker is not None:
        try:
            check_id(speaker)
        except ValueError:
            raise ChatOptionError(
                f"--speaker takes a person's id, like jamie, not {args.speaker!r}"
            ) from None
    kb = None if args.kb is None else args.kb.expanduser()
    return argparse.Namespace(
        **{**vars(args), "world": world, "rerun": rerun, "speaker": speaker, "kb": kb}
    )


def check_world(path: Path) -> None:
    """Read the world file once before the chat starts; ChatOptionError (file:line) if bad.

    A chat that opened on a world it cannot use would only say so inside the screen and
    wait; a person who mistyped the file is better told at once, with the line.
    """
    from kb.world import load_world
    from kb.worldspec import WorldError
    from sim.layout import SimError, check_buildable

    try:
        world = load_world(path)
    except WorldError as error:
        raise ChatOptionError(str(error)) from None
    # The file reads, but the chat is for the simulated robot: a house it cannot build
    # would only be said inside the screen, after the simulator had started and failed.
    if not world.geometry:
        raise ChatOptionError(
            f"{path}: this world is for planning alone (its rooms, doors and furniture have "
            "no places); the chat's simulator needs them (`semplan plan --world` takes it)"
        )
    try:
        check_buildable(world)
    except SimError as error:
        raise ChatOptionError(f"{path}: the simulator cannot build this house: {error}") from None


def check_kb_free(path: Path | None) -> None:
    """ChatOptionError if another process holds the KB (another chat, a `semplan run`).

    The chat holds its KB from the start; told so inside the screen, a person could only
    quit. Taken and given back at once: the session takes it for good once it opens.
    """
    from kb.errors import KnowledgeBaseError
    from kb.lock import TaskLock
    from kb.store import default_kb_path

    path = default_kb_path() if path is None else path
    if str(path) == ":memory:" or not path.parent.is_dir():
        return  # nothing to share yet: the session makes the folder and the file
    lock = TaskLock(path)
    try:
        lock.acquire()
    except KnowledgeBaseError as error:
        raise ChatOptionError(str(error)) from None
    lock.release()


def prepare_recording(target: RerunTarget) -> None:
    """Create the folder a recording goes to; ChatOptionError if it cannot be made."""
    if target.mode is RerunMode.SAVE and target.path is not None:
        try:
            target.path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as error:
            raise ChatOptionError(
                f"cannot make the recordings folder {target.path.parent}: {error.strerror or error}"
            ) from None


def load_backend_factory() -> Callable[[argparse.Namespace], ChatBackend]:
    """Return chatbot.backend.make_backend; ChatOptionError if this build lacks it."""
    try:
        from chatbot.backend import make_backend
    except ModuleNotFoundError as error:
        if error.name == "chatbot.backend":
            raise ChatOptionError(
                "this build has no chat backend yet (chatbot/backend.py with make_backend); "
                "the headless commands (parse, plan, run) may work"
            ) from None
        raise ChatOptionError(f"cannot start: the module {error.name} is missing") from None
    except ImportError as error:
        raise ChatOptionError(f"cannot start: {describe_error(error)}") from None
    factory: Callable[[argparse.Namespace], ChatBackend] = make_backend
    return factory


def run_chat(args: argparse.Namespace) -> int:
    try:
        options = resolve_options(args, os.environ, datetime.now())
        check_kb_free(options.kb)
        make_backend = load_backend_factory()
        prepare_recording(options.rerun)
    except ChatOptionError as error:
        print(f"semplan chat: {error}", file=sys.stderr)
        return 2
    try:
        backend = make_backend(options)
    except Exception as error:  # a person gets the reason, not a traceback
        print(f"semplan chat: cannot start the session: {describe_error(error)}", file=sys.stderr)
        return 2
    return run_app(backend, options.rerun)


def run_app(backend: ChatBackend, rerun: RerunTarget) -> int:
    """Run the chat in this terminal until the person quits; say where the recording is."""
    from chatbot.app import make_app  # Textual loads only for the chat

    app = make_app(
        backend, shutdown_timeout_s=SHUTDOWN_TIMEOUT_S, state_dir=default_state_dir(os.environ)
    )
    try:
        app.run()
    finally:
        app.shutdown_backend()
    if not app.shutdown_clean:
        print(
            "semplan chat: the robot did not shut down cleanly; the KB may lack the last step",
            file=sys.stderr,
        )
    print(recording_note(rerun))
    return app.return_code or 0


def recording_note(rerun: RerunTarget) -> str:
    """Return the line printed on exit about the session's rerun recording."""
    if rerun.mode is RerunMode.SAVE and rerun.path is not None:
        if rerun.path.exists():
            return f"The session's rerun recording: {rerun.path}"
        return f"No rerun recording was written (it would be {rerun.path})."
    if rerun.mode is RerunMode.SPAWN:
        return "The session streamed to a live rerun viewer; nothing was saved."
    return "rerun was off for this session."
