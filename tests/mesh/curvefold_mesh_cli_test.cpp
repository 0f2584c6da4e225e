// curvefold-mesh as a user runs it: outputs on good input, and on bad input
// one line naming the file and the problem, exit status 2, nothing written.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "hooked_hub.h"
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
  expect_refused(
      "black.svg", std::string(kSquare) + R"(<line x1="0" y1="0" x2="100" y2="100" stroke="#000000"/></svg>)",
      "no creases: every stroke is black (#000000, boundary); --unassigned-when-no-creases reads them as "
      "unassigned creases");
}

// `n` segments between random points of the unit square (xorshift64*, each
// coordinate printed exactly), assigned M, V, U or F at random, no boundary:
// a chaos of crossings, many at a hair's breadth from another line.
std::string random_segments_fold(int n, std::uint64_t seed) {
  std::uint64_t x = seed * 0x9E3779B97F4A7C15ULL;
  if (x == 0) x = 1;
  auto next = [&] {
    x ^= x >> 12, x ^= x << 25, x ^= x >> 27;
    return x * 2685821657736338717ULL;
  };
  auto uniform = [&] { return static_cast<double>(next() >> 11) * 0x1p-53; };
  std::string coords, edges, assignment;
  char buf[64];
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 2; ++k) {
      const double u = uniform(), v = uniform();
      std::snprintf(buf, sizeof buf, "%s[%.17g,%.17g,0]", coords.empty() ? "" : ",", u, v);
      coords += buf;
    }
    edges += (i ? "," : "") + std::string("[") + std::to_string(2 * i) + "," + std::to_string(2 * i + 1) + "]";
    assignment += (i ? ",\"" : "\"") + std::string(1, "MVUF"[next() >> 62]) + "\"";
  }
  return R"({"vertices_coords":[)" + coords + R"(],"edges_vertices":[)" + edges + R"(],"edges_assignment":[)" +
         assignment + "]}";
}

