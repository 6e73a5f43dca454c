"""
The 5-DOF hand/arm: its description, model and build.
"""
from __future__ import annotations
import collections.abc
import graspling._graspling.physics
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ArmModel', 'ArmSpec', 'DOF_NAMES', 'DigitSpec', 'HandArm', 'Range', 'SegmentSpec']
class Range:
    """
    An allowed interval [lower, upper].
    """
    def __init__(self, lower: typing.SupportsFloat | typing.SupportsIndex, upper: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def lower(self) -> float:
        """
        the interval's lowest value, in the quantity's unit (rad for a joint)
        """
    @lower.setter
    def lower(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def upper(self) -> float:
        """
        the interval's highest value, in the quantity's unit (rad for a joint)
        """
    @upper.setter
    def upper(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SegmentSpec:
    """
    A capsule arm segment along its link's x axis (m, kg).
    """
    def __init__(self) -> None:
        ...
    @property
    def length(self) -> float:
        """
        m, joint to joint
        """
    @length.setter
    def length(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mass(self) -> float:
        """
        kg
        """
    @mass.setter
    def mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def radius(self) -> float:
        """
        m
        """
    @radius.setter
    def radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class DigitSpec:
    """
    A finger or the thumb (m, kg, rad): a chain of box phalanges on hinges, all driven by the closure.
    """
    def __init__(self) -> None:
        ...
    @property
    def curl_direction(self) -> int:
        """
        +1 curls the digit about the mount's +y axis (towards the palm's -z side for an ahead-pointing finger), -1 about -y
        """
    @curl_direction.setter
    def curl_direction(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def is_thumb(self) -> bool:
        """
        whether this digit is the thumb
        """
    @is_thumb.setter
    def is_thumb(self, arg0: bool) -> None:
        ...
    @property
    def max_flexion(self) -> float:
        """
        (rad, (0, 2.35619449019234]) every joint's flexion at closure 1 (at most 3 pi / 4)
        """
    @max_flexion.setter
    def max_flexion(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mount_pitch(self) -> float:
        """
        rad about the palm's y axis of the digit's open direction from the palm's +x: 0 straight ahead, pi/2 straight down (palmar side)
        """
    @mount_pitch.setter
    def mount_pitch(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mount_position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m, palm frame: where the digit's first joint sits, shape (3,)
        """
    @mount_position.setter
    def mount_position(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def name(self) -> str:
        """
        the digit's name ('thumb', ...), its key in the config file
        """
    @name.setter
    def name(self, arg0: str) -> None:
        ...
    @property
    def phalanges(self) -> int:
        """
        count of phalanges
        """
    @phalanges.setter
    def phalanges(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def phalanx_length(self) -> float:
        """
        m, along the digit
        """
    @phalanx_length.setter
    def phalanx_length(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def phalanx_mass(self) -> float:
        """
        kg, each phalanx
        """
    @phalanx_mass.setter
    def phalanx_mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def phalanx_thickness(self) -> float:
        """
        m, palmar-dorsal
        """
    @phalanx_thickness.setter
    def phalanx_thickness(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def phalanx_width(self) -> float:
        """
        m, across the digit (palm y)
        """
    @phalanx_width.setter
    def phalanx_width(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ArmSpec:
    """
    The 5-DOF hand/arm description; ArmSpec() is the default arm.
    """
    def __init__(self) -> None:
        ...
    def validate(self) -> None:
        """
        Checks every field; ConfigError naming the first bad one.
        """
    @property
    def digits(self) -> list[DigitSpec]:
        """
        each digit, by name
        """
    @digits.setter
    def digits(self, arg0: collections.abc.Sequence[DigitSpec]) -> None:
        ...
    @property
    def forearm(self) -> SegmentSpec:
        """
        the forearm segment (m, kg)
        """
    @forearm.setter
    def forearm(self, arg0: SegmentSpec) -> None:
        ...
    @property
    def friction(self) -> float:
        """
        (>= 0) Coulomb friction coefficient of the hand/arm surfaces
        """
    @friction.setter
    def friction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_torque(self) -> typing.Annotated[list[float], "FixedSize(5)"]:
        """
        (N m, > 0) largest torque of each actuator, in the same order
        """
    @max_torque.setter
    def max_torque(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(5)"]) -> None:
        ...
    @property
    def palm_half_extents(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m: the palm box's half extents along the hand, across, thickness, shape (3,)
        """
    @palm_half_extents.setter
    def palm_half_extents(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def palm_mass(self) -> float:
        """
        kg
        """
    @palm_mass.setter
    def palm_mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ranges(self) -> typing.Annotated[list[Range], "FixedSize(5)"]:
        """
        joint ranges, 5 Range: shoulder yaw, pitch, elbow, twist (rad), closure (0 .. 1)
        """
    @ranges.setter
    def ranges(self, arg0: typing.Annotated[collections.abc.Sequence[Range], "FixedSize(5)"]) -> None:
        ...
    @property
    def rest(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        (rad, [-3.2, 3.2]) the start pose: shoulder yaw, pitch, elbow, forearm twist, closure (0-1)
        """
    @rest.setter
    def rest(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> None:
        ...
    @property
    def shoulder_link_mass(self) -> float:
        """
        kg
        """
    @shoulder_link_mass.setter
    def shoulder_link_mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def shoulder_link_radius(self) -> float:
        """
        m: the small link between the two shoulder hinges
        """
    @shoulder_link_radius.setter
    def shoulder_link_radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def shoulder_position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m, world: the shoulder joint centre, where the base is fixed, shape (3,)
        """
    @shoulder_position.setter
    def shoulder_position(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def upper_arm(self) -> SegmentSpec:
        """
        the upper arm segment (m, kg)
        """
    @upper_arm.setter
    def upper_arm(self, arg0: SegmentSpec) -> None:
        ...
class ArmModel:
    """
    The kinematic tree of an ArmSpec, with forward kinematics.
    """
    def __init__(self, spec: ArmSpec = ...) -> None:
        """
        Validates the spec (ConfigError naming the field) and derives the tree.
        """
    def check_in_range(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> None:
        """
        ConfigError naming the DOF when a motor value (shape (5,)) is outside its range.
        """
    def hand_position(self, motor_state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Palm centre (m, world) for a motor state.
        """
    def joint_angles(self, motor_state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> list[float]:
        """
        Joint angles (rad, one per jointed link) that realise a motor state, shape (5,).
        """
    def link_positions(self, motor_state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        World position (m) of every link's centre, one row per link.
        """
    @property
    def link_names(self) -> list[str]:
        """
        every link's name, base first, in link order
        """
    @property
    def palm(self) -> int:
        """
        index of the palm link (its centre is the hand position)
        """
    @property
    def spec(self) -> ArmSpec:
        """
        the arm's description
        """
class HandArm:
    """
    An ArmModel built into a world: the body and joint ids of every link, and the readouts that give its motor state.
    """
    @staticmethod
    def build(world: graspling._graspling.physics.World, spec: ArmSpec = ..., start: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"] | None = None) -> typing.Any:
        """
        Builds the arm in `world` at `start` (default: the spec's rest pose). The arm remembers its world: using it with another is a StaleIdError.
        """
    def check_world(self, world: graspling._graspling.physics.World, what: str = 'HandArm.check_world') -> None:
        """
        StaleIdError unless the arm was built in `world` and all its parts are alive.
        """
    def fk_hand_position(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Palm centre (m, world, shape (3,)) for a motor state, by forward kinematics.
        """
    def hand_position(self, body_states: graspling._graspling.physics.BodyStates) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        Palm centre (m, world, shape (3,)) from a world readout.
        """
    def motor_state(self, joint_states: graspling._graspling.physics.JointStates) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        The motor state from a world readout, shape (5,): the four arm angles (rad) and the closure (0 .. 1, the mean over digit joints of angle / max_flexion).
        """
    def teleport(self, world: graspling._graspling.physics.World, motor_state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> None:
        """
        Moves every link to the pose of a motor state (shape (5,)) at rest (zero velocity); StaleIdError for another world.
        """
    @property
    def bodies(self) -> list[graspling._graspling.physics.BodyId]:
        """
        the body of each link, in ArmModel link order (the base is static)
        """
    @property
    def joints(self) -> list[graspling._graspling.physics.JointId]:
        """
        the hinge of each jointed link, in order
        """
    @property
    def palm_body(self) -> graspling._graspling.physics.BodyId:
        """
        the palm's body
        """
    @property
    def spec(self) -> ArmSpec:
        """
        the description the arm was built from
        """
DOF_NAMES: tuple = ('shoulder_yaw', 'shoulder_pitch', 'elbow', 'forearm_twist', 'closure')
