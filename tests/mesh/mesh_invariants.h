#pragma once
// Checks every property mesh.fold promises of a mesh made from a pattern, as
// GoogleTest failures naming the pattern. Shared by the synthetic, patterns/
// and corpus tests.

#include <string>
#include <vector>

#include "mesh/crease_mesh.h"
#include "pattern/crease_pattern.h"

namespace cf::mesh::testing {

/// Asserts the invariants of `mesh` made from `pattern` with `options`.
/// `name` labels failures.
void expect_mesh_invariants(const pattern::CreasePattern& pattern, const MeshOptions& options,
                            const CreaseMesh& mesh, const std::string& name);

/// Per vertex, the smallest angle (degrees) between two drawn edges (edges
/// with a source) meeting there: the sharpest angle the input makes at it;
/// 180 where fewer than two drawn edges meet.
std::vector<double> sharpest_drawn_angle_at(const CreaseMesh& mesh);

/// The interior angle (degrees) of triangle f at its corner k, and its
/// smallest one.
double corner_angle_deg(const CreaseMesh& mesh, int f, int k);
double smallest_angle_deg(const CreaseMesh& mesh, int f);

/// The local angle rule: a triangle's smallest angle is at least the bound,
/// or, where one of its corners lies in a drawn wedge sharper than the bound
/// (between two consecutive drawn or boundary edges at a vertex), at least
/// that wedge's angle, so that only the triangle filling the wedge is that
/// sharp, and no sharper.
struct LocalAngleCheck {
  int violations = 0;            ///< triangles sharper than their local bound, away from crease splits
  int violations_at_splits = 0;  ///< the same around the vertices inserted after refinement
  double worst = 180;            ///< smallest angle of a violation away from splits (degrees)
  double worst_bound = 180;      ///< its local bound
  std::string worst_where;
};
LocalAngleCheck local_angle_check(const CreaseMesh& mesh, double bound_deg);

/// The smallest of sharpest_drawn_angle_at() over the mesh (180 if none).
double sharpest_input_angle(const CreaseMesh& mesh);

}  // namespace cf::mesh::testing
