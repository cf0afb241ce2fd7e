"""The :class:`Scenario` and its loader: TOML or dict -> validated, typed tables, and back.

:func:`from_dict` checks every table once (unknown keys are errors, every error names the file,
the table, the key, the bad value and what was expected); :meth:`Scenario.to_dict` gives the
complete, resolved scenario (defaults filled in) as plain JSON values, which :func:`from_dict`
reads back to the same scenario (a trajectory file stores it so a renderer can rebuild the scene;
a sweep hashes it).
"""

from __future__ import annotations

import dataclasses
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from softsim.checks import limits
from softsim.checks.tables import (
    ScenarioError,
    Where,
    boolean,
    construct,
    dataclass_defaults,
    key,
    number,
    plain,
    read_dataclass,
    read_table,
    string,
)
from softsim.design import ArmDesign, EnvironmentDesign
from softsim.errors import InputError
from softsim.obstacles import SHAPES, ObstacleShape
from softsim.recording import ColumnMap
from softsim.registry import PluginError
from softsim.scenario import combinations
from softsim.scenario import robot as robot_module
from softsim.scenario.tables import (
    ControlTable,
    PhysicsTable,
    PlanTable,
    RunTable,
    TractionPlan,
    build_path,
    read_pieces,
    read_plan,
)
from softsim.scenario.tomlfile import read_toml, resolve_file

SCENARIO_DIR = Path(__file__).resolve().parent.parent.parent / "scenarios"
"""Where the shipped scenario files live (``scenarios/`` at the project root)."""

TOP_LEVEL = (
    "name",
    "description",
    "robot",
    "recording",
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
    "tip_rmse_mm": "max",
    "tip_rmse_registered_mm": "max",
}
"""The marks a scenario may set in ``[expect]``: report key -> whether it is an upper ("max") or a
lower ("min") bound. A run meets its marks when it completed and every bound holds."""

NAME_PATTERN = re.compile(r"[^/\\\x00-\x1f.][^/\\\x00-\x1f]*")
"""A scenario's ``name``: it names the output folder ``results/<name>/``, so it is one folder
name (no path separator, no control character, no leading dot: never ``..``)."""


ENV_SPECIAL = ("enabled", "pipe", "obstacles")
"""[environment] keys read by hand: the switch, the pipe (path pieces) and the obstacles."""


@dataclass(frozen=True)
class Scenario:
    """A validated scenario: the arm, its environment, the physics, the controller and the plan.

    ``plan`` is the ``[plan]`` table of its kind (:data:`softsim.scenario.PlanTable`);
    :func:`softsim.pipeline.from_scenario` turns it into a :class:`softsim.plan.Plan`.
    ``environment_table`` keeps the hand-read ``[environment]`` keys (the pipe's pieces, the
    obstacles) as written, for :meth:`to_dict`; ``expect`` maps report keys to their marks.
    """

    name: str
    description: str
    arm: ArmDesign
    environment: EnvironmentDesign | None
    physics: PhysicsTable
    control: ControlTable
    run: RunTable
    plan: PlanTable
    source: str = "<dict>"
    environment_table: dict[str, Any] = field(default_factory=dict)
    expect: dict[str, float] = field(default_factory=dict)
    robot: str | None = None
    """The robot file the arm started from (``robot = ...``), as written."""
    recording: ColumnMap | None = None
    """How a recording's columns drive the tendons: the robot's ``[recording]`` table with the
    scenario's own ``[recording]`` keys over it."""
    gravity_base: tuple[float, float, float] | None = None
    """The robot's gravity in its base frame (m/s^2) where a robot file gives it."""

    @property
    def controller(self) -> str:
        """Name of the controller the scenario asks for."""
        return self.control.controller

    @property
    def free_space(self) -> bool:
        """True for plans that keep the slide locked (targets, line, arc)."""
        return self.plan.kind != "traction"

    def to_dict(self) -> dict[str, Any]:
        """The complete scenario as plain JSON values; :func:`from_dict` reads it back."""
        out: dict[str, Any] = {
            "name": self.name,
            "description": self.description,
        }
        if self.robot is not None:
            out["robot"] = self.robot
        if self.recording is not None:
            out["recording"] = plain(self.recording)
        out["arm"] = plain(self.arm)
        if self.environment is not None:
            settable = _env_settable()
            env = {
                k: v for k, v in plain(self.environment).items() if k in settable and v is not None
            }
            out["environment"] = {"enabled": True, **env, **plain(self.environment_table)}
        out["physics"] = self.physics.to_dict()
        out["control"] = self.control.to_dict()
        out["run"] = self.run.to_dict()
        out["plan"] = self.plan.to_dict()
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


def _settable_default(value: object) -> bool:
    if isinstance(value, bool | int | float | str) or value is None:
        return True
    if isinstance(value, tuple):
        return all(_settable_default(v) for v in value)
    return dataclasses.is_dataclass(value)


