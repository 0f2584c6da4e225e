// curvefold-mesh as a user runs it: outputs on good input, and on bad input
// one line naming the file and the problem, exit status 2, nothing written.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/fold_document.h"
#include "io/obj_file.h"
#include "test_dir.h"
#include "tool_run.h"
#include "util/atomic_file.h"

namespace {

namespace fs = std::filesystem;

struct MeshRun {
  int status = -1;
  std::string err;
  std::vector<std::string> files;  // what the folder holds afterwards, sorted
  fs::path dir;                    // the folder it ran in
};

// Runs curvefold-mesh in a fresh folder holding only `name` with `content`.
MeshRun run_mesh(const std::string& name, const std::string& content, const std::string& extra = "") {
  // Each call gets its own subfolder; stderr goes beside it, not into it.
  static int runs = 0;
  const fs::path dir = cf::test::test_path("run" + std::to_string(runs++));
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << content;
  const std::string cmd = "cd '" + dir.string() + "' && '" CF_BIN_DIR "/curvefold-mesh' '" + name +
                          "' -o mesh.fold --obj mesh.obj " + extra;
  const cf::ToolRun run = cf::run_tool(cmd, fs::path(dir.string() + ".stderr"));
  MeshRun r;
  r.status = run.status;
  r.err = run.err;
  r.dir = dir;
  for (const auto& e : fs::directory_iterator(dir)) r.files.push_back(e.path().filename().string());
  std::sort(r.files.begin(), r.files.end());
  return r;
}

const char* kSquare =
    R"(<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="100mm" viewBox="0 0 100 100">)"
    R"(<rect x="0" y="0" width="100" height="100" stroke="#000"/>)";

void expect_refused(const std::string& name, const std::string& content, const std::string& message) {
  SCOPED_TRACE(name);
  const MeshRun r = run_mesh(name, content);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "curvefold-mesh: " + name + ": " + message + "\n");
  EXPECT_EQ(r.files, std::vector<std::string>{name}) << "something was written";
}

// For messages whose middle carries a measured figure worded by the reader
// (how far a folded form leaves the plane): the fixed parts, exactly.
void expect_refused_around(const std::string& name, const std::string& content, const std::string& head,
                           const std::string& tail) {
  SCOPED_TRACE(name);
  const MeshRun r = run_mesh(name, content);
  EXPECT_EQ(r.status, 2);
  const std::string start = "curvefold-mesh: " + name + ": " + head;
  EXPECT_EQ(r.err.rfind(start, 0), 0u) << r.err;
  EXPECT_TRUE(r.err.size() > tail.size() + 1 &&
              r.err.compare(r.err.size() - tail.size() - 1, tail.size() + 1, tail + "\n") == 0)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.files, std::vector<std::string>{name}) << "something was written";
}

TEST(CurvefoldMesh, WritesMeshAndObj) {
  const std::string svg =
      std::string(kSquare) + R"(<line id="c" x1="0" y1="0" x2="100" y2="100" stroke="#0000ff"/></svg>)";
  const MeshRun r = run_mesh("one.svg", svg);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.files, (std::vector<std::string>{"mesh.fold", "mesh.obj", "one.svg"}));
  EXPECT_NE(r.err.find("triangles"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("valley"), std::string::npos) << r.err;
  const fs::path& dir = r.dir;
  const auto doc = cf::io::read_fold(dir / "mesh.fold");
  EXPECT_EQ(doc.file_creator.rfind("curvefold-mesh ", 0), 0u);
  EXPECT_EQ(doc.frame_classes, std::vector<std::string>{"creasePattern"});
  EXPECT_EQ(doc.frame_unit, "mm");
  const auto obj = cf::io::read_obj(dir / "mesh.obj");
  EXPECT_EQ(obj.V.rows(), doc.vertices_coords.rows());
  EXPECT_EQ(obj.F.rows(), static_cast<Eigen::Index>(doc.faces_vertices.size()));
  // Same input, same bytes.
  const std::string first = cf::read_file(dir / "mesh.fold");
  const MeshRun again = run_mesh("one.svg", svg);
  ASSERT_EQ(again.status, 0);
  EXPECT_EQ(cf::read_file(again.dir / "mesh.fold"), first);
}

TEST(CurvefoldMesh, WarningsNameTheFile) {
  const std::string svg = std::string(kSquare) +
                          R"(<line id="c" x1="0" y1="0" x2="100" y2="100" stroke="#0000ff"/>)"
                          R"(<line id="far" x1="200" y1="0" x2="300" y2="50" stroke="#ff0000"/></svg>)";
  const MeshRun r = run_mesh("w.svg", svg);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("curvefold-mesh: warning: w.svg: 1 line(s) outside the sheet dropped: far\n"),
            std::string::npos)
      << r.err;
}

