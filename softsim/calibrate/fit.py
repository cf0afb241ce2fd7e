"""Fit a robot's physical parameters to a training recording, check them on a held-out one.

The parameters (:class:`Parameter`, by name from :data:`PARAMETERS`) are plain data with bounds:
per-segment servo stiffness and pretension, a scale on the rod's bending stiffness, the capstan
friction in the holes, the servos' dead band, gravity along the straight arm and a turn of each
segment's tendon set. The objective is the quasi-static replay of the training recording
(:func:`softsim.sim.replay.replay_quasi_static`): the residuals are the marker's coordinates after
removing the mean offset (the metric the peer reports), minimised by
``scipy.optimize.least_squares`` (trust-region reflective, within the bounds) from several starts.
The Jacobian comes from the implicit function theorem at each sample's equilibrium (f(q, p) = 0
gives dq/dp = -(df/dq)^-1 df/dp, df/dq in closed form, df/dp by one residual per parameter at the
fixed q), so it costs a pass over the samples rather than one replay per parameter, split over
parallel processes. Every objective evaluation replays the whole recording from its start, each
sample from the one before: the equilibrium a sample reaches can depend on the path to it (slack
and saturated tendons, friction), so it is never warm-started from another evaluation's. The
held-out recording never enters the fit.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import multiprocessing
import os
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.optimize import least_squares

from softsim import recording as rec
from softsim.design import ArmDesign
from softsim.errors import InputError
from softsim.servos import Servos
from softsim.sim.replay import (
    QuasiStatic,
    ReplayResult,
    commands_for,
    replay_quasi_static,
    report,
)


@dataclass(frozen=True)
class Parameter:
    """One fitted number: its name (:data:`PARAMETERS`), bounds, start and unit."""

    name: str
    lower: float
    upper: float
    start: float
    unit: str = ""

    def __post_init__(self) -> None:
        base = _base(self.name)
        if base not in PARAMETERS:
            raise InputError(
                f"parameter {self.name!r}: expected one of {', '.join(sorted(PARAMETERS))} "
                "(per-segment ones end in _s1, _s2, ...)"
            )
        if not (math.isfinite(self.lower) and math.isfinite(self.upper)):
            raise InputError(f"parameter {self.name}: bounds must be finite")
        if not self.lower <= self.start <= self.upper or self.lower >= self.upper:
            raise InputError(
                f"parameter {self.name}: expected lower < upper and the start within, got "
                f"[{self.lower:g}, {self.upper:g}] and {self.start:g}"
            )


def _segment(name: str) -> int:
    return int(name.rsplit("_s", 1)[1]) - 1


def _tendon(name: str) -> tuple[int, int]:
    """``tendon_gain_s2_1``: segment 2 (1-based), tendon 1 (0-based, as in the column map)."""
    seg, j = name.removeprefix("tendon_gain_s").split("_")
    return int(seg) - 1, int(j)


def _per_segment(design: ArmDesign, field: str, name: str, value: float) -> ArmDesign:
    """The design with segment ``name``'s servo ``field`` (stiffness, pretension) = ``value``."""
    if field == "stiffness" and design.servos.tendon_ea is not None:
        raise InputError("parameter stiffness_s*: give tendon_ea = None to fit the servo stiffness")
    values = [float(v) for v in design.servo_arrays[field][:, 0]]
    values[_segment(name)] = value
    servos = dataclasses.replace(design.servos, **{field: tuple(values)})
    return dataclasses.replace(design, servos=servos)


def _marker_z(design: ArmDesign, value: float) -> ArmDesign:
    x, y, _ = design.marker
    return dataclasses.replace(design, marker=(x, y, value))


def _turn(design: ArmDesign, name: str, value: float) -> ArmDesign:
    rows = [list(r) for r in design.angles]
    i = _segment(name)
    rows[i] = [a + value for a in rows[i]]
    return dataclasses.replace(design, tendon_angles=tuple(tuple(r) for r in rows))


