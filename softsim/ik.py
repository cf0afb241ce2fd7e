"""Inverse kinematics: modal backbone + virtual-path-point fit + tip closure (SPEC 5).

The arm's n constant-curvature arcs are placed on a smooth modal backbone (:mod:`softsim.backbone`)
whose tip is the target:

* 1-C (SPEC 5.2, :func:`fit_1c`): each arc starts with the end frame of the one before and ends on
  the backbone, found with the closed-form primitive P1, so the result is FK-consistent;
* tip closure (SPEC 5.3): the backbone length L_b is adjusted until the last node lands on the
  backbone's own tip, so the arm's tip is the target to solver precision.

Two solvers compute the same solution. The fast path (planar backbones of set P, the default) solves
the closure, the tip equations and the n node equations as one square Newton system in
(a1, a2, L_b, sigma_1..sigma_{n-1}) with an analytic Jacobian over a Gauss-Legendre rule: for the
planar case the node chords alone fix every arc, so an IK is a handful of 5x5 Newton steps. The
reference path is the SPEC's nested algorithm (tip solve -> 1-C with Brent -> secant on L_b, with
the 25-point scan), used for spatial backbones (b1 != 0), CB, root selection by tangent deviation,
and as the first fallback. :func:`solve` tries further postures, branches and the other mode set
before it gives up, and says which path it took in ``IKSolution.fallback``.
"""

from __future__ import annotations

import itertools
import math
import sys
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, ClassVar

import numpy as np

from softsim import kinematics as kin
from softsim.backbone import (
    Backbone,
    BackboneError,
    check_mode_set,
    gauss_legendre,
    solve_tip,
)
from softsim.design import ArmDesign
from softsim.errors import InputError, SoftsimError

DEFAULT_DESIGN = ArmDesign()


def _optimize():
    """scipy.optimize, imported on first use: the fast path does not need it, and importing it
    costs more than a thousand solves (it matters for a one-shot ``softsim ik``)."""
    from scipy import optimize

    return optimize


def _dense_step(jac: list[list[float]], f: list[float]) -> list[float] | None:
    """Solve jac @ step = f (LAPACK gesv), None if singular.

    Uses scipy's LAPACK binding when scipy.linalg is already loaded (half the call overhead of
    numpy.linalg.solve, which wraps the same routine); otherwise numpy, so that a single solve
    does not pay scipy's import time.
    """
    lapack = sys.modules.get("scipy.linalg.lapack")
    if lapack is not None:
        _, _, sol, info = lapack.dgesv(jac, f)
        if info != 0:
            return None
        step = sol.tolist()
    else:
        try:
            step = np.linalg.solve(jac, f).tolist()
        except np.linalg.LinAlgError:
            return None
    return step if all(math.isfinite(v) for v in step) else None


EXTRA_KEYS = ("a3", "a4", "a5", "a6")
POSTURE_KEYS = (
    "mode_set",
    "b1",
    *EXTRA_KEYS,
    "sign",
    "branch",
    "roots",
    "optimise",
    "objective",
    "bounds",
    "fallback",
)
OBJECTIVES = ("rms_body", "max_body", "tangent")
OPTIMISABLE = ("a3", "b1")
GL_NODES = 16
NEWTON_TOL = 1e-14
ACCEPT_TIP = 1e-9
THETA_SLACK = 1e-12
STRAIGHT_TOL = 1e-10


class UnreachableError(SoftsimError, ValueError):
    """The target cannot be reached; ``reason`` is one of beyond_reach, theta_max, no_backbone."""

    def __init__(self, message: str, reason: str, details: dict[str, Any] | None = None):
        super().__init__(message)
        self.reason = reason
        self.details = details or {}


class _AttemptError(Exception):
    """Internal: one posture/solver attempt failed (reason as in UnreachableError).

    ``fit`` keeps a solution that exists but breaks theta_max: it warm-starts the next posture.
    """

    def __init__(
        self,
        message: str,
        reason: str,
        details: dict[str, Any] | None = None,
        fit: _Fit | None = None,
    ):
        super().__init__(message)
        self.reason = reason
        self.details = details or {}
        self.fit = fit


# --------------------------------------------------------------------------- input validation


@dataclass(frozen=True)
class Posture:
    """Backbone knobs (SPEC 4.5): they change the arm's posture, not its tip.

    Attributes:
        mode_set: "P" (default) or "CB".
        b1: twist rate of the backbone azimuth (rad per unit sigma); non-zero = spatial backbone.
        extra: fixed pitch coefficients (a3, a4, ...) of set P.
        sign: branch of the CB closed form (+1 or -1).
        branch: initial-guess family of the set-P tip solve (0 = single circle, 1, 2 = S-shapes).
        roots: 1-C root choice, "first" (smallest s_i) or "tangent" (minimal J_i, SPEC 5.5a).
    """

    mode_set: str = "P"
    b1: float = 0.0
    extra: tuple[float, ...] = ()
    sign: int = 1
    branch: int = 0
    roots: str = "first"

    def label(self) -> str:
        """Short description used in ``IKSolution.fallback``."""
        parts = []
        if self.mode_set != "P":
            parts.append(f"mode_set:{self.mode_set}{'+' if self.sign > 0 else '-'}")
        if self.b1:
            parts.append(f"b1={self.b1:g}")
        for k, v in enumerate(self.extra):
            if v:
                parts.append(f"a{k + 3}={v:g}")
        if self.branch:
            parts.append(f"branch={self.branch}")
        return ",".join(parts) or "default"

    def as_dict(self) -> dict[str, Any]:
        """Plain dict of the knobs (extra coefficients as a3, a4, ...)."""
        out: dict[str, Any] = {"mode_set": self.mode_set, "b1": self.b1, "sign": self.sign}
        out["branch"] = self.branch
        out["roots"] = self.roots
        for k, v in enumerate(self.extra):
            out[f"a{k + 3}"] = v
        return out


@dataclass(frozen=True)
class _Options:
    optimise: str | None = None
    objective: str = "rms_body"
    bounds: tuple[float, float] = (-1.5, 1.5)
    fallback: bool = True
    explicit: frozenset[str] = frozenset()


def _finite(name: str, value: Any) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name}: expected a finite number, got {value!r}") from None
    if not math.isfinite(v):
        raise InputError(f"{name}: expected a finite number, got {value!r}")
    return v


