"""The scene: the arm and the NESF on one insertion axis, floor, lights, cameras, a home keyframe.

Frames (all right-handed, SI units):

* **world**: MuJoCo's frame, z up, floor at z = 0, gravity (0, 0, -9.81).
* **hole frame** (the insertion frame of SPEC 6.1, in which every plan and path is written): origin
  at the centre of the entry hole on the wall's outer face, +z along the insertion direction. Its
  pose in the world is ``insertion_frame``; the site ``hole`` marks it (:func:`hole_pose` reads it).
  ``placement="vertical"`` (default): the arm inserts downwards, so gravity is along +z of the hole
  frame; the hole frame's x is world x, its y is world -y. ``placement="horizontal"``: the arm
  inserts along world +x, gravity along -y of the hole frame; hole x = world y, hole y = world z.
* **arm mount**: the hole frame moved by -L_tot along its z. The insertion slide moves the base disc
  along +z from there, so slide position d puts the base disc at z = d - L_tot in the hole frame
  (SPEC 6.1) and the straight arm's tip at z = d: d = 0 puts the tip at the hole centre.
* **base frame** of the arm (site ``base``): the mount frame moved by d along z; what
  :func:`softsim.sim.settle.settle` reports in.

Cameras: ``overview`` (diagonal, whole scene), ``side`` (looks along the hole frame's y axis at
the x-z plane, where the default pipe bends), ``axial`` (behind the arm mount, looking along +z of
the hole frame through the hole), and the arm's own ``tip`` camera (looks along the tip's +z).
"""

from __future__ import annotations

from collections.abc import Sequence

import mujoco
import numpy as np

from softsim.design import ArmDesign
from softsim.errors import InputError
from softsim.mjcf._common import (
    ENV_CONAFFINITY,
    ENV_CONTYPE,
    ensure_classes,
    matrix_from_quat,
    quat_from_matrix,
    set_numeric,
    set_options,
)
from softsim.mjcf.arm import build_arm, straight_tendon_lengths
from softsim.mjcf.environment import EnvironmentDesign, build_environment

PLACEMENTS = ("vertical", "horizontal")


def placement_frame(
    placement: str, design: ArmDesign, environment: EnvironmentDesign
) -> np.ndarray:
    """World pose (4x4) of the hole frame for a named placement, clear of the floor."""
    lo, hi = environment.enclosure_bounds
    t = np.eye(4)
    if placement == "vertical":
        t[:3, :3] = np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]])
        t[:3, 3] = [0.0, 0.0, float(hi[2]) + 0.05]
    elif placement == "horizontal":
        t[:3, :3] = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])
        t[:3, 3] = [0.0, 0.0, max(float(-lo[1]), float(hi[1])) + 0.05]
    else:
        raise InputError(f"placement: expected one of {PLACEMENTS}, got {placement!r}")
    return t


def _check_frame(frame: object) -> np.ndarray:
    try:
        t = np.asarray(frame, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"insertion_frame: expected a 4x4 transform, got {frame!r}") from None
    if t.shape != (4, 4) or not np.all(np.isfinite(t)):
        raise InputError(f"insertion_frame: expected a finite 4x4 transform, got shape {t.shape}")
    rot = t[:3, :3]
    if not np.allclose(rot.T @ rot, np.eye(3), atol=1e-6) or np.linalg.det(rot) < 0.0:
        raise InputError("insertion_frame: its 3x3 block must be a rotation (orthonormal, det +1)")
    if not np.allclose(t[3], [0.0, 0.0, 0.0, 1.0]):
        raise InputError("insertion_frame: expected last row (0, 0, 0, 1)")
    return t


