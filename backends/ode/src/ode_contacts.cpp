// Collision filtering, contact joints and the contact readout.

#include <algorithm>
#include <array>
#include <cmath>

#include "ode_settings.hpp"
#include "ode_world.hpp"

namespace graspling::ode {

using physics::MotionType;

namespace {
/// Turn (rad) of a probe, see add_probe_points: small, so a probe's deepening (angle times
/// the shape's size) stays well below the contact's own depth errors, yet 1 um over 1 mm,
/// the MPR tolerance of ODE's libccd colliders.
constexpr double kProbeAngle = 0.001;

/// Radius of curvature (m) of a geom's surface where it touches along `normal`: a capsule's
/// radius, a cylinder's when it lies across the normal; 0 for flat faces, edges, vertices.
double rounded_radius(dGeomID g, const Vec3& normal) {
  dReal radius, length;
  if (dGeomGetClass(g) == dCapsuleClass) {
    dGeomCapsuleGetParams(g, &radius, &length);
    return radius;
  }
  if (dGeomGetClass(g) == dCylinderClass) {
    const dReal* R = dGeomGetRotation(g);
    if (std::abs(R[2] * normal.x() + R[6] * normal.y() + R[10] * normal.z()) > 0.5) return 0;
    dGeomCylinderGetParams(g, &radius, &length);
    return radius;
  }
  return 0;
}
}  // namespace

std::uint64_t OdeWorld::pair_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(a) << 32) | b;
}

void OdeWorld::add_connection(std::uint32_t a, std::uint32_t b, int delta) {
  const std::uint64_t key = pair_key(a, b);
  PairFilter& f = pair_filters_[key];
  f.connections += delta;
  if (!f.user_disabled && f.connections <= 0) pair_filters_.erase(key);
}

void OdeWorld::do_set_pair_collision(std::uint32_t a, std::uint32_t b, bool enabled) {
  const std::uint64_t key = pair_key(a, b);
  if (!enabled) {
    pair_filters_[key].user_disabled = true;
    return;
  }
  auto it = pair_filters_.find(key);
  if (it == pair_filters_.end()) return;
  it->second.user_disabled = false;
  if (it->second.connections <= 0) pair_filters_.erase(it);
}

void OdeWorld::erase_pair_filters_of(std::uint32_t slot) {
  std::erase_if(pair_filters_, [slot](const auto& kv) {
    return std::uint32_t(kv.first >> 32) == slot || std::uint32_t(kv.first) == slot;
  });
}

void OdeWorld::near_callback(void* data, dGeomID o1, dGeomID o2) {
  static_cast<OdeWorld*>(data)->collide_pair(o1, o2);
}

void OdeWorld::collide_pair(dGeomID o1, dGeomID o2) {
  const auto sa = std::uint32_t(reinterpret_cast<std::uintptr_t>(dGeomGetData(o1)));
  const auto sb = std::uint32_t(reinterpret_cast<std::uintptr_t>(dGeomGetData(o2)));
  const Body& A = bodies_[sa];
  const Body& B = bodies_[sb];
  // Only a dynamic body can be pushed: kinematic/static pairs make no contact.
  if (A.motion != MotionType::dynamic && B.motion != MotionType::dynamic) return;
  if (!((A.group & B.mask) && (B.group & A.mask))) return;
  if (!pair_filters_.empty() && pair_filters_.count(pair_key(sa, sb))) return;

  int n = dCollide(o1, o2, int(geoms_scratch_.size()), geoms_scratch_.data(), sizeof(dContactGeom));
  if (n <= 0) return;
  if (n == 1 && geoms_scratch_.size() > 1 && (A.probe || B.probe) &&
      dGeomGetClass(o1) != dSphereClass && dGeomGetClass(o2) != dSphereClass)
    n = add_probe_points(o1, o2, A, B);

  const double mu = std::sqrt(A.friction * B.friction);
  const double bounce = std::max(A.restitution, B.restitution);
  const double h = config().time_step;
  const Vec3& g = config().gravity;
  // Velocity a body's point would have after this step without contacts: a body at rest
  // on a slope "wants" to slide downhill although its velocity is still zero.
  auto predicted = [&](const Body& body, const Vec3& p) {
    if (!body.body) return Vec3(Vec3::Zero());
    dVector3 v;
    dBodyGetPointVel(body.body, p.x(), p.y(), p.z(), v);
    Vec3 out = to_vec(v);
    if (body.motion == MotionType::dynamic)
      out += h * (g + to_vec(dBodyGetForce(body.body)) / body.mass);
    return out;
  };

  for (int i = 0; i < n; ++i) {
    const dContactGeom& cg = geoms_scratch_[std::size_t(i)];
    dContact c{};
    c.geom = cg;
    // Friction pyramid scaled by the normal force, two directions, soft contact.
    c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
    c.surface.mu = mu;
    c.surface.soft_erp = contact_erp_;
    c.surface.soft_cfm = contact_cfm_;
    if (bounce > 0) {
      c.surface.mode |= dContactBounce;
      c.surface.bounce = bounce;
      c.surface.bounce_vel = settings::kBounceVelocity;
    }
    const Vec3 p = to_vec(cg.pos), normal = to_vec(cg.normal);
    // A pyramid's two directions hold up to sqrt(2) mu N along their diagonal; aligning the
    // first with the (predicted) slip makes sliding friction exactly mu N, as a cone would.
    Vec3 slip = predicted(A, p) - predicted(B, p);
    slip -= slip.dot(normal) * normal;
    const double s = slip.norm();
    if (s > 1e-9) {
      slip /= s;
      c.surface.mode |= dContactFDir1;
      c.fdir1[0] = slip.x();
      c.fdir1[1] = slip.y();
      c.fdir1[2] = slip.z();
    }
    pending_.push_back(c);
    ContactRecord r;
    r.a = sa;
    r.b = sb;
    r.a_is_node0 = A.body != nullptr;  // dJointAttach swaps a null body1 to second place
    r.feedback = std::uint32_t(contacts_.size());
    r.position = p;
    r.normal = normal;
    r.depth = cg.depth;
    contacts_.push_back(r);
  }
}

