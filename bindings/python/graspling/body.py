"""graspling.body: The 5-DOF hand/arm: ``ArmSpec`` (lengths m, masses kg, ranges rad) -> ``ArmModel`` (forward kinematics) -> ``HandArm`` built into a world (C++ ``core/body``).

Units: metres, kilograms, seconds, radians, newtons. Every name here is the C++ library's,
bound in ``graspling._graspling.body``.
"""

from ._graspling.body import *  # noqa: F403  (the C++ library's names)
