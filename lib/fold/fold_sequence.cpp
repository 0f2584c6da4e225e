#include "fold/fold_sequence.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fold/edge_caps.h"
#include "fold/fold_schedule.h"
#include "fold/mean_hold.h"
#include "fold/step_iterations.h"
#include "fold/step_predictor.h"
#include "fold/unit_motions.h"
#include "util/check.h"
#include "util/error.h"
#include "util/number_format.h"
#include "util/timer.h"

namespace cf::fold {
namespace {

// Re-solves per step at most for the mean hold and the caps.
constexpr int kMaxHoldRounds = 6;
// The step-1 seed (solve_step) may take this many times --iterations: it
// must end at rest, since the weak springs that follow cannot undo what an
// unfinished seed leaves. rabbit-ear's hex box (2590 triangles) needed 55
// iterations; cut at 50 it ended at energy 0.054 instead of 1e-15, no later
// step converged and 6 of its 30 valleys went to -57..-72° at 30°; with
// this budget every valley follows its schedule, strain 1.3e-7.
constexpr int kSeedBudget = 3;
// Step 1 is solved through the continuation twin only where its stretch
// weight is at least this many times the driving hinges' (the defaults:
// 1000 against 1).
constexpr double kTwinSoftness = 1000;

std::string step_name(int step, double angle_deg) {
  return "step " + std::to_string(step) + " (" + format_number(angle_deg) + "°)";
}

}  // namespace

struct FoldSequence::Impl {
  const FoldMesh& mesh;
  FoldOptions options;
  std::vector<CreaseLine> lines;
  std::vector<std::string> drive_why;  // per line with drive "free", else empty
  std::vector<bool> line_driving;
  CreaseUnits units;
  primo::PrimoSolver solver;
  // The same sheet with a softer stretch term (continuation_stretch), or
  // null: each step is first solved on it, then polished on `solver`.
  std::unique_ptr<primo::PrimoSolver> soft;
  FoldSchedule schedule;
  EdgeCaps caps;
  MeanHold hold;
  StepPredictor predictor;
  // Unit motions of the last two finished steps (step 0: the flat sheet),
  // for the predictor; `before` is empty until two steps exist.
  std::vector<primo::RigidMotion> last, before;

  StepResult solve_sub_step(int step, int reported, const std::string& name);

  Impl(const FoldMesh& mesh_, const FoldOptions& o)
      : mesh(mesh_),
        options(o),
        lines(crease_lines(mesh_)),
        line_driving(driving_lines(mesh_, lines, o.drive, &drive_why)),
        units(crease_units(mesh_, driving_edges(mesh_, lines, line_driving, o.creases),
                           line_of_edges(mesh_, lines), o.creases == CreaseModel::kRigid || o.drive_weight <= 0)),
        solver(mesh_.V, mesh_.F, fold_solver_options(o, o.stretch_weight), units.face_unit),
        schedule(units, line_driving, o),
        caps(units, o),
        hold(mesh_, units, lines, line_driving, schedule, o),
        predictor(mesh_, units) {
    if (o.creases == CreaseModel::kHinged && o.continuation_stretch > 0 &&
        o.continuation_stretch < o.stretch_weight)
      soft = std::make_unique<primo::PrimoSolver>(
          mesh_.V, mesh_.F, fold_solver_options(o, options.continuation_stretch), units.face_unit);
    for (primo::PrimoSolver* s : solvers()) {
      for (int unit : units.anchor_units) s->set_fixed(unit, true);
      // A free hinge bends freely: no face (bending) term across it, the edge
      // term still holds the two prisms together.
      for (const auto& h : units.free_hinges) s->set_hinge(h[0], h[1], 0.0, 0.0);
    }
    pose(0);
    last = motions_of(solver);
  }

  std::vector<primo::PrimoSolver*> solvers() {
    std::vector<primo::PrimoSolver*> out{&solver};
    if (soft) out.push_back(soft.get());
    return out;
  }

