"""The environments as a learner uses them (issue 21): action spaces, normalised observations in
their documented order, each reward term, ``is_success``, the time limit in the spec, the seeded
goal, recording an episode as a trajectory, videos, and one clear error for every bad input."""

from __future__ import annotations

import math
import os
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from gymnasium.utils.env_checker import check_env  # noqa: E402
from gymnasium.utils.passive_env_checker import env_render_passive_checker  # noqa: E402

import softsim.envs  # noqa: E402
import softsim.sim.runner  # noqa: E402
from softsim import metrics, scenario  # noqa: E402
from softsim.envs import (  # noqa: E402
    ACTION_SPACES,
    OBSERVATION_ORDER,
    ClosedLoopPolicy,
    PipeCrossingEnv,
    TargetReachEnv,
    VideoRecorder,
    record,
)
from softsim.errors import InputError  # noqa: E402
from softsim.render import load_replay  # noqa: E402
from softsim.trajectory import Trajectory  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
PAPER = scenario.load("paper_targets")
ARM_LENGTH = sum(PAPER.arm.segment_lengths)  # 3 x 0.25 m (the paper's arm)
THETA_MAX = math.radians(120.0)  # the design's bending limit per segment (SPEC)
RATE = PAPER.control.rate  # 50 Hz in paper_targets.toml
# the plan of one TargetReach episode: start hold, one move, the settle, then 2 s of margin
TIME_LIMIT = PAPER.plan.start_hold + PAPER.plan.move_time + PAPER.plan.settle_time + 2.0
ZERO = {
    "tracking_weight": 0.0,
    "progress_weight": 0.0,
    "rim_penalty": 0.0,
    "penetration_weight": 0.0,
    "success_bonus": 0.0,
}
"""Every reward weight off: a test switches on the one term it pins."""


def _hold(env: gymnasium.Env) -> np.ndarray:
    return np.zeros(env.action_space.shape, np.float32)


# spaces ------------------------------------------------------------------------------------------
@pytest.mark.parametrize("actions", ACTION_SPACES)
@pytest.mark.parametrize("env_id", list(softsim.envs.ENV_IDS))
def test_both_checkers_pass_for_every_action_space(env_id: str, actions: str) -> None:
    """Gymnasium's checker and Stable-Baselines3's, without a warning from either. (Gymnasium's
    would also open every declared render mode, "human" among them, which needs a display: the
    rgb_array frames get its render check here, the viewer its own test.)"""
    env = gymnasium.make(env_id, actions=actions, render_mode="rgb_array", render_size=(32, 32))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped, skip_render_check=True)
        env_render_passive_checker(env.unwrapped)
        sb3 = pytest.importorskip("stable_baselines3.common.env_checker")
        sb3.check_env(env.unwrapped, warn=True, skip_render_check=True)
    env.close()
    assert not [str(w.message) for w in caught if "site-packages" in w.filename]


@pytest.mark.parametrize(
    ("env_id", "actions", "size"),
    [
        # 12 tendons (3 segments x 4), one bending vector (2) per segment, a tip velocity (3);
        # the pipe crossing's free slide adds an entry to the first two
        ("softsim/TargetReach-v0", "tendons", 12),
        ("softsim/TargetReach-v0", "bending", 6),
        ("softsim/TargetReach-v0", "tip", 3),
        ("softsim/PipeCrossing-v0", "tendons", 13),
        ("softsim/PipeCrossing-v0", "bending", 7),
        ("softsim/PipeCrossing-v0", "tip", 3),
    ],
)
def test_action_space_sizes(env_id: str, actions: str, size: int) -> None:
    env = gymnasium.make(env_id, actions=actions)
    assert env.action_space.shape == (size,)
    assert np.all(env.action_space.low == -1.0) and np.all(env.action_space.high == 1.0)


def test_bending_actions_bend_the_arm_as_commanded() -> None:
    """A full action on segment 1's first component for 30 steps commands 30 x 0.01 rad; the
    statics hold the arm there against gravity to within a tenth of it."""
    env = TargetReachEnv(actions="bending", bending_step=0.01, normalize=False, start_noise=0.0)
    env.reset(seed=0)
    push = _hold(env)
    push[0] = 1.0
    for _ in range(30):
        obs, *_ = env.step(push)
    for _ in range(50):  # a second to settle (the first mode: 1.26 Hz, zeta 0.2)
        obs, *_ = env.step(_hold(env))
    assert obs["command"][0] == pytest.approx(0.30, abs=1e-6)
    assert obs["command"][1:] == pytest.approx(0.0, abs=1e-6)
    assert obs["bending"][0] == pytest.approx(0.30, abs=0.03)


