"""Geometric consistency of a scenario, checked before anything is built or run.

A set-up that cannot be what it claims (an arm wider than the hole it must pass, an obstacle
through the arm at its start, a backbone outside the tendon holes, discs thicker than their
spacing) would still run in MuJoCo: the solver pushes the bodies apart and the report says
``completed`` with tens of millimetres of penetration. :func:`check` refuses such a scenario in one
line naming the key, the value and the margin, unless ``[run] allow_collisions = true`` asks for it
on purpose. :func:`plan_refusal` turns a planner's refusal (a target out of reach, past theta_max,
no backbone solution) into the same one line, naming the file, the table and the key.

Plain values only (designs, scenario tables, plans): this module imports no MuJoCo.
"""

from __future__ import annotations

import math
import re
from typing import TYPE_CHECKING

import numpy as np

from softsim.checks import limits
from softsim.errors import SoftsimError
from softsim.plan import Plan, backbone_points
from softsim.scenario import ScenarioError

if TYPE_CHECKING:
    from softsim.design import ArmDesign
    from softsim.scenario import Scenario

MARGIN = 0.5e-3
"""Least radial clearance (m) the arm must keep from the hole's rim and the pipe's wall, and from
an obstacle at its start: the default hole's polygon tolerance, so the boxes of the rim are not
touched by a centred arm."""

POINT_SPACING = 2e-3
"""Arc-length spacing of the backbone points checked against the obstacles (m)."""


class ConsistencyError(ScenarioError):
    """A scenario's geometry is impossible: the message names the key, its value and the margin."""


def check(scenario: Scenario, plan: Plan, duration: float | None = None) -> None:
    """Refuse an impossible set-up before the scene is built.

    ``duration``: a run length given outside the scenario (``--duration``), held to the limits
    of :mod:`softsim.checks.limits`. The geometric checks are skipped with
    ``[run] allow_collisions``.
    """
    if duration is not None:
        limits.check_run(
            scenario.source, scenario.run, scenario.physics, duration, key="--duration"
        )
    if scenario.run.allow_collisions:
        return
    _check_arm(scenario)
    env = scenario.environment
    if env is None:
        return
    src = scenario.source
    outer = scenario.arm.outer_radius
    optout = "or set [run] allow_collisions = true"
    if not scenario.free_space:
        key, value, radius = "hole_diameter", env.hole_diameter, env.hole_radius
        if env.pipe is not None and env.pipe_inner_radius < radius:
            key, value, radius = "pipe_inner_radius", env.pipe_inner_radius, env.pipe_inner_radius
        if radius < outer + MARGIN:
            least = 2.0 * (outer + MARGIN) if key == "hole_diameter" else outer + MARGIN
            raise ConsistencyError(
                f"{src}: [environment] {key}: {value!r} m is too narrow for the {2e3 * outer:g} "
                f"mm arm ([arm] outer_radius {outer!r} m) to pass; expected at least "
                f"{least:.6g} m ({MARGIN * 1e3:g} mm clearance per side), {optout}"
            )
    if env.enclosure_walls:
        _check_enclosure(scenario, plan)
    if env.obstacles:
        points = backbone_points(
            plan.config[:1], plan.depth[:1], scenario.arm, _arclengths(scenario.arm)
        )[0]
        for i, ob in enumerate(env.obstacles):
            gap = float(np.min(ob.distance(points))) - outer
            if gap < MARGIN:
                raise ConsistencyError(
                    f"{src}: [environment] obstacles[{i}]: the {ob.name} at {list(ob.center)} m is "
                    f"{gap * 1e3:.3g} mm from the arm's surface at the start; expected at least "
                    f"{MARGIN * 1e3:g} mm, {optout}"
                )


def _arclengths(arm: ArmDesign) -> np.ndarray:
    """Arc lengths from the base to the tip, :data:`POINT_SPACING` apart or closer."""
    length = arm.total_length
    return np.linspace(0.0, length, max(2, math.ceil(length / POINT_SPACING) + 1))


PLAN_SAMPLES = 200
"""Plan samples (evenly spread over the plan) whose planned body is checked against the walls."""


