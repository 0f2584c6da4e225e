// The mesh's discretisation error, measured where the exact answer is known:
// a single circular valley folded to 90° at a constant angle along it. That
// fold is an exact isometry: both sides become cones whose apex lies over
// the circle's centre (their rulings are the circle's radii, their
// developments the flat sheet), meeting at a planar circle of radius
// R cos(ρ/2), so a perfect mesh and solver would show no strain at all.
// The crease is driven (V), so the fold stage's schedule is this isometry.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "arc_pattern.h"
#include "fold/fold_mesh.h"
#include "fold/fold_sequence.h"
#include "mesh/crease_mesh.h"

namespace cf::mesh {
namespace {

// Refining the mesh lowers its discretisation error, measured with the mesh
// mapped onto the exact fold (testing::mapped_arc_strain, no solver): from
// at most 0.1% at the default size, lower at each halving of the size and at
// least 9x lower at a quarter of it (3x per halving). It goes as the size
// squared: the largest is a chord (l / r)^2 / 24 of an edge l across the
// cone's curvature 1 / r (r the distance from the centre, 80-100 mm on the
// narrow inner side), so one halving may gain less than 3x and the next more
// as the longest edge lands at another radius (measured: 0.0144%, 0.0050%,
// 0.0012%: 2.9x then 4.1x). The fold stage's own converged strain on these
// meshes is the mesh benchmark's figure.
TEST(ArcFold, MappedOntoTheExactFoldTheMeshStrainFallsWithTheSize) {
  std::vector<double> strain;
  for (int level = 0; level < 3; ++level) {
    const double scale = std::pow(0.5, level);
    SCOPED_TRACE(scale);
    const CreaseMesh mesh = crease_mesh(testing::isometric_arc_pattern(testing::arc_chord_sagitta(scale)),
                                        testing::arc_mesh_options(scale));
    const testing::MappedArc mapped = testing::mapped_arc_strain(mesh, 90);
    ASSERT_TRUE(mapped.crease_on_circle);
    EXPECT_GT(mapped.strain_max, 0);
    if (!strain.empty()) EXPECT_LT(mapped.strain_max, strain.back());
    strain.push_back(mapped.strain_max);
  }
  EXPECT_LE(strain[0], 1e-3);
  EXPECT_GE(strain[0] / strain[2], 9) << strain[0] << " then " << strain[2];
}

// At the default mesh the folded arc stays within 0.1% strain.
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
