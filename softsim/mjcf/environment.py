"""MjSpec builder of the NESF: the entry wall with its round hole, the enclosure and a narrow pipe.

Everything is laid out in the **hole frame** (the insertion frame of SPEC 6.1): origin at the centre
of the hole on the entry wall's outer face, +z along the insertion direction, so the wall occupies
0 <= z <= ``wall_thickness`` and the enclosure lies at z > 0. A ``softsim.paths`` path starts at the
origin tangent to +z; the pipe follows it from the wall's back face to its end.

Collision geometry is convex (MuJoCo collides a mesh through its convex hull, which would fill the
hole): the hole is a ring of boxes whose inner faces are tangent to the true circle, so the opening
is the regular polygon circumscribing it; contact happens at most ``R (1 / cos(pi / n) - 1)`` beyond
the circle (``hole_tolerance``, 0.5 mm by default) and never inside it. The pipe is the same ring
extruded along the path: one ring of ``pipe_pieces`` boxes every ``pipe_spacing`` of arc length,
consecutive rings on a straight stretch merged into one ring of longer boxes (the same surface).
What the camera sees are trimesh meshes (the wall with a truly round hole, the pipe as a tube),
visual only.

Bodies (all static): ``nesf_wall`` holds the wall's visual mesh, its children
``nesf_hole_ring`` the hole ring and ``nesf_wall_plates`` the four plates; ``nesf_pipe`` holds the
pipe's mesh, its children ``nesf_pipe_{c}_{k}`` the boxes of one 60 deg sector of four consecutive
rings (from ring c), each body in its pieces' own frame. MuJoCo's broad phase bounds a body by all
its geoms and then walks the body's box tree: a visual mesh in a collision body, or a whole pipe
ring (whose boxes' bounds cover its hollow middle) in one body, would put every arm body in the
pipe through that walk every step; a narrow sector is dropped by one box test while the arm keeps
clear of it (``benchmarks/contacts.py``). The rim and pipe geoms keep their names
(``hole_ring_{p}``, ``pipe_{s}_{p}``).

Every dimension is a field of the frozen :class:`softsim.design.EnvironmentDesign`
(plain data, re-exported here).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import mujoco
import numpy as np
import trimesh

from softsim.design import EnvironmentDesign, Obstacle
from softsim.errors import InputError
from softsim.mjcf._common import (
    ENV_CONAFFINITY,
    ENV_CONTYPE,
    ensure_classes,
    frame_from_z,
    quat_from_matrix,
    set_metadata,
    set_options,
)
from softsim.mjcf.options import ModelOptions, resolve
from softsim.obstacles import Geom

NESF_METADATA = "softsim_nesf"
"""Name of the custom text with the NESF's hole dimensions (JSON: hole_diameter, wall_thickness,
hole_pieces, hole_contact_radius; SI units)."""

__all__ = [  # the builder, and the plain data it re-exports from softsim.design
    "NESF_METADATA",
    "EnvironmentDesign",
    "Obstacle",
    "build_environment",
    "environment_spec",
    "pipe_mesh",
    "pipe_rings",
    "wall_mesh",
]


def _add_box(
    body: mujoco.MjsBody,
    cls: mujoco.MjsDefault,
    name: str,
    center: np.ndarray,
    rot: np.ndarray,
    half: Sequence[float],
    friction: float,
    rgba: Sequence[float],
) -> None:
    geom = body.add_geom(
        cls,
        name=name,
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[float(v) for v in half],
        pos=[float(v) for v in center],
        quat=[float(v) for v in quat_from_matrix(rot)],
        rgba=list(rgba),
    )
    geom.contype = ENV_CONTYPE
    geom.conaffinity = ENV_CONAFFINITY
    geom.friction = [friction, 0.005, 0.0001]


OBSTACLE_RGBA = (0.8, 0.4, 0.3, 1.0)
"""Colour of the obstacles (collision and visual geoms alike)."""


def _add_obstacle_geom(
    body: mujoco.MjsBody,
    collision: mujoco.MjsDefault,
    visual: mujoco.MjsDefault,
    name: str,
    g: Geom,
    friction: float,
) -> None:
    """One primitive of an obstacle (:mod:`softsim.obstacles`): a collision geom and its visual
    twin, both of the primitive's MuJoCo type."""
    kind = getattr(mujoco.mjtGeom, f"mjGEOM_{g.type.upper()}")
    quat = [float(v) for v in quat_from_matrix(np.asarray(g.rotation))]
    for cls, suffix in ((collision, ""), (visual, "_visual")):
        geom = body.add_geom(
            cls,
            name=name + suffix,
            type=kind,
            size=list(g.size),
            pos=list(g.pos),
            quat=quat,
            rgba=list(OBSTACLE_RGBA),
        )
        if cls is collision:
            geom.contype = ENV_CONTYPE
            geom.conaffinity = ENV_CONAFFINITY
            geom.friction = [friction, 0.005, 0.0001]


