"""Running a sweep: one variant in a worker, many in local processes or on Ray, and :func:`run`.

:func:`execute` runs one variant (a plain-data task, so it can travel to another process or
machine) through :func:`softsim.pipeline.run_scenario` with its perturbation and returns the
report or the error, never raising. :func:`run` skips the variants whose stored report matches
(resume), hands the others to an executor, stores each result as it arrives and writes the
combined table. Executors: ``local``, a :class:`concurrent.futures.ProcessPoolExecutor`
(``forkserver`` where the platform has it, else ``spawn``), each worker's numeric libraries
limited to one thread; ``ray``, the same tasks as Ray tasks on a cluster or a local instance, the
driver writing every file (no shared file system needed).
"""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import json
import multiprocessing
import os
import signal
import sys
import tempfile
import threading
import time
import traceback
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from softsim import pipeline
from softsim.atomic import folder_lock, process_alive, start_time
from softsim.interrupts import Interrupted, raise_on_signals
from softsim.logs import mujoco_log
from softsim.metrics import REFUSED
from softsim.pipeline import run_scenario
from softsim.progress import Progress
from softsim.report import Report
from softsim.scenario import Scenario, from_dict
from softsim.sim.backends import require_backend
from softsim.sim.batch import run_batch, unbatchable
from softsim.sim.perturb import Perturbation, perturbation
from softsim.sweep.params import SweepError
from softsim.sweep.storage import (
    CSV_NAME,
    JSON_NAME,
    TRAJECTORY,
    Row,
    finished_report,
    json_default,
    store,
    write_csv,
    write_summary,
)
from softsim.sweep.variants import Sweep, Variant
from softsim.trajectory import Trajectory

THREAD_ENV: dict[str, str] = {
    name: "1"
    for name in (
        "OMP_NUM_THREADS",
        "OPENBLAS_NUM_THREADS",
        "MKL_NUM_THREADS",
        "NUMEXPR_NUM_THREADS",
        "VECLIB_MAXIMUM_THREADS",
    )
}
"""Set in every worker: one variant per core, no oversubscription by BLAS thread pools."""

EXECUTORS = ("local", "ray")

Task = dict[str, Any]
"""One variant for a worker: ``scenario`` (dict), ``source``, ``name``, ``perturb`` (dict) and
``trajectory`` (bool: return the trajectory as npz bytes)."""
Done = Callable[[Variant, dict[str, Any]], None]


def run_perturbed(scenario: Scenario, pert: Perturbation) -> tuple[Trajectory, Report]:
    """``softsim run``'s pipeline under a perturbation of the physics: ``(trajectory, report)``."""
    return run_scenario(scenario, progress=False, perturbation=pert)


def execute(task: Task) -> dict[str, Any]:
    """Run one variant; never raises for a failing variant (its error is returned).

    Returns ``{"ok", "report" or "error", "traceback", "wall_s", "trajectory"}``, and
    ``"mujoco_log"`` (its text) where MuJoCo warned during the run.
    """
    start = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp, mujoco_log(Path(tmp)) as log:
        result = _execute(task, Path(tmp), start)
        if log.exists():  # MuJoCo warned: the log goes with the variant, not to the cwd
            result["mujoco_log"] = log.read_text(errors="replace")
    return result


def _execute(task: Task, tmp: Path, start: float) -> dict[str, Any]:
    """:func:`execute`'s run, with a scratch folder for the trajectory."""
    try:
        scenario = from_dict(task["scenario"], source=task["source"], default_name=task["name"])
        traj, report = run_perturbed(scenario, perturbation(task["perturb"]))
        blob = None
        if task.get("trajectory") and not report.refused:  # a refusal's tick at rest: no result
            blob = traj.save(tmp / TRAJECTORY).read_bytes()
        return {
            "ok": True,
            "report": json.loads(json.dumps(report, default=json_default)),
            "wall_s": time.perf_counter() - start,
            "trajectory": blob,
        }
    except Exception as exc:  # a failed variant must not stop the sweep: report it instead
        return {
            "ok": False,
            "error": f"{type(exc).__name__}: {exc}",
            "traceback": traceback.format_exc(),
            "wall_s": time.perf_counter() - start,
            "trajectory": None,
        }


