"""graspling: an infant-like hand/arm that learns to reach and grasp from touch alone,
on swappable physics engines (Bullet, ODE).

The C++ library does the work; this package binds it in submodules that mirror the C++
folders, and adds the command line (``graspling ...``):

=========================  ===============================================================
``graspling.physics``      worlds, bodies, joints, springs, contacts; the backends
``graspling.body``         the 5-DOF hand/arm: ``ArmSpec``, ``ArmModel``, ``HandArm``
``graspling.control``      the joint PID, a reach, gain tuning
``graspling.scene``        targets (cylinder or mesh), presenter, target sampler
``graspling.vision``       the retina
``graspling.learn``        networks, buffers, annealing, population codes
``graspling.touch``        pads, touch channels, reflex, rewards, the grasp test
``graspling.experiment``   trials, episodes, Stage 1 and 2, the experiment, studies
``graspling.envs``         Gymnasium environments (``import graspling.envs``)
=========================  ===============================================================

The top level keeps the names a script needs first. Units: metres, kilograms, seconds,
radians, newtons.
"""

from __future__ import annotations

import warnings as _warnings

from . import body, control, experiment, learn, physics, scene, touch, vision
from ._graspling import (
    VERSION as _VERSION,
)
from ._graspling import (
    BackendError,
    ConcurrentUseError,
    ConfigError,
    Error,
    FormatError,
    MeshError,
    OutputError,
    PhaseError,
    StaleIdError,
    UnsupportedError,
)
from .body import ArmModel, ArmSpec, HandArm
from .experiment import (
    Episode,
    Experiment,
    ExperimentConfig,
    RunOptions,
    Stage1,
    Stage1Config,
    Stage2,
    Stage2Config,
    TrialSetup,
    run_experiment,
)
from .physics import World, WorldConfig, available_backends, create_world, default_backend
from .reach import reach

# The C++ library's (graspling/version.hpp), generated from CMakeLists.txt like the wheel's.
__version__: str = _VERSION

__all__ = [
    "ArmModel",
    "ArmSpec",
    "BackendError",
    "ConcurrentUseError",
    "ConfigError",
    "Episode",
    "Error",
    "Experiment",
    "ExperimentConfig",
    "FormatError",
    "HandArm",
    "MeshError",
    "OutputError",
    "PhaseError",
    "RunOptions",
    "Stage1",
    "Stage1Config",
    "Stage2",
    "Stage2Config",
    "StaleIdError",
    "TrialSetup",
    "UnsupportedError",
    "World",
    "WorldConfig",
    "available_backends",
    "body",
    "control",
    "create_world",
    "default_backend",
    "experiment",
    "learn",
    "physics",
    "reach",
    "run_experiment",
    "scene",
    "touch",
    "vision",
]

_AREAS = (physics, body, control, scene, vision, learn, touch, experiment)


def __getattr__(name: str) -> object:
    """The flat names of graspling 0.x (``graspling.TouchSystem``): still found, in their
    submodule, with a DeprecationWarning naming it."""
    for area in _AREAS:
        if not name.startswith("_") and hasattr(area, name):
            short = area.__name__.rsplit(".", 1)[-1]
            _warnings.warn(
                f"graspling.{name} moved to graspling.{short}.{name}",
                DeprecationWarning,
                stacklevel=2,
            )
            return getattr(area, name)
    raise AttributeError(f"module 'graspling' has no attribute {name!r}")
