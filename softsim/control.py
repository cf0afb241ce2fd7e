"""Controllers: a :class:`softsim.plan.Plan` -> slide and tendon commands at a control rate.

A controller is prepared once for a scene and a plan (everything that depends only on the plan is
computed then, vectorised over the plan's samples) and is then asked, every control tick, for the
insertion-slide command and the tendon actuator commands; the physics steps between ticks run in
MuJoCo's C code. Three controllers:

``open_loop``
    the paper's method: tendon length changes from the continuous constant-curvature map
    (:func:`softsim.kinematics.tendon_dl`); no model of the chain, the servos or gravity.
``compensated``
    the vertebra chain's own tendon map (:func:`softsim.kinematics.chord_tendon_dl`) plus a
    feed-forward tension from the chain's statics: by virtual work on the bending vectors w, the
    tendons must supply the rod's elastic force K w (K = EI / L per segment) less the generalised
    force of gravity on the arm's masses, through the chain's tendon Jacobian d l / d w; the
    pull-only tensions come from non-negative least squares. A length servo of gain kp then gets
    ``l - T/kp`` (it settles at length l while pulling with T) plus ``(kv/kp) dl/dt`` of the
    planned rate (its damper then does not brake the planned motion); the slide gets the weight it
    carries along its axis and its own velocity feed-forward.
``closed_loop``
    ``compensated`` plus feedback. Every tick it measures the simulated backbone (disc frames from
    ``data.xpos``/``xmat``): the tip, each segment's bending vector (the rotation between the discs
    at its two ends), the insertion depth and where the body crosses the entry plane. An integral
    correction ``z`` of the commanded bending vectors and slide is driven, in task priority, by
    (1) the tip error through the weighted damped pseudo-inverse of the kinematic tip Jacobian
    [d tip/d w, d tip/d d] (the slide is the cheap way to move the tip along the insertion axis),
    (2) where a hole is crossed, the body's offset there, within the tip task's null space, and
    (3) the shape error (planned minus measured bending vectors and depth) in the null space of
    both. At steady state the tip error is zero, the body crosses the hole where the plan does,
    and the remaining freedom matches the planned shape.

With ``actuator = "tension"`` (tension motors instead of length servos) ``compensated`` commands the
feed-forward tensions and ``closed_loop`` the tensions of the corrected bending vectors;
``open_loop`` needs length servos.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from softsim import kinematics as kin
from softsim.design import ArmDesign
from softsim.errors import InputError
from softsim.plan import Plan

CONTROLLERS = ("open_loop", "compensated", "closed_loop")
DEFAULT_CONTROLLER = "closed_loop"
"""The controller that meets the scenario targets (benchmarks/scenarios.py compares all three)."""

JACOBIAN_DAMPING = 1e-2
"""Damping of the tip-Jacobian pseudo-inverse (m): limits corrections near singular poses."""
CORRECTION_LIMIT = 0.35
"""Largest integral correction of one bending-vector component (rad), an anti-windup bound."""
SLIDE_CORRECTION_LIMIT = 0.02
"""Largest integral correction of the slide (m)."""
TENSION_GAIN_SCALE = 0.5
"""Closed-loop gains are scaled by this with tension motors: without the length servos' stiffness
the arm is a slow, compliant plant and the full gains make the integral loop ring."""
SLIDE_WEIGHT = 25.0
"""Weight of the slide in the closed loop's pseudo-inverse relative to a bending component: the
tip moves along the insertion axis by the slide rather than by bending the arm."""


@dataclass(frozen=True)
class Gains:
    """Closed-loop gains: integral rates (1/s) and a pretension (N) for the feed-forward."""

    tip_gain: float = 4.0
    shape_gain: float = 2.0
    entry_gain: float = 4.0
    pretension: float = 1.0


@dataclass
class Measurement:
    """What a closed-loop controller reads each tick (hole frame, SI)."""

    tip: np.ndarray
    bending: np.ndarray
    insertion: float
    entry: np.ndarray | None = None
    """(x, y) where the simulated backbone crosses the entry plane z = 0, None if it does not."""


@dataclass(frozen=True)
class Command:
    """Actuator commands of one tick: slide position (m, None if locked) and tendon controls.

    ``tendon_rate`` and ``slide_rate`` are the planned rates of change of those commands (per
    second): the runner ramps the commands with them over the physics steps of the tick, so a
    stiff servo sees a smooth command instead of a staircase.
    """

    slide: float | None
    tendons: np.ndarray
    tendon_rate: np.ndarray | None = None
    slide_rate: float = 0.0


# ----------------------------------------------------------------------------------------------
# feed-forward tension


def tendon_directions(design: ArmDesign) -> np.ndarray:
    """Unit vectors (cos beta, sin beta) of every tendon hole, ``(n, k, 2)``."""
    a = design.angles
    return np.stack([np.cos(a), np.sin(a)], axis=-1)


@dataclass(frozen=True)
class MassModel:
    """Point masses of the arm's bodies at their arc lengths along the backbone (kg, m)."""

    mass: np.ndarray
    arclength: np.ndarray

    @classmethod
    def from_design(cls, design: ArmDesign, per_segment: int = 20) -> MassModel:
        """Uniform rod plus one disc per vertebra, from the design alone."""
        s_list, m_list = [], []
        edges = np.concatenate([[0.0], np.cumsum(design.lengths)])
        mu = design.backbone.mass_per_length
        for i, length in enumerate(design.lengths):
            h = length / per_segment
            s_list.append(edges[i] + (np.arange(per_segment) + 0.5) * h)
            m_list.append(np.full(per_segment, mu * h))
            nv = design.vertebrae_per_segment
            s_list.append(edges[i] + np.arange(1, nv + 1) * length / nv)
            m_list.append(np.full(nv, design.disc_mass))
        return cls(np.concatenate(m_list), np.concatenate(s_list))


