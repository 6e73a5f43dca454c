"""
Soft pads, the touch channels, the grasp reflex, rewards and the grasp test.
"""
from __future__ import annotations
import graspling._graspling.body
import graspling._graspling.control
import graspling._graspling.physics
import numpy
import numpy.typing
import typing
__all__: list[str] = ['FingerPads', 'GraspReflex', 'GraspReflexConfig', 'GraspScenario', 'GraspScenarioConfig', 'GraspTestConfig', 'GraspTestResult', 'PadSleepConfig', 'PadSpec', 'PadSpringSpec', 'PressScenario', 'PressScenarioConfig', 'TactileReward', 'TactileRewardConfig', 'TouchConfig', 'TouchGrade', 'TouchSystem', 'tactile_reward']
class PadSpringSpec:
    """
    Stiffness (N/m) and damping (N s/m) per axis of the phalanx frame.
    """
    def __init__(self) -> None:
        ...
    @property
    def damping(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (N s/m, >= 0) spring damping along x, y, z
        """
    @damping.setter
    def damping(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def stiffness(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (N/m, >= 0) spring stiffness along x, y, z (the anchor's > 0)
        """
    @stiffness.setter
    def stiffness(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class PadSpec:
    """
    One soft finger pad: a lattice of cubes on springs (m, kg).
    """
    def __init__(self) -> None:
        ...
    def max_explicit_time_step(self) -> float:
        """
        Largest stable time step (s) for explicit springs (Bullet).
        """
    def validate(self) -> None:
        """
        Checks every field; ConfigError naming the first bad one.
        """
    @property
    def anchor(self) -> PadSpringSpec:
        """
        the springs from every cube to its phalanx
        """
    @anchor.setter
    def anchor(self, arg0: PadSpringSpec) -> None:
        ...
    @property
    def columns(self) -> int:
        """
        count of surface links across the phalanx (>= 3)
        """
    @columns.setter
    def columns(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def cube_mass(self) -> float:
        """
        (kg, > 0) mass of each cube
        """
    @cube_mass.setter
    def cube_mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cube_size(self) -> float:
        """
        m: the edge of each cube
        """
    @cube_size.setter
    def cube_size(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def cubes(self) -> int:
        """
        count: rows x columns x layers
        """
    @property
    def friction(self) -> float:
        """
        (>= 0) Coulomb friction coefficient of the pad surface
        """
    @friction.setter
    def friction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def layers(self) -> int:
        """
        count of layers deep (>= 1); layer 0 is the surface
        """
    @layers.setter
    def layers(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def neighbour(self) -> PadSpringSpec:
        """
        the springs between lattice neighbours
        """
    @neighbour.setter
    def neighbour(self, arg0: PadSpringSpec) -> None:
        ...
    @property
    def offset_along(self) -> float:
        """
        m: the lattice centre's offset along the phalanx's +x (towards the tip) from the phalanx centre
        """
    @offset_along.setter
    def offset_along(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pitch(self) -> float:
        """
        m: centre-to-centre spacing (>= cube_size)
        """
    @pitch.setter
    def pitch(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def rows(self) -> int:
        """
        count of surface links along the phalanx (>= 3)
        """
    @rows.setter
    def rows(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def surface_links(self) -> int:
        """
        count: rows x columns
        """
class PadSleepConfig:
    """
    When a pad sleeps (kinematic on its phalanx), m.
    """
    def __init__(self) -> None:
        ...
    @property
    def enabled(self) -> bool:
        """
        pads far from every watched body sleep (carried rigidly, unsimulated)
        """
    @enabled.setter
    def enabled(self, arg0: bool) -> None:
        ...
    @property
    def sleep_deviation(self) -> float:
        """
        m: an awake pad may sleep only when no cube is further than this from its rest position
        """
    @sleep_deviation.setter
    def sleep_deviation(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sleep_distance(self) -> float:
        """
        (m, >= 0) an awake pad may sleep only beyond this gap (hysteresis)
        """
    @sleep_distance.setter
    def sleep_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def wake_distance(self) -> float:
        """
        (m, >= 0) a pad wakes when a watched body's bounding sphere is this near
        """
    @wake_distance.setter
    def wake_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class FingerPads:
    """
    The soft pads of a hand, built into a world.
    """
    @staticmethod
    def build(world: graspling._graspling.physics.World, arm: graspling._graspling.body.HandArm, spec: PadSpec = ..., sleep: PadSleepConfig = ...) -> typing.Any:
        """
        Builds a pad on the distal phalanx of every digit of `arm` (kept alive with `world`). ConfigError for a bad spec; a time step above the stable bound for explicit springs gives a RuntimeWarning naming the bound.
        """
    def __len__(self) -> int:
        """
        The number of pads.
        """
    def cube_bodies(self, pad: typing.SupportsInt | typing.SupportsIndex) -> list[graspling._graspling.physics.BodyId]:
        """
        The cube bodies of pad `pad`, index (layer * rows + row) * columns + column: layer 0 the surface, row 0 proximal, column 0 on the phalanx's -y side.
        """
    def set_sleep_enabled(self, world: graspling._graspling.physics.World, enabled: bool) -> None:
        """
        Turns sleeping on or off; off wakes every pad now.
        """
    def unwatch(self, body: graspling._graspling.physics.BodyId) -> None:
        """
        Stops watching a body.
        """
    def wake_all(self, world: graspling._graspling.physics.World) -> None:
        """
        Wakes every pad now.
        """
    def watch(self, body: graspling._graspling.physics.BodyId, radius: typing.SupportsFloat | typing.SupportsIndex, capsule_half_length: typing.SupportsFloat | typing.SupportsIndex = 0.0, capsule_radius: typing.SupportsFloat | typing.SupportsIndex = -1.0) -> None:
        """
        Declares a body the hand may touch, with its bounding radius (m) and optionally a bounding capsule along its local x (half length, radius, m; radius < 0: none).
        """
    @property
    def awake_count(self) -> int:
        """
        count of pads awake now
        """
    @property
    def names(self) -> list[str]:
        """
        each pad's name, in pad order
        """
    @property
    def spec(self) -> PadSpec:
        """
        the pads' description
        """
    @property
    def warnings(self) -> list[str]:
        """
        the warnings of the build
        """
class TouchConfig:
    """
    Touch thresholds: contact (N), slip (m/s).
    """
    def __init__(self) -> None:
        ...
    @property
    def contact_threshold(self) -> float:
        """
        (N, >= 0) a link or hand part touches when its force exceeds this
        """
    @contact_threshold.setter
    def contact_threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sense_self_contact(self) -> bool:
        """
        whether the hand's contacts with itself are sensed
        """
    @sense_self_contact.setter
    def sense_self_contact(self, arg0: bool) -> None:
        ...
    @property
    def slip_threshold(self) -> float:
        """
        (m/s, > 0) slip above this at a contacting link counts as slipping
        """
    @slip_threshold.setter
    def slip_threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tear_deviation(self) -> float:
        """
        (m, > 0) a cube this far from its rest position means a torn lattice
        """
    @tear_deviation.setter
    def tear_deviation(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TouchSystem:
    """
    Meissner (N), Pacinian (m), slip (m/s) per pad link, and touch per hand part (N); arrays are live NumPy views updated by read()/step().
    """
    def __init__(self, arm: graspling._graspling.body.HandArm, pads: FingerPads, config: TouchConfig = ...) -> None:
        """
        The touch system of `pads` on `arm` (None: the pads alone, no digit backs or palm), both kept alive by it; ConfigError for a bad config.
        """
    def is_thumb_pad(self, pad: typing.SupportsInt | typing.SupportsIndex) -> bool:
        """
        Whether pad `pad` is on the thumb.
        """
    def pad_touch(self, pad: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        Touch (N) of pad `pad`: the sum of its links' Meissner force.
        """
    def read(self, world: graspling._graspling.physics.World) -> None:
        """
        Reads the world's body states and contacts into the readings; StaleIdError for another world than the pads'.
        """
    def step(self, world: graspling._graspling.physics.World, pads: FingerPads) -> graspling._graspling.physics.StepStatus:
        """
        pads.update, world.step, read: one step of a hand with pads.
        """
    @property
    def config(self) -> TouchConfig:
        """
        the sensors' thresholds
        """
    @property
    def contacts(self) -> list[graspling._graspling.physics.Contact]:
        """
        every contact point of the last step, as read with the readings (a copy)
        """
    @property
    def intact(self) -> bool:
        """
        False when max_deviation exceeds TouchConfig.tear_deviation or a reading is not finite (a torn lattice)
        """
    @property
    def max_deviation(self) -> float:
        """
        m: the largest deviation of any cube (every layer) from its rest position
        """
    @property
    def max_slip(self) -> float:
        """
        m/s: the largest slip over all links in contact
        """
    @property
    def meissner(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        N: the normal contact force on each surface link (friction not included), shape (pads, links)
        """
    @property
    def pacinian(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        m: each surface link's deviation from its rest position in the phalanx frame, shape (pads, links)
        """
    @property
    def part_names(self) -> list[str]:
        """
        the hand parts: '<digit>_pad' per pad, '<digit>_back' per digit, 'palm'
        """
    @property
    def part_touch(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        N: the total normal force on each hand part (part_names), shape (parts,)
        """
    @property
    def slip(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        m/s: the force-weighted tangential speed of each touching link relative to what it touches (0 elsewhere), shape (pads, links)
        """
    @property
    def total_touch(self) -> float:
        """
        N: the sum of part_touch (the Stage 1 touch of the whole hand)
        """
class GraspReflexConfig:
    """
    Trigger (N), closing rate (closure/s).
    """
    def __init__(self) -> None:
        ...
    @property
    def closed(self) -> float:
        """
        ([0, 1]) the closure the reflex closes to
        """
    @closed.setter
    def closed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def closing_rate(self) -> float:
        """
        (1/s, > 0) closure per second once triggered
        """
    @closing_rate.setter
    def closing_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pads_trigger(self) -> bool:
        """
        a finger pad's touch triggers
        """
    @pads_trigger.setter
    def pads_trigger(self, arg0: bool) -> None:
        ...
    @property
    def palm_triggers(self) -> bool:
        """
        the palm's touch triggers
        """
    @palm_triggers.setter
    def palm_triggers(self, arg0: bool) -> None:
        ...
    @property
    def threshold(self) -> float:
        """
        (N, >= 0) touch force that triggers the closing
        """
    @threshold.setter
    def threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def thumb_triggers(self) -> bool:
        """
        the thumb pad's touch triggers
        """
    @thumb_triggers.setter
    def thumb_triggers(self, arg0: bool) -> None:
        ...
class GraspReflex:
    """
    Closes the fingers when the pads feel contact.
    """
    def __init__(self, config: GraspReflexConfig = ...) -> None:
        """
        An untriggered reflex.
        """
    def reset(self) -> None:
        """
        Back to untriggered.
        """
    def update(self, touch: TouchSystem, dt: typing.SupportsFloat | typing.SupportsIndex, controller: graspling._graspling.control.ArmController) -> None:
        """
        Per step (dt in s), after the touch readout: triggers on touch, then moves the controller's closure goal towards `closed`. Never raises.
        """
    @property
    def triggered(self) -> bool:
        """
        whether the reflex has triggered
        """
class TouchGrade:
    """
    The grade of a tactile reward: any touch < any opposition touch < a stable grasp.
    
    Members:
    
      none : no touch
    
      touch : a touch: reward in (0, 1)
    
      opposition : the thumb pad and a finger pad both touching: reward in (1, 2)
    
      stable : a stable grasp (the grasp test): stable_reward
    """
    __members__: typing.ClassVar[dict[str, TouchGrade]]
    none: typing.ClassVar[TouchGrade]
    opposition: typing.ClassVar[TouchGrade]
    stable: typing.ClassVar[TouchGrade]
    touch: typing.ClassVar[TouchGrade]
    @typing.overload
    def __eq__(self, other: TouchGrade) -> bool:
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
    def __ne__(self, other: TouchGrade) -> bool:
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
class TactileRewardConfig:
    """
    Reward scales (N) and the stable reward.
    """
    def __init__(self) -> None:
        ...
    @property
    def back_weight(self) -> float:
        """
        (weight, [0, 1]) weight of the digits' backs and sides in the touch
        """
    @back_weight.setter
    def back_weight(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def opposition_scale(self) -> float:
        """
        (N, > 0) force of the weaker side at which the opposition bonus is 0.5
        """
    @opposition_scale.setter
    def opposition_scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def opposition_threshold(self) -> float:
        """
        (N, >= 0) force on the thumb pad and a finger pad for an opposition touch
        """
    @opposition_threshold.setter
    def opposition_threshold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stable_reward(self) -> float:
        """
        (> 2) the reward of a stable grasp (above the best touch, 2)
        """
    @stable_reward.setter
    def stable_reward(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touch_scale(self) -> float:
        """
        (N, > 0) whole-hand touch at which the touch reward is 0.5
        """
    @touch_scale.setter
    def touch_scale(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TactileReward:
    """
    A graded tactile reward.
    """
    def __repr__(self) -> str:
        ...
    @property
    def grade(self) -> TouchGrade:
        """
        none, touch, opposition or stable
        """
    @property
    def value(self) -> float:
        """
        dimensionless, 0 for no touch
        """
class GraspTestConfig:
    """
    The lift test: s, rad, m.
    """
    def __init__(self) -> None:
        ...
    @property
    def grace_time(self) -> float:
        """
        (s, [0, 1000]) slip ignored this long after each phase starts
        """
    @grace_time.setter
    def grace_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hold_time(self) -> float:
        """
        (s, >= 0) held still after the lift
        """
    @hold_time.setter
    def hold_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lift_angle(self) -> float:
        """
        (rad, >= 0) the shoulder's lift during the test (0: held still)
        """
    @lift_angle.setter
    def lift_angle(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def lift_time(self) -> float:
        """
        (s, > 0) the lift's duration
        """
    @lift_time.setter
    def lift_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_drift(self) -> float:
        """
        (m, > 0) most the target may move in the hand
        """
    @max_drift.setter
    def max_drift(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def settle_time(self) -> float:
        """
        (s, >= 0) held still after the caregiver lets go
        """
    @settle_time.setter
    def settle_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def slip_time_constant(self) -> float:
        """
        (s, >= 0) slip is low-passed with this time constant (0: raw)
        """
    @slip_time_constant.setter
    def slip_time_constant(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def stop_when_decided(self) -> bool:
        """
        the test ends as soon as its outcome is known
        """
    @stop_when_decided.setter
    def stop_when_decided(self, arg0: bool) -> None:
        ...
class GraspTestResult:
    """
    The outcome of a stable-grasp test (release, settle, lift, hold).
    """
    @property
    def contact_kept(self) -> bool:
        """
        the thumb pad and a finger pad in contact at every judged step
        """
    @property
    def drift(self) -> float:
        """
        m: the target's displacement relative to the palm
        """
    @property
    def hand_rise(self) -> float:
        """
        m: how far the palm rose
        """
    @property
    def max_deviation(self) -> float:
        """
        m: the largest cube deviation from rest
        """
    @property
    def max_raw_slip(self) -> float:
        """
        m/s: the largest unfiltered link slip, for reference
        """
    @property
    def max_slip(self) -> float:
        """
        m/s: the largest low-passed link slip over the judged steps
        """
    @property
    def min_finger_touch(self) -> float:
        """
        N: the weakest best-finger-pad touch over the judged steps
        """
    @property
    def min_thumb_touch(self) -> float:
        """
        N: the weakest thumb-pad touch over the judged steps
        """
    @property
    def no_slip(self) -> bool:
        """
        max_slip <= the slip threshold
        """
    @property
    def reason(self) -> str:
        """
        'stable', or why not
        """
    @property
    def stable(self) -> bool:
        """
        whether the grasp was stable: contact kept, no slip, the target stayed
        """
    @property
    def status(self) -> graspling._graspling.physics.StepStatus:
        """
        the first non-ok step, if any
        """
    @property
    def stayed(self) -> bool:
        """
        drift <= max_drift and the target rose with the hand
        """
    @property
    def steps(self) -> int:
        """
        count of steps the test ran (settle, lift, hold)
        """
    @property
    def stopped_early(self) -> bool:
        """
        decided before the hold's end (stop_when_decided)
        """
    @property
    def target_rise(self) -> float:
        """
        m: how far the target rose during lift and hold
        """
class PressScenarioConfig:
    """
    One pad pressed by a kinematic presser.
    """
    def __init__(self) -> None:
        ...
    @property
    def average_time(self) -> float:
        """
        s over which the readings are averaged
        """
    @average_time.setter
    def average_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pad(self) -> PadSpec:
        """
        the pad pressed
        """
    @pad.setter
    def pad(self, arg0: PadSpec) -> None:
        ...
    @property
    def presser(self) -> graspling._graspling.physics.Box | graspling._graspling.physics.Sphere | graspling._graspling.physics.Capsule | graspling._graspling.physics.Cylinder | graspling._graspling.physics.ConvexHull:
        """
        the presser's shape (default a 2 cm sphere), m
        """
    @presser.setter
    def presser(self, arg0: graspling._graspling.physics.Box | graspling._graspling.physics.Sphere | graspling._graspling.physics.Capsule | graspling._graspling.physics.Cylinder | graspling._graspling.physics.ConvexHull) -> None:
        ...
    @property
    def presser_friction(self) -> float:
        """
        the presser's Coulomb friction coefficient
        """
    @presser_friction.setter
    def presser_friction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def settle_time(self) -> float:
        """
        s held at a depth before averaging
        """
    @settle_time.setter
    def settle_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def speed(self) -> float:
        """
        m/s at which the presser moves between depths
        """
    @speed.setter
    def speed(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touch(self) -> TouchConfig:
        """
        the touch system's thresholds
        """
    @touch.setter
    def touch(self, arg0: TouchConfig) -> None:
        ...
class PressScenario:
    """
    A pad on a static phalanx, skin up, and a presser.
    """
    def __init__(self, backend: str = 'bullet', config: PressScenarioConfig = ..., time_step: typing.SupportsFloat | typing.SupportsIndex = 0.001) -> None:
        """
        The scenario in a fresh world on `backend` stepping `time_step` s.
        """
    def drag(self, speed: typing.SupportsFloat | typing.SupportsIndex, seconds: typing.SupportsFloat | typing.SupportsIndex) -> dict:
        """
        At the current depth, moves the presser along the pad's x at `speed` m/s for `seconds` s (speed 0: holds still), averaging over the second half.
        """
    def press(self, depth: typing.SupportsFloat | typing.SupportsIndex) -> dict:
        """
        Lowers the presser to `depth` m below the rest surface; averaged readings.
        """
    @property
    def pad_spec(self) -> PadSpec:
        """
        the pad's description
        """
    @property
    def touch(self) -> TouchSystem:
        """
        the pad's touch system (live readings)
        """
class GraspScenarioConfig:
    """
    Reach, present a cylinder, close, lift.
    """
    def __init__(self) -> None:
        ...
    @property
    def approach(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        the approach motor state: rad (closure 0 .. 1), shape (5,); the palm level, facing down, above the cylinder
        """
    @approach.setter
    def approach(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> None:
        ...
    @property
    def centre_in_palm(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m, palm frame: the cylinder's centre at the approach pose, shape (3,)
        """
    @centre_in_palm.setter
    def centre_in_palm(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def friction(self) -> float:
        """
        the cylinder's Coulomb friction coefficient
        """
    @friction.setter
    def friction(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def length(self) -> float:
        """
        m: the cylinder's
        """
    @length.setter
    def length(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def mass(self) -> float:
        """
        kg: the cylinder's
        """
    @mass.setter
    def mass(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def pads(self) -> PadSpec:
        """
        the pads' description
        """
    @pads.setter
    def pads(self, arg0: PadSpec) -> None:
        ...
    @property
    def radius(self) -> float:
        """
        m: the cylinder's
        """
    @radius.setter
    def radius(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sleep(self) -> PadSleepConfig:
        """
        when the pads sleep
        """
    @sleep.setter
    def sleep(self, arg0: PadSleepConfig) -> None:
        ...
    @property
    def start(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        the start motor state: rad (closure 0 .. 1), shape (5,)
        """
    @start.setter
    def start(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> None:
        ...
    @property
    def test(self) -> GraspTestConfig:
        """
        the stable-grasp test
        """
    @test.setter
    def test(self, arg0: GraspTestConfig) -> None:
        ...
    @property
    def touch(self) -> TouchConfig:
        """
        the touch system's thresholds
        """
    @touch.setter
    def touch(self, arg0: TouchConfig) -> None:
        ...
    @property
    def with_pads(self) -> bool:
        """
        whether the hand has pads
        """
    @with_pads.setter
    def with_pads(self, arg0: bool) -> None:
        ...
class GraspScenario:
    """
    The shared grasp scenario on one backend.
    """
    def __init__(self, backend: str = 'bullet', config: GraspScenarioConfig = ...) -> None:
        """
        The scenario in a fresh world on `backend`.
        """
    def close(self) -> bool:
        """
        Ramps the closure goal to 1 over close_time; False if a step failed.
        """
    def present(self) -> bool:
        """
        Brings the cylinder up into the hand; False if a step failed.
        """
    def reach(self) -> bool:
        """
        Reaches to the approach pose; False if a step failed.
        """
    def test(self) -> GraspTestResult:
        """
        Lets the cylinder go (dynamic) and runs the stable-grasp test.
        """
    @property
    def awake_pads(self) -> int:
        """
        count of pads awake now
        """
    @property
    def touch(self) -> TouchSystem:
        """
        the hand's touch system (live readings)
        """
def tactile_reward(touch: TouchSystem, config: TactileRewardConfig = ..., stable_grasp: bool = False) -> TactileReward:
    """
    The graded reward of the current touch readings: touch < opposition < stable.
    """
