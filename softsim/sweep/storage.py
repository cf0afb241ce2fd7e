"""What a sweep writes and reads back: each variant's folder, the combined table, the resume check.

Each variant has a folder ``OUT/<variant>/`` with its ``report.json`` (the ``softsim run`` report
plus a ``sweep_variant`` tag: name, parameters, perturbation and the SHA-256 of the resolved
scenario) or, if it raised, its ``error.json``, and with ``--trajectories`` its
``trajectory.npz``. The sweep writes ``OUT/sweep.csv`` (one row per variant: the parameters, the
status or error, every metric of the report) and ``OUT/sweep.json``. Every file is written through
a temporary file and a rename.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import json
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from softsim.atomic import atomic_folder, write_bytes
from softsim.logs import MUJOCO_LOG
from softsim.report import Report
from softsim.sweep.params import format_value
from softsim.sweep.variants import Sweep, Variant

REPORT = "report.json"
ERROR = "error.json"
TRAJECTORY = "trajectory.npz"
VARIANT_FILES = (REPORT, ERROR, TRAJECTORY, MUJOCO_LOG)
"""What a variant's folder may hold (it is replaced whole each time the variant is stored)."""
CSV_NAME = "sweep.csv"
JSON_NAME = "sweep.json"
TABLE_METRICS = (
    ("passed", "marks met"),
    ("tip_error_final_mm", "tip final (mm)"),
    ("tip_error_rms_mm", "tip RMS (mm)"),
    ("shape_error_max_mm", "shape max (mm)"),
    ("tendon_tension_max_N", "T max (N)"),
    ("realtime_factor", "x real time"),
)
"""Report metrics shown in the printed table (all of them go to the CSV)."""


def write_atomic(path: Path, data: bytes | str) -> Path:
    """Write through a temporary file in the same folder and a rename."""
    return write_bytes(path, data.encode() if isinstance(data, str) else data)


def json_default(value: object) -> object:
    """JSON for the values a report may hold beyond JSON's own (a :class:`Report`, numpy,
    dataclasses)."""
    if isinstance(value, Report):  # before the dataclass branch: its per-sample series stay out
        return value.to_dict()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, np.ndarray):
        return value.tolist()
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return dataclasses.asdict(value)
    return str(value)


def json_text(value: object) -> str:
    """Indented JSON text with a final newline."""
    return json.dumps(value, indent=2, sort_keys=False, default=json_default) + "\n"


def finished_report(folder: Path, variant: Variant) -> dict[str, Any] | None:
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


def store(folder: Path, variant: Variant, result: dict[str, Any]) -> Row:
    """Write one variant's result (what :func:`softsim.sweep.execute` returned) to its folder.

    The folder is staged and replaces the old one whole (:func:`softsim.atomic.atomic_folder`):
    an interrupted store leaves the previous result, never a new trajectory beside an old report.
    """
    with atomic_folder(folder, owned=VARIANT_FILES) as stage:
        if result.get("mujoco_log"):
            write_atomic(stage / MUJOCO_LOG, result["mujoco_log"])
        if result["ok"]:
            report = dict(result["report"])
            report["sweep_variant"] = {
                "name": variant.name,
                "params": variant.params,
                "perturb": variant.perturb,
                "digest": variant.digest,
            }
            if result.get("trajectory"):
                write_atomic(stage / TRAJECTORY, result["trajectory"])
            write_atomic(stage / REPORT, json_text(report))
            return Row(variant, str(report.get("status")), report=report, wall_s=result["wall_s"])
        error = {
            "variant": variant.name,
            "params": variant.params,
            "error": result["error"],
            "traceback": result["traceback"],
        }
        write_atomic(stage / ERROR, json_text(error))
        return Row(variant, "failed", error=result["error"], wall_s=result["wall_s"])


def _scalar(value: object) -> object:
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


def write_summary(path: Path, sweep: Sweep, n_variants: int, rows: Sequence[Row]) -> Path:
    """``sweep.json``: what was swept and each finished variant's status."""
    summary = {
        "sweep": sweep.name,
        "description": sweep.description,
        "scenario": sweep.source,
        "fixed": sweep.fixed,
        "variants": n_variants,
        "finished": len(rows),
        "rows": [
            {
                "variant": r.variant.name,
                "params": r.variant.params,
                "status": r.status,
                "error": r.error,
                "resumed": r.skipped,
            }
            for r in rows
        ],
    }
    return write_atomic(path, json_text(summary))


def format_table(rows: Sequence[Row]) -> str:
    """A readable table of the variants: parameters, status and the main metrics."""
    pcols = param_columns(rows)
    header = [*pcols, "status", *[label for _, label in TABLE_METRICS]]
    lines = []
    for row in rows:
        status = row.status if not row.error else f"failed: {row.error}"
        if len(status) > 60:
            status = status[:57] + "..."
        cells = [format_value(row.variant.params.get(k, "-")) for k in pcols]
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
