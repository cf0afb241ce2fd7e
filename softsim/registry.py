"""Registries: the named implementations of one extension point, each in a file of its own.

softsim has one registry per extension axis (obstacle shapes: :data:`softsim.obstacles.SHAPES`;
sensing modes: :data:`softsim.control.sensing.MODES`; shipped controllers:
:data:`softsim.control.controllers.SHIPPED`). A registry belongs to one package: every module of
that package whose name does not start with ``_`` is one entry, a class that registers itself with
``@REGISTRY.register`` and whose ``name`` is the module's own. The package's modules are imported
the first time the registry is asked, so a new shipped entry is one new file and nothing else: the
scenario loader, the MJCF builder, the checks, the Gymnasium observation and the docs' tables all
read the registry.

A user's entry lives outside softsim, in one file of its own: a scenario names it by import path,
``"module:Class"`` (``[control] sensing = "fibre_sensor:FibrePoints"``), which is imported from
beside the scenario file, the current folder or ``sys.path`` and registered under its ``name``.
Whatever the user's module raises on import becomes one :class:`PluginError` line naming the
entry, its kind and the exception (the traceback in ``detail``, for ``--verbose``).
"""

from __future__ import annotations

import importlib
import pkgutil
import re
import sys
import traceback
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Generic, TypeVar

from softsim.errors import InputError

IMPORT_PATH = re.compile(r"^[A-Za-z_]\w*(\.[A-Za-z_]\w*)*:[A-Za-z_]\w*(\.[A-Za-z_]\w*)*$")
"""``package.module:Class`` (a dotted module, a colon, a dotted attribute of it)."""
NAME = re.compile(r"^[a-z][a-z0-9_]*$")
"""A registered entry's ``name``: lower-case words joined by underscores (a TOML value)."""

T = TypeVar("T")


class PluginError(InputError):
    """A user's entry that cannot be imported or is not what its registry asks for.

    ``detail``: the user's traceback where the user's own code raised (``--verbose``).
    """

    detail: str | None = None


def is_import_path(name: str) -> bool:
    """Whether ``name`` has the form ``package.module:Class``."""
    return isinstance(name, str) and bool(IMPORT_PATH.match(name))


def describe_exception(exc: BaseException, who: str = "user code") -> str:
    """``raised KeyError: 'x'``, or ``called sys.exit(3)`` for a ``SystemExit``."""
    if isinstance(exc, SystemExit):
        return f"called sys.exit({exc.code!r}) ({who} must return, not exit)"
    text = str(exc).strip().replace("\n", "; ")
    return f"raised {type(exc).__name__}" + (f": {text}" if text else "")


@contextmanager
def search_path(folders: Iterable[str | Path]) -> Iterator[None]:
    """``folders`` in front of ``sys.path`` while a user's module is imported."""
    added = [str(f) for f in folders if str(f) not in sys.path]
    sys.path[:0] = added
    try:
        yield
    finally:
        for folder in added:
            if folder in sys.path:
                sys.path.remove(folder)


def load_object(
    path: str,
    search: Iterable[str | Path] = (),
    label: str = "entry",
    error: type[PluginError] = PluginError,
    passes: tuple[type[BaseException], ...] = (),
    who: str = "user code",
) -> object:
    """The object an import path ``package.module:Class`` names.

    ``search``: folders to look in first (e.g. the scenario file's); ``label``
    starts each message (``controller my_mod:Ctrl``); whatever the module raises on import or
    attribute access becomes one ``error``, except ``error`` itself, ``passes`` and Ctrl-C.
    """
    search = [str(s) for s in search]
    module_name, attr = path.split(":")
    doing = f"importing module {module_name}"
    try:
        with search_path(search):
            try:
                module = importlib.import_module(module_name)
            except ModuleNotFoundError as exc:
                named = exc.name is not None and (
                    exc.name == module_name or module_name.startswith(exc.name + ".")
                )
                if not named:
                    raise  # the module exists but imports something that does not
                raise error(
                    f"{label} {path}: no module named {exc.name!r} (looked on sys.path and in "
                    f"{', '.join(search) or 'no other folder'})"
                ) from None
        doing = f"reading {attr} from module {module_name}"
        obj: object = module
        for part in attr.split("."):
            if not hasattr(obj, part):
                raise error(f"{label} {path}: module {module_name} has no {attr!r}")
            obj = getattr(obj, part)
    except (error, KeyboardInterrupt, *passes):
        raise
    except BaseException as exc:  # the user's module raised (SystemExit included)
        failure = error(f"{label} {path}: {doing} {describe_exception(exc, who)}")
        failure.detail = "".join(traceback.format_exception(exc)).rstrip()
        raise failure from None
    return obj


