#pragma once
// The mean hold (FoldOptions::drive_mean): how far each driving line's
// hinges aim beyond its schedule so that its length-weighted mean follows
// it. Within a step: the offsets extrapolated from the last two steps, the
// secant rounds, the aim limits, the stretch back-off (hold_strain), the lag
// (hold_lag) and the opt-in strain bar (strain_bar). Private to lib/fold.
// Its steps are the solver's: FoldSchedule's sub-steps (FoldOptions::
// sub_step_deg), so "the last step", "a step's advance" and the bar's rate
// over the last two steps are in sub-steps, as in a fold by the sub-step.

#include <Eigen/Core>
#include <cstddef>
#include <utility>
#include <vector>

#include "fold/crease_lines.h"
#include "fold/crease_units.h"
#include "fold/fold_mesh.h"
#include "fold/fold_metrics.h"
#include "fold/fold_schedule.h"
#include "fold/fold_sequence.h"
#include "primo/primo_solver.h"
#include "primo/rigid_motion.h"

namespace cf::fold {

/// Per crease line, the driving lines' offsets across steps and the hold's
/// state within one. Built once per mesh; every argument must outlive it.
class MeanHold {
 public:
  MeanHold(const FoldMesh& mesh, const CreaseUnits& units, const std::vector<CreaseLine>& lines,
           const std::vector<bool>& line_driving, const FoldSchedule& schedule, const FoldOptions& options);

  /// Does the hold track the lines' means (the hinged model with driving hinges and drive_mean)?
  bool tracks_mean() const { return m_tracks_mean; }
  /// Does it back off for stretch (FoldOptions::hold_strain or strain_bar)?
  bool backs_off() const { return m_backs_off; }

  /// Per line, degrees: how far its hinges aim beyond its schedule (0 for lines that do not drive).
  const std::vector<double>& offsets() const { return m_offset; }
  /// The offsets after the step before the last (empty until two steps exist).
  const std::vector<double>& previous_offsets() const { return m_previous_offset; }
  /// The state of a finished step (empty offsets: zeros; empty previous: none).
  void restore(const std::vector<double>& offsets, const std::vector<double>& previous);

  /// At the start of step `step`, before it is posed: extrapolates the
  /// offsets (not for the seed) and decides which lines start lagging, from
  /// the state `solver` is in (the last step's end, unit motions `last`;
  /// `before` the step's before, empty if none), whose crease angles are
  /// `start_angles` (signed degrees per units.creases entry); `scheduled`:
  /// this step's. Leaves `solver` in that state.
  void start_step(int step, bool seed, primo::PrimoSolver& solver, const std::vector<primo::RigidMotion>& last,
                  const std::vector<primo::RigidMotion>& before, const std::vector<double>& start_angles,
                  const std::vector<double>& scheduled);
  /// Hold round `round` (0 first) after a solve, `figures` the lines in the
  /// solver's state against this step's schedule: sets the aim limits,
  /// judges the last round's raises (back-off, lag), then moves the offsets
  /// of lines off their schedule. Returns whether an offset moved (the step
  /// is then re-posed and re-solved).
  bool round(int round, const primo::PrimoSolver& solver, const std::vector<LineFigures>& figures);
  /// Whether a round at `figures` (the lines in the state the step's last
  /// solve left) would move no offset: every driving line the hold tracks and
  /// has not backed off is within 0.01° of its schedule or at its bound. A
  /// step is converged only if this holds.
  bool settled(const std::vector<LineFigures>& figures) const;
  /// After the rounds: keeps the offsets the step was last solved with, then
  /// judges the last round's raises against `figures` (empty when no round
  /// was solved: nothing to judge).
  void end_rounds(const primo::PrimoSolver& solver, const std::vector<LineFigures>& figures);
  /// The step is done: its starting offsets become the previous ones.
  void end_step() { m_previous_offset = m_kept; }

  /// The offsets of the step's last solve, per line (report.json's hold_offset_deg).
  const std::vector<double>& solved_offsets() const { return m_solved; }
  /// Per line: did the hold back off for stretch in this step.
  const std::vector<bool>& backed_off() const { return m_backed_off; }

