"""Head-traction path following (SPEC 6) and its relay, follow-the-leader and clearance variants.

The arm is pushed along the insertion axis z by a slide: at insertion depth d its base is at
z = d - L_tot (SPEC 6.1). :func:`follow` walks the tip along a :class:`~softsim.paths.Path` in
steps of arc length ``du`` and returns a :class:`TractionPlan` (depth, configurations, tendon and
motor displacements, phase states, status, metrics).

Methods:

* ``"head"`` (Algorithm 2): only the head is solved per step, in closed form (P1) with the
  insertion as one scalar root; every proximal segment replays the curvature the segment in front
  of it had when its base was at the same place (the copy rule of SPEC 6.2). Scalar ``math`` code.
* ``"relay"`` (Algorithm 2-R): every proximal segment is placed on the extended path by one 1-C
  step (SPEC 5.2) from its chained base frame, then the head solves. Exact for unequal lengths;
  chosen automatically (with a warning) when the segment lengths differ.
* ``"ftl"``: classic whole-body follow-the-leader: all 2n bending parameters and the insertion
  re-solved each step, body samples to the extended path by least squares, tip held on the path.
* ``"clearance"``: keeps every body sample clear of the entry hole and the pipe (see
  :class:`~softsim.pathmetrics.Clearance`) while the tip stays on the path.
"""

from __future__ import annotations

import bisect
import math
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq

from softsim.design import ArmDesign
from softsim.errors import InputError
from softsim.kinematics import body_samples, chain_frames, motor_dl, tendon_dl
from softsim.pathmetrics import Clearance, path_following_metrics
from softsim.paths import Path

METHODS = ("head", "relay", "ftl", "clearance")
STATUSES = (
    "completed",
    "insertion_limit",
    "head_infeasible",
    "segment_infeasible",
    "no_clearance",
)

Frame = tuple[tuple[float, ...], tuple[float, float, float]]


class TractionError(InputError):
    """Bad input to :func:`follow` (the message names the argument and what was expected)."""


# ----------------------------------------------------------------------------------------------
# scalar kernels: frames as (R as a 9-tuple row-major, p as a 3-tuple)


def _sinc(x: float) -> float:
    if abs(x) < 1e-4:
        x2 = x * x
        return 1.0 - x2 / 6.0 + x2 * x2 / 120.0
    return math.sin(x) / x


def _advance(r: tuple[float, ...], p: tuple[float, float, float], vx: float, vy: float, L: float):
    """Chain one constant-curvature segment with bending vector (vx, vy) = theta (cos, sin)."""
    th = math.hypot(vx, vy)
    r0, r1, r2, r3, r4, r5, r6, r7, r8 = r
    if th < 1e-15:
        return r, (p[0] + L * r2, p[1] + L * r5, p[2] + L * r8)
    cp = vx / th
    sp = vy / th
    ct = math.cos(th)
    st = math.sin(th)
    h = 0.5 * th
    sh = math.sin(h)
    chord = L * _sinc(h)
    lx = chord * cp * sh
    ly = chord * sp * sh
    lz = chord * math.cos(h)
    a00 = cp * cp * ct + sp * sp
    a01 = sp * cp * (ct - 1.0)
    a02 = cp * st
    a11 = sp * sp * ct + cp * cp
    a12 = sp * st
    a20 = -cp * st
    a21 = -sp * st
    p_new = (
        p[0] + r0 * lx + r1 * ly + r2 * lz,
        p[1] + r3 * lx + r4 * ly + r5 * lz,
        p[2] + r6 * lx + r7 * ly + r8 * lz,
    )
    r_new = (
        r0 * a00 + r1 * a01 + r2 * a20,
        r0 * a01 + r1 * a11 + r2 * a21,
        r0 * a02 + r1 * a12 + r2 * ct,
        r3 * a00 + r4 * a01 + r5 * a20,
        r3 * a01 + r4 * a11 + r5 * a21,
        r3 * a02 + r4 * a12 + r5 * ct,
        r6 * a00 + r7 * a01 + r8 * a20,
        r6 * a01 + r7 * a11 + r8 * a21,
        r6 * a02 + r7 * a12 + r8 * ct,
    )
    return r_new, p_new


