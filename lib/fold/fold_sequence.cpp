#include "fold/fold_sequence.h"

#include <algorithm>
#include <cmath>
#include <numbers>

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
    // linearly, too slowly to finish a step within the cap (README "Solving a
    // step"); on a rigid fold the curvature vanishes and this is Gauss–Newton.
    p.exact_hessian = true;
    p.reuse_factorization = false;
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
    drive_offset.assign(lines.size(), 0.0);
    pose(0);
    last = motions();
  }

  bool tracks_mean() const {
    return options.drive_mean && options.creases == CreaseModel::kHinged && options.drive_weight > 0;
  }

  // After a solved step: each driving line's hinges are turned further by
  // what its mean fell short of the schedule (an integral controller), so
  // the next step's mean meets it; bounded by max angle.
  void update_offsets(const std::vector<LineFigures>& figures) {
    if (!tracks_mean()) return;
    for (size_t l = 0; l < lines.size(); ++l) {
      if (!line_driving[l]) continue;
      const double s = figures[l].scheduled_deg, m = figures[l].mean_deg;
      if (s == 0) {
        drive_offset[l] = 0;
        continue;
      }
      const double sign = s < 0 ? -1 : 1;
      drive_offset[l] =
          std::clamp(drive_offset[l] + sign * (s - m), -options.max_angle_deg, options.max_angle_deg);
    }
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
  // last step (a rigid fold about a fixed line is then exact), kept only if
  // it lowers the energy below E_posed, the energy right after posing.
  void predict(double E_posed) {
    if (before.empty()) return;
    for (int u = 0; u < units.num_units; ++u) {
      if (solver.is_fixed(u)) continue;
      const primo::RigidMotion& a = before[static_cast<size_t>(u)];
      const primo::RigidMotion& b = last[static_cast<size_t>(u)];
      solver.set_motion(u, b.then(a.inverse().then(b)));
    }
    if (solver.energy().total() < E_posed) return;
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
        } else if (!c.driving) {
          // A spring: weaker than bending, so an angle the sheet cannot take
          // lags or leads instead of stretching the paper.
          s->set_hinge(c.face_a, c.face_b, angles[i] * std::numbers::pi / 180.0,
                       seed ? drive_hinge : options.crease_weight);
        } else {
          // A driving hinge toward its schedule, turned by its line's offset
          // when the line's mean is tracked.
          double a = angles[i];
          if (c.line >= 0 && a != 0) a += (a < 0 ? -1 : 1) * drive_offset[static_cast<size_t>(c.line)];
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
  m->predict(E0);
  const auto iterate_on = [&](primo::PrimoSolver& solver, double E_scale, int budget) {
    bool converged = false;
    for (int used = 0; used < budget;) {
      const primo::SolveStats stats = solver.solve();
      r.factorizations += stats.factorizations;
      r.iterations += static_cast<int>(stats.iterations.size());
      used += std::max(1, static_cast<int>(stats.iterations.size()));
      for (const primo::IterationStats& it : stats.iterations) r.factorization_seconds += it.factorization_s;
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
      iterate_on(*m->soft, m->soft->energy().total(), (budget + 1) / 2);
      budget = std::max(1, budget - (r.iterations - before_soft));
      const double before = m->solver.energy().total();
      const std::vector<primo::RigidMotion> kept = m->motions();
      for (int u = 0; u < m->units.num_units; ++u) m->solver.set_motion(u, m->soft->motion(u));
      if (!(m->solver.energy().total() < before))
        for (int u = 0; u < m->units.num_units; ++u) m->solver.set_motion(u, kept[static_cast<size_t>(u)]);
      m->solver.drop_factorization();
    }
    return iterate_on(m->solver, E_scale, budget);
  };
  try {
    r.converged = iterate(E0, m->options.max_iterations);
    if (seed) {
      m->pose(step);
      m->solver.drop_factorization();
      r.converged = iterate(m->solver.energy().total(), m->options.max_iterations);
    }
  } catch (const Error& e) {
    throw StepDiverged(step, name + " diverged: " + e.what());
  }
  r.energy = m->solver.energy();
  if (!std::isfinite(r.energy.face) || !std::isfinite(r.energy.edge))
    throw StepDiverged(step, name + " diverged: energy is not finite (edge " + format_number(r.energy.edge) +
                                 ", face " + format_number(r.energy.face) + ")");
  r.X = m->solver.vertices();
  if (!r.X.allFinite()) throw StepDiverged(step, name + " diverged: vertex positions are not finite");
  const std::vector<double> scheduled = m->crease_angles(step);
  r.figures = step_figures(m->mesh, m->units, r.X, m->solver.face_corners(), scheduled);
  r.lines = line_figures(m->mesh, m->units, m->lines, r.figures.crease_angle_deg, scheduled);
  if (!(r.figures.guard_strain_max <= m->options.max_strain)) {
    const int e = r.figures.guard_strain_max_edge;
    throw StepDiverged(step, name + " diverged: strain exploded, edge " + std::to_string(e) + " (vertices " +
                                 std::to_string(m->mesh.E(e, 0)) + "-" + std::to_string(m->mesh.E(e, 1)) +
                                 ") has strain " + format_number(r.figures.guard_strain_max) + " > limit " +
                                 format_number(m->options.max_strain));
  }
  m->before = std::move(m->last);
  m->last = m->motions();
  m->update_offsets(r.lines);
  r.seconds = timer.seconds();
  return r;
}

std::vector<primo::RigidMotion> FoldSequence::unit_motions() const { return m->last; }
std::vector<primo::RigidMotion> FoldSequence::previous_unit_motions() const { return m->before; }

const std::vector<double>& FoldSequence::drive_offsets() const { return m->drive_offset; }

void FoldSequence::restore(int step, const std::vector<primo::RigidMotion>& motions,
                           const std::vector<primo::RigidMotion>& previous, const std::vector<double>& offsets) {
  CHECK_EQ(static_cast<int>(motions.size()), m->units.num_units);
  CHECK(previous.empty() || static_cast<int>(previous.size()) == m->units.num_units);
  CHECK(offsets.empty() || offsets.size() == m->lines.size());
  m->drive_offset = offsets.empty() ? std::vector<double>(m->lines.size(), 0.0) : offsets;
  m->pose(step);
  for (int u = 0; u < m->units.num_units; ++u) m->solver.set_motion(u, motions[static_cast<size_t>(u)]);
  m->last = motions;
  m->before = previous;
}

}  // namespace cf::fold
