#include "primo/primo_solver.h"

#include <Eigen/CholmodSupport>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "primo/bilinear_energy.h"
#include "primo/horn_fit.h"
#include "primo/mesh_topology.h"
#include "util/check.h"
#include "util/disjoint_sets.h"
#include "util/error.h"
#include "util/timer.h"

// OpenBLAS runs CHOLMOD's supernodal kernels; its own threads would make the
// factor depend on the thread count (and fight TBB for the cores).
extern "C" void openblas_set_num_threads(int num_threads);

namespace cf::primo {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Block6 = Eigen::Matrix<double, 6, 6>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using SparseLower = Eigen::SparseMatrix<double>;

Matrix3d cross_matrix(const Vector3d& a) {
  Matrix3d m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

// Points per coupling: 4 Gauss points of the side patch (face term), then 2
// of the mid-surface edge (edge term). With weights ¼ and ½ they integrate
// the closed forms of bilinear_energy.h exactly.
constexpr int kPoints = 6;

// One interior edge between faces of different units.
struct Coupling {
  int ua = -1, ub = -1;  // units of face_a, face_b
  int edge = -1;         // index into MeshTopology::interior_edges
  double w = 0;          // rest |e|² / (A_a + A_b)
  double hinge_angle = 0, hinge_weight = 1;
  std::array<Vector3d, kPoints> pa, pb;  // points in the unit frames (face pose applied)
  std::array<double, kPoints> alpha{};   // weight of each point pair (all factors)
};

// What one coupling contributes to the system at the current state, written
// to its own slot so assembly is the same whatever the thread count.
struct CouplingTerms {
  double S0 = 0;
  Vector3d sa, sb;     // Σ α a, Σ α b (a, b: points relative to the unit centroids)
  Matrix3d Ma, Mb, C;  // Σ α a aᵀ, Σ α b bᵀ, Σ α a bᵀ
  Vector3d ga, gb, gt; // Σ α a×d, Σ α b×d, Σ α d (d = X − Y)
  Matrix3d Da, Db;     // Σ α d aᵀ, Σ α d bᵀ: the residuals' rotational curvature
};

// Second-order term of E along rigid motions about the centroid: a point a
// turns by ½ ω×(ω×a) beyond the linear step, which adds ωᵀ K ω with
// K = sym(Σ α d aᵀ) − (Σ α d·a) I (sign flipped for the other side).
Matrix3d curvature_block(const Matrix3d& D) {
  return 0.5 * (D + D.transpose()) - D.trace() * Matrix3d::Identity();
}

struct Unit {
  std::vector<int> faces;
  Vector3d c_local = Vector3d::Zero();    // weighted centroid of the prism points, unit frame
  Matrix3d cov_local = Matrix3d::Zero();  // Σ w (x−c)(x−c)ᵀ about it
  bool fixed = false;
};

// Off-diagonal 6×6 block of the lower triangle: rows of unit q, columns of unit p, p < q.
struct PairBlock {
  int p = -1, q = -1;
  std::vector<int> couplings;
  std::array<int, 6> offset{};  // value-array offset of (row 6q, col 6p + j)
};

Block6 diagonal_block(double S0, const Vector3d& s, const Matrix3d& M) {
  Block6 H;
  H.topLeftCorner<3, 3>() = M.trace() * Matrix3d::Identity() - M;
  H.topRightCorner<3, 3>() = cross_matrix(s);
  H.bottomLeftCorner<3, 3>() = -cross_matrix(s);
  H.bottomRightCorner<3, 3>() = S0 * Matrix3d::Identity();
  return H;
}

// ∂²E/∂u_a∂u_b of one coupling (rows: unit a).
Block6 coupling_block(const CouplingTerms& t) {
  Block6 H;
  H.topLeftCorner<3, 3>() = -(t.C.trace() * Matrix3d::Identity() - t.C.transpose());
  H.topRightCorner<3, 3>() = -cross_matrix(t.sa);
  H.bottomLeftCorner<3, 3>() = cross_matrix(t.sb);
  H.bottomRightCorner<3, 3>() = -t.S0 * Matrix3d::Identity();
  return H;
}

}  // namespace

struct PrimoSolver::Impl {
  PrimoOptions opt;
  Eigen::MatrixX3d V;
  Eigen::MatrixX3i F;
  MeshTopology topo;
  double h = 0;
  double energy_floor = 0;
  std::vector<int> face_unit;
  std::vector<Unit> units;
  std::vector<RigidMotion> face_pose, motion;
  std::vector<Coupling> couplings;
  std::vector<int> coupling_of_edge;                      // per interior edge, -1 inside a unit
  std::vector<std::vector<int>> edges_of_face;            // interior edges around each face
  std::vector<std::vector<std::pair<int, int>>> unit_couplings;  // (coupling, side 0 = a, 1 = b)
  std::vector<PairBlock> blocks;
  std::vector<std::array<int, 6>> diag_offset;  // per unit: offset of (6u+j, 6u+j)
  std::vector<std::vector<int>> colours;         // units by greedy colour of the coupling graph

  SparseLower A;  // lower triangle of the damped system, fixed pattern
  Eigen::CholmodSupernodalLLT<SparseLower, Eigen::Lower> chol;
  bool factor_valid = false;

  // Scratch, sized once.
  std::vector<CouplingTerms> terms;
  std::vector<Block6> diag;
  std::vector<Vector3d> centroid;
  Eigen::VectorXd g;
  std::vector<double> e_face, e_edge;

  std::unique_ptr<tbb::task_arena> arena;

  // Step-control state carried across solve() calls (see solve()).
  struct RunState {
    bool need_refactor = false;  // the lagged factor proved stale
    double prev_decrement = std::numeric_limits<double>::infinity();  // last Newton decrement −gᵀu
    double fresh_gain = 0;  // relative energy decrease of the last freshly factored step (lag_min_gain)
    int iterations = 0;     // accepted iterations since the change (lag_min_gain)
    // Gauss–Newton until a fresh step overshoots (needs a halving): then the
    // residuals' curvature matters (a stressed equilibrium) and stays on.
    bool curvature = false;
    bool far = true;  // run local sweeps before the next global step
  } run;
  // The caller changed the problem (poses, hinges, motions, fixed units):
  // start step control afresh; the factor stays usable as a lagged one.
  void problem_changed() {
    const bool stale = run.need_refactor;
    run = RunState{};
    run.need_refactor = stale;
  }

  // Rotation consensus restart: a scalar weighted graph Laplacian over the
  // units, lower triangle, pattern and symbolic analysis built on first use.
  SparseLower L;
  Eigen::CholmodSupernodalLLT<SparseLower, Eigen::Lower> L_chol;
  std::vector<int> L_diag_offset, L_block_offset;
  bool L_analysed = false;