def test_tip_actions_move_the_tip_along_the_command() -> None:
    """+x at 0.1 m/s for 20 ticks of 0.02 s: 40 mm along x, little across."""
    env = TargetReachEnv(actions="tip", normalize=False, start_noise=0.0)
    obs0, _ = env.reset(seed=0)
    push = np.array([1.0, 0.0, 0.0], np.float32)
    for _ in range(20):
        obs, *_ = env.step(push)
    for _ in range(50):
        obs, *_ = env.step(_hold(env))
    move = obs["tip"].astype(float) - obs0["tip"]
    assert move[0] == pytest.approx(0.04, rel=0.2)
    assert abs(move[1]) < 0.1 * move[0] and abs(move[2]) < 0.3 * move[0]


def test_bending_actions_keep_the_slide_increment() -> None:
    env = PipeCrossingEnv(actions="bending", normalize=False, start_noise=0.0)
    obs0, _ = env.reset(seed=0)
    push = _hold(env)
    push[-1] = 1.0
    for _ in range(5):
        obs, *_ = env.step(push)
    assert obs["command"][-1] - obs0["command"][-1] == pytest.approx(5 * 3e-3, abs=1e-6)


# observations ------------------------------------------------------------------------------------
def test_observations_are_normalised_by_the_documented_scales() -> None:
    target = np.array([0.3, 0.2, 0.4])  # base frame; the hole frame has the base at z = -L
    si_env = TargetReachEnv(normalize=False)
    env = TargetReachEnv()
    si, _ = si_env.reset(seed=5, options={"target": target})
    obs, _ = env.reset(seed=5, options={"target": target})
    goal = (target - [0.0, 0.0, ARM_LENGTH]) / ARM_LENGTH
    assert obs["goal"] == pytest.approx(goal, abs=1e-6)
    # the straight arm stands with its tip near the hole frame's origin
    assert np.abs(obs["tip"]).max() < 0.01
    for _ in range(3):
        obs, *_ = env.step(_hold(env))
        si, *_ = si_env.step(_hold(si_env))
    assert obs["time"][0] == pytest.approx(3 / RATE / TIME_LIMIT, rel=1e-6)
    scales = {"tip": ARM_LENGTH, "bending": THETA_MAX, "goal": ARM_LENGTH, "time": TIME_LIMIT}
    for key, scale in scales.items():
        assert obs[key] * scale == pytest.approx(si[key], rel=1e-5, abs=1e-7), key
        assert env.observation_scale(key) == pytest.approx(scale)
    assert env.observation_space.contains(obs) and si_env.observation_space.contains(si)


@pytest.mark.parametrize("scale", [0.02, 0.005])
def test_goal_offset_is_the_goal_less_the_tip_over_its_scale(scale: float) -> None:
    target = np.array([0.3, 0.2, 0.4])
    env = TargetReachEnv(goal_offset_scale=scale)
    obs, _ = env.reset(seed=5, options={"target": target})
    obs, *_ = env.step(_hold(env))
    tip = obs["tip"] * ARM_LENGTH  # the hole frame: the base at z = -L
    offset = (target - [0.0, 0.0, ARM_LENGTH]) - tip
    assert obs["goal_offset"] == pytest.approx(offset / scale, rel=1e-5)
    assert env.observation_scale("goal_offset") == pytest.approx(scale)


def test_tendon_sensing_is_normalised_by_the_largest_change_and_max_tension() -> None:
    env = TargetReachEnv(sensing="tendons")
    si_env = TargetReachEnv(sensing="tendons", normalize=False)
    obs, _ = env.reset(seed=1)
    si, _ = si_env.reset(seed=1)
    arm = PAPER.arm
    largest = 3 * arm.pitch_radius * THETA_MAX  # a segment-3 tendon, every segment at the limit
    assert obs["tendon_lengths"] * largest == pytest.approx(si["tendon_lengths"], abs=1e-7)
    assert obs["tendon_tensions"] * arm.max_tension == pytest.approx(si["tendon_tensions"])