def _local(r: tuple[float, ...], p: tuple[float, float, float], c: tuple[float, float, float]):
    """c expressed in the frame (r, p): R^T (c - p)."""
    dx = c[0] - p[0]
    dy = c[1] - p[1]
    dz = c[2] - p[2]
    return (
        r[0] * dx + r[3] * dy + r[6] * dz,
        r[1] * dx + r[4] * dy + r[7] * dz,
        r[2] * dx + r[5] * dy + r[8] * dz,
    )


def _ell(b: tuple[float, float, float]) -> float:
    """P1 arc length (SPEC 2.3) to reach local point b."""
    rho = math.hypot(b[0], b[1])
    theta = 2.0 * math.atan2(rho, b[2])
    s = _sinc(0.5 * theta)
    if s <= 0.0:
        return math.inf
    return math.sqrt(rho * rho + b[2] * b[2]) / s


def _p1(b: tuple[float, float, float]) -> tuple[float, float]:
    """P1 bending angle and plane for local point b."""
    rho = math.hypot(b[0], b[1])
    phi = math.atan2(b[1], b[0]) if rho > 0.0 else 0.0
    return 2.0 * math.atan2(rho, b[2]), phi


_IDENTITY = (1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)


class _NoRootError(Exception):
    pass


def _root(
    f: Callable[[float], float],
    x0: float,
    slope: float,
    lo: float,
    hi: float,
    ftol: float = 1e-15,
    maxit: int = 60,
) -> tuple[float, float]:
    """Root of f in [lo, hi] from the guess x0: secant steps, kept inside a bracket (bisection).

    ``slope`` is the expected df/dx for the first step. Returns (x, slope at the root). Raises
    :class:`_NoRootError` if the iteration leaves [lo, hi] without finding a sign change or stalls.
    """
    x0 = min(max(x0, lo), hi)
    f0 = f(x0)
    if abs(f0) <= ftol:
        return x0, slope
    a = b = None  # a: f > 0 side, b: f < 0 side
    fa = fb = 0.0
    if f0 > 0.0:
        a, fa = x0, f0
    else:
        b, fb = x0, f0
    x1 = x0 - f0 / slope
    for _ in range(maxit):
        if a is not None and b is not None:
            left, right = min(a, b), max(a, b)
            if not (left < x1 < right):
                x1 = 0.5 * (a + b)
        elif x1 < lo or x1 > hi:
            x1 = min(max(x1, lo), hi)
            if x1 == x0:
                raise _NoRootError
        f1 = f(x1)
        if abs(f1) <= ftol:
            return x1, (f1 - f0) / (x1 - x0) if x1 != x0 else slope
        if f1 > 0.0:
            a, fa = x1, f1
        else:
            b, fb = x1, f1
        if x1 != x0 and f1 != f0:
            slope = (f1 - f0) / (x1 - x0)
        x2 = x1 - f1 / slope
        if a is not None and b is not None and abs(a - b) <= 4e-16 * max(1.0, abs(x1)):
            if min(abs(fa), abs(fb)) < 1e-11:
                return (a if abs(fa) < abs(fb) else b), slope
            raise _NoRootError
        x0, f0, x1 = x1, f1, x2
    raise _NoRootError


# ----------------------------------------------------------------------------------------------
# the plan


