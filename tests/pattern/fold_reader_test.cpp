#include "pattern/fold_reader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "error_of.h"
#include "util/error.h"

namespace cf::pattern {
namespace {

using Eigen::Vector2d;

CreasePattern read(const std::string& text, PatternOptions o = {}) { return read_fold_pattern(text, "t.fold", o); }

std::string error_of(const std::string& text, PatternOptions o = {}) {
  return test::error_message([&] { read(text, o); });
}

// A unit square with one diagonal, as FOLD files draw it.
const char* kSquare = R"json({
  "file_spec": 1.1, "frame_classes": ["creasePattern"],
  "vertices_coords": [[0,0],[1,0],[1,1],[0,1]],
  "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2]],
  "edges_assignment": ["B","B","B","B","V"],
  "edges_foldAngle": [0,0,0,0,90],
  "faces_vertices": [[0,1,2],[0,2,3]]
})json";

// The warnings other than the note on a unitless sheet under 10 mm, which
// the unit squares of these tests all get (FoldReader.UnitlessSmallSheet).
std::vector<std::string> other_warnings(const CreasePattern& cp) {
  std::vector<std::string> out;
  for (const auto& w : cp.warnings)
    if (!w.starts_with("no physical unit")) out.push_back(w);
  return out;
}

double signed_area(const std::vector<Vector2d>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i)
    a += p[i].x() * p[(i + 1) % p.size()].y() - p[i].y() * p[(i + 1) % p.size()].x();
  return a / 2;
}

TEST(FoldReader, TwoDimensionalCreasePattern) {
  auto cp = read(kSquare);
  ASSERT_EQ(cp.lines.size(), 5u);
  for (const auto& l : cp.lines) {
    EXPECT_EQ(l.points.size(), 2u);
    EXPECT_FALSE(l.closed);
  }
  EXPECT_EQ(cp.lines[0].kind, LineKind::Boundary);
  EXPECT_EQ(cp.lines[4].kind, LineKind::Valley);
  EXPECT_DOUBLE_EQ(cp.lines[4].fold_angle_deg, 90);
  EXPECT_EQ(cp.lines[4].source, "edges_vertices[4]");
  EXPECT_EQ(cp.lines[2].points[0], Vector2d(1, 1));
  EXPECT_TRUE(other_warnings(cp).empty());
}

TEST(FoldReader, MissingFoldAngleIsPlusMinus180ByAssignment) {
  auto cp = read(R"json({"vertices_coords": [[0,0],[1,0],[1,1],[0,1]],
    "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2],[1,3]],
    "edges_assignment": ["B","B","B","B","V","M"]})json");
  EXPECT_DOUBLE_EQ(cp.lines[4].fold_angle_deg, 180);
  EXPECT_DOUBLE_EQ(cp.lines[5].fold_angle_deg, -180);
  EXPECT_EQ(cp.lines[0].fold_angle_deg, 0);
  // null entries (Origami Simulator writes them) count as missing.
  auto nulls = read(R"json({"vertices_coords": [[0,0],[1,0],[1,1]],
    "edges_vertices": [[0,1],[1,2],[2,0]], "edges_assignment": ["M","V","B"],
    "edges_foldAngle": [null, -30, null]})json");
  EXPECT_DOUBLE_EQ(nulls.lines[0].fold_angle_deg, -180);
  EXPECT_DOUBLE_EQ(nulls.lines[1].fold_angle_deg, 30);  // sign from the assignment, with a warning
  ASSERT_EQ(other_warnings(nulls).size(), 1u);
  EXPECT_EQ(other_warnings(nulls)[0],
            "edges_foldAngle sign disagrees with the assignment (valley +, mountain -) on 1 edges "
            "(first: "
            "edges_foldAngle[1]); the assignment was kept");
}

