"""The fast path: the fused planar Newton system of set-P backbones (SPEC 5.3).

For a planar backbone the node chords alone fix every arc, so the tip closure, the tip equations
and the n node equations form one square system in (a1, a2, L_b, sigma_1..sigma_{n-1}) with an
analytic Jacobian over a Gauss-Legendre rule: an IK is a handful of 5x5 Newton steps. Two forms:
:func:`planar_system` / :func:`planar_newton` batched over many targets (numpy), and
:func:`system_single` / :func:`newton_single` for one target (scalar math around one vectorised
quadrature), which :func:`fit_planar` uses.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Sequence
from typing import ClassVar

import numpy as np

from softsim.backbone import BackboneCurve, gauss_legendre
from softsim.design import ArmDesign
from softsim.ik.fit import Fit
from softsim.ik.posture import BRANCHES, Posture

#: Gauss-Legendre nodes per node interval
GL_NODES = 16
#: residual max-norm (m) at which Newton stops
NEWTON_TOL = 1e-14


def dense_step(jac: list[list[float]], f: list[float]) -> list[float] | None:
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


def branch_guess(branch: int, gamma: float) -> tuple[float, float]:
    """(a1, a2) of an initial-guess branch for a target at polar angle gamma."""
    k1, k2 = BRANCHES[branch]
    g = gamma if (branch == 0 and gamma != 0.0) or abs(gamma) > 0.05 else 0.3
    return k1 * g, k2 * g


_ALTERNATION: dict[int, np.ndarray] = {}


def alternation(n: int) -> np.ndarray:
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


def alpha_poly(
    s: np.ndarray,
    a1: float | np.ndarray,
    a2: float | np.ndarray,
    extra: Sequence[float | np.ndarray] | np.ndarray,
) -> np.ndarray:
    """alpha = a1 s + a2 s^2 + a3 s^3 + ... by Horner (coefficients broadcast against s)."""
    p: float | np.ndarray = 0.0
    for c in reversed(extra):
        p = (p + c) * s
    return (a1 + (a2 + p) * s) * s


def planar_system(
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
    al = alpha_poly(s, a1[:, None, None], a2[:, None, None], list(extra.T[:, :, None, None]))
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
        ae = alpha_poly(se, a1[:, None], a2[:, None], list(extra.T[:, :, None]))
        sa, ca = np.sin(ae), np.cos(ae)
        j = np.arange(n - 1)
        gx[:, j, 3 + j] += sa
        gz[:, j, 3 + j] += ca
        gx[:, j + 1, 3 + j] -= sa
        gz[:, j + 1, 3 + j] -= ca
    r2 = big_x * big_x + big_z * big_z
    r = np.sqrt(r2)
    chi = np.arctan2(big_x, big_z)
    amat = alternation(n)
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


def valid_rows(x: np.ndarray) -> np.ndarray:
    """Rows with L_b > 0 and 0 < sigma_1 < ... < sigma_{n-1} < 1."""
    sig = np.concatenate([np.zeros((len(x), 1)), x[:, 3:], np.ones((len(x), 1))], axis=1)
    return (x[:, 2] > 0.0) & np.all(np.diff(sig, axis=1) > 1e-6, axis=1)


def planar_newton(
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
    f, jac, h = planar_system(x, rho, z, lengths, extra)
    norm = np.max(np.abs(f), axis=1)
    iters = np.zeros(len(x), int)
    running = (norm > NEWTON_TOL) & valid_rows(x)
    for _ in range(max_iter):
        idx = np.flatnonzero(running)
        if idx.size == 0:
            break
        try:
            step = np.linalg.solve(jac[idx], -f[idx, :, None])[:, :, 0]
        except np.linalg.LinAlgError:
            step = np.stack([lstsq_step(jac[i], f[i]) for i in idx])
        lam = np.ones(idx.size)
        todo = np.arange(idx.size)
        for _ in range(10):
            rows = idx[todo]
            xt = x[rows] + lam[todo, None] * step[todo]
            ft, jt, ht = planar_system(xt, rho[rows], z[rows], lengths, extra[rows])
            nt = np.max(np.abs(ft), axis=1)
            ok = valid_rows(xt) & np.isfinite(nt) & (nt < norm[rows])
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


def lstsq_step(jac: np.ndarray, f: np.ndarray) -> np.ndarray:
    """Least-squares Newton step where the Jacobian is singular."""
    return np.linalg.lstsq(jac, -f, rcond=None)[0]


def planar_guess(
    gamma: float, lengths: np.ndarray, extra: tuple[float, ...], branch: int
) -> np.ndarray:
    """Cold start: a branch's (a1, a2), L_b = L_tot, nodes at the segment fractions."""
    a1, a2 = branch_guess(branch, gamma)
    a1 -= 2.0 * sum(c / (k + 4) for k, c in enumerate(extra))
    total = float(lengths.sum())
    return np.concatenate([[a1, a2, total], np.cumsum(lengths)[:-1] / total])


