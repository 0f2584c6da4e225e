// curvefold-diff A B: compares two outputs (OBJ, FOLD, report.json, EXR, or
// folders of them) within tolerances. Exit 0 when equal, 1 when different, 2 on bad input.

#include <CLI/CLI.hpp>
#include <cstdio>

#include "io/output_diff.h"
#include "util/error.h"

int main(int argc, char** argv) {
  CLI::App app{
      "Compare two curvefold outputs (OBJ, FOLD, report.json, EXR, or folders of them) within "
      "tolerances."};
  std::string a, b;
  cf::io::DiffOptions options;
  app.add_option("A", a, "first output (the golden)")->required();
  app.add_option("B", b, "second output")->required();
  app.add_option("--tolerance", options.tolerance,
                 "largest allowed vertex distance (mm, or relative)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--relative", options.relative,
               "tolerance relative to the first file's bounding-box diagonal");
  app.add_option("--report-tolerance", options.report_rel_tolerance,
                 "report.json: largest relative difference of a figure")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--report-abs-tolerance", options.report_abs_tolerance,
                 "report.json: a figure may also differ by this much")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--pixel-tolerance", options.pixel_tolerance,
                 "EXR: largest difference of a channel value")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--rmse-tolerance", options.pixel_rmse_tolerance, "EXR: largest RMSE of a channel")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : cf::kExitBadInput;
  }
  try {
    const auto r = cf::io::diff_outputs(a, b, options);
    for (const auto& f : r.findings) std::printf("%s\n", f.c_str());
    std::printf("%s\n", cf::io::diff_summary(r).c_str());
    return r.equal ? 0 : 1;
  } catch (const cf::Error& e) {
    std::fprintf(stderr, "curvefold-diff: %s\n", e.what());
    return cf::kExitBadInput;
  }
}