  template <typename Fn>
  void parallel(int n, const Fn& fn) const {
    if (opt.threads <= 1 || n < 256) {
      for (int i = 0; i < n; ++i) fn(i);
      return;
    }
    arena->execute([&] {
      tbb::parallel_for(tbb::blocked_range<int>(0, n, 64), [&](const tbb::blocked_range<int>& r) {
        for (int i = r.begin(); i < r.end(); ++i) fn(i);
      });
    });
  }

  int num_units() const { return int(units.size()); }

  // ---- rest geometry -------------------------------------------------------

  void build_coupling_points(Coupling& c) const {
    const InteriorEdge& ie = topo.interior_edges[size_t(c.edge)];
    const Vector3d p0 = V.row(ie.v0), p1 = V.row(ie.v1);
    const Vector3d axis = (p1 - p0).normalized();
    for (int side = 0; side < 2; ++side) {
      const int f = side == 0 ? ie.face_a : ie.face_b;
      // Soft hinge: a's offsets turn by −θ/2, b's by +θ/2 about a's edge
      // direction, so they meet on the bisector once b is folded by θ toward
      // a's normal (a rotation by −θ about that axis).
      const Matrix3d turn = Eigen::AngleAxisd((side == 0 ? -0.5 : 0.5) * c.hinge_angle, axis).toRotationMatrix();
      const RigidMotion& pose = face_pose[size_t(f)];
      std::array<std::array<Vector3d, 2>, 2> P;  // [k along edge][l: 0 bottom, 1 top]
      std::array<Vector3d, 2> M;
      for (int k = 0; k < 2; ++k) {
        const int v = k == 0 ? ie.v0 : ie.v1;
        const Vector3d x = V.row(v);
        const Vector3d n = turn * Vector3d(topo.vertex_normals.row(v));
        P[size_t(k)][0] = pose.apply(x - h * n);
        P[size_t(k)][1] = pose.apply(x + h * n);
        M[size_t(k)] = pose.apply(x);
      }
      std::array<Vector3d, kPoints>& out = side == 0 ? c.pa : c.pb;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
          const double s = kGauss2[size_t(i)], t = kGauss2[size_t(j)];
          out[size_t(2 * i + j)] = (1 - s) * (1 - t) * P[0][0] + s * (1 - t) * P[1][0] + (1 - s) * t * P[0][1] +
                                   s * t * P[1][1];
        }
      for (int i = 0; i < 2; ++i) {
        const double s = kGauss2[size_t(i)];
        out[size_t(4 + i)] = (1 - s) * M[0] + s * M[1];
      }
    }
    const double face = c.w * opt.face_weight * c.hinge_weight * 0.25;
    const double edge = c.w * opt.edge_weight * 0.5;
    for (int q = 0; q < 4; ++q) c.alpha[size_t(q)] = face;
    for (int q = 4; q < 6; ++q) c.alpha[size_t(q)] = edge;
  }

  // Weighted centroid and covariance of a unit's prism side patches (4 Gauss
  // points of weight ¼ per side patch: the bilinear patch weights), the point
  // set the rigid projection fits.
  void build_unit_moments(Unit& u) const {
    std::vector<Vector3d> pts;
    pts.reserve(u.faces.size() * 12);
    for (const int f : u.faces) {
      const RigidMotion& pose = face_pose[size_t(f)];
      std::array<Vector3d, 3> bot, top;
      for (int k = 0; k < 3; ++k) {
        const Vector3d x = V.row(F(f, k)), n = topo.vertex_normals.row(F(f, k));
        bot[size_t(k)] = pose.apply(x - h * n);
        top[size_t(k)] = pose.apply(x + h * n);
      }
      for (int k = 0; k < 3; ++k) {
        const int k1 = (k + 1) % 3;
        for (const double s : kGauss2)
          for (const double t : kGauss2)
            pts.push_back((1 - s) * (1 - t) * bot[size_t(k)] + s * (1 - t) * bot[size_t(k1)] +
                          (1 - s) * t * top[size_t(k)] + s * t * top[size_t(k1)]);
      }
    }
    Vector3d c = Vector3d::Zero();
    for (const Vector3d& p : pts) c += p;
    c /= double(pts.size());
    Matrix3d cov = Matrix3d::Zero();
    for (const Vector3d& p : pts) cov += 0.25 * (p - c) * (p - c).transpose();
    u.c_local = c;
    u.cov_local = cov;
  }

  // ---- energy --------------------------------------------------------------

  void coupling_energy(int ci, const std::vector<RigidMotion>& mo, double& ef, double& ee) const {
    const Coupling& c = couplings[size_t(ci)];
    const RigidMotion &ma = mo[size_t(c.ua)], &mb = mo[size_t(c.ub)];
    ef = ee = 0;
    for (int q = 0; q < kPoints; ++q) {
      const Vector3d d = ma.apply(c.pa[size_t(q)]) - mb.apply(c.pb[size_t(q)]);
      (q < 4 ? ef : ee) += c.alpha[size_t(q)] * d.squaredNorm();
    }
  }

  // Per-coupling slots, then a sum in coupling order: thread-count independent.
  PrimoEnergy energy_of(const std::vector<RigidMotion>& mo) {
    parallel(int(couplings.size()), [&](int ci) { coupling_energy(ci, mo, e_face[size_t(ci)], e_edge[size_t(ci)]); });
    PrimoEnergy e;
    for (size_t ci = 0; ci < couplings.size(); ++ci) {
      e.face += e_face[ci];
      e.edge += e_edge[ci];
    }
    return e;
  }

  // ---- assembly ------------------------------------------------------------

  Vector3d world_centroid(int u) const { return motion[size_t(u)].apply(units[size_t(u)].c_local); }

  void compute_terms() {
    parallel(num_units(), [&](int u) { centroid[size_t(u)] = world_centroid(u); });
    parallel(int(couplings.size()), [&](int ci) {
      const Coupling& c = couplings[size_t(ci)];
      const RigidMotion &ma = motion[size_t(c.ua)], &mb = motion[size_t(c.ub)];
      const Vector3d &ca = centroid[size_t(c.ua)], &cb = centroid[size_t(c.ub)];
      CouplingTerms t;
      t.sa.setZero();
      t.sb.setZero();
      t.Ma.setZero();
      t.Mb.setZero();
      t.C.setZero();
      t.ga.setZero();
      t.gb.setZero();
      t.gt.setZero();
      t.Da.setZero();
      t.Db.setZero();
      for (int q = 0; q < kPoints; ++q) {
        const double al = c.alpha[size_t(q)];
        if (al == 0) continue;
        const Vector3d X = ma.apply(c.pa[size_t(q)]), Y = mb.apply(c.pb[size_t(q)]);
        const Vector3d a = X - ca, b = Y - cb, d = X - Y;
        t.S0 += al;
        t.sa += al * a;
        t.sb += al * b;
        t.Ma += al * a * a.transpose();
        t.Mb += al * b * b.transpose();
        t.C += al * a * b.transpose();
        t.ga += al * a.cross(d);
        t.gb += al * b.cross(d);
        t.gt += al * d;
        t.Da += al * d * a.transpose();
        t.Db += al * d * b.transpose();
      }
      terms[size_t(ci)] = t;
    });
  }