def test_flat_order_is_the_documented_one() -> None:
    env = gymnasium.make("softsim/PipeCrossing-v0")
    keys = list(env.observation_space.spaces)
    assert keys == [k for k in OBSERVATION_ORDER if k in keys]
    flat = gymnasium.wrappers.FlattenObservation(env)
    vector, _ = flat.reset(seed=0)
    obs = env.unwrapped._observe(
        env.unwrapped._sensor.read(
            softsim.sim.runner.measure(env.unwrapped.scene, env.unwrapped.data)
        )
    )
    assert np.array_equal(vector, np.concatenate([obs[k] for k in keys]))
    for key, where in env.unwrapped.flat_layout():
        assert np.array_equal(vector[where], obs[key])


def test_keys_a_task_does_not_use_are_left_out() -> None:
    """The slide is locked and there is no hole in TargetReach: no insertion, no entry."""
    reach = TargetReachEnv().observation_space.spaces
    pipe = PipeCrossingEnv().observation_space.spaces
    for key in ("insertion", "insertion_reference", "entry"):
        assert key not in reach and key in pipe


# reward, success, limits -------------------------------------------------------------------------
def _rollout(env: gymnasium.Env, action: np.ndarray, steps: int) -> list[tuple[float, dict]]:
    out = []
    for _ in range(steps):
        _, reward, terminated, truncated, info = env.step(action)
        out.append((reward, info))
        if terminated or truncated:
            break
    return out


def test_progress_term_is_the_approach_to_the_goal() -> None:
    env = TargetReachEnv(actions="bending", **{**ZERO, "progress_weight": 40.0})
    _, info = env.reset(seed=2)
    before = info["goal_distance_m"]
    push = _hold(env)
    push[:2] = 1.0
    for reward, info in _rollout(env, push, 40):
        assert reward == pytest.approx(40.0 * (before - info["goal_distance_m"]), abs=1e-12)
        before = info["goal_distance_m"]


def test_tracking_term_is_exp_of_the_error_over_its_scale() -> None:
    env = TargetReachEnv(**{**ZERO, "tracking_weight": 2.0, "tracking_scale": 0.05})
    env.reset(seed=2)
    for reward, info in _rollout(env, _hold(env), 150):  # the reference moves away from the arm
        assert reward == pytest.approx(2.0 * math.exp(-info["tip_error_m"] / 0.05), rel=1e-12)
    assert info["tip_error_m"] > 0.05


def _press_the_rim(**kwargs: float) -> list[tuple[float, dict]]:
    """Full pull on one side at the hole: the body meets the rim (limits off, so it stays)."""
    env = PipeCrossingEnv(rim_contact_limit=10_000, penetration_limit=0.0125, **kwargs)
    env.reset(seed=0)
    action = _hold(env)
    action[0], action[2] = 1.0, -1.0
    return _rollout(env, action, 60)


def test_rim_contact_penalty_is_paid_on_each_step_with_a_contact() -> None:
    steps = _press_the_rim(**{**ZERO, "rim_penalty": 2.5})
    touched = [info["rim_contacts"] > 0 for _, info in steps]
    assert any(touched) and not all(touched)
    assert [r for r, _ in steps] == [-2.5 if t else 0.0 for t in touched]


def test_penetration_term_is_the_depth_times_its_weight() -> None:
    steps = _press_the_rim(**{**ZERO, "penetration_weight": 500.0})
    assert max(info["penetration_m"] for _, info in steps) > 0.0
    for reward, info in steps:
        assert reward == pytest.approx(-500.0 * info["penetration_m"], abs=1e-15)


def test_success_pays_the_steps_left_and_is_reported_as_is_success() -> None:
    env = gymnasium.make("softsim/TargetReach-v0", **{**ZERO, "success_bonus": 0.5})
    policy = ClosedLoopPolicy()
    obs, info = env.reset(seed=3)
    policy.reset(env.unwrapped, 3)
    steps = 0
    while True:
        obs, reward, terminated, truncated, info = env.step(policy(obs))
        steps += 1
        if terminated or truncated:
            break
        assert reward == 0.0 and not info["is_success"]
    assert terminated and info["is_success"] and info["success"]
    assert reward == pytest.approx(0.5 * (round(TIME_LIMIT * RATE) - steps))


