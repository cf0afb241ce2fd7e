"""The paper's results beside ours -> ``benchmarks/results/paper.md``.

The seed paper (DOI 10.1177/17298806241312787) reached us without its equations, figures or
tables; what it states in its text is quoted here as the paper's column: the three targets and
the 6.028 s average computation time in MATLAB on an Intel Core i7-8700 @ 3.20 GHz (16 GB), the
linear and curved tip motions with zero end speeds, and the pipe crossing through a 30 mm hole.
The numbers of its lost figures are replaced by the SPEC's independent prototype of the same
method (SPEC 8.4 and 8.7), labelled as such.

Ours:

- the three targets: :func:`softsim.ik.solve` (configuration in degrees, tendon changes in mm,
  solve time: the median of ``--repeats`` solves on one core, and
  :func:`softsim.ik.solve_batch` per target), and the physics of the ``paper_targets`` scenario
  with every controller;
- the linear and curved motions: :func:`softsim.ik.solve_path` on SPEC 6.9's 51 quintic samples
  (max tip error, time per sample, the largest step of w, the end configuration) and the physics
  of the ``straight_line`` and ``curved_arc`` scenarios with every controller;
- the pipe crossing: the ``pipe_crossing`` and ``pipe_crossing_horizontal`` scenario reports
  with every controller.

The scenario runs go through :mod:`softsim.sweep` (both cores; ``--resume`` reuses reports of an
earlier run with the same scenarios, otherwise they are redone). Run:
``.venv/bin/python benchmarks/paper.py`` (``--quick`` skips the physics of the traction scenarios).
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

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from _common import cpu_name  # noqa: E402

from softsim import ik  # noqa: E402
from softsim import sweep as sw  # noqa: E402
from softsim.atomic import write_text  # noqa: E402
from softsim.design import ArmDesign  # noqa: E402
from softsim.trajectory import Trajectory  # noqa: E402

PAPER_TIME_S = 6.028
"""The paper's average computation time per IK solution (MATLAB, Intel Core i7-8700 @ 3.20 GHz)."""
SPEEDUP_TARGET = 5000.0
TARGETS = ((0.4, 0.3, 0.4), (0.4, 0.3, 0.3), (0.4, 0.3, 0.2))
CONTROLLERS = ("open_loop", "compensated", "closed_loop")

# SPEC 8.4: the independent prototype of the paper's method (the paper's own numbers are lost).
SPEC_CONFIG_DEG = {
    TARGETS[0]: ((31.413, 36.87), (37.320, 36.87), (40.334, 36.87)),
    TARGETS[1]: ((32.433, 36.87), (47.437, 36.87), (55.190, 36.87)),
    TARGETS[2]: ((38.777, 36.87), (53.737, 36.87), (61.542, 36.87)),
}
SPEC_TENDON_MM = {
    TARGETS[0]: ((-4.386, -3.290, 4.386, 3.290), (-4.712, -11.032, 4.712, 11.032),
                 (2.277, -18.899, -2.277, 18.899)),
    TARGETS[1]: ((-4.529, -3.396, 4.529, 3.396), (-5.476, -12.819, 5.476, 12.819),
                 (2.820, -23.403, -2.820, 23.403)),
    TARGETS[2]: ((-5.414, -4.061, 5.414, 4.061), (-6.343, -14.849, 6.343, 14.849),
                 (3.216, -26.695, -3.216, 26.695)),
}  # fmt: skip
SPEC_IK_TIME_MS = 11.0
# SPEC 8.7
SPEC_LINE = {"tip_error_m": 2.9e-13, "mean_ms": 8.4, "max_ms": 12.2, "w_step": 0.013}
SPEC_ARC = {
    "tip_error_m": 5.1e-14,
    "mean_ms": 5.2,
    "max_ms": 11.5,
    "w_step": 0.031,
    "end_deg": ((32.433, 90.0), (47.437, 90.0), (55.190, 90.0)),
}


def _deg(config: np.ndarray) -> str:
    return " ".join(f"({math.degrees(t):.3f}, {math.degrees(p):.3f})" for t, p in config)


def _mm_rows(dl: np.ndarray) -> str:
    return "<br>".join("[" + " ".join(f"{v * 1e3:+.3f}" for v in row) + "]" for row in dl)


def _spec_mm(rows: tuple[tuple[float, ...], ...]) -> str:
    return "<br>".join("[" + " ".join(f"{v:+.3f}" for v in row) + "]" for row in rows)


