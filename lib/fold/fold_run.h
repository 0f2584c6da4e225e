#pragma once
// A whole fold run into a folder, as curvefold-fold does it: read and check
// mesh.fold, step the sequence, and after every step write step_NNN.obj,
// folded.fold, report.json and state.json (each atomically), so a killed run
// keeps every finished step and --resume continues byte for byte.

#include <filesystem>
#include <string>
#include <vector>

#include "fold/fold_sequence.h"

namespace cf::fold {

struct FoldRunOptions {
  std::filesystem::path input;       ///< mesh.fold
  std::filesystem::path output_dir;  ///< created if missing
  FoldOptions fold;
  /// Continue from the last finished step recorded in output_dir (same input
  /// and options required); otherwise earlier outputs there are replaced.
  bool resume = false;
  bool progress = true;  ///< progress on stderr
  /// Stop after this step, as a killed run would, so a job with a time limit
  /// can fold in slices and --resume the rest; -1 runs to the end.
  int stop_after = -1;
};

struct FoldRunResult {
  bool complete = false;       ///< every step solved
  bool stopped_early = false;  ///< stop_after ended the run before the last step
  int last_complete_step = -1;
  int stopped_at = -1;    ///< the step that diverged, -1 when none
  std::string message;    ///< what diverged
  int resumed_from = -1;  ///< first step solved by this run when resuming
  /// Complete: what the last step says (fold_outcome_lines). A diverged run
  /// ends on one line naming the step (report.json holds the figures).
  std::vector<std::string> outcome;
};

/// Runs the fold. Throws cf::Error for bad input or a resume that does not
/// match (then nothing is written); a diverged step is a result, not an
/// exception (the report says where it stopped).
FoldRunResult fold_to_directory(const FoldRunOptions& options);

}  // namespace cf::fold
