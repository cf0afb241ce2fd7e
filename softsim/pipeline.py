"""The pipeline: a scenario -> plan, scene and controller -> run -> report.

The one module that knows every room; data flows down through it once:

1. :func:`from_scenario`: the ``[plan]`` table -> a :class:`softsim.plan.Plan` (IK for targets,
   lines and arcs; traction along a path, with the environment's hole for ``clearance``);
2. :func:`build_scene`: the arm, the environment and ``[physics]`` -> the MJCF scene
   (``softsim.mjcf.scene_spec``), compiled into a :class:`softsim.sim.scene.Scene`;
3. :func:`controller_for`: ``[control]`` -> a controller (a shipped one or a user's, by the
   protocol of :mod:`softsim.control.protocol`);
4. :func:`softsim.sim.run` drives the scene along the plan; :func:`softsim.metrics.report` scores
   the trajectory and :func:`check_expectations` holds it against ``[expect]``.

:func:`run_scenario` does all of it, optionally under a :class:`softsim.sim.perturb.Perturbation`
of the physics that the controllers are not told about.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import re
import time as _time
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import mujoco
import numpy as np

from softsim import ik, metrics, recording, traction
from softsim.checks import geometry, limits
from softsim.control import ControllerError, ControllerProtocol, Gains, make
from softsim.control.sensing import MODES, Sensing, with_sensing
from softsim.control.sensing import describe as describe_sensing
from softsim.design import ArmDesign, EnvironmentDesign
from softsim.errors import InputError, SoftsimError
from softsim.mjcf import ModelOptions, arm_spec, scene_spec
from softsim.mjcf.options import DEFAULT_TIMESTEP
from softsim.pathmetrics import Clearance
from softsim.plan import Plan, from_ik_trajectory, from_traction, point_to_point
from softsim.registry import PluginError
from softsim.report import Report
from softsim.scenario import (
    EXPECT_KEYS,
    ArcPlan,
    LinePlan,
    ReplayPlan,
    Scenario,
    ScenarioError,
    TargetsPlan,
    TractionPlan,
    combinations,
)
from softsim.scenario.tables import MAX_SENSOR_NOISE
from softsim.sim import modes, perturb, replay
from softsim.sim.checks import guard
from softsim.sim.runner import run
from softsim.sim.scene import Scene, SceneError
from softsim.timing import arc_points, arc_targets, line_points, line_targets
from softsim.trajectory import Trajectory

UPRIGHT_BASE_HEIGHT = 0.3
"""Height of the arm base above the floor for the ``upright`` placement (m)."""

SpecHook = Callable[[mujoco.MjSpec], None]
"""Changes the scene's :class:`mujoco.MjSpec` in place before it is compiled."""


# ----------------------------------------------------------------------------------------------
# the plan


def clearance_from_environment(environment: EnvironmentDesign) -> Clearance:
    """The :class:`softsim.pathmetrics.Clearance` of the environment's entry hole (the pipe's
    radius stays ``Clearance``'s own default)."""
    return Clearance(hole_radius=float(environment.hole_radius))


def _sampled_plan(p: LinePlan | ArcPlan, design: ArmDesign) -> Plan:
    """A tip line or arc solved at its samples (SPEC 6.9), with the approach and the holds."""
    start = _time.perf_counter()
    if isinstance(p, LinePlan):
        targets = line_targets(np.asarray(p.start), np.asarray(p.end), n=p.samples)
        dense = line_points(np.asarray(p.start), np.asarray(p.end))
    else:
        az = (p.azimuth_start, p.azimuth_end)
        targets = arc_targets(p.radius, p.height, *az, n=p.samples, center=p.center)
        dense = arc_points(p.radius, p.height, *az, p.center)
    solved = ik.solve_path(targets, design)
    elapsed = _time.perf_counter() - start
    return from_ik_trajectory(
        solved,
        design,
        p.kind,
        p.duration,
        p.approach_time,
        p.hold_time,
        p.settle_time,
        dense,
        elapsed,
    )


def _traction_plan(
    p: TractionPlan, design: ArmDesign, environment: EnvironmentDesign | None
) -> Plan:
    """Insertion along the plan's path; ``clearance`` keeps off the environment's hole rim."""
    path = p.build_path()
    clearance = None
    if p.method == "clearance" and environment is not None:
        clearance = clearance_from_environment(environment)
    start = _time.perf_counter()
    tplan = traction.follow(path, design, du=p.du, method=p.method, clearance=clearance)
    elapsed = _time.perf_counter() - start
    return from_traction(tplan, design, path, p.speed, p.settle_time, elapsed)