def check_target(target: Any) -> np.ndarray:
    """Target as a float array (3,), or an InputError naming the problem."""
    if isinstance(target, str):
        raise InputError(f"target: expected 3 finite numbers (m), got {target!r}")
    try:
        arr = np.asarray(target, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"target: expected 3 finite numbers (m), got {target!r}") from None
    if arr.shape != (3,):
        raise InputError(f"target: expected 3 numbers (x, y, z in m), got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise InputError(f"target: expected finite numbers, got {arr.tolist()}")
    return arr


def parse_posture(posture: dict[str, Any]) -> tuple[Posture, _Options]:
    """Validate posture keywords; an unknown key is an error that lists the valid ones."""
    unknown = [k for k in posture if k not in POSTURE_KEYS]
    if unknown:
        raise InputError(
            f"unknown posture key {unknown[0]!r}; valid keys: {', '.join(POSTURE_KEYS)}"
        )
    try:
        mode_set = check_mode_set(posture.get("mode_set", "P"))
    except BackboneError as exc:
        raise InputError(str(exc)) from None
    b1 = _finite("b1", posture.get("b1", 0.0))
    extra = [_finite(k, posture.get(k, 0.0)) for k in EXTRA_KEYS]
    while extra and extra[-1] == 0.0:
        extra.pop()
    if mode_set == "CB" and extra:
        raise InputError("a3..a6: extra pitch coefficients apply to mode set P only, not CB")
    sign = posture.get("sign", 1)
    if sign not in (1, -1) or isinstance(sign, bool):
        raise InputError(f"sign: expected +1 or -1, got {sign!r}")
    branch = posture.get("branch", 0)
    if isinstance(branch, bool) or not isinstance(branch, int) or not 0 <= branch < len(_BRANCHES):
        raise InputError(f"branch: expected an integer 0..{len(_BRANCHES) - 1}, got {branch!r}")
    roots = posture.get("roots", "first")
    if roots not in ("first", "tangent"):
        raise InputError(f"roots: expected 'first' or 'tangent', got {roots!r}")
    optimise = posture.get("optimise")
    if optimise is not None and optimise not in OPTIMISABLE:
        raise InputError(f"optimise: expected one of {', '.join(OPTIMISABLE)}, got {optimise!r}")
    if optimise == "a3" and mode_set == "CB":
        raise InputError("optimise: a3 is a knob of mode set P, not CB")
    objective = posture.get("objective", "rms_body")
    if objective not in OBJECTIVES:
        raise InputError(f"objective: expected one of {', '.join(OBJECTIVES)}, got {objective!r}")
    bounds = posture.get("bounds", (-1.5, 1.5))
    try:
        lo, hi = (_finite("bounds", v) for v in bounds)
    except (TypeError, ValueError):
        raise InputError(f"bounds: expected two numbers (low, high), got {bounds!r}") from None
    if not lo < hi:
        raise InputError(f"bounds: expected low < high, got {bounds!r}")
    fb = posture.get("fallback", True)
    if not isinstance(fb, bool):
        raise InputError(f"fallback: expected True or False, got {fb!r}")
    explicit = frozenset(
        k for k in posture if k in (*EXTRA_KEYS, "b1", "mode_set", "sign", "branch")
    )
    return (
        Posture(mode_set, b1, tuple(extra), int(sign), branch, roots),
        _Options(optimise, objective, (lo, hi), fb, explicit),
    )


def check_reach(target: np.ndarray, design: ArmDesign) -> None:
    """Raise UnreachableError when the target is farther than the arm's total length.

    The straight arm's tip (0, 0, L_tot) is at exactly that distance; targets within
    STRAIGHT_TOL of it are accepted (and solved as the straight arm).
    """
    dist = float(np.linalg.norm(target))
    reach = design.total_length
    off_straight = float(np.linalg.norm(target - np.array([0.0, 0.0, reach])))
    if dist > reach * (1.0 + 4e-16) and off_straight > STRAIGHT_TOL:
        raise UnreachableError(
            f"target ({', '.join(f'{v:g}' for v in target)}) m is {dist - reach:.6g} m beyond "
            f"the arm's reach ({reach:g} m = total length; distance {dist:.6g} m)",
            "beyond_reach",
            {"distance_m": dist, "reach_m": reach, "excess_m": dist - reach},
        )


# --------------------------------------------------------------------------- 1-C (SPEC 5.2)


def _p1(bx: float, by: float, bz: float) -> tuple[float, float, float]:
    """Scalar primitive P1: (theta, phi, ell) of the arc from the origin (+z) to b."""
    rho = math.hypot(bx, by)
    phi = math.atan2(by, bx) if rho > 0.0 else 0.0
    half = math.atan2(rho, bz)
    norm = math.hypot(rho, bz)
    if half < 1e-6:
        ell = norm * (1.0 + half * half / 6.0)
    else:
        s = math.sin(half)
        ell = norm * half / s if s > 0.0 else math.inf
    return 2.0 * half, phi, ell


class Curve:
    """What 1-C needs from a curve: points, tangents and closest points on [0, s_max]."""

    s_max: float

    def position(self, s: np.ndarray | float) -> np.ndarray: ...  # pragma: no cover

    def tangent(self, s: np.ndarray | float) -> np.ndarray: ...  # pragma: no cover

    def closest(self, points: np.ndarray, s_range: tuple[float, float] | None = None): ...


@dataclass
class OneCFit:
    """Result of 1-C: configuration (n, 2), node arc lengths s_i, frames T_0..T_n."""

    config: np.ndarray
    node_s: np.ndarray
    frames: np.ndarray
    candidates: list[int] = field(default_factory=list)


def arc_tangent_deviation(
    curve: Any, frame: np.ndarray, theta: float, phi: float, length: float, m: int = 21
) -> np.ndarray:
    """Angle between an arc's tangent and the curve's at the closest point, m samples (SPEC 5.5)."""
    u = np.linspace(0.0, length, m)
    local = kin.arc_transform(theta, phi, length, u)
    pts = local[:, :3, 3] @ frame[:3, :3].T + frame[:3, 3]
    tan = local[:, :3, 2] @ frame[:3, :3].T
    s_star, _ = curve.closest(pts, (0.0, curve.s_max))
    tb = curve.tangent(s_star)
    cross = np.linalg.norm(np.cross(tan, tb), axis=-1)
    return np.arctan2(cross, (tan * tb).sum(-1))


def fit_1c(
    curve: Any,
    lengths: Sequence[float],
    base: np.ndarray | None = None,
    s0: float = 0.0,
    roots: str = "first",
) -> OneCFit:
    """Algorithm 1-C: chain n arcs of fixed lengths so that each ends on the curve (SPEC 5.2).

    Args:
        curve: object with ``position(s)``, ``tangent(s)``, ``s_max`` (and ``closest`` for
            ``roots="tangent"``); a :class:`~softsim.backbone.Backbone` qualifies.
        lengths: arc lengths L_1..L_n (m).
        base: frame T_0 (origin on the curve at s0); identity by default.
        s0: arc length of the base on the curve.
        roots: "first" (bracket from s_a + L/2, Brent) or "tangent" (every sign change of h on 60
            samples of (s_a, s_a + 3 L], keep the root with the smallest tangent deviation J_i).
    Raises:
        _AttemptError: no node on the curve within s_max.
    """
    frame = np.eye(4) if base is None else np.array(base, float)
    s_a = float(s0)
    s_max = float(curve.s_max)
    config = np.zeros((len(lengths), 2))
    nodes = np.zeros(len(lengths))
    frames = [frame]
    counts = []
    for i, seg_len in enumerate(lengths):
        rot_t = frame[:3, :3].T.copy()
        org = frame[:3, 3].copy()

        def h(s: float, rot_t=rot_t, org=org, seg_len=seg_len) -> float:
            b = rot_t @ (curve.position(s) - org)
            return _p1(b[0], b[1], b[2])[2] - seg_len

        found: list[float] = []
        if roots == "tangent":
            grid = np.linspace(s_a, min(s_a + 3.0 * seg_len, s_max), 61)[1:]
            vals = [h(float(s)) for s in grid]
            for k in range(len(grid) - 1):
                if vals[k] <= 0.0 < vals[k + 1] or vals[k] >= 0.0 > vals[k + 1]:
                    found.append(
                        _optimize().brentq(h, float(grid[k]), float(grid[k + 1]), xtol=1e-15)
                    )
        else:
            lo = s_a + 0.5 * seg_len
            for _ in range(60):
                if h(lo) <= 0.0:
                    break
                lo = s_a + 0.5 * (lo - s_a)
            hi = s_a + 1.05 * seg_len
            while h(hi) < 0.0:
                if hi >= s_max:
                    break
                hi = min(hi + 0.25 * seg_len, s_max)
            if h(lo) <= 0.0 <= h(hi):
                found.append(_optimize().brentq(h, lo, hi, xtol=1e-15))
        if not found:
            raise _AttemptError(
                f"1-C: segment {i + 1} finds no node on the backbone before s_max = {s_max:.4f} m",
                "no_backbone",
            )
        counts.append(len(found))
        best = found[0]
        if roots == "tangent" and len(found) > 1:
            costs = []
            for s_i in found:
                b = rot_t @ (curve.position(s_i) - org)
                th, ph, _ = _p1(b[0], b[1], b[2])
                g = arc_tangent_deviation(curve, frame, th, ph, seg_len)
                costs.append(float(np.sqrt(np.mean(g * g))))
            best = found[int(np.argmin(costs))]
        b = rot_t @ (curve.position(best) - org)
        th, ph, _ = _p1(b[0], b[1], b[2])
        config[i] = th, ph
        nodes[i] = best
        frame = frame @ kin.arc_transform(th, ph, seg_len)
        frames.append(frame)
        s_a = best
    return OneCFit(config, nodes, np.array(frames), counts)


# --------------------------------------------------------------------------- fast planar solver

# Initial guesses of the set-P planar solve, as (a1, a2) in units of the target's polar angle
# gamma: 0 = single circle a1 = 2 gamma (SPEC 4.3), 1 and 2 = S-shaped starts that reach targets
# near the axis or behind the base where the circle guess is degenerate.
_BRANCHES = ((2.0, 0.0), (6.0, -6.0), (-2.0, 6.0))


def _branch_guess(branch: int, gamma: float) -> tuple[float, float]:
    k1, k2 = _BRANCHES[branch]
    g = gamma if (branch == 0 and gamma != 0.0) or abs(gamma) > 0.05 else 0.3
    return k1 * g, k2 * g


_ALTERNATION: dict[int, np.ndarray] = {}


def _alternation(n: int) -> np.ndarray:
    """Matrix A with h = A chi: the half-angle of each arc from the world chord angles chi_j.

    In a plane, arc j turns the tangent by theta_j = 2 h_j, with h_j = chi_j - Theta_{j-1} the
    chord's angle in the arc's base frame, and Theta_j = 2 chi_j - Theta_{j-1}.
    """
    if n not in _ALTERNATION:
        m = np.zeros((n, n))
        for j in range(n):
            for k in range(j):
                m[j, k] = 2.0 * (-1.0) ** (j - 1 - k)
        _ALTERNATION[n] = np.eye(n) - m
    return _ALTERNATION[n]


def _alpha_poly(s: np.ndarray, a1: Any, a2: Any, extra: Sequence[Any]):
    """alpha = a1 s + a2 s^2 + a3 s^3 + ... by Horner (coefficients broadcast against s)."""
    p: Any = 0.0
    for c in reversed(extra):
        p = (p + c) * s
    return (a1 + (a2 + p) * s) * s


def _planar_system(
    x: np.ndarray, rho: np.ndarray, z: np.ndarray, lengths: np.ndarray, extra: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Residual F, Jacobian J and arc half-angles h of the fused planar IK, batched over rows.

    Unknowns per row: x = (a1, a2, L_b, sigma_1..sigma_{n-1}); sigma_0 = 0, sigma_n = 1. The chord
    of arc j is L_b (X_j, Z_j), the integral of (sin alpha, cos alpha) over [sigma_{j-1}, sigma_j]
    (Gauss-Legendre, GL_NODES per interval); ``extra`` (rows, K) holds each row's fixed a3...
    Equations: the backbone tip is the target (2) and each
    chord needs exactly the arc length L_j by P1, ell_j = L_b r_j h_j / sin h_j (n). Node j is then
    the backbone point at sigma_j, and the last node is the backbone tip: tip closure included.
    """
    b, nv = x.shape
    n = nv - 2
    xg, wg = gauss_legendre(GL_NODES)
    a1 = x[:, 0]
    a2 = x[:, 1]
    big_l = x[:, 2]
    sig = np.zeros((b, n + 1))
    sig[:, 1:n] = x[:, 3:]
    sig[:, n] = 1.0
    d = sig[:, 1:] - sig[:, :-1]
    s = sig[:, :-1, None] + d[:, :, None] * xg
    w = d[:, :, None] * wg
    al = _alpha_poly(s, a1[:, None, None], a2[:, None, None], list(extra.T[:, :, None, None]))
    ws = w * np.sin(al)
    wc = w * np.cos(al)
    big_x = ws.sum(-1)
    big_z = wc.sum(-1)
    wcs = wc * s
    wss = ws * s
    gx = np.zeros((b, n, nv))
    gz = np.zeros((b, n, nv))
    gx[:, :, 0] = wcs.sum(-1)
    gx[:, :, 1] = (wcs * s).sum(-1)
    gz[:, :, 0] = -wss.sum(-1)
    gz[:, :, 1] = -(wss * s).sum(-1)
    if n > 1:
        se = x[:, 3:]
        ae = _alpha_poly(se, a1[:, None], a2[:, None], list(extra.T[:, :, None]))
        sa, ca = np.sin(ae), np.cos(ae)
        j = np.arange(n - 1)
        gx[:, j, 3 + j] += sa
        gz[:, j, 3 + j] += ca
        gx[:, j + 1, 3 + j] -= sa
        gz[:, j + 1, 3 + j] -= ca
    r2 = big_x * big_x + big_z * big_z
    r = np.sqrt(r2)
    chi = np.arctan2(big_x, big_z)
    amat = _alternation(n)
    h = chi @ amat.T
    h = (h + np.pi) % (2.0 * np.pi) - np.pi
    dchi = (big_z[:, :, None] * gx - big_x[:, :, None] * gz) / r2[:, :, None]
    dh = amat @ dchi
    dr = (big_x[:, :, None] * gx + big_z[:, :, None] * gz) / r[:, :, None]
    small = np.abs(h) < 1e-3
    hs = np.where(small, 1.0, h)
    sh, ch = np.sin(hs), np.cos(hs)
    h2 = h * h
    g = np.where(small, 1.0 + h2 / 6.0 + 7.0 * h2 * h2 / 360.0, hs / sh)
    gp = np.where(small, h / 3.0 + 7.0 * h * h2 / 90.0, (sh - hs * ch) / (sh * sh))
    f = np.empty((b, nv))
    f[:, 0] = big_l * big_x.sum(-1) - rho
    f[:, 1] = big_l * big_z.sum(-1) - z
    f[:, 2:] = big_l[:, None] * r * g - lengths
    jac = np.empty((b, nv, nv))
    jac[:, 0, :] = big_l[:, None] * gx.sum(1)
    jac[:, 1, :] = big_l[:, None] * gz.sum(1)
    jac[:, 0, 2] += big_x.sum(-1)
    jac[:, 1, 2] += big_z.sum(-1)
    jac[:, 2:, :] = big_l[:, None, None] * (g[:, :, None] * dr + (r * gp)[:, :, None] * dh)
    jac[:, 2:, 2] += r * g
    return f, jac, h


def _valid_rows(x: np.ndarray) -> np.ndarray:
    """Rows with L_b > 0 and 0 < sigma_1 < ... < sigma_{n-1} < 1."""
    sig = np.concatenate([np.zeros((len(x), 1)), x[:, 3:], np.ones((len(x), 1))], axis=1)
    return (x[:, 2] > 0.0) & np.all(np.diff(sig, axis=1) > 1e-6, axis=1)


def _planar_newton(
    x0: np.ndarray,
    rho: np.ndarray,
    z: np.ndarray,
    lengths: np.ndarray,
    extra: np.ndarray,
    max_iter: int = 16,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Damped Newton on the fused planar system for every row (``extra``: (rows, K) a3...).

    Returns:
        ``x, h, residual max-norm, iterations`` per row. Rows whose residual stays above
        1e-12 m did not converge (the caller falls back).
    """
    x = np.array(x0, float)
    f, jac, h = _planar_system(x, rho, z, lengths, extra)
    norm = np.max(np.abs(f), axis=1)
    iters = np.zeros(len(x), int)
    running = (norm > NEWTON_TOL) & _valid_rows(x)
    for _ in range(max_iter):
        idx = np.flatnonzero(running)
        if idx.size == 0:
            break
        try:
            step = np.linalg.solve(jac[idx], -f[idx, :, None])[:, :, 0]
        except np.linalg.LinAlgError:
            step = np.stack([_lstsq_step(jac[i], f[i]) for i in idx])
        lam = np.ones(idx.size)
        todo = np.arange(idx.size)
        for _ in range(10):
            rows = idx[todo]
            xt = x[rows] + lam[todo, None] * step[todo]
            ft, jt, ht = _planar_system(xt, rho[rows], z[rows], lengths, extra[rows])
            nt = np.max(np.abs(ft), axis=1)
            ok = _valid_rows(xt) & np.isfinite(nt) & (nt < norm[rows])
            acc = rows[ok]
            x[acc], f[acc], jac[acc], h[acc], norm[acc] = xt[ok], ft[ok], jt[ok], ht[ok], nt[ok]
            iters[acc] += 1
            todo = todo[~ok]
            if todo.size == 0:
                break
            lam[todo] *= 0.5
        running[idx[todo]] = False
        running &= norm > NEWTON_TOL
    return x, h, norm, iters


def _lstsq_step(jac: np.ndarray, f: np.ndarray) -> np.ndarray:
    return np.linalg.lstsq(jac, -f, rcond=None)[0]


def _planar_guess(
    gamma: float, lengths: np.ndarray, extra: tuple[float, ...], branch: int
) -> np.ndarray:
    """Cold start: a branch's (a1, a2), L_b = L_tot, nodes at the segment fractions."""
    a1, a2 = _branch_guess(branch, gamma)
    a1 -= 2.0 * sum(c / (k + 4) for k, c in enumerate(extra))
    total = float(lengths.sum())
    return np.concatenate([[a1, a2, total], np.cumsum(lengths)[:-1] / total])


# --------------------------------------------------------------------------- fits and solutions


@dataclass
class _Fit:
    """Internal result of one solver attempt."""

    backbone: Backbone
    config: np.ndarray
    node_s: np.ndarray
    method: str
    iterations: int
    x: np.ndarray | None = None
    tip: np.ndarray | None = None


def _config_from_planar(h: np.ndarray, b0: float) -> np.ndarray:
    """Canonical (theta, phi) of planar arcs with signed half-angles h in plane b0."""
    theta = 2.0 * np.abs(h)
    phi = np.where(h >= 0.0, b0, b0 + math.pi)
    phi = math.pi - np.mod(math.pi - phi, 2.0 * math.pi)
    phi = np.where(theta > 0.0, phi, 0.0 if h.size == 0 else b0)
    return np.stack([theta, phi], axis=-1)


class _Quad:
    """Cached quadrature matrices of the single-target planar system for n intervals.

    ``sw @ sigma`` gives, in one product, the Gauss-Legendre nodes S and weights W of every
    interval [sigma_{j-1}, sigma_j] from the node vector sigma = (0, sigma_1, ..., 1).
    """

    _cache: ClassVar[dict[int, _Quad]] = {}

    def __init__(self, n: int):
        xg, wg = gauss_legendre(GL_NODES)
        m = len(xg)
        sw = np.zeros((2, n * m, n + 1))
        for j in range(n):
            rows = slice(j * m, (j + 1) * m)
            sw[0, rows, j] = 1.0 - xg
            sw[0, rows, j + 1] = xg
            sw[1, rows, j] = -wg
            sw[1, rows, j + 1] = wg
        self.sw = sw
        self.n = n
        self.m = m
        block = np.zeros((n * m, n))
        for j in range(n):
            block[j * m : (j + 1) * m, j] = 1.0
        self.block = block

    @classmethod
    def get(cls, n: int) -> _Quad:
        if n not in cls._cache:
            cls._cache[n] = cls(n)
        return cls._cache[n]


def _system_single(
    x: list[float],
    rho: float,
    z: float,
    lengths: list[float],
    extra: tuple[float, ...],
    quad: _Quad,
) -> tuple[list[float], list[list[float]], list[float]]:
    """One target's fused planar system (see :func:`_planar_system`), scalar math around one
    vectorised quadrature: about fifteen numpy calls per evaluation instead of sixty."""
    n, m = quad.n, quad.m
    nv = n + 2
    a1, a2, big_l = x[0], x[1], x[2]
    sig = [0.0, *x[3:], 1.0]
    s, w = quad.sw @ sig
    if extra:
        al = _alpha_poly(s, a1, a2, extra)
    else:
        al = (a1 + a2 * s) * s
    e = np.empty((6, n * m))
    np.sin(al, out=e[0])
    np.cos(al, out=e[1])
    np.multiply(e[:2], w, out=e[:2])
    np.multiply(e[:2], s, out=e[2:4])
    np.multiply(e[2:4], s, out=e[4:])
    sx, cz, sxs, czs, sxs2, czs2 = (e @ quad.block).tolist()
    end_sin = []
    end_cos = []
    for k in range(1, n):
        sk = sig[k]
        ak = a1 * sk + a2 * sk * sk
        for q, c in enumerate(extra):
            ak += c * sk ** (q + 3)
        end_sin.append(math.sin(ak))
        end_cos.append(math.cos(ak))
    f = [0.0] * nv
    jac = [[0.0] * nv for _ in range(nv)]
    tip_x = tip_z = 0.0
    theta_prev = 0.0
    dtheta_prev = [0.0] * nv
    hs = []
    row_x = jac[0]
    row_z = jac[1]
    cols = (0, 1, *range(3, nv))
    for j in range(n):
        bx, bz = sx[j], cz[j]
        tip_x += bx
        tip_z += bz
        gx = [czs[j], czs2[j], 0.0] + [0.0] * (n - 1)
        gz = [-sxs[j], -sxs2[j], 0.0] + [0.0] * (n - 1)
        if j < n - 1:
            gx[3 + j] += end_sin[j]
            gz[3 + j] += end_cos[j]
        if j > 0:
            gx[2 + j] -= end_sin[j - 1]
            gz[2 + j] -= end_cos[j - 1]
        r2 = bx * bx + bz * bz
        r = math.sqrt(r2)
        chi = math.atan2(bx, bz)
        h = chi - theta_prev
        if h > math.pi:
            h -= 2.0 * math.pi
        elif h < -math.pi:
            h += 2.0 * math.pi
        if abs(h) < 1e-3:
            h2 = h * h
            g = 1.0 + h2 / 6.0 + 7.0 * h2 * h2 / 360.0
            gp = h / 3.0 + 7.0 * h * h2 / 90.0
        else:
            sh, ch = math.sin(h), math.cos(h)
            g = h / sh
            gp = (sh - h * ch) / (sh * sh)
        hs.append(h)
        row = jac[2 + j]
        lrgp = big_l * r * gp
        kx, kz = bz / r2, bx / r2
        px, pz = big_l * g * bx / r, big_l * g * bz / r
        for v in cols:  # every column but L_b's, where the chord derivatives vanish
            gxv = gx[v]
            gzv = gz[v]
            dchi = kx * gxv - kz * gzv
            dtp = dtheta_prev[v]
            row[v] = px * gxv + pz * gzv + lrgp * (dchi - dtp)
            dtheta_prev[v] = 2.0 * dchi - dtp
            row_x[v] += big_l * gxv
            row_z[v] += big_l * gzv
        row[2] = r * g
        f[2 + j] = big_l * r * g - lengths[j]
        theta_prev += 2.0 * h
    row_x[2] += tip_x
    row_z[2] += tip_z
    f[0] = big_l * tip_x - rho
    f[1] = big_l * tip_z - z
    return f, jac, hs


def _valid_single(x: list[float]) -> bool:
    if not x[2] > 0.0:
        return False
    prev = 0.0
    for v in x[3:]:
        if not v > prev + 1e-6:
            return False
        prev = v
    return prev < 1.0 - 1e-6


def _newton_single(
    x0: list[float],
    rho: float,
    z: float,
    lengths: list[float],
    extra: tuple[float, ...],
    max_iter: int = 40,
) -> tuple[list[float], list[float], float, int]:
    """Damped Newton on one target's fused planar system: (x, half-angles, |F|max, iterations)."""
    quad = _Quad.get(len(lengths))
    x = list(x0)
    if not _valid_single(x):
        return x, [], math.inf, 0
    f, jac, h = _system_single(x, rho, z, lengths, extra, quad)
    norm = max(abs(v) for v in f)
    it = 0
    while norm > NEWTON_TOL and it < max_iter:
        step = _dense_step(jac, f)
        if step is None:
            break
        lam = 1.0
        accepted = False
        for _ in range(10):
            xt = [a - lam * b for a, b in zip(x, step, strict=True)]
            if _valid_single(xt):
                ft, jt, ht = _system_single(xt, rho, z, lengths, extra, quad)
                nt = max(abs(v) for v in ft)
                if nt < norm:
                    accepted = True
                    break
            lam *= 0.5
        if not accepted:
            break
        x, f, jac, h, norm = xt, ft, jt, ht, nt
        it += 1
    return x, h, norm, it


def _fit_planar(p: np.ndarray, design: ArmDesign, post: Posture, warm: _Fit | None) -> _Fit | None:
    """Fast path for planar set-P backbones; None when Newton does not converge."""
    rho = math.hypot(p[0], p[1])
    b0 = math.atan2(p[1], p[0]) if rho > 0.0 else 0.0
    lengths = design.segment_lengths
    n = len(lengths)
    if warm is not None and warm.x is not None and len(warm.x) == n + 2:
        x0 = list(warm.x)
    else:
        x0 = _planar_guess(
            math.atan2(rho, p[2]), np.asarray(lengths), post.extra, post.branch
        ).tolist()
    x, h, norm, iters = _newton_single(x0, rho, float(p[2]), list(lengths), post.extra, 16)
    if not norm <= 1e-12:
        return None
    bb = Backbone("P", (x[0], x[1], *post.extra), b0, 0.0, x[2])
    node_s = np.array([*x[3:], 1.0]) * x[2]
    config = _config_from_planar(np.array(h), b0)
    # FK of the planar chain (each arc spans chord L_j sinc(h_j) at angle Theta_{j-1} + h_j).
    tx = tz = 0.0
    cum = 0.0
    for hj, lj in zip(h, lengths, strict=True):
        chord = lj * (math.sin(hj) / hj if hj else 1.0)
        tx += chord * math.sin(cum + hj)
        tz += chord * math.cos(cum + hj)
        cum += 2.0 * hj
    tip = np.array([tx * math.cos(b0), tx * math.sin(b0), tz])
    return _Fit(bb, config, node_s, "planar_newton", iters, np.array(x), tip)


def _fit_nested(
    p: np.ndarray, design: ArmDesign, post: Posture, warm: _Fit | None, scan: bool = True
) -> _Fit:
    """SPEC 5.3 literally: tip solve -> backbone -> 1-C, secant on G(L_b) = s_n - L_b.

    ``scan=False`` skips the 25-length scan when the secant fails (used for fallback postures).
    """
    lengths = design.segment_lengths
    total = design.total_length
    state: dict[str, Any] = {"guess": None, "evals": 0}
    if warm is not None and warm.backbone.mode_set == post.mode_set:
        state["guess"] = warm.backbone.coefficients

    def evaluate(big_l: float) -> tuple[float, Backbone, OneCFit]:
        state["evals"] += 1
        bb = solve_tip(p, big_l, post.mode_set, post.b1, post.extra, post.sign, state["guess"])
        fit = fit_1c(bb, lengths, roots=post.roots)
        state["guess"] = bb.coefficients
        return float(fit.node_s[-1] - big_l), bb, fit

    def finish(g: float, bb: Backbone, fit: OneCFit, method: str) -> _Fit:
        if abs(g) > 1e-11:
            raise _AttemptError(
                f"tip closure did not converge (|G| = {g:.3g} m)", "no_backbone", {"G_m": g}
            )
        return _Fit(bb, fit.config, fit.node_s, method, state["evals"])

    l0 = warm.backbone.length if warm is not None else total
    try:
        g0, bb, fit = evaluate(l0)
        l1 = l0 + g0
        g1, bb, fit = evaluate(l1)
        for _ in range(40):
            if abs(g1) < 1e-12 or g1 == g0:
                break
            l2 = l1 - g1 * (l1 - l0) / (g1 - g0)
            l0, g0 = l1, g1
            l1 = l2
            g1, bb, fit = evaluate(l1)
        if abs(g1) < 1e-12:
            return finish(g1, bb, fit, "nested")
    except (_AttemptError, BackboneError):
        pass
    if not scan:
        raise _AttemptError(
            "tip closure: the secant iteration on L_b did not converge", "no_backbone"
        )
    return _closure_scan(p, design, evaluate, finish)


def _closure_scan(p: np.ndarray, design: ArmDesign, evaluate: Callable, finish: Callable) -> _Fit:
    """SPEC 5.3 fallback: G on 25 lengths from L_tot outward; Brent on the nearest sign change."""
    total = design.total_length
    grid = np.linspace(max(1.001 * float(np.linalg.norm(p)), 0.8 * total), 1.5 * total, 25)
    values: dict[float, float] = {}
    for big_l in sorted(grid, key=lambda v: abs(v - total)):
        try:
            values[float(big_l)] = evaluate(float(big_l))[0]
        except (_AttemptError, BackboneError):
            continue
    keys = sorted(values)
    brackets = [
        (a, b)
        for a, b in itertools.pairwise(keys)
        if np.searchsorted(grid, b) - np.searchsorted(grid, a) == 1 and values[a] * values[b] <= 0.0
    ]
    if not brackets:
        raise _AttemptError(
            "no backbone length closes the tip: G(L_b) has no sign change on "
            f"[{grid[0]:.4f}, {grid[-1]:.4f}] m",
            "no_backbone",
        )
    a, b = min(brackets, key=lambda ab: abs(0.5 * (ab[0] + ab[1]) - total))

    def g_only(big_l: float) -> float:
        return evaluate(big_l)[0]

    try:
        root = _optimize().brentq(g_only, a, b, xtol=1e-15)
        g, bb, fit = evaluate(root)
    except (_AttemptError, BackboneError) as exc:
        raise _AttemptError(
            f"tip closure failed inside [{a:.4f}, {b:.4f}] m: {exc}", "no_backbone"
        ) from None
    return finish(g, bb, fit, "nested_scan")


def _check_theta(fit: _Fit, design: ArmDesign, label: str) -> None:
    theta = fit.config[:, 0]
    over = theta - design.theta_max
    worst = int(np.argmax(over))
    if over[worst] > THETA_SLACK:
        raise _AttemptError(
            f"segment {worst + 1} would bend to {math.degrees(theta[worst]):.3f} deg, "
            f"{math.degrees(over[worst]):.3f} deg past theta_max "
            f"({math.degrees(design.theta_max):.1f} deg) with posture {label}",
            "theta_max",
            {
                "segment": worst + 1,
                "theta_rad": float(theta[worst]),
                "excess_rad": float(over[worst]),
            },
            fit,
        )


def _attempt(
    p: np.ndarray,
    design: ArmDesign,
    post: Posture,
    warm: _Fit | None = None,
    nested: bool | str = True,
) -> _Fit:
    """One posture: fast planar Newton where it applies, else (or if it fails) the nested path.

    ``nested``: True = nested path with the closure scan, "secant" = without it, False = none.
    """
    fit = None
    if _fast_applies(post):
        fit = _fit_planar(p, design, post, warm)
        if fit is None and not nested:
            raise _AttemptError(
                f"planar Newton found no backbone with posture {post.label()}", "no_backbone"
            )
    if fit is None:
        try:
            fit = _fit_nested(p, design, post, warm, scan=nested != "secant")
        except BackboneError as exc:
            raise _AttemptError(str(exc), "no_backbone") from None
    _check_theta(fit, design, post.label())
    return fit


@dataclass(eq=False)
class IKSolution:
    """An IK solution: configuration, actuation, the backbone it was fitted to, and fit metrics.

    Eager fields are what the solve produced; the shape metrics (body and tangent deviation,
    midpoint and node errors) are computed on first access, since they cost more than the solve.

    Attributes:
        target: the target point (m).
        config: (n, 2) bending angle theta and plane phi per segment (rad), theta >= 0.
        tendon_dl: (n, k) tendon length changes (m), negative = pulled (SPEC 3.2).
        motor_dl: (n, k/2) motor coordinates (m) (SPEC 3.3).
        backbone: the modal backbone; ``coefficients`` = (a1, a2, b0), ``L_b`` its length.
        node_s: (n,) arc lengths of the nodes on the backbone (m); the last equals L_b.
        tip: FK tip of ``config`` (m); ``tip_error`` its distance to the target (m).
        posture: the knobs actually used.
        fallback: "primary" when the requested posture and solver worked; otherwise what worked,
            e.g. "nested", "branch=1", "posture:a3=0.5", "mode_set:CB+".
        method: "planar_newton", "nested" or "nested_scan".
        iterations: Newton iterations (fast path) or closure evaluations (nested).
        solve_time_s: wall time of the solve (s), metrics excluded.
        optimisation: for ``optimise=...``: knob, value, objective before and after, solves.
    """

    target: np.ndarray
    design: ArmDesign
    config: np.ndarray
    tendon_dl: np.ndarray
    motor_dl: np.ndarray
    backbone: Backbone
    node_s: np.ndarray
    tip: np.ndarray
    tip_error: float
    posture: Posture
    fallback: str
    method: str
    iterations: int
    solve_time_s: float = 0.0
    optimisation: dict[str, Any] | None = None

    @property
    def L_b(self) -> float:
        """Backbone length after tip closure (m)."""
        return self.backbone.length

    @property
    def coefficients(self) -> tuple[float, float, float]:
        """Solved backbone unknowns (a1, a2, b0) (rad)."""
        return self.backbone.coefficients

    @cached_property
    def frames(self) -> np.ndarray:
        """Segment end frames T_0..T_n."""
        return kin.chain_frames(self.config, self.design.lengths)

    @cached_property
    def node_error(self) -> np.ndarray:
        """(n,) distance of each FK node to the backbone point at node_s (m), exact quadrature."""
        exact = self.backbone.position_exact(self.node_s)
        return np.linalg.norm(self.frames[1:, :3, 3] - exact, axis=-1)

    @cached_property
    def midpoint_error(self) -> np.ndarray:
        """(n,) distance of each arc's midpoint to the backbone at the mean node s (m)."""
        lengths = self.design.lengths
        half = kin.arc_transform(self.config[:, 0] * 0.5, self.config[:, 1], 0.5 * lengths)
        mids = np.einsum("nij,nj->ni", self.frames[:-1, :3, :3], half[:, :3, 3])
        mids += self.frames[:-1, :3, 3]
        s_prev = np.concatenate([[0.0], self.node_s[:-1]])
        ref = self.backbone.position_exact(0.5 * (s_prev + self.node_s))
        return np.linalg.norm(mids - ref, axis=-1)

    @cached_property
    def _body(self) -> np.ndarray:
        pts, _ = kin.body_samples(self.config, self.design.lengths, 41, frames=self.frames)
        poly = np.concatenate([pts[0], pts[1:, 1:].reshape(-1, 3)])
        return self.backbone.closest(poly)[1]

    @property
    def body_deviation_max(self) -> float:
        """Largest distance of the body polyline to the backbone (m) (SPEC 7.3).

        41 samples per segment including both ends; shared junction points are counted once, so
        the arm is one polyline of n 40 + 1 points (this reproduces SPEC 8.6's RMS figures).
        """
        return float(self._body.max())

    @property
    def body_deviation_rms(self) -> float:
        """RMS distance of the body samples to the backbone (m)."""
        return float(np.sqrt(np.mean(self._body**2)))

    @cached_property
    def tangent_deviation(self) -> np.ndarray:
        """(n, 21) angle between arc and backbone tangents at the closest point (rad) (SPEC 5.5)."""
        pts, tan = kin.body_samples(self.config, self.design.lengths, 21, frames=self.frames)
        s_star, _ = self.backbone.closest(pts.reshape(-1, 3))
        tb = self.backbone.tangent(s_star).reshape(tan.shape)
        cross = np.linalg.norm(np.cross(tan, tb), axis=-1)
        return np.arctan2(cross, (tan * tb).sum(-1))

    @property
    def tangent_deviation_max(self) -> float:
        """Largest tangent deviation over all segments (rad)."""
        return float(self.tangent_deviation.max())

    @property
    def tangent_rms(self) -> np.ndarray:
        """(n,) J_i, RMS tangent deviation of each segment (rad)."""
        return np.sqrt(np.mean(self.tangent_deviation**2, axis=1))

    def objective(self, name: str) -> float:
        """Fit-quality measure for posture optimisation: rms_body, max_body (m), tangent (rad)."""
        if name == "rms_body":
            return self.body_deviation_rms
        if name == "max_body":
            return self.body_deviation_max
        if name == "tangent":
            return float(self.tangent_rms.sum())
        raise InputError(f"objective: expected one of {', '.join(OBJECTIVES)}, got {name!r}")

    def fit_1p(self) -> OnePFit:
        """The literal three-point fit 1-P on this solution's backbone (SPEC 5.4, diagnostic)."""
        return fit_1p(self.backbone, self.design.segment_lengths, self.target)

    def to_dict(self, metrics: bool = True) -> dict[str, Any]:
        """JSON-ready dict, SI units, units in the keys."""
        out: dict[str, Any] = {
            "target_m": self.target.tolist(),
            "theta_rad": self.config[:, 0].tolist(),
            "phi_rad": self.config[:, 1].tolist(),
            "tendon_dl_m": self.tendon_dl.tolist(),
            "motor_dl_m": self.motor_dl.tolist(),
            "backbone": {
                "mode_set": self.backbone.mode_set,
                "a_rad": list(self.backbone.a),
                "b0_rad": self.backbone.b0,
                "b1_rad": self.backbone.b1,
                "L_b_m": self.L_b,
            },
            "node_s_m": self.node_s.tolist(),
            "tip_m": self.tip.tolist(),
            "tip_error_m": self.tip_error,
            "posture": self.posture.as_dict(),
            "fallback": self.fallback,
            "method": self.method,
            "iterations": self.iterations,
            "solve_time_s": self.solve_time_s,
        }
        if metrics:
            out.update(
                node_error_m=self.node_error.tolist(),
                midpoint_error_m=self.midpoint_error.tolist(),
                body_deviation_max_m=self.body_deviation_max,
                body_deviation_rms_m=self.body_deviation_rms,
                tangent_deviation_max_rad=self.tangent_deviation_max,
                tangent_rms_rad=self.tangent_rms.tolist(),
            )
        if self.optimisation is not None:
            out["optimisation"] = self.optimisation
        return out


_DESIGNS: dict[int, tuple[ArmDesign, np.ndarray, np.ndarray, int | None]] = {}


def _tendon_maps(config: np.ndarray, design: ArmDesign) -> tuple[np.ndarray, np.ndarray]:
    """Tendon and motor displacements (SPEC 3.2-3.3) with the design's hole directions cached:
    the same formula as :func:`softsim.kinematics.tendon_dl`, without re-deriving the layout on
    every call (that costs a fifth of a fast IK solve)."""
    entry = _DESIGNS.get(id(design))
    if entry is None or entry[0] is not design:
        a = design.angles
        half = design.tendons_per_segment // 2 if design.antagonistic_pairs else None
        entry = (design, -design.pitch_radius * np.cos(a), -design.pitch_radius * np.sin(a), half)
        _DESIGNS[id(design)] = entry
    _, c, s, half = entry
    th = config[:, 0]
    ph = config[:, 1]
    wx = np.cumsum(th * np.cos(ph))
    wy = np.cumsum(th * np.sin(ph))
    dl = c * wx[:, None] + s * wy[:, None]
    return dl, (dl[:, :half].copy() if half is not None else dl.copy())


def _build(p: np.ndarray, design: ArmDesign, fit: _Fit, post: Posture, label: str) -> IKSolution:
    tip = kin.tip_position(fit.config, design.lengths) if fit.tip is None else fit.tip
    err = float(np.linalg.norm(tip - p))
    if not err <= ACCEPT_TIP:
        raise _AttemptError(f"tip error {err:.3g} m after the fit", "no_backbone")
    dl, motor = _tendon_maps(fit.config, design)
    sol = IKSolution(
        p,
        design,
        fit.config,
        dl,
        motor,
        fit.backbone,
        fit.node_s,
        tip,
        err,
        post,
        label,
        fit.method,
        fit.iterations,
    )
    sol._fit = fit  # type: ignore[attr-defined]  # warm start for the next solve of a path
    return sol


# --------------------------------------------------------------------------- public solve


def _candidates(
    post: Posture, opts: _Options, gamma: float = 1.0
) -> Iterator[tuple[str, Posture, str, bool | str]]:
    """The postures tried in order: (label, posture, continuation group, nested allowed).

    Primary first (fast Newton only, when it applies and fallbacks are on); then, for knobs the
    caller did not set: a widening a3 scan in each direction, in units of the target's polar
    angle gamma, each step warm-started from the previous one's solution (a continuation that
    reaches the base-heavy curvature far sideways targets need); the primary posture by the
    nested SPEC algorithm (with its 25-length scan); the other set-P initial guesses; a4; the
    spatial twist b1; the CB set. Planar set-P alternatives use only the fast Newton (the nested
    path costs fifty times more and, on 1,000 random targets, never rescued a posture the fast
    path had failed).
    """
    fast = _fast_applies(post)
    yield ("primary", post, "primary", not (fast and opts.fallback))
    if not opts.fallback:
        return
    ex = opts.explicit
    rest = post.extra[1:]
    if post.mode_set == "P" and "a3" not in ex:
        scale = max(abs(gamma), 1e-6)
        for sg in (1.0, -1.0):
            for v in (0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0):
                a3 = float(f"{sg * v * scale:.4g}")
                cand = replace_posture(post, extra=(a3, *rest))
                yield ((f"posture:a3={a3:g}", cand, f"a3{sg:+g}", False))
    if fast:
        yield (("nested", post, "primary", True))
    if post.mode_set == "P" and "branch" not in ex:
        for k in (1, 2):
            if k != post.branch:
                yield (f"branch={k}", replace_posture(post, branch=k), f"branch{k}", False)
    if post.mode_set == "P" and "a3" not in ex:
        if "branch" not in ex:
            for a3 in (-3.0, 3.0):
                cand = replace_posture(post, extra=(a3, *rest), branch=2)
                yield ((f"posture:a3={a3:g},branch=2", cand, f"b2a3{a3:g}", False))
    if post.mode_set == "P" and "a4" not in ex and "a3" not in ex:
        for a4 in (-2.0, 2.0):
            cand = replace_posture(post, extra=(post.extra[0] if post.extra else 0.0, a4))
            yield ((f"posture:a4={a4:g}", cand, f"a4{a4:g}", False))
    if "b1" not in ex:
        for v in (0.5, -0.5, 1.0, -1.0):
            yield ((f"posture:b1={v:g}", replace_posture(post, b1=v), f"b1{v:g}", "secant"))
    if "mode_set" not in ex and post.mode_set == "P":
        for sg in (1, -1):
            label = f"mode_set:CB{'+' if sg > 0 else '-'}"
            yield ((label, Posture("CB", post.b1, (), sg, 0, post.roots), label, "secant"))


def replace_posture(post: Posture, **changes: Any) -> Posture:
    """A copy of a posture with some knobs changed."""
    values = {
        "mode_set": post.mode_set,
        "b1": post.b1,
        "extra": post.extra,
        "sign": post.sign,
        "branch": post.branch,
        "roots": post.roots,
    }
    values.update(changes)
    extra = list(values["extra"])
    while extra and extra[-1] == 0.0:
        extra.pop()
    values["extra"] = tuple(extra)
    return Posture(**values)


def _unreachable(p: np.ndarray, failures: list[tuple[str, _AttemptError]]) -> UnreachableError:
    target = f"({', '.join(f'{v:g}' for v in p)}) m"
    tried = ", ".join(label for label, _ in failures)
    theta = [(lab, f) for lab, f in failures if f.reason == "theta_max"]
    if theta:
        f = theta[0][1]
        return UnreachableError(
            f"target {target}: {f}; no posture tried stays within theta_max (tried {tried})",
            "theta_max",
            {**f.details, "tried": [lab for lab, _ in failures]},
        )
    return UnreachableError(
        f"target {target}: no backbone of the family fits ({failures[0][1]}; tried {tried})",
        "no_backbone",
        {"tried": [lab for lab, _ in failures], "first": str(failures[0][1])},
    )


def _solve_core(
    p: np.ndarray,
    design: ArmDesign,
    post: Posture,
    opts: _Options,
    warm: _Fit | None = None,
) -> IKSolution:
    straight = _straight(p, design, post)
    if straight is not None:
        return straight
    failures: list[tuple[str, _AttemptError]] = []
    last: dict[str, _Fit] = {}
    if warm is not None:
        last["primary"] = warm
    gamma = math.atan2(math.hypot(p[0], p[1]), p[2])
    for label, cand, group, nested in _candidates(post, opts, gamma):
        if label == "nested" and failures[0][1].reason == "theta_max":
            continue  # the nested path would find the same over-bent solution
        try:
            fit = _attempt(p, design, cand, last.get(group), nested)
        except _AttemptError as exc:
            failures.append((label, exc))
            if exc.fit is not None:
                last[group] = exc.fit
            continue
        if label == "primary" and fit.method.startswith("nested") and _fast_applies(cand):
            label = "nested"
        try:
            return _build(p, design, fit, cand, label)
        except _AttemptError as exc:
            failures.append((label, exc))
    raise _unreachable(p, failures)


def _fast_applies(post: Posture) -> bool:
    return post.mode_set == "P" and post.b1 == 0.0 and post.roots == "first"


def _straight(p: np.ndarray, design: ArmDesign, post: Posture) -> IKSolution | None:
    """The straight arm for the target (0, 0, L_tot), where every backbone solve is singular."""
    total = design.total_length
    if float(np.linalg.norm(p - np.array([0.0, 0.0, total]))) > STRAIGHT_TOL:
        return None
    n = design.n_segments
    bb = Backbone(post.mode_set, (0.0, 0.0, *post.extra), 0.0, post.b1, total)
    fit = _Fit(bb, np.zeros((n, 2)), np.cumsum(design.lengths), "straight", 0)
    return _build(p, design, fit, post, "primary")


def _optimise(p: np.ndarray, design: ArmDesign, post: Posture, opts: _Options) -> IKSolution:
    """SPEC 5.5b: bounded scalar search of one knob minimising a fit-quality objective."""
    knob = opts.optimise
    count = {"n": 0}

    def posture_at(v: float) -> Posture:
        if knob == "a3":
            return replace_posture(post, extra=(float(v), *post.extra[1:]))
        return replace_posture(post, b1=float(v))

    cache: dict[float, IKSolution | None] = {}

    def solve_at(v: float) -> IKSolution | None:
        if v not in cache:
            count["n"] += 1
            try:
                cand = posture_at(v)
                cache[v] = _build(p, design, _attempt(p, design, cand), cand, "primary")
            except _AttemptError:
                cache[v] = None
        return cache[v]

    def cost(v: float) -> float:
        sol = solve_at(float(v))
        return 1.0 if sol is None else sol.objective(opts.objective)

    start = post.extra[0] if (knob == "a3" and post.extra) else (post.b1 if knob == "b1" else 0.0)
    ref = solve_at(start)
    res = _optimize().minimize_scalar(
        cost, bounds=opts.bounds, method="bounded", options={"xatol": 1e-5}
    )
    best = solve_at(float(res.x))
    if best is None or (
        ref is not None and ref.objective(opts.objective) < best.objective(opts.objective)
    ):
        best = ref
    if best is None:
        return _solve_core(p, design, post, _Options(fallback=True, explicit=opts.explicit))
    best.optimisation = {
        "knob": knob,
        "value": float(
            best.posture.extra[0]
            if knob == "a3" and best.posture.extra
            else best.posture.b1
            if knob == "b1"
            else 0.0
        ),
        "objective": opts.objective,
        "objective_value": best.objective(opts.objective),
        "reference_value": None if ref is None else ref.objective(opts.objective),
        "bounds": list(opts.bounds),
        "solves": count["n"],
    }
    return best


def solve(
    target: Sequence[float] | np.ndarray, design: ArmDesign | None = None, **posture: Any
) -> IKSolution:
    """Inverse kinematics of the arm for a tip target (SPEC 5.3).

    Args:
        target: (x, y, z) in metres, in the arm's base frame (z = insertion axis).
        design: the arm; ``ArmDesign()`` (the paper's arm) by default.
        **posture: backbone knobs: ``mode_set`` ("P" | "CB"), ``b1`` (twist rate, rad),
            ``a3``..``a6`` (extra pitch coefficients, set P), ``sign`` (CB branch +1/-1),
            ``branch`` (set-P initial guess 0..2), ``roots`` ("first" | "tangent"),
            ``optimise`` ("a3" | "b1") with ``objective`` ("rms_body" | "max_body" | "tangent")
            and ``bounds`` (default (-1.5, 1.5)), ``fallback`` (default True: where the requested
            posture fails, knobs the caller did not set are varied before giving up).
    Returns:
        :class:`IKSolution`; ``fallback`` says which path produced it.
    Raises:
        InputError: bad target or posture (unknown keys are named with the valid ones).
        UnreachableError: beyond reach (by how much), theta_max (which segment, by how much) or
            no backbone of the family fits.
    """
    t0 = time.perf_counter()
    p = check_target(target)
    design = DEFAULT_DESIGN if design is None else design
    if not isinstance(design, ArmDesign):
        raise InputError(f"design: expected a softsim.design.ArmDesign, got {design!r}")
    post, opts = parse_posture(posture)
    check_reach(p, design)
    if opts.optimise:
        sol = _optimise(p, design, post, opts)
    else:
        sol = _solve_core(p, design, post, opts)
    sol.solve_time_s = time.perf_counter() - t0
    return sol


# --------------------------------------------------------------------------- 1-P (SPEC 5.4)


def _min_rotation(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Smallest rotation taking unit vector u onto unit vector v (Rodrigues)."""
    axis = np.cross(u, v)
    s = float(np.linalg.norm(axis))
    c = float(np.dot(u, v))
    if s < 1e-15:
        return np.eye(3)
    k = axis / s
    kx = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + s * kx + (1.0 - c) * (kx @ kx)


def _angle(u: np.ndarray, v: np.ndarray) -> float:
    return math.atan2(float(np.linalg.norm(np.cross(u, v))), float(np.dot(u, v)))


def _circle(a: np.ndarray, m: np.ndarray, b: np.ndarray) -> dict[str, Any]:
    """Circle data of the arc A -> M -> B with M its midpoint (SPEC 5.4)."""
    mc = 0.5 * (a + b)
    half = 0.5 * float(np.linalg.norm(b - a))
    sag_v = m - mc
    sag = float(np.linalg.norm(sag_v))
    if sag < 1e-13:
        chord = (b - a) / max(2.0 * half, 1e-300)
        return {"theta": 0.0, "ell": 2.0 * half, "ts": chord, "te": chord, "ds": None, "mc": mc}
    r = (half * half + sag * sag) / (2.0 * sag)
    theta = 2.0 * math.atan2(half, r - sag)
    nh = sag_v / sag
    c = m - r * nh
    k = np.cross(a - c, m - c)
    k /= np.linalg.norm(k)
    return {
        "theta": theta,
        "ell": r * theta,
        "r": r,
        "c": c,
        "ts": np.cross(k, a - c) / r,
        "te": np.cross(k, b - c) / r,
        "ds": (c - a) / r,
        "mc": mc,
        "k": k,
    }


@dataclass
class OnePFit:
    """The literal three-point fit 1-P (SPEC 5.4), a diagnostic, never the IK output.

    Attributes:
        config: (n, 2) circle angle and deflection angle of each arc (rad).
        s_mid, s_end: (n,) backbone arc lengths of each arc's midpoint and end node (m).
        kinks: (n,) angle between the tangent arriving at each arc's start node (the base z axis
            for the first) and the arc's start tangent (rad).
        end_error: distance of the last end node to the target (m).
        chained_tip_error: tip error when ``config`` is chained through FK, kinks ignored (m).
        mirror_config: (n, 2) each arc's mirror across its chord (same theta, opposite bending
            side), the segment's alternative posture (rad).
    """

    config: np.ndarray
    s_mid: np.ndarray
    s_end: np.ndarray
    kinks: np.ndarray
    end_error: float
    chained_tip_error: float
    mirror_config: np.ndarray


def fit_1p(backbone: Any, lengths: Sequence[float], target: np.ndarray | None = None) -> OnePFit:
    """Algorithm 1-P: each arc is the circle through its start node, midpoint and end node on the
    curve, with equal chords to the midpoint and exactly the segment's length (SPEC 5.4)."""
    n = len(lengths)
    config = np.zeros((n, 2))
    mirror = np.zeros((n, 2))
    s_mid = np.zeros(n)
    s_end = np.zeros(n)
    kinks = np.zeros(n)
    frame = np.eye(3)
    s_prev = 0.0
    for i, seg_len in enumerate(lengths):
        a = backbone.position(s_prev)

        def res(v: np.ndarray, a=a, seg_len=seg_len) -> np.ndarray:
            m_pt = backbone.position(v[0])
            b_pt = backbone.position(v[1])
            cir = _circle(a, m_pt, b_pt)
            return np.array(
                [
                    (np.linalg.norm(m_pt - a) - np.linalg.norm(b_pt - m_pt)) / seg_len,
                    (cir["ell"] - seg_len) / seg_len,
                ]
            )

        ls = _optimize().least_squares(
            res, [s_prev + 0.5 * seg_len, s_prev + seg_len], method="lm", xtol=1e-15, ftol=1e-15
        )
        sm, se = (float(v) for v in ls.x)
        m_pt, b_pt = backbone.position(sm), backbone.position(se)
        cir = _circle(a, m_pt, b_pt)
        kinks[i] = _angle(frame[:, 2], cir["ts"])
        for out, data in ((config, cir), (mirror, _mirror(a, m_pt, b_pt, cir))):
            start = _min_rotation(frame[:, 2], data["ts"]) @ frame
            if data["ds"] is None:
                out[i] = 0.0, 0.0
            else:
                out[i] = (
                    data["theta"],
                    math.atan2(float(data["ds"] @ start[:, 1]), float(data["ds"] @ start[:, 0])),
                )
        start = _min_rotation(frame[:, 2], cir["ts"]) @ frame
        if cir["ds"] is not None:
            frame = _min_rotation(cir["ts"], cir["te"]) @ start
        else:
            frame = start
        s_mid[i], s_end[i] = sm, se
        s_prev = se
    end = backbone.position(s_end[-1])
    goal = backbone.position(backbone.length) if target is None else np.asarray(target, float)
    tip = kin.tip_position(config, np.asarray(lengths, float))
    return OnePFit(
        config,
        s_mid,
        s_end,
        kinks,
        float(np.linalg.norm(end - goal)),
        float(np.linalg.norm(tip - goal)),
        mirror,
    )


def _mirror(a: np.ndarray, m: np.ndarray, b: np.ndarray, cir: dict[str, Any]) -> dict[str, Any]:
    """The mirror arc: midpoint and centre reflected through the chord midpoint."""
    if cir["ds"] is None:
        return cir
    return _circle(a, 2.0 * cir["mc"] - m, b)


# --------------------------------------------------------------------------- trajectories


def quintic(tau: np.ndarray | float) -> np.ndarray:
    """Quintic time scaling 10 tau^3 - 15 tau^4 + 6 tau^5: zero speed and acceleration at both
    ends (SPEC 6.9)."""
    t = np.asarray(tau, float)
    if np.any(~np.isfinite(t)) or np.any(t < 0.0) or np.any(t > 1.0):
        raise InputError(f"tau: expected values in [0, 1], got {t.tolist()}")
    return t * t * t * (10.0 + t * (-15.0 + 6.0 * t))


def _check_samples(n: Any) -> int:
    if isinstance(n, bool) or not isinstance(n, int | np.integer) or n < 2:
        raise InputError(f"n: expected an integer >= 2 (number of samples), got {n!r}")
    return int(n)


def line_targets(p0: Sequence[float], p1: Sequence[float], n: int = 51) -> np.ndarray:
    """n tip targets on the segment p0 -> p1 with quintic timing, shape (n, 3) (m)."""
    a, b = check_target(p0), check_target(p1)
    lam = quintic(np.linspace(0.0, 1.0, _check_samples(n)))
    return a + lam[:, None] * (b - a)


def arc_targets(
    radius: float,
    height: float,
    azimuth0: float,
    azimuth1: float,
    n: int = 51,
    center: Sequence[float] = (0.0, 0.0),
) -> np.ndarray:
    """n tip targets on a horizontal circular arc with quintic timing, shape (n, 3) (m).

    Args:
        radius: circle radius (m).
        height: z of the arc (m).
        azimuth0, azimuth1: start and end azimuth about the z axis through ``center`` (rad).
        center: (x, y) of the circle centre (m).
    """
    r = _finite("radius", radius)
    if r <= 0.0:
        raise InputError(f"radius: expected a value > 0 m, got {radius!r}")
    hz = _finite("height", height)
    az0, az1 = _finite("azimuth0", azimuth0), _finite("azimuth1", azimuth1)
    try:
        cx, cy = (_finite("center", v) for v in center)
    except (TypeError, ValueError):
        raise InputError(f"center: expected (x, y) in m, got {center!r}") from None
    lam = quintic(np.linspace(0.0, 1.0, _check_samples(n)))
    az = az0 + lam * (az1 - az0)
    return np.stack([cx + r * np.cos(az), cy + r * np.sin(az), np.full_like(az, hz)], axis=-1)


@dataclass
class IKTrajectory:
    """IK along a sequence of targets (SPEC 6.9).

    Attributes:
        targets: (N, 3) (m). config: (N, n, 2) (rad). tendon_dl: (N, n, k) (m).
        motor_dl: (N, n, k/2) (m). tip: (N, 3) FK tips (m). tip_error: (N,) (m).
        solve_time_s: (N,) per-sample solve time (s).
        w_jump: (N-1,) largest change of any component of any segment's bending vector w between
            neighbouring samples (rad).
        max_w_jump: max of w_jump (rad), the continuity check.
        fallback: per-sample path taken (see IKSolution.fallback).
        solutions: the per-sample IKSolution objects.
    """

    targets: np.ndarray
    config: np.ndarray
    tendon_dl: np.ndarray
    motor_dl: np.ndarray
    tip: np.ndarray
    tip_error: np.ndarray
    solve_time_s: np.ndarray
    w_jump: np.ndarray
    max_w_jump: float
    fallback: list[str]
    solutions: list[IKSolution]


def solve_path(
    targets: np.ndarray | Sequence[Sequence[float]],
    design: ArmDesign | None = None,
    **posture: Any,
) -> IKTrajectory:
    """Solve the IK at every target in order, each warm-started from the previous solution.

    Raises:
        UnreachableError: naming the first sample that cannot be reached.
    """
    try:
        pts = np.asarray(targets, float)
    except (TypeError, ValueError):
        raise InputError("targets: expected an (N, 3) array of points in m") from None
    if pts.ndim != 2 or pts.shape[1] != 3 or len(pts) < 1:
        raise InputError(f"targets: expected shape (N, 3), got {pts.shape}")
    if not np.all(np.isfinite(pts)):
        raise InputError("targets: expected finite numbers, got a NaN or infinity")
    design = DEFAULT_DESIGN if design is None else design
    post, opts = parse_posture(posture)
    if opts.optimise:
        raise InputError("optimise: not supported along a path (the posture would jump)")
    sols: list[IKSolution] = []
    warm: _Fit | None = None
    for k, p in enumerate(pts):
        t0 = time.perf_counter()
        try:
            check_reach(p, design)
            sol = _solve_core(p, design, post, opts, warm)
        except UnreachableError as exc:
            raise UnreachableError(
                f"sample {k} of {len(pts)}: {exc}", exc.reason, exc.details
            ) from None
        sol.solve_time_s = time.perf_counter() - t0
        warm = sol._fit  # type: ignore[attr-defined]
        sols.append(sol)
    config = np.stack([s.config for s in sols])
    w = kin.bending_vectors(config)
    # Max-norm over the components of every w_i: SPEC 8.7's 0.013 / 0.031 rad are this measure.
    jumps = np.abs(np.diff(w, axis=0)).max(axis=(1, 2)) if len(sols) > 1 else np.zeros(0)
    return IKTrajectory(
        pts,
        config,
        np.stack([s.tendon_dl for s in sols]),
        np.stack([s.motor_dl for s in sols]),
        np.stack([s.tip for s in sols]),
        np.array([s.tip_error for s in sols]),
        np.array([s.solve_time_s for s in sols]),
        jumps,
        float(jumps.max()) if jumps.size else 0.0,
        [s.fallback for s in sols],
        sols,
    )


# --------------------------------------------------------------------------- batch


@dataclass
class IKBatch:
    """IK of many independent targets (:func:`solve_batch`); rows that failed hold NaN.

    Attributes:
        targets: (N, 3) (m). config: (N, n, 2) (rad). tendon_dl: (N, n, k) (m).
        motor_dl: (N, n, k/2) (m). L_b: (N,) (m). coefficients: (N, 3) (a1, a2, b0) (rad).
        node_s: (N, n) (m). tip: (N, 3) FK tips (m). tip_error: (N,) (m).
        ok: (N,) solved rows. fallback: per row the path taken (None where it failed).
        errors: per row the UnreachableError/InputError message (None where solved).
        solve_time_s: wall time of the whole call (s).
    """

    targets: np.ndarray
    config: np.ndarray
    tendon_dl: np.ndarray
    motor_dl: np.ndarray
    L_b: np.ndarray
    coefficients: np.ndarray
    node_s: np.ndarray
    tip: np.ndarray
    tip_error: np.ndarray
    ok: np.ndarray
    fallback: list[str | None]
    errors: list[str | None]
    solve_time_s: float


def solve_batch(
    targets: np.ndarray | Sequence[Sequence[float]],
    design: ArmDesign | None = None,
    **posture: Any,
) -> IKBatch:
    """Solve many independent targets at once (same posture for all).

    For planar set-P postures every target's fused Newton system is solved in one vectorised
    loop (a batched 5x5 solve per iteration); targets that do not converge or break theta_max
    go through :func:`solve`'s fallbacks one by one. An unreachable target does not stop the
    batch: its row is NaN and ``errors`` says why.
    """
    t0 = time.perf_counter()
    try:
        pts = np.asarray(targets, float)
    except (TypeError, ValueError):
        raise InputError("targets: expected an (N, 3) array of points in m") from None
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise InputError(f"targets: expected shape (N, 3), got {pts.shape}")
    design = DEFAULT_DESIGN if design is None else design
    post, opts = parse_posture(posture)
    if opts.optimise:
        raise InputError("optimise: not supported by solve_batch; use solve per target")
    n_pts, n = len(pts), design.n_segments
    k, km = design.tendons_per_segment, design.n_motors // n
    config = np.full((n_pts, n, 2), np.nan)
    lb = np.full(n_pts, np.nan)
    coef = np.full((n_pts, 3), np.nan)
    node_s = np.full((n_pts, n), np.nan)
    fallback: list[str | None] = [None] * n_pts
    errors: list[str | None] = [None] * n_pts
    lengths = design.lengths
    finite = np.all(np.isfinite(pts), axis=1)
    rho = np.hypot(pts[:, 0], pts[:, 1])
    dist = np.linalg.norm(pts, axis=1)
    near_straight = np.linalg.norm(pts - [0.0, 0.0, design.total_length], axis=1) <= STRAIGHT_TOL
    fast_rows = np.flatnonzero(
        finite & (dist < design.total_length) & ~near_straight
        if _fast_applies(post)
        else np.zeros(n_pts, bool)
    )

    def accept(rows: np.ndarray, x: np.ndarray, h: np.ndarray, label: Callable[[int], str]):
        b0 = np.where(rho[rows] > 0.0, np.arctan2(pts[rows, 1], pts[rows, 0]), 0.0)
        theta = 2.0 * np.abs(h)
        phi = np.where(h >= 0.0, b0[:, None], b0[:, None] + np.pi)
        phi = np.where(theta > 0.0, np.pi - np.mod(np.pi - phi, 2.0 * np.pi), 0.0)
        config[rows] = np.stack([theta, phi], axis=-1)
        lb[rows] = x[:, 2]
        coef[rows] = np.column_stack([x[:, 0], x[:, 1], b0])
        node_s[rows] = np.column_stack([x[:, 3:], np.ones(len(rows))]) * x[:, 2:3]
        for r in rows:
            fallback[r] = label(int(r))

    def newton(rows: np.ndarray, x0: np.ndarray, extra: np.ndarray):
        x, h, norm, _ = _planar_newton(x0, rho[rows], pts[rows, 2], lengths, extra)
        conv = norm <= 1e-12
        good = conv & np.all(2.0 * np.abs(h) <= design.theta_max + THETA_SLACK, axis=1)
        return x, h, conv, good

    if fast_rows.size:
        gamma = np.arctan2(rho, pts[:, 2])
        base = np.tile(np.asarray(post.extra, float), (fast_rows.size, 1))
        x0 = np.stack(
            [_planar_guess(gamma[r], lengths, post.extra, post.branch) for r in fast_rows]
        )
        x, h, _, good = newton(fast_rows, x0, base)
        accept(fast_rows[good], x[good], h[good], lambda r: "primary")
        rest = fast_rows[~good]
        if rest.size and opts.fallback and post.mode_set == "P" and "a3" not in opts.explicit:
            # The a3 continuation of _candidates, vectorised over the remaining rows.
            tail = post.extra[1:]
            scale = np.maximum(np.abs(gamma[rest]), 1e-6)
            for sg in (1.0, -1.0):
                warm: dict[int, np.ndarray] = {}
                for v in (0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0):
                    todo = np.array([r for r in rest if fallback[r] is None], dtype=int)
                    if todo.size == 0:
                        break
                    a3 = {
                        int(r): float(f"{sg * v * sc:.4g}")
                        for r, sc in zip(rest, scale, strict=True)
                    }
                    extra = np.array([(a3[r], *tail) for r in todo], float)
                    x0 = np.stack(
                        [
                            warm[r]
                            if r in warm
                            else _planar_guess(gamma[r], lengths, (a3[r], *tail), post.branch)
                            for r in todo
                        ]
                    )
                    x, h, conv, good = newton(todo, x0, extra)
                    for i, r in enumerate(todo):
                        if conv[i]:
                            warm[int(r)] = x[i]
                    accept(todo[good], x[good], h[good], lambda r, a3=a3: f"posture:a3={a3[r]:g}")
    for r in np.flatnonzero(np.array([f is None for f in fallback])):
        try:
            p = check_target(pts[r])
            check_reach(p, design)
            sol = _solve_core(p, design, post, opts)
        except (UnreachableError, InputError) as exc:
            errors[r] = str(exc)
            continue
        config[r], lb[r], coef[r], node_s[r] = sol.config, sol.L_b, sol.coefficients, sol.node_s
        fallback[r] = sol.fallback
    tip = kin.tip_position(config, lengths)
    err = np.linalg.norm(tip - pts, axis=1)
    ok = np.isfinite(err) & (err <= ACCEPT_TIP)
    for r in np.flatnonzero(~ok & np.array([e is None for e in errors])):
        errors[r] = f"tip error {err[r]:.3g} m after the fit"
        fallback[r] = None
    dl = kin.tendon_dl(config, design)
    return IKBatch(
        pts,
        config,
        dl,
        kin.motor_dl(dl, design).reshape(n_pts, n, km if design.antagonistic_pairs else k),
        lb,
        coef,
        node_s,
        tip,
        err,
        ok,
        fallback,
        errors,
        time.perf_counter() - t0,
    )
