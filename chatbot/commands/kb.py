"""`semplan kb show|reset`: look at or start afresh what the robot knows."""

from __future__ import annotations

import argparse
import json
import sqlite3
import sys
from pathlib import Path
from typing import Any

from kb.describe import describe, snapshot_json
from kb.fileguard import is_new
from kb.store import Access, KnowledgeBase, default_kb_path
from kb.world import WorldSpec, load_world

EXIT_ERROR = 2


def register(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "kb",
        help="show or reset what the robot knows",
        description="Show or reset the robot's knowledge base (beliefs and assumptions).",
    )
    parser.set_defaults(run=lambda _args: _usage(parser))
    actions = parser.add_subparsers(dest="kb_action", metavar="ACTION")

    show = actions.add_parser(
        "show",
        help="list entities, beliefs (seen) and assumptions (told, guessed), recent changes",
        description="List what the robot knows. A new, empty KB is first seeded from the world.",
    )
    _add_common(show, "the world to seed a new, empty KB from (default: the default house)")
    show.add_argument("--json", action="store_true", help="print JSON instead of a listing")
    show.add_argument(
        "--history", type=int, default=10, metavar="N", help="show the latest N changes (10)"
    )
    show.set_defaults(run=run_show)

    reset = actions.add_parser(
        "reset",
        help="wipe the KB and seed it from a world file",
        description=(
            "Wipe the knowledge base and seed it from a world file's house and knowledge."
            " A damaged KB file of semplan's, or one of another version, is started afresh;"
            " another program's file is refused and left as it is."
        ),
    )
    _add_common(reset, "the world to seed from (default: the default house)")
    reset.add_argument("--json", action="store_true", help="print a JSON summary")
    reset.set_defaults(run=run_reset)


def _add_common(parser: argparse.ArgumentParser, world_help: str) -> None:
    parser.add_argument(
        "--kb",
        type=Path,
        default=None,
        metavar="PATH",
        help="the KB file (default: $SEMPLAN_KB or $XDG_DATA_HOME/semplan/kb.sqlite)",
    )
    parser.add_argument("--world", type=Path, default=None, metavar="FILE", help=world_help)


def _usage(parser: argparse.ArgumentParser) -> int:
    parser.print_help(sys.stderr)
    return EXIT_ERROR


def run_show(args: argparse.Namespace) -> int:
    path: Path = args.kb or default_kb_path()
    try:
        # Read the world before touching the KB, so a bad world file writes nothing.
        world = load_world(args.world) if args.world or is_new(path) else None
        with _open_to_show(path) as kb:
            if kb.world_name is None:
                world = world or load_world(args.world)
                kb.reset(world)
                _note(f"the knowledge base {path} was empty: seeded it from world {world.name!r}")
            elif world is not None and args.world is not None:
                _note(f"{path} already holds world {kb.world_name!r}; `semplan kb reset` reseeds")
            snapshot, history = kb.snapshot(), kb.history(max(args.history, 0))
            world_name, grippers = kb.world_name, kb.grippers
    except (ValueError, sqlite3.Error, OSError) as error:  # WorldError, KnowledgeBaseError
        return _fail(error)
    if args.json:
        data = {"kb": str(path), "world": world_name, **snapshot_json(snapshot, history)}
        print(json.dumps(data, indent=2))
    else:
        print(f"Knowledge base {path} (world {world_name!r})")
        print(describe(snapshot, history, grippers))
    return 0


def _open_to_show(path: Path) -> KnowledgeBase:
    """Return the KB opened to read (alongside a running task), or held to seed it."""
    if not is_new(path):
        kb = KnowledgeBase(path, access=Access.READ)
        if kb.world_name is not None:
            return kb
        kb.close()
    # Only a new KB (or one made but never seeded) is written: hold it, so a task that
    # seeds it at the same moment is waited for (then the KB is seeded and shown).
    return KnowledgeBase(path, exclusive=True)


def run_reset(args: argparse.Namespace) -> int:
    path: Path = args.kb or default_kb_path()
    try:
        world = load_world(args.world)
        # REBUILD also starts afresh a damaged file of ours or one of another version
        # (the person asked for it); another program's file is still refused untouched,
        # and a KB held by a running task is waited for, then refused.
        with KnowledgeBase(path, access=Access.REBUILD) as kb:
            kb.reset(world)
            summary = _summary(path, world, kb)
    except (ValueError, sqlite3.Error, OSError) as error:  # WorldError, KnowledgeBaseError
        return _fail(error)
    if args.json:
        print(json.dumps(summary))
    else:
        print(
            f"Reset {path} from world {world.name!r}: {summary['entities']} entities, "
            f"{summary['beliefs']} beliefs, {summary['assumptions']} assumptions"
        )
    return 0


def _summary(path: Path, world: WorldSpec, kb: KnowledgeBase) -> dict[str, Any]:
    snapshot = kb.snapshot()
    return {
        "kb": str(path),
        "world": world.name,
        "entities": len(snapshot.entities),
        "beliefs": len(snapshot.beliefs),
        "assumptions": len(snapshot.assumptions),
    }


def _note(message: str) -> None:
    print(f"semplan kb: {message}", file=sys.stderr)


def _fail(error: Exception) -> int:
    print(f"semplan kb: {error}", file=sys.stderr)
    return EXIT_ERROR
