"""Scenario files: TOML -> validated :class:`Scenario` -> plan, MuJoCo scene and run settings.

A scenario file has a ``description`` (one line, shown by ``softsim list``), an optional ``name``
(default: the file's stem) and these tables; SI units everywhere, an angle key in radians also
accepts a ``*_deg`` twin in degrees (never both):

``[arm]``
    overrides of :class:`softsim.design.ArmDesign` fields (``segment_lengths``,
    ``outer_radius``, ``vertebrae_per_segment``, ``theta_max`` / ``theta_max_deg``, ...) and
    ``[arm.backbone]`` for the :class:`softsim.design.Backbone` fields.
``[environment]``
    the NESF (entry wall with its hole, the pipe behind it): overrides of the fields of
    ``softsim.mjcf.EnvironmentDesign``, plus ``enabled`` (default true). No table = free space (the
    arm alone). The pipe follows the plan's path when the plan is a traction plan.
``[physics]``
    ``gravity`` (m/s^2, 0 switches it off), ``placement`` (``"vertical"``: insertion downwards,
    gravity along the insertion axis; ``"horizontal"``: gravity across it; ``"upright"``: the
    arm standing up, gravity against the insertion axis), ``timestep`` (s) and ``integrator``
    (default: the MJCF builder's), ``actuator`` (``"length"`` servos or ``"tension"`` motors).
``[control]``
    ``controller`` (``"open_loop"``, ``"compensated"``, ``"closed_loop"``), ``rate`` (Hz) and the
    closed-loop gains ``tip_gain``, ``shape_gain``, ``entry_gain`` (1/s: tip, shape, and the body
    where it crosses the entry hole) and ``pretension`` (N).
``[run]``
    ``duration`` (s; default the plan's own length), ``record_rate`` (Hz) and ``preroll`` (s
    simulated before t = 0 with the plan held at its start, so the run starts at rest).
``[plan]``
    ``kind`` and its keys:

    - ``"targets"``: ``targets`` (list of [x, y, z] in the arm base frame, m), ``move_time``,
      ``settle_time``, ``start_hold`` (s); point to point with quintic timing in the bending
      vectors, zero end speeds, a settling hold at each target.
    - ``"line"``: ``start``, ``end`` ([x, y, z], base frame), ``samples`` (IK samples, SPEC 6.9),
      ``duration``, ``approach_time``, ``hold_time``, ``settle_time`` (s).
    - ``"arc"``: ``radius``, ``height``, ``azimuth_start`` / ``azimuth_end`` (rad or ``*_deg``),
      ``center`` ([x, y]), and the same timing keys as ``"line"``.
    - ``"traction"``: ``path`` (a list of pieces, each a one-key table: ``{straight = 0.1}``,
      ``{arc = {radius = 0.35, angle_deg = 60, bend_plane_deg = 0}}``, ``{helix = {...}}``,
      ``{spline = {...}}``: the keys of the ``softsim.paths`` constructor of that name),
      ``method`` (``"head"``, ``"relay"``, ``"ftl"``, ``"clearance"``), ``du`` (m), ``speed``
      (mean tip speed along the path, m/s), ``settle_time`` (s). The run starts at insertion
      depth 0 (the straight arm's tip at the hole centre, state A).

    Free-space plans (targets, line, arc) lock the slide at insertion depth 0; a traction plan
    drives it.

Every error names the file, the table, the key, the bad value and what was expected; unknown keys
are errors. :meth:`Scenario.to_dict` gives the complete, resolved scenario (defaults filled in) as
plain JSON values, and :func:`from_dict` rebuilds the same scenario from it (the trajectory file
stores it so a renderer can rebuild the scene).
"""

from __future__ import annotations

import dataclasses
import inspect
import math
import tomllib
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from softsim.design import ArmDesign
from softsim.errors import InputError

SCENARIO_DIR = Path(__file__).resolve().parent.parent / "scenarios"
"""Where the shipped scenario files live (``scenarios/`` at the project root)."""

