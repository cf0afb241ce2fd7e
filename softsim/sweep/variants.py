"""A sweep and its variants: a base scenario, fixed overrides and parameter grids, crossed.

:class:`Sweep` holds the parsed TOML of the base scenario and the parameters; :meth:`Sweep.variants`
expands them into :class:`Variant` s, each a resolved scenario dict and its perturbation, all
validated before anything runs (the scenario's own checks and :mod:`softsim.sim.perturb`'s).
:func:`from_scenario` starts a sweep from a scenario; :func:`load_sweep_file` reads a sweep file.
"""

from __future__ import annotations

import copy
import hashlib
import itertools
import json
import os
import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from softsim.errors import InputError
from softsim.scenario import from_dict, resolve
from softsim.sim.perturb import PerturbationError, perturbation
from softsim.sweep.params import (
    Param,
    SweepError,
    canonical_key,
    format_value,
    make_param,
    set_key,
    variant_name,
)

SWEEP_FILE_KEYS = ("description", "scenario", "set", "params", "grid")
"""The top-level keys of a sweep file."""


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
                try:
                    perturbation(pert)
                except PerturbationError as exc:
                    raise SweepError(str(exc)) from None
                try:
                    from_dict(data, source=self.source, default_name=self.name)
                except InputError as exc:
                    raise SweepError(f"{self._culprit(fixed_scen, chosen, exc)}: {exc}") from None
                seen[name] = len(out)
                out.append(Variant(len(out), name, chosen, data, pert, _digest(data, pert)))
        return out

    def _culprit(self, fixed: dict[str, Any], chosen: dict[str, Any], exc: InputError) -> str:
        """Who a variant's error is due to: the fixed overrides (or the base scenario) when
        they fail without the swept values too, else the variant's swept values."""
        alone = copy.deepcopy(self.base)
        for key, value in fixed.items():
            set_key(alone, key, value)
        try:
            from_dict(alone, source=self.source, default_name=self.name)
        except InputError as base_exc:
            if str(base_exc) == str(exc):
                shown = ", ".join(f"{k}={format_value(v)}" for k, v in fixed.items())
                return f"sweep --set / [set] {shown} (every variant)" if shown else "sweep"
        what = ", ".join(f"{k}={format_value(v)}" for k, v in chosen.items())
        return f"sweep variant {what or 'nominal'}"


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
    path = resolve(scenario)
    return Sweep(
        base=_read_toml(path),
        source=str(path),
        name=path.stem,
        params=list(params),
        fixed={canonical_key(k): v for k, v in (fixed or {}).items()},
    )


def _param_table(path: Path, table: str, values: object) -> list[Param]:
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
    nominal case). Keys are the dotted scenario keys, aliases and ``perturb.*`` keys.
    """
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
