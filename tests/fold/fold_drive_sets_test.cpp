// --drive auto and the linked sets of crease lines (lib/fold/line_sets.h):
// a driver folds only the lines linked to it through vertices inside the
// sheet (or a hole's outline), so every linked set gets a driver of its own.
// End to end: curvefold-mesh, then curvefold-fold, report.json read back.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "drawn_fold.h"
#include "test_dir.h"
#include "util/atomic_file.h"

namespace {

namespace fs = std::filesystem;

bool tools_built() {
  return fs::exists(fs::path(CF_BIN_DIR) / "curvefold-mesh") &&
         fs::exists(fs::path(CF_BIN_DIR) / "curvefold-fold");
}

// A w x h mm sheet (its outline drawn black) holding the drawn elements.
std::string sheet_svg(int w, int h, const std::string& elements) {
  const std::string W = std::to_string(w), H = std::to_string(h);
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + W + "mm\" height=\"" + H + "mm\" viewBox=\"0 0 " +
         W + " " + H + "\">\n  <g fill=\"none\" stroke-width=\"0.5\">\n    <rect x=\"0\" y=\"0\" width=\"" + W +
         "\" height=\"" + H + "\" stroke=\"#000000\"/>" + elements + "\n  </g>\n</svg>\n";
}

// Meshes svg_text (at twice the default edge: a few hundred triangles) in a
// fresh folder and folds it with fold_args; report.json.
nlohmann::json drawn_report(const fs::path& dir, const std::string& svg_text, const std::string& fold_args) {
  fs::create_directories(dir);
  cf::write_file_atomic(dir / "drawn.svg", svg_text);
  const cf::test::DrawnFold run =
      cf::test::mesh_and_fold(dir / "drawn.svg", dir, " --max-edge-scale 2", fold_args);
  EXPECT_EQ(run.mesh.status, 0) << run.mesh.err;
  EXPECT_EQ(run.fold.status, 0) << run.fold.err;
  return nlohmann::json::parse(cf::read_file(dir / "out" / "report.json"));
}

std::map<std::string, nlohmann::json> lines_by_id(const nlohmann::json& report) {
  std::map<std::string, nlohmann::json> by_id;
  for (const auto& l : report["model"]["lines"]) by_id[l["id"].get<std::string>()] = l;
  return by_id;
}

bool says(const nlohmann::json& line, const std::string& what) {
  return line["drive_reason"].get<std::string>().find(what) != std::string::npos;
}

// A straight valley across a 200 x 100 mm sheet and, apart from it, a
// mountain from the left edge that ends inside the sheet: no vertex links
// them, and folding the short one bends the paper around its end.
const std::string kStubBesidePleat = sheet_svg(200, 100, R"(
    <line id="pleat" x1="150" y1="0" x2="150" y2="100" stroke="#0000ff"/>
    <line id="stub" x1="0" y1="50" x2="70" y2="50" stroke="#ff0000"/>)");
TEST(DriveSets, ALineLinkedToNoDriverDrivesAndFoldsToItsSchedule) {
  if (!tools_built()) GTEST_SKIP() << "curvefold-mesh or curvefold-fold is not built";
  const fs::path dir = cf::test::test_dir();
  const nlohmann::json r = drawn_report(dir / "auto", kStubBesidePleat, " --step 10 --max-angle 30");
  auto by_id = lines_by_id(r);
  ASSERT_EQ(by_id.size(), 2u);
  EXPECT_TRUE(by_id["pleat"]["driving"].get<bool>());
  EXPECT_TRUE(says(by_id["pleat"], "the longest straight line")) << by_id["pleat"]["drive_reason"];
  EXPECT_TRUE(by_id["stub"]["driving"].get<bool>());
  EXPECT_TRUE(says(by_id["stub"], "linked to no other line")) << by_id["stub"]["drive_reason"];
  // Both follow their schedule at every step (measured: the stub within
  // 0.45°, the steps at the iteration cap; its angle 24°-33° along it at 30°),
  // and the sheet bends rather than stretches (0.015% at 30°; 0.1% is
  // --hold-strain, where the hold would start to back off).
  ASSERT_EQ(r["steps"].size(), 4u);
  for (const auto& s : r["steps"]) {
    for (const auto& l : s["lines"])
      EXPECT_NEAR(l["mean_deg"].get<double>(), l["scheduled_deg"].get<double>(), 1.0)
          << l["id"] << " at step " << s["step"];
    EXPECT_LT(s["strain"]["max"].get<double>(), 1e-3) << "step " << s["step"];
  }
  // Driven by the pleat alone (the choice auto made before), the stub is a
  // spring far weaker than the bending it needs: it stays flat (measured
  // -0.03° at -30°).
  const nlohmann::json spring =
      drawn_report(dir / "pleat", kStubBesidePleat, " --step 10 --max-angle 30 --drive pleat");
  for (const auto& l : spring["steps"].back()["lines"])
    if (l["id"] == "stub") {
      EXPECT_EQ(l["scheduled_deg"].get<double>(), -30);
      EXPECT_LT(std::abs(l["mean_deg"].get<double>()), 1.0);
    }
}

// Two lines from a square hole to the sheet's edges (along one straight
// line), a mountain from the top edge ending inside, and a square ring in a
// corner: three linked sets. The panels around the hole close a loop as
// around a drawn vertex, so the two lines at the hole are one set, and the
// shorter is a spring; the stub and the ring, linked to nothing, drive.
const std::string kHoleStubRing = sheet_svg(200, 200, R"(
    <rect id="hole" x="70" y="80" width="40" height="40" stroke="#000000"/>
    <line id="west" x1="70" y1="100" x2="0" y2="100" stroke="#ff0000"/>
    <line id="east" x1="110" y1="100" x2="200" y2="100" stroke="#0000ff"/>
    <line id="stub" x1="100" y1="0" x2="100" y2="50" stroke="#ff0000"/>
    <rect id="ring" x="20" y="140" width="20" height="20" stroke="#0000ff"/>)");
TEST(DriveSets, EveryLinkedSetGetsADriverAndLinesAtAHoleAreOneSet) {
  if (!tools_built()) GTEST_SKIP() << "curvefold-mesh or curvefold-fold is not built";
  const fs::path dir = cf::test::test_dir();
  auto by_id = lines_by_id(drawn_report(dir, kHoleStubRing, " --stop-after 0"));
  ASSERT_EQ(by_id.size(), 4u);
  EXPECT_TRUE(by_id["east"]["driving"].get<bool>());
  EXPECT_FALSE(by_id["west"]["driving"].get<bool>());
  EXPECT_TRUE(says(by_id["west"], "linked set of 2 lines with the driving line east"))
      << by_id["west"]["drive_reason"];
  for (const char* alone : {"stub", "ring"}) {
    EXPECT_TRUE(by_id[alone]["driving"].get<bool>()) << alone;
    EXPECT_TRUE(says(by_id[alone], "linked to no other line")) << by_id[alone]["drive_reason"];
  }
  // --drive longest keeps one driver for the whole sheet.
  by_id = lines_by_id(drawn_report(dir / "longest", kHoleStubRing, " --stop-after 0 --drive longest"));
  int driving = 0;
  for (const auto& [id, l] : by_id) driving += l["driving"].get<bool>() ? 1 : 0;
  EXPECT_EQ(driving, 1);
}

}  // namespace