// ODE's libccd colliders (hull-box, hull-hull, cylinder-cylinder, capsule-cylinder, ...) and
// its capsule-box collider return one point even for shapes resting face to face or side by
// side, and a body on one point rocks for ever (a hull box resting on the ground jittered at
// 7 mm/s and 0.2 rad/s). As Bullet does for its hulls, such a pair is probed: a twin of one
// geom, turned by kProbeAngle at the contact point about eight axes across the normal
// (every 45 degrees), is collided again. Each probe's point is moved back along the normal by
// as much as the turn moved it, its depth corrected likewise, and kept if it still penetrates,
// faces the same way and is no duplicate; of these the deepest and then the most spread out
// are kept, up to the pair's cap. A genuine point contact (crossed cylinders) gains nothing.
int OdeWorld::add_probe_points(dGeomID o1, dGeomID o2, const Body& A, const Body& B) {
  const bool turn_first = A.probe != nullptr;
  dGeomID twin = turn_first ? A.probe : B.probe;
  dGeomID turned = turn_first ? o1 : o2;
  const dContactGeom base = geoms_scratch_[0];
  const Vec3 P = to_vec(base.pos), N = to_vec(base.normal);
  const Vec3 t1 = N.unitOrthogonal(), t2 = N.cross(t1);
  // A rounded surface turned about the contact point would touch beside it (by its radius
  // times the angle, enough to roll a resting capsule): turn about its centre of curvature
  // instead, a radius inside the capsule or the lying cylinder (o1 is on the +N side).
  Vec3 pivot = P;
  for (const auto& [geom, side] : {std::pair{o1, 1.0}, std::pair{o2, -1.0}}) {
    const double radius = rounded_radius(geom, N);
    if (radius > 0) {
      pivot = P + side * radius * N;
      break;
    }
  }
  const Vec3 origin = to_vec(dGeomGetPosition(turned));
  const dReal* r = dGeomGetRotation(turned);
  Mat3 R;
  R << r[0], r[1], r[2], r[4], r[5], r[6], r[8], r[9], r[10];
  // Points closer than a tenth of the smaller shape's size are the same point.
  dReal box1[6], box2[6];
  dGeomGetAABB(o1, box1);
  dGeomGetAABB(o2, box2);
  auto size = [](const dReal* b) { return std::max({b[1] - b[0], b[3] - b[2], b[5] - b[4]}); };
  const double tol = 0.1 * std::min(size(box1), size(box2));

  constexpr int kProbes = 8;
  std::array<Vec3, kProbes + 1> pos;
  std::array<double, kProbes + 1> depth;
  pos[0] = P;
  depth[0] = base.depth;
  int found = 1;
  for (int k = 0; k < kProbes; ++k) {
    const double phi = k * (2 * M_PI / kProbes);
    const Vec3 axis = std::cos(phi) * t1 + std::sin(phi) * t2;
    const Mat3 turn = Eigen::AngleAxisd(kProbeAngle, axis).toRotationMatrix();
    const Vec3 p = pivot + turn * (origin - pivot);
    dMatrix3 Rt;
    to_ode(Mat3(turn * R), Rt);
    dGeomSetPosition(twin, p.x(), p.y(), p.z());
    dGeomSetRotation(twin, Rt);
    dContactGeom probe;
    const int m = turn_first ? dCollide(twin, o2, 1, &probe, sizeof(dContactGeom))
                             : dCollide(o1, twin, 1, &probe, sizeof(dContactGeom));
    if (m < 1) continue;
    // The turn moved the touching material point by `moved`; along the normal that deepened
    // (or eased) the probe, across it it is second order for a vertex but first order (r
    // times the angle) for a rounded end, so only the normal part is undone.
    const Vec3 turned_point = to_vec(probe.pos);
    const Vec3 moved = turned_point - (pivot + turn.transpose() * (turned_point - pivot));
    const double along = moved.dot(N);
    const Vec3 q = turned_point - along * N;
    const double d = probe.depth + (turn_first ? along : -along);
    const Vec3 normal = (turn_first ? turn.transpose() : turn) * to_vec(probe.normal);
    if (d <= 0 || normal.dot(N) < 0.9) continue;
    bool duplicate = false;
    for (int i = 0; i < found && !duplicate; ++i) duplicate = (pos[i] - q).norm() < tol;
    if (duplicate) continue;
    pos[found] = q;
    depth[found] = d;
    ++found;
  }

  // Keep the deepest, then each time the point farthest from those kept.
  const int cap = std::min(found, int(geoms_scratch_.size()));
  std::array<bool, kProbes + 1> taken{};
  int first = 0;
  for (int i = 1; i < found; ++i)
    if (depth[i] > depth[first]) first = i;
  std::array<int, kProbes + 1> order;
  order[0] = first;
  taken[first] = true;
  for (int n = 1; n < cap; ++n) {
    int best = -1;
    double best_dist = -1;
    for (int i = 0; i < found; ++i) {
      if (taken[i]) continue;
      double dmin = 1e300;
      for (int j = 0; j < n; ++j) dmin = std::min(dmin, (pos[i] - pos[order[j]]).norm());
      if (dmin > best_dist) best_dist = dmin, best = i;
    }
    order[n] = best;
    taken[best] = true;
  }
  for (int n = 0; n < cap; ++n) {
    dContactGeom& g = geoms_scratch_[std::size_t(n)];
    g = base;
    const Vec3& q = pos[order[n]];
    g.pos[0] = q.x();
    g.pos[1] = q.y();
    g.pos[2] = q.z();
    g.depth = depth[order[n]];
  }
  return cap;
}

