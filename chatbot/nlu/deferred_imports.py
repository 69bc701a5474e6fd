"""Modules the parser's process imports only when something uses them.

``import stanza`` imports torch, and torch's ``__init__`` imports two things eager CPU
inference never runs: its Python meta kernels (``torch._meta_registrations``, which
pulls in ``torch._prims``, ``torch._refs`` and ``torch._decomp``, for fake tensors and
compiling) and ``torch.export``. stanza itself imports networkx for graphs our pipeline
never draws, requests for downloads it never makes (``download_method=None``) and emoji
for a language-id processor it does not load. Together they were 0.6-0.9 s of CPU of
the parser's 2.1-2.9 s start (``-X importtime``, cProfile; 1,800 modules down to 1,360).

Each is put in ``sys.modules`` as a module whose body has not run: its name, file and
path are set, so importing it or asking ``inspect`` about it costs nothing, and the first
attribute it lacks runs the real body in place; a submodule imported first finds its
package run first, as a plain import would. Code that does use one gets the real module,
a little later. Only the parser's own process does this (chatbot/nlu/pipeline.py
``_serve_parses``): it imports torch and stanza and nothing else that could care.
"""

from __future__ import annotations

import importlib.abc
import importlib.machinery
import importlib.util
import sys
import types
from collections.abc import Iterable
from typing import Any

PARSER_DEFERRED = (
    "torch._meta_registrations", "torch.export", "networkx", "requests", "emoji"
)
"""Checked against torch 2.13 and stanza 1.15 (pinned): the same parses of 721 dev
commands with and without deferring, and none of them is run by a load and parse.
Each further part of torch tried alone (torch.nested, torch.distributions, torch.masked,
torch.quantization) saved under 0.05 s, and together they break torch's own import
order (a circular import in torch._logging), so torch stops at these two."""

RUN_FIRST = {"torch.utils._content_store": ("torch._meta_registrations",)}
"""Deferred modules that must run before a module is imported, as in the usual order.

torch imports its primitives (torch._prims) through its meta kernels, before
torch.utils._content_store, which imports them and is imported by them: the other way
round the cycle fails, and with it ``import torch._dynamo`` (compile, export)."""


class DeferredModule(types.ModuleType):
    """A module whose body runs on the first attribute it does not have yet."""

    def __getattr__(self, name: str) -> Any:
        _run_body(self)
        return getattr(self, name)


def _run_body(module: types.ModuleType) -> None:
    """Run a deferred module's body in place, as its import would have."""
    spec = module.__spec__
    assert spec is not None and spec.loader is not None
    # an ordinary module from here on, so that its own body reads it as one
    object.__setattr__(module, "__class__", types.ModuleType)
    try:
        spec.loader.exec_module(module)
    except BaseException:
        sys.modules.pop(spec.name, None)  # as a failed import leaves it
        raise


class _RunFirst(importlib.abc.MetaPathFinder):
    """Run a deferred package's body before one of its submodules is imported, and the
    modules of RUN_FIRST before theirs.

    ``import networkx.algorithms`` with networkx still deferred would run the submodule
    before its package, which no plain import does (networkx's submodules then read
    names their package has not made yet). The import system takes the package from
    sys.modules without asking anyone, so this finder, first in ``sys.meta_path``, is
    where the package's body can still run first.
    """

    def find_spec(
        self, fullname: str, path: Any = None, target: Any = None
    ) -> importlib.machinery.ModuleSpec | None:
        for first in RUN_FIRST.get(fullname, ()):
            if is_deferred(first):
                _run_body(sys.modules[first])
        package = fullname.rpartition(".")[0]
        if not package or not is_deferred(package):
            return None
        _run_body(sys.modules[package])
        if fullname not in sys.modules:
            return None  # the package did not import it: the usual finders do now
        # The package's body imported it: hand over that module, not a second copy
        # (the import system takes a spec for a name in sys.modules as the module's own
        # and would run it again, so the name leaves sys.modules until it is handed over).
        module = sys.modules.pop(fullname)
        return importlib.util.spec_from_loader(fullname, _Imported(module))


class _Imported(importlib.abc.Loader):
    """The loader of a module that is already imported: it hands it over as it is."""

    def __init__(self, module: types.ModuleType) -> None:
        self._module = module
        self._spec = module.__spec__

    def create_module(self, spec: importlib.machinery.ModuleSpec) -> types.ModuleType:
        return self._module

    def exec_module(self, module: types.ModuleType) -> None:
        module.__spec__ = self._spec  # the import system set the handing-over one


def defer_imports(names: Iterable[str]) -> tuple[str, ...]:
    """Put off each module of ``names`` that is not imported yet; return those put off.

    A submodule is put off only while its top package is not imported either: once the
    package has run, whatever it imports has run too.
    """
    deferred = []
    for name in names:
        if name in sys.modules or name.split(".")[0] in sys.modules:
            continue
        spec = _find_without_importing(name)
        if spec is None or spec.loader is None:
            continue  # not installed: nothing to put off
        module = importlib.util.module_from_spec(spec)
        module.__class__ = DeferredModule
        sys.modules[name] = module
        deferred.append(name)
    if deferred and not any(isinstance(f, _RunFirst) for f in sys.meta_path):
        sys.meta_path.insert(0, _RunFirst())
    return tuple(deferred)


def is_deferred(name: str) -> bool:
    """Return whether ``name`` is still a module whose body has not run."""
    return type(sys.modules.get(name)) is DeferredModule


def _find_without_importing(name: str) -> importlib.machinery.ModuleSpec | None:
    """Return the spec of ``name`` without running any package on its way.

    importlib.util.find_spec imports the parents of a dotted name; here the parents'
    folders are walked instead.
    """
    top, *middle = name.split(".")
    spec = importlib.util.find_spec(top)
    if not middle or spec is None:
        return spec
    paths = list(spec.submodule_search_locations or ())
    for part in middle[:-1]:
        paths = [f"{path}/{part}" for path in paths]
    return importlib.machinery.PathFinder.find_spec(name, paths)