def _prepared(task: Task) -> pipeline.Prepared | str:
    """A variant prepared as :func:`execute` prepares it (its perturbation of the physics in the
    scene's model, the controllers nominal), or why it cannot be batched."""
    pert = perturbation(task["perturb"])
    sc = from_dict(task["scenario"], source=task["source"], default_name=task["name"])
    prep = pipeline.prepare(sc, perturbation=pert)
    if prep.verdict.refused is not None:
        return "the payload guard refuses it"
    return prep


def run_batched(
    tasks: list[tuple[Variant, Task]],
    batch: int,
    nthread: int,
    done: Done,
    backend: str = "cpu",
    device: str | None = None,
) -> list[tuple[Variant, Task]]:
    """Run the tasks ``batch`` at a time as batches (:func:`softsim.sim.batch.run_batch` on
    ``backend``: ``cpu`` with ``nthread`` rollout threads, or ``warp`` on the Warp ``device``);
    returns the tasks that cannot be batched, with why on stderr.

    The report of a batched variant is ``softsim run``'s (:func:`softsim.pipeline.run_scenario`:
    the same metrics, expectations and ``passed``) from the batch's trajectory.
    """
    ready: list[tuple[Variant, Task, pipeline.Prepared]] = []
    rest: list[tuple[Variant, Task]] = []
    reasons: set[str] = set()
    for variant, task in tasks:
        try:
            got = _prepared(task)
        except Exception:  # its error is execute()'s to report, one by one
            got = "it fails before its run"
        if isinstance(got, str):
            rest.append((variant, task))
            reasons.add(got)
            continue
        why = unbatchable([got.scene], [got.controller])
        if why is not None:
            rest.append((variant, task))
            reasons.add(why)
            continue
        ready.append((variant, task, got))
    groups: dict[tuple[object, ...], list[tuple[Variant, Task, pipeline.Prepared]]] = {}
    for item in ready:
        sc, ctrl = item[2].scenario, item[2].controller
        m = item[2].scene.model
        key = (type(ctrl), ctrl.rate, m.opt.timestep, m.nq, m.nv, m.nu, m.nbody, m.ngeom)
        key += (sc.run.record_rate, sc.run.preroll, sc.run.duration)
        groups.setdefault(key, []).append(item)
    for items in groups.values():
        for k in range(0, len(items), batch):
            _run_group(items[k : k + batch], nthread, done, backend, device)
    if rest:
        print(
            f"softsim sweep --batch: {len(rest)} variant(s) run one by one: "
            f"{'; '.join(sorted(reasons))}",
            file=sys.stderr,
        )
    return rest


def _run_group(
    items: list[tuple[Variant, Task, pipeline.Prepared]],
    nthread: int,
    done: Done,
    backend: str,
    device: str | None,
) -> None:
    """One batch of prepared variants; each result as :func:`execute` returns it."""
    options: dict[str, Any] = {"device": device} if backend == "warp" else {}
    start = time.perf_counter()
    scs = [it[2].scenario for it in items]
    # MuJoCo's log of the batch: it cannot tell the worlds apart, so it goes with the variants
    # that did not complete, or with every variant of the batch when all completed
    with tempfile.TemporaryDirectory() as tmp, mujoco_log(Path(tmp)) as log:
        try:
            trajs = run_batch(
                [it[2].scene for it in items],
                [it[2].plan for it in items],
                [it[2].controller for it in items],
                duration=scs[0].run.duration,
                record_rate=scs[0].run.record_rate,
                preroll=scs[0].run.preroll,
                scenarios=scs,
                nthread=nthread,
                backend=backend,
                **options,
            )
        except Exception as exc:  # a failed batch must not stop the sweep: report every variant
            for variant, _, _ in items:
                done(
                    variant,
                    {
                        "ok": False,
                        "error": f"{type(exc).__name__}: {exc}",
                        "traceback": traceback.format_exc(),
                        "wall_s": time.perf_counter() - start,
                        "trajectory": None,
                    },
                )
            return
        text = log.read_text(errors="replace") if log.exists() else ""
    wall = (time.perf_counter() - start) / len(items)
    failed = [traj.status != "completed" for traj in trajs]
    for (variant, task, prep), traj, bad in zip(items, trajs, failed, strict=True):
        report = pipeline.score(prep, traj)
        blob = None
        if task.get("trajectory") and not report.refused:  # a refusal's tick at rest: no result
            with tempfile.TemporaryDirectory() as tmp:
                blob = traj.save(Path(tmp) / TRAJECTORY).read_bytes()
        result = {
            "ok": True,
            "report": json.loads(json.dumps(report, default=json_default)),
            "wall_s": wall,
            "trajectory": blob,
        }
        if text and (bad or not any(failed)):
            result["mujoco_log"] = f"(MuJoCo's log of a batch of {len(items)} variants)\n{text}"
        done(variant, result)


