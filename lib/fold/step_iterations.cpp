#include "fold/step_iterations.h"

#include <Eigen/Core>
#include <algorithm>
#include <functional>
#include <vector>

#include "fold/unit_motions.h"
#include "util/number_format.h"

namespace cf::fold {
namespace {

constexpr double kFloorTolerance = 1e-10;
constexpr int kChunk = 2;

// One trace line for a solver call: step, phase, the largest vertex move, energies, the stop rule's
// gain against its threshold, and per iteration λ / halvings / indefinite
// pivots / factorisations / Newton decrement −gᵀu / the accepted step's system
// (g Gauss–Newton, x exact Hessian, c clamped curvature).
void trace_solve(const std::function<void(const std::string&)>& trace, int step, const std::string& phase,
                 const primo::SolveStats& st, double threshold, double moved_mm) {
  std::string line = "step " + std::to_string(step) + " " + phase + ": moved " + format_number(moved_mm) +
                     " mm, E " + format_number(st.energy_start) + " -> " + format_number(st.energy_end) +
                     ", gain " + format_number(st.energy_start - st.energy_end) + " vs " +
                     format_number(threshold) + (st.converged ? ", solver converged" : "") +
                     (st.restarted ? ", restart" : "") + " |";
  for (const primo::IterationStats& it : st.iterations)
    line +=
        " [" + format_number(it.energy) + " l" + format_number(it.lambda) + " h" + std::to_string(it.halvings) +
        " i" + std::to_string(it.indefinite) + (it.refactored ? " f" : "") + " d" + format_number(it.decrement) +
        " " + "gxc"[std::clamp(it.curvature, 0, 2)] +
        (it.secant_pairs > 0 ? " q" + std::to_string(it.secant_pairs) : "") +
        (it.anderson_columns > 0 ? " a" + std::to_string(it.anderson_columns) : "") +
        (it.corrected_lambda > 0 ? " s" + format_number(it.corrected_lambda) : "") +
        (it.cg_stop >= 0 ? " t" + std::to_string(it.cg_iterations) + "rnc"[std::clamp(it.cg_stop, 0, 2)] : "") +
        "]";
  trace(line);
}

}  // namespace

primo::PrimoOptions fold_solver_options(const FoldOptions& o, double stretch) {
  primo::PrimoOptions p;
  p.prism_half_height = o.prism_half_height;
  p.face_weight = 1;
  p.edge_weight = stretch;
  // A few iterations per solve() call (the solver refreshes a stale lagged
  // factor within a call); StepIterations::iterate_on repeats calls so it can stop on this
  // step's own progress (see FoldOptions::tolerance). The solver's
  // tolerance sets its energy floor (corner mismatch of kFloorTolerance ·
  // mean edge length, "at rest"), kept tight so a rigid fold comes out exact.
  p.max_iterations = std::min(kChunk, o.max_iterations);
  p.tolerance = kFloorTolerance;
  p.threads = o.threads;
  // Exact Newton with a fresh factor every iteration: a curved fold is a
  // stressed equilibrium on which Gauss–Newton and a lagged factor converge
  // linearly, too slowly to finish a step within the cap (lib/primo/README.md
  // "Solving a step"); on a rigid fold the curvature vanishes and this is Gauss–Newton.
  p.exact_hessian = true;
  p.reuse_factorization = false;
  // No move along negative curvature (lib/primo/README.md "The solver"):
  // measured on folds it costs and does not converge a step. Under the
  // exact Hessian a clamped step (so a try of the move) follows only an
  // indefinite exact factorisation. shell6 at 3x edge, --step 5
  // --max-angle 15: still no step converged, iterations/factorisations
  // 110/140, 60/73, 60/73 unchanged (138 instead of 140 at step 1), the
  // energy at the cap lower (0.042/0.165/0.395 instead of 0.060/0.215/
  // 0.478), 98 CPU s instead of 70. Improvisation-62 at 3x, --step 5
  // --max-angle 10: no try was kept (same bytes), 165 CPU s instead of
  // 113. patterns/curved-pleat.svg to 15 degrees, default options: steps
  // 1-5 no longer converge within the cap, 446 iterations and 544
  // factorisations instead of 158 and 197, 72 CPU s instead of 19.
  // The plain solver given that CPU does as well on shell6 (--iterations
  // 70: 0.025/0.145/0.411 in 107 CPU s). Trying the move only for a
  // ratio vᵀNv/vᵀMv > 2 keeps curved-pleat converging but leaves shell6
  // where it was (0.062/0.217/0.471) at 97 CPU s.
  p.negative_curvature = false;
  // No quasi-Newton steps on a kept factor (PrimoOptions::quasi_newton,
  // lib/primo/README.md "Solving a step"): memory 8, 3 iterations a factor,
  // shell6 at 3x edge, --step 5 --max-angle 15: 69/42/51 factorisations a
  // step instead of 140/73/73 and step 1 lower (0.0556 against 0.0600), but
  // the predictions of steps 2-3 were then rejected and the energy at the
  // cap rose to 0.91 and 10.4 (against 0.215 and 0.478); the bench's pleat
  // took 20.8/33.6 iterations a step at 2.5k/10k instead of 12.2/15.6 (a
  // step 17.4/27.8 factorisations' worth against 17.5/21.8).
  // No Anderson acceleration (PrimoOptions::anderson, lib/primo/README.md
  // "Solving a step"): memory 3, shell6 at 3x edge, --step 5 --max-angle
  // 15: the energy at the cap falls to 0.0372/0.158/0.387 (from 0.0600/
  // 0.215/0.478) at 78.5 CPU s instead of 74.8, but still no step
  // converges; patterns/curved-pleat.svg to 15 degrees, all steps
  // converging either way, took 164 iterations and 204 factorisations
  // instead of 158 and 197.
  // No truncated Newton steps (PrimoOptions::truncated_newton, measured on
  // Improvisation-62 at 3x edge, --step 5, from 60 degrees): conjugate
  // gradients on the exact Hessian, preconditioned by the clamped factor,
  // meet negative curvature at their second direction in 53 of 59 clamped
  // steps (at the first in 5), so the step is the clamped one lengthened by
  // its curvature ratio (median 0.42): lines' median 50.31 against 50.24
  // degrees at 65, same 60 iterations and 77 factorisations. On
  // patterns/curved-pleat.svg to 15 degrees (cap 10) 260 iterations and 319
  // factorisations against 158 and 197, two steps unconverged.
  // No corrected steps (PrimoOptions::corrected_steps, one try at the
  // step's λ), though they help the solver: Improvisation-62 (3x edge,
  // --step 5, from 60 degrees) lines' median 50.54/53.35 degrees at 65/70
  // against 50.24/52.51 with the same 60 iterations and 76-77
  // factorisations a step, max strain 0.219%/0.242% against 0.223%/0.245%,
  // 83 CPU s against 73 (three tries: the same bytes, 98 s);
  // patterns/curved-pleat.svg to 15 degrees, every step converging either
  // way, 128 iterations and 156 factorisations against 158 and 197, 9.2 CPU
  // s against 14.0, the same energy. But on the stiff valley hub
  // (tests/fold/fold_hold_test.cpp, unconverged steps) the hold's outcome
  // moves: under the 1% bar the lines end at 55.8 degrees, not within 1.5
  // of 60, and under the 0.4% bar the strain reaches 0.43-0.52%; the hold
  // rules' tests would need re-judging first.
  return p;
}

primo::SolveStats StepIterations::solve(primo::PrimoSolver& solver, double E_scale) {
  Eigen::MatrixX3d X_start;
  if (m_options.trace) X_start = solver.vertices();
  const primo::SolveStats stats = solver.solve();
  m_factorizations += stats.factorizations;
  m_iterations += static_cast<int>(stats.iterations.size());
  for (const primo::IterationStats& it : stats.iterations) m_factorization_seconds += it.factorization_s;
  if (m_options.trace)
    trace_solve(m_options.trace, m_step, m_phase, stats, m_options.tolerance * E_scale,
                (solver.vertices() - X_start).rowwise().norm().maxCoeff());
  return stats;
}

bool StepIterations::iterate_on(primo::PrimoSolver& solver, double E_scale, int budget) {
  bool converged = false;
  for (int used = 0; used < budget;) {
    const primo::SolveStats stats = solve(solver, E_scale);
    used += std::max(1, static_cast<int>(stats.iterations.size()));
    // Done at the energy floor, when no descent is left, or when a call's
    // iterations gain less than `tolerance` of what posing this step cost.
    if (stats.converged || stats.iterations.empty() ||
        stats.energy_start - stats.energy_end <= m_options.tolerance * E_scale) {
      converged = true;
      break;
    }
  }
  return converged;
}

// With a softer twin: solve there first (large motions converge fast
// under a soft stretch term), then polish under the real one. The twin's
// result is kept only if it lowers the real energy.
bool StepIterations::iterate(primo::PrimoSolver& solver, primo::PrimoSolver* soft, double E_scale, int budget) {
  if (soft) {
    set_unit_motions(*soft, motions_of(solver));
    soft->drop_factorization();
    // At most half the budget, so a step costs no more iterations than without the twin.
    const int before_soft = m_iterations;
    const std::string outer = m_phase;
    m_phase += " soft";
    iterate_on(*soft, soft->energy().total(), (budget + 1) / 2);
    const int soft_iterations = m_iterations - before_soft;
    budget = std::max(1, budget - soft_iterations);
    m_phase = outer;
    const double before = solver.energy().total();
    const std::vector<primo::RigidMotion> kept = motions_of(solver);
    set_unit_motions(solver, motions_of(*soft));
    const double after = solver.energy().total();
    // The trace says whether the twin's iterations were spent for nothing
    // (Improvisation-62 at 3x edge, --step 5, from 60 degrees: dropped at
    // every step, 24 of the step's 60 iterations).
    if (m_options.trace)
      m_options.trace("step " + std::to_string(m_step) + " " + outer +
                      " soft: " + std::to_string(soft_iterations) + " iterations, real energy " +
                      format_number(after) + " against " + format_number(before) + " at the start, " +
                      (after < before ? "kept" : "dropped"));
    if (!(after < before)) set_unit_motions(solver, kept);
    solver.drop_factorization();
  }
  return iterate_on(solver, E_scale, budget);
}

}  // namespace cf::fold
