"""A real robot's recording: tendon commands and a motion-capture marker, sample by sample.

The documented CSV convention (the one of ``data/ftdcr_v4/``): a header row, then one row per
sample with

* ``timestamp`` (s, any origin: Unix time in the shipped files), non-decreasing;
* ``pattern_label``: which motion pattern the sample belongs to (free text);
* ``servo_<id>_<unit>``: each servo's commanded tendon displacement, ``<unit>`` one of
  :data:`UNITS` (``mm`` in the shipped files);
* ``tip_x``, ``tip_y``, ``tip_z``: the marker's position in the unit of :attr:`ColumnMap.tip_unit`
  (``mm``), in a frame whose z axis runs along the straight robot from its base.

:class:`ColumnMap` says which servo drives which tendon of the design, in which unit, and with
which sign a command changes the tendon's length (``sign = -1``: a positive command shortens it).
:func:`read` checks the file once and refuses, in one line naming the file, the row and the column,
a missing column, a value that is not a finite number, a timestamp that goes back and an unknown
unit. The metrics of a replay (:func:`rmse_mean_offset`, :func:`rmse_registered`) are here too:
plain numpy, no MuJoCo.
"""

from __future__ import annotations

import csv
import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from softsim.errors import InputError

UNITS = {"m": 1.0, "mm": 1e-3, "um": 1e-6}
"""Length units a recording may use, with their size in metres."""

TIP_COLUMNS = ("tip_x", "tip_y", "tip_z")
MAX_ROWS = 1_000_000
"""Largest recording read (rows): at about 1 sample/s that is eleven days."""

_SERVO = re.compile(r"^servo_(\d+)_([A-Za-z]+)$")


class RecordingError(InputError):
    """A recording that cannot be read as the documented CSV convention says."""


@dataclass(frozen=True)
class ColumnMap:
    """How a recording's servo columns drive the design's tendons.

    Attributes:
        servos: the servo id of every tendon, ``n`` rows of ``k`` (segment by segment, in the
            order of the design's ``tendon_angles``).
        unit: the servo columns' unit (:data:`UNITS`).
        sign: tendon length change = ``sign`` x ``gain`` x command (``-1``: a positive command
            pulls in).
        tip_unit: the marker columns' unit.
        gain: how much tendon a unit of command moves: one number, one per segment or one per
            tendon (rows like ``servos``; 1: the command is the displacement; a servo's spool
            radius off by 3% makes it 0.97 or 1.03, which a calibration finds).
    """

    servos: tuple[tuple[int, ...], ...]
    unit: str = "mm"
    sign: float = -1.0
    tip_unit: str = "mm"
    gain: float | tuple[float, ...] | tuple[tuple[float, ...], ...] = 1.0

    def __post_init__(self) -> None:
        try:
            rows = tuple(tuple(int(v) for v in row) for row in self.servos)
        except (TypeError, ValueError):
            raise RecordingError(
                f"recording.servos: expected rows of servo ids (integers), got {self.servos!r}"
            ) from None
        ids = [v for row in rows for v in row]
        if not rows or len(set(len(r) for r in rows)) != 1 or len(set(ids)) != len(ids):
            raise RecordingError(
                "recording.servos: expected one row per segment, the same number of distinct "
                f"servo ids in each, got {self.servos!r}"
            )
        object.__setattr__(self, "servos", rows)
        for name in ("unit", "tip_unit"):
            if getattr(self, name) not in UNITS:
                raise RecordingError(
                    f"recording.{name}: expected one of {', '.join(UNITS)}, got "
                    f"{getattr(self, name)!r}"
                )
        if self.sign not in (1.0, -1.0, 1, -1):
            raise RecordingError(f"recording.sign: expected 1 or -1, got {self.sign!r}")
        object.__setattr__(self, "sign", float(self.sign))
        try:
            gains = np.asarray(self.gain, dtype=float)
        except (TypeError, ValueError):
            gains = np.array(np.nan)
        shapes = ((), (1,), (len(rows),), (len(rows), len(rows[0])))
        if gains.shape not in shapes or not np.all((gains > 0.1) & (gains < 10.0)):
            raise RecordingError(
                f"recording.gain: expected one number, one per segment ({len(rows)}) or one per "
                f"tendon ({len(rows)} rows of {len(rows[0])}), each in (0.1, 10), got {self.gain!r}"
            )
        if gains.size == 1:
            gain: float | tuple[float, ...] | tuple[tuple[float, ...], ...] = float(
                gains.reshape(-1)[0]
            )
        elif gains.ndim == 1:
            gain = tuple(float(g) for g in gains)
        else:
            gain = tuple(tuple(float(g) for g in row) for row in gains)
        object.__setattr__(self, "gain", gain)

    def gains(self) -> np.ndarray:
        """The gain of every tendon, ``(n, k)``."""
        g = np.asarray(self.gain, float)
        n, k = len(self.servos), len(self.servos[0])
        if g.ndim == 1:
            g = g[:, None]
        return np.broadcast_to(g, (n, k)).copy()

    def check(self, n: int, k: int) -> None:
        """The map has one servo per tendon of an ``n``-segment, ``k``-tendon design."""
        if len(self.servos) != n or len(self.servos[0]) != k:
            raise RecordingError(
                f"recording.servos: expected {n} rows of {k} servo ids (one per tendon), got "
                f"{len(self.servos)} rows of {len(self.servos[0])}"
            )


