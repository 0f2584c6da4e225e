// curvefold-bench-fold [--steps N] [--big-steps N] [--only-faces N] [--trace]:
// folds a curved pleat (two concentric arcs, valley and mountain) meshed to
// about 2.5k, 10k and 40k triangles from 0° toward 90° and reports, per
// size, ms per 1° step, iterations and numeric factorisations per step, and
// the mean time of one numeric factorisation of the same system measured in
// the same run (the baseline: a step costs step_over_factorization
// factorisations' worth of time). The 40k sheet folds only the first --big-steps steps (default 10) to
// keep the benchmark near ten minutes on two cores. Last line: JSON.
// --only-faces N folds only the size whose target is N (2500, 10000 or 40000)
// and prints no summary or JSON; --trace prints each solve (FoldOptions::trace,
// as curvefold-fold --trace) to stderr, each line headed by the step.
// Options are checked before any work (--help lists them); a bad one is a
// line on stderr and exit 2.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/app_main.h"
#include "common/option_checks.h"
#include "fold/fold_sequence.h"
#include "fold_test_meshes.h"
#include "util/number_format.h"
#include "util/timer.h"

namespace {

using namespace cf::fold;

struct Figures {
  int faces = 0, steps = 0;
  double ms_per_step = 0, iterations_per_step = 0, factorizations_per_step = 0, ms_per_factorization = 0;
  double final_strain_max = 0, final_error_mean = 0;
};

Figures fold(int target_faces, int steps, bool trace) {
  const double r_in = 60, r_out = 180, span = 120;
  const auto [nr, na] = testing::arc_grid_for(target_faces, r_in, r_out, span);
  const FoldMesh mesh = fold_mesh_from_document(
      testing::arc_crease_sheet(nr, na, r_in, r_out, span, {{nr / 3, 'V'}, {2 * nr / 3, 'M'}}, 90), "pleat");
  FoldOptions options;
  int step = 0;
  if (trace)
    options.trace = [&](const std::string& line) {
      std::fprintf(stderr, "[%d faces step %d] %s\n", target_faces, step, line.c_str());
    };
  FoldSequence seq(mesh, options);
  Figures f;
  f.faces = static_cast<int>(mesh.F.rows());
  f.steps = std::min(steps, seq.last_step());
  seq.solve_step(0);
  double seconds = 0, fact_s = 0;
  long iterations = 0, facts = 0;
  for (int k = 1; k <= f.steps; ++k) {
    step = k;
    const StepResult r = seq.solve_step(k);
    seconds += r.seconds;
    iterations += r.iterations;
    facts += r.factorizations;
    fact_s += r.factorization_seconds;
    f.final_strain_max = r.figures.strain_max;
    f.final_error_mean = r.figures.crease_error_mean_deg;
  }
  f.ms_per_step = 1e3 * seconds / f.steps;
  f.iterations_per_step = static_cast<double>(iterations) / f.steps;
  f.factorizations_per_step = static_cast<double>(facts) / f.steps;
  f.ms_per_factorization = facts ? 1e3 * fact_s / static_cast<double>(facts) : 0;
  std::printf(
      "%6d faces  %3d steps  %9.1f ms/step  %5.1f iterations/step  %4.2f factorisations/step  "
      "%7.2f ms/factorisation  step = %5.1f factorisations  last step: strain max %.2g, "
      "crease error mean %.2g deg\n",
      f.faces, f.steps, f.ms_per_step, f.iterations_per_step, f.factorizations_per_step, f.ms_per_factorization,
      f.ms_per_step / f.ms_per_factorization, f.final_strain_max, f.final_error_mean);
  std::fflush(stdout);
  return f;
}

// The whole benchmark: exit status 0.
int fold_bench(int steps, int big_steps, int only_faces, bool trace) {
  std::printf("fold benchmark: curved pleat, default options (1 deg steps)\n");
  if (only_faces) {
    fold(only_faces, only_faces >= 40000 ? big_steps : steps, trace);
    return 0;
  }
  const Figures small = fold(2500, steps, trace), mid = fold(10000, steps, trace),
                big = fold(40000, big_steps, trace);
  // Growth of the time per step with size, least squares over the three sizes.
  const double xs[3] = {std::log(small.faces), std::log(mid.faces), std::log(big.faces)};
  const double ys[3] = {std::log(small.ms_per_step), std::log(mid.ms_per_step), std::log(big.ms_per_step)};
  const double mx = (xs[0] + xs[1] + xs[2]) / 3, my = (ys[0] + ys[1] + ys[2]) / 3;
  double sxy = 0, sxx = 0;
  for (int i = 0; i < 3; ++i) {
    sxy += (xs[i] - mx) * (ys[i] - my);
    sxx += (xs[i] - mx) * (xs[i] - mx);
  }
  const double exponent = sxy / sxx;
  const Figures sizes[3] = {small, mid, big};
  double worst = 0;
  std::string runs;
  for (const Figures& f : sizes) {
    const double ratio = f.ms_per_step / f.ms_per_factorization;
    worst = std::max(worst, ratio);
    runs +=
        std::string(runs.empty() ? "" : ",") + "{\"faces\":" + std::to_string(f.faces) +
        ",\"steps\":" + std::to_string(f.steps) +
        ",\"ms_per_step\":" + cf::format_number(std::round(f.ms_per_step * 10) / 10) +
        ",\"iterations_per_step\":" + cf::format_number(std::round(f.iterations_per_step * 100) / 100) +
        ",\"factorizations_per_step\":" + cf::format_number(std::round(f.factorizations_per_step * 100) / 100) +
        ",\"step_over_factorization\":" + cf::format_number(std::round(ratio * 100) / 100) + "}";
  }
  std::printf("target: a 1 deg step within 1.5 numeric factorisations at every size, exponent <= 1.2: %s\n",
              worst <= 1.5 && exponent <= 1.2 ? "met" : "not met");
  std::printf("{\"bench\":\"fold\",\"max_step_over_factorization\":%s,\"scaling_exponent\":%s,\"runs\":[%s]}\n",
              cf::format_number(std::round(worst * 100) / 100).c_str(),
              cf::format_number(std::round(exponent * 100) / 100).c_str(), runs.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fold a curved pleat at about 2.5k, 10k and 40k triangles in 1 deg steps; the last line is JSON."};
  int steps = 90, big_steps = 10, only_faces = 0;
  bool trace = false;
  using cf::app::integer_in;
  app.add_option("--steps", steps, "steps folded at 2.5k and 10k triangles (the fold has 90)")
      ->capture_default_str()
      ->check(integer_in(1, 90));
  app.add_option("--big-steps", big_steps, "steps folded at 40k triangles")
      ->capture_default_str()
      ->check(integer_in(1, 90));
  app.add_option("--only-faces", only_faces,
                 "fold only the size whose target is this many triangles (2500, 10000 or 40000; from 40000 "
                 "--big-steps steps), with no summary or JSON")
      ->check(integer_in(100, 1000000));
  app.add_flag("--trace", trace,
               "print each solve on stderr, headed by size and step (as curvefold-fold --trace)");
  return cf::app::run_app("curvefold-bench-fold", app, argc, argv,
                          [&] { return fold_bench(steps, big_steps, only_faces, trace); });
}
