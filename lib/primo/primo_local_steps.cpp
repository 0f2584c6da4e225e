// Rigid projection of the global step and local shape matching (Horn fits).

#include "primo/primo_solver_impl.h"

#include <Eigen/Geometry>
#include "primo/horn_fit.h"

namespace cf::primo {

// ---- projection ----------------------------------------------------------

// Every free unit's corners moved by λ J u, fitted back to a rigid motion
// (Horn) and composed with its current one. The step map x ↦ c + λv +
// (I + λ[ω]×)(x − c) is affine, so the fit's cross-covariance over the
// unit's points is S = C (I + λ[ω]×)ᵀ with C their covariance: exact, and
// independent of how many faces the unit has.
void PrimoSolver::Impl::project(const Eigen::VectorXd& u, double lambda, std::vector<RigidMotion>& out) const {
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
RigidMotion PrimoSolver::Impl::local_fit(int k, const std::vector<RigidMotion>& mo) const {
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
  Spy += beta *
         ((un.cov_local + w_points * cl * cl.transpose()) * cur.R.transpose() + w_points * cl * cur.t.transpose());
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
void PrimoSolver::Impl::local_sweep(std::vector<RigidMotion>& mo) const {
  for (const std::vector<int>& colour : colours)
    parallel(int(colour.size()), [&](int i) {
      const int k = colour[size_t(i)];
      if (!units[size_t(k)].fixed) mo[size_t(k)] = local_fit(k, mo);
    });
}

}  // namespace cf::primo
