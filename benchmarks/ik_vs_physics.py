"""How far the physics strays from the constant-curvature IK, across the workspace, per controller.

For seeded targets covering the reachable workspace (and the paper's three), the IK
(:func:`softsim.ik.solve`) gives a configuration; the MuJoCo arm is then driven there by every
controller (``open_loop``, ``compensated``, ``closed_loop``), with gravity on and off, and the
settled arm is compared with what the IK promised.

Sampling (seeded, ``--seed``): points uniform over the meridian half-disc of the arm's reach
(radial distance r = hypot(x, y) in [0, L_tot], height z in [-L_tot, L_tot], r^2 + z^2 <= L_tot^2)
with a uniform azimuth, so every cell of the (r, z) heat map gets about the same number of
samples; a point the IK cannot reach (beyond reach, a segment past theta_max, no backbone) is
rejected and the reasons counted. The reachable workspace is what is left.

Protocol (the cheapest one that is faithful; ``--check`` measures it against a long one): the arm
alone on its base, slide locked, no environment; a quintic ramp from the straight arm to the IK
configuration in ``--ramp`` s, then a hold of ``--hold`` s; the scene's timestep, integrator,
servos and the controllers' default gains and rate, through :func:`softsim.sim.run` (the same
code path as ``softsim run``). The scene, the physics options (timestep, integrator, servos), the
controllers' rate and gains and the pre-roll are those of the ``paper_targets`` scenario (built by
:func:`softsim.pipeline.build_scene`); gravity "on" is its 9.81 m/s^2 against the straight arm (it
stands on its base), or ``--placement vertical`` (hanging) / ``horizontal`` (across the arm).

Per target and run: the tip error at the end of the hold (the error a user sees after settling),
the shape error of the backbone (every disc centre against the planned constant-curvature
backbone at the same arc length; max and arc-length RMS), the largest tendon tension, whether the
tip had settled (moved < 0.1 mm over the last 0.1 s) and the IK solve time.

Outputs (``--out``, default ``benchmarks/results``; ``--quick`` writes to
``benchmarks/results/tmp``): ``ik_vs_physics.csv`` (one row per target, controller and gravity),
``ik_vs_physics_heatmap.png``, ``ik_vs_physics_distribution.png`` and ``ik_vs_physics.md``.

Run: ``.venv/bin/python benchmarks/ik_vs_physics.py`` (1,000 targets, both cores), ``--quick``
(a smoke run), ``--targets N``, ``--workers N``.
"""

from __future__ import annotations

import argparse
import csv
import functools
import io
import math
import multiprocessing
import os
import platform
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

os.environ.setdefault("MPLBACKEND", "Agg")

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from _common import cpu_name  # noqa: E402

from softsim import ik  # noqa: E402
from softsim.atomic import write_bytes  # noqa: E402
from softsim.design import ArmDesign  # noqa: E402
from softsim.errors import InputError, SoftsimError  # noqa: E402
from softsim.metrics import arclength_weights  # noqa: E402
from softsim.pipeline import build_scene, controller_for  # noqa: E402
from softsim.plan import point_to_point  # noqa: E402
from softsim.scenario import load  # noqa: E402
from softsim.sim import run  # noqa: E402
from softsim.sim.backends import require_backend  # noqa: E402
from softsim.sim.batch import run_batch, unbatchable  # noqa: E402
from softsim.sim.scene import Scene  # noqa: E402
from softsim.trajectory import Trajectory  # noqa: E402

if TYPE_CHECKING:
    from matplotlib.figure import Figure

    from softsim.control.protocol import ControllerProtocol
    from softsim.scenario import Scenario

CONTROLLERS = ("open_loop", "compensated", "closed_loop")
PAPER_TARGETS = ((0.4, 0.3, 0.4), (0.4, 0.3, 0.3), (0.4, 0.3, 0.2))
GRAVITY = 9.81
SETTLED_MM = 0.1
"""A run has settled when its tip moved less than this (mm) over the last record interval."""
RECORD_RATE = 10.0
"""Samples per second recorded (only the end of the hold is scored)."""
THREAD_ENV = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")
PLACEMENT_WORDS = {
    "upright": "against the straight arm (it stands on its base, as in paper_targets)",
    "vertical": "along the straight arm (it hangs from its slide)",
    "horizontal": "across the straight arm",
}
"""Where gravity points for each scenario placement, in words for the summary."""


# ----------------------------------------------------------------------------------------------
# targets