def _env_settable() -> set[str]:
    """The EnvironmentDesign fields a file may set directly (not the hand-read special keys)."""
    defaults = dataclass_defaults(EnvironmentDesign)
    return {k for k, v in defaults.items() if _settable_default(v) and k not in ENV_SPECIAL}


_EXPECT = dataclasses.make_dataclass(
    "ExpectTable",
    [(name, float | None, key(number(), None)) for name in EXPECT_KEYS],
    frozen=True,
    kw_only=True,
)
"""``[expect]`` as a table class: one optional number per mark of :data:`EXPECT_KEYS`."""


def _read_expect(
    where: Where, table: object, arm: ArmDesign, environment: EnvironmentDesign | None
) -> dict[str, float]:
    """The marks, each one a run can meet: an upper bound is >= 0 (every metric is), the hole
    clearance's lower bound at most what a centred arm leaves (hole radius - outer radius)."""
    values = read_table(where, table, _EXPECT)
    marks = {k: getattr(values, k) for k in EXPECT_KEYS if getattr(values, k) is not None}
    for k, limit in marks.items():
        if EXPECT_KEYS[k] == "max" and limit < 0.0:
            raise where.error(k, limit, "an upper bound >= 0 (the metric is never negative)")
    most = None if environment is None else (environment.hole_radius - arm.outer_radius) * 1e3
    clearance = marks.get("hole_clearance_min_mm")
    if clearance is not None and most is not None and clearance > most:
        raise where.error(
            "hole_clearance_min_mm",
            clearance,
            f"a lower bound <= {most:.6g} mm (a centred arm's clearance: hole radius - "
            "[arm] outer_radius)",
        )
    return marks


def _read_environment(
    where: Where, table: object, plan: PlanTable
) -> tuple[EnvironmentDesign | None, dict[str, Any]]:
    """The EnvironmentDesign of an [environment] table (None if disabled) and its special keys.

    ``pipe``: a list of path pieces (the syntax of [plan] path), or false for no pipe; default the
    traction plan's path, or the environment's own default pipe for other plans. ``obstacles``: a
    list of tables, each a ``shape`` (:mod:`softsim.obstacles`; default ``"box"``: ``center``,
    ``half_size``, ``euler`` in m and rad, or ``euler_deg``) and that shape's fields.
    """
    if not isinstance(table, dict):
        raise ScenarioError(f"{where.file}: [environment]: expected a table, got {table!r}")
    if not boolean(where, "enabled", table.get("enabled", True)):
        return None, {}
    kwargs = read_dataclass(where, table, EnvironmentDesign, skip=ENV_SPECIAL)
    special: dict[str, Any] = {}
    if "pipe" in table:
        pipe = table["pipe"]
        if pipe is False:
            kwargs["pipe"] = None
            special["pipe"] = False
        elif isinstance(pipe, list) and pipe:
            pieces = read_pieces(where, pipe, "pipe")
            try:
                kwargs["pipe"] = build_path(pieces)
            except InputError as exc:
                raise ScenarioError(f"{where.file}: [environment] pipe: {exc}") from None
            special["pipe"] = [piece.to_dict() for piece in pieces]
        else:
            raise where.error("pipe", pipe, "a list of path pieces, or false for no pipe")
    elif isinstance(plan, TractionPlan):
        kwargs["pipe"] = plan.build_path()
    if "obstacles" in table:
        obstacles = table["obstacles"]
        if not isinstance(obstacles, list):
            raise where.error("obstacles", obstacles, "a list of obstacle tables")
        built, written = [], []
        for i, ob in enumerate(obstacles):
            shape, obstacle = _read_obstacle(where.sub(f"obstacles[{i}]"), ob)
            built.append(obstacle)
            written.append(
                plain(obstacle) if shape == "box" else {"shape": shape, **plain(obstacle)}
            )
        kwargs["obstacles"] = tuple(built)
        special["obstacles"] = written
    return construct(where, EnvironmentDesign, kwargs), special


def _read_obstacle(where: Where, table: object) -> tuple[str, ObstacleShape]:
    """One ``[[environment.obstacles]]`` table: its ``shape`` (default ``"box"``; a registered
    name or a user's ``"module:Class"``, imported beside the scenario file) and that shape's
    fields, read as the types of its ``example``."""
    if not isinstance(table, dict):
        raise where.not_a_table(table)
    shape = table.get("shape", "box")
    if not SHAPES.accepts(shape):
        raise where.error("shape", shape, SHAPES.expected())
    source = Path(where.file)
    search = [source.parent.resolve()] if source.is_file() else []
    try:
        cls = SHAPES.get(shape, [*search, Path.cwd()])
    except PluginError as exc:
        error = ScenarioError(f"{where.file}: [{where.table}] shape: {exc}")
        error.detail = exc.detail
        raise error from None
    fields = {k: v for k, v in table.items() if k != "shape"}
    args = read_dataclass(where, fields, cls, defaults=cls.example)
    return shape, construct(where, cls, args)