def chord_jacobians(bending: np.ndarray, design: ArmDesign, h: float = 1e-6) -> np.ndarray:
    """d l / d w of the disc chain's tendon lengths (per-vertebra chord map), ``(..., n k, 2n)``."""
    w = np.asarray(bending, float)
    n = design.n_segments
    eye = np.eye(2 * n).reshape(2 * n, n, 2) * h
    lp = kin.chord_tendon_dl(kin.config_from_bending(w[..., None, :, :] + eye), design)
    lm = kin.chord_tendon_dl(kin.config_from_bending(w[..., None, :, :] - eye), design)
    d = (lp - lm).reshape(*w.shape[:-2], 2 * n, -1) / (2.0 * h)
    return np.swapaxes(d, -1, -2)


def gravity_forces(
    bending: np.ndarray,
    design: ArmDesign,
    gravity_base: np.ndarray,
    masses: MassModel,
    h: float = 1e-6,
) -> np.ndarray:
    """Generalised gravity force on the bending vectors, d/dw of sum_b m_b g . p_b, ``(..., 2n)``.

    The mass points sit on the constant-curvature backbone at their arc lengths; the derivative is
    by central differences.
    """
    from softsim.plan import backbone_points

    w = np.asarray(bending, float)
    n = design.n_segments
    g = np.asarray(gravity_base, float)
    lead = w.shape[:-2]
    if not np.any(g):
        return np.zeros((*lead, 2 * n))
    eye = np.eye(2 * n).reshape(2 * n, n, 2) * h
    both = np.concatenate([w[..., None, :, :] + eye, w[..., None, :, :] - eye], axis=-3)
    flat = kin.config_from_bending(both.reshape(-1, n, 2))
    depth = np.full(flat.shape[0], design.total_length)
    pts = backbone_points(flat, depth, design, masses.arclength)
    work = (pts @ g) @ masses.mass
    work = work.reshape(*lead, 2, 2 * n)
    return (work[..., 0, :] - work[..., 1, :]) / (2.0 * h)


def stiffness_diagonal(design: ArmDesign) -> np.ndarray:
    """Bending stiffness of each bending-vector component, EI / L_k (N m / rad), ``(2n,)``."""
    return np.repeat(design.bending_stiffness / design.lengths, 2)


