#pragma once
/// Targets: the objects presented to the hand. The default is the paper's horizontally
/// oriented cylinder (its axis along the body's x, which the presenter keeps horizontal);
/// any closed mesh file can be a target too. Units: metres, kilograms.

#include <filesystem>
#include <string>

#include "graspling/common/schema.hpp"
#include "graspling/physics/convex_hull.hpp"
#include "graspling/physics/descriptions.hpp"

namespace graspling::scene {

/// The default target: a solid cylinder along the body's local x axis.
struct CylinderTargetSpec {
  double radius = 0.03;  ///< m
  double length = 0.12;  ///< m, end to end
  double mass = 0.1;     ///< kg
};

template <class V>
void fields(V& v, schema::Tag<CylinderTargetSpec>) {
  v.field("radius", &CylinderTargetSpec::radius,
          {"m", schema::between(0.005, 0.2), "of the cylinder"});
  v.field("length", &CylinderTargetSpec::length,
          {"m", schema::between(0.01, 1.0), "of the cylinder, end to end"});
  v.field("mass", &CylinderTargetSpec::mass, {"kg", schema::above(0), "of the target"});
}

/// A target read from a mesh file; it collides as the convex hull of its vertices.
struct MeshTargetSpec {
  std::filesystem::path path;  ///< any format assimp reads (OBJ, STL, PLY, glTF, ...)
  double scale = 1.0;          ///< m per file unit (0.001 for a file in millimetres)
  double density = 500.0;      ///< kg/m^3; mass = density x the mesh's enclosed volume
  /// rad: roll, pitch, yaw about the file's fixed x, y, z axes (in that order), turning the
  /// mesh into the target's body frame. The sampler presents the body x axis across the open
  /// hand, as it does the cylinder's axis: turn the mesh so that the length the hand should
  /// wrap lies along x.
  physics::Vec3 orientation = physics::Vec3::Zero();
};

template <class V>
void fields(V& v, schema::Tag<MeshTargetSpec>) {
  v.field("path", &MeshTargetSpec::path,
          {"", {}, "the mesh file, any format assimp reads; in a config file, relative to it"});
  v.field("scale", &MeshTargetSpec::scale,
          {"m per file unit", schema::above(0), "0.001 for a file in millimetres"});
  v.field("density", &MeshTargetSpec::density,
          {"kg/m^3", schema::above(0), "the mass is this times the mesh's enclosed volume"});
  v.field("orientation", &MeshTargetSpec::orientation,
          {"rad", schema::between(-6.3, 6.3),
           "roll, pitch, yaw about the file's x, y, z: the body x axis lies across the hand"});
}

enum class TargetKind { cylinder, mesh };
inline constexpr schema::Choice<TargetKind> kTargetKinds[] = {{"cylinder", TargetKind::cylinder},
                                                              {"mesh", TargetKind::mesh}};

/// The immutable description of a target. `TargetSpec{}` is the paper's cylinder.
struct TargetSpec {
  TargetKind kind = TargetKind::cylinder;
  CylinderTargetSpec cylinder;
  MeshTargetSpec mesh;
  double friction = 1.0;       ///< Coulomb coefficient (the hand's is 1.0 too)
  double restitution = 0.0;    ///< 0 = plastic
  int cylinder_segments = 48;  ///< facets around the cylinder in the surface the retina sees
  std::string name = "target";
};

/// TargetSpec's config-file fields: its kind, the cylinder's sizes, the surface's friction,
/// and the mesh (used when kind is mesh).
template <class V>
void fields(V& v, schema::Tag<TargetSpec>) {
  v.choice("kind", &TargetSpec::kind, kTargetKinds,
           "the target: the cylinder below, or the mesh file of `mesh`");
  v.flatten("cylinder", &TargetSpec::cylinder);
  v.field("friction", &TargetSpec::friction,
          {"", schema::at_least(0), "Coulomb friction coefficient of the target's surface"});
  v.section("mesh", &TargetSpec::mesh, "the mesh target, when kind is \"mesh\"");
}

/// Checks every field; throws ConfigError naming it (e.g. "TargetSpec.cylinder.radius").
void validate(const TargetSpec& spec);

/// A created target: its collision shape and mass, and its surface for the retina, all in
/// the body frame (origin at the centre of mass of the collision shape).
class Target {
 public:
  /// Validates the spec and builds the shape; a bad mesh file throws MeshError.
  static Target create(const TargetSpec& spec = {});
  /// The paper's cylinder with the given dimensions (m, kg).
  static Target cylinder(double radius, double length, double mass);
  /// A mesh target read from `path` (scale m per unit, density kg/m^3).
  static Target from_mesh(const std::filesystem::path& path, double scale = 1.0,
                          double density = 500.0);

  const TargetSpec& spec() const { return spec_; }
  const physics::Shape& shape() const { return shape_; }
  double mass() const { return mass_; }      ///< kg
  double volume() const { return volume_; }  ///< m^3 of the solid the mass came from
  /// Inertia about the centre of mass, body frame (kg m^2), as the world computes it.
  const physics::Mat3& inertia() const { return inertia_; }
  /// The closed surface in the body frame (m): the tessellated cylinder, or the mesh as loaded.
  const physics::TriangleMesh& surface() const { return surface_; }
  /// Where the file's origin lies in the body frame (m); zero for the cylinder.
  const physics::Vec3& file_origin() const { return file_origin_; }
  /// Largest distance (m) of a surface point from the body origin.
  double bounding_radius() const { return bounding_radius_; }
  /// A capsule holding every surface point: the segment from -half length to +half length
  /// along the body's x axis (the largest |x| of a surface point, m) and its radius (the
  /// largest distance of a surface point from that axis, m). For the cylinder: half its
  /// length and its radius, much tighter than the bounding sphere for a long one.
  double capsule_half_length() const { return capsule_half_length_; }
  double capsule_radius() const { return capsule_radius_; }
  /// A dynamic body of this target at `pose` (the body origin at the centre of mass).
  physics::BodyDesc body_desc(const physics::Pose& pose) const;

 private:
  TargetSpec spec_;
  physics::Shape shape_;
  double mass_ = 0;
  double volume_ = 0;
  physics::Mat3 inertia_ = physics::Mat3::Zero();
  physics::TriangleMesh surface_;
  physics::Vec3 file_origin_ = physics::Vec3::Zero();
  double bounding_radius_ = 0;
  double capsule_half_length_ = 0;
  double capsule_radius_ = 0;
};

/// A closed triangulated cylinder along x (m), `segments` facets around, outward wound.
physics::TriangleMesh tessellate_cylinder(double radius, double length, int segments);

}  // namespace graspling::scene
