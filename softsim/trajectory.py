"""What the physics did in one run, and its file format ``trajectory.npz`` (schema version 1).

A :class:`Trajectory` is written by :func:`softsim.sim.runner.run` and read by the metrics and the
renderer. Every array is SI (m, rad, N, s). Positions are in the **hole frame**: origin at the
centre of the entry hole, z along the insertion direction (SPEC 6.1: with insertion depth d the
arm base sits at z = d - L_tot, so at d = 0 a straight arm has its tip at the origin). A
free-space scenario has no hole; the frame is then the one the hole would have, i.e. the arm base
(slide locked at d = 0) is at (0, 0, -L_tot). ``world_from_hole`` maps hole-frame points to the
MuJoCo world frame.

Schema (S recorded samples, P backbone points, m tendons, n segments, C contact records):

================================ ============== =================================================
key                              shape / dtype  meaning
================================ ============== =================================================
``time``                         (S,) f8        simulation time of each sample (s)
``tip_position``                 (S, 3)         simulated tip site (hole frame, m)
``tip_reference``                (S, 3)         where the plan wanted the tip at that time
``qpos``                         (S, nq)        MuJoCo joint positions of the compiled model
``qvel``                         (S, nv)        MuJoCo joint velocities
``backbone``                     (S, P, 3)      simulated backbone: base site then every disc
                                                centre, proximal first (hole frame)
``backbone_planned``             (S, P, 3)      the plan's constant-curvature backbone at the
                                                same arc lengths and times
``backbone_arclength``           (P,)           nominal arc length of each backbone point (m)
``config_planned``               (S, n, 2)      planned (theta, phi) per segment (rad)
``config_measured``              (S, n, 2)      (theta, phi) fitted to the simulated discs
``tendon_length``                (S, m)         tendon lengths (m), order s1_0..s1_k, s2_0, ...
``tendon_tension``               (S, m)         tendon tensions (N, >= 0 pulls)
``tendon_command``               (S, m)         actuator controls (m for length servos, N for
                                                tension motors)
``insertion``                    (S,)           measured slide position = insertion depth d (m)
``insertion_reference``          (S,)           planned insertion depth d (m)
``state``                        (S,) <U1       head-traction state A-D ("" outside traction)
``targets``                      (M, 3)         targets / checkpoint points (hole frame)
``checkpoint_time``              (M,)           time at which each target must be met (s)
``path_points``                  (Q, 3)         dense polyline of the reference path (hole
                                                frame; for traction extended along the axis
                                                before the hole); (0, 3) when there is none
``contact_time``                 (C,)           time of each contact record (s)
``contact_geom1`` ``contact_geom2`` (C,) <U     arm geom / environment geom names
``contact_body1`` ``contact_body2`` (C,) <U     their bodies
``contact_penetration``          (C,)           penetration depth (m, >= 0)
``contact_normal_force``         (C,)           normal contact force (N)
``contact_position``             (C, 3)         contact point (hole frame)
``world_from_hole``              (4, 4)         hole frame -> MuJoCo world
``meta``                         () <U          JSON: see below
================================ ============== =================================================

``meta`` holds ``schema`` (1), ``scenario_name``, ``scenario`` (the full scenario as
:meth:`softsim.scenario.Scenario.to_dict`, from which ``softsim.pipeline.build_scene`` rebuilds
the MuJoCo model), ``controller``, ``timestep``, ``control_rate``, ``record_rate``, ``status``
(``"completed"`` or why the run stopped), ``stop_time`` and ``stop_reason``, ``wall_time_s``,
``plan_time_s``, ``sim_time_s``, ``hole_radius`` and ``outer_radius`` (m), ``slide_locked``,
``plan_kind``, ``target_labels`` and the body names that count as the environment
(``environment_bodies``) and as the hole rim (``rim_geoms``).
"""

from __future__ import annotations

import json
import os
import zipfile
import zlib
from collections.abc import Sequence
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

import numpy as np

from softsim.atomic import atomic_path
from softsim.errors import InputError

SCHEMA_VERSION = 1

_ARRAYS = (
    "time",
    "tip_position",
    "tip_reference",
    "qpos",
    "qvel",
    "backbone",
    "backbone_planned",
    "backbone_arclength",
    "config_planned",
    "config_measured",
    "tendon_length",
    "tendon_tension",
    "tendon_command",
    "insertion",
    "insertion_reference",
    "state",
    "targets",
    "checkpoint_time",
    "path_points",
    "contact_time",
    "contact_geom1",
    "contact_geom2",
    "contact_body1",
    "contact_body2",
    "contact_penetration",
    "contact_normal_force",
    "contact_position",
    "world_from_hole",
)


def _empty(*shape: int) -> np.ndarray:
    return np.zeros(shape)


def _names(values: Sequence[str] | np.ndarray) -> np.ndarray:
    return np.asarray(list(values), dtype=str) if len(values) else np.zeros(0, dtype="<U1")


