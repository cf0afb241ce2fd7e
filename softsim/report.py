"""The report of a run: one frozen, typed record, built once, written as ``report.json``.

:func:`softsim.metrics.report` builds a :class:`Report` from a trajectory and the verdicts the
pipeline passes in (the sensing it read through, the guard's verdict, a refusal);
:meth:`Report.judged` adds the scenario's ``[expect]`` results. Nothing is written back into the
trajectory. The field names carry their units (``tip_error_rms_mm``, ``nesf_normal_force_max_N``)
and are the keys of ``report.json``, in this order; the definitions are in
:mod:`softsim.metrics`. A :class:`Report` reads like the dict it is written as
(``report["status"]``, ``report.get(...)``, ``dict(report)``), so scripts that read
``report.json`` read a report alike.

What a run recorded per sample (the tip and shape errors behind the RMS and maxima) travels in
:attr:`Report.series`, not in the JSON: ``timeseries.csv`` is written from those same numbers.
"""

# ruff: noqa: N815 - the fields are report.json's keys, whose unit symbols (N, J) keep their case

from __future__ import annotations

import dataclasses
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np


@dataclass(frozen=True)
class Series:
    """Per-sample errors of a run (m), ``(n_samples,)`` each; ``shape_max`` None without a
    recorded backbone."""

    tip: np.ndarray
    shape_max: np.ndarray | None


REFUSED = "refused"
"""How the status of a run refused before it started begins
(:func:`softsim.sim.checks.guard.check`; ``softsim.metrics.REFUSED`` is this)."""

Expectation = dict[str, Any]
"""One ``[expect]`` mark's result: ``key``, ``limit``, ``value``, ``ok`` (and why, if missed)."""


@dataclass(frozen=True)
class Report(Mapping[str, Any]):
    """``report.json`` of one run (SI units except where a field name says mm; None: not
    measured). :mod:`softsim.metrics` defines every quantity."""

    scenario: str | None
    status: str
    controller: str | None
    sensing: dict[str, Any]
    guard: dict[str, Any] | None
    stop_time_s: float | None
    tip_error_final_mm: float | None
    tip_error_rms_mm: float | None
    tip_error_max_mm: float | None
    tip_error_at_targets_mm: list[float | None] | None
    shape_error_max_mm: float | None
    shape_error_rms_mm: float | None
    path_deviation_tip_max_mm: float | None
    path_deviation_tip_rms_mm: float | None
    path_deviation_body_max_mm: float | None
    path_deviation_body_rms_mm: float | None
    hole_clearance_min_mm: float | None
    hole_clearance_min_time_s: float | None
    nesf_contacts: int | None
    nesf_penetration_max_mm: float | None
    nesf_normal_force_max_N: float | None
    nesf_contact_bodies: list[str] | None
    nesf_contact_geoms: list[str] | None
    hole_rim_contacts: int | None
    floor_contacts: int | None
    tendon_tension_max_N: float | None
    tendon_tension_max_per_tendon_N: list[float] | None
    tendon_slack_events: int | None
    tendon_saturated_samples: int | None
    tip_speed_max_m_per_s: float | None
    tip_speed_off_plan_max_m_per_s: float | None
    settled_energy_max_J_per_kg: float | None
    commands_out_of_range: int
    command_out_of_range_first: dict[str, Any] | None
    checkpoints_reached: int
    checkpoints_planned: int
    sim_time_s: float
    wall_time_s: float | None
    cpu_time_s: float | None
    realtime_factor: float | None
    realtime_factor_cpu: float | None
    physics_realtime_factor: float | None
    plan_time_s: float | None
    expectations: tuple[Expectation, ...] | None = None
    """The ``[expect]`` results (:meth:`judged`); None before the run is judged."""
    passed: bool | None = None
    """Completed and every mark met (:meth:`judged`); None before the run is judged."""
    series: Series | None = field(default=None, repr=False, compare=False)
    """Per-sample errors (not part of the JSON or of the mapping)."""

    @property
    def refused(self) -> bool:
        """Whether the run was refused before it started (its one tick at rest is no result)."""
        return self.status.startswith(REFUSED)

    def judged(self, expectations: Sequence[Expectation]) -> Report:
        """This report with the ``[expect]`` results and the verdict: ``passed`` when the run
        completed and met every mark."""
        marks = tuple(expectations)
        ok = self.status == "completed" and all(e["ok"] for e in marks)
        return dataclasses.replace(self, expectations=marks, passed=ok)

    def to_dict(self) -> dict[str, Any]:
        """The JSON-ready dict of ``report.json`` (the expectations as a list)."""
        out = {name: getattr(self, name) for name in KEYS}
        if out["expectations"] is not None:
            out["expectations"] = list(out["expectations"])
        return out

    def __getitem__(self, key: str) -> Any:  # noqa: ANN401 (the fields' types differ, as a JSON object's)
        if key not in _KEY_SET:
            raise KeyError(key)
        value = getattr(self, key)
        return list(value) if key == "expectations" and value is not None else value

    def __iter__(self) -> Iterator[str]:
        return iter(KEYS)

    def __len__(self) -> int:
        return len(KEYS)


KEYS: tuple[str, ...] = tuple(f.name for f in dataclasses.fields(Report) if f.name != "series")
"""The keys of ``report.json``, in order."""
_KEY_SET = frozenset(KEYS)