TEST(CurvefoldMesh, BadInputIsOneLineAndWritesNothing) {
  expect_refused("malformed.svg", R"(<svg xmlns="http://www.w3.org/2000/svg"><path d="M0 0L10 10")",
                 "malformed XML: Error parsing start element tag (line 1)");
  expect_refused_around("malformed.fold", R"({"vertices_coords": [[0,0],)", "malformed JSON: syntax error",
                        " (line 1)");
  expect_refused("empty.svg", "", "empty file");
  expect_refused("open.svg",
                 R"(<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="100mm" viewBox="0 0 100 100">)"
                 R"(<line id="v1" x1="0" y1="0" x2="50" y2="50" stroke="#0000ff"/>)"
                 R"(<line id="m1" x1="50" y1="50" x2="100" y2="0" stroke="#ff0000"/></svg>)",
                 "lines enclose no area");
  expect_refused(
      "nan.svg",
      std::string(kSquare) + R"(<line id="bad" x1="0" y1="NaN" x2="50" y2="50" stroke="#0000ff"/></svg>)",
      "bad y1=\"NaN\" (bad)");
  expect_refused(
      "absurd.fold",
      R"({"vertices_coords":[[0,0],[1e12,0],[1,1],[0,1]],"edges_vertices":[[0,1],[1,2],[2,3],[3,0],[0,2]],)"
      R"("edges_assignment":["B","B","B","B","V"]})",
      "coordinate 1e+12 is absurdly large (vertices_coords[1][0])");
  expect_refused(
      "index.fold",
      R"({"vertices_coords":[[0,0],[1,0],[1,1],[0,1]],"edges_vertices":[[0,1],[1,2],[2,3],[3,0],[0,7]],)"
      R"("edges_assignment":["B","B","B","B","V"]})",
      "index 7 out of range (4 vertices) (edges_vertices[4][1])");
  expect_refused("types.fold", R"({"vertices_coords":"abc","edges_vertices":[[0,1]]})",
                 "expected an array, found string (vertices_coords)");
  expect_refused("zero.fold",
                 R"({"vertices_coords":[[0,0],[1,0],[2,0],[3,0]],"edges_vertices":[[0,1],[1,2],[2,3]],)"
                 R"("edges_assignment":["B","V","B"]})",
                 "the pattern has zero area (all its lines lie on one straight line)");
  expect_refused("zero.svg",
                 R"(<svg xmlns="http://www.w3.org/2000/svg" width="100mm" height="100mm" viewBox="0 0 100 100">)"
                 R"(<line id="a" x1="0" y1="0" x2="100" y2="0" stroke="#ff0000"/>)"
                 R"(<line id="b" x1="20" y1="0" x2="70" y2="0" stroke="#0000ff"/></svg>)",
                 "the pattern has zero area (all its lines lie on one straight line)");
  expect_refused_around(
      "folded.fold",
      R"({"vertices_coords":[[0,0,0],[1,0,0],[1,1,1],[0,1,0]],"edges_vertices":[[0,1],[1,2],[2,3],[3,0],[0,2]],)"
      R"("edges_assignment":["B","B","B","B","V"]})",
      "is a folded state, not a crease pattern: ", " mm (vertices_coords)");
  expect_refused("black.svg",
                 std::string(kSquare) + R"(<line x1="0" y1="0" x2="100" y2="100" stroke="#000000"/></svg>)",
                 "no creases: every stroke is black (#000000, boundary)");
}

TEST(CurvefoldMesh, BadOptionsExitTwo) {
  const MeshRun r =
      run_mesh("one.svg", std::string(kSquare) + R"(<line x1="0" y1="0" x2="100" y2="100" stroke="#00f"/></svg>)",
               "--min-angle 50");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.files, std::vector<std::string>{"one.svg"});
}