PARENT_POLL = 0.5
"""How often (s) a worker looks whether the sweep that started it is still alive."""


def watch_parent(
    pid: int,
    started: str | None,
    on_death: Callable[[], None],
    interval: float = PARENT_POLL,
) -> None:
    """Call ``on_death`` once process ``pid`` (started at ``started``, :func:`start_time`) has
    gone: it died, or its PID now belongs to another process. Returns after the call.

    A worker's parent is the forkserver, which lives as long as any worker does (every child
    holds its liveness pipe), so neither a parent-death signal nor the pipe ends the workers of a
    driver killed with SIGKILL: each watches the driver itself.
    """
    while process_alive(pid) and (started is None or start_time(pid) == started):
        time.sleep(interval)
    on_death()


def _worker_init(driver: int, started: str | None) -> None:
    """Worker set-up: one thread per numeric library; Ctrl-C is the driver's to handle (it
    stops the workers), so a worker ignores SIGINT instead of printing a traceback; and a
    thread that ends the worker at once when the driver dies (:func:`watch_parent`)."""
    os.environ.update(THREAD_ENV)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    watcher = threading.Thread(
        target=watch_parent,
        args=(driver, started, lambda: os._exit(1)),
        name="softsim-watch-driver",
        daemon=True,
    )
    watcher.start()


@contextlib.contextmanager
def _thread_env() -> Iterator[None]:
    """Thread limits in this process's environment while workers are started (they inherit)."""
    old = {k: os.environ.get(k) for k in THREAD_ENV}
    os.environ.update(THREAD_ENV)
    try:
        yield
    finally:
        for k, v in old.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def _context() -> multiprocessing.context.BaseContext:
    methods = multiprocessing.get_all_start_methods()
    return multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")


def run_local(tasks: list[tuple[Variant, Task]], workers: int, done: Done) -> None:
    """Run the tasks here (one worker or one task) or in a pool of ``workers`` processes."""
    if workers <= 1 or len(tasks) <= 1:
        for variant, task in tasks:
            done(variant, execute(task))
        return
    with _thread_env():
        pool = cf.ProcessPoolExecutor(
            max_workers=min(workers, len(tasks)),
            mp_context=_context(),
            initializer=_worker_init,
            initargs=(os.getpid(), start_time(os.getpid())),
        )
        try:
            futures = {pool.submit(execute, task): variant for variant, task in tasks}
            for fut in cf.as_completed(futures):
                done(futures[fut], fut.result())
        except BaseException:
            _stop_pool(pool)
            raise
        pool.shutdown(wait=True)


def _stop_pool(pool: cf.ProcessPoolExecutor) -> None:
    """End the pool now: its workers (mid-variant ones too) and the forkserver that forked them,
    so none outlives an interrupted driver."""
    # ProcessPoolExecutor can only wait for running tasks; its processes are in a private field
    workers = list((getattr(pool, "_processes", None) or {}).values())
    for proc in workers:
        with contextlib.suppress(OSError, ValueError):
            proc.terminate()
    pool.shutdown(wait=False, cancel_futures=True)
    for proc in workers:
        with contextlib.suppress(OSError, ValueError, AssertionError):
            proc.join(timeout=5.0)
    if "forkserver" in multiprocessing.get_all_start_methods():
        from multiprocessing import forkserver  # the stdlib's module, only to stop its server

        with contextlib.suppress(OSError, AttributeError):
            forkserver._forkserver._stop()  # private: the only way to end it before exit


