"""The IK's inputs: the target, its reach, and the posture knobs (SPEC 4.5) with their parsing.

The knobs change the arm's posture, not its tip: the mode set, the backbone twist b1, extra pitch
coefficients a3.., the CB branch sign, the set-P initial-guess branch and the 1-C root choice,
plus the solve options (optimise one knob, objective, bounds, fallbacks).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from softsim.backbone import BackboneError, check_mode_set
from softsim.checks.fields import number, vector
from softsim.design import ArmDesign
from softsim.errors import InputError
from softsim.ik.fit import UnreachableError

EXTRA_KEYS = ("a3", "a4", "a5", "a6")
POSTURE_KEYS = (
    "mode_set",
    "b1",
    *EXTRA_KEYS,
    "sign",
    "branch",
    "roots",
    "optimise",
    "objective",
    "bounds",
    "fallback",
)
OBJECTIVES = ("rms_body", "max_body", "tangent")
OPTIMISABLE = ("a3", "b1")
#: a target within this distance (m) of the straight arm's tip is solved as the straight arm
STRAIGHT_TOL = 1e-10

# Initial guesses of the set-P planar solve, as (a1, a2) in units of the target's polar angle
# gamma: 0 = single circle a1 = 2 gamma (SPEC 4.3), 1 and 2 = S-shaped starts that reach targets
# near the axis or behind the base where the circle guess is degenerate.
BRANCHES = ((2.0, 0.0), (6.0, -6.0), (-2.0, 6.0))


@dataclass(frozen=True)
class Posture:
    """Backbone knobs (SPEC 4.5): they change the arm's posture, not its tip.

    Attributes:
        mode_set: "P" (default) or "CB".
        b1: twist rate of the backbone azimuth (rad per unit sigma); non-zero = spatial backbone.
        extra: fixed pitch coefficients (a3, a4, ...) of set P.
        sign: branch of the CB closed form (+1 or -1).
        branch: initial-guess family of the set-P tip solve (0 = single circle, 1, 2 = S-shapes).
        roots: 1-C root choice, "first" (smallest s_i) or "tangent" (minimal J_i, SPEC 5.5a).
    """

    mode_set: str = "P"
    b1: float = 0.0
    extra: tuple[float, ...] = ()
    sign: int = 1
    branch: int = 0
    roots: str = "first"

    def label(self) -> str:
        """Short description used in ``IKSolution.fallback``."""
        parts = []
        if self.mode_set != "P":
            parts.append(f"mode_set:{self.mode_set}{'+' if self.sign > 0 else '-'}")
        if self.b1:
            parts.append(f"b1={self.b1:g}")
        for k, v in enumerate(self.extra):
            if v:
                parts.append(f"a{k + 3}={v:g}")
        if self.branch:
            parts.append(f"branch={self.branch}")
        return ",".join(parts) or "default"

    def as_dict(self) -> dict[str, Any]:
        """Plain dict of the knobs (extra coefficients as a3, a4, ...)."""
        out: dict[str, Any] = {"mode_set": self.mode_set, "b1": self.b1, "sign": self.sign}
        out["branch"] = self.branch
        out["roots"] = self.roots
        for k, v in enumerate(self.extra):
            out[f"a{k + 3}"] = v
        return out


@dataclass(frozen=True)
class Options:
    """The solve options of a posture dict: knob to optimise, its objective and bounds, whether
    fallbacks are on, and which knobs the caller set (fallbacks leave those alone)."""

    optimise: str | None = None
    objective: str = "rms_body"
    bounds: tuple[float, float] = (-1.5, 1.5)
    fallback: bool = True
    explicit: frozenset[str] = frozenset()


def check_target(target: object) -> np.ndarray:
    """Target as a float array (3,) in m, or an InputError naming the problem."""
    return vector("target", target)


def parse_posture(posture: dict[str, Any]) -> tuple[Posture, Options]:
    """Validate posture keywords; an unknown key is an error that lists the valid ones."""
    unknown = [k for k in posture if k not in POSTURE_KEYS]
    if unknown:
        raise InputError(
            f"unknown posture key {unknown[0]!r}; valid keys: {', '.join(POSTURE_KEYS)}"
        )
    try:
        mode_set = check_mode_set(posture.get("mode_set", "P"))
    except BackboneError as exc:
        raise InputError(str(exc)) from None
    b1 = number("b1", posture.get("b1", 0.0))
    extra = [number(k, posture.get(k, 0.0)) for k in EXTRA_KEYS]
    while extra and extra[-1] == 0.0:
        extra.pop()
    if mode_set == "CB" and extra:
        raise InputError("a3..a6: extra pitch coefficients apply to mode set P only, not CB")
    sign = posture.get("sign", 1)
    if sign not in (1, -1) or isinstance(sign, bool):
        raise InputError(f"sign: expected +1 or -1, got {sign!r}")
    branch = posture.get("branch", 0)
    if isinstance(branch, bool) or not isinstance(branch, int) or not 0 <= branch < len(BRANCHES):
        raise InputError(f"branch: expected an integer 0..{len(BRANCHES) - 1}, got {branch!r}")
    roots = posture.get("roots", "first")
    if roots not in ("first", "tangent"):
        raise InputError(f"roots: expected 'first' or 'tangent', got {roots!r}")
    optimise = posture.get("optimise")
    if optimise is not None and optimise not in OPTIMISABLE:
        raise InputError(f"optimise: expected one of {', '.join(OPTIMISABLE)}, got {optimise!r}")
    if optimise == "a3" and mode_set == "CB":
        raise InputError("optimise: a3 is a knob of mode set P, not CB")
    objective = posture.get("objective", "rms_body")
    if objective not in OBJECTIVES:
        raise InputError(f"objective: expected one of {', '.join(OBJECTIVES)}, got {objective!r}")
    bounds = posture.get("bounds", (-1.5, 1.5))
    try:
        lo, hi = (number("bounds", v) for v in bounds)
    except (TypeError, ValueError):
        raise InputError(f"bounds: expected two numbers (low, high), got {bounds!r}") from None
    if not lo < hi:
        raise InputError(f"bounds: expected low < high, got {bounds!r}")
    fb = posture.get("fallback", True)
    if not isinstance(fb, bool):
        raise InputError(f"fallback: expected True or False, got {fb!r}")
    explicit = frozenset(
        k for k in posture if k in (*EXTRA_KEYS, "b1", "mode_set", "sign", "branch")
    )
    return (
        Posture(mode_set, b1, tuple(extra), int(sign), branch, roots),
        Options(optimise, objective, (lo, hi), fb, explicit),
    )


def check_reach(target: np.ndarray, design: ArmDesign) -> None:
    """Raise UnreachableError when the target is farther than the arm's total length.

    The straight arm's tip (0, 0, L_tot) is at exactly that distance; targets within
    STRAIGHT_TOL of it are accepted (and solved as the straight arm).
    """
    x, y, z = (float(v) for v in target)
    reach = design.total_length
    dist = math.hypot(x, y, z)  # hypot scales: no overflow for coordinates up to 1e308
    off_straight = math.hypot(x, y, z - reach)
    if dist > reach * (1.0 + 4e-16) and off_straight > STRAIGHT_TOL:
        raise UnreachableError(
            f"target ({', '.join(f'{v:g}' for v in target)}) m is {dist - reach:.6g} m beyond "
            f"the arm's reach ({reach:g} m = total length; distance {dist:.6g} m)",
            "beyond_reach",
            {"distance_m": dist, "reach_m": reach, "excess_m": dist - reach},
        )


def replace_posture(post: Posture, **changes: Any) -> Posture:
    """A copy of a posture with some knobs changed."""
    values = {
        "mode_set": post.mode_set,
        "b1": post.b1,
        "extra": post.extra,
        "sign": post.sign,
        "branch": post.branch,
        "roots": post.roots,
    }
    values.update(changes)
    extra = list(values["extra"])
    while extra and extra[-1] == 0.0:
        extra.pop()
    values["extra"] = tuple(extra)
    return Posture(**values)


def fast_applies(post: Posture) -> bool:
    """Whether the fast planar Newton path solves this posture (planar set P, first roots)."""
    return post.mode_set == "P" and post.b1 == 0.0 and post.roots == "first"