CONTROLLERS = ("open_loop", "compensated", "closed_loop")
DEFAULT_CONTROLLER = "closed_loop"
PLAN_KINDS = ("targets", "line", "arc", "traction")
TRACTION_METHODS = ("head", "relay", "ftl", "clearance")
PLACEMENTS = ("vertical", "horizontal", "upright")
ACTUATORS = ("length", "tension")
INTEGRATORS = ("Euler", "RK4", "implicit", "implicitfast", "discrete")
PATH_PIECES = ("straight", "arc", "helix", "spline")


class ScenarioError(InputError):
    """A scenario file is malformed: the message names file, table, key, value and expectation."""


# ----------------------------------------------------------------------------------------------
# value checkers


@dataclass(frozen=True)
class _Where:
    """Location of a value for error messages: file and table (``[plan]``, ``[arm.backbone]``)."""

    file: str
    table: str

    def error(self, key: str, value: Any, expected: str) -> ScenarioError:
        return ScenarioError(
            f"{self.file}: [{self.table}] {key}: expected {expected}, got {value!r}"
        )

    def missing(self, key: str, expected: str) -> ScenarioError:
        return ScenarioError(f"{self.file}: [{self.table}] {key}: missing (expected {expected})")

    def sub(self, name: str) -> _Where:
        return _Where(self.file, f"{self.table}.{name}" if self.table else name)


Checker = Callable[[_Where, str, Any], Any]


def _is_number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def number(
    minimum: float | None = None,
    maximum: float | None = None,
    *,
    exclusive_min: bool = False,
    unit: str = "",
) -> Checker:
    """A finite real number, optionally bounded."""
    parts = ["a number"]
    if minimum is not None:
        parts.append(f"{'>' if exclusive_min else '>='} {minimum:g}")
    if maximum is not None:
        parts.append(f"{'and ' if minimum is not None else ''}<= {maximum:g}")
    expected = " ".join(parts) + (f" ({unit})" if unit else "")

    def check(where: _Where, key: str, value: Any) -> float:
        if not _is_number(value) or not math.isfinite(float(value)):
            raise where.error(key, value, expected)
        v = float(value)
        if minimum is not None and (v < minimum or (exclusive_min and v == minimum)):
            raise where.error(key, value, expected)
        if maximum is not None and v > maximum:
            raise where.error(key, value, expected)
        return v

    return check


def integer(minimum: int | None = None) -> Checker:
    """An integer (not a bool), optionally >= minimum."""
    expected = "an integer" + (f" >= {minimum}" if minimum is not None else "")

    def check(where: _Where, key: str, value: Any) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise where.error(key, value, expected)
        if minimum is not None and value < minimum:
            raise where.error(key, value, expected)
        return int(value)

    return check


def choice(options: tuple[str, ...]) -> Checker:
    """One of a fixed set of strings."""
    expected = "one of " + ", ".join(f'"{o}"' for o in options)

    def check(where: _Where, key: str, value: Any) -> str:
        if not isinstance(value, str) or value not in options:
            raise where.error(key, value, expected)
        return value

    return check


def string(where: _Where, key: str, value: Any) -> str:
    """Any non-empty string."""
    if not isinstance(value, str) or not value.strip():
        raise where.error(key, value, "a non-empty string")
    return value


def boolean(where: _Where, key: str, value: Any) -> bool:
    """true or false."""
    if not isinstance(value, bool):
        raise where.error(key, value, "true or false")
    return value


def vector(size: int, unit: str = "m") -> Checker:
    """A list of ``size`` finite numbers."""
    expected = f"a list of {size} numbers ({unit})"

    def check(where: _Where, key: str, value: Any) -> list[float]:
        if not isinstance(value, list) or len(value) != size:
            raise where.error(key, value, expected)
        if not all(_is_number(v) and math.isfinite(float(v)) for v in value):
            raise where.error(key, value, expected)
        return [float(v) for v in value]

    return check