  enum class Curvature { none, exact, clamped };

  // Undamped diagonal block and gradient of unit u, summed over its couplings
  // in a fixed order. Curvature: none (Gauss–Newton), exact (+K), or clamped
  // (+K with its negative eigenvalues dropped, which keeps H SPD).
  void unit_block(int u, Block6& H, Vector6& gu, Curvature curvature = Curvature::none) const {
    H.setZero();
    gu.setZero();
    Matrix3d K = Matrix3d::Zero();
    for (const auto& [ci, side] : unit_couplings[size_t(u)]) {
      const CouplingTerms& t = terms[size_t(ci)];
      if (side == 0) {
        H += diagonal_block(t.S0, t.sa, t.Ma);
        gu.head<3>() += t.ga;
        gu.tail<3>() += t.gt;
        K += curvature_block(t.Da);
      } else {
        H += diagonal_block(t.S0, t.sb, t.Mb);
        gu.head<3>() -= t.gb;
        gu.tail<3>() -= t.gt;
        K -= curvature_block(t.Db);
      }
    }
    if (curvature == Curvature::exact) {
      H.topLeftCorner<3, 3>() += K;
    } else if (curvature == Curvature::clamped) {
      Eigen::SelfAdjointEigenSolver<Matrix3d> eig(K);
      const Vector3d lam = eig.eigenvalues().cwiseMax(0.0);
      H.topLeftCorner<3, 3>() += eig.eigenvectors() * lam.asDiagonal() * eig.eigenvectors().transpose();
    }
  }

  // The block H_qp (rows unit q, columns unit p) of a pair, undamped.
  Block6 pair_block(const PairBlock& b) const {
    Block6 H = Block6::Zero();
    for (const int ci : b.couplings) {
      const Coupling& c = couplings[size_t(ci)];
      const Block6 Hab = coupling_block(terms[size_t(ci)]);
      if (c.ua == b.q) H += Hab;
      else H += Hab.transpose();
    }
    return H;
  }

