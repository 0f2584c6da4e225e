// The lines curvefold-fold ends with: a fold's outcome in words, from the
// figures of report.json, so a bad fold does not end silently on "100%".
#include "fold/fold_outcome.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "fold_test_meshes.h"
#include "io/fold_document.h"
#include "test_dir.h"
#include "tool_run.h"
#include "util/atomic_file.h"

namespace cf::fold {
namespace {

namespace fs = std::filesystem;

CreaseLine line(const std::string& id) {
  CreaseLine l;
  l.id = id;
  return l;
}

LineFigures figures(double scheduled, double mean) {
  LineFigures f;
  f.scheduled_deg = scheduled;
  f.mean_deg = f.min_deg = f.max_deg = mean;
  return f;
}

StepRecord step(int k, double strain_max, bool converged, std::vector<LineFigures> lines) {
  StepRecord r;
  r.step = k;
  r.angle_deg = 30.0 * k;
  r.strain_max = strain_max;
  r.strain_mean = strain_max / 20;
  r.vertex_error_percent = 100 * strain_max / 20;
  r.converged = converged;
  r.lines = std::move(lines);
  return r;
}

bool has(const std::vector<std::string>& out, const std::string& part) {
  for (const auto& s : out)
    if (s.find(part) != std::string::npos) return true;
  return false;
}

std::string joined(const std::vector<std::string>& out) {
  std::string s;
  for (const auto& l : out) s += l + "\n";
  return s;
}

TEST(FoldOutcome, NamesTheStrainBarTheLaggingAndTheWrongWayLines) {
  // Driving "on" on schedule, driving "lag" 30° behind and held back for
  // stretch, driving "stiff" 20° behind with its hinges aiming 85° past it;
  // spring "flip" the wrong way, spring "slow" 10° off; strain over 1% from
  // step 2; steps 1 and 2 unconverged.
  FoldReport report;
  const auto flat = std::vector<LineFigures>(5, figures(0, 0));
  report.steps = {step(0, 0, true, flat),
                  step(1, 0.004, false,
                       {figures(30, 30), figures(-30, -25), figures(30, 25), figures(15, 10), figures(-15, -12)}),
                  step(2, 0.013, false,
                       {figures(60, 60), figures(-60, -40), figures(60, 45), figures(30, -4), figures(-30, -22)}),
                  step(3, 0.021, true,
                       {figures(90, 90), figures(-90, -60), figures(90, 70), figures(45, -6), figures(-45, -35)})};
  report.steps.back().lines[1].hold_backed_off = true;
  report.steps.back().lines[2].hold_offset_deg = 85;
  const std::vector<CreaseLine> lines = {line("on"), line("lag"), line("stiff"), line("flip"), line("slow")};
  const std::vector<std::string> out = fold_outcome_lines(report, lines, {true, true, true, false, false});
  ASSERT_EQ(out.size(), 5u) << joined(out);
  EXPECT_EQ(out[0],
            "step 3 (90°): strain max 2.1%, mean 0.105% (paper: under 1% and 0.05%), average vertex error 0.105%; "
            "over the bar since step 2 (60°): the paper stretches");
  EXPECT_EQ(out[1],
            "3 driving line(s): median 20.0° behind their schedule; 2 more than 5.0° behind (mean of scheduled): "
            "lag (-60.0° of -90.0°: held back, holding it would stretch the paper), stiff (70.0° of 90.0°: its "
            "hinges aim 85.0° past it (at most 90°) and the sheet resists)");
  EXPECT_EQ(out[2],
            "1 of 2 other crease line(s) more than 5.0° off their schedule (mean of scheduled): "
            "slow (-35.0° of -45.0°)");
  EXPECT_NE(out[3].find("1 crease line(s) folded the wrong way"), std::string::npos) << out[3];
  EXPECT_NE(out[3].find("flip (-6.0° of 45.0°)"), std::string::npos) << out[3];
  EXPECT_EQ(out[4],
            "2 of 3 steps stopped at the iteration cap unconverged (1-2): their figures are where the "
            "solve stopped");
}

TEST(FoldOutcome, AGoodFoldSaysSoAndAnEmptyReportSaysNothing) {
  FoldReport report;
  report.steps = {step(0, 0, true, {figures(0, 0)}), step(1, 0.0002, true, {figures(-30, -30.01)})};
  const std::vector<std::string> out = fold_outcome_lines(report, {line("m")}, {true});
  ASSERT_EQ(out.size(), 4u) << joined(out);
  EXPECT_EQ(out[0].find("over the bar"), std::string::npos) << out[0];
  EXPECT_EQ(out[1], "1 driving line(s): median 0.0° behind their schedule, most m 0.0°");
  EXPECT_EQ(out[2], "no crease line folded the wrong way");
  EXPECT_EQ(out[3], "every step converged");
  EXPECT_TRUE(fold_outcome_lines(FoldReport{}, {line("m")}, {true}).empty());
  // A target beyond --max-angle is named.
  OutcomeBars capped;
  capped.max_angle_deg = 90;
  CreaseLine steep = line("m");
  steep.target_deg = -100;
  EXPECT_TRUE(
      has(fold_outcome_lines(report, {steep}, {true}, capped),
          "every crease line's target(s) up to 100° pass --max-angle 90°, where the fold ends (a larger one "
          "folds further)"));
  EXPECT_TRUE(has(fold_outcome_lines(report, {steep, line("v")}, {true, false}, capped),
                  "1 crease line(s)' target(s) up to 100° pass --max-angle 90°, where the fold ends (a larger one "
                  "folds further): m"));
  EXPECT_EQ(fold_outcome_lines(report, {line("m")}, {true}, capped).size(), 4u);
  // A stricter bar judges the same step over it.
  OutcomeBars strict;
  strict.strain_max = 1e-4;
  EXPECT_TRUE(has(fold_outcome_lines(report, {line("m")}, {true}, strict), "over the bar since step 1 (30°)"));
}

TEST(FoldOutcome, TheToolEndsWithTheLastStepsFiguresInWords) {
  const fs::path tool = fs::path(CF_BIN_DIR) / "curvefold-fold";
  if (!fs::exists(tool)) GTEST_SKIP() << tool << " is not built";
  const fs::path dir = cf::test::test_dir();
  io::write_fold(dir / "arc.fold", testing::arc_crease_sheet(6, 16, 60, 140, 90, {{2, 'V'}, {4, 'M'}}, 90));
  const ToolRun r = run_tool(tool.string() + " " + (dir / "arc.fold").string() + " -o " + (dir / "out").string() +
                                 " --max-angle 6 --step 3",
                             dir / "stderr.txt");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json last = nlohmann::json::parse(read_file(dir / "out" / "report.json"))["steps"].back();
  char strain[64];
  std::snprintf(strain, sizeof strain, "curvefold-fold: step 2 (6°): strain max %.3g%%",
                100 * last["strain"]["max"].get<double>());
  EXPECT_NE(r.err.find(strain), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("curvefold-fold: no crease line folded the wrong way"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("driving line(s): median"), std::string::npos) << r.err;
  // The outcome comes after the progress's last line.
  EXPECT_GT(r.err.rfind("curvefold-fold: "), r.err.rfind("fold: 3/3")) << r.err;
}

}  // namespace
}  // namespace cf::fold
