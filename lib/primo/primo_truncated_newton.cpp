// PrimoOptions::truncated_newton: a step on clamped curvature taken as a
// truncated Newton step on the exact Hessian (truncated_newton.h). The
// clamped system M (A, just factored) is the exact Hessian H plus N, the
// per-unit curvature the clamp dropped (block diagonal, PSD), so H x is
// M x − N x: one sparse product and a block-diagonal one, and each
// conjugate-gradient iteration costs one solve with the factor at hand.
//
// Measured, not adopted (lib/primo/README.md "Truncated Newton on the
// clamped factor, and corrected steps"): on
// Improvisation-62's fold steps (3× edge, 65°) the clamped step's exact
// curvature is a median 0.42 of its clamped one (0.004–0.88), and CG meets
// negative curvature at its second direction in 53 of 59 clamped steps
// (vᵀNv/vᵀMv a median 1.36 there, 0.89–2.79) and at the first in 5: the
// step is the clamped one rescaled, and the fold gains nothing (lines'
// median 50.31° against 50.24°). Along those directions the energy follows
// the exact model only to about a quarter of the clamped step's length.

#include "primo/primo_solver_impl.h"
#include "primo/truncated_newton.h"

namespace cf::primo {

Eigen::VectorXd PrimoSolver::Impl::truncated_newton_direction(IterationStats& is) {
  const int n = 6 * num_units();
  const auto times_H = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd y = A.selfadjointView<Eigen::Lower>() * x;
    Eigen::VectorXd Nx(n);
    parallel(num_units(), [&](int k) { Nx.segment<6>(6 * k) = negative[size_t(k)] * x.segment<6>(6 * k); });
    return Eigen::VectorXd(y - Nx);
  };
  const auto solve_M = [&](const Eigen::VectorXd& r) { return Eigen::VectorXd(chol.solve(r)); };
  const TruncatedNewtonStep step =
      truncated_newton_step(g, times_H, solve_M, opt.truncated_newton, opt.truncated_newton_forcing);
  is.cg_iterations = step.iterations;
  is.cg_stop = int(step.stop);
  is.cg_gain = step.first_decrease > 0 ? step.model_decrease / step.first_decrease : 0;
  return step.x;
}

}  // namespace cf::primo
