// graspling.body in Python: ArmSpec, ArmModel (forward kinematics), HandArm.
#include "common.hpp"

#include "graspling/body/hand_arm.hpp"
#include "graspling/common/errors.hpp"

namespace graspling::python {

using namespace body;

void expose_body(py::module_& m) {
  py::class_<Range>(m, "Range")
      .def(py::init<double, double>(), py::arg("lower"), py::arg("upper"))
      .def_readwrite("lower", &Range::lower)
      .def_readwrite("upper", &Range::upper)
      .def("__repr__", [](const Range& r) {
        return "Range(" + std::to_string(r.lower) + ", " + std::to_string(r.upper) + ")";
      });

  py::class_<SegmentSpec>(m, "SegmentSpec", "A capsule arm segment (m, kg).")
      .def(py::init<>())
      .def_readwrite("length", &SegmentSpec::length)
      .def_readwrite("radius", &SegmentSpec::radius)
      .def_readwrite("mass", &SegmentSpec::mass);

  with_fields(py::class_<DigitSpec>(m, "DigitSpec", "A finger or the thumb (m, kg, rad)."))
      .def(py::init<>())
      .def_readwrite("name", &DigitSpec::name)
      .def_readwrite("mount_position", &DigitSpec::mount_position)
      .def_readwrite("mount_pitch", &DigitSpec::mount_pitch)
      .def_readwrite("curl_direction", &DigitSpec::curl_direction)
      .def_readwrite("phalanges", &DigitSpec::phalanges)
      .def_readwrite("phalanx_length", &DigitSpec::phalanx_length)
      .def_readwrite("phalanx_width", &DigitSpec::phalanx_width)
      .def_readwrite("phalanx_thickness", &DigitSpec::phalanx_thickness)
      .def_readwrite("phalanx_mass", &DigitSpec::phalanx_mass)
      .def_readwrite("is_thumb", &DigitSpec::is_thumb);

  with_fields(py::class_<ArmSpec>(m, "ArmSpec",
                                  "The 5-DOF hand/arm description; ArmSpec() is the default arm."))
      .def(py::init<>())
      .def_readwrite("shoulder_position", &ArmSpec::shoulder_position)
      .def_readwrite("shoulder_link_radius", &ArmSpec::shoulder_link_radius)
      .def_readwrite("shoulder_link_mass", &ArmSpec::shoulder_link_mass)
      .def_readwrite("upper_arm", &ArmSpec::upper_arm)
      .def_readwrite("forearm", &ArmSpec::forearm)
      .def_readwrite("palm_half_extents", &ArmSpec::palm_half_extents)
      .def_readwrite("palm_mass", &ArmSpec::palm_mass)
      .def_readwrite("ranges", &ArmSpec::ranges)
      .def("validate", [](const ArmSpec& s) { validate(s); });

  m.attr("DOF_NAMES") =
      py::make_tuple("shoulder_yaw", "shoulder_pitch", "elbow", "forearm_twist", "closure");

  py::class_<ArmModel, std::shared_ptr<ArmModel>>(
      m, "ArmModel", "The kinematic tree of an ArmSpec, with forward kinematics.")
      .def(py::init(
               [](const ArmSpec& s) { return std::make_shared<ArmModel>(ArmModel::create(s)); }),
           py::arg("spec") = ArmSpec{})
      .def_property_readonly("spec", &ArmModel::spec)
      .def_property_readonly("link_names",
                             [](const ArmModel& a) {
                               std::vector<std::string> n;
                               for (const auto& l : a.links()) n.push_back(l.name);
                               return n;
                             })
      .def_property_readonly("palm", &ArmModel::palm)
      .def("joint_angles", &ArmModel::joint_angles, py::arg("motor_state"))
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
      .def("check_in_range", [](const ArmModel& a, const MotorState& q) { a.check_in_range(q); });

  py::class_<HandArm>(m, "HandArm", "An ArmModel built into a world.")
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
      .def_property_readonly("bodies", &HandArm::bodies)
      .def_property_readonly("joints", &HandArm::joints)
      .def_property_readonly("palm_body", &HandArm::palm_body)
      .def_property_readonly("spec", [](const HandArm& a) { return a.model().spec(); })
      .def("motor_state", &HandArm::motor_state, py::arg("joint_states"))
      .def("hand_position", &HandArm::hand_position, py::arg("body_states"))
      .def("fk_hand_position",
           [](const HandArm& a, const MotorState& q) { return a.model().hand_position(q); })
      .def("teleport", &HandArm::teleport, py::arg("world"), py::arg("motor_state"))
      .def("check_world", &HandArm::check_world, py::arg("world"),
           py::arg("what") = "HandArm.check_world",
           "StaleIdError unless the arm was built in `world` and all its parts are alive.");
}

}  // namespace graspling::python
