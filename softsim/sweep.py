"""Parameter sweeps over a scenario: the cross product of values, run in parallel, resumable.

A sweep takes a base scenario (a TOML file or a shipped name), a list of parameters, each a key and
a list of values, and runs every combination (a *variant*) through the same pipeline as
``softsim run``: plan, scene, controller, physics, :func:`softsim.metrics.report`. Each variant
gets its own folder ``OUT/<variant>/report.json``; the sweep writes ``OUT/sweep.csv`` (one row
per variant: the parameters, the status or error, and every metric of the report) and
``OUT/sweep.json``.

Keys
    Any key of the scenario file, with dots for its tables: ``arm.vertebrae_per_segment``,
    ``arm.backbone.youngs_modulus``, ``physics.gravity``, ``control.tip_gain``,
    ``plan.settle_time``.
    Short aliases for the common ones: ``gravity`` = ``physics.gravity`` (the magnitude in m/s^2
    along the direction the scenario's ``placement`` gives; 0 switches gravity off),
    ``controller`` = ``control.controller``, ``placement``, ``timestep``, ``integrator``,
    ``actuator`` (``physics.*``) and ``duration`` (``run.duration``). A value replaces the key in
    the parsed TOML (an angle key ``x`` replaces ``x_deg`` and vice versa) and every variant is
    validated by :func:`softsim.scenario.from_dict` before anything runs, so a bad key or value
    fails up front with the scenario's own message.

    ``perturb.*`` keys change the *physics* only, after the scene is built, so the controllers keep
    their nominal model of the arm (a robustness study, not a redesign):

    - ``perturb.stiffness_scale`` (-): every arm joint's stiffness (bending EI/h and torsion GJ/h)
      and its stiffness-proportional damping times this factor;
    - ``perturb.tendon_frictionloss`` (N): dry friction on every tendon (MuJoCo's tendon
      ``frictionloss``; the generated arm has none);
    - ``perturb.tip_payload`` (kg): a point mass at the tip site, added to the last disc;
    - ``perturb.sensor_noise`` (m): zero-mean Gaussian noise on what a closed-loop controller
      measures: sigma on each tip coordinate, the insertion depth and the entry-plane crossing,
      sigma / L_i (rad) on each component of segment i's bending vector; seeded by
      ``perturb.seed`` (default 0). The feed-forward controllers measure nothing, so it cannot
      affect them.

Values
    ``KEY=V1,V2,...``, each value a TOML value (``6``, ``9.81``, ``true``, ``"text"``,
    ``[0.4, 0.3, 0.4]``); a bare word that is not TOML is a string (``open_loop``). Commas inside
    brackets or quotes do not split.

Resume
    A variant whose ``report.json`` exists and records the same parameters and the same resolved
    scenario (a SHA-256 of it) is skipped and its report read back; ``force=True`` redoes it. A
    variant that raised (a plan that failed, an unreachable target) has no report, only
    ``error.json``, and is tried again. An interrupted sweep therefore resumes by re-running the
    same command.

Executors
    ``local``: a ``concurrent.futures.ProcessPoolExecutor`` (``forkserver`` context where the
    platform has it, else ``spawn``) with ``workers`` processes, each with its numeric libraries
    limited to one thread. ``ray``: the same variants as Ray tasks (``pip install ray``) on the
    cluster at ``address`` (``ray.init(address=...)``) or a local instance; the workers return
    the reports and this process writes every file, so the cluster needs softsim installed but no
    shared file system.
"""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import copy
import csv
import dataclasses
import hashlib
import io
import itertools
import json
import math
import multiprocessing
import os
import re
import sys
import tempfile
import time
import tomllib
import traceback
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from softsim.atomic import write_bytes
from softsim.errors import InputError

ALIASES: dict[str, str] = {
    "gravity": "physics.gravity",
    "placement": "physics.placement",
    "timestep": "physics.timestep",
    "integrator": "physics.integrator",
    "actuator": "physics.actuator",
    "controller": "control.controller",
    "duration": "run.duration",
}
"""Short names for common scenario keys."""

THREAD_ENV: dict[str, str] = {
    name: "1"
    for name in (
        "OMP_NUM_THREADS",
        "OPENBLAS_NUM_THREADS",
        "MKL_NUM_THREADS",
        "NUMEXPR_NUM_THREADS",
        "VECLIB_MAXIMUM_THREADS",
    )
}
"""Set in every worker: one variant per core, no oversubscription by BLAS thread pools."""

