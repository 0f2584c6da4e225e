#pragma once
// The folding sequence (seed §2.2.2): step k advances the driving angle by
// one step, sets every crease's scheduled angle from it and re-solves PriMo
// from the last solution. Step 0 is the flat sheet. In the hinged model (the
// default) each driving line is a hinge whose length-weighted mean angle
// follows the schedule while its angle varies along it, and every other M/V
// crease is a spring toward its scheduled angle, far weaker than bending, so
// its angle settles where the sheet lets it. Each step starts from a
// prediction (every unit repeats its last step's motion) and is corrected by
// Newton iterations. Built once per mesh, then stepped.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "fold/crease_lines.h"
#include "fold/crease_units.h"
#include "fold/fold_mesh.h"
#include "fold/fold_metrics.h"
#include "primo/primo_solver.h"
#include "primo/rigid_motion.h"

namespace cf::fold {

/// How M/V creases are held.
enum class CreaseModel {
  kRigid,   ///< every M/V crease held at its scheduled angle (rigid pairs)
  kHinged,  ///< driving creases held; the others are springs toward their scheduled angle
};

/// How a crease's scheduled angle follows the driving angle d.
enum class Schedule {
  kSame,          ///< sign · min(d, |target|, max angle)
  kProportional,  ///< target · d / (largest driving |target|), capped at max angle (a fold percent)
};

/// The stretch weight of the rigid model (curvefold's model before the hinged one).
inline constexpr double kRigidStretchWeight = 1000;

/// The hinged model's hold on a spring edge that has gone through flat
/// against its assignment: a hinge toward flat of this weight, above
/// bending (1) and below stretch (EdgeCaps's branch barrier, edge_caps.h;
/// report.json's weights.branch_barrier).
inline constexpr double kBranchBarrierWeight = 30;

struct FoldOptions {
  CreaseModel creases = CreaseModel::kHinged;
  /// Which crease lines drive: "auto" (every curved line and the longest
  /// straight one), "all", "longest" (the longest drawn line; lines within
  /// 0.1% of its length too) or a comma-separated list of crease line ids
  /// (crease_lines()), or "free": auto's lines, longest first, each unless
  /// it would over-constrain a drawn vertex (free_drive.h).
  std::string drive = "auto";
  Schedule schedule = Schedule::kProportional;
  /// Weight of a spring crease's face term (rest dihedral at its scheduled
  /// angle); a flat edge's face (bend) term has weight 1.
  double crease_weight = 1e-4;
  /// Hinged model: > 0 makes every driving crease a hinge of this weight
  /// toward its scheduled angle instead of rigid pairs.
  double drive_weight = 1;
  /// Hinged model with drive_weight > 0: each driving line's hinges are
  /// turned beyond the schedule by an offset set within each step (re-posed
  /// and re-solved until the line's length-weighted mean angle is within
  /// 0.01° of the schedule, at most 6 rounds on what the step's solve left of
  /// max_iterations, at least a fifth of it), so the mean follows the schedule while the angle varies along
  /// the line; false: every hinge aims at the schedule itself.
  bool drive_mean = true;
  /// The mean hold backs off where holding costs stretch: a line whose
  /// offset a hold round raised, and whose neighbourhood (the edges of the
  /// faces beside its hinges) then has more stretch (Σ L₀ ε²) than before
  /// the round and an edge strained beyond this, goes back to the offset it
  /// held at the end of the last step and gets no more raises that step.
  /// Bending alone never stops it (a line the sheet folds by bending strains
  /// its neighbourhood far below this).
  /// 0: off (the hold pulls whatever the stretch). Either way the aim
  /// |schedule| + offset stays between 0 and 90° past the line's measured
  /// mean, at most 180° (a hinge pulls hardest 90° ahead);
  /// max_angle_deg caps only the schedule.
  double hold_strain = 1e-3;
  /// With hold_strain: a line backed off for stretch lags instead of
  /// holding its last offset: it aims no further than the mean it had
  /// reached at the end of the last step plus this step's advance (its
  /// offset may go negative, down to −|schedule|), its aim is lowered by half
  /// the step's advance after each round its neighbourhood is still strained
  /// beyond hold_strain (down to that mean), and a line whose neighbourhood
  /// is strained beyond hold_strain when a step starts starts it backed off
  /// that way (not raised). A line that does not strain its neighbourhood
  /// follows the schedule as before. false: the back-off keeps the last
  /// step's offset.
  bool hold_lag = true;
  /// > 0: the back-off and the lag weigh a line's stretch against this bar
  /// (the largest strain a fold may reach, 0.01: the corpus bar of 1%)
  /// instead of hold_strain. A line's neighbourhood peak strain is projected
  /// to the schedule's end at the rate it grew since the state the step
  /// before last ended in (which state.json carries), and
  /// the line is strained where that projection passes 3/4 of the bar: it
  /// backs off and lags (hold_lag) as with hold_strain. A line already more
  /// than a step's advance behind its schedule keeps lagging while the
  /// projection stays above 1/2 of the bar (hysteresis), and below that it
  /// catches up: its offset rises by at most the step's advance a step.
  /// With hold_strain > 0 as well (the default 1e-3), a line within a step
  /// of its schedule also backs off and lags where its neighbourhood's peak
  /// passes hold_strain, as under the absolute rule, and a line more than a
  /// step behind is judged by the bar alone, so it is released once the
  /// projection falls below 1/2 of the bar (the absolute rule releases it
  /// only below hold_strain, which the lagging lines of Tri-Wing and
  /// Sweet_Dreams never were again); hold_strain 0: the bar alone.
  /// 0: the absolute hold_strain rule, bit for bit. On by default at the
  /// corpus bar: under the absolute rule alone a lagging line came back only
  /// below hold_strain, which on the corpus tessellations it never did
  /// (Tri-Wing's lines a median 34.2° at 90°, 71.5° with the bar; see
  /// mean_hold.cpp, over_trigger, and patterns/README.md's table).
  double strain_bar = 0.01;
  /// Hinged model, > 0 and below stretch_weight: each step is first solved
  /// with this stretch weight, on at most half the iteration budget (a
  /// continuation: a mechanism's large motions converge fast under a soft
  /// stretch term), then polished with stretch_weight; 0: off.
  double continuation_stretch = 1000;
  /// Crease angle added per step, degrees (> 0).
  double step_deg = 1;
  /// > 0 and below step_deg: each step is solved as sub-steps of at most
  /// this much driving angle (the multiples of it between the last step's
  /// angle and this one's, then this one's), each a whole step of its own
  /// (predictor, hold, caps; the state between them is what state.json
  /// stores), and only the step itself is reported. With step_deg a
  /// multiple of it, step k is sub-step k · step_deg / sub_step_deg of a fold
  /// by sub_step_deg, bit for bit. Why: from a 5° step's prediction the
  /// exact Hessian is indefinite and clamped Newton steps slide linearly to
  /// the iteration cap (curved-pleat.svg to 15°: no 5° step converged, every
  /// 1° step did). 0 (or ≥ step_deg): each step solved whole; curvefold-fold
  /// passes 1 unless told otherwise.
  double sub_step_deg = 0;
  /// No crease's schedule goes beyond this, degrees (0, 180]: the fold's
  /// last step. Single edges of a curved line may pass it (the angle varies
  /// along the line while its mean follows the schedule).
  double max_angle_deg = 90;
  /// No crease edge folds beyond this, degrees (0, 180]: a hinge or spring
  /// edge more than 0.01° past it is held at it by a hinge as stiff as
  /// stretch. 180: paper's own limit, folded flat.
  double edge_limit_deg = 180;
  /// Prism half-height, mm; <= 0 lets the solver pick half the mean edge length.
  double prism_half_height = 0;
  /// Weight of the edge (stretch) term; the face (bend) term has weight 1.
  /// The rigid model was tuned with 1000 (kRigidStretchWeight).
  double stretch_weight = 3e4;
  /// Newton-type iterations per step at most.
  int max_iterations = 50;
  /// A step stops when a round of (up to 2) iterations lowers the energy by
  /// less than this fraction of the energy the step started with (right
  /// after posing the creases), or at the solver's energy floor (a rigid
  /// fold: exact).
  double tolerance = 1e-6;
  /// Threads for the solver; outputs are identical for any count.
  int threads = 1;
  /// A step whose largest edge strain exceeds this has diverged; an edge
  /// shorter than the mean rest edge counts its length change against the
  /// mean (StepFigures::guard_strain_max), so micro-edges of a drawn cluster do
  /// not stop a fold that is sound elsewhere.
  double max_strain = 0.5;
  /// Set: called with one line per solver call of a step (its phase, the
  /// energies, each iteration's step size, halvings and indefinite pivots,
  /// and the stop rule's gain against its threshold), to see where a step's
  /// iterations go. No effect on the fold.
  std::function<void(const std::string&)> trace;
};

/// Does FoldOptions::sub_step_deg split each step into sub-steps?
inline bool splits_steps(const FoldOptions& o) { return o.sub_step_deg > 0 && o.sub_step_deg < o.step_deg; }

/// A step that could not be solved: the message names the step, its angle and
/// what diverged. The sequence keeps the state of the last good step.
class StepDiverged : public std::runtime_error {
 public:
  StepDiverged(int step, const std::string& message) : std::runtime_error(message), m_step(step) {}
  int step() const { return m_step; }