@dataclass
class Targets:
    """Accepted targets (base frame, m) with their IK solutions and the sampling statistics."""

    points: np.ndarray
    paper: np.ndarray
    solve_time_s: np.ndarray
    fallback: list[str]
    ik_tip_error: np.ndarray
    drawn: int
    rejected: dict[str, int]


def sample_targets(n: int, seed: int, design: ArmDesign) -> Targets:
    """The paper's three targets, then ``n`` seeded reachable targets (see the module doc)."""
    rng = np.random.default_rng(seed)
    big_l = design.total_length
    points: list[np.ndarray] = []
    times: list[float] = []
    fallbacks: list[str] = []
    errors: list[float] = []
    rejected: dict[str, int] = {}
    drawn = 0

    def accept(p: np.ndarray) -> bool:
        try:
            sol = ik.solve(p, design)
        except ik.UnreachableError as exc:
            rejected[exc.reason] = rejected.get(exc.reason, 0) + 1
            return False
        points.append(p)
        times.append(sol.solve_time_s)
        fallbacks.append(sol.fallback)
        errors.append(sol.tip_error)
        return True

    for p in PAPER_TARGETS:
        if not accept(np.array(p)):
            raise SoftsimError(f"the paper's target {p} m is not reachable by the IK")
    while len(points) < n + len(PAPER_TARGETS):
        r, z = rng.uniform(0.0, big_l), rng.uniform(-big_l, big_l)
        azimuth = rng.uniform(0.0, 2.0 * math.pi)
        if r * r + z * z > big_l * big_l:
            continue
        drawn += 1
        accept(np.array([r * math.cos(azimuth), r * math.sin(azimuth), z]))
    paper = np.zeros(len(points), dtype=bool)
    paper[: len(PAPER_TARGETS)] = True
    return Targets(
        np.array(points),
        paper,
        np.array(times),
        fallbacks,
        np.array(errors),
        drawn,
        rejected,
    )


# ----------------------------------------------------------------------------------------------
# physics (in the workers)


_SCENES: dict[tuple[str, float, str], Any] = {}
BASE_SCENARIO = "paper_targets"
"""The scenario whose physics and control settings every run uses (timestep, integrator, servos,
control rate, gains, pre-roll, placement), with the targets and timing of this benchmark."""


@functools.lru_cache(maxsize=8)
def base_scenario(placement: str | None = None) -> Scenario:
    """The base scenario, with another placement if asked."""
    base = load(BASE_SCENARIO)
    return base if placement is None else base.replace(physics={"placement": placement})


def arm_scene(placement: str, gravity: float) -> Scene:
    """The base scenario's scene with its gravity set: the arm alone (no NESF, no slide).

    The floor stays in the model but collides with nothing: the upright arm's base is only
    0.3 m above it, and targets below the base would otherwise be inside it (and contacts make a
    step ten times dearer).
    """
    key = (BASE_SCENARIO, gravity, placement)
    if key not in _SCENES:
        scenario = base_scenario(placement).replace(physics={"gravity": gravity})
        if not scenario.free_space or scenario.environment is not None:
            raise SoftsimError(f"{BASE_SCENARIO}: expected a free-space scenario without an NESF")
        scene = build_scene(scenario)
        scene.model.geom_contype[scene.floor_geom] = 0
        scene.model.geom_conaffinity[scene.floor_geom] = 0
        _SCENES[key] = scene
    return _SCENES[key]


def controller(name: str, placement: str, sensing: str = "shape") -> ControllerProtocol:
    """A controller with the base scenario's gains and rate; the closed loop with ``sensing``."""
    scenario = base_scenario(placement)
    if sensing != scenario.control.sensing:
        scenario = scenario.replace(control={"sensing": sensing})
    return controller_for(scenario, name)


def variants(sensing: tuple[str, ...]) -> list[tuple[str, str, str]]:
    """(label, controller, sensing) of every run per target: the closed loop once per mode."""
    out = [(c, c, "shape") for c in CONTROLLERS if c != "closed_loop"]
    for mode in sensing:
        out.append(
            ("closed_loop" if mode == "shape" else f"closed_loop ({mode})", "closed_loop", mode)
        )
    return out


def _settled_shape(traj: Trajectory) -> tuple[float, float]:
    """Max and arc-length RMS distance of the final backbone from the planned one (m)."""
    d = np.linalg.norm(traj.backbone[-1] - traj.backbone_planned[-1], axis=-1)
    w = arclength_weights(traj.backbone_arclength)
    return float(d.max()), float(np.sqrt(d**2 @ w))