PARAMETERS: dict[str, tuple[str, Callable[[ArmDesign, str, float], ArmDesign]]] = {
    "stiffness": ("N/m", lambda d, n, v: _per_segment(d, "stiffness", n, v)),
    "pretension": ("N", lambda d, n, v: _per_segment(d, "pretension", n, v)),
    "bending_scale": (
        "",
        lambda d, n, v: dataclasses.replace(
            d,
            backbone=dataclasses.replace(d.backbone, youngs_modulus=d.backbone.youngs_modulus * v),
        ),
    ),
    "friction": ("", lambda d, n, v: dataclasses.replace(d, servos=_servos(d, friction=v))),
    "dead_band": ("m", lambda d, n, v: dataclasses.replace(d, servos=_servos(d, dead_band=v))),
    "turn": ("rad", _turn),
    "marker_z": ("m", lambda d, n, v: _marker_z(d, v)),
    "pitch_scale": (
        "",
        lambda d, n, v: dataclasses.replace(d, pitch_radius=d.pitch_radius * v),
    ),
    "gravity_z": ("m/s^2", lambda d, n, v: d),
    "gravity_tilt_x": ("rad", lambda d, n, v: d),
    "gravity_tilt_y": ("rad", lambda d, n, v: d),
    "command_gain": ("", lambda d, n, v: d),
    "tendon_gain": ("", lambda d, n, v: d),
}
"""What each parameter changes: its unit and how it changes a design (``gravity_z`` changes the
gravity and ``command_gain`` the column map, not the design: :func:`apply`)."""


def _servos(design: ArmDesign, **changes: float) -> Servos:
    return dataclasses.replace(design.servos, **changes)


def default_parameters(
    design: ArmDesign, gravity: tuple[float, float, float] = (0.0, 0.0, 0.0)
) -> list[Parameter]:
    """The parameters ``softsim calibrate`` fits by default, bounds from what the robot can be:
    servo stiffness from a tenth to ten times the start, pretension up to a fifth of the tension
    limit, the rod's modulus from 0.3 to 2 times (superelastic NiTi bends at 15-100 GPa),
    friction up to mu = 0.4, a dead band up to 1 mm, the marker's height over the tip up to
    30 mm, the pitch radius within 20% (and inside the discs), each segment's command gain
    (servo displacement per unit of command) within 20% and a turn of each segment's tendon set
    within +-15 deg (a correction of the identified angles)."""
    out: list[Parameter] = []
    stiff = design.servo_arrays["stiffness"][:, 0]
    for i in range(design.n_segments):
        k = float(stiff[i])
        out.append(Parameter(f"stiffness_s{i + 1}", 0.1 * k, 10.0 * k, k, "N/m"))
    for i in range(design.n_segments):
        t = float(design.servo_arrays["pretension"][i, 0])
        out.append(Parameter(f"pretension_s{i + 1}", 0.0, 0.2 * design.max_tension, t, "N"))
    out.append(Parameter("bending_scale", 0.3, 2.0, 1.0))
    out.append(Parameter("friction", 0.0, 0.4, float(design.servos.friction)))
    out.append(Parameter("dead_band", 0.0, 0.001, float(design.servos.dead_band), "m"))
    z = float(design.marker[2])
    out.append(Parameter("marker_z", 0.0, max(0.03, 2.0 * z), z, "m"))
    most = min(1.2, 0.98 * design.outer_radius / design.pitch_radius)
    out.append(Parameter("pitch_scale", 0.8, most, 1.0))
    for i in range(design.n_segments):
        out.append(Parameter(f"command_gain_s{i + 1}", 0.8, 1.2, 1.0))
    span = math.radians(15.0)
    out += [Parameter(f"turn_s{i + 1}", -span, span, 0.0, "rad") for i in range(design.n_segments)]
    return out


