"""The ``softsim`` command line: discovers sub-commands in :mod:`softsim.commands`."""

from __future__ import annotations

import argparse
import importlib
import os
import pkgutil
import sys
from collections.abc import Sequence

import softsim.commands
from softsim import __version__
from softsim.errors import SoftsimError


def build_parser() -> argparse.ArgumentParser:
    """Parser with every sub-command found in :mod:`softsim.commands`."""
    parser = argparse.ArgumentParser(
        prog="softsim",
        description="MuJoCo testbed for tendon-driven soft manipulators (SI units in files, "
        "mm/deg in printed tables).",
    )
    parser.add_argument("--version", action="version", version=f"softsim {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for info in sorted(pkgutil.iter_modules(softsim.commands.__path__), key=lambda m: m.name):
        module = importlib.import_module(f"softsim.commands.{info.name}")
        register = getattr(module, "register", None)
        if register is not None:
            register(sub)
    return parser


def _choices(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    for action in parser._actions:  # argparse keeps sub-parsers only here
        if isinstance(action, argparse._SubParsersAction):
            return dict(action.choices)
    return {}


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the console script; returns the process exit code."""
    os.environ.setdefault("MUJOCO_GL", "egl")
    parser = build_parser()
    args = parser.parse_args(argv)
    func = getattr(args, "func", None)
    if func is None:
        if args.command is None and "run" in _choices(parser):
            return main(["run"])
        parser.print_help()
        return 2
    try:
        return int(func(args) or 0)
    except SoftsimError as exc:
        print(f"softsim {args.command}: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
