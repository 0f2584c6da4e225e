#include "primo/primo_solver.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <tuple>

#include "error_of.h"
#include "primo/bilinear_energy.h"
#include "util/error.h"

namespace cf::primo {
namespace {

struct Mesh {
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
};

// nx by ny squares on [0, nx·size] × [0, ny·size], each split into triangles
// 2k (lower right) and 2k+1 (upper left) sharing the square's diagonal.
Mesh grid(int nx, int ny, double size = 1) {
  Mesh m;
  m.V.resize((nx + 1) * (ny + 1), 3);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.V.row(j * (nx + 1) + i) = Eigen::RowVector3d(i * size, j * size, 0);
  m.F.resize(2 * nx * ny, 3);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
      const int k = 2 * (j * nx + i);
      m.F.row(k) = Eigen::RowVector3i(a, b, c);
      m.F.row(k + 1) = Eigen::RowVector3i(a, c, d);
    }
  return m;
}

// Geodesic sphere of the given frequency (20·n² faces), stretched into an
// ellipsoid with semi-axes (1.5, 1, 0.7) so it has no rotational symmetry.
Mesh ellipsoid(int n) {
  const double p = (1 + std::sqrt(5.0)) / 2;
  const std::vector<Eigen::Vector3d> ico = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0},
                                            {0, -1, p}, {0, 1, p}, {0, -1, -p}, {0, 1, -p},
                                            {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
  const int tri[20][3] = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                          {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                          {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  std::map<std::tuple<long, long, long>, int> index;
  std::vector<Eigen::Vector3d> verts;
  const auto vertex = [&](const Eigen::Vector3d& x) {
    const Eigen::Vector3d s = x.normalized();
    const auto key = std::make_tuple(std::lround(s.x() * 1e9), std::lround(s.y() * 1e9), std::lround(s.z() * 1e9));
    const auto it = index.find(key);
    if (it != index.end()) return it->second;
    verts.push_back(s);
    return index[key] = int(verts.size()) - 1;
  };
  std::vector<Eigen::Vector3i> faces;
  for (const auto& t : tri) {
    const Eigen::Vector3d A = ico[t[0]], B = ico[t[1]], C = ico[t[2]];
    const auto at = [&](int i, int j) { return vertex(A + (B - A) * i / double(n) + (C - A) * j / double(n)); };
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        faces.emplace_back(at(i, j), at(i + 1, j), at(i, j + 1));
        if (i + j + 1 < n) faces.emplace_back(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      }
  }
  Mesh m;
  m.V.resize(int(verts.size()), 3);
  for (int v = 0; v < int(verts.size()); ++v)
    m.V.row(v) = Eigen::RowVector3d(1.5 * verts[size_t(v)].x(), verts[size_t(v)].y(), 0.7 * verts[size_t(v)].z());
  m.F.resize(int(faces.size()), 3);
  for (int f = 0; f < int(faces.size()); ++f) m.F.row(f) = faces[size_t(f)].transpose();
  return m;
}

Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

RigidMotion random_motion(std::mt19937& rng, double angle_scale, double shift) {
  std::normal_distribution<double> n(0, 1);
  const Eigen::Vector3d axis(n(rng), n(rng), n(rng));
  RigidMotion m = RigidMotion::about_axis(Eigen::Vector3d(n(rng), n(rng), n(rng)), axis, angle_scale * n(rng));
  m.t += shift * Eigen::Vector3d(n(rng), n(rng), n(rng));
  return m;
}

double bbox_diagonal(const Eigen::MatrixX3d& V) {
  return (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
}

// Largest vertex distance after the best rigid alignment (Kabsch) of X onto Y.
double aligned_max_deviation(const Eigen::MatrixX3d& X, const Eigen::MatrixX3d& Y) {
  const Eigen::RowVector3d cx = X.colwise().mean(), cy = Y.colwise().mean();
  const Eigen::MatrixX3d x = X.rowwise() - cx, y = Y.rowwise() - cy;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(y.transpose() * x, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  const Eigen::Matrix3d R = svd.matrixU() * D * svd.matrixV().transpose();
  return ((x * R.transpose()) - y).rowwise().norm().maxCoeff();
}

// A strip's first column of squares fixed where it is, its last fixed at `end`.
void hold_strip_ends(PrimoSolver& s, int nx, const RigidMotion& end) {
  for (int f = 0; f < s.num_faces(); ++f) {
    const int column = (f / 2) % nx;
    if (column == 0) s.set_fixed(s.unit_of_face(f), true);
    if (column == nx - 1) {
      s.set_fixed(s.unit_of_face(f), true);
      s.set_motion(s.unit_of_face(f), end);
    }
  }
}

// Bend a strip: the first column of squares fixed, the last rotated about the y axis.
void bend_strip(PrimoSolver& s, int nx, double angle) {
  hold_strip_ends(s, nx, RigidMotion::about_axis(Eigen::Vector3d(nx, 0, 0), Eigen::Vector3d::UnitY(), angle));
}

TEST(PrimoSolver, EnergyZeroAtRestAndInvariantUnderRigidMotion) {
  std::mt19937 rng(11);
  for (const Mesh& mesh : {grid(6, 3), ellipsoid(4)}) {
    PrimoOptions o;
    o.edge_weight = 10;
    PrimoSolver s(mesh.V, mesh.F, o);
    const double scale = s.prism_half_height() * s.prism_half_height() * s.num_faces();
    EXPECT_LT(s.energy().total(), 1e-28 * scale);
    // One rigid motion for every prism: still at rest.
    const RigidMotion global = random_motion(rng, 2.0, 5.0);
    for (int u = 0; u < s.num_units(); ++u) s.set_motion(u, global);
    EXPECT_LT(s.energy().total(), 1e-24 * scale);
    // Random per-prism motions, then one global motion on top: same energy.
    std::vector<RigidMotion> motions;
    for (int u = 0; u < s.num_units(); ++u) motions.push_back(random_motion(rng, 0.2, 0.1));
    for (int u = 0; u < s.num_units(); ++u) s.set_motion(u, motions[size_t(u)]);
    const PrimoEnergy e0 = s.energy();
    EXPECT_GT(e0.face, 0);
    EXPECT_GT(e0.edge, 0);
    for (int u = 0; u < s.num_units(); ++u) s.set_motion(u, motions[size_t(u)].then(global));
    const PrimoEnergy e1 = s.energy();
    EXPECT_NEAR(e1.face, e0.face, 1e-12 * e0.face);
    EXPECT_NEAR(e1.edge, e0.edge, 1e-12 * e0.edge);
  }
}

TEST(PrimoSolver, EnergyEqualsClosedFormOfCornerDifferences) {
  // Two triangles of a unit square, one unit each; move the second.
  const Mesh m = grid(1, 1, 2.0);
  PrimoOptions o;
  o.face_weight = 1.5;
  o.edge_weight = 7;
  o.prism_half_height = 0.3;
  PrimoSolver s(m.V, m.F, o);
  std::mt19937 rng(12);
  const RigidMotion mb = random_motion(rng, 0.5, 0.3);
  s.set_motion(1, mb);
  // Shared edge: vertices 0 and 3 (the diagonal); flat sheet normals are +z.
  const Eigen::Vector3d p0 = m.V.row(0), p1 = m.V.row(3), n = Eigen::Vector3d::UnitZ();
  PatchCorners d;
  for (int k = 0; k < 2; ++k)
    for (int l = 0; l < 2; ++l) {
      const Eigen::Vector3d x = (k ? p1 : p0) + (l ? 1 : -1) * o.prism_half_height * n;
      d[k][l] = x - mb.apply(x);
    }
  const double w = (p1 - p0).squaredNorm() / (2.0 + 2.0);  // |e|² / (A_a + A_b)
  const double face = w * o.face_weight * bilinear_patch_energy(d);
  const double edge = w * o.edge_weight * linear_segment_energy(p0 - mb.apply(p0), p1 - mb.apply(p1));
  EXPECT_NEAR(s.energy().face, face, 1e-13 * face);
  EXPECT_NEAR(s.energy().edge, edge, 1e-13 * edge);
}

TEST(PrimoSolver, QuadraticModelMatchesFiniteDifferencesOfLinearisedEnergy) {
  std::mt19937 rng(13);
  // One prism per face on a closed mesh, and two-face units on a sheet.
  for (const bool sheet : {false, true}) {
    const Mesh m = sheet ? grid(4, 3) : ellipsoid(2);
    PrimoOptions o;
    o.edge_weight = 5;
    Eigen::VectorXi units;
    if (sheet) {
      units.resize(m.F.rows());
      for (int f = 0; f < m.F.rows(); ++f) units(f) = f / 2;  // squares (faces 2k, 2k+1 share the diagonal)
    }
    PrimoSolver s(m.V, m.F, o, units);
    for (int u = 0; u < s.num_units(); ++u) s.set_motion(u, random_motion(rng, 0.3, 0.1));
    Eigen::SparseMatrix<double> H;
    Eigen::VectorXd g;
    s.quadratic_model(H, g);
    const int n = int(g.size());
    ASSERT_EQ(n, 6 * s.num_units());
    EXPECT_LT((Eigen::MatrixXd(H) - Eigen::MatrixXd(H).transpose()).norm(), 1e-14 * Eigen::MatrixXd(H).norm());
    const double E = s.energy().total();
    EXPECT_NEAR(s.linearized_energy(Eigen::VectorXd::Zero(n)), E, 1e-14 * E);
    // E(x + J u) is quadratic in u, so central differences are exact up to rounding.
    const double eps = 1e-2;
    const Eigen::MatrixXd Hd(H);
    double worst_g = 0, worst_h = 0;
    for (int i = 0; i < n; i += 5) {
      Eigen::VectorXd ei = Eigen::VectorXd::Zero(n);
      ei(i) = eps;
      const double fd_g = (s.linearized_energy(ei) - s.linearized_energy(-ei)) / (2 * eps);
      worst_g = std::max(worst_g, std::abs(fd_g - 2 * g(i)));
      for (int j = 0; j < n; j += 7) {
        Eigen::VectorXd ej = Eigen::VectorXd::Zero(n);
        ej(j) = eps;
        const double fd_h = (s.linearized_energy(ei + ej) - s.linearized_energy(ei - ej) -
                             s.linearized_energy(ej - ei) + s.linearized_energy(-ei - ej)) /
                            (4 * eps * eps);
        worst_h = std::max(worst_h, std::abs(fd_h - 2 * Hd(i, j)));
      }
    }
    EXPECT_LT(worst_g, 1e-9 * (1 + g.cwiseAbs().maxCoeff()));
    EXPECT_LT(worst_h, 1e-7 * (1 + Hd.cwiseAbs().maxCoeff()));
    // And the whole model along random directions.
    for (int trial = 0; trial < 10; ++trial) {
      Eigen::VectorXd u = Eigen::VectorXd::Random(n) * 0.3;
      const double model = E + 2 * g.dot(u) + u.dot(Hd * u);
      const double exact = s.linearized_energy(u);
      EXPECT_NEAR(model, exact, 1e-11 * (E + exact));
    }
  }
}

TEST(PrimoSolver, RigidQuadraticModelIsTheSecondOrderTaylorModelAlongRigidMotions) {
  std::mt19937 rng(14);
  const Mesh m = ellipsoid(2);
  PrimoOptions o;
  o.edge_weight = 3;
  PrimoSolver s(m.V, m.F, o);
  std::vector<RigidMotion> base;
  for (int u = 0; u < s.num_units(); ++u) {
    base.push_back(random_motion(rng, 0.3, 0.1));
    s.set_motion(u, base.back());
  }
  Eigen::SparseMatrix<double> H;
  Eigen::VectorXd g;
  s.quadratic_model(H, g, true);
  std::vector<Eigen::Vector3d> centroid;
  for (int u = 0; u < s.num_units(); ++u) centroid.push_back(s.unit_centroid(u));
  const double E0 = s.energy().total();
  // Each unit moved by the screw motion of its twist t (ω, v) at its centroid.
  const auto energy_along = [&](const Eigen::VectorXd& dir, double t) {
    for (int u = 0; u < s.num_units(); ++u) {
      const Eigen::Vector3d w = t * dir.segment<3>(6 * u), v = t * dir.segment<3>(6 * u + 3);
      s.set_motion(u, base[size_t(u)].then(RigidMotion::twist(centroid[size_t(u)], w, v)));
    }
    return s.energy().total();
  };
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd dir = Eigen::VectorXd::Random(g.size());
    if (trial % 2) {
      // Rotations only, where the curvature term stands out most.
      for (int u = 0; u < s.num_units(); ++u) dir.segment<3>(6 * u + 3).setZero();
    }
    const double t = 1e-4;
    const double ep = energy_along(dir, t), em = energy_along(dir, -t);
    const double d1 = (ep - em) / (2 * t), d2 = (ep - 2 * E0 + em) / (t * t);
    EXPECT_NEAR(d1, 2 * g.dot(dir), 1e-6 * std::abs(d1) + 1e-9);
    EXPECT_NEAR(d2, 2 * dir.dot(H * dir), 1e-4 * std::abs(d2));
    // The Gauss–Newton model misses the rotational curvature, by more than the
    // tolerance the full model meets above: the check can tell them apart. (The
    // curvature term is indefinite, so along some directions its share of d2 is
    // small; a fixed fraction of d2 is not an invariant.)
    Eigen::SparseMatrix<double> Hgn;
    Eigen::VectorXd ggn;
    for (int u = 0; u < s.num_units(); ++u) s.set_motion(u, base[size_t(u)]);
    s.quadratic_model(Hgn, ggn, false);
    EXPECT_EQ(ggn, g);
    EXPECT_GT(std::abs(d2 - 2 * dir.dot(Hgn * dir)), 1e-4 * std::abs(d2));
  }
}

TEST(PrimoSolver, AcceptedStepsNeverRaiseTheEnergyAndFixedUnitsStayBitwise) {
  const int nx = 12;
  const Mesh m = grid(nx, 2);
  for (const bool reuse : {false, true}) {
    PrimoOptions o;
    o.reuse_factorization = reuse;
    PrimoSolver s(m.V, m.F, o);
    bend_strip(s, nx, 1.2);
    std::vector<RigidMotion> fixed_before;
    for (int u = 0; u < s.num_units(); ++u) fixed_before.push_back(s.motion(u));
    const SolveStats st = s.solve();
    ASSERT_FALSE(st.iterations.empty());
    double prev = st.energy_start;
    for (const IterationStats& it : st.iterations) {
      EXPECT_LE(it.energy, prev) << "iteration " << it.iteration;
      prev = it.energy;
    }
    EXPECT_EQ(st.energy_end, prev);
    EXPECT_TRUE(st.converged);
    // At a minimum: the free units' gradient is tiny against the one at the start.
    Eigen::SparseMatrix<double> H;
    Eigen::VectorXd g_end;
    s.quadratic_model(H, g_end);
    double g_free = 0;
    for (int u = 0; u < s.num_units(); ++u)
      if (!s.is_fixed(u)) g_free = std::max(g_free, g_end.segment<6>(6 * u).cwiseAbs().maxCoeff());
    EXPECT_LT(g_free, 1e-4 * st.energy_start) << "reuse " << reuse;
    int factorizations = 0;
    for (const IterationStats& it : st.iterations) factorizations += it.refactored;
    EXPECT_EQ(factorizations, st.factorizations);
    if (!reuse) {
      EXPECT_EQ(st.factorizations, int(st.iterations.size()));
    }
    for (int u = 0; u < s.num_units(); ++u) {
      if (!s.is_fixed(u)) continue;
      EXPECT_EQ(std::memcmp(s.motion(u).R.data(), fixed_before[size_t(u)].R.data(), sizeof(double) * 9), 0);
      EXPECT_EQ(std::memcmp(s.motion(u).t.data(), fixed_before[size_t(u)].t.data(), sizeof(double) * 3), 0);
    }
    // The bent strip's free middle really moved out of the plane.
    EXPECT_GT(s.vertices().col(2).cwiseAbs().maxCoeff(), 1.0);
  }
}

// A flat strip whose ends are pushed together comes to rest flat first (by
// symmetry the out-of-plane gradient is zero but for rounding), at a saddle:
// buckling lowers the energy. Clamped steps drop the negative curvature that
// points out of it and leave only at a geometric rate, on rounding's
// asymmetry (measured: E stays at 0.235648 for iterations 16-23, then 7 more
// to the buckled minimum 0.0865, 39 in all); the move along negative
// curvature (PrimoOptions::negative_curvature) leaves at once (33 in all),
// to the same minimum.
TEST(PrimoSolver, NegativeCurvatureMoveLeavesASaddle) {
  const int nx = 24;
  const Mesh m = grid(nx, 2);
  double energy[2] = {0, 0}, height[2] = {0, 0};
  int moves[2] = {0, 0}, iterations[2] = {0, 0};
  for (const int negative : {0, 1}) {
    PrimoOptions o;
    o.negative_curvature = negative == 1;
    o.max_iterations = 60;
    PrimoSolver s(m.V, m.F, o);
    hold_strip_ends(s, nx, RigidMotion{Eigen::Matrix3d::Identity(), Eigen::Vector3d(-0.15 * nx, 0, 0)});
    const SolveStats st = s.solve();
    EXPECT_TRUE(st.converged) << "negative_curvature " << negative;
    double prev = st.energy_start;
    for (const IterationStats& it : st.iterations) {
      EXPECT_LE(it.energy, prev) << "iteration " << it.iteration;
      prev = it.energy;
      if (it.negative_step > 0) {
        ++moves[negative];
        EXPECT_GT(it.negative_ratio, 1);  // only along negative curvature
      }
    }
    energy[negative] = st.energy_end;
    iterations[negative] = int(st.iterations.size());
    height[negative] = s.vertices().col(2).cwiseAbs().maxCoeff();
  }
  EXPECT_EQ(moves[0], 0);
  EXPECT_GT(moves[1], 0);
  EXPECT_GT(height[0], 1.0);  // both buckled
  EXPECT_GT(height[1], 1.0);
  EXPECT_NEAR(energy[1], energy[0], 1e-6 * energy[0]);  // to the same minimum
  EXPECT_LT(iterations[1], iterations[0]);
}

TEST(PrimoSolver, LaggedFactorisationReachesTheSameShape) {
  const int nx = 12;
  const Mesh m = grid(nx, 2);
  // A fresh factor every iteration, the Newton-decrement lagging rule, and
  // the lag_min_gain rule (what curved folding uses).
  Eigen::MatrixX3d shapes[3];
  int factorizations[3];
  for (int mode = 0; mode < 3; ++mode) {
    PrimoOptions o;
    o.reuse_factorization = mode > 0;
    o.lag_min_gain = mode == 2 ? 0.25 : 0;
    o.tolerance = 1e-12;
    o.max_iterations = 200;
    PrimoSolver s(m.V, m.F, o);
    bend_strip(s, nx, 0.8);
    const SolveStats st = s.solve();
    EXPECT_TRUE(st.converged) << "mode " << mode;
    // Converged means a fresh factor had the last word.
    ASSERT_FALSE(st.iterations.empty());
    if (mode == 2) {
      EXPECT_TRUE(st.iterations.back().refactored || st.iterations.back().lambda == 0);
    }
    shapes[mode] = s.vertices();
    factorizations[mode] = st.factorizations;
  }
  for (int mode = 1; mode < 3; ++mode)
    EXPECT_LT((shapes[0] - shapes[mode]).cwiseAbs().maxCoeff(), 1e-4 * bbox_diagonal(m.V)) << "mode " << mode;
  // The decrement rule saves factorisations here. The gain rule does not
  // (15 against 9 when written): this bar converges quadratically, where a
  // fresh factor is worth its cost; the rule is for the linear convergence
  // of a folding sheet (see PrimoOptions::lag_min_gain).
  EXPECT_LE(factorizations[1], factorizations[0]);
}

// Switches an acceleration on in the options, and tells whether an iteration used it.
using Accelerate = std::function<void(PrimoOptions&)>;
using Accelerated = std::function<bool(const IterationStats&)>;

// A strip compressed between its held ends, lifted a little off the flat
// saddle: on the way to buckling the exact Hessian meets non-positive pivots
// again and again (the slide that quasi_newton and anderson are for). Exact
// Newton on a fresh factor every iteration (what folding uses), then with the
// acceleration: both must buckle to the same minimum, never raising the energy.
void expect_same_buckled_minimum(const Accelerate& accelerate, const Accelerated& accelerated) {
  const int nx = 24;
  const Mesh m = grid(nx, 2);
  double energy[2] = {0, 0}, height[2] = {0, 0};
  int accelerated_steps = 0;
  for (int mode = 0; mode < 2; ++mode) {
    PrimoOptions o;
    o.exact_hessian = true;
    o.reuse_factorization = false;
    o.negative_curvature = false;
    o.max_iterations = 200;
    if (mode == 1) accelerate(o);
    PrimoSolver s(m.V, m.F, o);
    hold_strip_ends(s, nx, RigidMotion{Eigen::Matrix3d::Identity(), Eigen::Vector3d(-0.15 * nx, 0, 0)});
    // A small lift off the plane, so Newton steps leave the flat saddle.
    for (int f = 0; f < s.num_faces(); ++f)
      if (!s.is_fixed(s.unit_of_face(f)))
        s.set_motion(s.unit_of_face(f),
                     RigidMotion::translation(Eigen::Vector3d(
                         -0.15 * (f / 2 % nx), 0, 0.05 * std::sin(std::numbers::pi * (f / 2 % nx) / nx))));
    const SolveStats st = s.solve();
    EXPECT_TRUE(st.converged) << "mode " << mode;
    double prev = st.energy_start;
    for (const IterationStats& it : st.iterations) {
      EXPECT_LE(it.energy, prev) << "mode " << mode << " iteration " << it.iteration;
      prev = it.energy;
      if (mode == 0) {
        EXPECT_FALSE(accelerated(it));
      }
      if (accelerated(it)) ++accelerated_steps;
    }
    energy[mode] = st.energy_end;
    height[mode] = s.vertices().col(2).cwiseAbs().maxCoeff();
  }
  EXPECT_GT(accelerated_steps, 0);
  EXPECT_GT(height[0], 1.0);  // both buckled
  EXPECT_GT(height[1], 1.0);
  EXPECT_NEAR(energy[1], energy[0], 1e-6 * energy[0]);
}

TEST(PrimoSolver, QuasiNewtonOnAKeptFactorReachesTheSameMinimum) {
  expect_same_buckled_minimum([](PrimoOptions& o) { o.quasi_newton = 8; },
                              [](const IterationStats& it) { return it.secant_pairs > 0; });
}

TEST(PrimoSolver, AndersonAccelerationReachesTheSameMinimum) {
  expect_same_buckled_minimum([](PrimoOptions& o) { o.anderson = 3; },
                              [](const IterationStats& it) { return it.anderson_columns > 0; });
}

// Truncated Newton on the exact Hessian, preconditioned by the clamped
// factor: on the compressed strip's way to buckling its steps replace the
// clamped ones, and it must reach the same minimum.
TEST(PrimoSolver, TruncatedNewtonReachesTheSameMinimum) {
  expect_same_buckled_minimum([](PrimoOptions& o) { o.truncated_newton = 10; },
                              [](const IterationStats& it) { return it.cg_iterations > 1; });
}

// Each accepted step also tried corrected by one step on its own factor with
// the gradient at its end (PrimoOptions::corrected_steps): the same minimum.
TEST(PrimoSolver, CorrectedStepsReachTheSameMinimum) {
  expect_same_buckled_minimum([](PrimoOptions& o) { o.corrected_steps = 1; },
                              [](const IterationStats& it) { return it.corrected_lambda > 0; });
}

TEST(PrimoSolver, UnitsMoveRigidly) {
  const int nx = 10;
  const Mesh m = grid(nx, 2);
  Eigen::VectorXi units(m.F.rows());
  for (int f = 0; f < m.F.rows(); ++f) units(f) = f / 2;  // one unit per square
  PrimoSolver s(m.V, m.F, {}, units);
  EXPECT_EQ(s.num_units(), nx * 2);
  bend_strip(s, nx, 1.0);
  s.solve();
  const Eigen::MatrixX3d C = s.face_corners();
  for (int u = 0; u < s.num_units(); ++u) {
    // Corners of both faces of the square keep all their rest distances.
    const int f0 = 2 * u, f1 = 2 * u + 1;
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) {
        const int ra = (a < 3 ? f0 : f1) * 3 + a % 3, rb = (b < 3 ? f0 : f1) * 3 + b % 3;
        const double rest = (m.V.row(m.F(ra / 3, ra % 3)) - m.V.row(m.F(rb / 3, rb % 3))).norm();
        EXPECT_NEAR((C.row(ra) - C.row(rb)).norm(), rest, 1e-12);
      }
  }
  // The energy sees no edge inside a unit: the rest state is still zero.
  PrimoSolver rest(m.V, m.F, {}, units);
  EXPECT_EQ(rest.energy().total(), 0);
}

// Signed fold angle of face b against face a across their shared edge p0→p1
// (p0→p1 in a's CCW order): positive when b turns toward a's normal.
double fold_angle(const Eigen::MatrixX3d& corners, int fa, int fb, const Eigen::Vector3d& p0,
                  const Eigen::Vector3d& p1) {
  const auto normal = [&](int f) {
    const Eigen::Vector3d a = corners.row(3 * f), b = corners.row(3 * f + 1), c = corners.row(3 * f + 2);
    return Eigen::Vector3d((b - a).cross(c - a).normalized());
  };
  const Eigen::Vector3d na = normal(fa), nb = normal(fb), e = (p1 - p0).normalized();
  return -std::atan2(na.cross(nb).dot(e), na.dot(nb));
}

TEST(PrimoSolver, HingeSettlesAtItsDihedral) {
  const Mesh m = grid(1, 1);  // faces 0 (0,1,3) and 1 (0,3,2) share 3→0 in face 0's order
  for (const double deg : {-150.0, -60.0, 20.0, 90.0, 170.0}) {
    for (const bool swap : {false, true}) {
      PrimoOptions o;
      o.edge_weight = 10;
      PrimoSolver s(m.V, m.F, o);
      s.set_fixed(0, true);
      // The fold sign is symmetric: naming the faces the other way round is the same hinge.
      if (swap)
        s.set_hinge(1, 0, deg * std::numbers::pi / 180);
      else
        s.set_hinge(0, 1, deg * std::numbers::pi / 180);
      const SolveStats st = s.solve();
      EXPECT_TRUE(st.converged) << deg;
      const Eigen::MatrixX3d C = s.face_corners();
      const double got = fold_angle(C, 0, 1, m.V.row(3), m.V.row(0)) * 180 / std::numbers::pi;
      EXPECT_NEAR(got, deg, 1e-5) << "swap " << swap;
      // The two copies of the hinge edge meet.
      EXPECT_LT((C.row(3 * 0 + 0) - C.row(3 * 1 + 0)).norm(), 1e-7);
      EXPECT_LT((C.row(3 * 0 + 2) - C.row(3 * 1 + 1)).norm(), 1e-7);
      EXPECT_LT(st.energy_end, 1e-12);
    }
  }
}

TEST(PrimoSolver, FreeHingeKeepsOnlyTheEdgeTerm) {
  const Mesh m = grid(1, 1);
  PrimoOptions o;
  o.edge_weight = 10;
  PrimoSolver s(m.V, m.F, o);
  s.set_fixed(0, true);
  s.set_hinge(0, 1, 0.0, 0.0);
  // Any rotation about the shared edge costs nothing now.
  s.set_motion(1, RigidMotion::about_axis(m.V.row(0), m.V.row(3) - m.V.row(0), 1.1));
  EXPECT_LT(s.energy().total(), 1e-26);
  EXPECT_EQ(s.energy().face, 0);
  // A shift off the edge does cost (the edge term stays attached).
  s.set_motion(1, RigidMotion::translation(Eigen::Vector3d(0, 0, 0.1)));
  EXPECT_GT(s.energy().edge, 0);
  s.solve();
  EXPECT_LT(s.energy().total(), 1e-12);
}

TEST(PrimoSolver, PosedFacePairKeepsItsRelativePose) {
  // Three squares in a row; units {0,1}, {2,3}, {4,5}; face 3 folded 40°
  // about the diagonal of square 1 inside its unit, hinges with the same
  // angle on square 1's outer edges so its neighbours follow.
  const Mesh m = grid(3, 1);
  Eigen::VectorXi units(6);
  units << 0, 0, 1, 1, 2, 2;
  PrimoSolver s(m.V, m.F, {}, units);
  const Eigen::Vector3d a = m.V.row(m.F(2, 0)), c = m.V.row(m.F(2, 2));  // diagonal of square 1, face 2's order
  const double angle = 40 * std::numbers::pi / 180;
  // Face 2 runs the diagonal c→a; −angle about that direction folds face 3 toward face 2's normal.
  const RigidMotion pose = RigidMotion::about_axis(a, a - c, -angle);
  s.set_face_pose(3, pose);
  s.set_fixed(0, true);
  const SolveStats st = s.solve();
  EXPECT_TRUE(st.converged);
  const Eigen::MatrixX3d C = s.face_corners();
  // Within unit 1 the relative pose of faces 2 and 3 is the set pose.
  const RigidMotion& mo = s.motion(1);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT((C.row(9 + k).transpose() - mo.apply(pose.apply(m.V.row(m.F(3, k)).transpose()))).norm(), 1e-12);
    EXPECT_LT((C.row(6 + k).transpose() - mo.apply(m.V.row(m.F(2, k)).transpose())).norm(), 1e-12);
  }
  EXPECT_NEAR(fold_angle(C, 2, 3, c, a), angle, 1e-12);
  // The solve did something: unit 2 left the plane to meet the folded face.
  EXPECT_GT(s.vertices().col(2).cwiseAbs().maxCoeff(), 0.1);
  EXPECT_LT(st.energy_end, st.energy_start);
}

// Every prism randomly rotated, all moved to one point: the seed's robustness demo.
void scramble(PrimoSolver& s, const Mesh& m, unsigned seed) {
  std::mt19937 rng(seed);
  const Eigen::Vector3d target(0.1, -0.2, 0.3);
  for (int f = 0; f < s.num_faces(); ++f) {
    const Eigen::Vector3d c = (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))).transpose() / 3.0;
    RigidMotion mo;
    mo.R = random_rotation(rng);
    mo.t = target - mo.R * c;
    s.set_motion(s.unit_of_face(f), mo);
  }
}