def from_scenario(scenario: Scenario) -> Plan:
    """The plan a validated scenario describes; a planner's error names the file and the plan."""
    p = scenario.plan
    design = scenario.arm
    try:
        if isinstance(p, TargetsPlan):
            return point_to_point(
                np.asarray(p.targets), design, p.move_time, p.settle_time, p.start_hold
            )
        if isinstance(p, LinePlan | ArcPlan):
            return _sampled_plan(p, design)
        if isinstance(p, ReplayPlan):
            raise ScenarioError(
                f'{scenario.source}: [plan] kind = "replay" replays a recording and has no '
                "plan to follow: run it with softsim run (softsim.pipeline.run_replay)"
            )
        return _traction_plan(p, design, scenario.environment)
    except ScenarioError:
        raise
    except SoftsimError as exc:
        raise geometry.plan_refusal(scenario, exc) from None


# ----------------------------------------------------------------------------------------------
# the scene


def upright_frame(design: ArmDesign) -> np.ndarray:
    """Hole-frame pose for an arm standing up (insertion along world +z, gravity along -z)."""
    t = np.eye(4)
    t[2, 3] = UPRIGHT_BASE_HEIGHT + design.total_length
    return t


def model_options(scenario: Scenario) -> ModelOptions:
    """The MJCF builders' options for the scenario's ``[physics]`` (an unset timestep or
    integrator keeps the builders' default; ``"auto"`` is :func:`auto_timestep`'s step)."""
    ph = scenario.physics
    options = ModelOptions(actuator=ph.actuator)
    if ph.timestep == "auto":
        options = options.replace(timestep=auto_timestep(scenario))
    elif ph.timestep is not None:
        options = options.replace(timestep=ph.timestep)
    if ph.integrator is not None:
        options = options.replace(integrator=ph.integrator)
    if ph.placement == "upright":
        return options.replace(insertion_frame=upright_frame(scenario.arm))
    return options.replace(placement=ph.placement)


def auto_timestep(scenario: Scenario) -> float:
    """The step of ``[physics] timestep = "auto"`` (s): the largest that divides the control
    tick (1 / ``[control] rate``) and keeps the ``discrete`` integrator's numerical damping of
    the arm's first three bending modes and first twist mode at most a tenth of the material's
    (:func:`softsim.sim.modes.damping_step`, on the arm's modes with its base fixed and its
    tendons slack, as ``softsim model --report`` prints them). A :class:`ScenarioError` for
    another integrator, an undamped arm, or a step under the scenario file's 1e-5 s."""
    ph = scenario.physics
    integrator = ph.integrator or ModelOptions().integrator
    where = f'{scenario.source}: [physics] timestep = "auto"'
    if integrator != "discrete":
        raise ScenarioError(
            f"{where}: chooses the step of the discrete integrator, whose numerical damping of "
            f"each mode is known; with integrator {integrator!r} give a timestep in seconds"
        )
    try:
        limit, mode = _damping_step(scenario.arm)
    except InputError as exc:
        raise ScenarioError(f"{where}: {exc}") from None
    step = tick_step(limit, scenario.control.rate)
    if step <= 1e-5:
        raise ScenarioError(
            f"{where}: the arm's {mode} mode needs a step of {limit:.3g} s or less, under the "
            "1e-5 s a scenario file may ask for (stiffen or damp the arm, or give a timestep)"
        )
    return step


def tick_step(limit: float, rate: float) -> float:
    """The largest step (s) at most ``limit`` (and the builders' default) that divides the control
    tick ``1 / rate`` into whole steps."""
    tick = 1.0 / float(rate)
    return tick / math.ceil(tick / min(limit, DEFAULT_TIMESTEP) - 1e-9)


@functools.lru_cache(maxsize=16)
def _damping_step(arm: ArmDesign) -> tuple[float, str]:
    """:func:`softsim.sim.modes.damping_step` of the arm alone (base fixed, gravity off, tendons
    as tension motors so that no servo stiffness enters), kept per design."""
    options = ModelOptions(actuator="tension", gravity=False, slide=False)
    model = arm_spec(arm, options).compile()
    return modes.damping_step(model)


