"""Learning curves: PPO (Stable-Baselines3) on the environments, success and return against steps.

Run: ``.venv/bin/python benchmarks/learning.py [--runs bending tendons pipe] [--steps 300000]
[--eval-every 25000] [--episodes 20] [--seed 0] [--curriculum MM,MM_S] [--stack K]
[--out benchmarks/results/learning.md]`` (needs
the ``rl`` extra: install ``torch==2.13.0`` first, a CPU build). Each run trains PPO with an MLP
on the flattened, normalised observations (``FlattenObservation``) of one environment and action
space, single-threaded, and every ``--eval-every`` environment steps plays ``--episodes`` seeded
episodes (seeds 10000, 10001, ...: targets the training never drew by seed) with the
deterministic policy: the success rate, mean return and mean final goal distance are the curve.
It writes the table and a plot (``learning.png`` beside the table), then the speed of one
environment and of a vector of 2 with the ``"bending"`` action space beside the scenario runner's
real-time factor (:mod:`envs`'s timers) and the wall time of each run on this machine.

Runs: ``bending`` and ``tendons`` are TargetReach with those action spaces; ``pipe`` is
PipeCrossing with ``"bending"`` actions.
"""

from __future__ import annotations

import argparse
import json
import multiprocessing
import os
import platform
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MUJOCO_GL", "egl")

import gymnasium
import mujoco
import numpy as np
from _common import cpu_name
from envs import runner_rtf, single_speed, vector_speed

import softsim.envs  # noqa: F401  (registers the ids)
from softsim.atomic import write_text

if TYPE_CHECKING:
    from stable_baselines3.common.base_class import BaseAlgorithm

OUT = Path(__file__).parent / "results" / "learning.md"
RUNS = {
    "bending": ("softsim/TargetReach-v0", {"actions": "bending"}),
    "tendons": ("softsim/TargetReach-v0", {"actions": "tendons"}),
    "pipe": ("softsim/PipeCrossing-v0", {"actions": "bending"}),
}
"""Each run's environment id and constructor arguments."""
EVAL_SEED = 10_000
"""First seed of the evaluation episodes."""
PPO_ARGS: dict[str, Any] = {
    "n_steps": 512,
    "batch_size": 256,
    "n_epochs": 10,
    "learning_rate": 3e-4,
    "gamma": 0.99,
    "gae_lambda": 0.95,
    "clip_range": 0.2,
    "ent_coef": 0.0,
}
"""PPO's hyperparameters (per environment of a vector of :data:`N_ENVS`); the learning rate falls
linearly from this to 0 over the run's budget."""
N_ENVS = 4
"""Environments stepped in turn in one process (``DummyVecEnv``): one core per run."""
NET = [128, 128]
"""Hidden layers of the policy's and the value function's MLPs."""
LOG_STD_INIT = -1.0
"""Initial log standard deviation of the policy's actions (Stable-Baselines3's default is 0: with
the curriculum below, -1 settled the tip on more goals; see docs/envs.md)."""
CURRICULUM: tuple[float, float] | None = (0.02, 1.0)
"""With a tolerance (m) and a speed (m/s): the training environments' ``success_tolerance`` and
``success_speed`` start there and shrink geometrically to the environment's own over the first
:data:`CURRICULUM_SHARE` of the budget (the curriculum knobs of docs/envs.md); the evaluations
always use the environment's own. The speed matters most: under PPO's exploration noise the tip
is seldom as slow as 10 mm/s, and in trial runs a curriculum of the tolerance alone trained the
very same policy as none (no training episode succeeded either way)."""
CURRICULUM_SHARE = 0.6
"""Share of the budget over which the curriculum's tolerance shrinks."""
MARGIN = 0.5
"""The training environments' success thresholds end at this multiple of the environment's own
(below 1: the policy trains to settle closer and slower than the evaluations ask, a margin for a
policy that would otherwise stall just outside them); the evaluations use the environment's own.
With the learning rate of 3e-4, 0.5 raised the mean success over training seeds 0-2 from 28% to
42% at best and from 17% to 32% at the end (docs/envs.md)."""
SAVE: str | None = None
"""A folder to write each run's final policy to (``<run>_seed<seed>.zip``, Stable-Baselines3's
format, for ``PPO.load``), or None."""
STACK = 2
"""Observations the policy sees at once (Gymnasium's ``FrameStackObservation``): with 2 it sees
how the arm moved over the last tick, which one observation (positions, no velocities) hides."""