 private:
  int m_step;
};

struct StepResult {
  int step = 0;
  double angle_deg = 0;  ///< the driving angle min(k · step, largest capped target)
  StepFigures figures;
  std::vector<LineFigures> lines;  ///< per lines() entry
  primo::PrimoEnergy energy;
  int sub_steps = 1;  ///< solved as this many sub-steps (FoldOptions::sub_step_deg); the counts below sum them
  int iterations = 0, factorizations = 0;
  double factorization_seconds = 0;  ///< time spent in numeric factorisations
  /// Every sub-step of the step: its last solve stopped on its tolerance, not its iteration cap, and the
  /// hold and caps had nothing left to move (MeanHold::settled, EdgeCaps::settled).
  bool converged = false;
  int hold_rounds = 0;     ///< re-solves for the mean hold and the max-angle caps
  bool predicted = false;  ///< every sub-step's solve started from the predicted state (kept after its first
                           ///< corrector round)
  double seconds = 0;      ///< solve and figures, wall clock
  Eigen::MatrixX3d X;      ///< #V by 3 vertex positions of this step, mm
};

class FoldSequence {
 public:
  /// Builds the units, the solver (its analysis is done once here) and
  /// anchors one unit per piece of the sheet. Throws cf::Error for meshes the
  /// solver refuses.
  FoldSequence(const FoldMesh& mesh, const FoldOptions& options);
  ~FoldSequence();
  FoldSequence(FoldSequence&&) noexcept;
  FoldSequence& operator=(FoldSequence&&) noexcept;

