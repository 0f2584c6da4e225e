#pragma once
// Which crease lines drive (FoldOptions::drive) and the schedule: the
// driving angle of each step and every crease's scheduled angle from it.
// Private to lib/fold.

#include <string>
#include <vector>

#include "fold/crease_lines.h"
#include "fold/crease_units.h"
#include "fold/fold_mesh.h"
#include "fold/fold_sequence.h"

namespace cf::fold {

/// Per line: does it drive, from FoldOptions::drive. With why, drive "auto"
/// and "free" also fill it per line with the reason it drives or not
/// (free_drive.h); the other choices leave it empty. Throws cf::Error (naming the mesh) for
/// unknown ids or a list that names no line.
std::vector<bool> driving_lines(const FoldMesh& mesh, const std::vector<CreaseLine>& lines,
                                const std::string& drive, std::vector<std::string>* why = nullptr);

/// Per mesh edge (#E): is it a driving crease (every M/V edge in the rigid model).
std::vector<bool> driving_edges(const FoldMesh& mesh, const std::vector<CreaseLine>& lines,
                                const std::vector<bool>& line_driving, CreaseModel model);

/// The angle schedule of one fold: built once per mesh, then asked per step.
/// The steps are the reported ones (one OBJ each); the solver solves
/// sub-steps (FoldOptions::sub_step_deg): the multiples of the sub-step
/// and every step's angle, so a step ends on a sub-step and a fold by
/// steps of a multiple of the sub-step solves the same sub-steps as one by
/// the sub-step itself. Without sub-steps each step is one sub-step.
class FoldSchedule {
 public:
  /// Throws cf::Error when the fold would take more sub-steps than CF_MAX_FOLD_STEPS.
  FoldSchedule(const CreaseUnits& units, const std::vector<bool>& line_driving, const FoldOptions& options);

  /// Index of the last step: every crease has reached min(|target|, max angle).
  int last_step() const { return m_last_step; }
  /// The driving angle of step k, degrees.
  double angle(int step) const;
  /// Signed scheduled angle of each units.creases entry at step k, degrees.
  std::vector<double> crease_angles(int step) const;

  /// Index of the last sub-step (the one ending the last step).
  int last_sub_step() const { return static_cast<int>(m_sub_angles.size()) - 1; }
  /// The sub-step that ends step k (0 for step 0).
  int step_end(int step) const { return m_step_ends[static_cast<size_t>(step)]; }
  /// The driving angle of sub-step i, degrees.
  double sub_angle(int sub_step) const { return m_sub_angles[static_cast<size_t>(sub_step)]; }
  /// Signed scheduled angle of each units.creases entry at sub-step i, degrees.
  std::vector<double> sub_crease_angles(int sub_step) const;

 private:
  std::vector<double> crease_angles_at(double drive) const;

  std::vector<double> m_targets_deg;  // per units.creases entry, signed
  Schedule m_schedule;
  double m_step_deg, m_max_angle_deg;
  double m_drive_target = 0;  // the largest |target| of a driving crease
  double m_final_angle = 0;   // the last driving angle: m_drive_target capped at max angle
  int m_last_step = 0;
  std::vector<double> m_sub_angles;  // per sub-step, the driving angle (0 first)
  std::vector<int> m_step_ends;      // per step, the sub-step that ends it
};

}  // namespace cf::fold