def _look_at(eye: np.ndarray, target: np.ndarray, up: np.ndarray) -> np.ndarray:
    """Camera quaternion looking from eye at target (MuJoCo cameras look along their -z)."""
    z = eye - target
    z = z / np.linalg.norm(z)
    x = np.cross(up, z)
    if np.linalg.norm(x) < 1e-9:
        x = np.cross([0.0, 1.0, 0.0], z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    return quat_from_matrix(np.column_stack([x, y, z]))


def scene_spec(
    design: ArmDesign | None = None,
    environment: EnvironmentDesign | None = None,
    *,
    insertion_frame: np.ndarray | Sequence[Sequence[float]] | None = None,
    placement: str = "vertical",
    timestep: float | None = None,
    integrator: str | None = None,
    actuator: str = "length",
    torsion: bool = True,
    **arm_options: float,
) -> mujoco.MjSpec:
    """Arm and NESF on one insertion axis, with floor, lights, cameras and a ``home`` keyframe.

    Args:
        design: the arm (default :class:`ArmDesign`).
        environment: the NESF (default :class:`EnvironmentDesign`).
        insertion_frame: world pose (4x4) of the hole frame; overrides ``placement``.
        placement: ``"vertical"`` (insert downwards, gravity along the axis) or ``"horizontal"``.
        timestep, integrator: physics options (defaults from the benchmark).
        actuator, torsion: arm options, see :func:`softsim.mjcf.arm_spec`.
        arm_options: further keyword options of the arm (``tendon_kp``, ``damping_time``,
            ``servo_damping_time``, ``armature``, ``base_mass``).
    Returns:
        An uncompiled :class:`mujoco.MjSpec`.
    """
    design = ArmDesign() if design is None else design
    env = EnvironmentDesign() if environment is None else environment
    if not isinstance(design, ArmDesign):
        raise InputError(f"design: expected a softsim.design.ArmDesign, got {design!r}")
    if not isinstance(env, EnvironmentDesign):
        raise InputError(f"environment: expected a softsim.mjcf.EnvironmentDesign, got {env!r}")
    if insertion_frame is None:
        frame = placement_frame(placement, design, env)
    else:
        frame = _check_frame(insertion_frame)
    spec = mujoco.MjSpec()
    spec.modelname = "softsim_scene" if torsion else "softsim_scene_notorsion"
    spec.compiler.inertiafromgeom = mujoco.mjtInertiaFromGeom.mjINERTIAFROMGEOM_FALSE
    set_options(spec, timestep, integrator)
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    _, collision = ensure_classes(spec)
    rot = frame[:3, :3]
    origin = frame[:3, 3]
    hole_quat = quat_from_matrix(rot)
    l_tot = design.total_length
    mount_pos = origin + rot @ np.array([0.0, 0.0, -l_tot])

    # Environment first, then the arm (its bodies are the only moving ones).
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 960
    spec.visual.quality.shadowsize = 2048
    tex = spec.add_texture(
        name="grid",
        type=mujoco.mjtTexture.mjTEXTURE_2D,
        builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
        rgb1=[0.32, 0.34, 0.38],
        rgb2=[0.26, 0.28, 0.32],
        width=512,
        height=512,
    )
    mat = spec.add_material(name="grid", texrepeat=[8.0, 8.0], reflectance=0.1)
    mat.textures[int(mujoco.mjtTextureRole.mjTEXROLE_RGB)] = tex.name
    floor = spec.worldbody.add_geom(
        collision,
        name="floor",
        type=mujoco.mjtGeom.mjGEOM_PLANE,
        size=[2.0, 2.0, 0.05],
        material="grid",
    )
    floor.group = 0
    floor.contype = ENV_CONTYPE
    floor.conaffinity = ENV_CONAFFINITY
    top = max(float(mount_pos[2]), float(origin[2])) + 1.0
    spec.worldbody.add_light(
        name="key",
        pos=[0.6, -0.8, top + 0.5],
        dir=[-0.5, 0.7, -1.0],
        castshadow=True,
        diffuse=[0.7, 0.7, 0.7],
    )
    spec.worldbody.add_light(
        name="fill",
        pos=[-0.8, 0.6, top],
        dir=[0.7, -0.5, -1.0],
        castshadow=False,
        diffuse=[0.35, 0.35, 0.4],
    )
    build_environment(spec, spec.worldbody, env, pos=origin, quat=hole_quat)
    meta = build_arm(
        spec,
        spec.worldbody,
        design,
        pos=mount_pos,
        quat=hole_quat,
        actuator=actuator,
        torsion=torsion,
        **arm_options,
    )

    lo, hi = env.enclosure_bounds
    centre_h = 0.5 * (lo + hi)
    centre_h[2] = 0.5 * (hi[2] - l_tot)
    centre = origin + rot @ centre_h
    span = float(np.linalg.norm(hi - lo) + l_tot)
    up = np.array([0.0, 0.0, 1.0])
    # The side camera looks along the hole frame's y axis: world up unless it looks straight down,
    # then "up" in the image is where the arm comes from (against the insertion direction).
    side_up = up if abs(rot[:, 1] @ up) < 0.99 else -rot[:, 2]
    eye_side = centre - rot[:, 1] * 1.2 * span
    eye_over = centre + (-rot[:, 1] + 0.6 * rot[:, 0]) * 0.9 * span + up * 0.5 * span
    eye_axial = origin + rot @ np.array([0.0, 0.0, -l_tot - 0.35])
    axial_up = rot[:, 0]
    spec.worldbody.add_camera(
        name="overview",
        pos=eye_over.tolist(),
        quat=_look_at(eye_over, centre, up).tolist(),
        fovy=45.0,
    )
    spec.worldbody.add_camera(
        name="side",
        pos=eye_side.tolist(),
        quat=_look_at(eye_side, centre, side_up).tolist(),
        fovy=45.0,
    )
    spec.worldbody.add_camera(
        name="axial",
        pos=eye_axial.tolist(),
        quat=_look_at(eye_axial, origin, axial_up).tolist(),
        fovy=30.0,
    )
    spec.stat.center = centre.tolist()
    spec.stat.extent = span

    hole_frame = np.concatenate([frame[:3, :3].reshape(-1), frame[:3, 3]])
    set_numeric(spec, "softsim_hole_frame", hole_frame.tolist())

    ctrl = [0.0]
    if meta.actuator == "length":
        ctrl += straight_tendon_lengths(design).reshape(-1).tolist()
    else:
        ctrl += [0.0] * design.n_tendons
    model = spec.compile()
    key = spec.add_key(name="home")
    key.qpos = model.qpos0.tolist()
    key.ctrl = ctrl
    return spec


def hole_pose(model: mujoco.MjModel, data: mujoco.MjData | None = None) -> np.ndarray:
    """World pose (4x4) of the hole frame, read from the ``hole`` site."""
    t = np.eye(4)
    site = model.site("hole")
    if data is not None:
        t[:3, :3] = data.site_xmat[site.id].reshape(3, 3)
        t[:3, 3] = data.site_xpos[site.id]
        return t
    body = model.site_bodyid[site.id]
    rot = matrix_from_quat(model.body_quat[body])
    t[:3, :3] = rot @ matrix_from_quat(model.site_quat[site.id])
    t[:3, 3] = model.body_pos[body] + rot @ model.site_pos[site.id]
    return t


def world_to_hole(points: np.ndarray, pose: np.ndarray) -> np.ndarray:
    """Map world points ``(..., 3)`` into the hole frame of ``pose`` (from :func:`hole_pose`)."""
    p = np.asarray(points, dtype=float)
    return (p - pose[:3, 3]) @ pose[:3, :3]


def hole_to_world(points: np.ndarray, pose: np.ndarray) -> np.ndarray:
    """Map hole-frame points ``(..., 3)`` into the world."""
    p = np.asarray(points, dtype=float)
    return p @ pose[:3, :3].T + pose[:3, 3]