class Registry(Generic[T]):
    """The entries of one extension axis, by name (module docstring).

    ``kind`` names the axis in messages (``"sensing mode"``), ``package`` is the package whose
    modules are the shipped entries and ``base`` the class every entry subclasses (set by the
    module that defines it: ``REGISTRY.base = TheBase``). Entries are ordered by their ``order``
    attribute (then name): the order of tables and of the docs.
    """

    def __init__(self, kind: str, package: str) -> None:
        self.kind = kind
        self.package = package
        self.base: type[T] | None = None
        self._entries: dict[str, type[T]] = {}
        self._loaded = False

    def register(self, cls: type[T]) -> type[T]:
        """Class decorator: add ``cls`` under its ``name`` (a shipped entry's is its module's)."""
        name = getattr(cls, "name", None)
        if not isinstance(name, str) or not NAME.match(name):
            raise PluginError(
                f"{self.kind} {cls.__module__}.{cls.__qualname__}: name: expected lower-case "
                f"words joined by underscores, got {name!r}"
            )
        if self.base is not None and not (isinstance(cls, type) and issubclass(cls, self.base)):
            raise PluginError(
                f"{self.kind} {name}: expected a subclass of "
                f"{self.base.__module__}.{self.base.__qualname__}, got {cls!r}"
            )
        shipped = cls.__module__.startswith(self.package + ".")
        if shipped and cls.__module__ != f"{self.package}.{name}":
            raise PluginError(
                f"{self.kind} {name}: a shipped entry lives in {self.package}.{name}, "
                f"not in {cls.__module__}"
            )
        known = self._entries.get(name)
        if known is not None and known.__qualname__ != cls.__qualname__:
            raise PluginError(
                f"{self.kind} {name}: already registered by {known.__module__}."
                f"{known.__qualname__}; expected a name of its own"
            )
        self._entries[name] = cls
        return cls

    def _load(self) -> None:
        """Import the package's modules (once): each registers its entry."""
        if self._loaded:
            return
        self._loaded = True
        package = importlib.import_module(self.package)
        for info in pkgutil.iter_modules(package.__path__):
            if not info.name.startswith("_"):
                importlib.import_module(f"{self.package}.{info.name}")

    def names(self) -> tuple[str, ...]:
        """Every registered name, shipped ones first in their ``order``."""
        self._load()
        ordered = sorted(
            self._entries.items(), key=lambda kv: (getattr(kv[1], "order", 100), kv[0])
        )
        return tuple(name for name, _ in ordered)

    def shipped(self) -> tuple[str, ...]:
        """The names of the entries that come with softsim (its package's modules)."""
        return tuple(
            n for n in self.names() if self._entries[n].__module__.startswith(self.package + ".")
        )

    def accepts(self, value: object) -> bool:
        """Whether ``value`` names an entry: a registered name or an import path."""
        return isinstance(value, str) and (value in self.names() or is_import_path(value))

    def expected(self) -> str:
        """What a value of this axis may be, for messages."""
        return f'one of {", ".join(self.names())} or an import path "module:Class"'

    def get(self, name: str, search: Iterable[str | Path] = ()) -> type[T]:
        """The entry ``name`` names: a registered name, or an import path (imported, checked
        against ``base`` and registered under its own ``name``)."""
        self._load()
        if isinstance(name, str) and name in self._entries:
            return self._entries[name]
        if not is_import_path(name):
            raise PluginError(f"{self.kind}: expected {self.expected()}, got {name!r}")
        cls = load_object(name, search, label=self.kind)
        if not isinstance(cls, type):
            raise PluginError(f"{self.kind} {name}: {name.partition(':')[2]} is not a class")
        if getattr(cls, "name", None) not in self._entries:
            self.register(cls)
        elif self._entries[cls.name] is not cls:
            raise PluginError(
                f"{self.kind} {name}: its name {cls.name!r} is already registered by "
                f"{self._entries[cls.name].__module__}; expected a name of its own"
            )
        return cls

    def __iter__(self) -> Iterator[type[T]]:
        return (self._entries[n] for n in self.names())