def static_tensions(jac_l: np.ndarray, force: np.ndarray, pretension: float = 0.0) -> np.ndarray:
    """Pull-only tensions T >= pretension with J_l^T T = force (least squares where impossible).

    The statics of the chain in its bending vectors: tendon tension T does work -T dl, so it
    exerts the generalised force -J_l^T T; ``force`` is what the tendons must supply (the elastic
    force K w minus the gravity force). Non-negative least squares picks a basic solution: for
    four tendons at 90 deg, the two beside the moment's direction, the least total tension.

    Args:
        jac_l: ``(..., m, 2n)`` tendon-length Jacobians.
        force: ``(..., 2n)``.
    Returns:
        ``(..., m)`` tensions (N).
    """
    from scipy.optimize import nnls

    a = -np.swapaxes(np.asarray(jac_l, float), -1, -2)
    f = np.asarray(force, float)
    lead = f.shape[:-1]
    a2 = a.reshape(-1, *a.shape[-2:])
    f2 = f.reshape(-1, f.shape[-1])
    out = np.empty((f2.shape[0], a.shape[-1]))
    for i in range(f2.shape[0]):
        rhs = f2[i] - pretension * a2[i].sum(axis=1)
        out[i] = nnls(a2[i], rhs)[0] + pretension
    return out.reshape(*lead, a.shape[-1])


def feedforward_tension(
    config: np.ndarray,
    design: ArmDesign,
    gravity_base: np.ndarray,
    masses: MassModel,
    pretension: float = 0.0,
) -> np.ndarray:
    """Pull-only tendon tensions ``(..., n k)`` (N) that hold configurations at rest.

    Virtual work on the bending vectors w of the disc chain: K w (EI / L_k per segment) must be
    supplied by the tendons, through the chain's own tendon Jacobian (the chord map), and by
    gravity on the arm's masses.
    """
    w = kin.bending_vectors(np.asarray(config, float))
    force = required_force(w, design, gravity_base, masses)
    return static_tensions(chord_jacobians(w, design), force, pretension)


def required_force(
    bending: np.ndarray, design: ArmDesign, gravity_base: np.ndarray, masses: MassModel
) -> np.ndarray:
    """Generalised force the tendons must supply to hold w at rest, K w - Q_gravity, (..., 2n)."""
    w = np.asarray(bending, float)
    k = stiffness_diagonal(design)
    lead = w.shape[:-2]
    elastic = k * w.reshape(*lead, -1)
    return elastic - gravity_forces(w, design, gravity_base, masses)


def tip_jacobians(bending: np.ndarray, design: ArmDesign, h: float = 1e-6) -> np.ndarray:
    """d tip / d w of the constant-curvature chain, ``(..., 3, 2n)``, central differences."""
    w = np.asarray(bending, float)
    n = design.n_segments
    eye = np.eye(2 * n).reshape(2 * n, n, 2) * h
    wp = w[..., None, :, :] + eye
    wm = w[..., None, :, :] - eye
    tp = kin.tip_position(kin.config_from_bending(wp), design.lengths)
    tm = kin.tip_position(kin.config_from_bending(wm), design.lengths)
    return np.swapaxes((tp - tm) / (2.0 * h), -1, -2)


def points_at(config: np.ndarray, design: ArmDesign, s: np.ndarray) -> np.ndarray:
    """Backbone point at arc length s (one per configuration), arm base frame, ``(..., 3)``."""
    q = np.asarray(config, float)
    lengths = design.lengths
    edges = np.concatenate([[0.0], np.cumsum(lengths)])
    ss = np.clip(np.asarray(s, float), 0.0, design.total_length)
    seg = np.clip(np.searchsorted(edges, ss, side="right") - 1, 0, design.n_segments - 1)
    frames = kin.chain_frames(q, lengths)
    idx = seg[..., None, None, None]
    base = np.take_along_axis(frames, np.broadcast_to(idx, (*seg.shape, 1, 4, 4)), axis=-3)[
        ..., 0, :, :
    ]
    qs = np.take_along_axis(q, np.broadcast_to(seg[..., None, None], (*seg.shape, 1, 2)), -2)[
        ..., 0, :
    ]
    local = kin.arc_transform(qs[..., 0], qs[..., 1], lengths[seg], ss - edges[seg])
    return (base @ local)[..., :3, 3]


