"""Run a :class:`softsim.plan.Plan` on the MuJoCo scene with a controller -> :class:`Trajectory`.

:func:`run` steps the physics in MuJoCo's C code between control ticks (``mujoco.rollout`` with
one control row per physics step, so the commands ramp at their planned rates within a tick, or
``mj_step`` with ``nstep`` when they hold), asks the controller for commands at each tick, records
at a chosen rate, and stops when the simulation becomes unstable (a MuJoCo warning such as a bad
``qacc``, or a NaN), saying when and why. A pre-roll with the plan held at its start lets the arm
come to rest under gravity before t = 0. Same scene, plan and controller give the same numbers
(single thread, fixed step).

:func:`build_scene` makes the :class:`Scene` of a :class:`softsim.scenario.Scenario`: the MJCF
scene of ``softsim.mjcf.scene_spec`` with the scenario's gravity, the slide removed for free-space
plans (the arm base then sits at insertion depth 0), compiled, with the names resolved once.
"""

from __future__ import annotations

import math
import sys
import time as _time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import mujoco
import numpy as np
from mujoco import rollout

from softsim import metrics
from softsim.control import (
    Controller,
    Gains,
    MassModel,
    Measurement,
    SceneInfo,
    make,
    segment_bending,
)
from softsim.design import ArmDesign
from softsim.errors import InputError, SoftsimError
from softsim.plan import Plan, backbone_points
from softsim.trajectory import Trajectory

INSTABILITY_WARNINGS = (
    mujoco.mjtWarning.mjWARN_BADQACC,
    mujoco.mjtWarning.mjWARN_BADQPOS,
    mujoco.mjtWarning.mjWARN_BADQVEL,
    mujoco.mjtWarning.mjWARN_BADCTRL,
    mujoco.mjtWarning.mjWARN_CONTACTFULL,
    mujoco.mjtWarning.mjWARN_CNSTRFULL,
)
RIM_RADIUS_MARGIN = 0.02
"""Environment geoms centred within r_hole + this (m) of the axis and near the entry plane are the
hole rim (the ring of boxes that forms the hole)."""
RIM_PLANE_MARGIN = 0.03
"""... and within this distance (m) of the entry plane."""


class SceneError(SoftsimError):
    """The compiled model does not have what a run needs (names, frames); the message says what."""


def _pose(model: mujoco.MjModel, data: mujoco.MjData, site: int) -> np.ndarray:
    t = np.eye(4)
    t[:3, :3] = data.site_xmat[site].reshape(3, 3)
    t[:3, 3] = data.site_xpos[site]
    return t


def _descendants(model: mujoco.MjModel, root: int) -> np.ndarray:
    inside = np.zeros(model.nbody, dtype=bool)
    inside[root] = True
    for b in range(root + 1, model.nbody):
        inside[b] = inside[model.body_parentid[b]]
    return inside


def _name(model: mujoco.MjModel, obj: mujoco.mjtObj, i: int) -> str:
    return mujoco.mj_id2name(model, obj, i) or f"#{i}"