void OdeWorld::collide() {
  dSpaceCollide(space_, this, &OdeWorld::near_callback);
  // The feedback array is sized once the step's contacts are known, so the pointers handed
  // to ODE stay valid through the step (its capacity is reused from step to step).
  feedback_.resize(pending_.size());
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    dJointID j = dJointCreateContact(world_, contact_group_, &pending_[i]);
    dJointAttach(j, bodies_[contacts_[i].a].body, bodies_[contacts_[i].b].body);
    dJointSetFeedback(j, &feedback_[i]);
  }
}

void OdeWorld::do_read_contacts(std::vector<physics::Contact>& out) const {
  out.reserve(out.size() + contacts_.size());
  for (const ContactRecord& r : contacts_) {
    physics::Contact c;
    c.body_a = body_at(r.a);
    c.body_b = body_at(r.b);
    c.position = r.position;
    // ODE's contact normal points into o1 (a): the direction in which b pushes a.
    c.normal = r.normal;
    c.depth = std::max(0.0, r.depth);
    // f1 is the force on ODE's body1 of the joint; when a is static that body is b.
    const Vec3 f1 = to_vec(feedback_[r.feedback].f1);
    const Vec3 on_a = r.a_is_node0 ? f1 : Vec3(-f1);
    const double fn = on_a.dot(r.normal);
    c.normal_force = std::max(0.0, fn);
    c.friction_force = on_a - fn * r.normal;
    Vec3 v = point_velocity(r.a, r.position) - point_velocity(r.b, r.position);
    c.tangential_velocity = v - v.dot(r.normal) * r.normal;
    out.push_back(c);
  }
}

}  // namespace graspling::ode
