"""Controller building blocks against beam theory and geometry."""

from __future__ import annotations

import math

import numpy as np
import pytest

from softsim import control, kinematics
from softsim.design import ArmDesign
from softsim.plan import Plan

ONE = ArmDesign(segment_lengths=(0.25,))
ARM = ArmDesign()


def test_feedforward_tension_of_one_bent_segment_matches_the_vertebra_chain_statics() -> None:
    """Beam theory for the model's vertebra chain (N joints, tendon free only across the flexures).

    Bent evenly by theta, each joint turns by 2x (x = theta / 2N) and a tendon at the bend's side
    crosses it on a free span from a point a (``flexure_gap``) before the joint plane to a point a
    after it, 2 a cos x - 2 r sin x long; so -dl/dtheta = r cos x + a sin x, and equilibrium with
    the rod, EI theta / L, gives T = EI theta / (L (r cos x + a sin x)). For N -> infinity this is
    the continuous T = EI theta / (L r) (kappa = T r / EI).
    """
    theta = math.radians(60.0)
    big_n, length, r = ONE.vertebrae_per_segment, ONE.segment_lengths[0], ONE.pitch_radius
    gap = ONE.flexure_gap
    x = theta / (2 * big_n)
    expected = ONE.bending_stiffness * theta / (length * (r * math.cos(x) + gap * math.sin(x)))
    t = control.feedforward_tension(
        np.array([[theta, 0.0]]), ONE, np.zeros(3), control.MassModel.from_design(ONE)
    )
    assert t[0] == pytest.approx(expected, rel=1e-5)  # the tendon at beta = 0 pulls
    assert t[1:] == pytest.approx([0.0, 0.0, 0.0], abs=1e-9)
    continuous = ONE.bending_stiffness * theta / (length * r)
    assert t[0] == pytest.approx(continuous, rel=0.02)


def test_feedforward_tension_splits_an_oblique_bend_between_two_tendons() -> None:
    theta, phi = math.radians(30.0), math.radians(30.0)
    t = control.feedforward_tension(
        np.array([[theta, phi]]), ONE, np.zeros(3), control.MassModel.from_design(ONE), 1.0
    )
    # tendons at 0 and 90 deg share the moment as cos 30 : sin 30; the others keep the pretension
    assert (t[0] - 1.0) / (t[1] - 1.0) == pytest.approx(math.sqrt(3.0), rel=0.02)
    assert t[2:] == pytest.approx([1.0, 1.0], abs=1e-6)


def test_gravity_force_of_a_tip_mass_on_a_straight_segment() -> None:
    """A mass m at the tip of a straight segment: bending by w moves it by L w / 2 sideways."""
    masses = control.MassModel(mass=np.array([0.1]), arclength=np.array([0.25]))
    q = control.gravity_forces(np.zeros((1, 2)), ONE, np.array([-9.81, 2.0, -5.0]), masses)
    assert q == pytest.approx([0.1 * -9.81 * 0.125, 0.1 * 2.0 * 0.125], rel=1e-6)


def test_tip_jacobian_of_the_straight_arm() -> None:
    """Bending segment i by dw swings everything beyond its midpoint: lever L_i/2 + L_after."""
    jac = control.tip_jacobians(np.zeros((3, 2)), ARM)
    levers = [0.625, 0.625, 0.375, 0.375, 0.125, 0.125]
    assert np.diag(jac[:2, [0, 1]]) == pytest.approx(levers[:2], rel=1e-6)
    assert jac[0, ::2] == pytest.approx(levers[::2], rel=1e-6)
    assert jac[1, 1::2] == pytest.approx(levers[1::2], rel=1e-6)
    assert jac[2] == pytest.approx(np.zeros(6), abs=1e-6)  # no first-order axial motion


def test_segment_bending_inverts_the_arc_rotation() -> None:
    rng = np.random.default_rng(1)
    config = np.stack([rng.uniform(0.0, 2.0, 3), rng.uniform(-math.pi, math.pi, 3)], axis=1)
    frames = kinematics.chain_frames(config, ARM.lengths)
    w = control.segment_bending(frames[:, :3, :3])
    assert w == pytest.approx(kinematics.bending_vectors(config), abs=1e-9)


def test_entry_arclength_of_a_straight_arm() -> None:
    """At insertion depth d the straight arm crosses the entry plane at arc length L_tot - d."""
    depth = np.array([0.0, 0.1, 0.4])
    s = control.entry_arclength(np.zeros((3, 3, 2)), depth, ARM)
    assert s == pytest.approx(0.75 - depth, abs=1e-9)


def test_damped_pseudo_inverse_and_weights() -> None:
    jac = np.array([[1.0, 1.0]])
    p = control.damped_pinv(jac, damping=0.0)
    assert p[:, 0] == pytest.approx([0.5, 0.5])
    pw = control.damped_pinv(jac, damping=0.0, weights=np.array([1.0, 3.0]))
    assert pw[:, 0] == pytest.approx([0.25, 0.75])  # the cheaper coordinate moves more


def test_plan_interpolates_bending_vectors_linearly() -> None:
    q = np.array([[[0.0, 0.0]] * 3, [[0.2, 0.5]] * 3])
    plan = Plan(
        design=ARM,
        time=np.array([0.0, 2.0]),
        config=q,
        depth=np.zeros(2),
        tip_reference=np.zeros((2, 3)),
        kind="targets",
        state=np.array(["", ""]),
    )
    s = plan.sample(0.5)
    assert s.bending == pytest.approx(0.25 * kinematics.bending_vectors(q[1]))
    assert s.config[:, 1] == pytest.approx([0.5] * 3)  # the plane is kept, the angle scales
    assert plan.sample(5.0).config == pytest.approx(q[1])  # holds its last sample


def test_the_scenario_offers_exactly_the_controllers_there_are() -> None:
    """``[control] controller`` is checked against the scenario's list; ``make`` knows the same."""
    from softsim import scenario

    assert scenario.CONTROLLERS == control.CONTROLLERS == tuple(control.CONTROLLER_CLASSES)
    assert scenario.DEFAULT_CONTROLLER == control.DEFAULT_CONTROLLER
    for name in control.CONTROLLERS:
        assert control.make(name).name == name


def test_the_tick_interpolation_is_a_search_of_the_plan_times() -> None:
    """The controllers' remembered sample (ticks come in order) gives what a fresh search of
    the times gives, for ticks in order, backwards, repeated, outside the plan and at a
    repeated time (a zero-length span)."""
    times = np.array([0.0, 0.5, 0.5, 1.25, 2.0, 4.0])

    def searched(t: float) -> tuple[int, float]:
        i = int(np.searchsorted(times, t, side="right")) - 1
        if i < 0:
            return 0, 0.0
        if i >= times.size - 1:
            return times.size - 1, 0.0
        span = times[i + 1] - times[i]
        return i, (t - times[i]) / span if span > 0.0 else 0.0

    ctrl = control.Controller()
    ctrl._t = times
    rng = np.random.default_rng(0)
    exact = [0.3, 1.0, 1.25, 1.5, 2.0, 3.0, 4.0]  # in order, each on a sample after the last
    ticks = [
        *exact,
        *np.arange(-0.2, 4.5, 0.05),
        4.0,
        0.5,
        0.5,
        -1.0,
        2.0,
        *rng.uniform(-1, 5, 200),
    ]
    for t in ticks:
        assert ctrl._interp(float(t)) == searched(float(t)), t
    ctrl._t = times[:3] * 2.0  # a controller's new times are searched, not the old ones
    assert ctrl._interp(0.75) == (0, 0.75)
