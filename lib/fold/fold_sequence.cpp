#include "fold/fold_sequence.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "primo/horn_fit.h"
#include "util/check.h"
#include "util/error.h"
#include "util/number_format.h"
#include "util/resource_limit.h"
#include "util/timer.h"

namespace cf::fold {
namespace {

constexpr double kFloorTolerance = 1e-10;
constexpr int kChunk = 2;
// Relative length difference within which crease lines count as equally long.
constexpr double kLongestTie = 1e-3;
// Steps one fold may take: each is a solve and a rewrite of folded.fold, so
// ten thousand is hours on a real pattern; more is a mistyped step.
constexpr ResourceLimit kMaxSteps{"CF_MAX_FOLD_STEPS", 1e4};
// Degrees: a driving line's length-weighted mean within this of its
// schedule counts as held (FoldOptions::drive_mean).
constexpr double kMeanTolerance = 0.01;
// Degrees: a hinge or spring edge more than this past the edge limit is
// capped (held at the limit by a stiff hinge); one within this below it at
// the start of a step starts the step capped.
constexpr double kCapTolerance = 0.01;
// Corrector rounds (of up to kChunk iterations) a prediction gets to end
// below the unpredicted start while each lowers its energy by the factor
// kPredictorFall at least.
constexpr int kPredictorRounds = 3;
constexpr double kPredictorFall = 0.1;
// Degrees: a spring edge more than this past flat against its assignment
// (a valley at a negative angle, a mountain at a positive one) is held
// toward flat (Impl::flat_held).
constexpr double kBranchTolerance = 0.01;
// Its weight, kBranchBarrierWeight, is far above bending (1) and the
// driving hinges, far below stretch (3e4 by default), so what pushes an
// edge through flat (the panels and hinges around it) cannot, and the
// sheet does not stretch for it. Measured on rabbit-ear's crane-cp at 30°
// (5° steps): weight 1 (the driving hinges') left edges at -12.2° (9 lines
// with means past flat), 30 at -0.86°, 3e4 at -1.37° (0 lines either way,
// strain max 0.098% / 0.097%). Held so, crane-cp's base, which no state
// folds with every line on its schedule (all springs at weight 1: strain
// 0.42%), strains 0.098% where its flips strained it 0.021%.

// Re-solves per step at most for the mean hold and the caps.
constexpr int kMaxHoldRounds = 6;
// The step-1 seed (solve_step) may take this many times --iterations: it
// must end at rest, since the weak springs that follow cannot undo what an
// unfinished seed leaves. rabbit-ear's hex box (2590 triangles) needed 55
// iterations; cut at 50 it ended at energy 0.054 instead of 1e-15, no later
// step converged and 6 of its 30 valleys went to -57..-72° at 30°; with
// this budget every valley follows its schedule, strain 1.3e-7.
constexpr int kSeedBudget = 3;
// Degrees: how far past a driving line's measured mean its hinges may aim
// (Impl::set_aim_limits).
constexpr double kAimReach = 90;
// Fractions of FoldOptions::strain_bar: a line whose neighbourhood peak
// strain, projected to the schedule's end, passes kLagTrigger of the bar
// backs off and lags; one already more than a step behind keeps lagging
// while it passes kLagRelease, and catches up below it.
constexpr double kLagTrigger = 0.75;
constexpr double kLagRelease = 0.5;

std::string step_name(int step, double angle_deg) {
  return "step " + std::to_string(step) + " (" + format_number(angle_deg) + "°)";
}

std::string trimmed(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

// Per line: does it drive, from FoldOptions::drive. Throws for unknown ids.
std::vector<bool> driving_lines(const FoldMesh& mesh, const std::vector<CreaseLine>& lines,
                                const std::string& drive) {
  std::vector<bool> d(lines.size(), false);
  if (drive == "all") {
    d.assign(lines.size(), true);
  } else if (drive == "longest" || drive == "auto") {
    // auto: every curved line, and the longest straight one. Straight creases
    // meeting at vertices fold as a mechanism, so one driver sets them all;
    // a curved crease's angle is not tied to its neighbours' (the panels
    // beside it bend), and a spring far weaker than bending does not fold it.
    // Lines as long as the longest to within kLongestTie drive together (a
    // Miura patch's zigzags).
    const bool by_curve = drive == "auto";
    double longest = 0;
    for (const CreaseLine& l : lines)
      if (!(by_curve && l.curved)) longest = std::max(longest, l.length_mm);
    for (size_t i = 0; i < lines.size(); ++i)
      d[i] = (by_curve && lines[i].curved) || lines[i].length_mm >= longest * (1 - kLongestTie);
  } else {
    size_t start = 0;
    while (start <= drive.size()) {
      const size_t end = std::min(drive.find(',', start), drive.size());
      const std::string id = trimmed(drive.substr(start, end - start));
      start = end + 1;
      if (id.empty()) continue;
      bool found = false;
      for (size_t i = 0; i < lines.size(); ++i)
        if (lines[i].id == id) d[i] = found = true;
      if (!found) {
        std::string known;
        for (size_t i = 0; i < lines.size() && i < 8; ++i) known += (i ? ", " : "") + lines[i].id;
        if (lines.size() > 8) known += ", ...";
        throw Error(mesh.name, "--drive: no crease line \"" + id + "\" (lines: " + known + ")");
      }
    }
    bool any = false;
    for (bool b : d) any = any || b;
    if (!any) throw Error(mesh.name, "--drive: names no crease line");
  }
  return d;
}

std::vector<int> line_of_edges(const FoldMesh& mesh, const std::vector<CreaseLine>& lines) {
  std::vector<int> l(static_cast<size_t>(mesh.E.rows()), -1);
  for (size_t i = 0; i < lines.size(); ++i)
    for (int e : lines[i].edges) l[static_cast<size_t>(e)] = static_cast<int>(i);
  return l;
}

std::vector<bool> driving_edges(const FoldMesh& mesh, const std::vector<CreaseLine>& lines,
                                const std::vector<bool>& line_driving, CreaseModel model) {
  std::vector<bool> d(static_cast<size_t>(mesh.E.rows()), model == CreaseModel::kRigid);
  for (size_t i = 0; i < lines.size(); ++i)
    if (line_driving[i])
      for (int e : lines[i].edges) d[static_cast<size_t>(e)] = true;
  return d;
}

// One trace line for a solver call: step, phase, the largest vertex move, energies, the stop rule's
// gain against its threshold, and per iteration λ / halvings / indefinite
// pivots / factorisations.
void trace_solve(const std::function<void(const std::string&)>& trace, int step, const std::string& phase,
                 const primo::SolveStats& st, double threshold, double moved_mm) {
  std::string line = "step " + std::to_string(step) + " " + phase + ": moved " + format_number(moved_mm) +
                     " mm, E " + format_number(st.energy_start) + " -> " + format_number(st.energy_end) +
                     ", gain " + format_number(st.energy_start - st.energy_end) + " vs " +
                     format_number(threshold) + (st.converged ? ", solver converged" : "") +
                     (st.restarted ? ", restart" : "") + " |";
  for (const primo::IterationStats& it : st.iterations)
    line += " [" + format_number(it.energy) + " l" + format_number(it.lambda) + " h" +
            std::to_string(it.halvings) + " i" + std::to_string(it.indefinite) + (it.refactored ? " f" : "") +
            (it.secant_pairs > 0 ? " q" + std::to_string(it.secant_pairs) : "") +
            (it.anderson_columns > 0 ? " a" + std::to_string(it.anderson_columns) : "") + "]";
  trace(line);
}

}  // namespace

struct FoldSequence::Impl {
  const FoldMesh& mesh;
  FoldOptions options;
  std::vector<CreaseLine> lines;
  std::vector<bool> line_driving;
  CreaseUnits units;
  primo::PrimoSolver solver;
  // The same sheet with a softer stretch term (continuation_stretch), or
  // null: each step is first solved on it, then polished on `solver`.
  std::unique_ptr<primo::PrimoSolver> soft;
  double drive_target = 0;  // the largest |target| of a driving crease
  double final_angle = 0;   // the last driving angle: drive_target capped at max angle
  int last_step = 0;
  // Unit motions of the last two finished steps (step 0: the flat sheet),
  // for the predictor; `before` is empty until two steps exist.
  std::vector<primo::RigidMotion> last, before;
  // Per line, degrees: what a driving line's hinges are turned beyond its
  // schedule so that its length-weighted mean angle follows the schedule
  // (FoldOptions::drive_mean); 0 for every other line.
  std::vector<double> drive_offset;
  // drive_offset after the step before the last (empty until two steps exist).
  std::vector<double> previous_offset;
  // Per units.creases entry: held at ±edge limit by a stiff hinge because it
  // passed the limit (hinges and springs only; rigid pairs never pass it).
  std::vector<bool> capped;
  // Per units.creases entry (springs only): past flat against its
  // assignment, so held toward flat by a hinge of kBranchBarrierWeight
  // instead of its spring. A spring of 1e-4 has no say once the sheet turns
  // its edge through flat, and the sheet then folds it the other way
  // (rabbit-ear's crane-cp: lines at -22.7° against +30°). A one-sided
  // barrier: only an edge on the wrong side is held, and only back to flat,
  // so where the sheet cannot keep it on its branch it lags near flat
  // instead of flipping; once the sheet turns it back onto its branch it
  // starts the next step on its spring again (start_caps).
  std::vector<bool> flat_held;
  // Per unit: the mesh vertices of its faces, each once (the predictor's fit).
  std::vector<std::vector<int>> unit_vertices;
  // Per line (driving lines under the mean hold only): the mesh edges of the
  // faces beside its hinges, each once, where holding it shows as stretch.
  std::vector<std::vector<int>> hold_edges;
  // Per line, within a step: the hold backed off for stretch (no more raises).
  std::vector<bool> backed_off;
  // Per line, within a step: how far its schedule advances this step, degrees (|this step's| − |the last's|).
  std::vector<double> step_advance;
  // Per line, degrees: the largest |schedule| + offset its hinges may aim at (set_aim_limits).
  std::vector<double> aim_limit;
  // Per line, within a step (FoldOptions::strain_bar): the neighbourhood's
  // peak strain in the state the step before last ended in (0: the flat
  // sheet), its |schedule| there, and |schedule| at the fold's last step
  // (set_bar_basis).
  std::vector<double> bar_peak_before, bar_sched_before, bar_sched_final;
  // Per line, within a step: the largest offset a line catching up may take
  // (FoldOptions::strain_bar; infinite for every other line).
  std::vector<double> catch_limit;

