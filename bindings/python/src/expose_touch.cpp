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
      .def_readwrite("rows", &PadSpec::rows, "count of surface links along the phalanx (>= 3)")
      .def_readwrite("columns", &PadSpec::columns,
                     "count of surface links across the phalanx (>= 3)")
      .def_readwrite("layers", &PadSpec::layers,
                     "count of layers deep (>= 1); layer 0 is the surface")
      .def_readwrite("cube_size", &PadSpec::cube_size, "m: the edge of each cube")
      .def_readwrite("pitch", &PadSpec::pitch, "m: centre-to-centre spacing (>= cube_size)")
      .def_readwrite("offset_along", &PadSpec::offset_along,
                     "m: the lattice centre's offset along the phalanx's +x (towards the tip) from "
                     "the phalanx centre")
      .def_property_readonly("surface_links", &PadSpec::surface_links, "count: rows x columns")
      .def_property_readonly("cubes", &PadSpec::cubes, "count: rows x columns x layers")
      .def(
          "validate", [](const PadSpec& s) { body::validate(s); },
          "Checks every field; ConfigError naming the first bad one.")
      .def(
          "max_explicit_time_step",
          [](const PadSpec& s) { return body::max_explicit_time_step(s); },
          "Largest stable time step (s) for explicit springs (Bullet).");

  with_fields(py::class_<PadSleepConfig>(m, "PadSleepConfig",
                                         "When a pad sleeps (kinematic on its phalanx), m."))
      .def(py::init<>())
      .def_readwrite("sleep_deviation", &PadSleepConfig::sleep_deviation,
                     "m: an awake pad may sleep only when no cube is further than this from its "
                     "rest position");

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
          py::arg("sleep") = PadSleepConfig{},
          "Builds a pad on the distal phalanx of every digit of `arm` (kept alive with "
          "`world`). ConfigError for a bad spec; a time step above the stable bound for "
          "explicit springs gives a RuntimeWarning naming the bound.")
      .def_property_readonly("spec", &FingerPads::spec, "the pads' description")
      .def_property_readonly("warnings", &FingerPads::warnings, "the warnings of the build")
      .def_property_readonly("awake_count", &FingerPads::awake_count, "count of pads awake now")
      .def_property_readonly(
          "names",
          [](const FingerPads& p) {
            std::vector<std::string> n;
            for (const auto& pad : p.pads()) n.push_back(pad.mount.name);
            return n;
          },
          "each pad's name, in pad order")
      .def("__len__", &FingerPads::size, "The number of pads.")
      .def(
          "cube_bodies", [](const FingerPads& p, int i) { return p.pads().at(i).cubes; },
          py::arg("pad"),
          "The cube bodies of pad `pad`, index (layer * rows + row) * columns + column: layer 0 "
          "the surface, row 0 proximal, column 0 on the phalanx's -y side.")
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
      .def("unwatch", &FingerPads::unwatch, py::arg("body"), "Stops watching a body.")
      .def("set_sleep_enabled", &FingerPads::set_sleep_enabled, py::arg("world"),
           py::arg("enabled"), "Turns sleeping on or off; off wakes every pad now.")
      .def("wake_all", &FingerPads::wake_all, py::arg("world"), "Wakes every pad now.");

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
           py::keep_alive<1, 2>(), py::keep_alive<1, 3>(),
           "The touch system of `pads` on `arm` (None: the pads alone, no digit backs or palm), "
           "both kept alive by it; ConfigError for a bad config.")
      .def("read", &TouchSystem::read, py::arg("world"), py::call_guard<py::gil_scoped_release>(),
           "Reads the world's body states and contacts into the readings; StaleIdError for "
           "another world than the pads'.")
      .def("step", &TouchSystem::step, py::arg("world"), py::arg("pads"),
           py::call_guard<py::gil_scoped_release>(),
           "pads.update, world.step, read: one step of a hand with pads.")
      .def_property_readonly(
          "meissner",
          [](py::object self) {
            auto& t = self.cast<TouchSystem&>();
            auto& r = t.mutable_readings();
            return link_view(r.meissner, r.pads, r.links, self);
          },
          "N: the normal contact force on each surface link (friction not "
          "included), shape (pads, links)")
      .def_property_readonly(
          "pacinian",
          [](py::object self) {
            auto& r = self.cast<TouchSystem&>().mutable_readings();
            return link_view(r.pacinian, r.pads, r.links, self);
          },
          "m: each surface link's deviation from its rest position in the "
          "phalanx frame, shape (pads, links)")
      .def_property_readonly(
          "slip",
          [](py::object self) {
            auto& r = self.cast<TouchSystem&>().mutable_readings();
            return link_view(r.slip, r.pads, r.links, self);
          },
          "m/s: the force-weighted tangential speed of each touching link "
          "relative to what it touches (0 elsewhere), shape (pads, links)")
      .def_property_readonly(
          "part_touch",
          [](py::object self) {
            return view(self.cast<TouchSystem&>().mutable_readings().part_touch, self);
          },
          "N: the total normal force on each hand part (part_names), shape "
          "(parts,)")
      .def_property_readonly("part_names", &TouchSystem::part_names,
                             "the hand parts: '<digit>_pad' per pad, '<digit>_back' per digit, "
                             "'palm'")
      .def_property_readonly(
          "max_deviation", [](const TouchSystem& t) { return t.readings().max_deviation; },
          "m: the largest deviation of any cube (every layer) from its rest "
          "position")
      .def_property_readonly(
          "max_slip", [](const TouchSystem& t) { return t.readings().max_slip; },
          "m/s: the largest slip over all links in contact")
      .def_property_readonly(
          "intact", [](const TouchSystem& t) { return t.readings().intact; },
          "False when max_deviation exceeds TouchConfig.tear_deviation or a reading is not "
          "finite (a torn lattice)")
      .def_property_readonly(
          "total_touch", [](const TouchSystem& t) { return t.readings().total_touch; },
          "N: the sum of part_touch (the Stage 1 touch of the whole hand)")
      .def_property_readonly("config", &TouchSystem::config, "the sensors' thresholds")
      .def_property_readonly("contacts", &TouchSystem::contacts,
                             "every contact point of the last step, as read with the readings "
                             "(a copy)")
      .def("pad_touch", &TouchSystem::pad_touch, py::arg("pad"),
           "Touch (N) of pad `pad`: the sum of its links' Meissner force.")
      .def("is_thumb_pad", &TouchSystem::is_thumb_pad, py::arg("pad"),
           "Whether pad `pad` is on the thumb.");

  with_fields(py::class_<GraspReflexConfig>(m, "GraspReflexConfig",
                                            "Trigger (N), closing rate (closure/s)."))
      .def(py::init<>());

  py::class_<GraspReflex>(m, "GraspReflex", "Closes the fingers when the pads feel contact.")
      .def(py::init<const GraspReflexConfig&>(), py::arg("config") = GraspReflexConfig{},
           "An untriggered reflex.")
      .def("update", &GraspReflex::update, py::arg("touch"), py::arg("dt"), py::arg("controller"),
           "Per step (dt in s), after the touch readout: triggers on touch, then moves the "
           "controller's closure goal towards `closed`. Never raises.")
      .def_property_readonly("triggered", &GraspReflex::triggered,
                             "whether the reflex has triggered")
      .def("reset", &GraspReflex::reset, "Back to untriggered.");

  py::enum_<TouchGrade>(m, "TouchGrade",
                        "The grade of a tactile reward: any touch < any opposition touch < a "
                        "stable grasp.")
      .value("none", TouchGrade::none, "no touch")
      .value("touch", TouchGrade::touch, "a touch: reward in (0, 1)")
      .value("opposition", TouchGrade::opposition,
             "the thumb pad and a finger pad both touching: reward in (1, 2)")
      .value("stable", TouchGrade::stable, "a stable grasp (the grasp test): stable_reward");

  with_fields(py::class_<TactileRewardConfig>(m, "TactileRewardConfig",
                                              "Reward scales (N) and the stable reward."))
      .def(py::init<>());

  py::class_<TactileReward>(m, "TactileReward", "A graded tactile reward.")
      .def_readonly("grade", &TactileReward::grade, "none, touch, opposition or stable")
      .def_readonly("value", &TactileReward::value, "dimensionless, 0 for no touch")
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

  py::class_<GraspTestResult>(m, "GraspTestResult",
                              "The outcome of a stable-grasp test (release, settle, lift, hold).")
      .def_readonly("stable", &GraspTestResult::stable,
                    "whether the grasp was stable: contact kept, no slip, the target stayed")
      .def_readonly("contact_kept", &GraspTestResult::contact_kept,
                    "the thumb pad and a finger pad in contact at every judged step")
      .def_readonly("no_slip", &GraspTestResult::no_slip, "max_slip <= the slip threshold")
      .def_readonly("stayed", &GraspTestResult::stayed,
                    "drift <= max_drift and the target rose with the hand")
      .def_readonly("max_slip", &GraspTestResult::max_slip,
                    "m/s: the largest low-passed link slip over the judged steps")
      .def_readonly("max_raw_slip", &GraspTestResult::max_raw_slip,
                    "m/s: the largest unfiltered link slip, for reference")
      .def_readonly("drift", &GraspTestResult::drift,
                    "m: the target's displacement relative to the palm")
      .def_readonly("target_rise", &GraspTestResult::target_rise,
                    "m: how far the target rose during lift and hold")
      .def_readonly("hand_rise", &GraspTestResult::hand_rise, "m: how far the palm rose")
      .def_readonly("min_thumb_touch", &GraspTestResult::min_thumb_touch,
                    "N: the weakest thumb-pad touch over the judged steps")
      .def_readonly("min_finger_touch", &GraspTestResult::min_finger_touch,
                    "N: the weakest best-finger-pad touch over the judged steps")
      .def_readonly("max_deviation", &GraspTestResult::max_deviation,
                    "m: the largest cube deviation from rest")
      .def_readonly("steps", &GraspTestResult::steps,
                    "count of steps the test ran (settle, lift, hold)")
      .def_readonly("stopped_early", &GraspTestResult::stopped_early,
                    "decided before the hold's end (stop_when_decided)")
      .def_readonly("status", &GraspTestResult::status, "the first non-ok step, if any")
      .def_readonly("reason", &GraspTestResult::reason, "'stable', or why not");

  py::class_<PressScenarioConfig>(m, "PressScenarioConfig",
                                  "One pad pressed by a kinematic presser.")
      .def(py::init<>())
      .def_readwrite("pad", &PressScenarioConfig::pad, "the pad pressed")
      .def_readwrite("presser", &PressScenarioConfig::presser,
                     "the presser's shape (default a 2 cm sphere), m")
      .def_readwrite("presser_friction", &PressScenarioConfig::presser_friction,
                     "the presser's Coulomb friction coefficient")
      .def_readwrite("speed", &PressScenarioConfig::speed,
                     "m/s at which the presser moves between depths")
      .def_readwrite("settle_time", &PressScenarioConfig::settle_time,
                     "s held at a depth before averaging")
      .def_readwrite("average_time", &PressScenarioConfig::average_time,
                     "s over which the readings are averaged")
      .def_readwrite("touch", &PressScenarioConfig::touch, "the touch system's thresholds");

  py::class_<PressScenario>(m, "PressScenario",
                            "A pad on a static phalanx, skin up, and a presser.")
      .def(py::init([](const std::string& backend, const PressScenarioConfig& c, double dt) {
             physics::WorldConfig wc;
             wc.time_step = dt;
             return PressScenario::create(default_registry().create(backend, wc), c);
           }),
           py::arg("backend") = std::string("bullet"), py::arg("config") = PressScenarioConfig{},
           py::arg("time_step") = 0.001,
           "The scenario in a fresh world on `backend` stepping `time_step` s.")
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
          py::arg("speed"), py::arg("seconds"),
          "At the current depth, moves the presser along the pad's x at `speed` m/s for "
          "`seconds` s (speed 0: holds still), averaging over the second half.")
      .def_property_readonly(
          "touch", [](PressScenario& s) { return s.touch.get(); },
          py::return_value_policy::reference_internal, "the pad's touch system (live readings)")
      .def_property_readonly(
          "pad_spec", [](const PressScenario& s) { return s.pads->spec(); },
          "the pad's description");

  py::class_<GraspScenarioConfig>(m, "GraspScenarioConfig",
                                  "Reach, present a cylinder, close, lift.")
      .def(py::init<>())
      .def_readwrite("start", &GraspScenarioConfig::start,
                     "the start motor state: rad (closure 0 .. 1), shape (5,)")
      .def_readwrite("approach", &GraspScenarioConfig::approach,
                     "the approach motor state: rad (closure 0 .. 1), shape (5,); the palm level, "
                     "facing down, above the cylinder")
      .def_readwrite("radius", &GraspScenarioConfig::radius, "m: the cylinder's")
      .def_readwrite("length", &GraspScenarioConfig::length, "m: the cylinder's")
      .def_readwrite("mass", &GraspScenarioConfig::mass, "kg: the cylinder's")
      .def_readwrite("friction", &GraspScenarioConfig::friction,
                     "the cylinder's Coulomb friction coefficient")
      .def_readwrite("centre_in_palm", &GraspScenarioConfig::centre_in_palm,
                     "m, palm frame: the cylinder's centre at the approach pose, shape (3,)")
      .def_readwrite("pads", &GraspScenarioConfig::pads, "the pads' description")
      .def_readwrite("sleep", &GraspScenarioConfig::sleep, "when the pads sleep")
      .def_readwrite("with_pads", &GraspScenarioConfig::with_pads, "whether the hand has pads")
      .def_readwrite("touch", &GraspScenarioConfig::touch, "the touch system's thresholds")
      .def_readwrite("test", &GraspScenarioConfig::test, "the stable-grasp test");

  py::class_<GraspScenario>(m, "GraspScenario", "The shared grasp scenario on one backend.")
      .def(py::init([](const std::string& backend, const GraspScenarioConfig& c) {
             return GraspScenario::create(default_registry().create(backend, {}), c);
           }),
           py::arg("backend") = std::string("bullet"), py::arg("config") = GraspScenarioConfig{},
           "The scenario in a fresh world on `backend`.")
      .def("reach", &GraspScenario::reach, py::call_guard<py::gil_scoped_release>(),
           "Reaches to the approach pose; False if a step failed.")
      .def("present", &GraspScenario::present, py::call_guard<py::gil_scoped_release>(),
           "Brings the cylinder up into the hand; False if a step failed.")
      .def("close", &GraspScenario::close, py::call_guard<py::gil_scoped_release>(),
           "Ramps the closure goal to 1 over close_time; False if a step failed.")
      .def("test", &GraspScenario::test, py::call_guard<py::gil_scoped_release>(),
           "Lets the cylinder go (dynamic) and runs the stable-grasp test.")
      .def_property_readonly(
          "touch", [](GraspScenario& s) { return s.touch.get(); },
          py::return_value_policy::reference_internal, "the hand's touch system (live readings)")
      .def_property_readonly(
          "awake_pads", [](const GraspScenario& s) { return s.pads->awake_count(); },
          "count of pads awake now");
}

}  // namespace graspling::python
