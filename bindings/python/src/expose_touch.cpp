// graspling.touch in Python: PadSpec and FingerPads, the touch system (readings as NumPy
// views onto C++ memory, pads x links, no per-step copies), the grasp reflex, tactile
// rewards, the stable-grasp test and the press and grasp scenarios.
#include "common.hpp"

#include "graspling/backends.hpp"
#include "graspling/touch/grasp_scenario.hpp"
#include "graspling/touch/press_scenario.hpp"
#include "graspling/touch/tactile_reward.hpp"

namespace graspling::python {

using namespace touch;
using body::FingerPads;
using body::PadSleepConfig;
using body::PadSpec;
using body::PadSpringSpec;

namespace {
// A (pads, links) view of one of the touch system's per-link arrays.
py::array_t<double> link_view(std::vector<double>& v, int pads, int links, py::handle owner) {
  return py::array_t<double>({std::size_t(pads), std::size_t(links)},
                             {std::size_t(links) * sizeof(double), sizeof(double)}, v.data(),
                             owner);
}

py::dict press_result(const PressResult& r) {
  py::dict d;
  d["depth_m"] = r.depth;
  d["force_n"] = r.force;
  d["mean_meissner_n"] = r.mean_meissner;
  d["mean_pacinian_m"] = r.mean_pacinian;
  d["max_pacinian_m"] = r.max_pacinian;
  d["max_slip_m_s"] = r.max_slip;
  d["mean_slip_m_s"] = r.mean_slip;
  d["links_in_contact"] = r.links_in_contact;
  d["max_deviation_m"] = r.max_deviation;
  d["meissner_n"] = r.meissner;
  d["pacinian_m"] = r.pacinian;
  d["slip_m_s"] = r.slip;
  d["ok"] = r.ok;
  return d;
}
}  // namespace

void expose_touch(py::module_& m) {
  with_fields(
      py::class_<PadSpringSpec>(
          m, "PadSpringSpec", "Stiffness (N/m) and damping (N s/m) per axis of the phalanx frame."))
      .def(py::init<>());

  with_fields(py::class_<PadSpec>(m, "PadSpec",
                                  "One soft finger pad: a lattice of cubes on springs (m, kg)."))
      .def(py::init<>())
      .def_readwrite("rows", &PadSpec::rows)
      .def_readwrite("columns", &PadSpec::columns)
      .def_readwrite("layers", &PadSpec::layers)
      .def_readwrite("cube_size", &PadSpec::cube_size)
      .def_readwrite("pitch", &PadSpec::pitch)
      .def_readwrite("offset_along", &PadSpec::offset_along)
      .def_property_readonly("surface_links", &PadSpec::surface_links)
      .def_property_readonly("cubes", &PadSpec::cubes)
      .def("validate", [](const PadSpec& s) { body::validate(s); })
      .def(
          "max_explicit_time_step",
          [](const PadSpec& s) { return body::max_explicit_time_step(s); },
          "Largest stable time step (s) for explicit springs (Bullet).");

  with_fields(py::class_<PadSleepConfig>(m, "PadSleepConfig",
                                         "When a pad sleeps (kinematic on its phalanx), m."))
      .def(py::init<>())
      .def_readwrite("sleep_deviation", &PadSleepConfig::sleep_deviation);

  py::class_<FingerPads>(m, "FingerPads", "The soft pads of a hand, built into a world.")
      .def_static(
          "build",
          [](physics::World& w, const body::HandArm& arm, const PadSpec& spec,
             const PadSleepConfig& sleep) {
            FingerPads p = FingerPads::build(w, arm, spec, sleep);
            if (!p.warnings().empty()) {
              auto warn = py::module_::import("warnings").attr("warn");
              for (const auto& s : p.warnings())
                warn(s, py::module_::import("builtins").attr("RuntimeWarning"));
            }
            // The pads keep the world and the arm alive (by hand: see keeping_alive).
            py::object r = keeping_alive(std::move(p), w);
            py::detail::keep_alive_impl(r, py::cast(&arm, py::return_value_policy::reference));
            return r;
          },
          py::arg("world"), py::arg("arm"), py::arg("spec") = PadSpec{},
          py::arg("sleep") = PadSleepConfig{})
      .def_property_readonly("spec", &FingerPads::spec)
      .def_property_readonly("warnings", &FingerPads::warnings)
      .def_property_readonly("awake_count", &FingerPads::awake_count)
      .def_property_readonly("names",
                             [](const FingerPads& p) {
                               std::vector<std::string> n;
                               for (const auto& pad : p.pads()) n.push_back(pad.mount.name);
                               return n;
                             })
      .def("__len__", &FingerPads::size)
      .def(
          "cube_bodies", [](const FingerPads& p, int i) { return p.pads().at(i).cubes; },
          py::arg("pad"))
      .def(
          "watch",
          [](FingerPads& p, physics::BodyId body, double radius, double capsule_half_length,
             double capsule_radius) {
            p.watch(body, body::WatchBounds{radius, capsule_half_length, capsule_radius});
          },
          py::arg("body"), py::arg("radius"), py::arg("capsule_half_length") = 0.0,
          py::arg("capsule_radius") = -1.0,
          "Declares a body the hand may touch, with its bounding radius (m) and optionally a "
          "bounding capsule along its local x (half length, radius, m; radius < 0: none).")
      .def("unwatch", &FingerPads::unwatch, py::arg("body"))
      .def("set_sleep_enabled", &FingerPads::set_sleep_enabled, py::arg("world"),
           py::arg("enabled"))
      .def("wake_all", &FingerPads::wake_all, py::arg("world"));

  with_fields(
      py::class_<TouchConfig>(m, "TouchConfig", "Touch thresholds: contact (N), slip (m/s)."))
      .def(py::init<>());

  py::class_<TouchSystem>(m, "TouchSystem",
                          "Meissner (N), Pacinian (m), slip (m/s) per pad link, and touch per hand "
                          "part (N); arrays are live NumPy views updated by read()/step().")
      .def(py::init([](const body::HandArm* arm, const FingerPads& pads, const TouchConfig& c) {
             return std::make_unique<TouchSystem>(arm, pads, c);
           }),
           py::arg("arm"), py::arg("pads"), py::arg("config") = TouchConfig{},
           py::keep_alive<1, 2>(), py::keep_alive<1, 3>())
      .def("read", &TouchSystem::read, py::arg("world"), py::call_guard<py::gil_scoped_release>())
      .def("step", &TouchSystem::step, py::arg("world"), py::arg("pads"),
           py::call_guard<py::gil_scoped_release>(),
           "pads.update, world.step, read: one step of a hand with pads.")
      .def_property_readonly("meissner",
                             [](py::object self) {
                               auto& t = self.cast<TouchSystem&>();
                               auto& r = t.mutable_readings();
                               return link_view(r.meissner, r.pads, r.links, self);
                             })
      .def_property_readonly("pacinian",
                             [](py::object self) {
                               auto& r = self.cast<TouchSystem&>().mutable_readings();
                               return link_view(r.pacinian, r.pads, r.links, self);
                             })
      .def_property_readonly("slip",
                             [](py::object self) {
                               auto& r = self.cast<TouchSystem&>().mutable_readings();
                               return link_view(r.slip, r.pads, r.links, self);
                             })
      .def_property_readonly("part_touch",
                             [](py::object self) {
                               return view(self.cast<TouchSystem&>().mutable_readings().part_touch,
                                           self);
                             })
      .def_property_readonly("part_names", &TouchSystem::part_names)
      .def_property_readonly("max_deviation",
                             [](const TouchSystem& t) { return t.readings().max_deviation; })
      .def_property_readonly("max_slip", [](const TouchSystem& t) { return t.readings().max_slip; })
      .def_property_readonly("intact", [](const TouchSystem& t) { return t.readings().intact; })
      .def_property_readonly("total_touch",
                             [](const TouchSystem& t) { return t.readings().total_touch; })
      .def_property_readonly("config", &TouchSystem::config)
      .def("pad_touch", &TouchSystem::pad_touch, py::arg("pad"))
      .def("is_thumb_pad", &TouchSystem::is_thumb_pad, py::arg("pad"));

  with_fields(py::class_<GraspReflexConfig>(m, "GraspReflexConfig",
                                            "Trigger (N), closing rate (closure/s)."))
      .def(py::init<>());

  py::class_<GraspReflex>(m, "GraspReflex", "Closes the fingers when the pads feel contact.")
      .def(py::init<const GraspReflexConfig&>(), py::arg("config") = GraspReflexConfig{})
      .def("update", &GraspReflex::update, py::arg("touch"), py::arg("dt"), py::arg("controller"))
      .def_property_readonly("triggered", &GraspReflex::triggered)
      .def("reset", &GraspReflex::reset);

  py::enum_<TouchGrade>(m, "TouchGrade")
      .value("none", TouchGrade::none)
      .value("touch", TouchGrade::touch)
      .value("opposition", TouchGrade::opposition)
      .value("stable", TouchGrade::stable);

  with_fields(py::class_<TactileRewardConfig>(m, "TactileRewardConfig",
                                              "Reward scales (N) and the stable reward."))
      .def(py::init<>());

  py::class_<TactileReward>(m, "TactileReward")
      .def_readonly("grade", &TactileReward::grade)
      .def_readonly("value", &TactileReward::value)
      .def("__repr__", [](const TactileReward& r) {
        return std::string("TactileReward(") + to_string(r.grade) + ", " + std::to_string(r.value) +
               ")";
      });

  m.def("tactile_reward",
        py::overload_cast<const TouchSystem&, const TactileRewardConfig&, bool>(&tactile_reward),
        py::arg("touch"), py::arg("config") = TactileRewardConfig{},
        py::arg("stable_grasp") = false,
        "The graded reward of the current touch readings: touch < opposition < stable.");

  with_fields(py::class_<GraspTestConfig>(m, "GraspTestConfig", "The lift test: s, rad, m."))
      .def(py::init<>());

  py::class_<GraspTestResult>(m, "GraspTestResult")
      .def_readonly("stable", &GraspTestResult::stable)
      .def_readonly("contact_kept", &GraspTestResult::contact_kept)
      .def_readonly("no_slip", &GraspTestResult::no_slip)
      .def_readonly("stayed", &GraspTestResult::stayed)
      .def_readonly("max_slip", &GraspTestResult::max_slip)
      .def_readonly("max_raw_slip", &GraspTestResult::max_raw_slip)
      .def_readonly("drift", &GraspTestResult::drift)
      .def_readonly("target_rise", &GraspTestResult::target_rise)
      .def_readonly("hand_rise", &GraspTestResult::hand_rise)
      .def_readonly("min_thumb_touch", &GraspTestResult::min_thumb_touch)
      .def_readonly("min_finger_touch", &GraspTestResult::min_finger_touch)
      .def_readonly("max_deviation", &GraspTestResult::max_deviation)
      .def_readonly("steps", &GraspTestResult::steps)
      .def_readonly("stopped_early", &GraspTestResult::stopped_early)
      .def_readonly("status", &GraspTestResult::status)
      .def_readonly("reason", &GraspTestResult::reason);

  py::class_<PressScenarioConfig>(m, "PressScenarioConfig",
                                  "One pad pressed by a kinematic presser.")
      .def(py::init<>())
      .def_readwrite("pad", &PressScenarioConfig::pad)
      .def_readwrite("presser", &PressScenarioConfig::presser)
      .def_readwrite("presser_friction", &PressScenarioConfig::presser_friction)
      .def_readwrite("speed", &PressScenarioConfig::speed)
      .def_readwrite("settle_time", &PressScenarioConfig::settle_time)
      .def_readwrite("average_time", &PressScenarioConfig::average_time)
      .def_readwrite("touch", &PressScenarioConfig::touch);

  py::class_<PressScenario>(m, "PressScenario",
                            "A pad on a static phalanx, skin up, and a presser.")
      .def(py::init([](const std::string& backend, const PressScenarioConfig& c, double dt) {
             physics::WorldConfig wc;
             wc.time_step = dt;
             return PressScenario::create(default_registry().create(backend, wc), c);
           }),
           py::arg("backend") = std::string("bullet"), py::arg("config") = PressScenarioConfig{},
           py::arg("time_step") = 0.001)
      .def(
          "press",
          [](PressScenario& s, double depth) {
            PressResult r;
            {
              py::gil_scoped_release g;
              r = s.press(depth);
            }
            return press_result(r);
          },
          py::arg("depth"),
          "Lowers the presser to `depth` m below the rest surface; averaged readings.")
      .def(
          "drag",
          [](PressScenario& s, double speed, double seconds) {
            PressResult r;
            {
              py::gil_scoped_release g;
              r = s.drag(speed, seconds);
            }
            return press_result(r);
          },
          py::arg("speed"), py::arg("seconds"))
      .def_property_readonly(
          "touch", [](PressScenario& s) { return s.touch.get(); },
          py::return_value_policy::reference_internal)
      .def_property_readonly("pad_spec", [](const PressScenario& s) { return s.pads->spec(); });

  py::class_<GraspScenarioConfig>(m, "GraspScenarioConfig",
                                  "Reach, present a cylinder, close, lift.")
      .def(py::init<>())
      .def_readwrite("start", &GraspScenarioConfig::start)
      .def_readwrite("approach", &GraspScenarioConfig::approach)
      .def_readwrite("radius", &GraspScenarioConfig::radius)
      .def_readwrite("length", &GraspScenarioConfig::length)
      .def_readwrite("mass", &GraspScenarioConfig::mass)
      .def_readwrite("friction", &GraspScenarioConfig::friction)
      .def_readwrite("centre_in_palm", &GraspScenarioConfig::centre_in_palm)
      .def_readwrite("pads", &GraspScenarioConfig::pads)
      .def_readwrite("sleep", &GraspScenarioConfig::sleep)
      .def_readwrite("with_pads", &GraspScenarioConfig::with_pads)
      .def_readwrite("touch", &GraspScenarioConfig::touch)
      .def_readwrite("test", &GraspScenarioConfig::test);

  py::class_<GraspScenario>(m, "GraspScenario", "The shared grasp scenario on one backend.")
      .def(py::init([](const std::string& backend, const GraspScenarioConfig& c) {
             return GraspScenario::create(default_registry().create(backend, {}), c);
           }),
           py::arg("backend") = std::string("bullet"), py::arg("config") = GraspScenarioConfig{})
      .def("reach", &GraspScenario::reach, py::call_guard<py::gil_scoped_release>())
      .def("present", &GraspScenario::present, py::call_guard<py::gil_scoped_release>())
      .def("close", &GraspScenario::close, py::call_guard<py::gil_scoped_release>())
      .def("test", &GraspScenario::test, py::call_guard<py::gil_scoped_release>())
      .def_property_readonly(
          "touch", [](GraspScenario& s) { return s.touch.get(); },
          py::return_value_policy::reference_internal)
      .def_property_readonly("awake_pads",
                             [](const GraspScenario& s) { return s.pads->awake_count(); });
}

}  // namespace graspling::python
