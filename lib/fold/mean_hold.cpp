#include "fold/mean_hold.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fold/unit_motions.h"

namespace cf::fold {
namespace {

// Degrees: a driving line's length-weighted mean within this of its
// schedule counts as held (FoldOptions::drive_mean).
constexpr double kMeanTolerance = 0.01;
// Degrees: how far past a driving line's measured mean its hinges may aim
// (MeanHold::set_aim_limits).
constexpr double kAimReach = 90;
// Fractions of FoldOptions::strain_bar: a line whose neighbourhood peak
// strain, projected to the schedule's end, passes kLagTrigger of the bar
// backs off and lags; one already more than a step behind keeps lagging
// while it passes kLagRelease, and catches up below it.
constexpr double kLagTrigger = 0.75;
constexpr double kLagRelease = 0.5;

}  // namespace

MeanHold::MeanHold(const FoldMesh& mesh, const CreaseUnits& units, const std::vector<CreaseLine>& lines,
                   const std::vector<bool>& line_driving, const FoldSchedule& schedule, const FoldOptions& options)
    : m_mesh(mesh),
      m_units(units),
      m_lines(lines),
      m_line_driving(line_driving),
      m_schedule(schedule),
      m_tracks_mean(options.drive_mean && options.creases == CreaseModel::kHinged && options.drive_weight > 0),
      m_backs_off(m_tracks_mean && (options.strain_bar > 0 || options.hold_strain > 0)),
      m_hold_lag(options.hold_lag),
      m_hold_strain(options.hold_strain),
      m_strain_bar(options.strain_bar),
      m_offset(lines.size(), 0.0),
      m_hold_edges(lines.size()),
      m_solved(lines.size(), 0.0),
      m_backed_off(lines.size(), false),
      m_aim_limit(lines.size(), 180.0),
      m_catch_limit(lines.size(), std::numeric_limits<double>::infinity()) {
  if (!backs_off()) return;
  std::vector<std::vector<int>> face_edges(static_cast<size_t>(mesh.F.rows()));
  for (Eigen::Index e = 0; e < mesh.E.rows(); ++e)
    for (int k = 0; k < 2; ++k)
      if (mesh.edge_faces(e, k) >= 0)
        face_edges[static_cast<size_t>(mesh.edge_faces(e, k))].push_back(static_cast<int>(e));
  for (const DrivenCrease& c : units.creases)
    if (c.driving && c.line >= 0 && line_driving[static_cast<size_t>(c.line)])
      for (int f : {c.face_a, c.face_b})
        for (int e : face_edges[static_cast<size_t>(f)]) m_hold_edges[static_cast<size_t>(c.line)].push_back(e);
  for (std::vector<int>& es : m_hold_edges) {
    std::sort(es.begin(), es.end());
    es.erase(std::unique(es.begin(), es.end()), es.end());
  }
}

void MeanHold::restore(const std::vector<double>& offsets, const std::vector<double>& previous) {
  m_offset = offsets.empty() ? std::vector<double>(m_lines.size(), 0.0) : offsets;
  m_previous_offset = previous;
}

void MeanHold::start_step(int step, bool seed, primo::PrimoSolver& solver,
                          const std::vector<primo::RigidMotion>& last,
                          const std::vector<primo::RigidMotion>& before, const std::vector<double>& start_angles,
                          const std::vector<double>& scheduled) {
  const size_t n = m_lines.size();
  m_kept = m_offset;
  // The last state's lines against this step's schedule: the aim limits,
  // and the lag's starting point.
  const std::vector<LineFigures> start_lines = line_figures(m_mesh, m_units, m_lines, start_angles, scheduled);
  m_lag.assign(n, 0.0);
  m_step_advance.assign(n, 0.0);
  m_catch_limit.assign(n, std::numeric_limits<double>::infinity());
  m_behind.assign(n, false);
  std::vector<LineFigures> was;
  if (tracks_mean() && step > 0) {
    was = line_figures(m_mesh, m_units, m_lines, start_angles, m_schedule.sub_crease_angles(step - 1));
    for (size_t l = 0; l < n; ++l) {
      const double s = start_lines[l].scheduled_deg, sign = s < 0 ? -1 : 1;
      m_step_advance[l] = std::abs(s) - std::abs(was[l].scheduled_deg);
      m_lag[l] = sign * start_lines[l].mean_deg - std::abs(was[l].scheduled_deg);
    }
  }
  if (m_strain_bar > 0 && backs_off() && step > 0) set_bar_basis(solver, step, last, before);
  if (!seed) extrapolate_offsets(start_lines, !before.empty());
  m_backed_off = seed || step == 0 ? std::vector<bool>(n, false) : start_lagging(solver, start_lines, was);
  m_prev_offset.assign(n, 0.0);
  m_prev_mean.assign(n, std::nan(""));
  m_prev_stretch.assign(n, std::nan(""));
}

bool MeanHold::round(int round, const primo::PrimoSolver& solver, const std::vector<LineFigures>& figures) {
  set_aim_limits(figures);
  bool backed = false;
  if (round > 0) backed = back_off(solver, figures);
  return hold_means(solver, figures) || backed;
}

void MeanHold::end_rounds(const primo::PrimoSolver& solver, const std::vector<LineFigures>& figures) {
  m_solved = m_offset;
  if (!figures.empty()) back_off(solver, figures);
}

// A driving line's neighbourhood stretch in state X: Σ L₀ ε² over its
// hold edges (the edge term's share there, up to the weight) and the
// largest strain ε among them.
std::pair<double, double> MeanHold::hold_stretch(const Eigen::MatrixX3d& X, size_t l) const {
  double sum = 0, peak = 0;
  for (int e : m_hold_edges[l]) {
    const int p = m_mesh.E(e, 0), q = m_mesh.E(e, 1);
    const double l0 = (m_mesh.V.row(q) - m_mesh.V.row(p)).norm();
    const double strain = std::abs((X.row(q) - X.row(p)).norm() / l0 - 1);
    sum += l0 * strain * strain;
    peak = std::max(peak, strain);
  }
  return {sum, peak};
}

// The basis of FoldOptions::strain_bar's projection at the start of a
// step: every driving line's neighbourhood peak strain in the state the
// step before last ended in (the units' `before` motions, which state.json
// carries; the flat sheet, 0, when there is none), its |schedule| there,
// and its |schedule| at the last step. The solver is left in the state
// the last step ended in (`last`).
void MeanHold::set_bar_basis(primo::PrimoSolver& solver, int step, const std::vector<primo::RigidMotion>& last,
                             const std::vector<primo::RigidMotion>& before) {
  const size_t n = m_lines.size();
  m_bar_peak_before.assign(n, 0.0);
  m_bar_sched_before.assign(n, 0.0);
  m_bar_sched_final.assign(n, 0.0);
  const auto schedule_of = [&](int k) {
    const std::vector<double> a = m_schedule.sub_crease_angles(k);
    return line_figures(m_mesh, m_units, m_lines, a, a);
  };
  const std::vector<LineFigures> final_lines = schedule_of(m_schedule.last_sub_step());
  for (size_t l = 0; l < n; ++l) m_bar_sched_final[l] = std::abs(final_lines[l].scheduled_deg);
  if (before.empty() || step < 2) return;
  const std::vector<LineFigures> before_lines = schedule_of(step - 2);
  set_free_motions(solver, before);
  const Eigen::MatrixX3d X = solver.vertices();
  set_free_motions(solver, last);
  for (size_t l = 0; l < n; ++l) {
    if (!m_line_driving[l]) continue;
    m_bar_peak_before[l] = hold_stretch(X, l).second;
    m_bar_sched_before[l] = std::abs(before_lines[l].scheduled_deg);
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
bool MeanHold::strained(double peak, size_t l, double sched, double fraction) const {
  if (!(m_strain_bar > 0)) return peak > m_hold_strain;
  if (l >= m_bar_peak_before.size()) return peak > fraction * m_strain_bar;
  const double span = sched - m_bar_sched_before[l], rest = m_bar_sched_final[l] - sched;
  double projected = peak;
  if (span > 0 && rest > 0) projected += std::max(0.0, peak - m_bar_peak_before[l]) * rest / span;
  return projected > fraction * m_strain_bar;
}

// Does a driving line, its neighbourhood's peak strain `peak` in a state
// posed at |schedule| `sched`, trip the back-off and the lag: strained at
// kLagTrigger (strained), or, with both FoldOptions::strain_bar and
// hold_strain, a line within a step of its schedule (not m_behind) whose
// peak is beyond hold_strain. So a line starts lagging as early as under
// the absolute rule, and once behind it is judged by the bar alone
// (released below kLagRelease of it, start_lagging).
// Why (3x edge, --step 5, the corpus table's runs of 954d3d1): the
// absolute rule (hold_strain 1e-3, strain_bar 0, what the table ran)
// lags a line while its neighbourhood's peak is beyond hold_strain and
// releases it only below that again; the lagging lines' peaks sat at
// 0.13-0.17% (median, end of step) from 20 degrees to 90 on Tri-Wing and
// Sweet_Dreams, flat while they lagged, a tenth of the 1% bar, so they
// never came back (Tri-Wing: 83-109 of 119 lines backed off a step, their
// median 34.0 degrees at 60, 34.2 at 90). Lowering a lagging line's aim
// only while its peak rose over the step (a trial judged by its cost) was
// measured and dropped: comet to 90 degrees nearly unchanged (0.698% against
// 0.717%, lines 79.7 against 80.2 degrees), the synthetic sheets bit for bit.
// With --strain-bar 0.01 (and hold_strain 1e-3), against the absolute
// rule: comet at 90 degrees 0.742% (0.717%; the bar alone 0.977%), its
// lines a median 83.8 degrees (80.2); Tri-Wing at 90 71.5 degrees, 0.443%
// (34.2, 0.502%), at 60 49.2, 0.260% (34.0, 0.377%), mean 0.0095% at 90
// (0.0073%); Sweet_Dreams at 90 30.0 degrees, 0.666%
// (17.1, 0.369%; its worst step 0.886% at 85), mean 0.017% (0.009%).
// Sweet_Dreams's sheet locks: pulled on schedule (hold_strain 0) its lines
// reach 27.6 degrees at 30 with 1.14% (0.87% at 25, 2.36% at 45).
bool MeanHold::over_trigger(double peak, size_t l, double sched) const {
  if (strained(peak, l, sched, kLagTrigger)) return true;
  return m_strain_bar > 0 && m_hold_strain > 0 && !m_behind[l] && peak > m_hold_strain;
}

// The offsets a line's hinges can aim at: |schedule| + offset within [0,
// m_aim_limit] (see m_aim_limit).
double MeanHold::bounded_offset(double offset, double scheduled_deg, size_t l) const {
  return bounded_offset(offset, scheduled_deg, m_aim_limit[l]);
}
double MeanHold::bounded_offset(double offset, double scheduled_deg, double aim_limit) {
  return std::clamp(offset, -std::abs(scheduled_deg), std::max(0.0, aim_limit - std::abs(scheduled_deg)));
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
void MeanHold::set_aim_limits(const std::vector<LineFigures>& figures) {
  m_aim_limit.assign(m_lines.size(), 180.0);
  for (size_t l = 0; l < m_lines.size(); ++l) m_aim_limit[l] = aim_limit(figures[l]);
}

// The largest aim of a line measured at `f` (set_aim_limits).
double MeanHold::aim_limit(const LineFigures& f) {
  const double s = f.scheduled_deg;
  const double reached = s == 0 ? 0 : std::max(0.0, (s < 0 ? -1 : 1) * f.mean_deg);
  return std::min(180.0, reached + kAimReach);
}

// The offset a hold round gives driving line l, measured at `f`, under aim
// limit `limit`: its offset moved by the shortfall over the gain the last
// round measured (1 at the first, kept in [0.2, 1]), within the bounds.
double MeanHold::raised_offset(size_t l, const LineFigures& f, double limit) const {
  const double s = f.scheduled_deg, m = f.mean_deg;
  const double sign = s < 0 ? -1 : 1, short_by = sign * (s - m);
  double gain = 1;
  const double d_offset = m_offset[l] - m_prev_offset[l];
  if (std::isfinite(m_prev_mean[l]) && std::abs(d_offset) > 1e-9)
    gain = std::clamp(sign * (m - m_prev_mean[l]) / d_offset, 0.2, 1.0);
  const double raised = m_offset[l] + short_by / gain;
  return std::min(bounded_offset(raised, s, limit), m_catch_limit[l]);
}

// Whether a hold round at `figures` would move no offset: every driving
// line the hold tracks and has not backed off is within kMeanTolerance of
// its schedule, or its offset sits at its bound.
bool MeanHold::settled(const std::vector<LineFigures>& figures) const {
  if (!tracks_mean()) return true;
  for (size_t l = 0; l < m_lines.size(); ++l) {
    if (!m_line_driving[l] || m_backed_off[l]) continue;
    const double s = figures[l].scheduled_deg;
    if (s == 0) {
      if (m_offset[l] != 0) return false;
      continue;
    }
    if (std::abs(s - figures[l].mean_deg) <= kMeanTolerance) continue;
    if (raised_offset(l, figures[l], aim_limit(figures[l])) != m_offset[l]) return false;
  }
  return true;
}

// Mean hold, one round: every driving line whose length-weighted mean is
// more than kMeanTolerance off its schedule has its offset moved by that
// shortfall divided by the line's measured gain (mean change per offset
// change, from the last round of this step; 1 at the first, kept in
// [0.2, 1]), a secant iteration; bounded by bounded_offset. A line the
// stretch back-off stopped this step keeps its offset. Returns whether an
// offset moved. m_prev_offset / m_prev_mean: per line, the last round's, NaN
// before the first; m_prev_stretch: set to the neighbourhood stretch before
// the round for each line whose offset the round raises (back_off judges it).
bool MeanHold::hold_means(const primo::PrimoSolver& solver, const std::vector<LineFigures>& figures) {
  if (!tracks_mean()) return false;
  bool moved = false;
  const Eigen::MatrixX3d X = backs_off() ? solver.vertices() : Eigen::MatrixX3d();
  for (size_t l = 0; l < m_lines.size(); ++l) {
    if (!m_line_driving[l]) continue;
    const double s = figures[l].scheduled_deg, m = figures[l].mean_deg;
    m_prev_stretch[l] = std::nan("");
    if (s == 0) {
      moved = moved || m_offset[l] != 0;
      m_offset[l] = 0;
      continue;
    }
    if (m_backed_off[l]) {
      // Still judged after the round (back_off lowers a lagging line's aim while it is strained).
      if (backs_off() && m_hold_lag) m_prev_stretch[l] = hold_stretch(X, l).first;
      continue;
    }
    const double sign = s < 0 ? -1 : 1, short_by = sign * (s - m);
    if (std::abs(short_by) <= kMeanTolerance) continue;
    const double next = raised_offset(l, figures[l], m_aim_limit[l]);
    m_prev_offset[l] = m_offset[l];
    m_prev_mean[l] = m;
    // Judged after the round: only a raise (a pull beyond the last aim) can be backed off.
    if (std::abs(next) > std::abs(m_offset[l]) && backs_off()) m_prev_stretch[l] = hold_stretch(X, l).first;
    moved = moved || next != m_offset[l];
    m_offset[l] = next;
  }
  return moved;
}

// The stretch back-off (FoldOptions::hold_strain), after a hold round's
// solve: a line the round raised whose neighbourhood stretch rose, with an
// edge there strained beyond hold_strain, goes back to the offset it held
// at the end of the last step (m_kept, within this step's bounds) and gets
// no more raises this step, so its offset grows only over steps on which
// raising it costs no stretch. With FoldOptions::hold_lag it goes no further
// than m_lag either (the offset that aims it at the mean it had reached at
// the end of the last step plus this step's advance), and a line already
// backed off whose neighbourhood is still strained beyond the bar has its
// aim lowered by half the step's advance, down to that mean (no advance).
// Returns whether an offset moved (the next round, or the next step,
// starts from it).
bool MeanHold::back_off(const primo::PrimoSolver& solver, const std::vector<LineFigures>& figures) {
  if (!backs_off()) return false;
  bool moved = false;
  const Eigen::MatrixX3d X = solver.vertices();
  for (size_t l = 0; l < m_lines.size(); ++l) {
    if (!m_line_driving[l] || !std::isfinite(m_prev_stretch[l])) continue;
    const auto [stretch, peak] = hold_stretch(X, l);
    const double s = figures[l].scheduled_deg;
    if (m_backed_off[l]) {
      if (!m_hold_lag || !over_trigger(peak, l, std::abs(s))) continue;
      const double lowered = std::max(m_lag[l] - m_step_advance[l], m_offset[l] - m_step_advance[l] / 2);
      const double next = bounded_offset(lowered, s, l);
      // Only ever lowered (a tiny move would cost a round for nothing).
      if (next < m_offset[l] - kMeanTolerance) {
        moved = true;
        m_offset[l] = next;
      }
      continue;
    }
    if (!(stretch > m_prev_stretch[l] && over_trigger(peak, l, std::abs(s)))) continue;
    const double next = bounded_offset(m_hold_lag ? std::min(m_kept[l], m_lag[l]) : m_kept[l], s, l);
    moved = moved || next != m_offset[l];
    m_offset[l] = next;
    m_backed_off[l] = true;
  }
  return moved;
}

// FoldOptions::hold_lag at the start of a step (not the first): every
// driving line whose schedule advances and whose neighbourhood has an edge
// strained beyond hold_strain in the state the last step ended in starts
// the step backed off, aimed at most at m_lag (the mean it reached plus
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
// (strained at kLagTrigger; with hold_strain as well, over_trigger), and a
// line more than this step's advance behind its schedule there keeps
// lagging while strained at kLagRelease; below that it catches up, its
// offset at most this step's advance above the last step's (m_catch_limit).
// `was`: the same lines against the last step's schedule.
std::vector<bool> MeanHold::start_lagging(const primo::PrimoSolver& solver,
                                          const std::vector<LineFigures>& figures,
                                          const std::vector<LineFigures>& was) {
  std::vector<bool> lagging(m_lines.size(), false);
  if (!m_hold_lag || !backs_off()) return lagging;
  const Eigen::MatrixX3d X = solver.vertices();
  for (size_t l = 0; l < m_lines.size(); ++l) {
    if (!m_line_driving[l] || m_step_advance[l] == 0) continue;
    const double peak = hold_stretch(X, l).second, sched = std::abs(was[l].scheduled_deg);
    const double reached = (figures[l].scheduled_deg < 0 ? -1 : 1) * was[l].mean_deg;
    m_behind[l] = m_strain_bar > 0 && sched - reached > m_step_advance[l];
    bool lags = over_trigger(peak, l, sched);
    if (!lags && m_behind[l]) {
      // More than a step behind its schedule: keeps lagging while strained
      // at kLagRelease, catches up below it.
      lags = strained(peak, l, sched, kLagRelease);
      if (!lags) {
        m_catch_limit[l] = m_kept[l] + m_step_advance[l];
        m_offset[l] = std::min(m_offset[l], m_catch_limit[l]);
      }
    }
    if (!lags) continue;
    m_offset[l] = bounded_offset(std::min(m_kept[l], m_lag[l]), figures[l].scheduled_deg, l);
    lagging[l] = true;
  }
  return lagging;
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
void MeanHold::extrapolate_offsets(const std::vector<LineFigures>& figures, bool has_before) {
  if (!has_before || !tracks_mean() || m_previous_offset.size() != m_offset.size()) return;
  set_aim_limits(figures);
  for (size_t l = 0; l < m_offset.size(); ++l)
    if (m_line_driving[l])
      m_offset[l] = bounded_offset(2 * m_offset[l] - m_previous_offset[l], figures[l].scheduled_deg, l);
}
}  // namespace cf::fold