TEST(PrimoSolver, ThreadCountDoesNotChangeABit) {
  const Mesh m = ellipsoid(6);  // 720 faces, above the parallel threshold
  Eigen::MatrixX3d out[3];
  std::vector<double> energies[3];
  for (int t = 1; t <= 3; ++t) {
    PrimoOptions o;
    o.threads = t;
    o.max_iterations = 6;
    o.edge_weight = 2;
    PrimoSolver s(m.V, m.F, o);
    scramble(s, m, 7);
    const SolveStats st = s.solve();
    for (const IterationStats& it : st.iterations) energies[t - 1].push_back(it.energy);
    out[t - 1] = s.vertices();
  }
  for (int t = 1; t < 3; ++t) {
    ASSERT_EQ(energies[t], energies[0]);
    EXPECT_EQ(std::memcmp(out[t].data(), out[0].data(), sizeof(double) * size_t(out[0].size())), 0);
  }
}

// The compressed strip under exact Newton with an acceleration, for 1, 2 and
// 3 threads: the same energies and vertices to the bit.
void expect_thread_count_bitwise(const Accelerate& accelerate, const Accelerated& accelerated) {
  const int nx = 48;
  const Mesh m = grid(nx, 4);  // 384 faces, above the parallel threshold
  Eigen::MatrixX3d out[3];
  std::vector<double> energies[3];
  int accelerated_steps = 0;
  for (int t = 1; t <= 3; ++t) {
    PrimoOptions o;
    o.threads = t;
    o.max_iterations = 30;
    o.negative_curvature = false;
    o.exact_hessian = true;
    accelerate(o);
    PrimoSolver s(m.V, m.F, o);
    hold_strip_ends(s, nx, RigidMotion{Eigen::Matrix3d::Identity(), Eigen::Vector3d(-0.15 * nx, 0, 0)});
    const SolveStats st = s.solve();
    for (const IterationStats& it : st.iterations) {
      energies[t - 1].push_back(it.energy);
      if (accelerated(it)) ++accelerated_steps;
    }
    out[t - 1] = s.vertices();
  }
  EXPECT_GT(accelerated_steps, 0);
  for (int t = 1; t < 3; ++t) {
    ASSERT_EQ(energies[t], energies[0]);
    EXPECT_EQ(std::memcmp(out[t].data(), out[0].data(), sizeof(double) * size_t(out[0].size())), 0);
  }
}

