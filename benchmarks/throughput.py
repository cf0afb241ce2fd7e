"""Throughput: the run loop against its physics, and the CPU batch against the process pool.

Run: ``.venv/bin/python benchmarks/throughput.py [--scenarios pipe_crossing] [--repeat 3]
[--targets 40] [--workers 2] [--batch 40] [--out benchmarks/results/throughput.md]``.

1. The lean run loop (``softsim run``'s path, :func:`softsim.sim.run`): for each scenario the
   real-time factor of the whole loop (``realtime_factor``) and of the time spent in MuJoCo's
   stepping calls alone on the same states (``physics_realtime_factor``); their ratio is the
   share of the run that is physics (target >= 0.9 in every single run). The worst of
   ``--repeat`` runs, beside their median; then one pipe-crossing run with each stage of the
   loop timed per control tick, and the ratio the controller's command alone would leave.
2. The IK-vs-physics benchmark's runs (``benchmarks/ik_vs_physics.py``: every controller, gravity
   on and off, per target) on ``--targets`` random targets, side by side in this process: the
   process pool of ``--workers`` processes (one target per task, as the benchmark runs by
   default) and the CPU batch (``--batch`` targets per :func:`softsim.sim.batch.run_batch` call,
   ``--workers`` rollout threads). The ratio of their wall times (target >= 1.5) and the largest
   difference between their results.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
sys.path.insert(0, str(ROOT))

import ik_vs_physics as ivp  # noqa: E402
import numpy as np  # noqa: E402
from _common import cpu_name  # noqa: E402

from softsim import metrics, scenario  # noqa: E402
from softsim.atomic import write_text  # noqa: E402
from softsim.pipeline import build_scene, controller_for, from_scenario  # noqa: E402
from softsim.sim import run  # noqa: E402

LOOP_TARGET = 0.9
"""Issue 23's floor on a single run's real-time factor over its physics' (not a best of runs)."""


def loop_split(names: list[str], repeat: int) -> list[str]:
    """Markdown rows: scenario, real-time factors of the run and of its physics, their ratio.

    Every one of ``repeat`` runs counts: the row is the run with the lowest ratio (the worst
    single run) beside the median ratio, and the verdict is on the worst."""
    out = []
    for name in names:
        sc = scenario.load(name)
        plan, scene = from_scenario(sc), build_scene(sc)
        runs = []
        for _ in range(repeat):
            traj = run(
                scene,
                plan,
                controller_for(sc),
                duration=sc.run.duration,
                record_rate=sc.run.record_rate,
                progress=False,
                scenario=sc,
                preroll=sc.run.preroll,
            )
            rep = metrics.report(traj)
            ratio = rep["realtime_factor"] / rep["physics_realtime_factor"]
            runs.append((ratio, rep["realtime_factor"], rep["physics_realtime_factor"]))
        ratio, rtf, prtf = min(runs)
        median = float(np.median([r[0] for r in runs]))
        verdict = "met" if ratio >= LOOP_TARGET else f"missed by {LOOP_TARGET - ratio:.3f}"
        out.append(f"| {name} | {rtf:.1f} | {prtf:.1f} | {ratio:.3f} | {median:.3f} | {verdict} |")
        print(out[-1], flush=True)
    return out


def pool_vs_batch(n: int, workers: int, batch: int, seed: int) -> tuple[float, float, float, int]:
    """Wall times (s) of the pool and of the batch on the same targets, the largest result
    difference (tip error, mm) and the number of result rows."""
    base = ivp.base_scenario()
    design = base.arm
    targets = ivp.sample_targets(n, seed, design)
    args = (targets, design, 1.0, 2.0, workers, base.physics.placement, 0.0)
    t0 = time.perf_counter()
    pool = ivp.run_all(*args, progress=False, label="pool")
    t1 = time.perf_counter()
    batched = ivp.run_all(*args, progress=False, label="batch", batch=batch)
    t2 = time.perf_counter()
    diff = max(
        abs(a["tip_error_mm"] - b["tip_error_mm"]) for a, b in zip(pool, batched, strict=True)
    )
    return t1 - t0, t2 - t1, float(diff), len(pool)


STAGES = (
    ("controller command", "command"),
    ("measurement (Measurer)", "measure"),
    ("recording (Recorder.take)", "record"),
    ("range check", "range"),
    ("stability check", "instability"),
    ("contacts read", "contacts"),
    ("stepper around mj_step", "stepper"),
)
"""The run loop's stages timed per control tick, each a label and a key of :func:`loop_stages`."""