@dataclass
class Scene:
    """A compiled model with the arm's names resolved and the hole frame known.

    Build it with :func:`build_scene` (from a scenario) or :meth:`from_model`.
    """

    model: mujoco.MjModel
    design: ArmDesign
    environment: Any | None = None
    name: str = "scene"
    world_from_hole: np.ndarray = field(default_factory=lambda: np.eye(4))
    slide_locked: bool = False
    hole_radius: float | None = None

    @classmethod
    def from_model(
        cls,
        model: mujoco.MjModel,
        design: ArmDesign,
        environment: Any | None = None,
        name: str = "scene",
    ) -> Scene:
        """Resolve names and frames of a compiled softsim model (arm, optional NESF)."""
        scene = cls(model=model, design=design, environment=environment, name=name)
        scene._resolve()
        return scene

    def _id(self, obj: mujoco.mjtObj, name: str) -> int:
        i = mujoco.mj_name2id(self.model, obj, name)
        if i < 0:
            kind = str(obj).split("_")[-1].lower()
            raise SceneError(f"model: has no {kind} named {name!r} (is it a softsim arm model?)")
        return i

    def _resolve(self) -> None:
        m, d = self.model, self.design
        obj = mujoco.mjtObj
        n, big_n, k = d.n_segments, d.vertebrae_per_segment, d.tendons_per_segment
        self.base_body = self._id(obj.mjOBJ_BODY, "base")
        self.disc_bodies = np.array(
            [
                self._id(obj.mjOBJ_BODY, f"disc_s{i}_{v}")
                for i in range(1, n + 1)
                for v in range(1, big_n + 1)
            ]
        )
        self.backbone_bodies = np.concatenate([[self.base_body], self.disc_bodies])
        self.segment_end_bodies = self.backbone_bodies[np.arange(0, n * big_n + 1, big_n)]
        self.tip_site = self._id(obj.mjOBJ_SITE, "tip")
        self.base_site = self._id(obj.mjOBJ_SITE, "base")
        names = [f"tendon_s{i}_{j}" for i in range(1, n + 1) for j in range(k)]
        self.tendon_names = names
        self.tendons = np.array([self._id(obj.mjOBJ_TENDON, t) for t in names])
        self.tendon_actuators = np.array([self._id(obj.mjOBJ_ACTUATOR, t) for t in names])
        self.slide_joint = mujoco.mj_name2id(m, obj.mjOBJ_JOINT, "insertion")
        self.slide_actuator = mujoco.mj_name2id(m, obj.mjOBJ_ACTUATOR, "insertion")
        self.slide_locked = self.slide_joint < 0
        if not self.slide_locked and self.slide_actuator < 0:
            raise SceneError("model: has an insertion slide but no actuator named 'insertion'")
        self.slide_qpos = int(m.jnt_qposadr[self.slide_joint]) if not self.slide_locked else -1

        data = mujoco.MjData(m)
        mujoco.mj_forward(m, data)
        if not self.slide_locked and abs(data.qpos[self.slide_qpos]) > 1e-12:
            raise SceneError("model: qpos0 of the insertion slide is not 0 (expected d = 0)")
        base = _pose(m, data, self.base_site)
        shift = np.eye(4)
        shift[2, 3] = d.total_length
        self.world_from_hole = base @ shift
        self.hole_from_world = np.linalg.inv(self.world_from_hole)
        tip0 = self.to_hole(data.site_xpos[self.tip_site])
        if np.linalg.norm(tip0) > 1e-6:
            raise SceneError(
                f"model: the straight arm's tip is {np.linalg.norm(tip0) * 1e3:.3f} mm from "
                "L_tot along the base z axis; the model does not match the design"
            )
        hole_site = mujoco.mj_name2id(m, obj.mjOBJ_SITE, "hole")
        if hole_site >= 0:
            hole = self.hole_from_world @ _pose(m, data, hole_site)
            if np.linalg.norm(hole[:3, 3]) > 1e-4 or hole[2, 2] < 1.0 - 1e-9:
                raise SceneError(
                    f"model: site 'hole' is at {np.round(hole[:3, 3] * 1e3, 3).tolist()} mm and "
                    f"its z axis at {np.degrees(np.arccos(np.clip(hole[2, 2], -1, 1))):.3f} deg "
                    "from where the straight arm's tip is at insertion depth 0 (SPEC 6.1)"
                )
            if hole[0, 0] < 1.0 - 1e-9:
                raise SceneError(
                    "model: site 'hole' is rolled about the insertion axis relative to the arm "
                    "base; paths (in the hole frame) and configurations (in the base frame) would "
                    "disagree"
                )
        # backbone arc lengths (nominal, straight pose)
        z_axis = self.world_from_hole[:3, 2]
        origin = data.site_xpos[self.base_site]
        self.backbone_arclength = (data.xpos[self.backbone_bodies] - origin) @ z_axis
        self.rest_lengths = data.ten_length[self.tendons].copy()
        # masses beyond the base, at their arc lengths
        arm = _descendants(m, self.base_body)
        bodies = np.nonzero(arm)[0]
        bodies = bodies[bodies != self.base_body]
        s_com = (data.xipos[bodies] - origin) @ z_axis
        self.masses = MassModel(m.body_mass[bodies].copy(), s_com)
        mount = mujoco.mj_name2id(m, obj.mjOBJ_BODY, "arm_mount")
        carried = _descendants(m, self.base_body)
        self.carried_mass = float(m.body_mass[carried].sum())
        arm_all = _descendants(m, mount if mount >= 0 else self.base_body)
        geom_body = m.geom_bodyid
        self.arm_geom = arm_all[geom_body]
        floor = np.array(
            [
                m.geom_type[g] == mujoco.mjtGeom.mjGEOM_PLANE
                or "floor" in _name(m, obj.mjOBJ_GEOM, g)
                for g in range(m.ngeom)
            ],
            dtype=bool,
        )
        collides = (m.geom_contype != 0) | (m.geom_conaffinity != 0)
        self.env_geom = ~self.arm_geom & ~floor & collides
        self.floor_geom = floor
        env = self.environment
        self.hole_radius = None
        if env is not None:
            for attr in ("hole_radius",):
                if hasattr(env, attr):
                    self.hole_radius = float(getattr(env, attr))
            if self.hole_radius is None and hasattr(env, "hole_diameter"):
                self.hole_radius = 0.5 * float(env.hole_diameter)
        rim = np.array(["hole_ring" in _name(m, obj.mjOBJ_GEOM, g) for g in range(m.ngeom)])
        rim &= self.env_geom
        if self.hole_radius is not None and not rim.any():
            gp = self.to_hole(data.geom_xpos)
            rho = np.hypot(gp[:, 0], gp[:, 1])
            rim = (
                self.env_geom
                & (np.abs(gp[:, 2]) < RIM_PLANE_MARGIN)
                & (rho < self.hole_radius + RIM_RADIUS_MARGIN)
            )
        self.rim_geom = rim
        self.geom_names = [_name(m, obj.mjOBJ_GEOM, g) for g in range(m.ngeom)]
        self.body_names = [_name(m, obj.mjOBJ_BODY, b) for b in range(m.nbody)]

    def to_hole(self, points: np.ndarray) -> np.ndarray:
        """World points -> hole frame."""
        h = self.hole_from_world
        return np.asarray(points, float) @ h[:3, :3].T + h[:3, 3]

    def info(self) -> SceneInfo:
        """What a controller needs to know about this scene."""
        m = self.model
        acts = self.tendon_actuators
        gain = m.actuator_gainprm[acts, 0]
        actuator = "length" if np.all(m.actuator_biasprm[acts, 1] < 0.0) else "tension"
        kp = float(np.mean(gain)) if actuator == "length" else 0.0
        kv = float(np.mean(-m.actuator_biasprm[acts, 2])) if actuator == "length" else 0.0
        g_base = self.hole_from_world[:3, :3] @ m.opt.gravity
        slide_kp = slide_kv = load = 0.0
        slide_range = (-math.inf, math.inf)
        if not self.slide_locked:
            a = self.slide_actuator
            slide_kp = float(m.actuator_gainprm[a, 0])
            slide_kv = float(-m.actuator_biasprm[a, 2])
            load = -self.carried_mass * float(g_base[2])
            if m.actuator_ctrllimited[a]:
                slide_range = (float(m.actuator_ctrlrange[a, 0]), float(m.actuator_ctrlrange[a, 1]))
        return SceneInfo(
            design=self.design,
            actuator=actuator,
            tendon_kp=kp,
            tendon_kv=kv,
            rest_lengths=self.rest_lengths,
            ctrl_range=m.actuator_ctrlrange[acts].copy(),
            gravity_base=g_base,
            masses=self.masses,
            slide_kp=slide_kp,
            slide_kv=slide_kv,
            slide_locked=self.slide_locked,
            slide_load=load,
            slide_range=slide_range,
            hole=self.hole_radius is not None,
        )


