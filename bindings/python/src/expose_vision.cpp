// graspling.vision in Python: the retina (camera spec, frame with the image as a NumPy view).
#include "common.hpp"

#include "graspling/physics/state.hpp"
#include "graspling/scene/target.hpp"
#include "graspling/vision/retina.hpp"

namespace graspling::python {

using namespace vision;

void expose_vision(py::module_& m) {
  py::enum_<Visibility>(m, "Visibility", "Whether, and why not, the retina sees a target.")
      .value("seen", Visibility::seen, "the whole projection is inside the image")
      .value("outside_fov", Visibility::outside_fov, "no pixel of it falls in the image")
      .value("partly_outside", Visibility::partly_outside,
             "it crosses the image border: its centroid would be biased")
      .value("behind", Visibility::behind,
             "part of it is behind the camera or nearer than RetinaSpec.near")
      .value("too_small", Visibility::too_small, "its projection covers no pixel centre");

  py::class_<RetinaSpec>(m, "RetinaSpec",
                         "The fixed camera above the arm: position (m), orientation (w, x, y, z; "
                         "camera x right, y down, z optical axis), fov (rad), size (px).")
      .def(py::init<>())
      .def_readwrite("position", &RetinaSpec::position, "m, world: the camera centre, shape (3,)")
      .def_property(
          "orientation", [](const RetinaSpec& s) { return quat_to_array(s.orientation); },
          [](RetinaSpec& s, const Eigen::Vector4d& q) { s.orientation = quat_from_array(q); },
          "unit quaternion (w, x, y, z), shape (4,): the camera-to-world rotation; normalised "
          "when set")
      .def_readwrite("horizontal_fov", &RetinaSpec::horizontal_fov,
                     "rad: the field of view across the image width")
      .def_readwrite("width", &RetinaSpec::width, "pixels")
      .def_readwrite("height", &RetinaSpec::height,
                     "pixels; square pixels, so the vertical fov follows")
      .def_readwrite("near", &RetinaSpec::near,
                     "m: any part of the target closer (or behind) is not seen")
      .def_static("looking_at", &RetinaSpec::looking_at, py::arg("eye"), py::arg("centre"),
                  py::arg("up") = physics::Vec3::UnitX(),
                  "A camera at `eye` looking at `centre` (m, world, shape (3,) each), with "
                  "world `up` towards the top of the image.");

  py::class_<RetinaFrame>(m, "RetinaFrame",
                          "One look: image (H x W uint8 view, 255 = target), visibility, "
                          "centroid (normalised x, y in [-1, 1]), depth (m).")
      .def(py::init<>())
      .def_property_readonly(
          "image",
          [](py::object self) {
            auto& f = self.cast<RetinaFrame&>();
            return py::array_t<std::uint8_t>(
                {std::size_t(f.image.height), std::size_t(f.image.width)},
                {std::size_t(f.image.width), std::size_t(1)}, f.image.data.data(), self);
          },
          "uint8, shape (height, width): 255 where the target covers a pixel centre, else 0 (a "
          "view: copy to keep)")
      .def_property_readonly(
          "visibility", [](const RetinaFrame& f) { return f.visibility; },
          "whether, and why not, the target was seen")
      .def_property_readonly("seen", &RetinaFrame::seen,
                             "whether the whole projection is inside the image")
      .def_readonly("pixel_count", &RetinaFrame::pixel_count, "count of covered pixels")
      .def_readonly("centroid_pixels", &RetinaFrame::centroid_pixels,
                    "pixels (u, v) from the top-left corner, shape (2,)")
      .def_readonly("centroid", &RetinaFrame::centroid, "normalised (x, y) in [-1, 1], shape (2,)")
      .def_readonly("depth", &RetinaFrame::depth,
                    "m along the optical axis to the target's centre (filled even if unseen)")
      .def_property_readonly("location", &RetinaFrame::location,
                             "(x, y, z): x, y normalised, z in m; None when not seen");

  py::class_<Retina>(m, "Retina", "A pinhole camera that rasterises the target (no GPU).")
      .def(py::init([](const RetinaSpec& s) { return Retina::create(s); }),
           py::arg("spec") = RetinaSpec{}, "Validates the spec (ConfigError naming the field).")
      .def_property_readonly("spec", &Retina::spec, "the camera's description")
      .def_property_readonly("focal_length", &Retina::focal_length, "pixels")
      .def("project", &Retina::project, py::arg("world_point"),
           "Where a world point (m, shape (3,)) projects: pixels (u, v) from the top-left "
           "corner, shape (2,); None when nearer than `near` or behind (it may fall outside "
           "the image).")
      .def("to_camera", &Retina::to_camera, py::arg("world_point"),
           "A world point (m, shape (3,)) in the camera frame (m).")
      .def("normalise", &Retina::normalise, py::arg("pixels"),
           "Pixels (u, v), shape (2,), to the normalised retinal (x, y): -1 and +1 at the "
           "image's edges.")
      .def(
          "look",
          [](const Retina& r, const scene::Target& t, const physics::Pose& pose,
             const py::typing::Optional<RetinaFrame>& frame) {
            RetinaFrame local;
            RetinaFrame& f = frame.is_none() ? local : *frame.cast<RetinaFrame*>();
            r.look(t.surface(), pose, f);
            return f;
          },
          py::arg("target"), py::arg("pose"), py::arg("frame") = py::none(),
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
