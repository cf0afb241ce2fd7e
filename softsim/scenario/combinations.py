"""Keys that are valid alone but mean nothing together: refused when a scenario is loaded.

Each table checks its own keys (:mod:`softsim.scenario.tables`); this module checks the keys of
several tables against each other, so that a scenario never asks for something the run would
quietly do otherwise. Every refusal names the file, the table, the key, the value and what was
expected, like every other scenario error:

- ``[control] rate`` at most one command per physics step, 1 / ``[physics] timestep`` (the
  runner rounds a tick to whole steps, so a faster rate would silently run at that one);
- ``tip_gain``, ``shape_gain``, ``entry_gain`` at most :data:`INTEGRAL_STEP_LIMIT` x ``rate``:
  the closed loop integrates ``gain / rate`` of the error into its correction each tick, and a
  discrete integrator whose step exceeds twice the error overshoots by more than the error every
  tick (``|1 - k / rate| > 1``), so the loop diverges whatever the arm does;
- ``sensor_rate`` at most ``rate`` (the controller reads its sensor once a tick) and
  ``[run] record_rate`` at most the control tick rate (the runner records at ticks);
- ``pretension`` at most ``[arm] max_tension`` (the motors cannot pull it);
- ``[expect]`` marks that need what the scenario lacks: an environment for the hole and contact
  marks, a path for the tip's path deviation (a line, arc or traction plan), a traction plan for
  the body's path deviation (otherwise the run reports None and the mark could never be met), a
  replay for the replay's marks, and a plan for every other mark (a replay reports only its
  own, :data:`REPLAY_MARKS`).

:func:`sensing_is_read` refuses sensing keys for a controller that reads no sensor; the
pipeline calls it with the controller it makes (a user's controller says whether it measures).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from softsim.checks.tables import ScenarioError

if TYPE_CHECKING:
    from softsim.scenario.loader import Scenario

DEFAULT_TIMESTEP = 0.01
"""The MJCF builder's timestep (s) when ``[physics] timestep`` is unset
(``softsim.mjcf.ModelOptions().timestep``, which a test holds equal to this)."""
INTEGRAL_STEP_LIMIT = 2.0
"""Largest closed-loop gain in units of the control rate (module docstring)."""
MEASURING_FREE = ("open_loop", "compensated")
"""Shipped controllers that read no sensor: they play the plan's commands."""
NEEDS_ENVIRONMENT = (
    "hole_clearance_min_mm",
    "hole_rim_contacts",
    "nesf_contacts",
    "nesf_penetration_max_mm",
)
"""``[expect]`` marks of the environment's hole and contacts."""
REPLAY_MARKS = ("tip_rmse_mm", "tip_rmse_registered_mm", "tip_error_max_mm")
"""``[expect]`` marks a replay reports (the marker against the recording)."""


def tick_rate(scenario: Scenario) -> float:
    """The control tick rate the runner will use (Hz): ``rate`` rounded to whole physics steps
    (an ``"auto"`` step divides the tick, so the rate stays as asked)."""
    if scenario.physics.timestep == "auto":
        return scenario.control.rate
    dt = scenario.physics.timestep or DEFAULT_TIMESTEP
    return 1.0 / (max(1, round(1.0 / (scenario.control.rate * dt))) * dt)


def check(scenario: Scenario) -> None:
    """Refuse the combinations of the module docstring (a :class:`ScenarioError`)."""
    c, source = scenario.control, scenario.source
    step = scenario.physics.timestep
    dt = DEFAULT_TIMESTEP if step is None else step
    if isinstance(dt, float) and c.rate > 1.0 / dt * (1.0 + 1e-9):  # "auto" divides the tick
        which = "[physics] timestep" if step is not None else "the default timestep"
        raise ScenarioError(
            f"{source}: [control] rate: expected at most 1 / timestep = {1.0 / dt:g} Hz (one "
            f"command per physics step; {which} is {dt:g} s), got {c.rate!r}"
        )
    most = INTEGRAL_STEP_LIMIT * c.rate
    for name in ("tip_gain", "shape_gain", "entry_gain"):
        gain = getattr(c, name)
        if gain > most:
            raise ScenarioError(
                f"{source}: [control] {name}: expected at most {INTEGRAL_STEP_LIMIT:g} x [control] "
                f"rate = {most:g} 1/s (each tick integrates gain / rate of the error; above 2 the "
                f"integral loop overshoots and diverges), got {gain!r}"
            )
    if c.sensor_rate is not None and c.sensor_rate > c.rate:
        raise ScenarioError(
            f"{source}: [control] sensor_rate: expected at most [control] rate = {c.rate:g} Hz "
            f"(the controller reads its sensor once a tick; leave sensor_rate out to sample every "
            f"tick), got {c.sensor_rate!r}"
        )
    ticks = tick_rate(scenario)
    if scenario.run.record_rate > ticks * (1.0 + 1e-9):
        raise ScenarioError(
            f"{source}: [run] record_rate: expected at most the control tick rate {ticks:g} Hz "
            f"(the run records at control ticks), got {scenario.run.record_rate!r}"
        )
    if c.pretension > scenario.arm.max_tension:
        raise ScenarioError(
            f"{source}: [control] pretension: expected at most [arm] max_tension = "
            f"{scenario.arm.max_tension:g} N (what the motors can pull), got {c.pretension!r}"
        )
    if c.controller in MEASURING_FREE:
        sensing_is_read(scenario, c.controller, measures=False)
    _check_marks(scenario)


def _check_marks(scenario: Scenario) -> None:
    """``[expect]`` marks whose metric this scenario's run cannot measure."""
    kind = scenario.plan.kind
    for key, limit in scenario.expect.items():
        needs = None
        if key in NEEDS_ENVIRONMENT and scenario.environment is None:
            needs = "an [environment] (the scenario has none: no hole, no contacts to measure)"
        elif key == "path_deviation_tip_max_mm" and kind == "targets":
            needs = 'a path to deviate from (a "line", "arc" or "traction" plan, not "targets")'
        elif key == "path_deviation_body_max_mm" and kind != "traction":
            needs = f'a "traction" plan (the body follows no path in a {kind!r} plan)'
        elif key in REPLAY_MARKS[:2] and kind != "replay":
            needs = 'a "replay" plan (a recorded marker to compare with)'
        elif kind == "replay" and key not in REPLAY_MARKS:
            needs = f"a plan to follow (a replay reports only {', '.join(REPLAY_MARKS)})"
        if needs is not None:
            raise ScenarioError(
                f"{scenario.source}: [expect] {key}: a mark that needs {needs}, got {limit!r}"
            )


def sensing_is_read(scenario: Scenario, controller: str, *, measures: bool) -> None:
    """Refuse ``sensing``, ``sensor_noise`` and ``sensor_rate`` for a controller that reads no
    sensor (``measures`` False): the report would record a sensor that nothing reads."""
    if measures:
        return
    c = scenario.control
    given = [
        (name, value)
        for name, value, default in (
            ("sensing", c.sensing, "shape"),
            ("sensor_noise", c.sensor_noise, 0.0),
            ("sensor_rate", c.sensor_rate, None),
        )
        if value != default
    ]
    if given:
        name, value = given[0]
        raise ScenarioError(
            f"{scenario.source}: [control] {name}: controller {controller} reads no sensor, so "
            f"expected no {name} (or a measuring controller such as closed_loop), got {value!r}"
        )
