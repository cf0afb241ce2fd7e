"""Run a :class:`softsim.plan.Plan` through a :class:`softsim.sim.scene.Scene` with a controller.

:func:`run` steps the physics in MuJoCo's C code between control ticks (one ``mj_step`` per
physics step with its own control row, so the commands ramp at their planned rates within a tick,
or one ``mj_step`` call of ``nstep`` steps when they hold), asks the controller for commands at
each tick, records at a chosen rate, and stops when the simulation becomes unstable (a MuJoCo
warning such as a bad ``qacc``, or a NaN), saying when and why. A pre-roll with the plan held at
its start lets the arm come to rest under gravity before t = 0. Same scene, plan and controller
give the same numbers (single thread, fixed step). Making the scene, the plan and the controller
from a scenario is :mod:`softsim.pipeline`'s job.

The loop is lean: preallocated control rows and record arrays, and
the recording's frame changes done once over all samples after the loop, so the run costs little
more than its physics. The time spent in MuJoCo's stepping calls (with the control row each step
is given) is measured on its own
(``meta["physics_time_s"]``): ``report.json``'s ``physics_realtime_factor`` beside the run's
``realtime_factor``. The recording and the trajectory it makes are :mod:`softsim.sim.recording`'s
(shared with the batch runner, :mod:`softsim.sim.batch`).
"""

from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np

from softsim.control import Command, Controller, Measurement
from softsim.errors import InputError
from softsim.plan import Plan
from softsim.progress import Progress
from softsim.sim.recording import Recorder, Recording, as_slice, assemble
from softsim.sim.scene import Scene, SceneError
from softsim.trajectory import Trajectory

if TYPE_CHECKING:
    from softsim.scenario import Scenario

__all__ = [
    "INSTABILITY_WARNINGS",
    "RangeCheck",
    "Recording",
    "Scene",
    "SceneError",
    "Timing",
    "assemble",
    "check_run",
    "measure",
    "run",
]

INSTABILITY_WARNINGS = (
    mujoco.mjtWarning.mjWARN_BADQACC,
    mujoco.mjtWarning.mjWARN_BADQPOS,
    mujoco.mjtWarning.mjWARN_BADQVEL,
    mujoco.mjtWarning.mjWARN_BADCTRL,
    mujoco.mjtWarning.mjWARN_CONTACTFULL,
    mujoco.mjtWarning.mjWARN_CNSTRFULL,
)


def measure(scene: Scene, data: mujoco.MjData) -> Measurement:
    """Tip (hole frame), per-segment bending vectors and insertion depth of the simulated arm."""
    return Measurer(scene)(data)