@dataclass
class Point:
    """One evaluation: steps trained, success rate, mean return and final goal distance."""

    steps: int
    success: float
    mean_return: float
    goal_distance_mm: float
    wall_s: float


@dataclass
class Curve:
    """A run's evaluations and its total wall time."""

    name: str
    env_id: str
    kwargs: dict[str, Any]
    points: list[Point] = field(default_factory=list)
    wall_s: float = 0.0


def make(env_id: str, kwargs: dict[str, Any]) -> gymnasium.Env:
    """The environment as a learner sees it: flattened observations (the last :data:`STACK`
    of them side by side when it is over 1), ``is_success`` logged."""
    env = gymnasium.wrappers.FlattenObservation(gymnasium.make(env_id, **kwargs))
    if STACK > 1:
        env = gymnasium.wrappers.FrameStackObservation(env, STACK)
        env = gymnasium.wrappers.FlattenObservation(env)
    return env


def evaluate(model: BaseAlgorithm, env: gymnasium.Env, episodes: int) -> tuple[float, float, float]:
    """Success rate, mean return and mean final goal distance (mm) of the deterministic policy
    over seeded episodes (each episode's final distance printed, for where the misses are)."""
    ok, returns, dist = 0, [], []
    for k in range(episodes):
        obs, _ = env.reset(seed=EVAL_SEED + k)
        total, done, info = 0.0, False, {}
        while not done:
            action, _ = model.predict(obs, deterministic=True)
            obs, reward, terminated, truncated, info = env.step(action)
            total += float(reward)
            done = terminated or truncated
        ok += bool(info["is_success"])
        returns.append(total)
        dist.append(1e3 * info["goal_distance_m"])
    print("  final goal distances (mm):", " ".join(f"{d:.1f}" for d in sorted(dist)), flush=True)
    return ok / episodes, float(np.mean(returns)), float(np.mean(dist))


def train(name: str, steps: int, eval_every: int, episodes: int, seed: int) -> Curve:
    """Train PPO on one run's environment and evaluate it every ``eval_every`` steps."""
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.vec_env import VecNormalize

    torch.set_num_threads(1)
    env_id, kwargs = RUNS[name]
    curve = Curve(name, env_id, kwargs)
    vec = make_vec_env(lambda: make(env_id, kwargs), n_envs=N_ENVS, seed=seed)
    vec = VecNormalize(vec, norm_obs=False, norm_reward=True, gamma=PPO_ARGS["gamma"])
    ppo = dict(PPO_ARGS)
    lr = float(ppo.pop("learning_rate"))
    model = PPO(
        "MlpPolicy",
        vec,
        learning_rate=lambda remaining: lr * remaining,  # down to 0 at the budget's end
        seed=seed,
        policy_kwargs={"net_arch": NET, "log_std_init": LOG_STD_INIT},
        verbose=0,
        **ppo,
    )
    print(f"{name}: {env_id} {kwargs}, PPO {PPO_ARGS}, log_std_init {LOG_STD_INIT}", flush=True)
    probe = make(env_id, kwargs)
    start = time.perf_counter()

    def point() -> None:
        rate, ret, dist = evaluate(model, probe, episodes)
        p = Point(model.num_timesteps, rate, ret, dist, time.perf_counter() - start)
        curve.points.append(p)
        print(
            f"{name}: {p.steps} steps, success {100 * rate:.0f} %, return {ret:.1f}, "
            f"goal distance {dist:.1f} mm, {p.wall_s:.0f} s",
            flush=True,
        )

    final = (
        MARGIN * probe.unwrapped.success_tolerance,
        MARGIN * probe.unwrapped.success_speed,
    )
    trained = [e.unwrapped for e in vec.venv.envs]

    class Every(BaseCallback):
        def __init__(self) -> None:
            super().__init__()
            self.next = eval_every

        def _on_step(self) -> bool:
            tol, speed = final
            if CURRICULUM is not None:
                done = min(1.0, self.num_timesteps / (CURRICULUM_SHARE * steps))
                tol, speed = (a * (b / a) ** done for a, b in zip(CURRICULUM, final, strict=True))
            for e in trained:
                e.success_tolerance, e.success_speed = tol, speed
            if self.num_timesteps >= self.next:
                self.next += eval_every
                point()
            return True

    point()
    model.learn(total_timesteps=steps, callback=Every())
    if SAVE is not None:
        model.save(Path(SAVE) / f"{name}_seed{seed}.zip")
    if curve.points[-1].steps < model.num_timesteps:
        point()
    curve.wall_s = time.perf_counter() - start
    vec.close()
    probe.close()
    return curve