EXECUTORS = ("local", "ray")
REPORT = "report.json"
ERROR = "error.json"
TRAJECTORY = "trajectory.npz"
CSV_NAME = "sweep.csv"
JSON_NAME = "sweep.json"
NAME_LIMIT = 120
"""Longest variant folder name; longer names are cut and end in a hash of the full name."""
TABLE_METRICS = (
    ("passed", "marks met"),
    ("tip_error_final_mm", "tip final (mm)"),
    ("tip_error_rms_mm", "tip RMS (mm)"),
    ("shape_error_max_mm", "shape max (mm)"),
    ("tendon_tension_max_N", "T max (N)"),
    ("realtime_factor", "x real time"),
)
"""Report metrics shown in the printed table (all of them go to the CSV)."""


class SweepError(InputError):
    """A sweep is malformed (a key, a value, a sweep file); the message names what and where."""


# ----------------------------------------------------------------------------------------------
# perturbations of the physics


@dataclass(frozen=True)
class Perturbation:
    """Changes to the compiled physics that the controllers do not know about (see module doc)."""

    stiffness_scale: float = 1.0
    tendon_frictionloss: float = 0.0
    tip_payload: float = 0.0
    sensor_noise: float = 0.0
    seed: int = 0

    @property
    def is_nominal(self) -> bool:
        """True when nothing is perturbed (the run is exactly ``softsim run``'s)."""
        return (
            self.stiffness_scale == 1.0
            and self.tendon_frictionloss == 0.0
            and self.tip_payload == 0.0
            and self.sensor_noise == 0.0
        )


def _perturb_number(minimum: float, exclusive: bool, unit: str) -> Callable[[str, Any], float]:
    expected = f"a number {'>' if exclusive else '>='} {minimum:g} ({unit})"

    def check(key: str, value: Any) -> float:
        ok = isinstance(value, int | float) and not isinstance(value, bool)
        if not ok or not math.isfinite(float(value)):
            raise SweepError(f"{key}: expected {expected}, got {value!r}")
        v = float(value)
        if v < minimum or (exclusive and v == minimum):
            raise SweepError(f"{key}: expected {expected}, got {value!r}")
        return v

    return check


def _perturb_seed(key: str, value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < 0:
        raise SweepError(f"{key}: expected an integer >= 0, got {value!r}")
    return int(value)


PERTURBATIONS: dict[str, Callable[[str, Any], Any]] = {
    "perturb.stiffness_scale": _perturb_number(0.0, True, "factor"),
    "perturb.tendon_frictionloss": _perturb_number(0.0, False, "N"),
    "perturb.tip_payload": _perturb_number(0.0, False, "kg"),
    "perturb.sensor_noise": _perturb_number(0.0, False, "m"),
    "perturb.seed": _perturb_seed,
}


def perturbation(values: Mapping[str, Any]) -> Perturbation:
    """A validated :class:`Perturbation` from ``{"perturb.<name>": value}``."""
    kwargs: dict[str, Any] = {}
    for key, value in values.items():
        check = PERTURBATIONS.get(key)
        if check is None:
            raise SweepError(
                f"{key}: no such perturbation; known: {', '.join(sorted(PERTURBATIONS))}"
            )
        kwargs[key.split(".", 1)[1]] = check(key, value)
    return Perturbation(**kwargs)


def perturb_model(scene: Any, pert: Perturbation) -> None:
    """Apply the physics perturbations to ``scene.model`` in place.

    The scene's resolved values (masses, stiffness the controllers read through
    ``scene.info()``) stay nominal: the controllers are not told.
    """
    import mujoco

    m = scene.model
    if pert.stiffness_scale != 1.0:
        hinge = m.jnt_type == mujoco.mjtJoint.mjJNT_HINGE
        m.jnt_stiffness[hinge] *= pert.stiffness_scale
        dofs = m.jnt_dofadr[hinge]
        m.dof_damping[dofs] *= pert.stiffness_scale
    if pert.tendon_frictionloss > 0.0:
        m.tendon_frictionloss[scene.tendons] = pert.tendon_frictionloss
    if pert.tip_payload > 0.0:
        _add_point_mass(m, int(m.site_bodyid[scene.tip_site]), scene.tip_site, pert.tip_payload)
        mujoco.mj_setConst(m, mujoco.MjData(m))


def _add_point_mass(m: Any, body: int, site: int, mass: float) -> None:
    """Add a point mass at a site to its body: new mass, centre of mass and inertia."""
    import mujoco

    m0 = float(m.body_mass[body])
    c0 = np.array(m.body_ipos[body])
    p = np.array(m.site_pos[site])
    flat = np.zeros(9)
    mujoco.mju_quat2Mat(flat, np.array(m.body_iquat[body]))
    rot = flat.reshape(3, 3)
    inertia = rot @ np.diag(m.body_inertia[body]) @ rot.T
    total = m0 + mass
    c = (m0 * c0 + mass * p) / total

    def shift(mass_i: float, r: np.ndarray) -> np.ndarray:
        return mass_i * (float(r @ r) * np.eye(3) - np.outer(r, r))

    full = inertia + shift(m0, c0 - c) + shift(mass, p - c)
    values, vectors = np.linalg.eigh(0.5 * (full + full.T))
    if np.linalg.det(vectors) < 0.0:
        vectors[:, 0] *= -1.0
    m.body_mass[body] = total
    m.body_ipos[body] = c
    m.body_inertia[body] = np.maximum(values, 1e-12)
    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(vectors).reshape(-1))
    m.body_iquat[body] = quat


