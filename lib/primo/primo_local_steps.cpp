// Rigid projection of the global step and local shape matching (Horn fits).

#include "primo/primo_solver_impl.h"

#include <Eigen/Geometry>
#include "primo/horn_fit.h"

namespace cf::primo {

// ---- projection ----------------------------------------------------------

// Every free unit moves by the screw motion of its twist λ(ω, v) taken at
// its centroid (the SE(3) exponential), composed with its current motion.
// The linear step moves a point by ω×a + v; the exponential follows the
// same velocity field along helices, so units whose twists are one
// rotation's field (a sheet turning about a crease line, a bar bending or
// twisting) move exactly by that rotation, where moving the centroid along
// the straight line c + λv stretches the sheet by ½|λω|² and makes the
// stiff stretch term cut the step short.
void PrimoSolver::Impl::project(const Eigen::VectorXd& u, double lambda, std::vector<RigidMotion>& out) const {
  parallel(num_units(), [&](int k) {
    const RigidMotion& m = motion[size_t(k)];
    if (units[size_t(k)].fixed) {
      out[size_t(k)] = m;
      return;
    }
    const Vector3d w = lambda * u.segment<3>(6 * k), v = lambda * u.segment<3>(6 * k + 3);
    const RigidMotion step = RigidMotion::twist(centroid[size_t(k)], w, v);
    RigidMotion next = m.then(step);
    // Re-orthonormalise through the quaternion so rounding does not pile up
    // over many compositions.
    next.R = Eigen::Quaterniond(next.R).normalized().toRotationMatrix();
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