def run_ray(
    tasks: list[tuple[Variant, Task]], workers: int, address: str | None, done: Done
) -> None:
    """Run the tasks as Ray tasks on the cluster at ``address`` or on a local instance."""
    try:
        import ray  # optional dependency (softsim[ray]), imported only by this executor
    except ImportError:
        raise SweepError(
            "--executor ray: the ray package is not installed (pip install 'softsim[ray]' or "
            "pip install ray)"
        ) from None
    started = False
    if not ray.is_initialized():
        env = {"env_vars": dict(THREAD_ENV)}
        if address:
            ray.init(address=address, runtime_env=env, log_to_driver=False)
        else:
            ray.init(
                num_cpus=max(1, workers),
                include_dashboard=False,
                runtime_env=env,
                log_to_driver=False,
            )
        started = True
    try:
        remote = ray.remote(num_cpus=1, max_retries=0)(execute)
        pending = {remote.remote(task): variant for variant, task in tasks}
        while pending:
            ready, _ = ray.wait(list(pending), num_returns=1)
            for ref in ready:
                variant = pending.pop(ref)
                try:
                    result = ray.get(ref)
                except Exception as exc:  # the task itself died (worker crash): report it
                    result = {
                        "ok": False,
                        "error": f"ray task failed: {type(exc).__name__}: {exc}",
                        "traceback": traceback.format_exc(),
                        "wall_s": 0.0,
                        "trajectory": None,
                    }
                done(variant, result)
    finally:
        if started:
            ray.shutdown()


@dataclass
class SweepResult:
    """Rows in variant order, where the files went, and counts."""

    rows: list[Row]
    out: Path
    csv: Path
    wall_s: float

    @property
    def failed(self) -> list[Row]:
        """Variants that raised."""
        return [r for r in self.rows if r.status == "failed"]

    @property
    def refused(self) -> list[Row]:
        """Variants refused before their run (:func:`softsim.sim.checks.guard.check`): no result."""
        return [r for r in self.rows if r.status.startswith(REFUSED)]

    @property
    def incomplete(self) -> list[Row]:
        """Variants that ran but did not complete (unstable, runaway, no checkpoint, ...)."""
        done = ("completed", "failed")
        return [r for r in self.rows if r.status not in done and not r.status.startswith(REFUSED)]

    @property
    def resumed(self) -> list[Row]:
        """Variants read back from an earlier run."""
        return [r for r in self.rows if r.skipped]


class _Tally:
    """Counts for the progress line: ``3/8 variants  1 failed, 0 refused, 2 resumed, 12 s, ~20 s
    left``."""

    def __init__(self, bar: Progress) -> None:
        self.bar = bar
        self.done = self.failed = self.refused = self.resumed = 0

    def add(self, row: Row) -> None:
        self.done += 1
        self.failed += row.status == "failed"
        self.refused += row.status.startswith(REFUSED)
        self.resumed += row.skipped
        elapsed = self.bar.elapsed
        ran, left = self.done - self.resumed, self.bar.total - self.done
        eta = f", ~{elapsed / ran * left:.0f} s left" if ran and left else ""
        counts = f"{self.failed} failed, {self.refused} refused, {self.resumed} resumed"
        note = f"{counts}, {elapsed:.0f} s{eta}"
        self.bar.update(self.done, note)


def _writable(root: Path) -> None:
    try:
        root.mkdir(parents=True, exist_ok=True)
        probe = root / f".write-test-{os.getpid()}"
        probe.write_text("")
        probe.unlink()
    except OSError as exc:
        raise SweepError(f"out: cannot write to {root}: {exc.strerror}") from None