def _noisy(controller: Any, sigma: float, seed: int) -> Any:
    """Wrap a measuring controller so that it sees its measurements with Gaussian noise."""
    from softsim.control import Controller

    class NoisySensor(Controller):
        """The wrapped controller, fed measurements with seeded zero-mean Gaussian noise."""

        needs_measurement = True

        def __init__(self) -> None:
            super().__init__(controller.gains, controller.rate)
            self.name = controller.name
            self.inner = controller

        def prepare(self, scene: Any, plan: Any) -> None:
            self.rng = np.random.default_rng(seed)
            self.sigma_bend = sigma / np.asarray(scene.design.lengths, float)[:, None]
            self.inner.prepare(scene, plan)

        def command(self, t: float, measurement: Any = None) -> Any:
            if measurement is not None:
                rng = self.rng
                changes: dict[str, Any] = {
                    "tip": measurement.tip + rng.normal(0.0, sigma, 3),
                    "bending": measurement.bending
                    + rng.normal(0.0, 1.0, measurement.bending.shape) * self.sigma_bend,
                    "insertion": measurement.insertion + float(rng.normal(0.0, sigma)),
                }
                entry = getattr(measurement, "entry", None)
                if entry is not None:
                    changes["entry"] = entry + rng.normal(0.0, sigma, np.shape(entry))
                measurement = dataclasses.replace(measurement, **changes)
            return self.inner.command(t, measurement)

    return NoisySensor()


def run_perturbed(scenario: Any, pert: Perturbation) -> tuple[Any, dict[str, Any]]:
    """Plan, build, perturb, run and score a scenario: ``(trajectory, report)``.

    :func:`softsim.sim.runner.run_scenario` itself, with :func:`perturb_model` applied to the scene
    it builds and the sensor noise to the controller it makes, so a perturbed run is exactly the
    nominal pipeline (plan, pre-roll, gains, expectations) with the physics changed underneath.
    """
    from softsim.sim.runner import run_scenario

    if pert.is_nominal:
        return run_scenario(scenario, progress=False)

    def noisy(ctrl: Any) -> Any:
        if pert.sensor_noise > 0.0 and ctrl.needs_measurement:
            return _noisy(ctrl, pert.sensor_noise, pert.seed)
        return ctrl

    return run_scenario(
        scenario,
        progress=False,
        scene_hook=lambda scene: perturb_model(scene, pert),
        controller_hook=noisy,
    )


# ----------------------------------------------------------------------------------------------
# parameters and values


@dataclass(frozen=True)
class Param:
    """One swept key and its values (TOML values: numbers, strings, booleans, lists)."""

    key: str
    values: tuple[Any, ...]


def split_values(text: str) -> list[str]:
    """Split ``V1,V2,...`` at the commas that are outside brackets, braces and quotes."""
    parts: list[str] = []
    depth, quote, start = 0, "", 0
    for i, ch in enumerate(text):
        if quote:
            if ch == quote and text[i - 1] != "\\":
                quote = ""
        elif ch in "\"'":
            quote = ch
        elif ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
        elif ch == "," and depth == 0:
            parts.append(text[start:i])
            start = i + 1
    parts.append(text[start:])
    return [p.strip() for p in parts]


_BARE = re.compile(r"^[A-Za-z_][A-Za-z0-9_.\-]*$")


def parse_value(text: str, key: str = "value") -> Any:
    """A TOML value from text; a bare word that is not TOML (``open_loop``) is a string."""
    if not text:
        raise SweepError(f"{key}: empty value (expected a TOML value such as 6, 9.81 or open_loop)")
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        if _BARE.match(text):
            return text
        raise SweepError(
            f'{key}: {text!r} is not a TOML value (numbers, true/false, [lists], "strings")'
        ) from None