def config_from_planar(h: np.ndarray, b0: float) -> np.ndarray:
    """Canonical (theta, phi) of planar arcs with signed half-angles h in plane b0."""
    theta = 2.0 * np.abs(h)
    phi = np.where(h >= 0.0, b0, b0 + math.pi)
    phi = math.pi - np.mod(math.pi - phi, 2.0 * math.pi)
    phi = np.where(theta > 0.0, phi, 0.0 if h.size == 0 else b0)
    return np.stack([theta, phi], axis=-1)


class Quad:
    """Cached quadrature matrices of the single-target planar system for n intervals.

    ``sw @ sigma`` gives, in one product, the Gauss-Legendre nodes S and weights W of every
    interval [sigma_{j-1}, sigma_j] from the node vector sigma = (0, sigma_1, ..., 1).
    """

    _cache: ClassVar[dict[int, Quad]] = {}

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
    def get(cls, n: int) -> Quad:
        """The cached quadrature of n intervals."""
        if n not in cls._cache:
            cls._cache[n] = cls(n)
        return cls._cache[n]


def system_single(
    x: list[float],
    rho: float,
    z: float,
    lengths: list[float],
    extra: tuple[float, ...],
    quad: Quad,
) -> tuple[list[float], list[list[float]], list[float]]:
    """One target's fused planar system (see :func:`planar_system`), scalar math around one
    vectorised quadrature: about fifteen numpy calls per evaluation instead of sixty."""
    n, m = quad.n, quad.m
    nv = n + 2
    a1, a2, big_l = x[0], x[1], x[2]
    sig = [0.0, *x[3:], 1.0]
    s, w = quad.sw @ sig
    if extra:
        al = alpha_poly(s, a1, a2, extra)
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


def valid_single(x: list[float]) -> bool:
    """Whether x has L_b > 0 and strictly increasing interior nodes in (0, 1)."""
    if not x[2] > 0.0:
        return False
    prev = 0.0
    for v in x[3:]:
        if not v > prev + 1e-6:
            return False
        prev = v
    return prev < 1.0 - 1e-6


def newton_single(
    x0: list[float],
    rho: float,
    z: float,
    lengths: list[float],
    extra: tuple[float, ...],
    max_iter: int = 40,
) -> tuple[list[float], list[float], float, int]:
    """Damped Newton on one target's fused planar system: (x, half-angles, |F|max, iterations)."""
    quad = Quad.get(len(lengths))
    x = list(x0)
    if not valid_single(x):
        return x, [], math.inf, 0
    f, jac, h = system_single(x, rho, z, lengths, extra, quad)
    norm = max(abs(v) for v in f)
    it = 0
    while norm > NEWTON_TOL and it < max_iter:
        step = dense_step(jac, f)
        if step is None:
            break
        lam = 1.0
        accepted = False
        for _ in range(10):
            xt = [a - lam * b for a, b in zip(x, step, strict=True)]
            if valid_single(xt):
                ft, jt, ht = system_single(xt, rho, z, lengths, extra, quad)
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


def fit_planar(p: np.ndarray, design: ArmDesign, post: Posture, warm: Fit | None) -> Fit | None:
    """Fast path for planar set-P backbones; None when Newton does not converge."""
    rho = math.hypot(p[0], p[1])
    b0 = math.atan2(p[1], p[0]) if rho > 0.0 else 0.0
    lengths = design.segment_lengths
    n = len(lengths)
    if warm is not None and warm.x is not None and len(warm.x) == n + 2:
        x0 = list(warm.x)
    else:
        x0 = planar_guess(
            math.atan2(rho, p[2]), np.asarray(lengths), post.extra, post.branch
        ).tolist()
    x, h, norm, iters = newton_single(x0, rho, float(p[2]), list(lengths), post.extra, 16)
    if not norm <= 1e-12:
        return None
    bb = BackboneCurve("P", (x[0], x[1], *post.extra), b0, 0.0, x[2])
    node_s = np.array([*x[3:], 1.0]) * x[2]
    config = config_from_planar(np.array(h), b0)
    # FK of the planar chain (each arc spans chord L_j sinc(h_j) at angle Theta_{j-1} + h_j).
    tx = tz = 0.0
    cum = 0.0
    for hj, lj in zip(h, lengths, strict=True):
        chord = lj * (math.sin(hj) / hj if hj else 1.0)
        tx += chord * math.sin(cum + hj)
        tz += chord * math.cos(cum + hj)
        cum += 2.0 * hj
    tip = np.array([tx * math.cos(b0), tx * math.sin(b0), tz])
    return Fit(bb, config, node_s, "planar_newton", iters, np.array(x), tip)
