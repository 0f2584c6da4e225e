#include "fold/step_predictor.h"

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>

#include "fold/unit_motions.h"
#include "primo/horn_fit.h"
#include "util/number_format.h"

namespace cf::fold {
namespace {

// Corrector rounds (solver calls of up to 2 iterations, fold_solver_options) a prediction gets to end
// below the unpredicted start while each lowers its energy by the factor
// kPredictorFall at least.
constexpr int kPredictorRounds = 3;
constexpr double kPredictorFall = 0.1;

}  // namespace

StepPredictor::StepPredictor(const FoldMesh& mesh, const CreaseUnits& units) : m_mesh(mesh) {
  m_unit_vertices.resize(static_cast<size_t>(units.num_units));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) m_unit_vertices[static_cast<size_t>(units.face_unit(f))].push_back(mesh.F(f, k));
  for (std::vector<int>& vs : m_unit_vertices) {
    std::sort(vs.begin(), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
  }
}

// Linear predictor: every free unit repeats the motion it made over the
// last step (a rigid fold about a fixed line is then exact). Returns
// whether there was a last step to repeat. Where panels bend, repeating
// each unit's motion stretches the sheet at second order (neighbours turn
// by slightly different rotations, each about its own displacement), so
// the predicted state's energy can be far above the unpredicted start's
// while it is much nearer the step's solution: solve_step judges it after
// a round of corrector iterations, not by its raw energy.
//
// Repeating each unit's own motion is exact only where every unit turns
// about one fixed line. Where many creases fold at once each unit's motion
// is a product of rotations about lines that themselves move, and two
// neighbours repeating their own motions part by the step's angle squared
// times their distance from where they started (measured on shell6 of the
// corpus, 10.8k triangles: 9e4 against 0.25 unpredicted at 1° steps, 9e6
// against 6.4 at 5°). So a second prediction extrapolates the sheet's
// vertex positions linearly and fits each unit's rigid motion to its
// vertices there (neighbours fit one field, so they part only by the fit's
// residual, of the order of an edge, not of the sheet); the step takes the
// lower-energy one of the two.
bool StepPredictor::predict(primo::PrimoSolver& solver, const std::vector<primo::RigidMotion>& last,
                            const std::vector<primo::RigidMotion>& before, int step,
                            const std::function<void(const std::string&)>& trace) const {
  if (before.empty()) return false;
  // A last step that moved nothing (step 0, the flat sheet, before step 1)
  // predicts the unpredicted start itself, which any corrector round lowers
  // and so keeps; kept, it skipped the continuation twin that a step without
  // a prediction is solved through. Measured (3x edge, --step 5, step 1 =
  // 1-degree sub-steps 1-5): shell6's sub-step 1 ended at the cap (50
  // iterations, E 0.00152) and converges in 24 (E 0.00131), the step in 78
  // iterations against 132, 17.9 against 34.8 CPU s; Treble_Clef's in 30
  // against 60 (the step 66 against 114, 3.5 against 6.0 s).
  bool moved = false;
  for (int u = 0; u < solver.num_units() && !moved; ++u) {
    const primo::RigidMotion& a = before[static_cast<size_t>(u)];
    const primo::RigidMotion& b = last[static_cast<size_t>(u)];
    moved = !solver.is_fixed(u) && (a.R != b.R || a.t != b.t);
  }
  if (!moved) return false;
  set_free_motions(solver, before);
  const Eigen::MatrixX3d X_before = solver.vertices();
  set_free_motions(solver, last);
  const Eigen::MatrixX3d X_pred = 2 * solver.vertices() - X_before;
  std::vector<primo::RigidMotion> repeated = last, fitted = last;
  for (int u = 0; u < solver.num_units(); ++u) {
    if (solver.is_fixed(u)) continue;
    const primo::RigidMotion& a = before[static_cast<size_t>(u)];
    const primo::RigidMotion& b = last[static_cast<size_t>(u)];
    repeated[static_cast<size_t>(u)] = b.then(a.inverse().then(b));
    const std::vector<int>& vs = m_unit_vertices[static_cast<size_t>(u)];
    Eigen::Matrix3Xd x(3, static_cast<Eigen::Index>(vs.size())), y(3, x.cols());
    for (size_t k = 0; k < vs.size(); ++k) {
      x.col(static_cast<Eigen::Index>(k)) = m_mesh.V.row(vs[k]).transpose();
      y.col(static_cast<Eigen::Index>(k)) = X_pred.row(vs[k]).transpose();
    }
    fitted[static_cast<size_t>(u)] = primo::horn_fit(x, y, Eigen::VectorXd::Ones(x.cols()));
  }
  set_free_motions(solver, fitted);
  const double E_fitted = solver.energy().total();
  set_free_motions(solver, repeated);
  const double E_repeated = solver.energy().total();
  if (E_fitted < E_repeated) set_free_motions(solver, fitted);
  if (trace)
    trace("step " + std::to_string(step) + " prediction: repeated motions E " + format_number(E_repeated) +
          ", fitted to extrapolated positions E " + format_number(E_fitted));
  return true;
}

bool prediction_kept(const primo::SolveStats& round, double start_energy) {
  return round.energy_end < start_energy;
}

// A prediction whose first round still ends above the unpredicted start but
// is converging fast (each round lowers its energy tenfold) gets up to
// kPredictorRounds rounds before it is judged.
bool prediction_gets_another_round(const primo::SolveStats& round, double start_energy, int rounds) {
  return rounds < kPredictorRounds && !prediction_kept(round, start_energy) && !round.converged &&
         round.energy_end < kPredictorFall * round.energy_start;
}

}  // namespace cf::fold
