"""
The joint-space PID and its gain tuning.
"""
from __future__ import annotations
import collections.abc
import graspling._graspling.body
import graspling._graspling.physics
import numpy
import numpy.typing
import typing
__all__: list[str] = ['ArmController', 'ArmControllerConfig', 'NelderMeadOptions', 'PidGains', 'PidTuningConfig', 'PidTuningResult', 'ReachMeasure', 'ReachOptions', 'ReachResult', 'reach_measure', 'run_reach', 'tune_pid', 'tuned_gains']
class PidGains:
    """
    Gains of one joint: kp (N m/rad), ki (N m/(rad s)), kd (N m s/rad).
    """
    @typing.overload
    def __init__(self) -> None:
        ...
    @typing.overload
    def __init__(self, kp: typing.SupportsFloat | typing.SupportsIndex, ki: typing.SupportsFloat | typing.SupportsIndex, kd: typing.SupportsFloat | typing.SupportsIndex, integral_limit: typing.SupportsFloat | typing.SupportsIndex = ..., max_output: typing.SupportsFloat | typing.SupportsIndex = ...) -> None:
        """
        kp N m/rad, ki N m/(rad s), kd N m s/rad, integral_limit rad s, max_output N m.
        """
    @property
    def integral_limit(self) -> float:
        """
        rad s: the largest |integral of the error| kept (anti-windup)
        """
    @integral_limit.setter
    def integral_limit(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kd(self) -> float:
        """
        N m s/rad: the derivative gain, on the measured rate
        """
    @kd.setter
    def kd(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def ki(self) -> float:
        """
        N m/(rad s): the integral gain
        """
    @ki.setter
    def ki(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def kp(self) -> float:
        """
        N m/rad: the proportional gain
        """
    @kp.setter
    def kp(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_output(self) -> float:
        """
        N m: the largest |torque|; the actuator's own limit applies on top
        """
    @max_output.setter
    def max_output(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ArmControllerConfig:
    """
    PID gains per motor DOF (digit joints share the closure's).
    """
    def __init__(self) -> None:
        ...
    @property
    def gains(self) -> typing.Annotated[list[PidGains], "FixedSize(5)"]:
        """
        5 PidGains: shoulder yaw, pitch, elbow, forearm twist, closure
        """
    @gains.setter
    def gains(self, arg0: typing.Annotated[collections.abc.Sequence[PidGains], "FixedSize(5)"]) -> None:
        ...
class ArmController:
    """
    One PID per hinge, driving the arm to a goal motor state.
    """
    def __init__(self, arm: graspling._graspling.body.HandArm, config: ArmControllerConfig = ...) -> None:
        """
        A controller of `arm` (kept alive by it); ConfigError for bad gains.
        """
    def reset(self) -> None:
        """
        Zeroes the integrators.
        """
    def set_goal(self, goal: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> None:
        """
        Sets the goal motor state (rad; closure 0 .. 1; shape (5,)); ConfigError naming the DOF when one is out of its range.
        """
    def set_goal_clamped(self, goal: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> None:
        """
        Sets the goal motor state (shape (5,)), clamping each DOF into its range.
        """
    def update(self, joint_states: graspling._graspling.physics.JointStates, dt: typing.SupportsFloat | typing.SupportsIndex, torques: numpy.ndarray) -> None:
        """
        Writes the arm's joint torques into `torques` (a writable float64 array of world.joint_slot_count entries). ConfigError, with nothing written, for a dt that is not finite and > 0, a readout or torque array too short for the arm, or a non-finite joint state.
        """
    @property
    def goal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        the goal motor state: rad (closure 0 .. 1), shape (5,)
        """
class ReachOptions:
    """
    When a reach ends: settled (every joint near its goal and slow for hold_time) or timed out.
    """
    def __init__(self) -> None:
        ...
    @property
    def hold_time(self) -> float:
        """
        s: ...for this long, to count as settled
        """
    @hold_time.setter
    def hold_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def timeout(self) -> float:
        """
        s of simulated time
        """
    @timeout.setter
    def timeout(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def tolerance(self) -> float:
        """
        rad: every arm joint and the mean digit joint this close to the goal...
        """
    @tolerance.setter
    def tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def velocity_tolerance(self) -> float:
        """
        rad/s: ...and slower than this...
        """
    @velocity_tolerance.setter
    def velocity_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class ReachResult:
    """
    The outcome of one reach (run_reach).
    """
    @property
    def duration(self) -> float:
        """
        s simulated
        """
    @property
    def final_error(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        goal - final_state, shape (5,)
        """
    @property
    def final_state(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        the measured motor state at the end, shape (5,)
        """
    @property
    def goal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        the goal motor state: rad (closure 0 .. 1), shape (5,)
        """
    @property
    def hand_position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m, world: the palm centre at the end, simulated, shape (3,)
        """
    @property
    def hand_position_fk(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m, world: the same from the core's forward kinematics, shape (3,)
        """
    @property
    def max_joint_error(self) -> float:
        """
        rad: the largest |goal - angle| over every hinge of the arm at the end
        """
    @property
    def overshoot(self) -> typing.Annotated[list[float], "FixedSize(5)"]:
        """
        rad (>= 0): the largest excursion past the goal per motor DOF (closure: the mean of its joints), 5 values
        """
    @property
    def settle_time(self) -> float:
        """
        s from the start after which every joint stayed within tolerance; the full duration if it never settled
        """
    @property
    def settled(self) -> bool:
        """
        whether the reach settled before the timeout
        """
    @property
    def status(self) -> graspling._graspling.physics.StepStatus:
        """
        the first non-ok step, if any (the reach stops there)
        """
    @property
    def steps(self) -> int:
        """
        count of physics steps
        """
class NelderMeadOptions:
    """
    The budget and simplex of a Nelder-Mead search.
    """
    def __init__(self) -> None:
        ...
    @property
    def initial_step(self) -> float:
        """
        offset of the initial simplex's vertices, per coordinate (tune_pid's coordinates are the gains' log-scales)
        """
    @initial_step.setter
    def initial_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_evaluations(self) -> int:
        """
        count of evaluations of the objective
        """
    @max_evaluations.setter
    def max_evaluations(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def tolerance(self) -> float:
        """
        stop when the simplex's values differ by less than this (the objective's unit)
        """
    @tolerance.setter
    def tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PidTuningConfig:
    """
    How tune_pid scores and searches gains.
    """
    def __init__(self) -> None:
        ...
    @property
    def error_weight(self) -> float:
        """
        s/rad: the measure's price of accuracy (100: a 0.01 rad final error costs as much as 1 s slower)
        """
    @error_weight.setter
    def error_weight(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def goal_margin(self) -> float:
        """
        rad (closure: fraction) kept inside each range for goals
        """
    @goal_margin.setter
    def goal_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def goals(self) -> int:
        """
        count of random goal motor states per evaluation of the measure
        """
    @goals.setter
    def goals(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def reach(self) -> ReachOptions:
        """
        each reach's options
        """
    @reach.setter
    def reach(self, arg0: ReachOptions) -> None:
        ...
    @property
    def search(self) -> NelderMeadOptions:
        """
        the search's budget and simplex size
        """
    @search.setter
    def search(self, arg0: NelderMeadOptions) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        of the goal stream (the same goals for every evaluation)
        """
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def world(self) -> graspling._graspling.physics.WorldConfig:
        """
        the worlds the reaches run in
        """
    @world.setter
    def world(self, arg0: graspling._graspling.physics.WorldConfig) -> None:
        ...
class ReachMeasure:
    """
    Mean of settle time + error_weight x final joint error over the goals (s).
    """
    @property
    def failed(self) -> int:
        """
        count of goals whose simulation failed
        """
    @property
    def goals(self) -> int:
        """
        count of goals reached for
        """
    @property
    def mean_max_joint_error(self) -> float:
        """
        rad
        """
    @property
    def mean_overshoot(self) -> float:
        """
        rad, over goals and DOFs
        """
    @property
    def mean_settle_time(self) -> float:
        """
        s
        """
    @property
    def settled(self) -> int:
        """
        count of goals that settled
        """
    @property
    def value(self) -> float:
        """
        s: the mean over goals of settle time (the timeout if never) + error_weight x the largest final joint error; lower is better
        """
class PidTuningResult:
    """
    What tune_pid found.
    """
    @property
    def after(self) -> ArmControllerConfig:
        """
        the best gains found
        """
    @property
    def before(self) -> ArmControllerConfig:
        """
        the starting gains
        """
    @property
    def best_by_evaluation(self) -> list[float]:
        """
        s: the best measure value after each evaluation
        """
    @property
    def evaluations(self) -> int:
        """
        count of evaluations of the measure
        """
    @property
    def measure_after(self) -> ReachMeasure:
        """
        the measure of the best gains
        """
    @property
    def measure_before(self) -> ReachMeasure:
        """
        the measure of the starting gains
        """
def reach_measure(backend: str, spec: graspling._graspling.body.ArmSpec = ..., gains: ArmControllerConfig = ..., config: PidTuningConfig = ...) -> ReachMeasure:
    """
    Scores a set of PID gains on a backend.
    """
def run_reach(world: graspling._graspling.physics.World, arm: graspling._graspling.body.HandArm, controller: ArmController, goal: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"], options: ReachOptions = ...) -> ReachResult:
    """
    Drives the arm to `goal` with the PID until it settles or times out. StaleIdError when the arm is not (or no longer wholly) in `world`, ConfigError when the controller drives another arm, ConcurrentUseError when another thread uses `world`.
    """
def tune_pid(backend: str, spec: graspling._graspling.body.ArmSpec = ..., start: ArmControllerConfig = ..., config: PidTuningConfig = ...) -> PidTuningResult:
    """
    Nelder-Mead search of the PID gains for reach speed and accuracy (paper 4.4).
    """
def tuned_gains(backend: str) -> ArmControllerConfig:
    """
    The gains a backend declares as tuned for it (BackendDefaults.tuned "pid.<dof>"); the defaults for each DOF it leaves out.
    """