class Measurer:
    """:func:`measure` for one scene, its indices and frame resolved once.

    The run loop calls it every tick, so it keeps to few NumPy calls: the entry-plane crossing is
    searched in a Python list of the 31 heights rather than by array masks, and a hole frame whose
    rotation only flips axes (the shipped scenes': the arm hangs down into the hole) is applied
    as a sign per axis instead of a matrix product. The numbers are those of the array
    formulation (the products by 0 and +-1 are exact, so only the sign of an exact zero can
    differ).
    """

    def __init__(self, scene: Scene) -> None:
        h = scene.hole_from_world
        self.rot, self.rot_t, self.shift = h[:3, :3], h[:3, :3].T, h[:3, 3]
        diag = np.diag(self.rot).copy()
        flips = np.array_equal(self.rot, np.diag(diag)) and bool(np.all(np.abs(diag) == 1.0))
        self.sign = diag if flips else None
        # the entry crossing's (x, y) signs and shift as Python floats
        self._sign_xy = (*diag[:2].tolist(), *self.shift[:2].tolist()) if flips else None
        self.ends = scene.segment_end_bodies
        self.bodies = scene.backbone_bodies
        self.tip = scene.tip_site
        self.slide = None if scene.slide_locked else scene.slide_qpos
        self.hole = scene.hole_radius is not None
        self.tendons = as_slice(scene.tendons)
        self.acts = as_slice(scene.tendon_actuators)

    def __call__(self, data: mujoco.MjData) -> Measurement:
        """The measurement of ``data`` as ``mj_step`` left it."""
        bending = _bending(data.xmat[self.ends].reshape(-1, 3, 3))
        ins = 0.0 if self.slide is None else float(data.qpos[self.slide])
        sign, shift = self.sign, self.shift
        axis_world = data.site_xmat[self.tip][2::3]  # the tip frame's z axis (third column)
        if sign is not None:
            tip = data.site_xpos[self.tip] * sign + shift
            axis = axis_world * sign
        else:
            tip = data.site_xpos[self.tip] @ self.rot_t + shift
            axis = self.rot @ axis_world
        entry = None
        if self.hole:
            entry = self._entry(data.xpos[self.bodies])
        return Measurement(
            tip=tip,
            bending=bending,
            insertion=ins,
            entry=entry,
            tip_axis=axis,
            tendon_length=data.ten_length[self.tendons].copy(),
            tendon_tension=-data.actuator_force[self.acts],
        )

    def _entry(self, xpos: np.ndarray) -> np.ndarray | None:
        """(x, y) in the hole frame where the backbone (bodies at world ``xpos``) first crosses
        the entry plane z = 0 going towards the tip, None if it does not."""
        sign, shift = self.sign, self.shift
        if sign is None:
            body = xpos @ self.rot_t + shift
            z = body[:, 2].tolist()
        else:
            z = (xpos[:, 2] * sign[2] + shift[2]).tolist()
        for j in range(len(z) - 1):
            if z[j] < 0.0 and z[j + 1] >= 0.0:
                f = -z[j] / (z[j + 1] - z[j])
                if sign is None:
                    a, b = body[j, :2], body[j + 1, :2]
                    return a + f * (b - a)
                # the two bodies' (x, y) in Python floats: the same operations as on arrays
                sx, sy, hx, hy = self._sign_xy
                (ax, ay, _), (bx, by, _) = xpos[j : j + 2].tolist()
                ax, ay, bx, by = ax * sx + hx, ay * sy + hy, bx * sx + hx, by * sy + hy
                return np.array([ax + f * (bx - ax), ay + f * (by - ay)])
        return None


def _bending(rot: np.ndarray) -> np.ndarray:
    """:func:`softsim.control.segment_bending` of one arm's ``(n + 1, 3, 3)`` disc rotations.

    The same operations in the same order (the relative rotations and the angles by NumPy, the
    few scalars in Python floats), so the same bits at a fifth of the calls: the run loop's
    measurement is the largest cost beside the physics.
    """
    rel = np.swapaxes(rot[:-1], -1, -2) @ rot[1:]
    rows = rel.tolist()
    cos_a = np.array(
        [min(max(((r[0][0] + r[1][1]) + r[2][2] - 1.0) * 0.5, -1.0), 1.0) for r in rows]
    )
    angle = np.arccos(cos_a)
    sin = np.sin(angle).tolist()
    out = []
    for r, a, s in zip(rows, angle.tolist(), sin, strict=True):
        f = a / (2.0 * s) if s > 1e-9 else 0.5
        out.append((f * (r[0][2] - r[2][0]), -f * (r[2][1] - r[1][2])))
    return np.array(out)