def parse_param(text: str) -> Param:
    """``KEY=V1,V2,...`` -> :class:`Param` (aliases resolved, duplicate values refused)."""
    if "=" not in text:
        raise SweepError(f"--param {text!r}: expected KEY=V1,V2,... (e.g. gravity=0,9.81)")
    key, _, rest = text.partition("=")
    key = canonical_key(key.strip())
    values = tuple(parse_value(v, key) for v in split_values(rest))
    return make_param(key, values)


def make_param(key: str, values: Sequence[Any]) -> Param:
    """A :class:`Param` with a checked key and at least one value, no value twice."""
    key = canonical_key(key)
    vals = tuple(values)
    if not vals:
        raise SweepError(f"{key}: expected at least one value")
    seen = [json.dumps(v, sort_keys=True) for v in vals]
    if len(set(seen)) != len(seen):
        raise SweepError(f"{key}: a value is given twice in {list(vals)!r}")
    return Param(key, vals)


def canonical_key(key: str) -> str:
    """The dotted scenario key for a key or alias; malformed keys are errors."""
    key = key.strip()
    if not key or any(not part for part in key.split(".")):
        raise SweepError(f"{key!r}: expected a dotted scenario key such as arm.theta_max_deg")
    return ALIASES.get(key, key)


def set_key(data: dict[str, Any], key: str, value: Any) -> None:
    """Set a dotted key in a scenario dict (tables created as needed).

    An angle key replaces its ``*_deg`` twin and vice versa, so an override never collides
    with how the file wrote it.
    """
    parts = key.split(".")
    table = data
    for depth, part in enumerate(parts[:-1]):
        nxt = table.setdefault(part, {})
        if not isinstance(nxt, dict):
            where = ".".join(parts[: depth + 1])
            raise SweepError(f"{key}: {where} is a value ({nxt!r}), not a table")
        table = nxt
    last = parts[-1]
    twin = last[:-4] if last.endswith("_deg") else f"{last}_deg"
    table.pop(twin, None)
    table[last] = value


# ----------------------------------------------------------------------------------------------
# the sweep and its variants


def _format_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, str):
        return value
    return json.dumps(value, separators=(",", ":"))


def variant_name(params: Mapping[str, Any]) -> str:
    """A stable, readable folder name: ``key=value`` pairs joined by ``__``.

    Characters other than letters, digits and ``. + - =`` become ``_``; a name longer than
    :data:`NAME_LIMIT` is cut and ends in 10 hex digits of the full name's SHA-256.
    """
    if not params:
        return "nominal"
    raw = "__".join(f"{k}={_format_value(v)}" for k, v in params.items())
    name = re.sub(r"[^A-Za-z0-9_.+=\-]+", "_", raw).strip("_")
    if len(name) > NAME_LIMIT:
        digest = hashlib.sha256(raw.encode()).hexdigest()[:10]
        name = f"{name[: NAME_LIMIT - 12]}__{digest}"
    return name


@dataclass(frozen=True)
class Variant:
    """One combination of parameter values, resolved and validated."""

    index: int
    name: str
    params: dict[str, Any]
    scenario: dict[str, Any]
    perturb: dict[str, Any]
    digest: str


def _digest(scenario: Mapping[str, Any], perturb: Mapping[str, Any]) -> str:
    payload = json.dumps({"scenario": scenario, "perturb": perturb}, sort_keys=True, default=str)
    return hashlib.sha256(payload.encode()).hexdigest()


@dataclass
class Sweep:
    """A base scenario, fixed overrides and the parameter grids whose cross products to run.

    ``grids`` is a list of parameter lists; the variants are the union of each grid's cross
    product with ``params`` (common to every grid). With no grids, just ``params``'s product.
    """

    base: dict[str, Any]
    source: str
    name: str
    params: list[Param] = field(default_factory=list)
    fixed: dict[str, Any] = field(default_factory=dict)
    grids: list[list[Param]] = field(default_factory=list)
    description: str = ""

    def variants(self) -> list[Variant]:
        """Every variant, validated up front (scenario and perturbation keys)."""
        from softsim.scenario import from_dict

        out: list[Variant] = []
        seen: dict[str, int] = {}
        grids = self.grids or [[]]
        fixed_pert = {k: v for k, v in self.fixed.items() if k.startswith("perturb.")}
        fixed_scen = {k: v for k, v in self.fixed.items() if not k.startswith("perturb.")}
        for grid in grids:
            params = [*self.params, *grid]
            keys = [p.key for p in params]
            dup = sorted({k for k in keys if keys.count(k) > 1})
            if dup:
                raise SweepError(f"{dup[0]}: swept twice in one grid")
            for combo in itertools.product(*(p.values for p in params)):
                chosen = dict(zip(keys, combo, strict=True))
                name = variant_name(chosen)
                if name in seen:
                    continue
                data = copy.deepcopy(self.base)
                pert: dict[str, Any] = dict(fixed_pert)
                for key, value in [*fixed_scen.items(), *chosen.items()]:
                    if key.startswith("perturb."):
                        pert[key] = value
                    else:
                        set_key(data, key, value)
                perturbation(pert)
                try:
                    from_dict(data, source=self.source, default_name=self.name)
                except InputError as exc:
                    what = ", ".join(f"{k}={_format_value(v)}" for k, v in chosen.items())
                    raise SweepError(f"sweep variant {what or 'nominal'}: {exc}") from None
                seen[name] = len(out)
                out.append(Variant(len(out), name, chosen, data, pert, _digest(data, pert)))
        return out


