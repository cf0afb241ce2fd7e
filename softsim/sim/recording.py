"""What a run recorded, as arrays, and the :class:`~softsim.trajectory.Trajectory` made of it.

:class:`Recorder` fills preallocated arrays one sample at a time from an ``MjData`` (the
one-by-one runner, :func:`softsim.sim.run`); the batch runner (:mod:`softsim.sim.batch`) fills a
:class:`Recording` from its back end's arrays. :func:`assemble` samples the plan at the recorded
times and builds the trajectory and its metadata the same way for both, so a run gives the same
trajectory through either path.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np

from softsim.control import Measurement
from softsim.kinematics import config_from_bending
from softsim.plan import Plan, backbone_points
from softsim.sim.scene import Scene
from softsim.trajectory import Trajectory

if TYPE_CHECKING:
    from softsim.scenario import Scenario

__all__ = ["Recorder", "Recording", "as_slice", "assemble"]


def as_slice(index: np.ndarray) -> slice | np.ndarray:
    """A run of consecutive indices as a slice (a view, cheaper than fancy indexing)."""
    idx = np.asarray(index)
    if idx.size and np.array_equal(idx, np.arange(idx[0], idx[0] + idx.size)):
        return slice(int(idx[0]), int(idx[0]) + idx.size)
    return idx


@dataclass
class Recording:
    """The samples of one run (arrays, SI, hole frame): what :func:`assemble` needs.

    ``backbone`` are the backbone bodies' positions, ``tten`` the tendons' pull (N, the negated
    actuator force), ``tcmd`` their controls.
    """

    time: np.ndarray
    tip: np.ndarray
    qpos: np.ndarray
    qvel: np.ndarray
    backbone: np.ndarray
    bending: np.ndarray
    tlen: np.ndarray
    tten: np.ndarray
    tcmd: np.ndarray
    ins: np.ndarray


class Recorder:
    """Preallocated record arrays for one run, filled one sample at a time.

    The backbone is stored in world coordinates and turned into the hole frame once, over all
    samples, by :meth:`result` (the same numbers as sample by sample, at a fraction of the cost).
    """

    def __init__(self, scene: Scene, capacity: int) -> None:
        m, d = scene.model, scene.design
        n = max(1, capacity)
        nt = scene.tendons.size
        self.buf: dict[str, np.ndarray] = {
            "time": np.zeros(n),
            "tip": np.zeros((n, 3)),
            "qpos": np.zeros((n, m.nq)),
            "qvel": np.zeros((n, m.nv)),
            "xpos": np.zeros((n, scene.backbone_bodies.size, 3)),
            "bending": np.zeros((n, d.n_segments, 2)),
            "tlen": np.zeros((n, nt)),
            "tten": np.zeros((n, nt)),
            "tcmd": np.zeros((n, nt)),
            "ins": np.zeros(n),
        }
        self.n = 0
        self.cleaned: int | None = None
        self.bodies = scene.backbone_bodies
        self.tendons = as_slice(scene.tendons)
        self.acts = as_slice(scene.tendon_actuators)

    def take(self, data: mujoco.MjData, meas: Measurement, clean: bool = False) -> None:
        """Append one sample (NaNs zeroed with ``clean``, for the last sample of a failed run)."""
        b, j = self.buf, self.n
        if j == b["time"].size:
            for name, a in b.items():
                b[name] = np.concatenate([a, np.zeros_like(a)])
        b["time"][j] = data.time
        b["tip"][j] = meas.tip
        b["qpos"][j] = data.qpos
        b["qvel"][j] = data.qvel
        np.take(data.xpos, self.bodies, axis=0, out=b["xpos"][j])
        b["bending"][j] = meas.bending
        b["tlen"][j] = meas.tendon_length
        b["tten"][j] = meas.tendon_tension
        b["tcmd"][j] = data.ctrl[self.acts]
        b["ins"][j] = meas.insertion
        if clean:
            for name in ("tip", "qpos", "qvel", "bending", "tlen", "tten", "ins"):
                b[name][j] = np.nan_to_num(b[name][j])
            self.cleaned = j
        self.n = j + 1

    def result(self, scene: Scene) -> Recording:
        """The samples taken, the backbone in the hole frame."""
        n, b = self.n, self.buf
        backbone = scene.to_hole(b["xpos"][:n])
        if self.cleaned is not None:
            backbone[self.cleaned] = np.nan_to_num(backbone[self.cleaned])
        return Recording(
            time=b["time"][:n],
            tip=b["tip"][:n],
            qpos=b["qpos"][:n],
            qvel=b["qvel"][:n],
            backbone=backbone,
            bending=b["bending"][:n],
            tlen=b["tlen"][:n],
            tten=b["tten"][:n],
            tcmd=b["tcmd"][:n],
            ins=b["ins"][:n],
        )


def assemble(
    scene: Scene,
    plan: Plan,
    rec: Recording,
    contacts: dict[str, Any],
    *,
    controller_name: str,
    scenario: Scenario | None,
    timestep: float,
    tick: float,
    record_every: int,
    status: str,
    stop_time: float | None,
    stop_reason: str | None,
    sim_time: float,
    preroll: float,
    floor_contacts: int | None,
) -> Trajectory:
    """The :class:`Trajectory` of a run from its samples, its contacts and how it ended.

    Samples the plan at the recorded times (references, planned backbone) and fills the
    metadata; ``wall_time_s``, ``cpu_time_s`` and ``physics_time_s`` are the caller's to add.
    """
    times = np.array(rec.time)
    _, depth_ref, tip_ref, states = plan.sample_many(times)
    configs = plan.configs_at(times)
    planned = backbone_points(configs, depth_ref, scene.design, scene.backbone_arclength)
    env = scene.environment
    meta: dict[str, Any] = {
        "scenario_name": scenario.name if scenario is not None else scene.name,
        "scenario": scenario.to_dict() if scenario is not None else None,
        "controller": controller_name,
        "timestep": timestep,
        "control_rate": 1.0 / tick,
        "record_rate": 1.0 / (tick * record_every),
        "status": status,
        "stop_time": stop_time,
        "stop_reason": stop_reason,
        "wall_time_s": None,
        "cpu_time_s": None,
        "physics_time_s": None,
        "sim_time_s": sim_time,
        "preroll_s": preroll,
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
    return Trajectory(
        time=times,
        tip_position=np.array(rec.tip),
        tip_reference=tip_ref,
        qpos=np.array(rec.qpos),
        qvel=np.array(rec.qvel),
        backbone=np.array(rec.backbone),
        backbone_planned=planned,
        backbone_arclength=scene.backbone_arclength,
        config_planned=configs,
        config_measured=config_from_bending(np.array(rec.bending)),
        tendon_length=np.array(rec.tlen),
        tendon_tension=np.array(rec.tten),
        tendon_command=np.array(rec.tcmd),
        insertion=np.array(rec.ins),
        insertion_reference=depth_ref,
        state=states,
        targets=np.array([c.point for c in plan.checkpoints]).reshape(-1, 3),
        checkpoint_time=np.array([c.time for c in plan.checkpoints]),
        path_points=plan.path_points,
        contact_time=contacts["time"],
        contact_geom1=contacts["g1"],
        contact_geom2=contacts["g2"],
        contact_body1=contacts["b1"],
        contact_body2=contacts["b2"],
        contact_penetration=contacts["pen"],
        contact_normal_force=contacts["force"],
        contact_position=contacts["pos"],
        world_from_hole=scene.world_from_hole,
        meta=meta,
    )