 private:
  std::pair<double, double> hold_stretch(const Eigen::MatrixX3d& X, size_t l) const;
  void set_bar_basis(primo::PrimoSolver& solver, int step, const std::vector<primo::RigidMotion>& last,
                     const std::vector<primo::RigidMotion>& before);
  bool strained(double peak, size_t l, double sched, double fraction) const;
  bool over_trigger(double peak, size_t l, double sched) const;
  double bounded_offset(double offset, double scheduled_deg, size_t l) const;
  static double bounded_offset(double offset, double scheduled_deg, double aim_limit);
  static double aim_limit(const LineFigures& f);
  double raised_offset(size_t l, const LineFigures& f, double limit) const;
  void set_aim_limits(const std::vector<LineFigures>& figures);
  bool hold_means(const primo::PrimoSolver& solver, const std::vector<LineFigures>& figures);
  bool back_off(const primo::PrimoSolver& solver, const std::vector<LineFigures>& figures);
  std::vector<bool> start_lagging(const primo::PrimoSolver& solver, const std::vector<LineFigures>& figures,
                                  const std::vector<LineFigures>& was);
  void extrapolate_offsets(const std::vector<LineFigures>& figures, bool has_before);

  const FoldMesh& m_mesh;
  const CreaseUnits& m_units;
  const std::vector<CreaseLine>& m_lines;
  const std::vector<bool>& m_line_driving;
  const FoldSchedule& m_schedule;
  bool m_tracks_mean, m_backs_off, m_hold_lag;
  double m_hold_strain, m_strain_bar;

  // Per line, degrees: what a driving line's hinges are turned beyond its
  // schedule so that its length-weighted mean angle follows the schedule
  // (FoldOptions::drive_mean); 0 for every other line.
  std::vector<double> m_offset;
  // m_offset after the step before the last (empty until two steps exist).
  std::vector<double> m_previous_offset;
  // Per line (driving lines under the mean hold only): the mesh edges of the
  // faces beside its hinges, each once, where holding it shows as stretch.
  std::vector<std::vector<int>> m_hold_edges;

  // Per line, within a step: the offset it held at the end of the last step.
  std::vector<double> m_kept;
  // Per line, within a step, for the stretch back-off's lag
  // (FoldOptions::hold_lag): the offset that aims it at the mean it reached
  // in the last step plus this step's advance.
  std::vector<double> m_lag;
  // Per line, within a step: the offsets of the step's last solve.
  std::vector<double> m_solved;
  // Per line, within a step: the hold backed off for stretch (no more raises).
  std::vector<bool> m_backed_off;
  // Per line, within a step: how far its schedule advances this step, degrees (|this step's| − |the last's|).
  std::vector<double> m_step_advance;
  // Per line, degrees: the largest |schedule| + offset its hinges may aim at (set_aim_limits).
  std::vector<double> m_aim_limit;
  // Per line, within a step (FoldOptions::strain_bar): the neighbourhood's
  // peak strain in the state the step before last ended in (0: the flat
  // sheet), its |schedule| there, and |schedule| at the fold's last step
  // (set_bar_basis).
  std::vector<double> m_bar_peak_before, m_bar_sched_before, m_bar_sched_final;
  // Per line, within a step: the largest offset a line catching up may take
  // (FoldOptions::strain_bar; infinite for every other line).
  std::vector<double> m_catch_limit;
  // Per line, within a step (FoldOptions::strain_bar): more than the step's
  // advance behind its schedule in the state the last step ended in
  // (start_lagging); such a line is judged by the bar alone (over_trigger).
  std::vector<bool> m_behind;
  // Per line, within a step's hold rounds: the last round's offset (0 before
  // the first) and mean (NaN before the first), and the neighbourhood stretch before the round
  // of each line it raised (NaN for the others; back_off judges them).
  std::vector<double> m_prev_offset, m_prev_mean, m_prev_stretch;
};

}  // namespace cf::fold
