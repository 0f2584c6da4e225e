// PrimoSolver::solve(): Newton-type iterations, each (while far from rest)
// Gauss–Seidel local shape matching sweeps, then one global step: assemble
// the 6×6-block system into its fixed CSC value slots (fixed units become
// identity rows, so the pattern never changes), factor it with CHOLMOD or
// reuse the last factor (PrimoOptions::reuse_factorization), solve, project
// every unit to a rigid motion (Horn), accept λ = 1 if the energy drops,
// else halve λ (or double it while a full step keeps lowering it). A solve
// whose units disagree wildly (a scrambled mesh) starts with a rotation
// consensus restart. Everything is deterministic for any thread count.
//
// Step control lives in Impl::run and carries over between solve() calls
// until the problem changes, so k calls of one iteration each behave like
// one call of k iterations.
//
// Lagged factorisation: after an accepted step the next iteration (and the
// first of the next solve()) first tries the last numeric factor with a
// freshly assembled gradient. It refactors when the lagged step's Newton
// decrement (−gᵀu) is more than half the previous iteration's (convergence
// slowed), when the step fails to lower the energy within two halvings, or
// after a step that needed a halving or achieved less than half the decrease
// its model predicted. lag_min_gain > 0 replaces the Newton-decrement rule
// for a problem that converges linearly (a soft sheet held by a stiff
// stretch term, where a fresh factor gains little more per iteration than a
// lagged one): the lagged factor is kept while each lagged step lowers the
// energy by at least that fraction of the relative decrease the last freshly
// factored step achieved (not counting the first iteration after a change,
// which removes the change itself).
//
// second_order (the default): exact Newton on the rigid motions. Each
// unit's rotation block gets, beyond the Gauss–Newton JᵀJ, the curvature its
// residuals give along rigid motions (a point turns by ½ ω×(ω×a) beyond the
// linear step), so the model is the second-order Taylor expansion of E.
// Gauss–Newton alone converges linearly wherever the residuals stay large at
// the solution (a bent bar: measured rate ≈ 0.4 per iteration at 2.1k faces,
// even refactoring every step); the exact Hessian converges quadratically
// there (Newton decrement 2e-3, 5e-5, 5e-8, 1e-13). Away from a minimum that
// Hessian can be indefinite: CHOLMOD then stops at a non-positive pivot, and
// the step is redone with each unit's curvature clamped to its non-negative
// eigenvalues (SPD again). Where the residuals vanish at the solution (a
// rigid fold) the curvature vanishes too and the step is Gauss–Newton.
//
// exact_hessian (what folding uses): the exact Hessian from the first
// iteration on, not only near a minimum. A curved fold is a stressed
// equilibrium (bent panels, springs far weaker than bending, a stiff stretch
// term), whose soft near-mechanism modes get much of their stiffness from
// that curvature, some of it negative: clamped curvature overestimates it
// and Gauss–Newton ignores it, and both then converge linearly at a rate that
// leaves every step at the iteration cap (measured on the curved pleat,
// lib/primo/README.md "Solving a step").
//
// anderson (off by default, primo_anderson.cpp): after each accepted step
// the Anderson mixing of the last steps is tried too and kept only if it
// ends lower still.

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "primo/primo_solver_impl.h"
#include "primo/serial_openmp.h"
#include "util/error.h"
#include "util/timer.h"