  static primo::PrimoOptions primo_options(const FoldOptions& o, double stretch) {
    primo::PrimoOptions p;
    p.prism_half_height = o.prism_half_height;
    p.face_weight = 1;
    p.edge_weight = stretch;
    // A few iterations per solve() call (the solver refreshes a stale lagged
    // factor within a call); solve_step repeats calls so it can stop on this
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
    return p;
  }

  Impl(const FoldMesh& mesh_, const FoldOptions& o)
      : mesh(mesh_),
        options(o),
        lines(crease_lines(mesh_)),
        line_driving(driving_lines(mesh_, lines, o.drive)),
        units(crease_units(mesh_, driving_edges(mesh_, lines, line_driving, o.creases),
                           line_of_edges(mesh_, lines), o.creases == CreaseModel::kRigid || o.drive_weight <= 0)),
        solver(mesh_.V, mesh_.F, primo_options(o, o.stretch_weight), units.face_unit) {
    if (o.creases == CreaseModel::kHinged && o.continuation_stretch > 0 &&
        o.continuation_stretch < o.stretch_weight)
      soft = std::make_unique<primo::PrimoSolver>(mesh_.V, mesh_.F, primo_options(o, options.continuation_stretch),
                                                  units.face_unit);
    for (const DrivenCrease& c : units.creases)
      if (c.line < 0 || line_driving[static_cast<size_t>(c.line)])
        drive_target = std::max(drive_target, std::abs(c.target_deg));
    final_angle = std::min(drive_target, o.max_angle_deg);
    check_resource(kMaxSteps, final_angle / o.step_deg, "steps",
                   "folding to " + format_number(final_angle) + "° by " + format_number(o.step_deg) + "° a step");
    // The smallest k with k · step >= final angle; the tiny slack keeps
    // 90 / 0.1 from becoming 901 steps through rounding.
    last_step = static_cast<int>(std::ceil(final_angle / o.step_deg - 1e-9));
    if (last_step < 0) last_step = 0;
    for (primo::PrimoSolver* s : solvers()) {
      for (int unit : units.anchor_units) s->set_fixed(unit, true);
      // A free hinge bends freely: no face (bending) term across it, the edge
      // term still holds the two prisms together.
      for (const auto& h : units.free_hinges) s->set_hinge(h[0], h[1], 0.0, 0.0);
    }
    unit_vertices.resize(static_cast<size_t>(units.num_units));
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) unit_vertices[static_cast<size_t>(units.face_unit(f))].push_back(mesh.F(f, k));
    for (std::vector<int>& vs : unit_vertices) {
      std::sort(vs.begin(), vs.end());
      vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    }
    drive_offset.assign(lines.size(), 0.0);
    backed_off.assign(lines.size(), false);
    aim_limit.assign(lines.size(), 180.0);
    capped.assign(units.creases.size(), false);
    flat_held.assign(units.creases.size(), false);
    hold_edges.resize(lines.size());
    catch_limit.assign(lines.size(), std::numeric_limits<double>::infinity());
    if (backs_off()) {
      std::vector<std::vector<int>> face_edges(static_cast<size_t>(mesh.F.rows()));
      for (Eigen::Index e = 0; e < mesh.E.rows(); ++e)
        for (int k = 0; k < 2; ++k)
          if (mesh.edge_faces(e, k) >= 0)
            face_edges[static_cast<size_t>(mesh.edge_faces(e, k))].push_back(static_cast<int>(e));
      for (const DrivenCrease& c : units.creases)
        if (c.driving && c.line >= 0 && line_driving[static_cast<size_t>(c.line)])
          for (int f : {c.face_a, c.face_b})
            for (int e : face_edges[static_cast<size_t>(f)]) hold_edges[static_cast<size_t>(c.line)].push_back(e);
      for (std::vector<int>& es : hold_edges) {
        std::sort(es.begin(), es.end());
        es.erase(std::unique(es.begin(), es.end()), es.end());
      }
    }
    pose(0);
    last = motions();
  }