  // Signed fold angle of every units.creases entry in the solver's current
  // state, degrees, measured on the written mesh (averaged vertices).
  std::vector<double> measured_angles() const { return measured_angles(solver.vertices()); }
  std::vector<double> measured_angles(const Eigen::MatrixX3d& X) const {
    std::vector<double> a;
    a.reserve(units.creases.size());
    for (const DrivenCrease& c : units.creases)
      a.push_back(fold_angle_deg(X, c.p, c.q, third_vertex(mesh.F, c.face_a, c.p, c.q),
                                 third_vertex(mesh.F, c.face_b, c.p, c.q)));
    return a;
  }

  // seed: springs as stiff as driving creases (see solve_step).
  void pose(int step, bool seed = false) {
    const std::vector<double> angles = schedule.sub_crease_angles(step);
    const double drive_hinge = options.drive_weight > 0 && options.creases == CreaseModel::kHinged
                                   ? options.drive_weight
                                   : options.stretch_weight;
    for (size_t i = 0; i < units.creases.size(); ++i) {
      const DrivenCrease& c = units.creases[i];
      for (primo::PrimoSolver* s : solvers()) {
        if (c.rigid) {
          const auto poses = crease_face_poses(mesh, c, angles[i]);
          s->set_face_pose(c.face_a, poses[0]);
          s->set_face_pose(c.face_b, poses[1]);
        } else if (caps.capped(i) && !seed) {
          // Passed the edge limit: held there as stiffly as stretch.
          const double cap = (c.target_deg < 0 ? -1 : 1) * options.edge_limit_deg;
          s->set_hinge(c.face_a, c.face_b, cap * std::numbers::pi / 180.0, options.stretch_weight);
        } else if (!c.driving && caps.flat_held(i) && !seed) {
          // Past flat against its assignment: pulled back to flat (flat_held).
          s->set_hinge(c.face_a, c.face_b, 0.0, kBranchBarrierWeight);
        } else if (!c.driving) {
          // A spring: weaker than bending, so an angle the sheet cannot take
          // lags or leads instead of stretching the paper.
          s->set_hinge(c.face_a, c.face_b, angles[i] * std::numbers::pi / 180.0,
                       seed ? drive_hinge : options.crease_weight);
        } else {
          // A driving hinge toward its schedule, turned by its line's offset
          // when the line's mean is tracked.
          // The aim stays on the crease's side, between flat and folded flat.
          double a = angles[i];
          if (c.line >= 0 && a != 0)
            a = (a < 0 ? -1 : 1) *
                std::clamp(std::abs(a) + hold.offsets()[static_cast<size_t>(c.line)], 0.0, 180.0);
          s->set_hinge(c.face_a, c.face_b, a * std::numbers::pi / 180.0, drive_hinge);
        }
      }
    }
  }

  // The step's first solve, from the prediction or from the unpredicted start.
  void solve_first(int step, bool seed, double E0, StepIterations& solves, StepResult& r) {
    // Predictor, then corrector: from the predicted state one round of
    // iterations on the real stretch weight removes the second-order stretch
    // the prediction made (measured on the 30 mm curved pleat: 22 -> 0.0104
    // in 2 iterations, below the 0.0107 that 50 iterations from the
    // unpredicted start reach). If that round does not end below the
    // unpredicted start's energy, the step falls back to that start and to
    // the solve without a predictor (the continuation twin, if any).
    bool corrected = false;
    int budget = seed ? kSeedBudget * options.max_iterations : options.max_iterations;
    solves.set_phase(seed ? "seed" : "start");
    if (!seed && predictor.predict(solver, last, before, step, options.trace)) {
      const int before_round = solves.iterations();
      solves.set_phase("predicted");
      primo::SolveStats stats = solves.solve(solver, E0);
      for (int round = 1;
           prediction_gets_another_round(stats, E0, round) && solves.iterations() - before_round < budget; ++round)
        stats = solves.solve(solver, E0);
      if (prediction_kept(stats, E0)) {
        corrected = true;
        r.predicted = true;
        r.converged = stats.converged ||
                      solves.iterate_on(solver, E0, std::max(1, budget - (solves.iterations() - before_round)));
      } else {
        // Back to the last step's motions; a rejected prediction keeps the extrapolated offsets.
        solves.set_phase("rejected, start");
        set_unit_motions(solver, last);
        pose(step);
        solver.drop_factorization();
        budget = std::max(1, budget - (solves.iterations() - before_round));
      }
    }
    if (!corrected) {
      // Step 1 leaves the flat sheet (no motion to predict from). Through
      // the twin only where its stretch is far softer than the driving
      // hinges are stiff (kTwinSoftness): with hinges of weight 100 against
      // its 1000 the twin lets them stretch the sheet and the stiff solve
      // ends on a branch that strains more (the stiff valley hub of
      // FoldHold pulled to 60 degrees: 0.687% against 0.52% from the plain
      // solve).
      const bool twin = step != 1 || options.drive_weight * kTwinSoftness <= options.continuation_stretch;
      r.converged = solves.iterate(solver, twin ? soft.get() : nullptr, E0, budget);
    }
  }

