"""The interactive viewer behind ``softsim view``: MuJoCo's own viewer on a run, live or replayed.

Live, a :class:`LiveRun` drives the scenario's physics with its plan and controller one control
tick at a time the way :func:`softsim.sim.run` does (the pre-roll at the plan's start, the
measurement, the commands ramped over the physics steps of each tick), paced to the wall clock.
Replayed, a :class:`softsim.render.Replay` poses the saved ``trajectory.npz`` at any time.
Either way the renderer's overlays (reference path, targets, planned-body ghost, tip trace) are
drawn into the viewer's user scene and a text block shows time, state and tip error.

``mujoco.viewer.launch_passive`` opens a GLFW window (it needs a display, whatever ``MUJOCO_GL``
says for off-screen rendering); :func:`check_display` says in one line when there is none.
The keys (:data:`KEYS`) are handled here; the viewer keeps its own mouse and panel controls.
"""

from __future__ import annotations

import dataclasses
import math
import os
import threading
import time as _time
import warnings
from collections.abc import Callable
from dataclasses import dataclass

import glfw
import mujoco
import mujoco.viewer
import numpy as np

from softsim.control import Command, ControllerProtocol
from softsim.errors import InputError
from softsim.plan import Plan, backbone_points
from softsim.render.engine import FrameOverlays
from softsim.render.overlays import OverlayDrawer, simplify_polyline
from softsim.render.replay import Replay
from softsim.sim.runner import Measurer, Stepper, instability, warning_counts
from softsim.sim.scene import Scene

KEYS = (
    ("space", "play / pause"),
    ("right, left", "one step forward / back (replay: a recorded sample; live: a control tick)"),
    ("up, down", "play twice as fast / half as fast"),
    ("page up, page down", "replay: 1 s forward / back"),
    ("home, end", "replay: the first / last sample; live (home): start the run again"),
)
"""The viewer's keys (besides MuJoCo's own: mouse to orbit, pan and zoom, Tab and F1 to F5 for
its panels, Esc to free the camera)."""

FRAME_PERIOD = 1.0 / 60.0
"""Wall-clock time (s) between two frames of the viewer loop."""
MAX_TICKS_PER_FRAME = 200
"""Live: at most this many control ticks per frame (a slow machine falls behind the clock)."""
TRACE_SPACING = 5e-4
"""Live: the tip trace keeps a new point when the tip has moved this far (m)."""
MAX_TRACE = 4000
"""Live: the tip trace keeps at most this many points."""


class NoDisplayError(InputError):
    """There is no display to open the viewer's window on."""


def check_display() -> None:
    """Raise :class:`NoDisplayError` (one line, with how to get a display) unless GLFW can open
    the display; GLFW is left uninitialised for the viewer's own thread."""
    hint = "run it on a desktop, or under a virtual display: xvfb-run -a softsim view ..."
    display = os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    if not display:
        raise NoDisplayError(f"no display (DISPLAY is not set): {hint}")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # GLFW reports its error as a warning, then returns 0
        ok = glfw.init()
    if not ok:
        raise NoDisplayError(f"cannot open the display {display!r}: {hint}")
    glfw.terminate()


@dataclass(frozen=True)
class Requests:
    """The one-off requests of the keys since the last frame."""

    steps: int = 0
    jump: float = 0.0
    home: bool = False
    end: bool = False


class Controls:
    """What the keys asked for: set from the viewer's thread, read by the viewer loop."""

    def __init__(self, paused: bool = False, speed: float = 1.0) -> None:
        self.paused = paused
        self.speed = speed
        self._pending = Requests()
        self._lock = threading.Lock()

    def key(self, code: int) -> None:
        """A GLFW key code pressed in the viewer's window (:data:`KEYS`)."""
        with self._lock:
            p = self._pending
            if code == glfw.KEY_SPACE:
                self.paused = not self.paused
            elif code in (glfw.KEY_RIGHT, glfw.KEY_LEFT):
                self.paused = True
                step = 1 if code == glfw.KEY_RIGHT else -1
                self._pending = dataclasses.replace(p, steps=p.steps + step)
            elif code in (glfw.KEY_UP, glfw.KEY_DOWN):
                factor = 2.0 if code == glfw.KEY_UP else 0.5
                self.speed = float(min(64.0, max(1.0 / 64.0, self.speed * factor)))
            elif code in (glfw.KEY_PAGE_UP, glfw.KEY_PAGE_DOWN):
                jump = 1.0 if code == glfw.KEY_PAGE_UP else -1.0
                self._pending = dataclasses.replace(p, jump=p.jump + jump)
            elif code in (glfw.KEY_HOME, glfw.KEY_END):
                self._pending = Requests(home=code == glfw.KEY_HOME, end=code == glfw.KEY_END)

    def take(self) -> Requests:
        """The requests since the last call (and forget them)."""
        with self._lock:
            out, self._pending = self._pending, Requests()
        return out


