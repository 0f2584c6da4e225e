#include "deform/demo_meshes.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <map>

#include "util/error.h"

using cf::deform::DemoShape;

namespace {
// Edge -> number of faces using it.
std::map<std::pair<int, int>, int> edge_use(const cf::deform::TriangleMesh& m) {
  std::map<std::pair<int, int>, int> use;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      ++use[{std::min(a, b), std::max(a, b)}];
    }
  return use;
}

double signed_volume(const cf::deform::TriangleMesh& m) {
  double v = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    v += Eigen::Vector3d(m.V.row(m.F(f, 0)))
             .dot(Eigen::Vector3d(m.V.row(m.F(f, 1))).cross(Eigen::Vector3d(m.V.row(m.F(f, 2))))) /
         6;
  return v;
}
}  // namespace

TEST(DemoMeshes, ValidClosedWhereClaimedAndOutward) {
  for (const auto shape : {DemoShape::kBar, DemoShape::kPlane, DemoShape::kCylinder, DemoShape::kSphere})
    for (const double res : {1.0, 2.5, 6.0}) {
      SCOPED_TRACE(cf::deform::demo_shape_name(shape) + " resolution " + std::to_string(res));
      const auto m = cf::deform::demo_mesh({shape, Eigen::Vector3d::Zero(), res, Eigen::Vector3i::Zero()});
      EXPECT_NO_THROW(cf::deform::check_triangle_mesh(m, "demo"));
      const auto use = edge_use(m);
      int boundary = 0;
      for (const auto& [e, n] : use) boundary += n == 1;
      const bool closed = shape == DemoShape::kBar || shape == DemoShape::kSphere;
      EXPECT_EQ(boundary == 0, closed);
      // Euler characteristic: sphere-like 2, disc 1, tube 0.
      const long long chi = m.V.rows() - static_cast<long long>(use.size()) + m.F.rows();
      EXPECT_EQ(chi, closed ? 2 : shape == DemoShape::kPlane ? 1 : 0);
      if (closed) {
        EXPECT_GT(signed_volume(m), 0);
      }
      if (shape == DemoShape::kBar) {
        EXPECT_NEAR(signed_volume(m), 8.0, 1e-9);
      }
    }
}

TEST(DemoMeshes, SegmentCountsGiveFaceCounts) {
  EXPECT_EQ(cf::deform::demo_mesh({DemoShape::kSphere, Eigen::Vector3d::Zero(), 1, {50, 31, 0}}).F.rows(), 3000);
  EXPECT_EQ(cf::deform::demo_mesh({DemoShape::kBar, {10, 1, 1}, 1, {100, 10, 10}}).F.rows(), 8400);
  EXPECT_EQ(cf::deform::demo_mesh({DemoShape::kPlane, Eigen::Vector3d::Zero(), 1, {7, 5, 0}}).F.rows(), 70);
  EXPECT_EQ(cf::deform::demo_mesh({DemoShape::kCylinder, Eigen::Vector3d::Zero(), 1, {12, 3, 0}}).F.rows(), 72);
  const auto bar = cf::deform::demo_mesh({DemoShape::kBar, {8, 1, 1}, 4, Eigen::Vector3i::Zero()});
  EXPECT_EQ(bar.F.rows(), 4 * (32 * 4 + 4 * 4 + 32 * 4));
  EXPECT_EQ(bar.V.col(0).minCoeff(), 0);
  EXPECT_EQ(bar.V.col(0).maxCoeff(), 8);
  EXPECT_EQ(bar.V.col(1).minCoeff(), -0.5);
}

TEST(DemoMeshes, DeterministicAndNamed) {
  const cf::deform::DemoMeshOptions o{DemoShape::kSphere, {3, 0, 0}, 3, Eigen::Vector3i::Zero()};
  const auto a = cf::deform::demo_mesh(o), b = cf::deform::demo_mesh(o);
  EXPECT_EQ(a.V, b.V);
  EXPECT_EQ(a.F, b.F);
  for (const auto shape : {DemoShape::kBar, DemoShape::kPlane, DemoShape::kCylinder, DemoShape::kSphere})
    EXPECT_EQ(cf::deform::demo_shape_named(cf::deform::demo_shape_name(shape)), shape);
  EXPECT_THROW(cf::deform::demo_shape_named("torus"), cf::Error);
  EXPECT_THROW(cf::deform::demo_mesh({DemoShape::kPlane, Eigen::Vector3d::Zero(), 1, {5000, 5000, 0}}), cf::Error);
}
