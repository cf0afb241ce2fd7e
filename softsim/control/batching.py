"""Controllers over a batch of worlds: the batch runner's half of the controller protocol.

The batch runner (:func:`softsim.sim.batch.run_batch`) steps N worlds together and asks, once
per control tick, for every world's commands at once: :func:`batch_for` gives it a
:class:`Batched` for N prepared controllers, which is

- the controllers' own vectorised ``command_batch``, where their class defines a classmethod
  ``batched(controllers)`` returning one (the shipped three do: :class:`PlanBatch` and the closed
  loop's subclass stack each controller's plan tables and evaluate a tick as array operations,
  the same formulas as :meth:`Controller.command` to rounding); a class uses only a ``batched``
  it defines itself, so a subclass that changes ``command`` never inherits a wrong one;
- otherwise :class:`LoopBatch`: each world's own ``command`` in turn, with that world's
  :class:`softsim.control.Measurement` (a user's controller, a sensing mode's or a
  perturbation's wrapper: each keeps its own state, noise stream and hold, as one by one).

Plain NumPy, no MuJoCo: the runner fills :class:`BatchMeasurement` from the back end.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np

from softsim.control.controllers import Command, Controller, Measurement
from softsim.errors import InputError

if TYPE_CHECKING:
    from softsim.control.protocol import ControllerProtocol


@dataclass
class BatchMeasurement:
    """What every world's sensors could read each tick (hole frame, SI), world first.

    ``entry`` is NaN for a world whose backbone does not cross the entry plane. ``tip_axis``,
    ``tendon_length`` and ``tendon_tension`` are filled only for a :class:`Batched` whose
    ``full_measurement`` is set (the loop over ``command``: a sensing mode may read them).
    """

    tip: np.ndarray
    """``(N, 3)``"""
    bending: np.ndarray
    """``(N, n, 2)``"""
    insertion: np.ndarray
    """``(N,)``"""
    entry: np.ndarray
    """``(N, 2)``"""
    tip_axis: np.ndarray | None = None
    """``(N, 3)``"""
    tendon_length: np.ndarray | None = None
    """``(N, n k)``"""
    tendon_tension: np.ndarray | None = None
    """``(N, n k)``"""

    def world(self, w: int) -> Measurement:
        """World ``w``'s :class:`Measurement`, as the one-by-one runner measures it."""
        entry = self.entry[w]
        opt = (self.tip_axis, self.tendon_length, self.tendon_tension)
        axis, length, tension = (None if a is None else a[w].copy() for a in opt)
        return Measurement(
            tip=self.tip[w].copy(),
            bending=self.bending[w].copy(),
            insertion=float(self.insertion[w]),
            entry=entry.copy() if np.all(np.isfinite(entry)) else None,
            tip_axis=axis,
            tendon_length=length,
            tendon_tension=tension,
        )


@dataclass(frozen=True)
class BatchCommand:
    """Commands of one tick for every world: slide ``(N,)`` (None when locked), tendon controls
    ``(N, n k)`` and their planned rates (per second)."""

    slide: np.ndarray | None
    tendons: np.ndarray
    tendon_rate: np.ndarray
    slide_rate: np.ndarray


class Batched(Protocol):
    """N prepared controllers evaluated together (module docstring)."""

    name: str
    rate: float
    needs_measurement: bool
    full_measurement: bool
    """Whether :meth:`command_batch` reads a world's tip axis and tendons (the runner measures
    them only then)."""

    def command_batch(self, t: float, measurement: BatchMeasurement | None) -> BatchCommand:
        """Every world's commands at plan time ``t``."""
        ...


def _common(controllers: Sequence[ControllerProtocol]) -> tuple[str, float, bool]:
    """Name, rate and ``needs_measurement`` every world shares (refused where they differ)."""
    if not controllers:
        raise InputError("batch: expected at least one controller")
    first = controllers[0]
    rates = {float(c.rate) for c in controllers}
    if len(rates) > 1:
        raise InputError(f"batch: every world needs the same control rate, got {sorted(rates)}")
    needs = {bool(c.needs_measurement) for c in controllers}
    if len(needs) > 1:
        raise InputError("batch: every world's controller must measure, or none")
    return str(first.name), float(first.rate), bool(first.needs_measurement)


class LoopBatch:
    """Each world's own :meth:`command`, in turn: a batch of any controllers (module docstring)."""

    full_measurement = True

    def __init__(self, controllers: Sequence[ControllerProtocol]) -> None:
        self.name, self.rate, self.needs_measurement = _common(controllers)
        self.controllers = list(controllers)

    def command_batch(self, t: float, measurement: BatchMeasurement | None) -> BatchCommand:
        cmds: list[Command] = [
            c.command(t, None if measurement is None else measurement.world(w))
            for w, c in enumerate(self.controllers)
        ]
        tendons = np.stack([np.asarray(c.tendons, float) for c in cmds])
        rates = np.stack(
            [
                np.zeros_like(tendons[w]) if c.tendon_rate is None else np.asarray(c.tendon_rate)
                for w, c in enumerate(cmds)
            ]
        )
        slides = [c.slide for c in cmds]
        if all(s is None for s in slides):
            slide = None
        elif any(s is None for s in slides):
            raise InputError("batch: some worlds command the slide and some leave it locked")
        else:
            slide = np.array(slides, float)
        return BatchCommand(slide, tendons, rates, np.array([c.slide_rate for c in cmds], float))


