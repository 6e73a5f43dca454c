// graspling.physics in Python: descriptions, ids, batched states as NumPy views, the World.
#include "common.hpp"

#include "graspling/backends.hpp"
#include "graspling/physics/world.hpp"

namespace graspling::python {

using namespace physics;

template <class Tag>
void expose_id(py::module_& m, const char* name) {
  py::class_<Id<Tag>>(m, name, "A value handle: slot index plus generation.")
      .def(py::init<>(), "The null id.")
      .def_readonly("index", &Id<Tag>::index,
                    "count: the slot in the world (0xffffffff: the null id)")
      .def_readonly("generation", &Id<Tag>::generation,
                    "count: which occupant of the slot; an id of a removed object is stale")
      .def_property_readonly("is_null", &Id<Tag>::is_null,
                             "whether this is the null id, which names nothing")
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
           py::arg("position"), py::arg("orientation") = Eigen::Vector4d(1, 0, 0, 0),
           "position m, shape (3,); orientation a quaternion (w, x, y, z), shape (4,), "
           "normalised.")
      .def_readwrite("position", &Pose::position,
                     "m: the frame's origin in its parent frame, shape (3,)")
      .def_property(
          "orientation", [](const Pose& p) { return quat_to_array(p.orientation); },
          [](Pose& p, const Eigen::Vector4d& q) { p.orientation = quat_from_array(q); },
          "unit quaternion (w, x, y, z), shape (4,): how the frame is turned in its parent; "
          "normalised when set")
      .def("transform_point", &Pose::transform_point,
           "A point given in this frame (m, shape (3,)) in the parent frame.")
      .def(
          "__mul__", [](const Pose& a, const Pose& b) { return a * b; },
          "Composition: a * b is frame b (given in a) expressed in a's parent.")
      .def("inverse", &Pose::inverse,
           "The inverse transform (the parent frame expressed in this frame).");

  py::class_<Box>(m, "Box", "An axis-aligned box centred on the body origin.")
      .def(py::init<Vec3>(), py::arg("half_extents"), "half_extents m, shape (3,).")
      .def_readwrite("half_extents", &Box::half_extents,
                     "m, body frame: half the side lengths along x, y, z, shape (3,)");
  py::class_<Sphere>(m, "Sphere", "A sphere centred on the body origin.")
      .def(py::init<double>(), py::arg("radius"), "radius m.")
      .def_readwrite("radius", &Sphere::radius, "m");
  py::class_<Capsule>(m, "Capsule",
                      "A capsule along the body's x axis: a cylinder with hemispherical caps.")
      .def(py::init<double, double>(), py::arg("radius"), py::arg("length"))
      .def_readwrite("radius", &Capsule::radius, "m: of the cylinder and its caps")
      .def_readwrite("length", &Capsule::length, "m: between the cap centres, along x");
  py::class_<Cylinder>(m, "Cylinder", "A solid cylinder along the body's x axis.")
      .def(py::init<double, double>(), py::arg("radius"), py::arg("length"))
      .def_readwrite("radius", &Cylinder::radius, "m")
      .def_readwrite("length", &Cylinder::length, "m: in total, along x");
  py::class_<ConvexHull>(
      m, "ConvexHull",
      "The convex hull of points in the body frame; their centroid of volume "
      "should be the body origin for the inertia to be about the centre of mass.")
      .def(py::init<std::vector<Vec3>>(), py::arg("points"),
           "points m, body frame, each shape (3,).")
      .def_readwrite("points", &ConvexHull::points, "m, body frame: the points, each shape (3,)");

  py::enum_<MotionType>(m, "MotionType", "How a body moves.")
      .value("dynamic", MotionType::dynamic, "integrates forces")
      .value("kinematic", MotionType::kinematic,
             "moves only by the velocity set on it; pushes dynamic bodies without being pushed")
      .value("fixed", MotionType::fixed, "static: never moves");

