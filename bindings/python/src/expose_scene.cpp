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
  py::register_exception<MeshError>(m, "MeshError", m.attr("ConfigError").ptr());

  py::enum_<TargetKind>(m, "TargetKind")
      .value("cylinder", TargetKind::cylinder)
      .value("mesh", TargetKind::mesh);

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
      .def_readwrite("restitution", &TargetSpec::restitution)
      .def_readwrite("cylinder_segments", &TargetSpec::cylinder_segments)
      .def_readwrite("name", &TargetSpec::name);

  py::class_<Target>(m, "Target", "A created target: collision shape, mass, surface (body frame).")
      .def(py::init([](const TargetSpec& s) { return Target::create(s); }),
           py::arg("spec") = TargetSpec{})
      .def_static("cylinder", &Target::cylinder, py::arg("radius") = 0.03, py::arg("length") = 0.12,
                  py::arg("mass") = 0.1)
      .def_static("from_mesh", &Target::from_mesh, py::arg("path"), py::arg("scale") = 1.0,
                  py::arg("density") = 500.0,
                  "A mesh target; raises MeshError naming the file and the problem.")
      .def_property_readonly("spec", &Target::spec)
      .def_property_readonly("mass", &Target::mass)
      .def_property_readonly("volume", &Target::volume)
      .def_property_readonly("inertia", &Target::inertia)
      .def_property_readonly("bounding_radius", &Target::bounding_radius)
      .def_property_readonly("capsule_half_length", &Target::capsule_half_length)
      .def_property_readonly("capsule_radius", &Target::capsule_radius)
      .def_property_readonly("file_origin", &Target::file_origin)
      .def_property_readonly(
          "surface", [](const Target& t) { return mesh_arrays(t.surface()); },
          "(vertices n x 3 m, triangles k x 3) in the body frame")
      .def("body_desc", &Target::body_desc, py::arg("pose"));

  m.def(
      "load_mesh",
      [](const std::filesystem::path& p, double scale) { return mesh_arrays(load_mesh(p, scale)); },
      py::arg("path"), py::arg("scale") = 1.0,
      "A closed mesh file as (vertices n x 3 in m, triangles k x 3); raises MeshError.");

  with_fields(py::class_<PresenterConfig>(m, "PresenterConfig",
                                          "How firmly the presenter holds: Hz, ratio, N, N m."))
      .def(py::init<>())
      .def_readwrite("compensate_gravity", &PresenterConfig::compensate_gravity);

  py::class_<Presenter>(m, "Presenter",
                        "Holds a target softly at a pose until released; call apply() before "
                        "every step.")
      .def(py::init([](const PresenterConfig& c) { return Presenter::create(c); }),
           py::arg("config") = PresenterConfig{})
      .def("present", &Presenter::present, py::arg("world"), py::arg("target"), py::arg("pose"))
      .def("re_present", &Presenter::re_present, py::arg("world"), py::arg("pose"))
      .def("release", &Presenter::release)
      .def("apply", &Presenter::apply, py::arg("world"), py::arg("states"))
      .def_property_readonly("held", &Presenter::held)
      .def_property_readonly("body", &Presenter::body)
      .def_property_readonly("hold_pose", &Presenter::hold_pose)
      .def_property_readonly("config", &Presenter::config)
      .def_property_readonly("last_force", &Presenter::last_force)
      .def_property_readonly("last_torque", &Presenter::last_torque)
      .def_property_readonly("saturated", &Presenter::saturated);

  py::enum_<TargetSet>(m, "TargetSet")
      .value("training", TargetSet::training)
      .value("test", TargetSet::test);

  with_fields(py::class_<TargetSamplerConfig>(m, "TargetSamplerConfig",
                                              "The target sampler's description (m, rad)."))
      .def(py::init<>())
      .def_readwrite("calibration_samples", &TargetSamplerConfig::calibration_samples);

  py::class_<TargetSample>(m, "TargetSample")
      .def_readonly("position", &TargetSample::position)
      .def_readonly("motor_state", &TargetSample::motor_state)
      .def_readonly("distance", &TargetSample::distance)
      .def_property_readonly(
          "orientation", [](const TargetSample& t) { return quat_to_array(t.orientation); },
          "(w, x, y, z): present the target so, across the open hand")
      .def_property_readonly("pose", [](const TargetSample& t) {
        return physics::Pose{t.position, t.orientation};
      });

  py::class_<TargetStream>(m, "TargetStream", "A seeded stream of training or test targets.")
      .def_static("training", &TargetStream::training, py::arg("seed"))
      .def_static("test", &TargetStream::test, py::arg("seed"))
      .def_readonly("set", &TargetStream::set);

  py::class_<TargetSampler>(m, "TargetSampler",
                            "Random reachable target locations and a coverage grid, from the "
                            "arm's forward kinematics.")
      .def(py::init([](std::shared_ptr<body::ArmModel> arm, const TargetSamplerConfig& c) {
             if (!arm) arm = std::make_shared<body::ArmModel>(body::ArmModel::create({}));
             return TargetSampler::create(arm, c);
           }),
           py::arg("arm") = nullptr, py::arg("config") = TargetSamplerConfig{})
      .def_property_readonly("config", &TargetSampler::config)
      .def_property_readonly("hand_start", &TargetSampler::hand_start)
      .def_property_readonly("tilt", &TargetSampler::tilt)
      .def("touch_point", &TargetSampler::touch_point, py::arg("motor_state"))
      .def("in_set", &TargetSampler::in_set, py::arg("position"), py::arg("set"))
      .def("draw", py::overload_cast<TargetStream&>(&TargetSampler::draw, py::const_),
           py::arg("stream"))
      .def("draw_many", py::overload_cast<TargetStream&, int>(&TargetSampler::draw, py::const_),
           py::arg("stream"), py::arg("n"))
      .def(
          "positions",
          [](const TargetSampler& s, TargetStream& st, int n) {
            return sample_positions(s.draw(st, n));
          },
          py::arg("stream"), py::arg("n"), "n target positions as an n x 3 array (m)")
      .def("grid", &TargetSampler::grid, py::arg("counts") = std::array<int, 3>{7, 1, 7});

  py::class_<TouchIkResult>(m, "TouchIkResult")
      .def_readonly("motor_state", &TouchIkResult::motor_state)
      .def_readonly("error", &TouchIkResult::error)
      .def_readonly("iterations", &TouchIkResult::iterations);
  m.def(
      "solve_touch_ik",
      [](std::shared_ptr<body::ArmModel> arm, const Vec3& touch_point, const Vec3& location) {
        return solve_touch_ik(*arm, touch_point, location);
      },
      py::arg("arm"), py::arg("touch_point"), py::arg("location"),
      "Arm state that brings the touch point (palm frame, m) to a location (m).");
}

}  // namespace graspling::python