@dataclass
class TractionPlan:
    """Result of :func:`follow`: one row per step k = 0..K (k = 0 is state A, d = 0).

    Attributes:
        method: the method actually used ("head", "relay", "ftl", "clearance").
        design, path, du: the inputs.
        u: ``(K+1,)`` arc length of the tip reference per step (m).
        depth: ``(K+1,)`` insertion d per step (m); the base is at z = d - L_tot.
        config: ``(K+1, n, 2)`` (theta, phi) per segment, proximal first (rad).
        tendon_dl, motor_dl: tendon and motor displacements per step (m), SPEC 3.
        state: phase per step: "A" before the head is fully inside, then one letter later for
            each junction that passed the entry point ("B", "C" for n = 3), and the letter after
            the last (``"D"`` for n = 3) at the final step of a completed plan (SPEC 6.4).
        tip, reference: ``(K+1, 3)`` tip and its reference point C(u_k) (m).
        status: one of :data:`STATUSES`; ``stop_step`` the step that failed (None if completed)
            and ``stop_u`` its reference arc length (m); ``message`` says why. The rows up to the
            failed step are kept.
        solve_time_s: ``(K+1,)`` solver time per step (s).
        metrics: SPEC 7 metrics, unit-suffixed keys.
        clearance: free space used for the clearance metrics (and planning, for "clearance").
    """

    method: str
    design: ArmDesign
    path: Path
    du: float
    u: np.ndarray
    depth: np.ndarray
    config: np.ndarray
    tendon_dl: np.ndarray
    motor_dl: np.ndarray
    state: list[str]
    tip: np.ndarray
    reference: np.ndarray
    status: str
    stop_step: int | None
    message: str
    solve_time_s: np.ndarray
    clearance: Clearance
    stop_u: float | None = None
    metrics: dict[str, float | int | bool] = field(default_factory=dict)

    @property
    def steps(self) -> int:
        """Number of insertion steps K (rows - 1)."""
        return len(self.depth) - 1

    def base(self, step: int) -> np.ndarray:
        """Base pose T_0(d) of a step, 4x4."""
        t = np.eye(4)
        t[2, 3] = self.depth[step] - self.design.total_length
        return t

    def frames(self, step: int | None = None) -> np.ndarray:
        """Chain frames T_0..T_n: ``(n+1, 4, 4)`` for one step, ``(K+1, n+1, 4, 4)`` for all."""
        if step is None:
            base = np.broadcast_to(np.eye(4), (len(self.depth), 4, 4)).copy()
            base[:, 2, 3] = self.depth - self.design.total_length
            return chain_frames(self.config, self.design.lengths, base)
        return chain_frames(self.config[step], self.design.lengths, self.base(step))

    def body(self, step: int | None = None, m: int = 31) -> tuple[np.ndarray, np.ndarray]:
        """Backbone points and tangents, m per segment: ``(n, m, 3)`` each, or with a leading
        step axis for ``step=None`` (all steps)."""
        return body_samples(
            self.config if step is None else self.config[step],
            self.design.lengths,
            m,
            frames=self.frames(step),
        )

    def summary(self) -> str:
        """One line: method, status, steps and the headline metrics in mm."""
        m = self.metrics
        return (
            f"{self.method}: {self.status} after {self.steps} steps, d = {self.depth[-1]:.4f} m, "
            f"tip err {m.get('tip_error_max_m', math.nan):.2e} m, body dev "
            f"{1e3 * m.get('body_deviation_max_m', math.nan):.2f} mm, hole clearance "
            f"{1e3 * m.get('hole_clearance_min_m', math.nan):.2f} mm, pipe clearance "
            f"{1e3 * m.get('pipe_clearance_min_m', math.nan):.2f} mm"
        )


# ----------------------------------------------------------------------------------------------
# solvers: each returns per-step depth, bending vectors (n, 2) and solve times


@dataclass
class _Run:
    depth: list[float]
    w: list[list[tuple[float, float]]]  # bending vectors theta (cos phi, sin phi) per segment
    times: list[float]
    status: str = "completed"
    stop_step: int | None = None
    message: str = ""


class _StopError(Exception):
    def __init__(self, status: str, message: str) -> None:
        super().__init__(message)
        self.status = status
        self.message = message