  py::class_<BodyDesc>(m, "BodyDesc", "Everything needed to create one rigid body.")
      .def(py::init<>())
      .def_readwrite("name", &BodyDesc::name, "for messages and debugging only")
      .def_readwrite("shape", &BodyDesc::shape,
                     "the collision shape: Box, Sphere, Capsule, Cylinder or ConvexHull")
      .def_readwrite("motion", &BodyDesc::motion, "dynamic, kinematic or fixed")
      .def_readwrite("mass", &BodyDesc::mass, "kg; ignored for kinematic and static bodies")
      .def_readwrite("inertia", &BodyDesc::inertia,
                     "kg m^2, body frame, about the centre of mass, shape (3, 3); None: computed "
                     "from the shape and the mass (solid, uniform density)")
      .def_readwrite("pose", &BodyDesc::pose, "the body frame's initial pose in the world")
      .def_readwrite("linear_velocity", &BodyDesc::linear_velocity,
                     "m/s, world frame: the initial velocity, shape (3,)")
      .def_readwrite("angular_velocity", &BodyDesc::angular_velocity,
                     "rad/s, world frame: the initial velocity, shape (3,)")
      .def_readwrite("friction", &BodyDesc::friction,
                     "Coulomb coefficient; a pair uses the square root of the product")
      .def_readwrite("restitution", &BodyDesc::restitution,
                     "0 (plastic) .. 1 (elastic); a pair uses the larger")
      .def_readwrite("collision_group", &BodyDesc::collision_group,
                     "bit mask: two bodies collide when (a.group & b.mask) and (b.group & a.mask)")
      .def_readwrite("collision_mask", &BodyDesc::collision_mask,
                     "bit mask: the groups this body collides with (see collision_group)")
      .def_readwrite("linear_damping", &BodyDesc::linear_damping,
                     "1/s (0: none): free linear velocity decays as exp(-rate t)")
      .def_readwrite("angular_damping", &BodyDesc::angular_damping,
                     "1/s (0: none): free angular velocity decays as exp(-rate t)");

  py::class_<HingeDesc>(m, "HingeDesc", "A revolute joint about the frames' z axis.")
      .def(py::init<>())
      .def_readwrite("name", &HingeDesc::name, "for messages and debugging only")
      .def_readwrite("parent", &HingeDesc::parent, "the parent body")
      .def_readwrite("child", &HingeDesc::child, "the child body")
      .def_readwrite("frame_in_parent", &HingeDesc::frame_in_parent,
                     "the joint frame in the parent's body frame; its z axis is the hinge axis")
      .def_readwrite(
          "frame_in_child", &HingeDesc::frame_in_child,
          "the joint frame in the child's body frame; the angle is 0 when the two frames coincide")
      .def_readwrite("limited", &HingeDesc::limited,
                     "whether the angle is kept within [lower, upper]")
      .def_readwrite("lower", &HingeDesc::lower, "rad: the lowest angle when limited")
      .def_readwrite("upper", &HingeDesc::upper, "rad: the highest angle when limited")
      .def_readwrite("collide_connected", &HingeDesc::collide_connected,
                     "whether parent and child may collide with each other");

  py::class_<FixedJointDesc>(
      m, "FixedJointDesc",
      "Welds two bodies together in the relative pose given by the two frames.")
      .def(py::init<>())
      .def_readwrite("name", &FixedJointDesc::name, "for messages and debugging only")
      .def_readwrite("parent", &FixedJointDesc::parent, "the parent body")
      .def_readwrite("child", &FixedJointDesc::child, "the child body")
      .def_readwrite("frame_in_parent", &FixedJointDesc::frame_in_parent,
                     "the joint frame in the parent's body frame")
      .def_readwrite(
          "frame_in_child", &FixedJointDesc::frame_in_child,
          "the joint frame in the child's body frame; welded to coincide with frame_in_parent");

  py::class_<SpringDesc>(m, "SpringDesc",
                         "A 6-DOF spring-damper, at rest when the frames coincide.")
      .def(py::init<>())
      .def_readwrite("name", &SpringDesc::name, "for messages and debugging only")
      .def_readwrite("a", &SpringDesc::a,
                     "the first body; the spring's axes are those of frame_in_a")
      .def_readwrite("b", &SpringDesc::b, "the second body")
      .def_readwrite("frame_in_a", &SpringDesc::frame_in_a,
                     "the spring frame in a's body frame; its axes are the spring's")
      .def_readwrite(
          "frame_in_b", &SpringDesc::frame_in_b,
          "the spring frame in b's body frame; at rest when it coincides with frame_in_a")
      .def_readwrite("linear_stiffness", &SpringDesc::linear_stiffness, "N/m per axis, shape (3,)")
      .def_readwrite("linear_damping", &SpringDesc::linear_damping, "N s/m per axis, shape (3,)")
      .def_readwrite("angular_stiffness", &SpringDesc::angular_stiffness,
                     "N m/rad per axis (small-angle rotation), shape (3,); 0 leaves the axis free")
      .def_readwrite("angular_damping", &SpringDesc::angular_damping,
                     "N m s/rad per axis, shape (3,)")
      .def_readwrite(
          "lock_rotation", &SpringDesc::lock_rotation,
          "whether b's rotation relative to a is locked (a hard constraint) instead of sprung");

  with_fields(py::class_<WorldConfig>(m, "WorldConfig", "Engine-independent settings of a world."))
      .def(py::init<>())
      .def_readwrite("gravity", &WorldConfig::gravity,
                     "m/s^2, world frame, shape (3,); |g| at most 981")
      .def_readwrite("max_contacts_per_pair", &WorldConfig::max_contacts_per_pair,
                     "count: the most contact points kept per colliding body pair")
      .def_readwrite("max_linear_speed", &WorldConfig::max_linear_speed,
                     "m/s: a body faster than this after a step is a runaway (StepStatus)")
      .def_readwrite("max_angular_speed", &WorldConfig::max_angular_speed,
                     "rad/s: a body faster than this after a step is a runaway (StepStatus)");

