"""graspling.experiment: Trials and episodes, Stage 1 (reach-to-touch) and Stage 2 (reach-to-grasp), the experiment driver and its config, and the studies (C++ ``core/experiment``).

Units: metres, kilograms, seconds, radians, newtons. Every name here is the C++ library's,
bound in ``graspling._graspling.experiment``.
"""

from ._graspling.experiment import *  # noqa: F403  (the C++ library's names)