class _Context:
    """Shared per-run data of the scalar solvers."""

    def __init__(self, path: Path, design: ArmDesign, u: np.ndarray, max_depth: float) -> None:
        self.path = path
        self.design = design
        self.L = [float(v) for v in design.segment_lengths]
        self.n = len(self.L)
        self.Ltot = design.total_length
        self.Ln = self.L[-1]
        self.theta_max = design.theta_max
        self.u = u
        self.targets = [tuple(map(float, c)) for c in path.points(u)]
        self.max_depth = max_depth

    def head_on_target(
        self, r: tuple[float, ...], p: tuple[float, float, float], k: int
    ) -> tuple[float, float]:
        """Head bending vector that puts the tip on target k from head base frame (r, p)."""
        th, ph = _p1(_local(r, p, self.targets[k]))
        return th * math.cos(ph), th * math.sin(ph)

    def check_head(self, k: int, w_head: tuple[float, float]) -> None:
        th = math.hypot(*w_head)
        if th > self.theta_max * (1.0 + 1e-12):
            raise _StopError(
                "head_infeasible",
                f"step {k} (u = {self.u[k]:.4f} m): the head needs theta = "
                f"{math.degrees(th):.2f} deg > theta_max = {math.degrees(self.theta_max):.1f} deg",
            )

    def depth_root(
        self, k: int, f: Callable[[float], float], d_prev: float, guess: float, slope: float
    ) -> tuple[float, float]:
        """Insertion d_k: root of f (= ell - L_n, decreasing in d) near guess, d >= d_prev."""
        try:
            d, slope = _root(f, guess, slope, d_prev, self.max_depth)
            if d >= d_prev - 1e-15:
                return d, slope
        except _NoRootError:
            pass
        # SPEC 6.3 bracket: [d_prev, d_prev + 2 du], extended by 2 du while f(hi) > 0
        du2 = 2.0 * max(self.u[k] - self.u[k - 1], 1e-6)
        lo = d_prev
        f_lo = f(lo)
        if f_lo < 0.0:
            raise _StopError(
                "head_infeasible",
                f"step {k} (u = {self.u[k]:.4f} m): the head reaches the target without advancing "
                f"the slide; the tip would have to move back (path turns back too sharply)",
            )
        hi = min(lo + du2, self.max_depth)
        while f(hi) > 0.0:
            if hi >= self.max_depth:
                raise _StopError(
                    "insertion_limit",
                    f"step {k} (u = {self.u[k]:.4f} m): the target needs an insertion beyond "
                    f"d_max = {self.max_depth:.4f} m",
                )
            hi = min(hi + du2, self.max_depth)
        d = brentq(f, lo, hi, xtol=1e-15, rtol=4.5e-16, maxiter=200)
        return d, slope


def _interp_history(hd: list[float], hx: list[float], hy: list[float], tau: float):
    """Curvature vector of the head at depth tau (linear in d, zero before the start)."""
    if tau <= 0.0:
        return 0.0, 0.0
    i = bisect.bisect_right(hd, tau) - 1
    if i >= len(hd) - 1:
        return hx[-1], hy[-1]
    d0, d1 = hd[i], hd[i + 1]
    t = (tau - d0) / (d1 - d0)
    return hx[i] + t * (hx[i + 1] - hx[i]), hy[i] + t * (hy[i + 1] - hy[i])


def _solve_head(ctx: _Context) -> _Run:
    """Algorithm 2 (SPEC 6.3) with the copy rule of SPEC 6.2, scalar code."""
    n, L, Ln, Ltot = ctx.n, ctx.L, ctx.Ln, ctx.Ltot
    lags = [sum(L[j : n - 1]) for j in range(n - 1)]
    hd, hx, hy = [0.0], [0.0], [0.0]  # head history: depth, curvature vector
    run = _Run(depth=[0.0], w=[[(0.0, 0.0)] * n], times=[0.0])
    slope = -1.0
    d_prev = d_prev2 = 0.0
    for k in range(1, len(ctx.u)):
        t0 = time.perf_counter()
        target = ctx.targets[k]

        def base_frame(d: float):
            r, p = _IDENTITY, (0.0, 0.0, d - Ltot)
            for j in range(n - 1):
                cx, cy = _interp_history(hd, hx, hy, d - lags[j])
                r, p = _advance(r, p, cx * L[j], cy * L[j], L[j])
            return r, p

        def resid(d: float, target: tuple[float, float, float] = target) -> float:
            r, p = base_frame(d)
            return _ell(_local(r, p, target)) - Ln

        guess = d_prev + (d_prev - d_prev2) if k > 1 else d_prev + (ctx.u[k] - ctx.u[k - 1])
        try:
            d, slope = ctx.depth_root(k, resid, d_prev, guess, slope)
            r, p = base_frame(d)
            wh = ctx.head_on_target(r, p, k)
            ctx.check_head(k, wh)
        except _StopError as stop:
            run.status, run.stop_step, run.message = stop.status, k, stop.message
            break
        prox = []
        for j in range(n - 1):
            cx, cy = _interp_history(hd, hx, hy, d - lags[j])
            prox.append((cx * L[j], cy * L[j]))
        hd.append(d)
        hx.append(wh[0] / Ln)
        hy.append(wh[1] / Ln)
        run.times.append(time.perf_counter() - t0)
        run.depth.append(d)
        run.w.append([*prox, wh])
        d_prev2, d_prev = d_prev, d
    return run


