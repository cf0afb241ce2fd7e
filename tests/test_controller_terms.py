"""Every term of the controllers (softsim.control) pinned by a short run that fails without it.

The terms: the closed loop's tip task, entry-hole task and shape null-space task; the compensated
controller's feed-forward tension (the rod's stiffness K w and the arm's weight), the slide's weight
feed-forward, and the servo velocity feed-forwards of tendons and slide. Each test's threshold comes
from physics or geometry, or from a measured gap with the margin stated beside it; the numbers in
the comments were measured on the code before issue 11 (``tests/README.md`` lists which mutation
of ``softsim/control`` each test was checked against). The runs are the shipped scenarios made
quicker (a few simulated seconds each).
"""

from __future__ import annotations

import tomllib
from typing import Any

import numpy as np
import pytest

from softsim import control, kinematics, scenario
from softsim.design import ArmDesign
from softsim.pipeline import build_scene, run_scenario
from softsim.sim import settle
from softsim.trajectory import Trajectory

ONE_TARGET = {
    "plan": {"targets": [[0.4, 0.3, 0.4]], "move_time": 1.2, "settle_time": 1.0},
    "run": {"preroll": 0.5},
}
"""The first paper target (SPEC 8.4), reached in 1.2 s and held for 1 s."""
QUICK_CROSSING = {
    "plan": {"speed": 0.1, "du": 0.01, "settle_time": 1.0},
    "run": {"preroll": 0.5},
}
"""The pipe crossing at 0.1 m/s (instead of 0.04) with 10 mm path steps and 1 s of settling."""


def shipped(name: str, **tables: dict[str, Any]) -> scenario.Scenario:
    """A shipped scenario with some of its tables' keys changed (validated like the file)."""
    data = tomllib.loads(scenario.resolve(name).read_text())
    for table, values in tables.items():
        data.setdefault(table, {}).update(values)
    return scenario.from_dict(data, source=name, default_name=name)


def lag(error: np.ndarray, rate: np.ndarray) -> float:
    """Time lag (s) of a servo: minus the slope of the tracking error against the planned rate."""
    slope, _ = np.polyfit(np.ravel(rate), np.ravel(error), 1)
    return float(-slope)


# ----------------------------------------------------------------------------------------------
# closed loop: tip task, entry-hole task, shape task


def test_tip_task_puts_the_tip_on_the_target() -> None:
    """The issue's mark: the tip within 1 mm of a paper target once settled.

    Measured 0.09 mm. Without the tip task the closed loop keeps the compensated controller's
    error, 3.9 mm (the feed-forward alone cannot know the disc chain's exact statics).
    """
    _, rep = run_scenario(shipped("paper_targets", **ONE_TARGET), "closed_loop", progress=False)
    assert rep["status"] == "completed"
    assert rep["tip_error_final_mm"] <= 1.0


@pytest.fixture(scope="module")
def horizontal_crossing() -> tuple[Any, dict[str, Any]]:
    return run_scenario(shipped("pipe_crossing_horizontal", **QUICK_CROSSING), progress=False)


def test_entry_task_keeps_the_horizontal_crossing_off_the_rim(horizontal_crossing) -> None:
    """Geometry: the 25 mm arm passes the 30 mm hole with 2.5 mm per side, touching nothing.

    With gravity across the insertion axis the body sags where it crosses the entry plane; the
    entry task holds it where the plan has it. Measured: no rim contact, 1.62 mm clearance.
    Without the entry task: 116 rim contacts and -0.17 mm (362 contacts in the full-speed run).
    """
    _, rep = horizontal_crossing
    assert rep["status"] == "completed"
    assert rep["hole_rim_contacts"] == 0
    assert rep["hole_clearance_min_mm"] > 0.0


def test_horizontal_crossing_meets_its_marks(horizontal_crossing) -> None:
    """The [expect] marks of scenarios/pipe_crossing_horizontal.toml hold for the quick run too."""
    _, rep = horizontal_crossing
    marks = {e["key"] for e in rep["expectations"]}
    assert {"tip_error_final_mm", "nesf_penetration_max_mm", "hole_rim_contacts"} <= marks
    assert rep["passed"], [e for e in rep["expectations"] if not e["ok"]]


def final_body_deviation(traj: Trajectory) -> float:
    """Largest distance (m) of the simulated backbone from the planned one at the run's end."""
    return float(np.linalg.norm(traj.backbone[-1] - traj.backbone_planned[-1], axis=1).max())


def test_shape_task_pulls_the_body_onto_the_planned_shape() -> None:
    """In the crossing the tip and entry tasks leave freedom; the shape task spends it on the plan.

    Measured on the quick vertical crossing: the body ends 0.40 mm from its planned shape with the
    shape task and 0.62 mm without it (shape_gain = 0, the same run as deleting the term); the
    test asks for at least a fifth less, where the measured gap is a third.
    """
    sc = shipped("pipe_crossing", **QUICK_CROSSING)
    with_task, _ = run_scenario(sc, progress=False)
    off = shipped("pipe_crossing", control={"shape_gain": 0.0}, **QUICK_CROSSING)
    without, _ = run_scenario(off, progress=False)
    assert final_body_deviation(with_task) <= 0.8 * final_body_deviation(without)


# ----------------------------------------------------------------------------------------------
# feed-forward tension: stiffness and gravity