// CGAL's refinement, rounding the midpoint of a constrained edge between
// near-degenerate triangles, can find it in neither triangle beside the edge;
// unchecked, it then walked freed faces and crashed (a held-out file of 500
// random segments segfaulted). Now: one line naming the file, exit 2, nothing
// written, and the way out it names works.
TEST(CurvefoldMesh, RefinementFailureOnNearDegenerateCrossingsIsOneLine) {
  const std::string fold = random_segments_fold(250, 1);
  expect_refused_around("chaos.fold", fold,
                        "refining the triangulation failed where drawn lines nearly meet (CGAL's check ",
                        "); a larger --merge-tolerance (now 0.000141 mm) merges such points");
  const MeshRun r = run_mesh("chaos.fold", fold, "--merge-tolerance 0.005");
  EXPECT_EQ(r.status, 0) << r.err;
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
  EXPECT_NE(r.err.find("curvefold-mesh: cleaned: 1 dangling end(s) snapped onto the line they stopped short of "
                       "(at most 0.1 mm): short-valley onto <rect> #1"),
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

// A line whose end stops short of its own earlier piece (a hook drawn 0.05
// mm above where it started, within the 0.141 mm snap distance) is named as
// snapped onto itself, not by its bare name, which read as if onto nothing.
TEST(CurvefoldMesh, AnEndSnappedOntoItsOwnLineIsNamedSo) {
  const std::string svg =
      std::string(kSquare) +
      R"(<polyline id="hook" points="0,20 80,20 80,40 50,40 50,20.05" stroke="#f00" fill="none"/></svg>)";
  const MeshRun r = run_mesh("hook.svg", svg);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("curvefold-mesh: cleaned: 1 dangling end(s) snapped onto the line they stopped short of "
                       "(at most 0.05 mm): hook onto itself\n"),
            std::string::npos)
      << r.err;
  // The hook's length moves by at most the snapped end's 0.05 mm: 149.95 mm drawn.
  const size_t edges = r.err.find("edges: mountain ");
  ASSERT_NE(edges, std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(150.0 mm)", edges), std::string::npos) << r.err;
}

// Issue 12's curls as a user meets them (hooked_hub.h: four creases leaving
// a hub with 0.4 mm hooks, the snap distance 0.5 mm at this merge
// tolerance): the summary names each curve and the length the chords took by
// kind (two hooks of 0.0436 mm each), rounded up; --clean-curls 0 keeps them,
// and a negative angle is refused.
TEST(CurvefoldMesh, CleanCurlsNamesTheCurvesAndTheLengthTaken) {
  std::string svg = R"(<svg xmlns="http://www.w3.org/2000/svg" width="40mm" height="40mm" viewBox="0 0 40 40">)"
                    R"(<rect x="0" y="0" width="40" height="40" fill="none" stroke="#000"/>)";
  const cf::pattern::CreasePattern hub = cf::mesh::testing::hooked_hub(4, 0.4);
  for (size_t l = 1; l < hub.lines.size(); ++l) {
    svg += R"(<polyline id=")" + hub.lines[l].source + R"(" fill="none" stroke=")" + (l % 2 ? "#f00" : "#00f") +
           R"(" points=")";
    for (const auto& p : hub.lines[l].points) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.6f,%.6f ", p.x(), p.y());
      svg += buf;
    }
    svg += R"("/>)";
  }
  svg += "</svg>";
  const MeshRun on = run_mesh("hub.svg", svg, "--merge-tolerance 0.05");
  ASSERT_EQ(on.status, 0) << on.err;
  EXPECT_NE(on.err.find("curvefold-mesh: cleaned: 4 curl(s) of a curve ending on a junction (turning by more than "
                        "--clean-curls within the snap distance) replaced by a chord (length taken: M 0.0872 mm, "
                        "V 0.0872 mm): c0, c1, c2, c3\n"),
            std::string::npos)
      << on.err;
  const MeshRun off = run_mesh("hub.svg", svg, "--merge-tolerance 0.05 --clean-curls 0");
  ASSERT_EQ(off.status, 0) << off.err;
  EXPECT_EQ(off.err.find("curl(s)"), std::string::npos) << off.err;
  const MeshRun bad = run_mesh("hub.svg", svg, "--clean-curls -1");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.files, std::vector<std::string>{"hub.svg"});
}

// The drawn length of the mesh edges of assignment `kind` in `doc`, and the
// smallest triangle angle (degrees) and shortest edge (mm) within `r` of `c`.
struct Near {
  double smallest_angle_deg = 180, shortest_edge_mm = INFINITY;
};
double edge_length(const cf::io::FoldDocument& doc, char kind) {
  double out = 0;
  for (Eigen::Index e = 0; e < doc.edges_vertices.rows(); ++e)
    if (doc.edges_assignment[e] == kind)
      out +=
          (doc.vertices_coords.row(doc.edges_vertices(e, 0)) - doc.vertices_coords.row(doc.edges_vertices(e, 1)))
              .norm();
  return out;
}
Near near(const cf::io::FoldDocument& doc, Eigen::Vector2d c, double r) {
  Near out;
  auto at = [&](int v) -> Eigen::Vector2d { return doc.vertices_coords.row(v).head<2>().transpose(); };
  for (const auto& f : doc.faces_vertices) {
    bool close = false;
    for (int v : f) close |= (at(v) - c).norm() <= r;
    if (!close) continue;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector2d a = at(f[i]), u = at(f[(i + 1) % 3]) - a, w = at(f[(i + 2) % 3]) - a;
      const double deg = std::atan2(std::abs(u.x() * w.y() - u.y() * w.x()), u.dot(w)) * 180 / std::numbers::pi;
      out.smallest_angle_deg = std::min(out.smallest_angle_deg, deg);
      out.shortest_edge_mm = std::min(out.shortest_edge_mm, u.norm());
    }
  }
  return out;
}

