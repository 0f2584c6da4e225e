// curvefold-fold MESH.fold -o DIR: folds a meshed crease pattern step by step
// (PriMo, driving creases on their schedule, the others settling) and writes one OBJ per
// step, report.json and folded.fold. Exit 0 when every step was solved, 1 when
// a step diverged (the steps before it stay), 2 on bad input or options.

#include <iostream>
#include <map>
#include <string>

#include "common/app_main.h"
#include "common/option_checks.h"
#include "fold/fold_run.h"
#include "util/error.h"

int main(int argc, char** argv) {
  CLI::App app{"Fold a mesh.fold from curvefold-mesh step by step; one OBJ per step."};
  cf::fold::FoldRunOptions run;
  cf::fold::FoldOptions& o = run.fold;
  std::string input, dir;
  using namespace cf::app;
  app.add_option("MESH", input, "mesh.fold written by curvefold-mesh")->required()->check(existing_file());
  app.add_option("-o,--output", dir, "output folder (created if missing)")->required()->check(output_folder());
  std::string creases = "hinged", schedule, drive_hold = "mean";
  const std::map<std::string, cf::fold::CreaseModel> crease_models{{"rigid", cf::fold::CreaseModel::kRigid},
                                                                   {"hinged", cf::fold::CreaseModel::kHinged}};
  const std::map<std::string, cf::fold::Schedule> schedules{{"same", cf::fold::Schedule::kSame},
                                                            {"proportional", cf::fold::Schedule::kProportional}};
  app.add_option("--creases", creases,
                 "hinged: driving creases follow the schedule, every other M/V crease is a spring "
                 "toward it; rigid: every crease held at its schedule (defaults then --drive all "
                 "--schedule same)")
      ->check(CLI::IsMember({"rigid", "hinged"}))
      ->capture_default_str();
  CLI::Option* drive_opt =
      app.add_option("--drive", o.drive,
                     "crease lines that drive: auto (every curved line, the longest straight one, and the "
                     "longest line of every set of lines linked through vertices inside the sheet that has "
                     "neither), all, "
                     "longest, free (auto's lines, longest first, each unless it would give a drawn vertex "
                     "inside the sheet more driving creases than a rigid fold of it leaves free, its degree "
                     "minus 3; report.json says why per line), or source ids separated by commas")
          ->capture_default_str();
  app.add_option("--schedule", schedule,
                 "same: every crease at the driving angle; proportional: at the same fraction of "
                 "its target (default proportional, same with --creases rigid)")
      ->check(CLI::IsMember({"same", "proportional"}));
  app.add_option("--crease-weight", o.crease_weight,
                 "weight of a spring crease toward its scheduled angle (bending has 1)")
      ->capture_default_str()
      ->check(non_negative());
  app.add_option("--drive-weight", o.drive_weight,
                 "hinged: > 0 holds driving creases by a hinge of this weight instead of rigid pairs")
      ->capture_default_str()
      ->check(non_negative());
  app.add_option("--drive-hold", drive_hold,
                 "mean: each driving line's mean angle follows the schedule, its angle varies along it; "
                 "edge: every driving hinge aims at the schedule itself")
      ->check(CLI::IsMember({"mean", "edge"}))
      ->capture_default_str();
  app.add_option("--hold-strain", o.hold_strain,
                 "mean hold: a line whose offset raise added stretch with an edge beside it strained beyond this "
                 "keeps the offset of the last step, no raise that step (0: the hold pulls whatever the stretch)")
      ->capture_default_str()
      ->check(non_negative());
  app.add_option(
         "--hold-lag", o.hold_lag,
         "with --hold-strain: a line backed off for stretch aims no further than the mean it reached in "
         "the last step plus this step's advance, lower while its neighbourhood is still strained, and "
         "a line strained when a step starts starts it backed off (false: it keeps the last step's offset)")
      ->capture_default_str();
  app.add_option("--strain-bar", o.strain_bar,
                 "> 0: the back-off and the lag weigh a line's neighbourhood strain, projected to the schedule's "
                 "end at the rate it grew over the last two steps, against "
                 "this bar "
                 "(lag beyond 3/4 of it; a line more than a step behind its schedule lags on beyond 1/2 and "
                 "catches up below, its offset rising at most a step's advance a step); with --hold-strain > 0 "
                 "a line within a step of its schedule also lags where its neighbourhood passes --hold-strain, "
                 "and one behind is judged by the bar alone (--hold-strain 0: the bar alone); "
                 "0: the absolute --hold-strain rule")
      ->capture_default_str()
      ->check(non_negative());
  app.add_option("--step", o.step_deg, "crease angle added per step, degrees")
      ->capture_default_str()
      ->check(number_in_open_closed(0, 180, "degrees"));
  o.sub_step_deg = 1;
  app.add_option("--sub-step", o.sub_step_deg,
                 "each step is solved as sub-steps of at most this much driving angle, each a whole step "
                 "(predictor, hold, caps), and only the step is written; --step 5 then writes every fifth "
                 "step of --step 1, bit for bit (a value of --step or more: each step solved whole), degrees")
      ->capture_default_str()
      ->check(number_in_open_closed(0, 180, "degrees"));
  app.add_option("--max-angle", o.max_angle_deg, "no crease's schedule goes beyond this (the last step), degrees")
      ->capture_default_str()
      ->check(number_in_open_closed(0, 180, "degrees"));
  app.add_option("--edge-limit", o.edge_limit_deg,
                 "no crease edge folds beyond this, degrees (180: folded flat, paper's own limit)")
      ->capture_default_str()
      ->check(number_in_open_closed(0, 180, "degrees"));
  app.add_option("--prism-half-height,--prism-height", o.prism_half_height,
                 "prism half-height, mm (0: half the mean edge length)")
      ->capture_default_str()
      ->check(non_negative("mm"));
  CLI::Option* stretch_opt =
      app.add_option("--stretch-weight", o.stretch_weight,
                     "weight of the stretch term (the bend term has 1; default 3e4, 1000 with "
                     "--creases rigid)")
          ->check(positive());
  app.add_option("--continuation-stretch", o.continuation_stretch,
                 "hinged: each step is first solved with this stretch weight, then with --stretch-weight "
                 "(0: off)")
      ->capture_default_str()
      ->check(non_negative());
  app.add_option("--iterations", o.max_iterations, "solver iterations per step at most")
      ->capture_default_str()
      ->check(integer_in(1, 100000));
  app.add_option("--tolerance", o.tolerance,
                 "a step stops when a round of 2 iterations gains less than this fraction of the energy that "
                 "posing the step's angles on the last solution cost, or at the solver's energy floor")
      ->capture_default_str()
      ->check(positive());
  app.add_option("--max-strain", o.max_strain,
                 "a step whose largest edge strain exceeds this has diverged (edges shorter than the mean "
                 "measured against the mean length)")
      ->capture_default_str()
      ->check(positive());
  app.add_option("--threads", o.threads, "solver threads (outputs do not depend on it)")
      ->capture_default_str()
      ->check(integer_in(1, 1024));
  bool trace = false;
  app.add_flag("--trace", trace, "print every solver call of every step on stderr (where the iterations go)");
  app.add_flag("--resume", run.resume, "continue from the last finished step in the output folder");
  app.add_option("--stop-after", run.stop_after, "stop after this step (fold in slices; --resume continues)")
      ->check(integer_in(-1, 1000000000));
  return run_app("curvefold-fold", app, argc, argv, [&] {
    o.creases = crease_models.at(creases);
    o.drive_mean = drive_hold == "mean";
    if (trace) o.trace = [](const std::string& line) { std::cerr << "curvefold-fold: " << line << "\n"; };
    const bool rigid = o.creases == cf::fold::CreaseModel::kRigid;
    if (rigid && drive_opt->count() == 0) o.drive = "all";
    if (rigid && stretch_opt->count() == 0) o.stretch_weight = cf::fold::kRigidStretchWeight;
    o.schedule = schedule.empty() ? (rigid ? cf::fold::Schedule::kSame : cf::fold::Schedule::kProportional)
                                  : schedules.at(schedule);
    if (o.drive.empty()) throw cf::Error("--drive: must be auto, all, longest, free or crease line ids");
    run.input = input;
    run.output_dir = dir;
    const cf::fold::FoldRunResult r = cf::fold::fold_to_directory(run);
    for (const auto& line : r.outcome) say("curvefold-fold", line);
    if (r.stopped_early) {
      say("curvefold-fold",
          "stopped after step " + std::to_string(r.last_complete_step) + " as asked; --resume continues");
      return 0;
    }
    if (!r.complete)
      throw RunFailed(input + ": " + r.message + " (steps 0-" + std::to_string(r.last_complete_step) +
                      " kept in " + dir + ")");
    return 0;
  });
}