  bool tracks_mean() const {
    return options.drive_mean && options.creases == CreaseModel::kHinged && options.drive_weight > 0;
  }

  // Does the mean hold back off for stretch (FoldOptions::hold_strain or strain_bar)?
  bool backs_off() const { return tracks_mean() && (options.strain_bar > 0 || options.hold_strain > 0); }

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

  // The caps a step starts with: every hinge or spring at the edge limit (within
  // kCapTolerance) or past it in `angles`, the state the last step ended in.
  // Only that state decides, so a resumed run caps the same edges.
  void start_caps(const std::vector<double>& angles) {
    for (size_t i = 0; i < units.creases.size(); ++i) {
      capped[i] = !units.creases[i].rigid && std::abs(angles[i]) >= options.edge_limit_deg - kCapTolerance;
      flat_held[i] = wrong_way(i, angles[i]);
    }
  }

  // Whether units.creases[i], a spring, is more than kBranchTolerance past
  // flat against its assignment at `angle_deg`.
  bool wrong_way(size_t i, double angle_deg) const {
    const DrivenCrease& c = units.creases[i];
    if (c.rigid || c.driving || options.creases != CreaseModel::kHinged || c.target_deg == 0) return false;
    return (c.target_deg < 0 ? -angle_deg : angle_deg) < -kBranchTolerance;
  }

  // Caps every hinge or spring more than kCapTolerance past the edge limit;
  // returns whether any was added.
  // Also holds every spring edge newly past flat against its assignment
  // toward flat (flat_held).
  bool add_caps(const std::vector<double>& angles) {
    bool added = false;
    for (size_t i = 0; i < units.creases.size(); ++i) {
      if (!capped[i] && !units.creases[i].rigid && std::abs(angles[i]) > options.edge_limit_deg + kCapTolerance)
        capped[i] = added = true;
      if (!flat_held[i] && wrong_way(i, angles[i])) flat_held[i] = added = true;
    }
    return added;
  }

  // A driving line's neighbourhood stretch in state X: Σ L₀ ε² over its
  // hold_edges (the edge term's share there, up to the weight) and the
  // largest strain ε among them.
  std::pair<double, double> hold_stretch(const Eigen::MatrixX3d& X, size_t l) const {
    double sum = 0, peak = 0;
    for (int e : hold_edges[l]) {
      const int p = mesh.E(e, 0), q = mesh.E(e, 1);
      const double l0 = (mesh.V.row(q) - mesh.V.row(p)).norm();
      const double strain = std::abs((X.row(q) - X.row(p)).norm() / l0 - 1);
      sum += l0 * strain * strain;
      peak = std::max(peak, strain);
    }
    return {sum, peak};
  }

  // Poses every unit that is not fixed at its entry of `motions` (a finished
  // step's state: `last`, `before`).
  void set_free_motions(const std::vector<primo::RigidMotion>& motions) {
    for (int u = 0; u < units.num_units; ++u)
      if (!solver.is_fixed(u)) solver.set_motion(u, motions[static_cast<size_t>(u)]);
  }