  /// Index of the last step: every crease has reached min(|target|, max angle).
  int last_step() const;
  /// The driving angle of step k, degrees.
  double angle_deg(int step) const;
  /// Signed scheduled angle of each units().creases entry at step k, degrees.
  std::vector<double> crease_angles_deg(int step) const;

  /// Poses every crease for step k (the driving lines' offsets extrapolated
  /// from the last two steps), predicts each unit's motion from the last two
  /// steps (the lower-energy of its repeated motion and a rigid fit to the
  /// linearly extrapolated vertex positions), corrects (kept if its first
  /// corrector rounds end below the unpredicted start's energy, else solved
  /// from that start) and solves. Throws StepDiverged when the
  /// energy or positions become non-finite or strain exceeds options.max_strain (the state is then
  /// unusable). With sub-steps (FoldOptions::sub_step_deg) each of them is
  /// such a step and `on_sub_step` (if set) is called after each but the
  /// last with its number (1 first) and driving angle.
  StepResult solve_step(int step, const std::function<void(int sub_step, double angle_deg)>& on_sub_step = {});
  /// How many sub-steps step k is solved as (1 without sub-steps; 0 for step 0).
  int sub_steps(int step) const;

  /// Rigid motion of every unit after the last finished step (the solver
  /// state between steps; the flat sheet before the first). This and the
  /// three below are in sub-steps: "the step before" is the sub-step
  /// before the last one.
  std::vector<primo::RigidMotion> unit_motions() const;
  /// The same for the step before it (empty before two steps exist): the
  /// predictor extrapolates from both.
  std::vector<primo::RigidMotion> previous_unit_motions() const;
  /// Per crease line, degrees: how far each driving line's hinges aim beyond
  /// its schedule for the next step (FoldOptions::drive_mean); zeros otherwise.
  const std::vector<double>& drive_offsets() const;
  /// The same after the step before (empty before two steps exist): the next
  /// step starts from their linear extrapolation.
  const std::vector<double>& previous_drive_offsets() const;
  /// Puts the sequence in the state of a finished step: poses of `step` and
  /// the unit motions unit_motions(), previous_unit_motions(), drive_offsets()
  /// and previous_drive_offsets() returned then (empty offsets: zeros; empty
  /// previous offsets: none).
  void restore(int step, const std::vector<primo::RigidMotion>& motions,
               const std::vector<primo::RigidMotion>& previous, const std::vector<double>& offsets = {},
               const std::vector<double>& previous_offsets = {});

  const CreaseUnits& units() const;
  /// The crease lines; units().creases[i].line indexes them.
  const std::vector<CreaseLine>& lines() const;
  /// Per line: does the schedule drive it.
  const std::vector<bool>& line_driving() const;
  /// Per line with drive "free": why it drives or is a spring; else empty.
  const std::vector<std::string>& line_drive_reasons() const;
  const primo::PrimoSolver& solver() const;
  double prism_half_height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m;
};

}  // namespace cf::fold
