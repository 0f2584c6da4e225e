// The mesh's discretisation error, measured where the exact answer is known:
// a single circular valley folded to 90° at a constant angle along it. That
// fold is an exact isometry: both sides become cones whose apex lies over
// the circle's centre (their rulings are the circle's radii, their
// developments the flat sheet), meeting at a planar circle of radius
// R cos(ρ/2), so a perfect mesh and solver would show no strain at all.
// The crease is driven (V), so the fold stage's schedule is this isometry.

#include <gtest/gtest.h>

#include <cmath>

#include "fold/fold_mesh.h"
#include "fold/fold_sequence.h"
#include "mesh/crease_mesh.h"

namespace cf::mesh {
namespace {

using pattern::Line;
using pattern::LineKind;

// A 200 x 120 mm sheet; the valley an arc of radius 100 mm about (-80, 60)
// from the bottom edge to the top, flattened to chords of sagitta 0.05 mm
// (the SVG reader's default for this size).
pattern::CreasePattern arc_pattern() {
  pattern::CreasePattern p;
  p.file = "arc";
  Line sheet;
  sheet.points = {{0, 0}, {200, 0}, {200, 120}, {0, 120}};
  sheet.closed = true;
  sheet.source = "sheet";
  p.lines.push_back(sheet);
  Line arc;
  const double r = 100, half = std::asin(60.0 / r), tol = 0.05;
  const int n = static_cast<int>(std::ceil(2 * half / (2 * std::acos(1 - tol / r))));
  for (int i = 0; i <= n; ++i) {
    const double t = -half + 2 * half * i / n;
    arc.points.emplace_back(-80 + r * std::cos(t), 60 + r * std::sin(t));
  }
  arc.kind = LineKind::Valley;
  arc.fold_angle_deg = 90;
  arc.source = "arc";
  p.lines.push_back(arc);
  return p;
}

// At the default mesh the folded arc stays within 0.1% strain. (Refining the
// mesh does not lower it further today: at half the size the fold stage's
// solve, not the mesh, sets the strain; see the mesh benchmark.)
TEST(ArcFold, DefaultMeshFoldsTheIsometricArcWithinATenthOfAPercent) {
  const CreaseMesh mesh = crease_mesh(arc_pattern());
  const auto fm = fold::fold_mesh_from_document(mesh_fold_document(mesh, "test"), "arc");
  fold::FoldOptions fo;
  fo.step_deg = 30;
  fold::FoldSequence seq(fm, fo);
  double strain = 0;
  for (int k = 1; k <= seq.last_step(); ++k) strain = seq.solve_step(k).figures.strain_max;
  EXPECT_EQ(seq.angle_deg(seq.last_step()), 90);
  EXPECT_LE(strain, 1e-3);
}

}  // namespace
}  // namespace cf::mesh
