// A curved crease saved as FOLD (a chain of straight edges) folds as one
// curved line: --drive auto drives it, where read one line per edge only its
// longest edge drove and the rest were weak springs.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "quarter_circle_fold.h"

namespace cf::fold {
namespace {

TEST(FoldEdgeChainDrive, ACurveSavedAsFoldEdgesDrivesAsOneCurvedLine) {
  const cf::test::QuarterCircleRun run = cf::test::fold_quarter_circle(" --max-angle 6 --step 3");
  if (!run.skip.empty()) GTEST_SKIP() << run.skip;
  ASSERT_TRUE(run.failure.empty()) << run.failure;
  const nlohmann::json& r = run.report;
  const nlohmann::json& lines = r["model"]["lines"];
  ASSERT_EQ(lines.size(), 1u) << lines.dump();
  EXPECT_EQ(lines[0]["id"], "edges_vertices[6-25]");
  EXPECT_EQ(lines[0]["edges"].get<int>() >= 20, true);
  EXPECT_TRUE(lines[0]["driving"].get<bool>());
  EXPECT_NEAR(lines[0]["length_mm"].get<double>(), 2 * 20 * 40 * std::sin(std::numbers::pi / 80), 1e-6);
  // Driven, its mean follows the schedule (measured 6.014° of 6°: the step's
  // hold rounds ran out of budget, so it is reported unconverged,
  // FoldConverged), and every edge of it folds the valley way. As springs its
  // edges lagged.
  const nlohmann::json& last = r["steps"].back();
  ASSERT_EQ(last["angle_deg"], 6);
  EXPECT_NEAR(last["lines"][0]["mean_deg"].get<double>(), last["lines"][0]["scheduled_deg"].get<double>(), 0.05);
  EXPECT_GT(last["lines"][0]["min_deg"].get<double>(), 0);
}

}  // namespace
}  // namespace cf::fold
