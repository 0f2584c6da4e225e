// curvefold-diff A B: compares two outputs (OBJ, FOLD, or folders of them)
// within a tolerance. Exit 0 when equal, 1 when different, 2 on bad input.

#include <cstdio>

#include "common/app_main.h"
#include "common/option_checks.h"
#include "io/output_diff.h"
#include "util/number_format.h"

int main(int argc, char** argv) {
  CLI::App app{"Compare two curvefold outputs (OBJ, FOLD, or folders of them) within a tolerance."};
  std::string a, b;
  cf::io::DiffOptions options;
  app.add_option("A", a, "first output (the golden)")->required();
  app.add_option("B", b, "second output")->required();
  app.add_option("--tolerance", options.tolerance,
                 "largest allowed vertex distance (mm, or relative)")
      ->capture_default_str()
      ->check(cf::app::non_negative());
  app.add_flag("--relative", options.relative,
               "tolerance relative to the first file's bounding-box diagonal");
  // Exit 1 here means "different", a result rather than a failure.
  return cf::app::run_app("curvefold-diff", app, argc, argv, [&] {
    const auto r = cf::io::diff_outputs(a, b, options);
    for (const auto& f : r.findings) std::printf("%s\n", f.c_str());
    std::printf("%s: max vertex difference %s\n", r.equal ? "equal" : "different",
                cf::format_number(r.max_coordinate_diff).c_str());
    return r.equal ? 0 : 1;
  });
}
