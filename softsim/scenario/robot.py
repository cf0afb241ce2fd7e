"""Robots as data: a robot file (TOML) gives an arm, how a recording drives it, and its gravity.

A robot file holds

* ``description`` (one line) and optionally ``name``;
* ``[arm]`` with its sub-tables ``[arm.backbone]`` and ``[arm.servos]``: the keys of a scenario's
  ``[arm]`` (:class:`softsim.design.ArmDesign`), per-segment lengths, per-segment or per-tendon
  servo stiffness and pretension, the cable, a disc mass given directly, the marker;
* ``[recording]`` (optional): the :class:`softsim.recording.ColumnMap` from a recording's servo
  columns to the tendons (``servos`` rows, ``unit``, ``sign``, ``tip_unit``);
* ``gravity`` (optional, m/s^2, the robot's base frame: z along the straight arm): ``[0, 0,
  -9.81]`` for an arm standing up, the default.

``robots/`` ships ``paper.toml`` (the paper's arm: :class:`ArmDesign`'s defaults) and
``ftdcr_v4.toml`` (the recorded robot of ``data/ftdcr_v4/``). A scenario names one with a
top-level ``robot = "NAME"`` (or a path); its own ``[arm]`` keys then override the robot's.
:func:`dumps` writes a robot back (a calibration's result).
"""

from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from softsim.checks.tables import (
    ScenarioError,
    Where,
    construct,
    plain,
    read_dataclass,
    string,
)
from softsim.design import ArmDesign
from softsim.recording import ColumnMap, RecordingError
from softsim.scenario.tomlfile import read_toml, resolve_file

ROBOT_DIR = Path(__file__).resolve().parent.parent.parent / "robots"
"""Where the shipped robot files live (``robots/`` at the project root)."""

ROBOT_KEYS = ("name", "description", "arm", "recording", "gravity")
DEFAULT_GRAVITY = (0.0, 0.0, -9.81)
"""Gravity of a robot file without ``gravity``: the arm stands up in its base frame."""


@dataclass(frozen=True)
class Robot:
    """A robot read from its file: the arm, its recording map, its gravity and where it came
    from."""

    name: str
    description: str
    arm: ArmDesign
    recording: ColumnMap | None = None
    gravity: tuple[float, float, float] = DEFAULT_GRAVITY
    source: str = "<dict>"

    def arm_table(self) -> dict[str, Any]:
        """The ``[arm]`` table (every field, defaults resolved) as a scenario would write it."""
        return plain(self.arm)


def resolve(name_or_path: str | Path) -> Path:
    """A robot file from a path, or the bare name of one in ``robots/`` (without .toml)."""
    return resolve_file(name_or_path, ROBOT_DIR, "robot")


def load(name_or_path: str | Path) -> Robot:
    """Read and validate a robot file (a path or the name of a shipped one)."""
    path = resolve(name_or_path)
    return from_dict(read_toml(path), source=str(path), default_name=path.stem)


def shipped() -> list[Path]:
    """The robot files shipped in ``robots/``, sorted by name."""
    return sorted(ROBOT_DIR.glob("*.toml"))


def from_dict(
    data: object,
    source: str = "<dict>",
    default_name: str | None = None,
    arm_base: dict[str, Any] | None = None,
) -> Robot:
    """Validate a robot given as a dict (a parsed robot file)."""
    if not isinstance(data, dict):
        raise ScenarioError(f"{source}: expected a table of robot settings, got {data!r}")
    for key, value in data.items():
        if key not in ROBOT_KEYS:
            raise ScenarioError(
                f"{source}: [] {key}: expected one of the keys {', '.join(ROBOT_KEYS)}, got "
                f"{value!r}"
            )
    top = Where(source, "")
    if "description" not in data:
        raise ScenarioError(f"{source}: [] description: missing (expected a one-line description)")
    description = string(top, "description", data["description"]).strip()
    name = string(top, "name", data.get("name", default_name or Path(source).stem))
    w_arm = Where(source, "arm")
    table = merge(arm_base or {}, data.get("arm", {}))
    arm = construct(w_arm, ArmDesign, read_dataclass(w_arm, table, ArmDesign))
    recording = None
    if "recording" in data:
        recording = read_column_map(Where(source, "recording"), data["recording"], arm)
    gravity = DEFAULT_GRAVITY
    if "gravity" in data:
        g = data["gravity"]
        ok = isinstance(g, list) and len(g) == 3
        ok = ok and all(isinstance(v, int | float) and not isinstance(v, bool) for v in g)
        if not ok or not all(math.isfinite(float(v)) and abs(float(v)) <= 100.0 for v in g):
            raise top.error("gravity", g, "3 numbers in m/s^2, each within +-100")
        gravity = tuple(float(v) for v in g)  # type: ignore[assignment]
    return Robot(name, description, arm, recording, gravity, source)


def read_column_map(where: Where, table: object, arm: ArmDesign) -> ColumnMap:
    """A ``[recording]`` table as a :class:`ColumnMap` checked against the arm's tendons."""
    if not isinstance(table, dict):
        raise where.not_a_table(table)
    known = {f.name for f in dataclasses.fields(ColumnMap)}
    for key, value in table.items():
        if key not in known:
            raise where.error(key, value, f"no such key; known keys: {', '.join(sorted(known))}")
    if "servos" not in table:
        raise ScenarioError(
            f"{where.file}: [{where.table}] servos: missing (expected {arm.n_segments} rows of "
            f"{arm.tendons_per_segment} servo ids)"
        )
    try:
        cmap = ColumnMap(**table)
        cmap.check(arm.n_segments, arm.tendons_per_segment)
    except RecordingError as exc:
        raise ScenarioError(f"{where.file}: [{where.table}] {exc}") from None
    return cmap


def merge(base: dict[str, Any], over: object) -> object:
    """``over`` on top of ``base``, sub-tables merged key by key (a non-table replaces; a key
    given in radians replaces its ``_deg`` twin and the other way round)."""
    if not isinstance(over, dict) or not isinstance(base, dict):
        return over
    out = dict(base)
    for key, value in over.items():
        twin = key[:-4] if key.endswith("_deg") else f"{key}_deg"
        if twin not in over:  # both in one table stays an error for the reader
            out.pop(twin, None)
        out[key] = merge(base.get(key, {}), value) if isinstance(value, dict) else value
    return out


def _toml_value(value: object) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int | float):
        return repr(float(value)) if isinstance(value, float) else str(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, list | tuple):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise TypeError(f"cannot write {value!r} as a TOML value")


def dumps(robot: Robot, header: str = "") -> str:
    """The robot as a robot file (every field written, so it reads back to the same robot)."""
    lines = [f"# {line}" if line else "#" for line in header.splitlines()]
    lines += [
        f"name = {_toml_value(robot.name)}",
        f"description = {_toml_value(robot.description)}",
    ]
    lines.append(f"gravity = {_toml_value(list(robot.gravity))}")

    def table(name: str, body: dict[str, Any]) -> None:
        flat = {k: v for k, v in body.items() if not isinstance(v, dict)}
        lines.append("")
        lines.append(f"[{name}]")
        lines.extend(f"{k} = {_toml_value(v)}" for k, v in flat.items())
        for k, v in body.items():
            if isinstance(v, dict):
                table(f"{name}.{k}", v)

    table("arm", robot.arm_table())
    if robot.recording is not None:
        table("recording", plain(robot.recording))
    return "\n".join(lines) + "\n"
