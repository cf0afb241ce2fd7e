"""``controller = "closed_loop"``: the compensated commands corrected by integral feedback.

In task priority: the tip, the body where it crosses the entry plane (in the tip task's null
space) and the shape (in the null space of both), from what the sensing mode measures or
estimates (:mod:`softsim.control.sensing`).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence

import numpy as np

from softsim.control.batching import BatchCommand, BatchMeasurement, PlanBatch, stack
from softsim.control.controllers import SHIPPED, Command, Measurement, SceneInfo
from softsim.control.estimators import entry_crossing
from softsim.control.models import (
    buckling_ratio,
    damped_pinv,
    entry_arclength,
    gain_schedule,
    point_jacobians,
    points_at,
    static_tensions,
    stiffness_diagonal,
    tendon_matrix,
    tip_jacobians,
)
from softsim.control.sensing import MODES, SensingMode
from softsim.control.shipped.compensated import Compensated
from softsim.errors import InputError
from softsim.plan import Plan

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


@SHIPPED.register
class ClosedLoop(Compensated):
    """Compensated commands corrected by integral feedback on the measured tip and shape.

    The correction ``z`` (bending vectors, 2n, plus the slide when it is free) integrates
    ``tip_gain * P e_tip + shape_gain * N e_shape``: P is the weighted damped pseudo-inverse of
    the extended tip Jacobian [d tip/d w, d tip/d d] (the slide is the cheap way to move the tip
    along the insertion axis), N = I - P J its null-space projector and e_shape the planned minus
    measured bending vectors (and insertion depth). With ``gains.error_filter`` > 0 the errors
    pass a first-order low-pass of that time constant first (for a lightly damped arm).
    """

    name = "closed_loop"
    order = 2
    needs_measurement = True
    sensing_mode: SensingMode | None = None
    """The sensing mode whose estimate completes a partial measurement (set by
    :class:`softsim.control.sensing.Sensed`)."""

    @classmethod
    def batched(cls, controllers: Sequence[ClosedLoop]) -> ClosedLoopBatch:
        """The closed loop over a batch of worlds (:class:`ClosedLoopBatch`)."""
        return ClosedLoopBatch(controllers)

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
        self.buckling_ratio = buckling_ratio(design, scene.masses, scene.gravity_base)
        self.gain_factor = gain_schedule(self.buckling_ratio)
        self._scale *= self.gain_factor
        self._entry = None
        self._filtered: dict[str, np.ndarray] = {}
        self._own_mode: SensingMode | None = None
        if scene.hole and not scene.slide_locked:
            self._prepare_entry(plan, jac, weights)
        self._tick_tables()

    def _tick_tables(self) -> None:
        """The plan tables a tick interpolates, side by side in one table with its differences
        between samples (one interpolation per tick instead of four), the entry targets' finite
        flags and the slide rates as Python values, the correction's bounds and the bending
        stiffnesses (the tension motors' force per correction): what
        :meth:`command` reads each tick, every number the same as from the separate tables.
        Built at the end of :meth:`prepare`: a subclass that changes a table afterwards calls it
        again."""
        sc = self.scene
        nj = self.z.size
        ns = self._t.size
        ff = np.asarray(self._dl if sc.actuator == "length" else self._force, float).reshape(ns, -1)
        parts = [self._tip_ref, self._ref, ff, self._slide[:, None]]
        table = np.concatenate([np.asarray(q, float).reshape(ns, -1) for q in parts], 1)
        self._table, self._table_step = table, table[1:] - table[:-1]
        self._cols = (3 + nj, 3 + nj + ff.shape[1])
        self._k = stiffness_diagonal(sc.design)
        self._entry_ok = None if self._entry is None else np.isfinite(self._entry).all(1).tolist()
        self._slide_rates = self._slide_rate.tolist()
        self._low = -self._limit
        self._step_scale = self._dt * self._scale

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

    def _mode_for(self, measurement: Measurement) -> SensingMode:
        """Used alone, with no sensing mode given: the first registered mode that estimates and
        whose sensors give every field the measurement has (kept for the run)."""
        if self._own_mode is not None:
            return self._own_mode
        fields = {f.name for f in dataclasses.fields(measurement)}
        present = {f for f in fields if getattr(measurement, f) is not None}
        for cls in MODES:
            if cls.estimate is not SensingMode.estimate and present <= set(cls.gives):
                self._own_mode = cls()
                self._own_mode.reset(self.scene, np.random.default_rng(0))
                return self._own_mode
        raise InputError(
            "closed_loop: the measurement lacks the tip or the bending, and no sensing mode "
            f"estimates them from what it has ({', '.join(sorted(present))})"
        )

    def prior(self, i: int, a: float) -> np.ndarray:
        """The controller's own prediction of the bending vectors ``(n, 2)`` at plan sample
        ``i`` + ``a``: the reference plus the correction so far (what it commands)."""
        return (self._lerp(self._ref, i, a)[: self._nw] + self.z[: self._nw]).reshape(-1, 2)

    def _estimate(self, measurement: Measurement, i: int, a: float) -> Measurement:
        """The measurement completed where the sensing mode leaves gaps: the mode's own estimate
        (:meth:`softsim.control.sensing.SensingMode.estimate`) from the controller's prior, and
        the entry-plane crossing of the body it gives."""
        mode = self.sensing_mode or self._mode_for(measurement)
        est = mode.estimate(measurement, self.prior(i, a))
        entry = None
        if self._entry is not None:
            entry = entry_crossing(est.body, measurement.insertion, self.scene.design)
        return dataclasses.replace(measurement, tip=est.tip, bending=est.bending, entry=entry)

    def _filter(
        self, e_tip: np.ndarray, e_shape: np.ndarray, e_entry: np.ndarray | None
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """The errors through the first-order low-pass of time constant ``gains.error_filter``
        (backward Euler at the control rate). The first tick starts it, and the entry error's
        each time the body reaches the entry plane. Filtering the errors, not the measurement,
        leaves a plan the arm follows without error: no lag of the moving reference."""
        alpha = self._dt / (self.gains.error_filter + self._dt)
        state = self._filtered
        for k, v in (("tip", e_tip), ("shape", e_shape), ("entry", e_entry)):
            old = state.get(k)
            if v is None:
                state.pop(k, None)
            else:
                state[k] = v if old is None else old + alpha * (v - old)
        return state["tip"], state["shape"], state.get("entry")

    def command(self, t: float, measurement: Measurement | None = None) -> Command:
        i, a = self._interp(t)
        g = self.gains
        sc = self.scene
        nw = self._nw
        table = self._table
        if a == 0.0 or i + 1 >= table.shape[0]:
            row = table[i]
        else:
            row = table[i] + a * self._table_step[i]
        c_ref, c_ff = self._cols  # the table's columns: tip, reference, feed-forward, slide
        slide_ref = float(row[c_ff])
        if measurement is not None and (measurement.tip is None or measurement.bending is None):
            measurement = self._estimate(measurement, i, a)
        if measurement is not None:
            e_tip = row[:3] - measurement.tip
            e_shape = np.empty(c_ref - 3)
            e_shape[:nw] = row[3 : 3 + nw] - measurement.bending.reshape(-1)
            if not sc.slide_locked:
                e_shape[nw] = row[3 + nw] - measurement.insertion
            e_entry = None
            if self._entry is not None and measurement.entry is not None and self._entry_ok[i]:
                e_entry = self._entry[i] - measurement.entry
            if g.error_filter > 0.0:
                e_tip, e_shape, e_entry = self._filter(e_tip, e_shape, e_entry)
            step = g.tip_gain * (self._pinv[i] @ e_tip) + g.shape_gain * (self._null[i] @ e_shape)
            if e_entry is not None:
                step = step + g.entry_gain * (self._entry_pinv[i] @ e_entry)
            # np.clip's bounds as np.maximum then np.minimum: the same numbers, a third the cost
            z = np.minimum(np.maximum(self.z + self._step_scale * step, self._low), self._limit)
            if not sc.slide_locked:
                # anti-windup: no integration that pushes the slide command past its range
                u = slide_ref + z[nw]
                lo, hi = sc.slide_range
                if (u < lo and step[nw] < 0.0) or (u > hi and step[nw] > 0.0):
                    z[nw] = self.z[nw]
            self.z = z
        slide = None
        if not sc.slide_locked:
            slide = self._slide_ctrl(slide_ref + self.z[nw])
        zw = self.z[:nw]
        if sc.actuator == "length":
            dl = row[c_ref:c_ff] + self._a @ zw
            return Command(slide, self._to_ctrl(dl), self._dl_rate[i], self._slide_rates[i])
        force = row[c_ref:c_ff] + self._k * zw
        tension = static_tensions(self._jl[i], force, g.pretension)
        return Command(slide, self._tension_ctrl(tension), self._tff_rate[i], self._slide_rates[i])


class ClosedLoopBatch(PlanBatch):
    """N prepared closed loops, one tick for every world as array operations: the integral
    correction (tip task, entry-hole task in its null space, shape in the null space of both,
    the clip and the slide's anti-windup) and the tendon commands, the formulas of
    :meth:`ClosedLoop.command` batched. It reads the full shape measurement (``sensing =
    "shape"`` without noise or hold: the batch runner's); the tension motors' pull-only statics
    are solved world by world (``scipy.optimize.nnls``)."""

    def __init__(self, controllers: Sequence[ClosedLoop]) -> None:
        super().__init__(controllers)
        cs = list(controllers)
        self._pinv = stack([c._pinv for c in cs])
        self._null = stack([c._null for c in cs])
        self._tip_ref = stack([c._tip_ref for c in cs])
        self._ref = stack([c._ref for c in cs])
        self.z = np.stack([c.z for c in cs]).astype(float)
        self._limit = np.stack([c._limit for c in cs])
        self._gain = np.array(
            [[c.gains.tip_gain, c.gains.shape_gain, c.gains.entry_gain] for c in cs]
        )
        self._pretension = np.array([c.gains.pretension for c in cs])
        dt = np.array([c._dt for c in cs])
        tau = np.array([c.gains.error_filter for c in cs])
        self._alpha = dt / (tau + dt)  # 1 where a world has no filter
        self._filters = bool(np.any(tau > 0.0))
        self._filtered: dict[str, np.ndarray] = {}
        self._step_scale = np.array([c._dt * c._scale for c in cs])
        self._nw = cs[0]._nw
        self._a = np.stack([c._a for c in cs])
        self._has_entry = np.array([c._entry is not None for c in cs])
        nj = self.z.shape[1]
        if self._has_entry.any():
            self._entry = stack(
                [c._entry if c._entry is not None else np.full((c._t.size, 2), np.nan) for c in cs]
            )
            self._entry_pinv = stack(
                [
                    c._entry_pinv if c._entry is not None else np.zeros((c._t.size, nj, 2))
                    for c in cs
                ]
            )
        if self._tension:
            self._force = stack([c._force for c in cs])
            self._jl = stack([c._jl for c in cs])
            self._k = np.stack([stiffness_diagonal(c.scene.design) for c in cs])

    def _filter(self, name: str, value: np.ndarray, seen: np.ndarray | None = None) -> np.ndarray:
        """:meth:`ClosedLoop._filter` of one error for every world (a world without a filter
        passes it through); ``seen``: the worlds whose entry error exists this tick (the others
        restart theirs)."""
        state = self._filtered
        old = state.get(name)
        alpha = self._alpha.reshape((-1,) + (1,) * (value.ndim - 1))
        out = value if old is None else old + alpha * (value - old)
        if seen is not None:
            was = state.get(name + "_seen")
            if was is not None:  # a world that saw no entry error last tick starts afresh
                out = np.where(was[:, None], out, value)
            state[name + "_seen"] = seen.copy()
        state[name] = out
        return out

    def command_batch(self, t: float, measurement: BatchMeasurement | None) -> BatchCommand:
        """Every world's commands at plan time ``t``, corrected by what it measured."""
        i, a = self._interp(t)
        rows = np.arange(self.n)
        slide_rate = self._slide_rate[rows, i]
        nw = self._nw
        base_slide = self._lerp(self._slide, i, a)
        if measurement is not None:
            e_tip = self._lerp(self._tip_ref, i, a) - measurement.tip
            meas = measurement.bending.reshape(self.n, -1)
            if not self.locked:
                meas = np.concatenate([meas, measurement.insertion[:, None]], axis=1)
            e_shape = self._lerp(self._ref, i, a) - meas
            if self._filters:
                e_tip, e_shape = self._filter("tip", e_tip), self._filter("shape", e_shape)
            g = self._gain
            step = g[:, :1] * np.einsum("wij,wj->wi", self._pinv[rows, i], e_tip) + g[
                :, 1:2
            ] * np.einsum("wij,wj->wi", self._null[rows, i], e_shape)
            if self._has_entry.any():
                target = self._entry[rows, i]
                ok = self._has_entry & np.isfinite(target).all(axis=1)
                ok &= np.isfinite(measurement.entry).all(axis=1)
                e_entry = np.where(ok[:, None], target - measurement.entry, 0.0)
                if self._filters:
                    e_entry = self._filter("entry", e_entry, ok)
                extra = np.einsum("wij,wj->wi", self._entry_pinv[rows, i], e_entry)
                step = step + np.where(ok[:, None], g[:, 2:3] * extra, 0.0)
            z = np.clip(self.z + self._step_scale[:, None] * step, -self._limit, self._limit)
            if not self.locked:
                u = base_slide + z[:, nw]
                lo, hi = self._srange[:, 0], self._srange[:, 1]
                hold = ((u < lo) & (step[:, nw] < 0.0)) | ((u > hi) & (step[:, nw] > 0.0))
                z[:, nw] = np.where(hold, self.z[:, nw], z[:, nw])
            self.z = z
        slide = None if self.locked else self._slide_ctrl(base_slide + self.z[:, nw])
        zw = self.z[:, :nw]
        if not self._tension:
            dl = self._lerp(self._dl, i, a) + np.einsum("wij,wj->wi", self._a, zw)
            ctrl = np.clip(self._rest + dl, self._lo, self._hi)
            return BatchCommand(slide, ctrl, self._dl_rate[rows, i], slide_rate)
        force = self._lerp(self._force, i, a) + self._k * zw
        tension = np.stack(
            [
                static_tensions(self._jl[w, i[w]], force[w], self._pretension[w])
                for w in range(self.n)
            ]
        )
        tension = np.clip(tension, 0.0, self._tmax[:, None])
        return BatchCommand(slide, tension, self._tff_rate[rows, i], slide_rate)
