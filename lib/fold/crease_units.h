#pragma once
// The rigid units of curved folding (seed §2.2.1): the two faces across each
// driven crease edge are posed at the current fold angle about that edge and
// move as one rigid body. Each unit is one edge's pair and nothing more, so
// the free triangles between two nearby creases stay separate prisms coupled
// elastically: a narrow strip between creases bends and twists instead of
// being frozen into one rigid piece. Only driving creases are paired; every
// other M/V crease is a spring (a soft hinge between two units) whose angle
// settles where the sheet lets it.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "fold/fold_mesh.h"
#include "primo/rigid_motion.h"

namespace cf::fold {

/// A driven (M/V) crease edge and how its angle is imposed.
struct DrivenCrease {
  int edge = -1;          ///< mesh.fold edge index
  int p = -1, q = -1;     ///< its vertices, p→q in face_a's CCW order
  int face_a = -1;        ///< face left of p→q
  int face_b = -1;        ///< face right of p→q
  double target_deg = 0;  ///< signed target (valley +, mountain −)
  /// true: face_a and face_b form one rigid unit posed at ±θ/2 about p→q;
  /// false: a face was already in another pair (two creases on one
  /// triangle), so the angle is a stiff soft hinge between two units.
  bool rigid = true;
  /// true: the schedule drives this crease (a rigid pair, or a stiff hinge
  /// when its faces were taken); false: a spring toward its scheduled angle.
  bool driving = true;
  int line = -1;  ///< index into crease_lines(mesh)
};

struct CreaseUnits {
  Eigen::VectorXi face_unit;  ///< #F unit ids in [0, num_units)
  int num_units = 0;
  std::vector<DrivenCrease> creases;            ///< every driven crease, by edge index
  std::vector<std::array<int, 2>> free_hinges;  ///< faces (a, b) across each U edge
  /// One unit per edge-connected piece of the sheet, fixed to remove that
  /// piece's rigid null space: the free face nearest the piece's area centroid
  /// (a paired face only when the piece has no free face), lowest index on ties.
  std::vector<int> anchor_units;
  std::vector<int> anchor_faces;
  int rigid_pairs = 0, soft_hinges = 0;
  int springs = 0;  ///< M/V creases that are not driving
};

/// Pairs each driving crease's faces greedily in edge order. driving: #E
/// flags (only M/V edges matter), empty for every M/V edge; line_of_edge: #E
/// crease line index (-1 elsewhere), empty when unknown; pair_driving false:
/// no pairs at all, every crease is a hinge between single-face units.
CreaseUnits crease_units(const FoldMesh& mesh, const std::vector<bool>& driving = {},
                         const std::vector<int>& line_of_edge = {}, bool pair_driving = true);

/// Poses of crease.face_a and crease.face_b inside their unit at signed fold
/// angle `angle_deg`: rotations by +θ/2 (face_a) and −θ/2 (face_b) about the
/// crease line p→q of the rest mesh, so a valley (+) lifts both faces toward
/// the front normal +z and a mountain (−) lowers them.
std::array<primo::RigidMotion, 2> crease_face_poses(const FoldMesh& mesh, const DrivenCrease& crease,
                                                    double angle_deg);

}  // namespace cf::fold