namespace cf::primo {

// A solve where some coupled units disagree by more than restart_angle (a
// scrambled mesh, a handle just turned a long way) starts with the rotation
// consensus restart, kept if it lowers the energy: the harmonic rotation
// field between the fixed units is the shape a large bend or twist heads
// for, so the Newton iterations only polish it.
void PrimoSolver::Impl::try_restart(double& E, SolveStats& st, std::vector<RigidMotion>& trial) {
  if (!(opt.restart_angle > 0 && rotation_mismatch(false) > opt.restart_angle)) return;
  Timer t;
  consensus_restart(trial);
  const double Er = energy_of(trial).total();
  if (Er < E) {
    E = Er;
    std::swap(motion, trial);
    st.restarted = true;
  }
  st.restart_s = t.seconds();
}

// Local sweeps only where large rotations are still to be made: a state
// whose neighbouring units disagree by more than local_sweep_angle on
// average, or after a global step that turned some unit that far. A sweep is
// kept only if the energy drops.
void PrimoSolver::Impl::local_sweeps(int it, bool first, double& E, IterationStats& is,
                                     std::vector<RigidMotion>& trial) {
  bool& far = run.far;
  if (first && far) far = rotation_mismatch(true) > opt.local_sweep_angle;
  if (!far || opt.local_sweeps <= 0) return;
  Timer t;
  trial = motion;
  for (int sweep = 0; sweep < opt.local_sweeps; ++sweep) {
    local_sweep(trial);
    const double Es = energy_of(trial).total();
    if (!std::isfinite(Es)) throw Error("solver diverged: non-finite energy at iteration " + std::to_string(it));
    if (!(Es < E)) break;
    E = Es;
    motion = trial;
    ++is.local_sweeps;
  }
  is.local_s = t.seconds();
}

// One global step from energy E: the lagged factor if allowed, else a fresh
// one; then the line search. Returns whether a step lowered the energy (to
// E1, state in trial); predicted is −gᵀu of the factor used.
bool PrimoSolver::Impl::global_step(int it, double E, IterationStats& is, SolveStats& st,
                                    std::vector<RigidMotion>& trial, std::vector<RigidMotion>& trial2, double& E1,
                                    double& predicted) {
  const PrimoOptions& o = opt;
  const bool gain_rule = o.lag_min_gain > 0;
  const bool quasi = o.quasi_newton > 0;
  Eigen::VectorXd u;
  bool lagged = (o.reuse_factorization || quasi) && factor_valid && !run.need_refactor;
  bool accepted = false;
  for (;;) {
    Timer t;
    double damping = o.damping;
    Curvature curvature = o.exact_hessian   ? Curvature::exact
                          : !o.second_order ? Curvature::none
                          : run.near        ? Curvature::exact
                          : run.curvature   ? Curvature::clamped
                                            : Curvature::none;
    // exact_hessian: while the exact Hessian keeps meeting non-positive
    // pivots, skip it for a few iterations (exact_skip.h).
    const bool skipped = o.exact_hessian && !lagged && run.exact_skip.skip();
    if (skipped) curvature = Curvature::clamped;
    assemble(!lagged, damping, curvature);
    add_secant_pair();
    is.assembly_s += t.seconds();
    if (!lagged) {
      t.reset();
      const SerialOpenMp serial;
      if (!analysed) analyse();
      chol.factorize(A);
      // Away from a minimum the exact Hessian can be indefinite (the
      // factorisation stops at a non-positive pivot): this step drops the
      // negative curvature of each unit instead.
      if (o.exact_hessian && curvature == Curvature::exact) run.exact_skip.record(chol.info() != Eigen::Success);
      if (chol.info() != Eigen::Success && curvature == Curvature::exact) {
        ++st.factorizations;
        ++is.indefinite;
        curvature = Curvature::clamped;
        assemble(true, damping, curvature);
        chol.factorize(A);
      }
      // Not positive definite to working precision: raise the damping.
      for (int tries = 0; chol.info() != Eigen::Success && tries < 6; ++tries) {
        damping = std::max(damping * 100, 1e-10);
        assemble(true, damping, curvature);
        chol.factorize(A);
      }
      if (chol.info() != Eigen::Success) {
        factor_valid = false;
        throw Error("solver diverged: factorisation failed at iteration " + std::to_string(it));
      }
      is.factorization_s += t.seconds();
      is.refactored = true;
      ++st.factorizations;
      factor_valid = true;
    }
    t.reset();
    // quasi_newton: only a factor of the slide (clamped after the exact
    // Hessian met non-positive pivots twice in a row, exact_skip.h) is kept
    // and corrected; where exact and clamped steps alternate (the curved
    // pleat) the exact ones converge the step and are left alone.
    if (!lagged) run.factor_clamped = curvature == Curvature::clamped && (skipped || run.exact_skip.pending() > 0);
    is.secant_pairs = 0;
    if (quasi && run.factor_clamped && run.secants.size() > 0) {
      // L-BFGS on the factor; a direction that is not a descent one gives way to the factor's own.
      u = run.secants.apply(-g, [&](const Eigen::VectorXd& r) { return Eigen::VectorXd(chol.solve(r)); });
      if (u.allFinite() && -g.dot(u) > 0)
        is.secant_pairs = run.secants.size();
      else
        run.secants.clear();
    }
    if (is.secant_pairs == 0)
      u = o.truncated_newton > 0 && !lagged && curvature == Curvature::clamped ? truncated_newton_direction(is)
                                                                               : Eigen::VectorXd(chol.solve(-g));
    is.solve_s += t.seconds();
    if (!u.allFinite()) throw Error("solver diverged: non-finite step at iteration " + std::to_string(it));
    predicted = -g.dot(u);  // decrease the quadratic model of this factor promises
    is.decrement = predicted;
    if (!lagged) is.curvature = int(curvature);
    // The Newton decrement falls fast under a fresh factor; when a lagged
    // one no longer halves it per iteration, convergence has slowed to a
    // crawl and a refactorisation pays for itself.
    if (lagged && !gain_rule && !quasi && predicted > 0.5 * run.prev_decrement) {
      lagged = false;
      is.lagged_rejected = true;
      continue;
    }
    double lambda = 1;
    const int max_halvings = lagged ? std::min(2, o.max_halvings) : o.max_halvings;
    int halvings = 0;
    t.reset();
    for (;; ++halvings) {
      project(u, lambda, trial);
      E1 = energy_of(trial).total();
      if (!std::isfinite(E1)) throw Error("solver diverged: non-finite energy at iteration " + std::to_string(it));
      if (E1 < E) {
        accepted = true;
        break;
      }
      if (halvings == max_halvings) break;
      lambda *= 0.5;
    }
    // A full step that worked may be short (a lagged factor whose
    // curvature is stale, or the linearised rotations): try doubling it.
    if (accepted && halvings == 0) {
      for (int e = 0; e < o.max_expansions; ++e) {
        project(u, 2 * lambda, trial2);
        const double E2 = energy_of(trial2).total();
        if (!(E2 < E1)) break;
        std::swap(trial, trial2);
        E1 = E2;
        lambda *= 2;
      }
    }
    bool moved_off = false;
    if (accepted && !lagged && curvature == Curvature::clamped && o.negative_curvature)
      moved_off = negative_curvature_step(u, lambda, is, trial, trial2, E1);
    // A kept correction, like a move, is no step λu of the factor: the histories start afresh.
    if (accepted && !moved_off && o.corrected_steps > 0)
      moved_off = corrected_step(u, lambda, is, trial, trial2, E1);
    if (accepted && !moved_off) record_step(u, lambda);
    if (accepted && o.anderson > 0) anderson_step(u, lambda, moved_off, is, trial, trial2, E1);
    is.projection_s += t.seconds();
    is.halvings = halvings;
    is.lambda = accepted ? lambda : 0;
    if (accepted || !lagged) break;
    lagged = false;  // the lagged factor gave no descent: refactor and redo this iteration
    is.lagged_rejected = true;
  }
  return accepted;
}

// Negative curvature (PrimoOptions::negative_curvature). The clamped system
// M is the exact Hessian H plus N, the per-unit curvature the clamp dropped
// (block diagonal, PSD): H = M − N. A direction v with vᵀNv > vᵀMv has
// negative exact curvature, and the largest such ratio is the top eigenvalue
// of M⁻¹N, found by a few power iterations on the factor already at hand
// (one solve each), warm-started from the last search's direction. Measured
// on the 8.4k-face twisted bar: the harmonic start (consensus restart) lies
// near a saddle, every exact factorisation there is indefinite, and clamped
// steps leave it at a geometric rate (decrements 1.6e-6, 2e-6, 1.6e-6, 5e-6,
// 2e-5, ... over ten iterations, two factorisations each); the clamp drops
// exactly the curvature that points the way out. So after a clamped step λu
// the state also moves along ±v (the descent sign) by τ, starting at the
// step's own M-length, doubled while the energy keeps dropping (halved if
// the first try does not), each trial also relaxed by one step on the same
// factor: no factorisation. Kept only if it lowers the energy below the
// clamped step's E1.
bool PrimoSolver::Impl::negative_curvature_step(const Eigen::VectorXd& u, double lambda, IterationStats& is,
                                                std::vector<RigidMotion>& trial, std::vector<RigidMotion>& trial2,
                                                double& E1) {
  constexpr int kPowerIterations = 10, kDoublings = 12, kHalvings = 3;
  const int n = 6 * num_units();
  const auto times_N = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd y(n);
    parallel(num_units(), [&](int k) { y.segment<6>(6 * k) = negative[size_t(k)] * x.segment<6>(6 * k); });
    return y;
  };
  Eigen::VectorXd x = negative_dir.size() == n ? negative_dir : u;
  for (int k = 0; k < kPowerIterations; ++k) {
    const Eigen::VectorXd y = times_N(x);
    if (!(y.squaredNorm() > 0)) return false;  // no curvature was dropped
    x = chol.solve(y);
    const double norm = x.norm();
    if (!(norm > 0) || !std::isfinite(norm)) return false;
    x /= norm;
  }
  const Eigen::VectorXd Mx = A.selfadjointView<Eigen::Lower>() * x;
  const double xMx = x.dot(Mx), xNx = x.dot(times_N(x));
  negative_dir = x;
  if (!(xMx > 0)) return false;
  is.negative_ratio = xNx / xMx;
  if (!(is.negative_ratio > 1)) return false;  // no negative curvature found
  if (g.dot(x) > 0) x = -x;
  const Eigen::VectorXd base = lambda * u;
  const double uMu = base.dot(A.selfadjointView<Eigen::Lower>() * base);
  double tau = std::sqrt(uMu / xMx);
  if (!(tau > 0)) return false;
  double best = E1, best_tau = 0;
  // Each trial is also tried relaxed by one step on the factor at hand with
  // the gradient at the trial (assembly and one solve, no factorisation),
  // and the lower of the two counts: the buckling path bends away from the
  // straight line ±τv, whose energy soon rises for want of the other units
  // following; relaxed, the search goes on far further along it (the 8.4k
  // twist: τ 11.8 instead of 2.95 at its first move).
  std::vector<RigidMotion> relaxed(motion.size());
  const auto try_tau = [&](double ta) {
    project(base + ta * x, 1, trial2);
    double Et = energy_of(trial2).total();
    relaxed_step(trial2, relaxed);
    const double Er = energy_of(relaxed).total();
    if (Er < Et) {
      Et = Er;
      std::swap(trial2, relaxed);
    }
    if (!(Et < best)) return false;
    best = Et;
    best_tau = ta;
    std::swap(trial, trial2);
    return true;
  };
  if (try_tau(tau)) {
    for (int k = 0; k < kDoublings && try_tau(2 * tau); ++k) tau *= 2;
  } else {
    for (int k = 0; k < kHalvings && !try_tau(tau *= 0.5); ++k) {
    }
  }
  if (best_tau == 0) return false;
  E1 = best;
  is.negative_step = best_tau;
  return true;
}