TEST(PrimoSolver, QuasiNewtonThreadCountDoesNotChangeABit) {
  expect_thread_count_bitwise([](PrimoOptions& o) { o.quasi_newton = 8; },
                              [](const IterationStats& it) { return it.secant_pairs > 0; });
}

TEST(PrimoSolver, AndersonThreadCountDoesNotChangeABit) {
  expect_thread_count_bitwise(
      [](PrimoOptions& o) {
        o.anderson = 3;
        o.reuse_factorization = false;
      },
      [](const IterationStats& it) { return it.anderson_columns > 0; });
}

// Truncated Newton and corrected steps, each on a fresh factor every iteration.
TEST(PrimoSolver, TruncatedNewtonAndCorrectedStepsThreadCountDoesNotChangeABit) {
  const std::pair<Accelerate, Accelerated> cases[] = {
      {[](PrimoOptions& o) { o.truncated_newton = 10; },
       [](const IterationStats& it) { return it.cg_iterations > 1; }},
      {[](PrimoOptions& o) { o.corrected_steps = 2; },
       [](const IterationStats& it) { return it.corrected_lambda > 0; }},
  };
  for (const auto& [accelerate, accelerated] : cases)
    expect_thread_count_bitwise(
        [&](PrimoOptions& o) {
          accelerate(o);
          o.reuse_factorization = false;
        },
        accelerated);
}