  // The basis of FoldOptions::strain_bar's projection at the start of a
  // step: every driving line's neighbourhood peak strain in the state the
  // step before last ended in (the units' `before` motions, which state.json
  // carries; the flat sheet, 0, when there is none), its |schedule| there,
  // and its |schedule| at the last step. The solver is left in the state
  // the last step ended in (`last`).
  void set_bar_basis(int step) {
    const size_t n = lines.size();
    bar_peak_before.assign(n, 0.0);
    bar_sched_before.assign(n, 0.0);
    bar_sched_final.assign(n, 0.0);
    const auto schedule_of = [&](int k) {
      const std::vector<double> a = crease_angles(k);
      return line_figures(mesh, units, lines, a, a);
    };
    const std::vector<LineFigures> final_lines = schedule_of(last_step);
    for (size_t l = 0; l < n; ++l) bar_sched_final[l] = std::abs(final_lines[l].scheduled_deg);
    if (before.empty() || step < 2) return;
    const std::vector<LineFigures> before_lines = schedule_of(step - 2);
    set_free_motions(before);
    const Eigen::MatrixX3d X = solver.vertices();
    set_free_motions(last);
    for (size_t l = 0; l < n; ++l) {
      if (!line_driving[l]) continue;
      bar_peak_before[l] = hold_stretch(X, l).second;
      bar_sched_before[l] = std::abs(before_lines[l].scheduled_deg);
    }
  }

  // Is a driving line's neighbourhood, whose peak strain is `peak` in a
  // state posed at |schedule| `sched`, strained: beyond hold_strain, or with
  // FoldOptions::strain_bar, that peak projected to the schedule's end at
  // the rate it grew since the state the step before last ended in
  // (set_bar_basis) beyond `fraction` of the bar. Measured on comet (3x
  // edge, --step 5, to 90 degrees): projecting also in proportion to the
  // schedule (the more of the two) passed the bar at 85 degrees (1.33%)
  // where this stays under it (0.98% at 90); neither beat the absolute
  // rule there (0.49%).
  bool strained(double peak, size_t l, double sched, double fraction) const {
    if (!(options.strain_bar > 0)) return peak > options.hold_strain;
    if (l >= bar_peak_before.size()) return peak > fraction * options.strain_bar;
    const double span = sched - bar_sched_before[l], rest = bar_sched_final[l] - sched;
    double projected = peak;
    if (span > 0 && rest > 0) projected += std::max(0.0, peak - bar_peak_before[l]) * rest / span;
    return projected > fraction * options.strain_bar;
  }

  // The offsets a line's hinges can aim at: |schedule| + offset within [0,
  // aim_limit] (see aim_limit).
  double bounded_offset(double offset, double scheduled_deg, size_t l) const {
    return std::clamp(offset, -std::abs(scheduled_deg), std::max(0.0, aim_limit[l] - std::abs(scheduled_deg)));
  }

  // Per driving line: the largest aim, kAimReach past its measured mean in
  // the current state (on its schedule's side), at most 180° (folded flat;
  // not the edge limit: edges past it are capped one by one, and the rest
  // of the line must still be pulled for its mean to follow the schedule).
  // A hinge's face term pulls with the sine of its aim's lead (its energy
  // goes as 1 − cos), so a lead beyond 90° pulls less, and near 180° a
  // hinge can take its crease over to the other side of flat (measured on
  // the two-half line of tests/fold/fold_hold_test.cpp: bounded at 180°
  // alone, its mountain half went over to a valley).
  void set_aim_limits(const std::vector<LineFigures>& figures) {
    aim_limit.assign(lines.size(), 180.0);
    for (size_t l = 0; l < lines.size(); ++l) {
      const double s = figures[l].scheduled_deg;
      const double reached = s == 0 ? 0 : std::max(0.0, (s < 0 ? -1 : 1) * figures[l].mean_deg);
      aim_limit[l] = std::min(180.0, reached + kAimReach);
    }
  }

  // Mean hold, one round: every driving line whose length-weighted mean is
  // more than kMeanTolerance off its schedule has its offset moved by that
  // shortfall divided by the line's measured gain (mean change per offset
  // change, from the last round of this step; 1 at the first, kept in
  // [0.2, 1]), a secant iteration; bounded by bounded_offset. A line the
  // stretch back-off stopped this step keeps its offset. Returns whether an
  // offset moved. prev_offset / prev_mean: per line, the last round's, NaN
  // before the first; prev_stretch: set to the neighbourhood stretch before
  // the round for each line whose offset the round raises (back_off judges it).
  bool hold_means(const std::vector<LineFigures>& figures, std::vector<double>& prev_offset,
                  std::vector<double>& prev_mean, std::vector<double>& prev_stretch) {
    if (!tracks_mean()) return false;
    bool moved = false;
    const Eigen::MatrixX3d X = backs_off() ? solver.vertices() : Eigen::MatrixX3d();
    for (size_t l = 0; l < lines.size(); ++l) {
      if (!line_driving[l]) continue;
      const double s = figures[l].scheduled_deg, m = figures[l].mean_deg;
      prev_stretch[l] = std::nan("");
      if (s == 0) {
        moved = moved || drive_offset[l] != 0;
        drive_offset[l] = 0;
        continue;
      }
      if (backed_off[l]) {
        // Still judged after the round (back_off lowers a lagging line's aim while it is strained).
        if (backs_off() && options.hold_lag) prev_stretch[l] = hold_stretch(X, l).first;
        continue;
      }
      const double sign = s < 0 ? -1 : 1, short_by = sign * (s - m);
      if (std::abs(short_by) <= kMeanTolerance) continue;
      double gain = 1;
      const double d_offset = drive_offset[l] - prev_offset[l];
      if (std::isfinite(prev_mean[l]) && std::abs(d_offset) > 1e-9)
        gain = std::clamp(sign * (m - prev_mean[l]) / d_offset, 0.2, 1.0);
      prev_offset[l] = drive_offset[l];
      prev_mean[l] = m;
      const double next = std::min(bounded_offset(drive_offset[l] + short_by / gain, s, l), catch_limit[l]);
      // Judged after the round: only a raise (a pull beyond the last aim) can be backed off.
      if (std::abs(next) > std::abs(drive_offset[l]) && backs_off()) prev_stretch[l] = hold_stretch(X, l).first;
      moved = moved || next != drive_offset[l];
      drive_offset[l] = next;
    }
    return moved;
  }

