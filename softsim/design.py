"""Arm design: the one source of truth for the kinematic model and the MJCF generator.

Every number that both the kinematics and the physics use is read from :class:`ArmDesign`.
All values are SI (metres, radians, kilograms, pascals, newtons).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from softsim.errors import InputError


class DesignError(InputError):
    """A design parameter is out of range; the message names the field, value and expectation."""


SPAN_CLOSURE = 1.71
"""Automatic flexure gap: a tendon's free span closes at this multiple of theta_max per joint."""


def _frozen(a: np.ndarray) -> np.ndarray:
    """Mark an array read-only: cached design properties are shared by every caller."""
    a.setflags(write=False)
    return a


def _positive(name: str, value: float) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise DesignError(f"{name}: expected a number, got {value!r}") from None
    if not math.isfinite(v) or v <= 0.0:
        raise DesignError(f"{name}: expected a finite value > 0, got {value!r}")
    return v


def _positive_int(name: str, value: int, minimum: int = 1) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer):
        raise DesignError(f"{name}: expected an integer >= {minimum}, got {value!r}")
    if value < minimum:
        raise DesignError(f"{name}: expected an integer >= {minimum}, got {value!r}")
    return int(value)


@dataclass(frozen=True)
class Backbone:
    """Elastic rod that carries the vertebrae; its section and material give the stiffness.

    Defaults: a superelastic NiTi rod of 3 mm diameter (E = 50 GPa, nu = 0.33, 6450 kg/m^3), the
    usual backbone of tendon-driven continuum arms (Rao et al. 2021). The paper's printed body does
    not state its stiffness; this rod gives EI = 0.20 N m^2, so a 120 deg bend of a 0.25 m segment
    needs about 170 N at a 10 mm pitch radius (Dyneema tendons hold 400 N), while the arm's own
    weight bends it by millimetres, not metres. Its surface strain at theta_max stays near 1.3%.
    """

    youngs_modulus: float = 50e9
    poisson_ratio: float = 0.33
    radius: float = 0.0015
    inner_radius: float = 0.0
    density: float = 6450.0

    def __post_init__(self) -> None:
        _positive("backbone.youngs_modulus", self.youngs_modulus)
        _positive("backbone.radius", self.radius)
        _positive("backbone.density", self.density)
        nu = float(self.poisson_ratio)
        if not (-1.0 < nu < 0.5):
            raise DesignError(
                f"backbone.poisson_ratio: expected a value in (-1, 0.5), got {self.poisson_ratio!r}"
            )
        ri = float(self.inner_radius)
        if not (0.0 <= ri < float(self.radius)):
            raise DesignError(
                f"backbone.inner_radius: expected 0 <= inner_radius < radius ({self.radius} m), "
                f"got {self.inner_radius!r}"
            )

    @property
    def area(self) -> float:
        """Cross-section area (m^2)."""
        return math.pi * (self.radius**2 - self.inner_radius**2)

    @property
    def second_moment(self) -> float:
        """Second moment of area I about a diameter (m^4)."""
        return math.pi / 4.0 * (self.radius**4 - self.inner_radius**4)

    @property
    def polar_moment(self) -> float:
        """Polar moment J = 2 I of a circular (hollow) section (m^4)."""
        return 2.0 * self.second_moment

    @property
    def shear_modulus(self) -> float:
        """G = E / (2 (1 + nu)) of an isotropic material (Pa)."""
        return self.youngs_modulus / (2.0 * (1.0 + self.poisson_ratio))

    @property
    def bending_stiffness(self) -> float:
        """EI (N m^2)."""
        return self.youngs_modulus * self.second_moment

    @property
    def torsional_stiffness(self) -> float:
        """GJ (N m^2)."""
        return self.shear_modulus * self.polar_moment

    @property
    def mass_per_length(self) -> float:
        """Linear density of the rod (kg/m)."""
        return self.density * self.area


def default_tendon_angles(
    n_segments: int, tendons_per_segment: int
) -> tuple[tuple[float, ...], ...]:
    """SPEC 3.1 layout: k holes at 2pi/k spacing, each segment's set turned clockwise by 2pi/(kn).

    For the paper's arm (3 segments, 4 tendons) that is offsets 0, -30, -60 deg plus j * 90 deg, so
    the twelve holes are distinct and equally spaced at 30 deg.
    """
    spacing = 2.0 * math.pi / tendons_per_segment
    step = spacing / n_segments
    return tuple(
        tuple(-i * step + j * spacing for j in range(tendons_per_segment))
        for i in range(n_segments)
    )