def _read_toml(path: Path) -> dict[str, Any]:
    try:
        with path.open("rb") as fh:
            return tomllib.load(fh)
    except tomllib.TOMLDecodeError as exc:
        raise SweepError(f"{path}: not valid TOML: {exc}") from None
    except OSError as exc:
        raise SweepError(f"{path}: cannot be read: {exc.strerror}") from None


def from_scenario(
    scenario: str | os.PathLike[str],
    params: Sequence[Param] = (),
    fixed: Mapping[str, Any] | None = None,
) -> Sweep:
    """A sweep over a scenario file or shipped name (its parsed TOML is the base)."""
    from softsim.scenario import resolve

    path = resolve(scenario)
    return Sweep(
        base=_read_toml(path),
        source=str(path),
        name=path.stem,
        params=list(params),
        fixed={canonical_key(k): v for k, v in (fixed or {}).items()},
    )


SWEEP_FILE_KEYS = ("description", "scenario", "set", "params", "grid")


def _param_table(path: Path, table: str, values: Any) -> list[Param]:
    if not isinstance(values, dict):
        raise SweepError(f"{path}: [{table}]: expected a table of KEY = [values], got {values!r}")
    out = []
    for key, vals in values.items():
        if not isinstance(vals, list):
            raise SweepError(f"{path}: [{table}] {key}: expected a list of values, got {vals!r}")
        try:
            out.append(make_param(key, vals))
        except SweepError as exc:
            raise SweepError(f"{path}: [{table}] {exc}") from None
    return out


def load_sweep_file(path: str | os.PathLike[str]) -> Sweep:
    """Read a sweep file (TOML).

    Keys: ``description``; ``scenario`` (a path relative to the sweep file, or a shipped
    scenario name); ``[set]`` fixed overrides for every variant (not in the folder names);
    ``[params]`` keys crossed in every variant; ``[[grid]]`` tables, each crossed with
    ``[params]`` on its own, the variants being their union (an empty ``[[grid]]`` is the
    nominal case). Keys are the dotted scenario keys, aliases and ``perturb.*`` of this module.
    """
    from softsim.scenario import resolve

    p = Path(path)
    data = _read_toml(p)
    for key in data:
        if key not in SWEEP_FILE_KEYS:
            raise SweepError(
                f"{p}: {key}: unknown key; expected one of {', '.join(SWEEP_FILE_KEYS)}"
            )
    if "scenario" not in data or not isinstance(data["scenario"], str):
        raise SweepError(
            f"{p}: scenario: expected a scenario file or name, got {data.get('scenario')!r}"
        )
    ref = data["scenario"]
    relative = p.parent / ref
    scen = resolve(relative if relative.suffix == ".toml" and relative.is_file() else ref)
    fixed = data.get("set", {})
    if not isinstance(fixed, dict):
        raise SweepError(f"{p}: [set]: expected a table of KEY = value, got {fixed!r}")
    grids_raw = data.get("grid", [])
    if not isinstance(grids_raw, list):
        raise SweepError(f"{p}: grid: expected [[grid]] tables, got {grids_raw!r}")
    sweep = from_scenario(scen, _param_table(p, "params", data.get("params", {})))
    sweep.fixed = {canonical_key(k): v for k, v in fixed.items()}
    sweep.grids = [_param_table(p, f"grid {i + 1}", g) for i, g in enumerate(grids_raw)]
    sweep.description = str(data.get("description", ""))
    sweep.name = p.stem
    return sweep


# ----------------------------------------------------------------------------------------------
# running one variant (in a worker)