class Stepper:
    """Steps the physics for one control tick, ramping the commands over its steps.

    The commands rise at the controller's planned rates within the tick (one control row per
    step, set before each ``mj_step``), so a stiff length servo follows a moving plan without the
    force steps a held (zero-order-hold) command would give. The rows are the ones a
    ``mujoco.rollout`` of the tick would take, and the states bit for bit the same (measured),
    without the rollout's state copies in and out at every tick; a held command is one
    ``mj_step`` call of ``nstep`` steps. ``physics_s`` sums the time spent in MuJoCo's stepping
    calls.
    """

    def __init__(self, scene: Scene, nstep: int) -> None:
        m = scene.model
        self.model, self.nstep = m, nstep
        self.rows = np.zeros((nstep, m.nu))
        self.ramp = (np.arange(nstep) * float(m.opt.timestep))[:, None]
        self.acts = as_slice(scene.tendon_actuators)
        self.slide = scene.slide_actuator
        # MuJoCo's clamp of a limited actuator's control; an unlimited one's bounds are infinite
        limited = m.actuator_ctrllimited.astype(bool)
        self.lo = np.where(limited, m.actuator_ctrlrange[:, 0], -np.inf)
        self.hi = np.where(limited, m.actuator_ctrlrange[:, 1], np.inf)
        self.any_limited = bool(limited.any())
        self.physics_s = 0.0

    def step(self, data: mujoco.MjData, cmd: Command) -> None:
        """Advance ``data`` by one tick under ``cmd``, ramping its commands at their rates."""
        clock = _time.perf_counter
        if cmd.tendon_rate is None and not cmd.slide_rate:
            t0 = clock()
            mujoco.mj_step(self.model, data, nstep=self.nstep)
            self.physics_s += clock() - t0
            return
        rows = self.rows
        rows[:] = data.ctrl
        if cmd.tendon_rate is not None:
            rows[:, self.acts] += self.ramp * cmd.tendon_rate
        if cmd.slide is not None and cmd.slide_rate:
            rows[:, self.slide] += self.ramp[:, 0] * cmd.slide_rate
        if self.any_limited:
            np.maximum(rows, self.lo, out=rows)
            np.minimum(rows, self.hi, out=rows)
        model, ctrl, mj_step = self.model, data.ctrl, mujoco.mj_step
        t0 = clock()
        for row in rows:
            ctrl[:] = row
            mj_step(model, data)
        self.physics_s += clock() - t0

    def close(self) -> None:
        """Nothing to release (kept so that callers may close every stepper alike)."""


class RangeCheck:
    """Counts the control ticks whose command lies outside an actuator's control range, which
    MuJoCo then clamps it to, and keeps the first such command for the report: a controller's
    command is never clamped in silence. (The shipped controllers clip their own commands, so
    they are never counted.)"""

    def __init__(self, scene: Scene) -> None:
        m = scene.model
        acts = np.asarray(scene.tendon_actuators)
        limited = m.actuator_ctrllimited.astype(bool)
        rng = m.actuator_ctrlrange
        self.lo = np.where(limited[acts], rng[acts, 0], -np.inf)
        self.hi = np.where(limited[acts], rng[acts, 1], np.inf)
        self.slide: tuple[float, float] | None = None
        if not scene.slide_locked and limited[scene.slide_actuator]:
            self.slide = (float(rng[scene.slide_actuator, 0]), float(rng[scene.slide_actuator, 1]))
        self.names = list(scene.tendon_names)
        length_servos = bool(np.all(m.actuator_biasprm[acts, 1] < 0.0))  # as Scene.info() tells
        self.unit = "m" if length_servos else "N"
        self.count = 0
        self.first: str | None = None

    def __call__(self, t: float, cmd: Command) -> None:
        """Check one tick's command (``t``: plan time, s)."""
        tendons = cmd.tendons
        inside = bool((tendons >= self.lo).all() and (tendons <= self.hi).all())
        slide_ok = True
        if self.slide is not None and cmd.slide is not None:
            slide_ok = self.slide[0] <= cmd.slide <= self.slide[1]
        if inside and slide_ok:
            return
        self.count += 1
        if self.first is not None:
            return
        if not inside:
            k = int(np.argmax(np.maximum(self.lo - tendons, tendons - self.hi)))
            what, value, unit = self.names[k], float(tendons[k]), self.unit
            lo, hi = float(self.lo[k]), float(self.hi[k])
        else:
            what, value, unit = "the slide", float(cmd.slide or 0.0), "m"
            lo, hi = self.slide or (-math.inf, math.inf)
        self.first = f"t = {t:.4g} s: {what} {value:.6g} {unit}, range [{lo:.6g}, {hi:.6g}] {unit}"