def _world(scene: Scene, points: np.ndarray) -> np.ndarray:
    t = scene.world_from_hole
    return np.asarray(points, float) @ t[:3, :3].T + t[:3, 3]


class LiveRun:
    """A plan driving a scene's physics one control tick at a time, as :func:`softsim.sim.run`
    does it: the controller prepared, a pre-roll of ``preroll`` s at the plan's start, then a
    command per tick from the measured arm, ramped at its planned rates over the tick's physics
    steps, until ``duration`` (s; default the plan's end) or an instability."""

    def __init__(
        self,
        scene: Scene,
        plan: Plan,
        controller: ControllerProtocol,
        *,
        preroll: float = 1.0,
        duration: float | None = None,
    ) -> None:
        self.scene, self.plan, self.controller = scene, plan, controller
        self.data = mujoco.MjData(scene.model)
        m = scene.model
        dt = float(m.opt.timestep)
        self.steps_per_tick = max(1, round(1.0 / (controller.rate * dt)))
        self.tick_time = self.steps_per_tick * dt
        self.preroll = preroll
        self.end_time = plan.end_time if duration is None else float(duration)
        self._stepper = Stepper(scene, self.steps_per_tick)  # the runner's own tick
        self._measure = Measurer(scene)
        self.reset()

    def reset(self) -> None:
        """Back to the start: a fresh state, the controller prepared again, the pre-roll run."""
        scene, data = self.scene, self.data
        mujoco.mj_resetData(scene.model, data)
        self.controller.prepare(scene.info(), self.plan)
        self._apply(self.controller.command(0.0, None))
        mujoco.mj_forward(scene.model, data)
        self._count0 = warning_counts(data)
        self.status = "running"
        self.ticks = 0
        self.trace: list[np.ndarray] = []
        for _ in range(math.ceil(self.preroll / self.tick_time - 1e-9) if self.preroll else 0):
            if not self._advance(0.0):
                self.status = self.status.replace("unstable", "unstable during the pre-roll")
                return
        data.time = 0.0
        self._trace()

    @property
    def time(self) -> float:
        """Plan time (s) of the simulated state."""
        return float(self.data.time)

    @property
    def done(self) -> bool:
        """Whether the run has reached its end or stopped."""
        return self.status != "running"

    def tick(self) -> None:
        """One control tick (nothing once the run is done)."""
        if self.done:
            return
        if self._advance(self.time):
            self.ticks += 1
            self._trace()
            if self.ticks >= math.ceil(self.end_time / self.tick_time - 1e-9):
                self.status = "completed"

    def close(self) -> None:
        """Release the stepper's rollout object."""
        self._stepper.close()

    def _apply(self, cmd: Command) -> None:
        self.data.ctrl[self.scene.tendon_actuators] = cmd.tendons
        if cmd.slide is not None:
            self.data.ctrl[self.scene.slide_actuator] = cmd.slide

    def _advance(self, t_plan: float) -> bool:
        """Command at ``t_plan``, the tick's physics steps, the stability check."""
        data = self.data
        meas = self._measure(data) if self.controller.needs_measurement else None
        cmd = self.controller.command(t_plan, meas)
        self._apply(cmd)
        self._stepper.step(data, cmd)
        cause = instability(data, self._count0)
        if cause is not None:
            self.status = f"unstable: {cause} at t = {self.time:.4f} s"
            return False
        return True

    def _trace(self) -> None:
        tip = self.data.site_xpos[self.scene.tip_site].copy()
        if not self.trace or np.linalg.norm(tip - self.trace[-1]) >= TRACE_SPACING:
            self.trace.append(tip)
            if len(self.trace) > MAX_TRACE:
                del self.trace[::2]

    def tip_error(self) -> float:
        """Distance (m) of the simulated tip from the plan's tip reference now."""
        tip = self.scene.to_hole(self.data.site_xpos[self.scene.tip_site])
        _, _, ref, _ = self.plan.sample_many(np.array([self.time]))
        return float(np.linalg.norm(tip - ref[0]))

    def overlays(self) -> FrameOverlays:
        """The reference path, targets, planned body now and tip trace, world frame."""
        plan, scene = self.plan, self.scene
        path = plan.path_points if plan.path_points.shape[0] > 1 else plan.tip_reference
        if not hasattr(self, "_path"):
            self._path = simplify_polyline(_world(scene, path))
            points = np.array([c.point for c in plan.checkpoints]).reshape(-1, 3)
            self._targets = _world(scene, points) if len(points) else None
        t = np.array([min(max(self.time, 0.0), plan.duration)])
        ghost = backbone_points(
            plan.configs_at(t), plan.sample_many(t)[1], scene.design, scene.backbone_arclength
        )[0]
        return FrameOverlays(
            path=self._path,
            targets=self._targets,
            trace=np.array(self.trace) if len(self.trace) > 1 else None,
            ghost=_world(scene, ghost),
            ghost_radius=float(scene.design.outer_radius),
        )


