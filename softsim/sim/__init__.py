"""The physics runs: static equilibria of the arm and plans driven through the MuJoCo model.

``softsim.sim.run(scene, plan, controller, ...)`` runs a plan (:mod:`softsim.sim.runner`);
``softsim.sim.settle(design, ...)`` finds a static equilibrium (:mod:`softsim.sim.settle`).
"""

from softsim.sim.runner import Scene, SceneError, build_scene, run, run_scenario
from softsim.sim.settle import SettleResult, SettleWarning, settle

__all__ = [
    "Scene",
    "SceneError",
    "SettleResult",
    "SettleWarning",
    "build_scene",
    "run",
    "run_scenario",
    "settle",
]
