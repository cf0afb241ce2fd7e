"""The controllers' contract: their data (gains, measurements, commands, scene information), the
:class:`Controller` base the shipped ones build on, and the registry of the shipped ones.

Each shipped controller is one file of :mod:`softsim.control.shipped` that registers itself in
:data:`SHIPPED` (``open_loop``, ``compensated``, ``closed_loop``; the package docstring,
:mod:`softsim.control`, says what each computes); :func:`softsim.control.protocol.make` makes one
by name, or a user's by import path. A new shipped controller is one new file there: the scenario
loader, ``softsim run --controller``, the benchmarks and the batch runner read :data:`SHIPPED`.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass

import numpy as np

from softsim.control.models import MassModel
from softsim.design import ArmDesign
from softsim.errors import InputError
from softsim.plan import Plan
from softsim.registry import Registry

DEFAULT_CONTROLLER = "closed_loop"
"""The controller that meets the scenario targets (benchmarks/scenarios.py compares all three)."""


@dataclass(frozen=True)
class Gains:
    """Closed-loop gains: integral rates (1/s), a pretension (N) for the feed-forward and the
    time constant (s) of a first-order low-pass on the closed loop's errors (0: none; it keeps
    the integral loop off the ringing of a lightly damped arm, docs/physics.md)."""

    tip_gain: float = 4.0
    shape_gain: float = 2.0
    entry_gain: float = 4.0
    pretension: float = 1.0
    error_filter: float = 0.0

    def __post_init__(self) -> None:
        tau = self.error_filter
        if isinstance(tau, bool) or not isinstance(tau, int | float) or not 0.0 <= tau < math.inf:
            raise InputError(f"gains.error_filter: expected a time constant >= 0 s, got {tau!r}")


@dataclass
class Measurement:
    """What a closed-loop controller reads each tick (hole frame, SI).

    The runner measures everything; a sensing mode (:mod:`softsim.control.sensing`) passes on
    only what its sensors give and sets the rest to None: ``"shape"`` keeps tip, bending,
    insertion and entry; ``"tip"`` keeps tip, ``tip_axis`` and insertion; ``"tendons"`` keeps
    insertion, ``tendon_length`` and ``tendon_tension``. The closed loop estimates what is None.
    """

    tip: np.ndarray | None
    bending: np.ndarray | None
    insertion: float
    entry: np.ndarray | None = None
    """(x, y) where the simulated backbone crosses the entry plane z = 0, None if it does not."""
    tip_axis: np.ndarray | None = None
    """Unit tangent of the backbone at the tip (hole frame)."""
    tendon_length: np.ndarray | None = None
    """Length of every tendon (m), ``(n k,)``."""
    tendon_tension: np.ndarray | None = None
    """Pull of every tendon (N, >= 0), ``(n k,)``."""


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


def rate_of(values: np.ndarray, t: np.ndarray) -> np.ndarray:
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


@dataclass(frozen=True)
class SceneInfo:
    """What a controller needs to know about the compiled scene (filled in by the runner).

    ``tendon_kp``/``tendon_kv`` are the length servos' gains per tendon (N/m, N s/m; 0 for
    tension motors) and ``tendon_bias`` their force at a zero error (N: slack times kp minus the
    pretension; :class:`softsim.servos.Servos`), so holding tension T at length l needs the
    command ``l - (T + tendon_bias) / tendon_kp``; ``slide_kp``/``slide_kv`` are the insertion
    servo's, ``slide_load`` the force (N, along +z of the slide) the slide must supply to carry
    the arm's weight.
    """

    design: ArmDesign
    actuator: str
    tendon_kp: np.ndarray
    tendon_kv: np.ndarray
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
    tendon_bias: np.ndarray | None = None

    def __post_init__(self) -> None:
        n = self.design.n_tendons
        for name in ("tendon_kp", "tendon_kv"):
            object.__setattr__(
                self, name, np.broadcast_to(np.asarray(getattr(self, name), float), (n,))
            )
        bias = np.zeros(n) if self.tendon_bias is None else np.asarray(self.tendon_bias, float)
        object.__setattr__(self, "tendon_bias", np.broadcast_to(bias, (n,)))


class Controller:
    """Base: interpolation of precomputed plan quantities and the command of one tick.

    Implements :class:`softsim.control.protocol.ControllerProtocol` (the runner's interface).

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
        self._dl_rate = rate_of(self._dl, self._t)
        self._slide_rate = rate_of(self._slide, self._t)

    def _tendon_dl(self, config: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def _interp(self, t: float) -> tuple[int, float]:
        """The last plan sample at or before ``t`` and the fraction of the way to the next one
        (0 before the plan's start and at or after its end).

        Ticks come in order, so the sample found last time is tried first, against the plan's
        times as Python floats: the same sample and fraction as a search of the array, at a
        fraction of a NumPy call's cost (the run loop asks every tick).
        """
        times = self._t
        if getattr(self, "_times_of", None) is not times:  # prepared, or a subclass's new times
            self._times_of, self._times, self._hint = times, times.tolist(), 0
        tl, i = self._times, self._hint
        last = len(tl) - 1
        if not (tl[i] <= t and (i == last or t < tl[i + 1])):
            i = bisect.bisect_right(tl, t) - 1
            if i < 0:
                return 0, 0.0
            self._hint = i
        if i >= last:
            return last, 0.0
        span = tl[i + 1] - tl[i]
        return i, (t - tl[i]) / span if span > 0.0 else 0.0

    @staticmethod
    def _lerp(arr: np.ndarray, i: int, a: float) -> np.ndarray:
        if a == 0.0 or i + 1 >= arr.shape[0]:
            return arr[i]
        return arr[i] + a * (arr[i + 1] - arr[i])

    def _to_ctrl(self, dl: np.ndarray) -> np.ndarray:
        """Length commands for tendon length changes ``dl``, inside the servos' ranges (np.clip's
        bounds as np.maximum then np.minimum: the same numbers at a third of the cost)."""
        sc = self.scene
        rng = sc.ctrl_range
        return np.minimum(np.maximum(sc.rest_lengths + dl, rng[:, 0]), rng[:, 1])

    def _slide_ctrl(self, value: float) -> float | None:
        """The slide command inside the slide's range (None when the slide is locked)."""
        sc = self.scene
        if sc.slide_locked:
            return None
        lo, hi = sc.slide_range
        return float(min(max(value, lo), hi))

    def command(self, t: float, measurement: Measurement | None = None) -> Command:
        """Commands at time t."""
        i, a = self._interp(t)
        return Command(
            self._slide_ctrl(float(self._lerp(self._slide, i, a))),
            self._to_ctrl(self._lerp(self._dl, i, a)),
            self._dl_rate[i],
            float(self._slide_rate[i]),
        )


SHIPPED: Registry[Controller] = Registry("controller", "softsim.control.shipped")
"""The shipped controllers by name (the modules of :mod:`softsim.control.shipped`)."""
SHIPPED.base = Controller


def __getattr__(name: str) -> tuple[str, ...] | dict[str, type[Controller]]:
    """``CONTROLLERS`` (the shipped names, in order) and ``CONTROLLER_CLASSES`` (name -> class),
    read from :data:`SHIPPED` when first asked (its modules import this one)."""
    if name == "CONTROLLERS":
        return SHIPPED.names()
    if name == "CONTROLLER_CLASSES":
        return {n: SHIPPED.get(n) for n in SHIPPED.names()}
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
