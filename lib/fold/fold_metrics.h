#pragma once
// The figures every fold step reports (DESIGN "Curved folding"), measured on
// the mesh as written (the averaged vertex positions), not on the solver's
// internal prisms: crease-angle error, edge strain and the prism gap.

#include <Eigen/Core>
#include <vector>

#include "fold/crease_lines.h"
#include "fold/crease_units.h"
#include "fold/fold_mesh.h"

namespace cf::fold {

struct StepFigures {
  double crease_error_max_deg = 0,
         crease_error_mean_deg = 0;        ///< |measured − target| over driven creases
  double strain_max = 0, strain_mean = 0;  ///< |l/l0 − 1| over every mesh edge
  int strain_max_edge = -1;                ///< mesh.fold edge index of strain_max
  /// max |l − l0| / max(l0, mean l0): strain with edges shorter than the mean
  /// measured against the mean length, so that a micro-edge of a drawn
  /// cluster (a few µm, its ends averaged prism corners) cannot dominate it.
  /// What a fold's divergence check uses.
  double guard_strain_max = 0;
  int guard_strain_max_edge = -1;
  double gap_max = 0;  ///< max distance between two prisms' copies of a shared edge end / edge length
  /// Origami Simulator's "average vertex error": per vertex the mean |l/l0 − 1|
  /// of its edges, averaged over vertices (a fraction, not %).
  double vertex_error_mean = 0;
  std::vector<double> crease_angle_deg;  ///< measured signed angle of each units.creases entry
};

/// One crease line's fold angles at one step (degrees, signed: valley +).
struct LineFigures {
  double scheduled_deg = 0;  ///< its scheduled angle (of its longest edge)
  double mean_deg = 0;       ///< length-weighted mean of the measured angle over its edges
  double min_deg = 0, max_deg = 0;
  double within_1deg = 0;  ///< share of its length whose angle is within 1° of its schedule, [0, 1]
  /// Driving lines under the mean hold: how far its hinges aimed beyond the
  /// schedule in the step's last solve, degrees (FoldOptions::drive_mean),
  /// and whether the hold backed off for stretch (FoldOptions::hold_strain).
  double hold_offset_deg = 0;
  bool hold_backed_off = false;
};

/// Signed fold angle in degrees at the edge p→q between face a (holding p→q
/// counter-clockwise, third vertex ra) and face b (third vertex rb), from
/// positions X (#V by 3): 0 flat, positive when the faces turn toward their
/// front normal (valley), negative for a mountain, in (−180, 180].
double fold_angle_deg(const Eigen::MatrixX3d& X, int p, int q, int ra, int rb);

/// Figures of one state. X: #V by 3 written positions; corners: the solver's
/// face_corners() (#F*3 by 3); target_deg: the current signed angle of each
/// entry of units.creases.
StepFigures step_figures(const FoldMesh& mesh, const CreaseUnits& units, const Eigen::MatrixX3d& X,
                         const Eigen::MatrixX3d& corners, const std::vector<double>& target_deg);

/// Per crease line, from StepFigures::crease_angle_deg and the schedule of
/// each units.creases entry.
std::vector<LineFigures> line_figures(const FoldMesh& mesh, const CreaseUnits& units,
                                      const std::vector<CreaseLine>& lines,
                                      const std::vector<double>& measured_deg,
                                      const std::vector<double>& scheduled_deg);

/// The vertex of face f that is neither p nor q.
int third_vertex(const Eigen::MatrixX3i& F, int f, int p, int q);

}  // namespace cf::fold