// The length of a cubic Bézier, by 100,000 chords.
double cubic_length(Eigen::Vector2d p0, Eigen::Vector2d p1, Eigen::Vector2d p2, Eigen::Vector2d p3) {
  double out = 0;
  Eigen::Vector2d prev = p0;
  for (int i = 1; i <= 100000; ++i) {
    const double t = i / 100000.0, u = 1 - t;
    const Eigen::Vector2d q = u * u * u * p0 + 3 * u * u * t * p1 + 3 * u * t * t * p2 + t * t * t * p3;
    out += (q - prev).norm(), prev = q;
  }
  return out;
}

// A curve drawn to end tangent to a straight line, leaving their shared end
// in the line's direction (scale's mountains end so on its valleys, the
// curve 0.044 mm off the line 1.7 mm on): 200 mm sheet, merge tolerance
// 0.028 mm. By default the curve is opened (to 6°, or here, where 6° would
// shorten it by more than the merge tolerance, to 4°): the summary names
// it, its points near the vertex move onto a chord, both creases keep their
// drawn length, and the wedge keeps that angle. With --open-cusps 0
// the rule for lines alongside each other moves the curve's last 2.15 mm
// onto the valley, a stretch the mountain loses.
const char* kSheet200 =
    R"(<svg xmlns="http://www.w3.org/2000/svg" width="200mm" height="200mm" viewBox="0 0 200 200">)"
    R"(<rect x="0" y="0" width="200" height="200" stroke="#000"/>)";
TEST(CurvefoldMesh, ACurveEndingTangentToALineIsOpened) {
  const std::string svg = std::string(kSheet200) +
                          R"(<line id="valley" x1="100" y1="60" x2="100" y2="120" stroke="#00f" opacity="0.5"/>)"
                          R"(<path id="curve" d="M160,120 C137.5,120 100.001,82.5 100,60" stroke="#f00" )"
                          R"(opacity="0.5" fill="none"/></svg>)";
  const MeshRun on = run_mesh("cusp.svg", svg), off = run_mesh("cusp.svg", svg, "--open-cusps 0");
  ASSERT_EQ(on.status, 0) << on.err;
  ASSERT_EQ(off.status, 0) << off.err;
  EXPECT_NE(on.err.find("(a near-tangent meeting) moved onto the chord that opens the wedge: curve onto valley"),
            std::string::npos)
      << on.err;
  EXPECT_EQ(off.err.find("near-tangent meeting"), std::string::npos) << off.err;
  const auto m = cf::io::read_fold(on.dir / "mesh.fold"), raw = cf::io::read_fold(off.dir / "mesh.fold");
  const double drawn = cubic_length({160, 120}, {137.5, 120}, {100.001, 82.5}, {100, 60});
  EXPECT_NEAR(edge_length(m, 'V'), 60, 1e-9);
  EXPECT_NEAR(edge_length(m, 'M'), drawn, 1e-3 * drawn);
  EXPECT_LT(edge_length(raw, 'M'), drawn - 1);
  // The vertex is (100, 140) with y up: no triangle within 3 mm is sharper
  // than the opened wedge.
  EXPECT_GT(near(m, {100, 140}, 3).smallest_angle_deg, 3.99);
  const MeshRun bad = run_mesh("cusp.svg", svg, "--open-cusps -1");
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.files, std::vector<std::string>{"cusp.svg"});
}

