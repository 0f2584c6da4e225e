#pragma once
// curvefold-deform's one entry point: PriMo shape editing of a triangle mesh
// under fixed regions and rigid handles, or the robustness demo (scramble
// every free prism, then recover the shape).

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <vector>

#include "deform/deform_constraints.h"
#include "deform/triangle_mesh_file.h"
#include "primo/primo_solver.h"

namespace cf::deform {

struct DeformOptions {
  /// Prism height, iterations per solve, tolerance, threads (see primo::PrimoOptions).
  primo::PrimoOptions solver;
  /// Handle sub-steps; 0 takes the constraints' "substeps" (default 1).
  int substeps = 0;
  /// When set, the robustness demo with this seed: handles are placed at
  /// their full transform, every other non-fixed prism is scrambled
  /// (scrambled_motions), then one solve recovers the shape.
  std::optional<std::uint64_t> scramble_seed;
};

/// One solve() of the edit: a handle sub-step, or the scramble recovery.
struct DeformSolve {
  double fraction = 1;  ///< how far along their transforms the handles were
  primo::SolveStats stats;
};

struct DeformResult {
  /// #V by 3 deformed positions in the input's vertex order. A vertex whose
  /// faces are all fixed, or all in one handle, is placed exactly by that
  /// constraint (the solver's average of equal corners may round); a vertex
  /// in no face keeps its input position.
  Eigen::MatrixX3d V;
  std::vector<DeformSolve> solves;
  FaceRoles roles;
  double prism_half_height = 0;  ///< in mesh units
  double bbox_diagonal = 0;      ///< of the input mesh
  double setup_s = 0;            ///< building the solver (pattern, symbolic analysis)
  /// Scramble only: max |output − input| over vertices after the best rigid
  /// alignment of the output onto the input, and without it, in mesh units.
  double max_deviation_aligned = 0, max_deviation = 0;
};

/// Runs the edit. Throws cf::Error for constraints that do not fit the mesh
/// (face_roles) and for a solve that turns non-finite.
DeformResult deformed_shape(const TriangleMesh& mesh, const DeformConstraints& constraints,
                            const DeformOptions& options);

}  // namespace cf::deform
