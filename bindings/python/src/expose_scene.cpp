// graspling.scene in Python: targets (cylinder, meshes), the presenter, the target sampler.
#include "common.hpp"

#include "graspling/body/arm_model.hpp"
#include "graspling/physics/world.hpp"
#include "graspling/scene/mesh.hpp"
#include "graspling/scene/presenter.hpp"
#include "graspling/scene/target.hpp"
#include "graspling/scene/target_sampler.hpp"

namespace graspling::python {

using namespace scene;
using physics::Vec3;

namespace {
// A mesh as NumPy arrays: vertices (n x 3, m) and triangles (k x 3, int).
py::tuple mesh_arrays(const physics::TriangleMesh& m) {
  py::array_t<double> v({m.vertices.size(), std::size_t(3)});
  auto vv = v.mutable_unchecked<2>();
  for (std::size_t i = 0; i < m.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) vv(i, k) = m.vertices[i][k];
  py::array_t<int> t({m.triangles.size(), std::size_t(3)});
  auto tt = t.mutable_unchecked<2>();
  for (std::size_t i = 0; i < m.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) tt(i, k) = m.triangles[i][k];
  return py::make_tuple(v, t);
}
py::array_t<double> sample_positions(const std::vector<TargetSample>& s) {
  py::array_t<double> a({s.size(), std::size_t(3)});
  auto r = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < s.size(); ++i)
    for (int k = 0; k < 3; ++k) r(i, k) = s[i].position[k];
  return a;
}
}  // namespace