def from_dict(data: object, source: str = "<dict>", default_name: str | None = None) -> Scenario:
    """Validate a scenario given as a dict (the parsed TOML or :meth:`Scenario.to_dict`)."""
    if not isinstance(data, dict):
        raise ScenarioError(f"{source}: expected a table of scenario settings, got {data!r}")
    for name_in_file, value in data.items():
        if name_in_file not in TOP_LEVEL:
            raise ScenarioError(
                f"{source}: [] {name_in_file}: expected one of the keys {', '.join(TOP_LEVEL)}, "
                f"got {value!r}"
            )
    top = Where(source, "")
    if "description" not in data:
        raise ScenarioError(f"{source}: [] description: missing (expected a one-line description)")
    description = string(top, "description", data["description"]).strip()
    name = string(top, "name", data.get("name", default_name or Path(source).stem))
    if not NAME_PATTERN.fullmatch(name):
        raise top.error(
            "name",
            name,
            "one folder name (no / or \\, no leading dot): it names the output folder "
            "results/<name>/",
        )

    w_arm = Where(source, "arm")
    robot_name, robot_data = None, {}
    if "robot" in data:
        robot_name = string(top, "robot", data["robot"])
        robot_data = _robot_file(top, source, robot_name)
    arm_table = robot_module.merge(robot_data.get("arm", {}), data.get("arm", {}))
    arm = construct(w_arm, ArmDesign, read_dataclass(w_arm, arm_table, ArmDesign))
    recording = None
    map_table = robot_module.merge(robot_data.get("recording", {}), data.get("recording", {}))
    if map_table:
        recording = robot_module.read_column_map(Where(source, "recording"), map_table, arm)
    gravity_base = None
    if robot_data:
        gravity_base = robot_module.from_dict(robot_data, source=robot_name).gravity
    plan = read_plan(Where(source, "plan"), data.get("plan", {}), arm)
    environment, env_table = None, {}
    if "environment" in data:
        environment, env_table = _read_environment(
            Where(source, "environment"), data["environment"], plan
        )
    scenario = Scenario(
        name=name,
        description=description,
        arm=arm,
        environment=environment,
        physics=read_table(Where(source, "physics"), data.get("physics", {}), PhysicsTable),
        control=read_table(Where(source, "control"), data.get("control", {}), ControlTable),
        run=read_table(Where(source, "run"), data.get("run", {}), RunTable),
        plan=plan,
        source=source,
        environment_table=env_table,
        expect=_read_expect(Where(source, "expect"), data.get("expect", {}), arm, environment),
        robot=robot_name,
        recording=recording,
        gravity_base=gravity_base,
    )
    if scenario.plan.kind == "replay" and recording is None:
        raise ScenarioError(
            f'{source}: [plan] kind = "replay": needs a column map ([recording] servos, in '
            "the scenario or its robot file)"
        )
    check_limits(scenario)
    combinations.check(scenario)
    return scenario


def _robot_file(top: Where, source: str, name: str) -> dict[str, Any]:
    """A scenario's robot file as parsed TOML: a shipped name, a path from the scenario's folder,
    or one from the current folder."""
    here = Path(source).parent / name
    path = here if here.suffix == ".toml" and here.is_file() else robot_module.resolve(name)
    data = read_toml(path)
    robot_module.from_dict(data, source=str(path))  # the robot file is valid on its own
    return data


def check_limits(scenario: Scenario, duration: float | None = None, key: str = "") -> None:
    """The size limits of :mod:`softsim.checks.limits` for a scenario (and a run ``duration`` given
    elsewhere, ``key`` naming where: ``--duration``)."""
    source = scenario.source
    limits.check_arm(source, scenario.arm)
    if scenario.environment is not None:
        limits.check_environment(source, scenario.environment)
    plan = scenario.plan
    length = float(plan.build_path().length) if isinstance(plan, TractionPlan) else 0.0
    limits.check_plan(source, plan, length)
    if duration is None:
        duration = scenario.run.duration
        key = "[run] duration"
        if duration is None:
            duration, key = limits.plan_length(plan, length), f"[plan] {plan.kind}"
    limits.check_run(source, scenario.run, scenario.physics, duration, key=key)


def resolve(name_or_path: str | Path) -> Path:
    """A scenario file from a path, or a bare name of a file in scenarios/ (without .toml)."""
    return resolve_file(name_or_path, SCENARIO_DIR, "scenario")


def load(name_or_path: str | Path) -> Scenario:
    """Read and validate a scenario file (a path or a bare name of a shipped scenario)."""
    path = resolve(name_or_path)
    data = read_toml(path)
    try:
        return from_dict(data, source=str(path), default_name=path.stem)
    except RecursionError:
        raise ScenarioError(f"{path}: values nested too deeply to check") from None


def shipped() -> list[Path]:
    """The scenario files shipped in ``scenarios/``, sorted by name."""
    return sorted(SCENARIO_DIR.glob("*.toml"))