@dataclass(frozen=True)
class Recording:
    """A recording read and checked (SI units): what was commanded and where the marker was."""

    path: str
    time: np.ndarray
    """``(N,)`` seconds since the first sample."""
    start: float
    """The first sample's timestamp as recorded (s)."""
    labels: tuple[str, ...]
    """Each sample's pattern label."""
    servo_ids: tuple[int, ...]
    """The servos, in the order of the columns of :attr:`commands`."""
    commands: np.ndarray
    """``(N, servos)`` commanded displacements (m, the recording's own sign)."""
    marker: np.ndarray
    """``(N, 3)`` recorded marker positions (m)."""

    @property
    def n_samples(self) -> int:
        """Number of samples."""
        return int(self.time.size)

    def tendon_changes(self, cmap: ColumnMap) -> np.ndarray:
        """``(N, n, k)`` tendon length changes (m; negative = shortened) by the column map."""
        index = {sid: c for c, sid in enumerate(self.servo_ids)}
        missing = [s for row in cmap.servos for s in row if s not in index]
        if missing:
            raise RecordingError(
                f"{self.path}: no column for servo {missing[0]} of the column map "
                f"(the file has servos {', '.join(map(str, self.servo_ids))})"
            )
        cols = np.array([[index[s] for s in row] for row in cmap.servos])
        return cmap.sign * cmap.gains()[None] * self.commands[:, cols]

    def patterns(self) -> dict[str, np.ndarray]:
        """Sample indices per pattern, a pattern's ``_hold`` samples counted with it."""
        out: dict[str, list[int]] = {}
        for i, label in enumerate(self.labels):
            out.setdefault(label.removesuffix("_hold"), []).append(i)
        return {k: np.array(v) for k, v in out.items()}

    def subset(self, rows: np.ndarray) -> Recording:
        """The recording restricted to ``rows`` (indices, kept in order)."""
        rows = np.asarray(rows, dtype=int)
        return Recording(
            self.path,
            self.time[rows] - self.time[rows[0]] if rows.size else self.time[:0],
            self.start,
            tuple(self.labels[i] for i in rows),
            self.servo_ids,
            self.commands[rows],
            self.marker[rows],
        )


