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
      .def(py::init<std::uint64_t>(), py::arg("seed"))
      .def("uniform01", [](Rng& r) { return uniform01(r); })
      .def("normal", [](Rng& r) { return standard_normal(r); });

  py::enum_<BatchOrder>(m, "BatchOrder")
      .value("in_order", BatchOrder::InOrder)
      .value("shuffled", BatchOrder::Shuffled);

  with_fields(py::class_<TrainConfig>(m, "TrainConfig",
                                      "Epochs, learning rate and item order of one training pass."))
      .def(py::init<>())
      .def_readwrite("max_reward", &TrainConfig::max_reward);

  py::class_<TrainReport>(m, "TrainReport")
      .def_readonly("steps", &TrainReport::steps)
      .def_readonly("mean_loss_first", &TrainReport::mean_loss_first)
      .def_readonly("mean_loss_last", &TrainReport::mean_loss_last);

  with_fields(py::class_<TrainingBufferConfig>(m, "TrainingBufferConfig"))
      .def(py::init<>())
      .def_readwrite("input_size", &TrainingBufferConfig::input_size)
      .def_readwrite("target_size", &TrainingBufferConfig::target_size);

  py::class_<TrainingBuffer>(m, "TrainingBuffer",
                             "The most recently logged (input, target, reward) items.")
      .def(py::init([](const TrainingBufferConfig& c) { return TrainingBuffer::create(c); }),
           py::arg("config") = TrainingBufferConfig{})
      .def("log",
           py::overload_cast<const Eigen::VectorXd&, const Eigen::VectorXd&, double>(
               &TrainingBuffer::log),
           py::arg("input"), py::arg("target"), py::arg("reward"))
      .def("clear", &TrainingBuffer::clear)
      .def("__len__", &TrainingBuffer::size)
      .def("__getitem__",
           [](const TrainingBuffer& b, std::size_t i) {
             if (i >= b.size()) throw py::index_error("buffer index out of range");
             const TrainingItem& it = b[i];
             return py::make_tuple(it.input, it.target, it.reward);
           })
      .def("save", &TrainingBuffer::save, py::arg("path"))
      .def("load", &TrainingBuffer::load, py::arg("path"));

  py::enum_<AnnealingShape>(m, "AnnealingShape")
      .value("exponential", AnnealingShape::Exponential)
      .value("linear", AnnealingShape::Linear)
      .value("constant", AnnealingShape::Constant);

  with_fields(py::class_<AnnealingConfig>(m, "AnnealingConfig")).def(py::init<>());
  m.def("stage1_reach_noise", &stage1_reach_noise,
        "The default Stage 1 goal-noise schedule (rad).");
  m.def("stage2_perturbation_noise", &stage2_perturbation_noise,
        "The default Stage 2 perturbation-noise schedule.");

  py::class_<AnnealingSchedule>(m, "AnnealingSchedule")
      .def(py::init([](const AnnealingConfig& c) { return AnnealingSchedule::create(c); }),
           py::arg("config"))
      .def("value", &AnnealingSchedule::value, py::arg("trial"));

  py::class_<PopulationCodeConfig>(m, "PopulationCodeConfig")
      .def(py::init<>())
      .def_readwrite("size", &PopulationCodeConfig::size)
      .def_readwrite("min", &PopulationCodeConfig::min)
      .def_readwrite("max", &PopulationCodeConfig::max)
      .def_readwrite("tuning_width", &PopulationCodeConfig::tuning_width);

  py::class_<Decoded>(m, "Decoded")
      .def_readonly("winner", &Decoded::winner)
      .def_readonly("value", &Decoded::value);

  py::class_<PopulationCode>(m, "PopulationCode",
                             "A bank of Gaussian-tuned units with winner-take-all decoding.")
      .def(py::init([](const PopulationCodeConfig& c) { return PopulationCode::create(c); }),
           py::arg("config") = PopulationCodeConfig{})
      .def("preferred", &PopulationCode::preferred, py::arg("unit"))
      .def("encode", py::overload_cast<double>(&PopulationCode::encode, py::const_),
           py::arg("value"))
      .def(
          "encode_many",
          [](const PopulationCode& p, std::vector<double> v) {
            return p.encode(std::span<const double>(v));
          },
          py::arg("values"), "Several bumps at once (element-wise maximum).")
      .def("winner", &PopulationCode::winner, py::arg("activity"))
      .def("decode", &PopulationCode::decode, py::arg("activity"));

  with_fields(py::class_<ReachNetworkConfig>(m, "ReachNetworkConfig"))
      .def(py::init<>())
      .def_readwrite("output_min", &ReachNetworkConfig::output_min)
      .def_readwrite("output_max", &ReachNetworkConfig::output_max)
      .def_readwrite("clamp_goal", &ReachNetworkConfig::clamp_goal);

  py::enum_<NoiseBound>(m, "NoiseBound",
                        "What noisy_goal does with a goal beyond the output range.")
      .value("clamp", NoiseBound::clamp)
      .value("reflect", NoiseBound::reflect);

  py::class_<ReachNetwork>(m, "ReachNetwork", "Retina location -> goal arm state (paper 5).")
      .def(py::init(
               [](const ReachNetworkConfig& c, Rng& rng) { return ReachNetwork::create(c, rng); }),
           py::arg("config"), py::arg("rng"))
      .def("goal", &ReachNetwork::goal, py::arg("retina_location"))
      .def("noisy_goal", &ReachNetwork::noisy_goal, py::arg("retina_location"), py::arg("noise_sd"),
           py::arg("rng"), py::arg("bound") = NoiseBound::clamp)
      .def("train", &ReachNetwork::train, py::arg("buffer"), py::arg("config"), py::arg("rng"),
           py::call_guard<py::gil_scoped_release>())
      .def("save", &ReachNetwork::save, py::arg("path"))
      .def("load", &ReachNetwork::load, py::arg("path"));

  with_fields(py::class_<PerturbationNetworkConfig>(m, "PerturbationNetworkConfig"))
      .def(py::init<>())
      .def_readwrite("goal_min", &PerturbationNetworkConfig::goal_min)
      .def_readwrite("goal_max", &PerturbationNetworkConfig::goal_max);

  py::class_<PerturbationSample>(m, "PerturbationSample")
      .def_readonly("perturbation", &PerturbationSample::perturbation)
      .def_readonly("activity", &PerturbationSample::activity)
      .def_readonly("noisy_activity", &PerturbationSample::noisy_activity)
      .def_readonly("winner", &PerturbationSample::winner);

  py::class_<PerturbationNetwork>(m, "PerturbationNetwork",
                                  "N1-N3 in series, population-coded, WTA (paper 6, Fig. 3b).")
      .def(py::init([](const PerturbationNetworkConfig& c, Rng& rng) {
             return PerturbationNetwork::create(c, rng);
           }),
           py::arg("config"), py::arg("rng"))
      .def("sample", &PerturbationNetwork::sample, py::arg("goal"), py::arg("noise_level"),
           py::arg("rng"), py::arg("width") = Eigen::Vector3d::Zero())
      .def("best", &PerturbationNetwork::best, py::arg("goal"))
      .def("train", &PerturbationNetwork::train, py::arg("buffer"), py::arg("config"),
           py::arg("rng"), py::call_guard<py::gil_scoped_release>())
      .def("save", &PerturbationNetwork::save, py::arg("path"))
      .def("load", &PerturbationNetwork::load, py::arg("path"));
}

}  // namespace graspling::python