// A crease curve ending tangent to the boundary's top edge, at a corner or
// part-way along it (0.05 mm inside, its end snapped there; it lost
// 1.07 mm of 90 before), is opened the same way, and the boundary never
// moves: the sheet keeps its outline, 800 mm, and the curve its length.
TEST(CurvefoldMesh, ACurveEndingTangentToTheBoundaryIsOpenedNotTheBoundary) {
  struct Drawn {
    Eigen::Vector2d c[4];  // the cubic's control points, SVG coordinates
    Eigen::Vector2d end;   // where it ends in mesh.fold (y up)
  };
  for (const Drawn& k : {Drawn{{{140, 60}, {140, 37.5}, {177.5, 0.001}, {200, 0}}, {200, 200}},
                         Drawn{{{100, 60}, {100, 37.5}, {137.5, 0.051}, {160, 0.05}}, {160, 200}}}) {
    SCOPED_TRACE(k.end.x());
    char d[128];
    std::snprintf(d, sizeof d, "M%g,%g C%g,%g %g,%g %g,%g", k.c[0].x(), k.c[0].y(), k.c[1].x(), k.c[1].y(),
                  k.c[2].x(), k.c[2].y(), k.c[3].x(), k.c[3].y());
    const std::string svg = std::string(kSheet200) + R"(<path id="curve" d=")" + d +
                            R"(" stroke="#f00" opacity="0.5" fill="none"/></svg>)";
    const MeshRun on = run_mesh("edge.svg", svg);
    ASSERT_EQ(on.status, 0) << on.err;
    EXPECT_NE(on.err.find("moved onto the chord that opens the wedge: curve onto <rect> #1"), std::string::npos)
        << on.err;
    EXPECT_EQ(on.err.find("alongside"), std::string::npos) << on.err;
    const auto m = cf::io::read_fold(on.dir / "mesh.fold");
    EXPECT_NEAR(edge_length(m, 'B'), 800, 1e-9);
    const double drawn = cubic_length(k.c[0], k.c[1], k.c[2], k.c[3]);
    EXPECT_NEAR(edge_length(m, 'M'), drawn, 1e-3 * drawn);
    EXPECT_GT(near(m, k.end, 3).smallest_angle_deg, 3.99);
  }
}

// What is no near-tangent meeting is meshed as without the rule, to the
// byte: two creases drawn 8° apart from one point (a sharp wedge of the
// design, kept at its angle), and a curve leaving the line's direction from
// a point of its own 1 mm from the line's end (two vertices 1 mm apart on a
// 200 mm sheet, 35 merge tolerances).
TEST(CurvefoldMesh, SharpWedgesAndNearbyVerticesAreNotOpened) {
  const std::string wedge = std::string(kSheet200) +
                            R"(<line id="a" x1="100" y1="60" x2="100" y2="120" stroke="#00f" opacity="0.5"/>)"
                            R"(<line id="b" x1="100" y1="60" x2="108.433" y2="120" stroke="#f00" opacity="0.5"/>)"
                            "</svg>";
  const std::string apart = std::string(kSheet200) +
                            R"(<line id="valley" x1="100" y1="60" x2="100" y2="120" stroke="#00f" opacity="0.5"/>)"
                            R"(<path id="curve" d="M161,120 C138.5,120 101.001,82.5 101,60" stroke="#f00" )"
                            R"(opacity="0.5" fill="none"/></svg>)";
  for (const auto& [name, svg] : {std::pair{"wedge.svg", wedge}, std::pair{"apart.svg", apart}}) {
    const MeshRun on = run_mesh(name, svg), off = run_mesh(name, svg, "--open-cusps 0");
    ASSERT_EQ(on.status, 0) << name << ": " << on.err;
    ASSERT_EQ(off.status, 0) << name << ": " << off.err;
    EXPECT_EQ(on.err.find("near-tangent meeting"), std::string::npos) << name << ": " << on.err;
    EXPECT_EQ(cf::read_file(on.dir / "mesh.fold"), cf::read_file(off.dir / "mesh.fold")) << name;
  }
}

