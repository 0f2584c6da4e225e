#pragma once
// Triangle meshes a user hands to curvefold-deform (OBJ, OFF, PLY: whatever
// OpenMesh reads) and the OBJ it writes back. Vertex order is kept from file
// to file, so a deformed mesh lines up with its input index for index.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace cf::deform {

struct TriangleMesh {
  Eigen::MatrixX3d V;  ///< #V by 3 positions, in file order
  Eigen::MatrixX3i F;  ///< #F by 3 triangles, indices into V, in file order (polygons fanned)
};

/// Reads a mesh (format from the extension), keeping the file's vertex order
/// and indices: polygons are fan-triangulated, nothing is merged, duplicated
/// or dropped. OBJ goes through io::read_obj (double precision); OFF, PLY,
/// STL and OM through OpenMesh's readers, which parse single precision. Then
/// checks the mesh with check_triangle_mesh.
/// Throws cf::Error "FILE: what (item)" for an unreadable file, an empty mesh
/// and every problem check_triangle_mesh names.
TriangleMesh read_triangle_mesh(const std::filesystem::path& path);

/// Checks what the PriMo solver needs: finite coordinates, indices in range,
/// no degenerate face (repeated vertex or zero area relative to its longest
/// edge), every edge in at most two faces with opposite orientations, and
/// every vertex a single fan of faces. `name` is the file named in errors.
void check_triangle_mesh(const TriangleMesh& mesh, const std::string& name);

/// OBJ text ("v" lines in V's order, then "f" lines), numbers in shortest
/// round-trip form so equal meshes give equal bytes. comments go on top.
std::string triangle_mesh_obj_text(const TriangleMesh& mesh, const std::vector<std::string>& comments = {});

/// Writes triangle_mesh_obj_text atomically.
void write_triangle_mesh_obj(const std::filesystem::path& path, const TriangleMesh& mesh,
                             const std::vector<std::string>& comments = {});

}  // namespace cf::deform
