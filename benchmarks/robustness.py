"""Robustness study: how each controller's tip error degrades -> ``results/robustness.md``.

Runs the shipped sweep ``scenarios/sweeps/robustness.toml`` (the paper's three targets; stiffness
+-20%, tendon dry friction, a tip payload, sensor noise for the closed loop; see the file) and the
payload sweep ``scenarios/sweeps/payload.toml`` (a declared payload 0-100 g and 1 kg) through
:mod:`softsim.sweep` on both cores, then tabulates, per perturbation and controller, the final tip
error (the worst of the three targets after settling), the RMS tip error over the run and the
change against the unperturbed run. The combined table goes to ``results/robustness.csv``
(both under ``benchmarks/``).

Run: ``.venv/bin/python benchmarks/robustness.py`` (``--resume`` reuses matching reports).
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from _common import cpu_name  # noqa: E402

from softsim import sweep as sw  # noqa: E402
from softsim.atomic import write_bytes, write_text  # noqa: E402
from softsim.pipeline import build_scene  # noqa: E402
from softsim.scenario import from_dict  # noqa: E402

SWEEP_FILE = ROOT / "scenarios" / "sweeps" / "robustness.toml"
PAYLOAD_FILE = ROOT / "scenarios" / "sweeps" / "payload.toml"
CONTROLLERS = ("open_loop", "compensated", "closed_loop")
LABELS = {
    "perturb.stiffness_scale": ("stiffness", lambda v: f"{(v - 1) * 100:+.0f}%"),
    "perturb.tendon_frictionloss": ("tendon friction", lambda v: f"{v:g} N"),
    "perturb.tip_payload": ("tip payload", lambda v: f"{v * 1e3:g} g"),
    "perturb.sensor_noise": ("sensor noise", lambda v: f"sigma {v * 1e3:g} mm"),
}


def perturbation_of(row: sw.Row) -> tuple[str, Any]:
    """(perturb key or "nominal", value) of a variant."""
    keys = [k for k in row.variant.params if k.startswith("perturb.")]
    if not keys:
        return "nominal", None
    return keys[0], row.variant.params[keys[0]]


def _f(value: float | None, digits: int = 3) -> str:
    return "-" if value is None else f"{value:.{digits}f}"


def table(rows: list[sw.Row]) -> list[str]:
    """Perturbations down, controllers across: final / RMS tip error and change from nominal."""
    by: dict[tuple[str, Any], dict[str, sw.Row]] = {}
    for row in rows:
        by.setdefault(perturbation_of(row), {})[row.variant.params["control.controller"]] = row
    nominal = by.get(("nominal", None), {})
    head = "| perturbation | " + " | ".join(
        f"{c}: tip final (mm) / change / RMS (mm)" for c in CONTROLLERS
    )
    lines = [head + " |", "|---|" + "---|" * len(CONTROLLERS)]
    for (key, value), per in by.items():
        label = (
            "none (nominal)" if key == "nominal" else f"{LABELS[key][0]} {LABELS[key][1](value)}"
        )
        cells = []
        for c in CONTROLLERS:
            row = per.get(c)
            if row is None:
                cells.append("(no effect: measures nothing)" if key.endswith("noise") else "-")
                continue
            if row.error:
                cells.append(f"failed: {row.error}")
                continue
            r = row.report
            base = nominal.get(c)
            change = "-"
            pair = (r["tip_error_final_mm"], base.report.get("tip_error_final_mm")) if base else ()
            if base is not None and not base.error and key != "nominal" and None not in pair:
                change = f"{pair[0] - pair[1]:+.3f}"  # None: refused, or no checkpoint reached
            status = "" if r["status"] == "completed" else f" ({r['status']})"
            cells.append(
                f"{_f(r['tip_error_final_mm'])} / {change} / {_f(r['tip_error_rms_mm'])}{status}"
            )
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return lines


def extremes(rows: list[sw.Row]) -> list[str]:
    """Shape error, peak tension and slack events of every variant (the second table)."""
    lines = [
        "| controller | perturbation | shape error max (mm) | tension max (N) | slack events "
        "| tip error at the three targets (mm) |",
        "|---|---|---|---|---|---|",
    ]
    for row in rows:
        if row.error:
            continue
        key, value = perturbation_of(row)
        label = "nominal" if key == "nominal" else f"{LABELS[key][0]} {LABELS[key][1](value)}"
        r = row.report
        at = ", ".join(f"{v:.3f}" for v in r.get("tip_error_at_targets_mm") or [])
        lines.append(
            f"| {row.variant.params['control.controller']} | {label} | "
            f"{_f(r.get('shape_error_max_mm'))} | {_f(r.get('tendon_tension_max_N'), 1)} | "
            f"{r.get('tendon_slack_events', '-')} | {at} |"
        )
    return lines


def physics_notes(sweep: sw.Sweep) -> list[str]:
    """Numbers that explain the table, from the base scenario's design and scene."""
    scenario = from_dict(sweep.base, source=sweep.source, default_name=sweep.name)
    design = scenario.arm
    scene = build_scene(scenario)
    ei = design.backbone.youngs_modulus * design.backbone.second_moment
    big_l = design.total_length
    g = scenario.physics.gravity
    tip_cr = math.pi**2 * ei / (4.0 * big_l**2)
    weight_cr = 7.837 * ei / big_l**2
    arm_mass = float(scene.masses.mass.sum())
    kp = float(scene.info().tendon_kp.mean())
    lines = [
        "Reading the table (numbers from the base scenario's design and scene):",
        "",
        f"- Tendon friction barely matters here because the tendons are length servos of gain "
        f"kp = {kp:.3g} N/m: a dry friction F shifts a tendon's equilibrium by at most F / kp "
        f"({4.0 / kp * 1e3:.3f} mm at 4 N); the servo simply pulls harder (see the tension "
        "column). Real tendon-sheath friction grows with tension and wrap angle (capstan); "
        "MuJoCo's tendon frictionloss is one constant force per tendon.",
        f"- The upright arm is a column under its own weight: Euler's critical tip load "
        f"pi^2 EI / (4 L^2) = {tip_cr:.3f} N ({tip_cr / g * 1e3:.0f} g at {g:g} m/s^2) and "
        f"critical distributed weight 7.837 EI / L^2 = {weight_cr:.2f} N for EI = {ei:.4f} N m^2, "
        f"L = {big_l:g} m. With the arm's {arm_mass * 1e3:.0f} g, Dunkerley's estimate puts a "
        + ", ".join(
            f"{m * 1e3:g} g payload at {100 * (m * g / tip_cr + arm_mass * g / weight_cr):.0f}%"
            for m in (0.02, 0.05)
        )
        + " of the straight arm's buckling load: its lateral stiffness is mostly gone, and an "
        "integral tip correction that does not know the payload can drive it over.",
        "",
    ]
    return lines


