// PrimoOptions::quasi_newton: secant pairs of the accepted steps, for the
// L-BFGS correction of a kept factor (secant_history.h). A step's twists are
// taken at the centroids it started from and the gradient (torques about
// those centroids, forces) there; the pair is expressed at the centroids it
// ended at: a torque about c1 is the torque about c0 plus (c0 − c1) × the
// force, and a twist's velocity at c1 is v + ω × (c1 − c0).

#include "primo/primo_solver_impl.h"

namespace cf::primo {

void PrimoSolver::Impl::record_step(const Eigen::VectorXd& u, double lambda) {
  if (opt.quasi_newton <= 0) return;
  run.step = lambda * u;
  run.step_g = g;
  run.step_centroid = centroid;
  run.step_pending = true;
}

void PrimoSolver::Impl::add_secant_pair() {
  if (!run.step_pending) return;
  run.step_pending = false;
  const int n = num_units();
  Eigen::VectorXd s = run.step, y = g - run.step_g;
  for (int k = 0; k < n; ++k) {
    const Vector3d shift = centroid[size_t(k)] - run.step_centroid[size_t(k)];
    const Vector3d force = run.step_g.segment<3>(6 * k + 3);
    y.segment<3>(6 * k) += shift.cross(force);  // −(c0 − c1) × f
  }
  move_twists(s, run.step_centroid, centroid);
  run.secants.add(s, y);
}

}  // namespace cf::primo
