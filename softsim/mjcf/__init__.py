"""MjSpec builders: the arm (:func:`arm_spec`), the NESF (:func:`environment_spec`), the scene."""

from softsim.mjcf.arm import ArmMetadata, arm_metadata, arm_spec

__all__ = ["ArmMetadata", "arm_metadata", "arm_spec"]