UPRIGHT_BASE_HEIGHT = 0.3
"""Height of the arm base above the floor for the ``upright`` placement (m)."""


def upright_frame(design: ArmDesign) -> np.ndarray:
    """Hole-frame pose for an arm standing up (insertion along world +z, gravity along -z)."""
    t = np.eye(4)
    t[2, 3] = UPRIGHT_BASE_HEIGHT + design.total_length
    return t


def build_scene(scenario: Any) -> Scene:
    """The compiled :class:`Scene` of a validated :class:`softsim.scenario.Scenario`.

    ``placement`` ``"vertical"`` and ``"horizontal"`` are ``softsim.mjcf.scene_spec``'s (insertion
    downwards, gravity along the insertion axis; insertion horizontal, gravity across it);
    ``"upright"`` stands the arm up (gravity against the insertion axis). Gravity is scaled to the
    scenario's magnitude. A scenario without an environment gets the scene without the NESF, and a
    free-space plan gets the arm without its slide (base fixed at insertion depth 0).
    """
    from softsim.mjcf import EnvironmentDesign, scene_spec

    ph = scenario.physics
    env = scenario.environment
    kwargs: dict[str, Any] = {}
    if ph["placement"] == "upright":
        kwargs["insertion_frame"] = upright_frame(scenario.arm)
    else:
        kwargs["placement"] = ph["placement"]
    spec = scene_spec(
        scenario.arm,
        env if env is not None else EnvironmentDesign(pipe=None),
        timestep=ph["timestep"],
        integrator=ph["integrator"],
        actuator=ph["actuator"],
        **kwargs,
    )
    g = np.asarray(spec.option.gravity, float)
    norm = float(np.linalg.norm(g))
    direction = g / norm if norm > 0.0 else np.array([0.0, 0.0, -1.0])
    spec.option.gravity = (direction * ph["gravity"]).tolist()
    if env is None:
        nesf = spec.body("nesf")
        if nesf is not None:
            spec.delete(nesf)
    if scenario.free_space:
        act = spec.actuator("insertion")
        if act is not None:
            spec.delete(act)
        joint = spec.joint("insertion")
        if joint is not None:
            spec.delete(joint)
    if env is None or scenario.free_space:
        for key in list(spec.keys):
            spec.delete(key)
    try:
        model = spec.compile()
    except ValueError as exc:
        raise SceneError(f"{scenario.source}: the scene does not compile: {exc}") from None
    model.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_AUTORESET)
    return Scene.from_model(model, scenario.arm, env, name=scenario.name)