def build_scene(scenario: Scenario, *, spec_hook: SpecHook | None = None) -> Scene:
    """The compiled :class:`Scene` of a validated scenario.

    ``placement`` ``"vertical"`` and ``"horizontal"`` are ``softsim.mjcf.scene_spec``'s (insertion
    downwards, gravity along the insertion axis; insertion horizontal, gravity across it);
    ``"upright"`` stands the arm up (gravity against the insertion axis). Gravity is scaled to the
    scenario's magnitude. A scenario without an environment gets the scene built without the NESF,
    and a free-space plan the arm built without its slide (base fixed at insertion depth 0):
    nothing is built to be deleted. A declared
    ``[physics] tip_payload`` is folded into the tip body (the scene's mass model carries it).
    ``spec_hook(spec)`` runs last on the spec, before it is compiled (a payload, say).
    """
    env = scenario.environment
    spec = scene_spec(
        scenario.arm,
        env if env is not None else EnvironmentDesign(pipe=None),
        model_options(scenario).replace(slide=not scenario.free_space),
        nesf=env is not None,
    )
    g = np.asarray(spec.option.gravity, float)
    norm = float(np.linalg.norm(g))
    direction = g / norm if norm > 0.0 else np.array([0.0, 0.0, -1.0])
    spec.option.gravity = (direction * scenario.physics.gravity).tolist()
    if scenario.physics.tip_payload > 0.0:
        perturb.attach_payload(spec, scenario.physics.tip_payload, "[physics] tip_payload")
    if spec_hook is not None:
        spec_hook(spec)
    try:
        model = spec.compile()
    except ValueError as exc:
        raise SceneError(f"{scenario.source}: the scene does not compile: {exc}") from None
    model.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_AUTORESET)
    return Scene.from_model(model, scenario.arm, env, name=scenario.name)


# ----------------------------------------------------------------------------------------------
# the controller, the run and the report


def gains_for(scenario: Scenario) -> Gains:
    """The closed-loop :class:`Gains` of the scenario's ``[control]`` (same field names)."""
    table = scenario.control
    return Gains(**{f.name: getattr(table, f.name) for f in dataclasses.fields(Gains)})


def controller_for(scenario: Scenario, name: str | None = None) -> ControllerProtocol:
    """The scenario's controller (or the one named: a shipped name or ``package.module:Class``),
    with its gains and rate; ``[control.params]`` go to the scenario's own controller only, and a
    user's module is also looked for beside the scenario file and in the current folder."""
    return _controller(scenario, name, None)[0]


def _controller(
    scenario: Scenario, name: str | None, pert: perturb.Perturbation | None
) -> tuple[ControllerProtocol, Sensing]:
    """:func:`controller_for` and the sensing it reads through, a perturbation's sensor noise
    included (:func:`with_sensor_noise`) where the controller measures."""
    chosen = name or scenario.controller
    params = scenario.control.params if chosen == scenario.controller else None
    try:
        ctrl = make(
            chosen,
            gains_for(scenario),
            scenario.control.rate,
            params=params,
            search=search_for(scenario),
            timeout=scenario.control.command_timeout,
        )
    except ControllerError as exc:
        error = ControllerError(f"{scenario.source}: [control] {exc}")
        error.detail = exc.detail
        raise error from None
    combinations.sensing_is_read(scenario, chosen, measures=ctrl.needs_measurement)
    sensed = scenario
    if pert is not None and pert.sensor_noise > 0.0 and ctrl.needs_measurement:
        sensed = with_sensor_noise(scenario, pert)
    sensing = sensing_for(sensed)
    return with_sensing(ctrl, sensing), sensing


def with_sensor_noise(scenario: Scenario, pert: perturb.Perturbation) -> Scenario:
    """The scenario whose sensing carries ``perturb.sensor_noise`` too: the sensing mode's own
    noise model (:mod:`softsim.control.sensing`), sigma added in quadrature to ``[control]
    sensor_noise`` (independent noise sources), its stream seeded by ``perturb.seed``. One noise
    path for both, so a perturbed sensor is the mode's sensor, batched or not."""
    c = scenario.control
    sigma = math.hypot(c.sensor_noise, pert.sensor_noise)
    if sigma > MAX_SENSOR_NOISE:
        raise perturb.PerturbationError(
            f"perturb.sensor_noise: {pert.sensor_noise!r} m with [control] sensor_noise "
            f"{c.sensor_noise!r} m is {sigma:.6g} m of noise; expected at most "
            f"{MAX_SENSOR_NOISE} m in all"
        )
    return scenario.replace(control={"sensor_noise": sigma, "sensor_seed": pert.seed})


