"""One reusable off-screen renderer: a GL context, a scene and a frame buffer for every frame.

:class:`FrameRenderer` turns an ``MjData`` (positions already computed) plus the overlays of that
instant into an RGB frame. It renders one or two viewports into the same off-screen buffer and
reads the pixels once, so the side-by-side layout costs one scene update and two rasterisations.
Defaults favour speed on a CPU rasteriser: no multisampling, no shadows, no reflections.
"""

from __future__ import annotations

import copy
from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from softsim.errors import InputError
from softsim.render import gl
from softsim.render.overlays import OverlayDrawer, OverlayStyle, simplify_indices

TRACK_CAMERA = "track"
TIP_CAMERA = "tip"
LAYOUTS = ("single", "side-by-side")
QUALITIES = ("fast", "good")
FAST_SLICES = 12
"""Slices of round geoms in the ``fast`` preset (MuJoCo's default is 28)."""
FAST_STACKS = 8
"""Stacks of capsules and spheres in the ``fast`` preset (MuJoCo's default is 16)."""
TENDON_TOLERANCE = 3e-4
"""Tendon chords within this distance (m) of a longer line are merged into it (fast preset)."""


class UnknownCameraError(InputError):
    """A camera name that the scene does not have; the message lists the known ones."""


@dataclass(frozen=True)
class FrameOverlays:
    """What to draw over the scene at one instant (world frame, metres; ``None`` = not drawn)."""

    path: np.ndarray | None = None
    targets: np.ndarray | None = None
    trace: np.ndarray | None = None
    ghost: np.ndarray | None = None
    ghost_radius: float = 0.0125
    text: str | None = None
    legend: bool = True


def _dimension(name: str, value: object) -> int:
    if (
        isinstance(value, bool)
        or not isinstance(value, int | np.integer)
        or not 16 <= value <= 8192
    ):
        raise InputError(f"{name}: expected a whole number of pixels in 16..8192, got {value!r}")
    return int(value)


def _font_scale(height: int) -> int:
    """MuJoCo font scale (50..300 in steps of 50) that keeps text near 1/30 of the frame height."""
    return int(min(300, max(50, 50 * round(height / 480 * 100 / 50))))


