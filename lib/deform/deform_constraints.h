#pragma once
// The constraints file of curvefold-deform: which faces stay where they are
// (fixed regions) and which are moved rigidly to a given place (handles).
//
//   { "fixed":   [ REGION, ... ],
//     "handles": [ REGION + "transform": { "rotate": { "axis": [x,y,z], "angle_deg": a,
//                                                      "center": [x,y,z] },
//                                          "translate": [x,y,z] }, ... ],
//     "substeps": n }
//   REGION = any of "vertices": [i, ...], "faces": [i, ...],
//            "box": { "min": [x,y,z], "max": [x,y,z] }   (a region is their union)
//
// A face belongs to a region when all three of its vertices are listed in
// "vertices", when it is listed in "faces", or when its centroid lies in the
// closed "box". A handle's transform rotates about the axis through "center"
// (default the origin), then translates; both parts are optional.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "deform/triangle_mesh_file.h"
#include "primo/rigid_motion.h"

namespace cf::deform {

struct ConstraintRegion {
  std::vector<int> vertices;  ///< faces with all vertices listed belong
  std::vector<int> faces;     ///< faces listed belong
  struct Box {
    Eigen::Vector3d min, max;
  };
  std::vector<Box> boxes;  ///< faces with centroid inside belong (0 or 1 box from JSON)
  std::string where;       ///< JSON path of the region, for errors ("handles[1]")
};

struct HandleTransform {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   ///< rotation axis (non-zero)
  double angle_deg = 0;                              ///< right-handed about axis, degrees
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< a point on the axis
  Eigen::Vector3d translate = Eigen::Vector3d::Zero();

  /// The part `fraction` in [0, 1] of the way: rotation by fraction·angle,
  /// then fraction·translate. fraction 1 is the whole transform.
  primo::RigidMotion motion(double fraction = 1) const;
};

struct ConstraintHandle {
  ConstraintRegion region;
  HandleTransform transform;
};

struct DeformConstraints {
  std::vector<ConstraintRegion> fixed;
  std::vector<ConstraintHandle> handles;
  /// Handles are moved to their transforms in this many equal steps, each
  /// solved from the last, so large motions are followed robustly; >= 1.
  int substeps = 1;
  std::string file;  ///< the file they came from, for errors
};

/// Parses constraints JSON; `name` is the file named in errors. Throws
/// cf::Error "NAME: what (JSON path)" for malformed JSON, wrong types, unknown
/// keys, non-finite numbers, negative indices, a zero axis, an empty region.
DeformConstraints parse_deform_constraints(const std::string& text, const std::string& name);

/// Reads and parses a constraints file.
DeformConstraints read_deform_constraints(const std::filesystem::path& path);

/// Role of each face under the constraints.
struct FaceRoles {
  static constexpr int kFree = -1, kFixed = -2;
  /// #F: kFree, kFixed or the index of the handle the face belongs to.
  std::vector<int> role;
  int fixed_faces = 0, handle_faces = 0;
};

/// Maps the regions onto the mesh's faces. Throws cf::Error naming the
/// constraints file and item for indices out of range, a region that selects
/// no face, and a handle overlapping a fixed region or another handle.
FaceRoles face_roles(const DeformConstraints& constraints, const TriangleMesh& mesh);

}  // namespace cf::deform