  // The stretch back-off (FoldOptions::hold_strain), after a hold round's
  // solve: a line the round raised whose neighbourhood stretch rose, with an
  // edge there strained beyond hold_strain, goes back to the offset it held
  // at the end of the last step (`kept`, within this step's bounds) and gets
  // no more raises this step, so its offset grows only over steps on which
  // raising it costs no stretch. With FoldOptions::hold_lag it goes no further
  // than `lag` either (the offset that aims it at the mean it had reached at
  // the end of the last step plus this step's advance), and a line already
  // backed off whose neighbourhood is still strained beyond the bar has its
  // aim lowered by half the step's advance, down to that mean (no advance).
  // Returns whether an offset moved (the next round, or the next step,
  // starts from it).
  bool back_off(const std::vector<double>& kept, const std::vector<double>& lag,
                const std::vector<double>& prev_stretch, const std::vector<LineFigures>& figures) {
    if (!backs_off()) return false;
    bool moved = false;
    const Eigen::MatrixX3d X = solver.vertices();
    for (size_t l = 0; l < lines.size(); ++l) {
      if (!line_driving[l] || !std::isfinite(prev_stretch[l])) continue;
      const auto [stretch, peak] = hold_stretch(X, l);
      const double s = figures[l].scheduled_deg;
      if (backed_off[l]) {
        if (!options.hold_lag || !strained(peak, l, std::abs(s), kLagTrigger)) continue;
        const double lowered = std::max(lag[l] - step_advance[l], drive_offset[l] - step_advance[l] / 2);
        const double next = bounded_offset(lowered, s, l);
        // Only ever lowered (a tiny move would cost a round for nothing).
        if (next < drive_offset[l] - kMeanTolerance) {
          moved = true;
          drive_offset[l] = next;
        }
        continue;
      }
      if (!(stretch > prev_stretch[l] && strained(peak, l, std::abs(s), kLagTrigger))) continue;
      const double next = bounded_offset(options.hold_lag ? std::min(kept[l], lag[l]) : kept[l], s, l);
      moved = moved || next != drive_offset[l];
      drive_offset[l] = next;
      backed_off[l] = true;
    }
    return moved;
  }

  // FoldOptions::hold_lag at the start of a step (not the first): every
  // driving line whose schedule advances and whose neighbourhood has an edge
  // strained beyond hold_strain in the state the last step ended in starts
  // the step backed off, aimed at most at `lag` (the mean it reached plus
  // the step's advance) and not raised. Decided by that state alone, so a
  // resumed run lags the same lines. Returns which lines start backed off.
  // This is what does most of the work: at the iteration cap a step gets one
  // hold round, whose raise was solved before back_off could judge it, so
  // without it a backed-off line was raised and solved again every step
  // (HexSpiralTess: 106-113 lines backed off each step, strain as if they
  // were not). Measured (3x edge, --step 5, against hold_lag false): comet
  // to 30 degrees, max strain 0.254% -> 0.101%, lines within 1 degree 90 ->
  // 90 of 138; HexSpiralTess steps 1-3, 0.26/0.81/1.39% -> 0.26/0.75/1.03%,
  // but lines within 1 degree at 15 degrees 115 -> 15 of 131 (median lag
  // 0.39 -> 2.89 degrees).
  // `figures`: the lines in that state against this step's schedule.
  // With FoldOptions::strain_bar the state is judged against the bar
  // (strained at kLagTrigger), and a line more than this step's advance
  // behind its schedule there keeps lagging while strained at kLagRelease;
  // below that it catches up, its offset at most this step's advance above
  // the last step's (catch_limit).
  // `was`: the same lines against the last step's schedule.
  std::vector<bool> start_lagging(const std::vector<double>& kept, const std::vector<double>& lag,
                                  const std::vector<LineFigures>& figures, const std::vector<LineFigures>& was) {
    std::vector<bool> lagging(lines.size(), false);
    if (!options.hold_lag || !backs_off()) return lagging;
    const Eigen::MatrixX3d X = solver.vertices();
    for (size_t l = 0; l < lines.size(); ++l) {
      if (!line_driving[l] || step_advance[l] == 0) continue;
      const double peak = hold_stretch(X, l).second, sched = std::abs(was[l].scheduled_deg);
      bool lags = strained(peak, l, sched, kLagTrigger);
      if (!lags && options.strain_bar > 0) {
        // More than a step behind its schedule: keeps lagging while strained
        // at kLagRelease, catches up below it.
        const double reached = (figures[l].scheduled_deg < 0 ? -1 : 1) * was[l].mean_deg;
        if (sched - reached > step_advance[l]) {
          lags = strained(peak, l, sched, kLagRelease);
          if (!lags) {
            catch_limit[l] = kept[l] + step_advance[l];
            drive_offset[l] = std::min(drive_offset[l], catch_limit[l]);
          }
        }
      }
      if (!lags) continue;
      drive_offset[l] = bounded_offset(std::min(kept[l], lag[l]), figures[l].scheduled_deg, l);
      lagging[l] = true;
    }
    return lagging;
  }

  std::vector<primo::PrimoSolver*> solvers() {
    std::vector<primo::PrimoSolver*> out{&solver};
    if (soft) out.push_back(soft.get());
    return out;
  }

