// graspling.vision in Python: the retina (camera spec, frame with the image as a NumPy view).
#include "common.hpp"

#include "graspling/physics/state.hpp"
#include "graspling/scene/target.hpp"
#include "graspling/vision/retina.hpp"

namespace graspling::python {

using namespace vision;

void expose_vision(py::module_& m) {
  py::enum_<Visibility>(m, "Visibility")
      .value("seen", Visibility::seen)
      .value("outside_fov", Visibility::outside_fov)
      .value("partly_outside", Visibility::partly_outside)
      .value("behind", Visibility::behind)
      .value("too_small", Visibility::too_small);

  py::class_<RetinaSpec>(m, "RetinaSpec",
                         "The fixed camera above the arm: position (m), orientation (w, x, y, z; "
                         "camera x right, y down, z optical axis), fov (rad), size (px).")
      .def(py::init<>())
      .def_readwrite("position", &RetinaSpec::position)
      .def_property(
          "orientation", [](const RetinaSpec& s) { return quat_to_array(s.orientation); },
          [](RetinaSpec& s, const Eigen::Vector4d& q) { s.orientation = quat_from_array(q); })
      .def_readwrite("horizontal_fov", &RetinaSpec::horizontal_fov)
      .def_readwrite("width", &RetinaSpec::width)
      .def_readwrite("height", &RetinaSpec::height)
      .def_readwrite("near", &RetinaSpec::near)
      .def_static("looking_at", &RetinaSpec::looking_at, py::arg("eye"), py::arg("centre"),
                  py::arg("up") = physics::Vec3::UnitX());

  py::class_<RetinaFrame>(m, "RetinaFrame",
                          "One look: image (H x W uint8 view, 255 = target), visibility, "
                          "centroid (normalised x, y in [-1, 1]), depth (m).")
      .def(py::init<>())
      .def_property_readonly("image",
                             [](py::object self) {
                               auto& f = self.cast<RetinaFrame&>();
                               return py::array_t<std::uint8_t>(
                                   {std::size_t(f.image.height), std::size_t(f.image.width)},
                                   {std::size_t(f.image.width), std::size_t(1)},
                                   f.image.data.data(), self);
                             })
      .def_property_readonly("visibility", [](const RetinaFrame& f) { return f.visibility; })
      .def_property_readonly("seen", &RetinaFrame::seen)
      .def_readonly("pixel_count", &RetinaFrame::pixel_count)
      .def_readonly("centroid_pixels", &RetinaFrame::centroid_pixels)
      .def_readonly("centroid", &RetinaFrame::centroid)
      .def_readonly("depth", &RetinaFrame::depth)
      .def_property_readonly("location", &RetinaFrame::location,
                             "(x, y, z): x, y normalised, z in m; None when not seen");

  py::class_<Retina>(m, "Retina", "A pinhole camera that rasterises the target (no GPU).")
      .def(py::init([](const RetinaSpec& s) { return Retina::create(s); }),
           py::arg("spec") = RetinaSpec{})
      .def_property_readonly("spec", &Retina::spec)
      .def_property_readonly("focal_length", &Retina::focal_length)
      .def("project", &Retina::project, py::arg("world_point"))
      .def("to_camera", &Retina::to_camera, py::arg("world_point"))
      .def("normalise", &Retina::normalise, py::arg("pixels"))
      .def(
          "look",
          [](const Retina& r, const scene::Target& t, const physics::Pose& pose, RetinaFrame* out) {
            RetinaFrame local;
            RetinaFrame& f = out ? *out : local;
            r.look(t.surface(), pose, f);
            return f;
          },
          py::arg("target"), py::arg("pose"), py::arg("frame") = nullptr,
          "Looks at a target at a body pose; fills and returns `frame` (a copy when not given).")
      .def(
          "look_at_body",
          [](const Retina& r, const scene::Target& t, const physics::BodyStates& s,
             physics::BodyId body) {
            RetinaFrame f;
            r.look(t.surface(), s.pose_of(body.index), f);
            return f;
          },
          py::arg("target"), py::arg("states"), py::arg("body"),
          "Looks at a target body, its pose (and so the depth) from the world's body states.");
}

}  // namespace graspling::python
