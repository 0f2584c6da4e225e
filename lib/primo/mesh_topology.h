#pragma once
// Rest-state geometry and adjacency of a triangle mesh for the PriMo prisms,
// read through OpenMesh (kept inside the .cpp): validation, vertex normals,
// face areas and the interior edges with the two faces that share each.

#include <Eigen/Core>
#include <vector>

namespace cf::primo {

/// An interior edge shared by two faces. v0 → v1 is the edge's direction in
/// face_a's counter-clockwise order (face_b runs it v1 → v0).
struct InteriorEdge {
  int face_a = -1, face_b = -1;
  int v0 = -1, v1 = -1;
};

struct MeshTopology {
  /// #V by 3 unit area-weighted vertex normals (zero for isolated vertices).
  Eigen::MatrixX3d vertex_normals;
  /// #F face areas.
  Eigen::VectorXd face_areas;
  /// Interior edges in OpenMesh's edge order (deterministic for a given F).
  std::vector<InteriorEdge> interior_edges;
  /// Mean length over all (interior and boundary) edges.
  double mean_edge_length = 0;
};

/// Validates and analyses V (#V by 3), F (#F by 3, CCW). Throws cf::Error
/// naming the face for out-of-range vertex ids, degenerate (zero-area) faces,
/// non-manifold edges, inconsistent orientation or non-manifold vertices.
MeshTopology mesh_topology(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);

}  // namespace cf::primo
