"""Arc-length parametrised space curves in the insertion frame (SPEC 6.1).

The insertion frame has its origin at the entry point E (the centre of the entry hole) and +z along
the insertion axis (the slide guide). Every path starts at E tangent to +z. It is built from pieces
(:func:`straight`, :func:`arc`, :func:`helix`, :func:`spline`, :func:`from_points`) that are joined
with :func:`join`: each piece is laid out in the end frame of the piece before it, carried along
the curve by the rotation-minimising (twist-free) frame, so a piece's ``bend_plane`` is measured
from the transported x axis, exactly like a segment's bending plane phi (SPEC 2.1).

A :class:`Path` is extended straight before its start (``C(u) = (0, 0, u)`` for u < 0, the axis)
and past its end (along the end tangent), as the path follower and the metrics need (SPEC 6.1).
It answers point, tangent, curvature and frame queries (vectorised), closest-point and distance
queries for many points at once (SPEC 7.2), and checks that an arm can follow it
(:meth:`Path.check`).
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline
from scipy.spatial import cKDTree

from softsim.design import ArmDesign
from softsim.errors import InputError
from softsim.kinematics import arc_rotation

#: closest-point polyline density, samples per metre (SPEC 7.2 asks for at least 4000)
POLYLINE_DENSITY = 5000.0
#: node spacing of resampled (spline / sampled) pieces, metres
_NODE_SPACING = 0.001
#: tolerance on the start point E (m) for waypoint-defined paths
START_TOLERANCE = 1e-6


class PathError(InputError):
    """A path is unusable; ``u`` is the arc length (m) along it where the problem is (or None)."""

    def __init__(self, message: str, u: float | None = None) -> None:
        super().__init__(message)
        self.u = u


class PathOffAxisError(PathError):
    """The path does not start at the entry point E tangent to the insertion axis."""


class PathKinkError(PathError):
    """The path has a tangent discontinuity."""


class PathCurvatureError(PathError):
    """The path bends tighter than the arm's head can follow (curvature > theta_max / L_head)."""


def _finite(name: str, value: object, positive: bool = False, allow_zero: bool = False) -> float:
    try:
        v = float(value)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise PathError(f"{name}: expected a number, got {value!r}") from None
    if not math.isfinite(v):
        raise PathError(f"{name}: expected a finite number, got {value!r}")
    if positive and (v < 0.0 or (v == 0.0 and not allow_zero)):
        what = ">= 0" if allow_zero else "> 0"
        raise PathError(f"{name}: expected a value {what}, got {value!r}")
    return v