def time_solves(design: ArmDesign, repeats: int) -> dict[tuple[float, ...], dict[str, Any]]:
    """Median and minimum solve time per target over ``repeats`` solves, and the solution."""
    out = {}
    for t in TARGETS:
        times = []
        sol = None
        for _ in range(repeats):
            t0 = time.perf_counter()
            sol = ik.solve(np.array(t), design)
            times.append(time.perf_counter() - t0)
        out[t] = {"solution": sol, "median_s": float(np.median(times)), "min_s": min(times)}
    return out


def time_batch(design: ArmDesign, repeats: int) -> float | None:
    """Seconds per target of :func:`softsim.ik.solve_batch` on the three targets (median)."""
    if not hasattr(ik, "solve_batch"):
        return None
    pts = np.array(TARGETS * 100)
    times = []
    for _ in range(max(3, repeats // 50)):
        t0 = time.perf_counter()
        ik.solve_batch(pts, design)
        times.append((time.perf_counter() - t0) / len(pts))
    return float(np.median(times))


def targets_section(design: ArmDesign, repeats: int) -> tuple[list[str], float]:
    """The three targets: configuration, tendon changes, computation time; the speed-up."""
    timed = time_solves(design, repeats)
    batch = time_batch(design, repeats)
    lines = [
        "## The three targets (SPEC 8.3-8.4)",
        "",
        "Configuration (theta, phi) per segment in degrees, proximal first; tendon length "
        "changes in mm (negative = pulled), one row per segment, tendons j = 0..3.",
        "",
        "| target (m) | | configuration (deg) | tendon changes (mm) |",
        "|---|---|---|---|",
    ]
    worst_cfg = worst_dl = 0.0
    for t in TARGETS:
        sol = timed[t]["solution"]
        spec_cfg = np.radians(np.array(SPEC_CONFIG_DEG[t]))
        worst_cfg = max(worst_cfg, float(np.max(np.abs(np.degrees(sol.config - spec_cfg)))))
        worst_dl = max(
            worst_dl, float(np.max(np.abs(sol.tendon_dl * 1e3 - np.array(SPEC_TENDON_MM[t]))))
        )
        lines.append(
            f"| {t} | paper | (Figure 6, numbers not in the text) | (equation 5, not in the text) |"
        )
        lines.append(f"| | SPEC 8.4 prototype | {_deg(spec_cfg)} | {_spec_mm(SPEC_TENDON_MM[t])} |")
        lines.append(f"| | softsim | {_deg(sol.config)} | {_mm_rows(sol.tendon_dl)} |")
    lines += [
        "",
        f"softsim against the SPEC prototype: largest configuration difference "
        f"{worst_cfg:.4f} deg, largest tendon difference {worst_dl:.4f} mm (the SPEC prints "
        "3 decimals).",
        "",
        "Computation time per IK solution:",
        "",
        "| | machine | time per target | speed-up against the paper |",
        "|---|---|---|---|",
        f"| paper | Intel Core i7-8700 @ 3.20 GHz, 16 GB, MATLAB | {PAPER_TIME_S:.3f} s "
        "(average of the three) | 1x |",
        f"| SPEC prototype | 2-core Xeon, numpy | ~{SPEC_IK_TIME_MS:.0f} ms | "
        f"{PAPER_TIME_S / (SPEC_IK_TIME_MS * 1e-3):,.0f}x |",
    ]
    medians = []
    for t in TARGETS:
        m = timed[t]["median_s"]
        medians.append(m)
        lines.append(
            f"| softsim `ik.solve` {t} | {cpu_name()}, one core | {m * 1e3:.3f} ms (median of "
            f"{repeats}; fastest {timed[t]['min_s'] * 1e3:.3f} ms) | "
            f"**{PAPER_TIME_S / m:,.0f}x** |"
        )
    mean = float(np.mean(medians))
    lines.append(
        f"| softsim `ik.solve`, average of the three | one core | {mean * 1e3:.3f} ms | "
        f"**{PAPER_TIME_S / mean:,.0f}x** |"
    )
    if batch is not None:
        lines.append(
            f"| softsim `ik.solve_batch` (300 targets per call) | one core | "
            f"{batch * 1e3:.3f} ms per target | {PAPER_TIME_S / batch:,.0f}x |"
        )
    speedup = PAPER_TIME_S / mean
    verdict = "met" if speedup >= SPEEDUP_TARGET else "NOT met"
    lines += [
        "",
        f"Target: >= {SPEEDUP_TARGET:,.0f}x faster than the paper's {PAPER_TIME_S} s -> "
        f"**{speedup:,.0f}x ({verdict})**, on the average of the three medians. Different "
        "machines, languages and (unknown) MATLAB implementation: the factor says what a user "
        "of each gets, not which algorithm is faster.",
        "",
    ]
    return lines, speedup


def _traj_row(name: str, traj: Trajectory) -> str:
    return (
        f"| softsim | {float(np.max(traj.tip_error)):.1e} | "
        f"{float(np.mean(traj.solve_time_s)) * 1e3:.3f} / "
        f"{float(np.max(traj.solve_time_s)) * 1e3:.3f} | {traj.max_w_jump:.3f} | "
        f"{_deg(traj.config[-1])} |"
    )


def motions_section(design: ArmDesign) -> list[str]:
    """SPEC 6.9 line and arc: the IK along 51 quintic samples."""
    line = ik.solve_path(ik.line_targets(np.array(TARGETS[0]), np.array(TARGETS[2]), n=51), design)
    arc = ik.solve_path(
        ik.arc_targets(0.5, 0.3, math.atan2(0.3, 0.4), math.pi / 2, n=51, center=(0.0, 0.0)),
        design,
    )
    spec_line_end = _deg(np.radians(np.array(SPEC_CONFIG_DEG[TARGETS[2]])))
    spec_arc_end = _deg(np.radians(np.array(SPEC_ARC["end_deg"])))
    head = (
        "| | max tip error (m) | time per sample mean / max (ms) | largest step of w (rad) "
        "| end configuration (deg) |"
    )
    return [
        "## The linear and curved tip motions (SPEC 6.9, 8.7): IK along the path",
        "",
        'Paper: the tip moves along a line and along an arc, "planned by polynomial '
        'interpolation" with zero speed at both ends (Figures 8-9; no numbers in the text). '
        "Here: 51 samples with quintic timing, each IK warm-started from the one before.",
        "",
        "Line (0.4, 0.3, 0.4) -> (0.4, 0.3, 0.2) m:",
        "",
        head,
        "|---|---|---|---|---|",
        f"| SPEC prototype | {SPEC_LINE['tip_error_m']:.1e} | {SPEC_LINE['mean_ms']} / "
        f"{SPEC_LINE['max_ms']} | {SPEC_LINE['w_step']} | {spec_line_end} (= 8.4 row 3) |",
        _traj_row("line", line),
        "",
        "Arc of radius 0.5 m around z at height 0.3 m, azimuth 36.87 -> 90 deg:",
        "",
        head,
        "|---|---|---|---|---|",
        f"| SPEC prototype | {SPEC_ARC['tip_error_m']:.1e} | {SPEC_ARC['mean_ms']} / "
        f"{SPEC_ARC['max_ms']} | {SPEC_ARC['w_step']} | {spec_arc_end} |",
        _traj_row("arc", arc),
        "",
    ]


REPORT_COLUMNS = (
    ("status", "status", "{}"),
    ("tip_error_final_mm", "tip final (mm)", "{:.3f}"),
    ("tip_error_rms_mm", "tip RMS (mm)", "{:.3f}"),
    ("tip_error_max_mm", "tip max (mm)", "{:.3f}"),
    ("shape_error_max_mm", "shape max (mm)", "{:.3f}"),
    ("tendon_tension_max_N", "tension max (N)", "{:.1f}"),
    ("realtime_factor", "x real time", "{:.1f}"),
)
PIPE_COLUMNS = (
    ("status", "status", "{}"),
    ("tip_error_final_mm", "tip final (mm)", "{:.3f}"),
    ("tip_error_rms_mm", "tip RMS (mm)", "{:.3f}"),
    ("path_deviation_body_max_mm", "body off path max (mm)", "{:.2f}"),
    ("hole_clearance_min_mm", "hole clearance min (mm)", "{:.2f}"),
    ("nesf_contacts", "NESF contacts", "{}"),
    ("nesf_penetration_max_mm", "penetration max (mm)", "{:.3f}"),
    ("hole_rim_contacts", "rim contacts", "{}"),
    ("realtime_factor", "x real time", "{:.1f}"),
)


def _cell(report: dict[str, Any], key: str, fmt: str) -> str:
    v = report.get(key)
    if v is None:
        return "-"
    try:
        return fmt.format(v)
    except (TypeError, ValueError):
        return str(v)


def run_scenarios(
    names: list[str], out: Path, workers: int, resume: bool
) -> dict[str, list[sw.Row]]:
    """Each scenario with every controller, through the sweep machinery."""
    results = {}
    for name in names:
        sweep = sw.from_scenario(name, [sw.make_param("control.controller", CONTROLLERS)])
        res = sw.run(sweep, out / name, workers=workers, force=not resume, progress=True)
        results[name] = res.rows
    return results


def scenario_table(rows: list[sw.Row], columns: tuple[tuple[str, str, str], ...]) -> list[str]:
    """One line per controller."""
    lines = [
        "| controller | " + " | ".join(label for _, label, _ in columns) + " |",
        "|---|" + "---|" * len(columns),
    ]
    for row in rows:
        if row.error:
            lines.append(f"| {row.variant.params['control.controller']} | failed: {row.error} |")
            continue
        cells = [_cell(row.report, k, f) for k, _, f in columns]
        lines.append(f"| {row.variant.params['control.controller']} | " + " | ".join(cells) + " |")
    return lines


def main(argv: list[str] | None = None) -> int:
    """Write benchmarks/results/paper.md and print it."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=200, help="IK solves per target for timing")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--resume", action="store_true", help="reuse matching scenario reports")
    ap.add_argument("--quick", action="store_true", help="skip the traction scenarios' physics")
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results")
    args = ap.parse_args(argv)
    design = ArmDesign()
    started = time.perf_counter()
    lines = [
        "# The paper's results beside ours",
        "",
        f"Generated by `benchmarks/paper.py` on {cpu_name()}, Python "
        f"{platform.python_version()}; IK timings on one core, the scenario runs on "
        f"{args.workers} worker processes (other jobs may have shared the machine). The paper "
        "(DOI 10.1177/17298806241312787) reached us as text only: where its figures held the "
        "numbers, the SPEC's independent prototype of the same method stands in and is labelled.",
        "",
    ]
    target_lines, speedup = targets_section(design, args.repeats)
    lines += target_lines
    runs_dir = args.out / "tmp" / "paper_runs"
    free = ["paper_targets", "straight_line", "curved_arc"]
    pipes = [] if args.quick else ["pipe_crossing", "pipe_crossing_horizontal"]
    rows = run_scenarios(free + pipes, runs_dir, args.workers, args.resume)
    lines += [
        "Physics (scenario `paper_targets`: the three targets in turn, quintic moves of 2 s, "
        "2 s settling at each; the arm stands on its base, gravity on). The paper has no "
        "physics; this is what the elastic, tendon-driven arm does with each controller. "
        "'tip final' is the worst of the three targets at the end of its settling.",
        "",
        *scenario_table(rows["paper_targets"], REPORT_COLUMNS),
        "",
    ]
    for row in rows["paper_targets"]:
        at = row.report.get("tip_error_at_targets_mm")
        if at:
            lines.append(
                f"- {row.variant.params['control.controller']}: tip error at the three targets "
                + ", ".join(f"{v:.3f}" for v in at)
                + " mm"
            )
    lines += [""]
    lines += motions_section(design)
    for name, label in (("straight_line", "line"), ("curved_arc", "arc")):
        lines += [
            f"Physics of the {label} (scenario `{name}`: approach 2 s, hold 1 s, 4 s along the "
            "path, 1.5 s settling; upright arm, gravity on):",
            "",
            *scenario_table(rows[name], REPORT_COLUMNS),
            "",
        ]
    lines += [
        "## The pipe crossing",
        "",
        "Paper: the arm, on a slide guide, enters the narrow-environment frame (NESF) through a "
        "30 mm round hole and reaches an inspection pose; its end camera sees inside (Figures "
        "12-13; success shown by photographs, no numbers).",
        "",
    ]
    if args.quick:
        lines += ["(skipped with --quick)", ""]
    else:
        lines += [
            "Ours, scenario `pipe_crossing` (head traction through the 30 mm hole and along a "
            "curved pipe, insertion downwards, gravity along the axis):",
            "",
            *scenario_table(rows["pipe_crossing"], PIPE_COLUMNS),
            "",
            "Scenario `pipe_crossing_horizontal` (gravity across the insertion axis, the hard "
            "case):",
            "",
            *scenario_table(rows["pipe_crossing_horizontal"], PIPE_COLUMNS),
            "",
        ]
    lines += [
        f"IK speed-up against the paper: **{speedup:,.0f}x** (target {SPEEDUP_TARGET:,.0f}x). "
        f"This file took {time.perf_counter() - started:.0f} s to make; the scenario reports are "
        f"under `{runs_dir.relative_to(ROOT) if runs_dir.is_relative_to(ROOT) else runs_dir}`.",
        "",
    ]
    md = "\n".join(lines)
    write_text(args.out / "paper.md", md)
    print(md)
    return 0


if __name__ == "__main__":
    sys.exit(main())