void expose_scene(py::module_& m) {
  py::enum_<TargetKind>(m, "TargetKind", "What a target is.")
      .value("cylinder", TargetKind::cylinder, "the cylinder of TargetSpec.cylinder")
      .value("mesh", TargetKind::mesh, "the mesh file of TargetSpec.mesh");

  with_fields(
      py::class_<CylinderTargetSpec>(m, "CylinderTargetSpec",
                                     "The default target: a cylinder along the body's x (m, kg)."))
      .def(py::init<>());

  with_fields(
      py::class_<MeshTargetSpec>(
          m, "MeshTargetSpec", "A target from a mesh file: scale (m per unit), density (kg/m^3)."))
      .def(py::init<>());

  with_fields(py::class_<TargetSpec>(m, "TargetSpec",
                                     "A target's description; TargetSpec() is the cylinder."))
      .def(py::init<>())
      .def_readwrite("restitution", &TargetSpec::restitution, "0 (plastic) .. 1 (elastic)")
      .def_readwrite("cylinder_segments", &TargetSpec::cylinder_segments,
                     "count of facets around the cylinder in the surface the retina sees")
      .def_readwrite("name", &TargetSpec::name, "the target body's name, for messages");

  py::class_<Target>(m, "Target", "A created target: collision shape, mass, surface (body frame).")
      .def(py::init([](const TargetSpec& s) { return Target::create(s); }),
           py::arg("spec") = TargetSpec{},
           "Validates the spec and builds the shape; a bad mesh file raises MeshError.")
      .def_static("cylinder", &Target::cylinder, py::arg("radius") = 0.03, py::arg("length") = 0.12,
                  py::arg("mass") = 0.1,
                  "The paper's cylinder with the given dimensions (m, m end to end, kg).")
      .def_static("from_mesh", &Target::from_mesh, py::arg("path"), py::arg("scale") = 1.0,
                  py::arg("density") = 500.0,
                  "A mesh target; raises MeshError naming the file and the problem.")
      .def_property_readonly("spec", &Target::spec, "the description it was made from")
      .def_property_readonly("mass", &Target::mass, "kg")
      .def_property_readonly("volume", &Target::volume, "m^3 of the solid the mass came from")
      .def_property_readonly("inertia", &Target::inertia,
                             "kg m^2, body frame, about the centre of mass, shape (3, 3)")
      .def_property_readonly("bounding_radius", &Target::bounding_radius,
                             "m: the largest distance of a surface point from the body origin")
      .def_property_readonly("capsule_half_length", &Target::capsule_half_length,
                             "m: the largest |x| of a surface point (a capsule along the body x "
                             "holds the surface)")
      .def_property_readonly("capsule_radius", &Target::capsule_radius,
                             "m: the largest distance of a surface point from the body x axis")
      .def_property_readonly("file_origin", &Target::file_origin,
                             "m, body frame: where the mesh file's origin lies, shape (3,); zero "
                             "for the cylinder")
      .def_property_readonly(
          "surface", [](const Target& t) { return mesh_arrays(t.surface()); },
          "(vertices n x 3 m, triangles k x 3) in the body frame")
      .def("body_desc", &Target::body_desc, py::arg("pose"),
           "A dynamic body of this target at `pose` (the body origin at the centre of mass).");

  m.def(
      "load_mesh",
      [](const std::filesystem::path& p, double scale) { return mesh_arrays(load_mesh(p, scale)); },
      py::arg("path"), py::arg("scale") = 1.0,
      "A closed mesh file as (vertices n x 3 in m, triangles k x 3); raises MeshError.");

  with_fields(py::class_<PresenterConfig>(m, "PresenterConfig",
                                          "How firmly the presenter holds: Hz, ratio, N, N m."))
      .def(py::init<>())
      .def_readwrite("compensate_gravity", &PresenterConfig::compensate_gravity,
                     "whether to carry the target's weight m g exactly");

  py::class_<Presenter>(m, "Presenter",
                        "Holds a target softly at a pose until released; call apply() before "
                        "every step.")
      .def(py::init([](const PresenterConfig& c) { return Presenter::create(c); }),
           py::arg("config") = PresenterConfig{},
           "Validates the config (ConfigError naming the field).")
      .def("present", &Presenter::present, py::arg("world"), py::arg("target"), py::arg("pose"),
           "Adds `target` to `world` at `pose` (at rest) and holds it there; returns its body.")
      .def("re_present", &Presenter::re_present, py::arg("world"), py::arg("pose"),
           "Moves the body already presented to a new pose (teleport, at rest) and holds it "
           "there.")
      .def("release", &Presenter::release,
           "Stops holding: from the next step the target is free under gravity.")
      .def("apply", &Presenter::apply, py::arg("world"), py::arg("states"),
           "Applies this step's holding force and torque (once before every step while held; "
           "nothing once released); `states` is the latest body readout.")
      .def_property_readonly("held", &Presenter::held, "whether the target is held (not released)")
      .def_property_readonly("body", &Presenter::body, "the presented body")
      .def_property_readonly("hold_pose", &Presenter::hold_pose, "where the target is held")
      .def_property_readonly("config", &Presenter::config, "how firmly it holds")
      .def_property_readonly("last_force", &Presenter::last_force,
                             "N, world: the last apply's corrective force (gravity compensation "
                             "excluded), shape (3,)")
      .def_property_readonly("last_torque", &Presenter::last_torque,
                             "N m, world: the last apply's corrective torque, shape (3,)")
      .def_property_readonly("saturated", &Presenter::saturated,
                             "whether the last apply hit max_force or max_torque (the hand was "
                             "pushing harder)");

  py::enum_<TargetSet>(m, "TargetSet",
                       "Which set a stream draws for: training and test locations lie in "
                       "alternate cells of space.")
      .value("training", TargetSet::training)
      .value("test", TargetSet::test);

  with_fields(py::class_<TargetSamplerConfig>(m, "TargetSamplerConfig",
                                              "The target sampler's description (m, rad)."))
      .def(py::init<>())
      .def_readwrite(
          "calibration_samples", &TargetSamplerConfig::calibration_samples,
          "count of motor states drawn once at creation to tune the distance distribution");

  py::class_<TargetSample>(m, "TargetSample",
                           "One target location and the arm state that brings the touch point "
                           "there.")
      .def_readonly("position", &TargetSample::position, "m, world frame, shape (3,)")
      .def_readonly(
          "motor_state", &TargetSample::motor_state,
          "rad (closure 0): the arm state that brings the touch point to position, shape (5,)")
      .def_readonly("distance", &TargetSample::distance, "m, from the hand's start position")
      .def_property_readonly(
          "orientation", [](const TargetSample& t) { return quat_to_array(t.orientation); },
          "(w, x, y, z): present the target so, across the open hand")
      .def_property_readonly(
          "pose",
          [](const TargetSample& t) {
            return physics::Pose{t.position, t.orientation};
          },
          "position and orientation as one Pose: where to present the target");

  py::class_<TargetStream>(m, "TargetStream", "A seeded stream of training or test targets.")
      .def_static("training", &TargetStream::training, py::arg("seed"),
                  "A training stream from `seed`.")
      .def_static("test", &TargetStream::test, py::arg("seed"),
                  "A test stream from `seed`, seeded apart from any training stream.")
      .def_readonly("set", &TargetStream::set, "which set it draws for");

  py::class_<TargetSampler>(m, "TargetSampler",
                            "Random reachable target locations and a coverage grid, from the "
                            "arm's forward kinematics.")
      .def(py::init([](std::optional<std::shared_ptr<body::ArmModel>> arm,
                       const TargetSamplerConfig& c) {
             if (!arm || !*arm) arm = std::make_shared<body::ArmModel>(body::ArmModel::create({}));
             return TargetSampler::create(*arm, c);
           }),
           py::arg("arm") = py::none(), py::arg("config") = TargetSamplerConfig{},
           "arm: None for the default arm. Validates the config and tunes the distance "
           "distribution to its mean (ConfigError naming the field).")
      .def_property_readonly("config", &TargetSampler::config, "the sampler's description")
      .def_property_readonly("hand_start", &TargetSampler::hand_start,
                             "m, world: the palm centre at the arm's rest pose, shape (3,)")
      .def_property_readonly("tilt", &TargetSampler::tilt,
                             "1/m: the exponential tilt on distance that gives the configured "
                             "mean")
      .def("touch_point", &TargetSampler::touch_point, py::arg("motor_state"),
           "World position (m, shape (3,)) of the touch point for a motor state (forward "
           "kinematics).")
      .def("sample_at", &TargetSampler::sample_at, py::arg("motor_state"),
           "The target the sampler presents for an arm state (rad, shape (5,); closure "
           "ignored): at its touch point, lying across the open hand, as draw() and grid() "
           "make them.")
      .def("in_set", &TargetSampler::in_set, py::arg("position"), py::arg("set"),
           "Whether a location (m, world) belongs to a set's cells (outside the margins).")
      .def("draw", py::overload_cast<TargetStream&>(&TargetSampler::draw, py::const_),
           py::arg("stream"), "The next target of the stream's set.")
      .def("draw_many", py::overload_cast<TargetStream&, int>(&TargetSampler::draw, py::const_),
           py::arg("stream"), py::arg("n"), "`n` targets from the stream.")
      .def(
          "positions",
          [](const TargetSampler& s, TargetStream& st, int n) {
            return sample_positions(s.draw(st, n));
          },
          py::arg("stream"), py::arg("n"), "n target positions as an n x 3 array (m)")
      .def("grid", &TargetSampler::grid, py::arg("counts") = std::array<int, 3>{7, 1, 7},
           "A regular grid in motor space over the sub-ranges, at cell centres: counts per DOF "
           "(yaw, pitch, elbow); (7, 1, 7) is 49 points spread left-right and near-far.");

  py::class_<TouchIkResult>(
      m, "TouchIkResult",
      "An arm state that brings the touch point to a location (solve_touch_ik).")
      .def_readonly("motor_state", &TouchIkResult::motor_state, "rad (closure 0), shape (5,)")
      .def_readonly("error", &TouchIkResult::error,
                    "m: the remaining distance of the touch point from the location")
      .def_readonly("iterations", &TouchIkResult::iterations,
                    "count of damped least-squares iterations from the best starting state");
  m.def(
      "solve_touch_ik",
      [](std::shared_ptr<body::ArmModel> arm, const Vec3& touch_point, const Vec3& location) {
        return solve_touch_ik(*arm, touch_point, location);
      },
      py::arg("arm"), py::arg("touch_point"), py::arg("location"),
      "Arm state that brings the touch point (palm frame, m) to a location (m).");
}

}  // namespace graspling::python
