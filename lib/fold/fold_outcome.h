#pragma once
// What a finished (or stopped) fold run says at its end on stderr: whether the
// last step folds like paper (strain against the bars), how far the driving
// lines are behind their schedule, which creases lag or went the wrong way,
// and which steps stopped unconverged. report.json holds every figure; these
// lines say what they mean, so a fold that went wrong does not end on "100%".

#include <cstddef>
#include <string>
#include <vector>

#include "fold/crease_lines.h"
#include "fold/fold_report.h"

namespace cf::fold {

/// The bars the outcome is judged against (the project's paper bars).
struct OutcomeBars {
  double strain_max = 0.01;   ///< largest edge strain, fraction (FoldOptions::strain_bar when > 0)
  double strain_mean = 5e-4;  ///< mean edge strain, fraction
  double behind_deg = 5;      ///< a line further than this from its schedule lags, degrees
  double wrong_way_deg = 1;   ///< a line whose mean is this far against its assignment went the wrong way, degrees
  size_t named = 5;           ///< lines named per kind at most (the rest counted)
  double max_angle_deg = 0;   ///< FoldOptions::max_angle_deg: targets beyond it are named (0: not checked)
};

/// One line each (no tool prefix): the last step's strain, the driving lines,
/// the other creases if any lag, lines folded the wrong way, unconverged
/// steps. lines / driving: FoldSequence::lines() and line_driving(), whose
/// order the report's step records follow. Empty when the report has no step.
std::vector<std::string> fold_outcome_lines(const FoldReport& report, const std::vector<CreaseLine>& lines,
                                            const std::vector<bool>& driving, const OutcomeBars& bars = {});

}  // namespace cf::fold
