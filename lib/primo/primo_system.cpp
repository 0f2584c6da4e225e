// Energy, gradient and the 6×6-block system of the global step, assembled
// into the fixed CSC value slots.
//
// Damping (PrimoOptions::damping, Levenberg–Marquardt style, relative):
// every diagonal entry H_kk becomes H_kk + damping·(H_kk + mean H_kk of its
// kind, rotation or translation, over the free units). It keeps the system
// SPD when no unit is fixed (the six global rigid motions are a null space)
// or a unit is held by too few terms; steps are still accepted only if the
// energy drops.

#include "primo/primo_solver_impl.h"

#include <Eigen/Eigenvalues>
#include <array>

namespace cf::primo {
namespace {

// Second-order term of E along rigid motions about the centroid: a point a
// turns by ½ ω×(ω×a) beyond the linear step, which adds ωᵀ K ω with
// K = sym(Σ α d aᵀ) − (Σ α d·a) I (sign flipped for the other side).
Matrix3d curvature_block(const Matrix3d& D) {
  return 0.5 * (D + D.transpose()) - D.trace() * Matrix3d::Identity();
}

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

// ---- energy --------------------------------------------------------------

void PrimoSolver::Impl::coupling_energy(int ci, const std::vector<RigidMotion>& mo, double& ef, double& ee) const {
  const Coupling& c = couplings[size_t(ci)];
  const RigidMotion &ma = mo[size_t(c.ua)], &mb = mo[size_t(c.ub)];
  ef = ee = 0;
  for (int q = 0; q < kPoints; ++q) {
    const Vector3d d = ma.apply(c.pa[size_t(q)]) - mb.apply(c.pb[size_t(q)]);
    (q < 4 ? ef : ee) += c.alpha[size_t(q)] * d.squaredNorm();
  }
}

// Per-coupling slots, then a sum in coupling order: thread-count independent.
PrimoEnergy PrimoSolver::Impl::energy_of(const std::vector<RigidMotion>& mo) {
  parallel(int(couplings.size()),
           [&](int ci) { coupling_energy(ci, mo, e_face[size_t(ci)], e_edge[size_t(ci)]); });
  PrimoEnergy e;
  for (size_t ci = 0; ci < couplings.size(); ++ci) {
    e.face += e_face[ci];
    e.edge += e_edge[ci];
  }
  return e;
}

// ---- assembly ------------------------------------------------------------

void PrimoSolver::Impl::compute_terms() {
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

// Undamped diagonal block and gradient of unit u, summed over its couplings
// in a fixed order. Curvature: none (Gauss–Newton), exact (+ the residuals'
// curvature along the screw motions of project()), or clamped (that 6×6
// curvature with its negative eigenvalues dropped, which keeps H SPD). Along
// the screw motion a point a moves by ω×a + v + ½ ω×(ω×a) + ½ ω×v to second
// order: the first half-term gives the rotation block K, the second the
// rotation–translation block −½[Σ α d]×.
void PrimoSolver::Impl::unit_block(int u, Block6& H, Vector6& gu, Curvature curvature, Block6* dropped) const {
  H.setZero();
  gu.setZero();
  Matrix3d K = Matrix3d::Zero();
  Vector3d G = Vector3d::Zero();
  for (const auto& [ci, side] : unit_couplings[size_t(u)]) {
    const CouplingTerms& t = terms[size_t(ci)];
    if (side == 0) {
      H += diagonal_block(t.S0, t.sa, t.Ma);
      gu.head<3>() += t.ga;
      gu.tail<3>() += t.gt;
      K += curvature_block(t.Da);
      G += t.gt;
    } else {
      H += diagonal_block(t.S0, t.sb, t.Mb);
      gu.head<3>() -= t.gb;
      gu.tail<3>() -= t.gt;
      K -= curvature_block(t.Db);
      G -= t.gt;
    }
  }
  if (curvature == Curvature::none) return;
  Block6 C = Block6::Zero();
  C.topLeftCorner<3, 3>() = K;
  C.topRightCorner<3, 3>() = -0.5 * cross_matrix(G);
  C.bottomLeftCorner<3, 3>() = 0.5 * cross_matrix(G);
  if (curvature == Curvature::exact) {
    H += C;
  } else {
    Eigen::SelfAdjointEigenSolver<Block6> eig(C);
    const Vector6 lam = eig.eigenvalues().cwiseMax(0.0);
    H += eig.eigenvectors() * lam.asDiagonal() * eig.eigenvectors().transpose();
    if (dropped) {
      const Vector6 neg = (-eig.eigenvalues()).cwiseMax(0.0);
      *dropped = eig.eigenvectors() * neg.asDiagonal() * eig.eigenvectors().transpose();
    }
  }
}

// The block H_qp (rows unit q, columns unit p) of a pair, undamped.
Block6 PrimoSolver::Impl::pair_block(const PairBlock& b) const {
  Block6 H = Block6::Zero();
  for (const int ci : b.couplings) {
    const Coupling& c = couplings[size_t(ci)];
    const Block6 Hab = coupling_block(terms[size_t(ci)]);
    if (c.ua == b.q)
      H += Hab;
    else
      H += Hab.transpose();
  }
  return H;
}

// Gradient always; the damped matrix into A's fixed value slots when
// with_matrix. Fixed units become identity rows with a zero right-hand side
// (u = 0 exactly), which keeps one sparsity pattern for any fixed set.
void PrimoSolver::Impl::assemble(bool with_matrix, double damping, Curvature curvature) {
  compute_terms();
  const int nu = num_units();
  const bool keep = with_matrix && curvature == Curvature::clamped && !negative.empty();
  parallel(nu, [&](int u) {
    Vector6 gu;
    unit_block(u, diag[size_t(u)], gu, curvature, keep ? &negative[size_t(u)] : nullptr);
    if (units[size_t(u)].fixed) {
      gu.setZero();
      if (keep) negative[size_t(u)].setZero();
    }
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

}  // namespace cf::primo
