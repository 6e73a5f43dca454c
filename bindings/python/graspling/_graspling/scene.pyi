"""
Targets (cylinder or mesh), the presenter and the target sampler.
"""
from __future__ import annotations
import collections.abc
import graspling._graspling.body
import graspling._graspling.physics
import numpy
import numpy.typing
import os
import pathlib
import typing
__all__: list[str] = ['CylinderTargetSpec', 'MeshTargetSpec', 'Presenter', 'PresenterConfig', 'Target', 'TargetKind', 'TargetSample', 'TargetSampler', 'TargetSamplerConfig', 'TargetSet', 'TargetSpec', 'TargetStream', 'TouchIkResult', 'load_mesh', 'solve_touch_ik']
class TargetKind:
    """
    What a target is.
    
    Members:
    
      cylinder : the cylinder of TargetSpec.cylinder
    
      mesh : the mesh file of TargetSpec.mesh
    """
    __members__: typing.ClassVar[dict[str, TargetKind]]
    cylinder: typing.ClassVar[TargetKind]
    mesh: typing.ClassVar[TargetKind]
    @typing.overload
    def __eq__(self, other: TargetKind) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: TargetKind) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class CylinderTargetSpec:
    """
    The default target: a cylinder along the body's x (m, kg).
    """
    def __init__(self) -> None:
        ...
    @property
    def length(self) -> float:
        """
        (m, [0.01, 1]) of the cylinder, end to end
        """
    @length.setter
    def length(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mass(self) -> float:
        """
        (kg, > 0) of the target
        """
    @mass.setter
    def mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def radius(self) -> float:
        """
        (m, [0.005, 0.2]) of the cylinder
        """
    @radius.setter
    def radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class MeshTargetSpec:
    """
    A target from a mesh file: scale (m per unit), density (kg/m^3).
    """
    def __init__(self) -> None:
        ...
    @property
    def density(self) -> float:
        """
        (kg/m^3, > 0) the mass is this times the mesh's enclosed volume
        """
    @density.setter
    def density(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def orientation(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (rad, [-6.3, 6.3]) roll, pitch, yaw about the file's x, y, z: the body x axis lies across the hand
        """
    @orientation.setter
    def orientation(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def path(self) -> pathlib.Path:
        """
        the mesh file, any format assimp reads; in a config file, relative to it
        """
    @path.setter
    def path(self, arg0: os.PathLike | str | bytes) -> None:
        ...
    @property
    def scale(self) -> float:
        """
        (m per file unit, > 0) 0.001 for a file in millimetres
        """
    @scale.setter
    def scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TargetSpec:
    """
    A target's description; TargetSpec() is the cylinder.
    """
    def __init__(self) -> None:
        ...
    @property
    def cylinder_segments(self) -> int:
        """
        count of facets around the cylinder in the surface the retina sees
        """
    @cylinder_segments.setter
    def cylinder_segments(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def friction(self) -> float:
        """
        (>= 0) Coulomb friction coefficient of the target's surface
        """
    @friction.setter
    def friction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kind(self) -> TargetKind:
        """
        the target: the cylinder below, or the mesh file of `mesh` (cylinder, mesh)
        """
    @kind.setter
    def kind(self, arg0: TargetKind) -> None:
        ...
    @property
    def mesh(self) -> MeshTargetSpec:
        """
        the mesh target, when kind is "mesh"
        """
    @mesh.setter
    def mesh(self, arg0: MeshTargetSpec) -> None:
        ...
    @property
    def name(self) -> str:
        """
        the target body's name, for messages
        """
    @name.setter
    def name(self, arg0: str) -> None:
        ...
    @property
    def restitution(self) -> float:
        """
        0 (plastic) .. 1 (elastic)
        """
    @restitution.setter
    def restitution(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Target:
    """
    A created target: collision shape, mass, surface (body frame).
    """
    @staticmethod
    def cylinder(radius: typing.SupportsFloat | typing.SupportsIndex = 0.03, length: typing.SupportsFloat | typing.SupportsIndex = 0.12, mass: typing.SupportsFloat | typing.SupportsIndex = 0.1) -> Target:
        """
        The paper's cylinder with the given dimensions (m, m end to end, kg).
        """
    @staticmethod
    def from_mesh(path: os.PathLike | str | bytes, scale: typing.SupportsFloat | typing.SupportsIndex = 1.0, density: typing.SupportsFloat | typing.SupportsIndex = 500.0) -> Target:
        """
        A mesh target; raises MeshError naming the file and the problem.
        """
    def __init__(self, spec: TargetSpec = ...) -> None:
        """
        Validates the spec and builds the shape; a bad mesh file raises MeshError.
        """
    def body_desc(self, pose: graspling._graspling.physics.Pose) -> graspling._graspling.physics.BodyDesc:
        """
        A dynamic body of this target at `pose` (the body origin at the centre of mass).
        """
    @property
    def bounding_radius(self) -> float:
        """
        m: the largest distance of a surface point from the body origin
        """
    @property
    def capsule_half_length(self) -> float:
        """
        m: the largest |x| of a surface point (a capsule along the body x holds the surface)
        """
    @property
    def capsule_radius(self) -> float:
        """
        m: the largest distance of a surface point from the body x axis
        """
    @property
    def file_origin(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m, body frame: where the mesh file's origin lies, shape (3,); zero for the cylinder
        """
    @property
    def inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"]:
        """
        kg m^2, body frame, about the centre of mass, shape (3, 3)
        """
    @property
    def mass(self) -> float:
        """
        kg
        """
    @property
    def spec(self) -> TargetSpec:
        """
        the description it was made from
        """
    @property
    def surface(self) -> tuple:
        """
        (vertices n x 3 m, triangles k x 3) in the body frame
        """
    @property
    def volume(self) -> float:
        """
        m^3 of the solid the mass came from
        """
class PresenterConfig:
    """
    How firmly the presenter holds: Hz, ratio, N, N m.
    """
    def __init__(self) -> None:
        ...
    @property
    def compensate_gravity(self) -> bool:
        """
        whether to carry the target's weight m g exactly
        """
    @compensate_gravity.setter
    def compensate_gravity(self, arg0: bool) -> None:
        ...
    @property
    def damping_ratio(self) -> float:
        """
        (> 0) of the hold (1: critically damped)
        """
    @damping_ratio.setter
    def damping_ratio(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def frequency(self) -> float:
        """
        (Hz, > 0) natural frequency of the caregiver's hold
        """
    @frequency.setter
    def frequency(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_force(self) -> float:
        """
        (N, > 0) largest corrective force beyond gravity compensation
        """
    @max_force.setter
    def max_force(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_torque(self) -> float:
        """
        (N m, > 0) largest corrective torque
        """
    @max_torque.setter
    def max_torque(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Presenter:
    """
    Holds a target softly at a pose until released; call apply() before every step.
    """
    def __init__(self, config: PresenterConfig = ...) -> None:
        """
        Validates the config (ConfigError naming the field).
        """
    def apply(self, world: graspling._graspling.physics.World, states: graspling._graspling.physics.BodyStates) -> None:
        """
        Applies this step's holding force and torque (once before every step while held; nothing once released); `states` is the latest body readout.
        """
    def present(self, world: graspling._graspling.physics.World, target: Target, pose: graspling._graspling.physics.Pose) -> graspling._graspling.physics.BodyId:
        """
        Adds `target` to `world` at `pose` (at rest) and holds it there; returns its body.
        """
    def re_present(self, world: graspling._graspling.physics.World, pose: graspling._graspling.physics.Pose) -> None:
        """
        Moves the body already presented to a new pose (teleport, at rest) and holds it there.
        """
    def release(self) -> None:
        """
        Stops holding: from the next step the target is free under gravity.
        """
    @property
    def body(self) -> graspling._graspling.physics.BodyId:
        """
        the presented body
        """
    @property
    def config(self) -> PresenterConfig:
        """
        how firmly it holds
        """
    @property
    def held(self) -> bool:
        """
        whether the target is held (not released)
        """
    @property
    def hold_pose(self) -> graspling._graspling.physics.Pose:
        """
        where the target is held
        """
    @property
    def last_force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        N, world: the last apply's corrective force (gravity compensation excluded), shape (3,)
        """
    @property
    def last_torque(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        N m, world: the last apply's corrective torque, shape (3,)
        """
    @property
    def saturated(self) -> bool:
        """
        whether the last apply hit max_force or max_torque (the hand was pushing harder)
        """
class TargetSet:
    """
    Which set a stream draws for: training and test locations lie in alternate cells of space.
    
    Members:
    
      training
    
      test
    """
    __members__: typing.ClassVar[dict[str, TargetSet]]
    test: typing.ClassVar[TargetSet]
    training: typing.ClassVar[TargetSet]
    @typing.overload
    def __eq__(self, other: TargetSet) -> bool:
        ...
    @typing.overload
    def __eq__(self, other: typing.Any) -> bool:
        ...
    def __getstate__(self) -> int:
        ...
    def __hash__(self) -> int:
        ...
    def __index__(self) -> int:
        ...
    def __init__(self, value: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __int__(self) -> int:
        ...
    @typing.overload
    def __ne__(self, other: TargetSet) -> bool:
        ...
    @typing.overload
    def __ne__(self, other: typing.Any) -> bool:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    def __str__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def value(self) -> int:
        ...
class TargetSamplerConfig:
    """
    The target sampler's description (m, rad).
    """
    def __init__(self) -> None:
        ...
    @property
    def arm_clearance(self) -> float:
        """
        (m, >= 0) no target closer than this to the resting arm's axis
        """
    @arm_clearance.setter
    def arm_clearance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def calibration_samples(self) -> int:
        """
        count of motor states drawn once at creation to tune the distance distribution
        """
    @calibration_samples.setter
    def calibration_samples(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def mean_distance(self) -> float:
        """
        (m, > 0) mean distance of a target from the hand's start
        """
    @mean_distance.setter
    def mean_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min_distance(self) -> float:
        """
        (m, >= 0) no target closer than this to the hand's start
        """
    @min_distance.setter
    def min_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def motor_ranges(self) -> typing.Annotated[list[graspling._graspling.body.Range], "FixedSize(4)"]:
        """
        (rad, [-3.2, 3.2]) [lower, upper] sampled for shoulder yaw, pitch, elbow, forearm twist
        """
    @motor_ranges.setter
    def motor_ranges(self, arg0: typing.Annotated[collections.abc.Sequence[graspling._graspling.body.Range], "FixedSize(4)"]) -> None:
        ...
    @property
    def split_cell(self) -> float:
        """
        (m, > 0) training and test locations lie in alternate cells this big
        """
    @split_cell.setter
    def split_cell(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def split_margin(self) -> float:
        """
        (m, >= 0) no location within this of a cell face
        """
    @split_margin.setter
    def split_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touch_point(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (m, [-0.5, 0.5]) the point the hand touches, in the palm frame
        """
    @touch_point.setter
    def touch_point(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class TargetSample:
    """
    One target location and the arm state that brings the touch point there.
    """
    @property
    def distance(self) -> float:
        """
        m, from the hand's start position
        """
    @property
    def motor_state(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        rad (closure 0): the arm state that brings the touch point to position, shape (5,)
        """
    @property
    def orientation(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        """
        (w, x, y, z): present the target so, across the open hand
        """
    @property
    def pose(self) -> graspling._graspling.physics.Pose:
        """
        position and orientation as one Pose: where to present the target
        """
    @property
    def position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m, world frame, shape (3,)
        """
class TargetStream:
    """
    A seeded stream of training or test targets.
    """
    @staticmethod
    def test(seed: typing.SupportsInt | typing.SupportsIndex) -> TargetStream:
        """
        A test stream from `seed`, seeded apart from any training stream.
        """
    @staticmethod
    def training(seed: typing.SupportsInt | typing.SupportsIndex) -> TargetStream:
        """
        A training stream from `seed`.
        """
    @property
    def set(self) -> TargetSet:
        """
        which set it draws for
        """
class TargetSampler:
    """
    Random reachable target locations and a coverage grid, from the arm's forward kinematics.
    """
    def __init__(self, arm: graspling._graspling.body.ArmModel | None = None, config: TargetSamplerConfig = ...) -> None:
        """
        arm: None for the default arm. Validates the config and tunes the distance distribution to its mean (ConfigError naming the field).
        """
    def draw(self, stream: TargetStream) -> TargetSample:
        """
        The next target of the stream's set.
        """
    def draw_many(self, stream: TargetStream, n: typing.SupportsInt | typing.SupportsIndex) -> list[TargetSample]:
        """
        `n` targets from the stream.
        """
    def grid(self, counts: typing.Annotated[collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], "FixedSize(3)"] = [7, 1, 7]) -> list[TargetSample]:
        """
        A regular grid in motor space over the sub-ranges, at cell centres: counts per DOF (yaw, pitch, elbow); (7, 1, 7) is 49 points spread left-right and near-far.
        """
    def in_set(self, position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], set: TargetSet) -> bool:
        """
        Whether a location (m, world) belongs to a set's cells (outside the margins).
        """
    def positions(self, stream: TargetStream, n: typing.SupportsInt | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
        """
        n target positions as an n x 3 array (m)
        """
    def sample_at(self, motor_state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> TargetSample:
        """
        The target the sampler presents for an arm state (rad, shape (5,); closure ignored): at its touch point, lying across the open hand, as draw() and grid() make them.
        """
    def touch_point(self, motor_state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        World position (m, shape (3,)) of the touch point for a motor state (forward kinematics).
        """
    @property
    def config(self) -> TargetSamplerConfig:
        """
        the sampler's description
        """
    @property
    def hand_start(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m, world: the palm centre at the arm's rest pose, shape (3,)
        """
    @property
    def tilt(self) -> float:
        """
        1/m: the exponential tilt on distance that gives the configured mean
        """
class TouchIkResult:
    """
    An arm state that brings the touch point to a location (solve_touch_ik).
    """
    @property
    def error(self) -> float:
        """
        m: the remaining distance of the touch point from the location
        """
    @property
    def iterations(self) -> int:
        """
        count of damped least-squares iterations from the best starting state
        """
    @property
    def motor_state(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        rad (closure 0), shape (5,)
        """
def load_mesh(path: os.PathLike | str | bytes, scale: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> tuple:
    """
    A closed mesh file as (vertices n x 3 in m, triangles k x 3); raises MeshError.
    """
def solve_touch_ik(arm: graspling._graspling.body.ArmModel, touch_point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], location: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> TouchIkResult:
    """
    Arm state that brings the touch point (palm frame, m) to a location (m).
    """
