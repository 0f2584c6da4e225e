#include "fold/fold_metrics.h"

#include <gtest/gtest.h>

#include <numbers>

#include "fold_test_meshes.h"
#include "primo/rigid_motion.h"

namespace cf::fold {
namespace {

TEST(FoldMetrics, FoldAngleIsSignedAndInvariantToRigidMotion) {
  // Faces a = (p, q, ra) CCW and b = (q, p, rb) in the plane; fold b about p→q.
  Eigen::MatrixX3d X(4, 3);
  X << 0, 0, 0,    // p
      0, 1, 0,     // q
      -1, 0.5, 0,  // ra (left of p→q)
      1, 0.3, 0;   // rb (right)
  EXPECT_NEAR(fold_angle_deg(X, 0, 1, 2, 3), 0, 1e-12);
  const primo::RigidMotion spin = primo::RigidMotion::about_axis({0.3, -2, 1}, {1, 2, 3}, 0.7);
  for (const double angle : {-170.0, -90.0, -10.0, 10.0, 45.0, 90.0, 179.0}) {
    Eigen::MatrixX3d Y = X;
    // Turning b by −θ about p→q lifts it toward +z for θ > 0 (b is on the right).
    const primo::RigidMotion turn =
        primo::RigidMotion::about_axis({0, 0, 0}, {0, 1, 0}, -angle * std::numbers::pi / 180);
    Y.row(3) = turn.apply(X.row(3).transpose()).transpose();
    EXPECT_GT(Y(3, 2) * angle, 0);
    EXPECT_NEAR(fold_angle_deg(Y, 0, 1, 2, 3), angle, 1e-9);
    for (int v = 0; v < 4; ++v) Y.row(v) = spin.apply(Y.row(v).transpose()).transpose();
    EXPECT_NEAR(fold_angle_deg(Y, 0, 1, 2, 3), angle, 1e-9);
  }
}

TEST(FoldMetrics, StrainAndGapOfAKnownDeformation) {
  const FoldMesh m = fold_mesh_from_document(testing::straight_crease_sheet(2, 2, 20, 20, 'V', 90), "m.fold");
  const CreaseUnits u = crease_units(m);
  Eigen::MatrixX3d corners(m.F.rows() * 3, 3);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) corners.row(f * 3 + k) = m.V.row(m.F(f, k));
  const std::vector<double> flat_targets(u.creases.size(), 0.0);
  StepFigures s = step_figures(m, u, m.V, corners, flat_targets);
  EXPECT_EQ(s.strain_max, 0);
  EXPECT_EQ(s.gap_max, 0);
  EXPECT_EQ(s.crease_error_max_deg, 0);

  // Stretch x by 1%: horizontal edges 1%, diagonals less, verticals 0.
  Eigen::MatrixX3d X = m.V;
  X.col(0) *= 1.01;
  s = step_figures(m, u, X, corners, flat_targets);
  EXPECT_NEAR(s.strain_max, 0.01, 1e-12);
  EXPECT_GT(s.strain_mean, 0);
  EXPECT_LT(s.strain_mean, 0.01);
  // The divergence figure counts the 10 mm horizontals, shorter than the
  // mean edge, against the mean: 0.1 mm over it (the diagonals gain 0.5%).
  double mean_l0 = 0;
  for (Eigen::Index e = 0; e < m.E.rows(); ++e) mean_l0 += (m.V.row(m.E(e, 1)) - m.V.row(m.E(e, 0))).norm();
  mean_l0 /= static_cast<double>(m.E.rows());
  ASSERT_GT(mean_l0, 10.5);
  EXPECT_NEAR(s.guard_strain_max, 0.1 / mean_l0, 1e-12);
  // Targets of 30° against a flat state: an error of 30° on every crease.
  s = step_figures(m, u, m.V, corners, std::vector<double>(u.creases.size(), 30.0));
  EXPECT_NEAR(s.crease_error_max_deg, 30, 1e-12);
  EXPECT_NEAR(s.crease_error_mean_deg, 30, 1e-12);

  // Move face 0's copy of a corner it shares with face 1 (the other half of
  // its grid quad) by 0.1 mm: the gap is 0.1 mm over their common diagonal.
  int k = -1;
  for (int c = 0; c < 3 && k < 0; ++c)
    if ((m.F.row(1).array() == m.F(0, c)).any()) k = c;
  ASSERT_GE(k, 0);
  corners.row(k) += Eigen::RowVector3d(0, 0, 0.1);
  s = step_figures(m, u, m.V, corners, flat_targets);
  EXPECT_NEAR(s.gap_max, 0.1 / (10 * std::sqrt(2.0)), 1e-12);
}

}  // namespace
}  // namespace cf::fold