@dataclass(frozen=True)
class ArmDesign:
    """Geometry, actuation and material of an n-segment tendon-driven arm.

    Attributes:
        segment_lengths: arc length of each segment, proximal first (m). Default three of 0.25 m,
            the paper's arm (total 0.75 m reaches its three targets, SPEC 8.3).
        outer_radius: radius of the vertebra discs (m). 12.5 mm so the 25 mm arm passes the
            experiment's 30 mm entry hole with 2.5 mm per side.
        pitch_radius: radius of the tendon holes (m). 10 mm, inside the outer radius (SPEC 3.1).
        tendons_per_segment: tendons anchored at each segment's last disc (>= 3). Default 4.
        tendon_angles: hole angle of every tendon, per segment (rad). ``None`` gives SPEC 3.1.
        vertebrae_per_segment: discs per segment in the physics model (the segment's base disc
            belongs to the segment before). Default 10: the physics benchmark's choice.
        links_per_vertebra: rigid backbone links between neighbouring discs (default 1).
        flexure_gap: axial distance from each flexure (joint) plane to the point where a tendon
            leaves its hole on either side (m). The paper's printed body is a row of serrated
            vertebrae whose tendon holes run almost up to the narrow slots where it flexes; a
            tendon is free only across the slot, so it keeps its moment arm (kappa = T r / EI)
            where a tendon strung from disc centre to disc centre would bend the arm ~10% more at
            90 deg. The inner tendon's free span closes when a joint turns by
            :attr:`span_closure_angle` = 2 atan(gap / r); beyond that the model is not valid.
            ``None`` puts the closure at 1.71 theta_max / (N m), well past any bend the IK
            commands: gap = r tan(1.71 theta_max / (2 N m)) (1.8 mm for the default arm).
        disc_thickness: axial thickness of a vertebra disc (m), 3 mm.
        disc_density: density of the printed discs (kg/m^3), PLA 1240.
        max_tension: largest tendon tension an actuator may apply (N). 200 N: half the 400 N the
            paper's Dyneema cables hold.
    """

    segment_lengths: tuple[float, ...] = (0.25, 0.25, 0.25)
    outer_radius: float = 0.0125
    pitch_radius: float = 0.010
    tendons_per_segment: int = 4
    tendon_angles: tuple[tuple[float, ...], ...] | None = None
    vertebrae_per_segment: int = 10
    links_per_vertebra: int = 1
    flexure_gap: float | None = None
    theta_max: float = math.radians(120.0)
    backbone: Backbone = field(default_factory=Backbone)
    disc_thickness: float = 0.003
    disc_density: float = 1240.0
    max_tension: float = 200.0

    def __post_init__(self) -> None:
        lengths = self.segment_lengths
        if isinstance(lengths, str) or not isinstance(lengths, Sequence | np.ndarray):
            raise DesignError(
                f"segment_lengths: expected a sequence of lengths in metres, got {lengths!r}"
            )
        if len(lengths) < 1:
            raise DesignError("segment_lengths: expected at least one segment, got none")
        clean = tuple(_positive(f"segment_lengths[{i}]", v) for i, v in enumerate(lengths))
        object.__setattr__(self, "segment_lengths", clean)
        _positive("outer_radius", self.outer_radius)
        _positive("pitch_radius", self.pitch_radius)
        if self.pitch_radius >= self.outer_radius:
            raise DesignError(
                f"pitch_radius: expected a value below outer_radius ({self.outer_radius} m), "
                f"got {self.pitch_radius!r}"
            )
        k = _positive_int("tendons_per_segment", self.tendons_per_segment, minimum=3)
        _positive_int("vertebrae_per_segment", self.vertebrae_per_segment, minimum=1)
        _positive_int("links_per_vertebra", self.links_per_vertebra, minimum=1)
        tm = _positive("theta_max", self.theta_max)
        if tm >= 2.0 * math.pi:
            raise DesignError(
                f"theta_max: expected a value in (0, 2 pi) rad, got {self.theta_max!r}"
            )
        if not isinstance(self.backbone, Backbone):
            raise DesignError(
                f"backbone: expected a softsim.design.Backbone, got {self.backbone!r}"
            )
        self._resolve_flexure_gap()
        _positive("disc_thickness", self.disc_thickness)
        _positive("disc_density", self.disc_density)
        _positive("max_tension", self.max_tension)
        n = len(clean)
        if self.tendon_angles is None:
            angles = default_tendon_angles(n, k)
        else:
            angles = self._check_angles(self.tendon_angles, n, k)
        object.__setattr__(self, "tendon_angles", angles)

    def _resolve_flexure_gap(self) -> None:
        joints = self.vertebrae_per_segment * self.links_per_vertebra
        least = self.pitch_radius * math.tan(self.theta_max / (2 * joints))
        most = 0.5 * min(self.segment_lengths) / joints
        if self.flexure_gap is None:
            gap = self.pitch_radius * math.tan(SPAN_CLOSURE * self.theta_max / (2 * joints))
            if gap > most:
                raise DesignError(
                    f"flexure_gap: the automatic gap {gap:.6g} m (for theta_max "
                    f"{math.degrees(self.theta_max):.6g} deg over {joints} joints per segment) "
                    f"exceeds half the joint spacing ({most:.6g} m); use fewer vertebrae or a "
                    "smaller theta_max"
                )
        else:
            gap = _positive("flexure_gap", self.flexure_gap)
            if not least < gap <= most:
                raise DesignError(
                    f"flexure_gap: expected a value in ({least:.6g}, {most:.6g}] m (wide enough "
                    "that a tendon's free span stays open when a segment bends to theta_max, at "
                    f"most half the joint spacing), got {self.flexure_gap!r}"
                )
        object.__setattr__(self, "flexure_gap", gap)

    @property
    def span_closure_angle(self) -> float:
        """Joint bend (rad) at which the inner tendon's free span across a flexure closes.

        2 atan(flexure_gap / pitch_radius); past it the tendon would pass through the joint, so
        the physics model is only valid for smaller bends per joint.
        """
        return 2.0 * math.atan(float(self.flexure_gap) / self.pitch_radius)

    @staticmethod
    def _check_angles(value: object, n: int, k: int) -> tuple[tuple[float, ...], ...]:
        try:
            arr = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            raise DesignError(
                f"tendon_angles: expected {n} rows of {k} angles in radians, got {value!r}"
            ) from None
        if arr.shape != (n, k):
            raise DesignError(
                f"tendon_angles: expected shape ({n}, {k}) (segments x tendons_per_segment), "
                f"got shape {arr.shape}"
            )
        if not np.all(np.isfinite(arr)):
            raise DesignError("tendon_angles: expected finite angles, got a NaN or infinity")
        for i, row in enumerate(arr):
            c = np.stack([np.cos(row), np.sin(row)], axis=1)
            if np.linalg.matrix_rank(c, tol=1e-6) < 2:
                raise DesignError(
                    f"tendon_angles[{i}]: the tendons of a segment must not all lie on one line "
                    f"through the backbone (it could not bend in every plane), got {row.tolist()}"
                )
        return tuple(tuple(float(a) for a in row) for row in arr)

    @property
    def n_segments(self) -> int:
        """Number of segments n."""
        return len(self.segment_lengths)

    @property
    def n_tendons(self) -> int:
        """Total number of tendons (n * k)."""
        return self.n_segments * self.tendons_per_segment

    @cached_property
    def lengths(self) -> np.ndarray:
        """Segment lengths as a read-only array (m)."""
        return _frozen(np.asarray(self.segment_lengths, dtype=float))

    @property
    def total_length(self) -> float:
        """L_tot, the arm's arc length (m)."""
        return float(sum(self.segment_lengths))

    @cached_property
    def angles(self) -> np.ndarray:
        """Tendon hole angles as a read-only (n, k) array (rad)."""
        return _frozen(np.asarray(self.tendon_angles, dtype=float))

    @property
    def equal_lengths(self) -> bool:
        """True when all segments have the same length (exact head traction, SPEC 6.5)."""
        return bool(np.allclose(self.lengths, self.lengths[0], rtol=0.0, atol=1e-12))

    @cached_property
    def vertebra_spacing(self) -> np.ndarray:
        """Distance between neighbouring discs in each segment (m)."""
        return _frozen(self.lengths / self.vertebrae_per_segment)

    @cached_property
    def antagonistic_pairs(self) -> bool:
        """True when every tendon has an opposite partner (k even, holes at beta and beta + pi)."""
        k = self.tendons_per_segment
        if k % 2:
            return False
        a = self.angles
        diff = np.angle(np.exp(1j * (a[:, k // 2 :] - a[:, : k // 2] - np.pi)))
        return bool(np.all(np.abs(diff) < 1e-9))

    @property
    def n_motors(self) -> int:
        """Motors needed: one per antagonistic pair where there are pairs, else one per tendon."""
        return self.n_tendons // 2 if self.antagonistic_pairs else self.n_tendons

    @property
    def bending_stiffness(self) -> float:
        """EI of the backbone (N m^2)."""
        return self.backbone.bending_stiffness

    @property
    def torsional_stiffness(self) -> float:
        """GJ of the backbone (N m^2)."""
        return self.backbone.torsional_stiffness

    @property
    def disc_mass(self) -> float:
        """Mass of one vertebra disc (kg), a solid cylinder of outer_radius and disc_thickness."""
        return self.disc_density * math.pi * self.outer_radius**2 * self.disc_thickness
