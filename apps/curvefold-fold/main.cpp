// curvefold-fold MESH.fold -o DIR: folds a meshed crease pattern step by step
// (PriMo with the crease angles as hard constraints) and writes one OBJ per
// step, report.json and folded.fold. Exit 0 when every step was solved, 1 when
// a step diverged (the steps before it stay), 2 on bad input or options.

#include <string>

#include "common/app_main.h"
#include "common/option_checks.h"
#include "fold/fold_run.h"

int main(int argc, char** argv) {
  CLI::App app{"Fold a mesh.fold from curvefold-mesh step by step; one OBJ per step."};
  cf::fold::FoldRunOptions run;
  cf::fold::FoldOptions& o = run.fold;
  std::string input, dir;
  using namespace cf::app;
  app.add_option("MESH", input, "mesh.fold written by curvefold-mesh")
      ->required()
      ->check(existing_file());
  app.add_option("-o,--output", dir, "output folder (created if missing)")
      ->required()
      ->check(output_folder());
  app.add_option("--step", o.step_deg, "crease angle added per step, degrees")
      ->capture_default_str()
      ->check(number_in_open_closed(0, 180, "degrees"));
  app.add_option("--max-angle", o.max_angle_deg, "no crease folds beyond this, degrees")
      ->capture_default_str()
      ->check(number_in_open_closed(0, 180, "degrees"));
  app.add_option("--prism-half-height,--prism-height", o.prism_half_height,
                 "prism half-height, mm (0: half the mean edge length)")
      ->capture_default_str()
      ->check(non_negative("mm"));
  app.add_option("--stretch-weight", o.stretch_weight,
                 "weight of the stretch term (the bend term has 1)")
      ->capture_default_str()
      ->check(positive());
  app.add_option("--iterations", o.max_iterations, "solver iterations per step at most")
      ->capture_default_str()
      ->check(integer_in(1, 100000));
  app.add_option(
         "--tolerance", o.tolerance,
         "a step stops when an iteration gains less than this fraction of its starting energy")
      ->capture_default_str()
      ->check(positive());
  app.add_option(
         "--max-strain", o.max_strain,
         "a step whose largest edge strain exceeds this has diverged (edges shorter than the mean "
         "measured against the mean length)")
      ->capture_default_str()
      ->check(positive());
  app.add_option("--threads", o.threads, "solver threads (outputs do not depend on it)")
      ->capture_default_str()
      ->check(integer_in(1, 1024));
  app.add_flag("--resume", run.resume, "continue from the last finished step in the output folder");
  app.add_option("--stop-after", run.stop_after,
                 "stop after this step (fold in slices; --resume continues)")
      ->check(integer_in(-1, 1000000000));
  return run_app("curvefold-fold", app, argc, argv, [&] {
    run.input = input;
    run.output_dir = dir;
    const cf::fold::FoldRunResult r = cf::fold::fold_to_directory(run);
    if (r.stopped_early) {
      say("curvefold-fold", "stopped after step " + std::to_string(r.last_complete_step) +
                                " as asked; --resume continues");
      return 0;
    }
    if (!r.complete)
      throw RunFailed(input + ": " + r.message + " (steps 0-" +
                      std::to_string(r.last_complete_step) + " kept in " + dir + ")");
    return 0;
  });
}