def _check_enclosure(scenario: Scenario, plan: Plan) -> None:
    """The planned body, once past the entry wall, inside the enclosure's side and back walls.

    The enclosure is sized from the pipe and the obstacles, not from the plan: without a pipe a
    traction path can run through its walls (and the arm then through the floor beyond), which
    MuJoCo would run as contacts. Refused in one line with the enclosure size that holds it.
    """
    env, arm, src = scenario.environment, scenario.arm, scenario.source
    assert env is not None
    rows = np.unique(np.linspace(0, len(plan.time) - 1, PLAN_SAMPLES).round().astype(int))
    points = backbone_points(plan.config[rows], plan.depth[rows], arm, _arclengths(arm))
    inside = points[..., 2] > env.wall_thickness
    if not inside.any():
        return
    lo, hi = env.enclosure_bounds
    clear = arm.outer_radius + MARGIN
    low = points - (lo + clear)
    high = (hi - clear) - points
    low[..., 2] = np.inf  # the entry wall is the hole's business
    worst = np.where(inside[..., None], np.minimum(low, high), np.inf)
    k = np.unravel_index(int(np.argmin(worst)), worst.shape)
    if worst[k] >= 0.0:
        return
    q = np.abs(points[inside])
    now = np.maximum(np.abs(lo), np.abs(hi))
    need = np.maximum(
        [2.0 * (q[:, 0].max() + clear), 2.0 * (q[:, 1].max() + clear), q[:, 2].max() + clear],
        [2.0 * now[0], 2.0 * now[1], now[2]],
    )
    axis = "xyz"[k[2]]
    side = "+" if high[k] < low[k] else "-"
    wall = hi[k[2]] if side == "+" else lo[k[2]]
    raise ConsistencyError(
        f"{src}: [environment] enclosure_size: the planned body's axis reaches {axis} = "
        f"{points[k[0], k[1], k[2]]:.4g} m at t = {plan.time[rows[k[0]]]:.3g} s, past the "
        f"enclosure's {side}{axis} wall at {wall:.4g} m less the arm's radius and "
        f"{MARGIN * 1e3:g} mm; expected an enclosure that holds the path (enclosure_size at "
        f"least [{', '.join(f'{math.ceil(v * 1e3) / 1e3:g}' for v in need)}] m), a pipe along "
        "it, or [run] allow_collisions = true"
    )


def _check_arm(scenario: Scenario) -> None:
    """The backbone inside the tendon holes' circle, the discs thinner than their spacing."""
    arm, src = scenario.arm, scenario.source
    radius = arm.backbone.radius
    if radius >= arm.pitch_radius:
        raise ConsistencyError(
            f"{src}: [arm.backbone] radius: {radius!r} m puts the backbone through the tendon "
            f"holes; expected less than [arm] pitch_radius ({arm.pitch_radius!r} m), or set "
            "[run] allow_collisions = true"
        )
    spacing = float(np.min(arm.vertebra_spacing))
    if arm.disc_thickness >= spacing:
        raise ConsistencyError(
            f"{src}: [arm] disc_thickness: {arm.disc_thickness!r} m is not thinner than the "
            f"discs' spacing ({spacing:.6g} m = segment length / vertebrae_per_segment); "
            "expected a thinner disc or fewer vertebrae, or set [run] allow_collisions = true"
        )


_TRIED = re.compile(r"([(;] ?)tried [^)]*")
_TARGET = re.compile(r"target \(([^)]*)\)")


def plan_refusal(scenario: Scenario, exc: SoftsimError) -> ScenarioError:
    """A planner's refusal as one short line naming the file, ``[plan]`` and the key.

    The list of postures the IK tried is cut from the line and kept in the error's ``detail``
    (the CLI prints it with ``--verbose``).
    """
    message = str(exc)
    short = _TRIED.sub(r"\1--verbose lists the postures tried", message)
    p = scenario.plan
    key = {"targets": "targets", "line": "start, end", "arc": "radius, height, azimuth"}.get(
        p.kind, "path"
    )
    if p.kind == "targets":
        found = _TARGET.search(message)
        for i, t in enumerate(p.targets):
            if found and found.group(1) == ", ".join(f"{v:g}" for v in t):
                key = f"targets[{i}]"
                break
    if "theta_max" in short:
        short = short.replace("theta_max (", "[arm] theta_max (", 1)
    error = ScenarioError(f"{scenario.source}: [plan] {key}: {short}")
    error.detail = message if short != message else None
    return error
