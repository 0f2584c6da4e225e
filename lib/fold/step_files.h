#pragma once
// What curvefold-fold writes for each step besides report.json: one OBJ per
// step (step_NNN.obj) and the whole sequence as FOLD frames (folded.fold).
// None holds a timing, so equal runs give equal bytes.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "fold/fold_mesh.h"
#include "io/fold_document.h"
#include "io/obj_file.h"

namespace cf::fold {
/// "step_012.obj" (at least three digits).
std::string step_file_name(int step);

/// "step 12, 12°": the frame title and OBJ header of a step.
std::string step_title(int step, double angle_deg);

/// #V by 3 unit vertex normals: area-weighted face normals of X summed per vertex.
Eigen::MatrixX3d vertex_normals(const Eigen::MatrixX3i& F, const Eigen::MatrixX3d& X);

/// The OBJ of a step: v = X (vertex i is mesh.fold vertex i), vt = flat
/// position in mm, vn = vertex_normals, f v/vt/vn with the same indices.
io::ObjMesh step_obj(const FoldMesh& mesh, const Eigen::MatrixX3d& X, int step, double angle_deg);

/// folded.fold: mesh.fold's crease pattern as the key frame, then one
/// file_frames entry per step (3-D vertices_coords, frame_classes
/// ["foldedForm"], frame_parent 0, frame_inherit true, title step_title).
io::FoldDocument folded_document(const FoldMesh& mesh, const std::vector<Eigen::MatrixX3d>& frames,
                                 const std::vector<double>& angles_deg);

}  // namespace cf::fold