def run_target(job: dict[str, Any]) -> list[dict[str, Any]]:
    """Every controller and gravity setting for one target: one result row each."""
    p = np.asarray(job["target"], float)
    design = arm_scene(job["placement"], job["gravities"][0]).design
    plan = point_to_point(
        p[None, :], design, move_time=job["ramp"], settle_time=job["hold"], start_hold=0.0
    )
    rows = []
    preroll = job["preroll"]
    for gravity in job["gravities"]:
        scene = arm_scene(job["placement"], gravity)
        for label, name, mode in variants(job.get("sensing", ("shape",))):
            t0 = time.perf_counter()
            ctrl = controller(name, job["placement"], mode)
            traj = run(scene, plan, ctrl, record_rate=RECORD_RATE, progress=False, preroll=preroll)
            wall = time.perf_counter() - t0
            rows.append(result_row(traj, job["index"], label, mode, gravity, design, wall))
    return rows


def result_row(
    traj: Trajectory,
    index: int,
    label: str,
    mode: str,
    gravity: float,
    design: ArmDesign,
    wall: float,
) -> dict[str, Any]:
    """One target's result under one controller and gravity setting."""
    e = traj.tip_error
    moved = float(np.linalg.norm(traj.tip_position[-1] - traj.tip_position[-2]))
    shape_max, shape_rms = _settled_shape(traj)
    tension = traj.tendon_tension[-1]
    return {
        "target": index,
        "controller": label,
        "sensing": mode,
        "gravity_mps2": gravity,
        "status": traj.status,
        "settled": moved * 1e3 < SETTLED_MM,
        "tip_error_mm": float(e[-1]) * 1e3,
        "shape_error_max_mm": shape_max * 1e3,
        "shape_error_rms_mm": shape_rms * 1e3,
        "tension_max_N": float(np.max(tension)),
        "tension_saturated": bool(np.any(tension >= design.max_tension - 1e-6)),
        "sim_time_s": float(traj.time[-1]),
        "wall_s": wall,
    }


def run_batched(
    jobs: list[dict[str, Any]],
    batch: int,
    nthread: int,
    backend: str = "cpu",
    device: str | None = None,
) -> list[dict[str, Any]]:
    """The same rows as :func:`run_target` over every job, ``batch`` targets per batch run.

    One :func:`softsim.sim.batch.run_batch` call per chunk of targets, gravity setting and
    controller (the scene compiled once; ``backend`` ``cpu`` on ``nthread`` rollout threads, or
    ``warp`` on the Warp ``device``); a closed loop that reads through a sensing mode other than
    ``shape`` cannot be batched and runs one by one.
    """
    options: dict[str, Any] = {"device": device} if backend == "warp" else {}
    rows: list[dict[str, Any]] = []
    for start in range(0, len(jobs), batch):
        chunk = jobs[start : start + batch]
        first = chunk[0]
        design = arm_scene(first["placement"], first["gravities"][0]).design
        plans = [
            point_to_point(
                np.asarray(j["target"], float)[None, :],
                design,
                move_time=j["ramp"],
                settle_time=j["hold"],
                start_hold=0.0,
            )
            for j in chunk
        ]
        for gravity in first["gravities"]:
            scene = arm_scene(first["placement"], gravity)
            for label, name, mode in variants(first.get("sensing", ("shape",))):
                ctrls = [controller(name, first["placement"], mode) for _ in chunk]
                if unbatchable([scene], ctrls[:1]) is not None:
                    for j, plan, ctrl in zip(chunk, plans, ctrls, strict=True):
                        t0 = time.perf_counter()
                        traj = run(
                            scene,
                            plan,
                            ctrl,
                            record_rate=RECORD_RATE,
                            progress=False,
                            preroll=first["preroll"],
                        )
                        wall = time.perf_counter() - t0
                        row = result_row(traj, j["index"], label, mode, gravity, design, wall)
                        rows.append(row)
                    continue
                t0 = time.perf_counter()
                trajs = run_batch(
                    [scene] * len(chunk),
                    plans,
                    ctrls,
                    record_rate=RECORD_RATE,
                    preroll=first["preroll"],
                    nthread=nthread,
                    backend=backend,
                    **options,
                )
                wall = (time.perf_counter() - t0) / len(chunk)
                for j, traj in zip(chunk, trajs, strict=True):
                    rows.append(result_row(traj, j["index"], label, mode, gravity, design, wall))
    return rows


def _init_worker() -> None:
    for name in THREAD_ENV:
        os.environ[name] = "1"


