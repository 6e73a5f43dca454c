// graspling.physics in Python: descriptions, ids, batched states as NumPy views, the World.
#include "common.hpp"

#include "graspling/backends.hpp"
#include "graspling/physics/world.hpp"

namespace graspling::python {

using namespace physics;

template <class Tag>
void expose_id(py::module_& m, const char* name) {
  py::class_<Id<Tag>>(m, name, "A value handle: slot index plus generation.")
      .def(py::init<>())
      .def_readonly("index", &Id<Tag>::index)
      .def_readonly("generation", &Id<Tag>::generation)
      .def_property_readonly("is_null", &Id<Tag>::is_null)
      .def(py::self == py::self)
      .def("__hash__", [](const Id<Tag>& id) { return std::hash<Id<Tag>>{}(id); })
      .def("__repr__", [name](const Id<Tag>& id) {
        return std::string(name) + "(index=" + std::to_string(id.index) +
               ", generation=" + std::to_string(id.generation) + ")";
      });
}

void expose_physics(py::module_& m) {
  expose_id<BodyTag>(m, "BodyId");
  expose_id<JointTag>(m, "JointId");
  expose_id<SpringTag>(m, "SpringId");

  py::class_<Pose>(m, "Pose", "A rigid transform: position (m) and orientation (w, x, y, z).")
      .def(py::init<>())
      .def(py::init([](const Vec3& p, const Eigen::Vector4d& q) {
             return Pose{p, quat_from_array(q)};
           }),
           py::arg("position"), py::arg("orientation") = Eigen::Vector4d(1, 0, 0, 0))
      .def_readwrite("position", &Pose::position)
      .def_property(
          "orientation", [](const Pose& p) { return quat_to_array(p.orientation); },
          [](Pose& p, const Eigen::Vector4d& q) { p.orientation = quat_from_array(q); })
      .def("transform_point", &Pose::transform_point)
      .def("__mul__", [](const Pose& a, const Pose& b) { return a * b; })
      .def("inverse", &Pose::inverse);

  py::class_<Box>(m, "Box")
      .def(py::init<Vec3>(), py::arg("half_extents"))
      .def_readwrite("half_extents", &Box::half_extents);
  py::class_<Sphere>(m, "Sphere")
      .def(py::init<double>(), py::arg("radius"))
      .def_readwrite("radius", &Sphere::radius);
  py::class_<Capsule>(m, "Capsule", "Along the body's x axis.")
      .def(py::init<double, double>(), py::arg("radius"), py::arg("length"))
      .def_readwrite("radius", &Capsule::radius)
      .def_readwrite("length", &Capsule::length);
  py::class_<Cylinder>(m, "Cylinder", "Along the body's x axis.")
      .def(py::init<double, double>(), py::arg("radius"), py::arg("length"))
      .def_readwrite("radius", &Cylinder::radius)
      .def_readwrite("length", &Cylinder::length);
  py::class_<ConvexHull>(m, "ConvexHull")
      .def(py::init<std::vector<Vec3>>(), py::arg("points"))
      .def_readwrite("points", &ConvexHull::points);

  py::enum_<MotionType>(m, "MotionType")
      .value("dynamic", MotionType::dynamic)
      .value("kinematic", MotionType::kinematic)
      .value("fixed", MotionType::fixed);

  py::class_<BodyDesc>(m, "BodyDesc", "Everything needed to create one rigid body.")
      .def(py::init<>())
      .def_readwrite("name", &BodyDesc::name)
      .def_readwrite("shape", &BodyDesc::shape)
      .def_readwrite("motion", &BodyDesc::motion)
      .def_readwrite("mass", &BodyDesc::mass)
      .def_readwrite("inertia", &BodyDesc::inertia)
      .def_readwrite("pose", &BodyDesc::pose)
      .def_readwrite("linear_velocity", &BodyDesc::linear_velocity)
      .def_readwrite("angular_velocity", &BodyDesc::angular_velocity)
      .def_readwrite("friction", &BodyDesc::friction)
      .def_readwrite("restitution", &BodyDesc::restitution)
      .def_readwrite("collision_group", &BodyDesc::collision_group)
      .def_readwrite("collision_mask", &BodyDesc::collision_mask)
      .def_readwrite("linear_damping", &BodyDesc::linear_damping)
      .def_readwrite("angular_damping", &BodyDesc::angular_damping);

  py::class_<HingeDesc>(m, "HingeDesc", "A revolute joint about the frames' z axis.")
      .def(py::init<>())
      .def_readwrite("name", &HingeDesc::name)
      .def_readwrite("parent", &HingeDesc::parent)
      .def_readwrite("child", &HingeDesc::child)
      .def_readwrite("frame_in_parent", &HingeDesc::frame_in_parent)
      .def_readwrite("frame_in_child", &HingeDesc::frame_in_child)
      .def_readwrite("limited", &HingeDesc::limited)
      .def_readwrite("lower", &HingeDesc::lower)
      .def_readwrite("upper", &HingeDesc::upper)
      .def_readwrite("collide_connected", &HingeDesc::collide_connected);

  py::class_<FixedJointDesc>(m, "FixedJointDesc")
      .def(py::init<>())
      .def_readwrite("name", &FixedJointDesc::name)
      .def_readwrite("parent", &FixedJointDesc::parent)
      .def_readwrite("child", &FixedJointDesc::child)
      .def_readwrite("frame_in_parent", &FixedJointDesc::frame_in_parent)
      .def_readwrite("frame_in_child", &FixedJointDesc::frame_in_child);

  py::class_<SpringDesc>(m, "SpringDesc",
                         "A 6-DOF spring-damper, at rest when the frames coincide.")
      .def(py::init<>())
      .def_readwrite("name", &SpringDesc::name)
      .def_readwrite("a", &SpringDesc::a)
      .def_readwrite("b", &SpringDesc::b)
      .def_readwrite("frame_in_a", &SpringDesc::frame_in_a)
      .def_readwrite("frame_in_b", &SpringDesc::frame_in_b)
      .def_readwrite("linear_stiffness", &SpringDesc::linear_stiffness)
      .def_readwrite("linear_damping", &SpringDesc::linear_damping)
      .def_readwrite("angular_stiffness", &SpringDesc::angular_stiffness)
      .def_readwrite("angular_damping", &SpringDesc::angular_damping)
      .def_readwrite("lock_rotation", &SpringDesc::lock_rotation);

  with_fields(py::class_<WorldConfig>(m, "WorldConfig", "Engine-independent settings of a world."))
      .def(py::init<>())
      .def_readwrite("gravity", &WorldConfig::gravity)
      .def_readwrite("max_contacts_per_pair", &WorldConfig::max_contacts_per_pair)
      .def_readwrite("max_linear_speed", &WorldConfig::max_linear_speed)
      .def_readwrite("max_angular_speed", &WorldConfig::max_angular_speed);

  py::class_<Capabilities>(m, "Capabilities")
      .def_readonly("convex_hull", &Capabilities::convex_hull)
      .def_readonly("native_cylinder", &Capabilities::native_cylinder)
      .def_readonly("kinematic_bodies", &Capabilities::kinematic_bodies)
      .def_readonly("motion_type_switch", &Capabilities::motion_type_switch)
      .def_readonly("angular_springs", &Capabilities::angular_springs)
      .def_readonly("implicit_springs", &Capabilities::implicit_springs)
      .def_readonly("parallel_worlds", &Capabilities::parallel_worlds)
      .def_readonly("contact_friction_force", &Capabilities::contact_friction_force)
      .def_readonly("deterministic", &Capabilities::deterministic)
      .def_readonly("precision", &Capabilities::precision);

  // The readouts' arrays are zero-copy views. A view keeps its readout alive, and a read that
  // would change the readout's size (and so reallocate its storage) is refused while a view
  // of it lives: a view never reads freed memory.
  constexpr const char* kViewRule =
      " The arrays are zero-copy views onto C++ memory, refreshed in place by each read into "
      "this object; a view keeps the object alive. While a view lives, a read that would change "
      "the number of slots (after bodies or joints were added) raises BufferError rather than "
      "reallocate under it: drop the views (del) or read into a new object. np.array(view) "
      "copies.";
  py::class_<JointStates>(
      m, "JointStates",
      (std::string("Joint angles (rad) and rates (rad/s) per joint slot.") + kViewRule).c_str())
      .def(py::init<>())
      .def("__len__", [](const JointStates& s) { return s.angle.size(); })
      .def_property_readonly("angle",
                             [](py::object self) {
                               auto& s = self.cast<JointStates&>();
                               return tracked_view(s.angle, self, &s);
                             })
      .def_property_readonly("velocity", [](py::object self) {
        auto& s = self.cast<JointStates&>();
        return tracked_view(s.velocity, self, &s);
      });

  py::class_<BodyStates>(
      m, "BodyStates",
      (std::string("Body poses and velocities per body slot (n x 3, n x 4).") + kViewRule).c_str())
      .def(py::init<>())
      .def("__len__", &BodyStates::size)
      .def_property_readonly("position",
                             [](py::object self) {
                               auto& s = self.cast<BodyStates&>();
                               return tracked_view(s.position, self, &s, 3);
                             })
      .def_property_readonly("orientation",
                             [](py::object self) {
                               auto& s = self.cast<BodyStates&>();
                               return tracked_view(s.orientation, self, &s, 4);
                             })
      .def_property_readonly("linear_velocity",
                             [](py::object self) {
                               auto& s = self.cast<BodyStates&>();
                               return tracked_view(s.linear_velocity, self, &s, 3);
                             })
      .def_property_readonly("angular_velocity", [](py::object self) {
        auto& s = self.cast<BodyStates&>();
        return tracked_view(s.angular_velocity, self, &s, 3);
      });

  py::class_<Contact>(
      m, "Contact",
      "One contact point. normal points from body_b to body_a (the force b exerts on a).")
      .def_readonly("body_a", &Contact::body_a)
      .def_readonly("body_b", &Contact::body_b)
      .def_readonly("position", &Contact::position)
      .def_readonly("normal", &Contact::normal)
      .def_readonly("depth", &Contact::depth)
      .def_readonly("normal_force", &Contact::normal_force)
      .def_readonly("friction_force", &Contact::friction_force)
      .def_readonly("tangential_velocity", &Contact::tangential_velocity);

  py::class_<StepStatus>(m, "StepStatus")
      .def_property_readonly("ok", &StepStatus::ok)
      .def_property_readonly("code",
                             [](const StepStatus& s) { return std::string(to_string(s.code)); })
      .def_readonly("body", &StepStatus::body)
      .def("__bool__", &StepStatus::ok);

  py::class_<World>(m, "World",
                    "A physics world on one backend; create with graspling.create_world.")
      .def_property_readonly("backend",
                             [](const World& w) { return std::string(w.backend_name()); })
      .def_property_readonly("capabilities", &World::capabilities)
      .def_property_readonly("config", &World::config)
      .def_property_readonly("serial", &World::serial,
                             "A number naming this world, unique in the process.")
      .def("add_body", &World::add_body, py::arg("desc"))
      .def("add_hinge", &World::add_hinge, py::arg("desc"))
      .def("add_fixed_joint", &World::add_fixed_joint, py::arg("desc"))
      .def("add_spring", &World::add_spring, py::arg("desc"))
      .def("remove_body", &World::remove_body)
      .def("remove_joint", &World::remove_joint)
      .def("remove_spring", &World::remove_spring)
      .def("is_valid", py::overload_cast<BodyId>(&World::is_valid, py::const_))
      .def("is_valid", py::overload_cast<JointId>(&World::is_valid, py::const_))
      .def("set_body_pose", &World::set_body_pose)
      .def("set_body_velocity", &World::set_body_velocity, py::arg("body"), py::arg("linear"),
           py::arg("angular"))
      .def(
          "set_body_states",
          [](World& w, const std::vector<BodyId>& bodies, const std::vector<Pose>& poses,
             const std::vector<Vec3>& linear, const std::vector<Vec3>& angular) {
            w.set_body_states(bodies, poses, linear, angular);
          },
          py::arg("bodies"), py::arg("poses"), py::arg("linear"), py::arg("angular"),
          "Sets several bodies' poses and velocities (m/s, rad/s; one pose and two 3-vectors "
          "per body, e.g. (n, 3) arrays) as set_body_pose then set_body_velocity for each, in "
          "order. Every id and value is checked first: a refused call moves nothing.")
      .def("apply_force", &World::apply_force, py::arg("body"), py::arg("force"), py::arg("point"))
      .def("set_body_motion", &World::set_body_motion)
      .def("set_pair_collision", &World::set_pair_collision)
      .def(
          "set_joint_torques",
          [](World& w, py::array_t<double, py::array::c_style | py::array::forcecast> t) {
            w.set_joint_torques(std::span<const double>(t.data(), std::size_t(t.size())));
          },
          py::arg("torques"),
          "One finite torque (N m) per joint slot (ConfigError for a wrong size, NaN or inf).")
      .def("step", &World::step, py::call_guard<py::gil_scoped_release>(),
           "Advances one time step; returns a StepStatus (a blow-up is a status, not an "
           "exception). Raises ConcurrentUseError only when another thread is using this "
           "world: a World is used by one thread at a time.")
      .def(
          "step_n",
          [](World& w, int n) {
            const World::Claim claim(w, "step_n");  // the whole loop, not each step
            StepStatus s;
            for (int i = 0; i < n && s.ok(); ++i) s = w.step();
            return s;
          },
          py::arg("n"), py::call_guard<py::gil_scoped_release>(),
          "Advances n steps (stopping at the first failing one).")
      .def(
          "read_joint_states",
          [](const World& w, JointStates& out) {
            const std::size_t n = w.joint_slot_count();
            if ((out.angle.size() != n || out.velocity.size() != n) && has_live_views(&out))
              throw py::buffer_error(
                  "read_joint_states: this JointStates has live NumPy views and would change "
                  "from " +
                  std::to_string(out.angle.size()) + " to " + std::to_string(n) +
                  " joint slots, which reallocates their memory; drop the views (del) or read "
                  "into a new JointStates");
            w.read_joint_states(out);
          },
          py::arg("out"), "Refills `out` in place (BufferError: see JointStates).")
      .def("read_joint_states",
           [](const World& w) {
             JointStates s;
             w.read_joint_states(s);
             return s;
           })
      .def(
          "read_body_states",
          [](const World& w, BodyStates& out) {
            const std::size_t n = w.body_slot_count();
            if ((out.position.size() != 3 * n || out.orientation.size() != 4 * n ||
                 out.linear_velocity.size() != 3 * n || out.angular_velocity.size() != 3 * n) &&
                has_live_views(&out))
              throw py::buffer_error(
                  "read_body_states: this BodyStates has live NumPy views and would change from " +
                  std::to_string(out.size()) + " to " + std::to_string(n) +
                  " body slots, which reallocates their memory; drop the views (del) or read "
                  "into a new BodyStates");
            w.read_body_states(out);
          },
          py::arg("out"), "Refills `out` in place (BufferError: see BodyStates).")
      .def("read_body_states",
           [](const World& w) {
             BodyStates s;
             w.read_body_states(s);
             return s;
           })
      .def("read_contacts",
           [](const World& w) {
             std::vector<Contact> c;
             w.read_contacts(c);
             return c;
           })
      .def_property_readonly("body_count", &World::body_count)
      .def_property_readonly("body_slot_count", &World::body_slot_count)
      .def_property_readonly("joint_slot_count", &World::joint_slot_count)
      .def_property_readonly("step_count", &World::step_count)
      .def_property_readonly("engine_time", &World::engine_time,
                             "s of wall clock inside the backend's step so far")
      .def_property_readonly("time", &World::time)
      .def("body_name", &World::body_name)
      .def(
          "state_hash", [](const World& w) { return state_hash(w); },
          "64-bit hash of every body's and joint's state, to the last bit.");

  m.def(
      "create_world",
      [](const std::string& backend, const WorldConfig& config) {
        return default_registry().create(backend, config);
      },
      py::arg("backend") = std::string("bullet"), py::arg("config") = WorldConfig{},
      "A new world on the named backend (BackendError lists the available ones).");
}

}  // namespace graspling::python
