#pragma once
// Anderson acceleration (type II, Walker & Ni 2011) of a fixed-point map
// x ↦ x + f(x): the last few steps Δx and changes of the residual Δf give
// the mixing γ = argmin ‖f − ΔF γ‖_W, and the accelerated step is
// f − (ΔX + ΔF) γ. On a linear map this is GMRES on f(x) = 0; where a
// preconditioned iteration converges linearly along a few slow modes (the
// solver's clamped Newton steps along a sheet's soft near-mechanism modes,
// PrimoOptions::anderson) it extrapolates along them. The solver
// safeguards the step (kept only if it lowers the energy further than the
// plain one, else the history restarts).

#include <Eigen/Core>
#include <deque>
#include <functional>

namespace cf::primo {

class AndersonHistory {
 public:
  /// memory: column pairs (Δx, Δf) kept at most (the oldest is dropped first); 0 keeps none.
  explicit AndersonHistory(int memory) : memory_(memory) {}
  AndersonHistory() = default;

  /// Adds one column pair: dx the step from one iterate to the next, df the change of the residual
  /// f over it (both n). A pair with df = 0 carries nothing and is skipped; returns whether it was kept.
  bool add(const Eigen::VectorXd& dx, const Eigen::VectorXd& df);
  /// The accelerated step from an iterate whose residual is f: f − (ΔX + ΔF) γ with γ minimising
  /// ‖f − ΔF γ‖ in the inner product ⟨a, b⟩ = aᵀ W b (weight applies the symmetric positive
  /// definite W). f itself without columns, or when the least-squares system is singular.
  Eigen::VectorXd step(const Eigen::VectorXd& f,
                       const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& weight) const;
  /// Applies fn to every stored vector (re-expressing them at a new linearisation point).
  void transform(const std::function<void(Eigen::VectorXd&)>& fn);

  int size() const { return int(columns_.size()); }
  void clear() { columns_.clear(); }

 private:
  struct Column {
    Eigen::VectorXd dx, df;
  };
  int memory_ = 0;
  std::deque<Column> columns_;
};

}  // namespace cf::primo
