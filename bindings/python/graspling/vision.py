"""graspling.vision: The retina: where the target is as seen from a fixed point above the arm (C++ ``core/vision``).

Units: metres, kilograms, seconds, radians, newtons. Every name here is the C++ library's,
bound in ``graspling._graspling.vision``.
"""

from ._graspling.vision import *  # noqa: F403  (the C++ library's names)