class _Progress:
    """A one-line progress printer on stderr (no dependency), updated at most twice a second."""

    def __init__(self, label: str, total: float, enabled: bool) -> None:
        # only on a terminal: redrawn lines would fill a log file
        enabled = enabled and sys.stderr.isatty()
        self.label, self.total, self.enabled = label, total, enabled
        self.start = _time.perf_counter()
        self.last = -1.0

    def update(self, t: float, force: bool = False) -> None:
        """Redraw the line (at most twice a second unless forced)."""
        if not self.enabled:
            return
        now = _time.perf_counter()
        if not force and now - self.last < 0.5:
            return
        self.last = now
        frac = min(1.0, t / self.total) if self.total > 0 else 1.0
        bar = "#" * int(24 * frac)
        wall = now - self.start
        rtf = t / wall if wall > 0 else float("inf")
        sys.stderr.write(
            f"\r{self.label} [{bar:<24}] {100 * frac:5.1f}%  t = {t:6.2f}/{self.total:.2f} s  "
            f"{rtf:5.1f}x real time"
        )
        sys.stderr.flush()

    def close(self, t: float) -> None:
        if self.enabled:
            self.update(t, force=True)
            sys.stderr.write("\n")
            sys.stderr.flush()


def measure(scene: Scene, data: mujoco.MjData) -> Measurement:
    """Tip (hole frame), per-segment bending vectors and insertion depth of the simulated arm."""
    rot = data.xmat[scene.segment_end_bodies].reshape(-1, 3, 3)
    bending = segment_bending(rot)
    tip = scene.to_hole(data.site_xpos[scene.tip_site])
    ins = 0.0 if scene.slide_locked else float(data.qpos[scene.slide_qpos])
    entry = None
    if scene.hole_radius is not None:
        body = scene.to_hole(data.xpos[scene.backbone_bodies])
        z = body[:, 2]
        cross = np.nonzero((z[:-1] < 0.0) & (z[1:] >= 0.0))[0]
        if cross.size:
            j = int(cross[0])
            f = -z[j] / (z[j + 1] - z[j])
            entry = body[j, :2] + f * (body[j + 1, :2] - body[j, :2])
    return Measurement(tip=tip, bending=bending, insertion=ins, entry=entry)