def _min_rotation(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Smallest rotation taking unit vector a to unit vector b (Rodrigues)."""
    v = np.cross(a, b)
    c = float(np.dot(a, b))
    if c < -1.0 + 1e-12:
        raise PathKinkError("a tangent reverses direction (180 deg turn between samples)")
    vx = np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])
    return np.eye(3) + vx + vx @ vx / (1.0 + c)


# ----------------------------------------------------------------------------------------------
# pieces, each in its own local frame: starts at the origin tangent to +z


class _Piece:
    """A curve piece of given length in a local frame (start at origin, tangent +z)."""

    length: float
    kind: str = "piece"

    def pos(self, s: np.ndarray) -> np.ndarray:
        """Local points ``(m, 3)`` at arc lengths s."""
        raise NotImplementedError

    def tan(self, s: np.ndarray) -> np.ndarray:
        """Local unit tangents ``(m, 3)``."""
        raise NotImplementedError

    def curv(self, s: np.ndarray) -> np.ndarray:
        """Curvature ``(m,)`` (1/m)."""
        raise NotImplementedError

    def pos1(self, s: float) -> tuple[float, float, float]:
        """Local point at one arc length, scalar code (fast path for the path follower)."""
        raise NotImplementedError

    def rot(self, s: float) -> np.ndarray:
        """Rotation-minimising frame at s (columns x, y, tangent), relative to the start frame."""
        raise NotImplementedError


class _Straight(_Piece):
    kind = "straight"

    def __init__(self, length: float) -> None:
        self.length = length

    def pos(self, s: np.ndarray) -> np.ndarray:
        out = np.zeros((s.size, 3))
        out[:, 2] = s
        return out

    def tan(self, s: np.ndarray) -> np.ndarray:
        out = np.zeros((s.size, 3))
        out[:, 2] = 1.0
        return out

    def curv(self, s: np.ndarray) -> np.ndarray:
        return np.zeros(s.size)

    def pos1(self, s: float) -> tuple[float, float, float]:
        return (0.0, 0.0, s)

    def rot(self, s: float) -> np.ndarray:
        return np.eye(3)


class _Arc(_Piece):
    kind = "arc"

    def __init__(self, radius: float, angle: float, bend_plane: float) -> None:
        self.radius = radius
        self.angle = angle
        self.bend_plane = bend_plane
        self.length = radius * angle
        self._c = math.cos(bend_plane)
        self._s = math.sin(bend_plane)

    def pos(self, s: np.ndarray) -> np.ndarray:
        th = s / self.radius
        lat = 2.0 * self.radius * np.sin(0.5 * th) ** 2
        return np.stack([lat * self._c, lat * self._s, self.radius * np.sin(th)], axis=-1)

    def tan(self, s: np.ndarray) -> np.ndarray:
        th = s / self.radius
        st = np.sin(th)
        return np.stack([st * self._c, st * self._s, np.cos(th)], axis=-1)

    def curv(self, s: np.ndarray) -> np.ndarray:
        return np.full(s.size, 1.0 / self.radius)

    def pos1(self, s: float) -> tuple[float, float, float]:
        th = s / self.radius
        sh = math.sin(0.5 * th)
        lat = 2.0 * self.radius * sh * sh
        return (lat * self._c, lat * self._s, self.radius * math.sin(th))

    def rot(self, s: float) -> np.ndarray:
        return arc_rotation(s / self.radius, self.bend_plane)


class _Helix(_Piece):
    """Circular helix whose axis is tilted so that it starts tangent to +z.

    Radius r and pitch p (rise per turn along the helix axis; negative = left-handed) give the
    constant curvature r / (r^2 + c^2) and torsion c / (r^2 + c^2), c = p / 2pi. The helix axis
    lies in the plane spanned by z and the bend-plane direction, tilted from z by atan(r / c).
    """

    kind = "helix"

    def __init__(self, radius: float, pitch: float, length: float, bend_plane: float) -> None:
        self.radius = radius
        self.pitch = pitch
        self.length = length
        self.bend_plane = bend_plane
        c = pitch / (2.0 * math.pi)
        self._c = c
        self._k = math.sqrt(radius * radius + c * c)
        self.curvature = radius / self._k**2
        self.torsion = c / self._k**2
        # frame at s = 0 in helix coordinates (axis = z_h): normal, tangent, binormal
        k = self._k
        n0 = np.array([-1.0, 0.0, 0.0])
        t0 = np.array([0.0, radius / k, c / k])
        b0 = np.cross(t0, n0)
        cb, sb = math.cos(bend_plane), math.sin(bend_plane)
        n_loc = np.array([cb, sb, 0.0])
        t_loc = np.array([0.0, 0.0, 1.0])
        b_loc = np.cross(t_loc, n_loc)
        self._m = np.column_stack([n_loc, t_loc, b_loc]) @ np.column_stack([n0, t0, b0]).T
        self._h0 = np.array([radius, 0.0, 0.0])
        self._mt = tuple(float(v) for v in self._m.ravel())

    def _h(self, s: np.ndarray) -> np.ndarray:
        a = s / self._k
        return np.stack([self.radius * np.cos(a), self.radius * np.sin(a), self._c * a], axis=-1)

    def pos(self, s: np.ndarray) -> np.ndarray:
        return (self._h(s) - self._h0) @ self._m.T

    def tan(self, s: np.ndarray) -> np.ndarray:
        a = s / self._k
        r, c, k = self.radius, self._c, self._k
        th = np.stack([-r / k * np.sin(a), r / k * np.cos(a), np.full_like(a, c / k)], axis=-1)
        return th @ self._m.T

    def curv(self, s: np.ndarray) -> np.ndarray:
        return np.full(s.size, self.curvature)

    def pos1(self, s: float) -> tuple[float, float, float]:
        a = s / self._k
        hx = self.radius * (math.cos(a) - 1.0)
        hy = self.radius * math.sin(a)
        hz = self._c * a
        m = self._mt
        return (
            m[0] * hx + m[1] * hy + m[2] * hz,
            m[3] * hx + m[4] * hy + m[5] * hz,
            m[6] * hx + m[7] * hy + m[8] * hz,
        )

    def rot(self, s: float) -> np.ndarray:
        a = s / self._k
        r, c, k = self.radius, self._c, self._k
        t = np.array([-r / k * math.sin(a), r / k * math.cos(a), c / k])
        n = np.array([-math.cos(a), -math.sin(a), 0.0])
        b = np.cross(t, n)
        # the start x axis has angle -bend_plane in the (N, B) plane; a parallel-transported
        # normal vector turns by -torsion * s relative to the Frenet frame
        ang = -self.bend_plane - self.torsion * s
        x = math.cos(ang) * n + math.sin(ang) * b
        y = np.cross(t, x)
        return self._m @ np.column_stack([x, y, t])


class _Sampled(_Piece):
    """A piece given by nodes at uniform arc length, cubic Hermite between nodes."""

    kind = "sampled"

    def __init__(
        self, points: np.ndarray, tangents: np.ndarray, curvature: np.ndarray, length: float
    ) -> None:
        self._p = np.ascontiguousarray(points, dtype=float)
        self._t = np.ascontiguousarray(tangents, dtype=float)
        self._k = np.asarray(curvature, dtype=float)
        self._n = len(points) - 1
        # nodes are equally spaced in arc length by construction; h is that spacing
        self.length = float(length)
        self._h = self.length / self._n
        self._pl = self._p.tolist()
        self._tl = self._t.tolist()
        frames = [np.eye(3)]
        for i in range(self._n):
            frames.append(_min_rotation(self._t[i], self._t[i + 1]) @ frames[-1])
        self._frames = np.array(frames)

    def _locate(self, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        x = np.clip(s / self._h, 0.0, self._n)
        i = np.minimum(x.astype(int), self._n - 1)
        return i, x - i

    def pos(self, s: np.ndarray) -> np.ndarray:
        i, t = self._locate(s)
        t2, t3 = t * t, t * t * t
        h00 = 2 * t3 - 3 * t2 + 1
        h10 = t3 - 2 * t2 + t
        h01 = -2 * t3 + 3 * t2
        h11 = t3 - t2
        h = self._h
        p, m = self._p, self._t
        return (
            h00[:, None] * p[i]
            + (h10 * h)[:, None] * m[i]
            + h01[:, None] * p[i + 1]
            + (h11 * h)[:, None] * m[i + 1]
        )

    def tan(self, s: np.ndarray) -> np.ndarray:
        i, t = self._locate(s)
        t2 = t * t
        d00 = 6 * t2 - 6 * t
        d10 = 3 * t2 - 4 * t + 1
        d01 = -6 * t2 + 6 * t
        d11 = 3 * t2 - 2 * t
        h = self._h
        p, m = self._p, self._t
        v = (
            (d00 / h)[:, None] * p[i]
            + d10[:, None] * m[i]
            + (d01 / h)[:, None] * p[i + 1]
            + d11[:, None] * m[i + 1]
        )
        return v / np.linalg.norm(v, axis=1, keepdims=True)

    def curv(self, s: np.ndarray) -> np.ndarray:
        i, t = self._locate(s)
        return (1.0 - t) * self._k[i] + t * self._k[i + 1]

    def pos1(self, s: float) -> tuple[float, float, float]:
        x = s / self._h
        if x < 0.0:
            x = 0.0
        elif x > self._n:
            x = float(self._n)
        i = min(int(x), self._n - 1)
        t = x - i
        t2 = t * t
        t3 = t2 * t
        a = 2 * t3 - 3 * t2 + 1
        b = (t3 - 2 * t2 + t) * self._h
        c = -2 * t3 + 3 * t2
        d = (t3 - t2) * self._h
        p0, p1, m0, m1 = self._pl[i], self._pl[i + 1], self._tl[i], self._tl[i + 1]
        return (
            a * p0[0] + b * m0[0] + c * p1[0] + d * m1[0],
            a * p0[1] + b * m0[1] + c * p1[1] + d * m1[1],
            a * p0[2] + b * m0[2] + c * p1[2] + d * m1[2],
        )

    def rot(self, s: float) -> np.ndarray:
        i = round(min(max(s / self._h, 0.0), self._n))
        t = self.tan(np.array([s]))[0]
        return _min_rotation(self._t[i], t) @ self._frames[i]


def _resample(func, dfunc, t_end: float, name: str) -> _Sampled:
    """Resample a smooth parametric curve r(t), t in [0, t_end], at uniform arc length.

    ``func`` and ``dfunc`` evaluate r and dr/dt on arrays of t; curvature is
    |r' x r''| / |r'|^3 with r'' from a finite difference of r'.
    """
    fine = np.linspace(0.0, t_end, 20001)
    speed = np.linalg.norm(dfunc(fine), axis=1)
    if np.any(speed <= 0.0):
        raise PathKinkError(f"{name}: the curve stops (zero speed) somewhere, cannot param by arc")
    cum = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(fine))])
    length = float(cum[-1])
    n = max(8, math.ceil(length / _NODE_SPACING))
    s_nodes = np.linspace(0.0, length, n + 1)
    t_nodes = np.interp(s_nodes, cum, fine)
    pts = func(t_nodes)
    d1 = dfunc(t_nodes)
    tan = d1 / np.linalg.norm(d1, axis=1, keepdims=True)
    eps = 1e-6 * t_end
    d2 = (dfunc(np.minimum(t_nodes + eps, t_end)) - dfunc(np.maximum(t_nodes - eps, 0.0))) / (
        np.minimum(t_nodes + eps, t_end) - np.maximum(t_nodes - eps, 0.0)
    )[:, None]
    curv = np.linalg.norm(np.cross(d1, d2), axis=1) / np.linalg.norm(d1, axis=1) ** 3
    return _Sampled(pts, tan, curv, length)


# ----------------------------------------------------------------------------------------------
# the path


@dataclass(frozen=True)
class _Placed:
    start: float
    piece: _Piece
    rot: np.ndarray
    origin: np.ndarray
    rot_t: tuple[float, ...]
    origin_t: tuple[float, float, float]


class Path:
    """An arc-length parametrised curve from E, tangent to +z, extended straight at both ends.

    Build paths with :func:`straight`, :func:`arc`, :func:`helix`, :func:`spline`,
    :func:`from_points` and :func:`join` rather than calling this constructor.
    """

    def __init__(self, pieces: Sequence[_Piece], name: str = "path") -> None:
        if not pieces:
            raise PathError("path: expected at least one piece, got none")
        placed: list[_Placed] = []
        rot = np.eye(3)
        origin = np.zeros(3)
        start = 0.0
        for piece in pieces:
            placed.append(
                _Placed(
                    start,
                    piece,
                    rot.copy(),
                    origin.copy(),
                    tuple(float(v) for v in rot.ravel()),
                    (float(origin[0]), float(origin[1]), float(origin[2])),
                )
            )
            end_p = piece.pos(np.array([piece.length]))[0]
            origin = origin + rot @ end_p
            rot = rot @ piece.rot(piece.length)
            start += piece.length
        self.name = name
        self._placed = tuple(placed)
        self._starts = [p.start for p in placed]
        self.length = float(start)
        self._end_point = origin
        self._end_rot = rot
        self._end_t = rot[:, 2].copy()
        self._tree: cKDTree | None = None
        self._poly: np.ndarray | None = None
        self._poly_s: np.ndarray | None = None

    # -- basic queries --------------------------------------------------------------------------

    @property
    def pieces(self) -> tuple[_Piece, ...]:
        """The pieces in order (each in its own local frame)."""
        return tuple(p.piece for p in self._placed)

    @property
    def end_point(self) -> np.ndarray:
        """C(length)."""
        return self._end_point.copy()

    @property
    def end_tangent(self) -> np.ndarray:
        """Tangent at the end of the path."""
        return self._end_t.copy()

    def __repr__(self) -> str:
        kinds = "+".join(p.piece.kind for p in self._placed)
        return f"Path({self.name!r}, length={self.length:.6g} m, pieces={kinds})"

    def _split(self, u: np.ndarray) -> list[tuple[np.ndarray, int]]:
        idx = np.searchsorted(self._starts, u, side="right") - 1
        idx = np.clip(idx, 0, len(self._placed) - 1)
        inside = (u >= 0.0) & (u <= self.length)
        out = []
        for j in range(len(self._placed)):
            sel = np.nonzero(inside & (idx == j))[0]
            if sel.size:
                out.append((sel, j))
        return out

    def points(self, u: np.ndarray | Sequence[float]) -> np.ndarray:
        """Points of the extended path at arc lengths u, ``(m, 3)``."""
        uu = np.atleast_1d(np.asarray(u, dtype=float)).ravel()
        out = np.zeros((uu.size, 3))
        before = uu < 0.0
        out[before, 2] = uu[before]
        after = uu > self.length
        if np.any(after):
            out[after] = self._end_point + (uu[after] - self.length)[:, None] * self._end_t
        for sel, j in self._split(uu):
            pl = self._placed[j]
            out[sel] = pl.piece.pos(uu[sel] - pl.start) @ pl.rot.T + pl.origin
        return out

    def point(self, u: float) -> np.ndarray:
        """One point of the extended path, ``(3,)``."""
        return self.points([u])[0]

    def tangents(self, u: np.ndarray | Sequence[float]) -> np.ndarray:
        """Unit tangents of the extended path, ``(m, 3)``."""
        uu = np.atleast_1d(np.asarray(u, dtype=float)).ravel()
        out = np.zeros((uu.size, 3))
        out[uu < 0.0, 2] = 1.0
        out[uu > self.length] = self._end_t
        for sel, j in self._split(uu):
            pl = self._placed[j]
            out[sel] = pl.piece.tan(uu[sel] - pl.start) @ pl.rot.T
        return out

    def tangent(self, u: float) -> np.ndarray:
        """Unit tangent at one arc length, ``(3,)``."""
        return self.tangents([u])[0]

    def curvature(self, u: np.ndarray | float) -> np.ndarray | float:
        """Curvature (1/m) at u; 0 on the straight extensions. Scalar in, scalar out."""
        scalar = np.ndim(u) == 0
        uu = np.atleast_1d(np.asarray(u, dtype=float)).ravel()
        out = np.zeros(uu.size)
        for sel, j in self._split(uu):
            pl = self._placed[j]
            out[sel] = pl.piece.curv(uu[sel] - pl.start)
        return float(out[0]) if scalar else out

    def frame(self, u: float) -> np.ndarray:
        """Rotation-minimising frame at u as a 4x4 transform (z = tangent), twist-free from E."""
        u = float(u)
        t = np.eye(4)
        if u < 0.0:
            t[2, 3] = u
            return t
        if u > self.length:
            t[:3, :3] = self._end_rot
            t[:3, 3] = self._end_point + (u - self.length) * self._end_t
            return t
        j = min(bisect.bisect_right(self._starts, u) - 1, len(self._placed) - 1)
        pl = self._placed[j]
        t[:3, :3] = pl.rot @ pl.piece.rot(u - pl.start)
        t[:3, 3] = self.point(u)
        return t

    def point_xyz(self, u: float) -> tuple[float, float, float]:
        """One point of the extended path as a tuple, in scalar code (for inner solver loops)."""
        if u <= 0.0:
            return (0.0, 0.0, u)
        if u >= self.length:
            e, t, du = self._end_point, self._end_t, u - self.length
            return (e[0] + du * t[0], e[1] + du * t[1], e[2] + du * t[2])
        j = bisect.bisect_right(self._starts, u) - 1
        pl = self._placed[j]
        x, y, z = pl.piece.pos1(u - pl.start)
        r, o = pl.rot_t, pl.origin_t
        return (
            o[0] + r[0] * x + r[1] * y + r[2] * z,
            o[1] + r[3] * x + r[4] * y + r[5] * z,
            o[2] + r[6] * x + r[7] * y + r[8] * z,
        )

    # -- closest point (SPEC 7.2) ---------------------------------------------------------------

    def _polyline(self) -> tuple[np.ndarray, np.ndarray, cKDTree]:
        if self._tree is None:
            n = max(2, math.ceil(self.length * POLYLINE_DENSITY))
            s = np.linspace(0.0, self.length, n + 1)
            self._poly_s = s
            self._poly = self.points(s)
            self._tree = cKDTree(self._poly)
        assert self._poly is not None and self._poly_s is not None
        return self._poly_s, self._poly, self._tree

    def _poly_project(self, x: np.ndarray, near: int = 3) -> tuple[np.ndarray, ...]:
        """Projection onto the dense polyline of [0, length]: s, foot point, chord unit, dist.

        The chords next to the ``near`` nearest vertices are tried (more guards against a curve
        that comes back close to itself)."""
        ps, poly, tree = self._polyline()
        nv = len(poly)
        k = min(near, nv)
        _, idx = tree.query(x, k=k)
        idx = np.asarray(idx).reshape(len(x), k)
        # chord starts: the chords on both sides of each near vertex (never past the last one)
        a = np.clip(np.concatenate([idx - 1, idx], axis=1), 0, nv - 2)
        b = a + 1
        pa, pb = poly[a], poly[b]
        ab = pb - pa
        L2 = np.einsum("mkj,mkj->mk", ab, ab)
        rel = x[:, None, :] - pa
        lam = np.clip(np.einsum("mkj,mkj->mk", rel, ab) / np.where(L2 > 0, L2, 1.0), 0.0, 1.0)
        proj = pa + lam[..., None] * ab
        diff = x[:, None, :] - proj
        d2 = np.einsum("mkj,mkj->mk", diff, diff)
        best = np.argmin(d2, axis=1)
        rows = np.arange(len(x))
        ia, ib, lb = a[rows, best], b[rows, best], lam[rows, best]
        s = ps[ia] + lb * (ps[ib] - ps[ia])
        chord = ab[rows, best]
        tan = chord / np.linalg.norm(chord, axis=1, keepdims=True)
        return s, proj[rows, best], tan, np.sqrt(d2[rows, best])

    def _extend(
        self, x: np.ndarray, s: np.ndarray, foot: np.ndarray, tan: np.ndarray, dist: np.ndarray
    ) -> tuple[np.ndarray, ...]:
        """Replace the result by the straight extensions (axis before E, ray past the end)."""
        ub = np.minimum(x[:, 2], 0.0)
        db = np.sqrt(x[:, 0] ** 2 + x[:, 1] ** 2 + (x[:, 2] - ub) ** 2)
        ua = np.maximum((x - self._end_point) @ self._end_t, 0.0)
        foot_a = self._end_point + ua[:, None] * self._end_t
        da = np.linalg.norm(x - foot_a, axis=1)
        use_b = (db < dist) & (ub < 0.0)
        use_a = (da < np.where(use_b, db, dist)) & (ua > 0.0)
        foot_b = np.zeros_like(x)
        foot_b[:, 2] = ub
        s = np.where(use_b, ub, np.where(use_a, self.length + ua, s))
        dist = np.where(use_b, db, np.where(use_a, da, dist))
        foot = np.where(use_b[:, None], foot_b, np.where(use_a[:, None], foot_a, foot))
        tan = np.where(use_b[:, None], [0.0, 0.0, 1.0], np.where(use_a[:, None], self._end_t, tan))
        return s, foot, tan, dist

    @staticmethod
    def _as_points(points: object) -> np.ndarray:
        x = np.asarray(points, dtype=float)
        if x.shape[-1:] != (3,):
            raise InputError(f"points: expected shape (m, 3), got {x.shape}")
        return x.reshape(-1, 3)

    def project(
        self, points: np.ndarray | Sequence[Sequence[float]], extended: bool = True
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Fast closest points on the dense polyline, for solvers that call it in a loop.

        Like :meth:`closest` without the refinement onto the exact curve (the polyline of
        5000 samples/m lies within kappa h^2 / 8 < 1e-7 m of the curve for kappa < 25 1/m).
        Returns ``s, foot, tangent, dist``: parameter, closest point ``(m, 3)``, unit tangent
        ``(m, 3)`` there and distance.
        """
        x = self._as_points(points)
        out = self._poly_project(x, near=2)
        return self._extend(x, *out) if extended else out

    def closest(
        self, points: np.ndarray | Sequence[Sequence[float]], extended: bool = True
    ) -> tuple[np.ndarray, np.ndarray]:
        """Closest point parameter s and distance for many points at once (SPEC 7.2).

        Dense polyline (5000 samples/m), the few nearest vertices from a KD-tree, exact projection
        onto the chords next to them, then two Gauss-Newton steps onto the exact curve. With
        ``extended`` the straight extensions before E (the axis) and past the end count as part
        of the curve (exact projection onto those rays); otherwise s is kept in [0, length].

        Args:
            points: ``(m, 3)`` or ``(3,)``.
        Returns:
            ``s, dist``, each ``(m,)``.
        """
        x = self._as_points(points)
        s, _, _, _ = self._poly_project(x)
        # two Gauss-Newton steps onto the exact curve (kept only where they get closer)
        c = self.points(s)
        dist = np.linalg.norm(x - c, axis=1)
        for _ in range(2):
            s_new = np.clip(s + np.einsum("mj,mj->m", x - c, self.tangents(s)), 0.0, self.length)
            c_new = self.points(s_new)
            d_new = np.linalg.norm(x - c_new, axis=1)
            better = d_new < dist
            s = np.where(better, s_new, s)
            c = np.where(better[:, None], c_new, c)
            dist = np.where(better, d_new, dist)
        if extended:
            s, _, _, dist = self._extend(x, s, c, np.zeros_like(x), dist)
        return s, dist

    def distance(
        self, points: np.ndarray | Sequence[Sequence[float]], extended: bool = True
    ) -> np.ndarray:
        """Distance of many points to the (extended) path, ``(m,)``."""
        return self.closest(points, extended)[1]

    # -- validation -----------------------------------------------------------------------------

    def max_curvature(self) -> tuple[float, float]:
        """Largest curvature (1/m) and the arc length u (m) where it first occurs."""
        n = max(2, math.ceil(self.length / 0.0005))
        u = np.linspace(0.0, self.length, n + 1)
        k = np.asarray(self.curvature(u))
        i = int(np.argmax(k))
        return float(k[i]), float(u[i])

    def check(self, design: ArmDesign | None = None) -> None:
        """Raise :class:`PathCurvatureError` if the head of ``design`` cannot follow the path.

        The head (the most distal segment, length L_head) can bend at most theta_max, so the path
        curvature must stay at or below theta_max / L_head (SPEC 6.1, 6.8). The error names the
        first arc length u where the path bends tighter.
        """
        design = design or ArmDesign()
        limit = design.theta_max / design.segment_lengths[-1]
        n = max(2, math.ceil(self.length / 0.0005))
        u = np.linspace(0.0, self.length, n + 1)
        k = np.asarray(self.curvature(u))
        bad = np.nonzero(k > limit * (1.0 + 1e-9))[0]
        if bad.size:
            i = int(bad[0])
            raise PathCurvatureError(
                f"{self.name}: curvature {k[i]:.4g} 1/m at u = {u[i]:.4f} m (radius "
                f"{1.0 / k[i]:.4g} m) is tighter than the head can follow: at most theta_max / "
                f"L_head = {limit:.4g} 1/m (radius {1.0 / limit:.4g} m)",
                u=float(u[i]),
            )


# ----------------------------------------------------------------------------------------------
# constructors


def straight(length: float) -> Path:
    """A straight line of ``length`` (m) along the current tangent."""
    length = _finite("straight.length", length, positive=True)
    return Path([_Straight(length)], name=f"straight({length:g})")


def arc(radius: float, angle: float, bend_plane: float = 0.0) -> Path:
    """A circular arc of ``radius`` (m) turning by ``angle`` (rad) in plane ``bend_plane`` (rad).

    ``bend_plane`` is measured like a segment's phi: from the x axis of the frame the arc starts
    in, positive about its tangent. Arc length = radius * angle.
    """
    radius = _finite("arc.radius", radius, positive=True)
    angle = _finite("arc.angle", angle, positive=True)
    bend_plane = _finite("arc.bend_plane", bend_plane)
    if angle >= 2.0 * math.pi:
        raise PathError(f"arc.angle: expected a value in (0, 2 pi) rad, got {angle!r}")
    return Path([_Arc(radius, angle, bend_plane)], name=f"arc(R={radius:g})")


def helix(
    radius: float,
    pitch: float,
    turns: float | None = None,
    *,
    length: float | None = None,
    bend_plane: float = 0.0,
) -> Path:
    """A circular helix that starts tangent to the current tangent (its axis is tilted).

    Args:
        radius: helix radius r (m) about its own axis.
        pitch: rise per turn along the helix axis (m); negative gives a left-handed helix; 0 is a
            circle.
        turns: number of turns (one turn is an arc length 2 pi sqrt(r^2 + c^2), c = pitch / 2 pi).
        length: arc length instead of ``turns`` (give exactly one).
        bend_plane: direction (rad, like phi) towards the helix axis at the start.

    The helix has constant curvature r / (r^2 + c^2) and torsion c / (r^2 + c^2); its axis is
    tilted from the start tangent by atan(r / c) towards ``bend_plane``.
    """
    radius = _finite("helix.radius", radius, positive=True)
    pitch = _finite("helix.pitch", pitch)
    bend_plane = _finite("helix.bend_plane", bend_plane)
    k = math.hypot(radius, pitch / (2.0 * math.pi))
    if (turns is None) == (length is None):
        raise PathError("helix: expected exactly one of turns or length")
    if turns is not None:
        turns = _finite("helix.turns", turns, positive=True)
        arc_len = 2.0 * math.pi * k * turns
    else:
        arc_len = _finite("helix.length", length, positive=True)
    return Path([_Helix(radius, pitch, arc_len, bend_plane)], name=f"helix(r={radius:g})")


def join(*pieces: Path) -> Path:
    """Concatenate paths: each continues from the end frame of the one before, without twist."""
    if not pieces:
        raise PathError("join: expected at least one path")
    out: list[_Piece] = []
    names = []
    for i, p in enumerate(pieces):
        if not isinstance(p, Path):
            raise PathError(f"join: argument {i} must be a softsim.paths.Path, got {p!r}")
        out.extend(p.pieces)
        names.append(p.name)
    return Path(out, name=" + ".join(names))


def _waypoint_array(name: str, waypoints: object, minimum: int) -> np.ndarray:
    try:
        w = np.asarray(waypoints, dtype=float)
    except (TypeError, ValueError):
        raise PathError(f"{name}: expected an (m, 3) array of points in metres") from None
    if w.ndim != 2 or w.shape[1] != 3 or len(w) < minimum:
        raise PathError(
            f"{name}: expected an (m, 3) array with m >= {minimum}, got shape {w.shape}"
        )
    if not np.all(np.isfinite(w)):
        raise PathError(f"{name}: expected finite coordinates, got a NaN or infinity")
    off = float(np.linalg.norm(w[0]))
    if off > START_TOLERANCE:
        raise PathOffAxisError(
            f"{name}: the path must start at the entry point E = (0, 0, 0); the first point "
            f"{w[0].tolist()} is {off * 1e3:.3g} mm away (u = 0 m)",
            u=0.0,
        )
    gaps = np.linalg.norm(np.diff(w, axis=0), axis=1)
    if np.any(gaps < 1e-9):
        i = int(np.argmax(gaps < 1e-9))
        raise PathError(f"{name}: points {i} and {i + 1} coincide; expected distinct points")
    return w


def spline(
    waypoints: np.ndarray | Sequence[Sequence[float]],
    end_tangent: Sequence[float] | None = None,
) -> Path:
    """A smooth (C2 cubic) curve through waypoints, resampled by arc length.

    The first waypoint must be E = (0, 0, 0); the curve leaves it tangent to +z (clamped start).
    The end is natural (zero second derivative) unless ``end_tangent`` is given. Parametrised by
    chord length, then resampled at 1 mm arc-length nodes with cubic Hermite between nodes.
    """
    w = _waypoint_array("spline.waypoints", waypoints, 2)
    t = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(w, axis=0), axis=1))])
    if end_tangent is None:
        end_bc: tuple = (2, np.zeros(3))
    else:
        et = np.asarray(end_tangent, dtype=float)
        if et.shape != (3,) or not np.all(np.isfinite(et)) or np.linalg.norm(et) == 0:
            raise PathError(f"spline.end_tangent: expected a non-zero 3-vector, got {end_tangent}")
        end_bc = (1, et / np.linalg.norm(et))
    cs = CubicSpline(t, w, bc_type=((1, np.array([0.0, 0.0, 1.0])), end_bc))
    dcs = cs.derivative()
    piece = _resample(cs, dcs, float(t[-1]), "spline")
    return Path([piece], name=f"spline({len(w)} points)")


