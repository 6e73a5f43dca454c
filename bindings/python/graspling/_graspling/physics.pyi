"""
The engine-neutral world: bodies, joints, springs, contacts.
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
__all__: list[str] = ['BodyDesc', 'BodyId', 'BodyStates', 'Box', 'Capabilities', 'Capsule', 'Contact', 'ConvexHull', 'Cylinder', 'FixedJointDesc', 'HingeDesc', 'JointId', 'JointStates', 'MotionType', 'Pose', 'Sphere', 'SpringDesc', 'SpringId', 'StepStatus', 'World', 'WorldConfig', 'available_backends', 'backend_description', 'create_world', 'default_backend']
class BodyId:
    """
    A value handle: slot index plus generation.
    """
    def __eq__(self, arg0: BodyId) -> bool:
        ...
    def __hash__(self) -> int:
        ...
    def __init__(self) -> None:
        """
        The null id.
        """
    def __repr__(self) -> str:
        ...
    @property
    def generation(self) -> int:
        """
        count: which occupant of the slot; an id of a removed object is stale
        """
    @property
    def index(self) -> int:
        """
        count: the slot in the world (0xffffffff: the null id)
        """
    @property
    def is_null(self) -> bool:
        """
        whether this is the null id, which names nothing
        """
class JointId:
    """
    A value handle: slot index plus generation.
    """
    def __eq__(self, arg0: JointId) -> bool:
        ...
    def __hash__(self) -> int:
        ...
    def __init__(self) -> None:
        """
        The null id.
        """
    def __repr__(self) -> str:
        ...
    @property
    def generation(self) -> int:
        """
        count: which occupant of the slot; an id of a removed object is stale
        """
    @property
    def index(self) -> int:
        """
        count: the slot in the world (0xffffffff: the null id)
        """
    @property
    def is_null(self) -> bool:
        """
        whether this is the null id, which names nothing
        """
class SpringId:
    """
    A value handle: slot index plus generation.
    """
    def __eq__(self, arg0: SpringId) -> bool:
        ...
    def __hash__(self) -> int:
        ...
    def __init__(self) -> None:
        """
        The null id.
        """
    def __repr__(self) -> str:
        ...
    @property
    def generation(self) -> int:
        """
        count: which occupant of the slot; an id of a removed object is stale
        """
    @property
    def index(self) -> int:
        """
        count: the slot in the world (0xffffffff: the null id)
        """
    @property
    def is_null(self) -> bool:
        """
        whether this is the null id, which names nothing
        """
class Pose:
    """
    A rigid transform: position (m) and orientation (w, x, y, z).
    """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, position: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], orientation: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"] = ...) -> None:
        """
        position m, shape (3,); orientation a quaternion (w, x, y, z), shape (4,), normalised.
        """
    def __mul__(self, arg0: Pose) -> Pose:
        """
        Composition: a * b is frame b (given in a) expressed in a's parent.
        """
    def inverse(self) -> Pose:
        """
        The inverse transform (the parent frame expressed in this frame).
        """
    def transform_point(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        A point given in this frame (m, shape (3,)) in the parent frame.
        """
    @property
    def orientation(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 1]"]:
        """
        unit quaternion (w, x, y, z), shape (4,): how the frame is turned in its parent; normalised when set
        """
    @orientation.setter
    def orientation(self, arg1: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 1]"]) -> None:
        ...
    @property
    def position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m: the frame's origin in its parent frame, shape (3,)
        """
    @position.setter
    def position(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class Box:
    """
    An axis-aligned box centred on the body origin.
    """
    def __init__(self, half_extents: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        """
        half_extents m, shape (3,).
        """
    @property
    def half_extents(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m, body frame: half the side lengths along x, y, z, shape (3,)
        """
    @half_extents.setter
    def half_extents(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class Sphere:
    """
    A sphere centred on the body origin.
    """
    def __init__(self, radius: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        radius m.
        """
    @property
    def radius(self) -> float:
        """
        m
        """
    @radius.setter
    def radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Capsule:
    """
    A capsule along the body's x axis: a cylinder with hemispherical caps.
    """
    def __init__(self, radius: typing.SupportsFloat | typing.SupportsIndex, length: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def length(self) -> float:
        """
        m: between the cap centres, along x
        """
    @length.setter
    def length(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def radius(self) -> float:
        """
        m: of the cylinder and its caps
        """
    @radius.setter
    def radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Cylinder:
    """
    A solid cylinder along the body's x axis.
    """
    def __init__(self, radius: typing.SupportsFloat | typing.SupportsIndex, length: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def length(self) -> float:
        """
        m: in total, along x
        """
    @length.setter
    def length(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def radius(self) -> float:
        """
        m
        """
    @radius.setter
    def radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ConvexHull:
    """
    The convex hull of points in the body frame; their centroid of volume should be the body origin for the inertia to be about the centre of mass.
    """
    def __init__(self, points: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]]) -> None:
        """
        points m, body frame, each shape (3,).
        """
    @property
    def points(self) -> list[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]]:
        """
        m, body frame: the points, each shape (3,)
        """
    @points.setter
    def points(self, arg0: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]]) -> None:
        ...
class MotionType:
    """
    How a body moves.
    
    Members:
    
      dynamic : integrates forces
    
      kinematic : moves only by the velocity set on it; pushes dynamic bodies without being pushed
    
      fixed : static: never moves
    """
    __members__: typing.ClassVar[dict[str, MotionType]]
    dynamic: typing.ClassVar[MotionType]
    fixed: typing.ClassVar[MotionType]
    kinematic: typing.ClassVar[MotionType]
    @typing.overload
    def __eq__(self, other: MotionType) -> bool:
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
    def __ne__(self, other: MotionType) -> bool:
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
class BodyDesc:
    """
    Everything needed to create one rigid body.
    """
    def __init__(self) -> None:
        ...
    @property
    def angular_damping(self) -> float:
        """
        1/s (0: none): free angular velocity decays as exp(-rate t)
        """
    @angular_damping.setter
    def angular_damping(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def angular_velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad/s, world frame: the initial velocity, shape (3,)
        """
    @angular_velocity.setter
    def angular_velocity(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def collision_group(self) -> int:
        """
        bit mask: two bodies collide when (a.group & b.mask) and (b.group & a.mask)
        """
    @collision_group.setter
    def collision_group(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def collision_mask(self) -> int:
        """
        bit mask: the groups this body collides with (see collision_group)
        """
    @collision_mask.setter
    def collision_mask(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def friction(self) -> float:
        """
        Coulomb coefficient; a pair uses the square root of the product
        """
    @friction.setter
    def friction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def inertia(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 3]"] | None:
        """
        kg m^2, body frame, about the centre of mass, shape (3, 3); None: computed from the shape and the mass (solid, uniform density)
        """
    @inertia.setter
    def inertia(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 3]"] | None) -> None:
        ...
    @property
    def linear_damping(self) -> float:
        """
        1/s (0: none): free linear velocity decays as exp(-rate t)
        """
    @linear_damping.setter
    def linear_damping(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def linear_velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m/s, world frame: the initial velocity, shape (3,)
        """
    @linear_velocity.setter
    def linear_velocity(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def mass(self) -> float:
        """
        kg; ignored for kinematic and static bodies
        """
    @mass.setter
    def mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def motion(self) -> MotionType:
        """
        dynamic, kinematic or fixed
        """
    @motion.setter
    def motion(self, arg0: MotionType) -> None:
        ...
    @property
    def name(self) -> str:
        """
        for messages and debugging only
        """
    @name.setter
    def name(self, arg0: str) -> None:
        ...
    @property
    def pose(self) -> Pose:
        """
        the body frame's initial pose in the world
        """
    @pose.setter
    def pose(self, arg0: Pose) -> None:
        ...
    @property
    def restitution(self) -> float:
        """
        0 (plastic) .. 1 (elastic); a pair uses the larger
        """
    @restitution.setter
    def restitution(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def shape(self) -> Box | Sphere | Capsule | Cylinder | ConvexHull:
        """
        the collision shape: Box, Sphere, Capsule, Cylinder or ConvexHull
        """
    @shape.setter
    def shape(self, arg0: Box | Sphere | Capsule | Cylinder | ConvexHull) -> None:
        ...
class HingeDesc:
    """
    A revolute joint about the frames' z axis.
    """
    def __init__(self) -> None:
        ...
    @property
    def child(self) -> BodyId:
        """
        the child body
        """
    @child.setter
    def child(self, arg0: BodyId) -> None:
        ...
    @property
    def collide_connected(self) -> bool:
        """
        whether parent and child may collide with each other
        """
    @collide_connected.setter
    def collide_connected(self, arg0: bool) -> None:
        ...
    @property
    def frame_in_child(self) -> Pose:
        """
        the joint frame in the child's body frame; the angle is 0 when the two frames coincide
        """
    @frame_in_child.setter
    def frame_in_child(self, arg0: Pose) -> None:
        ...
    @property
    def frame_in_parent(self) -> Pose:
        """
        the joint frame in the parent's body frame; its z axis is the hinge axis
        """
    @frame_in_parent.setter
    def frame_in_parent(self, arg0: Pose) -> None:
        ...
    @property
    def limited(self) -> bool:
        """
        whether the angle is kept within [lower, upper]
        """
    @limited.setter
    def limited(self, arg0: bool) -> None:
        ...
    @property
    def lower(self) -> float:
        """
        rad: the lowest angle when limited
        """
    @lower.setter
    def lower(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def name(self) -> str:
        """
        for messages and debugging only
        """
    @name.setter
    def name(self, arg0: str) -> None:
        ...
    @property
    def parent(self) -> BodyId:
        """
        the parent body
        """
    @parent.setter
    def parent(self, arg0: BodyId) -> None:
        ...
    @property
    def upper(self) -> float:
        """
        rad: the highest angle when limited
        """
    @upper.setter
    def upper(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class FixedJointDesc:
    """
    Welds two bodies together in the relative pose given by the two frames.
    """
    def __init__(self) -> None:
        ...
    @property
    def child(self) -> BodyId:
        """
        the child body
        """
    @child.setter
    def child(self, arg0: BodyId) -> None:
        ...
    @property
    def frame_in_child(self) -> Pose:
        """
        the joint frame in the child's body frame; welded to coincide with frame_in_parent
        """
    @frame_in_child.setter
    def frame_in_child(self, arg0: Pose) -> None:
        ...
    @property
    def frame_in_parent(self) -> Pose:
        """
        the joint frame in the parent's body frame
        """
    @frame_in_parent.setter
    def frame_in_parent(self, arg0: Pose) -> None:
        ...
    @property
    def name(self) -> str:
        """
        for messages and debugging only
        """
    @name.setter
    def name(self, arg0: str) -> None:
        ...
    @property
    def parent(self) -> BodyId:
        """
        the parent body
        """
    @parent.setter
    def parent(self, arg0: BodyId) -> None:
        ...
class SpringDesc:
    """
    A 6-DOF spring-damper, at rest when the frames coincide.
    """
    def __init__(self) -> None:
        ...
    @property
    def a(self) -> BodyId:
        """
        the first body; the spring's axes are those of frame_in_a
        """
    @a.setter
    def a(self, arg0: BodyId) -> None:
        ...
    @property
    def angular_damping(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        N m s/rad per axis, shape (3,)
        """
    @angular_damping.setter
    def angular_damping(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def angular_stiffness(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        N m/rad per axis (small-angle rotation), shape (3,); 0 leaves the axis free
        """
    @angular_stiffness.setter
    def angular_stiffness(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def b(self) -> BodyId:
        """
        the second body
        """
    @b.setter
    def b(self, arg0: BodyId) -> None:
        ...
    @property
    def frame_in_a(self) -> Pose:
        """
        the spring frame in a's body frame; its axes are the spring's
        """
    @frame_in_a.setter
    def frame_in_a(self, arg0: Pose) -> None:
        ...
    @property
    def frame_in_b(self) -> Pose:
        """
        the spring frame in b's body frame; at rest when it coincides with frame_in_a
        """
    @frame_in_b.setter
    def frame_in_b(self, arg0: Pose) -> None:
        ...
    @property
    def linear_damping(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        N s/m per axis, shape (3,)
        """
    @linear_damping.setter
    def linear_damping(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def linear_stiffness(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        N/m per axis, shape (3,)
        """
    @linear_stiffness.setter
    def linear_stiffness(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def lock_rotation(self) -> bool:
        """
        whether b's rotation relative to a is locked (a hard constraint) instead of sprung
        """
    @lock_rotation.setter
    def lock_rotation(self, arg0: bool) -> None:
        ...
    @property
    def name(self) -> str:
        """
        for messages and debugging only
        """
    @name.setter
    def name(self, arg0: str) -> None:
        ...
class WorldConfig:
    """
    Engine-independent settings of a world.
    """
    def __init__(self) -> None:
        ...
    @property
    def gravity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m/s^2, world frame, shape (3,); |g| at most 981
        """
    @gravity.setter
    def gravity(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def max_angular_speed(self) -> float:
        """
        rad/s: a body faster than this after a step is a runaway (StepStatus)
        """
    @max_angular_speed.setter
    def max_angular_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_contacts_per_pair(self) -> int:
        """
        count: the most contact points kept per colliding body pair
        """
    @max_contacts_per_pair.setter
    def max_contacts_per_pair(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def max_linear_speed(self) -> float:
        """
        m/s: a body faster than this after a step is a runaway (StepStatus)
        """
    @max_linear_speed.setter
    def max_linear_speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def solver_iterations(self) -> int:
        """
        (iterations, [0, 1000]) of the engine's iterative constraint solver per step (0: the backend's default)
        """
    @solver_iterations.setter
    def solver_iterations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def time_step(self) -> float:
        """
        (s, (0, 0.05]) the engine's step: simulated time per step()
        """
    @time_step.setter
    def time_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Capabilities:
    """
    What a backend supports; a request needing what it lacks raises UnsupportedError.
    """
    @property
    def angular_springs(self) -> bool:
        """
        whether SpringDesc's angular stiffness and damping work
        """
    @property
    def contact_friction_force(self) -> bool:
        """
        whether Contact.friction_force is filled
        """
    @property
    def convex_hull(self) -> bool:
        """
        whether ConvexHull shapes collide as hulls
        """
    @property
    def deterministic(self) -> bool:
        """
        whether the same inputs give bit-identical results on the same build
        """
    @property
    def implicit_springs(self) -> bool:
        """
        whether springs are integrated implicitly (stable far above the explicit bound k < m (2/dt)^2); explicit backends need small steps for stiff pads
        """
    @property
    def kinematic_bodies(self) -> bool:
        """
        whether MotionType.kinematic bodies are supported
        """
    @property
    def motion_type_switch(self) -> bool:
        """
        whether World.set_body_motion works after creation
        """
    @property
    def native_cylinder(self) -> bool:
        """
        whether cylinders collide as true cylinders (not hull approximations)
        """
    @property
    def parallel_worlds(self) -> bool:
        """
        whether worlds on different threads step at the same time (False: their steps take turns under a process-wide lock)
        """
    @property
    def precision(self) -> str:
        """
        'double' or 'single': the engine's scalar type
        """
class JointStates:
    """
    Joint angles (rad) and rates (rad/s) per joint slot. The arrays are zero-copy views onto C++ memory, refreshed in place by each read into this object; a view keeps the object alive. While a view lives, a read that would change the number of slots (after bodies or joints were added) raises BufferError rather than reallocate under it: drop the views (del) or read into a new object. np.array(view) copies.
    """
    def __init__(self) -> None:
        ...
    def __len__(self) -> int:
        """
        The number of joint slots.
        """
    @property
    def angle(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        rad, child relative to parent about the hinge axis, shape (joint slots,); fixed joints and dead slots read 0
        """
    @property
    def velocity(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        rad/s, shape (joint slots,)
        """
class BodyStates:
    """
    Body poses and velocities per body slot (n x 3, n x 4). The arrays are zero-copy views onto C++ memory, refreshed in place by each read into this object; a view keeps the object alive. While a view lives, a read that would change the number of slots (after bodies or joints were added) raises BufferError rather than reallocate under it: drop the views (del) or read into a new object. np.array(view) copies.
    """
    def __init__(self) -> None:
        ...
    def __len__(self) -> int:
        """
        The number of body slots.
        """
    @property
    def angular_velocity(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        rad/s, world frame, shape (body slots, 3)
        """
    @property
    def linear_velocity(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        m/s, world frame: of the body origins, shape (body slots, 3)
        """
    @property
    def orientation(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        unit quaternions (w, x, y, z), shape (body slots, 4)
        """
    @property
    def position(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        m, world frame: the body origins, shape (body slots, 3)
        """
class Contact:
    """
    One contact point. normal points from body_b to body_a (the force b exerts on a).
    """
    @property
    def body_a(self) -> BodyId:
        """
        the body the contact force acts on
        """
    @property
    def body_b(self) -> BodyId:
        """
        the body that exerts it
        """
    @property
    def depth(self) -> float:
        """
        m: the penetration (>= 0)
        """
    @property
    def friction_force(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        N, world frame: the tangential force b exerts on a, shape (3,); filled when Capabilities.contact_friction_force
        """
    @property
    def normal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        unit vector from body_b towards body_a (the direction of b's normal force on a), shape (3,)
        """
    @property
    def normal_force(self) -> float:
        """
        N (>= 0): the normal force b exerts on a at this point, averaged over the last step
        """
    @property
    def position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m, world frame: on the contact manifold, shape (3,)
        """
    @property
    def tangential_velocity(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m/s, world frame: the slip velocity of a over b at position (its normal component removed), shape (3,)
        """
class StepStatus:
    """
    The result of one step: trouble is reported here, not raised; true when ok.
    """
    def __bool__(self) -> bool:
        """
        Whether the step went well.
        """
    @property
    def body(self) -> BodyId:
        """
        the first offending body when not ok
        """
    @property
    def code(self) -> str:
        """
        'ok', 'non-finite state (NaN or infinity)' (a position or velocity) or 'runaway velocity' (beyond WorldConfig's speed limits)
        """
    @property
    def ok(self) -> bool:
        """
        whether the step went well
        """
class World:
    """
    A physics world on one backend; create with graspling.create_world.
    """
    def add_body(self, desc: BodyDesc) -> BodyId:
        """
        Adds a body; ConfigError for a bad description, UnsupportedError for a shape or motion type the backend lacks.
        """
    def add_fixed_joint(self, desc: FixedJointDesc) -> JointId:
        """
        Adds a fixed joint, welding two bodies.
        """
    def add_hinge(self, desc: HingeDesc) -> JointId:
        """
        Adds a hinge (revolute joint).
        """
    def add_spring(self, desc: SpringDesc) -> SpringId:
        """
        Adds a 6-DOF spring-damper between two bodies.
        """
    def apply_force(self, body: BodyId, force: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], point: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        """
        Adds a force (N, world frame) at a point (m, world frame), shape (3,) each, for the next step only.
        """
    def body_at(self, slot: typing.SupportsInt | typing.SupportsIndex) -> BodyId:
        """
        The body living in a slot (a row of BodyStates), or a null id for a dead slot.
        """
    def body_name(self, arg0: BodyId) -> str:
        """
        The name a body was built with.
        """
    def body_shape(self, body: BodyId) -> Box | Sphere | Capsule | Cylinder | ConvexHull:
        """
        The collision shape a body was built with, in its body frame.
        """
    @typing.overload
    def is_valid(self, arg0: BodyId) -> bool:
        """
        Whether the id names a live body of this world.
        """
    @typing.overload
    def is_valid(self, arg0: JointId) -> bool:
        """
        Whether the id names a live joint of this world.
        """
    @typing.overload
    def read_body_states(self, out: BodyStates) -> None:
        """
        Refills `out` in place (BufferError: see BodyStates).
        """
    @typing.overload
    def read_body_states(self) -> BodyStates:
        """
        The body poses and velocities into a new BodyStates, one row per body slot.
        """
    def read_contacts(self) -> list[Contact]:
        """
        Every contact point of the last step.
        """
    @typing.overload
    def read_joint_states(self, out: JointStates) -> None:
        """
        Refills `out` in place (BufferError: see JointStates).
        """
    @typing.overload
    def read_joint_states(self) -> JointStates:
        """
        The joint angles and rates into a new JointStates, one entry per joint slot.
        """
    def remove_body(self, arg0: BodyId) -> None:
        """
        Removes a body and every joint and spring attached to it.
        """
    def remove_joint(self, arg0: JointId) -> None:
        """
        Removes a joint.
        """
    def remove_spring(self, arg0: SpringId) -> None:
        """
        Removes a spring.
        """
    def set_body_motion(self, arg0: BodyId, arg1: MotionType) -> None:
        """
        Changes a body between dynamic and kinematic (needs Capabilities.motion_type_switch).
        """
    def set_body_pose(self, arg0: BodyId, arg1: Pose) -> None:
        """
        Teleports a body (no collision response on the way); its velocities are kept.
        """
    def set_body_states(self, bodies: collections.abc.Sequence[BodyId], poses: collections.abc.Sequence[Pose], linear: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]], angular: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]]) -> None:
        """
        Sets several bodies' poses and velocities (m/s, rad/s; one pose and two 3-vectors per body, e.g. (n, 3) arrays) as set_body_pose then set_body_velocity for each, in order. Every id and value is checked first: a refused call moves nothing.
        """
    def set_body_velocity(self, body: BodyId, linear: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], angular: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        """
        Sets a body's linear (m/s) and angular (rad/s) velocity, world frame, shape (3,) each.
        """
    def set_joint_torques(self, torques: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> None:
        """
        One finite torque (N m) per joint slot (ConfigError for a wrong size, NaN or inf).
        """
    def set_pair_collision(self, arg0: BodyId, arg1: BodyId, arg2: bool) -> None:
        """
        Stops two bodies from colliding with each other (False) or allows it again (True).
        """
    def state_hash(self) -> int:
        """
        64-bit hash of every body's and joint's state, to the last bit.
        """
    def step(self) -> StepStatus:
        """
        Advances one time step; returns a StepStatus (a blow-up is a status, not an exception). Raises ConcurrentUseError only when another thread is using this world: a World is used by one thread at a time.
        """
    def step_n(self, n: typing.SupportsInt | typing.SupportsIndex) -> StepStatus:
        """
        Advances n steps (stopping at the first failing one).
        """
    @property
    def backend(self) -> str:
        """
        the registry name of the engine ('bullet', 'ode', ...)
        """
    @property
    def body_count(self) -> int:
        """
        count of live bodies
        """
    @property
    def body_slot_count(self) -> int:
        """
        count of body slots, live and dead: the rows of BodyStates
        """
    @property
    def capabilities(self) -> Capabilities:
        """
        what the backend supports
        """
    @property
    def config(self) -> WorldConfig:
        """
        the settings the world was made with
        """
    @property
    def engine_time(self) -> float:
        """
        s of wall clock inside the backend's step so far
        """
    @property
    def joint_slot_count(self) -> int:
        """
        count of joint slots: the length of JointStates and of the torques
        """
    @property
    def serial(self) -> int:
        """
        A number naming this world, unique in the process.
        """
    @property
    def step_count(self) -> int:
        """
        count of step() calls so far
        """
    @property
    def time(self) -> float:
        """
        s simulated: step_count time steps
        """
def available_backends() -> list[str]:
    """
    Names of the physics backends this build has (built in, or plugins on GRASPLING_PLUGIN_PATH).
    """
def backend_description(name: str) -> str:
    """
    Engine, version and precision of a backend.
    """
def create_world(backend: str = 'bullet', config: WorldConfig = ...) -> World:
    """
    A new world on the named backend (BackendError lists the available ones).
    """
def default_backend() -> str:
    """
    The backend used when none is named: the build's GRASPLING_DEFAULT_BACKEND ('bullet') when built in, else the first.
    """
