// The mesh's discretisation error, measured where the exact answer is known:
// a single circular valley folded to 90° at a constant angle along it. That
// fold is an exact isometry: both sides become cones whose apex lies over
// the circle's centre (their rulings are the circle's radii, their
// developments the flat sheet), meeting at a planar circle of radius
// R cos(ρ/2), so a perfect mesh and solver would show no strain at all.
// The crease is driven (V), so the fold stage's schedule is this isometry.

#include <gtest/gtest.h>

#include <cmath>

#include "arc_pattern.h"
#include "fold/fold_mesh.h"
#include "fold/fold_sequence.h"
#include "mesh/crease_mesh.h"

namespace cf::mesh {
namespace {

// At the default mesh the folded arc stays within 0.1% strain. (Refining the
// mesh does not lower it further today: at half the size the fold stage's
// solve, not the mesh, sets the strain; see the mesh benchmark.)
TEST(ArcFold, DefaultMeshFoldsTheIsometricArcWithinATenthOfAPercent) {
  // Chords of sagitta 0.05 mm: the SVG reader's default at this size.
  const CreaseMesh mesh = crease_mesh(testing::isometric_arc_pattern(0.05));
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