TEST(PrimoSolver, RecoversScrambledClosedMesh) {
  const Mesh m = ellipsoid(12);  // 2,880 faces, closed
  ASSERT_EQ(m.F.rows(), 2880);
  PrimoOptions o;
  o.max_iterations = 20;
  o.threads = 2;
  PrimoSolver s(m.V, m.F, o);
  scramble(s, m, 2026);
  const SolveStats st = s.solve();
  EXPECT_LE(int(st.iterations.size()), 20);
  const double dev = aligned_max_deviation(s.vertices(), m.V) / bbox_diagonal(m.V);
  EXPECT_LE(dev, 1e-3) << "energy " << st.energy_start << " -> " << st.energy_end << " in " << st.iterations.size()
                       << " iterations";
  for (const IterationStats& it : st.iterations)
    std::printf("  it %2d  E %.3e  lambda %.4g  halvings %d  asm %.4f fact %.4f solve %.4f proj %.4f s\n",
                it.iteration, it.energy, it.lambda, it.halvings, it.assembly_s, it.factorization_s, it.solve_s,
                it.projection_s);
  std::printf("  max deviation / bbox diagonal: %.3e\n", dev);
}

TEST(PrimoSolver, RecoversScrambleAroundAFixedUnit) {
  // With one unit fixed the shape comes back in place, not just up to a motion.
  const Mesh m = ellipsoid(8);
  PrimoSolver s(m.V, m.F);
  scramble(s, m, 99);
  s.set_fixed(0, true);
  s.set_motion(0, RigidMotion{});
  const SolveStats st = s.solve();
  EXPECT_TRUE(st.converged);
  EXPECT_LE(int(st.iterations.size()), 20);
  EXPECT_LE((s.vertices() - m.V).rowwise().norm().maxCoeff(), 1e-6 * bbox_diagonal(m.V));
}