def point_jacobians(
    bending: np.ndarray, design: ArmDesign, s: np.ndarray, h: float = 1e-6
) -> np.ndarray:
    """d p(s) / d w of the backbone point at arc length s, ``(..., 3, 2n)``, central differences."""
    w = np.asarray(bending, float)
    n = design.n_segments
    eye = np.eye(2 * n).reshape(2 * n, n, 2) * h
    ss = np.broadcast_to(np.asarray(s, float)[..., None], (*w.shape[:-2], 2 * n))
    pp = points_at(kin.config_from_bending(w[..., None, :, :] + eye), design, ss)
    pm = points_at(kin.config_from_bending(w[..., None, :, :] - eye), design, ss)
    return np.swapaxes((pp - pm) / (2.0 * h), -1, -2)


def entry_arclength(
    config: np.ndarray, depth: np.ndarray, design: ArmDesign, samples: int = 301
) -> np.ndarray:
    """Arc length at which each planned backbone crosses the entry plane z = 0 (NaN if none).

    The base is at z = d - L_tot (SPEC 6.1); the first crossing from the base is taken.
    """
    from softsim.plan import backbone_points

    s = np.linspace(0.0, design.total_length, samples)
    pts = backbone_points(config, depth, design, s)
    z = pts[..., 2]
    cross = (z[:, :-1] < 0.0) & (z[:, 1:] >= 0.0)
    has = cross.any(axis=1)
    j = np.argmax(cross, axis=1)
    rows = np.arange(z.shape[0])
    za, zb = z[rows, j], z[rows, j + 1]
    with np.errstate(invalid="ignore", divide="ignore"):
        frac = np.where(zb > za, -za / (zb - za), 0.0)
    out = s[j] + frac * (s[j + 1] - s[j])
    return np.where(has, out, np.nan)


def damped_pinv(
    jac: np.ndarray, damping: float | None = None, weights: np.ndarray | None = None
) -> np.ndarray:
    """Weighted damped pseudo-inverse W J^T (J W J^T + lambda^2 I)^-1, batched.

    ``weights`` (one per column of J) make some coordinates cheaper to move than others.
    """
    lam = JACOBIAN_DAMPING if damping is None else damping
    w = np.ones(jac.shape[-1]) if weights is None else np.asarray(weights, float)
    jw = jac * w
    jj = jw @ np.swapaxes(jac, -1, -2) + lam**2 * np.eye(jac.shape[-2])
    return np.swapaxes(np.linalg.solve(jj, jw), -1, -2)


def tendon_matrix(design: ArmDesign) -> np.ndarray:
    """The (linear) continuous map w -> tendon dl as a ``(n k, 2n)`` matrix (SPEC 3.2)."""
    n, k = design.n_segments, design.tendons_per_segment
    dirs = tendon_directions(design)
    a = np.zeros((n, k, n, 2))
    for i in range(n):
        for s in range(i + 1):
            a[i, :, s, :] = -design.pitch_radius * dirs[i]
    return a.reshape(n * k, 2 * n)