  // Gradient always; the damped matrix into A's fixed value slots when
  // with_matrix. Fixed units become identity rows with a zero right-hand side
  // (u = 0 exactly), which keeps one sparsity pattern for any fixed set.
  void assemble(bool with_matrix, double damping, bool curvature) {
    compute_terms();
    const int nu = num_units();
    parallel(nu, [&](int u) {
      Vector6 gu;
      unit_block(u, diag[size_t(u)], gu, curvature ? Curvature::clamped : Curvature::none);
      if (units[size_t(u)].fixed) gu.setZero();
      g.segment<6>(6 * u) = gu;
    });
    if (!with_matrix) return;
    // Damping scale: mean diagonal entry of each kind over the free units.
    double rot = 0, tra = 0;
    int free_units = 0;
    for (int u = 0; u < nu; ++u) {
      if (units[size_t(u)].fixed) continue;
      ++free_units;
      for (int k = 0; k < 3; ++k) {
        rot += diag[size_t(u)](k, k);
        tra += diag[size_t(u)](3 + k, 3 + k);
      }
    }
    if (free_units > 0) {
      rot /= 3.0 * free_units;
      tra /= 3.0 * free_units;
    }
    double* val = A.valuePtr();
    parallel(nu, [&](int u) {
      Block6 D = diag[size_t(u)];
      if (units[size_t(u)].fixed) {
        D.setIdentity();
      } else {
        for (int k = 0; k < 6; ++k) D(k, k) += damping * (D(k, k) + (k < 3 ? rot : tra));
      }
      const std::array<int, 6>& off = diag_offset[size_t(u)];
      for (int j = 0; j < 6; ++j)
        for (int i = j; i < 6; ++i) val[off[size_t(j)] + (i - j)] = D(i, j);
    });
    parallel(int(blocks.size()), [&](int bi) {
      const PairBlock& b = blocks[size_t(bi)];
      Block6 H = Block6::Zero();
      if (!units[size_t(b.p)].fixed && !units[size_t(b.q)].fixed) H = pair_block(b);
      for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 6; ++i) val[b.offset[size_t(j)] + i] = H(i, j);
    });
  }

  // ---- projection ----------------------------------------------------------

  // Every free unit's corners moved by λ J u, fitted back to a rigid motion
  // (Horn) and composed with its current one. The step map x ↦ c + λv +
  // (I + λ[ω]×)(x − c) is affine, so the fit's cross-covariance over the
  // unit's points is S = C (I + λ[ω]×)ᵀ with C their covariance: exact, and
  // independent of how many faces the unit has.
  void project(const Eigen::VectorXd& u, double lambda, std::vector<RigidMotion>& out) const {
    parallel(num_units(), [&](int k) {
      const Unit& un = units[size_t(k)];
      const RigidMotion& m = motion[size_t(k)];
      if (un.fixed) {
        out[size_t(k)] = m;
        return;
      }
      const Vector3d w = u.segment<3>(6 * k), v = u.segment<3>(6 * k + 3);
      const Vector3d c = centroid[size_t(k)];
      const Matrix3d C = m.R * un.cov_local * m.R.transpose();
      const Matrix3d Mstep = Matrix3d::Identity() + lambda * cross_matrix(w);
      const Matrix3d Rfit = horn_rotation(C * Mstep.transpose());
      const Vector3d tfit = c + lambda * v - Rfit * c;
      RigidMotion next;
      // Re-orthonormalise through the quaternion so rounding does not pile up
      // over many compositions.
      next.R = Eigen::Quaterniond(Rfit * m.R).normalized().toRotationMatrix();
      next.t = Rfit * m.t + tfit;
      out[size_t(k)] = next;
    });
  }

  // ---- local shape matching -------------------------------------------------

  // The exact minimiser of E over unit k's motion with every other unit held
  // (weighted Procrustes onto its neighbours' matching points, Horn), plus a
  // 1e-9 pull toward its current motion so a unit held by collinear points
  // only keeps its free rotation. Large rotations are exact here, where the
  // linearised global step can only take atan-sized ones.
  RigidMotion local_fit(int k, const std::vector<RigidMotion>& mo) const {
    const Unit& un = units[size_t(k)];
    double W = 0;
    Vector3d sp = Vector3d::Zero(), sy = Vector3d::Zero();
    Matrix3d Spy = Matrix3d::Zero();
    for (const auto& [ci, side] : unit_couplings[size_t(k)]) {
      const Coupling& c = couplings[size_t(ci)];
      const RigidMotion& other = mo[size_t(side == 0 ? c.ub : c.ua)];
      const std::array<Vector3d, kPoints>& own = side == 0 ? c.pa : c.pb;
      const std::array<Vector3d, kPoints>& theirs = side == 0 ? c.pb : c.pa;
      for (int q = 0; q < kPoints; ++q) {
        const double al = c.alpha[size_t(q)];
        if (al == 0) continue;
        const Vector3d p = own[size_t(q)], y = other.apply(theirs[size_t(q)]);
        W += al;
        sp += al * p;
        sy += al * y;
        Spy += al * p * y.transpose();
      }
    }
    const RigidMotion& cur = mo[size_t(k)];
    const double w_points = 3.0 * double(un.faces.size());  // Σ of the projection point weights
    const double beta = (W > 0 ? 1e-9 * W : 1.0) / w_points;
    const Vector3d cl = un.c_local;
    W += beta * w_points;
    sp += beta * w_points * cl;
    sy += beta * w_points * cur.apply(cl);
    Spy += beta * ((un.cov_local + w_points * cl * cl.transpose()) * cur.R.transpose() +
                   w_points * cl * cur.t.transpose());
    const Vector3d cp = sp / W, cy = sy / W;
    RigidMotion fit;
    fit.R = horn_rotation(Spy - W * cp * cy.transpose());
    fit.t = cy - fit.R * cp;
    return fit;
  }

  // One Gauss–Seidel sweep of local fits over the colour classes: units of
  // one colour share no coupling, so each class updates in parallel and the
  // result does not depend on the thread count. Every fit lowers E (up to the
  // 1e-9 pull), so a sweep is a descent step.
  void local_sweep(std::vector<RigidMotion>& mo) const {
    for (const std::vector<int>& colour : colours)
      parallel(int(colour.size()), [&](int i) {
        const int k = colour[size_t(i)];
        if (!units[size_t(k)].fixed) mo[size_t(k)] = local_fit(k, mo);
      });
  }

  // ---- rotation consensus restart ---------------------------------------------

  // Weighted mean rotation mismatch (radians) between the faces of the
  // couplings without a hinge angle: how far the state is from any smooth
  // rotation field.
  double mean_rotation_mismatch() const {
    double sum = 0, weight = 0;
    for (const Coupling& c : couplings) {
      if (c.hinge_angle != 0) continue;
      double w = 0;
      for (const double al : c.alpha) w += al;
      // Compare the faces' world rotations (unit motion after face pose), so
      // a posed crease pair that matches its neighbours counts as agreeing.
      const InteriorEdge& ie = topo.interior_edges[size_t(c.edge)];
      const Matrix3d Ra = motion[size_t(c.ua)].R * face_pose[size_t(ie.face_a)].R;
      const Matrix3d Rb = motion[size_t(c.ub)].R * face_pose[size_t(ie.face_b)].R;
      const Matrix3d Rrel = Ra * Rb.transpose();
      sum += w * Eigen::AngleAxisd(Rrel).angle();
      weight += w;
    }
    return weight > 0 ? sum / weight : 0;
  }

  // Far from rest (a scrambled mesh, a handle turned a long way) the
  // linearised step needs many iterations to undo large rotations. This
  // restart replaces every free unit's rotation by the projection onto SO(3)
  // of the smoothest field of 3×3 matrices (the weighted graph Laplacian's
  // harmonic field with fixed units as boundary values, pulled by 1e-8
  // toward the current rotations so it is defined with no fixed unit), then
  // solves the translations exactly for those rotations (E is quadratic in
  // them). The caller keeps the result only if the energy drops.
  void consensus_restart(std::vector<RigidMotion>& out) {
    const int nu = num_units();
    if (!L_analysed) {
      std::vector<Eigen::Triplet<double>> trip;
      for (int u = 0; u < nu; ++u) trip.emplace_back(u, u, 1.0);
      for (const PairBlock& b : blocks) trip.emplace_back(b.q, b.p, 0.0);
      L.resize(nu, nu);
      L.setFromTriplets(trip.begin(), trip.end());
      L.makeCompressed();
      const auto offset_of = [&](int row, int col) {
        const int* inner = L.innerIndexPtr();
        const int* it = std::lower_bound(inner + L.outerIndexPtr()[col], inner + L.outerIndexPtr()[col + 1], row);
        CHECK(*it == row);
        return int(it - inner);
      };
      L_diag_offset.resize(size_t(nu));
      for (int u = 0; u < nu; ++u) L_diag_offset[size_t(u)] = offset_of(u, u);
      L_block_offset.resize(blocks.size());
      for (size_t bi = 0; bi < blocks.size(); ++bi) L_block_offset[bi] = offset_of(blocks[bi].q, blocks[bi].p);
      L_chol.analyzePattern(L);
      L_analysed = true;
    }
    constexpr double mu = 1e-8;
    std::vector<double> degree(size_t(nu), 0.0), pair_weight(blocks.size(), 0.0);
    for (size_t bi = 0; bi < blocks.size(); ++bi) {
      for (const int ci : blocks[bi].couplings)
        for (const double al : couplings[size_t(ci)].alpha) pair_weight[bi] += al;
      degree[size_t(blocks[bi].p)] += pair_weight[bi];
      degree[size_t(blocks[bi].q)] += pair_weight[bi];
    }
    double* val = L.valuePtr();
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nu, 9);
    for (int u = 0; u < nu; ++u) {
      const bool fixed = units[size_t(u)].fixed || degree[size_t(u)] == 0;
      val[L_diag_offset[size_t(u)]] = fixed ? 1.0 : degree[size_t(u)] * (1 + mu);
      const Matrix3d& R = motion[size_t(u)].R;
      const Eigen::Map<const Eigen::Matrix<double, 1, 9>> r(R.data());
      rhs.row(u) = (fixed ? 1.0 : mu * degree[size_t(u)]) * r;
    }
    const auto is_held = [&](int u) { return units[size_t(u)].fixed || degree[size_t(u)] == 0; };
    for (size_t bi = 0; bi < blocks.size(); ++bi) {
      const PairBlock& b = blocks[bi];
      const bool hp = is_held(b.p), hq = is_held(b.q);
      val[L_block_offset[bi]] = (hp || hq) ? 0.0 : -pair_weight[bi];
      // Boundary values move to the right-hand side.
      if (hp && !hq) rhs.row(b.q) += pair_weight[bi] * rhs.row(b.p);
      if (hq && !hp) rhs.row(b.p) += pair_weight[bi] * rhs.row(b.q);
    }
    L_chol.factorize(L);
    if (L_chol.info() != Eigen::Success) {
      out = motion;
      return;
    }
    const Eigen::MatrixXd X = L_chol.solve(rhs);
    out = motion;
    for (int u = 0; u < nu; ++u) {
      if (is_held(u)) continue;
      const Eigen::Matrix<double, 1, 9> xu = X.row(u);
      const Matrix3d Xm = Eigen::Map<const Matrix3d>(xu.data());
      out[size_t(u)].R = horn_rotation(Xm.transpose());  // nearest rotation: max tr(Rᵀ X)
      // Keep the unit's centroid while its rotation changes.
      out[size_t(u)].t = world_centroid(u) - out[size_t(u)].R * units[size_t(u)].c_local;
    }
    // Translations: minimise E over them exactly for the new rotations.
    Eigen::MatrixXd trhs = Eigen::MatrixXd::Zero(nu, 3);
    for (int u = 0; u < nu; ++u)
      trhs.row(u) = (is_held(u) ? 1.0 : mu * degree[size_t(u)]) * out[size_t(u)].t.transpose();
    for (const Coupling& c : couplings) {
      Vector3d e = Vector3d::Zero();  // Σ α (R_a p − R_b q)
      for (int q = 0; q < kPoints; ++q)
        e += c.alpha[size_t(q)] * (out[size_t(c.ua)].R * c.pa[size_t(q)] - out[size_t(c.ub)].R * c.pb[size_t(q)]);
      if (!is_held(c.ua)) trhs.row(c.ua) -= e.transpose();
      if (!is_held(c.ub)) trhs.row(c.ub) += e.transpose();
    }
    for (size_t bi = 0; bi < blocks.size(); ++bi) {
      const PairBlock& b = blocks[bi];
      const bool hp = is_held(b.p), hq = is_held(b.q);
      if (hp && !hq) trhs.row(b.q) += pair_weight[bi] * out[size_t(b.p)].t.transpose();
      if (hq && !hp) trhs.row(b.p) += pair_weight[bi] * out[size_t(b.q)].t.transpose();
    }
    const Eigen::MatrixXd T = L_chol.solve(trhs);
    for (int u = 0; u < nu; ++u)
      if (!is_held(u)) out[size_t(u)].t = T.row(u).transpose();
  }

  // ---- setup ---------------------------------------------------------------

  void build_pattern() {
    const int nu = num_units();
    std::vector<std::array<int, 3>> pairs;  // (p, q, coupling), p < q
    for (int ci = 0; ci < int(couplings.size()); ++ci) {
      const Coupling& c = couplings[size_t(ci)];
      pairs.push_back({std::min(c.ua, c.ub), std::max(c.ua, c.ub), ci});
    }
    std::sort(pairs.begin(), pairs.end());
    for (size_t i = 0; i < pairs.size();) {
      PairBlock b;
      b.p = pairs[i][0];
      b.q = pairs[i][1];
      for (; i < pairs.size() && pairs[i][0] == b.p && pairs[i][1] == b.q; ++i) b.couplings.push_back(pairs[i][2]);
      blocks.push_back(std::move(b));
    }
    // Greedy colouring in unit order (deterministic).
    {
      std::vector<std::vector<int>> neighbours(static_cast<size_t>(nu));
      for (const PairBlock& b : blocks) {
        neighbours[size_t(b.p)].push_back(b.q);
        neighbours[size_t(b.q)].push_back(b.p);
      }
      std::vector<int> colour(static_cast<size_t>(nu), -1);
      for (int u = 0; u < nu; ++u) {
        std::vector<char> used(neighbours[size_t(u)].size() + 1, 0);
        for (const int v : neighbours[size_t(u)])
          if (colour[size_t(v)] >= 0 && colour[size_t(v)] < int(used.size())) used[size_t(colour[size_t(v)])] = 1;
        int c = 0;
        while (used[size_t(c)]) ++c;
        colour[size_t(u)] = c;
        if (c >= int(colours.size())) colours.resize(size_t(c) + 1);
        colours[size_t(c)].push_back(u);
      }
    }
    std::vector<Eigen::Triplet<double>> trip;
    trip.reserve(size_t(nu) * 21 + blocks.size() * 36);
    for (int u = 0; u < nu; ++u)
      for (int j = 0; j < 6; ++j)
        for (int i = j; i < 6; ++i) trip.emplace_back(6 * u + i, 6 * u + j, 1.0);
    for (const PairBlock& b : blocks)
      for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 6; ++i) trip.emplace_back(6 * b.q + i, 6 * b.p + j, 0.0);
    A.resize(6 * nu, 6 * nu);
    A.setFromTriplets(trip.begin(), trip.end());
    A.makeCompressed();
    const auto offset_of = [&](int row, int col) {
      const int* inner = A.innerIndexPtr();
      const int* begin = inner + A.outerIndexPtr()[col];
      const int* end = inner + A.outerIndexPtr()[col + 1];
      const int* it = std::lower_bound(begin, end, row);
      CHECK(it != end && *it == row);
      return int(it - inner);
    };
    diag_offset.resize(size_t(nu));
    for (int u = 0; u < nu; ++u)
      for (int j = 0; j < 6; ++j) {
        diag_offset[size_t(u)][size_t(j)] = offset_of(6 * u + j, 6 * u + j);
        // Rows j..5 of the diagonal block must follow contiguously.
        CHECK_EQ(offset_of(6 * u + 5, 6 * u + j), diag_offset[size_t(u)][size_t(j)] + 5 - j);
      }
    for (PairBlock& b : blocks)
      for (int j = 0; j < 6; ++j) {
        b.offset[size_t(j)] = offset_of(6 * b.q, 6 * b.p + j);
        CHECK_EQ(offset_of(6 * b.q + 5, 6 * b.p + j), b.offset[size_t(j)] + 5);
      }
    chol.analyzePattern(A);
    CHECK(chol.info() == Eigen::Success);
  }
};