// The smallest angle (degrees) between two crease edges (M or V) at the
// vertex of `doc` nearest `c`: the wedge the drawing leaves there.
double crease_wedge_at(const cf::io::FoldDocument& doc, Eigen::Vector2d c) {
  auto at = [&](int v) -> Eigen::Vector2d { return doc.vertices_coords.row(v).head<2>().transpose(); };
  int apex = 0;
  for (int v = 1; v < doc.vertices_coords.rows(); ++v)
    if ((at(v) - c).norm() < (at(apex) - c).norm()) apex = v;
  std::vector<Eigen::Vector2d> out;
  for (Eigen::Index e = 0; e < doc.edges_vertices.rows(); ++e) {
    const char k = doc.edges_assignment[e];
    if (k != 'M' && k != 'V') continue;
    const int a = doc.edges_vertices(e, 0), b = doc.edges_vertices(e, 1);
    if (a == apex || b == apex) out.push_back(at(a == apex ? b : a) - at(apex));
  }
  double wedge = 180;
  for (size_t i = 0; i < out.size(); ++i)
    for (size_t j = i + 1; j < out.size(); ++j)
      wedge = std::min(
          wedge, std::atan2(std::abs(out[i].x() * out[j].y() - out[i].y() * out[j].x()), out[i].dot(out[j])) *
                     180 / std::numbers::pi);
  return wedge;
}

// The 200 mm sheet with a valley from (100, top) to (100, 120) and a
// mountain curve of path data `d`.
std::string valley_and_curve(const std::string& d, int top = 20) {
  return std::string(kSheet200) + R"(<line id="valley" x1="100" y1=")" + std::to_string(top) +
         R"(" x2="100" y2="120" stroke="#00f" opacity="0.5"/>)"
         R"(<path id="curve" d=")" +
         d + R"(" stroke="#f00" opacity="0.5" fill="none"/></svg>)";
}

// A curve ending tangent to a straight line part-way along it (the valley
// runs on past the end): drawn on the line, 0.05, 0.1 and 0.2 mm short of
// it (within the 0.28 mm snap distance, so its end is snapped onto the
// line's inside) and 0.1 mm past it; and 0.05 and 0.1 mm short of the
// line's end (two dangling ends facing each other, further apart than the
// 0.028 mm merge tolerance). The two share no vertex until the end is
// snapped, so the near-tangent rule for two lines leaving one vertex did
// not see it, and the rule for lines alongside each other moved the curve's
// last points onto the valley: 1.04-1.07 mm of the 90 mm mountain lost
// (2.17 mm ending past it; drawn on the line the two rules in turn kept
// it), as with --open-cusps 0 still (2.15 mm drawn on it). Now the curve is
// opened from where its end lands: it keeps its drawn length within 0.1%
// (-0.033% to +0.011%), the wedge opens to at least 4° (4.5-11.6°), no
// triangle near it is sharper than the wedge, and the summary names the
// curve and the valley.
TEST(CurvefoldMesh, ACurveEndingTangentPartWayAlongALineIsOpened) {
  for (const auto& [top, end_x] :
       {std::pair{20, 100.0}, std::pair{20, 100.05}, std::pair{20, 100.1}, std::pair{20, 100.2},
        std::pair{20, 99.9}, std::pair{60, 100.05}, std::pair{60, 100.1}}) {
    SCOPED_TRACE(top);
    SCOPED_TRACE(end_x);
    char d[128];
    std::snprintf(d, sizeof d, "M160,120 C137.5,120 100.001,82.5 %.2f,60", end_x);
    const std::string svg = valley_and_curve(d, top);
    const MeshRun on = run_mesh("midway.svg", svg), off = run_mesh("midway.svg", svg, "--open-cusps 0");
    ASSERT_EQ(on.status, 0) << on.err;
    ASSERT_EQ(off.status, 0) << off.err;
    // Drawn on the line or a hair off it, points move onto the chord;
    // 0.1 mm short or more the end's own last chord already leaves the
    // line far enough once snapped, and only the snap is reported.
    const bool moves = end_x < 100.07;
    EXPECT_EQ(
        on.err.find("(a near-tangent meeting) moved onto the chord that opens the wedge: curve onto valley") !=
            std::string::npos,
        moves)
        << on.err;
    // The curve comes from x = 160: ending at x < 100 it ran past the valley.
    if (end_x > 100)
      EXPECT_NE(on.err.find("snapped onto the line they stopped short of (at most "), std::string::npos) << on.err;
    if (end_x < 100)
      EXPECT_NE(on.err.find("run a hair past a line, moved back onto it (at most "), std::string::npos) << on.err;
    if (end_x != 100) EXPECT_NE(on.err.find(" mm): curve onto valley"), std::string::npos) << on.err;
    EXPECT_EQ(on.err.find("alongside"), std::string::npos) << on.err;
    const auto m = cf::io::read_fold(on.dir / "mesh.fold"), raw = cf::io::read_fold(off.dir / "mesh.fold");
    const double drawn = cubic_length({160, 120}, {137.5, 120}, {100.001, 82.5}, {end_x, 60});
    EXPECT_NEAR(edge_length(m, 'V'), 100 + 20 - top, 1e-9);
    EXPECT_NEAR(edge_length(m, 'M'), drawn, 1e-3 * drawn);
    EXPECT_LT(edge_length(raw, 'M'), drawn - 1);
    // The end lands on (100, 140) with y up.
    const double wedge = crease_wedge_at(m, {100, 140});
    EXPECT_GT(wedge, 3.99);
    EXPECT_GE(near(m, {100, 140}, 3).smallest_angle_deg, wedge - 1e-6);
  }
}

