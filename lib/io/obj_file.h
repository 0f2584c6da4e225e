#pragma once
// Wavefront OBJ: the fold steps curvefold-fold writes (v, vt = flat pattern
// position, vn, f v/vt/vn) and any triangle mesh the renderer is given.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace cf::io {

struct ObjMesh {
  Eigen::MatrixX3d V;   ///< #V by 3 positions
  Eigen::MatrixX2d UV;  ///< #T by 2 texture coordinates (vt); 0 rows when absent
  Eigen::MatrixX3d N;   ///< #N by 3 normals (vn); 0 rows when absent
  Eigen::MatrixX3i F;   ///< #F by 3 triangles, indices into V (CCW)
  Eigen::MatrixX3i FT;  ///< #F by 3 indices into UV, or 0 rows when absent
  Eigen::MatrixX3i FN;  ///< #F by 3 indices into N, or 0 rows when absent
  /// Comment lines written after "# " at the top (step, angle, ...).
  std::vector<std::string> comments;
};

/// Reads v, vt, vn and f (polygons fan-triangulated; negative indices resolved).
/// Throws cf::Error "FILE: what (line N)" for malformed or non-finite numbers,
/// indices out of range, and a file with no faces.
ObjMesh read_obj(const std::filesystem::path& path);
/// read_obj() on text already in memory; `name` is the file named in errors.
ObjMesh parse_obj(const std::string& text, const std::string& name);

/// OBJ text, numbers in shortest round-trip form (equal meshes, equal bytes).
/// Faces are written f v/vt/vn with whatever of FT/FN is present.
std::string obj_text(const ObjMesh& mesh);

/// Writes obj_text(mesh) atomically.
void write_obj(const std::filesystem::path& path, const ObjMesh& mesh);

}  // namespace cf::io
