// graspling.learn in Python: the seeded generator, the training buffer, annealing, population
// codes, the reach network and the arm perturbation network.
#include "common.hpp"

#include "graspling/learn/annealing.hpp"
#include "graspling/learn/perturbation_network.hpp"
#include "graspling/learn/population_code.hpp"
#include "graspling/learn/reach_network.hpp"

namespace graspling::python {

using namespace learn;

void expose_learn(py::module_& m) {
  py::class_<Rng>(m, "Rng", "The seeded generator (mt19937_64) every random draw comes from.")
      .def(py::init<std::uint64_t>(), py::arg("seed"), "A generator seeded with `seed`.")
      .def(
          "uniform01", [](Rng& r) { return uniform01(r); },
          "A uniform float in [0, 1), from the top 53 bits of one draw.")
      .def(
          "normal", [](Rng& r) { return standard_normal(r); },
          "A standard normal float (mean 0, sd 1), by Box-Muller from exactly two draws.");

  py::enum_<BatchOrder>(m, "BatchOrder", "The order the items are visited in each epoch.")
      .value("in_order", BatchOrder::InOrder,
             "oldest to newest, every epoch the same; draws nothing from the generator")
      .value("shuffled", BatchOrder::Shuffled,
             "a fresh permutation per epoch, drawn from the caller's Rng");

  with_fields(py::class_<TrainConfig>(m, "TrainConfig",
                                      "Epochs, learning rate and item order of one training pass."))
      .def(py::init<>())
      .def_readwrite("max_reward", &TrainConfig::max_reward,
                     "reward units: rewards above this are clipped to it before scaling the step "
                     "(inf: no clip)");

  py::class_<TrainReport>(m, "TrainReport", "What a training call did, for learning curves.")
      .def_readonly("steps", &TrainReport::steps,
                    "count of item updates made (items with zero reward are skipped)")
      .def_readonly(
          "mean_loss_first", &TrainReport::mean_loss_first,
          "the reward-unweighted mean loss (normalised units) of the items in the first epoch")
      .def_readonly("mean_loss_last", &TrainReport::mean_loss_last,
                    "the same in the last epoch (before each item's own step)");

  with_fields(py::class_<TrainingBufferConfig>(m, "TrainingBufferConfig",
                                               "The training buffer's description."))
      .def(py::init<>())
      .def_readwrite("input_size", &TrainingBufferConfig::input_size,
                     "count: the length of every item's input (3 for both of the paper's networks)")
      .def_readwrite(
          "target_size", &TrainingBufferConfig::target_size,
          "count: the length of every item's target (3 for both of the paper's networks)");

  py::class_<TrainingBuffer>(m, "TrainingBuffer",
                             "The most recently logged (input, target, reward) items.")
      .def(py::init([](const TrainingBufferConfig& c) { return TrainingBuffer::create(c); }),
           py::arg("config") = TrainingBufferConfig{},
           "An empty buffer; ConfigError naming the field on a bad config.")
      .def("log",
           py::overload_cast<const Eigen::VectorXd&, const Eigen::VectorXd&, double>(
               &TrainingBuffer::log),
           py::arg("input"), py::arg("target"), py::arg("reward"),
           "Logs an item (raw units: e.g. a retina location and joint angles in rad; reward "
           ">= 0), dropping the oldest when full. ConfigError for a wrong size, a negative "
           "reward or a value that is not finite.")
      .def("clear", &TrainingBuffer::clear, "Removes every item.")
      .def("__len__", &TrainingBuffer::size, "The number of items held.")
      .def(
          "__getitem__",
          [](const TrainingBuffer& b, std::size_t i) {
            if (i >= b.size()) throw py::index_error("buffer index out of range");
            const TrainingItem& it = b[i];
            return py::make_tuple(it.input, it.target, it.reward);
          },
          "Item i in age order (0 the oldest) as (input, target, reward).")
      .def("save", &TrainingBuffer::save, py::arg("path"),
           "Saves to `path` atomically (a temporary file, then rename).")
      .def("load", &TrainingBuffer::load, py::arg("path"),
           "Loads a buffer saved by save(); FormatError naming the file for damaged data or "
           "another capacity or item size.");

  py::enum_<AnnealingShape>(m, "AnnealingShape", "The shape of an annealing schedule.")
      .value("exponential", AnnealingShape::Exponential,
             "final + (initial - final) exp(-t / time_constant)")
      .value("linear", AnnealingShape::Linear,
             "initial to final_value linearly until end_trial, final_value afterwards")
      .value("constant", AnnealingShape::Constant, "initial for every trial (no annealing)");

  with_fields(
      py::class_<AnnealingConfig>(
          m, "AnnealingConfig",
          "An annealing schedule's description: values in the unit of what is annealed "
          "(rad of goal noise in Stage 1, bank-activity units in Stage 2), times in trials."))
      .def(py::init<>());
  m.def("stage1_reach_noise", &stage1_reach_noise,
        "The default Stage 1 goal-noise schedule (rad).");
  m.def("stage2_perturbation_noise", &stage2_perturbation_noise,
        "The default Stage 2 perturbation-noise schedule (bank-activity units).");

  py::class_<AnnealingSchedule>(m, "AnnealingSchedule",
                                "A validated annealing schedule: value(trial) of the annealed "
                                "quantity.")
      .def(py::init([](const AnnealingConfig& c) { return AnnealingSchedule::create(c); }),
           py::arg("config"), "Validates `config` (ConfigError naming the field).")
      .def("value", &AnnealingSchedule::value, py::arg("trial"),
           "The value at `trial` (0-based; a negative trial counts as 0), in the annealed "
           "quantity's unit.");

  py::class_<PopulationCodeConfig>(
      m, "PopulationCodeConfig",
      "A population code bank's description, in the coded value's unit (rad for "
      "perturbations).")
      .def(py::init<>())
      .def_readwrite("size", &PopulationCodeConfig::size, "count of units (>= 3)")
      .def_readwrite("min", &PopulationCodeConfig::min, "the first unit's preferred value")
      .def_readwrite("max", &PopulationCodeConfig::max, "the last unit's preferred value (> min)")
      .def_readwrite("tuning_width", &PopulationCodeConfig::tuning_width,
                     "unit spacings: the sd of each unit's Gaussian tuning curve");

  py::class_<Decoded>(m, "Decoded", "What winner-take-all decoding found.")
      .def_readonly("winner", &Decoded::winner,
                    "index of the most active unit (the lowest on an exact tie)")
      .def_readonly("value", &Decoded::value,
                    "the winner's preferred value refined by its two neighbours, in range (the "
                    "coded value's unit)");

  py::class_<PopulationCode>(m, "PopulationCode",
                             "A bank of Gaussian-tuned units with winner-take-all decoding.")
      .def(py::init([](const PopulationCodeConfig& c) { return PopulationCode::create(c); }),
           py::arg("config") = PopulationCodeConfig{},
           "Validates `config` (ConfigError naming the field).")
      .def("preferred", &PopulationCode::preferred, py::arg("unit"),
           "The preferred value of unit `unit` (ConfigError unless 0 <= unit < size).")
      .def("encode", py::overload_cast<double>(&PopulationCode::encode, py::const_),
           py::arg("value"),
           "The bump for `value`, shape (size,): unit i's activity is exp(-(value - "
           "preferred(i))^2 / (2 sigma^2)), peak 1.")
      .def(
          "encode_many",
          [](const PopulationCode& p, std::vector<double> v) {
            return p.encode(std::span<const double>(v));
          },
          py::arg("values"), "Several bumps at once (element-wise maximum).")
      .def("winner", &PopulationCode::winner, py::arg("activity"),
           "Index of the most active unit (the lowest on an exact tie); `activity` shape "
           "(size,).")
      .def("decode", &PopulationCode::decode, py::arg("activity"),
           "Winner-take-all decoding of `activity` (shape (size,)): the winner's preferred "
           "value refined by a three-point fit, clamped to [min, max].");

  with_fields(
      py::class_<ReachNetworkConfig>(m, "ReachNetworkConfig", "The reach network's description."))
      .def(py::init<>())
      .def_readwrite("output_min", &ReachNetworkConfig::output_min,
                     "rad: the lower joint limits (shoulder yaw, shoulder pitch, elbow), mapped to "
                     "the output unit's -1, shape (3,)")
      .def_readwrite("output_max", &ReachNetworkConfig::output_max,
                     "rad: the upper joint limits, mapped to the output unit's +1, shape (3,)")
      .def_readwrite("clamp_goal", &ReachNetworkConfig::clamp_goal,
                     "whether goal() is clamped to [output_min, output_max]");

  py::enum_<NoiseBound>(m, "NoiseBound",
                        "What noisy_goal does with a goal beyond the output range.")
      .value("clamp", NoiseBound::clamp,
             "onto the range's end: wide noise piles up at the ends (and in the corners)")
      .value("reflect", NoiseBound::reflect,
             "mirrored back in at the end it crossed: wide noise spreads evenly inside");

  py::class_<ReachNetwork>(m, "ReachNetwork", "Retina location -> goal arm state (paper 5).")
      .def(py::init(
               [](const ReachNetworkConfig& c, Rng& rng) { return ReachNetwork::create(c, rng); }),
           py::arg("config"), py::arg("rng"),
           "Weights drawn from `rng`; ConfigError naming the field.")
      .def("goal", &ReachNetwork::goal, py::arg("retina_location"),
           "The goal arm state (shoulder yaw, shoulder pitch, elbow; rad, shape (3,)) for a "
           "retina-centred location (x, y normalised, z m; shape (3,)).")
      .def("noisy_goal", &ReachNetwork::noisy_goal, py::arg("retina_location"), py::arg("noise_sd"),
           py::arg("rng"), py::arg("bound") = NoiseBound::clamp,
           "goal() plus Gaussian noise of sd `noise_sd` rad on each joint, kept in the output "
           "range by `bound`; rad, shape (3,).")
      .def("train", &ReachNetwork::train, py::arg("buffer"), py::arg("config"), py::arg("rng"),
           py::call_guard<py::gil_scoped_release>(),
           "Trains on every item of `buffer` (retina location -> joint angles, rad), each step "
           "scaled by the item's reward.")
      .def("save", &ReachNetwork::save, py::arg("path"),
           "Saves the weights to `path` atomically (a temporary file, then rename).")
      .def("load", &ReachNetwork::load, py::arg("path"),
           "Loads weights saved by save(); FormatError naming the file for damaged data, "
           "another shape or other ranges.");

  with_fields(py::class_<PerturbationNetworkConfig>(m, "PerturbationNetworkConfig",
                                                    "The perturbation network's description "
                                                    "(angles in rad)."))
      .def(py::init<>())
      .def_readwrite("goal_min", &PerturbationNetworkConfig::goal_min,
                     "rad: the lower joint limits (shoulder yaw, shoulder pitch, elbow) for "
                     "normalising the goal input, shape (3,)")
      .def_readwrite("goal_max", &PerturbationNetworkConfig::goal_max,
                     "rad: the upper joint limits, shape (3,)");

  py::class_<PerturbationSample>(m, "PerturbationSample",
                                 "One sampled perturbation, with the banks it came from.")
      .def_readonly("perturbation", &PerturbationSample::perturbation,
                    "rad: the chosen values, shape (3,)")
      .def_readonly(
          "activity", &PerturbationSample::activity,
          "each subnetwork's bank output (sigmoid, in (0, 1)): 3 arrays of shape (bank_size,)")
      .def_readonly("noisy_activity", &PerturbationSample::noisy_activity,
                    "the banks after the exploration noise: 3 arrays of shape (bank_size,)")
      .def_readonly("winner", &PerturbationSample::winner,
                    "the winner-take-all unit of each bank, 3 indices");

  py::class_<PerturbationNetwork>(m, "PerturbationNetwork",
                                  "N1-N3 in series, population-coded, WTA (paper 6, Fig. 3b).")
      .def(py::init([](const PerturbationNetworkConfig& c, Rng& rng) {
             return PerturbationNetwork::create(c, rng);
           }),
           py::arg("config"), py::arg("rng"),
           "N1..N3 with weights drawn from `rng`; ConfigError naming the field.")
      .def("sample", &PerturbationNetwork::sample, py::arg("goal"), py::arg("noise_level"),
           py::arg("rng"), py::arg("width") = Eigen::Vector3d::Zero(),
           "A perturbation for `goal` (rad, shape (3,)) with Gaussian noise of sd "
           "`noise_level` (activity units) on every bank unit; `width` (rad, shape (3,); 0: "
           "none) narrows the exploration around no perturbation.")
      .def("best", &PerturbationNetwork::best, py::arg("goal"),
           "The noise-free choice for `goal` (rad, shape (3,)); draws nothing.")
      .def("train", &PerturbationNetwork::train, py::arg("buffer"), py::arg("config"),
           py::arg("rng"), py::call_guard<py::gil_scoped_release>(),
           "Trains N1..N3 on every item of `buffer` (goal -> applied perturbation, rad), each "
           "step scaled by the item's reward; one TrainReport per subnetwork.")
      .def("save", &PerturbationNetwork::save, py::arg("path"),
           "Saves the weights to `path` atomically (a temporary file, then rename).")
      .def("load", &PerturbationNetwork::load, py::arg("path"),
           "Loads weights saved by save(); FormatError naming the file for damaged data, "
           "another shape or other ranges or banks.");
}

}  // namespace graspling::python