def vectors(size: int, unit: str = "m") -> Checker:
    """A non-empty list of lists of ``size`` numbers."""
    item = vector(size, unit)
    expected = f"a non-empty list of [{', '.join('x y z'.split()[:size])}] points ({unit})"

    def check(where: _Where, key: str, value: Any) -> list[list[float]]:
        if not isinstance(value, list) or not value:
            raise where.error(key, value, expected)
        return [item(where, f"{key}[{i}]", v) for i, v in enumerate(value)]

    return check


@dataclass(frozen=True)
class Key:
    """One key of a table: its checker, default (``REQUIRED`` if none) and whether it is an angle.

    An angle key is written in radians as ``key`` or in degrees as ``key_deg``; the checker sees the
    value in radians.
    """

    check: Checker
    default: Any = None
    required: bool = False
    angle: bool = False
    expected: str = ""


def _read_table(where: _Where, table: Any, keys: Mapping[str, Key]) -> dict[str, Any]:
    """Validate ``table`` against ``keys``: unknown keys, missing keys, bad values are errors."""
    if not isinstance(table, dict):
        raise ScenarioError(f"{where.file}: [{where.table}]: expected a table, got {table!r}")
    known = set(keys) | {f"{k}_deg" for k, spec in keys.items() if spec.angle}
    for k in table:
        if k not in known:
            raise where.error(k, table[k], f"no such key; known keys: {', '.join(sorted(known))}")
    out: dict[str, Any] = {}
    for name, spec in keys.items():
        deg = f"{name}_deg"
        if spec.angle and name in table and deg in table:
            raise where.error(deg, table[deg], f"either {name} (rad) or {deg} (deg), not both")
        if name in table:
            out[name] = spec.check(where, name, table[name])
        elif spec.angle and deg in table:
            value = table[deg]
            if not _is_number(value):
                raise where.error(deg, value, "a number (deg)")
            try:
                out[name] = spec.check(where, deg, math.radians(float(value)))
            except ScenarioError:
                raise where.error(deg, value, spec.expected or "a valid angle (deg)") from None
        elif spec.required:
            raise where.missing(name, spec.expected or "a value")
        else:
            out[name] = spec.default
    return out


# ----------------------------------------------------------------------------------------------
# dataclass tables ([arm], [arm.backbone], [environment])


def _dataclass_keys(cls: type) -> dict[str, Any]:
    """Field name -> default value (from a default instance, so derived defaults are resolved)."""
    instance = cls()
    return {f.name: getattr(instance, f.name) for f in dataclasses.fields(cls) if f.init}


def _angle_field(name: str) -> bool:
    return "angle" in name or "theta" in name or name.endswith("_rad")


def _to_field_value(where: _Where, key: str, value: Any, default: Any) -> Any:
    """Convert a TOML value to the type of the field's default (numbers, lists, nested lists)."""
    if isinstance(default, bool):
        return boolean(where, key, value)
    if isinstance(default, int):
        return integer()(where, key, value)
    if isinstance(default, float):
        return number()(where, key, value)
    if isinstance(default, str):
        return string(where, key, value)
    if isinstance(default, tuple) or default is None:
        if _is_number(value):
            return float(value)
        if isinstance(value, list) and all(_is_number(v) for v in value):
            return tuple(float(v) for v in value)
        if isinstance(value, list) and all(
            isinstance(r, list) and all(_is_number(v) for v in r) for r in value
        ):
            return tuple(tuple(float(v) for v in r) for r in value)
        raise where.error(key, value, "a number or a list of numbers")
    raise where.error(key, value, "a field that a scenario file can set (this one cannot)")


def _scale_deg(value: Any) -> Any:
    if isinstance(value, tuple):
        return tuple(_scale_deg(v) for v in value)
    return math.radians(value)


