// --drive free end to end: curvefold-mesh, then curvefold-fold stopped after
// the flat step 0 (the choice of driving lines is made before any solve),
// and report.json's model read back. The drawn vertices are found here again
// from mesh.fold itself (inside the sheet, three or more M/V/U edges), so the
// invariant is checked against the mesh, not against the code that chose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "drawn_fold.h"
#include "test_dir.h"
#include "util/atomic_file.h"

namespace {

namespace fs = std::filesystem;

const fs::path kBin(CF_BIN_DIR);

struct Chosen {
  nlohmann::json mesh, report;
};

// Meshes svg into dir and runs the free choice; the report's model and the mesh.
Chosen choose_free(const fs::path& svg, const fs::path& dir) {
  fs::create_directories(dir);
  const cf::test::DrawnFold run = cf::test::mesh_and_fold(svg, dir, "", " --drive free --stop-after 0");
  EXPECT_EQ(run.mesh.status, 0) << run.mesh.err;
  EXPECT_EQ(run.fold.status, 0) << run.fold.err;
  return {nlohmann::json::parse(cf::read_file(dir / "mesh.fold")),
          nlohmann::json::parse(cf::read_file(dir / "out" / "report.json"))};
}

bool tools_built() { return fs::exists(kBin / "curvefold-mesh") && fs::exists(kBin / "curvefold-fold"); }

// choose_free on an SVG given as text, written to the test's folder NAME.
Chosen choose_drawn(const std::string& name, const char* svg_text) {
  const fs::path dir = cf::test::test_path(name);
  fs::create_directories(dir);
  cf::write_file_atomic(dir / (name + ".svg"), svg_text);
  return choose_free(dir / (name + ".svg"), dir);
}

std::map<std::string, nlohmann::json> lines_by_id(const Chosen& c) {
  std::map<std::string, nlohmann::json> by_id;
  for (const auto& l : c.report["model"]["lines"]) by_id[l["id"].get<std::string>()] = l;
  return by_id;
}

// Does the report name the line as driving although it over-constrains a vertex?
bool forced(const nlohmann::json& line) {
  return line["driving"].get<bool>() &&
         line["drive_reason"].get<std::string>().find("although it over-constrains") != std::string::npos;
}

struct VertexCount {
  int degree = 0, driving = 0, forced = 0;  // forced: driving creases of a line chosen although over-constraining
  bool outline = false;
};

// Per mesh vertex: its crease degree, its driving creases, whether it is on the outline.
std::map<int, VertexCount> count_vertices(const Chosen& c) {
  std::set<std::string> driving, forced;
  for (const auto& l : c.report["model"]["lines"]) {
    EXPECT_TRUE(l.contains("drive_reason")) << l["id"];
    if (!l["driving"].get<bool>()) continue;
    driving.insert(l["id"].get<std::string>());
    if (l["drive_reason"].get<std::string>().find("although") != std::string::npos)
      forced.insert(l["id"].get<std::string>());
  }
  const auto& E = c.mesh["edges_vertices"];
  const auto& A = c.mesh["edges_assignment"];
  const auto& S = c.mesh["curvefold:edges_source"];
  const auto& names = c.mesh["curvefold:sources"];
  std::map<int, VertexCount> at;
  for (size_t e = 0; e < E.size(); ++e) {
    const std::string a = A[e];
    const int s = S[e];
    const std::string id = s >= 0 ? names[static_cast<size_t>(s)].get<std::string>() : "";
    for (int k = 0; k < 2; ++k) {
      VertexCount& v = at[E[e][static_cast<size_t>(k)].get<int>()];
      if (a == "B") v.outline = true;
      if (a == "M" || a == "V" || a == "U") ++v.degree;
      if ((a == "M" || a == "V") && driving.count(id)) ++v.driving;
      if ((a == "M" || a == "V") && forced.count(id)) ++v.forced;
    }
  }
  return at;
}

// Four curved creases (quadratic Béziers, two mountains and two valleys)
// from the middle of a 200 mm square to the middle of each side: one drawn
// vertex of degree 4, which a rigid fold leaves one crease free to set.
const char* kFourCurves = R"(<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" width="200mm" height="200mm" viewBox="0 0 200 200">
  <g fill="none" stroke-width="0.5">
    <rect x="0" y="0" width="200" height="200" stroke="#000000"/>
    <path id="east" d="M 100,100 Q 150,80 200,100" stroke="#ff0000"/>
    <path id="north" d="M 100,100 Q 120,55 100,0" stroke="#0000ff"/>
    <path id="west" d="M 100,100 Q 55,120 0,100" stroke="#ff0000"/>
    <path id="south" d="M 100,100 Q 75,150 100,200" stroke="#0000ff"/>
  </g>
</svg>
)";

