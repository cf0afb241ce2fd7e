"""Swept parameters: keys (dotted scenario keys and their aliases), TOML values, variant names.

A parameter is ``KEY=V1,V2,...``: a key of the scenario file with dots for its tables (or a short
alias, :data:`ALIASES`, or a ``perturb.*`` key of :mod:`softsim.sim.perturb`) and a list of TOML
values. :func:`set_key` writes one value into a parsed scenario; :func:`variant_name` names the
folder of one combination of values.
"""

from __future__ import annotations

import hashlib
import json
import re
import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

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

NAME_LIMIT = 120
"""Longest variant folder name; longer names are cut and end in a hash of the full name."""


class SweepError(InputError):
    """A sweep is malformed (a key, a value, a sweep file); the message names what and where."""


@dataclass(frozen=True)
class Param:
    """One swept key and its values (TOML values: numbers, strings, booleans, lists)."""

    key: str
    values: tuple[object, ...]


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


def parse_value(text: str, key: str = "value") -> object:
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


def make_param(key: str, values: Sequence[object]) -> Param:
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


def set_key(data: dict[str, Any], key: str, value: object) -> None:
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


def format_value(value: object) -> str:
    """A value as it appears in folder names and tables (TOML-like, compact)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, str):
        return value
    return json.dumps(value, separators=(",", ":"))


def variant_name(params: Mapping[str, object]) -> str:
    """A stable, readable folder name: ``key=value`` pairs joined by ``__``.

    Characters other than letters, digits and ``. + - =`` become ``_``; a name longer than
    :data:`NAME_LIMIT` is cut and ends in 10 hex digits of the full name's SHA-256.
    """
    if not params:
        return "nominal"
    raw = "__".join(f"{k}={format_value(v)}" for k, v in params.items())
    name = re.sub(r"[^A-Za-z0-9_.+=\-]+", "_", raw).strip("_")
    if len(name) > NAME_LIMIT:
        digest = hashlib.sha256(raw.encode()).hexdigest()[:10]
        name = f"{name[: NAME_LIMIT - 12]}__{digest}"
    return name