def run_all(
    targets: Targets,
    design: ArmDesign,
    ramp: float,
    hold: float,
    workers: int,
    placement: str,
    preroll: float | None,
    progress: bool = True,
    label: str = "physics",
    sensing: tuple[str, ...] = ("shape",),
    batch: int = 0,
    backend: str = "cpu",
    device: str | None = None,
) -> list[dict[str, Any]]:
    """All targets on ``workers`` processes (forkserver), results in target order; with
    ``batch`` > 0, ``batch`` targets per batch run in this process (``backend`` ``cpu`` on
    ``workers`` threads, or ``warp`` on the Warp ``device``)."""
    jobs = [
        {
            "index": i,
            "target": targets.points[i].tolist(),
            "ramp": ramp,
            "hold": hold,
            "gravities": (GRAVITY, 0.0),
            "placement": placement,
            "preroll": preroll,
            "sensing": sensing,
        }
        for i in range(len(targets.points))
    ]
    rows: list[dict[str, Any]] = []
    start = time.perf_counter()

    def tick(done: int) -> None:
        if progress:
            el = time.perf_counter() - start
            eta = el / done * (len(jobs) - done)
            sys.stderr.write(
                f"\r{label}: {done}/{len(jobs)} targets, {el:.0f} s, ~{eta:.0f} s left   "
            )
            sys.stderr.flush()

    if batch > 0:
        for k in range(0, len(jobs), batch):
            rows += run_batched(jobs[k : k + batch], batch, workers, backend, device)
            tick(min(k + batch, len(jobs)))
    elif workers <= 1:
        for k, job in enumerate(jobs, 1):
            rows += run_target(job)
            tick(k)
    else:
        saved = {k: os.environ.get(k) for k in THREAD_ENV}
        os.environ.update({k: "1" for k in THREAD_ENV})
        methods = multiprocessing.get_all_start_methods()
        ctx = multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")
        try:
            with ctx.Pool(workers, initializer=_init_worker) as pool:
                for k, part in enumerate(pool.imap_unordered(run_target, jobs, chunksize=2), 1):
                    rows += part
                    tick(k)
        finally:
            for k, v in saved.items():
                if v is None:
                    os.environ.pop(k, None)
                else:
                    os.environ[k] = v
    if progress:
        sys.stderr.write("\n")
    labels = [v[0] for v in variants(sensing)]
    order = {(c, g): i for i, (g, c) in enumerate((g, c) for g in (GRAVITY, 0.0) for c in labels)}
    rows.sort(key=lambda r: (r["target"], order[(r["controller"], r["gravity_mps2"])]))
    return rows


# ----------------------------------------------------------------------------------------------
# summary, plots, files


def _select(rows: list[dict[str, Any]], controller: str, gravity: float) -> list[dict[str, Any]]:
    return [r for r in rows if r["controller"] == controller and r["gravity_mps2"] == gravity]


def _col(rows: list[dict[str, Any]], key: str) -> np.ndarray:
    return np.array([r[key] for r in rows], float)


def closed_vs_open(rows: list[dict[str, Any]], gravity: float) -> dict[str, float]:
    """Per-target factor open-loop error / closed-loop error: median, p10, share where closed
    wins, and the ratio of the median errors."""
    op = _col(_select(rows, "open_loop", gravity), "tip_error_mm")
    cl = _col(_select(rows, "closed_loop", gravity), "tip_error_mm")
    ratio = op / np.maximum(cl, 1e-6)
    return {
        "median": float(np.median(ratio)),
        "p10": float(np.percentile(ratio, 10)),
        "min": float(np.min(ratio)),
        "wins": float(np.mean(cl < op)),
        "of_medians": float(np.median(op) / max(np.median(cl), 1e-9)),
    }


def write_csv(path: Path, rows: list[dict[str, Any]], targets: Targets) -> None:
    """One row per target, controller and gravity (SI except the columns marked mm / ms)."""
    header = [
        "target",
        "paper",
        "x_m",
        "y_m",
        "z_m",
        "r_m",
        "ik_solve_ms",
        "ik_fallback",
        "controller",
        "gravity_mps2",
        "status",
        "settled",
        "tip_error_mm",
        "shape_error_max_mm",
        "shape_error_rms_mm",
        "tension_max_N",
        "tension_saturated",
        "sim_time_s",
        "wall_s",
    ]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for r in rows:
        i = r["target"]
        x, y, z = targets.points[i]
        w.writerow(
            [
                i,
                int(targets.paper[i]),
                f"{x:.6f}",
                f"{y:.6f}",
                f"{z:.6f}",
                f"{math.hypot(x, y):.6f}",
                f"{targets.solve_time_s[i] * 1e3:.4f}",
                targets.fallback[i],
                r["controller"],
                r["gravity_mps2"],
                r["status"],
                int(r["settled"]),
                f"{r['tip_error_mm']:.5f}",
                f"{r['shape_error_max_mm']:.5f}",
                f"{r['shape_error_rms_mm']:.5f}",
                f"{r['tension_max_N']:.3f}",
                int(r["tension_saturated"]),
                f"{r['sim_time_s']:.3f}",
                f"{r['wall_s']:.4f}",
            ]
        )
    _atomic(path, buf.getvalue().encode())