  std::vector<primo::RigidMotion> motions() const {
    std::vector<primo::RigidMotion> out;
    out.reserve(static_cast<size_t>(units.num_units));
    for (int u = 0; u < units.num_units; ++u) out.push_back(solver.motion(u));
    return out;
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
  bool predict(int step) {
    if (before.empty()) return false;
    set_free_motions(before);
    const Eigen::MatrixX3d X_before = solver.vertices();
    set_free_motions(last);
    const Eigen::MatrixX3d X_pred = 2 * solver.vertices() - X_before;
    std::vector<primo::RigidMotion> repeated = last, fitted = last;
    for (int u = 0; u < units.num_units; ++u) {
      if (solver.is_fixed(u)) continue;
      const primo::RigidMotion& a = before[static_cast<size_t>(u)];
      const primo::RigidMotion& b = last[static_cast<size_t>(u)];
      repeated[static_cast<size_t>(u)] = b.then(a.inverse().then(b));
      const std::vector<int>& vs = unit_vertices[static_cast<size_t>(u)];
      Eigen::Matrix3Xd x(3, static_cast<Eigen::Index>(vs.size())), y(3, x.cols());
      for (size_t k = 0; k < vs.size(); ++k) {
        x.col(static_cast<Eigen::Index>(k)) = mesh.V.row(vs[k]).transpose();
        y.col(static_cast<Eigen::Index>(k)) = X_pred.row(vs[k]).transpose();
      }
      fitted[static_cast<size_t>(u)] = primo::horn_fit(x, y, Eigen::VectorXd::Ones(x.cols()));
    }
    set_free_motions(fitted);
    const double E_fitted = solver.energy().total();
    set_free_motions(repeated);
    const double E_repeated = solver.energy().total();
    if (E_fitted < E_repeated) set_free_motions(fitted);
    if (options.trace)
      options.trace("step " + std::to_string(step) + " prediction: repeated motions E " +
                    format_number(E_repeated) + ", fitted to extrapolated positions E " + format_number(E_fitted));
    return true;
  }

  // The mean hold's offsets at the start of a step: extrapolated linearly
  // from the last two steps, like the units' motions. Both the predicted and
  // the unpredicted start are posed with them, so the predictor is judged on
  // the same energy (with the last step's offsets the unpredicted start has
  // less hinge energy, which rejected every prediction of the curved pleat
  // from 52° on, and its hold round then had a whole step's offset to catch
  // up).
  // Bounded as the hold bounds them (bounded_offset, the aim limits of the
  // state the last step ended in).
  void extrapolate_offsets(const std::vector<LineFigures>& figures) {
    if (before.empty() || !tracks_mean() || previous_offset.size() != drive_offset.size()) return;
    set_aim_limits(figures);
    for (size_t l = 0; l < drive_offset.size(); ++l)
      if (line_driving[l])
        drive_offset[l] = bounded_offset(2 * drive_offset[l] - previous_offset[l], figures[l].scheduled_deg, l);
  }

  // Back to the last step's motions (a rejected prediction).
  void restore_last() {
    for (int u = 0; u < units.num_units; ++u) solver.set_motion(u, last[static_cast<size_t>(u)]);
  }

  double angle(int step) const { return std::min(step * options.step_deg, final_angle); }

  std::vector<double> crease_angles(int step) const {
    std::vector<double> a;
    a.reserve(units.creases.size());
    const double drive = std::min(step * options.step_deg, final_angle);
    for (const DrivenCrease& c : units.creases) {
      const double mag = options.schedule == Schedule::kSame
                             ? std::min({drive, std::abs(c.target_deg), options.max_angle_deg})
                             : std::min(std::abs(c.target_deg) * drive / drive_target, options.max_angle_deg);
      a.push_back(c.target_deg < 0 ? -mag : mag);
    }
    return a;
  }

  // seed: springs as stiff as driving creases (see solve_step).
  void pose(int step, bool seed = false) {
    const std::vector<double> angles = crease_angles(step);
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
        } else if (capped[i] && !seed) {
          // Passed the edge limit: held there as stiffly as stretch.
          const double cap = (c.target_deg < 0 ? -1 : 1) * options.edge_limit_deg;
          s->set_hinge(c.face_a, c.face_b, cap * std::numbers::pi / 180.0, options.stretch_weight);
        } else if (!c.driving && flat_held[i] && !seed) {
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
            a = (a < 0 ? -1 : 1) * std::clamp(std::abs(a) + drive_offset[static_cast<size_t>(c.line)], 0.0, 180.0);
          s->set_hinge(c.face_a, c.face_b, a * std::numbers::pi / 180.0, drive_hinge);
        }
      }
    }
  }
};

FoldSequence::FoldSequence(const FoldMesh& mesh, const FoldOptions& options)
    : m(std::make_unique<Impl>(mesh, options)) {}
FoldSequence::~FoldSequence() = default;
FoldSequence::FoldSequence(FoldSequence&&) noexcept = default;
FoldSequence& FoldSequence::operator=(FoldSequence&&) noexcept = default;

int FoldSequence::last_step() const { return m->last_step; }
double FoldSequence::angle_deg(int step) const { return m->angle(step); }
std::vector<double> FoldSequence::crease_angles_deg(int step) const { return m->crease_angles(step); }
const CreaseUnits& FoldSequence::units() const { return m->units; }
const std::vector<CreaseLine>& FoldSequence::lines() const { return m->lines; }
const std::vector<bool>& FoldSequence::line_driving() const { return m->line_driving; }
const primo::PrimoSolver& FoldSequence::solver() const { return m->solver; }
double FoldSequence::prism_half_height() const { return m->solver.prism_half_height(); }

