// graspling.body in Python: ArmSpec, ArmModel (forward kinematics), HandArm.
#include "common.hpp"

#include "graspling/body/hand_arm.hpp"
#include "graspling/common/errors.hpp"

namespace graspling::python {

using namespace body;

void expose_body(py::module_& m) {
  py::class_<Range>(m, "Range", "An allowed interval [lower, upper].")
      .def(py::init<double, double>(), py::arg("lower"), py::arg("upper"))
      .def_readwrite("lower", &Range::lower,
                     "the interval's lowest value, in the quantity's unit (rad for a joint)")
      .def_readwrite("upper", &Range::upper,
                     "the interval's highest value, in the quantity's unit (rad for a joint)")
      .def("__repr__", [](const Range& r) {
        return "Range(" + std::to_string(r.lower) + ", " + std::to_string(r.upper) + ")";
      });

  py::class_<SegmentSpec>(m, "SegmentSpec",
                          "A capsule arm segment along its link's x axis (m, kg).")
      .def(py::init<>())
      .def_readwrite("length", &SegmentSpec::length, "m, joint to joint")
      .def_readwrite("radius", &SegmentSpec::radius, "m")
      .def_readwrite("mass", &SegmentSpec::mass, "kg");

  with_fields(py::class_<DigitSpec>(m, "DigitSpec",
                                    "A finger or the thumb (m, kg, rad): a chain of box "
                                    "phalanges on hinges, all driven by the closure."))
      .def(py::init<>())
      .def_readwrite("name", &DigitSpec::name,
                     "the digit's name ('thumb', ...), its key in the config file")
      .def_readwrite("mount_position", &DigitSpec::mount_position,
                     "m, palm frame: where the digit's first joint sits, shape (3,)")
      .def_readwrite("mount_pitch", &DigitSpec::mount_pitch,
                     "rad about the palm's y axis of the digit's open direction from the palm's "
                     "+x: 0 straight ahead, pi/2 straight down (palmar side)")
      .def_readwrite("curl_direction", &DigitSpec::curl_direction,
                     "+1 curls the digit about the mount's +y axis (towards the palm's -z side for "
                     "an ahead-pointing finger), -1 about -y")
      .def_readwrite("phalanges", &DigitSpec::phalanges, "count of phalanges")
      .def_readwrite("phalanx_length", &DigitSpec::phalanx_length, "m, along the digit")
      .def_readwrite("phalanx_width", &DigitSpec::phalanx_width, "m, across the digit (palm y)")
      .def_readwrite("phalanx_thickness", &DigitSpec::phalanx_thickness, "m, palmar-dorsal")
      .def_readwrite("phalanx_mass", &DigitSpec::phalanx_mass, "kg, each phalanx")
      .def_readwrite("is_thumb", &DigitSpec::is_thumb, "whether this digit is the thumb");

  with_fields(py::class_<ArmSpec>(m, "ArmSpec",
                                  "The 5-DOF hand/arm description; ArmSpec() is the default arm."))
      .def(py::init<>())
      .def_readwrite("shoulder_position", &ArmSpec::shoulder_position,
                     "m, world: the shoulder joint centre, where the base is fixed, shape (3,)")
      .def_readwrite("shoulder_link_radius", &ArmSpec::shoulder_link_radius,
                     "m: the small link between the two shoulder hinges")
      .def_readwrite("shoulder_link_mass", &ArmSpec::shoulder_link_mass, "kg")
      .def_readwrite("upper_arm", &ArmSpec::upper_arm, "the upper arm segment (m, kg)")
      .def_readwrite("forearm", &ArmSpec::forearm, "the forearm segment (m, kg)")
      .def_readwrite("palm_half_extents", &ArmSpec::palm_half_extents,
                     "m: the palm box's half extents along the hand, across, thickness, shape (3,)")
      .def_readwrite("palm_mass", &ArmSpec::palm_mass, "kg")
      .def_readwrite(
          "ranges", &ArmSpec::ranges,
          "joint ranges, 5 Range: shoulder yaw, pitch, elbow, twist (rad), closure (0 .. 1)")
      .def(
          "validate", [](const ArmSpec& s) { validate(s); },
          "Checks every field; ConfigError naming the first bad one.");

  m.attr("DOF_NAMES") =
      py::make_tuple("shoulder_yaw", "shoulder_pitch", "elbow", "forearm_twist", "closure");

  py::class_<ArmModel, std::shared_ptr<ArmModel>>(
      m, "ArmModel", "The kinematic tree of an ArmSpec, with forward kinematics.")
      .def(py::init(
               [](const ArmSpec& s) { return std::make_shared<ArmModel>(ArmModel::create(s)); }),
           py::arg("spec") = ArmSpec{},
           "Validates the spec (ConfigError naming the field) and derives the tree.")
      .def_property_readonly("spec", &ArmModel::spec, "the arm's description")
      .def_property_readonly(
          "link_names",
          [](const ArmModel& a) {
            std::vector<std::string> n;
            for (const auto& l : a.links()) n.push_back(l.name);
            return n;
          },
          "every link's name, base first, in link order")
      .def_property_readonly("palm", &ArmModel::palm,
                             "index of the palm link (its centre is the hand position)")
      .def("joint_angles", &ArmModel::joint_angles, py::arg("motor_state"),
           "Joint angles (rad, one per jointed link) that realise a motor state, shape (5,).")
      .def("hand_position", &ArmModel::hand_position, py::arg("motor_state"),
           "Palm centre (m, world) for a motor state.")
      .def(
          "link_positions",
          [](const ArmModel& a, const MotorState& q) {
            auto poses = a.link_poses(q);
            Eigen::MatrixXd out(poses.size(), 3);
            for (std::size_t i = 0; i < poses.size(); ++i) out.row(i) = poses[i].position;
            return out;
          },
          py::arg("motor_state"), "World position (m) of every link's centre, one row per link.")
      .def(
          "check_in_range", [](const ArmModel& a, const MotorState& q) { a.check_in_range(q); },
          "ConfigError naming the DOF when a motor value (shape (5,)) is outside its range.");

  py::class_<HandArm>(m, "HandArm",
                      "An ArmModel built into a world: the body and joint ids of every link, and "
                      "the readouts that give its motor state.")
      .def_static(
          "build",
          [](physics::World& w, const ArmSpec& spec, std::optional<Eigen::VectorXd> start) {
            if (start && start->size() != kDofs)
              throw ConfigError("HandArm.build.start",
                                "needs " + std::to_string(kDofs) +
                                    " motor values (shoulder_yaw, shoulder_pitch, elbow, "
                                    "forearm_twist, closure), got " +
                                    std::to_string(start->size()));
            auto model = std::make_shared<const ArmModel>(ArmModel::create(spec));
            const MotorState q = start ? MotorState(*start) : spec.rest;
            // The arm keeps its world alive.
            return keeping_alive(HandArm::build(w, model, q), w);
          },
          py::arg("world"), py::arg("spec") = ArmSpec{}, py::arg("start") = py::none(),
          "Builds the arm in `world` at `start` (default: the spec's rest pose). The arm "
          "remembers its world: using it with another is a StaleIdError.")
      .def_property_readonly("bodies", &HandArm::bodies,
                             "the body of each link, in ArmModel link order (the base is static)")
      .def_property_readonly("joints", &HandArm::joints, "the hinge of each jointed link, in order")
      .def_property_readonly("palm_body", &HandArm::palm_body, "the palm's body")
      .def_property_readonly(
          "spec", [](const HandArm& a) { return a.model().spec(); },
          "the description the arm was built from")
      .def("motor_state", &HandArm::motor_state, py::arg("joint_states"),
           "The motor state from a world readout, shape (5,): the four arm angles (rad) and the "
           "closure (0 .. 1, the mean over digit joints of angle / max_flexion).")
      .def("hand_position", &HandArm::hand_position, py::arg("body_states"),
           "Palm centre (m, world, shape (3,)) from a world readout.")
      .def(
          "fk_hand_position",
          [](const HandArm& a, const MotorState& q) { return a.model().hand_position(q); },
          "Palm centre (m, world, shape (3,)) for a motor state, by forward kinematics.")
      .def("teleport", &HandArm::teleport, py::arg("world"), py::arg("motor_state"),
           "Moves every link to the pose of a motor state (shape (5,)) at rest (zero "
           "velocity); StaleIdError for another world.")
      .def("check_world", &HandArm::check_world, py::arg("world"),
           py::arg("what") = "HandArm.check_world",
           "StaleIdError unless the arm was built in `world` and all its parts are alive.");
}

}  // namespace graspling::python
