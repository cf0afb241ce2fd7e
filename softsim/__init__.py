"""softsim: a MuJoCo testbed for tendon-driven soft manipulators.

Modal-backbone inverse kinematics and head-traction path following (SPEC in the project docs), a
procedurally generated MuJoCo model of the vertebra-chain arm and its narrow environment, and
metrics that compare what the kinematics promised with what the physics did.
"""

from softsim.design import ArmDesign, Backbone, DesignError

__all__ = ["ArmDesign", "Backbone", "DesignError"]
__version__ = "0.1.0"
