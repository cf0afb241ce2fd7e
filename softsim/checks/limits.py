"""Size limits: how large a scenario may make the model, the plan and the run.

A scenario file can ask for more than a machine can do (a million vertebrae, a pipe ring every
micrometre, 10^8 IK samples, a run of 10^12 s) and would then run until it is killed. These limits
refuse such a scenario at load, before anything is built, with one line naming the key, the value,
the limit and the constant that holds it. They are sized for the project's reference machine (2
cores, 24 GB): at each limit a run still fits in a few GB and finishes within hours, not days.
Measured there (the default arm has 30 bodies, 0.2 ms per physics step at the default 10 ms step):
300 arm bodies compile in 2.4 s and step in 80-100 ms; an IK sample takes about 0.3 ms, a traction
step about 0.5 ms.

Every check reads plain values (designs and scenario tables), so this module belongs to the
planning layer and imports no MuJoCo.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from softsim.errors import InputError

if TYPE_CHECKING:
    from softsim.design import ArmDesign, EnvironmentDesign
    from softsim.scenario.tables import PhysicsTable, PlanTable, RunTable

MAX_SEGMENTS = 12
"""Segments of an arm (the paper's has 3)."""
MAX_TENDONS_PER_SEGMENT = 24
"""Tendons anchored at each segment (the paper's arm has 4)."""
MAX_ARM_BODIES = 300
"""Rigid bodies of the arm's chain, segments x vertebrae_per_segment x links_per_vertebra (the
default arm has 30). 300 bodies step in 80-100 ms, so a 12 s run takes about 2 minutes."""
MAX_HOLE_PIECES = 720
"""Boxes in the entry hole's ring (the default hole has 24)."""
MAX_PIPE_PIECES = 360
"""Boxes per pipe ring (default 12)."""
MAX_ENVIRONMENT_BOXES = 10_000
"""Boxes of the pipe's rings and obstacles together (the default pipe has about 200)."""
MAX_TARGETS = 10_000
"""Targets of a ``targets`` plan."""
MAX_SAMPLES = 10_000
"""IK samples of a ``line`` or ``arc`` plan (default 51; about 0.3 ms each)."""
MAX_TRACTION_STEPS = 20_000
"""Insertion steps of a traction plan, path length / du (the pipe crossing has 67)."""
MAX_DURATION = 3600.0
"""Simulated time of a run, plan or ``--duration`` (s), pre-roll included."""
MAX_PHYSICS_STEPS = 10_000_000
"""Physics steps of a run, (duration + preroll) / timestep: about 35 minutes for the default arm."""
MAX_RECORDED_SAMPLES = 2_000_000
"""Recorded samples of a run, (duration + preroll) x record_rate (about 1 kB each)."""


class LimitError(InputError):
    """A scenario asks for more than the limits of :mod:`softsim.checks.limits` allow."""


def _refuse(where: str, key: str, value: object, what: str, limit: str) -> LimitError:
    return LimitError(f"{where} {key}: {value!r} gives {what}, more than {limit}")


def check_arm(source: str, arm: ArmDesign) -> None:
    """Segments, tendons and the bodies of the chain."""
    where = f"{source}: [arm]"
    if arm.n_segments > MAX_SEGMENTS:
        raise _refuse(
            where,
            "segment_lengths",
            arm.n_segments,
            f"{arm.n_segments} segments",
            f"softsim.checks.limits.MAX_SEGMENTS = {MAX_SEGMENTS}",
        )
    if arm.tendons_per_segment > MAX_TENDONS_PER_SEGMENT:
        raise _refuse(
            where,
            "tendons_per_segment",
            arm.tendons_per_segment,
            "that many tendons per segment",
            f"softsim.checks.limits.MAX_TENDONS_PER_SEGMENT = {MAX_TENDONS_PER_SEGMENT}",
        )
    bodies = arm.n_segments * arm.vertebrae_per_segment * arm.links_per_vertebra
    if bodies > MAX_ARM_BODIES:
        field = "links_per_vertebra" if arm.links_per_vertebra > 1 else "vertebrae_per_segment"
        raise _refuse(
            where,
            field,
            getattr(arm, field),
            f"{bodies:,} arm bodies ({arm.n_segments} segments x {arm.vertebrae_per_segment} "
            f"vertebrae x {arm.links_per_vertebra} links)",
            f"softsim.checks.limits.MAX_ARM_BODIES = {MAX_ARM_BODIES}",
        )


def hole_pieces_needed(radius: float, tolerance: float) -> float:
    """Boxes a polygonal hole of ``radius`` needs to stay within ``tolerance`` (may be huge)."""
    ratio = radius / (radius + tolerance)
    angle = math.acos(min(1.0, ratio))
    return math.inf if angle == 0.0 else math.pi / angle


def check_environment(source: str, env: EnvironmentDesign) -> None:
    """The hole's ring, the pipe's rings and the obstacles, before the MJCF builder makes them."""
    where = f"{source}: [environment]"
    if env.hole_pieces is None:
        needed = hole_pieces_needed(env.hole_radius, env.hole_tolerance)
        if needed > MAX_HOLE_PIECES:
            least = env.hole_radius * (1.0 / math.cos(math.pi / MAX_HOLE_PIECES) - 1.0)
            raise LimitError(
                f"{where} hole_tolerance: {env.hole_tolerance!r} m needs {needed:.3g} boxes in "
                f"the hole ring, more than softsim.checks.limits.MAX_HOLE_PIECES = "
                f"{MAX_HOLE_PIECES}; "
                f"expected at least {least:.3g} m"
            )
    elif env.hole_pieces > MAX_HOLE_PIECES:
        raise _refuse(
            where,
            "hole_pieces",
            env.hole_pieces,
            "that many boxes in the hole ring",
            f"softsim.checks.limits.MAX_HOLE_PIECES = {MAX_HOLE_PIECES}",
        )
    if env.pipe_pieces > MAX_PIPE_PIECES:
        raise _refuse(
            where,
            "pipe_pieces",
            env.pipe_pieces,
            "that many boxes per pipe ring",
            f"softsim.checks.limits.MAX_PIPE_PIECES = {MAX_PIPE_PIECES}",
        )
    obstacle_geoms = sum(len(ob.geoms()) for ob in env.obstacles)
    boxes = obstacle_geoms
    rings = 0
    if env.pipe is not None:
        rings = math.ceil(max(0.0, float(env.pipe.length) - env.wall_thickness) / env.pipe_spacing)
        boxes += rings * env.pipe_pieces
    if boxes > MAX_ENVIRONMENT_BOXES:
        key = "pipe_spacing" if rings * env.pipe_pieces >= obstacle_geoms else "obstacles"
        value = env.pipe_spacing if key == "pipe_spacing" else len(env.obstacles)
        raise _refuse(
            where,
            key,
            value,
            f"{boxes:,} environment geoms ({rings:,} pipe rings of {env.pipe_pieces}, "
            f"{obstacle_geoms} of the {len(env.obstacles)} obstacles)",
            f"softsim.checks.limits.MAX_ENVIRONMENT_BOXES = {MAX_ENVIRONMENT_BOXES:,}",
        )


def plan_length(plan: PlanTable, path_length: float = 0.0) -> float:
    """The plan's own duration (s) from its table (a traction plan's: ``path_length`` (m) at its
    mean speed, plus the settling time; a replay's is its recording's, checked when it is read:
    0 here)."""
    if plan.kind == "replay":
        return 0.0
    if plan.kind == "targets":
        return plan.start_hold + len(plan.targets) * (plan.move_time + plan.settle_time)
    if plan.kind in ("line", "arc"):
        return plan.approach_time + plan.hold_time + plan.duration + plan.settle_time
    return path_length / plan.speed + plan.settle_time


def check_plan(source: str, plan: PlanTable, path_length: float = 0.0) -> None:
    """Targets, samples, traction steps (``path_length``: the traction path's, m) and the plan's
    own duration."""
    where = f"{source}: [plan]"
    if plan.kind == "targets" and len(plan.targets) > MAX_TARGETS:
        raise _refuse(
            where,
            "targets",
            len(plan.targets),
            "that many targets",
            f"softsim.checks.limits.MAX_TARGETS = {MAX_TARGETS:,}",
        )
    if plan.kind in ("line", "arc") and plan.samples > MAX_SAMPLES:
        raise _refuse(
            where,
            "samples",
            plan.samples,
            "that many IK samples",
            f"softsim.checks.limits.MAX_SAMPLES = {MAX_SAMPLES:,}",
        )
    if plan.kind == "traction" and path_length / plan.du > MAX_TRACTION_STEPS:
        raise LimitError(
            f"{where} du: {plan.du!r} m along a {path_length:.4g} m path gives "
            f"{path_length / plan.du:,.0f} insertion steps, more than "
            f"softsim.checks.limits.MAX_TRACTION_STEPS = {MAX_TRACTION_STEPS:,}"
        )
    total = plan_length(plan, path_length)
    if total > MAX_DURATION:
        raise LimitError(
            f"{where} {plan.kind}: the plan lasts {total:.6g} s, more than "
            f"softsim.checks.limits.MAX_DURATION = {MAX_DURATION:g} s"
        )


def check_run(
    source: str,
    run: RunTable,
    physics: PhysicsTable,
    duration: float | None,
    *,
    key: str = "[run] duration",
) -> None:
    """The run's simulated time, its physics steps and its recorded samples.

    ``duration``: the simulated time asked for (s; None: the run's own, checked with the plan);
    ``key`` names where it came from (``--duration`` on the command line). An unset
    ``[physics] timestep`` is the MJCF builder's 10 ms, far inside the step limit.
    """
    if duration is None:
        return
    if not math.isfinite(duration) or duration > MAX_DURATION:
        raise LimitError(
            f"{source}: {key}: {duration!r} s is more than softsim.checks.limits.MAX_DURATION = "
            f"{MAX_DURATION:g} s"
        )
    simulated = duration + run.preroll
    step = physics.timestep  # "auto": checked once softsim.pipeline.auto_timestep has chosen it
    if isinstance(step, float) and simulated / step > MAX_PHYSICS_STEPS:
        raise LimitError(
            f"{source}: {key}: {duration!r} s (+ {run.preroll:g} s pre-roll) at a {step:g} s "
            f"timestep gives {simulated / step:,.0f} physics steps, more than "
            f"softsim.checks.limits.MAX_PHYSICS_STEPS = {MAX_PHYSICS_STEPS:,}"
        )
    samples = simulated * run.record_rate
    if samples > MAX_RECORDED_SAMPLES:
        raise LimitError(
            f"{source}: {key}: {duration!r} s (+ {run.preroll:g} s pre-roll) at "
            f"{run.record_rate:g} Hz gives {samples:,.0f} recorded samples, more than "
            f"softsim.checks.limits.MAX_RECORDED_SAMPLES = {MAX_RECORDED_SAMPLES:,}"
        )
