// Steps solved as sub-steps (--sub-step, default 1°): a sub-step is a whole
// step of its own, so a fold by 3° steps is a fold by 1° steps with only
// every third step written, bit for bit, and a 5° fold that solved whole
// ends every step at the iteration cap converges each of them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "fold/step_files.h"
#include "quarter_circle_fold.h"
#include "test_dir.h"
#include "tool_run.h"
#include "util/atomic_file.h"

namespace cf::fold {
namespace {

namespace fs = std::filesystem;

class FoldSubStep : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* tool : {"curvefold-mesh", "curvefold-fold"})
      if (!fs::exists(fs::path(CF_BIN_DIR) / tool)) GTEST_SKIP() << tool << " is not built";
    m_dir = cf::test::test_dir();
    write_file_atomic(m_dir / "quarter.fold", cf::test::quarter_circle_fold(20));
    const ToolRun mesh = run_tool((fs::path(CF_BIN_DIR) / "curvefold-mesh").string() + " " +
                                      (m_dir / "quarter.fold").string() + " -o " + (m_dir / "mesh.fold").string(),
                                  m_dir / "mesh.log");
    ASSERT_EQ(mesh.status, 0) << mesh.err;
  }

  // Folds the quarter circle into m_dir/out with args; returns the exit status.
  int fold(const std::string& out, const std::string& args) {
    const ToolRun r = run_tool((fs::path(CF_BIN_DIR) / "curvefold-fold").string() + " " +
                                   (m_dir / "mesh.fold").string() + " -o " + (m_dir / out).string() + args,
                               m_dir / (out + ".log"));
    m_err = r.err;
    return r.status;
  }
  nlohmann::json report(const std::string& out) {
    return nlohmann::json::parse(read_file(m_dir / out / "report.json"));
  }
  // The geometry of a step file: its vertex and face lines (the header names the step and its angle).
  std::string geometry(const std::string& out, int step) {
    std::istringstream in(read_file(m_dir / out / step_file_name(step)));
    std::string line, kept;
    while (std::getline(in, line))
      if (line.rfind("v ", 0) == 0 || line.rfind("f ", 0) == 0) kept += line + "\n";
    return kept;
  }

  fs::path m_dir;
  std::string m_err;
};

// Exact equality needs every rule that looks back a step (the predictor's
// last two motions, the offsets' extrapolation, the strain bar's rate, the
// lag's and the catch-up's advance) to look back a sub-step, and the
// sub-steps' angles to be the 1° fold's own (multiples of the sub-step, a
// step's shorter end included: 3°, 6°, 7°).
TEST_F(FoldSubStep, AThreeDegreeFoldIsEveryThirdStepOfAOneDegreeFoldBitForBit) {
  ASSERT_EQ(fold("one", " --step 1 --max-angle 7"), 0) << m_err;
  ASSERT_EQ(fold("three", " --step 3 --max-angle 7"), 0) << m_err;
  const nlohmann::json one = report("one"), three = report("three");
  ASSERT_EQ(one["steps"].size(), 8u);
  ASSERT_EQ(three["steps"].size(), 4u);
  const int ends[] = {0, 3, 6, 7};
  for (int k = 1; k <= 3; ++k) {
    const int end = ends[k];
    EXPECT_EQ(geometry("three", k), geometry("one", end)) << "step " << k << " against step " << end;
    const nlohmann::json& s = three["steps"][static_cast<size_t>(k)];
    EXPECT_EQ(s["angle_deg"].get<double>(), one["steps"][static_cast<size_t>(end)]["angle_deg"].get<double>());
    EXPECT_EQ(s.value("sub_steps", 1), end - ends[k - 1]) << "step " << k;  // written only when more than 1
    // The counts are the sub-steps' sums, converged all of them.
    int iterations = 0, factorizations = 0;
    bool converged = true;
    for (int j = ends[k - 1] + 1; j <= end; ++j) {
      const nlohmann::json& t = one["steps"][static_cast<size_t>(j)];
      iterations += t["iterations"].get<int>();
      factorizations += t["factorizations"].get<int>();
      converged = converged && t["converged"].get<bool>();
    }
    EXPECT_EQ(s["iterations"].get<int>(), iterations) << "step " << k;
    EXPECT_EQ(s["factorizations"].get<int>(), factorizations) << "step " << k;
    EXPECT_EQ(s["converged"].get<bool>(), converged) << "step " << k;
  }
  // A whole step (a sub-step of --step or more) writes no sub_steps and solves another path.
  ASSERT_EQ(fold("whole", " --step 3 --max-angle 7 --sub-step 3"), 0) << m_err;
  EXPECT_FALSE(report("whole")["steps"][1].contains("sub_steps"));
  EXPECT_FALSE(report("whole")["options"].contains("sub_step_deg"));
  EXPECT_EQ(report("three")["options"]["sub_step_deg"].get<double>(), 1.0);
  EXPECT_NE(geometry("whole", 1), geometry("three", 1));
}