StepResult FoldSequence::solve_step(int step) {
  const Timer timer;
  StepResult r;
  r.step = step;
  r.angle_deg = m->angle(step);
  const std::string name = step_name(step, r.angle_deg);
  // Leaving the flat sheet is a bifurcation: many rigid modes (a Miura
  // column staying flat, a vertex folding the other way) start there, and
  // springs far weaker than bending cannot pick one. The first step is
  // therefore solved twice: with the springs as stiff as the driving creases
  // (so every crease starts on its drawn mountain/valley branch), then with
  // their own weight from that state.
  const bool seed = step == 1 && m->options.creases == CreaseModel::kHinged && m->units.springs > 0;
  const std::vector<double> start_angles = m->measured_angles();
  m->start_caps(start_angles);
  const std::vector<double> offsets_before = m->drive_offset;
  const std::vector<double> scheduled = m->crease_angles(step);
  // The last state's lines against this step's schedule: the aim limits,
  // and the lag's starting point.
  const std::vector<LineFigures> start_lines = line_figures(m->mesh, m->units, m->lines, start_angles, scheduled);
  // Per line, for the stretch back-off's lag (FoldOptions::hold_lag): the
  // offset that aims it at the mean it reached in the last step plus this
  // step's advance.
  std::vector<double> lag_offset(m->lines.size(), 0.0);
  m->step_advance.assign(m->lines.size(), 0.0);
  m->catch_limit.assign(m->lines.size(), std::numeric_limits<double>::infinity());
  std::vector<LineFigures> was;
  if (m->tracks_mean() && step > 0) {
    was = line_figures(m->mesh, m->units, m->lines, start_angles, m->crease_angles(step - 1));
    for (size_t l = 0; l < m->lines.size(); ++l) {
      const double s = start_lines[l].scheduled_deg, sign = s < 0 ? -1 : 1;
      m->step_advance[l] = std::abs(s) - std::abs(was[l].scheduled_deg);
      lag_offset[l] = sign * start_lines[l].mean_deg - std::abs(was[l].scheduled_deg);
    }
  }
  if (m->options.strain_bar > 0 && m->backs_off() && step > 0) m->set_bar_basis(step);
  if (!seed) m->extrapolate_offsets(start_lines);
  const std::vector<bool> lagging = seed || step == 0
                                        ? std::vector<bool>(m->lines.size(), false)
                                        : m->start_lagging(offsets_before, lag_offset, start_lines, was);
  m->pose(step, seed);
  // Each step starts with a fresh factorisation. The predicted state is a
  // real change, which a factor lagged from the last step handles poorly
  // (measured: 2.9 factorisations and 9 iterations per step instead of 1.1
  // and 4.7), and the step's result then depends only on the unit motions and
  // poses that state.json stores, so --resume is exact.
  m->solver.drop_factorization();
  // The stop rule's scale: what posing this step's angles on the last
  // solution disturbed, before the predictor removes most of it.
  const double E0 = m->solver.energy().total();
  // One solver call, its iterations and factorisations counted in the step's figures.
  // `phase` names the solve in the trace (FoldOptions::trace), E_scale is its stop rule's scale.
  std::string phase;
  const auto solve_counted = [&](primo::PrimoSolver& solver, double E_scale) {
    Eigen::MatrixX3d X_start;
    if (m->options.trace) X_start = solver.vertices();
    const primo::SolveStats stats = solver.solve();
    r.factorizations += stats.factorizations;
    r.iterations += static_cast<int>(stats.iterations.size());
    for (const primo::IterationStats& it : stats.iterations) r.factorization_seconds += it.factorization_s;
    if (m->options.trace)
      trace_solve(m->options.trace, step, phase, stats, m->options.tolerance * E_scale,
                  (solver.vertices() - X_start).rowwise().norm().maxCoeff());
    return stats;
  };
  const auto iterate_on = [&](primo::PrimoSolver& solver, double E_scale, int budget) {
    bool converged = false;
    for (int used = 0; used < budget;) {
      const primo::SolveStats stats = solve_counted(solver, E_scale);
      used += std::max(1, static_cast<int>(stats.iterations.size()));
      // Done at the energy floor, when no descent is left, or when a call's
      // iterations gain less than `tolerance` of what posing this step cost.
      if (stats.converged || stats.iterations.empty() ||
          stats.energy_start - stats.energy_end <= m->options.tolerance * E_scale) {
        converged = true;
        break;
      }
    }
    return converged;
  };
  // With a softer twin: solve there first (large motions converge fast
  // under a soft stretch term), then polish under the real one. The twin's
  // result is kept only if it lowers the real energy.
  const auto iterate = [&](double E_scale, int budget) {
    if (m->soft) {
      for (int u = 0; u < m->units.num_units; ++u) m->soft->set_motion(u, m->solver.motion(u));
      m->soft->drop_factorization();
      // At most half the budget, so a step costs no more iterations than without the twin.
      const int before_soft = r.iterations;
      const std::string outer = phase;
      phase += " soft";
      iterate_on(*m->soft, m->soft->energy().total(), (budget + 1) / 2);
      budget = std::max(1, budget - (r.iterations - before_soft));
      phase = outer;
      const double before = m->solver.energy().total();
      const std::vector<primo::RigidMotion> kept = m->motions();
      for (int u = 0; u < m->units.num_units; ++u) m->solver.set_motion(u, m->soft->motion(u));
      if (!(m->solver.energy().total() < before))
        for (int u = 0; u < m->units.num_units; ++u) m->solver.set_motion(u, kept[static_cast<size_t>(u)]);
      m->solver.drop_factorization();
    }
    return iterate_on(m->solver, E_scale, budget);
  };
  std::vector<double> offsets_solved = m->drive_offset;  // the offsets of the step's last solve
  try {
    // Predictor, then corrector: from the predicted state one round of
    // iterations on the real stretch weight removes the second-order stretch
    // the prediction made (measured on the 30 mm curved pleat: 22 -> 0.0104
    // in 2 iterations, below the 0.0107 that 50 iterations from the
    // unpredicted start reach). If that round does not end below the
    // unpredicted start's energy, the step falls back to that start and to
    // the solve without a predictor (the continuation twin, if any).
    bool corrected = false;
    int budget = seed ? kSeedBudget * m->options.max_iterations : m->options.max_iterations;
    phase = seed ? "seed" : "start";
    if (!seed && m->predict(step)) {
      const int before_round = r.iterations;
      phase = "predicted";
      primo::SolveStats stats = solve_counted(m->solver, E0);
      // A prediction whose first round still ends above the unpredicted
      // start but is converging fast (each round lowers its energy tenfold)
      // gets up to kPredictorRounds rounds before it is judged.
      for (int round = 1;
           round < kPredictorRounds && !(stats.energy_end < E0) && !stats.converged &&
           stats.energy_end < kPredictorFall * stats.energy_start && r.iterations - before_round < budget;
           ++round)
        stats = solve_counted(m->solver, E0);
      if (stats.energy_end < E0) {
        corrected = true;
        r.predicted = true;
        r.converged =
            stats.converged || iterate_on(m->solver, E0, std::max(1, budget - (r.iterations - before_round)));
      } else {
        phase = "rejected, start";
        m->restore_last();
        m->pose(step);
        m->solver.drop_factorization();
        budget = std::max(1, budget - (r.iterations - before_round));
      }
    }
    if (!corrected) r.converged = iterate(E0, budget);
    int phase_start = 0;
    if (seed) {
      m->pose(step);
      m->solver.drop_factorization();
      phase_start = r.iterations;
      phase = "springs";
      r.converged = iterate(m->solver.energy().total(), m->options.max_iterations);
    }
    // The mean hold and the caps, within the step: re-pose and re-solve from
    // the solution while a driving line's mean is off its schedule or an edge
    // has passed the edge limit, on what the solve left of the step's budget, and
    // at least a fifth of it (a step that used its whole budget still gets
    // its caps and a mean correction).
    std::vector<double> prev_offset(m->lines.size(), 0.0), prev_mean(m->lines.size(), std::nan("")),
        prev_stretch(m->lines.size(), std::nan(""));
    m->backed_off = lagging;
    int hold_budget = std::max(m->options.max_iterations - (r.iterations - phase_start),
                               std::max(1, m->options.max_iterations / 5));
    bool backed = false;
    for (int round = 0; round < kMaxHoldRounds && hold_budget > 0; ++round) {
      const std::vector<double> angles = m->measured_angles();
      const bool capped_more = m->add_caps(angles);
      const std::vector<LineFigures> figures = line_figures(m->mesh, m->units, m->lines, angles, scheduled);
      m->set_aim_limits(figures);
      if (round > 0) backed = m->back_off(offsets_before, lag_offset, prev_stretch, figures);
      const bool moved = m->hold_means(figures, prev_offset, prev_mean, prev_stretch) || backed;
      if (!capped_more && !moved) break;
      m->pose(step);
      m->solver.drop_factorization();
      const int before_round = r.iterations;
      phase = "hold " + std::to_string(round + 1);
      r.converged = iterate_on(m->solver, m->solver.energy().total(), hold_budget);
      hold_budget -= std::max(1, r.iterations - before_round);
      ++r.hold_rounds;
    }
    // The last round's raises are judged too: a line backed off here starts the next step where it started this
    // one.
    offsets_solved = m->drive_offset;
    if (r.hold_rounds > 0)
      m->back_off(offsets_before, lag_offset, prev_stretch,
                  line_figures(m->mesh, m->units, m->lines, m->measured_angles(), scheduled));
  } catch (const Error& e) {
    throw StepDiverged(step, name + " diverged: " + e.what());
  }
  r.energy = m->solver.energy();
  if (!std::isfinite(r.energy.face) || !std::isfinite(r.energy.edge))
    throw StepDiverged(step, name + " diverged: energy is not finite (edge " + format_number(r.energy.edge) +
                                 ", face " + format_number(r.energy.face) + ")");
  r.X = m->solver.vertices();
  if (!r.X.allFinite()) throw StepDiverged(step, name + " diverged: vertex positions are not finite");
  r.figures = step_figures(m->mesh, m->units, r.X, m->solver.face_corners(), scheduled);
  r.lines = line_figures(m->mesh, m->units, m->lines, r.figures.crease_angle_deg, scheduled);
  for (size_t l = 0; l < r.lines.size(); ++l) {
    r.lines[l].hold_offset_deg = offsets_solved[l];
    r.lines[l].hold_backed_off = m->backed_off[l];
  }
  if (!(r.figures.guard_strain_max <= m->options.max_strain)) {
    const int e = r.figures.guard_strain_max_edge;
    throw StepDiverged(step, name + " diverged: strain exploded, edge " + std::to_string(e) + " (vertices " +
                                 std::to_string(m->mesh.E(e, 0)) + "-" + std::to_string(m->mesh.E(e, 1)) +
                                 ") has strain " + format_number(r.figures.guard_strain_max) + " > limit " +
                                 format_number(m->options.max_strain));
  }
  if (m->options.trace)
    m->options.trace("step " + std::to_string(step) + " done: " + std::to_string(r.iterations) + " iterations, " +
                     std::to_string(r.factorizations) + " factorisations, " + std::to_string(r.hold_rounds) +
                     " hold rounds, " + (r.predicted ? "predicted" : "not predicted") + ", " +
                     (r.converged ? "converged" : "not converged") + ", strain max " +
                     format_number(r.figures.strain_max) + ", E " + format_number(r.energy.total()));
  m->before = std::move(m->last);
  m->last = m->motions();
  m->previous_offset = offsets_before;
  r.seconds = timer.seconds();
  return r;
}

