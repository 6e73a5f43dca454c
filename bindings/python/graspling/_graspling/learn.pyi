"""
Networks, buffers, annealing schedules and population codes.
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import os
import typing
__all__: list[str] = ['AnnealingConfig', 'AnnealingSchedule', 'AnnealingShape', 'BatchOrder', 'Decoded', 'NoiseBound', 'PerturbationNetwork', 'PerturbationNetworkConfig', 'PerturbationSample', 'PopulationCode', 'PopulationCodeConfig', 'ReachNetwork', 'ReachNetworkConfig', 'Rng', 'TrainConfig', 'TrainReport', 'TrainingBuffer', 'TrainingBufferConfig', 'stage1_reach_noise', 'stage2_perturbation_noise']
class Rng:
    """
    The seeded generator (mt19937_64) every random draw comes from.
    """
    def __init__(self, seed: typing.SupportsInt | typing.SupportsIndex) -> None:
        """
        A generator seeded with `seed`.
        """
    def normal(self) -> float:
        """
        A standard normal float (mean 0, sd 1), by Box-Muller from exactly two draws.
        """
    def uniform01(self) -> float:
        """
        A uniform float in [0, 1), from the top 53 bits of one draw.
        """
class BatchOrder:
    """
    The order the items are visited in each epoch.
    
    Members:
    
      in_order : oldest to newest, every epoch the same; draws nothing from the generator
    
      shuffled : a fresh permutation per epoch, drawn from the caller's Rng
    """
    __members__: typing.ClassVar[dict[str, BatchOrder]]
    in_order: typing.ClassVar[BatchOrder]
    shuffled: typing.ClassVar[BatchOrder]
    @typing.overload
    def __eq__(self, other: BatchOrder) -> bool:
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
    def __ne__(self, other: BatchOrder) -> bool:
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
class TrainConfig:
    """
    Epochs, learning rate and item order of one training pass.
    """
    def __init__(self) -> None:
        ...
    @property
    def epochs(self) -> int:
        """
        (passes, [1, 1000]) passes over the buffer per training
        """
    @epochs.setter
    def epochs(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def learning_rate(self) -> float:
        """
        (> 0) SGD step size
        """
    @learning_rate.setter
    def learning_rate(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def max_reward(self) -> float:
        """
        reward units: rewards above this are clipped to it before scaling the step (inf: no clip)
        """
    @max_reward.setter
    def max_reward(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def order(self) -> BatchOrder:
        """
        the order items are trained in (shuffled, in_order)
        """
    @order.setter
    def order(self, arg0: BatchOrder) -> None:
        ...
class TrainReport:
    """
    What a training call did, for learning curves.
    """
    @property
    def mean_loss_first(self) -> float:
        """
        the reward-unweighted mean loss (normalised units) of the items in the first epoch
        """
    @property
    def mean_loss_last(self) -> float:
        """
        the same in the last epoch (before each item's own step)
        """
    @property
    def steps(self) -> int:
        """
        count of item updates made (items with zero reward are skipped)
        """
class TrainingBufferConfig:
    """
    The training buffer's description.
    """
    def __init__(self) -> None:
        ...
    @property
    def capacity(self) -> int:
        """
        (items, [1, 1000000]) most items kept (the oldest is dropped for a new one)
        """
    @capacity.setter
    def capacity(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def input_size(self) -> int:
        """
        count: the length of every item's input (3 for both of the paper's networks)
        """
    @input_size.setter
    def input_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def target_size(self) -> int:
        """
        count: the length of every item's target (3 for both of the paper's networks)
        """
    @target_size.setter
    def target_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
class TrainingBuffer:
    """
    The most recently logged (input, target, reward) items.
    """
    def __getitem__(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], float]:
        """
        Item i in age order (0 the oldest) as (input, target, reward).
        """
    def __init__(self, config: TrainingBufferConfig = ...) -> None:
        """
        An empty buffer; ConfigError naming the field on a bad config.
        """
    def __len__(self) -> int:
        """
        The number of items held.
        """
    def clear(self) -> None:
        """
        Removes every item.
        """
    def load(self, path: os.PathLike | str | bytes) -> None:
        """
        Loads a buffer saved by save(); FormatError naming the file for damaged data or another capacity or item size.
        """
    def log(self, input: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], target: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], reward: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        Logs an item (raw units: e.g. a retina location and joint angles in rad; reward >= 0), dropping the oldest when full. ConfigError for a wrong size, a negative reward or a value that is not finite.
        """
    def save(self, path: os.PathLike | str | bytes) -> None:
        """
        Saves to `path` atomically (a temporary file, then rename).
        """
