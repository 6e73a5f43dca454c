"""graspling.touch: Soft finger pads and the touch channels (Meissner N, Pacinian m, slip m/s per pad link; touch per hand part), the grasp reflex, tactile rewards and the stable-grasp test (C++ ``core/touch``).

Units: metres, kilograms, seconds, radians, newtons. Every name here is the C++ library's,
bound in ``graspling._graspling.touch``.
"""

from ._graspling.touch import *  # noqa: F403  (the C++ library's names)
