#pragma once
// The one validator of indexed triangle meshes, for every stage that takes
// one from a file (curvefold-deform's input, the PriMo solver's rest mesh).

#include <Eigen/Core>
#include <string>

namespace cf::io {

/// Checks V (#V by 3) and F (#F by 3, indices into V): at least one face,
/// finite coordinates, indices in range, no degenerate face (repeated vertex
/// or zero area relative to its longest edge), every edge in at most two
/// faces running it opposite ways, every vertex a single fan of faces.
/// Throws cf::Error(name, what, "face 3" / "vertex 7" / "edge 0-1, faces 2, 5").
void check_triangle_mesh(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const std::string& name);

}  // namespace cf::io