def test_success_needs_the_tip_to_be_slow() -> None:
    """The closed loop arrives within 2 mm still moving faster than 1 mm/s: a stricter
    ``success_speed`` ends the episode later, and only once the tip is that slow."""
    runs = {}
    for speed in (0.01, 0.001):
        env = TargetReachEnv(success_speed=speed)
        policy = ClosedLoopPolicy()
        obs, _ = env.reset(seed=4)
        policy.reset(env, 4)
        infos = []
        while True:
            obs, _, terminated, truncated, info = env.step(policy(obs))
            infos.append(info)
            if terminated or truncated:
                break
        assert info["is_success"] and info["tip_speed_m_per_s"] <= speed
        near = [i for i in infos if i["goal_distance_m"] <= 2e-3]
        assert all(i["is_success"] == (i["tip_speed_m_per_s"] <= speed) for i in near)
        runs[speed] = len(infos)
    assert runs[0.001] > runs[0.01]


def test_time_limit_is_in_the_spec_and_frames_play_in_real_time() -> None:
    for env_id in softsim.envs.ENV_IDS:
        env = gymnasium.make(env_id)
        inner = env.unwrapped
        assert env.spec.max_episode_steps == inner.max_episode_steps
        assert inner.max_episode_steps == math.ceil((inner.plan.end_time + 2.0) * RATE - 1e-9)
        assert env.metadata["render_fps"] == pytest.approx(RATE)  # one frame per 20 ms step
    assert gymnasium.make("softsim/TargetReach-v0").spec.max_episode_steps == round(
        TIME_LIMIT * RATE
    )
    env = gymnasium.make("softsim/TargetReach-v0")
    env.reset(seed=0)
    steps = _rollout(env, _hold(env), 1000)
    assert len(steps) == round(TIME_LIMIT * RATE)


# the goal and the seed ---------------------------------------------------------------------------
def test_goals_follow_the_seed_within_the_workspace() -> None:
    env = TargetReachEnv()
    goals = [env.reset(seed=s)[1]["goal_distance_m"] and env.goal.copy() for s in range(20)]
    again = TargetReachEnv()
    again.reset(seed=7)
    assert np.array_equal(again.goal, goals[7])
    assert len({tuple(g) for g in goals}) == 20
    base = np.array(goals) + np.array([0.0, 0.0, ARM_LENGTH])  # hole frame -> base frame
    rho = np.hypot(base[:, 0], base[:, 1])
    assert np.all((rho >= 0.2) & (rho <= 0.5) & (base[:, 2] >= 0.2) & (base[:, 2] <= 0.5))


def test_workspace_radius_draws_goals_around_the_nominal_target() -> None:
    env = TargetReachEnv(workspace_radius=0.03)
    nominal = np.asarray(PAPER.plan.targets[0]) - [0.0, 0.0, ARM_LENGTH]
    dist = []
    for s in range(10):
        env.reset(seed=s)
        dist.append(np.linalg.norm(env.goal - nominal))
    assert max(dist) <= 0.03 and min(dist) < max(dist)


ROLLOUT = """
import hashlib, sys, numpy as np, gymnasium, softsim.envs
for actions in softsim.envs.ACTION_SPACES:
    for seed in map(int, sys.argv[1:]):
        env = gymnasium.make("softsim/TargetReach-v0", actions=actions)
        obs, _ = env.reset(seed=seed)
        h = hashlib.sha256()
        rng = np.random.default_rng(7)
        for _ in range(100):
            action = (0.5 * rng.uniform(-1, 1, env.action_space.shape)).astype(np.float32)
            obs, reward, *_ = env.step(action)
            for k in sorted(obs):
                h.update(obs[k].tobytes())
            h.update(np.float64(reward).tobytes())
        print(actions, seed, h.hexdigest())
"""