class _Stepper:
    """Steps the physics for one control tick in C, ramping the commands over its steps.

    The commands rise at the controller's planned rates within the tick (``mujoco.rollout`` with
    one control row per step), so a stiff length servo follows a moving plan without the force
    steps a held (zero-order-hold) command would give.
    """

    def __init__(self, scene: Scene, nstep: int) -> None:
        m = scene.model
        self.model, self.nstep = m, nstep
        self.spec = int(mujoco.mjtState.mjSTATE_FULLPHYSICS)
        size = mujoco.mj_stateSize(m, self.spec)
        self.state0 = np.zeros((1, size))
        self.warm0 = np.zeros((1, m.nv))
        self.ctrl = np.zeros((1, nstep, m.nu))
        self.out_state = np.zeros((1, nstep, size))
        self.out_sensor = np.zeros((1, nstep, m.nsensordata))
        self.ramp = (np.arange(nstep) * float(m.opt.timestep))[:, None]
        self.acts = scene.tendon_actuators
        self.slide = scene.slide_actuator
        self.lo, self.hi = m.actuator_ctrlrange[:, 0], m.actuator_ctrlrange[:, 1]
        self.limited = m.actuator_ctrllimited.astype(bool)

    def step(self, data: mujoco.MjData, cmd: Any) -> None:
        if cmd.tendon_rate is None and not cmd.slide_rate:
            mujoco.mj_step(self.model, data, nstep=self.nstep)
            return
        rows = self.ctrl[0]
        rows[:] = data.ctrl
        if cmd.tendon_rate is not None:
            rows[:, self.acts] += self.ramp * cmd.tendon_rate
        if cmd.slide is not None and cmd.slide_rate:
            rows[:, self.slide] += self.ramp[:, 0] * cmd.slide_rate
        np.copyto(rows, np.clip(rows, self.lo, self.hi), where=self.limited)
        mujoco.mj_getState(self.model, data, self.state0[0], self.spec)
        self.warm0[0] = data.qacc_warmstart
        rollout.rollout(
            [self.model],
            [data],
            self.state0,
            self.ctrl,
            nstep=self.nstep,
            skip_checks=True,
            initial_warmstart=self.warm0,
            state=self.out_state,
            sensordata=self.out_sensor,
        )
        data.ctrl[:] = rows[-1]