TEST(FoldReader, AssignmentLetters) {
  auto cp = read(R"json({"vertices_coords": [[0,0],[1,0],[1,1],[0,1]],
    "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2],[1,3]],
    "edges_assignment": ["B","C","F","J","U","m"]})json");
  ASSERT_EQ(cp.lines.size(), 5u);  // J (join) edges are dropped
  EXPECT_EQ(cp.lines[1].kind, LineKind::Cut);
  EXPECT_EQ(cp.lines[2].kind, LineKind::Facet);
  EXPECT_EQ(cp.lines[3].kind, LineKind::Unassigned);
  EXPECT_EQ(cp.lines[3].source, "edges_vertices[4]");
  EXPECT_EQ(cp.lines[4].kind, LineKind::Mountain);
}

TEST(FoldReader, MissingAssignmentIsUnassigned) {
  auto cp = read(R"json({"vertices_coords": [[0,0],[1,0],[1,1]], "edges_vertices": [[0,1],[1,2],[2,0]]})json");
  for (const auto& l : cp.lines) EXPECT_EQ(l.kind, LineKind::Unassigned);
  ASSERT_EQ(other_warnings(cp).size(), 1u);
  EXPECT_EQ(other_warnings(cp)[0], "no edges_assignment: every edge read as unassigned (U)");
}

// A writer that gives fold angles but no assignments (both are optional in
// FOLD) says M or V by the angle's sign: valleys positive, mountains
// negative, zero for flat, unassigned and border edges. Read as all U, such
// a file had nothing to fold ("no mountain or valley crease").
TEST(FoldReader, MissingAssignmentIsTakenFromTheFoldAngleSign) {
  auto cp = read(R"json({"frame_unit": "mm", "vertices_coords": [[0,0],[100,0],[100,100],[0,100],[50,0],[50,100]],
    "edges_vertices": [[0,4],[4,1],[1,2],[2,5],[5,3],[3,0],[4,5],[0,2]],
    "edges_foldAngle": [0,0,0,0,0,null,90,-120]})json");
  std::map<LineKind, int> kinds;
  for (const auto& l : cp.lines) ++kinds[l.kind];
  EXPECT_EQ(kinds[LineKind::Valley], 1);
  EXPECT_EQ(kinds[LineKind::Mountain], 1);
  EXPECT_EQ(kinds[LineKind::Unassigned] + kinds[LineKind::Valley] + kinds[LineKind::Mountain],
            static_cast<int>(cp.lines.size()));
  EXPECT_DOUBLE_EQ(cp.length(LineKind::Valley), 100);
  EXPECT_DOUBLE_EQ(cp.length(LineKind::Mountain), 100 * std::sqrt(2.0));
  for (const auto& l : cp.lines) {
    if (l.kind == LineKind::Valley) EXPECT_EQ(l.fold_angle_deg, 90);
    if (l.kind == LineKind::Mountain) EXPECT_EQ(l.fold_angle_deg, -120);
  }
  EXPECT_EQ(cp.warnings,
            std::vector<std::string>{"no edges_assignment: edges read by the sign of edges_foldAngle, 1 "
                                     "as valleys (+), 1 as mountains (-), the other 6 as unassigned (U)"});
}

TEST(FoldReader, Units) {
  auto in = read(R"json({"frame_unit": "in", "vertices_coords": [[0,0],[1,0]], "edges_vertices": [[0,1]],
    "edges_assignment": ["V"]})json");
  EXPECT_DOUBLE_EQ(in.length(LineKind::Valley), 25.4);
  auto cm = read(R"json({"frame_unit": "cm", "vertices_coords": [[0,0],[1,0]], "edges_vertices": [[0,1]],
    "edges_assignment": ["V"]})json");
  EXPECT_DOUBLE_EQ(cm.length(LineKind::Valley), 10);
  auto unit = read(
      R"json({"frame_unit": "unit", "vertices_coords": [[0,0],[2,0]], "edges_vertices": [[0,1]],
    "edges_assignment": ["V"]})json");
  EXPECT_DOUBLE_EQ(unit.length(LineKind::Valley), 2);  // "unit" is read as mm
  PatternOptions o;
  o.width_mm = 150;
  EXPECT_DOUBLE_EQ(read(kSquare, o).length(LineKind::Boundary), 600);
  EXPECT_EQ(error_of(
                R"json({"frame_unit": "furlong", "vertices_coords": [[0,0],[1,0]], "edges_vertices": [[0,1]],
    "edges_assignment": ["V"]})json"),
            "t.fold: unknown frame_unit \"furlong\" (frame_unit)");
}