def run(
    sweep: Sweep,
    out: str | os.PathLike[str] | None = None,
    *,
    workers: int | None = None,
    executor: str = "local",
    address: str | None = None,
    force: bool = False,
    trajectories: bool = False,
    progress: bool = True,
    batch: int = 0,
    backend: str = "cpu",
    device: str | None = None,
) -> SweepResult:
    """Run every variant of the sweep (resuming finished ones) and write the combined table.

    Args:
        sweep: the sweep (from :func:`~softsim.sweep.from_scenario` or a sweep file).
        out: output folder (default ``results/sweeps/<sweep name>``).
        workers: parallel processes / Ray CPUs (default: the machine's core count).
        executor: ``"local"`` or ``"ray"``.
        address: Ray cluster address (``ray.init(address=...)``); default a local instance.
        force: redo variants that already have a matching report.
        trajectories: also keep each variant's ``trajectory.npz``.
        progress: show a progress line on stderr (on a terminal only).
        batch: run up to this many variants at once as batches (:func:`run_batched`) where
            they allow it, the others by ``executor``.
        backend: the batches' back end: ``"cpu"`` (``workers`` rollout threads) or ``"warp"``
            (MuJoCo Warp, the ``warp`` extra); ``"warp"`` needs ``batch`` > 0.
        device: the Warp device for ``backend="warp"`` (``"cpu"``, ``"cuda:0"``; default
            Warp's own: the first GPU if there is one).
    Returns:
        :class:`SweepResult`; failed variants are in it with their error, never raised.
    """
    if executor not in EXECUTORS:
        raise SweepError(f"executor: expected one of {', '.join(EXECUTORS)}, got {executor!r}")
    if isinstance(batch, bool) or not isinstance(batch, int) or batch < 0:
        raise SweepError(f"--batch: expected an integer >= 0 (0: no batch), got {batch!r}")
    require_backend(backend)
    if backend != "cpu" and batch <= 0:
        raise SweepError(f"--backend {backend}: runs the batch, so give --batch N as well")
    if device is not None and backend != "warp":
        raise SweepError(f"--device {device!r}: is a Warp device; give it with --backend warp")
    if workers is None:
        workers = os.cpu_count() or 1
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise SweepError(f"workers: expected an integer >= 1, got {workers!r}")
    variants = sweep.variants()
    root = Path(out) if out is not None else Path("results") / "sweeps" / sweep.name
    _writable(root)
    start = time.perf_counter()
    bar = Progress(
        f"softsim sweep {sweep.name}",
        len(variants),
        unit="variants",
        enabled=None if progress else False,
    )
    tally = _Tally(bar)
    rows: dict[int, Row] = {}
    tasks: list[tuple[Variant, Task]] = []
    for v in variants:
        report = None if force else finished_report(root / v.name, v)
        if report is not None:
            rows[v.index] = Row(v, str(report.get("status")), report=report, skipped=True)
            tally.add(rows[v.index])
            continue
        task = {
            "scenario": v.scenario,
            "source": sweep.source,
            "name": sweep.name,
            "perturb": v.perturb,
            "trajectory": trajectories,
        }
        tasks.append((v, task))

    def done(variant: Variant, result: dict[str, Any]) -> None:
        rows[variant.index] = store(root / variant.name, variant, result)
        tally.add(rows[variant.index])

    held = contextlib.ExitStack()
    held.enter_context(folder_lock(root))  # a second sweep into this folder is refused
    try:
        with raise_on_signals():
            if batch > 0:
                tasks = run_batched(tasks, batch, workers, done, backend, device)
            if executor == "local":
                run_local(tasks, workers, done)
            else:
                run_ray(tasks, workers, address, done)
    except Interrupted as exc:
        if exc.signum == signal.SIGINT:
            raise KeyboardInterrupt from None  # as Python raises it: the caller says what's kept
        print(
            f"\nsoftsim sweep: interrupted by {exc.signal_name}; the finished variants are kept "
            "(see sweep.csv): re-run the same command to resume",
            file=sys.stderr,
        )
        raise
    finally:
        bar.close()
        ordered = [rows[i] for i in sorted(rows)]
        csv_path = write_csv(root / CSV_NAME, ordered)
        write_summary(root / JSON_NAME, sweep, len(variants), ordered)
        held.close()
    return SweepResult(ordered, root, csv_path, time.perf_counter() - start)
