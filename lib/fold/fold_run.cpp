#include "fold/fold_run.h"

#include <optional>
#include <regex>
#include <system_error>

#include "fold/fold_outcome.h"
#include "fold/fold_report.h"
#include "fold/fold_state.h"
#include "fold/step_files.h"
#include "io/json.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/number_format.h"
#include "util/progress.h"
#include "util/timer.h"

namespace cf::fold {
namespace {

namespace fs = std::filesystem;

// Both are options_json() texts; equal values dump to equal text.
bool same_json(const std::string& a, const std::string& b) {
  return io::parse_json(a, "options").dump() == io::parse_json(b, "options").dump();
}

// The end-of-run lines, judged against the strain bar of the options (the
// paper's 1% when it is off).
std::vector<std::string> outcome(const FoldReport& report, const FoldSequence& seq, const FoldOptions& o) {
  OutcomeBars bars;
  if (o.strain_bar > 0) bars.strain_max = o.strain_bar;
  bars.max_angle_deg = o.max_angle_deg;
  return fold_outcome_lines(report, seq.lines(), seq.line_driving(), bars);
}

// The names a fold run writes in its folder.
bool is_fold_output(const std::string& name) {
  static const std::regex step_name(R"(step_\d{3,}\.obj)");
  return std::regex_match(name, step_name) || name == "report.json" || name == "folded.fold" ||
         name == "state.json";
}

// Outputs of an earlier run in `dir`, so a fresh run never leaves a stale
// step beyond its own last one.
void remove_earlier_outputs(const fs::path& dir) {
  std::vector<fs::path> doomed;
  for (const auto& entry : fs::directory_iterator(dir))
    if (is_fold_output(entry.path().filename().string())) doomed.push_back(entry.path());
  for (const auto& p : doomed) fs::remove(p);
}

}  // namespace

FoldRunResult fold_to_directory(const FoldRunOptions& o) {
  const std::string name = o.input.string();
  const std::string bytes = read_file(o.input);
  const FoldMesh mesh = fold_mesh_from_document(io::parse_fold(bytes, name), name);
  FoldSequence seq(mesh, o.fold);
  const fs::path dir = o.output_dir;

  FoldReport report;
  report.input = name;
  report.options_json = options_json(o.fold);
  report.model_json = model_json(mesh, seq, o.fold);
  report.threads = o.fold.threads;
  FoldState state;
  state.input_hash = input_hash(bytes);
  state.options_json = report.options_json;

  std::vector<Eigen::MatrixX3d> frames;
  std::vector<double> angles;
  int first = 0;
  FoldRunResult result;

  if (o.resume) {
    const fs::path state_path = dir / "state.json";
    if (!fs::exists(state_path)) throw Error(state_path.string(), "nothing to resume (no state.json)");
    const FoldState old = parse_state(read_file(state_path), state_path.string());
    if (old.input_hash != state.input_hash)
      throw Error(state_path.string(),
                  "resuming with a different input (" + name + " is not the mesh.fold of that run)");
    if (!same_json(old.options_json, state.options_json))
      throw Error(state_path.string(), "resuming with different options (that run used " + old.options_json +
                                           ", this one " + state.options_json + ")");
    if (old.step < 0 || old.step > seq.last_step() ||
        static_cast<int>(old.motions.size()) != seq.units().num_units ||
        (!old.previous_motions.empty() && old.previous_motions.size() != old.motions.size()) ||
        (!old.drive_offsets.empty() && old.drive_offsets.size() != seq.lines().size()) ||
        (!old.previous_drive_offsets.empty() && old.previous_drive_offsets.size() != seq.lines().size()))
      throw Error(state_path.string(), "does not match the mesh (step or unit count)");
    const fs::path report_path = dir / "report.json";
    const FoldReport old_report = parse_report(read_file(report_path), report_path.string());
    const fs::path folded_path = dir / "folded.fold";
    const io::FoldDocument old_folded = io::read_fold(folded_path);
    if (static_cast<int>(old_report.steps.size()) <= old.step)
      throw Error(report_path.string(), "has fewer steps than state.json records");
    if (static_cast<int>(old_folded.frames.size()) <= old.step)
      throw Error(folded_path.string(), "has fewer frames than state.json records");
    for (int k = 0; k <= old.step; ++k) {
      const Eigen::MatrixXd& c = old_folded.frames[static_cast<size_t>(k)].vertices_coords;
      if (c.rows() != mesh.V.rows() || c.cols() != 3)
        throw Error(folded_path.string(), "frame does not match the mesh",
                    "file_frames[" + std::to_string(k) + "]");
      if (!fs::exists(dir / step_file_name(k))) throw Error((dir / step_file_name(k)).string(), "missing");
      frames.push_back(c);
      angles.push_back(seq.angle_deg(k));
      report.steps.push_back(old_report.steps[static_cast<size_t>(k)]);
    }
    report.seconds_total = old_report.seconds_total;
    seq.restore(old.step, old.motions, old.previous_motions, old.drive_offsets, old.previous_drive_offsets);
    first = old.step + 1;
    result.resumed_from = first;
  } else {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) throw Error(dir.string(), "cannot create the output folder");
    remove_earlier_outputs(dir);
  }
  // A killed run leaves its half-written outputs under temporary names; a
  // run still writing into this folder keeps its own.
  remove_stale_temps(dir, is_fold_output);