// Solved whole from step 1's continuation twin (step 1 leaves the flat
// sheet, with no motion to predict from), 5° steps converge on this quarter
// circle to 15°, as 1° sub-steps do, at the same rest. Measured: whole 44,
// 16, 14 iterations, energy 0.000653 / 0.002653 / 0.006047; in sub-steps
// 53, 32, 37, energy 0.000651 / 0.002654 / 0.006059. (Before, step 1 was
// "predicted" from the flat step 0, the start itself, without the twin:
// whole steps stopped at 60 iterations unconverged, energy 0.0131 at 15°.)
TEST_F(FoldSubStep, FiveDegreeStepsConvergeWholeAndInOneDegreeSubStepsAtTheSameRest) {
  ASSERT_EQ(fold("whole", " --step 5 --max-angle 15 --sub-step 5"), 0) << m_err;
  ASSERT_EQ(fold("sub", " --step 5 --max-angle 15"), 0) << m_err;
  const nlohmann::json whole = report("whole"), sub = report("sub");
  ASSERT_EQ(whole["steps"].size(), 4u);
  ASSERT_EQ(sub["steps"].size(), 4u);
  const auto energy = [](const nlohmann::json& s) {
    return s["energy"]["edge"].get<double>() + s["energy"]["face"].get<double>();
  };
  for (size_t k = 1; k <= 3; ++k) {
    const nlohmann::json &w = whole["steps"][k], &s = sub["steps"][k];
    std::printf("step %zu: whole %s, %d iterations, E %.4g; sub-steps %s, %d iterations, E %.4g\n", k,
                w["converged"].get<bool>() ? "converged" : "not converged", w["iterations"].get<int>(), energy(w),
                s["converged"].get<bool>() ? "converged" : "not converged", s["iterations"].get<int>(), energy(s));
    EXPECT_TRUE(w["converged"].get<bool>()) << "step " << k;
    EXPECT_TRUE(s["converged"].get<bool>()) << "step " << k;
    EXPECT_EQ(s["sub_steps"].get<int>(), 5) << "step " << k;
    for (const nlohmann::json* f : {&w, &s}) {
      const nlohmann::json& l = (*f)["lines"][0];
      EXPECT_LE(std::abs(l["mean_deg"].get<double>() - l["scheduled_deg"].get<double>()), 0.01) << "step " << k;
    }
    // Both at rest: the same energy within 1%.
    EXPECT_NEAR(energy(s), energy(w), 0.01 * energy(w)) << "step " << k;
  }
}

// --resume starts from a reported step; state.json holds its last two
// sub-steps, so the sliced fold is the whole one.
TEST_F(FoldSubStep, AFoldInSlicesResumesFromAStepAsIfNeverStopped) {
  ASSERT_EQ(fold("whole", " --step 3 --max-angle 7"), 0) << m_err;
  ASSERT_EQ(fold("sliced", " --step 3 --max-angle 7 --stop-after 1"), 0) << m_err;
  ASSERT_FALSE(fs::exists(m_dir / "sliced" / step_file_name(2)));
  ASSERT_EQ(fold("sliced", " --step 3 --max-angle 7 --resume"), 0) << m_err;
  for (int k = 0; k <= 3; ++k)
    EXPECT_EQ(read_file(m_dir / "sliced" / step_file_name(k)), read_file(m_dir / "whole" / step_file_name(k)))
        << "step " << k;
  EXPECT_EQ(read_file(m_dir / "sliced" / "state.json"), read_file(m_dir / "whole" / "state.json"));
  // Another sub-step is another fold: resuming with it is refused.
  ASSERT_EQ(fold("sliced2", " --step 3 --max-angle 7 --stop-after 1"), 0) << m_err;
  EXPECT_EQ(fold("sliced2", " --step 3 --max-angle 7 --resume --sub-step 0.5"), 2);
  EXPECT_NE(m_err.find("different options"), std::string::npos) << m_err;
}

}  // namespace
}  // namespace cf::fold
