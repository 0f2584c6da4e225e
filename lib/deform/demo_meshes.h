#pragma once
// Generated meshes for the classic deformation demos (a bar to bend or twist,
// a plane, a cylinder, a sphere to scramble), so curvefold-deform's examples
// and tests need no download. Same options, same mesh, bit for bit.

#include <Eigen/Core>
#include <string>

#include "deform/triangle_mesh_file.h"

namespace cf::deform {

enum class DemoShape { kBar, kPlane, kCylinder, kSphere };

struct DemoMeshOptions {
  DemoShape shape = DemoShape::kBar;
  /// Extent in mesh units; a component <= 0 takes the shape's default.
  /// bar: box [0,x] × [-y/2,y/2] × [-z/2,z/2] (default 8 × 1 × 1);
  /// plane: [-x/2,x/2] × [-y/2,y/2] at z = 0 (default 4 × 4);
  /// cylinder: open tube of diameter x about the z axis, z in [0, z] (default 1, 4);
  /// sphere: diameter x about the origin (default 2).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  /// Segments per unit length, used where `segments` is 0 (default 4).
  double resolution = 4;
  /// Explicit segment counts, 0 = from resolution. bar: along x, y, z;
  /// plane: x, y; cylinder: around, along; sphere: around, rings (>= 2).
  Eigen::Vector3i segments = Eigen::Vector3i::Zero();
};

/// The demo mesh: closed (bar, sphere) or with boundary (plane, cylinder),
/// CCW outward (plane: +z), vertices in a fixed lattice order. Throws
/// cf::Error for sizes or segment counts out of range (over 4M faces).
TriangleMesh demo_mesh(const DemoMeshOptions& options);

/// "bar", "plane", "cylinder", "sphere"; throws cf::Error for anything else.
DemoShape demo_shape_named(const std::string& name);
/// The name demo_shape_named reads back.
std::string demo_shape_name(DemoShape shape);

}  // namespace cf::deform