class AnnealingShape:
    """
    The shape of an annealing schedule.
    
    Members:
    
      exponential : final + (initial - final) exp(-t / time_constant)
    
      linear : initial to final_value linearly until end_trial, final_value afterwards
    
      constant : initial for every trial (no annealing)
    """
    __members__: typing.ClassVar[dict[str, AnnealingShape]]
    constant: typing.ClassVar[AnnealingShape]
    exponential: typing.ClassVar[AnnealingShape]
    linear: typing.ClassVar[AnnealingShape]
    @typing.overload
    def __eq__(self, other: AnnealingShape) -> bool:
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
    def __ne__(self, other: AnnealingShape) -> bool:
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
class AnnealingConfig:
    """
    An annealing schedule's description: values in the unit of what is annealed (rad of goal noise in Stage 1, bank-activity units in Stage 2), times in trials.
    """
    def __init__(self) -> None:
        ...
    @property
    def end_trial(self) -> float:
        """
        (trials, > 0) linear: the trial at which final_value is reached
        """
    @end_trial.setter
    def end_trial(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def final_value(self) -> float:
        """
        (the schedule's unit, >= 0) asymptote (exponential) or value from end_trial on (linear)
        """
    @final_value.setter
    def final_value(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def initial(self) -> float:
        """
        (the schedule's unit, >= 0) value at trial 0
        """
    @initial.setter
    def initial(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def shape(self) -> AnnealingShape:
        """
        the curve (exponential, linear, constant)
        """
    @shape.setter
    def shape(self, arg0: AnnealingShape) -> None:
        ...
    @property
    def time_constant(self) -> float:
        """
        (trials, > 0) exponential: trials for the excess to fall by 1/e
        """
    @time_constant.setter
    def time_constant(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class AnnealingSchedule:
    """
    A validated annealing schedule: value(trial) of the annealed quantity.
    """
    def __init__(self, config: AnnealingConfig) -> None:
        """
        Validates `config` (ConfigError naming the field).
        """
    def value(self, trial: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        The value at `trial` (0-based; a negative trial counts as 0), in the annealed quantity's unit.
        """
class PopulationCodeConfig:
    """
    A population code bank's description, in the coded value's unit (rad for perturbations).
    """
    def __init__(self) -> None:
        ...
    @property
    def max(self) -> float:
        """
        the last unit's preferred value (> min)
        """
    @max.setter
    def max(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def min(self) -> float:
        """
        the first unit's preferred value
        """
    @min.setter
    def min(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def size(self) -> int:
        """
        count of units (>= 3)
        """
    @size.setter
    def size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def tuning_width(self) -> float:
        """
        unit spacings: the sd of each unit's Gaussian tuning curve
        """
    @tuning_width.setter
    def tuning_width(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class Decoded:
    """
    What winner-take-all decoding found.
    """
    @property
    def value(self) -> float:
        """
        the winner's preferred value refined by its two neighbours, in range (the coded value's unit)
        """
    @property
    def winner(self) -> int:
        """
        index of the most active unit (the lowest on an exact tie)
        """
class PopulationCode:
    """
    A bank of Gaussian-tuned units with winner-take-all decoding.
    """
    def __init__(self, config: PopulationCodeConfig = ...) -> None:
        """
        Validates `config` (ConfigError naming the field).
        """
    def decode(self, activity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> Decoded:
        """
        Winner-take-all decoding of `activity` (shape (size,)): the winner's preferred value refined by a three-point fit, clamped to [min, max].
        """
    def encode(self, value: typing.SupportsFloat | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        The bump for `value`, shape (size,): unit i's activity is exp(-(value - preferred(i))^2 / (2 sigma^2)), peak 1.
        """
    def encode_many(self, values: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Several bumps at once (element-wise maximum).
        """
    def preferred(self, unit: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        The preferred value of unit `unit` (ConfigError unless 0 <= unit < size).
        """
    def winner(self, activity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> int:
        """
        Index of the most active unit (the lowest on an exact tie); `activity` shape (size,).
        """
class ReachNetworkConfig:
    """
    The reach network's description.
    """
    def __init__(self) -> None:
        ...
    @property
    def clamp_goal(self) -> bool:
        """
        whether goal() is clamped to [output_min, output_max]
        """
    @clamp_goal.setter
    def clamp_goal(self, arg0: bool) -> None:
        ...
    @property
    def hidden_layers(self) -> list[int]:
        """
        (units, [1, 4096]) the hidden layers' sizes (1 to 8 values)
        """
    @hidden_layers.setter
    def hidden_layers(self, arg0: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex]) -> None:
        ...
    @property
    def input_max(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        retina location (x, y, depth) mapped to +1
        """
    @input_max.setter
    def input_max(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def input_min(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        retina location (x, y, depth) mapped to -1
        """
    @input_min.setter
    def input_min(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def output_max(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad: the upper joint limits, mapped to the output unit's +1, shape (3,)
        """
    @output_max.setter
    def output_max(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def output_min(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad: the lower joint limits (shoulder yaw, shoulder pitch, elbow), mapped to the output unit's -1, shape (3,)
        """
    @output_min.setter
    def output_min(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
class NoiseBound:
    """
    What noisy_goal does with a goal beyond the output range.
    
    Members:
    
      clamp : onto the range's end: wide noise piles up at the ends (and in the corners)
    
      reflect : mirrored back in at the end it crossed: wide noise spreads evenly inside
    """
    __members__: typing.ClassVar[dict[str, NoiseBound]]
    clamp: typing.ClassVar[NoiseBound]
    reflect: typing.ClassVar[NoiseBound]
    @typing.overload
    def __eq__(self, other: NoiseBound) -> bool:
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
    def __ne__(self, other: NoiseBound) -> bool:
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
class ReachNetwork:
    """
    Retina location -> goal arm state (paper 5).
    """
    def __init__(self, config: ReachNetworkConfig, rng: Rng) -> None:
        """
        Weights drawn from `rng`; ConfigError naming the field.
        """
    def goal(self, retina_location: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        The goal arm state (shoulder yaw, shoulder pitch, elbow; rad, shape (3,)) for a retina-centred location (x, y normalised, z m; shape (3,)).
        """
    def load(self, path: os.PathLike | str | bytes) -> None:
        """
        Loads weights saved by save(); FormatError naming the file for damaged data, another shape or other ranges.
        """
    def noisy_goal(self, retina_location: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], noise_sd: typing.SupportsFloat | typing.SupportsIndex, rng: Rng, bound: NoiseBound = NoiseBound.clamp) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        goal() plus Gaussian noise of sd `noise_sd` rad on each joint, kept in the output range by `bound`; rad, shape (3,).
        """
    def save(self, path: os.PathLike | str | bytes) -> None:
        """
        Saves the weights to `path` atomically (a temporary file, then rename).
        """
    def train(self, buffer: TrainingBuffer, config: TrainConfig, rng: Rng) -> TrainReport:
        """
        Trains on every item of `buffer` (retina location -> joint angles, rad), each step scaled by the item's reward.
        """
class PerturbationNetworkConfig:
    """
    The perturbation network's description (angles in rad).
    """
    def __init__(self) -> None:
        ...
    @property
    def bank_size(self) -> int:
        """
        (units, [3, 1000]) units per population-coded output bank
        """
    @bank_size.setter
    def bank_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def goal_code_size(self) -> int:
        """
        (units, [0, 1000]) population code of the goal input (0: plain)
        """
    @goal_code_size.setter
    def goal_code_size(self, arg0: typing.SupportsInt | typing.SupportsIndex) -> None:
        ...
    @property
    def goal_code_width(self) -> float:
        """
        (unit spacings, > 0) sd of the goal code's tuning curves
        """
    @goal_code_width.setter
    def goal_code_width(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def goal_max(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad: the upper joint limits, shape (3,)
        """
    @goal_max.setter
    def goal_max(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def goal_min(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad: the lower joint limits (shoulder yaw, shoulder pitch, elbow) for normalising the goal input, shape (3,)
        """
    @goal_min.setter
    def goal_min(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def hidden_layers(self) -> list[int]:
        """
        (units, [1, 4096]) the hidden layers' sizes (1 to 8 values)
        """
    @hidden_layers.setter
    def hidden_layers(self, arg0: collections.abc.Sequence[typing.SupportsInt | typing.SupportsIndex]) -> None:
        ...
    @property
    def perturbation_max(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (rad, [-3.2, 3.2]) highest perturbation per arm joint
        """
    @perturbation_max.setter
    def perturbation_max(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def perturbation_min(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        (rad, [-3.2, 3.2]) lowest perturbation per arm joint
        """
    @perturbation_min.setter
    def perturbation_min(self, arg0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> None:
        ...
    @property
    def tuning_width(self) -> float:
        """
        (unit spacings, > 0) sd of each unit's tuning curve
        """
    @tuning_width.setter
    def tuning_width(self, arg0: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
class PerturbationSample:
    """
    One sampled perturbation, with the banks it came from.
    """
    @property
    def activity(self) -> typing.Annotated[list[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]], "FixedSize(3)"]:
        """
        each subnetwork's bank output (sigmoid, in (0, 1)): 3 arrays of shape (bank_size,)
        """
    @property
    def noisy_activity(self) -> typing.Annotated[list[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]], "FixedSize(3)"]:
        """
        the banks after the exploration noise: 3 arrays of shape (bank_size,)
        """
    @property
    def perturbation(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]:
        """
        rad: the chosen values, shape (3,)
        """
    @property
    def winner(self) -> typing.Annotated[list[int], "FixedSize(3)"]:
        """
        the winner-take-all unit of each bank, 3 indices
        """
class PerturbationNetwork:
    """
    N1-N3 in series, population-coded, WTA (paper 6, Fig. 3b).
    """
    def __init__(self, config: PerturbationNetworkConfig, rng: Rng) -> None:
        """
        N1..N3 with weights drawn from `rng`; ConfigError naming the field.
        """
    def best(self, goal: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"]) -> PerturbationSample:
        """
        The noise-free choice for `goal` (rad, shape (3,)); draws nothing.
        """
    def load(self, path: os.PathLike | str | bytes) -> None:
        """
        Loads weights saved by save(); FormatError naming the file for damaged data, another shape or other ranges or banks.
        """
    def sample(self, goal: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"], noise_level: typing.SupportsFloat | typing.SupportsIndex, rng: Rng, width: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[3, 1]"] = ...) -> PerturbationSample:
        """
        A perturbation for `goal` (rad, shape (3,)) with Gaussian noise of sd `noise_level` (activity units) on every bank unit; `width` (rad, shape (3,); 0: none) narrows the exploration around no perturbation.
        """
    def save(self, path: os.PathLike | str | bytes) -> None:
        """
        Saves the weights to `path` atomically (a temporary file, then rename).
        """
    def train(self, buffer: TrainingBuffer, config: TrainConfig, rng: Rng) -> typing.Annotated[list[TrainReport], "FixedSize(3)"]:
        """
        Trains N1..N3 on every item of `buffer` (goal -> applied perturbation, rad), each step scaled by the item's reward; one TrainReport per subnetwork.
        """
def stage1_reach_noise() -> AnnealingConfig:
    """
    The default Stage 1 goal-noise schedule (rad).
    """
def stage2_perturbation_noise() -> AnnealingConfig:
    """
    The default Stage 2 perturbation-noise schedule (bank-activity units).
    """
