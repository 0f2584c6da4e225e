#pragma once
// The predictor: where each unit starts a step, from the last two steps'
// motions (repeated, or fitted to the linearly extrapolated vertices), and
// how a prediction is judged after its first corrector rounds. Private to
// lib/fold.

#include <functional>
#include <string>
#include <vector>

#include "fold/crease_units.h"
#include "fold/fold_mesh.h"
#include "primo/primo_solver.h"
#include "primo/rigid_motion.h"

namespace cf::fold {

/// Predicts a step's start from the last two finished steps; built once per mesh.
class StepPredictor {
 public:
  StepPredictor(const FoldMesh& mesh, const CreaseUnits& units);

  /// Poses the free units of `solver` at the lower-energy one of the two
  /// predictions from `last` and `before` (the unit motions of the last two
  /// finished steps); returns false, and changes nothing, when `before` is
  /// empty or no free unit moved between them (step 1 after the flat step 0:
  /// no motion to repeat). `trace` (if set) gets both predictions' energies.
  bool predict(primo::PrimoSolver& solver, const std::vector<primo::RigidMotion>& last,
               const std::vector<primo::RigidMotion>& before, int step,
               const std::function<void(const std::string&)>& trace) const;

 private:
  const FoldMesh& m_mesh;
  // Per unit: the mesh vertices of its faces, each once (the fit).
  std::vector<std::vector<int>> m_unit_vertices;
};

/// Judging a prediction: kept when its corrector rounds end below the energy
/// of the unpredicted start, `start_energy`.
bool prediction_kept(const primo::SolveStats& round, double start_energy);

/// Whether a prediction not yet kept after `rounds` corrector rounds, the
/// last of which ended with `round`, gets another before it is judged.
bool prediction_gets_another_round(const primo::SolveStats& round, double start_energy, int rounds);

}  // namespace cf::fold
