"""graspling: an infant-like hand/arm that learns to reach and grasp from touch alone,
on swappable physics engines (Bullet, ODE).

The C++ library does the work; this package exposes it (``graspling._graspling``) and adds
the command line (``graspling ...``). Units: metres, kilograms, seconds, radians, newtons.
"""

from ._graspling import (  # noqa: F401
    DOF_NAMES,
    ArmController,
    ArmControllerConfig,
    ArmModel,
    ArmSpec,
    BackendError,
    BodyDesc,
    BodyId,
    BodyStates,
    Box,
    Capsule,
    ConfigError,
    Contact,
    ConvexHull,
    Cylinder,
    DigitSpec,
    Error,
    FixedJointDesc,
    HandArm,
    HingeDesc,
    JointId,
    JointStates,
    MotionType,
    PidGains,
    Pose,
    Range,
    ReachOptions,
    ReachResult,
    SegmentSpec,
    Sphere,
    SpringDesc,
    SpringId,
    StaleIdError,
    StepStatus,
    UnsupportedError,
    World,
    WorldConfig,
    available_backends,
    backend_description,
    create_world,
    default_backend,
    run_reach,
)
from ._graspling import (  # noqa: F401
    NelderMeadOptions,
    PidTuningConfig,
    PidTuningResult,
    ReachMeasure,
    reach_measure,
    tune_pid,
    tuned_gains,
)
from .reach import reach  # noqa: F401

__version__ = "0.1.0"