def _atomic(path: Path, data: bytes) -> None:
    write_bytes(path, data)


def _save_fig(fig: Figure, path: Path) -> None:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    _atomic(path, buf.getvalue())


def plot_heatmap(
    path: Path, rows: list[dict[str, Any]], targets: Targets, design: ArmDesign
) -> None:
    """Median settled tip error per (r, z) cell, one panel per controller and gravity."""
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    big_l = design.total_length
    r_edges = np.linspace(0.0, big_l, 11)
    z_edges = np.linspace(-big_l, big_l, 21)
    r = np.hypot(targets.points[:, 0], targets.points[:, 1])
    z = targets.points[:, 2]
    fig, axes = plt.subplots(2, 3, figsize=(12, 8.4), sharex=True, sharey=True)
    grids = {}
    for g in (GRAVITY, 0.0):
        for c in CONTROLLERS:
            sel = _select(rows, c, g)
            idx = np.array([s["target"] for s in sel])
            err = _col(sel, "tip_error_mm")
            grid = np.full((len(z_edges) - 1, len(r_edges) - 1), np.nan)
            ri = np.clip(np.digitize(r[idx], r_edges) - 1, 0, len(r_edges) - 2)
            zi = np.clip(np.digitize(z[idx], z_edges) - 1, 0, len(z_edges) - 2)
            for a in range(grid.shape[0]):
                for b in range(grid.shape[1]):
                    m = (zi == a) & (ri == b)
                    if m.any():
                        grid[a, b] = np.median(err[m])
            grids[(g, c)] = grid
    finite = np.concatenate([v[np.isfinite(v)] for v in grids.values()])
    lo = max(float(np.min(finite)), 1e-3) if finite.size else 1e-3
    hi = max(float(np.max(finite)), lo * 10) if finite.size else 1.0
    norm = LogNorm(vmin=lo, vmax=hi)
    image = None
    for row, g in enumerate((GRAVITY, 0.0)):
        for col, c in enumerate(CONTROLLERS):
            ax = axes[row, col]
            image = ax.pcolormesh(r_edges, z_edges, grids[(g, c)], norm=norm, cmap="viridis")
            t = np.linspace(0.0, math.pi, 100)
            ax.plot(big_l * np.sin(t), big_l * np.cos(t), color="0.6", lw=0.8)
            pr = np.hypot(targets.points[targets.paper, 0], targets.points[targets.paper, 1])
            ax.plot(pr, targets.points[targets.paper, 2], "r+", ms=8, label="paper targets")
            ax.set_title(f"{c}, gravity {'on' if g else 'off'}")
            ax.set_aspect("equal")
            if row == 1:
                ax.set_xlabel("r = hypot(x, y) (m)")
            if col == 0:
                ax.set_ylabel("z (m)")
    axes[0, 0].legend(loc="lower left", fontsize=8)
    fig.colorbar(image, ax=axes, shrink=0.8, label="median settled tip error (mm)")
    fig.suptitle("IK vs physics: settled tip error over the workspace (base frame, arm along +z)")
    _save_fig(fig, path)
    plt.close(fig)