ARM = ArmDesign()
POSE = np.array([[0.6, 0.3], [0.8, 1.2], [0.5, -0.4]])
"""A bent pose (theta, phi per segment, rad): 34, 46 and 29 deg in three different planes."""


def held_tip_error(gravity: tuple[float, float, float]) -> float:
    """Tip distance (m) from POSE's tip when the arm settles under POSE's feed-forward tensions."""
    g = np.asarray(gravity, float)
    masses = control.MassModel.from_design(ARM)
    tension = control.feedforward_tension(POSE, ARM, g, masses, 1.0)
    res = settle(ARM, tensions=tension.reshape(ARM.n_segments, -1), gravity=gravity)
    assert res.converged
    return float(np.linalg.norm(res.tip_position - kinematics.tip_position(POSE, ARM.lengths)))


def test_stiffness_feedforward_holds_a_bent_pose() -> None:
    """Without gravity the tensions must balance the rod's elastic moment K w alone.

    Measured: the settled tip 0.36 mm from the pose's tip (the disc chain is not exactly a
    constant-curvature arc); the bound is about twice that. Without the K w term the tensions are
    the pretension only and the tip ends 589 mm away.
    """
    assert held_tip_error((0.0, 0.0, 0.0)) < 0.8e-3


def test_gravity_feedforward_holds_a_bent_pose_against_its_weight() -> None:
    """Upright arm, gravity against the straight arm: the tensions also carry the arm's weight.

    Measured 8.5 mm (pure tension control of the whole arm, no servo stiffness); without the
    gravity term 172 mm.
    """
    assert held_tip_error((0.0, 0.0, -9.81)) < 17.0e-3


def test_compensated_controller_feeds_the_tension_forward() -> None:
    """Length servos settle T / kp long under tension T; the feed-forward commands that away.

    Measured on the first paper target: 4.0 mm final tip error; without the gravity term 6.5 mm,
    without the tension feed-forward in the servo command 6.5 mm. The bound sits between.
    """
    _, rep = run_scenario(shipped("paper_targets", **ONE_TARGET), "compensated", progress=False)
    assert rep["tip_error_final_mm"] <= 5.2


@pytest.fixture(scope="module")
def compensated_crossing() -> tuple[Any, Any]:
    """The quick vertical crossing, compensated (no feedback to hide a missing feed-forward)."""
    sc = shipped("pipe_crossing", **QUICK_CROSSING)
    traj, _ = run_scenario(sc, "compensated", progress=False)
    return traj, build_scene(sc).model


def test_slide_feedforward_carries_the_arm_weight(compensated_crossing) -> None:
    """Inserting downwards, the slide servo would settle m g / kp short of its command.

    Physics: the weight of what the slide carries over the insertion servo's stiffness (0.69 mm
    here). Measured 0.03 mm at the end with the weight fed forward, 0.72 mm without.
    """
    traj, model = compensated_crossing
    body = model.jnt_bodyid[model.joint("insertion").id]
    kp = float(model.actuator("insertion").gainprm[0])
    sag = float(model.body_subtreemass[body]) * 9.81 / kp
    assert abs(traj.insertion[-1] - traj.insertion_reference[-1]) < 0.25 * sag


# ----------------------------------------------------------------------------------------------
# servo velocity feed-forward


def test_slide_velocity_feedforward_removes_the_damper_lag(compensated_crossing) -> None:
    """A position servo of damping kv lags a ramp by (kv / kp) v; the feed-forward cancels that.

    What is left is one physics step (the command acts on the next step). Measured: 10.5 ms lag
    with the feed-forward, 27 ms without (kv / kp = 17 ms); the bound is one step plus half of
    kv / kp.
    """
    traj, model = compensated_crossing
    act = model.actuator("insertion")
    kv_over_kp = float(-act.biasprm[2] / act.gainprm[0])
    rate = np.gradient(traj.insertion_reference, traj.time)
    moving = np.abs(rate) > 0.2 * np.abs(rate).max()
    error = traj.insertion - traj.insertion_reference
    assert kv_over_kp > 0.0
    assert lag(error[moving], rate[moving]) < model.opt.timestep + 0.5 * kv_over_kp


def test_tendon_velocity_feedforward_removes_the_damper_lag() -> None:
    """The same for the tendon length servos (damped with an implicit integrator only).

    Measured on the first paper target with ``implicitfast``: the taut tendons lag their planned
    chord lengths by 10.4 ms with the feed-forward and 20.4 ms without (kv / kp = 10 ms, one
    step); the bound is one step plus half of kv / kp.
    """
    sc = shipped("paper_targets", physics={"integrator": "implicitfast"}, **ONE_TARGET)
    traj, _ = run_scenario(sc, "compensated", progress=False)
    model = build_scene(sc).model
    act = model.actuator("tendon_s1_0")
    kv_over_kp = float(-act.biasprm[2] / act.gainprm[0])
    planned = kinematics.chord_tendon_dl(traj.config_planned, ARM).reshape(traj.time.size, -1)
    rest = np.repeat(np.cumsum(ARM.lengths), ARM.tendons_per_segment)
    error = traj.tendon_length - (rest + planned)
    rate = np.gradient(planned, traj.time, axis=0)
    used = (np.abs(rate) > 0.2 * np.abs(rate).max()) & (traj.tendon_tension > 0.5)
    assert kv_over_kp > 0.0
    assert lag(error[used], rate[used]) < model.opt.timestep + 0.5 * kv_over_kp
