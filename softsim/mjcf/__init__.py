"""MjSpec builders: the arm (:func:`arm_spec`), the NESF (:func:`environment_spec`), the scene."""

from softsim.mjcf.arm import ArmMetadata, arm_metadata, arm_spec, joint_qpos_for_config
from softsim.mjcf.environment import EnvironmentDesign, Obstacle, environment_spec
from softsim.mjcf.scene import hole_pose, hole_to_world, scene_spec, world_to_hole

__all__ = [
    "ArmMetadata",
    "EnvironmentDesign",
    "Obstacle",
    "arm_metadata",
    "arm_spec",
    "environment_spec",
    "hole_pose",
    "hole_to_world",
    "joint_qpos_for_config",
    "scene_spec",
    "world_to_hole",
]