def plot_distribution(path: Path, rows: list[dict[str, Any]]) -> None:
    """Empirical CDFs of the settled tip and shape errors per controller, gravity on and off."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(12, 4.6))
    colours = {"open_loop": "tab:red", "compensated": "tab:orange", "closed_loop": "tab:blue"}
    for ax, key, label in (
        (axes[0], "tip_error_mm", "settled tip error (mm)"),
        (axes[1], "shape_error_max_mm", "settled shape error, max over the body (mm)"),
    ):
        for g, style in ((GRAVITY, "-"), (0.0, "--")):
            for c in CONTROLLERS:
                v = np.sort(np.maximum(_col(_select(rows, c, g), key), 1e-4))
                ax.step(
                    v,
                    np.arange(1, v.size + 1) / v.size,
                    style,
                    color=colours[c],
                    where="post",
                    label=f"{c}, g {'on' if g else 'off'}",
                )
        ax.set_xscale("log")
        ax.set_xlabel(label)
        ax.set_ylabel("fraction of targets")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].legend(fontsize=8)
    fig.suptitle("IK vs physics: error distribution per controller")
    fig.tight_layout()
    _save_fig(fig, path)
    plt.close(fig)


def _stats(values: np.ndarray) -> str:
    return " / ".join(
        f"{v:.3f}" for v in (np.median(values), np.percentile(values, 95), np.max(values))
    )


def summary_md(
    rows: list[dict[str, Any]],
    targets: Targets,
    args: argparse.Namespace,
    wall: float,
    check: dict[str, Any] | None,
    batch_s: float | None,
) -> str:
    """The markdown summary (tables in mm / ms for humans)."""
    n = len(targets.points)
    axis = PLACEMENT_WORDS[args.placement]
    scen = base_scenario(args.placement)
    phys = {"timestep": arm_scene(args.placement, GRAVITY).model.opt.timestep}
    ctl = scen.control
    lines = [
        "# IK against physics across the workspace",
        "",
        f"Generated by `benchmarks/ik_vs_physics.py{' --quick' if args.quick else ''}"
        f"{'' if args.targets == 1000 or args.quick else f' --targets {args.targets}'}"
        f"{'' if args.sensing == ('shape',) else ' --sensing ' + ','.join(args.sensing)}` "
        f"on {cpu_name()} (Python {platform.python_version()}, {args.workers} worker processes; "
        "other jobs may have shared the machine).",
        "",
        f"- targets: the paper's 3 + {n - 3} seeded (seed {args.seed}) reachable targets, uniform "
        f"over the (r, z) half-disc of reach {targets_reach(args):.2f} m with a uniform azimuth; "
        f"{targets.drawn} drawn, {sum(targets.rejected.values())} rejected by the IK "
        f"({', '.join(f'{k}: {v}' for k, v in sorted(targets.rejected.items())) or 'none'}).",
        f"- protocol: the `{BASE_SCENARIO}` scene and settings (arm alone, slide locked, "
        f"timestep {phys['timestep']:g} s, control at {ctl.rate:g} Hz), pre-roll "
        f"{args.preroll:g} s, quintic ramp {args.ramp:g} s + hold {args.hold:g} s, gravity "
        f"9.81 m/s^2 {axis} or off; scored at the end of the hold.",
        f"- wall time: **{wall:.0f} s** for {len(rows)} physics runs "
        f"({len(rows) / max(wall, 1e-9):.1f} runs/s, "
        f"{sum(r['sim_time_s'] for r in rows) / max(wall, 1e-9):.0f} simulated s per wall s).",
        "",
        "## Settled tip and shape error per controller",
        "",
        "Sensing is what the closed loop measures (`[control] sensing`: every disc's pose, a tip "
        "tracker, or tendon lengths and tensions); the feed-forward controllers measure nothing.",
        "",
        "| controller | sensing | gravity | tip error median / p95 / max (mm) "
        "| shape error max: median / p95 / max (mm) "
        "| tension max, median (N) | saturated | not settled | unstable |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for g in (GRAVITY, 0.0):
        for c in dict.fromkeys(r["controller"] for r in rows):
            sel = _select(rows, c, g)
            name = c.split(" (")[0]
            mode = sel[0]["sensing"] if name == "closed_loop" else "none"
            lines.append(
                f"| {name} | {mode} | {'on' if g else 'off'} | "
                f"{_stats(_col(sel, 'tip_error_mm'))} | "
                f"{_stats(_col(sel, 'shape_error_max_mm'))} | "
                f"{np.median(_col(sel, 'tension_max_N')):.1f} | "
                f"{sum(bool(r['tension_saturated']) for r in sel)} | "
                f"{sum(not r['settled'] for r in sel)} | "
                f"{sum(r['status'] != 'completed' for r in sel)} |"
            )
    lines += ["", "## Closed loop against open loop (tip error)", ""]
    lines += [
        "| gravity | factor open/closed per target: median | p10 | min | closed loop better on "
        "| ratio of the median errors |",
        "|---|---|---|---|---|---|",
    ]
    for g in (GRAVITY, 0.0):
        f = closed_vs_open(rows, g)
        lines.append(
            f"| {'on' if g else 'off'} | **{f['median']:.0f}x** | {f['p10']:.0f}x | "
            f"{f['min']:.1f}x | {100 * f['wins']:.1f}% of targets | {f['of_medians']:.0f}x |"
        )
    lines += ["", "## The paper's three targets", ""]
    lines += [
        "| target (m) | IK solve (ms) | controller | tip error g on / off (mm) | "
        "shape error max g on / off (mm) | tension max g on (N) |",
        "|---|---|---|---|---|---|",
    ]
    for i in np.flatnonzero(targets.paper):
        for c in CONTROLLERS:
            on = next(
                r for r in rows if r["target"] == i and r["controller"] == c and r["gravity_mps2"]
            )
            off = next(
                r
                for r in rows
                if r["target"] == i and r["controller"] == c and not r["gravity_mps2"]
            )
            lines.append(
                f"| {tuple(float(v) for v in targets.points[i])} | "
                f"{targets.solve_time_s[i] * 1e3:.3f} | {c} | "
                f"{on['tip_error_mm']:.3f} / {off['tip_error_mm']:.3f} | "
                f"{on['shape_error_max_mm']:.2f} / {off['shape_error_max_mm']:.2f} | "
                f"{on['tension_max_N']:.1f} |"
            )
    t = targets.solve_time_s * 1e3
    fb = sum(f != "primary" for f in targets.fallback)
    lines += [
        "",
        "## IK solve time (per target, one core)",
        "",
        f"median {np.median(t):.3f} ms, p95 {np.percentile(t, 95):.3f} ms, max {np.max(t):.3f} ms "
        f"over {n} targets ({fb} needed a fallback); IK tip error max "
        f"{np.max(targets.ik_tip_error):.1e} m."
        + (
            f" `softsim.ik.solve_batch` on the same targets: {batch_s / n * 1e3:.3f} ms per target."
            if batch_s is not None
            else ""
        ),
    ]
    if check is not None:
        lines += [
            "",
            "## Is the short protocol faithful?",
            "",
            f"The first {check['n']} targets again with the scenario's pre-roll of "
            f"{check['preroll']:g} s, a ramp of {check['ramp']:g} s and a hold of "
            f"{check['hold']:g} s: the largest change of the settled values.",
            "",
            "| controller | gravity | tip error: max change (mm) "
            "| shape error max: max change (mm) | long protocol tip error median (mm) |",
            "|---|---|---|---|---|",
        ]
        for (c, g), v in check["diff"].items():
            lines.append(
                f"| {c} | {'on' if g else 'off'} | {v['tip']:.4f} | {v['shape']:.4f} | "
                f"{v['long_median']:.4f} |"
            )
        lines += [
            "",
            "Median factor open/closed on these targets: "
            + ", ".join(
                f"gravity {'on' if g else 'off'} {check['short_factor'][g]:.0f}x with the short "
                f"protocol, {check['factor'][g]:.0f}x with the long one"
                for g in (GRAVITY, 0.0)
            )
            + " (the closed loop is still converging at the end of the short hold, so the "
            "short protocol understates its advantage; the feed-forward controllers have settled).",
        ]
    lines += [
        "",
        "Files: `ik_vs_physics.csv` (every run), `ik_vs_physics_heatmap.png`, "
        "`ik_vs_physics_distribution.png`.",
        "",
        "![heat map](ik_vs_physics_heatmap.png)",
        "",
        "![distribution](ik_vs_physics_distribution.png)",
        "",
    ]
    return "\n".join(lines)


def targets_reach(args: argparse.Namespace) -> float:
    """The arm's total length (m), the radius of the sampled half-disc."""
    return ArmDesign().total_length