def _one_c(
    ctx: _Context,
    r: tuple[float, ...],
    p: tuple[float, float, float],
    s_a: float,
    L: float,
    guess: float,
) -> float:
    """SPEC 5.2, one segment: path parameter s of the first root of ell(T^-1 C(s)) = L."""
    point = ctx.path.point_xyz

    def h(s: float) -> float:
        return _ell(_local(r, p, point(s))) - L

    s_max = ctx.path.length + 2.0 * ctx.Ltot
    try:
        s, _ = _root(h, guess, 1.0, s_a + 0.5 * L, s_a + 1.5 * L)
        return s
    except _NoRootError:
        pass
    lo, hi = s_a + 0.5 * L, s_a + 1.05 * L
    while h(lo) > 0.0:
        lo = s_a + 0.5 * (lo - s_a)
        if lo - s_a < 1e-9:
            raise _NoRootError
    while h(hi) < 0.0:
        hi += 0.25 * L
        if hi > s_max:
            raise _NoRootError
    return brentq(h, lo, hi, xtol=1e-15, rtol=4.5e-16, maxiter=200)


def _solve_relay(ctx: _Context) -> _Run:
    """Algorithm 2-R (SPEC 6.6): proximal segments by 1-C on the extended path, then the head."""
    n, L, Ln, Ltot = ctx.n, ctx.L, ctx.Ln, ctx.Ltot
    run = _Run(depth=[0.0], w=[[(0.0, 0.0)] * n], times=[0.0])
    # path parameter of every proximal junction (warm starts); straight arm at d = 0
    s_nodes = [sum(L[: j + 1]) - Ltot for j in range(n - 1)]
    last = {"d": 0.0, "s": list(s_nodes)}
    slope = -1.0
    d_prev = d_prev2 = 0.0
    for k in range(1, len(ctx.u)):
        t0 = time.perf_counter()
        target = ctx.targets[k]

        def chain(d: float):
            r, p = _IDENTITY, (0.0, 0.0, d - Ltot)
            s_a = d - Ltot
            shift = d - last["d"]
            ws, ss = [], []
            for j in range(n - 1):
                s = _one_c(ctx, r, p, s_a, L[j], last["s"][j] + shift)
                th, ph = _p1(_local(r, p, ctx.path.point_xyz(s)))
                w = (th * math.cos(ph), th * math.sin(ph))
                r, p = _advance(r, p, w[0], w[1], L[j])
                ws.append(w)
                ss.append(s)
                s_a = s
            last["d"], last["s"] = d, ss
            return r, p, ws

        def resid(d: float, target: tuple[float, float, float] = target) -> float:
            r, p, _ = chain(d)
            return _ell(_local(r, p, target)) - Ln

        guess = d_prev + (d_prev - d_prev2) if k > 1 else d_prev + (ctx.u[k] - ctx.u[k - 1])
        try:
            try:
                d, slope = ctx.depth_root(k, resid, d_prev, guess, slope)
                r, p, prox = chain(d)
            except _NoRootError:
                raise _StopError(
                    "segment_infeasible",
                    f"step {k} (u = {ctx.u[k]:.4f} m): a proximal segment finds no end point on "
                    f"the path (1-C step, SPEC 5.2)",
                ) from None
            for j, w in enumerate(prox):
                if math.hypot(*w) > ctx.theta_max * (1.0 + 1e-12):
                    raise _StopError(
                        "segment_infeasible",
                        f"step {k} (u = {ctx.u[k]:.4f} m): segment {j + 1} needs theta = "
                        f"{math.degrees(math.hypot(*w)):.2f} deg > theta_max",
                    )
            wh = ctx.head_on_target(r, p, k)
            ctx.check_head(k, wh)
        except _StopError as stop:
            run.status, run.stop_step, run.message = stop.status, k, stop.message
            break
        run.times.append(time.perf_counter() - t0)
        run.depth.append(d)
        run.w.append([*prox, wh])
        d_prev2, d_prev = d_prev, d
    return run


