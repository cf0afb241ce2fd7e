"""The run loop's measurement against its definition, written out with arrays.

:class:`softsim.sim.runner.Measurer` takes short cuts (a hole frame that only flips axes applied as
signs, the entry crossing searched in Python floats); here every field is computed the plain way
from the model's state: points through the scene's hole transform, the segments' relative
rotations, the first crossing of the entry plane by linear interpolation between bodies.
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from softsim import scenario
from softsim.control import segment_bending
from softsim.pipeline import build_scene
from softsim.sim.runner import Measurer


def _bent_state(name: str, depth: float) -> tuple[object, mujoco.MjData]:
    """The scenario's scene with the arm pushed ``depth`` (m) along the slide and every joint
    bent a little, so that the backbone crosses the entry plane and no field is trivial."""
    scene = build_scene(scenario.load(name))
    m = scene.model
    d = mujoco.MjData(m)
    rng = np.random.default_rng(3)
    hinge = m.jnt_type == mujoco.mjtJoint.mjJNT_HINGE
    for j in np.flatnonzero(hinge):
        d.qpos[m.jnt_qposadr[j]] = rng.uniform(-0.02, 0.02)
    if not scene.slide_locked:
        d.qpos[scene.slide_qpos] = depth
    mujoco.mj_forward(m, d)
    return scene, d


def _entry(body: np.ndarray) -> np.ndarray | None:
    """(x, y) where the polyline of hole-frame points first passes z = 0 from below."""
    z = body[:, 2]
    hits = np.flatnonzero((z[:-1] < 0.0) & (z[1:] >= 0.0))
    if hits.size == 0:
        return None
    j = hits[0]
    f = -z[j] / (z[j + 1] - z[j])
    return body[j, :2] + f * (body[j + 1, :2] - body[j, :2])


@pytest.mark.parametrize(
    ("name", "flips"),
    [("pipe_crossing", True), ("pipe_crossing_horizontal", False)],
)
def test_the_measurement_is_its_definition(name: str, flips: bool) -> None:
    scene, d = _bent_state(name, 0.25)
    meas = Measurer(scene)
    assert (meas.sign is not None) == flips  # both ways of applying the frame are exercised
    got = meas(d)
    h = scene.hole_from_world
    tip = scene.to_hole(d.site_xpos[scene.tip_site])
    np.testing.assert_allclose(got.tip, tip, rtol=0, atol=1e-15)
    axis = h[:3, :3] @ d.site_xmat[scene.tip_site].reshape(3, 3)[:, 2]
    np.testing.assert_allclose(got.tip_axis, axis, rtol=0, atol=1e-15)
    ends = d.xmat[scene.segment_end_bodies].reshape(-1, 3, 3)
    np.testing.assert_allclose(got.bending, segment_bending(ends), rtol=0, atol=1e-12)
    entry = _entry(scene.to_hole(d.xpos[scene.backbone_bodies]))
    assert entry is not None, "the state was meant to cross the entry plane"
    np.testing.assert_allclose(got.entry, entry, rtol=0, atol=1e-15)
    assert got.insertion == pytest.approx(0.25, abs=0)
    np.testing.assert_array_equal(got.tendon_length, d.ten_length[scene.tendons])
    np.testing.assert_array_equal(got.tendon_tension, -d.actuator_force[scene.tendon_actuators])


def test_no_crossing_gives_no_entry() -> None:
    scene, d = _bent_state("pipe_crossing", 0.0)
    body = scene.to_hole(d.xpos[scene.backbone_bodies])
    assert _entry(body) is None  # withdrawn: the whole arm is on the near side
    assert Measurer(scene)(d).entry is None
