"""The shared Gymnasium environment: one scenario's scene stepped one control tick per action.

:class:`SoftsimEnv` holds what both tasks share: the compiled scene of a scenario
(:func:`softsim.pipeline.build_scene`), the arm settled at rest at its start (the feed-forward
command of the plan's first sample, held for the scenario's pre-roll), the observation of the
scenario's sensing mode plus the plan's reference (normalised by default), the action space
(:mod:`softsim.envs.actions`: tendon, bending or tip increments), the shaped reward, the end of an
episode, ``rgb_array`` frames from :class:`softsim.render.FrameRenderer` and ``human`` frames in
MuJoCo's viewer with softsim's overlays. A task (:mod:`softsim.envs.tasks`) says which plan an
episode follows and when it has succeeded.

Units are SI (m, rad, s), positions in the hole frame (:mod:`softsim.trajectory`); the layout of
observations and actions, their scales and the reward's terms are in ``docs/envs.md``.
"""

from __future__ import annotations

import dataclasses
import math
import threading
import time as _time
from collections import OrderedDict
from pathlib import Path
from typing import TYPE_CHECKING, Any, ClassVar

import gymnasium
import mujoco
import numpy as np
from gymnasium import spaces

from softsim import checks
from softsim.control import Command, Compensated, Measurement
from softsim.control.sensing import MODES, Sensing, Sensor
from softsim.envs.actions import (
    ACTION_SPACES,
    ActionMap,
    BendingActions,
    Plant,
    TipActions,
)
from softsim.errors import InputError
from softsim.pipeline import build_scene, gains_for, sensing_for
from softsim.plan import Plan, backbone_points
from softsim.render import TRACK_CAMERA, FrameOverlays, FrameRenderer
from softsim.render.overlays import OverlayDrawer
from softsim.scenario import Scenario, load
from softsim.sim.runner import Measurer, instability, warning_counts
from softsim.sim.scene import Scene

if TYPE_CHECKING:
    from softsim.envs.recording import EpisodeRecorder

TENDON_STEP = 1e-3
"""Default largest change of one tendon length command per step (m): 0.05 m/s at 50 Hz."""
SLIDE_STEP = 3e-3
"""Default largest change of the slide command per step (m): 0.15 m/s at 50 Hz."""
BENDING_STEP = 0.03
"""Default largest change of one bending-vector component per step (rad): 1.5 rad/s at 50 Hz, about
the peak rate of the point-to-point reference's largest moves (a quintic over 2 s)."""
TIP_SPEED = 0.1
"""Default tip speed (m/s) of a full ``"tip"`` action along one axis."""
SUCCESS_TOLERANCE = 2e-3
"""Default distance of the tip from the goal (m) within which the goal counts as reached."""
SUCCESS_SPEED = 0.01
"""Default tip speed (m/s) below which the tip counts as settled on the goal."""
START_NOISE = 2e-4
"""Default half-width (m) of the seeded uniform offset of each start command."""
TIME_MARGIN = 2.0
"""Seconds past the plan's end before an episode is truncated (default time limit)."""
RIM_CONTACT_LIMIT = 10
"""Default number of steps with a hole-rim contact after which an episode ends."""
PENETRATION_LIMIT = 2e-3
"""Default environment penetration (m) past which an episode ends."""
TRACKING_WEIGHT = 1.0
"""Default weight of the tracking term exp(-e / tracking_scale) (at most this per step)."""
TRACKING_SCALE = 0.01
"""Default tracking error (m) at which the tracking term has fallen to 1/e of its weight."""
PROGRESS_WEIGHT = 100.0
"""Default reward per metre of approach to the goal in a step (1 per cm; moving away costs)."""
RIM_PENALTY = 1.0
"""Default reward subtracted for each step with a hole-rim contact."""
PENETRATION_WEIGHT = 1000.0
"""Default reward subtracted per metre of environment penetration per step (1 per mm)."""
SUCCESS_BONUS = 1.0
"""Default reward on success per step left before the time limit."""
MAX_WEIGHT = 1e6
"""Largest reward weight or bonus accepted (the terms are of order 1 per step)."""
MAX_TIME = 3600.0
"""Largest time limit (s) accepted: an hour of simulated time."""
MAX_PIXELS = 4096
"""Largest width or height (pixels) of a rendered frame."""
MARGIN = 0.05
"""Margin (in normalised units) of the position bounds beyond the geometric reach."""
ANGLE_BOUND = 1.5
"""Bound of a bending vector in units of theta_max (the physics may bend past the limit a
little; sensed values are clipped)."""
STRAIN_BOUND = 1.5
"""Bound of a tendon length change in units of the largest change the design allows."""
ENTRY_BOUND = 2.0
"""Bound of the entry-plane crossing in hole radii (past about 1 the body is in the wall)."""
TENSION_BOUND = 1.5
"""Bound of a tendon tension in units of the design's ``max_tension``."""
GOAL_OFFSET_SCALE = 0.02
"""Scale (m) of the ``goal_offset`` key: the last centimetres to the goal, where a learner must be
precise, are of order 1 (in units of the arm's length they would be of order 0.01)."""

