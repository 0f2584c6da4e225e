#pragma once
// Limited-memory quasi-Newton (L-BFGS) correction of a fixed initial inverse
// Hessian: the secant pairs (s, y) of the last few steps correct the model's
// error along the few directions it gets wrong (PrimoOptions::quasi_newton;
// lib/primo/README.md "Solving a step"). The initial inverse is a callback,
// in the solver the lagged Cholesky factor of the (clamped) Hessian.

#include <Eigen/Core>
#include <deque>
#include <functional>

namespace cf::primo {

class SecantHistory {
 public:
  /// memory: secant pairs kept at most (the oldest is dropped first); 0 keeps none.
  explicit SecantHistory(int memory) : memory_(memory) {}
  SecantHistory() = default;

  /// Adds the pair of one step: s the step taken, y the change of the gradient over it (both n).
  /// A pair whose curvature sᵀy is not positive (≤ 1e-12·|s||y|) would make the update indefinite
  /// and is skipped; returns whether it was kept.
  bool add(const Eigen::VectorXd& s, const Eigen::VectorXd& y);
  /// H·g by the two-loop recursion: H the inverse-Hessian approximation that applies h0 (the
  /// initial inverse, a symmetric positive definite map) corrected by the kept pairs, newest last.
  Eigen::VectorXd apply(const Eigen::VectorXd& g,
                        const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& h0) const;

  int size() const { return int(pairs_.size()); }
  void clear() { pairs_.clear(); }

 private:
  struct Pair {
    Eigen::VectorXd s, y;
    double rho = 0;  // 1 / sᵀy
  };
  int memory_ = 0;
  std::deque<Pair> pairs_;
};

}  // namespace cf::primo