def loop_stages(name: str) -> tuple[list[str], float]:
    """Markdown rows of one run's time per control tick in each stage of the loop (us), and the
    ratio the loop would reach with only the physics and the controller's command left.

    Each stage is wrapped in a timer (about 0.3 us per call of its own, counted in the stage);
    the physics is the runner's own sum over MuJoCo's stepping calls.
    """
    from softsim.sim import runner

    sc = scenario.load(name)
    plan, scene, ctrl = from_scenario(sc), build_scene(sc), controller_for(sc)
    spent = dict.fromkeys([k for _, k in STAGES], 0.0)
    clock = time.perf_counter

    def timed(key: str, fn: Callable[..., object]) -> Callable[..., object]:
        def wrapper(*args: object, **kwargs: object) -> object:
            t0 = clock()
            out = fn(*args, **kwargs)
            spent[key] += clock() - t0
            return out

        return wrapper

    wrapped = [  # (owner, attribute, stage key); the controller's own command on the instance
        (runner.Measurer, "__call__", "measure"),
        (runner.Recorder, "take", "record"),
        (runner.RangeCheck, "__call__", "range"),
        (runner.Stepper, "step", "stepper"),
        (runner, "instability", "instability"),
        (runner, "_collect_contacts", "contacts"),
    ]
    saved = [(owner, attr, getattr(owner, attr)) for owner, attr, _ in wrapped]
    try:
        for owner, attr, key in wrapped:
            setattr(owner, attr, timed(key, getattr(owner, attr)))
        ctrl.command = timed("command", ctrl.command)
        traj = run(scene, plan, ctrl, progress=False, scenario=sc, preroll=sc.run.preroll)
    finally:
        for owner, attr, fn in saved:
            setattr(owner, attr, fn)
    ticks = round((traj.meta["sim_time_s"] + traj.meta["preroll_s"]) * traj.meta["control_rate"])
    physics = traj.meta["physics_time_s"]
    spent["stepper"] -= physics
    wall = traj.meta["wall_time_s"]
    rest = wall - physics - sum(spent.values())
    rows = [f"| MuJoCo's stepping calls (physics) | {physics / ticks * 1e6:.1f} |"]
    rows += [f"| {label} | {spent[key] / ticks * 1e6:.1f} |" for label, key in STAGES]
    rows.append(f"| the loop itself (the rest) | {rest / ticks * 1e6:.1f} |")
    rows.append(f"| **whole tick** | **{wall / ticks * 1e6:.1f}** |")
    return rows, physics / (physics + spent["command"])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenarios", default="pipe_crossing,paper_targets")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--targets", type=int, default=40)
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--batch", type=int, default=0, help="targets per batch (default: all)")
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "throughput.md")
    args = ap.parse_args()
    import mujoco

    lines = [
        "# Throughput (benchmarks/throughput.py)\n",
        f"Machine: {cpu_name()}, MuJoCo {mujoco.__version__}; load average at the start "
        f"{os.getloadavg()[0]:.1f} (a shared machine: the ratios count, not the absolute "
        "numbers).\n",
        "## The run loop against its physics (`softsim run`, one thread)\n",
        f"{args.repeat} single runs each; the row is the worst (lowest ratio), beside the median "
        "ratio. Physics: the time in MuJoCo's stepping calls on the run's own states. Target: "
        f"every single run at >= {LOOP_TARGET} of its physics' real-time factor.\n",
        "| scenario | run (x real time) | physics alone (x real time) | ratio | median ratio "
        "| target |",
        "|---|---|---|---|---|---|",
    ]
    print("\n".join(lines), flush=True)
    lines += loop_split([s for s in args.scenarios.split(",") if s], args.repeat)
    stage_rows, ceiling = loop_stages("pipe_crossing")
    lines += [
        "\n### Where a tick of the pipe crossing goes\n",
        "One more run of `pipe_crossing` with each stage of the loop timed (us per control tick of "
        "two physics steps). With every stage but the controller's command gone, the ratio would "
        f"be {ceiling:.3f}: "
        + (
            "the closed loop's own arithmetic alone keeps a Python loop under the target on this "
            "scene.\n"
            if ceiling < LOOP_TARGET
            else f"the command alone would leave the target ({LOOP_TARGET}) in reach; the "
            "measurement, the checks and the stepper's Python together keep the loop under it.\n"
        ),
        "| stage | us per tick |",
        "|---|---|",
        *stage_rows,
    ]
    batch = args.batch or args.targets + 3
    pool_s, batch_s, diff, nrows = pool_vs_batch(args.targets, args.workers, batch, args.seed)
    ratio = pool_s / batch_s
    verdict = "met" if ratio >= 1.5 else f"missed by {1.5 - ratio:.2f}"
    lines += [
        "\n## IK vs physics: process pool against the CPU batch\n",
        f"{args.targets} random targets and the paper's 3, every controller, gravity on and off "
        f"({nrows} runs of {1.0 + 2.0:.0f} s simulated), on {args.workers} cores: "
        f"`ik_vs_physics.py --targets {args.targets} --workers {args.workers}` (a pool of "
        f"{args.workers} processes) against `--batch {batch}` ({args.workers} rollout threads "
        "in one process). Target: the batch >= 1.5x faster.\n",
        "| path | wall (s) | per run (ms) |",
        "|---|---|---|",
        f"| process pool | {pool_s:.1f} | {pool_s / nrows * 1e3:.0f} |",
        f"| CPU batch | {batch_s:.1f} | {batch_s / nrows * 1e3:.0f} |",
        f"\nSpeed-up {ratio:.2f}x ({verdict}); largest difference in a settled tip error between "
        f"the two paths {diff:.2e} mm.",
        f"\nLoad average at the end: {os.getloadavg()[0]:.1f}.",
    ]
    print("\n".join(lines[-10:]))
    write_text(args.out, "\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