def _read_dataclass(
    where: _Where, table: Any, cls: type, skip: tuple[str, ...] = ()
) -> dict[str, Any]:
    """Validated keyword arguments for ``cls`` from a table of field overrides."""
    if not isinstance(table, dict):
        raise ScenarioError(f"{where.file}: [{where.table}]: expected a table, got {table!r}")
    defaults = _dataclass_keys(cls)
    kwargs: dict[str, Any] = {}
    for key, value in table.items():
        if key in skip:
            continue
        name = key
        deg = False
        if key not in defaults and key.endswith("_deg") and _angle_field(key[:-4]):
            name, deg = key[:-4], True
        if name not in defaults:
            known = sorted(
                [k for k in defaults if k not in skip]
                + [f"{k}_deg" for k in defaults if _angle_field(k)]
            )
            raise where.error(key, value, f"no such key; known keys: {', '.join(known)}")
        if name in kwargs:
            raise where.error(key, value, f"either {name} (rad) or {name}_deg (deg), not both")
        default = defaults[name]
        if dataclasses.is_dataclass(default):
            sub = where.sub(name)
            kwargs[name] = _construct(
                sub, type(default), _read_dataclass(sub, value, type(default))
            )
            continue
        converted = _to_field_value(where, key, value, default)
        kwargs[name] = _scale_deg(converted) if deg else converted
    return kwargs


def _construct(where: _Where, cls: type, kwargs: dict[str, Any]) -> Any:
    """Build the dataclass; its own validation errors gain the file and table."""
    try:
        return cls(**kwargs)
    except InputError as exc:
        raise ScenarioError(f"{where.file}: [{where.table}] {exc}") from None
    except (TypeError, ValueError) as exc:
        raise ScenarioError(f"{where.file}: [{where.table}] {exc}") from None


