#pragma once
// What curvefold-fold writes besides report.json: one OBJ per step
// (step_NNN.obj), the whole sequence as FOLD frames (folded.fold), and the
// exact solver state of the last finished step (state.json) that --resume
// needs to continue as if never stopped. None holds a timing, so equal runs
// give equal bytes.

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "fold/crease_mesh_input.h"
#include "fold/rigid_motion.h"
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
io::ObjMesh step_obj(const CreaseMesh& mesh, const Eigen::MatrixX3d& X, int step, double angle_deg);

/// folded.fold: mesh.fold's crease pattern as the key frame, then one
/// file_frames entry per step (3-D vertices_coords, frame_classes
/// ["foldedForm"], frame_parent 0, frame_inherit true, title step_title).
io::FoldDocument folded_document(const CreaseMesh& mesh, const std::vector<Eigen::MatrixX3d>& frames,
                                 const std::vector<double>& angles_deg);

/// The state after a finished step, enough to continue exactly.
struct FoldState {
  int step = 0;
  std::string input_hash;    ///< input_hash() of mesh.fold's bytes
  std::string options_json;  ///< options_json() of the run
  std::vector<RigidMotion> motions;  ///< per unit
  std::vector<RigidMotion> previous_motions;  ///< per unit at step − 1 (empty at step 0)
};

/// 64-bit FNV-1a of the bytes, as 16 hex digits: identifies the input of a run.
std::string input_hash(const std::string& bytes);

/// state.json text; numbers as C99 hex floats, exact to the bit.
std::string state_text(const FoldState& state);
/// Reads state_text; throws cf::Error naming `name` when malformed.
FoldState parse_state(const std::string& text, const std::string& name);

}  // namespace cf::fold