def protocol_check(
    targets: Targets,
    rows: list[dict[str, Any]],
    design: ArmDesign,
    args: argparse.Namespace,
) -> dict[str, Any]:
    """Re-run the first targets with a long ramp and hold; the largest change of the results."""
    n = min(args.check, len(targets.points))
    sub = Targets(
        targets.points[:n],
        targets.paper[:n],
        targets.solve_time_s[:n],
        targets.fallback[:n],
        targets.ik_tip_error[:n],
        n,
        {},
    )
    ramp, hold = 2.0, 4.0
    preroll = base_scenario().run.preroll
    long_rows = run_all(
        sub,
        design,
        ramp,
        hold,
        args.workers,
        args.placement,
        preroll,
        label="protocol check",
    )
    diff: dict[tuple[str, float], dict[str, float]] = {}
    for g in (GRAVITY, 0.0):
        for c in CONTROLLERS:
            short = [r for r in _select(rows, c, g) if r["target"] < n]
            long = _select(long_rows, c, g)
            d_tip = np.abs(_col(short, "tip_error_mm") - _col(long, "tip_error_mm"))
            d_shape = np.abs(_col(short, "shape_error_max_mm") - _col(long, "shape_error_max_mm"))
            diff[(c, g)] = {
                "tip": float(d_tip.max()),
                "shape": float(d_shape.max()),
                "long_median": float(np.median(_col(long, "tip_error_mm"))),
            }
    factor = {g: closed_vs_open(long_rows, g)["median"] for g in (GRAVITY, 0.0)}
    short_factor = {
        g: closed_vs_open([r for r in rows if r["target"] < n], g)["median"] for g in (GRAVITY, 0.0)
    }
    return {
        "n": n,
        "ramp": ramp,
        "hold": hold,
        "preroll": preroll,
        "diff": diff,
        "factor": factor,
        "short_factor": short_factor,
    }


