#include "primo/truncated_newton.h"

namespace cf::primo {

// Preconditioned CG on Hx = −g from x = 0. Along each direction the model
// falls by ½ α rᵀz (α = rᵀz / pᵀHp), so the decrease is summed as it goes.
TruncatedNewtonStep truncated_newton_step(const Eigen::VectorXd& g, const VectorMap& times_H,
                                          const VectorMap& solve_M, int max_iterations, double forcing) {
  TruncatedNewtonStep out;
  Eigen::VectorXd r = -g;
  Eigen::VectorXd z = solve_M(r);
  Eigen::VectorXd p = z;
  out.x = Eigen::VectorXd::Zero(g.size());
  double rz = r.dot(z);
  const double rz0 = rz;
  if (!(rz0 > 0)) {  // no gradient left (or M not SPD along it): the preconditioned step, whatever it is
    out.x = z;
    out.stop = TruncatedNewtonStop::residual;
    return out;
  }
  for (int k = 0; k < max_iterations; ++k) {
    const Eigen::VectorXd Hp = times_H(p);
    const double kappa = p.dot(Hp);
    if (k == 0) out.first_curvature_ratio = kappa / rz0;
    if (!(kappa > 0)) {
      out.stop = TruncatedNewtonStop::negative_curvature;
      if (k == 0) {
        // −M⁻¹g is still a descent direction (M is SPD); the model along it, taken whole.
        out.x = z;
        out.model_decrease = rz0 - 0.5 * kappa;
      }
      return out;
    }
    const double alpha = rz / kappa;
    out.x += alpha * p;
    out.model_decrease += 0.5 * alpha * rz;
    if (k == 0) out.first_decrease = out.model_decrease;
    out.iterations = k + 1;
    if (k + 1 == max_iterations) break;
    r -= alpha * Hp;
    z = solve_M(r);
    const double rz_next = r.dot(z);
    if (rz_next <= forcing * forcing * rz0) {
      out.stop = TruncatedNewtonStop::residual;
      return out;
    }
    p = z + (rz_next / rz) * p;
    rz = rz_next;
  }
  out.stop = TruncatedNewtonStop::cap;
  return out;
}

}  // namespace cf::primo
