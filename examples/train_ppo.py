"""Train PPO (Stable-Baselines3) to reach targets with bending-vector actions, then record one.

Run: ``.venv/bin/python examples/train_ppo.py [--steps 300000] [--out results/ppo]`` after
``.venv/bin/pip install torch==2.13.0 && .venv/bin/pip install -e ".[rl]"`` (CPU torch first).
It trains on ``softsim/TargetReach-v0`` with ``actions="bending"``, saves the model, plays 20
seeded episodes and saves the first as a trajectory (``softsim render``, ``softsim view``).
``benchmarks/learning.py`` draws this recipe's curve (``benchmarks/results/learning.md``).
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")

import gymnasium
import torch
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.vec_env import VecNormalize

import softsim.envs

ENV_ID = "softsim/TargetReach-v0"
KWARGS = {"actions": "bending"}


def make() -> gymnasium.Env:
    """The dict observation flattened in the documented order, the last two side by side (one
    holds positions only: two show how the arm moves)."""
    env = gymnasium.wrappers.FlattenObservation(gymnasium.make(ENV_ID, **KWARGS))
    return gymnasium.wrappers.FlattenObservation(gymnasium.wrappers.FrameStackObservation(env, 2))


class Curriculum(BaseCallback):
    """Success tolerance and speed from 20 mm and 1 m/s to half the task's 2 mm and 10 mm/s over
    60% of the budget: exploring, the tip is seldom slow enough; the margin keeps it settling."""

    def __init__(self, steps: int) -> None:
        super().__init__()
        self.span = 0.6 * steps

    def _on_step(self) -> bool:
        f = min(1.0, self.num_timesteps / self.span)  # 0 -> 1: to 1 mm and 5 mm/s, geometrically
        for e in self.training_env.venv.envs:
            e.unwrapped.success_tolerance, e.unwrapped.success_speed = 0.02 * 0.05**f, 0.005**f
        return True


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--steps", type=int, default=300_000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", type=Path, default=Path("results/ppo"))
    args = ap.parse_args()
    torch.set_num_threads(1)  # small networks: one core each is fastest
    vec = make_vec_env(make, n_envs=4, seed=args.seed)
    vec = VecNormalize(vec, norm_obs=False, norm_reward=True)  # rewards scaled, obs already are
    model = PPO(  # the learning rate falls to 0 at the end of the budget
        "MlpPolicy", vec, n_steps=512, batch_size=256, learning_rate=lambda left: 3e-4 * left,
        policy_kwargs={"net_arch": [128, 128], "log_std_init": -1.0}, seed=args.seed, verbose=1,
    )  # fmt: skip
    model.learn(total_timesteps=args.steps, callback=Curriculum(args.steps))
    args.out.mkdir(parents=True, exist_ok=True)
    model.save(args.out / "model.zip")
    env = make()
    episodes = [softsim.envs.record(env, model, seed=10_000 + k) for k in range(20)]
    wins = sum(t.meta["success"] for t in episodes)
    first = episodes[0]
    print(f"success {wins}/20; the first episode: {first.status} at t = {first.time[-1]:.2f} s")
    path = first.save(args.out / "trajectory.npz")
    print(f"softsim render {path} -o {args.out / 'episode.mp4'}")


if __name__ == "__main__":
    main()
