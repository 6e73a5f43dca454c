"""graspling.learn: The learning core: networks with reward-weighted training, buffers, annealing schedules, population codes; the reach and perturbation networks (C++ ``core/learn``).

Units: metres, kilograms, seconds, radians, newtons. Every name here is the C++ library's,
bound in ``graspling._graspling.learn``.
"""

from ._graspling.learn import *  # noqa: F403  (the C++ library's names)
