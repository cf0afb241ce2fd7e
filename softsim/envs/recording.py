"""An episode of an environment as a softsim :class:`~softsim.trajectory.Trajectory`, and videos.

:func:`record` plays one seeded episode with a policy and returns the trajectory that
``softsim run`` would have written for it (the same :class:`softsim.sim.recording.Recorder` and
:func:`~softsim.sim.recording.assemble`, the episode's plan as the reference, its contacts): save
it and ``softsim render``, ``softsim view`` and :func:`softsim.metrics.report` take it, overlays
included. :class:`VideoRecorder` is a wrapper that writes each chosen episode's ``rgb_array``
frames as an H.264 mp4 through imageio-ffmpeg (a core dependency), at the environment's
``render_fps`` so the video plays in real time; Gymnasium's ``RecordVideo`` needs moviepy.
"""

from __future__ import annotations

import os
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any, Protocol, SupportsFloat

import gymnasium
import numpy as np

from softsim.control import Measurement
from softsim.envs.base import SoftsimEnv
from softsim.errors import InputError
from softsim.render.video import RenderOptions, VideoWriter, atomic_output, check_output_folder
from softsim.sim.recording import Recorder, assemble
from softsim.sim.runner import _collect_contacts, _contact_arrays, _empty_contacts
from softsim.trajectory import Trajectory

Observation = dict[str, np.ndarray] | np.ndarray
"""What the environment gives the policy (a dict, or a wrapper's array)."""


class Predictor(Protocol):
    """A trained model with Stable-Baselines3's ``predict``."""

    def predict(
        self, observation: Observation, deterministic: bool = False
    ) -> tuple[np.ndarray, object]: ...


Policy = Callable[[Observation], np.ndarray] | Predictor
"""What :func:`record` plays: a function of the observation, or a model with ``predict``."""


def softsim_env(env: gymnasium.Env[Any, Any]) -> SoftsimEnv:
    """The softsim environment inside ``env``'s wrappers (an InputError if there is none)."""
    inner = getattr(env, "unwrapped", None)
    if not isinstance(inner, SoftsimEnv):
        raise InputError(f"env: expected a softsim environment, got {type(inner).__name__}")
    return inner


class EpisodeRecorder:
    """Takes a sample of the arm at the episode's start and after every step, and its contacts
    (what the scenario runner records at each control tick)."""

    def __init__(self, env: SoftsimEnv) -> None:
        self.recorder = Recorder(env.scene, env.max_episode_steps + 2)
        self.contacts = _empty_contacts()
        self.floor_contacts = 0
        self._force6 = np.zeros(6)

    def start(self, env: SoftsimEnv, meas: Measurement) -> None:
        """The episode's first sample (called by ``reset``)."""
        self.recorder = Recorder(env.scene, env.max_episode_steps + 2)
        self.contacts = _empty_contacts()
        self.floor_contacts = 0
        self.recorder.take(env.data, meas)

    def take(self, env: SoftsimEnv, meas: Measurement, clean: bool = False) -> None:
        """One step's sample (called by ``step``; ``clean`` zeroes NaNs of an unstable end)."""
        if not clean and env.data.ncon:
            self.floor_contacts += _collect_contacts(
                env.scene, env.data, self.contacts, 0.0, self._force6
            )
        self.recorder.take(env.data, meas, clean=clean)


def _act(policy: Policy, obs: Observation) -> np.ndarray:
    if hasattr(policy, "predict"):  # a Stable-Baselines3 model
        return np.asarray(policy.predict(obs, deterministic=True)[0])
    return np.asarray(policy(obs))


