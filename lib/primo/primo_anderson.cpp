// PrimoOptions::anderson: Anderson acceleration (type II, anderson_history.h)
// of the Newton iteration x ↦ x + u(x), u the step of the factor at hand.
// Where the clamped model is too stiff along a sheet's soft near-mechanism
// modes each step goes a steady fraction of the way along them (linear
// convergence, lib/primo/README.md "Solving a step"); mixing the last few
// steps extrapolates along those modes. Directions and steps are twists at
// the centroids of the iterate they were taken at; before use they are
// re-expressed at the current centroids (a twist's velocity at c1 is
// v + ω × (c1 − c0)), as the secant pairs of primo_quasi_newton.cpp. The
// inner product is the system matrix A's (‖u‖²_A of a Newton step is its
// decrement), so rotations and translations are weighed by the energy.
// Safeguard: the accelerated step is kept only if it ends below the plain
// step's energy; otherwise the history restarts from this iterate.

#include "primo/primo_solver_impl.h"

namespace cf::primo {

void PrimoSolver::Impl::anderson_step(const Eigen::VectorXd& u, double lambda, bool moved_off, IterationStats& is,
                                      std::vector<RigidMotion>& trial, std::vector<RigidMotion>& trial2,
                                      double& E1) {
  if (run.anderson_pending) {
    const auto to_here = [&](Eigen::VectorXd& x) { move_twists(x, run.anderson_centroid, centroid); };
    run.anderson.transform(to_here);
    to_here(run.anderson_f);
    to_here(run.anderson_dx);
    run.anderson.add(run.anderson_dx, u - run.anderson_f);
  }
  run.anderson_pending = false;
  // A move along negative curvature is no step of the map: start afresh.
  if (moved_off) {
    run.anderson.clear();
    return;
  }
  Eigen::VectorXd dx = lambda * u;
  if (run.anderson.size() > 0) {
    const Eigen::VectorXd d = run.anderson.step(
        u, [&](const Eigen::VectorXd& x) { return Eigen::VectorXd(A.selfadjointView<Eigen::Lower>() * x); });
    double Ea = E1;
    if (d.allFinite()) {
      project(d, 1, trial2);
      Ea = energy_of(trial2).total();
    }
    if (std::isfinite(Ea) && Ea < E1) {
      std::swap(trial, trial2);
      E1 = Ea;
      dx = d;
      is.anderson_columns = run.anderson.size();
    } else {
      run.anderson.clear();
    }
  }
  run.anderson_f = u;
  run.anderson_dx = dx;
  run.anderson_centroid = centroid;
  run.anderson_pending = true;
}

}  // namespace cf::primo
