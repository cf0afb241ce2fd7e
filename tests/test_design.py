"""ArmDesign and Backbone: defaults from the spec, section properties, validation messages."""

from __future__ import annotations

import math

import numpy as np
import pytest

from softsim.design import ArmDesign, Backbone, DesignError


def test_defaults_are_the_papers_arm() -> None:
    d = ArmDesign()
    assert d.n_segments == 3 and d.tendons_per_segment == 4 and d.n_tendons == 12
    assert d.total_length == pytest.approx(0.75)
    assert 2 * d.outer_radius < 0.030
    table = np.degrees(d.angles)
    np.testing.assert_allclose(table[:, 0], [0, -30, -60], atol=1e-12)
    np.testing.assert_allclose(np.diff(table, axis=1), 90.0, atol=1e-12)
    holes = np.sort(np.mod(table.ravel(), 360.0))
    np.testing.assert_allclose(np.diff(holes), 30.0, atol=1e-9)
    assert d.antagonistic_pairs and d.n_motors == 6
    assert d.theta_max == pytest.approx(math.radians(120))


def test_backbone_section_properties() -> None:
    b = Backbone(youngs_modulus=2e9, poisson_ratio=0.25, radius=0.004, inner_radius=0.002)
    i = math.pi / 4 * (0.004**4 - 0.002**4)
    assert b.second_moment == pytest.approx(i, rel=1e-12)
    assert b.bending_stiffness == pytest.approx(2e9 * i, rel=1e-12)
    assert b.shear_modulus == pytest.approx(2e9 / 2.5, rel=1e-12)
    assert b.torsional_stiffness == pytest.approx(2e9 / 2.5 * 2 * i, rel=1e-12)
    assert b.mass_per_length == pytest.approx(b.density * math.pi * (0.004**2 - 0.002**2))


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"segment_lengths": ()}, "segment_lengths"),
        ({"segment_lengths": (0.25, -0.1)}, "segment_lengths[1]"),
        ({"segment_lengths": "abc"}, "segment_lengths"),
        ({"outer_radius": 0.0}, "outer_radius"),
        ({"pitch_radius": 0.02}, "pitch_radius"),
        ({"tendons_per_segment": 2}, "tendons_per_segment"),
        ({"vertebrae_per_segment": 0}, "vertebrae_per_segment"),
        ({"links_per_vertebra": 1.5}, "links_per_vertebra"),
        ({"theta_max": 7.0}, "theta_max"),
        ({"theta_max": float("nan")}, "theta_max"),
        ({"tendon_angles": ((0.0, 1.0),)}, "tendon_angles"),
        ({"backbone": "steel"}, "backbone"),
        ({"max_tension": -1}, "max_tension"),
    ],
)
def test_bad_design_names_the_field(kwargs: dict, field: str) -> None:
    with pytest.raises(DesignError) as err:
        ArmDesign(**kwargs)
    assert str(err.value).startswith(field + ":")


def test_collinear_tendons_are_refused() -> None:
    angles = ((0.0, math.pi, 0.0),)
    with pytest.raises(DesignError, match=r"tendon_angles\[0\]"):
        ArmDesign(segment_lengths=(0.2,), tendons_per_segment=3, tendon_angles=angles)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"radius": 0.0}, "backbone.radius"),
        ({"inner_radius": 0.002}, "backbone.inner_radius"),
        ({"poisson_ratio": 0.6}, "backbone.poisson_ratio"),
        ({"youngs_modulus": "x"}, "backbone.youngs_modulus"),
    ],
)
def test_bad_backbone_names_the_field(kwargs: dict, field: str) -> None:
    with pytest.raises(DesignError) as err:
        Backbone(**kwargs)
    assert str(err.value).startswith(field + ":")


def test_any_segment_count_and_custom_angles() -> None:
    d = ArmDesign(segment_lengths=(0.1,) * 5, tendons_per_segment=6)
    assert d.angles.shape == (5, 6) and d.n_motors == 15
    custom = ArmDesign(segment_lengths=(0.2,), tendons_per_segment=3, tendon_angles=((0, 2, 4),))
    assert custom.tendon_angles == ((0.0, 2.0, 4.0),)
    assert not custom.antagonistic_pairs
