"""The import rules of DESIGN.md: layers go one way, one owner per library."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("chatbot", "kb", "asp", "sim")
ALLOWED_LAYERS = {
    "chatbot": {"chatbot", "asp", "sim", "kb"},
    "asp": {"asp", "kb"},
    "sim": {"sim", "kb"},
    "kb": {"kb"},
}
# library -> path prefixes (relative to the repo) that may import it
LIBRARY_OWNERS = {
    "stanza": ("chatbot/nlu/",),
    "torch": ("chatbot/nlu/",),
    "clingo": ("asp/",),
    "pybullet": ("sim/",),
    "pybullet_data": ("sim/",),
    "textual": ("chatbot/app.py", "chatbot/tui/"),
    "rerun": ("chatbot/telemetry/",),
}


def imported_top_names(path: Path) -> set[str]:
    """Return the top-level module names a file imports (relative imports excluded)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.split(".")[0])
    return names


def package_files() -> list[Path]:
    return [p for pkg in PACKAGES for p in sorted((ROOT / pkg).rglob("*.py"))]


@pytest.mark.parametrize("path", package_files(), ids=lambda p: str(p.relative_to(ROOT)))
def test_imports_follow_the_layers(path: Path) -> None:
    package = path.relative_to(ROOT).parts[0]
    used = imported_top_names(path) & set(PACKAGES)
    assert used <= ALLOWED_LAYERS[package], f"{path} imports {used - ALLOWED_LAYERS[package]}"


@pytest.mark.parametrize("path", package_files(), ids=lambda p: str(p.relative_to(ROOT)))
def test_each_library_is_imported_only_by_its_owner(path: Path) -> None:
    relative = path.relative_to(ROOT).as_posix()
    for library in imported_top_names(path) & set(LIBRARY_OWNERS):
        owners = LIBRARY_OWNERS[library]
        assert relative.startswith(owners), f"{relative} imports {library}; only {owners} may"


def test_the_rule_checker_sees_relative_and_nested_imports(tmp_path: Path) -> None:
    sample = tmp_path / "sample.py"
    sample.write_text("import os.path\nfrom asp.planner import x\nfrom . import y\n")
    assert imported_top_names(sample) == {"os", "asp"}