// After an accepted step from E_before to E_after: decides whether the next
// iteration may reuse the factor, and returns whether solve() has converged.
bool PrimoSolver::Impl::step_control(double E_before, double E_after, double predicted, const IterationStats& is) {
  const PrimoOptions& o = opt;
  const bool gain_rule = o.lag_min_gain > 0;
  const double decrease = E_before - E_after;
  const double rel = decrease / E_before;
  if (o.second_order && is.refactored && is.halvings > 0) run.curvature = true;
  // Under lag_min_gain the caller has chosen the linear-convergence policy
  // (curved folding); the exact Hessian there was measured to cost more
  // factorisations per fold step (1.75 against 1.35), so it stays off.
  run.near = !gain_rule && is.halvings == 0 && !run.far;
  // A lagged step that needed a halving or fell short of half its model's
  // promise means the factor is stale.
  bool good_step;
  if (gain_rule) {
    // Linear convergence (a soft sheet under stiff stretch): a fresh factor
    // gains little more per iteration than a lagged one, so keep the lagged
    // factor while it earns lag_min_gain of what the last fresh one did.
    // The first iteration after a change removes the change itself (a
    // predicted fold step: most of the energy) and sets no yardstick for
    // the polishing iterations after it; until a later fresh step sets
    // one, the first lagged step does.
    const bool first = ++run.iterations == 1;
    if (!is.refactored && !(run.fresh_gain > 0)) run.fresh_gain = rel;
    good_step = is.refactored || rel >= o.lag_min_gain * run.fresh_gain;
    if (is.refactored && !first) run.fresh_gain = rel;
  } else {
    good_step = is.halvings == 0 && decrease >= 0.5 * predicted;
  }
  run.need_refactor = !good_step;
  if (o.quasi_newton > 0) {
    // Quasi-Newton on a kept factor: refactor after quasi_newton_lag
    // iterations on it, or after a step whose line search struggled.
    run.lag_count = is.refactored ? 0 : run.lag_count + 1;
    run.need_refactor = is.halvings > 1 || run.lag_count >= o.quasi_newton_lag || !run.factor_clamped;
    // A step that removed more than half the energy is a transient (a fold
    // step's prediction corrected, 1.6e5 -> 341 -> 21.5 on shell6), where
    // fresh Newton steps converge fast and secant pairs describe nothing
    // that lasts: refactor, and start the history afresh.
    if (rel > 0.5) {
      run.need_refactor = true;
      forget_secants();
    }
  }
  run.prev_decrement = predicted;
  // Under lag_min_gain or quasi_newton only a fresh factor may declare
  // convergence: a stale one's tiny steps would fake it, so it hands over
  // to a fresh one.
  const bool fresh_converges_only = gain_rule || o.quasi_newton > 0;
  if (fresh_converges_only && !is.refactored && rel < o.tolerance) run.need_refactor = true;
  return E_after <= energy_floor || (rel < o.tolerance && (is.refactored || (!fresh_converges_only && good_step)));
}