// The smallest angle (degrees) between two drawn edges (M, V or B) meeting
// at a vertex of `doc`: the sharpest angle the input leaves.
double sharpest_drawn_wedge(const cf::io::FoldDocument& doc) {
  std::vector<std::vector<Eigen::Vector2d>> dirs(doc.vertices_coords.rows());
  for (Eigen::Index e = 0; e < doc.edges_vertices.rows(); ++e) {
    const char k = doc.edges_assignment[e];
    if (k != 'M' && k != 'V' && k != 'B') continue;
    const int a = doc.edges_vertices(e, 0), b = doc.edges_vertices(e, 1);
    const Eigen::Vector2d d = (doc.vertices_coords.row(b) - doc.vertices_coords.row(a)).head<2>().transpose();
    dirs[a].push_back(d), dirs[b].push_back(-d);
  }
  double wedge = 180;
  for (const auto& at : dirs)
    for (size_t i = 0; i < at.size(); ++i)
      for (size_t j = i + 1; j < at.size(); ++j)
        wedge =
            std::min(wedge, std::atan2(std::abs(at[i].x() * at[j].y() - at[i].y() * at[j].x()), at[i].dot(at[j])) *
                                180 / std::numbers::pi);
  return wedge;
}

// SVG arcs too gentle for a 4° chord within the snap distance of them (R over
// about 410 snap distances) ending tangent on a straight valley drawn before
// them: part-way along it, at its dangling end, and on the sheet's edge; R
// 100 and 200 mm on a 100 mm sheet (snap distance 0.141 mm), R 200 mm on a
// 400 mm one (0.566 mm). Flattened, the arc's first point lay within the
// snap distance of the valley, and the rule for lines alongside each other
// moved it there: the arc lost its first chord (R 100 mm on the 100 mm
// sheet: 12.5% of it, R 200 mm 16.7%, on the 400 mm sheet 10.0%). Now it
// keeps its length within 0.1% of the exact arc's, the valley and outline
// theirs, no line is moved alongside another, and the smallest triangle
// angle is the bound or the sharpest drawn wedge, no sharper.
TEST(CurvefoldMesh, GentleArcsEndingTangentOnALineKeepTheirLength) {
  for (const auto& [sheet, r] : {std::pair{100.0, 100.0}, std::pair{100.0, 200.0}, std::pair{400.0, 200.0}})
    for (const std::string at : {"part-way", "dangling end", "sheet's edge"}) {
      SCOPED_TRACE(at);
      SCOPED_TRACE(r);
      SCOPED_TRACE(sheet);
      const double span = 0.38 * sheet / r, c = sheet / 2;
      const bool edge = at == "sheet's edge";
      // SVG coordinates (y down): the arc ends at (c, y) bending up from the
      // valley, or down into the sheet from its top edge.
      const double y = edge ? 0 : c, bend = edge ? 1 : -1;
      char head[512], valley[256], arc[256];
      std::snprintf(head, sizeof head,
                    R"(<svg xmlns="http://www.w3.org/2000/svg" width="%gmm" height="%gmm" viewBox="0 0 %g %g">)"
                    R"(<rect x="0" y="0" width="%g" height="%g" stroke="#000"/>)",
                    sheet, sheet, sheet, sheet, sheet, sheet);
      std::snprintf(valley, sizeof valley,
                    R"(<line id="valley" x1="%g" y1="%g" x2="%g" y2="%g" stroke="#00f" )"
                    R"(opacity="0.5"/>)",
                    0.1 * sheet, c, at == "part-way" ? 0.9 * sheet : c, c);
      std::snprintf(arc, sizeof arc,
                    R"(<path id="arc" d="M%.6f,%.6f A%g,%g 0 0 %d %g,%g" stroke="#f00" opacity="0.5" )"
                    R"(fill="none"/></svg>)",
                    c - r * std::sin(span), y + bend * r * (1 - std::cos(span)), r, r, edge ? 1 : 0, c, y);
      const std::string svg = std::string(head) + (edge ? "" : valley) + arc;
      const MeshRun run = run_mesh("gentle.svg", svg);
      ASSERT_EQ(run.status, 0) << run.err;
      EXPECT_EQ(run.err.find("alongside"), std::string::npos) << run.err;
      const auto m = cf::io::read_fold(run.dir / "mesh.fold");
      EXPECT_NEAR(edge_length(m, 'M'), r * span, 1e-3 * r * span) << run.err;
      EXPECT_NEAR(edge_length(m, 'V'), edge ? 0 : (at == "part-way" ? 0.8 : 0.4) * sheet, 1e-9);
      EXPECT_NEAR(edge_length(m, 'B'), 4 * sheet, 1e-9);
      const double wedge = sharpest_drawn_wedge(m), smallest = near(m, {c, c}, sheet).smallest_angle_deg;
      EXPECT_GE(smallest, std::min(25.0, wedge) - 1e-6) << run.err;
    }
}

