"""Write the README's result tables from the files the benchmarks wrote, never by hand.

Every block of ``README.md`` between ``<!-- results: NAME -->`` and ``<!-- /results -->`` is
replaced by a table taken from ``benchmarks/results/``: the table under a heading of the file the
benchmark wrote, with the columns and rows the block keeps, and a line naming the file, the
command that makes it and the machine it ran on. A figure in those blocks is therefore always the
benchmark's own, and a test (``tests/test_docs.py``) fails when a block and its file disagree.

Run: ``.venv/bin/python benchmarks/readme_tables.py`` (rewrites README.md), ``--check`` (exit 1 and
name the stale blocks instead of writing).
"""

from __future__ import annotations

import argparse
import re
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from softsim.atomic import write_text

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
README = ROOT / "README.md"
BLOCK = re.compile(r"(<!-- results: (\w+) -->\n)(.*?)(<!-- /results -->)", re.S)
MACHINE = re.compile(r"(?:Machine: | on )(.+?, \d+ cores?)")

Row = dict[str, str]


@dataclass(frozen=True)
class Block:
    """One README table: which file and heading, which columns and rows, made by which command."""

    file: str
    heading: str
    command: str
    columns: tuple[str, ...] = ()
    keep: Callable[[Row], bool] | None = None
    note: str = ""
    line: str = ""
    """A regular expression: the first line of the file it matches is copied under the table."""


BLOCKS = {
    "refinement": Block(
        "physics_refinement_frequencies.md",
        "Refinement of the rod (reference case, tip in mm)",
        "benchmarks/physics.py --section refinement --section frequencies",
        columns=(
            "routing",
            "links",
            "tip shift from the previous (mm)",
            "distance from the limit (mm)",
            "arm RTF",
        ),
        keep=lambda r: r["links"] in ("1", "2"),
        note="Segment-2 tendon at 40 N, gravity across; limit extrapolated as 1/m^2; arm RTF: "
        "the arm alone's real-time factor.",
    ),
    "frequencies": Block(
        "physics_refinement_frequencies.md",
        "Frequencies and damping (undamped model, base fixed, no gravity)",
        "benchmarks/physics.py --section refinement --section frequencies",
        columns=("mode", "frequency (Hz)", "beam theory (Hz)", "error", "zeta"),
        keep=lambda r: r["links"] == "1",
        note="Beam theory from `tests/beam.py`; zeta at `damping_ratio` = 0.2.",
    ),
    "dynamics": Block(
        "dynamics.md",
        "The default arm against the rod, per step",
        "benchmarks/dynamics.py",
        columns=(
            "step (ms)",
            "tendon step (% L)",
            "release (% L)",
            "numerical zeta mode 1",
            "mode 2",
        ),
        keep=lambda r: r["step (ms)"] in ("10", "5 (auto)", "1"),
        note="Tip RMS over 1.5 s from `tests/rod_dynamics.py` (target 0.5% of L); zeta: "
        "numerical, undamped arm.",
    ),
    "sensing": Block(
        "ik_vs_physics.md",
        "Settled tip and shape error per controller",
        "benchmarks/ik_vs_physics.py --sensing shape,tip,tendons",
        columns=(
            "controller",
            "sensing",
            "gravity",
            "tip error median / p95 / max (mm)",
            "unstable",
        ),
        keep=lambda r: r["gravity"] == "on",
        note="The paper's 3 and 1,000 seeded targets on `paper_targets`, scored after a 2 s hold; "
        "gravity off in the file.",
    ),
    "real_robot": Block(
        "real_robot.md",
        "Tip RMSE against the peer",
        "benchmarks/real_robot.py",
        note="ftdcr_v4's motion capture (data/ftdcr_v4/); the peer's rows from its data README.",
    ),
    "run_loop": Block(
        "throughput.md",
        "The run loop against its physics (`softsim run`, one thread)",
        "benchmarks/throughput.py",
        note="Physics: MuJoCo's stepping calls alone (`report.json`'s `physics_realtime_factor`).",
    ),
    "profile": Block(
        "physics_profile.md",
        "Per-stage profile of a step, the baseline scene beside today's",
        "benchmarks/physics.py --section profile",
        keep=lambda r: r["stage"] == "**mj_step**",
        note="The pipe crossing's scene before issue 23 (`benchmarks/baseline/`) and today's.",
        line=r"^Whole step today / baseline: .*",
    ),
    "batch": Block(
        "throughput.md",
        "IK vs physics: process pool against the CPU batch",
        "benchmarks/throughput.py",
        note="258 runs: a pool of 2 processes against `--batch 43` (2 rollout threads).",
        line=r"^Speed-up .*",
    ),
}


def _cells(line: str) -> list[str]:
    return [c.strip() for c in line.strip().strip("|").split("|")]


def table(text: str, heading: str) -> tuple[list[str], list[list[str]]]:
    """Header and rows of the first markdown table after the heading ``heading``."""
    lines = text.splitlines()
    try:
        start = next(i for i, ln in enumerate(lines) if ln.lstrip("#").strip() == heading)
    except StopIteration:
        raise SystemExit(f"readme_tables: no heading {heading!r}") from None
    rows = []
    for ln in lines[start + 1 :]:
        if ln.startswith("#"):
            break
        if ln.startswith("|"):
            rows.append(_cells(ln))
        elif rows:
            break
    if len(rows) < 2:
        raise SystemExit(f"readme_tables: no table under {heading!r}")
    return rows[0], rows[2:]


def render(name: str, block: Block) -> str:
    """The markdown of one block: its table, then where it comes from."""
    path = RESULTS / block.file
    text = path.read_text(encoding="utf-8")
    header, rows = table(text, block.heading)
    cols = list(block.columns) or header
    missing = [c for c in cols if c not in header]
    if missing:
        raise SystemExit(f"readme_tables: {block.file} has no column {missing[0]!r} ({name})")
    index = [header.index(c) for c in cols]
    out = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for row in rows:
        if block.keep is None or block.keep(dict(zip(header, row, strict=False))):
            out.append("| " + " | ".join(row[i] for i in index) + " |")
    if block.line:
        copied = re.search(block.line, text, re.M)
        if copied is None:
            raise SystemExit(f"readme_tables: {block.file} has no line {block.line!r} ({name})")
        out += ["", copied.group(0)]
    found = MACHINE.search(text)
    machine = found.group(1) if found else "not named in the file"
    source = f"From [{block.file}](benchmarks/results/{block.file}) (`{block.command}`), {machine}."
    return "\n".join(out) + "\n\n" + (f"{block.note} " if block.note else "") + source + "\n"


def update(readme: str) -> tuple[str, list[str]]:
    """README text with every block rewritten, and the names of the blocks that changed."""
    changed: list[str] = []

    def one(match: re.Match[str]) -> str:
        name = match.group(2)
        if name not in BLOCKS:
            raise SystemExit(f"readme_tables: README.md names an unknown block {name!r}")
        body = render(name, BLOCKS[name])
        if body != match.group(3):
            changed.append(name)
        return match.group(1) + body + match.group(4)

    return BLOCK.sub(one, readme), changed


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument(
        "--check", action="store_true", help="say which blocks are stale; write nothing"
    )
    args = ap.parse_args(argv)
    text = README.read_text(encoding="utf-8")
    new, changed = update(text)
    if args.check:
        for name in changed:
            print(f"README.md: block {name!r} differs from its results file; run {__file__}")
        return 1 if changed else 0
    if changed:
        write_text(README, new)
    print(
        f"README.md: {len(changed)} block(s) rewritten"
        + (f": {', '.join(changed)}" if changed else "")
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