// "unit" (or no unit) is read as mm; a sheet that makes under 10 mm across,
// as a unit square does, is named with its size and the option that sizes it.
TEST(FoldReader, UnitlessSmallSheetIsNamedWithItsSize) {
  const std::string note =
      "no physical unit (no frame_unit): read as mm, a 1 x 1 mm sheet; --width-mm gives it its size";
  EXPECT_EQ(read(kSquare).warnings, std::vector<std::string>{note});
  auto unit = read(R"json({"frame_unit": "unit", "vertices_coords": [[0,0],[2,0],[2,0.5]],
    "edges_vertices": [[0,1],[1,2]], "edges_assignment": ["V","M"]})json");
  EXPECT_EQ(unit.warnings,
            std::vector<std::string>{"no physical unit (frame_unit \"unit\"): read as mm, a 2 x 0.5 mm "
                                     "sheet; --width-mm gives it its size"});
  // A sheet of paper's size, a given unit, or a width given: no note.
  const char* big = R"json({"vertices_coords": [[0,0],[200,0],[200,150]], "edges_vertices": [[0,1],[1,2]],
    "edges_assignment": ["V","M"]})json";
  EXPECT_TRUE(read(big).warnings.empty());
  EXPECT_TRUE(read(R"json({"frame_unit": "in", "vertices_coords": [[0,0],[1,0]], "edges_vertices": [[0,1]],
    "edges_assignment": ["V"]})json")
                  .warnings.empty());
  PatternOptions o;
  o.width_mm = 150;
  EXPECT_TRUE(read(kSquare, o).warnings.empty());
}

// Only mountains and valleys are driven; a fold angle on any other edge (a U
// crease, which folds freely, or a facet) is ignored, and the file is told so.
TEST(FoldReader, FoldAngleOnAnEdgeThatIsNotDrivenIsNamed) {
  auto cp = read(R"json({"frame_unit": "mm", "vertices_coords": [[0,0],[100,0],[100,100],[0,100]],
    "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2],[1,3]],
    "edges_assignment": ["B","B","B","B","U","F"], "edges_foldAngle": [0,0,0,0,90,-45]})json");
  EXPECT_EQ(cp.lines[4].kind, LineKind::Unassigned);
  EXPECT_EQ(cp.lines[4].fold_angle_deg, 0);
  EXPECT_EQ(cp.warnings,
            std::vector<std::string>{
                "edges_foldAngle ignored on 2 edges that are not M or V (first: edges_foldAngle[4]): "
                "only mountains and valleys are driven, U creases fold freely; assign M or V to drive "
                "them"});
  // Zero and null angles on them are what writers put there: nothing to say.
  auto quiet = read(R"json({"frame_unit": "mm", "vertices_coords": [[0,0],[100,0],[100,100],[0,100]],
    "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2]],
    "edges_assignment": ["B","B","B","B","U"], "edges_foldAngle": [0,0,0,null,0]})json");
  EXPECT_TRUE(quiet.warnings.empty());
}