// A curve ending on a line part-way along it at a clear angle (20°, drawn
// on it or 0.1 mm short; 8° drawn on it) is no near-tangent meeting and
// meshes as without the rule, to the byte.
TEST(CurvefoldMesh, ACurveEndingPartWayAlongALineAtAClearAngleIsNotOpened) {
  for (const auto& [deg, end_x] : {std::pair{20.0, 100.0}, std::pair{20.0, 100.1}, std::pair{8.0, 100.0}}) {
    SCOPED_TRACE(deg);
    SCOPED_TRACE(end_x);
    const double a = deg * std::numbers::pi / 180;
    char d[128];
    std::snprintf(d, sizeof d, "M160,120 C137.5,120 %.4f,%.4f %.2f,60", end_x + 22.5 * std::sin(a),
                  60 + 22.5 * std::cos(a), end_x);
    const std::string svg = valley_and_curve(d);
    const MeshRun on = run_mesh("clear.svg", svg), off = run_mesh("clear.svg", svg, "--open-cusps 0");
    ASSERT_EQ(on.status, 0) << on.err;
    ASSERT_EQ(off.status, 0) << off.err;
    EXPECT_EQ(on.err.find("near-tangent meeting"), std::string::npos) << on.err;
    EXPECT_EQ(cf::read_file(on.dir / "mesh.fold"), cf::read_file(off.dir / "mesh.fold"));
  }
}