def search_for(scenario: Scenario) -> list[Path]:
    """Where a scenario's own modules (``"module:Class"``) are looked for first: beside the
    scenario file, then the current folder."""
    source = Path(scenario.source)
    search = [source.parent.resolve()] if source.is_file() else []
    return [*search, Path.cwd()]


def sensing_for(scenario: Scenario) -> Sensing:
    """The closed loop's :class:`softsim.control.sensing.Sensing` from ``[control]``."""
    c = scenario.control
    search = tuple(str(p) for p in search_for(scenario))
    try:
        MODES.get(c.sensing, search)  # a user's mode: imported (and registered) here
    except PluginError as exc:
        error = ScenarioError(f"{scenario.source}: [control] {exc}")
        error.detail = exc.detail
        raise error from None
    return Sensing(c.sensing, c.sensor_noise, c.sensor_rate, c.sensor_seed, search)


def check_expectations(
    report: Mapping[str, Any], expect: Mapping[str, float]
) -> list[dict[str, Any]]:
    """The scenario's marks ([expect]) against a report: one entry per mark, ``ok`` or not.

    A mark whose metric is missing (None: e.g. no hole crossing) is not met.
    """
    out = []
    for key, limit in expect.items():
        bound = EXPECT_KEYS[key]
        value = report.get(key)
        ok = value is not None and (value <= limit if bound == "max" else value >= limit)
        out.append({"key": key, "bound": bound, "limit": limit, "value": value, "ok": bool(ok)})
    return out


@dataclass(frozen=True)
class Prepared:
    """A scenario ready to run: its plan, compiled scene, controller, the guard's verdict and the
    sensing the controller reads through (a perturbation's sensor noise included)."""

    scenario: Scenario
    plan: Plan
    scene: Scene
    controller: ControllerProtocol
    verdict: guard.Verdict
    sensing: Sensing


def prepare(
    scenario: Scenario,
    controller: str | None = None,
    duration: float | None = None,
    *,
    perturbation: perturb.Perturbation | None = None,
    scene_hook: Callable[[Scene], None] | None = None,
    controller_hook: Callable[[ControllerProtocol], ControllerProtocol] | None = None,
) -> Prepared:
    """Plan, check, build and guard a scenario: everything before its physics (see
    :func:`run_scenario`); the CPU batch runs what this prepares for each of its worlds."""
    pert = perturbation if perturbation is not None and not perturbation.is_nominal else None
    plan = from_scenario(scenario)
    geometry.check(scenario, plan, duration)
    if scenario.physics.timestep == "auto":  # the run's size, checked now its step is chosen
        chosen = scenario.replace(physics={"timestep": auto_timestep(scenario)})
        if duration is not None:
            limits.check_run(chosen.source, chosen.run, chosen.physics, duration, key="--duration")
    if pert is None:
        scene = build_scene(scenario)
    else:
        scene = build_scene(scenario, spec_hook=lambda spec: perturb.add_to_spec(spec, pert))
        perturb.apply_to_model(scene, pert)
    if scene_hook is not None:
        scene_hook(scene)
    ctrl, sensing = _controller(scenario, controller, pert)
    if controller_hook is not None:
        ctrl = controller_hook(ctrl)
    verdict = guard.check(scene, plan, scenario.physics.tip_payload)
    return Prepared(scenario, plan, scene, ctrl, verdict, sensing)


def score(prepared: Prepared, traj: Trajectory) -> Report:
    """The :class:`Report` of a run of ``prepared``: the metrics with the sensing and the guard's
    verdict passed in, judged against the scenario's marks (the same for one-by-one and batched
    runs). The trajectory is left as the runner made it."""
    sc, verdict = prepared.scenario, prepared.verdict
    report = metrics.report(
        traj,
        sensing_used=describe_sensing(prepared.sensing),
        guard=verdict.to_dict(),
        refused=verdict.refused,
    )
    return report.judged(check_expectations(report, sc.expect))


