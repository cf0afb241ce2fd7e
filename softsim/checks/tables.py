"""The scenario file's schema language: value checkers, keyed fields and the table reader.

A settings table is a frozen dataclass whose fields carry their checker in their metadata
(:func:`key`); :func:`read_table` validates a TOML table against it and builds the instance. Every
error names the file, the table, the key, the bad value and what was expected, in one line.
Dataclasses that are not tables of this kind (:class:`softsim.design.ArmDesign`, the NESF's
``EnvironmentDesign``) are read by :func:`read_dataclass`, which takes the field types from a
default instance and leaves the values' checks to the class itself.

A value read from a file is typed ``object`` until a checker has narrowed it (it may be anything
TOML holds); ``Any`` is left for what the checked result may be (a field of any dataclass).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping
from dataclasses import MISSING, dataclass
from typing import Any, TypeVar

from softsim.errors import InputError


class ScenarioError(InputError):
    """A scenario file is malformed: the message names file, table, key, value and expectation.

    ``detail``: a longer account the CLI prints only with ``--verbose`` (the postures an IK
    refusal tried), or None.
    """

    detail: str | None = None


@dataclass(frozen=True)
class Where:
    """Location of a value for error messages: file and table (``[plan]``, ``[arm.backbone]``)."""

    file: str
    table: str

    def error(self, key: str, value: object, expected: str) -> ScenarioError:
        """``file: [table] key: expected ..., got value``."""
        return ScenarioError(
            f"{self.file}: [{self.table}] {key}: expected {expected}, got {value!r}"
        )

    def missing(self, key: str, expected: str) -> ScenarioError:
        """``file: [table] key: missing (expected ...)``."""
        return ScenarioError(f"{self.file}: [{self.table}] {key}: missing (expected {expected})")

    def sub(self, name: str) -> Where:
        """The location of a nested table."""
        return Where(self.file, f"{self.table}.{name}" if self.table else name)

    def not_a_table(self, table: object) -> ScenarioError:
        """``file: [table]: expected a table, got ...``."""
        return ScenarioError(f"{self.file}: [{self.table}]: expected a table, got {table!r}")


Checker = Callable[[Where, str, object], Any]
"""``check(where, key, value) -> value``: the converted value, or a :class:`ScenarioError`."""


def is_number(value: object) -> bool:
    """An int or a float, not a bool (TOML's true is no number)."""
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

    def check(where: Where, key: str, value: object) -> float:
        if not is_number(value) or not math.isfinite(float(value)):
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

    def check(where: Where, key: str, value: object) -> int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise where.error(key, value, expected)
        if minimum is not None and value < minimum:
            raise where.error(key, value, expected)
        return int(value)

    return check


def choice(options: tuple[str, ...]) -> Checker:
    """One of a fixed set of strings."""
    expected = "one of " + ", ".join(f'"{o}"' for o in options)

    def check(where: Where, key: str, value: object) -> str:
        if not isinstance(value, str) or value not in options:
            raise where.error(key, value, expected)
        return value

    return check


def string(where: Where, key: str, value: object) -> str:
    """Any non-empty string."""
    if not isinstance(value, str) or not value.strip():
        raise where.error(key, value, "a non-empty string")
    return value


def boolean(where: Where, key: str, value: object) -> bool:
    """true or false."""
    if not isinstance(value, bool):
        raise where.error(key, value, "true or false")
    return value


def vector(size: int, unit: str = "m") -> Checker:
    """A list of ``size`` finite numbers, as a tuple of floats."""
    expected = f"a list of {size} numbers ({unit})"

    def check(where: Where, key: str, value: object) -> tuple[float, ...]:
        if not isinstance(value, list | tuple) or len(value) != size:
            raise where.error(key, value, expected)
        if not all(is_number(v) and math.isfinite(float(v)) for v in value):
            raise where.error(key, value, expected)
        return tuple(float(v) for v in value)

    return check


def vectors(size: int, unit: str = "m") -> Checker:
    """A non-empty list of lists of ``size`` numbers, as a tuple of tuples."""
    item = vector(size, unit)
    expected = f"a non-empty list of [{', '.join('x y z'.split()[:size])}] points ({unit})"

    def check(where: Where, key: str, value: object) -> tuple[tuple[float, ...], ...]:
        if not isinstance(value, list | tuple) or not value:
            raise where.error(key, value, expected)
        return tuple(item(where, f"{key}[{i}]", v) for i, v in enumerate(value))

    return check


def key(
    check: Checker,
    default: object = MISSING,
    *,
    angle: bool = False,
    expected: str = "",
) -> Any:  # noqa: ANN401 (a dataclass field stands for a value of its field's type)
    """A dataclass field that is a key of a scenario table.

    No ``default`` makes the key required (``expected`` then says what a missing key should have
    been). An ``angle`` key is written in radians as ``key`` or in degrees as ``key_deg``; the
    checker sees the value in radians.
    """
    meta = {"check": check, "angle": angle, "expected": expected}
    if default is MISSING:
        return dataclasses.field(metadata=meta)
    return dataclasses.field(default=default, metadata=meta)


T = TypeVar("T")


def table_keys(cls: type) -> dict[str, dataclasses.Field[Any]]:
    """The keyed fields (:func:`key`) of a table class, in order."""
    return {f.name: f for f in dataclasses.fields(cls) if "check" in f.metadata}


def read_table(where: Where, table: object, cls: type[T], **fixed: Any) -> T:
    """Validate ``table`` against the keyed fields of ``cls`` and build it.

    Unknown keys, missing required keys and bad values are errors; ``fixed`` are further
    constructor arguments that are not keys (a plan's ``kind``).
    """
    if not isinstance(table, dict):
        raise where.not_a_table(table)
    keys = table_keys(cls)
    known = set(keys) | {f"{k}_deg" for k, f in keys.items() if f.metadata["angle"]}
    for k in table:
        if k not in known:
            raise where.error(k, table[k], f"no such key; known keys: {', '.join(sorted(known))}")
    out: dict[str, Any] = {}
    for name, f in keys.items():
        check: Checker = f.metadata["check"]
        angle: bool = f.metadata["angle"]
        expected: str = f.metadata["expected"]
        deg = f"{name}_deg"
        if angle and name in table and deg in table:
            raise where.error(deg, table[deg], f"either {name} (rad) or {deg} (deg), not both")
        if name in table:
            out[name] = check(where, name, table[name])
        elif angle and deg in table:
            value = table[deg]
            if not is_number(value):
                raise where.error(deg, value, "a number (deg)")
            try:
                out[name] = check(where, deg, math.radians(float(value)))
            except ScenarioError:
                raise where.error(deg, value, expected or "a valid angle (deg)") from None
        elif f.default is MISSING:
            raise where.missing(name, expected or "a value")
    return cls(**fixed, **out)


# ----------------------------------------------------------------------------------------------
# dataclasses with their own checks ([arm], [arm.backbone], [environment], obstacles)


def dataclass_defaults(cls: type) -> dict[str, Any]:
    """Field name -> default value (from a default instance, so derived defaults are resolved)."""
    instance = cls()
    return {f.name: getattr(instance, f.name) for f in dataclasses.fields(cls) if f.init}


def angle_field(name: str) -> bool:
    """Whether a field name is an angle (so that ``name_deg`` may set it in degrees)."""
    return "angle" in name or "theta" in name or name.endswith("_rad")


def _optional_int(cls: type, name: str) -> bool:
    """Whether a field defaulting to None is an ``int | None`` (``hole_pieces``): its value must
    stay an integer, not become a float."""
    for f in dataclasses.fields(cls):
        if f.name == name:
            hint = f.type if isinstance(f.type, str) else getattr(f.type, "__name__", "")
            return hint.replace(" ", "") in ("int|None", "None|int", "Optional[int]")
    return False


def _to_field_value(
    where: Where, key_name: str, value: object, default: object, integral: bool = False
) -> object:
    """Convert a TOML value to the type of the field's default (numbers, lists, nested lists);
    ``integral``: a field without a default value that takes an integer."""
    if integral and default is None:
        return integer()(where, key_name, value)
    if isinstance(default, bool):
        return boolean(where, key_name, value)
    if isinstance(default, int):
        return integer()(where, key_name, value)
    if isinstance(default, float):
        return number()(where, key_name, value)
    if isinstance(default, str):
        return string(where, key_name, value)
    if isinstance(default, tuple) or default is None:
        if is_number(value):
            return float(value)
        if isinstance(value, list) and all(is_number(v) for v in value):
            return tuple(float(v) for v in value)
        if isinstance(value, list) and all(
            isinstance(r, list) and all(is_number(v) for v in r) for r in value
        ):
            return tuple(tuple(float(v) for v in r) for r in value)
        raise where.error(key_name, value, "a number or a list of numbers")
    raise where.error(key_name, value, "a field that a scenario file can set (this one cannot)")


def _scale_deg(value: object) -> float | tuple[object, ...]:
    if isinstance(value, tuple):
        return tuple(_scale_deg(v) for v in value)
    return math.radians(value)


def read_dataclass(
    where: Where,
    table: object,
    cls: type,
    skip: tuple[str, ...] = (),
    defaults: Mapping[str, Any] | None = None,
) -> dict[str, Any]:
    """Validated keyword arguments for ``cls`` from a table of field overrides.

    ``defaults`` (field -> default value) gives the field types where ``cls()`` cannot be built.
    """
    if not isinstance(table, dict):
        raise where.not_a_table(table)
    defaults = dataclass_defaults(cls) if defaults is None else defaults
    kwargs: dict[str, Any] = {}
    for name_in_file, value in table.items():
        if name_in_file in skip:
            continue
        name = name_in_file
        deg = False
        if name not in defaults and name.endswith("_deg") and angle_field(name[:-4]):
            name, deg = name[:-4], True
        if name not in defaults:
            known = sorted(
                [k for k in defaults if k not in skip]
                + [f"{k}_deg" for k in defaults if angle_field(k)]
            )
            raise where.error(name_in_file, value, f"no such key; known keys: {', '.join(known)}")
        if name in kwargs:
            raise where.error(
                name_in_file, value, f"either {name} (rad) or {name}_deg (deg), not both"
            )
        default = defaults[name]
        if dataclasses.is_dataclass(default):
            sub = where.sub(name)
            kwargs[name] = construct(sub, type(default), read_dataclass(sub, value, type(default)))
            continue
        integral = default is None and _optional_int(cls, name)
        converted = _to_field_value(where, name_in_file, value, default, integral)
        kwargs[name] = _scale_deg(converted) if deg else converted
    return kwargs


def construct(where: Where, cls: type[T], kwargs: dict[str, Any]) -> T:
    """Build the dataclass; its own validation errors gain the file and table."""
    try:
        return cls(**kwargs)
    except (InputError, TypeError, ValueError) as exc:
        raise ScenarioError(f"{where.file}: [{where.table}] {exc}") from None


def plain(value: object) -> object:
    """Dataclass / tuple values as JSON-able dicts and lists (None fields left out: TOML has no
    null, and an absent key means the default)."""
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return {
            f.name: plain(getattr(value, f.name))
            for f in dataclasses.fields(value)
            if f.init and getattr(value, f.name) is not None
        }
    if isinstance(value, tuple | list):
        return [plain(v) for v in value]
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}
    return value