def _record(
    rec: dict[str, list[Any]],
    scene: Scene,
    data: mujoco.MjData,
    meas: Measurement,
    clean: bool = False,
) -> None:
    """Append one sample (NaNs zeroed with ``clean``, for the last sample of a failed run)."""
    fix = np.nan_to_num if clean else (lambda v: v)
    acts = scene.tendon_actuators
    rec["time"].append(float(data.time))
    rec["tip"].append(fix(meas.tip))
    rec["qpos"].append(fix(data.qpos.copy()))
    rec["qvel"].append(fix(data.qvel.copy()))
    rec["backbone"].append(fix(scene.to_hole(data.xpos[scene.backbone_bodies])))
    rec["bending"].append(fix(meas.bending))
    rec["tlen"].append(fix(data.ten_length[scene.tendons].copy()))
    rec["tten"].append(fix(-data.actuator_force[acts]))
    rec["tcmd"].append(data.ctrl[acts].copy())
    rec["ins"].append(float(fix(meas.insertion)))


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


def _contact_arrays(scene: Scene, out: dict[str, list[Any]]) -> dict[str, Any]:
    """The collected contacts as the trajectory's contact arrays (names for the geom ids)."""
    if not out["time"]:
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


_WARNING_INDEX = np.array([int(w) for w in INSTABILITY_WARNINGS])


def _warning_counts(data: mujoco.MjData) -> list[int]:
    return data.warning.number[_WARNING_INDEX].tolist()


