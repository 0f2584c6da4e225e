#pragma once
// The skip rule of PrimoOptions::exact_hessian: when to skip the exact
// Hessian and go straight to the clamped curvature. An exact factorisation
// that meets a non-positive pivot is a whole factorisation spent for nothing
// (the step is then redone with the clamp). Where the exact Hessian stays
// indefinite for many iterations (the large corpus sheets sliding along soft
// modes: 172 of 178 iterations on shell6 at 5° steps, lib/primo/README.md
// "Solving a step") that doubles the cost of every iteration, so after two
// consecutive failures the next 1 iteration skips the exact Hessian, after a
// third 2, then 4, then kMax after each further failure; one success resets
// it. A single failure skips nothing: where exact and clamped steps alternate
// (the curved pleat) the exact ones are what converges the step.

#include <algorithm>

namespace cf::primo {

class ExactSkip {
 public:
  /// Longest run of skipped exact factorisations.
  static constexpr int kMax = 8;

  /// Called before a fresh factorisation: true if it should use the clamped
  /// curvature without trying the exact Hessian (one skip is used up).
  bool skip() {
    if (pending_ == 0) return false;
    --pending_;
    return true;
  }
  /// Records whether an exact factorisation met a non-positive pivot.
  void record(bool failed) {
    if (!failed) {
      failures_ = 0;
      return;
    }
    if (++failures_ >= 2) pending_ = std::min(1 << std::min(failures_ - 2, 8), kMax);
  }
  /// Exact factorisations still to be skipped.
  int pending() const { return pending_; }

 private:
  int pending_ = 0, failures_ = 0;
};

}  // namespace cf::primo
