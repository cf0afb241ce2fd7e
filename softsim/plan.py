"""A Plan: time-stamped arm configurations, insertion depths and tip references for a run.

The planners (``softsim.ik``, ``softsim.traction``) give configurations at discrete samples; a
:class:`Plan` puts them on a time axis and interpolates between samples: bending vectors
``w = theta (cos phi, sin phi)`` linearly (no angle wrapping, no theta = 0 singularity, SPEC 1),
insertion depth and tip reference linearly. Tip references and paths are in the hole frame (see
:mod:`softsim.trajectory`): with insertion depth d the arm base is at (0, 0, d - L_tot).

Constructors:

- :func:`point_to_point`: IK at each target, quintic timing in w from the previous configuration
  (zero end speed and acceleration), a settling hold at each target (the paper's targets);
- :func:`from_ik_trajectory`: a tip line or arc solved by ``softsim.ik.solve_path`` (SPEC 6.9),
  with an approach from the straight arm, a hold and a settling hold at the end;
- :func:`from_traction`: a head-traction plan from ``softsim.traction.follow``: a straight lead-in
  to the hole, then the insertion steps on a quintic time law at a chosen mean speed;
Making the plan a :class:`softsim.scenario.Scenario` describes is
:func:`softsim.pipeline.from_scenario`'s job.
"""

from __future__ import annotations

import math
import time as _time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from softsim import ik
from softsim import kinematics as kin
from softsim.design import ArmDesign
from softsim.errors import InputError
from softsim.timing import arc_points as arc_points  # re-export: moved to softsim.timing
from softsim.timing import line_points as line_points  # re-export: moved to softsim.timing
from softsim.timing import quintic

if TYPE_CHECKING:
    from softsim.paths import Path
    from softsim.traction import TractionResult

SAMPLE_RATE = 100.0
"""Samples per second of the plans built here for smooth motions (quintic moves)."""


@dataclass(frozen=True)
class Checkpoint:
    """A point the tip must have reached (and settled on) by ``time``."""

    time: float
    point: tuple[float, float, float]
    label: str


@dataclass(frozen=True)
class PlanSample:
    """The plan at one instant."""

    config: np.ndarray
    bending: np.ndarray
    depth: float
    tip_reference: np.ndarray
    state: str