def payload_table(rows: list[sw.Row]) -> list[str]:
    """Declared payload down, controllers across: final tip error (mm), or why the run failed."""
    by: dict[float, dict[str, sw.Row]] = {}
    for row in rows:
        params = row.variant.params
        by.setdefault(params["physics.tip_payload"], {})[params["control.controller"]] = row
    lines = [
        "| payload (g) | buckling ratio | closed-loop gain factor | "
        + " | ".join(f"{c}: tip final (mm)" for c in CONTROLLERS)
        + " |",
        "|---|---|---|" + "---|" * len(CONTROLLERS),
    ]
    for mass in sorted(by):
        per = by[mass]
        cells, guard = [], None
        for c in CONTROLLERS:
            row = per.get(c)
            if row is None or row.error:
                cells.append("-" if row is None else f"failed: {row.error}")
                continue
            r = row.report
            guard = r.get("guard") or guard
            if r["status"].startswith("refused"):
                cells.append("refused before the run")
            elif r["status"] != "completed":
                cells.append(f"{_f(r['tip_error_final_mm'])} ({r['status'].split(':')[0]})")
            else:
                ok = "" if r["tip_error_final_mm"] <= 1.0 else " (> 1 mm)"
                cells.append(f"{_f(r['tip_error_final_mm'])}{ok}")
        ratio = "-" if guard is None else f"{guard['buckling_ratio']:.2f}"
        factor = "-" if guard is None else f"{guard['closed_loop_gain_factor']:.2f}"
        lines.append(f"| {mass * 1e3:g} | {ratio} | {factor} | " + " | ".join(cells) + " |")
    refused = [
        r.report["status"]
        for per in by.values()
        for r in per.values()
        if not r.error and r.report["status"].startswith("refused")
    ]
    if refused:
        lines += ["", f"The guard's words: `{refused[0]}`."]
    return lines


