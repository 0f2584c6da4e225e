// End to end on drawn patterns: curvefold-mesh then curvefold-fold with
// default options, 0° to 90°, as a user runs them. The bar for these
// patterns: at the last step, at most 1% strain on any edge, and the driving
// line within 5° of its schedule on average; on our curved pleat also every
// step converged. Published patterns are read from the shared corpus
// (skipped with a message where it is absent), ours from patterns/.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "drawn_fold.h"
#include "test_dir.h"
#include "util/atomic_file.h"

namespace {

namespace fs = std::filesystem;

const fs::path kBin(CF_BIN_DIR);

struct Drawn {
  const char* path;  // under the corpus folder, or "patterns/..." in the source tree
  bool corpus;
  // Every step stops on its tolerance within the default iteration budget.
  bool every_step_converges = false;
};

// Test listings name the file, not the struct's bytes.
void PrintTo(const Drawn& d, std::ostream* os) { *os << d.path; }

class DrawnPattern : public ::testing::TestWithParam<Drawn> {};

TEST_P(DrawnPattern, FoldsTo90DegreesWithinOnePercentStrain) {
  const Drawn d = GetParam();
  const fs::path svg = d.corpus ? fs::path(CF_CORPUS_DIR) / d.path : fs::path(CF_SOURCE_DIR) / d.path;
  if (!fs::exists(svg)) GTEST_SKIP() << svg << " is absent (the shared corpus is not here)";
  for (const char* tool : {"curvefold-mesh", "curvefold-fold"})
    if (!fs::exists(kBin / tool)) GTEST_SKIP() << tool << " is not built";
  const fs::path dir = cf::test::test_path(svg.stem().string());
  fs::create_directories(dir);
  const cf::test::DrawnFold run = cf::test::mesh_and_fold(svg, dir, "", "");
  ASSERT_EQ(run.mesh.status, 0) << run.mesh.err;
  ASSERT_EQ(run.fold.status, 0) << run.fold.err;
  const nlohmann::json r = nlohmann::json::parse(cf::read_file(dir / "out" / "report.json"));
  EXPECT_EQ(r["status"], "complete");
  ASSERT_EQ(r["steps"].size(), 91u);
  if (d.every_step_converges)
    for (const auto& step : r["steps"])
      EXPECT_TRUE(step["converged"].get<bool>())
          << "step " << step["step"] << ": " << step["iterations"] << " iterations";
  const nlohmann::json& last = r["steps"].back();
  EXPECT_EQ(last["angle_deg"], 90);
  EXPECT_LE(last["strain"]["max"].get<double>(), 0.01);
  // The driving line follows its schedule on average; the others settle
  // where the sheet lets them (their lag is reported, not bounded here).
  std::string driving;
  for (const auto& l : r["model"]["lines"])
    if (l["driving"].get<bool>()) driving = l["id"];
  ASSERT_FALSE(driving.empty());
  for (const auto& l : last["lines"])
    if (l["id"] == driving)
      EXPECT_NEAR(std::abs(l["mean_deg"].get<double>()), std::abs(l["scheduled_deg"].get<double>()), 5) << driving;
  // It really folded: some vertex stands well off the sheet's plane.
  double lift = 0;
  const nlohmann::json doc = nlohmann::json::parse(cf::read_file(dir / "out" / "folded.fold"));
  for (const auto& v : doc["file_frames"].back()["vertices_coords"])
    lift = std::max(lift, std::abs(v[2].get<double>()));
  EXPECT_GT(lift, 10);
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Patterns, DrawnPattern,
                         ::testing::Values(Drawn{"origami-simulator/curved/wavy_pleats.svg", true},
                                           Drawn{"origami-simulator/curved/curvedPleatSimple.svg", true},
                                           Drawn{"patterns/curved-pleat.svg", false, true}),
                         [](const ::testing::TestParamInfo<Drawn>& p) {
                           std::string n = fs::path(p.param.path).stem().string();
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