// FOLD's fold angles are degrees; a writer that stores radians gives a
// flat-folded valley as 3.14159, which folds 3.14 degrees. Such a file is
// named (values kept as written); whole degrees and larger angles are not.
TEST(FoldReader, FoldAnglesThatLookLikeRadiansAreNamed) {
  const auto with_angles = [](const std::string& angles) {
    return read(R"json({"frame_unit": "mm", "vertices_coords": [[0,0],[100,0],[100,100],[0,100],[50,0],[50,100]],
      "edges_vertices": [[0,4],[4,1],[1,2],[2,5],[5,3],[3,0],[4,5],[0,2]],
      "edges_assignment": ["B","B","B","B","B","B","V","M"], "edges_foldAngle": )json" +
                angles + "}");
  };
  const auto radians = with_angles("[0,0,0,0,0,0,3.14159,-1.5708]");
  EXPECT_EQ(radians.lines[6].fold_angle_deg, 3.14159);
  EXPECT_EQ(radians.warnings, std::vector<std::string>{
                                  "every mountain and valley edges_foldAngle lies within ±π (largest 3.14159 at "
                                  "edges_foldAngle[6]): FOLD gives degrees, so they fold at most 3.14159°; if "
                                  "the file's writer stored radians, multiply them by 180/π"});
  EXPECT_TRUE(with_angles("[0,0,0,0,0,0,3,-2]").warnings.empty());         // whole degrees
  EXPECT_TRUE(with_angles("[0,0,0,0,0,0,3.14159,-90]").warnings.empty());  // one beyond π
  EXPECT_TRUE(with_angles("[0,0,0,0,0,0,0.25,-0.125]").warnings.empty());  // too small to be a fold in radians
  EXPECT_TRUE(with_angles("[0,0,0,0,0,0,null,null]").warnings.empty());    // none given: ±180
}

TEST(FoldReader, OrigamiSimulatorXZPlaneIsProjectedWithFacesCounterClockwise) {
  // The square in x,0,z, faces drawn counter-clockwise as seen from +y.
  auto cp = read(
      R"json({"frame_classes": ["foldedForm"], "vertices_coords": [[0,0,0],[0,0,1],[1,0,1],[1,0,0]],
    "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2]], "edges_assignment": ["B","B","B","B","M"],
    "faces_vertices": [[0,1,2],[0,2,3]]})json");
  ASSERT_EQ(cp.lines.size(), 5u);
  EXPECT_NEAR(cp.length(LineKind::Boundary), 4, 1e-12);
  // The faces come out counter-clockwise in the 2-D pattern.
  std::vector<Vector2d> tri{cp.lines[0].points[0], cp.lines[1].points[0], cp.lines[2].points[0]};
  EXPECT_GT(signed_area(tri), 0);
  ASSERT_EQ(other_warnings(cp).size(), 1u);
  EXPECT_EQ(other_warnings(cp)[0], "labelled foldedForm but flat and unfolded; read as a crease pattern");
  // Reversed faces flip the projection so they are still counter-clockwise.
  auto rev = read(R"json({"vertices_coords": [[0,0,0],[0,0,1],[1,0,1],[1,0,0]],
    "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2]], "edges_assignment": ["B","B","B","B","M"],
    "faces_vertices": [[2,1,0],[3,2,0]]})json");
  std::vector<Vector2d> tri2{rev.lines[1].points[1], rev.lines[0].points[1], rev.lines[0].points[0]};
  EXPECT_GT(signed_area(tri2), 0);
}

TEST(FoldReader, TiltedPlaneIsProjected) {
  // The unit square rotated 30° about the x axis: lengths survive the projection.
  const double c = std::cos(std::numbers::pi / 6), s = std::sin(std::numbers::pi / 6);
  char buf[512];
  std::snprintf(buf, sizeof buf,
                R"json({"vertices_coords": [[0,0,0],[1,0,0],[1,%.17g,%.17g],[0,%.17g,%.17g]],
    "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2]], "edges_assignment": ["B","B","B","B","V"]})json",
                c, s, c, s);
  auto cp = read(buf);
  EXPECT_NEAR(cp.length(LineKind::Boundary), 4, 1e-12);
  EXPECT_NEAR(cp.length(LineKind::Valley), std::sqrt(2.0), 1e-12);
}

