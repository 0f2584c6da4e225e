// PrimoOptions::corrected_steps: a second-order correction of the accepted
// step. Measured on Improvisation-62's fold steps (lib/primo/README.md
// "Solving a step"): along the clamped step u the energy follows the exact
// quadratic model to about λ = ¼ and then rises far above it (at λ = 2
// typically 5–40 times the model's whole decrease above the start, where
// the model is still below it): the screw motions of neighbouring units
// part at second order in λ and the stiff stretch term makes that costly.
// The sheet's soft mode is a curved valley, and a straight step leaves it.
// One more step on the factor at hand with the gradient at the step's end
// pulls the stiff residuals back (no factorisation), so the corrected step
// can go further along the valley: tried at λ and then at doublings of it
// while the corrected energy keeps dropping. Measured on Improvisation-62
// (3× edge, --step 5, 65°/70°): lines' median 50.54°/53.35° against
// 50.24°/52.51° at the same iterations and factorisations, 14% more CPU;
// a doubled corrected step was never kept (three tries: the same bytes).
// On patterns/curved-pleat.svg to 15°: 128 iterations and 156
// factorisations against 158 and 197 (the correction is a chord Newton
// step on the exact factor there). Off for folds: see step_iterations.cpp.

#include "primo/primo_solver_impl.h"

namespace cf::primo {

void PrimoSolver::Impl::relaxed_step(std::vector<RigidMotion>& at, std::vector<RigidMotion>& out) {
  const std::vector<Vector3d> centroid_here = centroid;
  const Eigen::VectorXd g_here = g;
  std::swap(motion, at);  // assemble and project work from `motion`
  assemble(false, 0, Curvature::none);
  project(chol.solve(-g), 1, out);
  std::swap(motion, at);
  centroid = centroid_here;
  g = g_here;
}

bool PrimoSolver::Impl::corrected_step(const Eigen::VectorXd& u, double lambda, IterationStats& is,
                                       std::vector<RigidMotion>& trial, std::vector<RigidMotion>& trial2,
                                       double& E1) {
  std::vector<RigidMotion> corrected(motion.size());
  double best = E1, best_lambda = 0;
  const auto try_lambda = [&](double l) {
    project(u, l, trial2);
    relaxed_step(trial2, corrected);
    const double Ec = energy_of(corrected).total();
    if (!(Ec < best)) return false;
    best = Ec;
    best_lambda = l;
    std::swap(trial, corrected);
    return true;
  };
  double l = lambda;
  for (int k = 0; k < opt.corrected_steps; ++k, l *= 2)
    if (!try_lambda(l) && k > 0) break;
  if (best_lambda == 0) return false;
  E1 = best;
  is.corrected_lambda = best_lambda;
  return true;
}

}  // namespace cf::primo
