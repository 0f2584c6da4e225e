// A step reported converged is converged as a whole: its driving lines'
// means are within 0.01° of the schedule (the top README's promise for
// --drive-hold mean). Before, report.json's `converged` was only the last
// solver call's flag: on the FOLD quarter circle below, step 2 (6°) used 50 of
// its 60 iterations on the predicted solve, its one hold round converged on
// the rest, and the step was reported converged with its mean at 6.0142°.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "quarter_circle_fold.h"

namespace cf::fold {
namespace {

TEST(FoldConverged, EveryStepReportedConvergedHasItsDrivingMeanWithinAHundredthOfADegree) {
  const cf::test::QuarterCircleRun run = cf::test::fold_quarter_circle(" --max-angle 12 --step 3");
  if (!run.skip.empty()) GTEST_SKIP() << run.skip;
  ASSERT_TRUE(run.failure.empty()) << run.failure;
  const nlohmann::json& r = run.report;
  const nlohmann::json& lines = r["model"]["lines"];
  ASSERT_EQ(lines.size(), 1u) << lines.dump();
  ASSERT_TRUE(lines[0]["driving"].get<bool>());
  int converged = 0;
  for (const nlohmann::json& s : r["steps"]) {
    const nlohmann::json& l = s["lines"][0];
    const double off = std::abs(l["mean_deg"].get<double>() - l["scheduled_deg"].get<double>());
    std::printf("step %d: %s, %d iterations, mean %.4f° of %.4f°\n", s["step"].get<int>(),
                s["converged"].get<bool>() ? "converged" : "not converged", s["iterations"].get<int>(),
                l["mean_deg"].get<double>(), l["scheduled_deg"].get<double>());
    if (!s["converged"].get<bool>()) continue;
    ++converged;
    EXPECT_FALSE(l["hold_backed_off"].get<bool>()) << "step " << s["step"];
    EXPECT_LE(off, 0.01) << "step " << s["step"];
  }
  // Not vacuous: besides the flat step 0, steps 3 and 4 converge (measured).
  EXPECT_GE(converged, 3);
}

}  // namespace
}  // namespace cf::fold