OBSERVATION_ORDER = (
    "tip",
    "tip_axis",
    "bending",
    "entry",
    "tendon_lengths",
    "tendon_tensions",
    "insertion",
    "command",
    "tip_reference",
    "bending_reference",
    "insertion_reference",
    "goal",
    "goal_offset",
    "time",
)
"""The observation's keys in their documented order (``FlattenObservation`` concatenates them in
this order; a key the sensing mode or the task does not give is left out)."""
RESET_OPTIONS: tuple[str, ...] = ()
"""The options ``reset`` accepts (a task adds its own)."""
RENDER_DISTANCE = 1.2
"""Distance (m) of the rendering camera from the tip it follows."""


@dataclasses.dataclass(frozen=True)
class Scaled:
    """One observation key: its SI scale per entry (the normalised value is SI / scale) and its
    bounds in normalised units."""

    scale: np.ndarray
    low: np.ndarray
    high: np.ndarray


def shown(value: object) -> str:
    """A value for a one-line error: arrays on one line, shortened; anything else by repr."""
    if isinstance(value, np.ndarray | list | tuple):
        try:
            a = np.asarray(value)
        except (TypeError, ValueError):
            a = None
        if a is not None and a.dtype != object:
            text = np.array2string(a, max_line_width=10**6, threshold=8, precision=6)
            return f"{text} (shape {a.shape})"
    text = repr(value).replace("\n", " ")
    return text if len(text) <= 120 else text[:117] + "..."


def _weight(name: str, value: object) -> float:
    return checks.fields.number(name, value, minimum=0.0, maximum=MAX_WEIGHT)


def _bounded(name: str, value: object, largest: float, unit: str, *, zero: bool = False) -> float:
    """A finite value in (0, largest] (``zero``: [0, largest]) in ``unit``."""
    return checks.fields.number(
        name, value, minimum=0.0, exclusive=not zero, maximum=largest, unit=unit
    )


def _count(name: str, value: object, largest: int) -> int:
    v = checks.fields.integer(name, value, minimum=0)
    if v > largest:
        raise InputError(f"{name}: expected an integer in [0, {largest}], got {value!r}")
    return v


def resolve_scenario(scenario: Scenario | str) -> Scenario:
    """A scenario object, or the shipped (or file) scenario of that name."""
    if isinstance(scenario, Scenario):
        return scenario
    if isinstance(scenario, str):
        return load(scenario)
    raise InputError(f"scenario: expected a Scenario or a scenario name, got {scenario!r}")


