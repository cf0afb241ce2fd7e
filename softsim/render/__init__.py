"""Off-screen rendering of runs: H.264 videos with overlays and PNG stills, from a saved
trajectory (:class:`Replay`) or live during a run (:class:`LiveRecorder`).

EGL by default: ``MUJOCO_GL`` is set to ``egl`` here unless the user chose a back end, before
MuJoCo is imported (Mesa's EGL renders on the CPU when there is no GPU).

Typical use::

    from softsim.render import RenderOptions, load_replay, render_video
    replay = load_replay("results/pipe_crossing/trajectory.npz")
    render_video(replay, "renders/pipe_crossing.mp4", RenderOptions(width=1280, height=720))
"""

import os
import sys

os.environ.setdefault("MUJOCO_GL", "egl")

from softsim.render import gl

if "mujoco" not in sys.modules:
    # MuJoCo loads the OpenGL back end named by MUJOCO_GL when it is imported: an unknown name
    # or a missing system library fails right there, so say what to install instead
    gl.check_backend_name()
    try:
        import mujoco  # noqa: F401
    except Exception as exc:
        raise gl.failure(gl.backend_name(), exc) from exc

from softsim.render.engine import (
    LAYOUTS,
    QUALITIES,
    TIP_CAMERA,
    TRACK_CAMERA,
    FrameOverlays,
    FrameRenderer,
    UnknownCameraError,
)
from softsim.render.gl import BACKENDS, RenderBackendError
from softsim.render.overlays import OVERLAY_KINDS, OverlayStyle
from softsim.render.replay import Replay, load_replay, rebuild_model
from softsim.render.run import render_run
from softsim.render.video import (
    LiveRecorder,
    OutputError,
    RenderOptions,
    VideoResult,
    render_frame,
    render_still,
    render_stills,
    render_video,
)

__all__ = [
    "BACKENDS",
    "LAYOUTS",
    "OVERLAY_KINDS",
    "QUALITIES",
    "TIP_CAMERA",
    "TRACK_CAMERA",
    "FrameOverlays",
    "FrameRenderer",
    "LiveRecorder",
    "OutputError",
    "OverlayStyle",
    "RenderBackendError",
    "RenderOptions",
    "Replay",
    "UnknownCameraError",
    "VideoResult",
    "load_replay",
    "rebuild_model",
    "render_frame",
    "render_run",
    "render_still",
    "render_stills",
    "render_video",
]