def _collect_contacts(
    scene: Scene,
    data: mujoco.MjData,
    out: dict[str, list[Any]],
    time_offset: float,
    force6: np.ndarray,
) -> int:
    """Append the arm-environment contacts of the current state; returns the floor contacts.

    Stores geom ids per tick (names are looked up once at the end). With elliptic friction cones
    the normal force is the first constraint force of each contact (as ``mj_contactForce`` gives
    it), read for all contacts at once.
    """
    m = scene.model
    arm_geom = scene.arm_geom
    con = data.contact
    n = data.ncon
    g = con.geom[:n]
    a_first = arm_geom[g[:, 0]]
    other = np.where(a_first, g[:, 1], g[:, 0])
    armg = np.where(a_first, g[:, 0], g[:, 1])
    touching = arm_geom[g[:, 0]] ^ arm_geom[g[:, 1]]
    sel = np.nonzero(touching & scene.env_geom[other])[0]
    if sel.size:
        if m.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC:
            adr = con.efc_address[:n][sel]
            force = np.where(adr >= 0, data.efc_force[np.maximum(adr, 0)], 0.0)
        else:
            force = np.empty(sel.size)
            for k, c in enumerate(sel):
                mujoco.mj_contactForce(m, data, int(c), force6)
                force[k] = force6[0]
        out["time"].append(np.full(sel.size, float(data.time) + time_offset))
        out["g1"].append(armg[sel])
        out["g2"].append(other[sel])
        out["pen"].append(np.maximum(0.0, -con.dist[:n][sel]))
        out["force"].append(np.abs(force))
        out["pos"].append(scene.to_hole(con.pos[:n][sel]))
    return int(np.sum(touching & scene.floor_geom[other]))


def no_contacts() -> dict[str, Any]:
    """The trajectory's contact arrays of a run that recorded no contact."""
    return {
        "time": np.zeros(0),
        "g1": [],
        "g2": [],
        "b1": [],
        "b2": [],
        "pen": np.zeros(0),
        "force": np.zeros(0),
        "pos": np.zeros((0, 3)),
    }


def _contact_arrays(scene: Scene, out: dict[str, list[Any]]) -> dict[str, Any]:
    """The collected contacts as the trajectory's contact arrays (names for the geom ids)."""
    if not out["time"]:
        return no_contacts()
    g1 = np.concatenate(out["g1"])
    g2 = np.concatenate(out["g2"])
    body = scene.model.geom_bodyid
    names, bodies = scene.geom_names, scene.body_names
    return {
        "time": np.concatenate(out["time"]),
        "g1": [names[i] for i in g1],
        "g2": [names[i] for i in g2],
        "b1": [bodies[body[i]] for i in g1],
        "b2": [bodies[body[i]] for i in g2],
        "pen": np.concatenate(out["pen"]),
        "force": np.concatenate(out["force"]),
        "pos": np.concatenate(out["pos"]).reshape(-1, 3),
    }


def _empty_contacts() -> dict[str, list[Any]]:
    return {k: [] for k in ("time", "g1", "g2", "b1", "b2", "pen", "force", "pos")}


_WARNING_INDEX = np.array([int(w) for w in INSTABILITY_WARNINGS])


def warning_counts(data: mujoco.MjData) -> np.ndarray:
    """How often each of :data:`INSTABILITY_WARNINGS` has been raised on ``data`` so far."""
    return data.warning.number[_WARNING_INDEX].copy()


def instability(data: mujoco.MjData, baseline: np.ndarray) -> str | None:
    """Why the state has become unstable since ``baseline`` (:func:`warning_counts` then): the
    first of :data:`INSTABILITY_WARNINGS` raised again, or a NaN in the accelerations; None if
    neither. The one test the runner, the batch's worlds, the viewer and the environments share."""
    counts = data.warning.number[_WARNING_INDEX]
    if (counts == baseline).all() and np.isfinite(data.qacc).all():
        return None
    new = [w for w, x, y in zip(INSTABILITY_WARNINGS, counts, baseline, strict=True) if x > y]
    return new[0].name if new else "NaN in the state"