def main(argv: list[str] | None = None) -> int:
    """Run the sweep, write robustness.md and robustness.csv, print the table."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--resume", action="store_true", help="reuse matching variant reports")
    ap.add_argument(
        "--batch",
        type=int,
        default=0,
        metavar="N",
        help="run up to N variants at once as CPU batches (softsim sweep --batch)",
    )
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results")
    args = ap.parse_args(argv)
    sweep = sw.load_sweep_file(SWEEP_FILE)
    t0 = time.perf_counter()
    runs = args.out / "tmp" / "robustness"
    kw = {"workers": args.workers, "force": not args.resume, "batch": args.batch}
    result = sw.run(sweep, runs, **kw)
    payload_sweep = sw.load_sweep_file(PAYLOAD_FILE)
    payload = sw.run(payload_sweep, args.out / "tmp" / "payload", **kw)
    wall = time.perf_counter() - t0
    write_bytes(args.out / "robustness.csv", Path(result.csv).read_bytes())
    lines = [
        "# Robustness: how each controller's tip error degrades",
        "",
        f"Generated by `benchmarks/robustness.py` on {cpu_name()}, Python "
        f"{platform.python_version()}, {args.workers} worker processes"
        f"{f' (CPU batches of up to {args.batch})' if args.batch else ''}, {wall:.0f} s for "
        f"{len(result.rows)} variants ({len(result.resumed)} reused); other jobs may have shared "
        "the machine.",
        "",
        "The sweep `scenarios/sweeps/robustness.toml` on the `paper_targets` scenario (the three "
        "targets in turn, 2 s quintic moves, 2 s settling, upright arm, gravity on). One factor "
        "at a time, each a change of the simulated physics that the controllers are not told "
        "about (their feed-forward keeps the nominal stiffness and masses):",
        "",
        "- stiffness +-20%: every joint stiffness (EI/h, GJ/h) and its damping scaled;",
        "- tendon friction: MuJoCo dry friction (`frictionloss`) on every tendon. The generated "
        "arm and the scenario files have no tendon friction parameter, so this is an added "
        "disturbance of 1 N and 4 N, not a +-20% change of an existing value;",
        "- tip payload: a point mass at the tip site;",
        "- sensor noise: Gaussian noise on what the closed loop measures each tick (sigma on the "
        "tip, sigma / L_i on each segment's bending vector); the other two controllers measure "
        "nothing, so it cannot change them (not run).",
        "",
        "'tip final' is the worst of the three targets at the end of its settling hold; 'change' "
        "is against the same controller unperturbed; RMS is over the whole run (moves included).",
        "",
        *table(result.rows),
        "",
        *physics_notes(sweep),
        "Shape error, tendon load and the three targets separately:",
        "",
        *extremes(result.rows),
        "",
        f"Every variant's report: `{runs.relative_to(ROOT) if runs.is_relative_to(ROOT) else runs}"
        "/<variant>/report.json`; the combined table: `robustness.csv`. Reproduce with "
        "`softsim sweep --file scenarios/sweeps/robustness.toml`.",
        "",
        "## Declared tip payload, 0-100 g",
        "",
        "The sweep `scenarios/sweeps/payload.toml`: a payload declared in the scenario "
        "(`[physics] tip_payload`), so the controllers' statics carry it and the closed loop "
        "scales its integral gains by the loaded arm's buckling ratio (Dunkerley's estimate "
        "for the straight arm; `softsim.control.models.gain_schedule`), plus 1 kg, which the "
        "payload guard (`softsim.sim.checks.guard`) refuses before the run because its statics "
        "need more than the motors' tension. '(> 1 mm)' marks a miss of the 1 mm target.",
        "",
        *payload_table(payload.rows),
        "",
        "Reproduce with `softsim sweep --file scenarios/sweeps/payload.toml`.",
        "",
    ]
    md = "\n".join(lines)
    write_text(args.out / "robustness.md", md)
    print(md)
    return 0 if not (result.failed or payload.failed) else 1


if __name__ == "__main__":
    sys.exit(main())