TEST(FoldReader, FoldedFormsAreRefused) {
  // Off the plane.
  EXPECT_EQ(error_of(R"json({"vertices_coords": [[0,0,0],[1,0,0],[1,1,0],[0,1,0.5]],
    "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2]], "edges_assignment": ["B","B","B","B","V"]})json"),
            "t.fold: is a folded state, not a crease pattern: its vertices leave their best-fit "
            "plane by up to 0.131 mm "
            "(vertices_coords)");
  // Flat-folded: the square folded along its diagonal, one face flipped.
  EXPECT_EQ(error_of(
                R"json({"frame_classes": ["foldedForm"], "vertices_coords": [[0,0],[1,0],[0,0],[0,1]],
    "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[1,3]], "edges_assignment": ["B","B","B","B","V"],
    "faces_vertices": [[0,1,3],[1,2,3]]})json"),
            "t.fold: is a folded state, not a crease pattern: some faces are flipped over (flat-folded) "
            "(faces_vertices)");
  // Same orientation but stacked on one another.
  EXPECT_EQ(error_of(R"json({"vertices_coords": [[0,0],[1,0],[1,1],[0.5,0.2]],
    "edges_vertices": [[0,1],[1,2],[2,0],[0,3]], "edges_assignment": ["B","B","B","V"],
    "faces_vertices": [[0,1,2],[0,1,2]]})json"),
            "t.fold: is a folded state, not a crease pattern: its faces overlap (faces_vertices)");
  // No faces, labelled folded, vertices on top of one another.
  EXPECT_EQ(error_of(R"json({"frame_classes": ["foldedForm"], "vertices_coords": [[0,0],[1,0],[0,0]],
    "edges_vertices": [[0,1],[1,2]], "edges_assignment": ["V","B"]})json"),
            "t.fold: is a folded state, not a crease pattern: labelled foldedForm and vertices lie on "
            "one another "
            "(vertices_coords)");
}

// Rabbit Ear saves a folded model as a folded key frame and a
// creasePattern frame holding only the flat vertices_coords, inheriting the
// edges: that frame is the crease pattern.
TEST(FoldReader, CreasePatternFrameUnderAFoldedKeyFrame) {
  const char* kFoldedWithFrame = R"json({
    "file_spec": 1.1, "frame_classes": ["foldedForm"],
    "vertices_coords": [[0,0,0],[1,0,0],[1,0,1],[0,0,0.5]],
    "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2]],
    "edges_assignment": ["B","B","B","B","M"],
    "edges_foldAngle": [0,0,0,0,-90],
    "faces_vertices": [[0,1,2],[0,2,3]],
    "file_frames": [
      {"frame_classes": ["foldedForm"], "frame_parent": 0, "frame_inherit": true, "vertices_coords": [[0,0],[1,0],[1,1],[1,1]]},
      {"frame_classes": ["creasePattern"], "frame_parent": 0, "frame_inherit": true, "frame_unit": "cm",
       "vertices_coords": [[0,0],[1,0],[1,1],[0,1]]}
    ]
  })json";
  auto cp = read(kFoldedWithFrame);
  ASSERT_EQ(cp.lines.size(), 5u);
  EXPECT_EQ(cp.lines[4].kind, LineKind::Mountain);
  EXPECT_EQ(cp.lines[4].fold_angle_deg, -90);
  EXPECT_LT((cp.lines[4].points[1] - Vector2d(10, 10)).norm(), 1e-12);  // the frame's own unit, cm
  EXPECT_EQ(cp.warnings.front(),
            "the key frame is not the crease pattern; read file_frames[1] (frame_classes creasePattern)");
  // A frame that does not inherit brings its own edges; file_ keys still apply.
  const char* kOwnEdges = R"json({
    "file_spec": 1.1, "frame_classes": ["foldedForm"],
    "vertices_coords": [[0,0,0],[1,0,1]], "edges_vertices": [[0,1]], "edges_assignment": ["V"],
    "file_frames": [{"frame_classes": ["creasePattern"], "vertices_coords": [[0,0],[2,0],[2,2]],
                     "edges_vertices": [[0,1],[1,2],[2,0]], "edges_assignment": ["B","V","B"]}]
  })json";
  auto own = read(kOwnEdges);
  ASSERT_EQ(own.lines.size(), 3u);
  EXPECT_EQ(own.lines[1].kind, LineKind::Valley);
  // Its faults are named in the frame.
  const char* kBadFrame = R"json({
    "frame_classes": ["foldedForm"], "vertices_coords": [[0,0,0],[1,0,1]], "edges_vertices": [[0,1]],
    "file_frames": [{"frame_classes": ["creasePattern"], "frame_parent": 0, "frame_inherit": true,
                     "vertices_coords": [[0,0]]}]
  })json";
  EXPECT_EQ(error_of(kBadFrame),
            "t.fold: index 1 out of range (1 vertices) (file_frames[0] with what it inherits: "
            "edges_vertices[0][1])");
  // A folded key frame without such a frame is still refused.
  EXPECT_NE(error_of(R"json({"frame_classes": ["foldedForm"],
    "vertices_coords": [[0,0,0],[1,0,0],[1,1,1],[0,1,0]], "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2]],
    "edges_assignment": ["B","B","B","B","V"]})json")
                .find("is a folded state"),
            std::string::npos);
}

