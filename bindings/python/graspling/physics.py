"""graspling.physics: The engine-neutral world: shapes, bodies, joints, springs, batched state and contact readout, backends (C++ ``core/physics``).

Units: metres, kilograms, seconds, radians, newtons. Every name here is the C++ library's,
bound in ``graspling._graspling.physics``.
"""

from ._graspling.physics import *  # noqa: F403  (the C++ library's names)