def execute(task: dict[str, Any]) -> dict[str, Any]:
    """Run one variant; never raises for a failing variant (its error is returned).

    ``task`` holds ``scenario`` (dict), ``source``, ``name``, ``perturb`` (dict) and
    ``trajectory`` (bool: return the trajectory as npz bytes). Returns ``{"ok", "report" or
    "error", "traceback", "wall_s", "trajectory"}``.
    """
    from softsim.scenario import from_dict

    start = time.perf_counter()
    try:
        scenario = from_dict(task["scenario"], source=task["source"], default_name=task["name"])
        traj, report = run_perturbed(scenario, perturbation(task["perturb"]))
        blob = None
        if task.get("trajectory"):
            with tempfile.TemporaryDirectory() as tmp:
                blob = traj.save(Path(tmp) / TRAJECTORY).read_bytes()
        return {
            "ok": True,
            "report": json.loads(json.dumps(report, default=_json_default)),
            "wall_s": time.perf_counter() - start,
            "trajectory": blob,
        }
    except Exception as exc:  # a failed variant must not stop the sweep: report it instead
        return {
            "ok": False,
            "error": f"{type(exc).__name__}: {exc}",
            "traceback": traceback.format_exc(),
            "wall_s": time.perf_counter() - start,
            "trajectory": None,
        }


def _json_default(value: Any) -> Any:
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return dataclasses.asdict(value)
    return str(value)


def _limit_threads() -> None:
    os.environ.update(THREAD_ENV)


# ----------------------------------------------------------------------------------------------
# files


def write_atomic(path: Path, data: bytes | str) -> Path:
    """Write through a temporary file in the same folder and a rename."""
    return write_bytes(path, data.encode() if isinstance(data, str) else data)


def _json_text(value: Any) -> str:
    return json.dumps(value, indent=2, sort_keys=False, default=_json_default) + "\n"


def _finished(folder: Path, variant: Variant) -> dict[str, Any] | None:
    """The stored report if it belongs to this variant (same parameters and scenario)."""
    path = folder / REPORT
    if not path.is_file():
        return None
    try:
        report = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError):
        return None
    tag = report.get("sweep_variant", {}) if isinstance(report, dict) else {}
    same_params = json.dumps(tag.get("params"), sort_keys=True) == json.dumps(
        variant.params, sort_keys=True
    )
    if same_params and tag.get("digest") == variant.digest:
        return report
    return None


@dataclass
class Row:
    """The outcome of one variant for the combined table."""

    variant: Variant
    status: str
    error: str = ""
    report: dict[str, Any] = field(default_factory=dict)
    skipped: bool = False
    wall_s: float = 0.0


def _store(folder: Path, variant: Variant, result: dict[str, Any]) -> Row:
    if result["ok"]:
        report = dict(result["report"])
        report["sweep_variant"] = {
            "name": variant.name,
            "params": variant.params,
            "perturb": variant.perturb,
            "digest": variant.digest,
        }
        if result.get("trajectory"):
            write_atomic(folder / TRAJECTORY, result["trajectory"])
        write_atomic(folder / REPORT, _json_text(report))
        (folder / ERROR).unlink(missing_ok=True)
        return Row(variant, str(report.get("status")), report=report, wall_s=result["wall_s"])
    error = {
        "variant": variant.name,
        "params": variant.params,
        "error": result["error"],
        "traceback": result["traceback"],
    }
    write_atomic(folder / ERROR, _json_text(error))
    return Row(variant, "failed", error=result["error"], wall_s=result["wall_s"])


def _scalar(value: Any) -> Any:
    if isinstance(value, list | dict):
        return json.dumps(value, separators=(",", ":"))
    return value


def metric_columns(rows: Sequence[Row]) -> list[str]:
    """Report keys in first-seen order (the order of ``report.json``), without the sweep tag."""
    cols: list[str] = []
    for row in rows:
        for k in row.report:
            if k not in cols and k != "sweep_variant":
                cols.append(k)
    return cols


def param_columns(rows: Sequence[Row]) -> list[str]:
    """Every swept key, in first-seen order."""
    cols: list[str] = []
    for row in rows:
        for k in row.variant.params:
            if k not in cols:
                cols.append(k)
    return cols


def table_rows(rows: Sequence[Row]) -> tuple[list[str], list[dict[str, Any]]]:
    """The combined table: header and one dict per variant (lists and dicts as JSON text)."""
    pcols, mcols = param_columns(rows), metric_columns(rows)
    header = ["variant", *pcols, "status", "error", *[m for m in mcols if m != "status"]]
    out = []
    for row in rows:
        rec: dict[str, Any] = {
            "variant": row.variant.name,
            "status": row.status,
            "error": row.error,
        }
        for k in pcols:
            rec[k] = _scalar(row.variant.params.get(k, ""))
        for k in mcols:
            if k != "status":
                rec[k] = _scalar(row.report.get(k, ""))
        out.append(rec)
    return header, out


