// The modelled sheet's thickness (the prism half-height) comes from the
// sheet, not its triangles: a drawing meshed at two sizes folds as the same
// paper, and report.json says which half-height was used.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "fold/fold_mesh.h"
#include "fold/fold_sequence.h"
#include "fold/sheet_thickness.h"
#include "fold_test_meshes.h"
#include "test_dir.h"
#include "tool_run.h"
#include "util/atomic_file.h"

namespace cf::fold {
namespace {

namespace fs = std::filesystem;

TEST(SheetThickness, TheDefaultIsTheSameForACoarseAndAFineMeshOfOneSheet) {
  // 120 x 80 mm, one straight valley; 8 x 4 quads and 32 x 16.
  const FoldMesh coarse = fold_mesh_from_document(testing::straight_crease_sheet(8, 4, 120, 80, 'V', 90), "coarse");
  const FoldMesh fine = fold_mesh_from_document(testing::straight_crease_sheet(32, 16, 120, 80, 'V', 90), "fine");
  const double expected = std::hypot(120.0, 80.0) * kHalfHeightPerDiagonal;
  EXPECT_DOUBLE_EQ(sheet_diagonal(coarse.flat), std::hypot(120.0, 80.0));
  EXPECT_DOUBLE_EQ(sheet_diagonal(fine.flat), std::hypot(120.0, 80.0));
  const FoldOptions o;
  const FoldSequence a(coarse, o), b(fine, o);
  EXPECT_DOUBLE_EQ(a.prism_half_height(), expected);
  EXPECT_DOUBLE_EQ(b.prism_half_height(), expected);
  // The old default, half the mean edge, would have differed about fourfold between them.
  EXPECT_GT(testing::half_mean_edge(coarse) / testing::half_mean_edge(fine), 3.5);
}

TEST(SheetThickness, AGivenHalfHeightIsUsedAsItIs) {
  const FoldMesh m = fold_mesh_from_document(testing::straight_crease_sheet(8, 4, 120, 80, 'V', 90), "sheet");
  FoldOptions o;
  o.prism_half_height = 0.37;
  EXPECT_DOUBLE_EQ(FoldSequence(m, o).prism_half_height(), 0.37);
  EXPECT_DOUBLE_EQ(sheet_half_height(m.flat, 0.37), 0.37);
  EXPECT_DOUBLE_EQ(sheet_half_height(m.flat, 0), std::hypot(120.0, 80.0) * kHalfHeightPerDiagonal);
}

// End to end: patterns/curved-crease.svg meshed by curvefold-mesh at the default size
// and at --max-edge-scale 2, folded one 2° step: report.json records the
// same half-height for both (model.prism_half_height, model.sheet_diagonal), with
// options.prism_half_height 0, and different meshes under it.
TEST(SheetThickness, ReportJsonRecordsTheSameHalfHeightAtTwoEdgeScales) {
  const fs::path bin(CF_BIN_DIR);
  for (const char* tool : {"curvefold-mesh", "curvefold-fold"})
    if (!fs::exists(bin / tool)) GTEST_SKIP() << tool << " is not built";
  const fs::path svg = fs::path(CF_SOURCE_DIR) / "patterns" / "curved-crease.svg";
  const fs::path dir = cf::test::test_path("sheet_thickness");
  fs::create_directories(dir);
  nlohmann::json model[2];
  for (int k = 0; k < 2; ++k) {
    const std::string name = k ? "scale2" : "scale1";
    const fs::path mesh = dir / (name + ".fold");
    const ToolRun m = run_tool((bin / "curvefold-mesh").string() + " " + svg.string() + " -o " + mesh.string() +
                                   " --max-edge-scale " + (k ? "2" : "1"),
                               dir / (name + "_mesh.log"));
    ASSERT_EQ(m.status, 0) << m.err;
    const ToolRun f = run_tool((bin / "curvefold-fold").string() + " " + mesh.string() + " -o " +
                                   (dir / name).string() + " --step 2 --max-angle 2",
                               dir / (name + "_fold.log"));
    ASSERT_EQ(f.status, 0) << f.err;
    const nlohmann::json r = nlohmann::json::parse(read_file(dir / name / "report.json"));
    EXPECT_EQ(r["options"]["prism_half_height"].get<double>(), 0);
    model[k] = r["model"];
  }
  EXPECT_LT(model[1]["faces"].get<int>(), model[0]["faces"].get<int>());
  EXPECT_GT(model[0]["prism_half_height"].get<double>(), 0);
  EXPECT_EQ(model[0]["sheet_diagonal"].get<double>(), model[1]["sheet_diagonal"].get<double>());
  EXPECT_EQ(model[0]["prism_half_height"].get<double>(), model[1]["prism_half_height"].get<double>());
  EXPECT_DOUBLE_EQ(model[0]["prism_half_height"].get<double>(),
                   kHalfHeightPerDiagonal * model[0]["sheet_diagonal"].get<double>());
}

}  // namespace
}  // namespace cf::fold