def run(
    scene: Scene,
    plan: Plan,
    controller: Controller | str = "closed_loop",
    *,
    duration: float | None = None,
    record_rate: float = 50.0,
    control_rate: float = 100.0,
    gains: Gains | None = None,
    progress: bool = True,
    scenario: Any | None = None,
    preroll: float = 1.0,
) -> Trajectory:
    """Drive the scene along the plan with a controller and record what the physics did.

    Args:
        scene: the compiled scene (:func:`build_scene` or :meth:`Scene.from_model`).
        plan: the plan; its arm design must be the scene's.
        controller: a :class:`softsim.control.Controller` or its name.
        duration: simulated time (s); default the plan's end (its last checkpoint).
        record_rate: samples per second recorded (rounded to whole control ticks).
        control_rate: control ticks per second when ``controller`` is a name.
        gains: closed-loop gains when ``controller`` is a name.
        progress: print a progress line on stderr.
        scenario: the :class:`softsim.scenario.Scenario`, stored in the trajectory's metadata.
        preroll: seconds simulated before t = 0 with the plan held at its start and the
            controller running, so the run starts from rest under gravity rather than from the
            undeformed model (not recorded; contacts in it are, at negative times).
    Returns:
        The :class:`Trajectory`; ``meta["status"]`` is ``"completed"`` or why the run stopped.
    """
    if isinstance(controller, str):
        controller = make(controller, gains, control_rate)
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
    m = scene.model
    data = mujoco.MjData(m)
    dt = float(m.opt.timestep)
    steps_per_tick = max(1, round(1.0 / (controller.rate * dt)))
    tick = steps_per_tick * dt
    record_every = max(1, round(1.0 / (record_rate * tick)))
    total = plan.end_time if duration is None else float(duration)
    if not (math.isfinite(total) and total > 0):
        raise InputError(f"duration: expected a positive number of seconds, got {duration!r}")
    n_ticks = math.ceil(total / tick - 1e-9)
    controller.prepare(scene.info(), plan)
    first = controller.command(0.0, None)
    data.ctrl[scene.tendon_actuators] = first.tendons
    if first.slide is not None:
        data.ctrl[scene.slide_actuator] = first.slide
    mujoco.mj_forward(m, data)

    rec: dict[str, list[Any]] = {
        k: []
        for k in (
            "time",
            "tip",
            "qpos",
            "qvel",
            "backbone",
            "bending",
            "tlen",
            "tten",
            "tcmd",
            "ins",
        )
    }
    contacts: dict[str, list[Any]] = {
        k: [] for k in ("time", "g1", "g2", "b1", "b2", "pen", "force", "pos")
    }
    floor_contacts = 0
    force6 = np.zeros(6)
    acts = scene.tendon_actuators
    status, stop_time, stop_reason = "completed", None, None
    warnings0 = _warning_counts(data)
    stepper = _Stepper(scene, steps_per_tick)
    label = f"softsim run {scene.name} ({controller.name})"
    bar = _Progress(label, total, progress)

    def advance(t_plan: float, meas: Measurement | None, time_offset: float) -> str | None:
        """One control tick: command, physics steps, stability check, contacts."""
        nonlocal floor_contacts
        cmd = controller.command(t_plan, meas)
        data.ctrl[acts] = cmd.tendons
        if cmd.slide is not None:
            data.ctrl[scene.slide_actuator] = cmd.slide
        stepper.step(data, cmd)
        warn = _warning_counts(data)
        if warn != warnings0 or not np.isfinite(data.qacc).all():
            bad = [
                w for w, x, y in zip(INSTABILITY_WARNINGS, warn, warnings0, strict=True) if x > y
            ]
            return bad[0].name if bad else "NaN in the state"
        if data.ncon:
            floor_contacts += _collect_contacts(scene, data, contacts, time_offset, force6)
        return None

    wall0 = _time.perf_counter()
    cpu0 = _time.process_time()
    cause = None
    n_pre = math.ceil(preroll / tick - 1e-9) if preroll > 0.0 else 0
    for _ in range(n_pre):
        meas = measure(scene, data) if controller.needs_measurement else None
        cause = advance(0.0, meas, -n_pre * tick)
        if cause is not None:
            break
    if cause is None:
        data.time = 0.0
    else:
        stop_time = float(data.time) - n_pre * tick
        stop_reason = cause
        status = f"unstable during the pre-roll: {cause} at t = {stop_time:.4f} s"
    for k in range(n_ticks + 1) if cause is None else ():
        need = controller.needs_measurement or k % record_every == 0 or k == n_ticks
        meas = measure(scene, data) if need else None
        if k % record_every == 0 or k == n_ticks:
            _record(rec, scene, data, meas)
        if k == n_ticks:
            break
        cause = advance(float(data.time), meas, 0.0)
        if cause is not None:
            stop_time = float(data.time)
            stop_reason = cause
            status = f"unstable: {cause} at t = {stop_time:.4f} s"
            break
        bar.update(float(data.time))
    wall = _time.perf_counter() - wall0
    cpu = _time.process_time() - cpu0
    bar.close(float(data.time))
    if status != "completed":
        if not rec["time"] or rec["time"][-1] < float(data.time):
            _record(rec, scene, data, measure(scene, data), clean=True)
    elif plan.status != "completed":
        status = f"plan incomplete: {plan.status}"

    times = np.asarray(rec["time"])
    _, depth_ref, tip_ref, states = plan.sample_many(times)
    configs = plan.configs_at(times)
    planned = backbone_points(configs, depth_ref, scene.design, scene.backbone_arclength)
    from softsim.kinematics import config_from_bending

    env = scene.environment
    meta: dict[str, Any] = {
        "scenario_name": scenario.name if scenario is not None else scene.name,
        "scenario": scenario.to_dict() if scenario is not None else None,
        "controller": controller.name,
        "timestep": dt,
        "control_rate": 1.0 / tick,
        "record_rate": 1.0 / (tick * record_every),
        "status": status,
        "stop_time": stop_time,
        "stop_reason": stop_reason,
        "wall_time_s": wall,
        "cpu_time_s": cpu,
        "sim_time_s": float(data.time),
        "preroll_s": n_pre * tick,
        "plan_time_s": plan.plan_time_s,
        "plan_kind": plan.kind,
        "plan_status": plan.status,
        "plan_info": plan.info,
        "hole_radius": scene.hole_radius,
        "outer_radius": scene.design.outer_radius,
        "max_tension": scene.design.max_tension,
        "slide_locked": scene.slide_locked,
        "target_labels": [c.label for c in plan.checkpoints],
        "tendon_names": scene.tendon_names,
        "rim_geoms": [scene.geom_names[g] for g in np.nonzero(scene.rim_geom)[0]],
        "environment_geoms": [scene.geom_names[g] for g in np.nonzero(scene.env_geom)[0]],
        "floor_contacts": floor_contacts,
        "has_environment": env is not None,
    }
    con = _contact_arrays(scene, contacts)
    traj = Trajectory(
        time=times,
        tip_position=np.asarray(rec["tip"]),
        tip_reference=tip_ref,
        qpos=np.asarray(rec["qpos"]),
        qvel=np.asarray(rec["qvel"]),
        backbone=np.asarray(rec["backbone"]),
        backbone_planned=planned,
        backbone_arclength=scene.backbone_arclength,
        config_planned=configs,
        config_measured=config_from_bending(np.asarray(rec["bending"])),
        tendon_length=np.asarray(rec["tlen"]),
        tendon_tension=np.asarray(rec["tten"]),
        tendon_command=np.asarray(rec["tcmd"]),
        insertion=np.asarray(rec["ins"]),
        insertion_reference=depth_ref,
        state=states,
        targets=np.array([c.point for c in plan.checkpoints]).reshape(-1, 3),
        checkpoint_time=np.array([c.time for c in plan.checkpoints]),
        path_points=plan.path_points,
        contact_time=con["time"],
        contact_geom1=con["g1"],
        contact_geom2=con["g2"],
        contact_body1=con["b1"],
        contact_body2=con["b2"],
        contact_penetration=con["pen"],
        contact_normal_force=con["force"],
        contact_position=con["pos"],
        world_from_hole=scene.world_from_hole,
        meta=meta,
    )
    return traj