def write_csv(path: Path, rows: Sequence[Row]) -> Path:
    """The combined CSV (one row per variant), written atomically."""
    header, records = table_rows(rows)
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=header, lineterminator="\n")
    writer.writeheader()
    for rec in records:
        writer.writerow({k: ("" if rec.get(k) is None else rec.get(k, "")) for k in header})
    return write_atomic(path, buf.getvalue())


def format_table(rows: Sequence[Row]) -> str:
    """A readable table of the variants: parameters, status and the main metrics."""
    pcols = param_columns(rows)
    header = [*pcols, "status", *[label for _, label in TABLE_METRICS]]
    lines = []
    for row in rows:
        status = row.status if not row.error else f"failed: {row.error}"
        if len(status) > 60:
            status = status[:57] + "..."
        cells = [_format_value(row.variant.params.get(k, "-")) for k in pcols]
        cells.append(status + (" (resumed)" if row.skipped else ""))
        for key, _ in TABLE_METRICS:
            v = row.report.get(key)
            cells.append("-" if v is None else f"{v:.3f}" if isinstance(v, float) else str(v))
        lines.append(cells)
    widths = [max(len(h), *(len(r[i]) for r in lines)) for i, h in enumerate(header)]
    fmt = "  ".join(f"{{:<{w}}}" for w in widths)
    out = [fmt.format(*header), fmt.format(*["-" * w for w in widths])]
    out += [fmt.format(*r) for r in lines]
    return "\n".join(out)


# ----------------------------------------------------------------------------------------------
# executors


class _Progress:
    """``sweep name [####    ] 3/8 done, 1 failed, 2 resumed, 12 s, ~20 s left`` on stderr."""

    def __init__(self, label: str, total: int, enabled: bool) -> None:
        self.label, self.total, self.enabled = label, total, enabled
        self.start = time.perf_counter()
        self.done = self.failed = self.resumed = 0

    def add(self, row: Row) -> None:
        self.done += 1
        self.failed += row.status == "failed"
        self.resumed += row.skipped
        if not self.enabled:
            return
        elapsed = time.perf_counter() - self.start
        ran = self.done - self.resumed
        left = self.total - self.done
        eta = f", ~{elapsed / ran * left:.0f} s left" if ran and left else ""
        frac = self.done / self.total if self.total else 1.0
        bar = "#" * int(24 * frac)
        sys.stderr.write(
            f"\r{self.label} [{bar:<24}] {self.done}/{self.total} done, {self.failed} failed, "
            f"{self.resumed} resumed, {elapsed:.0f} s{eta}   "
        )
        if self.done == self.total:
            sys.stderr.write("\n")
        sys.stderr.flush()


@contextlib.contextmanager
def _thread_env() -> Iterator[None]:
    """Thread limits in this process's environment while workers are started (they inherit)."""
    old = {k: os.environ.get(k) for k in THREAD_ENV}
    os.environ.update(THREAD_ENV)
    try:
        yield
    finally:
        for k, v in old.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v


def _context() -> multiprocessing.context.BaseContext:
    methods = multiprocessing.get_all_start_methods()
    return multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")


def _run_local(
    tasks: list[tuple[Variant, dict[str, Any]]], workers: int, done: Callable[[Variant, dict], None]
) -> None:
    if workers <= 1 or len(tasks) <= 1:
        for variant, task in tasks:
            done(variant, execute(task))
        return
    with _thread_env():
        pool = cf.ProcessPoolExecutor(
            max_workers=min(workers, len(tasks)), mp_context=_context(), initializer=_limit_threads
        )
        try:
            futures = {pool.submit(execute, task): variant for variant, task in tasks}
            for fut in cf.as_completed(futures):
                done(futures[fut], fut.result())
        except BaseException:
            pool.shutdown(wait=False, cancel_futures=True)
            raise
        pool.shutdown(wait=True)