  // The seed's second solve: the springs at their own weight, from the seeded
  // state. Returns the iterations used before it.
  int solve_springs(int step, StepIterations& solves, StepResult& r) {
    pose(step);
    solver.drop_factorization();
    const int phase_start = solves.iterations();
    solves.set_phase("springs");
    r.converged = solves.iterate(solver, soft.get(), solver.energy().total(), options.max_iterations);
    return phase_start;
  }

  // The mean hold and the caps, within the step: re-pose and re-solve from
  // the solution while a driving line's mean is off its schedule or an edge
  // has passed the edge limit, on what the solve left of the step's budget, and
  // at least a fifth of it (a step that used its whole budget still gets
  // its caps and a mean correction). phase_start: the iterations used before
  // the solve whose budget this shares (the seed's springs; 0 otherwise).
  void hold_rounds(int step, const std::vector<double>& scheduled, int phase_start, StepIterations& solves,
                   StepResult& r) {
    int hold_budget = std::max(options.max_iterations - (solves.iterations() - phase_start),
                               std::max(1, options.max_iterations / 5));
    for (int round = 0; round < kMaxHoldRounds && hold_budget > 0; ++round) {
      const std::vector<double> angles = measured_angles();
      const bool capped_more = caps.add(angles);
      const std::vector<LineFigures> figures = line_figures(mesh, units, lines, angles, scheduled);
      const bool moved = hold.round(round, solver, figures);
      if (!capped_more && !moved) break;
      pose(step);
      solver.drop_factorization();
      const int before_round = solves.iterations();
      solves.set_phase("hold " + std::to_string(round + 1));
      r.converged = solves.iterate_on(solver, solver.energy().total(), hold_budget);
      hold_budget -= std::max(1, solves.iterations() - before_round);
      ++r.hold_rounds;
    }
    // Converged means the whole step: its last solve stopped on its rule and
    // a further round would change nothing (every tracked line's mean within
    // 0.01°, no edge to cap or hold). A step whose rounds ran out of budget
    // or rounds first is not converged, whatever its last solve did.
    const std::vector<double> angles = measured_angles();
    const std::vector<LineFigures> figures = line_figures(mesh, units, lines, angles, scheduled);
    const bool caps_settled = caps.settled(angles), hold_settled = hold.settled(figures);
    if (options.trace && r.converged && !(caps_settled && hold_settled))
      options.trace(
          "step " + std::to_string(step) + ": the last solve converged, but " +
          (hold_settled ? "an edge passed its cap or flat" : "a driving line's mean is off its schedule") +
          " when the hold rounds ran out: not converged");
    r.converged = r.converged && caps_settled && hold_settled;
    // The last round's raises are judged too: a line backed off here starts the next step where it started this
    // one.
    hold.end_rounds(solver, r.hold_rounds > 0 ? figures : std::vector<LineFigures>());
  }
};

FoldSequence::FoldSequence(const FoldMesh& mesh, const FoldOptions& options)
    : m(std::make_unique<Impl>(mesh, options)) {}
FoldSequence::~FoldSequence() = default;
FoldSequence::FoldSequence(FoldSequence&&) noexcept = default;
FoldSequence& FoldSequence::operator=(FoldSequence&&) noexcept = default;

int FoldSequence::last_step() const { return m->schedule.last_step(); }
double FoldSequence::angle_deg(int step) const { return m->schedule.angle(step); }
std::vector<double> FoldSequence::crease_angles_deg(int step) const { return m->schedule.crease_angles(step); }
const CreaseUnits& FoldSequence::units() const { return m->units; }
const std::vector<CreaseLine>& FoldSequence::lines() const { return m->lines; }
const std::vector<bool>& FoldSequence::line_driving() const { return m->line_driving; }
const std::vector<std::string>& FoldSequence::line_drive_reasons() const { return m->drive_why; }
const primo::PrimoSolver& FoldSequence::solver() const { return m->solver; }
double FoldSequence::prism_half_height() const { return m->solver.prism_half_height(); }

// Sub-step `step` (FoldSchedule's sub-steps; a step when steps are not
// split), named `name` in errors, as a whole step: its counts, figures and
// positions. Throws StepDiverged naming `reported`.
StepResult FoldSequence::Impl::solve_sub_step(int step, int reported, const std::string& name) {
  const Timer timer;
  StepResult r;
  r.step = step;
  r.angle_deg = schedule.sub_angle(step);
  // Leaving the flat sheet is a bifurcation: many rigid modes (a Miura
  // column staying flat, a vertex folding the other way) start there, and
  // springs far weaker than bending cannot pick one. The first step is
  // therefore solved twice: with the springs as stiff as the driving creases
  // (so every crease starts on its drawn mountain/valley branch), then with
  // their own weight from that state.
  const bool seed = step == 1 && options.creases == CreaseModel::kHinged && units.springs > 0;
  const std::vector<double> start_angles = measured_angles();
  caps.start(start_angles);
  const std::vector<double> scheduled = schedule.sub_crease_angles(step);
  hold.start_step(step, seed, solver, last, before, start_angles, scheduled);
  pose(step, seed);
  // Each step starts with a fresh factorisation. The predicted state is a
  // real change, which a factor lagged from the last step handles poorly
  // (measured: 2.9 factorisations and 9 iterations per step instead of 1.1
  // and 4.7), and the step's result then depends only on the unit motions and
  // poses that state.json stores, so --resume is exact.
  solver.drop_factorization();
  // The stop rule's scale: what posing this step's angles on the last
  // solution disturbed, before the predictor removes most of it.
  const double E0 = solver.energy().total();
  StepIterations solves(step, options);
  try {
    solve_first(step, seed, E0, solves, r);
    const int phase_start = seed ? solve_springs(step, solves, r) : 0;
    hold_rounds(step, scheduled, phase_start, solves, r);
  } catch (const Error& e) {
    throw StepDiverged(reported, name + " diverged: " + e.what());
  }
  r.iterations = solves.iterations();
  r.factorizations = solves.factorizations();
  r.factorization_seconds = solves.factorization_seconds();
  r.energy = solver.energy();
  if (!std::isfinite(r.energy.face) || !std::isfinite(r.energy.edge))
    throw StepDiverged(reported, name + " diverged: energy is not finite (edge " + format_number(r.energy.edge) +
                                     ", face " + format_number(r.energy.face) + ")");
  r.X = solver.vertices();
  if (!r.X.allFinite()) throw StepDiverged(reported, name + " diverged: vertex positions are not finite");
  r.figures = step_figures(mesh, units, r.X, solver.face_corners(), scheduled);
  r.lines = line_figures(mesh, units, lines, r.figures.crease_angle_deg, scheduled);
  for (size_t l = 0; l < r.lines.size(); ++l) {
    r.lines[l].hold_offset_deg = hold.solved_offsets()[l];
    r.lines[l].hold_backed_off = hold.backed_off()[l];
  }
  if (!(r.figures.guard_strain_max <= options.max_strain)) {
    const int e = r.figures.guard_strain_max_edge;
    throw StepDiverged(reported, name + " diverged: strain exploded, edge " + std::to_string(e) + " (vertices " +
                                     std::to_string(mesh.E(e, 0)) + "-" + std::to_string(mesh.E(e, 1)) +
                                     ") has strain " + format_number(r.figures.guard_strain_max) + " > limit " +
                                     format_number(options.max_strain));
  }
  if (options.trace)
    options.trace("step " + std::to_string(step) + " done: " + std::to_string(r.iterations) + " iterations, " +
                  std::to_string(r.factorizations) + " factorisations, " + std::to_string(r.hold_rounds) +
                  " hold rounds, " + (r.predicted ? "predicted" : "not predicted") + ", " +
                  (r.converged ? "converged" : "not converged") + ", strain max " +
                  format_number(r.figures.strain_max) + ", E " + format_number(r.energy.total()));
  before = std::move(last);
  last = motions_of(solver);
  hold.end_step();
  r.seconds = timer.seconds();
  return r;
}

int FoldSequence::sub_steps(int step) const {
  return step == 0 ? 1 : m->schedule.step_end(step) - m->schedule.step_end(step - 1);
}

StepResult FoldSequence::solve_step(int step,
                                    const std::function<void(int sub_step, double angle_deg)>& on_sub_step) {
  const Timer timer;
  StepResult r;
  r.converged = r.predicted = true;
  r.sub_steps = sub_steps(step);
  const int end = m->schedule.step_end(step), first = end - r.sub_steps + 1;
  const std::string name = step_name(step, m->schedule.angle(step));
  std::vector<bool> backed_off(m->lines.size(), false);
  for (int i = first; i <= end; ++i) {
    StepResult s = m->solve_sub_step(
        i, step, r.sub_steps > 1 ? name + " at sub-step " + format_number(m->schedule.sub_angle(i)) + "°" : name);
    r.iterations += s.iterations;
    r.factorizations += s.factorizations;
    r.factorization_seconds += s.factorization_seconds;
    r.hold_rounds += s.hold_rounds;
    r.converged = r.converged && s.converged;
    r.predicted = r.predicted && s.predicted;
    for (size_t l = 0; l < s.lines.size(); ++l) backed_off[l] = backed_off[l] || s.lines[l].hold_backed_off;
    if (i < end && on_sub_step) on_sub_step(i - first + 1, s.angle_deg);
    if (i == end) {
      r.figures = std::move(s.figures);
      r.lines = std::move(s.lines);
      r.energy = s.energy;
      r.X = std::move(s.X);
    }
  }
  // A line backed off in any sub-step backed off in the step.
  for (size_t l = 0; l < r.lines.size(); ++l) r.lines[l].hold_backed_off = backed_off[l];
  r.step = step;
  r.angle_deg = m->schedule.angle(step);
  r.seconds = timer.seconds();
  return r;
}

std::vector<primo::RigidMotion> FoldSequence::unit_motions() const { return m->last; }
std::vector<primo::RigidMotion> FoldSequence::previous_unit_motions() const { return m->before; }

const std::vector<double>& FoldSequence::drive_offsets() const { return m->hold.offsets(); }
const std::vector<double>& FoldSequence::previous_drive_offsets() const { return m->hold.previous_offsets(); }

void FoldSequence::restore(int step, const std::vector<primo::RigidMotion>& motions,
                           const std::vector<primo::RigidMotion>& previous, const std::vector<double>& offsets,
                           const std::vector<double>& previous_offsets) {
  CHECK_EQ(static_cast<int>(motions.size()), m->units.num_units);
  CHECK(previous.empty() || static_cast<int>(previous.size()) == m->units.num_units);
  CHECK(offsets.empty() || offsets.size() == m->lines.size());
  CHECK(previous_offsets.empty() || previous_offsets.size() == m->lines.size());
  m->hold.restore(offsets, previous_offsets);
  set_unit_motions(m->solver, motions);
  m->pose(m->schedule.step_end(step));
  m->last = motions;
  m->before = previous;
}

}  // namespace cf::fold
