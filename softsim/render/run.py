"""Everything a finished run turns into: the video, its stills and its plots, in one call.

:func:`render_run` is what ``softsim run SCENARIO --render`` calls after the physics: it writes
``<folder>/<scenario>.mp4`` (the external view and the end camera side by side by default),
``<scenario>_first.png``, ``_closest.png`` (closest approach to the hole rim, when the run passes
a hole) and ``_last.png``, and the plots ``<scenario>_tip_error.png`` etc.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from softsim.render.replay import Replay, rebuild_model
from softsim.render.video import RenderOptions, VideoResult, render_stills, render_video
from softsim.trajectory import Trajectory

RUN_OPTIONS = RenderOptions(width=1280, height=720, fps=30.0, layout="side-by-side")
"""Defaults for a run's video: 1280x720, 30 frames/s, external view beside the end camera."""


@dataclass
class RunRenders:
    """The files :func:`render_run` wrote."""

    video: VideoResult
    stills: list[Path] = field(default_factory=list)
    plots: dict[str, Path] = field(default_factory=dict)


def render_run(
    trajectory: Trajectory | str | os.PathLike[str],
    folder: str | os.PathLike[str] = "renders",
    *,
    model: mujoco.MjModel | None = None,
    name: str | None = None,
    options: RenderOptions | None = None,
    stills: Sequence[str | float] | None = None,
    plots: bool = True,
    progress: Callable[[int, int], None] | None = None,
) -> RunRenders:
    """Render a run's video, stills and plots into ``folder``.

    Args:
        trajectory: the run, or the path of its ``trajectory.npz``.
        folder: where the files go (created if needed; default ``renders/``).
        model: the compiled scene; default: rebuilt from the trajectory's scenario metadata.
        name: file stem (default: the scenario name).
        options: video options (default :data:`RUN_OPTIONS`).
        stills: instants for PNG stills (default first, closest approach to the hole rim when
            the run passes a hole, last).
        plots: also write the matplotlib plots (:func:`softsim.plots.plot_run`).
        progress: ``progress(done, total)`` after each video frame.
    """
    traj = trajectory if isinstance(trajectory, Trajectory) else Trajectory.load(trajectory)
    replay = Replay(traj, model if model is not None else rebuild_model(traj), name=name)
    options = options or RUN_OPTIONS
    folder = Path(folder)
    if stills is None:
        c = replay.hole_clearance
        has_hole = c is not None and bool(np.any(np.isfinite(c)))
        stills = ("first", "closest", "last") if has_hole else ("first", "last")
    renderer = options.renderer(replay.model)
    try:
        video = render_video(
            replay, folder / f"{replay.name}.mp4", options, renderer=renderer, progress=progress
        )
        video.stills = render_stills(replay, stills, folder, options, renderer=renderer)
    finally:
        renderer.close()
    out = RunRenders(video=video, stills=video.stills)
    if plots:
        from softsim.plots import plot_run

        out.plots = plot_run(traj, folder, replay.name)
    return out
