"""Many runs at once: N variants of a scenario stepped together, the controllers batched.

:func:`run_batch` takes N worlds (a scene, a plan and a controller each; the scenes compiled to
one model structure: other targets, gains, perturbed stiffness or friction, designs with the same
bodies and tendons) and runs them like N calls of :func:`softsim.sim.run`, but with one back-end
call per control tick for all worlds (:mod:`softsim.sim.backends`: ``mujoco.rollout`` on
``nthread`` threads on the CPU, MuJoCo Warp on a GPU) and the controllers evaluated through the
protocol's batch half (:func:`softsim.control.batching.batch_for`: a controller class's own
vectorised ``command_batch``, as the shipped three have, else each world's ``command`` in turn).
Each world gets the trajectory
:func:`softsim.sim.run` would give it (to rounding; ``tests/test_batch.py`` holds them to 1e-9 m),
with ``meta["batch"]`` saying how it was run; its wall, CPU and physics times are the batch's
divided by N.

What a batch cannot do (:func:`unbatchable` says which applies): scenes with an environment (the
arm-environment contacts the report counts are not recorded per world) and worlds whose
timestep, control rate, record rate or pre-roll differ.
"""

from __future__ import annotations

import time as _time
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from softsim.control import Controller, segment_bending
from softsim.control.batching import BatchCommand, BatchMeasurement, batch_for
from softsim.errors import InputError
from softsim.plan import Plan
from softsim.progress import Progress
from softsim.sim.backends import Backend, make_backend
from softsim.sim.checks.divergence import CHECKED_WARNINGS
from softsim.sim.recording import Recording, assemble
from softsim.sim.runner import INSTABILITY_WARNINGS, Timing, check_run, no_contacts
from softsim.sim.scene import Scene
from softsim.trajectory import Trajectory

if TYPE_CHECKING:
    from softsim.control.protocol import ControllerProtocol
    from softsim.scenario import Scenario

__all__ = ["run_batch", "unbatchable"]

_WARNINGS = [w for w in INSTABILITY_WARNINGS if w in CHECKED_WARNINGS]
"""The runner's instability warnings that a back end reports per world, in the runner's order."""
_WARN_ORDER = np.array([CHECKED_WARNINGS.index(w) for w in _WARNINGS])
_WARN_NAMES = [w.name for w in _WARNINGS]


def unbatchable(scenes: Sequence[Scene], controllers: Sequence[ControllerProtocol]) -> str | None:
    """Why these worlds cannot run as one batch (None when they can)."""
    if not scenes:
        return "no worlds"
    first = scenes[0]
    for s in scenes:
        if s.env_geom.any():
            return (
                f"scene {s.name!r} has an environment: its arm-environment contacts are "
                "recorded one run at a time"
            )
        if s.model.opt.timestep != first.model.opt.timestep:
            return "the worlds' physics timesteps differ"
        if s.slide_locked != first.slide_locked:
            return "some worlds have the insertion slide locked and some free"
        if not np.array_equal(s.tendon_actuators, first.tendon_actuators):
            return "the worlds' tendon actuators differ"
        if (s.model.nq, s.model.nv, s.model.nu, s.model.nbody) != (
            first.model.nq,
            first.model.nv,
            first.model.nu,
            first.model.nbody,
        ):
            return "the worlds' models differ in structure (bodies, joints or actuators)"
    if len({c.rate for c in controllers}) > 1:
        return "the worlds' control rates differ"
    return None