std::vector<primo::RigidMotion> FoldSequence::unit_motions() const { return m->last; }
std::vector<primo::RigidMotion> FoldSequence::previous_unit_motions() const { return m->before; }

const std::vector<double>& FoldSequence::drive_offsets() const { return m->drive_offset; }
const std::vector<double>& FoldSequence::previous_drive_offsets() const { return m->previous_offset; }

void FoldSequence::restore(int step, const std::vector<primo::RigidMotion>& motions,
                           const std::vector<primo::RigidMotion>& previous, const std::vector<double>& offsets,
                           const std::vector<double>& previous_offsets) {
  CHECK_EQ(static_cast<int>(motions.size()), m->units.num_units);
  CHECK(previous.empty() || static_cast<int>(previous.size()) == m->units.num_units);
  CHECK(offsets.empty() || offsets.size() == m->lines.size());
  CHECK(previous_offsets.empty() || previous_offsets.size() == m->lines.size());
  m->drive_offset = offsets.empty() ? std::vector<double>(m->lines.size(), 0.0) : offsets;
  m->previous_offset = previous_offsets;
  for (int u = 0; u < m->units.num_units; ++u) m->solver.set_motion(u, motions[static_cast<size_t>(u)]);
  m->pose(step);
  m->last = motions;
  m->before = previous;
}

}  // namespace cf::fold