// Two curves leaving one point 3-4° apart (Sweet_Dreams: <path> #56's end,
// gathered onto <path> #53's start, leaves it 3.09° apart, 0.021 mm off it
// 0.39 mm on, which meshed as a 3.08° triangle among 0.017 mm edges) are
// opened like a near-tangent meeting: the wedge is narrower than the 4°
// the rule opens to at least. 200 mm sheet, merge tolerance 0.028 mm; the
// curves bend apart (radius about 10 mm) as Sweet_Dreams's do.
TEST(CurvefoldMesh, CurvesLeavingAPointFewDegreesApartAreOpened) {
  const std::string svg =
      std::string(kSheet200) +
      R"(<path id="a" d="M100,100 C93,93 85,88 75,88" stroke="#f00" opacity="0.5" fill="none"/>)"
      R"(<path id="b" d="M100,100 C92.96,93.04 90,82 88,75" stroke="#f00" opacity="0.5" )"
      R"(fill="none"/></svg>)";
  const MeshRun on = run_mesh("few.svg", svg), off = run_mesh("few.svg", svg, "--open-cusps 0");
  ASSERT_EQ(on.status, 0) << on.err;
  ASSERT_EQ(off.status, 0) << off.err;
  EXPECT_NE(on.err.find("(a near-tangent meeting) moved onto the chord that opens the wedge: b onto a"),
            std::string::npos)
      << on.err;
  const auto m = cf::io::read_fold(on.dir / "mesh.fold"), raw = cf::io::read_fold(off.dir / "mesh.fold");
  const double drawn = cubic_length({100, 100}, {93, 93}, {85, 88}, {75, 88}) +
                       cubic_length({100, 100}, {92.96, 93.04}, {90, 82}, {88, 75});
  EXPECT_NEAR(edge_length(m, 'M'), drawn, 1e-3 * drawn);
  // The vertex is (100, 100) with y up: the drawn wedge, between 3° and 4°
  // as flattened (what the rule used to leave), is opened to at least 4°.
  const Near before = near(raw, {100, 100}, 1), after = near(m, {100, 100}, 1);
  EXPECT_GT(before.smallest_angle_deg, 3);
  EXPECT_LT(before.smallest_angle_deg, 4);
  EXPECT_GT(after.smallest_angle_deg, 3.99);
  EXPECT_GT(after.shortest_edge_mm, before.shortest_edge_mm);
}

// Nearby features of a design are meshed as without the rule, to the byte:
// two concentric arcs 1 mm apart (35 merge tolerances), and two curves
// crossing at 29°.
TEST(CurvefoldMesh, CurvesApartOrCrossingAreNotOpened) {
  const std::string apart =
      std::string(kSheet200) +
      R"(<path id="a" d="M80,100 A20,20 0 0 1 120,100" stroke="#f00" opacity="0.5" fill="none"/>)"
      R"(<path id="b" d="M79,100 A21,21 0 0 1 121,100" stroke="#f00" opacity="0.5" fill="none"/></svg>)";
  const std::string crossing =
      std::string(kSheet200) +
      R"(<path id="a" d="M60,100 C80,95 120,95 140,100" stroke="#f00" opacity="0.5" fill="none"/>)"
      R"(<path id="b" d="M60,67.85 C80,75 100,85 140,113" stroke="#00f" opacity="0.5" fill="none"/></svg>)";
  for (const auto& [name, svg] : {std::pair{"apart.svg", apart}, std::pair{"crossing.svg", crossing}}) {
    const MeshRun on = run_mesh(name, svg), off = run_mesh(name, svg, "--open-cusps 0");
    ASSERT_EQ(on.status, 0) << name << ": " << on.err;
    ASSERT_EQ(off.status, 0) << name << ": " << off.err;
    EXPECT_EQ(on.err.find("near-tangent meeting"), std::string::npos) << name << ": " << on.err;
    EXPECT_EQ(cf::read_file(on.dir / "mesh.fold"), cf::read_file(off.dir / "mesh.fold")) << name;
  }
}

}  // namespace