def _show(bar: Progress, t: float) -> None:
    """The progress line's simulated time and real-time factor."""
    if not bar.enabled:
        return
    wall = bar.elapsed
    rtf = t / wall if wall > 0 else float("inf")
    bar.update(t, f"{rtf:5.1f}x real time")


def check_run(scene: Scene, plan: Plan, preroll: float, record_rate: float) -> None:
    """The run's inputs against each other: the plan's design and slide are the scene's."""
    if plan.design != scene.design:
        raise InputError("run: the plan's arm design differs from the scene's")
    if plan.slide_locked != scene.slide_locked:
        want = "locked" if plan.slide_locked else "free"
        raise InputError(
            f"run: the plan needs the insertion slide {want}, the scene has it "
            f"{'locked' if scene.slide_locked else 'free'}"
        )
    if not (math.isfinite(preroll) and preroll >= 0):
        raise InputError(f"preroll: expected a number of seconds >= 0, got {preroll!r}")
    if not (math.isfinite(record_rate) and record_rate > 0):
        raise InputError(f"record_rate: expected a positive number of Hz, got {record_rate!r}")


@dataclass(frozen=True)
class Timing:
    """Ticks of a run: physics steps per tick, tick length (s), record every, tick counts."""

    steps_per_tick: int
    tick: float
    record_every: int
    n_ticks: int
    n_pre: int

    @classmethod
    def of(
        cls,
        dt: float,
        rate: float,
        record_rate: float,
        total: float,
        preroll: float,
        duration: float | None,
    ) -> Timing:
        """The ticks for a timestep, control and record rates, run length and pre-roll."""
        steps_per_tick = max(1, round(1.0 / (rate * dt)))
        tick = steps_per_tick * dt
        record_every = max(1, round(1.0 / (record_rate * tick)))
        if not (math.isfinite(total) and total > 0):
            raise InputError(f"duration: expected a positive number of seconds, got {duration!r}")
        n_ticks = math.ceil(total / tick - 1e-9)
        n_pre = math.ceil(preroll / tick - 1e-9) if preroll > 0.0 else 0
        return cls(steps_per_tick, tick, record_every, n_ticks, n_pre)

    def records(self, k: int) -> bool:
        """Whether tick ``k`` (0 .. n_ticks) is recorded."""
        return k % self.record_every == 0 or k == self.n_ticks