TEST(DriveFree, DrivesOneOfFourCurvedCreasesMeetingAtADegreeFourVertex) {
  if (!tools_built()) GTEST_SKIP() << "curvefold-mesh or curvefold-fold is not built";
  const Chosen c = choose_drawn("four-curves", kFourCurves);
  int driving = 0, springs = 0;
  for (const auto& l : c.report["model"]["lines"]) {
    if (l["driving"].get<bool>()) {
      ++driving;
    } else {
      ++springs;
      const std::string why = l["drive_reason"];
      EXPECT_NE(why.find("of degree 4,"), std::string::npos) << l["id"] << ": " << why;
      EXPECT_NE(why.find("leaves it 1 free"), std::string::npos) << l["id"] << ": " << why;
    }
  }
  EXPECT_EQ(driving, 1);
  EXPECT_EQ(springs, 3);
  int drawn = 0;
  for (const auto& [v, n] : count_vertices(c)) {
    if (n.outline || n.degree < 3) continue;
    ++drawn;
    EXPECT_EQ(n.degree, 4) << "vertex " << v;
    EXPECT_EQ(n.driving, 1) << "vertex " << v;
  }
  EXPECT_EQ(drawn, 1);
}

// Two straight creases crossing in the middle of the sheet: the one drawn
// vertex has degree 4 and each line passes straight through it (two
// creases), so each over-constrains it alone. The longer, the only
// candidate (auto drives the longest straight line), drives anyway, named
// as such; the other is a spring.
const char* kCross = R"(<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" width="200mm" height="100mm" viewBox="0 0 200 100">
  <g fill="none" stroke-width="0.5">
    <rect x="0" y="0" width="200" height="100" stroke="#000000"/>
    <line id="long" x1="0" y1="50" x2="200" y2="50" stroke="#0000ff"/>
    <line id="short" x1="100" y1="0" x2="100" y2="100" stroke="#ff0000"/>
  </g>
</svg>
)";

// And two such crosses apart from each other, in two linked sets: no driver of
// one reaches the other, so in each the longest line drives although it
// over-constrains its crossing (before, only the longer cross got a driver
// and the other was left to springs).
const char* kTwoCrosses = R"(<?xml version="1.0" encoding="UTF-8"?>
<svg xmlns="http://www.w3.org/2000/svg" width="200mm" height="100mm" viewBox="0 0 200 100">
  <g fill="none" stroke-width="0.5">
    <line id="a-long" x1="0" y1="30" x2="90" y2="30" stroke="#0000ff"/>
    <line id="a-short" x1="45" y1="0" x2="45" y2="60" stroke="#ff0000"/>
    <line id="b-long" x1="120" y1="70" x2="200" y2="70" stroke="#0000ff"/>
    <line id="b-short" x1="160" y1="40" x2="160" y2="100" stroke="#ff0000"/>
    <rect x="0" y="0" width="200" height="100" stroke="#000000"/>
  </g>
</svg>
)";

TEST(DriveFree, WhenEveryLineOverConstrainsAVertexAloneTheLongestOfEachLinkedSetDrivesAndSaysSo) {
  if (!tools_built()) GTEST_SKIP() << "curvefold-mesh or curvefold-fold is not built";
  const Chosen c = choose_drawn("cross", kCross);
  std::map<std::string, nlohmann::json> by_id = lines_by_id(c);
  ASSERT_EQ(by_id.size(), 2u);
  EXPECT_TRUE(forced(by_id["long"])) << by_id["long"]["drive_reason"];
  EXPECT_FALSE(by_id["short"]["driving"].get<bool>());
  EXPECT_NE(by_id["short"]["drive_reason"].get<std::string>().find("spring: not a candidate"), std::string::npos)
      << by_id["short"]["drive_reason"];
  const Chosen two = choose_drawn("two-crosses", kTwoCrosses);
  by_id = lines_by_id(two);
  ASSERT_EQ(by_id.size(), 4u);
  for (const char* id : {"a-long", "b-long"})
    EXPECT_TRUE(forced(by_id[id])) << id << ": " << by_id[id]["drive_reason"];
  for (const char* id : {"a-short", "b-short"}) EXPECT_FALSE(by_id[id]["driving"].get<bool>()) << id;
}

class FreePattern : public ::testing::TestWithParam<const char*> {};

// No drawn vertex gets more driving creases than its degree minus 3, except
// from a line the report names as driving although it over-constrains (when
// every line does so alone); at least one line drives.
TEST_P(FreePattern, NoDrawnVertexGetsMoreDrivingCreasesThanItsDegreeMinusThree) {
  if (!tools_built()) GTEST_SKIP() << "curvefold-mesh or curvefold-fold is not built";
  const fs::path svg = fs::path(CF_SOURCE_DIR) / "patterns" / GetParam();
  const Chosen c = choose_free(svg, cf::test::test_path(svg.stem().string()));
  int driving = 0;
  for (const auto& l : c.report["model"]["lines"]) driving += l["driving"].get<bool>() ? 1 : 0;
  EXPECT_GE(driving, 1);
  for (const auto& [v, n] : count_vertices(c))
    if (!n.outline && n.degree >= 3)
      EXPECT_LE(n.driving, std::max(n.degree - 3, n.forced))
          << GetParam() << ": vertex " << v << " of degree " << n.degree;
}

INSTANTIATE_TEST_SUITE_P(Patterns, FreePattern,
                         ::testing::Values("degree4-vertex.svg", "miura-4x4.svg", "mixed-creases.svg",
                                           "concentric-arcs.svg", "curved-pleat.svg"),
                         [](const ::testing::TestParamInfo<const char*>& i) {
                           std::string n = fs::path(i.param).stem().string();
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace
