#pragma once
// report.json of a fold run: the options, how the creases were constrained,
// and per step the target angle and the figures measured on the written mesh.
// Timings ("seconds" per step and the "run" object) differ between runs; every
// other byte is the same for the same input and options.

#include <string>
#include <vector>

#include "fold/fold_sequence.h"

namespace cf::fold {

/// One step's entry in report.json (a StepResult without its positions).
struct StepRecord {
  int step = 0;
  double angle_deg = 0;
  double crease_error_max_deg = 0, crease_error_mean_deg = 0;
  double strain_max = 0, strain_mean = 0;
  double gap_max = 0;
  double vertex_error_percent = 0;  ///< Origami Simulator's average vertex error, %
  std::vector<LineFigures> lines;
  std::vector<std::string> line_ids;  ///< the id of each lines entry
  double energy_edge = 0, energy_face = 0;
  int sub_steps = 1;  ///< StepResult::sub_steps
  int iterations = 0, factorizations = 0;
  bool converged = false;
  double seconds = 0;
};

/// lines: FoldSequence::lines(), whose ids label r.lines.
StepRecord step_record(const StepResult& r, const std::vector<CreaseLine>& lines);

struct FoldReport {
  std::string input;         ///< the mesh.fold path as given
  std::string options_json;  ///< options_json() of the run
  std::string model_json;    ///< model_json() of the run
  std::vector<StepRecord> steps;
  std::string status = "running";  ///< "running", "complete" or "failed"
  int stopped_at = -1;             ///< failed: the step that diverged
  std::string message;             ///< failed: what diverged
  int threads = 1;
  double seconds_total = 0;  ///< wall clock of the solve steps so far (all runs of a resumed job)
};

/// The options that decide the result, as a JSON object (threads excluded:
/// they do not change the outputs). A resumed run must match it exactly.
std::string options_json(const FoldOptions& options);

/// How the fold is modelled for this mesh: energies, how creases are held, unit counts.
std::string model_json(const FoldMesh& mesh, const FoldSequence& sequence, const FoldOptions& options);

/// report.json text (numbers in shortest round-trip form, keys in a fixed order).
std::string report_text(const FoldReport& report);

/// Reads a report written by report_text (for --resume). Throws cf::Error naming `name`.
FoldReport parse_report(const std::string& text, const std::string& name);

}  // namespace cf::fold