class _Worlds:
    """The per-world constants the measurement and the recording need, stacked."""

    def __init__(self, scenes: Sequence[Scene]) -> None:
        s0 = scenes[0]
        self.n = len(scenes)
        self.ends = s0.segment_end_bodies
        self.bodies = s0.backbone_bodies
        self.tip = s0.tip_site
        self.slide = None if s0.slide_locked else s0.slide_qpos
        self.slide_act = s0.slide_actuator
        self.tendons = s0.tendons
        self.acts = s0.tendon_actuators
        self.rot_t = np.stack([s.hole_from_world[:3, :3].T for s in scenes])
        self.shift = np.stack([s.hole_from_world[:3, 3] for s in scenes])
        self.hole = np.array([s.hole_radius is not None for s in scenes])

    def to_hole(self, points: np.ndarray) -> np.ndarray:
        """World points ``(N, ..., 3)`` of every world in its own hole frame."""
        p = np.asarray(points, float)
        flat = p.reshape(self.n, -1, 3)
        out = np.einsum("wpi,wij->wpj", flat, self.rot_t) + self.shift[:, None, :]
        return out.reshape(p.shape)

    def measure(self, backend: Backend, full: bool = False) -> tuple[BatchMeasurement, np.ndarray]:
        """Every world's measurement and backbone (hole frame) as the back end left them;
        ``full`` adds the tip axis and the tendons' lengths and pulls."""
        n = self.n
        rot = backend.xmat()[:, self.ends].reshape(n, -1, 3, 3)
        bending = segment_bending(rot)
        tip = self.to_hole(backend.site_xpos()[:, self.tip])
        qpos = backend.state()[0]
        ins = np.zeros(n) if self.slide is None else qpos[:, self.slide].copy()
        body = self.to_hole(backend.xpos()[:, self.bodies])
        z = body[..., 2]
        cross = (z[:, :-1] < 0.0) & (z[:, 1:] >= 0.0)
        has = cross.any(axis=1) & self.hole
        j = np.argmax(cross, axis=1)
        rows = np.arange(n)
        za, zb = z[rows, j], z[rows, j + 1]
        with np.errstate(invalid="ignore", divide="ignore"):
            f = np.where(has, -za / np.where(has, zb - za, 1.0), 0.0)
        p0, p1 = body[rows, j, :2], body[rows, j + 1, :2]
        entry = np.where(has[:, None], p0 + f[:, None] * (p1 - p0), np.nan)
        meas = BatchMeasurement(tip=tip, bending=bending, insertion=ins, entry=entry)
        if full:
            axes = backend.site_xmat()[:, self.tip].reshape(n, 3, 3)[:, :, 2]
            meas.tip_axis = np.einsum("wi,wij->wj", axes, self.rot_t)
            meas.tendon_length = backend.ten_length()[:, self.tendons].copy()
            meas.tendon_tension = -backend.actuator_force()[:, self.acts]
        return meas, body


class _Samples:
    """One world's record arrays (lists of rows until the run ends)."""

    def __init__(self) -> None:
        self.rows: dict[str, list[Any]] = {
            k: [] for k in ("time", "tip", "qpos", "qvel", "backbone", "bending", "tlen", "tten")
        }
        self.rows["tcmd"] = []
        self.rows["ins"] = []

    def recording(self) -> Recording:
        r = self.rows
        return Recording(**{k: np.array(v) for k, v in r.items()})


def _controls(
    prev: np.ndarray,
    cmd: BatchCommand,
    w: _Worlds,
    ramp: np.ndarray,
    lo: np.ndarray,
    hi: np.ndarray,
    limited: np.ndarray,
) -> np.ndarray:
    """Every world's control rows over a tick, ramped at the commands' rates and clipped (as the
    one-by-one runner's ``Stepper``): ``(N, nstep, nu)``."""
    ctrl = prev.copy()
    ctrl[:, w.acts] = cmd.tendons
    if cmd.slide is not None:
        ctrl[:, w.slide_act] = cmd.slide
    rows = np.repeat(ctrl[:, None, :], ramp.shape[0], axis=1)
    rows[:, :, w.acts] += ramp[None, :, :] * cmd.tendon_rate[:, None, :]
    if cmd.slide is not None:
        rate = np.where(cmd.slide_rate != 0.0, cmd.slide_rate, 0.0)
        rows[:, :, w.slide_act] += ramp[None, :, 0] * rate[:, None]
    return np.where(limited, np.clip(rows, lo, hi), rows)


