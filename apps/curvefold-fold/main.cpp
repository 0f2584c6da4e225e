// curvefold-fold MESH.fold -o DIR: folds a meshed crease pattern step by step
// (PriMo; the driving creases follow the schedule, the others settle where the
// sheet lets them) and writes one OBJ per
// step, report.json and folded.fold. Exit 0 when every step was solved, 1 when
// a step diverged (the steps before it stay), 2 on bad input or options.

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <map>

#include "fold/fold_run.h"
#include "util/error.h"

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw cf::Error(what);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fold a mesh.fold from curvefold-mesh step by step; one OBJ per step."};
  cf::fold::FoldRunOptions run;
  cf::fold::FoldOptions& o = run.fold;
  std::string input, dir;
  app.add_option("MESH", input, "mesh.fold written by curvefold-mesh")->required();
  app.add_option("-o,--output", dir, "output folder (created if missing)")->required();
  std::string creases = "hinged", schedule;
  const std::map<std::string, cf::fold::CreaseModel> crease_models{
      {"rigid", cf::fold::CreaseModel::kRigid}, {"hinged", cf::fold::CreaseModel::kHinged}};
  const std::map<std::string, cf::fold::Schedule> schedules{
      {"same", cf::fold::Schedule::kSame}, {"proportional", cf::fold::Schedule::kProportional}};
  app.add_option(
         "--creases", creases,
         "hinged: driving creases follow the schedule, every other M/V crease is a spring toward "
         "it; "
         "rigid: every crease held at its schedule (defaults then --drive all --schedule same)")
      ->check(CLI::IsMember({"rigid", "hinged"}))
      ->capture_default_str();
  CLI::Option* drive_opt =
      app.add_option("--drive", o.drive,
                     "crease lines that drive: all, longest, or source ids separated by commas")
          ->capture_default_str();
  app.add_option("--schedule", schedule,
                 "same: every crease at the driving angle; proportional: at the same fraction of "
                 "its target "
                 "(default proportional, same with --creases rigid)")
      ->check(CLI::IsMember({"same", "proportional"}));
  app.add_option("--crease-weight", o.crease_weight,
                 "weight of a spring crease toward its scheduled angle (bending has 1)")
      ->capture_default_str();
  app.add_option(
         "--drive-weight", o.drive_weight,
         "hinged: > 0 holds driving creases by a hinge of this weight instead of rigid pairs")
      ->capture_default_str();
  app.add_option("--step", o.step_deg, "crease angle added per step, degrees")
      ->capture_default_str();
  app.add_option("--max-angle", o.max_angle_deg, "no crease folds beyond this, degrees")
      ->capture_default_str();
  app.add_option("--prism-half-height,--prism-height", o.prism_half_height,
                 "prism half-height, mm (0: half the mean edge length)")
      ->capture_default_str();
  CLI::Option* stretch_opt =
      app.add_option("--stretch-weight", o.stretch_weight,
                     "weight of the stretch term (the bend term has 1; default 1e4, 1000 with --creases rigid)");
  app.add_option("--iterations", o.max_iterations, "solver iterations per step at most")
      ->capture_default_str();
  app.add_option(
         "--tolerance", o.tolerance,
         "a step stops when an iteration gains less than this fraction of its starting energy")
      ->capture_default_str();
  app.add_option(
         "--max-strain", o.max_strain,
         "a step whose largest edge strain exceeds this has diverged (edges shorter than the mean "
         "measured against the mean length)")
      ->capture_default_str();
  app.add_option("--threads", o.threads, "solver threads (outputs do not depend on it)")
      ->capture_default_str();
  app.add_flag("--resume", run.resume, "continue from the last finished step in the output folder");
  app.add_option("--stop-after", run.stop_after,
                 "stop after this step (fold in slices; --resume continues)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : cf::kExitBadInput;
  }
  try {
    o.creases = crease_models.at(creases);
    const bool rigid = o.creases == cf::fold::CreaseModel::kRigid;
    if (rigid && drive_opt->count() == 0) o.drive = "all";
    if (rigid && stretch_opt->count() == 0) o.stretch_weight = cf::fold::kRigidStretchWeight;
    o.schedule = schedule.empty()
                     ? (rigid ? cf::fold::Schedule::kSame : cf::fold::Schedule::kProportional)
                     : schedules.at(schedule);
    require(!o.drive.empty(), "--drive: must be all, longest or crease line ids");
    require(std::isfinite(o.crease_weight) && o.crease_weight >= 0,
            "--crease-weight: must be >= 0");
    require(std::isfinite(o.step_deg) && o.step_deg > 0,
            "--step: must be a positive number of degrees");
    require(std::isfinite(o.max_angle_deg) && o.max_angle_deg > 0 && o.max_angle_deg <= 180,
            "--max-angle: must be in (0, 180] degrees");
    require(std::isfinite(o.prism_half_height) && o.prism_half_height >= 0,
            "--prism-half-height: must be >= 0 mm");
    require(std::isfinite(o.stretch_weight) && o.stretch_weight > 0,
            "--stretch-weight: must be positive");
    require(o.max_iterations >= 1, "--iterations: must be at least 1");
    require(std::isfinite(o.tolerance) && o.tolerance > 0, "--tolerance: must be positive");
    require(std::isfinite(o.max_strain) && o.max_strain > 0, "--max-strain: must be positive");
    require(o.threads >= 1, "--threads: must be at least 1");
    require(run.stop_after >= -1, "--stop-after: must be a step number");
    run.input = input;
    run.output_dir = dir;
    const cf::fold::FoldRunResult r = cf::fold::fold_to_directory(run);
    if (r.stopped_early) {
      std::fprintf(stderr, "curvefold-fold: stopped after step %d as asked; --resume continues\n",
                   r.last_complete_step);
      return 0;
    }
    if (!r.complete) {
      std::fprintf(stderr, "curvefold-fold: %s: %s (steps 0-%d kept in %s)\n", input.c_str(),
                   r.message.c_str(), r.last_complete_step, dir.c_str());
      return cf::kExitFailed;
    }
    return 0;
  } catch (const cf::Error& e) {
    std::fprintf(stderr, "curvefold-fold: %s\n", e.what());
    return cf::kExitBadInput;
  }
}