def from_points(
    points: np.ndarray | Sequence[Sequence[float]], kink_angle: float = math.radians(10.0)
) -> Path:
    """A path through densely sampled points (e.g. from a planner), without smoothing.

    The samples are interpolated by a Catmull-Rom-like cubic (chord-length tangents) and
    resampled by arc length. The first point must be E and the first chord must leave E along
    +z; a turn of more than ``kink_angle`` (rad) between successive chords (or between the axis
    and the first chord) is a tangent discontinuity and is refused with its arc length u.
    Sample smooth curves densely enough that every chord turns by less than ``kink_angle``.
    """
    w = _waypoint_array("from_points.points", points, 2)
    kink_angle = _finite("from_points.kink_angle", kink_angle, positive=True)
    chords = np.diff(w, axis=0)
    lens = np.linalg.norm(chords, axis=1)
    dirs = chords / lens[:, None]
    cum = np.concatenate([[0.0], np.cumsum(lens)])
    prev = np.vstack([[0.0, 0.0, 1.0], dirs[:-1]])
    turn = np.arccos(np.clip(np.einsum("ij,ij->i", prev, dirs), -1.0, 1.0))
    bad = np.nonzero(turn > kink_angle)[0]
    if bad.size:
        i = int(bad[0])
        where = "the axis and the first chord (the path leaves E off the insertion axis)"
        if i:
            where = f"chords {i - 1} and {i}"
        cls = PathOffAxisError if i == 0 else PathKinkError
        raise cls(
            f"from_points: the path turns by {math.degrees(turn[i]):.3g} deg between {where} at "
            f"u = {cum[i]:.4f} m, more than kink_angle = {math.degrees(kink_angle):.3g} deg "
            f"(a tangent discontinuity)",
            u=float(cum[i]),
        )
    # tangents: +z at E, chord-length weighted central differences inside, last chord at the end
    tan = np.empty_like(w)
    tan[0] = (0.0, 0.0, 1.0)
    tan[-1] = dirs[-1]
    if len(w) > 2:
        a, b = lens[:-1, None], lens[1:, None]
        tan[1:-1] = (dirs[:-1] * b + dirs[1:] * a) / (a + b)
    tan /= np.linalg.norm(tan, axis=1, keepdims=True)

    def func(t: np.ndarray) -> np.ndarray:
        return _hermite_chain(w, tan, cum, t, 0)

    def dfunc(t: np.ndarray) -> np.ndarray:
        return _hermite_chain(w, tan, cum, t, 1)

    piece = _resample(func, dfunc, float(cum[-1]), "from_points")
    return Path([piece], name=f"points({len(w)})")


def _hermite_chain(
    p: np.ndarray, m: np.ndarray, knots: np.ndarray, t: np.ndarray, order: int
) -> np.ndarray:
    """Cubic Hermite through p with unit tangents m at chord-length knots (value or derivative)."""
    i = np.clip(np.searchsorted(knots, t, side="right") - 1, 0, len(knots) - 2)
    h = knots[i + 1] - knots[i]
    x = ((t - knots[i]) / h)[:, None]
    hh = h[:, None]
    if order == 0:
        b = (2 * x**3 - 3 * x**2 + 1, x**3 - 2 * x**2 + x, -2 * x**3 + 3 * x**2, x**3 - x**2)
        return b[0] * p[i] + b[1] * hh * m[i] + b[2] * p[i + 1] + b[3] * hh * m[i + 1]
    b = (6 * x**2 - 6 * x, 3 * x**2 - 4 * x + 1, -6 * x**2 + 6 * x, 3 * x**2 - 2 * x)
    return b[0] / hh * p[i] + b[1] * m[i] + b[2] / hh * p[i + 1] + b[3] * m[i + 1]
