"""Overlay geometry drawn into a MuJoCo scene: reference path, targets, planned-body ghost, trace.

Everything here appends ``mjvGeom`` entries to an ``MjvScene`` after ``mjv_updateScene`` (through
``mjv_initGeom`` and ``mjv_connector``), never past ``scene.maxgeom``. Positions are in the world
frame, metres. Polylines are drawn as 1-pixel-scaled GL lines (cheap for the CPU rasteriser); the
ghost is a translucent tube of cylinders, the targets small spheres.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

#: The overlay kinds a caller can switch on or off.
OVERLAY_KINDS = ("path", "targets", "ghost", "trace", "text")


@dataclass(frozen=True)
class OverlayStyle:
    """Colours (RGBA, 0..1) and sizes of the overlays, chosen far from the scene's own colours
    (grey floor, blue-grey discs, light-blue translucent pipe, white enclosure): magenta path,
    orange targets, green ghost, yellow trace."""

    path_rgba: tuple[float, float, float, float] = (1.0, 0.1, 0.9, 1.0)
    target_rgba: tuple[float, float, float, float] = (1.0, 0.5, 0.0, 1.0)
    ghost_rgba: tuple[float, float, float, float] = (0.25, 1.0, 0.3, 0.3)
    trace_rgba: tuple[float, float, float, float] = (1.0, 0.9, 0.0, 1.0)
    target_radius: float = 0.005
    line_width_px: float = 2.0


def simplify_indices(
    points: np.ndarray, tolerance: float = 2e-4, max_points: int = 256
) -> np.ndarray:
    """Indices of the points to keep so that no dropped point lies farther than ``tolerance`` (m)
    from the kept polyline (Ramer-Douglas-Peucker), thinned evenly to at most ``max_points``
    (the ends are always kept). Non-finite points are never kept."""
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    finite = np.nonzero(np.all(np.isfinite(pts), axis=1))[0]
    pts = pts[finite]
    if len(pts) <= 2:
        return finite
    keep = np.zeros(len(pts), dtype=bool)
    keep[[0, -1]] = True
    stack = [(0, len(pts) - 1)]
    while stack:
        i, j = stack.pop()
        if j <= i + 1:
            continue
        a, b = pts[i], pts[j]
        seg = b - a
        length2 = float(seg @ seg)
        rel = pts[i + 1 : j] - a
        if length2 > 0.0:
            t = np.clip(rel @ seg / length2, 0.0, 1.0)
            dist = np.linalg.norm(rel - t[:, None] * seg, axis=1)
        else:
            dist = np.linalg.norm(rel, axis=1)
        k = int(np.argmax(dist))
        if dist[k] > tolerance:
            m = i + 1 + k
            keep[m] = True
            stack.extend(((i, m), (m, j)))
    out = np.nonzero(keep)[0]
    if len(out) > max_points:
        out = out[np.unique(np.linspace(0, len(out) - 1, max_points).round().astype(int))]
    return finite[out]


def simplify_polyline(
    points: np.ndarray, tolerance: float = 2e-4, max_points: int = 256
) -> np.ndarray:
    """The polyline through the points :func:`simplify_indices` keeps.

    A path sampled every few millimetres becomes a few dozen segments without moving its corners,
    which keeps the overlay's cost per frame low.
    """
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    return pts[simplify_indices(pts, tolerance, max_points)]


class OverlayDrawer:
    """Appends overlay geoms to a scene, reusing scratch arrays (no allocation per geom)."""

    def __init__(self, style: OverlayStyle | None = None) -> None:
        self.style = style or OverlayStyle()
        self._zero3 = np.zeros(3)
        self._eye = np.eye(3).ravel()
        self._size = np.zeros(3)
        self._a = np.zeros(3)
        self._b = np.zeros(3)
        self._rgba = {
            "path": np.array(self.style.path_rgba, dtype=np.float32),
            "targets": np.array(self.style.target_rgba, dtype=np.float32),
            "ghost": np.array(self.style.ghost_rgba, dtype=np.float32),
            "trace": np.array(self.style.trace_rgba, dtype=np.float32),
        }
        self.dropped = 0

    def _next(self, scene: mujoco.MjvScene) -> mujoco.MjvGeom | None:
        if scene.ngeom >= scene.maxgeom:
            self.dropped += 1
            return None
        return scene.geoms[scene.ngeom]

    def polyline(
        self,
        scene: mujoco.MjvScene,
        points: np.ndarray,
        kind: str,
        width_px: float,
        rgba: np.ndarray | None = None,
    ) -> int:
        """Connect consecutive points with GL lines ``width_px`` wide in the colour of ``kind``
        (or ``rgba``, float32); returns geoms added."""
        rgba = self._rgba[kind] if rgba is None else rgba
        return self._connectors(scene, points, mujoco.mjtGeom.mjGEOM_LINE, width_px, rgba, 1.0)

    def _connectors(
        self,
        scene: mujoco.MjvScene,
        points: np.ndarray,
        kind: mujoco.mjtGeom,
        width: float,
        rgba: np.ndarray,
        emission: float | None,
    ) -> int:
        """One ``kind`` geom of ``width`` between each pair of consecutive points; geoms added."""
        added = 0
        for k in range(len(points) - 1):
            geom = self._next(scene)
            if geom is None:
                break
            mujoco.mjv_initGeom(geom, kind, self._size, self._zero3, self._eye, rgba)
            self._a[:] = points[k]
            self._b[:] = points[k + 1]
            mujoco.mjv_connector(geom, kind, width, self._a, self._b)
            if emission is not None:
                geom.emission = emission
            scene.ngeom += 1
            added += 1
        return added

    def spheres(self, scene: mujoco.MjvScene, centres: np.ndarray, kind: str, radius: float) -> int:
        """One sphere of ``radius`` (m) per centre; returns geoms added."""
        rgba = self._rgba[kind]
        self._size[:] = radius
        added = 0
        for centre in centres:
            geom = self._next(scene)
            if geom is None:
                break
            self._a[:] = centre
            mujoco.mjv_initGeom(
                geom, mujoco.mjtGeom.mjGEOM_SPHERE, self._size, self._a, self._eye, rgba
            )
            geom.emission = 0.6
            scene.ngeom += 1
            added += 1
        self._size[:] = 0.0
        return added

    def tube(self, scene: mujoco.MjvScene, points: np.ndarray, kind: str, radius: float) -> int:
        """A tube of ``radius`` (m) along consecutive points (the ghost body): cylinders, which
        meet without the doubled transparency overlapping capsule caps would show; geoms added."""
        rgba = self._rgba[kind]
        return self._connectors(scene, points, mujoco.mjtGeom.mjGEOM_CYLINDER, radius, rgba, None)
