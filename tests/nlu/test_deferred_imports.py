"""A deferred module costs nothing until used, and is the real module once it is."""

from __future__ import annotations

import inspect
import subprocess
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

from chatbot.nlu.deferred_imports import PARSER_DEFERRED, defer_imports, is_deferred

PACKAGE = "deferral_probe_pkg"


@pytest.fixture
def probe(tmp_path: Path) -> Iterator[Path]:
    """A package whose module ``heavy`` and subpackage ``graphs`` count their bodies' runs."""
    package = tmp_path / PACKAGE
    package.mkdir()
    (package / "__init__.py").write_text("")
    # its submodule reads a name the package makes first, as networkx's do
    graphs = package / "graphs"
    graphs.mkdir()
    (graphs / "__init__.py").write_text(
        "import builtins\n"
        "builtins.deferral_probe_runs = getattr(builtins, 'deferral_probe_runs', 0) + 1\n"
        "NAME = 'probe'\n"
        "from .draw import LOUD\n"
    )
    (graphs / "draw.py").write_text(
        "import deferral_probe_pkg.graphs as graphs\n\nLOUD = graphs.NAME.upper()\n"
    )
    (package / "heavy.py").write_text(
        "import builtins\n"
        "builtins.deferral_probe_runs = getattr(builtins, 'deferral_probe_runs', 0) + 1\n"
        "from .light import VALUE\n"
        "ANSWER = VALUE * 2\n"
    )
    (package / "light.py").write_text("VALUE = 21\n")
    sys.path.insert(0, str(tmp_path))
    try:
        yield package
    finally:
        sys.path.remove(str(tmp_path))
        for name in [n for n in sys.modules if n.split(".")[0] == PACKAGE]:
            del sys.modules[name]
        import builtins

        vars(builtins).pop("deferral_probe_runs", None)


def _runs() -> int:
    import builtins

    return int(getattr(builtins, "deferral_probe_runs", 0))


def test_a_deferred_module_runs_its_body_on_first_use_only(probe: Path) -> None:
    assert defer_imports([f"{PACKAGE}.heavy"]) == (f"{PACKAGE}.heavy",)
    from deferral_probe_pkg import heavy

    assert _runs() == 0 and is_deferred(f"{PACKAGE}.heavy")
    assert heavy.ANSWER == 42  # relative imports inside it work: it knows its package
    assert heavy.ANSWER == 42 and _runs() == 1 and not is_deferred(f"{PACKAGE}.heavy")


def test_asking_inspect_about_a_deferred_module_does_not_run_it(probe: Path) -> None:
    # torch's own import asks inspect.getmodule, which reads every module's __file__
    defer_imports([f"{PACKAGE}.heavy"])
    inspect.getmodule(test_asking_inspect_about_a_deferred_module_does_not_run_it)
    assert Path(sys.modules[f"{PACKAGE}.heavy"].__file__ or "") == probe / "heavy.py"
    assert _runs() == 0


def test_a_submodule_imported_first_finds_its_deferred_package_run_once(probe: Path) -> None:
    defer_imports([f"{PACKAGE}.graphs"])
    import deferral_probe_pkg.graphs.draw as draw

    graphs = sys.modules[f"{PACKAGE}.graphs"]
    assert draw.LOUD == "PROBE" and graphs.LOUD == "PROBE" and _runs() == 1
    assert graphs.draw is draw is sys.modules[f"{PACKAGE}.graphs.draw"]  # one module, not two


def test_nothing_is_deferred_once_its_package_has_run(probe: Path) -> None:
    import deferral_probe_pkg  # noqa: F401

    assert defer_imports([f"{PACKAGE}.heavy"]) == ()
    assert f"{PACKAGE}.heavy" not in sys.modules


def test_a_module_that_is_not_installed_is_left_alone() -> None:
    assert defer_imports(["no_such_module_here", "no_such_package_here.sub"]) == ()
    assert "no_such_module_here" not in sys.modules


LOAD_AND_PARSE = """
import sys
from chatbot.nlu.deferred_imports import PARSER_DEFERRED, defer_imports, is_deferred
if sys.argv[1] == "deferred":
    assert defer_imports(PARSER_DEFERRED) == PARSER_DEFERRED
from chatbot.nlu.pipeline import load_parser
parser = load_parser()
texts = ["bring me a coke", "Grasp a cup. Go to the living room and give it to her.",
         "could you put two apples on the kitchen table, then find Mary?"]
for text in texts:
    print(repr(parser.parse(text)))
print("still deferred:", [name for name in PARSER_DEFERRED if is_deferred(name)])
import torch._dynamo  # needs torch's primitives first, as in torch's own import order
"""


def test_the_parser_runs_no_deferred_module_parses_the_same_and_dynamo_still_imports(
) -> None:
    # fresh interpreters: this one may have imported torch already
    def run(mode: str) -> list[str]:
        done = subprocess.run(
            [sys.executable, "-c", LOAD_AND_PARSE, mode],
            capture_output=True, text=True, timeout=300, check=True,
        )
        return done.stdout.splitlines()

    deferred, plain = run("deferred"), run("plain")
    assert deferred[-1] == f"still deferred: {list(PARSER_DEFERRED)}"
    assert deferred[:-1] == plain[:-1]