# ----------------------------------------------------------------------------------------------
# the public entry point


def _reference_u(length: float, du: float) -> np.ndarray:
    k = math.floor(length / du + 1e-9)
    u = du * np.arange(k + 1)
    if length - u[-1] > 1e-9:
        u = np.append(u, length)
    u[-1] = min(u[-1], length)
    if abs(u[-1] - length) <= 1e-9:
        u[-1] = length
    return u


def _states(depth: np.ndarray, design: ArmDesign, completed: bool) -> list[str]:
    lengths = design.segment_lengths
    n = len(lengths)
    # junction j|j+1 reaches E at d = sum_{k>j} L_k (SPEC 6.4)
    bounds = [sum(lengths[j + 1 :]) for j in range(n - 2, -1, -1)]
    out = []
    for d in depth:
        passed = sum(1 for b in bounds if d >= b - 1e-12)
        out.append(chr(ord("A") + passed))
    if completed and out:
        out[-1] = chr(ord("A") + n)
    return out


def _check_du(du: object, design: ArmDesign) -> float:
    try:
        v = float(du)  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise TractionError(f"du: expected a step length in metres, got {du!r}") from None
    limit = 0.5 * min(design.segment_lengths)
    if not math.isfinite(v) or v <= 0.0 or v > limit:
        raise TractionError(
            f"du: expected 0 < du <= {limit:g} m (half the shortest segment, so the copy rule "
            f"only replays known history), got {du!r}"
        )
    return v


def follow(
    path: Path,
    design: ArmDesign | None = None,
    du: float = 0.005,
    method: str = "head",
    *,
    clearance: Clearance | None = None,
    max_depth: float | None = None,
    force_head: bool = False,
    metric_samples: int = 31,
    metric_stride: int = 1,
    **options: float,
) -> TractionPlan:
    """Plan the insertion of the arm along ``path`` (SPEC 6).

    Args:
        path: the path, in the insertion frame (starts at E tangent to +z).
        design: the arm (default :class:`~softsim.design.ArmDesign`).
        du: arc-length step of the tip references (m), default 5 mm.
        method: "head", "relay", "ftl" or "clearance" (module docstring).
        clearance: entry hole and pipe; used by the "clearance" planner and for the clearance
            metrics of every method (default :class:`~softsim.pathmetrics.Clearance`).
        max_depth: largest slide insertion d_max (m), default L_tot.
        force_head: run "head" even with unequal segment lengths (inexact; for comparison).
        metric_samples: body samples per segment for the metrics (SPEC 7.3: 31).
        metric_stride: evaluate the body metrics at every this many steps and at the last.
        options: method options. "ftl": ``samples`` per segment (16), ``iterations`` (8).
            "clearance": ``margin`` (m, default 0.5 mm: the clearance the optimiser keeps),
            ``samples`` per segment (31), ``smoothness`` (0.05: weight of the jump penalty),
            ``entry_weight`` (2.0: weight of the entry offset), ``iterations`` (50, per SLSQP).
    Returns:
        :class:`TractionPlan`; check ``plan.status``.
    Raises:
        PathError (an InputError) if the head cannot follow the path's curvature; TractionError
        for other bad arguments.
    """
    if not isinstance(path, Path):
        raise TractionError(f"path: expected a softsim.paths.Path, got {path!r}")
    design = ArmDesign() if design is None else design
    if not isinstance(design, ArmDesign):
        raise TractionError(f"design: expected a softsim.design.ArmDesign, got {design!r}")
    if method not in METHODS:
        raise TractionError(f"method: expected one of {', '.join(METHODS)}, got {method!r}")
    du = _check_du(du, design)
    clearance = Clearance() if clearance is None else clearance
    if not isinstance(clearance, Clearance):
        raise TractionError(
            f"clearance: expected a softsim.pathmetrics.Clearance, got {clearance!r}"
        )
    if method == "clearance":
        clearance.check_arm(design.outer_radius)
    if max_depth is None:
        max_depth = design.total_length
    else:
        md = float(max_depth)
        if not math.isfinite(md) or md <= 0.0:
            raise TractionError(f"max_depth: expected a depth > 0 m, got {max_depth!r}")
        max_depth = md
    if int(metric_samples) < 2 or int(metric_stride) < 1:
        raise TractionError(
            f"metric_samples >= 2 and metric_stride >= 1 expected, got {metric_samples!r}, "
            f"{metric_stride!r}"
        )
    path.check(design)
    if method == "head" and not design.equal_lengths and not force_head:
        warnings.warn(
            f"segment lengths {design.segment_lengths} differ: head traction's copy rule is "
            "not exact for unequal lengths (SPEC 6.6); using the relay variant (method='relay')",
            stacklevel=2,
        )
        method = "relay"
    u = _reference_u(path.length, du)
    ctx = _Context(path, design, u, max_depth)
    if method == "head":
        _no_options(options, method)
        run = _solve_head(ctx)
    elif method == "relay":
        _no_options(options, method)
        run = _solve_relay(ctx)
    elif method == "ftl":
        from softsim._wholebody import solve_ftl

        run = solve_ftl(ctx, **options)
    else:
        from softsim._wholebody import solve_clearance

        run = solve_clearance(ctx, clearance, **options)
    return _build_plan(ctx, run, method, du, clearance, int(metric_samples), int(metric_stride))