def test_same_seed_same_rollout_across_processes() -> None:
    """100 steps of observations and rewards of each action space, bit for bit, in two fresh
    interpreters; another seed gives another rollout."""

    def digests(*seeds: int) -> list[str]:
        out = subprocess.run(
            [sys.executable, "-c", ROLLOUT, *map(str, seeds)],
            capture_output=True,
            text=True,
            check=True,
            timeout=300,
        )
        return out.stdout.split("\n")

    both, again = digests(11, 12), digests(11)
    same = [line for line in both if " 11 " in line]
    assert len(same) == len(ACTION_SPACES) and same == [line for line in again if line]
    for actions in ACTION_SPACES:
        mine = {line.split()[1]: line.split()[2] for line in both if line.startswith(actions)}
        assert mine["11"] != mine["12"], actions


# recording ---------------------------------------------------------------------------------------
def test_record_gives_a_trajectory_render_report_and_view_accept(tmp_path: Path) -> None:
    env = gymnasium.make("softsim/TargetReach-v0")
    traj = record(env, ClosedLoopPolicy(), seed=6)
    inner = env.unwrapped
    assert traj.status == "completed" and traj.meta["success"]
    assert traj.n_samples == round(traj.time[-1] * RATE) + 1
    assert np.array_equal(
        traj.tip_position[-1], softsim.sim.runner.measure(inner.scene, inner.data).tip
    )
    assert np.allclose(traj.targets[-1], inner.goal)
    path = traj.save(tmp_path / "episode.npz")
    loaded = Trajectory.load(path)
    report = metrics.report(loaded)
    assert report["tip_error_final_mm"] <= 2.5  # tolerance plus what the goal tracking leaves
    # the episode ends on success, before the plan's checkpoint time
    assert report["checkpoints_planned"] == 1 and report["status"] == "completed", report
    replay = load_replay(str(path))  # what `softsim view` replays
    overlays = replay.overlays(replay.end)
    assert overlays.path is not None and overlays.targets is not None and overlays.ghost is not None
    still = tmp_path / "last.png"
    cli = [sys.executable, "-m", "softsim.cli", "render", str(path), "-o", str(still)]
    done = subprocess.run(
        [*cli, "--stills", "last", "--width", "64", "--height", "48"],
        capture_output=True,
        text=True,
        timeout=120,
        env={**os.environ, "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl")},
    )
    assert done.returncode == 0, done.stderr
    assert list(tmp_path.glob("last*.png"))


def test_record_takes_a_wrapped_env_and_a_plain_function() -> None:
    env = gymnasium.wrappers.FlattenObservation(
        gymnasium.make("softsim/TargetReach-v0", actions="bending", time_limit=0.2)
    )
    traj = record(env, lambda obs: np.zeros(6, np.float32), seed=0)
    assert traj.n_samples == 11 and traj.status.startswith("time limit")


def test_video_recorder_writes_one_frame_per_step(tmp_path: Path) -> None:
    import imageio_ffmpeg

    env = gymnasium.make(
        "softsim/TargetReach-v0", render_mode="rgb_array", render_size=(64, 48), time_limit=0.2
    )
    env = VideoRecorder(env, tmp_path / "videos")
    env.reset(seed=0)
    _rollout(env, _hold(env), 100)
    env.close()
    (video,) = env.written
    reader = imageio_ffmpeg.read_frames(str(video))
    meta = next(reader)
    frames = sum(1 for _ in reader)
    assert frames == 11 and meta["fps"] == pytest.approx(RATE) and meta["size"] == (64, 48)