class FrameRenderer:
    """Off-screen renderer of one model at a fixed size, reused for every frame.

    Args:
        model: the compiled model; the renderer keeps a copy whose off-screen buffer, sampling
            and tessellation it sets (the caller's model is left as it is).
        width, height: frame size in pixels.
        quality: ``"fast"`` (no multisampling, no shadows, no reflections, round geoms with 12
            slices; the CPU default) or ``"good"`` (4x multisampling, shadows with a 2048 map,
            reflections, the model's own tessellation).
        shadows, multisamples: override the quality preset's choice.
        style: overlay colours and sizes.
        tendon_lines: draw tendons as GL lines instead of MuJoCo's capsules (default: in the
            fast preset).
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        width: int = 640,
        height: int = 480,
        *,
        quality: str = "fast",
        shadows: bool | None = None,
        multisamples: int | None = None,
        style: OverlayStyle | None = None,
        tendon_lines: bool | None = None,
        max_geom: int = 6000,
    ) -> None:
        self.width = _dimension("width", width)
        self.height = _dimension("height", height)
        if quality not in QUALITIES:
            raise InputError(f"quality: expected one of {', '.join(QUALITIES)}, got {quality!r}")
        good = quality == "good"
        self.shadows = good if shadows is None else bool(shadows)
        self.reflections = good
        samples = (4 if good else 0) if multisamples is None else int(multisamples)
        if samples not in (0, 2, 4, 8, 16):
            raise InputError(f"multisamples: expected 0, 2, 4, 8 or 16, got {multisamples!r}")
        # a private copy: the buffer size and quality settings below must not leak into the
        # caller's model (MjData of the original works with it: same sizes)
        self.model = model = copy.copy(model)
        vis = model.vis
        vis.global_.offwidth = max(int(vis.global_.offwidth), self.width)
        vis.global_.offheight = max(int(vis.global_.offheight), self.height)
        vis.quality.offsamples = samples
        if self.shadows:
            vis.quality.shadowsize = 2048
        if not good:
            # coarser tessellation of cylinders, capsules and spheres: the software rasteriser's
            # cost is mostly triangles, and at video sizes a 12-sided disc looks round
            vis.quality.numslices = min(int(vis.quality.numslices), FAST_SLICES)
            vis.quality.numstacks = min(int(vis.quality.numstacks), FAST_STACKS)
        self.backend = gl.check_backend_name()
        self._gl = gl.create_context(self.width, self.height, self.backend)
        try:
            self._con = mujoco.MjrContext(model, _font_scale(self.height))
            mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._con)
        except Exception as exc:
            self._gl.free()
            raise gl.failure(self.backend, exc) from exc
        self.scene = mujoco.MjvScene(model, maxgeom=max(max_geom, 2 * model.ngeom + 500))
        self.option = mujoco.MjvOption()
        self._pert = mujoco.MjvPerturb()
        self._rgb = np.empty((self.height, self.width, 3), dtype=np.uint8)
        self._frame = np.empty_like(self._rgb)
        self._full = mujoco.MjrRect(0, 0, self.width, self.height)
        self._halves = (
            mujoco.MjrRect(0, 0, self.width // 2, self.height),
            mujoco.MjrRect(self.width // 2, 0, self.width - self.width // 2, self.height),
        )
        self.drawer = OverlayDrawer(style)
        self._line_px = max(1.0, self.drawer.style.line_width_px * self.height / 480)
        # tendons: MuJoCo draws each chord between two discs as a capsule, hundreds of them,
        # the largest cost of a frame on a CPU rasteriser; the fast preset draws GL lines
        self.tendon_lines = not good and model.ntendon > 0 if tendon_lines is None else tendon_lines
        if self.tendon_lines:
            self.option.flags[mujoco.mjtVisFlag.mjVIS_TENDON] = 0
        self._tendon_rgba = np.asarray(model.tendon_rgba, dtype=np.float32).copy()
        self._tendon_px = max(1.0, self.height / 480)
        self._tip_site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, "tip")
        self._cameras: dict[str, mujoco.MjvCamera] = {}
        for cam_id in range(model.ncam):
            cam = mujoco.MjvCamera()
            cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
            cam.fixedcamid = cam_id
            self._cameras[mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_CAMERA, cam_id)] = cam
        track = mujoco.MjvCamera()
        mujoco.mjv_defaultFreeCamera(model, track)
        track.distance = 0.45
        track.azimuth = 150.0
        track.elevation = -20.0
        self._cameras.setdefault(TRACK_CAMERA, track)
        self.overlay_geoms = 0

    # cameras ---------------------------------------------------------------------------------
    @property
    def camera_names(self) -> list[str]:
        """Cameras this renderer knows: the model's named cameras and the tracking camera."""
        return list(self._cameras)

    def camera(self, name: str) -> mujoco.MjvCamera:
        """The camera called ``name``, or an error that lists the known ones."""
        try:
            return self._cameras[name]
        except KeyError:
            raise UnknownCameraError(
                f"camera: unknown camera {name!r}; known cameras: {', '.join(self.camera_names)}"
            ) from None

    def views(self, camera: str, layout: str) -> list[str]:
        """Camera names per viewport for a layout (``single``: one; ``side-by-side``: an
        external view on the left and the tip camera on the right)."""
        if layout not in LAYOUTS:
            raise InputError(f"layout: expected one of {', '.join(LAYOUTS)}, got {layout!r}")
        self.camera(camera)
        if layout == "single":
            return [camera]
        self.camera(TIP_CAMERA)
        external = (
            camera
            if camera != TIP_CAMERA
            else next((c for c in self._cameras if c != TIP_CAMERA), TRACK_CAMERA)
        )
        return [external, TIP_CAMERA]

    # rendering -------------------------------------------------------------------------------
    def render(
        self, data: mujoco.MjData, views: Sequence[str], overlays: FrameOverlays | None = None
    ) -> np.ndarray:
        """Render ``data`` (positions, cameras and tendons already computed) into the frame buffer.

        Returns the renderer's own (height, width, 3) uint8 array, overwritten by the next call:
        copy it to keep it.
        """
        if self._gl is None:
            raise RuntimeError("FrameRenderer: render() after close()")
        cams = [self.camera(v) for v in views]
        # several renderers may be alive: draw into this one's context, not the last made
        self._gl.make_current()
        if self._tip_site >= 0 and TRACK_CAMERA in views:
            self._cameras[TRACK_CAMERA].lookat[:] = data.site_xpos[self._tip_site]
        rects = (self._full,) if len(cams) == 1 else self._halves
        scene = self.scene
        mujoco.mjv_updateScene(
            self.model, data, self.option, self._pert, cams[0], mujoco.mjtCatBit.mjCAT_ALL, scene
        )
        if self.tendon_lines:
            self._tendons(data, scene)
        base = scene.ngeom
        without_ghost = self._draw(scene, overlays, ghost=False)
        with_ghost = self._draw(scene, overlays, ghost=True)
        self.overlay_geoms = with_ghost - base
        flags = scene.flags
        flags[mujoco.mjtRndFlag.mjRND_SHADOW] = self.shadows
        flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = self.reflections
        for k, (cam, rect) in enumerate(zip(cams, rects, strict=True)):
            if k > 0:
                mujoco.mjv_updateCamera(self.model, data, cam, scene)
                mujoco.mjv_makeLights(self.model, data, scene)
            # the end camera sits inside the planned body: leave the ghost out of its view
            scene.ngeom = without_ghost if views[k] == TIP_CAMERA else with_ghost
            mujoco.mjr_render(rect, scene, self._con)
        if overlays is not None:
            self._text(overlays, views)
        mujoco.mjr_readPixels(self._rgb, None, self._full, self._con)
        np.copyto(self._frame, self._rgb[::-1])
        return self._frame

    def _tendons(self, data: mujoco.MjData, scene: mujoco.MjvScene) -> None:
        """Each tendon's path (its wrap points, split at pulleys) as 1-2 pixel GL lines; chords
        that continue each other within :data:`TENDON_TOLERANCE` are drawn as one line (the
        straight stretches of the arm collapse to a few lines)."""
        wrap_obj, wrap_xpos = data.wrap_obj.reshape(-1), data.wrap_xpos.reshape(-1, 3)
        for t in range(self.model.ntendon):
            adr, num = int(data.ten_wrapadr[t]), int(data.ten_wrapnum[t])
            if num < 2:
                continue
            start = adr
            for j in range(adr, adr + num + 1):
                if j == adr + num or wrap_obj[j] == -2:
                    pts = wrap_xpos[start:j]
                    keep = simplify_indices(pts, TENDON_TOLERANCE, len(pts))
                    self.drawer.polyline(
                        scene, pts[keep], "tendon", self._tendon_px, self._tendon_rgba[t]
                    )
                    start = j + 1

    def _draw(self, scene: mujoco.MjvScene, ov: FrameOverlays | None, ghost: bool) -> int:
        if ov is None:
            return scene.ngeom
        d = self.drawer
        if ghost:
            if ov.ghost is not None and len(ov.ghost) > 1:
                d.tube(scene, ov.ghost, "ghost", ov.ghost_radius)
            return scene.ngeom
        if ov.path is not None and len(ov.path) > 1:
            d.polyline(scene, ov.path, "path", self._line_px)
        if ov.trace is not None and len(ov.trace) > 1:
            d.polyline(scene, ov.trace, "trace", self._line_px)
        if ov.targets is not None and len(ov.targets):
            d.spheres(scene, ov.targets, "targets", d.style.target_radius)
        return scene.ngeom

    def _text_width(self, text: str) -> int:
        widths = self._con.charWidth
        return int(sum(widths[ord(c)] if ord(c) < len(widths) else widths[ord("m")] for c in text))

    def _label(self, text: str, x: int, y: int, rgb: Sequence[float]) -> int:
        """Draw ``text`` in colour ``rgb`` on a dark band with its lower-left corner at pixel
        (x, y) (origin at the bottom left, as OpenGL counts); returns the band's width."""
        con = self._con
        pad = max(2, con.charHeight // 5)
        width = self._text_width(text) + 2 * pad
        band = mujoco.MjrRect(x, y, width, con.charHeight + 2 * pad)
        mujoco.mjr_label(
            band,
            mujoco.mjtFont.mjFONT_NORMAL,
            text,
            0.0,
            0.0,
            0.0,
            0.6,
            float(rgb[0]),
            float(rgb[1]),
            float(rgb[2]),
            con,
        )
        return width

    def _text(self, ov: FrameOverlays, views: Sequence[str]) -> None:
        con = self._con
        pad = max(2, con.charHeight // 5)
        line = con.charHeight + 2 * pad
        if ov.text:
            self._label(ov.text, 0, self.height - line, (1.0, 1.0, 1.0))
        if len(views) > 1:
            label = "end camera"
            x = self.width - self._text_width(label) - 2 * pad
            self._label(label, x, self.height - line, (1.0, 1.0, 1.0))
        if ov.legend:
            s = self.drawer.style
            items = [
                ("reference path", s.path_rgba, ov.path),
                ("target", s.target_rgba, ov.targets),
                ("planned body", s.ghost_rgba, ov.ghost),
                ("tip trace", s.trace_rgba, ov.trace),
            ]
            x = 0
            for label, rgba, value in items:
                if value is not None and len(value):
                    x += self._label(label, x, 0, rgba[:3]) + pad

    def close(self) -> None:
        """Free the GL context and render context (also done when the object is collected)."""
        if getattr(self, "_con", None) is not None:
            if getattr(self, "_gl", None) is not None:
                self._gl.make_current()  # mjr_freeContext frees the current context's objects
            self._con.free()
            self._con = None
        if getattr(self, "_gl", None) is not None:
            self._gl.free()
            self._gl = None

    def __enter__(self) -> FrameRenderer:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self) -> None:
        try:
            self.close()
        except Exception:
            pass