class SoftsimEnv(gymnasium.Env[dict[str, np.ndarray], np.ndarray]):
    """A softsim scenario as a Gymnasium environment (subclassed by the tasks).

    Args:
        scenario: the scenario whose scene, physics, control rate and gains the task uses.
        render_mode: ``None``, ``"rgb_array"`` (frames of ``render_size`` pixels) or ``"human"``
            (MuJoCo's viewer with softsim's overlays, paced to real time; needs a display).
        sensing: ``"shape"`` (tip, bending vectors, insertion, entry-plane crossing),
            ``"tip"`` (tip position and direction, insertion) or ``"tendons"`` (tendon lengths
            and tensions, insertion): :mod:`softsim.control.sensing`, with the scenario's
            ``sensor_noise`` and ``sensor_rate``; default the scenario's ``[control] sensing``.
        actions: ``"tendons"`` (tendon length increments), ``"bending"`` (bending-vector
            increments through the statics) or ``"tip"`` (a tip velocity through the tip
            Jacobian): :mod:`softsim.envs.actions`.
        tendon_step, slide_step: largest change of a tendon length command and of the slide
            command in one step (m); an action of +-1 is that change.
        bending_step: largest change of a bending-vector component in one step (rad).
        tip_speed: tip speed (m/s) of a full ``"tip"`` action along one axis.
        normalize: observations in the documented scales (lengths by the arm length, angles by
            theta_max, tendon lengths by their largest change, tensions by ``max_tension``, time
            by the time limit) instead of SI.
        time_limit: simulated seconds before truncation (default the plan's end + 2 s).
        success_tolerance, success_speed: the goal is reached when the tip is within this
            distance (m) of it and slower than this (m/s).
        start_noise: half-width (m) of the seeded uniform offset of each start command.
        rim_contact_limit: steps with a hole-rim contact after which the episode ends.
        penetration_limit: environment penetration (m) past which the episode ends.
        tracking_weight, tracking_scale: the tracking term ``tracking_weight * exp(-e /
            tracking_scale)`` (e the distance from the plan's tip reference, m).
        goal_offset_scale: the ``goal_offset`` key's scale (m) when normalised: the offset at
            which the learner's input is 1, so a smaller one resolves the last millimetres better.
        progress_weight: reward per metre of approach to the goal in a step.
        rim_penalty: reward subtracted for each step with a hole-rim contact.
        penetration_weight: reward subtracted per metre of the deepest penetration, per step.
        success_bonus: reward on success per step left before the time limit.
        render_size: (width, height) of a frame in pixels.
    """

    metadata: ClassVar[dict[str, Any]] = {
        "render_modes": ["rgb_array", "human"],
        "render_fps": 50,
    }
    task = "task"
    reset_options: ClassVar[tuple[str, ...]] = RESET_OPTIONS

    def __init__(
        self,
        scenario: Scenario | str,
        *,
        render_mode: str | None = None,
        sensing: str | None = None,
        actions: str = "tendons",
        tendon_step: float = TENDON_STEP,
        slide_step: float = SLIDE_STEP,
        bending_step: float = BENDING_STEP,
        tip_speed: float = TIP_SPEED,
        normalize: bool = True,
        time_limit: float | None = None,
        success_tolerance: float = SUCCESS_TOLERANCE,
        success_speed: float = SUCCESS_SPEED,
        start_noise: float = START_NOISE,
        rim_contact_limit: int = RIM_CONTACT_LIMIT,
        penetration_limit: float = PENETRATION_LIMIT,
        tracking_weight: float = TRACKING_WEIGHT,
        tracking_scale: float = TRACKING_SCALE,
        goal_offset_scale: float = GOAL_OFFSET_SCALE,
        progress_weight: float = PROGRESS_WEIGHT,
        rim_penalty: float = RIM_PENALTY,
        penetration_weight: float = PENETRATION_WEIGHT,
        success_bonus: float = SUCCESS_BONUS,
        render_size: tuple[int, int] = (320, 240),
    ) -> None:
        self.scenario = resolve_scenario(scenario)
        self._check_scenario(self.scenario)
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise InputError(
                f"render_mode: expected None, 'rgb_array' or 'human', got {render_mode!r}"
            )
        self.render_mode = render_mode
        self._sensing: Sensing = sensing_for(self.scenario)
        if sensing is not None:
            if not MODES.accepts(sensing):
                raise InputError(f"sensing: expected {MODES.expected()}, got {sensing!r}")
            self._sensing = dataclasses.replace(self._sensing, mode=sensing)
        self.sensing = self._sensing.mode
        self._gives = frozenset(MODES.get(self.sensing, [Path.cwd()]).gives)
        """The measurement fields the sensing mode gives: the observation's sensor keys."""
        if not isinstance(actions, str) or actions not in ACTION_SPACES:
            raise InputError(
                f"actions: expected one of {', '.join(ACTION_SPACES)}, got {actions!r}"
            )
        self.actions = actions
        if not isinstance(normalize, bool | np.bool_):
            raise InputError(f"normalize: expected True or False, got {normalize!r}")
        self.normalize = bool(normalize)
        # every scale is bounded by what the arm can be (its design) before the scene is built
        arm = self.scenario.arm
        tick = 1.0 / self.scenario.control.rate
        length = arm.total_length
        largest_dl = arm.n_segments * arm.pitch_radius * arm.theta_max
        self.tendon_step = _bounded("tendon_step", tendon_step, largest_dl, "m")
        self.slide_step = _bounded("slide_step", slide_step, length, "m")
        self.bending_step = _bounded("bending_step", bending_step, arm.theta_max, "rad")
        self.tip_speed = _bounded("tip_speed", tip_speed, length / tick, "m/s")
        self.success_tolerance = _bounded("success_tolerance", success_tolerance, length, "m")
        self.success_speed = _bounded("success_speed", success_speed, length / tick, "m/s")
        self.start_noise = _bounded("start_noise", start_noise, largest_dl, "m", zero=True)
        self.rim_contact_limit = _count(
            "rim_contact_limit", rim_contact_limit, math.ceil(MAX_TIME / tick)
        )
        self.penetration_limit = _bounded(
            "penetration_limit", penetration_limit, arm.outer_radius, "m"
        )
        self.tracking_weight = _weight("tracking_weight", tracking_weight)
        self.tracking_scale = _bounded("tracking_scale", tracking_scale, length, "m")
        self.goal_offset_scale = _bounded("goal_offset_scale", goal_offset_scale, length, "m")
        self.progress_weight = _weight("progress_weight", progress_weight)
        self.rim_penalty = _weight("rim_penalty", rim_penalty)
        self.penetration_weight = _weight("penetration_weight", penetration_weight)
        self.success_bonus = _weight("success_bonus", success_bonus)
        if not isinstance(render_size, tuple | list) or len(render_size) != 2:
            raise InputError(
                f"render_size: expected (width, height) in pixels, got {render_size!r}"
            )
        for k, v in enumerate(render_size):
            checks.fields.integer(f"render_size[{k}]", v, minimum=16)
            if v > MAX_PIXELS:
                raise InputError(
                    f"render_size[{k}]: expected at most {MAX_PIXELS} pixels, got {v!r}"
                )
        self.render_size = (int(render_size[0]), int(render_size[1]))
        fixed_limit = None
        if time_limit is not None:
            fixed_limit = checks.fields.number(
                "time_limit", time_limit, minimum=tick, maximum=MAX_TIME, unit="s"
            )

        self.scene: Scene = build_scene(self.scenario)
        self._measure = Measurer(self.scene)  # the run loop's: indices and frame resolved once
        m = self.scene.model
        self.model = m
        self.data = mujoco.MjData(m)
        dt = float(m.opt.timestep)
        self.steps_per_tick = max(1, round(1.0 / (self.scenario.control.rate * dt)))
        self.tick = self.steps_per_tick * dt
        # frames come one per step: a video of them plays in real time
        self.metadata = {**type(self).metadata, "render_fps": 1.0 / self.tick}
        self.scene_info = self.scene.info()
        if self.scene_info.actuator != "length":
            raise InputError(
                f"{self.scenario.source}: [physics] actuator: the environments need tendon length "
                f'servos (actuator = "length"), got {self.scene_info.actuator!r}'
            )
        self.gains = gains_for(self.scenario)
        self._acts = self.scene.tendon_actuators
        self._slide_free = not self.scene.slide_locked
        self._cmd_index = (
            np.append(self._acts, self.scene.slide_actuator) if self._slide_free else self._acts
        )
        ctrl_range = m.actuator_ctrlrange[self._cmd_index]
        limited = m.actuator_ctrllimited[self._cmd_index].astype(bool)
        self._lo = np.where(limited, ctrl_range[:, 0], -np.inf)
        self._hi = np.where(limited, ctrl_range[:, 1], np.inf)
        rest = self.scene.rest_lengths
        self._rest = np.append(rest, 0.0) if self._slide_free else rest.copy()
        self._map = self._action_map()
        self.action_space = spaces.Box(-1.0, 1.0, shape=(self._map.size,), dtype=np.float32)

        plan = self._nominal_plan()
        self.plan: Plan = plan
        self.goal = self._goal(plan)
        self.time_limit = plan.end_time + TIME_MARGIN if fixed_limit is None else fixed_limit
        self.max_episode_steps = math.ceil(self.time_limit / self.tick - 1e-9)
        """Steps before truncation (what a registered spec's ``max_episode_steps`` says)."""
        self._layout = self._observation_layout()
        # A list of pairs, not a mapping: gymnasium 1.0 sorts a mapping's keys, which would
        # break the documented flat order on the oldest release the project admits.
        self.observation_space = spaces.Dict(
            [
                (key, spaces.Box(self._bound(s, s.low), self._bound(s, s.high), dtype=np.float32))
                for key, s in self._layout.items()
            ]
        )
        self._state_kind = int(mujoco.mjtState.mjSTATE_INTEGRATION)
        self._start_state, self._start_command = self._settle(plan)
        self._renderer: FrameRenderer | None = None
        self._viewer: mujoco.viewer.Handle | None = None
        self._threads: set[threading.Thread] = set()
        self._frame_clock = 0.0
        self.recorder: EpisodeRecorder | None = None
        """Set by :func:`softsim.envs.record` while it records an episode."""
        self._command = self._start_command.copy()
        self._prev_tip = np.zeros(3)
        self._prev_distance = 0.0
        self._ref = (np.zeros((self.scene.design.n_segments, 2)), 0.0, np.zeros(3))
        self._sensor = Sensor(self._sensing, self.scenario.control.rate)
        self._rim_steps = 0
        self._steps = 0
        self._done = True
        self._status = "not started"

    # the task's part ---------------------------------------------------------------------------
    def _check_scenario(self, scenario: Scenario) -> None:
        """Refuse a scenario the task cannot use (an :class:`InputError` naming it)."""

    def _nominal_plan(self) -> Plan:
        """The plan whose start the arm is settled at (every episode's plan starts the same)."""
        raise NotImplementedError

    def _episode_plan(self, rng: np.random.Generator, options: dict[str, Any]) -> Plan:
        """The plan of a new episode (drawn with the environment's seeded generator; ``options``
        are the checked reset options)."""
        raise NotImplementedError

    def _goal(self, plan: Plan) -> np.ndarray:
        """Where the tip must end up (hole frame, m): the plan's last checkpoint or sample."""
        if plan.checkpoints:
            return np.asarray(plan.checkpoints[-1].point, float)
        return np.asarray(plan.tip_reference[-1], float)

    # spaces ------------------------------------------------------------------------------------
    def _action_map(self) -> ActionMap:
        plant = Plant(
            self._lo,
            self._hi,
            self._slide_free,
            self.scene_info,
            self.scene.rest_lengths,
            self.gains.pretension,
        )
        if self.actions == "bending":
            return BendingActions(plant, self.bending_step, self.slide_step)
        if self.actions == "tip":
            return TipActions(plant, self.tip_speed, self.tick)
        steps = np.full(self._cmd_index.size, self.tendon_step)
        if self._slide_free:
            steps[-1] = self.slide_step
        return ActionMap(plant, steps)

    def _bound(self, s: Scaled, value: np.ndarray) -> np.ndarray:
        out = value if self.normalize else value * s.scale
        return np.asarray(out, np.float32)

    def _observation_layout(self) -> OrderedDict[str, Scaled]:
        """Each observation key's scale and normalised bounds, in :data:`OBSERVATION_ORDER`.

        Positions are bounded by the arm's reach from its base (base at z = d - L on the slide's
        range of d), bending vectors by theta_max, commands by the actuators' ranges.
        """
        design = self.scene.design
        n, n_ten = design.n_segments, self._acts.size
        length, theta = design.total_length, design.theta_max
        dl = n * design.pitch_radius * theta
        s_lo, s_hi = self.scene_info.slide_range if self._slide_free else (0.0, 0.0)
        reach_lo = np.array([-1.0, -1.0, (s_lo - 2.0 * length) / length]) - MARGIN
        reach_hi = np.array([1.0, 1.0, s_hi / length]) + MARGIN

        def box(
            scale: float | np.ndarray, low: float | np.ndarray, high: float | np.ndarray, size: int
        ) -> Scaled:
            return Scaled(
                np.broadcast_to(np.asarray(scale, float), (size,)).copy(),
                np.broadcast_to(np.asarray(low, float), (size,)).copy(),
                np.broadcast_to(np.asarray(high, float), (size,)).copy(),
            )

        position = box(length, reach_lo, reach_hi, 3)
        angles = box(theta, -ANGLE_BOUND, ANGLE_BOUND, 2 * n)
        slide = box(length, s_lo / length, s_hi / length, 1)
        keys: dict[str, Scaled] = {}
        gives = self._gives
        if "tip" in gives:
            keys["tip"] = position
        if "tip_axis" in gives:
            keys["tip_axis"] = box(1.0, -1.0, 1.0, 3)
        if "bending" in gives:
            keys["bending"] = angles
        if "entry" in gives:
            if self.scene.hole_radius is not None:
                r = self.scene.hole_radius
                keys["entry"] = box(
                    [r, r, 1.0], [-ENTRY_BOUND, -ENTRY_BOUND, 0], [*[ENTRY_BOUND] * 2, 1], 3
                )
        if "tendon_length" in gives:
            keys["tendon_lengths"] = box(dl, -STRAIN_BOUND, STRAIN_BOUND, n_ten)
        if "tendon_tension" in gives:
            keys["tendon_tensions"] = box(design.max_tension, 0.0, TENSION_BOUND, n_ten)
        if self._slide_free:
            keys["insertion"] = slide
        if self.actions == "tendons":
            lo = self._lo[:n_ten] - self.scene.rest_lengths
            hi = self._hi[:n_ten] - self.scene.rest_lengths
            cmd = box(dl, lo / dl, hi / dl, n_ten)
        else:
            cmd = box(theta, -1.0, 1.0, 2 * n)
        if self._slide_free:
            cmd = Scaled(
                *(
                    np.append(a, b)
                    for a, b in zip(
                        (cmd.scale, cmd.low, cmd.high),
                        (slide.scale, slide.low, slide.high),
                        strict=True,
                    )
                )
            )
        keys["command"] = cmd
        keys["tip_reference"] = position
        keys["bending_reference"] = angles
        if self._slide_free:
            keys["insertion_reference"] = slide
        keys["goal"] = position
        if "tip" in gives:
            reach = (reach_hi - reach_lo) * length / self.goal_offset_scale
            keys["goal_offset"] = box(self.goal_offset_scale, -reach, reach, 3)
        keys["time"] = box(self.time_limit, 0.0, 1.0, 1)
        return OrderedDict((k, keys[k]) for k in OBSERVATION_ORDER if k in keys)

    def flat_layout(self) -> list[tuple[str, slice]]:
        """Where each key lies in ``FlattenObservation``'s vector (its documented order)."""
        out, start = [], 0
        for key, s in self._layout.items():
            out.append((key, slice(start, start + s.scale.size)))
            start += s.scale.size
        return out

    def observation_scale(self, key: str) -> np.ndarray:
        """The SI value of one normalised unit of each entry of ``key`` (1 with
        ``normalize=False``)."""
        if key not in self._layout:
            raise InputError(f"key: expected one of {', '.join(self._layout)}, got {key!r}")
        s = self._layout[key].scale
        return s.copy() if self.normalize else np.ones_like(s)

    # start -------------------------------------------------------------------------------------
    def _settle(self, plan: Plan) -> tuple[np.ndarray, np.ndarray]:
        """The arm at rest under the feed-forward command of the plan's start (the scenario's
        pre-roll simulated with it held), as a MuJoCo state and the command it holds."""
        ff = Compensated(self.gains, self.scenario.control.rate)
        ff.prepare(self.scene_info, plan)
        command = self._command_vector(ff.command(0.0, None))
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        d.ctrl[self._cmd_index] = command
        mujoco.mj_forward(m, d)
        n_pre = math.ceil(self.scenario.run.preroll / self.tick - 1e-9)
        if n_pre:
            mujoco.mj_step(m, d, nstep=n_pre * self.steps_per_tick)
        cause = instability(self.data, np.zeros_like(warning_counts(self.data)))
        if cause is not None:
            raise InputError(
                f"{self.scenario.source}: the arm does not settle at the start ({cause})"
            )
        d.time = 0.0
        state = np.empty(mujoco.mj_stateSize(m, self._state_kind))
        mujoco.mj_getState(m, d, state, self._state_kind)
        return state, command

    def _command_vector(self, cmd: Command) -> np.ndarray:
        """A controller's command as this environment's command vector (tendons, then slide)."""
        out = np.asarray(cmd.tendons, float)
        if self._slide_free:
            out = np.append(out, 0.0 if cmd.slide is None else cmd.slide)
        return np.clip(out, self._lo, self._hi)

    def action_for(self, cmd: Command) -> np.ndarray:
        """The action that moves the current commands to a controller's :class:`Command` (as far
        as one step's bounds allow): how a controller is driven through this environment
        (``actions="tendons"`` only)."""
        if self.actions != "tendons":
            raise InputError(
                f"action_for: needs actions='tendons' (a controller commands tendon lengths), "
                f"this environment has actions={self.actions!r}"
            )
        change = (self._command_vector(cmd) - self._command) / self._map.steps
        return np.clip(change, -1.0, 1.0).astype(np.float32)

    # the Gymnasium API -------------------------------------------------------------------------
    def _check_options(self, options: object) -> dict[str, Any]:
        if options is None:
            return {}
        if not isinstance(options, dict):
            raise InputError(f"options: expected a dict or None, got {shown(options)}")
        unknown = sorted(str(k) for k in options if k not in self.reset_options)
        if unknown:
            known = ", ".join(self.reset_options) if self.reset_options else "none"
            raise InputError(
                f"options: unknown {', '.join(repr(k) for k in unknown)}; "
                f"{self.spec_id} accepts {known}"
            )
        return dict(options)

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, np.ndarray], dict[str, Any]]:
        """A new episode: the task's plan for it and the arm at rest at its start, each start
        command offset by a seeded uniform amount within ``start_noise``."""
        opts = self._check_options(options)
        if seed is not None and (
            isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0
        ):
            raise InputError(f"seed: expected None or an integer >= 0, got {shown(seed)}")
        super().reset(seed=seed)
        self.plan = self._episode_plan(self.np_random, opts)
        self.goal = self._goal(self.plan)
        m, d = self.model, self.data
        mujoco.mj_resetData(m, d)
        mujoco.mj_setState(m, d, self._start_state, self._state_kind)
        noise = self.np_random.uniform(-1.0, 1.0, self._start_command.size) * self.start_noise
        self._command = np.clip(self._start_command + noise, self._lo, self._hi)
        self._map.reset(self._command, self.plan.bending[0])
        d.ctrl[self._cmd_index] = self._command
        mujoco.mj_forward(m, d)
        self._warnings0 = warning_counts(d)
        self._rim_steps = 0
        self._steps = 0
        self._done = False
        self._status = "running"
        # the sensor's noise stream is drawn from the episode's seed too
        seed = int(self.np_random.integers(2**31 - 1))
        self._sensor = Sensor(
            dataclasses.replace(self._sensing, seed=seed), self.scenario.control.rate
        )
        self._sensor.reset(self.scene_info)
        meas = self._measure(d)
        self._prev_tip = meas.tip
        self._prev_distance = float(np.linalg.norm(meas.tip - self.goal))
        self._reference()
        if self.recorder is not None:
            self.recorder.start(self, meas)
        obs = self._observe(self._sensor.read(meas))
        info = self._info(meas, 0, 0.0, False)
        if self.render_mode == "human":
            self._show()
        return obs, info

    def _action(self, action: object) -> np.ndarray:
        """The action as floats in [-1, 1], or one clear error naming what was wrong."""
        n = self._map.size
        expected = f"{n} finite numbers in [-1, 1] (shape ({n},))"
        try:
            a = np.asarray(action, dtype=float)
        except (TypeError, ValueError):
            raise InputError(f"action: expected {expected}, got {shown(action)}") from None
        if a.shape != (n,) or not np.all(np.isfinite(a)):
            raise InputError(f"action: expected {expected}, got {shown(action)}")
        return np.clip(a, -1.0, 1.0)

    def step(
        self, action: np.ndarray
    ) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        """One control tick: the action space's map turns the action into new commands (ramped
        over the tick's physics steps), then the arm is measured, scored and checked."""
        if self._done:
            raise RuntimeError(f"{self.spec_id}: step() after the episode ended; call reset()")
        a = self._action(action)
        prev = self._command
        new = self._map.apply(a)
        self._command = new
        m, d = self.model, self.data
        n = self.steps_per_tick
        for k in range(1, n + 1):
            d.ctrl[self._cmd_index] = prev + (k / n) * (new - prev)
            mujoco.mj_step(m, d)
        self._steps += 1
        cause = instability(self.data, self._warnings0)
        if cause is not None:
            return self._unstable(cause)
        rim, pen = self._contacts()
        if rim:
            self._rim_steps += 1
        meas = self._measure(d)
        speed = float(np.linalg.norm(meas.tip - self._prev_tip)) / self.tick
        self._prev_tip = meas.tip
        error = float(np.linalg.norm(meas.tip - self._reference()[2]))
        to_goal = float(np.linalg.norm(meas.tip - self.goal))
        success = to_goal <= self.success_tolerance and speed <= self.success_speed
        steps_left = max(0, self.max_episode_steps - self._steps)
        terms = {
            "tracking": self.tracking_weight * math.exp(-error / self.tracking_scale),
            "progress": self.progress_weight * (self._prev_distance - to_goal),
            "rim": -self.rim_penalty * float(rim > 0),
            "penetration": -self.penetration_weight * pen,
            # the steps left would each have earned at most the tracking weight: with the
            # default weights reaching the goal early never pays less than tracking to the limit
            "success": self.success_bonus * steps_left if success else 0.0,
        }
        self._prev_distance = to_goal
        reward = sum(terms.values())
        terminated = success
        if success:
            self._status = "completed"
        elif self._rim_steps > self.rim_contact_limit:
            terminated = True
            self._status = f"hole-rim contact for more than {self.rim_contact_limit} steps"
        elif pen > self.penetration_limit:
            terminated = True
            self._status = f"penetration {pen * 1e3:.2f} mm past {self.penetration_limit * 1e3} mm"
        truncated = not terminated and self._steps >= self.max_episode_steps
        if truncated:
            self._status = f"time limit {self.time_limit:.2f} s"
        self._done = terminated or truncated
        info = self._info(meas, rim, pen, success, error=error, to_goal=to_goal, speed=speed)
        info["reward_terms"] = terms
        if self.recorder is not None:
            self.recorder.take(self, meas)
        obs = self._observe(self._sensor.read(meas))
        if self.render_mode == "human":
            self._show()
        return obs, float(reward), terminated, truncated, info

    def render(self) -> np.ndarray | None:  # type: ignore[override]
        """An RGB frame (height, width, 3) of the arm with the plan's path, goal and planned
        body drawn in (``render_mode="rgb_array"``); ``"human"`` updates the viewer (and returns
        None, as does no render mode)."""
        if self.render_mode == "human":
            self._show()
            return None
        if self.render_mode != "rgb_array":
            return None
        if self._renderer is None:
            self._renderer = FrameRenderer(self.model, *self.render_size)
            # the tracking camera follows the tip from far enough to show the goal and the arm
            self._renderer.camera(TRACK_CAMERA).distance = RENDER_DISTANCE
        return self._renderer.render(self.data, [TRACK_CAMERA], self.overlays()).copy()

    def _show(self) -> None:
        """``render_mode="human"``: MuJoCo's viewer on the arm with softsim's overlays, one frame
        per step, paced to real time (the viewer of ``softsim view``)."""
        from softsim.render import live

        if self._viewer is None:
            live.check_display()
            from mujoco import viewer

            self._threads = set(threading.enumerate())
            self._viewer = viewer.launch_passive(self.model, self.data)
            self._drawer = OverlayDrawer()
            self._frame_clock = _time.perf_counter()
        if not self._viewer.is_running():
            return
        with self._viewer.lock():
            live.draw(self._viewer.user_scn, self.overlays(), self._drawer)
        self._viewer.set_texts(
            [
                (
                    None,
                    mujoco.mjtGridPos.mjGRID_TOPRIGHT,
                    "time\ngoal distance",
                    f"{self.time:.2f} s\n"
                    f"{1e3 * float(np.linalg.norm(self._prev_tip - self.goal)):.1f} mm",
                )
            ]
        )
        self._viewer.sync()
        self._frame_clock += self.tick
        _time.sleep(max(0.0, self._frame_clock - _time.perf_counter()))
        self._frame_clock = max(self._frame_clock, _time.perf_counter() - self.tick)

    def close(self) -> None:
        """Free the renderer's GL context and close the viewer (safe to call twice)."""
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        if self._viewer is not None:
            self._viewer.close()
            self._viewer = None
            for thread in set(threading.enumerate()) - self._threads:  # the window's thread
                thread.join(timeout=5.0)

    # pieces ------------------------------------------------------------------------------------
    @property
    def spec_id(self) -> str:
        """The registered id of this environment (or the task's name)."""
        return self.spec.id if self.spec is not None else self.task

    @property
    def time(self) -> float:
        """Simulated time since the episode's start (s)."""
        return float(self.data.time)

    @property
    def command(self) -> np.ndarray:
        """The current actuator commands: tendon lengths, then the slide when it is free (m)."""
        return self._command.copy()

    @property
    def status(self) -> str:
        """``"running"``, ``"completed"`` or why the episode ended (as ``info["status"]``)."""
        return self._status

    def _unstable(
        self, cause: str
    ) -> tuple[dict[str, np.ndarray], float, bool, bool, dict[str, Any]]:
        """The last step of an episode whose physics went unstable (observation of the last
        finite state, clipped to the space)."""
        t = float(self.data.time)
        self._status = f"unstable: {cause} at t = {t:.4f} s"
        self._done = True
        meas = self._measure(self.data)
        finite = {
            f.name: np.nan_to_num(getattr(meas, f.name))
            for f in dataclasses.fields(meas)
            if getattr(meas, f.name) is not None
        }
        finite["insertion"] = float(finite["insertion"])
        meas = dataclasses.replace(meas, **finite)
        self._reference()
        info = self._info(meas, 0, 0.0, False)
        if self.recorder is not None:
            self.recorder.take(self, meas, clean=True)
        return self._observe(self._sensor.read(meas)), 0.0, True, False, info

    def _contacts(self) -> tuple[int, float]:
        """Hole-rim contacts and the deepest environment penetration (m) of the arm now."""
        d = self.data
        n = d.ncon
        if not n:
            return 0, 0.0
        sc = self.scene
        g = d.contact.geom[:n]
        arm = sc.arm_geom[g]
        other = np.where(arm[:, 0], g[:, 1], g[:, 0])
        touching = (arm[:, 0] ^ arm[:, 1]) & sc.env_geom[other]
        if not touching.any():
            return 0, 0.0
        rim = int(np.sum(touching & sc.rim_geom[other]))
        pen = float(np.max(np.maximum(0.0, -d.contact.dist[:n][touching])))
        return rim, pen

    def _observe(self, meas: Measurement) -> dict[str, np.ndarray]:
        """The observation: the sensing mode's measurement ``meas`` (what its sensors give), the
        action space's command and the plan's reference, scaled and clipped to the space."""
        w_ref, depth_ref, tip_ref = self._ref
        si: dict[str, Any] = {}
        gives = self._gives
        if "tip" in gives:
            si["tip"] = meas.tip
        if "tip_axis" in gives:
            si["tip_axis"] = meas.tip_axis
        if "bending" in gives:
            si["bending"] = np.asarray(meas.bending).reshape(-1)
        if "entry" in gives:
            if "entry" in self._layout:
                entry = np.zeros(3)
                if meas.entry is not None:
                    entry[:2] = meas.entry
                    entry[2] = 1.0
                si["entry"] = entry
        if "tendon_length" in gives:
            si["tendon_lengths"] = np.asarray(meas.tendon_length) - self.scene.rest_lengths
        if "tendon_tension" in gives:
            si["tendon_tensions"] = meas.tendon_tension
        si["insertion"] = meas.insertion
        state = self._map.state()
        if self.actions == "tendons":
            state = state - self._rest
        si["command"] = state
        si["tip_reference"] = tip_ref
        si["bending_reference"] = np.asarray(w_ref).reshape(-1)
        si["insertion_reference"] = depth_ref
        si["goal"] = self.goal
        if "goal_offset" in self._layout:
            si["goal_offset"] = self.goal - np.asarray(meas.tip, float)
        si["time"] = self.time
        obs: dict[str, np.ndarray] = {}
        for key, s in self._layout.items():
            value = np.asarray(si[key], float).reshape(-1)
            if self.normalize:
                value = value / s.scale
            box = self.observation_space.spaces[key]
            obs[key] = np.clip(value.astype(np.float32), box.low, box.high)
        return obs

    def _reference(self) -> tuple[np.ndarray, float, np.ndarray]:
        """The plan now: bending vectors (n, 2), insertion depth and tip reference (kept for
        the observation of this step)."""
        w, depth, tip, _ = self.plan.sample_many(np.array([float(self.data.time)]))
        self._ref = (w[0], float(depth[0]), tip[0])
        return self._ref

    def _info(
        self,
        meas: Measurement,
        rim: int,
        pen: float,
        success: bool,
        *,
        error: float | None = None,
        to_goal: float | None = None,
        speed: float = 0.0,
    ) -> dict[str, Any]:
        tip = np.asarray(meas.tip, float)
        if error is None:
            error = float(np.linalg.norm(tip - self._ref[2]))
        if to_goal is None:
            to_goal = float(np.linalg.norm(tip - self.goal))
        return {
            "success": bool(success),
            "is_success": bool(success),
            "status": self._status,
            "time_s": float(self.data.time),
            "tip_error_m": float(error),
            "goal_distance_m": float(to_goal),
            "tip_speed_m_per_s": float(speed),
            "rim_contacts": int(rim),
            "rim_contact_steps": int(self._rim_steps),
            "penetration_m": float(pen),
        }

    def overlays(self) -> FrameOverlays:
        """What the frames draw over the scene now (world frame): the plan's path, the goal and
        the planned body."""
        w = self.scene.world_from_hole

        def world(p: np.ndarray) -> np.ndarray:
            return np.asarray(p, float) @ w[:3, :3].T + w[:3, 3]

        plan = self.plan
        path = plan.path_points if plan.path_points.shape[0] > 1 else plan.tip_reference
        t = np.array([float(self.data.time)])
        _, depth, _, _ = plan.sample_many(t)
        ghost = backbone_points(
            plan.configs_at(t), depth, self.scene.design, self.scene.backbone_arclength
        )[0]
        return FrameOverlays(
            path=world(path),
            targets=world(self.goal[None, :]),
            ghost=world(ghost),
            ghost_radius=self.scene.design.outer_radius,
            legend=False,
        )