// ---- public interface --------------------------------------------------------

PrimoSolver::PrimoSolver(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const PrimoOptions& options,
                         const Eigen::VectorXi& face_unit)
    : m(std::make_unique<Impl>()) {
  openblas_set_num_threads(1);
  Impl& s = *m;
  s.opt = options;
  if (options.threads < 1) throw Error("PrimoSolver: threads must be at least 1");
  if (!(options.face_weight >= 0) || !(options.edge_weight >= 0))
    throw Error("PrimoSolver: face_weight and edge_weight must be non-negative");
  if (!(options.face_weight + options.edge_weight > 0))
    throw Error("PrimoSolver: face_weight and edge_weight are both zero");
  if (!(options.damping >= 0) || !(options.tolerance >= 0) || options.max_halvings < 0 ||
      options.max_iterations < 0)
    throw Error("PrimoSolver: damping, tolerance, max_halvings and max_iterations must be non-negative");
  s.V = V;
  s.F = F;
  s.topo = mesh_topology(V, F);
  const int nf = int(F.rows());
  s.h = options.prism_half_height > 0 ? options.prism_half_height : 0.5 * s.topo.mean_edge_length;
  s.arena = std::make_unique<tbb::task_arena>(options.threads);

  // Units.
  s.face_unit.resize(size_t(nf));
  int nu = nf;
  if (face_unit.size() == 0) {
    std::iota(s.face_unit.begin(), s.face_unit.end(), 0);
  } else {
    if (face_unit.size() != nf)
      throw Error("", "face_unit has " + std::to_string(face_unit.size()) + " entries for " + std::to_string(nf) +
                          " faces");
    nu = 0;
    for (int f = 0; f < nf; ++f) {
      if (face_unit(f) < 0 || face_unit(f) >= nf)
        throw Error("", "unit id " + std::to_string(face_unit(f)) + " out of range", "face " + std::to_string(f));
      s.face_unit[size_t(f)] = face_unit(f);
      nu = std::max(nu, face_unit(f) + 1);
    }
  }
  s.units.resize(size_t(nu));
  for (int f = 0; f < nf; ++f) s.units[size_t(s.face_unit[size_t(f)])].faces.push_back(f);
  for (int u = 0; u < nu; ++u)
    if (s.units[size_t(u)].faces.empty())
      throw Error("", "unit " + std::to_string(u) + " has no faces (ids must be 0.." + std::to_string(nu - 1) + ")");
  // Units must be edge-connected: union-find over the edges inside units.
  {
    DisjointSets sets(static_cast<size_t>(nf));
    const auto root = [&](int x) { return sets.find(x); };
    for (const InteriorEdge& e : s.topo.interior_edges)
      if (s.face_unit[size_t(e.face_a)] == s.face_unit[size_t(e.face_b)])
        sets.unite(e.face_a, e.face_b);
    for (int u = 0; u < nu; ++u) {
      const std::vector<int>& faces = s.units[size_t(u)].faces;
      const int r0 = root(faces[0]);
      for (const int f : faces)
        if (root(f) != r0)
          throw Error("", "unit " + std::to_string(u) + " is not edge-connected", "face " + std::to_string(f));
    }
  }

  s.face_pose.assign(size_t(nf), RigidMotion{});
  s.motion.assign(size_t(nu), RigidMotion{});
  s.edges_of_face.resize(size_t(nf));
  s.coupling_of_edge.assign(s.topo.interior_edges.size(), -1);
  s.unit_couplings.resize(size_t(nu));
  double weight_sum = 0;
  for (int ei = 0; ei < int(s.topo.interior_edges.size()); ++ei) {
    const InteriorEdge& e = s.topo.interior_edges[size_t(ei)];
    s.edges_of_face[size_t(e.face_a)].push_back(ei);
    s.edges_of_face[size_t(e.face_b)].push_back(ei);
    if (s.face_unit[size_t(e.face_a)] == s.face_unit[size_t(e.face_b)]) continue;  // inside a rigid unit
    Coupling c;
    c.ua = s.face_unit[size_t(e.face_a)];
    c.ub = s.face_unit[size_t(e.face_b)];
    c.edge = ei;
    const double len2 = (V.row(e.v1) - V.row(e.v0)).squaredNorm();
    c.w = len2 / (s.topo.face_areas(e.face_a) + s.topo.face_areas(e.face_b));
    s.build_coupling_points(c);
    weight_sum += c.w * (options.face_weight + options.edge_weight);
    const int ci = int(s.couplings.size());
    s.coupling_of_edge[size_t(ei)] = ci;
    s.unit_couplings[size_t(c.ua)].push_back({ci, 0});
    s.unit_couplings[size_t(c.ub)].push_back({ci, 1});
    s.couplings.push_back(c);
  }
  for (Unit& u : s.units) s.build_unit_moments(u);
  const double l = s.topo.mean_edge_length;
  s.energy_floor = 0.01 * options.tolerance * options.tolerance * l * l * weight_sum;

  const size_t nc = s.couplings.size();
  s.terms.resize(nc);
  s.e_face.resize(nc);
  s.e_edge.resize(nc);
  s.diag.resize(size_t(nu));
  s.centroid.resize(size_t(nu));
  s.g = Eigen::VectorXd::Zero(6 * nu);
  s.build_pattern();
}

