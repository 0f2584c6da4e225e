#pragma once
// A truncated (inexact) Newton step on an indefinite Hessian H by
// preconditioned conjugate gradients (Nash's truncated Newton, the inner
// loop of Steihaug–Toint without a trust region): minimise the model
// gᵀx + ½ xᵀHx from x = 0 with a preconditioner M⁻¹ (M SPD, e.g. H with its
// negative curvature clamped), stopping on negative curvature (pᵀHp ≤ 0),
// on a relative residual ‖r‖_{M⁻¹} ≤ forcing·‖g‖_{M⁻¹} or on an iteration
// cap. Every iterate before negative curvature has gᵀx < 0 (a descent
// direction). The first iterate is the preconditioned step −M⁻¹g rescaled by
// the ratio of its M- to its H-curvature; if H has negative curvature along
// it, the step returned is −M⁻¹g itself (iterations 0). Pure arithmetic on
// the vectors given: the result is the same for any thread count as long as
// the two products are.

#include <Eigen/Core>
#include <functional>

namespace cf::primo {

enum class TruncatedNewtonStop {
  residual,            ///< the relative residual fell below the forcing term
  negative_curvature,  ///< a search direction had pᵀHp ≤ 0 (the iterate before it is returned)
  cap,                 ///< max_iterations reached
};

struct TruncatedNewtonStep {
  Eigen::VectorXd x;   ///< the step
  int iterations = 0;  ///< conjugate-gradient iterations whose iterate was taken
  TruncatedNewtonStop stop = TruncatedNewtonStop::cap;
  /// Decrease of the model −(gᵀx + ½ xᵀHx) at the returned step, and of −M⁻¹g rescaled by its
  /// H-curvature (the first iterate; 0 if that curvature is not positive).
  double model_decrease = 0, first_decrease = 0;
  /// Ratio pᵀHp / pᵀMp of the first direction (−M⁻¹g): 1 − its share of dropped curvature.
  double first_curvature_ratio = 0;
};

using VectorMap = std::function<Eigen::VectorXd(const Eigen::VectorXd&)>;

/// times_H: x ↦ Hx; solve_M: r ↦ M⁻¹r. max_iterations >= 1; forcing in (0, 1).
TruncatedNewtonStep truncated_newton_step(const Eigen::VectorXd& g, const VectorMap& times_H,
                                          const VectorMap& solve_M, int max_iterations, double forcing);

}  // namespace cf::primo