def _plain(value: Any) -> Any:
    """Dataclass / tuple values as JSON-able dicts and lists (None fields left out: TOML has no
    null, and an absent key means the default)."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {
            f.name: _plain(getattr(value, f.name))
            for f in dataclasses.fields(value)
            if f.init and getattr(value, f.name) is not None
        }
    if isinstance(value, tuple | list):
        return [_plain(v) for v in value]
    return value


def environment_class() -> type:
    """``softsim.mjcf.EnvironmentDesign`` (imported late: the MJCF package is optional here)."""
    from softsim.mjcf import EnvironmentDesign

    return EnvironmentDesign


# ----------------------------------------------------------------------------------------------
# settings tables


PHYSICS_KEYS: dict[str, Key] = {
    "gravity": Key(number(0.0, 100.0, unit="m/s^2"), 9.81),
    "placement": Key(choice(PLACEMENTS), "vertical"),
    "timestep": Key(number(1e-5, 0.01, exclusive_min=True, unit="s"), None),
    "integrator": Key(choice(INTEGRATORS), None),
    "actuator": Key(choice(ACTUATORS), "length"),
}

CONTROL_KEYS: dict[str, Key] = {
    "controller": Key(choice(CONTROLLERS), DEFAULT_CONTROLLER),
    "rate": Key(number(1.0, 2000.0, unit="Hz"), 50.0),
    "tip_gain": Key(number(0.0, 100.0, unit="1/s"), 4.0),
    "shape_gain": Key(number(0.0, 100.0, unit="1/s"), 2.0),
    "entry_gain": Key(number(0.0, 100.0, unit="1/s"), 4.0),
    "pretension": Key(number(0.0, 100.0, unit="N"), 1.0),
}

RUN_KEYS: dict[str, Key] = {
    "duration": Key(number(0.0, 3600.0, exclusive_min=True, unit="s"), None),
    "record_rate": Key(number(1.0, 2000.0, unit="Hz"), 50.0),
    "preroll": Key(number(0.0, 60.0, unit="s"), 1.0),
}

_TIME = number(0.0, 600.0, unit="s")
_TIME_POS = number(0.0, 600.0, exclusive_min=True, unit="s")
_LEN_POS = number(0.0, 100.0, exclusive_min=True, unit="m")

PLAN_KEYS: dict[str, dict[str, Key]] = {
    "targets": {
        "targets": Key(vectors(3), required=True, expected="a list of [x, y, z] targets (m)"),
        "move_time": Key(_TIME_POS, 2.0),
        "settle_time": Key(_TIME, 2.0),
        "start_hold": Key(_TIME, 0.2),
    },
    "line": {
        "start": Key(vector(3), required=True, expected="[x, y, z] (m)"),
        "end": Key(vector(3), required=True, expected="[x, y, z] (m)"),
        "samples": Key(integer(2), 51),
        "duration": Key(_TIME_POS, 4.0),
        "approach_time": Key(_TIME_POS, 2.0),
        "hold_time": Key(_TIME, 1.0),
        "settle_time": Key(_TIME, 1.5),
    },
    "arc": {
        "radius": Key(_LEN_POS, required=True, expected="a number > 0 (m)"),
        "height": Key(number(unit="m"), required=True, expected="a number (m)"),
        "azimuth_start": Key(number(-10.0, 10.0, unit="rad"), required=True, angle=True),
        "azimuth_end": Key(number(-10.0, 10.0, unit="rad"), required=True, angle=True),
        "center": Key(vector(2), [0.0, 0.0]),
        "samples": Key(integer(2), 51),
        "duration": Key(_TIME_POS, 4.0),
        "approach_time": Key(_TIME_POS, 2.0),
        "hold_time": Key(_TIME, 1.0),
        "settle_time": Key(_TIME, 1.5),
    },
    "traction": {
        "path": Key(lambda w, k, v: v, required=True, expected="a list of path pieces"),
        "method": Key(choice(TRACTION_METHODS), "clearance"),
        "du": Key(number(1e-4, 0.1, unit="m"), 0.005),
        "speed": Key(number(1e-3, 1.0, exclusive_min=True, unit="m/s"), 0.05),
        "settle_time": Key(_TIME, 2.0),
    },
}


def path_function(kind: str) -> Callable[..., Any]:
    """The ``softsim.paths`` constructor for a piece kind."""
    import softsim.paths as paths

    return getattr(paths, kind)


def _read_piece(where: _Where, index: int, piece: Any, key: str = "path") -> dict[str, Any]:
    """One path piece ``{kind = value}``: a length for ``straight``, else a table of arguments."""
    key = f"{key}[{index}]"
    expected = "a one-key table such as {straight = 0.1} or {arc = {radius = 0.35, angle_deg = 60}}"
    if not isinstance(piece, dict) or len(piece) != 1:
        raise where.error(key, piece, expected)
    ((kind, args),) = piece.items()
    if kind not in PATH_PIECES:
        raise where.error(key, piece, f"a piece kind among {', '.join(PATH_PIECES)}")
    if kind == "straight" and not isinstance(args, dict):
        return {"straight": {"length": _LEN_POS(where, f"{key}.straight", args)}}
    if not isinstance(args, dict):
        raise where.error(f"{key}.{kind}", args, "a table of the constructor's arguments")
    try:
        params = inspect.signature(path_function(kind)).parameters
    except ImportError as exc:
        raise ScenarioError(f"{where.file}: [{where.table}] {key}: softsim.paths: {exc}") from None
    names = [n for n, p in params.items() if p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)]
    out: dict[str, Any] = {}
    for arg, value in args.items():
        name = arg[:-4] if arg.endswith("_deg") and arg[:-4] in names else arg
        if name not in names:
            known = names + [f"{n}_deg" for n in names if _angle_field(n) or n == "angle"]
            raise where.error(f"{key}.{kind}.{arg}", value, f"one of {', '.join(known)}")
        if name in out:
            raise where.error(f"{key}.{kind}.{arg}", value, f"{name} or {name}_deg, not both")
        if isinstance(value, list):
            out[name] = (
                vectors(3)(where, f"{key}.{kind}.{arg}", value)
                if value and isinstance(value[0], list)
                else vector(len(value))(where, f"{key}.{kind}.{arg}", value)
            )
        elif isinstance(params[name].default, bool | str):
            kind_of = type(params[name].default)
            if not isinstance(value, kind_of):
                want = "true or false" if kind_of is bool else "a string"
                raise where.error(f"{key}.{kind}.{arg}", value, want)
            out[name] = value
        else:
            unit = "deg" if name != arg else "rad" if _angle_field(name) or name == "angle" else "m"
            v = number(unit=unit)(where, f"{key}.{kind}.{arg}", value)
            out[name] = math.radians(v) if name != arg else v
    missing = [
        n
        for n, p in params.items()
        if p.default is inspect.Parameter.empty
        and p.kind in (p.POSITIONAL_OR_KEYWORD, p.KEYWORD_ONLY)
        and n not in out
    ]
    if missing:
        raise where.missing(f"{key}.{kind}.{missing[0]}", f"the {kind} argument {missing[0]}")
    return {kind: out}


def build_path(pieces: list[dict[str, Any]]) -> Any:
    """A ``softsim.paths.Path`` from validated pieces (joined when there are several)."""
    import softsim.paths as paths

    built = [path_function(kind)(**args) for piece in pieces for kind, args in piece.items()]
    return built[0] if len(built) == 1 else paths.join(*built)


def _read_plan(where: _Where, table: Any, arm: ArmDesign) -> dict[str, Any]:
    if not isinstance(table, dict):
        raise ScenarioError(f"{where.file}: [plan]: expected a table, got {table!r}")
    if "kind" not in table:
        raise where.missing("kind", "one of " + ", ".join(f'"{k}"' for k in PLAN_KINDS))
    kind = choice(PLAN_KINDS)(where, "kind", table["kind"])
    rest = {k: v for k, v in table.items() if k != "kind"}
    out = _read_table(where, rest, PLAN_KEYS[kind])
    if kind == "traction":
        pieces = out["path"]
        if not isinstance(pieces, list) or not pieces:
            raise where.error("path", pieces, "a non-empty list of path pieces")
        out["path"] = [_read_piece(where, i, p) for i, p in enumerate(pieces)]
        try:
            build_path(out["path"]).check(arm)
        except InputError as exc:
            raise ScenarioError(f"{where.file}: [plan] path: {exc}") from None
    return {"kind": kind, **out}


# ----------------------------------------------------------------------------------------------
# the scenario


@dataclass(frozen=True)
class Scenario:
    """A validated scenario: the arm, its environment, the physics, the controller and the plan.

    ``plan`` holds the ``[plan]`` table with defaults filled in; :func:`softsim.plan.from_scenario`
    turns it into a :class:`softsim.plan.Plan`.
    """

    name: str
    description: str
    arm: ArmDesign
    environment: Any | None
    physics: dict[str, Any]
    control: dict[str, Any]
    run: dict[str, Any]
    plan: dict[str, Any]
    source: str = "<dict>"
    environment_table: dict[str, Any] = field(default_factory=dict)
    expect: dict[str, float] = field(default_factory=dict)

    @property
    def controller(self) -> str:
        """Name of the controller the scenario asks for."""
        return str(self.control["controller"])

    @property
    def free_space(self) -> bool:
        """True for plans that keep the slide locked (targets, line, arc)."""
        return self.plan["kind"] != "traction"

    def to_dict(self) -> dict[str, Any]:
        """The complete scenario as plain JSON values; :func:`from_dict` reads it back."""
        out: dict[str, Any] = {
            "name": self.name,
            "description": self.description,
            "arm": _plain(self.arm),
        }
        if self.environment is not None:
            env = {
                k: v
                for k, v in _plain(self.environment).items()
                if k in _env_settable() and v is not None
            }
            out["environment"] = {"enabled": True, **env, **_plain(self.environment_table)}
        out["physics"] = {k: v for k, v in self.physics.items() if v is not None}
        out["control"] = dict(self.control)
        out["run"] = {k: v for k, v in self.run.items() if v is not None}
        out["plan"] = _plain(self.plan)
        if self.expect:
            out["expect"] = dict(self.expect)
        return out

    def replace(self, **changes: Any) -> Scenario:
        """A copy with some tables' keys changed, e.g. ``replace(run={"duration": 2.0})``.

        The changed tables are merged with the current values and validated again.
        """
        data = self.to_dict()
        for table, values in changes.items():
            if table in ("name", "description"):
                data[table] = values
                continue
            if table == "plan" and "kind" in values and values["kind"] != data["plan"]["kind"]:
                data["plan"] = dict(values)
                continue
            data.setdefault(table, {})
            data[table] = {**data[table], **values}
        return from_dict(data, source=self.source)


ENV_SPECIAL = ("enabled", "pipe", "obstacles")
"""[environment] keys read by hand: the switch, the pipe (path pieces) and the box obstacles."""


def _env_settable() -> set[str]:
    try:
        cls = environment_class()
    except ImportError:
        return set()
    defaults = _dataclass_keys(cls)
    return {k for k, v in defaults.items() if _settable_default(v) and k not in ENV_SPECIAL}


def _settable_default(value: Any) -> bool:
    if isinstance(value, bool | int | float | str) or value is None:
        return True
    if isinstance(value, tuple):
        return all(_settable_default(v) for v in value)
    return dataclasses.is_dataclass(value)


TOP_LEVEL = (
    "name",
    "description",
    "arm",
    "environment",
    "physics",
    "control",
    "run",
    "plan",
    "expect",
)

EXPECT_KEYS: dict[str, str] = {
    "tip_error_final_mm": "max",
    "tip_error_rms_mm": "max",
    "tip_error_max_mm": "max",
    "shape_error_max_mm": "max",
    "shape_error_rms_mm": "max",
    "path_deviation_tip_max_mm": "max",
    "path_deviation_body_max_mm": "max",
    "nesf_penetration_max_mm": "max",
    "nesf_contacts": "max",
    "hole_rim_contacts": "max",
    "tendon_tension_max_N": "max",
    "hole_clearance_min_mm": "min",
}
"""The marks a scenario may set in ``[expect]``: report key -> whether it is an upper ("max") or a
lower ("min") bound. A run meets its marks when it completed and every bound holds."""


def _read_expect(where: _Where, table: Any) -> dict[str, float]:
    keys = {k: Key(number()) for k in EXPECT_KEYS}
    values = _read_table(where, table, keys)
    return {k: v for k, v in values.items() if v is not None}


def _read_environment(
    where: _Where, table: Any, plan: dict[str, Any]
) -> tuple[Any | None, dict[str, Any]]:
    """The EnvironmentDesign of an [environment] table (None if disabled) and its special keys.

    ``pipe``: a list of path pieces (the syntax of [plan] path), or false for no pipe; default the
    traction plan's path, or the environment's own default pipe for other plans. ``obstacles``: a
    list of tables ``{center = [..], half_size = [..], euler = [..]}`` (m, rad; ``euler_deg``).
    """
    if not isinstance(table, dict):
        raise ScenarioError(f"{where.file}: [environment]: expected a table, got {table!r}")
    if not boolean(where, "enabled", table.get("enabled", True)):
        return None, {}
    cls = environment_class()
    kwargs = _read_dataclass(where, table, cls, skip=ENV_SPECIAL)
    special: dict[str, Any] = {}
    if "pipe" in table:
        pipe = table["pipe"]
        if pipe is False:
            kwargs["pipe"] = None
            special["pipe"] = False
        elif isinstance(pipe, list) and pipe:
            pieces = [_read_piece(where, i, p, key="pipe") for i, p in enumerate(pipe)]
            try:
                kwargs["pipe"] = build_path(pieces)
            except InputError as exc:
                raise ScenarioError(f"{where.file}: [environment] pipe: {exc}") from None
            special["pipe"] = pieces
        else:
            raise where.error("pipe", pipe, "a list of path pieces, or false for no pipe")
    elif plan["kind"] == "traction":
        kwargs["pipe"] = build_path(plan["path"])
    if "obstacles" in table:
        obstacles = table["obstacles"]
        if not isinstance(obstacles, list):
            raise where.error("obstacles", obstacles, "a list of {center, half_size, euler} tables")
        from softsim.mjcf import Obstacle

        built = []
        for i, ob in enumerate(obstacles):
            w_ob = where.sub(f"obstacles[{i}]")
            built.append(_construct(w_ob, Obstacle, _read_dataclass(w_ob, ob, _ObstacleDefaults)))
        kwargs["obstacles"] = tuple(built)
        special["obstacles"] = [_plain(b) for b in built]
    return _construct(where, cls, kwargs), special


@dataclass(frozen=True)
class _ObstacleDefaults:
    """Field types of ``softsim.mjcf.Obstacle`` for the table reader (it has no defaults)."""

    center: tuple[float, float, float] = (0.0, 0.0, 0.0)
    half_size: tuple[float, float, float] = (0.01, 0.01, 0.01)
    euler: tuple[float, float, float] = (0.0, 0.0, 0.0)


def from_dict(data: Any, source: str = "<dict>", default_name: str | None = None) -> Scenario:
    """Validate a scenario given as a dict (the parsed TOML or :meth:`Scenario.to_dict`)."""
    top = _Where(source, "")
    if not isinstance(data, dict):
        raise ScenarioError(f"{source}: expected a table of scenario settings, got {data!r}")
    for key, value in data.items():
        if key not in TOP_LEVEL:
            raise ScenarioError(
                f"{source}: [] {key}: expected one of the keys {', '.join(TOP_LEVEL)}, "
                f"got {value!r}"
            )
    if "description" not in data:
        raise ScenarioError(f"{source}: [] description: missing (expected a one-line description)")
    description = string(_Where(source, ""), "description", data["description"]).strip()
    name = data.get("name", default_name or Path(source).stem)
    name = string(_Where(source, ""), "name", name)
    del top

    w_arm = _Where(source, "arm")
    arm_table = data.get("arm", {})
    arm_kwargs = _read_dataclass(w_arm, arm_table, ArmDesign)
    arm = _construct(w_arm, ArmDesign, arm_kwargs)

    plan = _read_plan(_Where(source, "plan"), data.get("plan", {}), arm)

    environment, env_table = None, {}
    if "environment" in data:
        environment, env_table = _read_environment(
            _Where(source, "environment"), data["environment"], plan
        )

    physics = _read_table(_Where(source, "physics"), data.get("physics", {}), PHYSICS_KEYS)
    control = _read_table(_Where(source, "control"), data.get("control", {}), CONTROL_KEYS)
    run = _read_table(_Where(source, "run"), data.get("run", {}), RUN_KEYS)
    return Scenario(
        name=name,
        description=description,
        arm=arm,
        environment=environment,
        physics=physics,
        control=control,
        run=run,
        plan=plan,
        source=source,
        environment_table=env_table,
        expect=_read_expect(_Where(source, "expect"), data.get("expect", {})),
    )


def resolve(name_or_path: str | Path) -> Path:
    """A scenario file from a path, or a bare name of a file in scenarios/ (without .toml)."""
    p = Path(name_or_path)
    if p.suffix == ".toml" or p.exists() or len(p.parts) > 1:
        if not p.is_file():
            raise ScenarioError(f"{p}: no such scenario file")
        return p
    candidate = SCENARIO_DIR / f"{p.name}.toml"
    if not candidate.is_file():
        known = ", ".join(sorted(f.stem for f in SCENARIO_DIR.glob("*.toml"))) or "none"
        raise ScenarioError(
            f"{name_or_path}: no such scenario (looked for {candidate}); known: {known}"
        )
    return candidate


def load(name_or_path: str | Path) -> Scenario:
    """Read and validate a scenario file (a path or a bare name of a shipped scenario)."""
    path = resolve(name_or_path)
    try:
        with path.open("rb") as fh:
            data = tomllib.load(fh)
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{path}: not valid TOML: {exc}") from None
    except OSError as exc:
        raise ScenarioError(f"{path}: cannot be read: {exc.strerror}") from None
    return from_dict(data, source=str(path), default_name=path.stem)


def shipped() -> list[Path]:
    """The scenario files shipped in ``scenarios/``, sorted by name."""
    return sorted(SCENARIO_DIR.glob("*.toml"))