def available_parameters(
    design: ArmDesign, gravity: tuple[float, float, float] = (0.0, 0.0, 0.0)
) -> list[Parameter]:
    """Every parameter ``--params`` may name: :func:`default_parameters`, gravity along the arm
    (which trades against every stiffness at once: fit it only with one of them held, or to tell
    an arm standing up from one hanging), the tilt of the arm's base from the vertical within
    +-20 deg (gravity's direction in the base frame, its magnitude kept) and a command gain per
    tendon within 20% (it fits train.csv better and val.csv worse: 4.53 and 7.38 mm against the
    defaults' 4.94 and 7.27 mm on ftdcr_v4)."""
    out = default_parameters(design, gravity)
    out.append(Parameter("gravity_z", -9.81, 9.81, float(gravity[2]), "m/s^2"))
    tilt = math.radians(20.0)
    out += [Parameter(f"gravity_tilt_{a}", -tilt, tilt, 0.0, "rad") for a in "xy"]
    for i in range(design.n_segments):
        for j in range(design.tendons_per_segment):
            out.append(Parameter(f"tendon_gain_s{i + 1}_{j}", 0.8, 1.2, 1.0))
    return out


def apply(
    design: ArmDesign,
    gravity: tuple[float, float, float],
    cmap: rec.ColumnMap,
    params: Sequence[Parameter],
    values: Sequence[float],
) -> tuple[ArmDesign, tuple[float, float, float], rec.ColumnMap]:
    """The design, gravity and column map with the parameters set to ``values``."""
    g = list(gravity)
    gains = cmap.gains()
    tilt = [0.0, 0.0]
    for p, v in zip(params, values, strict=True):
        base = _base(p.name)
        if base == "gravity_z":
            g[2] = float(v)
        elif base in ("gravity_tilt_x", "gravity_tilt_y"):
            tilt[base[-1] == "y"] = float(v)
        elif base == "command_gain":
            gains[_segment(p.name), :] = float(v)
        elif base == "tendon_gain":
            i, j = _tendon(p.name)
            gains[i, j] = float(v)
        else:
            design = PARAMETERS[base][1](design, p.name, float(v))
    cmap = dataclasses.replace(cmap, gain=tuple(tuple(float(x) for x in row) for row in gains))
    if any(tilt):  # the same magnitude, turned about the base's x, then y axis
        cx, sx, cy, sy = math.cos(tilt[0]), math.sin(tilt[0]), math.cos(tilt[1]), math.sin(tilt[1])
        rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
        ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
        g = list(rx @ ry @ np.array(g))
    return design, (float(g[0]), float(g[1]), float(g[2])), cmap


# ----------------------------------------------------------------------------------------------
# the objective, in worker processes


_WORK: dict[str, Any] = {}


def _init(design: ArmDesign, gravity: tuple[float, float, float], train: rec.Recording,
          cmap: rec.ColumnMap, params: Sequence[Parameter]) -> None:  # fmt: skip
    for name in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[name] = "1"
    _WORK.update(design=design, gravity=gravity, train=train, cmap=cmap, params=list(params))


def _replay(values: np.ndarray, start: np.ndarray | None) -> ReplayResult:
    w = _WORK
    design, gravity, cmap = apply(w["design"], w["gravity"], w["cmap"], w["params"], values)
    return replay_quasi_static(design, w["train"], cmap, gravity, start=start)


def _residual(result: ReplayResult) -> np.ndarray:
    a, b = result.simulated, result.recorded
    return 1e3 * ((a - a.mean(axis=0)) - (b - b.mean(axis=0))).reshape(-1)