PIPE_SECTOR_ANGLE = math.pi / 3
"""Largest angle a pipe ring's boxes of one body span (rad); see :func:`_sectors`."""
PIPE_RINGS_PER_BODY = 4
"""Consecutive pipe rings whose boxes of one sector share a body."""


def _sectors(n: int, angle: float) -> list[list[int]]:
    """The ``n`` pieces of a ring split into sectors spanning at most ``angle`` each.

    MuJoCo tests a body's box tree in the body's frame; a whole pipe ring's boxes, or a sector's
    wider than about 60 deg, have bounding boxes that cover the hollow middle, so an arm passing
    through is tested against every box. A narrow sector, in a frame along its middle, is dropped
    by one box test while the arm keeps clear of it. (The hole ring stays one body: the arm fills
    its 30 mm opening to within 2.5 mm, so no sector can be dropped, and more bodies cost the
    broad phase more than they save; ``benchmarks/contacts.py``.)
    """
    count = min(n, max(1, math.ceil(2.0 * math.pi / angle - 1e-9)))
    return [[p for p in range(n) if p * count // n == k] for k in range(count)]


def _rot_z(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _static_body(
    parent: mujoco.MjsBody, name: str, pos: np.ndarray, rot: np.ndarray
) -> mujoco.MjsBody:
    """A static child body at ``pos`` / ``rot`` whose inertial frame is its own frame.

    MuJoCo bounds a body's geoms in its inertial frame; an explicit massless inertial at the body
    frame keeps those bounds aligned with the pieces (the compiler would otherwise pick principal
    axes of the pieces' volumes).
    """
    body = parent.add_body(
        name=name,
        pos=[float(v) for v in pos],
        quat=[float(v) for v in quat_from_matrix(rot)],
    )
    body.explicitinertial = True
    body.mass = 0.0
    body.ipos = [0.0, 0.0, 0.0]
    body.iquat = [1.0, 0.0, 0.0, 0.0]
    body.inertia = [0.0, 0.0, 0.0]
    return body


def wall_mesh(env: EnvironmentDesign, segments: int = 96) -> trimesh.Trimesh:
    """Watertight mesh of the entry wall with a truly round hole (hole frame, m)."""
    lo, hi = env.enclosure_bounds
    x0, x1, y0, y1 = lo[0], hi[0], lo[1], hi[1]
    r, t = env.hole_radius, env.wall_thickness
    ang = 2.0 * math.pi * np.arange(segments) / segments
    inner = np.column_stack([r * np.cos(ang), r * np.sin(ang)])
    # Outer loop: rays at the same angles hit the rectangle, plus its four corners.
    outer_pts, outer_ang = [], []
    for a in ang:
        c, s = math.cos(a), math.sin(a)
        ts = []
        if c > 1e-12:
            ts.append(x1 / c)
        if c < -1e-12:
            ts.append(x0 / c)
        if s > 1e-12:
            ts.append(y1 / s)
        if s < -1e-12:
            ts.append(y0 / s)
        d = min(ts)
        outer_pts.append((d * c, d * s))
        outer_ang.append(a)
    for cx, cy in ((x1, y1), (x0, y1), (x0, y0), (x1, y0)):
        outer_pts.append((cx, cy))
        outer_ang.append(math.atan2(cy, cx) % (2.0 * math.pi))
    order = np.argsort(np.asarray(outer_ang), kind="stable")
    outer = np.asarray(outer_pts)[order]
    outer_a = np.asarray(outer_ang)[order]
    ni, no = len(inner), len(outer)
    # Zip the two loops by angle into a triangle strip (indices: inner 0..ni-1, outer ni..).
    tris = []
    i = j = 0
    while i < ni or j < no:
        ai = ang[(i + 1) % ni] + (2.0 * math.pi if i + 1 >= ni else 0.0)
        ao = outer_a[(j + 1) % no] + (2.0 * math.pi if j + 1 >= no else 0.0)
        if j >= no or (i < ni and ai <= ao):
            tris.append((i % ni, (i + 1) % ni, ni + j % no))
            i += 1
        else:
            tris.append((i % ni, ni + (j + 1) % no, ni + j % no))
            j += 1
    flat = np.concatenate([inner, outer])
    n2 = len(flat)
    verts = np.concatenate(
        [np.column_stack([flat, np.zeros(n2)]), np.column_stack([flat, np.full(n2, t)])]
    )
    faces = []
    for a, b, c in tris:
        faces.append((a, b, c))  # the strip runs clockwise seen from +z: front face looks along -z
        faces.append((a + n2, c + n2, b + n2))  # back face looks along +z
    for k in range(ni):  # hole wall, normals towards the axis
        a, b = k, (k + 1) % ni
        faces.append((a, a + n2, b))
        faces.append((b, a + n2, b + n2))
    for k in range(no):  # outer rim, normals outwards
        a, b = ni + k, ni + (k + 1) % no
        faces.append((a, b, a + n2))
        faces.append((b, b + n2, a + n2))
    return _oriented(trimesh.Trimesh(vertices=verts, faces=np.asarray(faces), process=False))


def _oriented(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """The mesh with outward normals (positive signed volume)."""
    if mesh.volume < 0.0:
        mesh.invert()
    return mesh


def _pipe_frames(env: EnvironmentDesign, u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Points and rotation-minimising frames of the pipe centre line at arc lengths u."""
    path = env.pipe
    assert path is not None
    pts = np.asarray(path.points(u), dtype=float)
    if hasattr(path, "frame"):
        rots = np.stack([np.asarray(path.frame(float(s)))[:3, :3] for s in u])
        return pts, rots
    tans = np.asarray(path.tangents(u), dtype=float)
    rots = np.empty((len(u), 3, 3))
    rots[0] = frame_from_z(tans[0])
    for i in range(1, len(u)):  # parallel transport of the previous x axis
        rots[i] = frame_from_z(tans[i], rots[i - 1][:, 0])
    return pts, rots


def pipe_mesh(env: EnvironmentDesign, around: int = 24, step: float = 0.008) -> trimesh.Trimesh:
    """Watertight tube mesh of the pipe (inner and outer surface, end rings), hole frame."""
    assert env.pipe is not None
    u0, u1 = env.wall_thickness, float(env.pipe.length)
    n_st = max(2, math.ceil((u1 - u0) / step) + 1)
    u = np.linspace(u0, u1, n_st)
    pts, rots = _pipe_frames(env, u)
    ang = 2.0 * math.pi * np.arange(around) / around
    circle = np.column_stack([np.cos(ang), np.sin(ang), np.zeros(around)])
    ri, ro = env.pipe_inner_radius, env.pipe_inner_radius + env.pipe_wall_thickness
    dirs = np.einsum("sij,aj->sai", rots, circle)
    inner = pts[:, None, :] + ri * dirs
    outer = pts[:, None, :] + ro * dirs
    verts = np.concatenate([inner.reshape(-1, 3), outer.reshape(-1, 3)])
    off = n_st * around
    faces = []
    for s in range(n_st - 1):
        for a in range(around):
            b = (a + 1) % around
            i00, i01 = s * around + a, s * around + b
            i10, i11 = (s + 1) * around + a, (s + 1) * around + b
            faces += [(i00, i10, i01), (i01, i10, i11)]  # inner surface
            faces += [(i00 + off, i01 + off, i10 + off), (i01 + off, i11 + off, i10 + off)]
    for s, flip in ((0, False), (n_st - 1, True)):
        for a in range(around):
            b = (a + 1) % around
            ia, ib = s * around + a, s * around + b
            tri1, tri2 = (ia, ib, ia + off), (ib, ib + off, ia + off)
            if flip:
                tri1, tri2 = tri1[::-1], tri2[::-1]
            faces += [tri1, tri2]
    return _oriented(trimesh.Trimesh(vertices=verts, faces=np.asarray(faces), process=False))


PIPE_OVERLAP = 0.0005
"""How far each pipe box reaches past its ring's end along the centre line (m), so that the
rings' boxes overlap and leave no seam."""


def pipe_rings(env: EnvironmentDesign) -> list[tuple[np.ndarray, np.ndarray, float]]:
    """The pipe's rings of boxes: (centre, frame, half length along the centre line) each.

    One ring every ``pipe_spacing`` of arc length from the wall's back face to the pipe's end;
    on a bend each ring is lengthened by kappa (r + wall) so the boxes on the outside reach their
    neighbours. Consecutive rings on a straight stretch (same frame, centres along its axis) are
    one ring of longer boxes: the same surface with fewer pieces to collide.
    """
    assert env.pipe is not None
    u0, u1 = env.wall_thickness, float(env.pipe.length)
    n = max(1, math.ceil((u1 - u0) / env.pipe_spacing))
    ds = (u1 - u0) / n
    u = u0 + ds * (np.arange(n) + 0.5)
    pts, rots = _pipe_frames(env, u)
    kappa = (
        np.abs(np.asarray([env.pipe.curvature(float(s)) for s in u]))
        if hasattr(env.pipe, "curvature")
        else np.zeros(n)
    )
    outer = env.pipe_inner_radius + env.pipe_wall_thickness
    half = 0.5 * ds * (1.0 + kappa * outer) + PIPE_OVERLAP
    rings: list[tuple[np.ndarray, np.ndarray, float]] = []
    first = 0
    for s in range(1, n + 1):
        if s < n and _straight_neighbours(pts, rots, kappa, first, s):
            continue
        centre = 0.5 * (pts[first] + pts[s - 1])
        length = float(np.linalg.norm(pts[s - 1] - pts[first]))
        rings.append((centre, rots[first], 0.5 * length + float(half[first])))
        first = s
    return rings


def _straight_neighbours(
    pts: np.ndarray, rots: np.ndarray, kappa: np.ndarray, first: int, s: int
) -> bool:
    """Whether ring ``s`` continues the straight run that starts at ring ``first``."""
    if kappa[first] != 0.0 or kappa[s] != 0.0 or not np.allclose(rots[s], rots[first], atol=1e-12):
        return False
    step = pts[s] - pts[first]
    axis = rots[first][:, 2]
    return bool(np.linalg.norm(step - (step @ axis) * axis) < 1e-12)


def _add_visual_mesh(
    spec: mujoco.MjSpec,
    body: mujoco.MjsBody,
    visual: mujoco.MjsDefault,
    name: str,
    mesh: trimesh.Trimesh,
    rgba: list[float],
) -> None:
    """Add ``mesh`` to the spec (replacing one of that name), shown on ``body`` as visual only."""
    old = spec.mesh(name)
    if old is not None:
        spec.delete(old)
    spec.add_mesh(
        name=name,
        uservert=np.asarray(mesh.vertices, dtype=np.float32).reshape(-1).tolist(),
        userface=np.asarray(mesh.faces, dtype=np.int32).reshape(-1).tolist(),
    )
    body.add_geom(
        visual, name=f"{name}_visual", type=mujoco.mjtGeom.mjGEOM_MESH, meshname=name, rgba=rgba
    )


def build_environment(
    spec: mujoco.MjSpec,
    parent: mujoco.MjsBody,
    env: EnvironmentDesign,
    *,
    pos: Sequence[float] = (0.0, 0.0, 0.0),
    quat: Sequence[float] = (1.0, 0.0, 0.0, 0.0),
) -> mujoco.MjsBody:
    """Add the NESF (static body ``nesf`` at the hole frame ``pos``/``quat``) to ``parent``."""
    visual, collision = ensure_classes(spec)
    if spec.body("nesf") is not None:
        raise InputError("spec: already contains an environment (body 'nesf')")
    root = parent.add_body(name="nesf", pos=list(pos), quat=list(quat))
    root.add_site(name="hole", size=[0.003], rgba=[0.1, 0.9, 0.9, 1.0])
    fr = float(env.friction)
    eye = np.eye(3)
    wall_rgba = [0.55, 0.55, 0.6, 0.5]
    lo, hi = env.enclosure_bounds
    t = env.wall_thickness

    # Entry wall: the visual mesh alone in ``nesf_wall``; the ring of boxes around the hole and
    # the four plates around it in bodies of their own.
    wall = root.add_body(name="nesf_wall")
    plates_body = _static_body(wall, "nesf_wall_plates", np.zeros(3), eye)
    ring_body = _static_body(wall, "nesf_hole_ring", np.zeros(3), eye)
    n = env.n_hole_pieces
    r = env.hole_radius
    a = env.ring_outer_half
    depth = a * math.sqrt(2.0) - r + 0.002
    half_w = (r + depth) * math.tan(math.pi / n)
    for p in range(n):
        rot = _rot_z(2.0 * math.pi * p / n)
        _add_box(
            ring_body,
            collision,
            f"hole_ring_{p}",
            (r + 0.5 * depth) * rot[:, 0] + np.array([0.0, 0.0, 0.5 * t]),
            rot,
            [0.5 * depth, half_w, 0.5 * t],
            fr,
            wall_rgba,
        )
    plates = [
        ("plate_px", (a, hi[0]), (lo[1], hi[1])),
        ("plate_nx", (lo[0], -a), (lo[1], hi[1])),
        ("plate_py", (-a, a), (a, hi[1])),
        ("plate_ny", (-a, a), (lo[1], -a)),
    ]
    for name, (xa, xb), (ya, yb) in plates:
        centre = np.array([0.5 * (xa + xb), 0.5 * (ya + yb), 0.5 * t])
        _add_box(
            _static_body(plates_body, f"nesf_{name}", centre, eye),
            collision,
            name,
            np.zeros(3),
            eye,
            [0.5 * (xb - xa), 0.5 * (yb - ya), 0.5 * t],
            fr,
            wall_rgba,
        )
    _add_visual_mesh(spec, wall, visual, "nesf_wall", wall_mesh(env), [0.7, 0.7, 0.75, 1.0])

    if env.enclosure_walls:
        box = root.add_body(name="nesf_enclosure")
        th = 0.004
        size = hi - lo
        mid = 0.5 * (lo + hi)
        sides = [
            (
                "enclosure_px",
                [hi[0] + 0.5 * th, mid[1], mid[2]],
                [0.5 * th, 0.5 * size[1], 0.5 * size[2]],
            ),
            (
                "enclosure_nx",
                [lo[0] - 0.5 * th, mid[1], mid[2]],
                [0.5 * th, 0.5 * size[1], 0.5 * size[2]],
            ),
            (
                "enclosure_py",
                [mid[0], hi[1] + 0.5 * th, mid[2]],
                [0.5 * size[0], 0.5 * th, 0.5 * size[2]],
            ),
            (
                "enclosure_ny",
                [mid[0], lo[1] - 0.5 * th, mid[2]],
                [0.5 * size[0], 0.5 * th, 0.5 * size[2]],
            ),
            (
                "enclosure_back",
                [mid[0], mid[1], hi[2] + 0.5 * th],
                [0.5 * size[0], 0.5 * size[1], 0.5 * th],
            ),
        ]
        for name, centre, half in sides:
            side = _static_body(box, f"nesf_{name}", np.asarray(centre), eye)
            _add_box(side, collision, name, np.zeros(3), eye, half, fr, wall_rgba)
            side.add_geom(
                visual,
                name=f"{name}_visual",
                type=mujoco.mjtGeom.mjGEOM_BOX,
                size=list(half),
                rgba=[0.8, 0.8, 0.85, 0.12],
            )

    if env.pipe is not None:
        pipe = root.add_body(name="nesf_pipe")
        ri, tw = env.pipe_inner_radius, env.pipe_wall_thickness
        m = env.pipe_pieces
        half_t = (ri + tw) * math.tan(math.pi / m)
        rings = pipe_rings(env)
        for c0 in range(0, len(rings), PIPE_RINGS_PER_BODY):
            chunk = range(c0, min(c0 + PIPE_RINGS_PER_BODY, len(rings)))
            centre_c, frame_c, _ = rings[chunk[len(chunk) // 2]]
            for k, sector in enumerate(_sectors(m, PIPE_SECTOR_ANGLE)):
                body_rot = frame_c @ _rot_z(2.0 * math.pi * (sector[0] + sector[-1]) / (2.0 * m))
                body = _static_body(pipe, f"nesf_pipe_{c0}_{k}", centre_c, body_rot)
                for s in chunk:
                    centre, frame, half_len = rings[s]
                    for p in sector:
                        rot = frame @ _rot_z(2.0 * math.pi * p / m)
                        _add_box(
                            body,
                            collision,
                            f"pipe_{s}_{p}",
                            body_rot.T @ (centre + (ri + 0.5 * tw) * rot[:, 0] - centre_c),
                            body_rot.T @ rot,
                            [0.5 * tw, half_t, half_len],
                            fr,
                            [0.5, 0.6, 0.7, 0.5],
                        )
        _add_visual_mesh(spec, pipe, visual, "nesf_pipe", pipe_mesh(env), [0.55, 0.75, 0.9, 0.35])

    if env.obstacles:
        obs = root.add_body(name="nesf_obstacles")
        for i, ob in enumerate(env.obstacles):
            for j, g in enumerate(ob.geoms()):
                name = f"obstacle_{i}" if j == 0 else f"obstacle_{i}_{j}"
                _add_obstacle_geom(obs, collision, visual, name, g, fr)
    set_metadata(
        spec,
        NESF_METADATA,
        {
            "hole_diameter": float(env.hole_diameter),
            "wall_thickness": float(env.wall_thickness),
            "hole_pieces": env.n_hole_pieces,
            "hole_contact_radius": env.hole_contact_radius,
        },
    )
    return root


def environment_spec(
    environment: EnvironmentDesign | None = None,
    options: ModelOptions | None = None,
    **changes: object,
) -> mujoco.MjSpec:
    """A spec holding the NESF alone, its hole frame at the world origin (site ``hole``).

    ``options`` (default :class:`ModelOptions`) gives the physics options (timestep, integrator,
    gravity) of the spec; ``changes`` are :class:`ModelOptions` fields to change, as in
    :func:`softsim.mjcf.arm_spec`.
    """
    env = EnvironmentDesign() if environment is None else environment
    if not isinstance(env, EnvironmentDesign):
        raise InputError(f"environment: expected a softsim.design.EnvironmentDesign, got {env!r}")
    opts = resolve(options, changes)
    spec = mujoco.MjSpec()
    spec.modelname = "softsim_nesf"
    set_options(spec, opts)
    lo, hi = env.enclosure_bounds
    spec.stat.center = [float(v) for v in 0.5 * (lo + hi)]
    spec.stat.extent = float(np.linalg.norm(hi - lo))
    build_environment(spec, spec.worldbody, env)
    return spec
