#pragma once
// A step's solver calls: the folds' solver options, calls of a few
// iterations each until the step's own progress stops (the stop rule), the
// continuation through a softer twin, and the counts and trace lines the
// step reports. Private to lib/fold.

#include <string>
#include <utility>

#include "fold/fold_sequence.h"
#include "primo/primo_solver.h"

namespace cf::fold {

/// The solver options of a fold, with stretch (edge) weight `stretch`.
primo::PrimoOptions fold_solver_options(const FoldOptions& options, double stretch);

/// The solver calls of one step, counted; made per step.
class StepIterations {
 public:
  StepIterations(int step, const FoldOptions& options) : m_step(step), m_options(options) {}

  /// Names the solves that follow in the trace (FoldOptions::trace).
  void set_phase(std::string phase) { m_phase = std::move(phase); }

  /// One solver call, its iterations and factorisations counted; E_scale is its stop rule's scale.
  primo::SolveStats solve(primo::PrimoSolver& solver, double E_scale);
  /// Calls on `solver` until the stop rule holds or `budget` iterations are
  /// used; returns whether the rule held.
  bool iterate_on(primo::PrimoSolver& solver, double E_scale, int budget);
  /// iterate_on, first through `soft` (the same sheet with a softer stretch
  /// term, or null) on at most half the budget: the continuation.
  bool iterate(primo::PrimoSolver& solver, primo::PrimoSolver* soft, double E_scale, int budget);

  int iterations() const { return m_iterations; }
  int factorizations() const { return m_factorizations; }
  double factorization_seconds() const { return m_factorization_seconds; }

 private:
  int m_step;
  const FoldOptions& m_options;
  std::string m_phase;
  int m_iterations = 0, m_factorizations = 0;
  double m_factorization_seconds = 0;
};

}  // namespace cf::fold