def replay_gravity(scenario: Scenario) -> tuple[float, float, float]:
    """The gravity of a replay in the robot's base frame: its robot file's, else the scenario's
    magnitude against the straight arm (standing up)."""
    if scenario.gravity_base is not None:
        return scenario.gravity_base
    return (0.0, 0.0, -float(scenario.physics.gravity))


def run_replay(
    scenario: Scenario, duration: float | None = None
) -> tuple[replay.ReplayResult, dict[str, Any]]:
    """Replay a ``kind = "replay"`` scenario's recording on its arm: ``(result, report)``.

    The samples kept are those whose pattern matches ``[plan] patterns``, the first
    ``max_samples`` of them, and (``duration``, s) those within that time of the first kept.
    """
    p = scenario.plan
    assert isinstance(p, ReplayPlan) and scenario.recording is not None
    data = recording.read(p.recording, scenario.recording)
    rows = np.array([i for i, lab in enumerate(data.labels) if re.search(p.patterns, lab)])
    if rows.size == 0:
        raise ScenarioError(
            f"{scenario.source}: [plan] patterns: {p.patterns!r} matches no sample of {p.recording}"
        )
    rows = rows[: p.max_samples]
    data = data.subset(rows)
    if duration is not None:
        data = data.subset(np.flatnonzero(data.time <= duration))
    gravity = replay_gravity(scenario)
    if p.mode == "dynamic":
        ph = scenario.physics
        step = auto_timestep(scenario) if ph.timestep == "auto" else ph.timestep
        result = replay.replay_dynamic(
            scenario.arm, data, scenario.recording, gravity,
            timestep=step, integrator=ph.integrator,
        )  # fmt: skip
    else:
        result = replay.replay_quasi_static(scenario.arm, data, scenario.recording, gravity)
    numbers = replay.report(result)
    bad = numbers["unconverged_samples"]
    status = "completed"
    if "unstable_at_s" in numbers:
        status = f"unstable at t = {numbers['unstable_at_s']:.4f} s"
    elif bad:
        status = f"unconverged: {bad} of {numbers['samples']} samples"
    out: dict[str, Any] = {
        "scenario": scenario.name,
        "kind": "replay",
        "mode": p.mode,
        "robot": scenario.robot,
        "recording": p.recording,
        "status": status,
        **numbers,
        "gravity_m_per_s2": list(gravity),
    }
    out["expectations"] = check_expectations(out, scenario.expect)
    out["passed"] = status == "completed" and all(e["ok"] for e in out["expectations"])
    return result, out


def run_scenario(
    scenario: Scenario,
    controller: str | None = None,
    duration: float | None = None,
    progress: bool = True,
    *,
    perturbation: perturb.Perturbation | None = None,
    scene_hook: Callable[[Scene], None] | None = None,
    controller_hook: Callable[[ControllerProtocol], ControllerProtocol] | None = None,
) -> tuple[Trajectory, Report]:
    """Plan, build, run and score a scenario: ``(trajectory, report)``.

    ``perturbation`` changes the physics underneath (:mod:`softsim.sim.perturb`: a payload added
    to the spec, stiffness and friction on the model, noise on the controller's measurements)
    while plan, gains and the controllers' model stay nominal. ``scene_hook(scene)`` may change
    the compiled model in place before the run and ``controller_hook(controller)`` may wrap the
    controller, so a study changes what it needs and keeps the rest as ``softsim run`` has it.
    :func:`softsim.sim.checks.guard.check` runs first: a plan no controller can hold (the statics
    need more than the motors' tension) is refused (status ``"refused: ..."``) instead of simulated.
    """
    prep = prepare(
        scenario,
        controller,
        duration,
        perturbation=perturbation,
        scene_hook=scene_hook,
        controller_hook=controller_hook,
    )
    if prep.verdict.refused is not None:  # one control tick at rest, so the report has its shape
        duration, preroll = 1.0 / prep.controller.rate, 0.0
    else:
        duration = duration if duration is not None else scenario.run.duration
        preroll = scenario.run.preroll
    traj = run(
        prep.scene,
        prep.plan,
        prep.controller,
        duration=duration,
        record_rate=scenario.run.record_rate,
        progress=progress,
        scenario=scenario,
        preroll=preroll,
    )
    return traj, score(prep, traj)