def run_batch(
    scenes: Sequence[Scene],
    plans: Sequence[Plan],
    controllers: Sequence[Controller],
    *,
    duration: float | None = None,
    record_rate: float = 50.0,
    preroll: float = 1.0,
    scenarios: Sequence[Scenario | None] | None = None,
    backend: str = "cpu",
    nthread: int = 1,
    progress: bool = False,
    **backend_options: Any,
) -> list[Trajectory]:
    """Run N worlds together; the i-th trajectory is what ``sim.run(scenes[i], plans[i],
    controllers[i], ...)`` gives, to rounding.

    Args:
        scenes, plans, controllers: one per world (controllers unprepared: each is prepared for
            its scene and plan here, as :func:`softsim.sim.run` does).
        duration: simulated time (s), every world; default each plan's end.
        record_rate, preroll: as :func:`softsim.sim.run`, every world.
        scenarios: the worlds' scenarios for the trajectories' metadata.
        backend: ``"cpu"`` or ``"warp"`` (:mod:`softsim.sim.backends`).
        nthread: CPU threads for the ``cpu`` back end.
        progress: a progress line on stderr.
    """
    n = len(scenes)
    if not (len(plans) == len(controllers) == n) or n == 0:
        raise InputError("batch: expected one scene, plan and controller per world")
    why = unbatchable(scenes, controllers)
    if why is not None:
        raise InputError(f"batch: cannot run these worlds together: {why}")
    for scene, plan in zip(scenes, plans, strict=True):
        check_run(scene, plan, preroll, record_rate)
    scenarios = list(scenarios) if scenarios is not None else [None] * n
    m0 = scenes[0].model
    dt = float(m0.opt.timestep)
    rate = controllers[0].rate
    timings = [
        Timing.of(
            dt,
            rate,
            record_rate,
            p.end_time if duration is None else float(duration),
            preroll,
            duration,
        )
        for p in plans
    ]
    t0 = timings[0]
    nstep, tick, n_pre = t0.steps_per_tick, t0.tick, t0.n_pre
    n_ticks = np.array([t.n_ticks for t in timings])
    last = int(n_ticks.max())
    for c, scene, plan in zip(controllers, scenes, plans, strict=True):
        c.prepare(scene.info(), plan)
    ctrl_b = batch_for(controllers)
    full = ctrl_b.full_measurement
    if backend == "cpu":
        backend_options.setdefault("nthread", nthread)
    back = make_backend(backend, [s.model for s in scenes], n, **backend_options)
    w = _Worlds(scenes)

    # the initial state: qpos0, the first command, as mj_forward leaves a fresh MjData
    first = ctrl_b.command_batch(0.0, None)
    ctrl = np.zeros((n, m0.nu))
    ctrl[:, w.acts] = first.tendons
    if first.slide is not None:
        ctrl[:, w.slide_act] = first.slide
    qpos0 = np.stack([s.model.qpos0 for s in scenes])
    back.set_state(qpos0, np.zeros((n, m0.nv)), np.zeros((n, m0.na)), ctrl)
    ramp = (np.arange(nstep) * dt)[:, None]
    lo, hi = m0.actuator_ctrlrange[:, 0], m0.actuator_ctrlrange[:, 1]
    limited = m0.actuator_ctrllimited.astype(bool)
    needs = ctrl_b.needs_measurement

    samples = [_Samples() for _ in range(n)]
    status: list[str] = ["completed"] * n
    stop: list[tuple[float | None, str | None]] = [(None, None)] * n
    alive = np.ones(n, dtype=bool)
    physics_s = 0.0
    sim_time = 0.0
    bar = Progress(
        f"softsim batch {scenes[0].name} x{n} ({ctrl_b.name}, {back.name})",
        float(last * tick),
        unit="s",
        enabled=None if progress else False,
    )

    def step(t_plan: float, meas: BatchMeasurement | None) -> None:
        nonlocal ctrl, physics_s, sim_time
        cmd = ctrl_b.command_batch(t_plan, meas)
        rows = _controls(ctrl, cmd, w, ramp, lo, hi, limited)
        start = _time.perf_counter()
        back.step(rows, nstep)
        physics_s += _time.perf_counter() - start
        ctrl = rows[:, -1]
        for _ in range(nstep):
            sim_time += dt

    def take(
        worlds: np.ndarray, meas: BatchMeasurement, body: np.ndarray, clean: bool = False
    ) -> None:
        """Append a sample of each of ``worlds`` (NaNs zeroed with ``clean``)."""
        qpos, qvel, _ = back.state()
        tlen = back.ten_length()[:, w.tendons]
        tten = -back.actuator_force()[:, w.acts]
        fix = np.nan_to_num if clean else (lambda v: v)
        for world in worlds:
            r = samples[world].rows
            r["time"].append(sim_time)
            r["tip"].append(fix(meas.tip[world]))
            r["qpos"].append(fix(qpos[world]))
            r["qvel"].append(fix(qvel[world]))
            r["backbone"].append(fix(body[world]))
            r["bending"].append(fix(meas.bending[world]))
            r["tlen"].append(fix(tlen[world]))
            r["tten"].append(fix(tten[world]))
            r["tcmd"].append(ctrl[world, w.acts].copy())
            r["ins"].append(float(fix(meas.insertion[world])))

    def check(offset: float, during: str) -> None:
        """Stop the worlds that became unstable in the last tick, with the runner's cause: the
        first of its instability warnings MuJoCo's checks raised, else a NaN in the state."""
        qpos, qvel, _ = back.state()
        warned = back.warned()[:, _WARN_ORDER]
        nan = ~(np.isfinite(qpos).all(axis=1) & np.isfinite(qvel).all(axis=1))
        bad = alive & (warned.any(axis=1) | nan)
        if not bad.any():
            return
        t_stop = sim_time + offset
        for world in np.nonzero(bad)[0]:
            flags = warned[world]
            cause = _WARN_NAMES[int(np.argmax(flags))] if flags.any() else "NaN in the state"
            alive[world] = False
            status[world] = f"unstable{during}: {cause} at t = {t_stop:.4f} s"
            stop[world] = (t_stop, cause)
        meas, body = w.measure(back)
        take(np.nonzero(bad)[0], meas, body, clean=True)

    wall0 = _time.perf_counter()
    cpu0 = _time.process_time()
    for _ in range(n_pre):
        step(0.0, w.measure(back, full)[0] if needs else None)
        check(-n_pre * tick, " during the pre-roll")
    sim_time = 0.0
    for k in range(last + 1):
        rec = alive & ((k % t0.record_every == 0) | (k == n_ticks)) & (k <= n_ticks)
        meas = body = None
        if needs or rec.any():
            meas, body = w.measure(back, full)
        if rec.any():
            take(np.nonzero(rec)[0], meas, body)
        if k == last or not alive.any():
            break
        step(sim_time, meas)
        check(0.0, "")
        if bar.enabled:
            bar.update(sim_time, f"{n} worlds")
    wall = _time.perf_counter() - wall0
    cpu = _time.process_time() - cpu0
    bar.close()

    out = []
    for world in range(n):
        plan = plans[world]
        st = status[world]
        if st == "completed" and plan.status != "completed":
            st = f"plan incomplete: {plan.status}"
        rec_w = samples[world].recording()
        sim_w = float(rec_w.time[-1]) if rec_w.time.size else 0.0
        traj = assemble(
            scenes[world],
            plan,
            rec_w,
            no_contacts(),  # a batch runs only scenes without an environment
            controller_name=ctrl_b.name,
            scenario=scenarios[world],
            timestep=dt,
            tick=tick,
            record_every=t0.record_every,
            status=st,
            stop_time=stop[world][0],
            stop_reason=stop[world][1],
            sim_time=sim_w,
            preroll=n_pre * tick,
            floor_contacts=None,
        )
        traj.meta.update(
            {
                "wall_time_s": wall / n,
                "cpu_time_s": cpu / n,
                "physics_time_s": physics_s / n,
                "batch": {
                    "worlds": n,
                    "backend": back.name,
                    "nthread": backend_options.get("nthread"),
                    "notes": list(back.notes),
                    "wall_time_s": wall,
                },
            }
        )
        out.append(traj)
    close = getattr(back, "close", None)
    if close is not None:
        close()
    return out