def test_human_mode_without_a_display_is_one_line(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    env = TargetReachEnv(render_mode="human")
    with pytest.raises(InputError, match="no display"):
        env.reset(seed=0)


HUMAN = """
import gymnasium, numpy as np, softsim.envs
env = gymnasium.make("softsim/TargetReach-v0", render_mode="human", time_limit=0.2)
env.reset(seed=0)
for _ in range(10):
    env.step(np.zeros(12, np.float32))
viewer = env.unwrapped._viewer
print("viewer", type(viewer).__name__, viewer.is_running())
env.close()
"""


@pytest.mark.slow
@pytest.mark.skipif(
    not Path("/usr/bin/xvfb-run").exists(), reason="xvfb-run is not installed (apt xvfb)"
)
def test_human_mode_opens_softsims_viewer() -> None:
    env = {k: v for k, v in os.environ.items() if k != "MUJOCO_GL"}
    out = subprocess.run(
        ["xvfb-run", "-a", sys.executable, "-c", HUMAN],
        capture_output=True,
        text=True,
        timeout=120,
        env=env,
    )
    assert out.returncode == 0, out.stderr
    assert "viewer Handle True" in out.stdout, out.stdout


# bad input ---------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"actions": "joints"}, "actions: expected one of tendons, bending, tip"),
        ({"normalize": "yes"}, "normalize: expected True or False"),
        ({"bending_step": 3.0}, r"bending_step: expected a finite value in \(0, 2.0944\] rad"),
        ({"tendon_step": 0.1}, r"tendon_step: expected a finite value in \(0, 0.0628"),
        ({"tip_speed": -1.0}, "tip_speed: expected a finite value"),
        ({"success_tolerance": 1.0}, r"success_tolerance: expected a finite value in \(0, 0.75\]"),
        ({"penetration_limit": 0.02}, r"penetration_limit: expected .* \(0, 0.0125\] m"),
        ({"progress_weight": -1.0}, r"progress_weight: expected a finite value in \[0, 1e\+06\]"),
        ({"success_bonus": math.nan}, "success_bonus: expected a finite number"),
        ({"tracking_scale": 0.0}, "tracking_scale: expected a finite value"),
        ({"goal_offset_scale": 1.0}, r"goal_offset_scale: expected a finite value in \(0, 0.75\]"),
        ({"rim_contact_limit": 2.5}, "rim_contact_limit: expected an integer"),
        ({"time_limit": 1e9}, r"time_limit: expected a finite value in \[0.02, 3600\] s"),
        ({"render_size": (8, 8)}, r"render_size\[0\]: expected an integer >= 16"),
        ({"render_size": (64, 100_000)}, r"render_size\[1\]: expected at most 4096"),
        ({"workspace": (0.2, 0.9, 0.2, 0.5)}, r"workspace: expected .* rho_max <= 0.75"),
        ({"workspace": "big"}, "workspace: expected"),
        ({"workspace_radius": 0.0}, "workspace_radius: expected a finite value"),
    ],
)
def test_bad_constructor_arguments_are_one_line_errors(kwargs: dict, match: str) -> None:
    with pytest.raises(InputError, match=match) as err:
        TargetReachEnv(**kwargs)
    assert "\n" not in str(err.value)


@pytest.mark.parametrize(
    ("action", "match"),
    [
        ("left", "action: expected 6 finite numbers"),
        (np.zeros((2, 3)), r"action: expected 6 finite numbers in \[-1, 1\] \(shape \(6,\)\)"),
        (np.full(6, np.nan), "action: expected 6 finite numbers"),
        ([1, 2, "x", 4, 5, 6], "action: expected 6 finite numbers"),
        (None, "action: expected 6 finite numbers"),
    ],
)
def test_bad_actions_are_the_environments_own_error(action: object, match: str) -> None:
    env = TargetReachEnv(actions="bending")
    env.reset(seed=0)
    with pytest.raises(InputError, match=match):
        env.step(action)


@pytest.mark.parametrize(
    ("options", "match"),
    [
        ({"bogus": 1}, "options: unknown 'bogus'; TargetReach accepts target"),
        ({"target": (0.3, 0.2)}, r"options\['target'\]: expected 3 finite coordinates"),
        ({"target": (3.0, 0.0, 0.0)}, r"options\['target'\]: expected a point within"),
        ({"target": (0.0, 0.0, -0.7)}, r"options\['target'\]: the IK finds no solution"),
        ("target", "options: expected a dict or None"),
    ],
)
def test_bad_reset_options_are_refused(options: object, match: str) -> None:
    env = TargetReachEnv()
    with pytest.raises(InputError, match=match):
        env.reset(seed=0, options=options)


def test_pipe_crossing_takes_no_reset_option() -> None:
    with pytest.raises(InputError, match="options: unknown 'target'; PipeCrossing accepts none"):
        PipeCrossingEnv().reset(options={"target": (0, 0, 0)})


def test_controllers_need_the_tendon_space() -> None:
    env = TargetReachEnv(actions="tip")
    env.reset(seed=0)
    with pytest.raises(InputError, match="ClosedLoopPolicy: needs actions='tendons'"):
        ClosedLoopPolicy().reset(env)