TEST(FoldReader, BadInput) {
  EXPECT_EQ(error_of(""), "t.fold: empty file");
  EXPECT_EQ(error_of(R"json({"vertices_coords": [], "edges_vertices": []})json"),
            "t.fold: no vertices (vertices_coords)");
  EXPECT_EQ(error_of(R"json({"vertices_coords": [[0,0]], "edges_vertices": []})json"),
            "t.fold: no edges and no faces (edges_vertices)");
  EXPECT_EQ(error_of(R"json({"edges_vertices": [[0,1]], "edges_assignment": ["V"]})json"),
            "t.fold: no vertices_coords, yet edges_vertices refers to vertices (edges_vertices)");
  EXPECT_EQ(error_of(R"json({"faces_vertices": [[0,1,2]]})json"),
            "t.fold: no vertices_coords, yet faces_vertices refers to vertices (faces_vertices)");
  EXPECT_EQ(
      error_of(
          R"json({"vertices_coords": [[0,0],[0,0]], "edges_vertices": [[0,1]], "edges_assignment": ["V"]})json"),
      "t.fold: edge of zero length (vertices 0 and 1) (edges_vertices[0])");
  EXPECT_EQ(
      error_of(
          R"json({"vertices_coords": [[0,0],[1,0]], "edges_vertices": [[0,1]], "edges_assignment": ["B"]})json"),
      "t.fold: no creases: every edge is B, F or C; --unassigned-when-no-creases reads the F edges as unassigned "
      "creases (edges_assignment)");
  EXPECT_EQ(
      error_of(
          R"json({"vertices_coords": [[0,0],[2e7,0]], "edges_vertices": [[0,1]], "edges_assignment": ["V"]})json"),
      "t.fold: coordinate out of range (|x| > 1e7 mm) (vertices_coords)");
  // The file layer's own checks come through with their JSON paths.
  EXPECT_NE(
      error_of(R"json({"vertices_coords": [[0,0],[1,0]], "edges_vertices": [[0,5]]})json").find("edges_vertices"),
      std::string::npos);
  EXPECT_NE(error_of("{ nope").find("t.fold: "), std::string::npos);
}

// The lines of cp by kind letter, each as its two end points' vertex
// numbers in `coords` order ("0-2"), sorted.
std::map<char, std::set<std::string>> sides_by_kind(const CreasePattern& cp, const std::vector<Vector2d>& coords) {
  auto vertex = [&](const Vector2d& p) {
    for (size_t i = 0; i < coords.size(); ++i)
      if ((coords[i] - p).norm() < 1e-12) return static_cast<int>(i);
    return -1;
  };
  std::map<char, std::set<std::string>> out;
  for (const Line& l : cp.lines) {
    int a = vertex(l.points.front()), b = vertex(l.points.back());
    if (a > b) std::swap(a, b);
    out[static_cast<char>(l.kind)].insert(std::to_string(a) + "-" + std::to_string(b));
  }
  return out;
}