def record(
    env: gymnasium.Env[Any, Any],
    policy: Policy,
    seed: int | None = None,
    *,
    options: dict[str, Any] | None = None,
) -> Trajectory:
    """Play one episode of ``env`` from ``reset(seed=seed, options=options)`` to its end and
    return it as a :class:`Trajectory`.

    ``policy`` is called with each observation as the (possibly wrapped) ``env`` gives it: a
    function, a :mod:`softsim.envs.policies` policy (its ``reset(env, seed)`` is called first)
    or a model with ``predict`` (Stable-Baselines3's, deterministic). ``meta["controller"]``
    names the policy; ``meta["status"]`` is ``"completed"`` on success, else why it ended. On
    success the goal's checkpoint time is the episode's end (it ends there, often before the
    plan's end), so :func:`softsim.metrics.report` scores the goal as reached.
    """
    inner = softsim_env(env)
    rec = EpisodeRecorder(inner)
    inner.recorder = rec
    wall0, cpu0 = time.perf_counter(), time.process_time()
    try:
        obs, info = env.reset(seed=seed, options=options)
        if hasattr(policy, "reset") and not hasattr(policy, "predict"):
            policy.reset(inner, seed)
        while True:
            obs, _, terminated, truncated, info = env.step(_act(policy, obs))
            if terminated or truncated:
                break
    finally:
        inner.recorder = None
    wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0
    status = inner.status
    unstable = status.startswith("unstable")
    name = getattr(policy, "name", None) or type(policy).__name__
    scene = inner.scene
    traj = assemble(
        scene,
        inner.plan,
        rec.recorder.result(scene),
        _contact_arrays(scene, rec.contacts),
        controller_name=f"policy {name}",
        scenario=inner.scenario,
        timestep=float(inner.model.opt.timestep),
        tick=inner.tick,
        record_every=1,
        status=status,
        stop_time=inner.time if unstable else None,
        stop_reason=status.split(": ", 2)[1].split(" at ")[0] if unstable else None,
        sim_time=inner.time,
        preroll=float(inner.scenario.run.preroll),
        floor_contacts=rec.floor_contacts,
    )
    if info["is_success"] and traj.checkpoint_time.size:
        # the goal was reached when the episode ended, however early: that is its checkpoint
        traj.checkpoint_time[-1] = min(traj.checkpoint_time[-1], float(traj.time[-1]))
    traj.meta.update(
        {
            "wall_time_s": wall,
            "cpu_time_s": cpu,
            "environment": inner.spec_id,
            "seed": seed,
            "success": bool(info["is_success"]),
        }
    )
    return traj


class VideoRecorder(gymnasium.Wrapper[Any, Any, Any, Any], gymnasium.utils.RecordConstructorArgs):
    """Writes the ``rgb_array`` frames of chosen episodes as mp4 files (H.264, imageio-ffmpeg).

    Args:
        env: an environment made with ``render_mode="rgb_array"``.
        folder: where ``{name_prefix}-episode-{k}.mp4`` go (k counts episodes from 0).
        episode_trigger: which episodes to record (default every one).
        name_prefix: the files' prefix.
        fps: frames per second of the video (default the environment's ``render_fps``: real
            time).
    """

    def __init__(
        self,
        env: gymnasium.Env[Any, Any],
        folder: str | os.PathLike[str],
        episode_trigger: Callable[[int], bool] | None = None,
        name_prefix: str = "softsim",
        fps: float | None = None,
    ) -> None:
        gymnasium.utils.RecordConstructorArgs.__init__(
            self, folder=folder, episode_trigger=episode_trigger, name_prefix=name_prefix, fps=fps
        )
        super().__init__(env)
        if env.render_mode != "rgb_array":
            raise InputError(
                f"render_mode: VideoRecorder needs 'rgb_array' frames, got {env.render_mode!r}"
            )
        self.folder = Path(folder)
        check_output_folder(self.folder / f"{name_prefix}-episode-0.mp4")
        width, height = softsim_env(env).render_size
        RenderOptions(width=width, height=height)  # H.264 needs even sizes: say so now
        self.trigger = episode_trigger or (lambda k: True)
        self.prefix = name_prefix
        rate = env.metadata.get("render_fps") if fps is None else fps
        if isinstance(rate, bool) or not isinstance(rate, int | float) or not rate > 0:
            raise InputError(f"fps: expected a positive number of frames per second, got {fps!r}")
        self.fps = float(rate)
        self.episode = -1
        self.frames: list[np.ndarray] = []
        self.recording = False
        self.written: list[Path] = []

    def reset(self, **kwargs: Any) -> tuple[Observation, dict[str, Any]]:
        self._flush()
        obs, info = self.env.reset(**kwargs)
        self.episode += 1
        self.recording = bool(self.trigger(self.episode))
        if self.recording:
            self._frame()
        return obs, info

    def step(self, action: object) -> tuple[Observation, SupportsFloat, bool, bool, dict[str, Any]]:
        out = self.env.step(action)
        if self.recording:
            self._frame()
            if out[2] or out[3]:
                self._flush()
        return out

    def _frame(self) -> None:
        frame = self.env.render()
        if isinstance(frame, np.ndarray):
            self.frames.append(frame)

    def _flush(self) -> None:
        """Write the frames collected so far (an episode's) as one video."""
        if not self.recording or not self.frames:
            self.frames, self.recording = [], False
            return
        target = self.folder / f"{self.prefix}-episode-{self.episode}.mp4"
        h, w = self.frames[0].shape[:2]
        with atomic_output(target, ".mp4") as tmp:
            writer = VideoWriter(tmp, w, h, self.fps, RenderOptions(width=w, height=h))
            try:
                for frame in self.frames:
                    writer.write(frame)
            except BaseException:
                writer.abort()
                raise
            writer.close()
        self.written.append(target)
        self.frames, self.recording = [], False

    def close(self) -> None:
        """Write an episode cut short, then close the environment."""
        self._flush()
        super().close()