def draw(scene: mujoco.MjvScene, overlays: FrameOverlays, drawer: OverlayDrawer) -> None:
    """Replace the user scene's geoms with the overlays (as the off-screen renderer draws them)."""
    scene.ngeom = 0
    width = drawer.style.line_width_px
    if overlays.path is not None and len(overlays.path) > 1:
        drawer.polyline(scene, overlays.path, "path", width)
    if overlays.trace is not None and len(overlays.trace) > 1:
        drawer.polyline(scene, overlays.trace, "trace", width)
    if overlays.targets is not None and len(overlays.targets):
        drawer.spheres(scene, overlays.targets, "targets", drawer.style.target_radius)
    if overlays.ghost is not None and len(overlays.ghost) > 1:
        drawer.tube(scene, overlays.ghost, "ghost", overlays.ghost_radius)


Frame = Callable[[Controls, float], tuple[FrameOverlays, list[tuple[str, str]]]]
"""Advance by the wall-clock seconds since the last frame as the controls say; return the
overlays and the text lines (label, value) to show."""


def _show(
    model: mujoco.MjModel,
    data: mujoco.MjData,
    frame: Frame,
    *,
    seconds: float | None,
    controls: Controls,
) -> None:
    """The viewer loop: one ``frame`` per :data:`FRAME_PERIOD` until the window is closed or
    ``seconds`` of wall-clock time have passed."""
    drawer = OverlayDrawer()
    keys = "\n".join(k for k, _ in KEYS)
    help_text = "\n".join(v for _, v in KEYS)
    before = set(threading.enumerate())
    viewer = mujoco.viewer.launch_passive(model, data, key_callback=controls.key)
    try:
        start = last = _time.perf_counter()
        while viewer.is_running():
            now = _time.perf_counter()
            if seconds is not None and now - start >= seconds:
                break
            overlays, lines = frame(controls, now - last)
            last = now
            with viewer.lock():
                draw(viewer.user_scn, overlays, drawer)
            labels = "\n".join(k for k, _ in lines)
            values = "\n".join(v for _, v in lines)
            viewer.set_texts(
                [
                    (None, mujoco.mjtGridPos.mjGRID_TOPRIGHT, labels, values),
                    (None, mujoco.mjtGridPos.mjGRID_BOTTOMRIGHT, keys, help_text),
                ]
            )
            viewer.sync()
            _time.sleep(max(0.0, FRAME_PERIOD - (_time.perf_counter() - now)))
    finally:
        viewer.close()
        for thread in set(threading.enumerate()) - before:  # the viewer's window thread
            thread.join(timeout=5.0)


def _state_line(paused: bool, speed: float) -> tuple[str, str]:
    return ("playback", f"{'paused' if paused else 'playing'} at {speed:g}x")


def view_live(
    run: LiveRun, *, seconds: float | None = None, controls: Controls | None = None
) -> LiveRun:
    """Show a :class:`LiveRun` in the viewer, paced to the wall clock times the speed; returns it
    (its ``status`` and ``time`` say how far it got)."""
    controls = controls or Controls()
    budget = 0.0

    def frame(c: Controls, elapsed: float) -> tuple[FrameOverlays, list[tuple[str, str]]]:
        nonlocal budget
        asked = c.take()
        if asked.home:
            run.reset()
        if c.paused:
            budget = 0.0
            for _ in range(max(0, asked.steps)):
                run.tick()
        else:
            budget += elapsed * c.speed
            ticks = 0
            while budget >= run.tick_time and not run.done and ticks < MAX_TICKS_PER_FRAME:
                run.tick()
                budget -= run.tick_time
                ticks += 1
            budget = min(budget, run.tick_time)
        lines = [
            ("time", f"{run.time:.2f} s of {run.end_time:.2f} s"),
            ("run", run.status),
            ("tip error", f"{1e3 * run.tip_error():.2f} mm"),
            _state_line(c.paused, c.speed),
        ]
        return run.overlays(), lines

    _show(run.scene.model, run.data, frame, seconds=seconds, controls=controls)
    return run


def view_replay(
    replay: Replay, *, seconds: float | None = None, controls: Controls | None = None
) -> float:
    """Show a saved run in the viewer with play, pause and scrubbing; returns the time shown
    last (s)."""
    controls = controls or Controls()
    t = replay.start

    def frame(c: Controls, elapsed: float) -> tuple[FrameOverlays, list[tuple[str, str]]]:
        nonlocal t
        asked = c.take()
        if asked.home or asked.end:
            t = replay.start if asked.home else replay.end
        if asked.steps:
            last = replay.time.shape[0] - 1
            t = float(replay.time[min(max(replay.nearest_sample(t) + asked.steps, 0), last)])
        t += asked.jump
        if not c.paused:
            t += elapsed * c.speed
            if t >= replay.end:
                c.paused = True
        t = min(max(t, replay.start), replay.end)
        replay.pose(t)
        lines = [("replay", replay.text(t)), _state_line(c.paused, c.speed)]
        return replay.overlays(t), lines

    _show(replay.model, replay.data, frame, seconds=seconds, controls=controls)
    return t
