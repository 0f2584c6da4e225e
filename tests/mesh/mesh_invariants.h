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

/// The smallest of sharpest_drawn_angle_at() over the mesh (180 if none).
double sharpest_input_angle(const CreaseMesh& mesh);

}  // namespace cf::mesh::testing
