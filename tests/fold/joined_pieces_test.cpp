// Crease lines drawn in pieces end to end (drawing programs export a
// polyline as one <line> per segment) are one crease line, so a curve drawn
// so is curved and drives, where before its longest piece alone drove and
// the rest were springs; pieces meeting another crease, turning by 30° or
// more where they meet (a corner, not a curve), or curved themselves (each
// keeps its own mean), stay apart.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "drawn_fold.h"
#include "test_dir.h"
#include "util/atomic_file.h"

namespace cf::fold {
namespace {

namespace fs = std::filesystem;

// An 80 mm sheet: a valley arc (centre (40, 130), radius 90, edge to edge)
// as 12 unnamed <line>s, each drawn from its far end back (as Illustrator
// writes them); mountains m1 m2 meeting where m3 ends; valleys v1 v2 meeting
// at a corner 27° apart; valleys k1 k2 turning by 60°; mountains m4 m5
// turning by 22.6°, and the two subpaths of mountain w; two curved
// mountains c1 c2 continuing each other smoothly.
std::string drawing() {
  std::string svg =
      R"svg(<svg xmlns="http://www.w3.org/2000/svg" width="80mm" height="80mm" viewBox="0 0 80 80">
<rect width="80" height="80" fill="none" stroke="#000"/>
)svg";
  const double t0 = std::acos(-40.0 / 90), t1 = std::acos(40.0 / 90);
  for (int i = 0; i < 12; ++i) {
    const double a = t0 + (t1 - t0) * (i + 1) / 12, b = t0 + (t1 - t0) * i / 12;
    char line[256];
    std::snprintf(line, sizeof line,
                  "<line x1=\"%.17g\" y1=\"%.17g\" x2=\"%.17g\" y2=\"%.17g\" stroke=\"#00f\"/>\n",
                  40 + 90 * std::cos(a), 130 - 90 * std::sin(a), 40 + 90 * std::cos(b), 130 - 90 * std::sin(b));
    svg += line;
  }
  return svg + R"svg(<line id="m1" x1="10" y1="20" x2="30" y2="22" stroke="#f00"/>
<line id="m2" x1="30" y1="22" x2="50" y2="20" stroke="#f00"/>
<line id="m3" x1="30" y1="22" x2="30" y2="10" stroke="#f00"/>
<line id="v1" x1="10" y1="70" x2="20" y2="75" stroke="#00f"/>
<line id="v2" x1="20" y1="75" x2="12" y2="78" stroke="#00f"/>
<line id="k1" x1="40" y1="60" x2="50" y2="60" stroke="#00f"/>
<line id="k2" x1="50" y1="60" x2="55" y2="68.660254037844386" stroke="#00f"/>
<path id="c1" d="M 10,30 Q 20,34 30,30" stroke="#f00" fill="none"/>
<path id="c2" d="M 30,30 Q 40,26 50,30" stroke="#f00" fill="none"/>
<line id="m4" x1="55" y1="20" x2="65" y2="22" stroke="#f00"/>
<line id="m5" x1="65" y1="22" x2="75" y2="20" stroke="#f00"/>
<path id="w" d="M 55,60 L 65,62 M 65,62 L 75,60" stroke="#f00" fill="none"/>
</svg>
)svg";
}

TEST(JoinedPieces, ACurveDrawnAsSeparateLinesIsOneCurvedDrivingLine) {
  for (const char* tool : {"curvefold-mesh", "curvefold-fold"})
    if (!fs::exists(fs::path(CF_BIN_DIR) / tool)) GTEST_SKIP() << tool << " is not built";
  const fs::path dir = cf::test::test_dir();
  write_file_atomic(dir / "pieces.svg", drawing());
  const cf::test::DrawnFold run = cf::test::mesh_and_fold(dir / "pieces.svg", dir, "", " --stop-after 0");
  ASSERT_EQ(run.mesh.status, 0) << run.mesh.err;
  ASSERT_EQ(run.fold.status, 0) << run.fold.err;
  const nlohmann::json r = nlohmann::json::parse(read_file(dir / "out" / "report.json"));
  std::map<std::string, nlohmann::json> by_id;
  for (const auto& l : r["model"]["lines"]) by_id[l["id"].get<std::string>()] = l;
  std::string ids;
  for (const auto& [id, l] : by_id) ids += id + "; ";
  EXPECT_EQ(by_id.size(), 12u) << ids;
  ASSERT_TRUE(by_id.count("<line> #1-12")) << ids;
  const nlohmann::json& arc = by_id["<line> #1-12"];
  EXPECT_TRUE(arc["driving"].get<bool>());
  EXPECT_NE(arc["drive_reason"].get<std::string>().find("curved"), std::string::npos) << arc.dump();
  // The arc's chords: 12 × 2 · 90 · sin(Δt / 2).
  const double dt = (std::acos(40.0 / 90) - std::acos(-40.0 / 90)) / 12;
  EXPECT_NEAR(arc["length_mm"].get<double>(), 12 * 180 * std::sin(std::abs(dt) / 2), 1e-6);
  for (const char* apart : {"m1", "m2", "m3", "v1", "v2", "k1", "k2", "c1", "c2"})
    EXPECT_TRUE(by_id.count(apart)) << apart << ": " << ids;
  EXPECT_TRUE(by_id.count("m4 to m5 (2 joined)")) << ids;
  EXPECT_TRUE(by_id.count("w (parts 1-2 of 2)")) << ids;
}

// --drive given one piece of a joined line (its id as drawn) drives the whole
// line it became, and nothing else: the arc's fifth piece, and m4 of "m4 to m5".
TEST(JoinedPieces, DrivingOnePieceDrivesTheLineItJoined) {
  for (const char* tool : {"curvefold-mesh", "curvefold-fold"})
    if (!fs::exists(fs::path(CF_BIN_DIR) / tool)) GTEST_SKIP() << tool << " is not built";
  const fs::path dir = cf::test::test_dir();
  write_file_atomic(dir / "pieces.svg", drawing());
  const cf::test::DrawnFold run =
      cf::test::mesh_and_fold(dir / "pieces.svg", dir, "", " --stop-after 0 --drive '<line> #5, m4'");
  ASSERT_EQ(run.mesh.status, 0) << run.mesh.err;
  ASSERT_EQ(run.fold.status, 0) << run.fold.err;
  const nlohmann::json r = nlohmann::json::parse(read_file(dir / "out" / "report.json"));
  std::string driving;
  for (const auto& l : r["model"]["lines"])
    if (l["driving"].get<bool>()) driving += l["id"].get<std::string>() + "; ";
  EXPECT_EQ(driving, "<line> #1-12; m4 to m5 (2 joined); ");
}

}  // namespace
}  // namespace cf::fold