def _rate(values: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Time derivative of sampled values (central differences, one-sided at the ends)."""
    if t.size < 2:
        return np.zeros_like(values)
    dt = np.diff(t)
    dv = np.diff(values, axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        seg = np.where(
            (dt > 0)[(...,) + (None,) * (values.ndim - 1)],
            dv / np.where(dt > 0, dt, 1.0)[(...,) + (None,) * (values.ndim - 1)],
            0.0,
        )
    out = np.empty_like(values)
    out[0] = seg[0]
    out[-1] = seg[-1]
    out[1:-1] = 0.5 * (seg[:-1] + seg[1:])
    return out


# ----------------------------------------------------------------------------------------------
# controllers


@dataclass(frozen=True)
class SceneInfo:
    """What a controller needs to know about the compiled scene (filled in by the runner).

    ``tendon_kp``/``tendon_kv`` are the length servos' gains (0 for tension motors), ``slide_kp``/
    ``slide_kv`` the insertion servo's, ``slide_load`` the force (N, along +z of the slide) the
    slide must supply to carry the arm's weight.
    """

    design: ArmDesign
    actuator: str
    tendon_kp: float
    tendon_kv: float
    rest_lengths: np.ndarray
    ctrl_range: np.ndarray
    gravity_base: np.ndarray
    masses: MassModel
    slide_kp: float
    slide_kv: float
    slide_locked: bool
    slide_load: float
    slide_range: tuple[float, float] = (-math.inf, math.inf)
    hole: bool = False


class Controller:
    """Base: interpolation of precomputed plan quantities and the command of one tick.

    Subclasses fill ``_dl`` (tendon length changes per plan sample, or tensions) and ``_slide``
    (slide commands per plan sample) in :meth:`prepare`.
    """

    name = "controller"
    needs_measurement = False

    def __init__(self, gains: Gains | None = None, rate: float = 100.0) -> None:
        if not (math.isfinite(rate) and rate > 0.0):
            raise InputError(f"control rate: expected a positive number of Hz, got {rate!r}")
        self.gains = gains or Gains()
        self.rate = float(rate)
        self.scene: SceneInfo | None = None
        self.plan: Plan | None = None

    def prepare(self, scene: SceneInfo, plan: Plan) -> None:
        """Precompute everything that depends on the plan only (vectorised over its samples)."""
        if scene.design != plan.design:
            raise InputError("controller: the plan's arm design differs from the scene's")
        self.scene = scene
        self.plan = plan
        self._t = plan.time
        self._dl = self._tendon_dl(plan.config).reshape(plan.time.size, -1)
        self._slide = plan.depth.copy()
        self._finish()

    def _finish(self) -> None:
        """Rates of the precomputed commands (for the runner's ramps within a tick)."""
        self._dl_rate = _rate(self._dl, self._t)
        self._slide_rate = _rate(self._slide, self._t)

    def _tendon_dl(self, config: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def _interp(self, t: float) -> tuple[int, float]:
        times = self._t
        i = int(np.searchsorted(times, t, side="right")) - 1
        if i < 0:
            return 0, 0.0
        if i >= times.size - 1:
            return times.size - 1, 0.0
        span = times[i + 1] - times[i]
        return i, (t - times[i]) / span if span > 0.0 else 0.0

    @staticmethod
    def _lerp(arr: np.ndarray, i: int, a: float) -> np.ndarray:
        if a == 0.0 or i + 1 >= arr.shape[0]:
            return arr[i]
        return arr[i] + a * (arr[i + 1] - arr[i])

    def _to_ctrl(self, dl: np.ndarray) -> np.ndarray:
        sc = self.scene
        return np.clip(sc.rest_lengths + dl, sc.ctrl_range[:, 0], sc.ctrl_range[:, 1])

    def _slide_ctrl(self, value: float) -> float | None:
        sc = self.scene
        if sc.slide_locked:
            return None
        return float(np.clip(value, sc.slide_range[0], sc.slide_range[1]))

    def command(self, t: float, measurement: Measurement | None = None) -> Command:
        """Commands at time t."""
        i, a = self._interp(t)
        return Command(
            self._slide_ctrl(float(self._lerp(self._slide, i, a))),
            self._to_ctrl(self._lerp(self._dl, i, a)),
            self._dl_rate[i],
            float(self._slide_rate[i]),
        )


class OpenLoop(Controller):
    """Tendon lengths from the continuous CC map (SPEC 3.2), the paper's method."""

    name = "open_loop"

    def prepare(self, scene: SceneInfo, plan: Plan) -> None:
        if scene.actuator != "length":
            raise InputError(
                'controller open_loop: needs tendon length servos (actuator = "length"), '
                f"the scene has actuator = {scene.actuator!r}"
            )
        super().prepare(scene, plan)

    def _tendon_dl(self, config: np.ndarray) -> np.ndarray:
        return kin.tendon_dl(config, self.scene.design)


class Compensated(Controller):
    """Per-vertebra chord map, feed-forward tension (bend, gravity) and servo feed-forwards.

    A length servo's force is ``kp (ctrl - l) - kv dl/dt``: holding tension T at length l needs
    ``ctrl = l - T/kp``, and moving with the plan without the damper braking it needs
    ``+ (kv/kp) dl/dt`` of the planned length rate. The slide gets the same two terms for the
    arm's weight along its axis and the planned insertion speed.
    """

    name = "compensated"

    def prepare(self, scene: SceneInfo, plan: Plan) -> None:
        design = scene.design
        self._jl = chord_jacobians(plan.bending, design)
        self._force = required_force(plan.bending, design, scene.gravity_base, scene.masses)
        self._tff = static_tensions(self._jl, self._force, self.gains.pretension)
        super().prepare(scene, plan)
        if scene.actuator == "length" and scene.tendon_kp > 0.0:
            self._dl = self._dl + scene.tendon_kv / scene.tendon_kp * _rate(self._dl, plan.time)
        if not scene.slide_locked and scene.slide_kp > 0.0:
            self._slide = (
                plan.depth
                + scene.slide_load / scene.slide_kp
                + scene.slide_kv / scene.slide_kp * _rate(plan.depth, plan.time)
            )
        self._tff_rate = _rate(self._tff, plan.time)
        self._finish()

    def _tendon_dl(self, config: np.ndarray) -> np.ndarray:
        dl = kin.chord_tendon_dl(config, self.scene.design).reshape(config.shape[0], -1)
        if self.scene.actuator != "length":
            return dl
        return dl - self._tff / self.scene.tendon_kp

    def _tension_ctrl(self, tension: np.ndarray) -> np.ndarray:
        return np.clip(tension, 0.0, self.scene.design.max_tension)

    def command(self, t: float, measurement: Measurement | None = None) -> Command:
        if self.scene.actuator == "length":
            return super().command(t, measurement)
        i, a = self._interp(t)
        return Command(
            self._slide_ctrl(float(self._lerp(self._slide, i, a))),
            self._tension_ctrl(self._lerp(self._tff, i, a)),
            self._tff_rate[i],
            float(self._slide_rate[i]),
        )


class ClosedLoop(Compensated):
    """Compensated commands corrected by integral feedback on the measured tip and shape.

    The correction ``z`` (bending vectors, 2n, plus the slide when it is free) integrates
    ``tip_gain * P e_tip + shape_gain * N e_shape``: P is the weighted damped pseudo-inverse of
    the extended tip Jacobian [d tip/d w, d tip/d d] (the slide is the cheap way to move the tip
    along the insertion axis), N = I - P J its null-space projector and e_shape the planned minus
    measured bending vectors (and insertion depth).
    """

    name = "closed_loop"
    needs_measurement = True

    def prepare(self, scene: SceneInfo, plan: Plan) -> None:
        super().prepare(scene, plan)
        design = scene.design
        n = design.n_segments
        jac = tip_jacobians(plan.bending, design)
        weights = np.ones(2 * n)
        if not scene.slide_locked:
            axial = np.zeros((*jac.shape[:-1], 1))
            axial[..., 2, 0] = 1.0
            jac = np.concatenate([jac, axial], axis=-1)
            weights = np.append(weights, SLIDE_WEIGHT)
        self._pinv = damped_pinv(jac, weights=weights)
        self._null = np.eye(jac.shape[-1]) - self._pinv @ jac
        self._a = tendon_matrix(design)
        self._tip_ref = plan.tip_reference
        ref = plan.bending.reshape(plan.time.size, -1)
        if not scene.slide_locked:
            ref = np.concatenate([ref, plan.depth[:, None]], axis=1)
        self._ref = ref
        self.z = np.zeros(jac.shape[-1])
        self._limit = np.full(jac.shape[-1], CORRECTION_LIMIT)
        if not scene.slide_locked:
            self._limit[-1] = SLIDE_CORRECTION_LIMIT
        self._dt = 1.0 / self.rate
        self._nw = 2 * n
        self._scale = TENSION_GAIN_SCALE if scene.actuator == "tension" else 1.0
        self._entry = None
        if scene.hole and not scene.slide_locked:
            self._prepare_entry(plan, jac, weights)

    def _prepare_entry(self, plan: Plan, jac: np.ndarray, weights: np.ndarray) -> None:
        """Second task: the body where it crosses the entry plane stays where the plan has it.

        Projected into the tip task's null space (task priority), so it never moves the tip.
        """
        design = self.scene.design
        s_e = entry_arclength(plan.config, plan.depth, design)
        ok = np.isfinite(s_e)
        if not ok.any():
            return
        s_fill = np.where(ok, s_e, 0.0)
        j_e = point_jacobians(plan.bending, design, s_fill)[..., :2, :]
        if jac.shape[-1] > j_e.shape[-1]:
            j_e = np.concatenate([j_e, np.zeros((*j_e.shape[:-1], 1))], axis=-1)
        j_e = np.where(ok[:, None, None], j_e, 0.0)
        j_proj = j_e @ self._null
        self._entry_pinv = damped_pinv(j_proj, weights=weights)
        both = np.concatenate([jac, j_e], axis=-2)
        self._null = np.eye(jac.shape[-1]) - damped_pinv(both, weights=weights) @ both
        base_z = plan.depth - design.total_length
        p_e = points_at(plan.config, design, s_fill)
        p_e[..., 2] += base_z
        self._entry = np.where(ok[:, None], p_e[..., :2], np.nan)

    def command(self, t: float, measurement: Measurement | None = None) -> Command:
        i, a = self._interp(t)
        g = self.gains
        sc = self.scene
        nw = self._nw
        if measurement is not None:
            e_tip = self._lerp(self._tip_ref, i, a) - measurement.tip
            meas = measurement.bending.reshape(-1)
            if not sc.slide_locked:
                meas = np.append(meas, measurement.insertion)
            e_shape = self._lerp(self._ref, i, a) - meas
            step = g.tip_gain * (self._pinv[i] @ e_tip) + g.shape_gain * (self._null[i] @ e_shape)
            if self._entry is not None and measurement.entry is not None:
                target = self._entry[i]
                if np.all(np.isfinite(target)):
                    e_entry = target - measurement.entry
                    step = step + g.entry_gain * (self._entry_pinv[i] @ e_entry)
            z = np.clip(self.z + self._dt * self._scale * step, -self._limit, self._limit)
            if not sc.slide_locked:
                # anti-windup: no integration that pushes the slide command past its range
                u = float(self._lerp(self._slide, i, a)) + z[nw]
                lo, hi = sc.slide_range
                if (u < lo and step[nw] < 0.0) or (u > hi and step[nw] > 0.0):
                    z[nw] = self.z[nw]
            self.z = z
        slide = None
        if not sc.slide_locked:
            slide = self._slide_ctrl(float(self._lerp(self._slide, i, a)) + self.z[nw])
        zw = self.z[:nw]
        if sc.actuator == "length":
            dl = self._lerp(self._dl, i, a) + self._a @ zw
            return Command(slide, self._to_ctrl(dl), self._dl_rate[i], float(self._slide_rate[i]))
        force = self._lerp(self._force, i, a) + stiffness_diagonal(sc.design) * zw
        tension = static_tensions(self._jl[i], force, g.pretension)
        return Command(
            slide, self._tension_ctrl(tension), self._tff_rate[i], float(self._slide_rate[i])
        )


def make(name: str, gains: Gains | None = None, rate: float = 100.0) -> Controller:
    """A controller by name (``open_loop``, ``compensated``, ``closed_loop``)."""
    table: dict[str, Any] = {
        "open_loop": OpenLoop,
        "compensated": Compensated,
        "closed_loop": ClosedLoop,
    }
    if name not in table:
        raise InputError(f"controller: expected one of {', '.join(CONTROLLERS)}, got {name!r}")
    return table[name](gains, rate)


# ----------------------------------------------------------------------------------------------
# measurement


def segment_bending(rotations: np.ndarray) -> np.ndarray:
    """Bending vectors of segments from the rotations of their end discs.

    ``rotations`` is ``(..., n + 1, 3, 3)``: the base disc and the last disc of every segment (any
    common frame). The relative rotation of a segment, taken as a rotation vector, is
    theta (-sin phi, cos phi, 0) for a twist-free arc; any twist component is ignored.
    Returns ``(..., n, 2)``.
    """
    r = np.asarray(rotations, float)
    rel = np.swapaxes(r[..., :-1, :, :], -1, -2) @ r[..., 1:, :, :]
    cos_a = np.clip((np.trace(rel, axis1=-2, axis2=-1) - 1.0) * 0.5, -1.0, 1.0)
    angle = np.arccos(cos_a)
    vx = rel[..., 2, 1] - rel[..., 1, 2]
    vy = rel[..., 0, 2] - rel[..., 2, 0]
    s = np.sin(angle)
    with np.errstate(invalid="ignore", divide="ignore"):
        f = np.where(s > 1e-9, angle / np.where(s > 1e-9, 2.0 * s, 1.0), 0.5)
    # rotation vector (x, y) = f * (vx, vy); w = (rv_y, -rv_x)
    return np.stack([f * vy, -f * vx], axis=-1)