  py::class_<Capabilities>(m, "Capabilities",
                           "What a backend supports; a request needing what it lacks raises "
                           "UnsupportedError.")
      .def_readonly("convex_hull", &Capabilities::convex_hull,
                    "whether ConvexHull shapes collide as hulls")
      .def_readonly("native_cylinder", &Capabilities::native_cylinder,
                    "whether cylinders collide as true cylinders (not hull approximations)")
      .def_readonly("kinematic_bodies", &Capabilities::kinematic_bodies,
                    "whether MotionType.kinematic bodies are supported")
      .def_readonly("motion_type_switch", &Capabilities::motion_type_switch,
                    "whether World.set_body_motion works after creation")
      .def_readonly("angular_springs", &Capabilities::angular_springs,
                    "whether SpringDesc's angular stiffness and damping work")
      .def_readonly("implicit_springs", &Capabilities::implicit_springs,
                    "whether springs are integrated implicitly (stable far above the explicit "
                    "bound k < m (2/dt)^2); explicit backends need small steps for stiff pads")
      .def_readonly("parallel_worlds", &Capabilities::parallel_worlds,
                    "whether worlds on different threads step at the same time (False: their steps "
                    "take turns under a process-wide lock)")
      .def_readonly("contact_friction_force", &Capabilities::contact_friction_force,
                    "whether Contact.friction_force is filled")
      .def_readonly("deterministic", &Capabilities::deterministic,
                    "whether the same inputs give bit-identical results on the same build")
      .def_readonly("precision", &Capabilities::precision,
                    "'double' or 'single': the engine's scalar type");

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
      .def(
          "__len__", [](const JointStates& s) { return s.angle.size(); },
          "The number of joint slots.")
      .def_property_readonly(
          "angle",
          [](py::object self) {
            auto& s = self.cast<JointStates&>();
            return tracked_view(s.angle, self, &s);
          },
          "rad, child relative to parent about the hinge axis, shape (joint slots,); fixed joints "
          "and dead slots read 0")
      .def_property_readonly(
          "velocity",
          [](py::object self) {
            auto& s = self.cast<JointStates&>();
            return tracked_view(s.velocity, self, &s);
          },
          "rad/s, shape (joint slots,)");

  py::class_<BodyStates>(
      m, "BodyStates",
      (std::string("Body poses and velocities per body slot (n x 3, n x 4).") + kViewRule).c_str())
      .def(py::init<>())
      .def("__len__", &BodyStates::size, "The number of body slots.")
      .def_property_readonly(
          "position",
          [](py::object self) {
            auto& s = self.cast<BodyStates&>();
            return tracked_view(s.position, self, &s, 3);
          },
          "m, world frame: the body origins, shape (body slots, 3)")
      .def_property_readonly(
          "orientation",
          [](py::object self) {
            auto& s = self.cast<BodyStates&>();
            return tracked_view(s.orientation, self, &s, 4);
          },
          "unit quaternions (w, x, y, z), shape (body slots, 4)")
      .def_property_readonly(
          "linear_velocity",
          [](py::object self) {
            auto& s = self.cast<BodyStates&>();
            return tracked_view(s.linear_velocity, self, &s, 3);
          },
          "m/s, world frame: of the body origins, shape (body slots, 3)")
      .def_property_readonly(
          "angular_velocity",
          [](py::object self) {
            auto& s = self.cast<BodyStates&>();
            return tracked_view(s.angular_velocity, self, &s, 3);
          },
          "rad/s, world frame, shape (body slots, 3)");

  py::class_<Contact>(
      m, "Contact",
      "One contact point. normal points from body_b to body_a (the force b exerts on a).")
      .def_readonly("body_a", &Contact::body_a, "the body the contact force acts on")
      .def_readonly("body_b", &Contact::body_b, "the body that exerts it")
      .def_readonly("position", &Contact::position,
                    "m, world frame: on the contact manifold, shape (3,)")
      .def_readonly("normal", &Contact::normal,
                    "unit vector from body_b towards body_a (the direction of b's normal force on "
                    "a), shape (3,)")
      .def_readonly("depth", &Contact::depth, "m: the penetration (>= 0)")
      .def_readonly(
          "normal_force", &Contact::normal_force,
          "N (>= 0): the normal force b exerts on a at this point, averaged over the last step")
      .def_readonly("friction_force", &Contact::friction_force,
                    "N, world frame: the tangential force b exerts on a, shape (3,); filled when "
                    "Capabilities.contact_friction_force")
      .def_readonly("tangential_velocity", &Contact::tangential_velocity,
                    "m/s, world frame: the slip velocity of a over b at position (its normal "
                    "component removed), shape (3,)");

