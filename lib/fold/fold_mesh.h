#pragma once
// mesh.fold as the folding stage sees it: the flat triangle mesh, and for each
// mesh edge what it does in the fold (driven crease, free hinge, boundary or a
// flat interior edge) with its signed target angle. Everything a fold run
// needs is checked here, before anything is written.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "io/fold_document.h"

namespace cf::fold {

/// What a mesh edge does in the fold.
enum class EdgeRole {
  kFlat,       ///< F, J, B inside the sheet, or a crease with one face: ordinary edge
  kBoundary,   ///< one face only (sheet outline, either side of a cut)
  kDriven,     ///< M or V with two faces: folded to its target step by step
  kFreeHinge,  ///< U with two faces: bends freely
};

struct FoldMesh {
  std::string name;        ///< the file it came from, for messages
  Eigen::MatrixX2d flat;   ///< #V by 2 flat positions, mm (mesh.fold vertices_coords)
  Eigen::MatrixX3d V;      ///< #V by 3 rest positions: flat with z = 0, mm
  Eigen::MatrixX3i F;      ///< #F by 3 counter-clockwise triangles
  Eigen::MatrixX2i E;      ///< #E by 2 mesh.fold edges_vertices (p, q)
  std::string assignment;  ///< #E letters B M V F U C J
  /// #E signed target fold angles in degrees (valley +, mountain −); 0 unless kDriven.
  Eigen::VectorXd target_deg;
  /// #E by 2: the face holding edge p→q in its CCW order (left of p→q) and the
  /// face holding q→p (right); -1 where there is none.
  Eigen::MatrixX2i edge_faces;
  std::vector<EdgeRole> role;  ///< #E
  io::FoldDocument source;     ///< the document as read (its key frame goes into folded.fold)

  int num_driven() const;
};

/// Checks and converts a mesh.fold document. Throws cf::Error "NAME: what (JSON
/// path)" when it has no triangles, a face is not a CCW triangle or is
/// degenerate, coordinates are not flat, a face edge is missing from
/// edges_vertices, an edge has more than two faces or none, a cut has faces on
/// both sides, a crease's angle sign contradicts its assignment, or it has no
/// mountain or valley crease at all, or only ones with a 0° target (nothing
/// to fold).
FoldMesh fold_mesh_from_document(const io::FoldDocument& doc, const std::string& name);

/// read_fold + fold_mesh_from_document.
FoldMesh read_fold_mesh(const std::filesystem::path& path);

}  // namespace cf::fold