PrimoSolver::~PrimoSolver() = default;
PrimoSolver::PrimoSolver(PrimoSolver&&) noexcept = default;
PrimoSolver& PrimoSolver::operator=(PrimoSolver&&) noexcept = default;

int PrimoSolver::num_faces() const { return int(m->F.rows()); }
int PrimoSolver::num_units() const { return m->num_units(); }
int PrimoSolver::unit_of_face(int face) const {
  CHECK(face >= 0 && face < num_faces());
  return m->face_unit[size_t(face)];
}
const PrimoOptions& PrimoSolver::options() const { return m->opt; }
double PrimoSolver::prism_half_height() const { return m->h; }

void PrimoSolver::drop_factorization() {
  m->factor_valid = false;
  m->run.need_refactor = false;
}

void PrimoSolver::set_fixed(int unit, bool fixed) {
  CHECK(unit >= 0 && unit < num_units());
  if (m->units[size_t(unit)].fixed == fixed) return;
  m->units[size_t(unit)].fixed = fixed;
  m->factor_valid = false;  // the factor's identity rows are the old fixed set
  m->problem_changed();
}
bool PrimoSolver::is_fixed(int unit) const {
  CHECK(unit >= 0 && unit < num_units());
  return m->units[size_t(unit)].fixed;
}
void PrimoSolver::set_motion(int unit, const RigidMotion& motion) {
  CHECK(unit >= 0 && unit < num_units());
  m->motion[size_t(unit)] = motion;
  m->problem_changed();
}
const RigidMotion& PrimoSolver::motion(int unit) const {
  CHECK(unit >= 0 && unit < num_units());
  return m->motion[size_t(unit)];
}