// A kept consensus restart is the solve's first iteration: one iteration
// per solve() shows the restart's shape before any factorisation, and the
// next call takes the Newton step.
TEST(PrimoSolver, KeptRestartIsTheFirstIterationAndNeedsNoFactorisation) {
  const Mesh m = ellipsoid(8);
  PrimoOptions o;
  o.max_iterations = 1;
  PrimoSolver s(m.V, m.F, o);
  scramble(s, m, 99);
  s.set_fixed(0, true);
  s.set_motion(0, RigidMotion{});
  const SolveStats first = s.solve();
  ASSERT_TRUE(first.restarted);
  ASSERT_EQ(first.iterations.size(), 1u);
  EXPECT_TRUE(first.iterations[0].restart);
  EXPECT_EQ(first.factorizations, 0);
  EXPECT_LT(first.energy_end, first.energy_start);
  EXPECT_EQ(first.iterations[0].energy, first.energy_end);
  const SolveStats second = s.solve();
  EXPECT_FALSE(second.restarted);
  ASSERT_EQ(second.iterations.size(), 1u);
  EXPECT_FALSE(second.iterations[0].restart);
  EXPECT_EQ(second.factorizations, 1);
  EXPECT_LT(second.energy_end, first.energy_end);
}

TEST(PrimoSolver, LocalSweepsLowerTheEnergyBeforeTheGlobalStep) {
  const int nx = 10;
  const Mesh m = grid(nx, 3);
  PrimoOptions o;
  o.max_iterations = 1;
  o.local_sweeps = 8;
  o.restart_angle = 0;
  PrimoSolver s(m.V, m.F, o);
  std::mt19937 rng(15);
  for (int u = 0; u < s.num_units(); ++u) s.set_motion(u, random_motion(rng, 0.5, 0.1));
  const SolveStats st = s.solve();
  ASSERT_EQ(st.iterations.size(), 1u);
  EXPECT_GT(st.iterations[0].local_sweeps, 0);
  EXPECT_LT(st.iterations[0].energy, st.energy_start);
}