  std::optional<Progress> progress;
  if (o.progress) progress.emplace("fold", seq.last_step() + 1);
  result.last_complete_step = first - 1;
  for (int k = first; k <= seq.last_step(); ++k) {
    if (o.stop_after >= 0 && k > o.stop_after) {
      result.stopped_early = true;
      if (progress) progress->finish("stopped after step " + std::to_string(o.stop_after));
      return result;
    }
    const Timer wall;
    StepResult r;
    try {
      // A step solved as sub-steps shows each finished one.
      const int subs = seq.sub_steps(k);
      r = seq.solve_step(k, [&](int sub, double angle) {
        if (progress)
          progress->update(k, step_title(k, seq.angle_deg(k)) + ", sub-step " + std::to_string(sub) + "/" +
                                  std::to_string(subs) + " (" + format_number(angle) + "°) done");
      });
    } catch (const StepDiverged& e) {
      report.status = "failed";
      report.stopped_at = k;
      report.message = e.what();
      write_file_atomic(dir / "report.json", report_text(report));
      result.stopped_at = k;
      result.message = e.what();
      return result;
    }
    io::write_obj(dir / step_file_name(k), step_obj(mesh, r.X, k, r.angle_deg));
    frames.push_back(r.X);
    angles.push_back(r.angle_deg);
    io::write_fold(dir / "folded.fold", folded_document(mesh, frames, angles));
    report.steps.push_back(step_record(r, seq.lines()));
    report.seconds_total += wall.seconds();
    if (k == seq.last_step()) report.status = "complete";
    write_file_atomic(dir / "report.json", report_text(report));
    state.step = k;
    state.motions = seq.unit_motions();
    state.previous_motions = seq.previous_unit_motions();
    state.drive_offsets = seq.drive_offsets();
    state.previous_drive_offsets = seq.previous_drive_offsets();
    write_file_atomic(dir / "state.json", state_text(state));
    result.last_complete_step = k;
    if (progress && k < seq.last_step()) progress->update(k + 1, step_title(k, r.angle_deg));
  }
  if (first > seq.last_step() && report.status != "complete") {
    // Resumed after the last step's state but before its report said so.
    report.status = "complete";
    write_file_atomic(dir / "report.json", report_text(report));
  }
  if (progress)
    progress->finish(first > seq.last_step() ? "already complete"
                                             : step_title(seq.last_step(), seq.angle_deg(seq.last_step())));
  result.complete = true;
  result.outcome = outcome(report, seq, o.fold);
  return result;
}

}  // namespace cf::fold