def read(path: str | Path, cmap: ColumnMap | None = None) -> Recording:
    """Read a recording in the documented convention; one :class:`RecordingError` line per
    problem, naming the file, the row (1 = the header) and the column."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8-sig")
    except OSError as exc:
        raise RecordingError(f"{p}: cannot be read: {exc.strerror or exc}") from None
    except UnicodeDecodeError as exc:
        raise RecordingError(
            f"{p}: not UTF-8 text (byte {exc.start}); expected a CSV file"
        ) from None
    rows = list(csv.reader(text.splitlines()))
    if not rows:
        raise RecordingError(f"{p}: empty; expected a header row and samples")
    header = [h.strip() for h in rows[0]]
    for name in ("timestamp", "pattern_label", *TIP_COLUMNS):
        if name not in header:
            raise RecordingError(f"{p}: row 1: no column {name!r} (the header has {header})")
    servo_cols: list[tuple[int, int]] = []  # (column, servo id)
    unit = None
    for c, name in enumerate(header):
        m = _SERVO.match(name)
        if name.startswith("servo_") and m is None:
            raise RecordingError(
                f"{p}: row 1, column {name!r}: expected servo_<id>_<unit>, e.g. servo_4_mm"
            )
        if m is None:
            continue
        if m.group(2) not in UNITS:
            raise RecordingError(
                f"{p}: row 1, column {name!r}: unknown unit {m.group(2)!r}; expected one of "
                f"{', '.join(UNITS)}"
            )
        if unit is not None and m.group(2) != unit:
            raise RecordingError(
                f"{p}: row 1, column {name!r}: unit {m.group(2)!r} where the other servo "
                f"columns use {unit!r}"
            )
        unit = m.group(2)
        servo_cols.append((c, int(m.group(1))))
    if not servo_cols:
        raise RecordingError(f"{p}: row 1: no servo_<id>_<unit> column")
    if cmap is not None and unit != cmap.unit:
        raise RecordingError(
            f"{p}: row 1: servo columns in {unit!r}, the column map says {cmap.unit!r}"
        )
    body = rows[1:]
    if not body:
        raise RecordingError(f"{p}: no samples after the header")
    if len(body) > MAX_ROWS:
        raise RecordingError(f"{p}: {len(body):,} samples, more than {MAX_ROWS:,}")
    t_col = header.index("timestamp")
    tip_cols = [header.index(c) for c in TIP_COLUMNS]
    label_col = header.index("pattern_label")
    numeric = [(t_col, "timestamp"), *((c, header[c]) for c, _ in servo_cols)]
    numeric += [(c, header[c]) for c in tip_cols]
    values = np.empty((len(body), len(numeric)))
    labels = []
    for r, row in enumerate(body, start=2):
        if len(row) != len(header):
            raise RecordingError(
                f"{p}: row {r}: {len(row)} fields where the header has {len(header)}"
            )
        for j, (c, name) in enumerate(numeric):
            try:
                v = float(row[c])
            except ValueError:
                raise RecordingError(
                    f"{p}: row {r}, column {name!r}: {row[c]!r} is not a number"
                ) from None
            if not math.isfinite(v):
                raise RecordingError(f"{p}: row {r}, column {name!r}: {row[c]!r} is not finite")
            values[r - 2, j] = v
        labels.append(row[label_col].strip())
    t = values[:, 0]
    back = np.flatnonzero(np.diff(t) < 0.0)
    if back.size:
        r = int(back[0]) + 3
        raise RecordingError(
            f"{p}: row {r}, column 'timestamp': {t[back[0] + 1]!r} goes back from "
            f"{t[back[0]]!r}; expected non-decreasing timestamps"
        )
    scale = UNITS[unit or "mm"]
    tip_scale = UNITS[cmap.tip_unit if cmap is not None else "mm"]
    ns = len(servo_cols)
    return Recording(
        path=str(p),
        time=t - t[0],
        start=float(t[0]),
        labels=tuple(labels),
        servo_ids=tuple(sid for _, sid in servo_cols),
        commands=values[:, 1 : 1 + ns] * scale,
        marker=values[:, 1 + ns :] * tip_scale,
    )


def write(path: str | Path, recording: Recording, unit: str = "mm") -> Path:
    """Write a recording in the documented convention (servo and marker columns in ``unit``)."""
    from softsim.atomic import write_text  # here: the planning layer's one writer

    scale = 1.0 / UNITS[unit]
    head = ["timestamp", "pattern_label"]
    head += [f"servo_{s}_{unit}" for s in recording.servo_ids] + list(TIP_COLUMNS)
    lines = [",".join(head)]
    for i in range(recording.n_samples):
        cells = [repr(recording.start + float(recording.time[i])), recording.labels[i]]
        cells += [f"{v * scale:.9g}" for v in recording.commands[i]]
        cells += [f"{v * scale:.9g}" for v in recording.marker[i]]
        lines.append(",".join(cells))
    return write_text(Path(path), "\n".join(lines) + "\n")


# ----------------------------------------------------------------------------------------------
# metrics


def rmse_mean_offset(simulated: np.ndarray, recorded: np.ndarray) -> float:
    """RMS distance (m) after removing the mean offset between the two point sets (the peer's
    metric: it forgives a constant marker or frame offset, nothing else)."""
    a, b = np.asarray(simulated, float), np.asarray(recorded, float)
    d = (a - a.mean(axis=0)) - (b - b.mean(axis=0))
    return float(np.sqrt(np.mean(np.sum(d * d, axis=1))))


def registration(simulated: np.ndarray, recorded: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The rigid motion ``(R, t)`` that best maps ``simulated`` onto ``recorded`` (Kabsch, least
    squares, a proper rotation)."""
    a, b = np.asarray(simulated, float), np.asarray(recorded, float)
    ca, cb = a.mean(axis=0), b.mean(axis=0)
    h = (a - ca).T @ (b - cb)
    u, _, vt = np.linalg.svd(h)
    fix = np.diag([1.0, 1.0, np.sign(np.linalg.det(vt.T @ u.T))])
    rot = vt.T @ fix @ u.T
    return rot, cb - rot @ ca


def rmse_registered(simulated: np.ndarray, recorded: np.ndarray) -> float:
    """RMS distance (m) after the best rigid registration of the simulated points."""
    rot, t = registration(simulated, recorded)
    d = np.asarray(simulated, float) @ rot.T + t - np.asarray(recorded, float)
    return float(np.sqrt(np.mean(np.sum(d * d, axis=1))))


def backlash(commands: np.ndarray, width: float) -> np.ndarray:
    """A dead band (backlash) of half-width ``width`` on each column: the output holds until the
    command moves more than ``width`` from it, then trails the command by ``width``."""
    c = np.asarray(commands, float)
    if width <= 0.0 or c.shape[0] == 0:
        return c.copy()
    out = np.empty_like(c)
    out[0] = c[0]
    for i in range(1, c.shape[0]):
        out[i] = np.clip(out[i - 1], c[i] - width, c[i] + width)
    return out


def sliding(changes: np.ndarray) -> np.ndarray:
    """Per sample and tendon, +1 while the tendon is being pulled in (its length change falls),
    -1 while it is paid out, the last direction while it holds (+1 before the first move)."""
    c = np.asarray(changes, float).reshape(changes.shape[0], -1)
    step = np.diff(c, axis=0, prepend=c[:1])
    out = np.ones_like(c)
    for i in range(1, c.shape[0]):
        out[i] = np.where(step[i] < 0.0, 1.0, np.where(step[i] > 0.0, -1.0, out[i - 1]))
    return out