def run(
    scene: Scene,
    plan: Plan,
    controller: Controller,
    *,
    duration: float | None = None,
    record_rate: float = 50.0,
    progress: bool = True,
    scenario: Scenario | None = None,
    preroll: float = 1.0,
) -> Trajectory:
    """Drive the scene along the plan with a controller and record what the physics did.

    Args:
        scene: the compiled scene (:func:`softsim.pipeline.build_scene` or
            :meth:`Scene.from_model`).
        plan: the plan; its arm design must be the scene's.
        controller: a :class:`softsim.control.Controller`: ``softsim.control.make(name, gains,
            rate)`` for a shipped one, ``softsim.pipeline.controller_for(scenario)`` for the
            scenario's (with its sensing), or your own.
        duration: simulated time (s); default the plan's end (its last checkpoint).
        record_rate: samples per second recorded (rounded to whole control ticks).
        progress: print a progress line on stderr.
        scenario: the :class:`softsim.scenario.Scenario`, stored in the trajectory's metadata.
        preroll: seconds simulated before t = 0 with the plan held at its start and the
            controller running, so the run starts from rest under gravity rather than from the
            undeformed model (not recorded; contacts in it are, at negative times).
    Returns:
        The :class:`Trajectory`; ``meta["status"]`` is ``"completed"`` or why the run stopped.
    """
    if isinstance(controller, str):
        raise InputError(
            f"controller: expected a Controller object, got the name {controller!r}; make one "
            f"with softsim.control.make({controller!r}, gains, rate) or "
            "softsim.pipeline.controller_for(scenario)"
        )
    check_run(scene, plan, preroll, record_rate)
    m = scene.model
    data = mujoco.MjData(m)
    dt = float(m.opt.timestep)
    total = plan.end_time if duration is None else float(duration)
    timing = Timing.of(dt, controller.rate, record_rate, total, preroll, duration)
    tick, n_ticks, n_pre = timing.tick, timing.n_ticks, timing.n_pre
    controller.prepare(scene.info(), plan)
    first = controller.command(0.0, None)
    acts = as_slice(scene.tendon_actuators)
    data.ctrl[acts] = first.tendons
    if first.slide is not None:
        data.ctrl[scene.slide_actuator] = first.slide
    mujoco.mj_forward(m, data)

    recorder = Recorder(scene, n_ticks // timing.record_every + 2)
    contacts = _empty_contacts()
    floor_contacts = 0
    force6 = np.zeros(6)
    status, stop_time, stop_reason = "completed", None, None
    warnings0 = warning_counts(data)
    stepper = Stepper(scene, timing.steps_per_tick)
    label = f"softsim run {scene.name} ({controller.name})"
    bar = Progress(label, total, unit="s", enabled=None if progress else False)
    needs = controller.needs_measurement
    command, step = controller.command, stepper.step
    measure_now = Measurer(scene)
    in_range = RangeCheck(scene)

    def advance(t_plan: float, meas: Measurement | None, time_offset: float) -> str | None:
        """One control tick: command, range check, physics steps, stability check, contacts."""
        nonlocal floor_contacts
        cmd = command(t_plan, meas)
        in_range(t_plan, cmd)
        data.ctrl[acts] = cmd.tendons
        if cmd.slide is not None:
            data.ctrl[scene.slide_actuator] = cmd.slide
        step(data, cmd)
        cause = instability(data, warnings0)
        if cause is not None:
            return cause
        if data.ncon:
            floor_contacts += _collect_contacts(scene, data, contacts, time_offset, force6)
        return None

    wall0 = _time.perf_counter()
    cpu0 = _time.process_time()
    cause = None
    for _ in range(n_pre):
        cause = advance(0.0, measure_now(data) if needs else None, -n_pre * tick)
        if cause is not None:
            break
    if cause is None:
        data.time = 0.0
    else:
        stop_time = float(data.time) - n_pre * tick
        stop_reason = cause
        status = f"unstable during the pre-roll: {cause} at t = {stop_time:.4f} s"
    for k in range(n_ticks + 1) if cause is None else ():
        rec = timing.records(k)
        meas = measure_now(data) if needs or rec else None
        if rec:
            recorder.take(data, meas)
        if k == n_ticks:
            break
        cause = advance(float(data.time), meas, 0.0)
        if cause is not None:
            stop_time = float(data.time)
            stop_reason = cause
            status = f"unstable: {cause} at t = {stop_time:.4f} s"
            break
        _show(bar, float(data.time))
    if status != "completed":
        if not recorder.n or recorder.buf["time"][recorder.n - 1] < float(data.time):
            recorder.take(data, measure_now(data), clean=True)
    elif plan.status != "completed":
        status = f"plan incomplete: {plan.status}"
    samples = recorder.result(scene)
    wall = _time.perf_counter() - wall0
    cpu = _time.process_time() - cpu0
    stepper.close()
    _show(bar, float(data.time))
    bar.close()
    traj = assemble(
        scene,
        plan,
        samples,
        _contact_arrays(scene, contacts),
        controller_name=controller.name,
        scenario=scenario,
        timestep=dt,
        tick=tick,
        record_every=timing.record_every,
        status=status,
        stop_time=stop_time,
        stop_reason=stop_reason,
        sim_time=float(data.time),
        preroll=n_pre * tick,
        floor_contacts=floor_contacts,
    )
    traj.meta.update({"wall_time_s": wall, "cpu_time_s": cpu, "physics_time_s": stepper.physics_s})
    # what was asked, beside what whole physics steps (control) and ticks (record) made of it
    traj.meta.update(
        control_rate_requested=float(controller.rate), record_rate_requested=float(record_rate)
    )
    traj.meta.update(
        commands_out_of_range=in_range.count, command_out_of_range_first=in_range.first
    )
    return traj