def _setup(
    runs: dict[str, Any],
    ppo: dict[str, Any],
    log_std: float,
    curriculum: tuple[float, float] | None,
    stack: int = 1,
    margin: float = 1.0,
    save: str | None = None,
) -> None:
    """A worker process's settings (what the command line changed in the parent)."""
    global LOG_STD_INIT, CURRICULUM, STACK, MARGIN, SAVE
    RUNS.update(runs)
    PPO_ARGS.update(ppo)
    LOG_STD_INIT = log_std
    CURRICULUM = curriculum
    STACK = stack
    MARGIN = margin
    SAVE = save


def _train(job: tuple[str, int, int, int, int]) -> Curve:
    return train(*job)


def plot(curves: list[Curve], path: Path) -> None:
    """Success rate and mean return against environment steps, one line per run."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    for c in curves:
        x = [p.steps for p in c.points]
        label = f"{c.env_id.split('/')[1]} {c.kwargs['actions']}"
        ax1.plot(x, [100 * p.success for p in c.points], marker="o", label=label)
        ax2.plot(x, [p.mean_return for p in c.points], marker="o", label=label)
    ax1.set(xlabel="environment steps", ylabel="success (%)", ylim=(-5, 105))
    ax2.set(xlabel="environment steps", ylabel="mean return")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
        ax.legend()
    fig.suptitle("PPO on softsim's environments (deterministic policy, 20 seeded episodes)")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--runs", nargs="+", choices=list(RUNS), default=list(RUNS))
    ap.add_argument("--steps", type=int, default=300_000)
    ap.add_argument("--eval-every", type=int, default=25_000)
    ap.add_argument("--episodes", type=int, default=20)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--speed-steps", type=int, default=1500)
    ap.add_argument("--jobs", type=int, default=1, help="runs trained at once, one process each")
    ap.add_argument("--out", default=str(OUT))
    ap.add_argument(
        "--env", metavar="JSON", default="{}", help="constructor arguments added to every run's"
    )
    ap.add_argument("--ppo", metavar="JSON", default="{}", help="PPO arguments to change")
    ap.add_argument("--log-std", type=float, default=LOG_STD_INIT, help="log_std_init")
    ap.add_argument(
        "--curriculum",
        metavar="MM,MM_S",
        default="none" if CURRICULUM is None else ",".join(f"{1e3 * v:g}" for v in CURRICULUM),
        help="train with the success tolerance (mm) and speed (mm/s) shrinking from these to the "
        "environment's own ('none': the environment's own throughout)",
    )
    ap.add_argument("--stack", type=int, default=STACK, help="observations stacked (frames)")
    ap.add_argument(
        "--margin",
        type=float,
        default=MARGIN,
        help="the training success thresholds end at this multiple of the environment's own",
    )
    ap.add_argument("--save", metavar="DIR", help="write each run's final policy to this folder")
    args = ap.parse_args()
    if args.stack < 1:
        ap.error(f"--stack: expected at least 1, got {args.stack}")
    if not 0.0 < args.margin <= 1.0:
        ap.error(f"--margin: expected a number in (0, 1], got {args.margin}")
    for run in RUNS.values():
        run[1].update(json.loads(args.env))
    curriculum = None
    if args.curriculum != "none":
        try:
            tol, speed = (1e-3 * float(v) for v in args.curriculum.split(","))
        except ValueError:
            ap.error(f"--curriculum: expected MM,MM_S (two numbers), got {args.curriculum!r}")
        curriculum = (tol, speed)
    _setup({}, json.loads(args.ppo), args.log_std, curriculum, args.stack, args.margin, args.save)
    if args.save:
        Path(args.save).mkdir(parents=True, exist_ok=True)
    # the table and the plot are written after the runs: a folder that is not there must not
    # cost them (the plot's savefig does not create it)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    import stable_baselines3
    import torch

    load = os.getloadavg()[0]
    jobs = [(n, args.steps, args.eval_every, args.episodes, args.seed) for n in args.runs]
    if args.jobs > 1:
        # one process per run, each single-threaded; the 'spawn' start keeps torch's and
        # MuJoCo's state out of the children
        context = multiprocessing.get_context("spawn")
        with ProcessPoolExecutor(
            args.jobs,
            mp_context=context,
            initializer=_setup,
            initargs=(RUNS, PPO_ARGS, LOG_STD_INIT, CURRICULUM, STACK, MARGIN, SAVE),
        ) as pool:
            curves = list(pool.map(_train, jobs))
    else:
        curves = [_train(j) for j in jobs]
    out = Path(args.out)
    png = out.with_suffix(".png")
    plot(curves, png)
    lines = [
        "# Learning curves (benchmarks/learning.py)\n",
        f"Machine: {cpu_name()}, {platform.machine()}, Python {platform.python_version()}, "
        f"MuJoCo {mujoco.__version__}, Gymnasium {gymnasium.__version__}, Stable-Baselines3 "
        f"{stable_baselines3.__version__}, PyTorch {torch.__version__}, one thread; load average "
        f"at the start {load:.1f}, at the end {os.getloadavg()[0]:.1f}.\n",
        f"PPO, MlpPolicy {NET} on `FlattenObservation` of the normalised observations"
        + (f" (the last {STACK} side by side, `FrameStackObservation`)" if STACK > 1 else "")
        + ", "
        f"{N_ENVS} environments in one process, reward normalised (`VecNormalize(norm_obs="
        f"False)`), {', '.join(f'{k}={v}' for k, v in PPO_ARGS.items())}, the learning rate "
        f"falling linearly to 0 over the {args.steps} steps, log_std_init={LOG_STD_INIT}; "
        + (
            (
                ""
                if MARGIN == 1.0
                else f"training thresholds {MARGIN:g} times the environment's own; "
            )
            if CURRICULUM is None
            else f"training success tolerance and speed from {CURRICULUM[0] * 1e3:g} mm and "
            f"{CURRICULUM[1] * 1e3:g} mm/s down to "
            + (
                "the environment's own"
                if MARGIN == 1.0
                else f"{MARGIN:g} times the environment's own"
            )
            + f" over the first {CURRICULUM_SHARE:.0%} of the steps (evaluations at the "
            "environment's own); "
        )
        + "training seed "
        f"{args.seed}. Each point: the deterministic policy on {args.episodes} episodes "
        f"(seeds {EVAL_SEED}..{EVAL_SEED + args.episodes - 1}); wall time since the start of "
        "the run, evaluations included.\n",
        f"![learning curves]({png.name})\n",
    ]
    for c in curves:
        args_text = ", ".join(f"{k}={v!r}" for k, v in c.kwargs.items())
        lines += [
            f"## {c.env_id}, {args_text}\n",
            "| environment steps | success | mean return | mean final goal distance (mm) | "
            "wall time (s) |",
            "|---|---|---|---|---|",
        ]
        for p in c.points:
            lines.append(
                f"| {p.steps} | {100 * p.success:.0f} % | {p.mean_return:.1f} | "
                f"{p.goal_distance_mm:.2f} | {p.wall_s:.0f} |"
            )
        best = max(c.points, key=lambda p: (p.success, p.mean_return))
        lines.append(
            f"\nBest: {100 * best.success:.0f} % at {best.steps} steps; final: "
            f"{100 * c.points[-1].success:.0f} %; run wall time {c.wall_s:.0f} s.\n"
        )
    lines += [
        f"## Speed ({args.speed_steps} random-action steps, `actions='bending'`)\n",
        "| environment | one env (steps/s) | vector of 2, sync (steps/s) | one env, real time (x) "
        "| runner, real time (x) |",
        "|---|---|---|---|---|",
    ]
    for env_id in dict.fromkeys(c.env_id for c in curves):
        kw = {"actions": "bending"}
        tick = gymnasium.make(env_id).unwrapped.tick
        one, _ = single_speed(env_id, args.speed_steps, **kw)
        sync = vector_speed(env_id, args.speed_steps, "sync", **kw)
        rtf, _ = runner_rtf(env_id)
        lines.append(f"| {env_id} | {one:.0f} | {sync:.0f} | {one * tick:.1f} | {rtf:.1f} |")
    text = "\n".join(lines) + "\n"
    write_text(out, text)
    print(text)


if __name__ == "__main__":
    main()