def main(argv: list[str] | None = None) -> int:
    """Parse options, sample, run, write the CSV, the plots and the summary."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--targets", type=int, default=1000, help="random targets besides the paper's")
    ap.add_argument("--quick", action="store_true", help="smoke run: 12 targets, short check")
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--ramp", type=float, default=1.0, help="ramp time (s)")
    ap.add_argument("--hold", type=float, default=2.0, help="hold time (s)")
    ap.add_argument("--check", type=int, default=12, help="targets re-run with a long protocol")
    ap.add_argument(
        "--placement",
        choices=tuple(PLACEMENT_WORDS),
        default=None,
        help=f"gravity's direction as a scenario placement (default: {BASE_SCENARIO}'s)",
    )
    ap.add_argument(
        "--preroll",
        type=float,
        default=0.0,
        help=f"pre-roll (s; {BASE_SCENARIO} has 1 s: it settles the straight arm, which changes "
        "no settled result here, see the protocol check)",
    )
    ap.add_argument(
        "--sensing",
        default="shape",
        help="the closed loop's sensing modes, comma-separated (shape, tip, tendons): one "
        "closed-loop row per mode",
    )
    ap.add_argument(
        "--batch",
        type=int,
        default=0,
        metavar="N",
        help="run N targets per batch (softsim.sim.batch, --workers rollout threads in one "
        "process) instead of one target per process; 0: the process pool",
    )
    ap.add_argument(
        "--backend",
        choices=("cpu", "warp"),
        default="cpu",
        help="what steps the batches (--batch N): cpu (mujoco.rollout) or warp (MuJoCo Warp, "
        "pip install 'softsim[warp]')",
    )
    ap.add_argument("--device", help="the Warp device for --backend warp (cpu, cuda:0)")
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args(argv)
    try:
        require_backend(args.backend)
    except InputError as exc:
        ap.error(str(exc))
    if args.backend != "cpu" and args.batch <= 0:
        ap.error(f"--backend {args.backend}: runs the batch, so give --batch N as well")
    if args.device is not None and args.backend != "warp":
        ap.error("--device: is a Warp device; give it with --backend warp")
    args.sensing = tuple(m.strip() for m in args.sensing.split(",") if m.strip())
    if args.quick:
        args.targets = min(args.targets, 12)
        args.check = min(args.check, 3)
    out = args.out or ROOT / "benchmarks" / "results" / ("tmp" if args.quick else "")
    base = base_scenario()
    args.placement = args.placement or base.physics.placement
    design = base.arm

    start = time.perf_counter()
    targets = sample_targets(args.targets, args.seed, design)
    batch_s = None
    if hasattr(ik, "solve_batch"):
        t0 = time.perf_counter()
        ik.solve_batch(targets.points, design)
        batch_s = time.perf_counter() - t0
    rows = run_all(
        targets,
        design,
        args.ramp,
        args.hold,
        args.workers,
        args.placement,
        args.preroll,
        sensing=args.sensing,
        batch=args.batch,
        backend=args.backend,
        device=args.device,
    )
    wall = time.perf_counter() - start
    check = protocol_check(targets, rows, design, args) if args.check > 0 else None

    write_csv(out / "ik_vs_physics.csv", rows, targets)
    plot_heatmap(out / "ik_vs_physics_heatmap.png", rows, targets, design)
    plot_distribution(out / "ik_vs_physics_distribution.png", rows)
    md = summary_md(rows, targets, args, wall, check, batch_s)
    _atomic(out / "ik_vs_physics.md", md.encode())
    print(md)
    print(f"\nwrote {out}/ik_vs_physics.{{md,csv}} and the two PNGs")
    return 0


if __name__ == "__main__":
    sys.exit(main())