def _no_options(options: dict, method: str) -> None:
    if options:
        raise TractionError(f"method {method!r} takes no options, got {sorted(options)}")


def _build_plan(
    ctx: _Context,
    run: _Run,
    method: str,
    du: float,
    clearance: Clearance,
    m: int,
    stride: int,
) -> TractionPlan:
    design = ctx.design
    rows = len(run.depth)
    w = np.asarray(run.w, dtype=float).reshape(rows, ctx.n, 2)
    theta = np.hypot(w[..., 0], w[..., 1])
    theta = np.where(theta < 1e-13, 0.0, theta)  # round-off of a straight segment
    phi = np.where(theta > 0.0, np.arctan2(w[..., 1], w[..., 0]), 0.0)
    config = np.stack([theta, phi], axis=-1)
    depth = np.asarray(run.depth, dtype=float)
    u = ctx.u[:rows]
    dl = tendon_dl(config, design)
    completed = run.status == "completed"
    plan = TractionPlan(
        method=method,
        design=design,
        path=ctx.path,
        du=du,
        u=u,
        depth=depth,
        config=config,
        tendon_dl=dl,
        motor_dl=motor_dl(dl, design),
        state=_states(depth, design, completed),
        tip=np.zeros((rows, 3)),
        reference=ctx.path.points(u),
        status=run.status,
        stop_step=run.stop_step,
        message=run.message or f"reached the end of the path at d = {depth[-1]:.6f} m",
        solve_time_s=np.asarray(run.times, dtype=float),
        clearance=clearance,
        stop_u=None if run.stop_step is None else float(ctx.u[run.stop_step]),
    )
    frames = plan.frames()
    plan.tip = frames[:, -1, :3, 3].copy()
    steps = list(range(0, rows, stride))
    if steps[-1] != rows - 1:
        steps.append(rows - 1)
    pts, tans = body_samples(config[steps], design.lengths, m, frames=frames[steps])
    plan.metrics = path_following_metrics(
        ctx.path,
        depth,
        plan.tip,
        plan.reference,
        frames[:, 1:-1, :3, 3],
        pts,
        tans,
        design.outer_radius,
        clearance,
        steps,
        u,
    )
    st = plan.solve_time_s[1:]
    plan.metrics["solve_time_mean_s"] = float(st.mean()) if st.size else 0.0
    plan.metrics["solve_time_median_s"] = float(np.median(st)) if st.size else 0.0
    plan.metrics["solve_time_max_s"] = float(st.max()) if st.size else 0.0
    return plan