SolveStats PrimoSolver::solve() {
  Impl& s = *m;
  SolveStats st;
  std::vector<RigidMotion> trial(s.motion.size()), trial2(s.motion.size());
  double E = s.energy_of(s.motion).total();
  st.energy_start = E;
  if (!std::isfinite(E)) throw Error("solver diverged: non-finite energy at iteration 0");
  if (E <= s.energy_floor) {
    st.energy_end = E;
    st.converged = true;
    return st;
  }
  s.try_restart(E, st, trial);
  // A kept restart is the solve's first iteration: one global solve (two on
  // the units' Laplacian), like a Newton step, and like one it counts
  // against max_iterations, so a caller stepping one iteration per solve()
  // sees its shape before any factorisation of the 6×6-block system.
  int first = 1;
  if (st.restarted && s.opt.max_iterations > 0) {
    IterationStats is;
    is.iteration = 1;
    is.restart = true;
    is.energy = E;
    st.iterations.push_back(is);
    first = 2;
    if (E <= s.energy_floor) st.converged = true;
    // The harmonic field can be a saddle (a twisted tube, which lowers its
    // energy by caving in): the first Newton step is then on clamped
    // curvature, so the move along negative curvature can leave it at
    // once instead of after Gauss–Newton steps have converged onto it.
    if (s.opt.negative_curvature) s.run.curvature = true;
  }
  for (int it = first; it <= s.opt.max_iterations && !st.converged; ++it) {
    IterationStats is;
    is.iteration = it;
    s.local_sweeps(it, it == first, E, is, trial);
    double E1 = E, predicted = 0;
    if (!s.global_step(it, E, is, st, trial, trial2, E1, predicted)) {
      // No descent along a fresh Newton direction even at λ = 2^-max_halvings:
      // at a minimum to working precision (or stuck).
      is.energy = E;
      st.iterations.push_back(is);
      st.converged = true;
      break;
    }
    for (int k = 0; k < s.num_units(); ++k)
      if (!s.units[size_t(k)].fixed)
        is.max_rotation = std::max(
            is.max_rotation, Eigen::AngleAxisd(trial[size_t(k)].R * s.motion[size_t(k)].R.transpose()).angle());
    s.run.far = is.max_rotation > s.opt.local_sweep_angle;
    std::swap(s.motion, trial);
    const double E_before = E;
    E = E1;
    is.energy = E;
    st.iterations.push_back(is);
    if (s.step_control(E_before, E, predicted, is)) {
      st.converged = true;
      break;
    }
  }
  st.energy_end = E;
  return st;
}

}  // namespace cf::primo
