"""graspling.control: The joint-space PID (``ArmController``), a reach and its measures, and the tuning of the gains for speed and accuracy (C++ ``core/control``).

Units: metres, kilograms, seconds, radians, newtons. Every name here is the C++ library's,
bound in ``graspling._graspling.control``.
"""

from ._graspling.control import *  # noqa: F403  (the C++ library's names)