def _evaluate(values: np.ndarray, start: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    result = _replay(values, start)
    return _residual(result), result.qpos


class _Setting:
    """One parameter vector's statics, controls and friction directions, for every sample."""

    def __init__(self, values: np.ndarray) -> None:
        w = _WORK
        design, gravity, cmap = apply(w["design"], w["gravity"], w["cmap"], w["params"], values)
        self.solver = QuasiStatic(design, gravity)
        changes = commands_for(design, w["train"], cmap).reshape(w["train"].n_samples, -1)
        self.ctrl = self.solver.rest[None, :] + changes
        self.sliding = rec.sliding(changes)

    def residual(
        self, i: int, q: np.ndarray, jacobian: bool = False
    ) -> tuple[np.ndarray, np.ndarray | None]:
        st = self.solver.statics
        st.ctrl = self.ctrl[i]
        st.sliding = self.sliding[i]
        f, jac, _, _ = st.evaluate(q, jacobian=jacobian)
        return f, jac

    def marker(self) -> np.ndarray:
        """The marker at the kinematics of the last :meth:`residual`."""
        return self.solver.statics.d.site_xpos[self.solver.marker_site].copy()


def _sensitivity(
    values: np.ndarray, steps: np.ndarray, qpos: np.ndarray, rows: np.ndarray
) -> np.ndarray:
    """d(marker)/d(parameters) ``(len(rows), 3, P)`` at each sample's equilibrium ``qpos``, by
    the implicit function theorem: f(q, p) = 0 gives dq/dp = -(df/dq)^-1 df/dp. df/dp and the
    marker's own dp term are finite differences at the fixed q (one residual per parameter, no
    new equilibrium), df/dq the closed-form Jacobian."""
    import mujoco

    base = _Setting(values)
    moved = []
    for j in range(values.size):
        x = values.copy()
        x[j] += steps[j]
        moved.append(_Setting(x))
    m, d = base.solver.statics.m, base.solver.statics.d
    site = base.solver.marker_site
    jm = np.zeros((3, m.nv))
    out = np.empty((rows.size, 3, values.size))
    for n, i in enumerate(rows):
        q = qpos[i]
        f0, jac = base.residual(i, q, jacobian=True)
        mujoco.mj_comPos(m, d)  # the body frames' motion subspaces that mj_jac reads
        mujoco.mj_jacSite(m, d, jm, None, site)
        marker0 = base.marker()
        dfdp = np.empty((q.size, values.size))
        dmdp = np.empty((3, values.size))
        for j, setting in enumerate(moved):
            fj, _ = setting.residual(i, q)
            dfdp[:, j] = (fj - f0) / steps[j]
            dmdp[:, j] = (setting.marker() - marker0) / steps[j]
        dq = -np.linalg.solve(jac, dfdp)
        out[n] = jm @ dq + dmdp
    return out


@dataclass
class Calibration:
    """A finished calibration: the robot it gives and every number of it."""

    design: ArmDesign
    gravity: tuple[float, float, float]
    cmap: rec.ColumnMap
    parameters: list[dict[str, Any]]
    train: dict[str, Any]
    val: dict[str, Any] | None
    starts: list[dict[str, Any]]
    wall_s: float
    train_result: ReplayResult
    val_result: ReplayResult | None


def calibrate(
    design: ArmDesign,
    gravity: tuple[float, float, float],
    cmap: rec.ColumnMap,
    train: rec.Recording,
    val: rec.Recording | None = None,
    params: Sequence[Parameter] | None = None,
    *,
    starts: int = 2,
    workers: int | None = None,
    max_iterations: int = 30,
    every: int = 1,
    progress: Callable[[str], None] | None = None,
) -> Calibration:
    """Fit ``params`` (default :func:`default_parameters`) on ``train``, then replay both files.

    Args:
        starts: fits from this many starts: the parameters' own, then points drawn (seeded)
            inside the bounds; the lowest training cost wins.
        workers: processes for the Jacobian's samples (default: the core count; 1 runs
            everything in this process).
        max_iterations: least-squares iterations per start.
        every: fit on every ``every``-th training sample (the reported errors use them all).
        progress: called with a line of text after each objective evaluation.
    """
    t0 = time.perf_counter()
    params = list(default_parameters(design) if params is None else params)
    if not params:
        raise InputError("calibrate: no parameters to fit")
    lo = np.array([p.lower for p in params])
    hi = np.array([p.upper for p in params])
    scale = hi - lo
    fit_data = train.subset(np.arange(0, train.n_samples, max(1, int(every))))
    workers = max(1, workers or os.cpu_count() or 1)
    methods = multiprocessing.get_all_start_methods()
    ctx = multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")
    rng = np.random.default_rng(0)
    state: dict[str, Any] = {"evals": 0, "q": {}}
    tried: list[dict[str, Any]] = []
    pool_or_none = (
        ProcessPoolExecutor(
            workers, mp_context=ctx, initializer=_init,
            initargs=(design, gravity, fit_data, cmap, params),
        )
        if workers > 1
        else contextlib.nullcontext()
    )  # fmt: skip
    with pool_or_none as pool:
        _init(design, gravity, fit_data, cmap, params)  # this process evaluates the centre

        def key(x: np.ndarray) -> tuple[float, ...]:
            return tuple(np.round(x, 12))

        def fun(x: np.ndarray) -> np.ndarray:
            res, q = _evaluate(x, None)  # the whole path from the start: the robot's history
            state["q"][key(x)] = (res, q)
            state["evals"] += 1
            if progress is not None:
                rmse = math.sqrt(float(np.mean(res.reshape(-1, 3) ** 2)) * 3.0)
                progress(f"evaluation {state['evals']}: train RMSE {rmse:.3f} mm")
            return res

        def jac(x: np.ndarray) -> np.ndarray:
            if key(x) not in state["q"]:
                fun(x)
            _, q = state["q"][key(x)]
            steps = 1e-3 * scale * np.where(x + 1e-3 * scale <= hi, 1.0, -1.0)
            if pool is None:
                dm = _sensitivity(x, steps, q, np.arange(fit_data.n_samples))
            else:
                chunks = np.array_split(np.arange(fit_data.n_samples), workers)
                futures = [pool.submit(_sensitivity, x, steps, q, c) for c in chunks if c.size]
                dm = np.concatenate([f.result() for f in futures])  # (samples, 3, P)
            state["evals"] += 1
            return 1e3 * (dm - dm.mean(axis=0)).reshape(-1, x.size)

        best = None
        for s in range(max(1, starts)):
            x0 = (
                np.array([p.start for p in params])
                if s == 0
                else lo + rng.uniform(0.1, 0.9, lo.size) * scale
            )
            fit = least_squares(fun, x0, jac=jac, bounds=(lo, hi), x_scale=scale,
                                max_nfev=max_iterations, method="trf")  # fmt: skip
            rmse = math.sqrt(2.0 * float(fit.cost) / fit_data.n_samples)
            tried.append({"start": [float(v) for v in x0], "values": [float(v) for v in fit.x],
                          "train_rmse_mm": round(rmse, 4), "iterations": int(fit.nfev),
                          "status": str(fit.message)})  # fmt: skip
            if best is None or fit.cost < best.cost:
                best = fit
    assert best is not None
    fitted, g, fitted_map = apply(design, gravity, cmap, params, best.x)
    train_result = replay_quasi_static(fitted, train, fitted_map, g)
    val_result = replay_quasi_static(fitted, val, fitted_map, g) if val is not None else None
    table = [
        {"name": p.name, "unit": p.unit or PARAMETERS[_base(p.name)][0], "lower": p.lower,
         "upper": p.upper, "start": p.start, "value": float(v),
         "at_bound": bool(np.isclose(v, p.lower) or np.isclose(v, p.upper))}
        for p, v in zip(params, best.x, strict=True)
    ]  # fmt: skip
    return Calibration(
        design=fitted,
        gravity=g,
        cmap=fitted_map,
        parameters=table,
        train=report(train_result),
        val=report(val_result) if val_result is not None else None,
        starts=tried,
        wall_s=time.perf_counter() - t0,
        train_result=train_result,
        val_result=val_result,
    )


def _base(name: str) -> str:
    if name.startswith("tendon_gain_s"):
        return "tendon_gain"
    return name.rsplit("_s", 1)[0] if name[-1].isdigit() else name