void PrimoSolver::set_face_pose(int face, const RigidMotion& pose) {
  CHECK(face >= 0 && face < num_faces());
  Impl& s = *m;
  s.face_pose[size_t(face)] = pose;
  for (const int ei : s.edges_of_face[size_t(face)]) {
    const int ci = s.coupling_of_edge[size_t(ei)];
    if (ci >= 0) s.build_coupling_points(s.couplings[size_t(ci)]);
  }
  s.build_unit_moments(s.units[size_t(s.face_unit[size_t(face)])]);
  s.problem_changed();
}

void PrimoSolver::set_hinge(int face_a, int face_b, double angle_rad, double weight) {
  CHECK(face_a >= 0 && face_a < num_faces());
  CHECK(face_b >= 0 && face_b < num_faces());
  Impl& s = *m;
  if (!std::isfinite(angle_rad) || !(weight >= 0))
    throw Error("", "hinge needs a finite angle and a non-negative weight",
                "faces " + std::to_string(face_a) + ", " + std::to_string(face_b));
  for (const int ei : s.edges_of_face[size_t(face_a)]) {
    const InteriorEdge& e = s.topo.interior_edges[size_t(ei)];
    if (!((e.face_a == face_a && e.face_b == face_b) || (e.face_a == face_b && e.face_b == face_a))) continue;
    const int ci = s.coupling_of_edge[size_t(ei)];
    if (ci < 0)
      throw Error("", "hinge between faces of the same rigid unit",
                  "faces " + std::to_string(face_a) + ", " + std::to_string(face_b));
    Coupling& c = s.couplings[size_t(ci)];
    // The angle is stored in the edge's own orientation (face_a of the edge
    // turns by −θ/2); the fold sign does not depend on which face is called a.
    c.hinge_angle = angle_rad;
    c.hinge_weight = weight;
    s.build_coupling_points(c);
    s.problem_changed();
    return;
  }
  throw Error("", "hinge faces share no interior edge", "faces " + std::to_string(face_a) + ", " + std::to_string(face_b));
}

SolveStats PrimoSolver::solve() {
  Impl& s = *m;
  const PrimoOptions& o = s.opt;
  SolveStats st;
  std::vector<RigidMotion> trial(s.motion.size()), trial2(s.motion.size());
  double E = s.energy_of(s.motion).total();
  st.energy_start = E;
  if (!std::isfinite(E)) throw Error("solver diverged: non-finite energy at iteration 0");
  if (E <= s.energy_floor) {
    st.energy_end = E;
    st.converged = true;
    return st;
  }
  if (o.restart_angle > 0 && s.mean_rotation_mismatch() > o.restart_angle) {
    Timer t;
    s.consensus_restart(trial);
    const double Er = s.energy_of(trial).total();
    if (Er < E) {
      E = Er;
      std::swap(s.motion, trial);
      st.restarted = true;
    }
    st.restart_s = t.seconds();
  }
  Eigen::VectorXd u;
  // Iteration state lives in Impl::run and carries over between solve()
  // calls until the problem changes, so k calls of one iteration each behave
  // like one call of k iterations.
  bool& need_refactor = s.run.need_refactor;
  double& prev_decrement = s.run.prev_decrement;
  double& fresh_gain = s.run.fresh_gain;
  const bool gain_rule = o.lag_min_gain > 0;
  bool& curvature = s.run.curvature;
  bool& far = s.run.far;
  for (int it = 1; it <= o.max_iterations; ++it) {
    IterationStats is;
    is.iteration = it;
    // Local sweeps only where large rotations are still to be made: a state
    // whose neighbouring units disagree by more than local_sweep_angle on
    // average, or after a global step that turned some unit that far.
    if (it == 1 && far) far = s.mean_rotation_mismatch() > o.local_sweep_angle;
    if (far && o.local_sweeps > 0) {
      Timer t;
      trial = s.motion;
      for (int sweep = 0; sweep < o.local_sweeps; ++sweep) {
        s.local_sweep(trial);
        const double Es = s.energy_of(trial).total();
        if (!std::isfinite(Es))
          throw Error("solver diverged: non-finite energy at iteration " + std::to_string(it));
        if (!(Es < E)) break;
        E = Es;
        s.motion = trial;
        ++is.local_sweeps;
      }
      is.local_s = t.seconds();
    }
    bool lagged = o.reuse_factorization && s.factor_valid && !need_refactor;
    bool accepted = false;
    double E1 = E, predicted = 0;
    for (;;) {
      Timer t;
      double damping = o.damping;
      s.assemble(!lagged, damping, curvature);
      is.assembly_s += t.seconds();
      if (!lagged) {
        t.reset();
        s.chol.factorize(s.A);
        // Not positive definite to working precision: raise the damping.
        for (int tries = 0; s.chol.info() != Eigen::Success && tries < 6; ++tries) {
          damping = std::max(damping * 100, 1e-10);
          s.assemble(true, damping, curvature);
          s.chol.factorize(s.A);
        }
        if (s.chol.info() != Eigen::Success) {
          s.factor_valid = false;
          throw Error("solver diverged: factorisation failed at iteration " + std::to_string(it));
        }
        is.factorization_s += t.seconds();
        is.refactored = true;
        ++st.factorizations;
        s.factor_valid = true;
      }
      t.reset();
      u = s.chol.solve(-s.g);
      is.solve_s += t.seconds();
      if (!u.allFinite()) throw Error("solver diverged: non-finite step at iteration " + std::to_string(it));
      predicted = -s.g.dot(u);  // decrease the quadratic model of this factor promises
      // The Newton decrement falls fast under a fresh factor; when a lagged
      // one no longer halves it per iteration, convergence has slowed to a
      // crawl and a refactorisation pays for itself.
      if (lagged && !gain_rule && predicted > 0.5 * prev_decrement) {
        lagged = false;
        is.lagged_rejected = true;
        continue;
      }
      double lambda = 1;
      const int max_halvings = lagged ? std::min(2, o.max_halvings) : o.max_halvings;
      int halvings = 0;
      t.reset();
      for (;; ++halvings) {
        s.project(u, lambda, trial);
        E1 = s.energy_of(trial).total();
        if (!std::isfinite(E1))
          throw Error("solver diverged: non-finite energy at iteration " + std::to_string(it));
        if (E1 < E) {
          accepted = true;
          break;
        }
        if (halvings == max_halvings) break;
        lambda *= 0.5;
      }
      // A full step that worked may be short (a lagged factor whose
      // curvature is stale, or the linearised rotations): try doubling it.
      if (accepted && halvings == 0) {
        for (int e = 0; e < o.max_expansions; ++e) {
          s.project(u, 2 * lambda, trial2);
          const double E2 = s.energy_of(trial2).total();
          if (!(E2 < E1)) break;
          std::swap(trial, trial2);
          E1 = E2;
          lambda *= 2;
        }
      }
      is.projection_s += t.seconds();
      is.halvings = halvings;
      is.lambda = accepted ? lambda : 0;
      if (accepted || !lagged) break;
      lagged = false;  // the lagged factor gave no descent: refactor and redo this iteration
      is.lagged_rejected = true;
    }
    if (!accepted) {
      // No descent along a fresh Newton direction even at λ = 2^-max_halvings:
      // at a minimum to working precision (or stuck).
      is.energy = E;
      st.iterations.push_back(is);
      st.converged = true;
      break;
    }
    const double decrease = E - E1;
    const double rel = decrease / E;
    for (int k = 0; k < s.num_units(); ++k)
      if (!s.units[size_t(k)].fixed)
        is.max_rotation = std::max(is.max_rotation, Eigen::AngleAxisd(trial[size_t(k)].R * s.motion[size_t(k)].R.transpose()).angle());
    far = is.max_rotation > o.local_sweep_angle;
    std::swap(s.motion, trial);
    E = E1;
    is.energy = E;
    st.iterations.push_back(is);
    // A lagged step that needed a halving or fell short of half its model's
    // promise means the factor is stale.
    if (o.second_order && is.refactored && is.halvings > 0) curvature = true;
    bool good_step;
    if (gain_rule) {
      // Linear convergence (a soft sheet under stiff stretch): a fresh factor
      // gains little more per iteration than a lagged one, so keep the lagged
      // factor while it earns lag_min_gain of what the last fresh one did.
      // The first iteration after a change removes the change itself (a
      // predicted fold step: most of the energy) and sets no yardstick for
      // the polishing iterations after it; until a later fresh step sets
      // one, the first lagged step does.
      const bool first = ++s.run.iterations == 1;
      if (!is.refactored && !(fresh_gain > 0)) fresh_gain = rel;
      good_step = is.refactored || rel >= o.lag_min_gain * fresh_gain;
      if (is.refactored && !first) fresh_gain = rel;
    } else {
      good_step = is.halvings == 0 && decrease >= 0.5 * predicted;
    }
    need_refactor = !good_step;
    prev_decrement = predicted;
    // Under lag_min_gain only a fresh factor may declare convergence: a
    // stale one's tiny steps would fake it, so it hands over to a fresh one.
    if (gain_rule && !is.refactored && rel < o.tolerance) need_refactor = true;
    if (E <= s.energy_floor || (rel < o.tolerance && (is.refactored || (!gain_rule && good_step)))) {
      st.converged = true;
      break;
    }
  }
  st.energy_end = E;
  return st;
}

