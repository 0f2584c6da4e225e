#include "deform/scramble.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "deform/demo_meshes.h"
#include "deform/rigid_alignment.h"

TEST(Scramble, SeededRotationsAllOntoOnePoint) {
  const auto m =
      cf::deform::demo_mesh({cf::deform::DemoShape::kSphere, Eigen::Vector3d::Zero(), 2, Eigen::Vector3i::Zero()});
  std::vector<bool> which(static_cast<size_t>(m.F.rows()), true);
  which[3] = false;
  const auto a = cf::deform::scrambled_motions(m.V, m.F, which, 42);
  const auto b = cf::deform::scrambled_motions(m.V, m.F, which, 42);
  const auto c = cf::deform::scrambled_motions(m.V, m.F, which, 43);
  ASSERT_EQ(a.size(), static_cast<size_t>(m.F.rows()));
  const Eigen::Vector3d centre = 0.5 * (m.V.colwise().minCoeff() + m.V.colwise().maxCoeff()).transpose();
  Eigen::Vector3d mean_axis = Eigen::Vector3d::Zero();
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    EXPECT_EQ(a[f].R, b[f].R);
    EXPECT_EQ(a[f].t, b[f].t);
    if (f == 3) {
      EXPECT_EQ(a[f].R, Eigen::Matrix3d::Identity());
      EXPECT_EQ(a[f].t, Eigen::Vector3d::Zero());
      continue;
    }
    EXPECT_NE(a[f].R, c[f].R);
    EXPECT_LT((a[f].R.transpose() * a[f].R - Eigen::Matrix3d::Identity()).norm(), 1e-14);
    EXPECT_NEAR(a[f].R.determinant(), 1, 1e-14);
    const Eigen::Vector3d centroid =
        (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))).transpose() / 3;
    EXPECT_LT((a[f].apply(centroid) - centre).norm(), 1e-14);
    mean_axis += a[f].R.col(0);
  }
  // Uniform rotations: the image of x averages to ~0 (|mean| ~ 1/sqrt(n)).
  EXPECT_LT(mean_axis.norm() / static_cast<double>(m.F.rows() - 1), 0.15);
}

TEST(RigidAlignment, RecoversRandomMotionsIncludingHalfTurns) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixX3d P(40, 3);
  for (int i = 0; i < 40; ++i) P.row(i) << u(rng), u(rng), u(rng);
  for (int trial = 0; trial < 50; ++trial) {
    const double angle = trial < 10 ? std::numbers::pi - 1e-9 * trial : std::numbers::pi * (u(rng) + 1) / 2;
    const Eigen::Vector3d axis(u(rng), u(rng), u(rng));
    cf::primo::RigidMotion m = cf::primo::RigidMotion::about_axis({u(rng), u(rng), u(rng)}, axis, angle);
    m.t += Eigen::Vector3d(u(rng), u(rng), u(rng));
    const Eigen::MatrixX3d Q = (P * m.R.transpose()).rowwise() + m.t.transpose();
    const auto fit = cf::deform::best_rigid_alignment(P, Q);
    EXPECT_LT((fit.R - m.R).norm(), 1e-12);
    EXPECT_LT((fit.t - m.t).norm(), 1e-12);
    EXPECT_LT(cf::deform::max_deviation_after_alignment(P, Q), 1e-12);
  }
  // A mirror image is not a rigid motion: the deviation stays large.
  Eigen::MatrixX3d mirrored = P;
  mirrored.col(2) *= -1;
  EXPECT_GT(cf::deform::max_deviation_after_alignment(P, mirrored), 0.1);
  EXPECT_NEAR(cf::deform::bounding_box_diagonal(P), (P.colwise().maxCoeff() - P.colwise().minCoeff()).norm(), 0);
}
