"""Deprecated names kept as thin aliases, each warning once per use with its new name and why.

A module lists its old names in a dict and sets ``__getattr__ = aliases(__name__, {...})``:
Python calls it only for names the module does not define, so the new names cost nothing.
"""

from __future__ import annotations

import importlib
import warnings
from collections.abc import Callable, Mapping


def aliases(
    module: str, old: Mapping[str, tuple[Callable[[], object], str]]
) -> Callable[[str], object]:
    """A module ``__getattr__`` that returns ``old[name][0]()`` with a :class:`DeprecationWarning`
    saying ``old[name][1]`` (the new name and why); any other name is an ``AttributeError``."""

    def module_getattr(name: str) -> object:
        if name not in old:
            raise AttributeError(f"module {module!r} has no attribute {name!r}")
        get, why = old[name]
        warnings.warn(f"{module}.{name} is deprecated: {why}", DeprecationWarning, stacklevel=2)
        return get()

    return module_getattr


def moved(module: str, new: str) -> Callable[[str], object]:
    """A module ``__getattr__`` for a module that moved to ``new``: every name is looked up there,
    with a :class:`DeprecationWarning` naming the new module."""

    def module_getattr(name: str) -> object:
        target = importlib.import_module(new)
        if not hasattr(target, name) or name.startswith("__"):
            raise AttributeError(f"module {module!r} has no attribute {name!r}")
        warnings.warn(f"{module} moved to {new}", DeprecationWarning, stacklevel=2)
        return getattr(target, name)

    return module_getattr