  py::class_<StepStatus>(m, "StepStatus",
                         "The result of one step: trouble is reported here, not raised; true "
                         "when ok.")
      .def_property_readonly("ok", &StepStatus::ok, "whether the step went well")
      .def_property_readonly(
          "code", [](const StepStatus& s) { return std::string(to_string(s.code)); },
          "'ok', 'non-finite state (NaN or infinity)' (a position or velocity) or 'runaway "
          "velocity' (beyond WorldConfig's speed limits)")
      .def_readonly("body", &StepStatus::body, "the first offending body when not ok")
      .def("__bool__", &StepStatus::ok, "Whether the step went well.");

  py::class_<World>(m, "World",
                    "A physics world on one backend; create with graspling.create_world.")
      .def_property_readonly(
          "backend", [](const World& w) { return std::string(w.backend_name()); },
          "the registry name of the engine ('bullet', 'ode', ...)")
      .def_property_readonly("capabilities", &World::capabilities, "what the backend supports")
      .def_property_readonly("config", &World::config, "the settings the world was made with")
      .def_property_readonly("serial", &World::serial,
                             "A number naming this world, unique in the process.")
      .def("add_body", &World::add_body, py::arg("desc"),
           "Adds a body; ConfigError for a bad description, UnsupportedError for a shape or "
           "motion type the backend lacks.")
      .def("add_hinge", &World::add_hinge, py::arg("desc"), "Adds a hinge (revolute joint).")
      .def("add_fixed_joint", &World::add_fixed_joint, py::arg("desc"),
           "Adds a fixed joint, welding two bodies.")
      .def("add_spring", &World::add_spring, py::arg("desc"),
           "Adds a 6-DOF spring-damper between two bodies.")
      .def("remove_body", &World::remove_body,
           "Removes a body and every joint and spring attached to it.")
      .def("remove_joint", &World::remove_joint, "Removes a joint.")
      .def("remove_spring", &World::remove_spring, "Removes a spring.")
      .def("is_valid", py::overload_cast<BodyId>(&World::is_valid, py::const_),
           "Whether the id names a live body of this world.")
      .def("is_valid", py::overload_cast<JointId>(&World::is_valid, py::const_),
           "Whether the id names a live joint of this world.")
      .def("set_body_pose", &World::set_body_pose,
           "Teleports a body (no collision response on the way); its velocities are kept.")
      .def("set_body_velocity", &World::set_body_velocity, py::arg("body"), py::arg("linear"),
           py::arg("angular"),
           "Sets a body's linear (m/s) and angular (rad/s) velocity, world frame, shape (3,) "
           "each.")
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
      .def("apply_force", &World::apply_force, py::arg("body"), py::arg("force"), py::arg("point"),
           "Adds a force (N, world frame) at a point (m, world frame), shape (3,) each, for the "
           "next step only.")
      .def("set_body_motion", &World::set_body_motion,
           "Changes a body between dynamic and kinematic (needs Capabilities.motion_type_switch).")
      .def("set_pair_collision", &World::set_pair_collision,
           "Stops two bodies from colliding with each other (False) or allows it again (True).")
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
      .def(
          "read_joint_states",
          [](const World& w) {
            JointStates s;
            w.read_joint_states(s);
            return s;
          },
          "The joint angles and rates into a new JointStates, one entry per joint slot.")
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
      .def(
          "read_body_states",
          [](const World& w) {
            BodyStates s;
            w.read_body_states(s);
            return s;
          },
          "The body poses and velocities into a new BodyStates, one row per body slot.")
      .def(
          "read_contacts",
          [](const World& w) {
            std::vector<Contact> c;
            w.read_contacts(c);
            return c;
          },
          "Every contact point of the last step.")
      .def_property_readonly("body_count", &World::body_count, "count of live bodies")
      .def_property_readonly("body_slot_count", &World::body_slot_count,
                             "count of body slots, live and dead: the rows of BodyStates")
      .def_property_readonly("joint_slot_count", &World::joint_slot_count,
                             "count of joint slots: the length of JointStates and of the torques")
      .def_property_readonly("step_count", &World::step_count, "count of step() calls so far")
      .def_property_readonly("engine_time", &World::engine_time,
                             "s of wall clock inside the backend's step so far")
      .def_property_readonly("time", &World::time, "s simulated: step_count time steps")
      .def("body_name", &World::body_name, "The name a body was built with.")
      .def("body_shape", &World::body_shape, py::arg("body"),
           "The collision shape a body was built with, in its body frame.")
      .def("body_at", &World::body_at, py::arg("slot"),
           "The body living in a slot (a row of BodyStates), or a null id for a dead slot.")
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