def stack(arrays: Sequence[np.ndarray]) -> np.ndarray:
    """Per-world tables of possibly different lengths, padded with each one's last row."""
    n = max(a.shape[0] for a in arrays)
    out = np.empty((len(arrays), n, *arrays[0].shape[1:]))
    for w, a in enumerate(arrays):
        out[w, : a.shape[0]] = a
        out[w, a.shape[0] :] = a[-1]
    return out


class PlanBatch:
    """N prepared plan-following controllers of one class (``open_loop``, ``compensated``):
    their plan tables stacked, a tick interpolated for every world at once."""

    full_measurement = False

    def __init__(self, controllers: Sequence[Controller]) -> None:
        self.name, self.rate, self.needs_measurement = _common(controllers)
        for c in controllers:
            if c.scene is None:
                raise InputError("batch: prepare every controller before batching it")
        if len({type(c) for c in controllers}) > 1:
            raise InputError("batch: every world needs the same controller")
        self.controllers = list(controllers)
        self.n = len(controllers)
        scenes = [c.scene for c in controllers]
        self.length = scenes[0].actuator == "length"
        if any((s.actuator == "length") != self.length for s in scenes):
            raise InputError("batch: every world needs the same actuator kind")
        self.locked = scenes[0].slide_locked
        self._size = np.array([c._t.size for c in controllers])
        self._t = stack([c._t for c in controllers])
        self._t[np.arange(self._t.shape[1])[None, :] >= self._size[:, None]] = np.inf
        self._slide = stack([c._slide for c in controllers])
        self._slide_rate = stack([c._slide_rate for c in controllers])
        self._rest = np.stack([s.rest_lengths for s in scenes])
        self._lo = np.stack([s.ctrl_range[:, 0] for s in scenes])
        self._hi = np.stack([s.ctrl_range[:, 1] for s in scenes])
        self._srange = np.array([s.slide_range for s in scenes]).reshape(self.n, 2)
        self._tension = self.uses_tension()
        if self._tension:
            self._tff = stack([c._tff for c in controllers])
            self._tff_rate = stack([c._tff_rate for c in controllers])
            self._tmax = np.array([s.design.max_tension for s in scenes])
        else:
            self._dl = stack([c._dl for c in controllers])
            self._dl_rate = stack([c._dl_rate for c in controllers])

    def uses_tension(self) -> bool:
        """Whether the worlds command tensions (tension motors and a feed-forward) or lengths."""
        return hasattr(self.controllers[0], "_tff") and not self.length

    def _interp(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Per world the plan sample before ``t`` and the fraction to the next (as
        :meth:`Controller._interp`)."""
        rows = np.arange(self.n)
        i = np.array([np.searchsorted(self._t[w], t, side="right") - 1 for w in rows])
        last = self._size - 1
        before = i < 0
        after = i >= last
        i = np.clip(i, 0, last)
        nxt = np.minimum(i + 1, last)
        span = self._t[rows, nxt] - self._t[rows, i]
        with np.errstate(invalid="ignore", divide="ignore"):
            a = np.where(span > 0.0, (t - self._t[rows, i]) / np.where(span > 0, span, 1.0), 0.0)
        a = np.where(before | after, 0.0, a)
        return i, a

    def _lerp(self, table: np.ndarray, i: np.ndarray, a: np.ndarray) -> np.ndarray:
        rows = np.arange(self.n)
        nxt = np.minimum(i + 1, self._size - 1)
        lo, hi = table[rows, i], table[rows, nxt]
        aa = a.reshape(-1, *([1] * (lo.ndim - 1)))
        return np.where(aa == 0.0, lo, lo + aa * (hi - lo))

    def _slide_ctrl(self, value: np.ndarray) -> np.ndarray | None:
        if self.locked:
            return None
        return np.clip(value, self._srange[:, 0], self._srange[:, 1])

    def command_batch(self, t: float, measurement: BatchMeasurement | None) -> BatchCommand:
        """Every world's commands at plan time ``t``: the plan's, interpolated."""
        i, a = self._interp(t)
        rows = np.arange(self.n)
        slide_rate = self._slide_rate[rows, i]
        slide = self._slide_ctrl(self._lerp(self._slide, i, a))
        if self._tension:
            tension = np.clip(self._lerp(self._tff, i, a), 0.0, self._tmax[:, None])
            return BatchCommand(slide, tension, self._tff_rate[rows, i], slide_rate)
        ctrl = np.clip(self._rest + self._lerp(self._dl, i, a), self._lo, self._hi)
        return BatchCommand(slide, ctrl, self._dl_rate[rows, i], slide_rate)


def batch_for(controllers: Sequence[ControllerProtocol]) -> Batched:
    """The :class:`Batched` for N prepared controllers (module docstring)."""
    _common(controllers)
    kinds = {type(c) for c in controllers}
    if len(kinds) == 1:
        kind = kinds.pop()
        batched = vars(kind).get("batched")
        if batched is not None:
            return kind.batched(controllers)
    return LoopBatch(controllers)