def _run_ray(
    tasks: list[tuple[Variant, dict[str, Any]]],
    workers: int,
    address: str | None,
    done: Callable[[Variant, dict], None],
) -> None:
    try:
        import ray
    except ImportError:
        raise SweepError(
            "--executor ray: the ray package is not installed (pip install 'softsim[ray]' or "
            "pip install ray)"
        ) from None
    started = False
    if not ray.is_initialized():
        env = {"env_vars": dict(THREAD_ENV)}
        if address:
            ray.init(address=address, runtime_env=env, log_to_driver=False)
        else:
            ray.init(
                num_cpus=max(1, workers),
                include_dashboard=False,
                runtime_env=env,
                log_to_driver=False,
            )
        started = True
    try:
        remote = ray.remote(num_cpus=1, max_retries=0)(execute)
        pending = {remote.remote(task): variant for variant, task in tasks}
        while pending:
            ready, _ = ray.wait(list(pending), num_returns=1)
            for ref in ready:
                variant = pending.pop(ref)
                try:
                    result = ray.get(ref)
                except Exception as exc:  # the task itself died (worker crash): report it
                    result = {
                        "ok": False,
                        "error": f"ray task failed: {type(exc).__name__}: {exc}",
                        "traceback": traceback.format_exc(),
                        "wall_s": 0.0,
                        "trajectory": None,
                    }
                done(variant, result)
    finally:
        if started:
            ray.shutdown()


@dataclass
class SweepResult:
    """Rows in variant order, where the files went, and counts."""

    rows: list[Row]
    out: Path
    csv: Path
    wall_s: float

    @property
    def failed(self) -> list[Row]:
        """Variants that raised."""
        return [r for r in self.rows if r.status == "failed"]

    @property
    def resumed(self) -> list[Row]:
        """Variants read back from an earlier run."""
        return [r for r in self.rows if r.skipped]


def run(
    sweep: Sweep,
    out: str | os.PathLike[str] | None = None,
    *,
    workers: int | None = None,
    executor: str = "local",
    address: str | None = None,
    force: bool = False,
    trajectories: bool = False,
    progress: bool = True,
) -> SweepResult:
    """Run every variant of the sweep (resuming finished ones) and write the combined table.

    Args:
        sweep: the sweep (:func:`from_scenario`, :func:`load_sweep_file`).
        out: output folder (default ``results/sweeps/<sweep name>``).
        workers: parallel processes / Ray CPUs (default: the machine's core count).
        executor: ``"local"`` or ``"ray"``.
        address: Ray cluster address (``ray.init(address=...)``); default a local instance.
        force: redo variants that already have a matching report.
        trajectories: also keep each variant's ``trajectory.npz``.
        progress: print a progress line on stderr.
    Returns:
        :class:`SweepResult`; failed variants are in it with their error, never raised.
    """
    if executor not in EXECUTORS:
        raise SweepError(f"executor: expected one of {', '.join(EXECUTORS)}, got {executor!r}")
    if workers is None:
        workers = os.cpu_count() or 1
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise SweepError(f"workers: expected an integer >= 1, got {workers!r}")
    variants = sweep.variants()
    root = Path(out) if out is not None else Path("results") / "sweeps" / sweep.name
    try:
        root.mkdir(parents=True, exist_ok=True)
        probe = root / f".write-test-{os.getpid()}"
        probe.write_text("")
        probe.unlink()
    except OSError as exc:
        raise SweepError(f"out: cannot write to {root}: {exc.strerror}") from None
    start = time.perf_counter()
    bar = _Progress(f"softsim sweep {sweep.name}", len(variants), progress)
    rows: dict[int, Row] = {}
    tasks: list[tuple[Variant, dict[str, Any]]] = []
    for v in variants:
        report = None if force else _finished(root / v.name, v)
        if report is not None:
            rows[v.index] = Row(v, str(report.get("status")), report=report, skipped=True)
            bar.add(rows[v.index])
            continue
        tasks.append(
            (
                v,
                {
                    "scenario": v.scenario,
                    "source": sweep.source,
                    "name": sweep.name,
                    "perturb": v.perturb,
                    "trajectory": trajectories,
                },
            )
        )

    def done(variant: Variant, result: dict[str, Any]) -> None:
        rows[variant.index] = _store(root / variant.name, variant, result)
        bar.add(rows[variant.index])

    try:
        if executor == "local":
            _run_local(tasks, workers, done)
        else:
            _run_ray(tasks, workers, address, done)
    finally:
        ordered = [rows[i] for i in sorted(rows)]
        csv_path = write_csv(root / CSV_NAME, ordered)
        summary = {
            "sweep": sweep.name,
            "description": sweep.description,
            "scenario": sweep.source,
            "fixed": sweep.fixed,
            "variants": len(variants),
            "finished": len(ordered),
            "rows": [
                {
                    "variant": r.variant.name,
                    "params": r.variant.params,
                    "status": r.status,
                    "error": r.error,
                    "resumed": r.skipped,
                }
                for r in ordered
            ],
        }
        write_atomic(root / JSON_NAME, _json_text(summary))
    return SweepResult(ordered, root, csv_path, time.perf_counter() - start)
