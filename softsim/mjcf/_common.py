"""Shared pieces of the MJCF builders: default classes, collision masks, poses, spec metadata.

Collision filtering (MuJoCo collides two geoms when ``contype1 & conaffinity2`` or
``contype2 & conaffinity1`` is non-zero): arm geoms have contype 2 / conaffinity 1, environment
geoms contype 1 / conaffinity 2, so the arm touches the environment and the floor but neither the
arm's own sleeves nor the static environment pieces collide among themselves.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from softsim.errors import InputError

ARM_CONTYPE, ARM_CONAFFINITY = 2, 1
ENV_CONTYPE, ENV_CONAFFINITY = 1, 2

VISUAL_GROUP = 2
COLLISION_GROUP = 3
SITE_GROUP = 4

DEFAULT_TIMESTEP = 0.01
"""Default physics step (s); chosen from benchmarks/physics.py (see the README table)."""

DEFAULT_INTEGRATOR = "discrete"
"""Default integrator; chosen from benchmarks/physics.py."""

INTEGRATORS = {
    "euler": mujoco.mjtIntegrator.mjINT_EULER,
    "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
    "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
    "discrete": mujoco.mjtIntegrator.mjINT_DISCRETE,
    "rk4": mujoco.mjtIntegrator.mjINT_RK4,
}


def ensure_classes(spec: mujoco.MjSpec) -> tuple[mujoco.MjsDefault, mujoco.MjsDefault]:
    """The Menagerie-style ``visual`` (group 2, no contact) and ``collision`` (group 3) classes."""
    visual = spec.find_default("visual")
    if visual is None:
        visual = spec.add_default("visual", spec.default)
        visual.geom.group = VISUAL_GROUP
        visual.geom.contype = 0
        visual.geom.conaffinity = 0
        visual.geom.mass = 0.0
        visual.geom.density = 0.0
    collision = spec.find_default("collision")
    if collision is None:
        collision = spec.add_default("collision", spec.default)
        collision.geom.group = COLLISION_GROUP
        collision.geom.mass = 0.0
        collision.geom.density = 0.0
    return visual, collision


def set_options(spec: mujoco.MjSpec, timestep: float | None, integrator: str | None) -> None:
    """Write timestep and integrator into the spec, validating both."""
    ts = DEFAULT_TIMESTEP if timestep is None else timestep
    try:
        ts = float(ts)
    except (TypeError, ValueError):
        raise InputError(f"timestep: expected a number of seconds, got {timestep!r}") from None
    if not math.isfinite(ts) or ts <= 0.0 or ts > 0.05:
        raise InputError(f"timestep: expected a value in (0, 0.05] s, got {timestep!r}")
    name = DEFAULT_INTEGRATOR if integrator is None else integrator
    if not isinstance(name, str) or name.lower() not in INTEGRATORS:
        raise InputError(f"integrator: expected one of {sorted(INTEGRATORS)}, got {integrator!r}")
    spec.option.timestep = ts
    spec.option.integrator = INTEGRATORS[name.lower()]
    if name.lower() == "discrete":
        spec.option.solver = mujoco.mjtSolver.mjSOL_NEWTON


def quat_from_matrix(rot: np.ndarray) -> np.ndarray:
    """Unit quaternion (w, x, y, z) of a rotation matrix, w >= 0."""
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(rot, dtype=float).reshape(9))
    if q[0] < 0.0:
        q = -q
    return q


def matrix_from_quat(quat: np.ndarray) -> np.ndarray:
    """3x3 rotation matrix of a quaternion (w, x, y, z)."""
    m = np.zeros(9)
    mujoco.mju_quat2Mat(m, np.asarray(quat, dtype=float))
    return m.reshape(3, 3)


def frame_from_z(z: np.ndarray, x_hint: np.ndarray | None = None) -> np.ndarray:
    """Rotation whose z column is ``z`` (normalised) and whose x column is near ``x_hint``."""
    z = np.asarray(z, float)
    z = z / np.linalg.norm(z)
    hint = np.array([1.0, 0.0, 0.0]) if x_hint is None else np.asarray(x_hint, float)
    x = hint - np.dot(hint, z) * z
    if np.linalg.norm(x) < 1e-9:
        alt = np.array([0.0, 1.0, 0.0]) if abs(z[1]) < 0.9 else np.array([0.0, 0.0, 1.0])
        x = alt - np.dot(alt, z) * z
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return np.stack([x, y, z], axis=1)


def set_numeric(spec: mujoco.MjSpec, name: str, values: list[float]) -> None:
    """Add or replace a custom numeric (metadata that travels with the model file)."""
    old = spec.numeric(name)
    if old is not None:
        spec.delete(old)
    spec.add_numeric(name=name, data=[float(v) for v in values])


def set_text(spec: mujoco.MjSpec, name: str, value: str) -> None:
    """Add or replace a custom text (metadata that travels with the model file)."""
    old = spec.text(name)
    if old is not None:
        spec.delete(old)
    spec.add_text(name=name, data=value)
