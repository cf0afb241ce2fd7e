"""``softsim list``: the shipped scenarios, one line each."""

from __future__ import annotations

import argparse


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add the ``list`` sub-command."""
    p = subparsers.add_parser(
        "list",
        help="list the shipped scenarios",
        description="Show the scenarios in scenarios/ with their one-line descriptions; run one "
        "with `softsim run NAME`.",
    )
    p.set_defaults(func=handle)


def handle(args: argparse.Namespace) -> int:
    """Handler: one line per scenario file; a file that does not validate says why."""
    from softsim import scenario as scenario_module

    files = scenario_module.shipped()
    if not files:
        print(f"no scenarios in {scenario_module.SCENARIO_DIR}")
        return 1
    width = max(len(f.stem) for f in files)
    bad = 0
    for f in files:
        try:
            text = scenario_module.load(f).description
        except scenario_module.ScenarioError as exc:
            text, bad = f"(invalid: {exc})", bad + 1
        print(f"{f.stem:<{width}}  {text}")
    return 1 if bad else 0