TEST(PrimoSolver, NonFiniteStateIsAnError) {
  const Mesh m = grid(2, 2);
  PrimoSolver s(m.V, m.F);
  s.set_motion(3, RigidMotion::translation(Eigen::Vector3d(std::nan(""), 0, 0)));
  try {
    s.solve();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("solver diverged: non-finite energy at iteration 0"), std::string::npos);
  }
  EXPECT_TRUE(std::isnan(s.motion(3).t.x()));  // state left as it was
}

std::string error_of(const Mesh& m, const Eigen::VectorXi& units = {}) {
  return test::error_message([&] { PrimoSolver s(m.V, m.F, {}, units); });
}

TEST(PrimoSolver, BadInputNamesTheFace) {
  Mesh m = grid(2, 2);
  Mesh degenerate = m;
  degenerate.V.row(degenerate.F(5, 2)) =
      0.5 * (degenerate.V.row(degenerate.F(5, 0)) + degenerate.V.row(degenerate.F(5, 1)));
  EXPECT_NE(error_of(degenerate).find("degenerate"), std::string::npos);
  EXPECT_NE(error_of(degenerate).find("face"), std::string::npos);
  Mesh repeated = m;
  repeated.F(4, 1) = repeated.F(4, 0);
  EXPECT_NE(error_of(repeated).find("degenerate face: repeated vertex ("), std::string::npos);
  EXPECT_NE(error_of(repeated).find(" (face 4)"), std::string::npos);
  // A third face on the diagonal of square 0 (edge 0-4).
  Mesh fin = m;
  fin.V.conservativeResize(fin.V.rows() + 1, 3);
  fin.V.row(fin.V.rows() - 1) = Eigen::RowVector3d(0.5, 0.5, 1);
  fin.F.conservativeResize(fin.F.rows() + 1, 3);
  fin.F.row(fin.F.rows() - 1) = Eigen::RowVector3i(0, 4, int(fin.V.rows()) - 1);
  EXPECT_NE(error_of(fin).find("non-manifold edge"), std::string::npos) << error_of(fin);
  Eigen::VectorXi units = Eigen::VectorXi::Zero(m.F.rows());
  units(3) = -1;
  EXPECT_NE(error_of(m, units).find("unit id -1 out of range (face 3)"), std::string::npos);
  // Faces 0 and 7 (opposite corners of the grid) in one unit: not edge-connected.
  units.setLinSpaced(int(m.F.rows()), 0, int(m.F.rows()) - 1);
  units(7) = 0;
  units(0) = 0;
  EXPECT_NE(error_of(m, units).find("not edge-connected"), std::string::npos) << error_of(m, units);
  PrimoSolver s(m.V, m.F);
  EXPECT_THROW(s.set_hinge(0, 7, 0.5), Error);
}

}  // namespace
}  // namespace cf::primo