@dataclass(frozen=True)
class Plan:
    """Time-stamped configurations, insertion depths and tip references.

    Attributes:
        design: the arm the configurations belong to.
        time: ``(T,)`` sample times, increasing from 0 (s).
        config: ``(T, n, 2)`` (theta, phi) per segment (rad).
        depth: ``(T,)`` insertion depth d (m).
        tip_reference: ``(T, 3)`` where the tip should be (hole frame, m).
        kind: ``"targets"``, ``"line"``, ``"arc"`` or ``"traction"``.
        state: ``(T,)`` head-traction state A-D, "" where it does not apply.
        checkpoints: targets with the time by which each must be met.
        path_points: dense reference path polyline (hole frame), ``(0, 3)`` if none.
        slide_locked: True when the arm base stays fixed (free-space plans).
        plan_time_s: time the planner took (s).
        status: ``"completed"`` or why the planner stopped early (the partial plan is kept).
        info: planner details for the report (method, fallbacks, ...).
    """

    design: ArmDesign
    time: np.ndarray
    config: np.ndarray
    depth: np.ndarray
    tip_reference: np.ndarray
    kind: str
    state: np.ndarray
    checkpoints: tuple[Checkpoint, ...] = ()
    path_points: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    slide_locked: bool = True
    plan_time_s: float = 0.0
    status: str = "completed"
    info: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        t = np.asarray(self.time, float)
        n = self.design.n_segments
        q = np.asarray(self.config, float).reshape(t.shape[0], n, 2)
        if t.ndim != 1 or t.size < 1 or np.any(np.diff(t) < 0.0) or abs(t[0]) > 1e-12:
            raise InputError("Plan.time: expected increasing sample times starting at 0 s")
        object.__setattr__(self, "time", t)
        object.__setattr__(self, "config", q)
        object.__setattr__(self, "depth", np.asarray(self.depth, float).reshape(t.shape))
        object.__setattr__(self, "tip_reference", np.asarray(self.tip_reference, float))
        st = np.asarray(self.state, dtype=str)
        if st.shape != t.shape:
            st = np.full(t.shape, "", dtype="<U1")
        object.__setattr__(self, "state", st)
        object.__setattr__(self, "path_points", np.asarray(self.path_points, float).reshape(-1, 3))
        object.__setattr__(self, "_w", kin.bending_vectors(q))

    @property
    def duration(self) -> float:
        """Time of the last sample (s)."""
        return float(self.time[-1])

    @property
    def bending(self) -> np.ndarray:
        """``(T, n, 2)`` bending vectors of the samples."""
        return self._w  # type: ignore[attr-defined, no-any-return]

    @property
    def end_time(self) -> float:
        """Time by which the plan's last checkpoint is due (its duration if it has none)."""
        return max([self.duration, *[c.time for c in self.checkpoints]])

    def _locate(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        tt = np.clip(np.asarray(t, float), 0.0, self.duration)
        i = np.clip(np.searchsorted(self.time, tt, side="right") - 1, 0, self.time.size - 1)
        j = np.minimum(i + 1, self.time.size - 1)
        span = self.time[j] - self.time[i]
        with np.errstate(invalid="ignore", divide="ignore"):
            a = np.where(span > 0.0, (tt - self.time[i]) / np.where(span > 0, span, 1.0), 0.0)
        return i, a

    def sample_many(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Bending vectors ``(S, n, 2)``, depths ``(S,)``, tip references ``(S, 3)``, states.

        Outside ``[0, duration]`` the plan holds its first or last sample.
        """
        i, a = self._locate(t)
        j = np.minimum(i + 1, self.time.size - 1)
        w = self.bending[i] + a[:, None, None] * (self.bending[j] - self.bending[i])
        d = self.depth[i] + a * (self.depth[j] - self.depth[i])
        p = self.tip_reference[i] + a[:, None] * (self.tip_reference[j] - self.tip_reference[i])
        return w, d, p, self.state[i]

    def sample(self, t: float) -> PlanSample:
        """The plan at time t (s)."""
        w, d, p, s = self.sample_many(np.array([t]))
        i, _ = self._locate(np.array([t]))
        q = kin.config_from_bending(w[0], previous_phi=self.config[i[0], :, 1])
        return PlanSample(
            config=q, bending=w[0], depth=float(d[0]), tip_reference=p[0], state=str(s[0])
        )

    def configs_at(self, t: np.ndarray) -> np.ndarray:
        """``(S, n, 2)`` configurations at times t (phi kept from the sample where theta = 0)."""
        w, _, _, _ = self.sample_many(t)
        i, _ = self._locate(t)
        return kin.config_from_bending(w, previous_phi=self.config[i, :, 1])


def base_frames(depth: np.ndarray, design: ArmDesign) -> np.ndarray:
    """Arm base poses in the hole frame for insertion depths d: Trans(0, 0, d - L_tot)."""
    d = np.asarray(depth, float)
    t = np.broadcast_to(np.eye(4), (*d.shape, 4, 4)).copy()
    t[..., 2, 3] = d - design.total_length
    return t


def backbone_points(
    config: np.ndarray, depth: np.ndarray, design: ArmDesign, arclength: np.ndarray
) -> np.ndarray:
    """Constant-curvature backbone points at the given arc lengths, hole frame.

    Args:
        config: ``(S, n, 2)`` configurations.
        depth: ``(S,)`` insertion depths.
        arclength: ``(P,)`` arc lengths from the base, 0..L_tot (clipped).
    Returns:
        ``(S, P, 3)`` points.
    """
    q = np.asarray(config, float)
    lengths = design.lengths
    s = np.clip(np.asarray(arclength, float), 0.0, design.total_length)
    edges = np.concatenate([[0.0], np.cumsum(lengths)])
    seg = np.clip(np.searchsorted(edges, s, side="right") - 1, 0, design.n_segments - 1)
    u = s - edges[seg]
    frames = kin.chain_frames(q, lengths, base_frames(depth, design))
    theta = q[:, seg, 0]
    phi = q[:, seg, 1]
    local = kin.arc_transform(theta, phi, lengths[seg], np.broadcast_to(u, theta.shape))
    world = frames[:, seg] @ local
    return world[..., :3, 3]


def hole_from_base(points: np.ndarray, design: ArmDesign, depth: float = 0.0) -> np.ndarray:
    """Base-frame points -> hole frame with the base at insertion depth ``depth``."""
    p = np.array(points, float)
    p[..., 2] += depth - design.total_length
    return p


def _tip_in_hole(config: np.ndarray, depth: np.ndarray, design: ArmDesign) -> np.ndarray:
    return kin.tip_position(config, design.lengths, base_frames(depth, design))


def _quintic_move(
    w0: np.ndarray, w1: np.ndarray, duration: float, rate: float
) -> tuple[np.ndarray, np.ndarray]:
    """Times (after the move's start, excluding 0) and bending vectors of a quintic move."""
    k = max(2, math.ceil(duration * rate))
    tau = np.arange(1, k + 1) / k
    lam = quintic(tau)
    w = w0 + lam[:, None, None] * (w1 - w0)
    return tau * duration, w


def _hold(w: np.ndarray, duration: float, rate: float) -> tuple[np.ndarray, np.ndarray]:
    if duration <= 0.0:
        return np.zeros(0), np.zeros((0, *w.shape))
    k = max(1, math.ceil(duration * rate / 10.0))
    t = np.arange(1, k + 1) / k * duration
    return t, np.broadcast_to(w, (k, *w.shape)).copy()


class _Builder:
    """Accumulates (time, w, tip reference) segments of a free-space plan."""

    def __init__(self, design: ArmDesign, w0: np.ndarray) -> None:
        self.design = design
        self.t = [0.0]
        self.w = [np.asarray(w0, float)]
        self.ref: list[np.ndarray | None] = [None]

    @property
    def now(self) -> float:
        return self.t[-1]

    def extend(self, dt: np.ndarray, w: np.ndarray, ref: np.ndarray | None = None) -> None:
        start = self.now
        for i in range(dt.shape[0]):
            self.t.append(start + float(dt[i]))
            self.w.append(w[i])
            self.ref.append(None if ref is None else ref[i])

    def move(self, w1: np.ndarray, duration: float) -> None:
        self.extend(*_quintic_move(self.w[-1], w1, duration, SAMPLE_RATE))

    def hold(self, duration: float, ref: np.ndarray | None = None) -> None:
        dt, w = _hold(self.w[-1], duration, SAMPLE_RATE)
        self.extend(dt, w, None if ref is None else np.broadcast_to(ref, (dt.size, 3)))

    def arrays(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        t = np.asarray(self.t)
        w = np.stack(self.w)
        q = kin.config_from_bending(w)
        depth = np.zeros_like(t)
        tip = _tip_in_hole(q, depth, self.design)
        ref = np.array([tip[i] if r is None else r for i, r in enumerate(self.ref)])
        return t, q, depth, ref


def point_to_point(
    targets: np.ndarray,
    design: ArmDesign | None = None,
    move_time: float = 2.0,
    settle_time: float = 2.0,
    start_hold: float = 0.2,
    **posture: Any,
) -> Plan:
    """Straight arm -> each target in turn (arm base frame, m), quintic in w, settling at each.

    The tip reference during a move is the planned configuration's tip; at a target it is the
    target. One checkpoint per target at the end of its settling hold.
    """
    design = design or ArmDesign()
    pts = np.asarray(targets, float).reshape(-1, 3)
    start = _time.perf_counter()
    solutions = [ik.solve(p, design, **posture) for p in pts]
    plan_time = _time.perf_counter() - start
    n = design.n_segments
    b = _Builder(design, np.zeros((n, 2)))
    b.hold(start_hold)
    checkpoints = []
    hole_targets = hole_from_base(pts, design)
    for i, sol in enumerate(solutions):
        b.move(kin.bending_vectors(np.asarray(sol.config, float)), move_time)
        b.hold(settle_time, hole_targets[i])
        checkpoints.append(Checkpoint(b.now, tuple(hole_targets[i]), f"target {i + 1}"))
    t, q, depth, ref = b.arrays()
    # the configuration's own tip is the target to ~1e-12 m; use the exact target once reached
    return Plan(
        design=design,
        time=t,
        config=q,
        depth=depth,
        tip_reference=ref,
        kind="targets",
        state=np.full(t.shape, "", dtype="<U1"),
        checkpoints=tuple(checkpoints),
        slide_locked=True,
        plan_time_s=plan_time,
        info={
            "targets_base_frame": pts.tolist(),
            "ik_tip_error_max_m": float(max(float(s.tip_error) for s in solutions)),
        },
    )


def from_ik_trajectory(
    ik_traj: ik.IKTrajectory,
    design: ArmDesign,
    kind: str,
    duration: float,
    approach_time: float = 2.0,
    hold_time: float = 1.0,
    settle_time: float = 1.5,
    path_points_base: np.ndarray | None = None,
    plan_time_s: float = 0.0,
) -> Plan:
    """Plan of a tip trajectory solved by ``softsim.ik.solve_path`` (targets in the base frame).

    The arm moves from straight to the first sample's configuration (quintic), holds, then passes
    the samples at equal time steps over ``duration`` (their spacing along the curve already
    follows the quintic law of SPEC 6.9) and settles on the last one.
    """
    q = np.asarray(ik_traj.config, float)
    targets = hole_from_base(np.asarray(ik_traj.targets, float), design)
    w_samples = kin.bending_vectors(q)
    b = _Builder(design, np.zeros((design.n_segments, 2)))
    b.move(w_samples[0], approach_time)
    b.hold(hold_time, targets[0])
    k = q.shape[0]
    dt = np.arange(1, k) / (k - 1) * duration
    b.extend(dt, w_samples[1:], targets[1:])
    b.hold(settle_time, targets[-1])
    t, qq, depth, ref = b.arrays()
    path = (
        np.zeros((0, 3)) if path_points_base is None else hole_from_base(path_points_base, design)
    )
    checkpoints = (Checkpoint(b.now, tuple(targets[-1]), "end of the path"),)
    return Plan(
        design=design,
        time=t,
        config=qq,
        depth=depth,
        tip_reference=ref,
        kind=kind,
        state=np.full(t.shape, "", dtype="<U1"),
        checkpoints=checkpoints,
        path_points=path,
        slide_locked=True,
        plan_time_s=plan_time_s,
        info={"samples": k, "ik_tip_error_max_m": float(np.max(ik_traj.tip_error))},
    )


def extended_path_points(
    path: Path, before: float, after: float = 0.05, density: float = 4000.0
) -> np.ndarray:
    """Dense polyline of a traction path, extended along the axis before E and straight after."""
    length = float(path.length)
    k = max(2, math.ceil(length * density) + 1)
    inside = np.asarray(path.points(np.linspace(0.0, length, k)), float)
    kb = max(2, math.ceil(before * density) + 1)
    behind = np.stack([np.zeros(kb), np.zeros(kb), np.linspace(-before, 0.0, kb)], axis=1)
    tangent = np.asarray(path.tangents(np.array([length])), float).reshape(3)
    tangent = tangent / np.linalg.norm(tangent)
    ka = max(2, math.ceil(after * density) + 1)
    past = inside[-1] + np.linspace(0.0, after, ka)[:, None] * tangent
    return np.concatenate([behind[:-1], inside, past[1:]])


def from_traction(
    tplan: TractionResult,
    design: ArmDesign,
    path: Path,
    speed: float = 0.05,
    settle_time: float = 2.0,
    plan_time_s: float = 0.0,
) -> Plan:
    """Plan of a traction plan: the insertion steps, then a settling hold at the end.

    The run starts at insertion depth 0 (state A: the straight arm's tip at the hole centre). The
    tip's arc length along the path follows one quintic time law whose mean speed is ``speed``,
    so the run starts and ends at rest.
    """
    depth = np.asarray(tplan.depth, float)
    q = np.asarray(tplan.config, float)
    ref = np.asarray(tplan.reference, float)
    s_path, _ = path.closest(ref)
    s_path = np.maximum.accumulate(np.asarray(s_path, float))
    total = max(float(s_path[-1]), 1e-9)
    move_time = max(total / speed, 1e-3)
    grid = np.linspace(0.0, 1.0, 2001)
    lam = quintic(grid)
    times = np.maximum.accumulate(move_time * np.interp(s_path / total, lam, grid))
    configs, depths, refs = q, depth, ref
    states = np.asarray(tplan.state, dtype=str)
    if settle_time > 0.0:
        times = np.append(times, times[-1] + settle_time)
        configs = np.concatenate([configs, configs[-1:]])
        depths = np.append(depths, depths[-1])
        refs = np.concatenate([refs, refs[-1:]])
        states = np.append(states, states[-1])
    times = times - times[0]
    end = ref[-1]
    status = str(tplan.status)
    checkpoints = (Checkpoint(float(times[-1]), tuple(end), "inspection point"),)
    return Plan(
        design=design,
        time=times,
        config=configs,
        depth=depths,
        tip_reference=refs,
        kind="traction",
        state=states,
        checkpoints=checkpoints,
        path_points=extended_path_points(path, before=design.total_length + 0.05),
        slide_locked=False,
        plan_time_s=plan_time_s,
        status=status,
        info={
            "steps": int(depth.size),
            "path_length_m": float(path.length),
            "move_time_s": move_time,
        },
    )
