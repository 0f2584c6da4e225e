// curvefold-diff A B: compares two outputs (OBJ, FOLD, report.json, EXR, or
// folders of them) within tolerances. Exit 0 when equal, 1 when different, 2 on bad input.

#include <cstdio>

#include "common/app_main.h"
#include "common/option_checks.h"
#include "io/output_diff.h"

int main(int argc, char** argv) {
  CLI::App app{
      "Compare two curvefold outputs (OBJ, FOLD, report.json, EXR, or folders of them) within "
      "tolerances."};
  std::string a, b;
  cf::io::DiffOptions options;
  using cf::app::non_negative;
  app.add_option("A", a, "first output (the golden)")->required();
  app.add_option("B", b, "second output")->required();
  app.add_option("--tolerance", options.tolerance, "largest allowed vertex distance (mm, or relative)")
      ->capture_default_str()
      ->check(non_negative());
  app.add_flag("--relative", options.relative, "tolerance relative to the first file's bounding-box diagonal");
  app.add_option("--report-tolerance", options.report_rel_tolerance,
                 "report.json: largest relative difference of a figure")
      ->capture_default_str()
      ->check(non_negative());
  app.add_option("--report-abs-tolerance", options.report_abs_tolerance,
                 "report.json: a figure may also differ by this much")
      ->capture_default_str()
      ->check(non_negative());
  app.add_option("--ignore", options.ignored_keys,
                 "report.json: a key to leave out wherever it occurs (repeatable; e.g. iterations)")
      ->allow_extra_args(false);
  app.add_option("--pixel-tolerance", options.pixel_tolerance, "EXR: largest difference of a channel value")
      ->capture_default_str()
      ->check(non_negative());
  app.add_option("--rmse-tolerance", options.pixel_rmse_tolerance, "EXR: largest RMSE of a channel")
      ->capture_default_str()
      ->check(non_negative());
  // Exit 1 here means "different", a result rather than a failure.
  return cf::app::run_app("curvefold-diff", app, argc, argv, [&] {
    const auto r = cf::io::diff_outputs(a, b, options);
    for (const auto& f : r.findings) std::printf("%s\n", f.c_str());
    std::printf("%s\n", cf::io::diff_summary(r).c_str());
    return r.equal ? 0 : 1;
  });
}