// The summary gives sizes to four significant digits (the 100 mm square's
// diagonal / 40 is 3.5355... mm), and --max-edge-scale scales the default
// size exactly, without reading it back (scripts/corpus-fidelity's
// MESH_SCALE); a scale that is not positive is refused.
TEST(CurvefoldMesh, MaxEdgeScaleScalesTheDefaultSize) {
  const std::string valley =
      std::string(kSquare) + R"(<line x1="0" y1="0" x2="100" y2="100" stroke="#00f"/></svg>)";
  const std::pair<const char*, const char*> runs[] = {{"", "max edge 3.536 mm"},
                                                      {"--max-edge-scale 0.5", "max edge 1.768 mm"},
                                                      {"--max-edge 10 --max-edge-scale 0.25", "max edge 2.5 mm"}};
  for (const auto& [args, says] : runs) {
    const MeshRun r = run_mesh("v.svg", valley, args);
    ASSERT_EQ(r.status, 0) << args << ": " << r.err;
    EXPECT_NE(r.err.find(says), std::string::npos) << args << ": " << r.err;
  }
  for (const char* bad : {"--max-edge-scale 0", "--max-edge-scale -1"}) {
    const MeshRun r = run_mesh("v.svg", valley, bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_EQ(r.files, std::vector<std::string>{"v.svg"}) << bad;
  }
}

// The sizing options reach the mesher: a circular valley of radius 10 mm
// asks for triangles of sqrt(0.024) R = 1.55 mm beside it by default (1.547
// from the radius its polyline turns at; curvature strain 1e-3)
// and for none with both gradings off; values out of range are refused.
TEST(CurvefoldMesh, SizingOptionsReachTheMesher) {
  const std::string circle =
      std::string(kSquare) + R"(<circle cx="50" cy="50" r="10" stroke="#00f" opacity="0.5"/></svg>)";
  const MeshRun graded = run_mesh("c.svg", circle);
  ASSERT_EQ(graded.status, 0) << graded.err;
  EXPECT_NE(graded.err.find("triangles graded down to 1.54"), std::string::npos) << graded.err;
  const MeshRun plain = run_mesh("c.svg", circle, "--curvature-strain 0 --end-size 0");
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_EQ(plain.err.find("graded down"), std::string::npos) << plain.err;
  for (const char* bad : {"--curvature-strain 0.5", "--curvature-strain -1", "--end-size 2"}) {
    const MeshRun r = run_mesh("c.svg", circle, bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_EQ(r.files, std::vector<std::string>{"c.svg"}) << bad;
  }
}

}  // namespace

namespace {

// A valley stopping 0.1 mm short of the boundary (the snap distance is
// 0.14 mm here): the summary says it was snapped and names both elements.
TEST(CurvefoldMesh, SummaryNamesWhatCleaningChanged) {
  const MeshRun r =
      run_mesh("gap.svg", std::string(kSquare) + R"(<line id="short-valley" x1="0.1" y1="50" x2="100" y2="50" )"
                                                 R"(stroke="#00f" opacity="0.5"/></svg>)");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("curvefold-mesh: cleaned: 1 dangling end(s) snapped onto the line they stopped short of: "
                       "short-valley onto <rect> #1"),
            std::string::npos)
      << r.err;
}

// A vertex drawn as scattered ends (five lines ending at points up to
// 0.11 mm apart, as a drawing rounded to 0.1 of a unit draws them) is
// gathered into one point by default, and the summary names the lines and
// how far their ends moved by kind; --gather-ends 0 gathers nothing, a
// reach three times smaller none of these, and a negative reach is refused.
TEST(CurvefoldMesh, GatherEndsNamesTheLinesItGathered) {
  const std::string svg = std::string(kSquare) +
                          R"(<line id="l0" x1="50" y1="50" x2="74.271" y2="67.634" stroke="#f00"/>)"
                          R"(<line id="l1" x1="50.05" y1="50" x2="40.779" y2="78.532" stroke="#00f"/>)"
                          R"(<line id="l2" x1="50" y1="50.06" x2="20.000" y2="50.060" stroke="#f00"/>)"
                          R"(<line id="l3" x1="49.96" y1="49.97" x2="40.689" y2="21.438" stroke="#00f"/>)"
                          R"(<line id="l4" x1="50.03" y1="49.95" x2="74.301" y2="32.316" stroke="#f00"/>)"
                          "</svg>";
  const MeshRun on = run_mesh("vertex.svg", svg);
  ASSERT_EQ(on.status, 0) << on.err;
  // The ends move to their mean (50.008, 49.996): l0, l2, l4 (M) by 0.0089,
  // 0.0645 and 0.0510 mm, l1, l3 (V) by 0.0422 and 0.0546 mm, each sum
  // (0.124433, 0.096779) rounded up to 0.1 µm.
  EXPECT_NE(on.err.find("curvefold-mesh: cleaned: 5 line end(s) of a vertex drawn as scattered points gathered "
                        "onto one (ends moved: M 0.1245 mm, V 0.0968 mm): l0, l1, l2, l3, l4"),
            std::string::npos)
      << on.err;
  for (const char* off_option : {"--gather-ends 0", "--gather-ends 3"}) {
    const MeshRun off = run_mesh("vertex.svg", svg, off_option);
    ASSERT_EQ(off.status, 0) << off.err;
    EXPECT_EQ(off.err.find("gathered"), std::string::npos) << off_option << ": " << off.err;
  }
  const MeshRun bad = run_mesh("vertex.svg", svg, "--gather-ends -1");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.files, std::vector<std::string>{"vertex.svg"});
}

}  // namespace
