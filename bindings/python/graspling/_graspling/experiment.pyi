"""
Trials, episodes, Stage 1 and 2, the experiment and its studies.
"""
from __future__ import annotations
import collections.abc
import graspling._graspling.body
import graspling._graspling.control
import graspling._graspling.learn
import graspling._graspling.physics
import graspling._graspling.scene
import graspling._graspling.touch
import graspling._graspling.vision
import numpy
import numpy.typing
import os
import pathlib
import typing
__all__: list[str] = ['ArmAtReflex', 'CeilingPoint', 'CeilingReport', 'CeilingStart', 'CurvePoint', 'Episode', 'EpisodeBody', 'Evaluation', 'Experiment', 'ExperimentConfig', 'FreeSwingConfig', 'GRASP_FAILURES', 'GoalSource', 'GraspCeilingConfig', 'GraspEvaluation', 'GraspTrialConfig', 'GraspTrialResult', 'MAX_CONFIG_BYTES', 'NoiseClock', 'PerturbationInput', 'PerturbationRule', 'PhaseCost', 'Progress', 'ReachFrame', 'ReachLocation', 'ReachTarget', 'ReachTraceConfig', 'RunOptions', 'RunPhase', 'SimTrace', 'SoakConfig', 'SoakFailure', 'SoakResult', 'Stage1', 'Stage1Config', 'Stage1Report', 'Stage2', 'Stage2Config', 'StateCheckConfig', 'TrialConfig', 'TrialCost', 'TrialEnd', 'TrialResult', 'TrialSetup', 'ceiling_candidates', 'config_reference', 'consistency_error', 'default_solver_iterations', 'energy_drift', 'free_swing', 'grasp_ceiling', 'grasp_trace', 'reach_trace', 'run_experiment', 'run_soak', 'soak_trial']
class StateCheckConfig:
    """
    The check of a trial's final state (m, m, rad): a state that fails it ends the trial failed.
    """
    def __init__(self) -> None:
        ...
    @property
    def joint_slack(self) -> float:
        """
        (rad, >= 0) how far past its range a joint may be
        """
    @joint_slack.setter
    def joint_slack(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_chain_gap(self) -> float:
        """
        (m, > 0) largest gap of an arm link from its forward kinematics
        """
    @max_chain_gap.setter
    def max_chain_gap(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_depth(self) -> float:
        """
        (m, > 0) deepest contact allowed
        """
    @max_depth.setter
    def max_depth(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class TrialConfig:
    """
    How one trial runs (s, rad, rad/s).
    """
    def __init__(self) -> None:
        ...
    @property
    def goal_extension(self) -> float:
        """
        (rad, [0, 1]) the PID's goal lies this far past the provider's, along the line from rest
        """
    @goal_extension.setter
    def goal_extension(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def hand_point(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (m, [-0.5, 0.5]) the closest-approach point, in the palm frame
        """
    @hand_point.setter
    def hand_point(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def pad_sleep(self) -> graspling._graspling.touch.PadSleepConfig:
        """
        pads sleep while the target is far
        """
    @pad_sleep.setter
    def pad_sleep(self, arg0: graspling._graspling.touch.PadSleepConfig) -> None:
        ...
    @property
    def pads(self) -> graspling._graspling.touch.PadSpec:
        """
        the finger pads
        """
    @pads.setter
    def pads(self, arg0: graspling._graspling.touch.PadSpec) -> None:
        ...
    @property
    def presenter(self) -> graspling._graspling.scene.PresenterConfig:
        """
        the caregiver's hold of the target
        """
    @presenter.setter
    def presenter(self, arg0: graspling._graspling.scene.PresenterConfig) -> None:
        ...
    @property
    def reach_time(self) -> float:
        """
        (s, >= 0) the goal's minimum-jerk ramp from the start pose (0: a jump)
        """
    @reach_time.setter
    def reach_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reward(self) -> graspling._graspling.touch.TactileRewardConfig:
        """
        the touch reward
        """
    @reward.setter
    def reward(self, arg0: graspling._graspling.touch.TactileRewardConfig) -> None:
        ...
    @property
    def reward_time_constant(self) -> float:
        """
        (s, >= 0) the best frame's reward is low-passed with this (0: raw)
        """
    @reward_time_constant.setter
    def reward_time_constant(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def settle_hold(self) -> float:
        """
        (s, >= 0) ...for this long
        """
    @settle_hold.setter
    def settle_hold(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def settle_tolerance(self) -> float:
        """
        (rad, > 0) the reach has settled when the arm joints are this close...
        """
    @settle_tolerance.setter
    def settle_tolerance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def settle_velocity(self) -> float:
        """
        (rad/s, > 0) ...and this slow...
        """
    @settle_velocity.setter
    def settle_velocity(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def state_check(self) -> StateCheckConfig:
        """
        the final-state check
        """
    @state_check.setter
    def state_check(self, arg0: StateCheckConfig) -> None:
        ...
    @property
    def timeout(self) -> float:
        """
        (s, > 0) simulated time before the reach is given up
        """
    @timeout.setter
    def timeout(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def touch(self) -> graspling._graspling.touch.TouchConfig:
        """
        the touch sensors' thresholds
        """
    @touch.setter
    def touch(self, arg0: graspling._graspling.touch.TouchConfig) -> None:
        ...
    @property
    def touch_window(self) -> float:
        """
        (s, >= 0) frames still read after the first touch
        """
    @touch_window.setter
    def touch_window(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def world(self) -> graspling._graspling.physics.WorldConfig:
        """
        the physics world (time step at most 0.01 s)
        """
    @world.setter
    def world(self, arg0: graspling._graspling.physics.WorldConfig) -> None:
        ...
class TrialEnd:
    """
    How a trial ended.
    
    Members:
    
      settled : the arm came to rest at its goal without a touch
    
      timeout : neither settled nor touched within the timeout
    
      touched : touch_window after the first touch
    
      unseen : the retina did not see the target: no reach
    
      failed : the simulation blew up (non-finite, runaway, torn pads): never learnt from
    """
    __members__: typing.ClassVar[dict[str, TrialEnd]]
    failed: typing.ClassVar[TrialEnd]
    settled: typing.ClassVar[TrialEnd]
    timeout: typing.ClassVar[TrialEnd]
    touched: typing.ClassVar[TrialEnd]
    unseen: typing.ClassVar[TrialEnd]
    @typing.overload
    def __eq__(self, other: TrialEnd) -> bool:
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
    def __ne__(self, other: TrialEnd) -> bool:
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
class PhaseCost:
    """
    One phase of a trial's wall clock: wall (s), engine (s of it inside the backend's step), steps.
    """
    @property
    def engine(self) -> float:
        """
        s of it inside the backend's step
        """
    @property
    def steps(self) -> int:
        """
        count of steps it simulated
        """
    @property
    def wall(self) -> float:
        """
        s of wall clock in all
        """
class TrialCost:
    """
    A trial's wall clock by phase.
    """
    @property
    def build(self) -> PhaseCost:
        """
        the fresh world with the hand/arm, pads and target
        """
    @property
    def close(self) -> PhaseCost:
        """
        the hand closing until the test (or the end)
        """
    @property
    def reach(self) -> PhaseCost:
        """
        Stage 1's whole reach, or a Stage 2 reach until its grasp reflex triggers
        """
    @property
    def test(self) -> PhaseCost:
        """
        the stable-grasp test
        """
class TrialResult:
    """
    One trial's outcome; joint triples in rad.
    """
    @property
    def best_joints(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad (shoulder yaw, pitch, elbow), shape (3,): the joint angles in that frame
        """
    @property
    def best_retina_location(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        retina-centred (x, y normalised, z m) of the target in that frame, shape (3,); 0 without a touch
        """
    @property
    def best_reward(self) -> float:
        """
        the highest reward of any frame (0: no touch)
        """
    @property
    def best_target_position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m, world: the target's centre in that frame, shape (3,); 0 without a touch
        """
    @property
    def best_time(self) -> float:
        """
        s: when that frame was
        """
    @property
    def best_total_touch(self) -> float:
        """
        N: the whole-hand touch in that frame
        """
    @property
    def build_time(self) -> float:
        """
        s of wall clock spent building the world
        """
    @property
    def closest_distance(self) -> float:
        """
        m: the smallest hand-target surface gap over the trial (0 from the first touch on): the miss distance
        """
    @property
    def closest_joints(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad (shoulder yaw, pitch, elbow), shape (3,): the joint angles at the closest approach
        """
    @property
    def closest_point_distance(self) -> float:
        """
        m: the smallest distance of the hand point from the presented target position
        """
    @property
    def cost(self) -> TrialCost:
        """
        wall_time by phase, with the engine's part of each
        """
    @property
    def duration(self) -> float:
        """
        s simulated
        """
    @property
    def end(self) -> TrialEnd:
        """
        how the trial ended
        """
    @property
    def exploration_noise(self) -> float:
        """
        rad sd added to the goal (Stage 1 training trials)
        """
    @property
    def failed_step(self) -> int:
        """
        the failed step's index, or -1
        """
    @property
    def final_hand(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m, world: the hand point at the end, shape (3,)
        """
    @property
    def final_joints(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad (shoulder yaw, pitch, elbow), shape (3,): at the end
        """
    @property
    def final_state_hash(self) -> int:
        """
        physics state hash of the world at the trial's end (after a grasp trial's test); 0 when the target was unseen. A re-run on the same build gives the same number.
        """
    @property
    def first_touch_time(self) -> float:
        """
        s: the first touching frame (-1: no touch)
        """
    @property
    def goal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad (shoulder yaw, pitch, elbow), shape (3,): the goal provider's goal (clamped)
        """
    @property
    def pads_intact(self) -> bool:
        """
        False when the pad lattice tore
        """
    @property
    def reach_goal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad (shoulder yaw, pitch, elbow), shape (3,): the PID's final goal, goal carried on by goal_extension (clamped; in Stage 2 the goal the perturbation is removed to)
        """
    @property
    def retina_location(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        the network's input: retina-centred (x, y normalised, z m), shape (3,)
        """
    @property
    def seen(self) -> bool:
        """
        whether the retina saw the target
        """
    @property
    def state_problem(self) -> str:
        """
        what the final-state check found wrong; empty when it passed or did not run
        """
    @property
    def status(self) -> graspling._graspling.physics.StepStatus:
        """
        the first failed step, when end is failed
        """
    @property
    def steps(self) -> int:
        """
        count of physics steps
        """
    @property
    def target_max_shift(self) -> float:
        """
        m: the largest distance the target's centre moved from where it was presented
        """
    @property
    def target_position(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m, world: where the target was presented, shape (3,)
        """
    @property
    def touched(self) -> bool:
        """
        whether some frame had a non-zero reward
        """
    @property
    def touched_before_failure(self) -> bool:
        """
        a failed trial touched before it failed (never learnt from, not counted as a touch)
        """
    @property
    def wall_time(self) -> float:
        """
        s of wall clock, world building included
        """
class TrialSetup:
    """
    What every trial of a run shares: backend, hand/arm, target, retina, PID gains and the trial config. Immutable once made; Stage1.setup is the experiment's.
    """
    def __init__(self, backend: str = 'bullet', arm: graspling._graspling.body.ArmModel | None = None, target: graspling._graspling.scene.TargetSpec = ..., retina: graspling._graspling.vision.RetinaSpec = ..., config: TrialConfig = ...) -> None:
        """
        Validates everything; the PID gains are the backend's tuned ones and solver iterations 0 become the backend's default. BackendError for an unknown backend, ConfigError naming a bad field.
        """
    @property
    def arm(self) -> graspling._graspling.body.ArmModel:
        """
        the hand/arm
        """
    @property
    def backend(self) -> str:
        """
        the registry key ('bullet', 'ode')
        """
    @property
    def config(self) -> TrialConfig:
        """
        how each trial runs (solver iterations resolved)
        """
    @property
    def pid(self) -> graspling._graspling.control.ArmControllerConfig:
        """
        the PID gains (tuned for the backend)
        """
    @property
    def retina(self) -> graspling._graspling.vision.Retina:
        """
        the camera
        """
    @property
    def target(self) -> graspling._graspling.scene.Target:
        """
        the presented object
        """
class NoiseClock:
    """
    What the exploration noise schedule counts.
    
    Members:
    
      trials : training trials done
    
      touches : rewarded training trials so far: the noise falls as competence grows
    """
    __members__: typing.ClassVar[dict[str, NoiseClock]]
    touches: typing.ClassVar[NoiseClock]
    trials: typing.ClassVar[NoiseClock]
    @typing.overload
    def __eq__(self, other: NoiseClock) -> bool:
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
    def __ne__(self, other: NoiseClock) -> bool:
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
class Stage1Config:
    """
    Every number of Stage 1 (docs/experiment.md).
    """
    def __init__(self) -> None:
        ...
    def validate(self) -> None:
        """
        Checks every field; ConfigError naming it.
        """
    @property
    def arm(self) -> graspling._graspling.body.ArmSpec:
        """
        the hand/arm
        """
    @arm.setter
    def arm(self, arg0: graspling._graspling.body.ArmSpec) -> None:
        ...
    @property
    def buffer(self) -> graspling._graspling.learn.TrainingBufferConfig:
        """
        the training buffer
        """
    @buffer.setter
    def buffer(self, arg0: graspling._graspling.learn.TrainingBufferConfig) -> None:
        ...
    @property
    def curriculum_start(self) -> float:
        """
        (rad, > 0) the curriculum's radius round the rest pose at trial 0
        """
    @curriculum_start.setter
    def curriculum_start(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def curriculum_trials(self) -> int:
        """
        (trials, [0, 1000000]) trials over which targets grow out from rest (0: off)
        """
    @curriculum_trials.setter
    def curriculum_trials(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def curve_interval(self) -> int:
        """
        (trials, [0, 1000000]) trials between learning-curve points (0: none)
        """
    @curve_interval.setter
    def curve_interval(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def curve_targets(self) -> int:
        """
        (targets, [1, 100000]) held-out targets per curve point
        """
    @curve_targets.setter
    def curve_targets(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def eval_targets(self) -> int:
        """
        (targets, [1, 100000]) held-out targets of the final evaluation
        """
    @eval_targets.setter
    def eval_targets(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def goal_margin(self) -> float:
        """
        (rad, >= 0) goals stay this far inside each joint's range
        """
    @goal_margin.setter
    def goal_margin(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def goal_widening(self) -> float:
        """
        (rad, > 0) the network's goals span the sampler's ranges widened by this
        """
    @goal_widening.setter
    def goal_widening(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def network(self) -> graspling._graspling.learn.ReachNetworkConfig:
        """
        the reach network
        """
    @network.setter
    def network(self, arg0: graspling._graspling.learn.ReachNetworkConfig) -> None:
        ...
    @property
    def noise(self) -> graspling._graspling.learn.AnnealingConfig:
        """
        the exploration noise's sd per joint, annealed
        """
    @noise.setter
    def noise(self, arg0: graspling._graspling.learn.AnnealingConfig) -> None:
        ...
    @property
    def noise_clock(self) -> NoiseClock:
        """
        what the noise schedule counts: training trials, or rewarded ones (trials, touches)
        """
    @noise_clock.setter
    def noise_clock(self, arg0: NoiseClock) -> None:
        ...
    @property
    def retina(self) -> graspling._graspling.vision.RetinaSpec:
        """
        the camera
        """
    @retina.setter
    def retina(self, arg0: graspling._graspling.vision.RetinaSpec) -> None:
        ...
    @property
    def sampler(self) -> graspling._graspling.scene.TargetSamplerConfig:
        """
        where targets are presented
        """
    @sampler.setter
    def sampler(self, arg0: graspling._graspling.scene.TargetSamplerConfig) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        the run's seed: targets, initial weights, noise, training order
        """
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def target(self) -> graspling._graspling.scene.TargetSpec:
        """
        the target
        """
    @target.setter
    def target(self, arg0: graspling._graspling.scene.TargetSpec) -> None:
        ...
    @property
    def threads(self) -> int:
        """
        count of threads for training (run_batch) and held-out evaluation
        """
    @threads.setter
    def threads(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def train(self) -> graspling._graspling.learn.TrainConfig:
        """
        the reach network's training after each touch
        """
    @train.setter
    def train(self, arg0: graspling._graspling.learn.TrainConfig) -> None:
        ...
    @property
    def trial(self) -> TrialConfig:
        """
        how each trial runs
        """
    @trial.setter
    def trial(self, arg0: TrialConfig) -> None:
        ...
    @property
    def trials(self) -> int:
        """
        (trials, [0, 1000000]) training trials
        """
    @trials.setter
    def trials(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class Evaluation:
    """
    Noise-free reaches to held-out targets (cm).
    """
    @property
    def failed(self) -> int:
        """
        count of trials whose simulation blew up (not touched)
        """
    @property
    def miss_mean_cm(self) -> float:
        """
        cm: the mean hand-target gap of the misses (not touched, not failed)
        """
    @property
    def miss_sd_cm(self) -> float:
        """
        cm: its sample sd (0 with fewer than 2 misses)
        """
    @property
    def results(self) -> list[TrialResult]:
        """
        one TrialResult per target, in target order
        """
    @property
    def rmse_cm(self) -> float:
        """
        cm: the RMS closest approach over all targets
        """
    @property
    def success_rate(self) -> float:
        """
        fraction: touched / targets
        """
    @property
    def targets(self) -> int:
        """
        count of held-out targets
        """
    @property
    def touched(self) -> int:
        """
        count of them touched
        """
    @property
    def touched_then_failed(self) -> int:
        """
        count of those that touched before the blow-up
        """
    @property
    def wall_time(self) -> float:
        """
        s
        """
class CurvePoint:
    """
    One learning-curve point: held-out reaches after `trials` training trials.
    """
    @property
    def rmse_cm(self) -> float:
        """
        cm: the RMS closest approach over the curve's held-out targets
        """
    @property
    def success_rate(self) -> float:
        """
        fraction of them touched
        """
    @property
    def trials(self) -> int:
        """
        count of training trials done
        """
class Stage1Report:
    """
    A whole Stage 1 run's numbers.
    """
    @property
    def backend(self) -> str:
        """
        the backend's name
        """
    @property
    def curve(self) -> list[CurvePoint]:
        """
        the learning curve's points
        """
    @property
    def failed_trials(self) -> int:
        """
        count of training trials whose simulation blew up
        """
    @property
    def final_evaluation(self) -> Evaluation:
        """
        the held-out evaluation at the end
        """
    @property
    def rewarded_trials(self) -> int:
        """
        count of training trials that touched (and trained)
        """
    @property
    def training_wall_time(self) -> float:
        """
        s: training trials only
        """
    @property
    def trials(self) -> int:
        """
        count of training trials
        """
    @property
    def wall_time(self) -> float:
        """
        s: everything
        """
class Stage1:
    """
    Stage 1, reaching to touch (paper §5): its mutable state.
    """
    def __init__(self, config: Stage1Config = ..., backend: str = 'bullet') -> None:
        """
        Validates the config and builds the setup on `backend`.
        """
    def curriculum_radius(self, trial: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        rad: how far from the rest pose (yaw, pitch, elbow) training trial `trial`'s target may lie under the curriculum (inf when it is off or over).
        """
    def evaluate(self, targets: collections.abc.Sequence[graspling._graspling.scene.TargetSample], threads: typing.SupportsInt | typing.SupportsIndex = 2) -> Evaluation:
        """
        Noise-free reaches to `targets` with the current network on `threads` threads; changes nothing. Ctrl-C stops it (KeyboardInterrupt).
        """
    def held_out_targets(self, n: typing.SupportsInt | typing.SupportsIndex) -> list[graspling._graspling.scene.TargetSample]:
        """
        The first `n` targets of the held-out test stream.
        """
    def next_noise(self) -> float:
        """
        rad sd: the exploration noise of the next training trial.
        """
    def noise_at(self, t: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        rad sd: the noise schedule at clock value `t` (trials or touches: noise_clock).
        """
    def restore(self, bytes: bytes, source: str = '<bytes>') -> None:
        """
        Puts back state_bytes(); FormatError naming `source` for damaged or foreign bytes.
        """
    def run(self, progress: typing.Any = None) -> Stage1Report:
        """
        The remaining training trials and the learning curve; progress(i, result) after each.
        """
    def run_trial(self) -> TrialResult:
        """
        Runs the next training trial (network goal + noise, reach, log the best frame, train after a touch).
        """
    def state_bytes(self) -> bytes:
        """
        The learning state (network, buffer, streams, counters) as checksummed bytes.
        """
    def training_target(self, trial: typing.SupportsInt | typing.SupportsIndex) -> graspling._graspling.scene.TargetSample:
        """
        The target of training trial `trial` (the training stream, under the curriculum).
        """
    @property
    def buffer(self) -> graspling._graspling.learn.TrainingBuffer:
        """
        a copy of the training buffer
        """
    @property
    def config(self) -> Stage1Config:
        """
        Stage 1's config
        """
    @property
    def failed_trials(self) -> int:
        """
        count of training trials whose simulation blew up
        """
    @property
    def network(self) -> graspling._graspling.learn.ReachNetwork:
        """
        a copy of the reach network
        """
    @property
    def rewarded_trials(self) -> int:
        """
        count of training trials that touched
        """
    @property
    def setup(self) -> TrialSetup:
        """
        The trial setup its trials share (for an Episode).
        """
    @property
    def trials_done(self) -> int:
        """
        count of training trials run
        """
class ArmAtReflex:
    """
    What the arm does once the grasp reflex triggered.
    
    Members:
    
      reach_on : the reach goes on to the plain goal (perturbation removed) while the hand closes
    
      stop : the arm holds where it is while the hand closes
    
      until_palm : the reach goes on until the palm touches the target, then the arm holds
    """
    __members__: typing.ClassVar[dict[str, ArmAtReflex]]
    reach_on: typing.ClassVar[ArmAtReflex]
    stop: typing.ClassVar[ArmAtReflex]
    until_palm: typing.ClassVar[ArmAtReflex]
    @typing.overload
    def __eq__(self, other: ArmAtReflex) -> bool:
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
    def __ne__(self, other: ArmAtReflex) -> bool:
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
class GraspTrialConfig:
    """
    What a Stage 2 trial adds: perturbation removal, reflex, test.
    """
    def __init__(self) -> None:
        ...
    @property
    def arm_at_reflex(self) -> ArmAtReflex:
        """
        what the arm does once the reflex triggers (reach_on, stop, until_palm)
        """
    @arm_at_reflex.setter
    def arm_at_reflex(self, arg0: ArmAtReflex) -> None:
        ...
    @property
    def close_time(self) -> float:
        """
        (s, > 0) the grasp is tested this long after the reflex triggers
        """
    @close_time.setter
    def close_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def presenter(self) -> graspling._graspling.scene.PresenterConfig:
        """
        the caregiver's hold of the target
        """
    @presenter.setter
    def presenter(self, arg0: graspling._graspling.scene.PresenterConfig) -> None:
        ...
    @property
    def reflex(self) -> graspling._graspling.touch.GraspReflexConfig:
        """
        the hard-wired grasp reflex
        """
    @reflex.setter
    def reflex(self, arg0: graspling._graspling.touch.GraspReflexConfig) -> None:
        ...
    @property
    def removal_distance(self) -> float:
        """
        (m, > 0) the perturbation goes when the hand point is this near the target
        """
    @removal_distance.setter
    def removal_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def removal_timeout(self) -> float:
        """
        (s, > 0) ...or at this time into the reach at the latest
        """
    @removal_timeout.setter
    def removal_timeout(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def test(self) -> graspling._graspling.touch.GraspTestConfig:
        """
        the stable-grasp test
        """
    @test.setter
    def test(self, arg0: graspling._graspling.touch.GraspTestConfig) -> None:
        ...
class GraspTrialResult:
    """
    How a Stage 2 trial went (rad, s, N, m); `reach` holds the Stage 1 fields.
    """
    @property
    def failure(self) -> str:
        """
        'grasped', or the first thing that went wrong (one of GRASP_FAILURES)
        """
    @property
    def finger_touch_closed(self) -> float:
        """
        N: the strongest finger pad's touch when the hand had closed (0 without a reflex)
        """
    @property
    def grasped(self) -> bool:
        """
        whether the test found a stable grasp
        """
    @property
    def hand_to_axis_closed(self) -> float:
        """
        m: from the hand point to the target's axis when the hand had closed (0 without a reflex)
        """
    @property
    def max_deviation(self) -> float:
        """
        m: the largest pad-cube deviation from rest in the reach
        """
    @property
    def opposition(self) -> bool:
        """
        whether some frame had an opposition touch
        """
    @property
    def outcome(self) -> str:
        """
        one word for how it ended: 'grasped', 'dropped', 'no_opposition', 'touched', 'settled', 'timeout', 'failed' or 'unseen'
        """
    @property
    def perturbation(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad (shoulder yaw, pitch, elbow), shape (3,): as applied
        """
    @property
    def reach(self) -> TrialResult:
        """
        the Stage 1 part: target, retina, goal, end, best frame, closest approach, steps (the grasp test included), failure
        """
    @property
    def reflex_joints(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad (shoulder yaw, pitch, elbow), shape (3,): when the reflex triggered; 0 when it never did
        """
    @property
    def reflex_location(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        retina-centred (x, y normalised, z m) of the target then, shape (3,); 0 when the reflex never triggered
        """
    @property
    def reflex_part(self) -> str:
        """
        the hand part that pressed hardest when the reflex triggered (TouchSystem.part_names); empty when it never did
        """
    @property
    def reflex_time(self) -> float:
        """
        s: when the reflex triggered (-1: never)
        """
    @property
    def reflex_triggered(self) -> bool:
        """
        whether the grasp reflex triggered
        """
    @property
    def removal_time(self) -> float:
        """
        s: when the perturbation was removed (-1: never applied)
        """
    @property
    def reward(self) -> float:
        """
        the trial's reward: the best frame's graded reward, or stable_reward for a stable grasp
        """
    @property
    def seated(self) -> bool:
        """
        whether the palm felt the target (touch above the reflex threshold) at some frame
        """
    @property
    def seated_joints(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad (shoulder yaw, pitch, elbow), shape (3,): at that first frame; 0 when never seated
        """
    @property
    def seated_location(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        retina-centred (x, y normalised, z m) of the target then, shape (3,); 0 when never seated
        """
    @property
    def seated_time(self) -> float:
        """
        s: the first such frame (-1: never)
        """
    @property
    def target_shift_closed(self) -> float:
        """
        m: how far the target then was from where it was presented (0 without a reflex)
        """
    @property
    def test(self) -> graspling._graspling.touch.GraspTestResult:
        """
        the grasp test's details, when tested
        """
    @property
    def tested(self) -> bool:
        """
        whether the stable-grasp test ran (opposition held after closing)
        """
    @property
    def thumb_touch_closed(self) -> float:
        """
        N: the thumb pad's touch when the hand had closed (0 without a reflex)
        """
class PerturbationRule:
    """
    What the perturbation network learns from (Stage2Config).
    
    Members:
    
      rewarded_choices : the paper's: rewarded trials log an item; each bank learns the chosen value's bump
    
      outcomes : every trial logs an item; each bank learns whether the chosen value reached min_reward
    """
    __members__: typing.ClassVar[dict[str, PerturbationRule]]
    outcomes: typing.ClassVar[PerturbationRule]
    rewarded_choices: typing.ClassVar[PerturbationRule]
    @typing.overload
    def __eq__(self, other: PerturbationRule) -> bool:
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
    def __ne__(self, other: PerturbationRule) -> bool:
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
class ReachTarget:
    """
    What the reach network learns from a Stage 2 grasp (Stage2Config).
    
    Members:
    
      held : the arm state that held the target
    
      unextended : the goal whose extension (goal_extension) is the held state
    """
    __members__: typing.ClassVar[dict[str, ReachTarget]]
    held: typing.ClassVar[ReachTarget]
    unextended: typing.ClassVar[ReachTarget]
    @typing.overload
    def __eq__(self, other: ReachTarget) -> bool:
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
    def __ne__(self, other: ReachTarget) -> bool:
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
class ReachFrame:
    """
    Which frame of a Stage 2 grasp the reach network learns (Stage2Config).
    
    Members:
    
      held : when the hand had closed on the target
    
      seated : the first frame the palm felt the target
    
      reflex : when the grasp reflex triggered
    """
    __members__: typing.ClassVar[dict[str, ReachFrame]]
    held: typing.ClassVar[ReachFrame]
    reflex: typing.ClassVar[ReachFrame]
    seated: typing.ClassVar[ReachFrame]
    @typing.overload
    def __eq__(self, other: ReachFrame) -> bool:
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
    def __ne__(self, other: ReachFrame) -> bool:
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
class ReachLocation:
    """
    Which retina location Stage 2's reach network pairs with an arm state (Stage2Config).
    
    Members:
    
      presented : where the target was presented, as the retina saw it before the reach
    
      at_frame : where the retina saw the target in the frame whose arm state is learnt
    """
    __members__: typing.ClassVar[dict[str, ReachLocation]]
    at_frame: typing.ClassVar[ReachLocation]
    presented: typing.ClassVar[ReachLocation]
    @typing.overload
    def __eq__(self, other: ReachLocation) -> bool:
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
    def __ne__(self, other: ReachLocation) -> bool:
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
class PerturbationInput:
    """
    What the perturbation network takes as the input of the items it learns (Stage2Config).
    
    Members:
    
      logged_goal : the goal arm state of the trial that logged the item
    
      current_goal : the goal the reach network gives now for where that trial's target was seen
    """
    __members__: typing.ClassVar[dict[str, PerturbationInput]]
    current_goal: typing.ClassVar[PerturbationInput]
    logged_goal: typing.ClassVar[PerturbationInput]
    @typing.overload
    def __eq__(self, other: PerturbationInput) -> bool:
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
    def __ne__(self, other: PerturbationInput) -> bool:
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
class GoalSource:
    """
    Where a Stage 2 trial's goal comes from (Stage2Config).
    
    Members:
    
      network : the reach network, from what the retina saw
    
      own : the target's own motor state (the reach network neither acts nor learns)
    """
    __members__: typing.ClassVar[dict[str, GoalSource]]
    network: typing.ClassVar[GoalSource]
    own: typing.ClassVar[GoalSource]
    @typing.overload
    def __eq__(self, other: GoalSource) -> bool:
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
    def __ne__(self, other: GoalSource) -> bool:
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
class Stage2Config:
    """
    Every number of Stage 2 (docs/experiment.md).
    """
    def __init__(self) -> None:
        ...
    def validate(self) -> None:
        """
        Checks every field; ConfigError naming it.
        """
    @property
    def batch(self) -> int:
        """
        (trials, [1, 64]) trials run at once from one learning state
        """
    @batch.setter
    def batch(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def buffer(self) -> graspling._graspling.learn.TrainingBufferConfig:
        """
        the perturbation items' buffer
        """
    @buffer.setter
    def buffer(self, arg0: graspling._graspling.learn.TrainingBufferConfig) -> None:
        ...
    @property
    def ceiling(self) -> bool:
        """
        also search each grid point's best fixed perturbation
        """
    @ceiling.setter
    def ceiling(self, arg0: bool) -> None:
        ...
    @property
    def ceiling_points(self) -> typing.Annotated[list[int], "FixedSize(3)"]:
        """
        (points, [1, 41]) the ceiling's candidates per DOF (yaw, pitch, elbow)
        """
    @ceiling_points.setter
    def ceiling_points(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def ceiling_span(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        (rad, [0, 2]) the largest perturbation the ceiling tries per DOF
        """
    @ceiling_span.setter
    def ceiling_span(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def curve_interval(self) -> int:
        """
        (trials, [0, 1000000]) trials between learning-curve points (0: none)
        """
    @curve_interval.setter
    def curve_interval(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def exploration_width(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (rad, [0, 3.2]) sd of the perturbation's direct exploration per joint
        """
    @exploration_width.setter
    def exploration_width(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def goal_source(self) -> GoalSource:
        """
        the goal the perturbation bends: the reach network's, or the target's own (network, own)
        """
    @goal_source.setter
    def goal_source(self, arg0: GoalSource) -> None:
        ...
    @property
    def grid(self) -> typing.Annotated[list[int], "FixedSize(3)"]:
        """
        (points, [1, 100]) the evaluation grid's points along x, y, z
        """
    @grid.setter
    def grid(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def learning_rate_factor(self) -> graspling._graspling.learn.AnnealingConfig:
        """
        the perturbation network's learning-rate factor, annealed
        """
    @learning_rate_factor.setter
    def learning_rate_factor(self, arg0: graspling._graspling.learn.AnnealingConfig) -> None:
        ...
    @property
    def min_reward(self) -> float:
        """
        (> 0) least reward of a trial the perturbation network learns
        """
    @min_reward.setter
    def min_reward(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def network(self) -> graspling._graspling.learn.PerturbationNetworkConfig:
        """
        the perturbation network
        """
    @network.setter
    def network(self, arg0: graspling._graspling.learn.PerturbationNetworkConfig) -> None:
        ...
    @property
    def outcome_spread(self) -> float:
        """
        (loss weight, [0, 1]) outcomes rule: weight of the spread term
        """
    @outcome_spread.setter
    def outcome_spread(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def perturbation_input(self) -> PerturbationInput:
        """
        the goal it is trained on: as logged, or as the reach network gives it now (logged_goal, current_goal)
        """
    @perturbation_input.setter
    def perturbation_input(self, arg0: PerturbationInput) -> None:
        ...
    @property
    def perturbation_noise(self) -> graspling._graspling.learn.AnnealingConfig:
        """
        the perturbation's exploration noise, annealed
        """
    @perturbation_noise.setter
    def perturbation_noise(self, arg0: graspling._graspling.learn.AnnealingConfig) -> None:
        ...
    @property
    def perturbation_rule(self) -> PerturbationRule:
        """
        what the perturbation network learns from (rewarded_choices, outcomes)
        """
    @perturbation_rule.setter
    def perturbation_rule(self, arg0: PerturbationRule) -> None:
        ...
    @property
    def reach_frame(self) -> ReachFrame:
        """
        the frame whose arm state it learns (held, seated, reflex)
        """
    @reach_frame.setter
    def reach_frame(self, arg0: ReachFrame) -> None:
        ...
    @property
    def reach_location(self) -> ReachLocation:
        """
        the retina location it pairs with that state (presented, at_frame)
        """
    @reach_location.setter
    def reach_location(self, arg0: ReachLocation) -> None:
        ...
    @property
    def reach_min_reward(self) -> float:
        """
        (>= 0) least reward of a trial the reach network learns
        """
    @reach_min_reward.setter
    def reach_min_reward(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reach_noise(self) -> float:
        """
        (rad, >= 0) sd of the reach's goal noise per joint
        """
    @reach_noise.setter
    def reach_noise(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reach_phase(self) -> int:
        """
        (trials, [0, 1000000]) first trials that train the reach network only
        """
    @reach_phase.setter
    def reach_phase(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def reach_stage1_items(self) -> int:
        """
        (items, [0, 1000000]) Stage 1 items kept in the reach buffer
        """
    @reach_stage1_items.setter
    def reach_stage1_items(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def reach_stage1_weight(self) -> float:
        """
        (reward factor, [0, 1]) the kept Stage 1 items' reward factor
        """
    @reach_stage1_weight.setter
    def reach_stage1_weight(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def reach_target(self) -> ReachTarget:
        """
        the arm state the reach network learns from a grasp (held, unextended)
        """
    @reach_target.setter
    def reach_target(self, arg0: ReachTarget) -> None:
        ...
    @property
    def threads(self) -> int:
        """
        count of threads for the grid evaluation and for a batch's trials
        """
    @threads.setter
    def threads(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def train(self) -> graspling._graspling.learn.TrainConfig:
        """
        the perturbation network's training
        """
    @train.setter
    def train(self, arg0: graspling._graspling.learn.TrainConfig) -> None:
        ...
    @property
    def trial(self) -> GraspTrialConfig:
        """
        what a grasp trial adds to Stage 1's trial
        """
    @trial.setter
    def trial(self, arg0: GraspTrialConfig) -> None:
        ...
    @property
    def trials(self) -> int:
        """
        (trials, [0, 1000000]) training trials
        """
    @trials.setter
    def trials(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class GraspEvaluation:
    """
    A grid evaluation: noise-free grasp trials with or without the perturbation; rates are fractions of the targets.
    """
    @property
    def failed(self) -> int:
        """
        count of trials whose simulation blew up
        """
    @property
    def grasp_success_rate(self) -> float:
        """
        fraction: grasped / targets
        """
    @property
    def grasped(self) -> int:
        """
        count of stable grasps
        """
    @property
    def locations(self) -> list[graspling._graspling.scene.TargetSample]:
        """
        the grid, in order
        """
    @property
    def opposition(self) -> int:
        """
        count of trials with an opposition touch
        """
    @property
    def opposition_touch_rate(self) -> float:
        """
        fraction: opposition / targets
        """
    @property
    def perturbed(self) -> bool:
        """
        whether the network's perturbation was applied
        """
    @property
    def results(self) -> list[GraspTrialResult]:
        """
        one GraspTrialResult per location
        """
    @property
    def sim_steps(self) -> int:
        """
        count of physics steps over all trials
        """
    @property
    def targets(self) -> int:
        """
        count of grid locations
        """
    @property
    def touch_rate(self) -> float:
        """
        fraction: touched / targets
        """
    @property
    def touched(self) -> int:
        """
        count of trials with any touch
        """
    @property
    def wall_time(self) -> float:
        """
        s
        """
class Stage2:
    """
    Stage 2, reaching to grasp (paper §6): both networks, both buffers and the random streams, continuing from a Stage 1.
    """
    def __init__(self, stage1: Stage1, config: Stage2Config = ...) -> None:
        """
        Takes copies of Stage 1's setup, sampler, reach network and buffer; validates the config (ConfigError naming the field).
        """
    def evaluate(self, targets: collections.abc.Sequence[graspling._graspling.scene.TargetSample], perturbed: bool = True, threads: typing.SupportsInt | typing.SupportsIndex = 2) -> GraspEvaluation:
        """
        Noise-free grasp trials at `targets`, with the network's perturbation or none. Ctrl-C stops it (KeyboardInterrupt).
        """
    def grid(self) -> list[graspling._graspling.scene.TargetSample]:
        """
        The evaluation grid's targets, in order.
        """
    def learning_rate_at(self, trial: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        Per unit reward: the perturbation network's learning rate for training trial `trial` (train.learning_rate times learning_rate_factor).
        """
    def noise_at(self, trial: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        Activity units (sd of the noise on the perturbation banks): the exploration noise of training trial `trial`, counted from the end of reach_phase.
        """
    def perturbation_items(self) -> graspling._graspling.learn.TrainingBuffer:
        """
        The items the perturbation network would be trained on now, each input a goal.
        """
    def restore(self, bytes: bytes, source: str = '<bytes>') -> None:
        """
        Puts back state_bytes(); FormatError naming `source` for damaged or foreign bytes.
        """
    def run_batch(self, max_trials: typing.SupportsInt | typing.SupportsIndex = 1) -> list[GraspTrialResult]:
        """
        The next trials (at most max_trials; fewer at the end), side by side on config.threads threads with the numbers of one at a time.
        """
    def run_trial(self) -> GraspTrialResult:
        """
        Runs the next training trial and learns from it.
        """
    def state_bytes(self) -> bytes:
        """
        The learning state as checksummed bytes.
        """
    def training_target(self, trial: typing.SupportsInt | typing.SupportsIndex) -> graspling._graspling.scene.TargetSample:
        """
        The target of training trial `trial` (Stage 2's own training stream).
        """
    @property
    def config(self) -> Stage2Config:
        """
        Stage 2's config
        """
    @property
    def discarded_trials(self) -> int:
        """
        count of those it cancelled or discarded
        """
    @property
    def failed_trials(self) -> int:
        """
        count of training trials whose simulation blew up
        """
    @property
    def learning_time(self) -> float:
        """
        s of wall clock spent learning since made or restored
        """
    @property
    def opposition_trials(self) -> int:
        """
        count of training trials with an opposition touch
        """
    @property
    def perturbation_buffer(self) -> graspling._graspling.learn.TrainingBuffer:
        """
        a copy of the perturbation network's buffer
        """
    @property
    def perturbation_network(self) -> graspling._graspling.learn.PerturbationNetwork:
        """
        a copy of the perturbation network
        """
    @property
    def reach_buffer(self) -> graspling._graspling.learn.TrainingBuffer:
        """
        a copy of the reach network's buffer
        """
    @property
    def reach_network(self) -> graspling._graspling.learn.ReachNetwork:
        """
        a copy of the reach network
        """
    @property
    def rewarded_trials(self) -> int:
        """
        count of training trials whose reward reached min_reward
        """
    @property
    def setup(self) -> TrialSetup:
        """
        The trial setup its trials share (Stage 1's; for an Episode).
        """
    @property
    def speculative_trials(self) -> int:
        """
        count of trials run_batch started ahead (batch 1) since made or restored
        """
    @property
    def stable_trials(self) -> int:
        """
        count of training trials with a stable grasp
        """
    @property
    def trials_done(self) -> int:
        """
        count of training trials run
        """
class EpisodeBody:
    """
    One body of an Episode's world as built: what a viewer draws.
    """
    def __repr__(self) -> str:
        ...
    @property
    def id(self) -> graspling._graspling.physics.BodyId:
        """
        its id in the episode's world
        """
    @property
    def motion(self) -> graspling._graspling.physics.MotionType:
        """
        dynamic, kinematic or static
        """
    @property
    def name(self) -> str:
        """
        the name it was built with
        """
    @property
    def shape(self) -> graspling._graspling.physics.Box | graspling._graspling.physics.Sphere | graspling._graspling.physics.Capsule | graspling._graspling.physics.Cylinder | graspling._graspling.physics.ConvexHull:
        """
        its collision shape, in its body frame
        """
    @property
    def slot(self) -> int:
        """
        its row in Episode.body_states
        """
class Episode:
    """
    One trial's world that the caller drives, built as a trial builds it (fresh world, hand at rest, target presented at `where`, the retina's look taken). Finish it as a trial (reach_to_touch, reach_to_grasp: the same numbers as Stage 1's and Stage 2's trials) or step it (set_goal, step, and read touch, motor_state, reward). Not thread-safe.
    """
    def __init__(self, setup: TrialSetup, where: graspling._graspling.scene.TargetSample, presenter: graspling._graspling.scene.PresenterConfig | None = None) -> None:
        """
        presenter: how the target is held (None: the setup's trial config's; Stage 2's trials use GraspTrialConfig.presenter).
        """
    def bodies(self) -> list[EpisodeBody]:
        """
        Every live body of the world (arm links, phalanges, pad cubes, target, presenter), in slot order.
        """
    def reach_to_grasp(self, config: GraspTrialConfig, goal: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], perturbation: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> GraspTrialResult:
        """
        The rest of a Stage 2 trial to `goal` with `perturbation` (rad, shape (3,) each).
        """
    def reach_to_touch(self, goal: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> TrialResult:
        """
        The rest of a Stage 1 trial to `goal` (shoulder yaw, pitch, elbow; rad, shape (3,)).
        """
    def reward(self) -> graspling._graspling.touch.TactileReward:
        """
        this frame's graded tactile reward (Stage 2's)
        """
    def set_goal(self, goal: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> None:
        """
        The PID's goal motor state, shape (5,): shoulder yaw, pitch, elbow, twist (rad), closure (0 open .. 1 closed); clamped into the joints' ranges.
        """
    def step(self, n: typing.SupportsInt | typing.SupportsIndex = 1) -> graspling._graspling.physics.StepStatus:
        """
        n physics steps under the PID (fewer if one fails); the last step's status.
        """
    def test_grasp(self, config: graspling._graspling.touch.GraspTestConfig = ...) -> graspling._graspling.touch.GraspTestResult:
        """
        The stable-grasp test from this frame (release, lift); the episode is over after.
        """
    def watch(self, observer: collections.abc.Callable[[], None] | None, every_steps: typing.SupportsInt | typing.SupportsIndex = 1) -> None:
        """
        Calls observer() after every `every_steps`-th physics step from now on, also inside reach_to_touch, reach_to_grasp and test_grasp; None stops. It may read the episode but not change it; an exception it raises ends the call that was stepping.
        """
    def whole_hand_reward(self) -> float:
        """
        this frame's Stage 1 reward: the whole hand's touch, graded as a touch
        """
    @property
    def body_states(self) -> graspling._graspling.physics.BodyStates:
        """
        this frame's body poses and velocities, one row per slot (a live view: copy to keep)
        """
    @property
    def failed(self) -> bool:
        """
        a step failed (engine trouble or torn pads): the episode is over
        """
    @property
    def goal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        the goal as clamped, shape (5,)
        """
    @property
    def hand_point(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        m, world, shape (3,)
        """
    @property
    def motor_rate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        rad/s (closure: 1/s), shape (5,)
        """
    @property
    def motor_state(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        rad (closure: fraction), shape (5,)
        """
    @property
    def over(self) -> bool:
        """
        whether nothing more can be done: finished as a trial, tested, or failed
        """
    @property
    def retina_location(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        retina-centred (x, y normalised, z m), shape (3,); 0 when unseen
        """
    @property
    def seen(self) -> bool:
        """
        whether the retina saw the target
        """
    @property
    def steps(self) -> int:
        """
        count of physics steps so far
        """
    @property
    def target_pose(self) -> graspling._graspling.physics.Pose:
        """
        the target's pose this frame
        """
    @property
    def target_shift(self) -> float:
        """
        m from where the target was presented
        """
    @property
    def time(self) -> float:
        """
        s simulated since the presentation
        """
    @property
    def time_step(self) -> float:
        """
        s
        """
    @property
    def touch(self) -> graspling._graspling.touch.TouchSystem:
        """
        this frame's touch readings (live views: copy to keep)
        """
    @property
    def where(self) -> graspling._graspling.scene.TargetSample:
        """
        where the target was presented
        """
class ExperimentConfig:
    """
    The whole experiment's config; its JSON form is the config file.
    """
    @staticmethod
    def from_json(text: str, source: str = '<string>', base_dir: os.PathLike | str | bytes = ...) -> ExperimentConfig:
        """
        Parses a config file's text; ConfigError naming the key for an unknown key, a wrong type or a value out of range. A relative mesh path is taken from base_dir when given, else from the working folder.
        """
    @staticmethod
    def load(path: os.PathLike | str | bytes) -> ExperimentConfig:
        """
        Reads and parses a config file (ConfigError naming the file or the key); a relative mesh path in it is resolved from the file's folder.
        """
    def __init__(self) -> None:
        ...
    def resolved_stage1(self) -> Stage1Config:
        """
        Stage 1's config with the run's seed and threads applied.
        """
    def resolved_stage2(self) -> Stage2Config:
        """
        Stage 2's config with the run's threads applied.
        """
    def to_json(self) -> str:
        """
        Every key with its value, as indented JSON: a complete config file.
        """
    def validate(self) -> None:
        """
        Checks every key, and every check the stages' components make when built.
        """
    @property
    def seed(self) -> int:
        """
        (>= 0) the run's seed: both stages' random streams derive from it
        """
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stage1(self) -> Stage1Config:
        """
        Stage 1: learning to reach
        """
    @stage1.setter
    def stage1(self, arg0: Stage1Config) -> None:
        ...
    @property
    def stage2(self) -> Stage2Config:
        """
        Stage 2: learning to grasp
        """
    @stage2.setter
    def stage2(self, arg0: Stage2Config) -> None:
        ...
    @property
    def threads(self) -> int:
        """
        (threads, [1, 64]) for training batches and the evaluations
        """
    @threads.setter
    def threads(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class Progress:
    """
    One progress event of run_experiment.
    """
    def __repr__(self) -> str:
        ...
    @property
    def done(self) -> int:
        """
        count of the phase's items done
        """
    @property
    def phase(self) -> str:
        """
        'stage1', 'stage1-curve', 'stage1-eval', 'stage2', 'stage2-eval' or 'stage2-eval-unperturbed'
        """
    @property
    def total(self) -> int:
        """
        count of the phase's items
        """
class RunOptions:
    """
    Where and how run_experiment writes its run.
    """
    def __init__(self) -> None:
        ...
    @property
    def folder_locked(self) -> bool:
        """
        the caller holds out_dir's .graspling.lock already (otherwise the run takes it; a folder another run holds is an OutputError)
        """
    @folder_locked.setter
    def folder_locked(self, arg0: bool) -> None:
        ...
    @property
    def force(self) -> bool:
        """
        overwrite out_dir's files of another run
        """
    @force.setter
    def force(self, arg0: bool) -> None:
        ...
    @property
    def out_dir(self) -> pathlib.Path:
        """
        the run's folder
        """
    @out_dir.setter
    def out_dir(self, arg0: os.PathLike | str | bytes) -> None:
        ...
    @property
    def resume(self) -> bool:
        """
        continue the run in out_dir from its checkpoint (its config and backend must match)
        """
    @resume.setter
    def resume(self, arg0: bool) -> None:
        ...
    @property
    def stop_after(self) -> int:
        """
        count of training trials (both stages, resumes included) after which to stop as if interrupted; -1 runs to the end
        """
    @stop_after.setter
    def stop_after(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class RunPhase:
    """
    A run's phases, in order; `done` once all have run.
    
    Members:
    
      stage1_training : Stage 1's trials, with its learning curve
    
      stage1_eval : Stage 1's held-out evaluation
    
      stage2_training : Stage 2's trials
    
      stage2_eval : the grid, with the learnt perturbation
    
      stage2_eval_unperturbed : the grid, without it
    
      stage2_ceiling : the grasp ceiling per grid point (Stage2Config.ceiling)
    
      done : every phase has run
    """
    __members__: typing.ClassVar[dict[str, RunPhase]]
    done: typing.ClassVar[RunPhase]
    stage1_eval: typing.ClassVar[RunPhase]
    stage1_training: typing.ClassVar[RunPhase]
    stage2_ceiling: typing.ClassVar[RunPhase]
    stage2_eval: typing.ClassVar[RunPhase]
    stage2_eval_unperturbed: typing.ClassVar[RunPhase]
    stage2_training: typing.ClassVar[RunPhase]
    @typing.overload
    def __eq__(self, other: RunPhase) -> bool:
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
    def __ne__(self, other: RunPhase) -> bool:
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
class Experiment:
    """
    The experiment driver phase by phase (run_experiment is Experiment(...).run()). Making one validates the config, locks and opens the folder (fresh, or resumed from its checkpoint); each phase method runs its phase when the run stands at it, checkpoints, and moves on; a phase already run is a no-op, one not reached a PhaseError.
    """
    def __init__(self, config: ExperimentConfig, backend: str, options: RunOptions, progress: typing.Any = None) -> None:
        """
        Validates the config, locks and opens options.out_dir (fresh, or resumed); progress(Progress) after every trial and evaluation.
        """
    def evaluate_grid(self, perturbed: bool) -> None:
        """
        The grid with the learnt perturbation (perturbed=True, first) or without it.
        """
    def evaluate_stage1(self) -> None:
        """
        Stage 1's held-out evaluation.
        """
    def find_ceiling(self) -> None:
        """
        The grasp ceiling per grid point, when stage2.ceiling is on.
        """
    def run(self) -> str:
        """
        Every phase not yet run, in order, then the report.
        """
    def train_stage1(self) -> bool:
        """
        Stage 1's trials and learning curve; False when stopped by options.stop_after.
        """
    def train_stage2(self) -> bool:
        """
        Stage 2's trials; False when stopped by options.stop_after.
        """
    def write_report(self) -> str:
        """
        Writes report.json as the run stands (partial before done); returns its text.
        """
    @property
    def config(self) -> ExperimentConfig:
        """
        the run's config as it runs: the backend's solver iterations filled in
        """
    @property
    def phase(self) -> RunPhase:
        """
        the phase the run stands at
        """
    @property
    def stage1(self) -> Stage1:
        """
        Stage 1's state (its network, buffer, counters) as the run stands.
        """
    @property
    def stage2(self) -> Stage2:
        """
        Stage 2's state as the run stands; None before Stage 2 began.
        """
class GraspCeilingConfig:
    """
    How the grasp-ceiling search runs: candidates per arm DOF over [-span, span] rad around center, tried by distance from it, center first.
    """
    def __init__(self) -> None:
        ...
    @property
    def center(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        rad: the perturbation the candidates are spread around (yaw, pitch, elbow)
        """
    @center.setter
    def center(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def points(self) -> typing.Annotated[list[int], "FixedSize(3)"]:
        """
        count of candidates per arm DOF (shoulder yaw, pitch, elbow), spread evenly over [-span, span]
        """
    @points.setter
    def points(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def span(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        rad: the largest perturbation tried per DOF
        """
    @span.setter
    def span(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def stop_at_first(self) -> bool:
        """
        stop searching a point at its first stable grasp
        """
    @stop_at_first.setter
    def stop_at_first(self, arg0: bool) -> None:
        ...
    @property
    def threads(self) -> int:
        """
        count of points searched at once
        """
    @threads.setter
    def threads(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class CeilingStart:
    """
    Where the ceiling search starts at each grid point.
    
    Members:
    
      own : the target's own motor state (where the sampler put it: in the open hand)
    
      network : the Stage 1 reach network's goal for what the retina sees
    """
    __members__: typing.ClassVar[dict[str, CeilingStart]]
    network: typing.ClassVar[CeilingStart]
    own: typing.ClassVar[CeilingStart]
    @typing.overload
    def __eq__(self, other: CeilingStart) -> bool:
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
    def __ne__(self, other: CeilingStart) -> bool:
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
class CeilingPoint:
    """
    One searched grid point.
    """
    @property
    def best(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad (shoulder yaw, pitch, elbow), shape (3,): the first (smallest) grasping perturbation; 0 when none did
        """
    @property
    def causes(self) -> dict:
        """
        count of tried trials by cause (GRASP_FAILURES)
        """
    @property
    def goal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad (shoulder yaw, pitch, elbow), shape (3,): the goal the search perturbs
        """
    @property
    def graspable(self) -> bool:
        """
        whether some candidate grasped
        """
    @property
    def grasps(self) -> int:
        """
        count of them that grasped
        """
    @property
    def outcomes(self) -> list:
        """
        each tried candidate's cause (GRASP_FAILURES), in order
        """
    @property
    def trials(self) -> list[GraspTrialResult]:
        """
        one GraspTrialResult per tried candidate, in order
        """
    @property
    def tried(self) -> int:
        """
        count of candidates run
        """
    @property
    def where(self) -> graspling._graspling.scene.TargetSample:
        """
        the grid location
        """
class CeilingReport:
    """
    The grasp ceiling over a set of locations.
    """
    @property
    def candidates(self) -> list[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]]:
        """
        rad (shoulder yaw, pitch, elbow), shape (3,) each: the candidate perturbations, in the order tried
        """
    @property
    def causes(self) -> dict:
        """
        count of every trial by cause (GRASP_FAILURES)
        """
    @property
    def ceiling(self) -> float:
        """
        fraction: graspable / points
        """
    @property
    def graspable(self) -> int:
        """
        count of points with a grasping perturbation
        """
    @property
    def points(self) -> list[CeilingPoint]:
        """
        one CeilingPoint per location, in order
        """
    @property
    def trials(self) -> int:
        """
        count of grasp trials run
        """
    @property
    def unperturbed_grasps(self) -> int:
        """
        count of points whose unperturbed goal grasped
        """
    @property
    def wall_time(self) -> float:
        """
        s
        """
class SoakConfig:
    """
    The mix of a soak's grasp trials (soak.hpp).
    """
    def __init__(self) -> None:
        ...
    def validate(self) -> None:
        """
        Checks every field; ConfigError naming it.
        """
    @property
    def audit_distance(self) -> float:
        """
        m: the audit's bound on how far the hand and target may end from the target's presented place
        """
    @audit_distance.setter
    def audit_distance(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fast_probability(self) -> float:
        """
        fraction of trials that are fast reaches
        """
    @fast_probability.setter
    def fast_probability(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def fast_reach_time(self) -> float:
        """
        s: a fast reach's goal ramp (instead of TrialConfig.reach_time)
        """
    @fast_reach_time.setter
    def fast_reach_time(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def goal_noise(self) -> float:
        """
        rad sd per DOF on the target's own motor state
        """
    @goal_noise.setter
    def goal_noise(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def memory_interval(self) -> int:
        """
        count of trials between memory samples (and progress calls)
        """
    @memory_interval.setter
    def memory_interval(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def perturbation_max(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        rad: the upper end, per DOF (yaw, pitch, elbow)
        """
    @perturbation_max.setter
    def perturbation_max(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def perturbation_min(self) -> typing.Annotated[list[float], "FixedSize(3)"]:
        """
        rad: each trial's perturbation is drawn uniformly in [min, max] per DOF (yaw, pitch, elbow)
        """
    @perturbation_min.setter
    def perturbation_min(self, arg0: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(3)"]) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        every trial's seed derives from it
        """
    @seed.setter
    def seed(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def stop_probability(self) -> float:
        """
        per arm DOF, the probability its goal is set to one of its two stops
        """
    @stop_probability.setter
    def stop_probability(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def threads(self) -> int:
        """
        count of trials run at once
        """
    @threads.setter
    def threads(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def trials(self) -> int:
        """
        count of grasp trials
        """
    @trials.setter
    def trials(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def wild_goal_probability(self) -> float:
        """
        fraction of trials whose goal is drawn uniformly over the joint ranges (else the target's own motor state plus goal_noise)
        """
    @wild_goal_probability.setter
    def wild_goal_probability(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class SoakFailure:
    """
    A trial the soak singled out.
    """
    @property
    def cause(self) -> str:
        """
        'non_finite', 'runaway_velocity', 'pads_torn', 'state_check: ...', or the audit's finding
        """
    @property
    def fast(self) -> bool:
        """
        whether it was a fast reach
        """
    @property
    def goal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad (shoulder yaw, pitch, elbow), shape (3,)
        """
    @property
    def perturbation(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad (shoulder yaw, pitch, elbow), shape (3,)
        """
    @property
    def trial(self) -> int:
        """
        the trial's index
        """
    @property
    def trial_seed(self) -> int:
        """
        soak_trial(..., trial_seed) reruns it
        """
class SoakResult:
    """
    What a soak counted.
    """
    @property
    def detected(self) -> list[SoakFailure]:
        """
        every detected blow-up
        """
    @property
    def failure_causes(self) -> dict[str, int]:
        """
        count of the detected blow-ups by cause
        """
    @property
    def fast_trials(self) -> int:
        """
        count of fast reaches
        """
    @property
    def grasp_tests(self) -> int:
        """
        count of trials that ran the grasp test
        """
    @property
    def memory(self) -> list[tuple[int, float]]:
        """
        (trials done, resident memory in MiB) every memory_interval trials
        """
    @property
    def outcomes(self) -> dict[str, int]:
        """
        count of trials by outcome (GraspTrialResult.outcome)
        """
    @property
    def sim_steps(self) -> int:
        """
        count of physics steps
        """
    @property
    def stop_goals(self) -> int:
        """
        count of trials with at least one DOF's goal at a stop
        """
    @property
    def trials(self) -> int:
        """
        count of trials run
        """
    @property
    def undetected(self) -> list[SoakFailure]:
        """
        results the audit refused (should be none)
        """
    @property
    def wall_time(self) -> float:
        """
        s
        """
    @property
    def wild_goals(self) -> int:
        """
        count of trials with a wild goal
        """
class SimTrace:
    """
    One run of a scene at one setting: its cost and its sampled state. Its samples may be set, to compare traces saved earlier.
    """
    def __init__(self) -> None:
        ...
    @property
    def energy(self) -> list[float]:
        """
        J per sample: kinetic + potential (the free swing only)
        """
    @energy.setter
    def energy(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def engine(self) -> float:
        """
        s of it inside the backend's step
        """
    @property
    def kinetic(self) -> list[float]:
        """
        J per sample: the kinetic part (the free swing only)
        """
    @kinetic.setter
    def kinetic(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def outcome(self) -> str:
        """
        the grasp scene's: 'stable', GraspTestResult.reason, or 'failed'; empty for the arm scenes
        """
    @property
    def simulated(self) -> float:
        """
        s of simulated time (steps x time_step)
        """
    @property
    def solver_iterations(self) -> int:
        """
        count: the world's (0 resolved to the backend's default)
        """
    @property
    def states(self) -> list[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        """
        one vector per sample: hinge angles (rad) for the arm scenes; the target's centre in the palm frame and the palm's position (m) for the grasp scene
        """
    @states.setter
    def states(self, arg0: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]]) -> None:
        ...
    @property
    def status(self) -> graspling._graspling.physics.StepStatus:
        """
        the first step that failed, if any
        """
    @property
    def steps(self) -> int:
        """
        count of steps run
        """
    @property
    def time_step(self) -> float:
        """
        s: the world's
        """
    @time_step.setter
    def time_step(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def times(self) -> list[float]:
        """
        s: the simulated time of each sample
        """
    @times.setter
    def times(self, arg0: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    @property
    def wall(self) -> float:
        """
        s of wall time over the steps (building excluded)
        """
    @property
    def wall_per_simulated_second(self) -> float:
        """
        s of wall time per simulated second (0 when nothing was simulated)
        """
class FreeSwingConfig:
    """
    The passive arm let go under gravity (no limits, motors, damping).
    """
    def __init__(self) -> None:
        ...
    @property
    def arm(self) -> graspling._graspling.body.ArmSpec:
        """
        the hand/arm
        """
    @arm.setter
    def arm(self, arg0: graspling._graspling.body.ArmSpec) -> None:
        ...
    @property
    def duration(self) -> float:
        """
        s simulated
        """
    @duration.setter
    def duration(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def sample_interval(self) -> float:
        """
        s between samples (at least the time step)
        """
    @sample_interval.setter
    def sample_interval(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def start(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        the motor state it is let go from: rad (closure 0 .. 1), shape (5,)
        """
    @start.setter
    def start(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> None:
        ...
class ReachTraceConfig:
    """
    The PID reach from rest to a goal.
    """
    def __init__(self) -> None:
        ...
    @property
    def arm(self) -> graspling._graspling.body.ArmSpec:
        """
        the hand/arm
        """
    @arm.setter
    def arm(self, arg0: graspling._graspling.body.ArmSpec) -> None:
        ...
    @property
    def duration(self) -> float:
        """
        s simulated
        """
    @duration.setter
    def duration(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def goal(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[5, 1]"]:
        """
        the goal motor state: rad (closure 0 .. 1), shape (5,)
        """
    @goal.setter
    def goal(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[5, 1]"]) -> None:
        ...
    @property
    def sample_interval(self) -> float:
        """
        s between samples (at least the time step)
        """
    @sample_interval.setter
    def sample_interval(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
def ceiling_candidates(config: GraspCeilingConfig) -> list[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]]:
    """
    The candidate perturbations (rad), in the order tried.
    """
def config_reference() -> str:
    """
    Every key of a config file with its default, unit, range and meaning, as Markdown (from the config schema; docs/config-reference.md is this text).
    """
def consistency_error(trace: SimTrace, reference: SimTrace) -> float:
    """
    RMS over the samples of the state difference against a finer run (rad or m).
    """
def default_solver_iterations(backend: str) -> int:
    """
    The solver iterations a trial's world gets on `backend` when the config leaves them to it (TrialConfig.world.solver_iterations 0), as the backend declares them: Bullet 30, ODE 20.
    """
def energy_drift(trace: SimTrace) -> float:
    """
    A free swing's largest |E(t) - E(0)| over its largest kinetic energy.
    """
def free_swing(backend: str, world: graspling._graspling.physics.WorldConfig, config: FreeSwingConfig = ...) -> SimTrace:
    """
    The free swing at the world's time step and solver iterations: hinge angles and energy.
    """
@typing.overload
def grasp_ceiling(stage1: Stage1, stage2: Stage2Config, start: CeilingStart, config: GraspCeilingConfig = ...) -> CeilingReport:
    """
    Searches Stage 2's grid for a perturbation that grasps each point, from the targets' own motor states or stage1's reach network.
    """
@typing.overload
def grasp_ceiling(stage1: Stage1, stage2: Stage2Config, goals: collections.abc.Sequence[typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]], config: GraspCeilingConfig = ...) -> CeilingReport:
    """
    The same search from given goals (rad, one (yaw, pitch, elbow) per grid point in TargetSampler.grid order), e.g. a finished run's final reach network's goals.
    """
def grasp_trace(backend: str, world: graspling._graspling.physics.WorldConfig, config: graspling._graspling.touch.GraspScenarioConfig = ...) -> SimTrace:
    """
    The grasp scene (reach, present, close, release, lift, hold), sampled per phase.
    """
def reach_trace(backend: str, world: graspling._graspling.physics.WorldConfig, config: ReachTraceConfig = ...) -> SimTrace:
    """
    The PID reach, its hinge angles sampled.
    """
def run_experiment(config: ExperimentConfig, backend: str, options: RunOptions, progress: typing.Any = None) -> str:
    """
    Runs (or resumes) both stages into options.out_dir; returns report.json's text.
    """
def run_soak(stage1: Stage1, stage2: Stage2Config, config: SoakConfig, progress: typing.Any = None) -> SoakResult:
    """
    Runs a soak of Stage 2's grasp trial on stage1's setup (its backend, arm, target and sampler) with stage2's trial config; progress(result so far) every memory_interval trials.
    """
def soak_trial(stage1: Stage1, stage2: Stage2Config, config: SoakConfig, trial_seed: typing.SupportsInt | typing.SupportsIndex) -> dict:
    """
    Reruns one soak trial from its seed.
    """
GRASP_FAILURES: tuple = ('grasped', 'missed', 'pushed_off', 'shoved_away', 'no_opposition', 'dropped', 'lost_contact', 'slipped', 'pad_torn', 'engine_failure')
MAX_CONFIG_BYTES: int = 1048576