@dataclass
class Trajectory:
    """Recorded samples of a run plus its contact records and metadata (see the module schema)."""

    time: np.ndarray
    tip_position: np.ndarray
    tip_reference: np.ndarray
    backbone: np.ndarray
    backbone_planned: np.ndarray
    backbone_arclength: np.ndarray
    qpos: np.ndarray = field(default_factory=lambda: _empty(0, 0))
    qvel: np.ndarray = field(default_factory=lambda: _empty(0, 0))
    config_planned: np.ndarray = field(default_factory=lambda: _empty(0, 0, 2))
    config_measured: np.ndarray = field(default_factory=lambda: _empty(0, 0, 2))
    tendon_length: np.ndarray = field(default_factory=lambda: _empty(0, 0))
    tendon_tension: np.ndarray = field(default_factory=lambda: _empty(0, 0))
    tendon_command: np.ndarray = field(default_factory=lambda: _empty(0, 0))
    insertion: np.ndarray = field(default_factory=lambda: _empty(0))
    insertion_reference: np.ndarray = field(default_factory=lambda: _empty(0))
    state: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype="<U1"))
    targets: np.ndarray = field(default_factory=lambda: _empty(0, 3))
    checkpoint_time: np.ndarray = field(default_factory=lambda: _empty(0))
    path_points: np.ndarray = field(default_factory=lambda: _empty(0, 3))
    contact_time: np.ndarray = field(default_factory=lambda: _empty(0))
    contact_geom1: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype="<U1"))
    contact_geom2: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype="<U1"))
    contact_body1: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype="<U1"))
    contact_body2: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype="<U1"))
    contact_penetration: np.ndarray = field(default_factory=lambda: _empty(0))
    contact_normal_force: np.ndarray = field(default_factory=lambda: _empty(0))
    contact_position: np.ndarray = field(default_factory=lambda: _empty(0, 3))
    world_from_hole: np.ndarray = field(default_factory=lambda: np.eye(4))
    meta: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for f in fields(self):
            if f.name == "meta":
                continue
            value = getattr(self, f.name)
            if f.name in ("state",) or f.name.startswith(("contact_geom", "contact_body")):
                setattr(self, f.name, _names(value))
            else:
                setattr(self, f.name, np.asarray(value, dtype=float))
        s = self.time.shape[0]
        for name in ("tip_position", "tip_reference", "backbone", "backbone_planned"):
            if getattr(self, name).shape[0] != s:
                raise InputError(
                    f"Trajectory.{name}: expected {s} samples (one per time), got shape "
                    f"{getattr(self, name).shape}"
                )
        if self.state.shape[0] == 0 and s:
            self.state = np.full(s, "", dtype="<U1")

    @property
    def n_samples(self) -> int:
        """Number of recorded samples."""
        return int(self.time.shape[0])

    @property
    def status(self) -> str:
        """``"completed"`` or why the run stopped."""
        return str(self.meta.get("status", "completed"))

    @property
    def tip_error(self) -> np.ndarray:
        """Distance from the tip to its reference at every sample (m)."""
        return np.linalg.norm(self.tip_position - self.tip_reference, axis=-1)

    def save(self, path: str | os.PathLike[str]) -> Path:
        """Write ``path`` (npz, compressed) through a temporary file and a rename."""
        target = Path(path)
        target.parent.mkdir(parents=True, exist_ok=True)
        arrays = {name: getattr(self, name) for name in _ARRAYS}
        meta = {"schema": SCHEMA_VERSION, **self.meta}
        arrays["meta"] = np.asarray(json.dumps(meta, sort_keys=True, default=_json_default))
        with atomic_path(target) as tmp, open(tmp, "wb") as fh:
            np.savez_compressed(fh, **arrays)
        return target

    @classmethod
    def load(cls, path: str | os.PathLike[str]) -> Trajectory:
        """Read a file written by :meth:`save`; an unreadable or foreign file is an InputError."""
        p = Path(path)
        try:
            with np.load(p, allow_pickle=False) as data:
                content = {k: data[k] for k in data.files}
        except FileNotFoundError:
            raise InputError(f"{p}: no such trajectory file") from None
        except (OSError, ValueError, EOFError, zipfile.BadZipFile, zlib.error) as exc:
            # a truncated or corrupt file: numpy's reader raises any of these
            raise InputError(f"{p}: not a complete trajectory.npz file ({exc})") from None
        if "meta" not in content or "time" not in content:
            raise InputError(f"{p}: not a softsim trajectory (no 'meta' or 'time' array)")
        try:
            meta = json.loads(str(content.pop("meta")))
        except ValueError as exc:
            raise InputError(f"{p}: unreadable trajectory metadata ({exc})") from None
        if not isinstance(meta, dict):
            raise InputError(f"{p}: trajectory metadata is not a table")
        schema = meta.pop("schema", None)
        if schema != SCHEMA_VERSION:
            raise InputError(
                f"{p}: trajectory schema {schema!r}, expected {SCHEMA_VERSION} "
                "(re-run the scenario)"
            )
        kwargs = {k: v for k, v in content.items() if k in _ARRAYS}
        return cls(**kwargs, meta=meta)

    def to_hole(self, points_world: np.ndarray) -> np.ndarray:
        """World points -> hole frame."""
        inv = np.linalg.inv(self.world_from_hole)
        p = np.asarray(points_world, float)
        return p @ inv[:3, :3].T + inv[:3, 3]

    def to_world(self, points_hole: np.ndarray) -> np.ndarray:
        """Hole-frame points -> world (for drawing overlays in the MuJoCo scene)."""
        p = np.asarray(points_hole, float)
        return p @ self.world_from_hole[:3, :3].T + self.world_from_hole[:3, 3]


def _json_default(value: object) -> object:
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, Path):
        return str(value)
    raise TypeError(f"cannot store {type(value).__name__} in trajectory metadata")
