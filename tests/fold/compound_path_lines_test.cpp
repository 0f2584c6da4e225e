// A crease element drawn as several subpaths (Illustrator's compound paths,
// Inkscape's Combine) folds as one line per subpath, each named apart, and
// `--drive` by the element's id drives every part.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "drawn_fold.h"
#include "test_dir.h"
#include "util/atomic_file.h"

namespace cf::fold {
namespace {

namespace fs = std::filesystem;

// A 60 mm square with two parallel valleys in one <path> and a mountain of its own.
constexpr const char* kCompound =
    R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="60mm" height="60mm" viewBox="0 0 60 60">
  <rect width="60" height="60" fill="none" stroke="#000"/>
  <path id="valleys" d="M 15,0 V 60 M 45,0 V 60" fill="none" stroke="#00f" opacity="0.5"/>
  <path id="ridge" d="M 30,0 V 60" fill="none" stroke="#f00" opacity="0.5"/>
</svg>
)svg";

// The held-out S-pleats drawn with each colour as one compound path listed
// three lines named "mountains" and three "valleys" in report.json and in the
// outcome ("most valleys 0.0°"), which could not say which one lagged.
TEST(CompoundPathLines, EachSubpathIsALineNamedApartAndTheElementIdDrivesThemAll) {
  for (const char* tool : {"curvefold-mesh", "curvefold-fold"})
    if (!fs::exists(fs::path(CF_BIN_DIR) / tool)) GTEST_SKIP() << tool << " is not built";
  const fs::path dir = cf::test::test_dir();
  write_file_atomic(dir / "compound.svg", kCompound);
  const cf::test::DrawnFold run = cf::test::mesh_and_fold(dir / "compound.svg", dir, " --max-edge 6",
                                                          " --drive valleys --max-angle 4 --step 2");
  ASSERT_EQ(run.mesh.status, 0) << run.mesh.err;
  ASSERT_EQ(run.fold.status, 0) << run.fold.err;
  const nlohmann::json r = nlohmann::json::parse(read_file(dir / "out" / "report.json"));
  const nlohmann::json& lines = r["model"]["lines"];
  ASSERT_EQ(lines.size(), 3u) << lines.dump();
  EXPECT_EQ(lines[0]["id"], "valleys (part 1 of 2)");
  EXPECT_EQ(lines[1]["id"], "valleys (part 2 of 2)");
  EXPECT_EQ(lines[2]["id"], "ridge");
  EXPECT_TRUE(lines[0]["driving"].get<bool>());
  EXPECT_TRUE(lines[1]["driving"].get<bool>());
  EXPECT_FALSE(lines[2]["driving"].get<bool>());
  EXPECT_NEAR(lines[0]["length_mm"].get<double>(), 60, 1e-9);
  EXPECT_NEAR(lines[1]["length_mm"].get<double>(), 60, 1e-9);
}

}  // namespace
}  // namespace cf::fold
