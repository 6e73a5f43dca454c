"""graspling.scene: Targets (the cylinder or a closed mesh), the presenter that holds them, and the target sampler (C++ ``core/scene``).

Units: metres, kilograms, seconds, radians, newtons. Every name here is the C++ library's,
bound in ``graspling._graspling.scene``.
"""

from ._graspling.scene import *  # noqa: F403  (the C++ library's names)
