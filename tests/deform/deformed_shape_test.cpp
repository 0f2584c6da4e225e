#include "deform/deformed_shape.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <numbers>

#include "deform/demo_meshes.h"
#include "deform/rigid_alignment.h"
#include "util/atomic_file.h"

using cf::deform::DeformConstraints;
using cf::deform::DeformOptions;
using cf::deform::FaceRoles;
using cf::deform::TriangleMesh;

namespace {

// The demo in scenes/deform/bend-bar.json, read from the repository so the
// test checks what the README runs.
DeformConstraints scene(const std::string& name) {
  return cf::deform::read_deform_constraints(std::string(CF_SOURCE_DIR) + "/scenes/deform/" + name);
}

TriangleMesh demo_bar(int per_unit) {
  return cf::deform::demo_mesh({cf::deform::DemoShape::kBar, Eigen::Vector3d(8, 1, 1),
                                static_cast<double>(per_unit), Eigen::Vector3i::Zero()});
}

struct EdgeFigures {
  double max_strain = 0;       // max |l/l0 - 1| over edges
  double max_normal_turn = 0;  // max change of the angle between neighbouring face normals, radians
};

EdgeFigures edge_figures(const TriangleMesh& rest, const Eigen::MatrixX3d& V) {
  auto normal = [](const Eigen::MatrixX3d& P, const Eigen::MatrixX3i& F, Eigen::Index f) {
    const Eigen::Vector3d a = P.row(F(f, 0)), b = P.row(F(f, 1)), c = P.row(F(f, 2));
    return Eigen::Vector3d((b - a).cross(c - a).normalized());
  };
  std::map<std::pair<int, int>, std::vector<Eigen::Index>> faces_of;
  for (Eigen::Index f = 0; f < rest.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = rest.F(f, k), b = rest.F(f, (k + 1) % 3);
      faces_of[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  EdgeFigures out;
  for (const auto& [e, fs] : faces_of) {
    const double l0 = (rest.V.row(e.first) - rest.V.row(e.second)).norm();
    const double l = (V.row(e.first) - V.row(e.second)).norm();
    out.max_strain = std::max(out.max_strain, std::abs(l / l0 - 1));
    if (fs.size() == 2) {
      const double a0 =
          std::acos(std::clamp(normal(rest.V, rest.F, fs[0]).dot(normal(rest.V, rest.F, fs[1])), -1.0, 1.0));
      const double a = std::acos(std::clamp(normal(V, rest.F, fs[0]).dot(normal(V, rest.F, fs[1])), -1.0, 1.0));
      out.max_normal_turn = std::max(out.max_normal_turn, std::abs(a - a0));
    }
  }
  return out;
}

}  // namespace

TEST(DeformedShape, BendBarDemoHoldsConstraintsAndBendsSmoothly) {
  const TriangleMesh bar = demo_bar(4);
  const DeformConstraints c = scene("bend-bar.json");
  DeformOptions o;
  o.solver.max_iterations = 50;
  const auto r = cf::deform::deformed_shape(bar, c, o);
  ASSERT_EQ(r.V.rows(), bar.V.rows());
  ASSERT_EQ(c.handles.size(), 1u);
  const cf::primo::RigidMotion handle = c.handles[0].transform.motion(1);
  std::vector<int> vrole(static_cast<size_t>(bar.V.rows()), -100);
  for (Eigen::Index f = 0; f < bar.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      int& vr = vrole[static_cast<size_t>(bar.F(f, k))];
      vr = vr == -100 || vr == r.roles.role[f] ? r.roles.role[f] : -99;
    }
  int fixed = 0, moved = 0;
  for (Eigen::Index v = 0; v < bar.V.rows(); ++v) {
    if (vrole[v] == FaceRoles::kFixed) {
      ++fixed;
      EXPECT_EQ(r.V.row(v), bar.V.row(v)) << "fixed vertex " << v;  // bitwise
    } else if (vrole[v] == 0) {
      ++moved;
      EXPECT_EQ(Eigen::Vector3d(r.V.row(v)), handle.apply(bar.V.row(v).transpose())) << "handle vertex " << v;
    }
  }
  EXPECT_GT(fixed, 20);
  EXPECT_GT(moved, 20);
  // The bar turns a quarter circle along 7 units: outer fibres stretch by
  // about half the thickness over the radius (0.5 / 4.46 = 11%). Smooth means
  // no edge much beyond that and no sharp crease between neighbouring faces.
  const EdgeFigures e = edge_figures(bar, r.V);
  EXPECT_LT(e.max_strain, 0.2);
  EXPECT_LT(e.max_normal_turn, 20 * std::numbers::pi / 180);
  // The middle of the bar really moved off the axis (it bent, not stayed).
  double max_z = 0;
  for (Eigen::Index v = 0; v < bar.V.rows(); ++v) max_z = std::max(max_z, r.V(v, 2));
  EXPECT_GT(max_z, 3.0);
  EXPECT_TRUE(r.solves.back().stats.converged);
  // Energy never goes up within a solve.
  for (const auto& s : r.solves)
    for (size_t i = 1; i < s.stats.iterations.size(); ++i)
      EXPECT_LE(s.stats.iterations[i].energy, s.stats.iterations[i - 1].energy);
}

TEST(DeformedShape, SubstepsReachTheSameHandlePlacement) {
  const TriangleMesh bar = demo_bar(3);
  DeformConstraints c = scene("twist-bar.json");
  DeformOptions o;
  o.substeps = 3;
  const auto r = cf::deform::deformed_shape(bar, c, o);
  ASSERT_EQ(r.solves.size(), 3u);
  EXPECT_DOUBLE_EQ(r.solves[0].fraction, 1.0 / 3);
  EXPECT_EQ(r.solves[2].fraction, 1.0);
  const EdgeFigures e = edge_figures(bar, r.V);
  EXPECT_LT(e.max_strain, 0.25);
  EXPECT_TRUE(r.V.allFinite());
}

// The acceptance figure of the robustness demo, through the tool's entry point.
TEST(DeformedShape, ScrambledClosedMeshIsRecovered) {
  // 3,000 faces, closed: a UV sphere with 50 segments around and 31 rings.
  const TriangleMesh sphere = cf::deform::demo_mesh(
      {cf::deform::DemoShape::kSphere, Eigen::Vector3d(2, 2, 2), 1, Eigen::Vector3i(50, 31, 0)});
  ASSERT_EQ(sphere.F.rows(), 3000);
  DeformOptions o;
  o.solver.max_iterations = 20;
  o.scramble_seed = 2026;
  const auto r = cf::deform::deformed_shape(sphere, DeformConstraints{}, o);
  ASSERT_EQ(r.solves.size(), 1u);
  EXPECT_LE(r.solves[0].stats.iterations.size(), 20u);
  EXPECT_GT(r.solves[0].stats.energy_start, 1e3 * r.solves[0].stats.energy_end);
  EXPECT_LE(r.max_deviation_aligned, 1e-3 * r.bbox_diagonal);
  EXPECT_NEAR(r.max_deviation_aligned, cf::deform::max_deviation_after_alignment(r.V, sphere.V), 0);
}

TEST(DeformedShape, ScrambleIsDeterministicAcrossThreadCounts) {
  const TriangleMesh cyl = cf::deform::demo_mesh(
      {cf::deform::DemoShape::kCylinder, Eigen::Vector3d(1, 1, 2), 1, Eigen::Vector3i(16, 8, 0)});
  DeformOptions o;
  o.solver.max_iterations = 8;
  o.scramble_seed = 5;
  const auto a = cf::deform::deformed_shape(cyl, DeformConstraints{}, o);
  o.solver.threads = 2;
  const auto b = cf::deform::deformed_shape(cyl, DeformConstraints{}, o);
  EXPECT_EQ(a.V, b.V);
  o.scramble_seed = 6;
  const auto c = cf::deform::deformed_shape(cyl, DeformConstraints{}, o);
  EXPECT_NE(a.V, c.V);
}

// The bench's twist (scripts/bench deform): a 10 × 1 × 1 tube of 2,100
// faces, x <= 0.5 fixed, x >= 9.5 turned 90° about the axis, with the
// thinner prisms of its 8.4k-face bar (h = 0.057 instead of 0.114). The
// restart's harmonic twist is then a saddle: the tube lowers its energy by
// caving in at mid-length. Starting on clamped curvature after the restart,
// with the negative-curvature move relaxed at every trial, the solve
// converges in 18 iterations and 9 factorisations; before, Gauss–Newton first
// converged onto the saddle and the move went by straight lines only (30
// and 17, measured when written).
TEST(DeformedShape, TwistedTubeLeavesTheRestartsSaddleInFewIterations) {
  const TriangleMesh bar = cf::deform::demo_mesh(
      {cf::deform::DemoShape::kBar, Eigen::Vector3d(10, 1, 1), 1, Eigen::Vector3i(50, 5, 5)});
  const cf::primo::RigidMotion handle =
      cf::primo::RigidMotion::about_axis(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), std::numbers::pi / 2);
  Eigen::MatrixX3d shape[2];
  for (const int threads : {1, 2}) {
    cf::primo::PrimoOptions o;
    o.prism_half_height = 0.057;
    o.tolerance = 1e-12;
    o.max_iterations = 100;
    o.threads = threads;
    cf::primo::PrimoSolver s(bar.V, bar.F, o);
    for (Eigen::Index f = 0; f < bar.F.rows(); ++f) {
      double lo = 1e9, hi = -1e9;
      for (int k = 0; k < 3; ++k) {
        lo = std::min(lo, bar.V(bar.F(f, k), 0));
        hi = std::max(hi, bar.V(bar.F(f, k), 0));
      }
      const int u = s.unit_of_face(static_cast<int>(f));
      if (lo >= 9.5) s.set_motion(u, handle);
      if (hi <= 0.5 || lo >= 9.5) s.set_fixed(u, true);
    }
    const cf::primo::SolveStats st = s.solve();
    ASSERT_TRUE(st.converged);
    ASSERT_TRUE(st.restarted);
    EXPECT_LE(st.iterations.size(), 22u);
    EXPECT_LE(st.factorizations, 12);
    for (size_t i = 1; i < st.iterations.size(); ++i)
      EXPECT_LE(st.iterations[i].energy, st.iterations[i - 1].energy) << "iteration " << i + 1;
    shape[threads - 1] = s.vertices();
  }
  EXPECT_EQ(shape[0], shape[1]);
  // Caved in: at mid-length some wall point has come well inside the rest
  // section's inscribed circle (radius 0.5).
  double closest = 1;
  for (Eigen::Index v = 0; v < bar.V.rows(); ++v)
    if (std::abs(bar.V(v, 0) - 5) < 0.15) closest = std::min(closest, shape[0].row(v).tail<2>().norm());
  EXPECT_LT(closest, 0.4);
}