PrimoEnergy PrimoSolver::energy() const {
  PrimoEnergy e;
  for (int ci = 0; ci < int(m->couplings.size()); ++ci) {
    double ef, ee;
    m->coupling_energy(ci, m->motion, ef, ee);
    e.face += ef;
    e.edge += ee;
  }
  return e;
}

Eigen::MatrixX3d PrimoSolver::vertices() const {
  const Impl& s = *m;
  Eigen::MatrixX3d out = Eigen::MatrixX3d::Zero(s.V.rows(), 3);
  Eigen::VectorXi count = Eigen::VectorXi::Zero(s.V.rows());
  for (int f = 0; f < s.F.rows(); ++f) {
    const RigidMotion& mo = s.motion[size_t(s.face_unit[size_t(f)])];
    const RigidMotion& pose = s.face_pose[size_t(f)];
    for (int k = 0; k < 3; ++k) {
      const int v = s.F(f, k);
      out.row(v) += mo.apply(pose.apply(s.V.row(v).transpose())).transpose();
      ++count(v);
    }
  }
  for (int v = 0; v < s.V.rows(); ++v) {
    if (count(v) > 0) out.row(v) /= double(count(v));
    else out.row(v) = s.V.row(v);  // isolated vertex: carries no prism
  }
  return out;
}

Eigen::MatrixX3d PrimoSolver::face_corners() const {
  const Impl& s = *m;
  Eigen::MatrixX3d out(3 * s.F.rows(), 3);
  for (int f = 0; f < s.F.rows(); ++f) {
    const RigidMotion& mo = s.motion[size_t(s.face_unit[size_t(f)])];
    const RigidMotion& pose = s.face_pose[size_t(f)];
    for (int k = 0; k < 3; ++k) out.row(3 * f + k) = mo.apply(pose.apply(s.V.row(s.F(f, k)).transpose())).transpose();
  }
  return out;
}

void PrimoSolver::quadratic_model(Eigen::SparseMatrix<double>& H, Eigen::VectorXd& g, bool rigid) const {
  Impl& s = *m;
  s.compute_terms();
  const int nu = s.num_units();
  g.resize(6 * nu);
  std::vector<Eigen::Triplet<double>> trip;
  for (int u = 0; u < nu; ++u) {
    Block6 D;
    Vector6 gu;
    s.unit_block(u, D, gu, rigid ? Impl::Curvature::exact : Impl::Curvature::none);
    g.segment<6>(6 * u) = gu;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) trip.emplace_back(6 * u + i, 6 * u + j, D(i, j));
  }
  for (const PairBlock& b : s.blocks) {
    const Block6 B = s.pair_block(b);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        trip.emplace_back(6 * b.q + i, 6 * b.p + j, B(i, j));
        trip.emplace_back(6 * b.p + j, 6 * b.q + i, B(i, j));
      }
  }
  H.resize(6 * nu, 6 * nu);
  H.setFromTriplets(trip.begin(), trip.end());
}

double PrimoSolver::linearized_energy(const Eigen::VectorXd& u) const {
  const Impl& s = *m;
  CHECK_EQ(u.size(), 6 * s.num_units());
  const auto moved = [&](int unit, const Vector3d& local) {
    const Vector3d x = s.motion[size_t(unit)].apply(local);
    const Vector3d c = s.world_centroid(unit);
    return Vector3d(x + Vector3d(u.segment<3>(6 * unit)).cross(x - c) + u.segment<3>(6 * unit + 3));
  };
  double e = 0;
  for (const Coupling& c : s.couplings)
    for (int q = 0; q < kPoints; ++q)
      e += c.alpha[size_t(q)] * (moved(c.ua, c.pa[size_t(q)]) - moved(c.ub, c.pb[size_t(q)])).squaredNorm();
  return e;
}

Eigen::Vector3d PrimoSolver::unit_centroid(int unit) const {
  CHECK(unit >= 0 && unit < num_units());
  return m->world_centroid(unit);
}

}  // namespace cf::primo