def run_scenario(
    scenario: Any,
    controller: str | None = None,
    duration: float | None = None,
    progress: bool = True,
    *,
    scene_hook: Callable[[Scene], None] | None = None,
    controller_hook: Callable[[Any], Any] | None = None,
) -> tuple[Trajectory, dict[str, Any]]:
    """Plan, build, run and score a scenario: ``(trajectory, report)``.

    ``scene_hook(scene)`` may change the compiled model in place before the run (a perturbed
    physics, say) and ``controller_hook(controller)`` may wrap the controller (sensor noise), so
    a study changes what it needs and keeps the rest of the pipeline as ``softsim run`` has it.
    """
    from softsim.plan import from_scenario

    plan = from_scenario(scenario)
    scene = build_scene(scenario)
    if scene_hook is not None:
        scene_hook(scene)
    c = scenario.control
    gains = Gains(
        tip_gain=c["tip_gain"],
        shape_gain=c["shape_gain"],
        entry_gain=c["entry_gain"],
        pretension=c["pretension"],
    )
    ctrl = make(controller or scenario.controller, gains, c["rate"])
    if controller_hook is not None:
        ctrl = controller_hook(ctrl)
    traj = run(
        scene,
        plan,
        ctrl,
        duration=duration if duration is not None else scenario.run["duration"],
        record_rate=scenario.run["record_rate"],
        progress=progress,
        scenario=scenario,
        preroll=scenario.run["preroll"],
    )
    report = metrics.report(traj)
    report["expectations"] = check_expectations(report, scenario.expect)
    report["passed"] = report["status"] == "completed" and all(
        e["ok"] for e in report["expectations"]
    )
    return traj, report


def check_expectations(report: dict[str, Any], expect: dict[str, float]) -> list[dict[str, Any]]:
    """The scenario's marks ([expect]) against a report: one entry per mark, ``ok`` or not.

    A mark whose metric is missing (None: e.g. no hole crossing) is not met.
    """
    from softsim.scenario import EXPECT_KEYS

    out = []
    for key, limit in expect.items():
        bound = EXPECT_KEYS[key]
        value = report.get(key)
        ok = value is not None and (value <= limit if bound == "max" else value >= limit)
        out.append({"key": key, "bound": bound, "limit": limit, "value": value, "ok": bool(ok)})
    return out
