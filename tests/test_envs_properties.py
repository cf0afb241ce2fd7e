"""Property: any constructor argument, reset option or action gives a valid environment, episode
and step, or one clear line of error; never a traceback from NumPy or MuJoCo, never a warning.

Hypothesis draws each from values that are valid, at a bound, out of range or of the wrong type
(as tests/test_properties.py does for scenario files). One environment serves the option and
action draws, so the whole module takes a few seconds.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

pytest.importorskip("gymnasium")

from softsim.envs import TargetReachEnv
from softsim.errors import InputError

BAD = [-1.0, 0.0, math.nan, math.inf, 1e300, "x", None, True, [1.0]]
KWARGS = {
    "actions": ["tendons", "bending", "tip", "joints", 3],
    "normalize": [True, False, 1, "no"],
    "sensing": ["shape", "tip", "tendons", "sonar"],
    "tendon_step": [1e-3, 0.06, 0.07, *BAD],
    "bending_step": [0.01, 2.0, 2.1, *BAD],
    "tip_speed": [0.1, 37.0, 38.0, *BAD],
    "success_tolerance": [2e-3, 0.75, 0.76, *BAD],
    "success_speed": [0.01, *BAD],
    "start_noise": [0.0, 2e-4, 0.07, *BAD],
    "time_limit": [0.02, 0.1, 0.01, 3600.0, 3601.0, *BAD],
    "rim_contact_limit": [0, 10, -1, 2.5, 10**9, True],
    "penetration_limit": [2e-3, 0.0125, 0.013, *BAD],
    "tracking_weight": [0.0, 1.0, 1e6, 1e7, *BAD],
    "tracking_scale": [0.01, 0.75, 0.8, *BAD],
    "progress_weight": [0.0, 100.0, *BAD],
    "rim_penalty": [0.0, 1.0, *BAD],
    "penetration_weight": [0.0, 1000.0, *BAD],
    "success_bonus": [0.0, 1.0, *BAD],
    "render_size": [(32, 32), (16, 16), (15, 32), (32, 5000), "big", (32,)],
    "workspace": [(0.2, 0.5, 0.2, 0.5), (0.0, 0.75, -0.75, 0.75), (0.5, 0.2, 0.2, 0.5), (1, 2)],
    "workspace_radius": [None, 0.05, 1.5, 1.6, *BAD],
}


def _quiet(call: Callable[[], object]) -> object:
    """Run ``call``; it may raise a one-line InputError, nothing else, and warn about nothing."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            result = call()
        except InputError as exc:
            assert "\n" not in str(exc) and len(str(exc)) < 300, str(exc)
            result = exc
    assert not caught, [f"{w.category.__name__}: {w.message}" for w in caught]
    return result


@settings(max_examples=25, deadline=None, derandomize=True)
@given(st.fixed_dictionaries({}, optional={k: st.sampled_from(v) for k, v in KWARGS.items()}))
def test_any_constructor_arguments_give_an_environment_or_one_line(kwargs: dict) -> None:
    env = _quiet(lambda: TargetReachEnv(**kwargs))
    if isinstance(env, InputError):
        return
    obs, _ = env.reset(seed=0)
    assert env.observation_space.contains(obs)
    obs, *_ = env.step(env.action_space.sample())
    assert env.observation_space.contains(obs)


ENV = None


def _env() -> TargetReachEnv:
    global ENV
    if ENV is None:
        ENV = TargetReachEnv(actions="bending")
    return ENV


OPTIONS = st.one_of(
    st.none(),
    st.dictionaries(
        st.sampled_from(["target", "bogus", "seed"]),
        st.one_of(
            st.lists(st.floats(-1.0, 1.0), min_size=3, max_size=3),
            st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=4),
            st.text(max_size=3),
            st.integers(),
        ),
        max_size=2,
    ),
    st.text(max_size=3),
)


@settings(
    max_examples=40,
    deadline=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow],
)
@given(options=OPTIONS, seed=st.one_of(st.none(), st.integers(-5, 2**40), st.just(1.5)))
def test_any_reset_options_give_an_episode_or_one_line(options: object, seed: object) -> None:
    env = _env()
    out = _quiet(lambda: env.reset(seed=seed, options=options))
    if not isinstance(out, InputError):
        assert env.observation_space.contains(out[0])


ACTIONS = st.one_of(
    st.lists(st.floats(allow_nan=True, allow_infinity=True, width=32), min_size=0, max_size=8),
    st.lists(st.floats(-2.0, 2.0), min_size=6, max_size=6),
    st.text(max_size=4),
    st.none(),
    st.integers(),
)


@settings(max_examples=60, deadline=None, derandomize=True)
@given(action=ACTIONS)
def test_any_action_gives_a_step_or_one_line(action: object) -> None:
    env = _env()
    if env._done:
        env.reset(seed=1)
    a = np.asarray(action, dtype=np.float32) if isinstance(action, list) else action
    out = _quiet(lambda: env.step(a))
    if not isinstance(out, InputError):
        assert env.observation_space.contains(out[0])