// FOLD lets a file list faces without edges: the sides of one face are the
// boundary, a side two faces share is an unassigned crease.
TEST(FoldReaderFaces, EdgesAreTakenFromFacesWhenTheFileHasNone) {
  const std::vector<Vector2d> coords = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}};
  const std::string vertices = R"("vertices_coords": [[0,0],[1,0],[2,0],[2,1],[1,1],[0,1]])";
  // Two squares and, as some writers add, the outer face the other way round.
  for (const std::string faces : {R"([[0,1,4,5],[1,2,3,4]])", R"([[0,1,4,5],[1,2,3,4],[0,5,4,3,2,1]])"}) {
    SCOPED_TRACE(faces);
    const CreasePattern cp = read("{" + vertices + R"(, "faces_vertices": )" + faces + "}");
    const auto kinds = sides_by_kind(cp, coords);
    ASSERT_EQ(kinds.size(), 2u);
    EXPECT_EQ(kinds.at('B'), (std::set<std::string>{"0-1", "1-2", "2-3", "3-4", "4-5", "0-5"}));
    EXPECT_EQ(kinds.at('U'), (std::set<std::string>{"1-4"}));
    ASSERT_EQ(other_warnings(cp).size(), 1u);
    EXPECT_EQ(other_warnings(cp)[0],
              "no edges_vertices: 7 edges taken from faces_vertices, 6 on one face read as boundary (B), 1 "
              "between two faces as unassigned (U)");
  }
  // A side three faces share is not a sheet; the message names the face.
  EXPECT_EQ(error_of(R"({"vertices_coords": [[0,0],[1,0],[0,1],[0,-1],[1,1]],
    "faces_vertices": [[0,1,2],[1,0,3],[0,1,4]]})"),
            "t.fold: the side 0-1 is shared by 3 or more faces (not a sheet) (faces_vertices[2])");
}

TEST(FoldReader, UnassignedWhenNoCreasesTurnsFacetsIntoHinges) {
  PatternOptions o;
  o.unassigned_when_no_creases = true;
  auto cp = read(R"json({"vertices_coords": [[0,0],[1,0],[1,1]], "edges_vertices": [[0,1],[1,2],[2,0]],
    "edges_assignment": ["B","B","F"]})json",
                 o);
  EXPECT_EQ(cp.lines[2].kind, LineKind::Unassigned);
}

}  // namespace
}  // namespace cf::pattern

namespace cf::pattern {
namespace {

TEST(FoldReaderFaces, AnOuterFaceIsNotAFlippedLayer) {
  // The square's two triangles plus the outer face, listed clockwise.
  auto cp = read(R"json({"vertices_coords": [[0,0],[1,0],[1,1],[0,1]],
    "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2]], "edges_assignment": ["B","B","B","B","V"],
    "faces_vertices": [[0,1,2],[0,2,3],[3,2,1,0]]})json");
  EXPECT_EQ(cp.lines.size(), 5u);
  // A clockwise face of another size is still a flipped layer.
  EXPECT_NE(error_of(R"json({"vertices_coords": [[0,0],[1,0],[1,1],[0,1]],
    "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2]], "edges_assignment": ["B","B","B","B","V"],
    "faces_vertices": [[0,1,2],[0,2,3],[2,1,0]]})json")
                .find("flipped"),
            std::string::npos);
}

}  // namespace
}  // namespace cf::pattern

namespace cf::pattern {
namespace {

TEST(FoldReaderPlane, SinglePrecisionNoiseIsStillFlat) {
  auto cp = read(R"json({"vertices_coords": [[0,0,1e-8],[100,0,-2e-8],[100,100,0],[0,100,3e-8]],
    "edges_vertices": [[0,1],[1,2],[2,3],[3,0],[0,2]], "edges_assignment": ["B","B","B","B","V"]})json");
  EXPECT_NEAR(cp.length(LineKind::Valley), 100 * std::sqrt(2.0), 1e-6);
}

}  // namespace
}  // namespace cf::pattern
