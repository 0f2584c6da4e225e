#include "mesh/crease_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <set>

#include "error_of.h"
#include "hooked_hub.h"
#include "io/fold_document.h"
#include "io/triangle_mesh_check.h"
#include "mesh_invariants.h"
#include "util/error.h"

namespace cf::mesh {
namespace {

using pattern::CreasePattern;
using pattern::Line;
using pattern::LineKind;
using testing::expect_mesh_invariants;
using Vec = Eigen::Vector2d;

Line line(std::vector<Vec> pts, LineKind kind, double angle, std::string source, bool closed = false) {
  Line l;
  l.points = std::move(pts);
  l.kind = kind;
  l.fold_angle_deg = angle;
  l.source = std::move(source);
  l.closed = closed;
  return l;
}

Line square(double x0, double y0, double size, std::string source, LineKind kind = LineKind::Boundary) {
  return line({{x0, y0}, {x0 + size, y0}, {x0 + size, y0 + size}, {x0, y0 + size}}, kind, 0, std::move(source),
              true);
}

std::vector<Vec> arc(Vec c, double r, double a0, double a1, int n) {
  std::vector<Vec> p;
  for (int i = 0; i <= n; ++i) {
    const double t = a0 + (a1 - a0) * i / n;
    p.emplace_back(c.x() + r * std::cos(t), c.y() + r * std::sin(t));
  }
  return p;
}

CreasePattern pattern_of(std::vector<Line> lines) {
  CreasePattern p;
  p.file = "test.svg";
  p.lines = std::move(lines);
  return p;
}

CreaseMesh checked_mesh(const CreasePattern& p, const MeshOptions& o, const std::string& name) {
  CreaseMesh m = crease_mesh(p, o);
  expect_mesh_invariants(p, o, m, name);
  return m;
}

std::string error_of(const CreasePattern& p, const MeshOptions& o = {}) {
  return test::error_message([&] { crease_mesh(p, o); });
}

TEST(CreaseMesh, SingleStraightValley) {
  auto p = pattern_of({square(0, 0, 100, "sheet"), line({{0, 0}, {100, 100}}, LineKind::Valley, 90, "crease")});
  auto m = checked_mesh(p, {}, "diagonal");
  EXPECT_NEAR(m.summary.of(LineKind::Valley).length_mm, 100 * std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(m.summary.sheet_area_mm2, 1e4, 1e-6);
  EXPECT_NEAR(m.summary.of(LineKind::Boundary).length_mm, 400, 1e-9);
  EXPECT_GE(m.summary.smallest_angle_deg, 25 - 1e-9);
  for (int e = 0; e < m.E.rows(); ++e)
    if (m.assignment[e] == 'V') {
      EXPECT_EQ(m.fold_angle(e), 90);
      EXPECT_EQ(m.sources[m.edge_source[e]], "crease");
    }
}

TEST(CreaseMesh, ConcentricArcsAlternate) {
  std::vector<Line> lines{square(-50, -50, 100, "sheet")};
  for (int i = 1; i <= 4; ++i)
    lines.push_back(line(arc({-50, -50}, 20.0 * i, 0, std::numbers::pi / 2, 40),
                         i % 2 ? LineKind::Mountain : LineKind::Valley, i % 2 ? -120 : 120,
                         "arc" + std::to_string(i)));
  auto p = pattern_of(lines);
  checked_mesh(p, {}, "arcs");
  MeshOptions fine;
  fine.max_edge_mm = 2;
  fine.min_angle_deg = 28;
  checked_mesh(p, fine, "arcs fine");
}

TEST(CreaseMesh, CrossingCreasesSplitAtTheirIntersection) {
  auto p = pattern_of({square(0, 0, 10, "sheet"), line({{0, 0}, {10, 10}}, LineKind::Mountain, -180, "a"),
                       line({{0, 10}, {10, 0}}, LineKind::Valley, 180, "b"),
                       line({{0, 3}, {10, 3.0000001}}, LineKind::Unassigned, 0, "c")});
  auto m = checked_mesh(p, {}, "cross");
  bool centre = false;
  for (int v = 0; v < m.V.rows(); ++v) centre |= (m.V.row(v) - Eigen::RowVector2d(5, 5)).norm() < 1e-12;
  EXPECT_TRUE(centre);
}

TEST(CreaseMesh, NoBoundaryMeansUnionOfBoundedFaces) {
  // A triangle of creases with a crease through it and a tail sticking out.
  auto p = pattern_of({line({{0, 0}, {10, 0}, {5, 8}}, LineKind::Mountain, -90, "tri", true),
                       line({{5, -3}, {5, 8}}, LineKind::Valley, 90, "cut through")});
  auto m = crease_mesh(p, {});
  EXPECT_NEAR(m.summary.sheet_area_mm2, 40, 1e-9);
  EXPECT_NEAR(m.summary.of(LineKind::Boundary).length_mm, 10 + 2 * std::hypot(5, 8), 1e-9);
  EXPECT_NEAR(m.summary.of(LineKind::Valley).length_mm, 8, 1e-9);
  ASSERT_FALSE(m.summary.warnings.empty());
  EXPECT_NE(m.summary.warnings[0].find("cut through"), std::string::npos) << m.summary.warnings[0];
}

// Two parts of the sheet touching at one point (squares corner to corner):
// each part has its own copy of that vertex, so every vertex is one fan of
// triangles, as the folder requires.
TEST(CreaseMesh, SheetPartsTouchingAtAPointGetAVertexEach) {
  auto p = pattern_of({square(0, 0, 10, "a"), square(10, 10, 10, "b"),
                       line({{0, 10}, {10, 0}}, LineKind::Valley, 90, "va"),
                       line({{10, 20}, {20, 10}}, LineKind::Mountain, -90, "mb")});
  auto m = checked_mesh(p, {}, "kissing squares");
  EXPECT_NEAR(m.summary.sheet_area_mm2, 200, 1e-9);
  int at_corner = 0;
  for (int v = 0; v < m.V.rows(); ++v)
    if ((m.V.row(v) - Eigen::RowVector2d(10, 10)).norm() < 1e-12) ++at_corner;
  EXPECT_EQ(at_corner, 2);
  Eigen::MatrixX3d V3 = Eigen::MatrixX3d::Zero(m.V.rows(), 3);
  V3.leftCols(2) = m.V;
  EXPECT_EQ(test::error_message([&] { io::check_triangle_mesh(V3, m.F, "mesh"); }), "");
}

// An empty cut-out: a region enclosed by boundary lines that only boundary
// lines touch from inside stays a hole, even with creases running up to it
// from outside.
TEST(CreaseMesh, EmptyCutOutKeepsItsHole) {
  auto p = pattern_of({square(0, 0, 100, "outer"), square(30, 30, 40, "hole"),
                       line({{0, 50}, {30, 50}}, LineKind::Valley, 90, "v left"),
                       line({{70, 50}, {100, 50}}, LineKind::Valley, 90, "v right")});
  auto m = checked_mesh(p, {}, "cut-out");
  EXPECT_NEAR(m.summary.sheet_area_mm2, 1e4 - 1600, 1e-6);
  EXPECT_NEAR(m.summary.of(LineKind::Valley).length_mm, 60, 1e-9);
  EXPECT_NEAR(m.summary.of(LineKind::Boundary).length_mm, 400 + 160, 1e-9);
  for (int f = 0; f < m.F.rows(); ++f) {
    const Eigen::RowVector2d c = (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))) / 3;
    EXPECT_FALSE(c.x() > 30 && c.x() < 70 && c.y() > 30 && c.y() < 70);
  }
}

// Nested outlines crossed by a crease (rulings drawn in the boundary colour):
// every strip the crease crosses is sheet, not every other one, and the
// inner black lines are flat lines of it, with a warning naming them.
TEST(CreaseMesh, NestedOutlinesCrossedByCreasesKeepEveryStrip) {
  std::vector<Line> lines{square(0, 0, 100, "outer")};
  for (int i = 1; i <= 4; ++i)
    lines.push_back(square(10.0 * i, 10.0 * i, 100 - 20.0 * i, "ring" + std::to_string(i)));
  lines.push_back(line({{0, 50}, {100, 50}}, LineKind::Valley, 90, "v"));
  auto p = pattern_of(lines);
  auto m = checked_mesh(p, {}, "nested");
  EXPECT_NEAR(m.summary.sheet_area_mm2, 1e4, 1e-6);
  EXPECT_NEAR(m.summary.of(LineKind::Valley).length_mm, 100, 1e-9);
  EXPECT_NEAR(m.summary.of(LineKind::Boundary).length_mm, 400, 1e-9);
  bool warned = false;
  for (const auto& w : m.summary.warnings)
    warned |= w.find("kept as facet lines") != std::string::npos && w.find("ring2") != std::string::npos;
  EXPECT_TRUE(warned);
}

// Three nested outlines and a crease lying wholly inside the ring between
// the second and the third: that ring is sheet too; with the crease in the
// outer ring instead, the ring nothing but black lines touches is a hole.
TEST(CreaseMesh, ACreaseEndingInARegionMakesItSheet) {
  auto p = pattern_of({square(0, 0, 100, "outer"), square(20, 20, 60, "mid"), square(40, 40, 20, "inner"),
                       line({{25, 50}, {35, 50}}, LineKind::Mountain, -90, "m")});
  auto m = checked_mesh(p, {}, "ending");
  // mid's ring (level 2) has the crease: sheet; inner (level 3) is sheet by parity.
  EXPECT_NEAR(m.summary.sheet_area_mm2, 1e4, 1e-6);
  EXPECT_NEAR(m.summary.of(LineKind::Mountain).length_mm, 10, 1e-9);
  auto empty = pattern_of({square(0, 0, 100, "outer"), square(20, 20, 60, "mid"), square(40, 40, 20, "inner"),
                           line({{5, 50}, {15, 50}}, LineKind::Mountain, -90, "m")});
  EXPECT_NEAR(checked_mesh(empty, {}, "empty ring").summary.sheet_area_mm2, 1e4 - 3600 + 400, 1e-6);
}

// A crease drawn a little further short of a line than the snap distance
// (0.141 mm on a 100 mm sheet) stays apart from it, and the strip of paper
// left at its end holds the fold: a held-out pleat drawn 0.15-0.3 mm short of
// the sheet's edge folded nothing (every line 90° behind its schedule at 90°,
// the report "complete"), and the summary said nothing. Now such ends, up to
// three snap distances short, are named with their gap; an end the snapping
// closes, one stopping well inside the sheet and a curve's own end are not.
TEST(CreaseMesh, CreaseEndsJustBeyondTheSnapDistanceAreNamed) {
  auto p = pattern_of({square(0, 0, 100, "outer"), line({{20, 0.25}, {20, 99.75}}, LineKind::Mountain, -90, "m1"),
                       line({{40, 0.05}, {40, 99.95}}, LineKind::Valley, 90, "snapped"),
                       line({{60, 5}, {60, 95}}, LineKind::Mountain, -90, "inside"),
                       line(arc({80, 50}, 10, -1.5, 1.5, 60), LineKind::Valley, 90, "curve")});
  auto m = checked_mesh(p, {}, "short ends");
  ASSERT_NEAR(m.summary.snap_tolerance_mm, 0.1414, 1e-4);
  std::vector<std::string> named;
  for (const auto& w : m.summary.warnings)
    if (w.find("stop short") != std::string::npos) named.push_back(w);
  ASSERT_EQ(named.size(), 1u);
  EXPECT_EQ(named[0].rfind("2 crease end(s) stop short of a line by more than the snap distance (0.1414 mm)", 0),
            0u)
      << named[0];
  EXPECT_NE(named[0].find("m1 (0.25 mm short of outer)"), std::string::npos) << named[0];
  EXPECT_EQ(named[0].find("snapped"), std::string::npos) << named[0];
  EXPECT_EQ(named[0].find("inside"), std::string::npos) << named[0];
  EXPECT_EQ(named[0].find("curve"), std::string::npos) << named[0];
  EXPECT_NEAR(m.summary.of(LineKind::Mountain).length_mm, 99.5 + 90, 1e-9);  // as drawn: nothing moved
}

// A crease that crosses a line and runs on a little past it, further than
// the snap distance, does meet that line: its end is a stub beyond it, not a
// gap. A held-out 20 mm sheet whose two mountains were drawn 0.05 mm past the
// curved valley they end on was told they "stop short of" it and "stay apart
// from it". Such ends are named in a warning of their own, and the stub is
// kept flat: as a crease it folded with its line and bent the paper at its
// end (that sheet at 90°: 0.42% strain, its lines 51° behind; drawn to end on
// the curve, 0.031% and on schedule). One short of the same line still reads
// as short, and stays a crease.
TEST(CreaseMesh, CreaseEndsRunningPastALineAreNotCalledShort) {
  auto p = pattern_of({square(0, 0, 100, "outer"), line({{0, 50}, {100, 50}}, LineKind::Valley, 90, "v"),
                       line({{20, 0}, {20, 50.25}}, LineKind::Mountain, -90, "past"),
                       line({{60, 0}, {60, 49.75}}, LineKind::Mountain, -90, "short")});
  auto m = checked_mesh(p, {}, "past ends");
  ASSERT_NEAR(m.summary.snap_tolerance_mm, 0.1414, 1e-4);
  std::vector<std::string> short_of, past;
  for (const auto& w : m.summary.warnings) {
    if (w.find("stop short") != std::string::npos) short_of.push_back(w);
    if (w.find("run past") != std::string::npos) past.push_back(w);
  }
  ASSERT_EQ(short_of.size(), 1u);
  EXPECT_NE(short_of[0].find("short (0.25 mm short of v)"), std::string::npos) << short_of[0];
  EXPECT_EQ(short_of[0].find("past"), std::string::npos) << short_of[0];
  ASSERT_EQ(past.size(), 1u);
  EXPECT_EQ(
      past[0].rfind("1 crease end(s) run past a line they meet by more than the snap distance (0.1414 mm): the "
                    "stub beyond it is dropped, the crease ending where it crosses, since as a crease the stub "
                    "would fold with its line and bend the paper at its end: past (0.25 mm past v)",
                    0),
      0u)
      << past[0];
  EXPECT_NEAR(m.summary.of(LineKind::Mountain).length_mm, 50 + 49.75, 1e-9);  // the stub dropped, nothing moved
  EXPECT_EQ(m.summary.of(LineKind::Facet).length_mm, 0);
  // No vertex is left where the stub ended: the crease stops at the crossing.
  for (Eigen::Index i = 0; i < m.V.rows(); ++i)
    EXPECT_GT((m.V.row(i) - Eigen::RowVector2d(20, 50.25)).norm(), 0.1) << m.V.row(i);
}

// A drawing exact but for the arithmetic's rounding is not reported as
// repaired: a diagonal through the sheet's corners and a valley ending on it
// (a T-junction) are met within 1e-14 mm, which the summary called "routed
// through a point they missed by a hair" and "snapped onto the line they
// stopped short of" (held-out drawings from Inkscape and Illustrator: T-junctions
// and lines through corners, drawn exactly). A real 0.05 mm miss is still named.
TEST(CreaseMesh, ExactMeetingsAreNotReportedAsRepairs) {
  // The diagonal y = 120 - x from corner to corner; "tee" ends on it at (60, 60),
  // "vee" turns on it at (35, 85): on it but for the rounding of the foot.
  auto exact = [](double tee_end) {
    return pattern_of({square(10, 10, 100, "outer"),
                       line({{10, 110}, {110, 10}}, LineKind::Mountain, -90, "diagonal"),
                       line({{60, 10}, {60, tee_end}}, LineKind::Valley, 90, "tee"),
                       line({{20, 110}, {35, 85}, {50, 110}}, LineKind::Valley, 90, "vee")});
  };
  auto m = checked_mesh(exact(60), {}, "exact");
  for (const auto& c : m.summary.cleaned) ADD_FAILURE() << c;
  EXPECT_NEAR(m.summary.of(LineKind::Mountain).length_mm, 100 * std::sqrt(2.0), 1e-9);
  auto n = checked_mesh(exact(59.95), {}, "missed");
  ASSERT_EQ(n.summary.cleaned.size(), 1u);
  EXPECT_EQ(
      n.summary.cleaned[0].rfind(
          "1 dangling end(s) snapped onto the line they stopped short of (at most 0.035 mm): tee onto diagonal",
          0),
      0u)
      << n.summary.cleaned[0];
}

// A crease end a hair past the line it meets (within the snap distance) is
// moved back onto it and said to have run past, not to have stopped short;
// one a hair short is said to stop short. Either way the crease ends on the
// line: its length is the drawn length to the line.
TEST(CreaseMesh, EndsRunAHairPastAreNotCalledShort) {
  auto drawn = [](double m1_end, double m2_end) {
    return pattern_of({square(0, 0, 100, "sheet"), line({{50, 0}, {50, 100}}, LineKind::Valley, 90, "v1"),
                       line({{0, 30}, {m1_end, 30}}, LineKind::Mountain, -90, "m1"),
                       line({{0, 70}, {m2_end, 70}}, LineKind::Mountain, -90, "m2")});
  };
  auto m = checked_mesh(drawn(50.05, 49.95), {}, "both");
  ASSERT_EQ(m.summary.cleaned.size(), 2u);
  EXPECT_EQ(m.summary.cleaned[0],
            "1 dangling end(s) snapped onto the line they stopped short of (at most 0.05 mm): m2 onto v1");
  EXPECT_EQ(m.summary.cleaned[1],
            "1 dangling end(s) run a hair past a line, moved back onto it (at most 0.05 mm): m1 onto v1");
  EXPECT_NEAR(m.summary.of(LineKind::Mountain).length_mm, 100, 1e-9);
  auto past = checked_mesh(drawn(50.1, 50.02), {}, "past");
  ASSERT_EQ(past.summary.cleaned.size(), 1u);
  EXPECT_EQ(past.summary.cleaned[0].rfind(
                "2 dangling end(s) run a hair past a line, moved back onto it (at most 0.1 mm)", 0),
            0u)
      << past.summary.cleaned[0];
  EXPECT_NEAR(past.summary.of(LineKind::Mountain).length_mm, 100, 1e-9);
}

TEST(CreaseMesh, CutsOpenTheSheet) {
  // A slit inside the sheet and a cut from edge to edge.
  auto p = pattern_of({square(0, 0, 100, "sheet"), line({{20, 20}, {50, 60}, {80, 20}}, LineKind::Cut, 0, "slit"),
                       line({{0, 90}, {100, 90}}, LineKind::Cut, 0, "strip"),
                       line({{10, 10}, {90, 10}}, LineKind::Valley, 90, "v")});
  auto m = checked_mesh(p, {}, "cuts");
  EXPECT_NEAR(m.summary.of(LineKind::Cut).length_mm, 2 * (100 + 2 * 50), 1e-9);
  // Each side of the slit has its own vertices except the slit's two ends.
  int at_end = 0, at_apex = 0;
  for (int v = 0; v < m.V.rows(); ++v) {
    at_end += (m.V.row(v) - Eigen::RowVector2d(20, 20)).norm() < 1e-12;
    at_apex += (m.V.row(v) - Eigen::RowVector2d(50, 60)).norm() < 1e-12;
  }
  EXPECT_EQ(at_end, 1);
  EXPECT_EQ(at_apex, 2);
}

TEST(CreaseMesh, OneSegmentCutStillOpens) {
  auto p = pattern_of({square(0, 0, 10, "sheet"), line({{4, 5}, {6, 5}}, LineKind::Cut, 0, "slit")});
  MeshOptions o;
  o.max_edge_mm = 100;  // no refinement of the slit
  auto m = checked_mesh(p, o, "short slit");
  EXPECT_NEAR(m.summary.of(LineKind::Cut).length_mm, 4, 1e-9);
}

TEST(CreaseMesh, GapsAndDuplicatesWithinToleranceAreClosed) {
  // A crease ending 1 µm short of the boundary, one overshooting it a little,
  // a duplicated crease and endpoints that nearly coincide.
  auto p = pattern_of({square(0, 0, 100, "sheet"), line({{0.001, 30}, {100, 30}}, LineKind::Valley, 90, "short"),
                       line({{-0.002, 60}, {100.002, 60}}, LineKind::Mountain, -90, "long"),
                       line({{50, 0}, {50, 30.0005}}, LineKind::Valley, 90, "dup1"),
                       line({{50, 0}, {50, 30}}, LineKind::Valley, 90, "dup2")});
  MeshOptions o;
  o.merge_tolerance_mm = 0.01;
  auto m = crease_mesh(p, o);
  EXPECT_NEAR(m.summary.of(LineKind::Valley).length_mm, 130, 1e-2);
  EXPECT_NEAR(m.summary.of(LineKind::Mountain).length_mm, 100, 1e-2);
  // The short crease's end is on the outline (which bends through it by
  // 1 µm): no dangling end, no sliver between it and the boundary.
  int end = 0;
  for (int v = 0; v < m.V.rows(); ++v)
    if ((m.V.row(v) - Eigen::RowVector2d(0.001, 30)).norm() <
        (m.V.row(end) - Eigen::RowVector2d(0.001, 30)).norm())
      end = v;
  int boundary = 0, valley = 0;
  for (int e = 0; e < m.E.rows(); ++e)
    if (m.E(e, 0) == end || m.E(e, 1) == end) boundary += m.assignment[e] == 'B', valley += m.assignment[e] == 'V';
  EXPECT_EQ(boundary, 2);
  EXPECT_EQ(valley, 1);
  EXPECT_LT((m.V.row(end) - Eigen::RowVector2d(0.001, 30)).norm(), 0.01);
}

// Facet lines drawn through a hub where four of them meet, two missing it by
// 0.02 and 0.03 mm (more than the merge tolerance, 0.014 mm here): they are
// routed through the hub instead of crossing its lines in a cluster of
// points micrometres apart (Origami Simulator's curvedPleatSimple has one).
TEST(CreaseMesh, LinesMissingAHubByAHairGoThroughIt) {
  const Vec hub(50, 50);
  std::vector<Line> lines{square(0, 0, 100, "sheet")};
  for (const Vec& end : {Vec(0, 0), Vec(100, 0), Vec(100, 100), Vec(0, 100)})
    lines.push_back(line({hub, end}, LineKind::Facet, 0, "spoke"));
  lines.push_back(line({{0, 50.02}, {100, 50.02}}, LineKind::Facet, 0, "across"));
  lines.push_back(line({{50.03, 0}, {49.97, 100}}, LineKind::Facet, 0, "down"));
  auto p = pattern_of(lines);
  auto m = checked_mesh(p, MeshOptions{}, "hub");
  double shortest = INFINITY;
  for (int e = 0; e < m.E.rows(); ++e)
    shortest = std::min(shortest, (m.V.row(m.E(e, 0)) - m.V.row(m.E(e, 1))).norm());
  EXPECT_GT(shortest, 0.5);
  // The hub is one vertex with eight facet edges: four spokes, and both
  // passing lines on either side.
  int at_hub = -1;
  for (int v = 0; v < m.V.rows(); ++v)
    if ((m.V.row(v) - hub.transpose()).norm() < 1e-9) at_hub = v;
  ASSERT_GE(at_hub, 0);
  int facets = 0;
  for (int e = 0; e < m.E.rows(); ++e)
    if ((m.E(e, 0) == at_hub || m.E(e, 1) == at_hub) && m.assignment[e] == 'F') ++facets;
  EXPECT_EQ(facets, 8);
}

TEST(CreaseMesh, NoTriangleOnTwoCreases) {
  // Creases fanning out of one vertex at 40°, 60° and 90°.
  std::vector<Line> lines{square(0, 0, 50, "sheet")};
  const double deg[] = {0, 40, 100, 190};
  for (double d : deg) {
    const double t = d * std::numbers::pi / 180;
    lines.push_back(line({{25, 25}, {25 + 20 * std::cos(t), 25 + 20 * std::sin(t)}}, LineKind::Mountain, -90,
                         "ray" + std::to_string(int(d))));
  }
  auto p = pattern_of(lines);
  MeshOptions o;
  o.max_edge_mm = 200;  // coarse: refinement alone would leave triangles on two rays
  o.min_angle_deg = 0;
  auto m = checked_mesh(p, o, "fan");
  EXPECT_GT(m.summary.crease_pair_splits, 0);
}

// Three creases from the middle of a square at 90° and 135° apart: the
// triangle refinement leaves on two of them is split on its free side,
// which divides only the angles facing that side, so every triangle keeps
// the 25° bound (its incentre would halve all of its angles: 22.5° here).
TEST(CreaseMesh, SplitsOfTrianglesOnTwoCreasesKeepTheAngleBound) {
  auto p = pattern_of({square(0, 0, 100, "sheet"), line({{50, 50}, {100, 50}}, LineKind::Mountain, -90, "east"),
                       line({{50, 50}, {50, 0}}, LineKind::Valley, 90, "south"),
                       line({{50, 50}, {0, 100}}, LineKind::Valley, 90, "north-west")});
  const MeshOptions o;
  const CreaseMesh m = checked_mesh(p, o, "three creases");
  ASSERT_GT(m.summary.crease_pair_splits, 0);
  EXPECT_GE(m.summary.smallest_angle_deg, o.min_angle_deg);
}

TEST(CreaseMesh, SameInputSameBytes) {
  std::vector<Line> lines{square(0, 0, 80, "sheet")};
  for (int i = 1; i <= 3; ++i)
    lines.push_back(
        line(arc({40, -40}, 30.0 + 15 * i, 0.6, 2.5, 60), LineKind::Valley, 100, "a" + std::to_string(i)));
  auto p = pattern_of(lines);
  const std::string a = io::fold_text(mesh_fold_document(crease_mesh(p, {}), "t"));
  const std::string b = io::fold_text(mesh_fold_document(crease_mesh(p, {}), "t"));
  EXPECT_EQ(a, b);
  auto doc = io::parse_fold(a, "mesh.fold");
  EXPECT_EQ(doc.frame_classes, std::vector<std::string>{"creasePattern"});
  EXPECT_EQ(doc.frame_unit, "mm");
  EXPECT_EQ(doc.vertices_coords.cols(), 2);
  EXPECT_EQ(doc.edges_assignment.size(), static_cast<size_t>(doc.edges_vertices.rows()));
  EXPECT_TRUE(doc.extra.count("curvefold:edges_source"));
  EXPECT_TRUE(doc.extra.count("curvefold:sources"));
}

TEST(CreaseMesh, BadPatternsAreRefused) {
  EXPECT_EQ(error_of(pattern_of({line({{0, 0}, {10, 0}, {20, 5}}, LineKind::Valley, 90, "v")})),
            "test.svg: lines enclose no area");
  EXPECT_EQ(error_of(pattern_of({line({{0, 0}, {10, 0}}, LineKind::Boundary, 0, "b"),
                                 line({{0, 0}, {10, 10}}, LineKind::Valley, 90, "v"),
                                 line({{10, 0}, {10, 10}}, LineKind::Valley, 90, "w")})),
            "test.svg: boundary lines enclose no area");
  EXPECT_EQ(error_of(pattern_of({line({{0, 0}, {10, 0}}, LineKind::Valley, 90, "v"),
                                 line({{20, 0}, {30, 0}}, LineKind::Mountain, -90, "m")})),
            "test.svg: the pattern has zero area (all its lines lie on one straight line)");
  EXPECT_EQ(error_of(pattern_of({line({{1, 1}, {1, 1}}, LineKind::Valley, 90, "v")})),
            "test.svg: the pattern has zero area (all its points coincide)");
  EXPECT_EQ(error_of(pattern_of({square(0, 0, 1, "s"), line({{0, 0}, {NAN, 1}}, LineKind::Valley, 90, "path3")})),
            "test.svg: coordinate is not finite (path3)");
  EXPECT_EQ(error_of(pattern_of({})), "test.svg: no lines to mesh");
}

}  // namespace
}  // namespace cf::mesh

namespace cf::mesh {
namespace {

TEST(CreaseMesh, RunawayRefinementIsCappedWithAWarning) {
  CreasePattern p;
  p.file = "test.svg";
  p.lines = {square(0, 0, 100, "sheet"), line({{0, 0}, {100, 100}}, LineKind::Valley, 90, "v")};
  MeshOptions o;
  o.max_edge_mm = 0.5;
  o.max_vertices = 500;
  const auto m = crease_mesh(p, o);
  ASSERT_EQ(m.summary.warnings.size(), 1u);
  EXPECT_EQ(m.summary.warnings[0].rfind("refinement stopped at ", 0), 0u) << m.summary.warnings[0];
  EXPECT_LE(m.summary.vertices, 520);
  // Still a valid mesh of the whole sheet.
  EXPECT_NEAR(m.summary.sheet_area_mm2, 1e4, 1e-6);
  EXPECT_NEAR(m.summary.of(LineKind::Valley).length_mm, 100 * std::sqrt(2.0), 1e-9);
}

}  // namespace
}  // namespace cf::mesh

namespace cf::mesh {
namespace {

using testing::sharpest_input_angle;

// A curve leaving a straight crease tangentially (an arc of radius 50 mm
// drawn in 2° chords): its first chord makes 1° with the crease, a sliver.
// Cleaning moves the arc's points within the snap distance onto the crease,
// so the two share that stretch, the summary names both, and no triangle is
// sharper than the angle the cleaned lines make. The arc is a facet line:
// where two creases meet at a sharp angle, the triangle between them is
// split (no triangle on two creases), which halves that angle, and a
// stretch two creases share counts for one of them only.
TEST(CreaseMesh, NearTangentCurveEndsAreMerged) {
  std::vector<Vec> arc_pts;
  for (int i = 0; i <= 45; ++i) {
    const double t = 2.0 * i * std::numbers::pi / 180;
    arc_pts.emplace_back(50 + 50 * std::sin(t), 50 + 50 * (1 - std::cos(t)));
  }
  auto p = pattern_of({square(0, 0, 100, "sheet"), line({{0, 50}, {100, 50}}, LineKind::Valley, 90, "straight"),
                       line(arc_pts, LineKind::Facet, 0, "tangent-arc")});
  const auto m = checked_mesh(p, {}, "tangent");
  bool named = false;
  for (const auto& c : m.summary.cleaned) named |= c.find("tangent-arc onto straight") != std::string::npos;
  EXPECT_TRUE(named) << (m.summary.cleaned.empty() ? "nothing cleaned" : m.summary.cleaned[0]);
  const double input = sharpest_input_angle(m);
  EXPECT_GT(input, 2.0);  // the 1° wedge at the tangent point is gone
  EXPECT_GE(m.summary.smallest_angle_deg, std::min(input, m.summary.min_angle_deg) - 1e-6);
}

// The min-angle rule: every triangle keeps the bound, except next to an
// input angle smaller than it, and none is sharper than that input angle.
TEST(CreaseMesh, NoTriangleSharperThanTheBoundOrTheInput) {
  for (double deg : {10.0, 20.0, 40.0}) {
    const double t = deg * std::numbers::pi / 180;
    auto p = pattern_of({square(0, 0, 100, "sheet"),
                         line({{0, 0}, {100, 100 * std::tan(t)}}, LineKind::Valley, 90, "a"),
                         line({{0, 0}, {100, 0}}, LineKind::Boundary, 0, "b")});
    const auto m = checked_mesh(p, {}, "wedge " + std::to_string(deg));
    const double input = sharpest_input_angle(m);
    EXPECT_NEAR(input, deg, 1e-6);
    EXPECT_GE(m.summary.smallest_angle_deg, std::min(input, m.summary.min_angle_deg) - 1e-6) << deg;
  }
}

// A cluster of drawn lines (huffmanTower's two facet hubs 0.25 mm apart, each
// a fan of lines 9° apart): CGAL's terminator leaves a triangle whose
// circumcentre encroaches a reduced cluster's segment unrefined, and here
// left ones of 2.44° (hubs 0.05 mm apart) and 4.86° (0.1 mm) beside the link
// between the hubs, whatever the fans' angle (30°, 9°, 5°). A triangle
// sharper than the drawing's sharpest angle, or than the bound, is refined
// regardless, so none is sharper than the fans' angle or the bound.
TEST(CreaseMesh, ClustersOfDrawnLinesLeaveNoTriangleSharperThanTheInput) {
  for (int lines_per_fan : {4, 11, 19})
    for (double gap : {0.05, 0.1}) {
      const double step = 90.0 / (lines_per_fan - 1);
      const Vec a(50, 50), b(50 + gap, 50);
      std::vector<Line> lines = {square(0, 0, 100, "sheet"), line({a, b}, LineKind::Facet, 0, "link"),
                                 line({b, b + Vec(0, -30)}, LineKind::Mountain, -90, "stem")};
      for (int i = 0; i < lines_per_fan; ++i) {  // b's fan from 0° to 90°, a's from 90° + step to 180°
        const double t = step * i * std::numbers::pi / 180;
        const Vec d(std::cos(t), std::sin(t));
        lines.push_back(line({b, b + 4.7 * d}, LineKind::Facet, 0, "b" + std::to_string(i)));
        if (i > 0)
          lines.push_back(line({a, a + 4.7 * Vec(-d.y(), d.x())}, LineKind::Facet, 0, "a" + std::to_string(i)));
      }
      const std::string name = std::to_string(lines_per_fan) + " lines, " + std::to_string(gap) + " mm apart";
      const auto m = checked_mesh(pattern_of(lines), {}, name);
      const double input = sharpest_input_angle(m);
      EXPECT_NEAR(input, step, 1e-6) << name;
      EXPECT_GE(m.summary.smallest_angle_deg, std::min(input, m.summary.min_angle_deg) - 1e-6) << name;
    }
}

// One mesh vertex exactly at `hub` and no other within 0.1 mm of it.
void expect_one_vertex_at(const CreaseMesh& m, Vec hub) {
  int at_hub = 0, near = 0;
  for (int v = 0; v < m.V.rows(); ++v) {
    const double d = (Vec(m.V.row(v).transpose()) - hub).norm();
    at_hub += d < 1e-9;
    near += d >= 1e-9 && d < 0.1;
  }
  EXPECT_EQ(at_hub, 1);
  EXPECT_EQ(near, 0) << "vertices within 0.1 mm of the hub";
}

// A hub drawn as two junctions a hair apart (HexSpiralTess: a valley ends
// 0.075 mm short of the hub of five other creases, on a mountain running on
// to it) is one vertex: the junction with fewer lines moves onto the other,
// and the summary names the line that joined them. (Gathering off: by
// default the five ends there are gathered first, onto near_hub where three
// of them meet, and `link`'s last segment, from the hub it passes to
// near_hub, is left 0.02 mm long; see gathered_ends.)
TEST(CreaseMesh, JunctionsAHairApartAreJoined) {
  const Vec hub(50, 50), near_hub = hub + Vec(0.02, 0);  // merge tolerance 0.0141 mm here
  auto p =
      pattern_of({square(0, 0, 100, "sheet"), line({{10, 50}, hub, near_hub}, LineKind::Mountain, -90, "link"),
                  line({hub, {50, 90}}, LineKind::Mountain, -90, "up"),
                  line({hub, {50, 10}}, LineKind::Mountain, -90, "down"),
                  line({near_hub, {90, 80}}, LineKind::Valley, 90, "a"),
                  line({near_hub, {90, 20}}, LineKind::Valley, 90, "b")});
  MeshOptions no_gathering;
  no_gathering.gather_ends = 0;
  const auto m = checked_mesh(p, no_gathering, "two junctions");
  bool named = false;
  for (const auto& c : m.summary.cleaned) named |= c.find("joined to it: link") != std::string::npos;
  EXPECT_TRUE(named) << (m.summary.cleaned.empty() ? "nothing cleaned" : m.summary.cleaned.back());
  expect_one_vertex_at(m, hub);
}

// Lines overshooting a junction by a hair (comet: two valleys crossing at a
// hub run on 0.033 mm past it, one onto a facet line's end) end at it: a
// line's last segment under twice the merge tolerance from a junction folds
// onto it, with the other line ending there, and the summary names the
// stubs. The valleys lose only the stubs' length. By default the ends there
// are a vertex drawn as scattered ends and are gathered first (`up` and
// `x2` onto x1's end, where the facet starts), and the stub left joins the
// crossing: the same vertex at the hub, the same valley length.
TEST(CreaseMesh, StubsAHairPastAJunctionFoldOntoIt) {
  const Vec hub(50, 50);
  const Vec d1 = Vec(1, 1).normalized(), d2 = Vec(1, -1).normalized();
  const double stub = 0.02;  // merge tolerance 0.0141 mm here
  auto p = pattern_of({square(0, 0, 100, "sheet"),
                       line({hub - 30 * d1, hub, hub + stub * d1}, LineKind::Valley, 90, "x1"),
                       line({hub - 30 * d2, hub, hub + stub * d2}, LineKind::Valley, 90, "x2"),
                       line({hub, hub + Vec(0, 30)}, LineKind::Mountain, -90, "up"),
                       line({hub + stub * d1, hub + stub * d1 + Vec(30, 0)}, LineKind::Facet, 0, "facet")});
  MeshOptions no_gathering;
  no_gathering.gather_ends = 0;
  for (const bool gathering : {false, true}) {
    SCOPED_TRACE(gathering ? "gathering" : "not gathering");
    const auto m = checked_mesh(p, gathering ? MeshOptions{} : no_gathering, "stubs");
    std::string stubs, gathered;
    for (const auto& c : m.summary.cleaned) {
      if (c.find("stub(s) a hair past a junction folded onto it") != std::string::npos) stubs = c;
      if (c.find("gathered onto one") != std::string::npos) gathered = c;
    }
    if (gathering) {
      EXPECT_NE(gathered.find("2 line end(s)"), std::string::npos) << gathered;
      EXPECT_NE(gathered.find("x2, up"), std::string::npos) << gathered;
    } else {
      EXPECT_NE(stubs.find("2 stub(s)"), std::string::npos) << stubs;
      EXPECT_NE(stubs.find("x1"), std::string::npos) << stubs;
      EXPECT_NE(stubs.find("x2"), std::string::npos) << stubs;
    }
    expect_one_vertex_at(m, hub);
    EXPECT_NEAR(m.summary.of(LineKind::Valley).length_mm, 60, 1e-9);
  }
}

// Two creases meeting at a sharp angle inside the sheet (a mountain and a
// valley leaving one vertex, as huffmanTower's 4.6° pairs): under twice the
// bound the triangle filling the wedge between them is kept whole, so no
// triangle at their vertex is sharper than the creases' own angle (a split at
// its incentre halved it); at twice the bound or more the wedge is split as
// any triangle on two creases, leaving at least the bound there. Away from
// the vertices inserted after refinement (strip splits, which halve the
// angles of the triangle they split), every triangle keeps the bound or, if
// the input is sharper, that input angle.
TEST(CreaseMesh, TwoCreasesAtASharpAngleKeepTheirAngle) {
  for (double deg : {4.6, 10.0, 20.0, 40.0, 60.0}) {
    const double t = deg * std::numbers::pi / 180;
    const Vec o(20, 50);
    auto p =
        pattern_of({square(0, 0, 100, "sheet"),
                    line({o, o + 70 * Vec(std::cos(t / 2), std::sin(t / 2))}, LineKind::Valley, 90, "v"),
                    line({o, o + 70 * Vec(std::cos(t / 2), -std::sin(t / 2))}, LineKind::Mountain, -90, "m")});
    const auto m = checked_mesh(p, {}, "sharp pair " + std::to_string(deg));
    const double input = sharpest_input_angle(m);
    EXPECT_NEAR(input, deg, 1e-6);
    const double bound = m.summary.min_angle_deg;
    const std::set<int> split(m.crease_split_vertices.begin(), m.crease_split_vertices.end());
    double at_apex = 180, elsewhere = 180;
    for (int f = 0; f < m.F.rows(); ++f) {
      const bool by_split = split.count(m.F(f, 0)) || split.count(m.F(f, 1)) || split.count(m.F(f, 2));
      for (int k = 0; k < 3; ++k) {
        const double a = testing::corner_angle_deg(m, f, k);
        if ((Vec(m.V.row(m.F(f, k)).transpose()) - o).norm() < 1e-9) at_apex = std::min(at_apex, a);
        if (!by_split) elsewhere = std::min(elsewhere, a);
      }
    }
    if (deg < 2 * bound) {
      EXPECT_NEAR(at_apex, deg, 1e-6) << deg;
      EXPECT_GT(m.summary.sharp_wedges, 0) << deg;
    } else {
      EXPECT_GE(at_apex, bound - 1e-6) << deg;
      EXPECT_EQ(m.summary.sharp_wedges, 0) << deg;
    }
    EXPECT_GE(elsewhere, std::min(input, bound) - 1e-6) << deg;
    if (deg < bound) {
      EXPECT_NEAR(elsewhere, input, 1e-6) << deg;
    }
  }
}

// A crease drawn along the drawn outline (huffmanTower's mountains run 12 mm
// along its boundary): its edges are boundary, but they keep the crease as
// their source, so its drawn length is not lost from mesh.fold.
TEST(CreaseMesh, ACreaseOnTheOutlineKeepsItsLength) {
  auto p = pattern_of({square(0, 0, 100, "sheet"), line({{0, 0}, {60, 0}}, LineKind::Mountain, -90, "on-edge"),
                       line({{0, 50}, {100, 50}}, LineKind::Valley, 90, "inside")});
  const auto m = checked_mesh(p, {}, "outline crease");
  double from_crease = 0;
  for (int e = 0; e < m.E.rows(); ++e)
    if (m.edge_source[e] == 1) {
      EXPECT_EQ(m.assignment[e], 'B');
      from_crease += (m.V.row(m.E(e, 0)) - m.V.row(m.E(e, 1))).norm();
    }
  EXPECT_NEAR(from_crease, 60, 1e-9);
  EXPECT_NEAR(m.summary.of(LineKind::Boundary).length_mm, 400, 1e-9);
  EXPECT_EQ(m.summary.of(LineKind::Mountain).edges, 0);
}

// Triangles next to a curved crease are sized by its radius: the chords of
// the mesh edges along a 10 mm arc are at most sqrt(24 ε) R long, while a
// 500 mm arc (straighter than the max edge needs) gets the max edge.
TEST(CreaseMesh, TrianglesNextToATightCurveAreSmaller) {
  auto p = pattern_of({square(0, 0, 100, "sheet"),
                       line(arc({50, 0}, 10, 0, std::numbers::pi, 180), LineKind::Valley, 90, "tight"),
                       line(arc({50, -450}, 500, 1.47, 1.67, 100), LineKind::Mountain, -90, "wide")});
  MeshOptions o;
  const auto m = checked_mesh(p, o, "tight");
  const double h = std::sqrt(24 * o.curvature_strain) * 10;
  EXPECT_GT(m.summary.size_sources, 0);
  EXPECT_NEAR(m.summary.smallest_size_mm, std::max(h, m.summary.max_edge_mm / 8), 0.05 * h);
  // Triangles touching the tight arc: their longest edge within the graded bound.
  double longest_near = 0;
  for (int f = 0; f < m.F.rows(); ++f) {
    const Eigen::RowVector2d c = (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))) / 3;
    if (std::abs((c - Eigen::RowVector2d(50, 0)).norm() - 10) > 0.5) continue;
    for (int k = 0; k < 3; ++k)
      longest_near = std::max(longest_near, (m.V.row(m.F(f, k)) - m.V.row(m.F(f, (k + 1) % 3))).norm());
  }
  EXPECT_GT(longest_near, 0);
  EXPECT_LE(longest_near, m.summary.smallest_size_mm + 0.3 * 1.0 + 1e-9);
  MeshOptions off = o;
  off.curvature_strain = 0;
  off.end_size_ratio = 0;
  EXPECT_LT(checked_mesh(p, off, "ungraded").summary.triangles, m.summary.triangles);
}

}  // namespace
}  // namespace cf::mesh

namespace cf::mesh {
namespace {

// The length of a polyline.
double polyline_length(const std::vector<Vec>& p) {
  double l = 0;
  for (size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

// A mountain curve touching a straight valley tangentially, drawn in 1°
// chords of R 1.5 mm, so that 7 of its points on each side lie within the
// merge tolerance (0.0141 mm here) of the valley (the chord from the touch
// point to the first point beyond makes 3.9° with it, so no line runs
// alongside it): once ending on it (as scale's mountains do), once passing
// it in its middle. Routing the valley through
// each of those points made the two share a stretch and took it off the
// mountain; now they meet at one point (the curve's end, or its point nearest
// the valley), the curve's other points there move onto the chord to it, and
// both creases keep their drawn length. (The curve's own points near its
// free end are no snap target for that end either: snapping onto them cut
// its last chords off.)
TEST(CreaseMesh, CurveTouchingALineTangentiallyKeepsItsLength) {
  for (const bool ends_on_it : {true, false}) {
    std::vector<Vec> pts;
    for (int i = ends_on_it ? 0 : -60; i <= 60; ++i) {
      const double t = 1.0 * i * std::numbers::pi / 180;
      pts.emplace_back(50 + 1.5 * std::sin(t), 50 + 1.5 * (1 - std::cos(t)));
    }
    auto p = pattern_of({square(0, 0, 100, "sheet"), line({{0, 50}, {100, 50}}, LineKind::Valley, 90, "straight"),
                         line(pts, LineKind::Mountain, -90, "touching")});
    const auto m = checked_mesh(p, {}, ends_on_it ? "ending tangent" : "touching tangent");
    EXPECT_NEAR(m.summary.of(LineKind::Valley).length_mm, 100, 1e-5) << ends_on_it;
    std::string cleaned;
    for (const auto& c : m.summary.cleaned) cleaned += c + "; ";
    // Less only what the chord across the band saves: it spans the 8° the
    // curve turns there, (8°)² / 24 of 0.21 mm, 1.7e-4 mm (once per side).
    EXPECT_NEAR(m.summary.of(LineKind::Mountain).length_mm, polyline_length(pts), 4e-4) << cleaned;
    bool named = false;
    for (const auto& c : m.summary.cleaned) named |= c.find("tangentially") != std::string::npos;
    EXPECT_TRUE(named) << (m.summary.cleaned.empty() ? "nothing cleaned" : m.summary.cleaned[0]);
  }
}

// A mountain arc (R 20 mm, 1° chords) ending tangent to a straight valley
// part-way along it, drawn on it or 0.05 mm short of it (the snap distance
// is 0.141 mm here): opened from where its end lands, it keeps its drawn
// length within 0.1%, with every invariant of the mesh, the summary names
// both lines, and the wedge it leaves is at least 4°; with the rule off the
// rule for lines alongside each other takes part of its length. (At R 50 mm
// no chord opening 4° stays within the snap distance of the arc: 0.154 mm.)
TEST(CreaseMesh, ACurveEndingTangentPartWayAlongALineKeepsItsLength) {
  for (const double short_by : {0.0, 0.05}) {
    SCOPED_TRACE(short_by);
    std::vector<Vec> pts;
    for (int i = 0; i <= 90; ++i) {
      const double t = 1.0 * i * std::numbers::pi / 180;
      pts.emplace_back(50 + 20 * std::sin(t), 50 + short_by + 20 * (1 - std::cos(t)));
    }
    const auto p =
        pattern_of({square(0, 0, 100, "sheet"), line({{10, 50}, {90, 50}}, LineKind::Valley, 90, "straight"),
                    line(pts, LineKind::Mountain, -90, "arc")});
    const auto m = checked_mesh(p, {}, "ending tangent part-way");
    std::string cleaned;
    for (const auto& c : m.summary.cleaned) cleaned += c + "; ";
    EXPECT_NE(cleaned.find("moved onto the chord that opens the wedge: arc onto straight"), std::string::npos)
        << cleaned;
    EXPECT_NEAR(m.summary.of(LineKind::Valley).length_mm, 80, 1e-9);
    const double drawn = polyline_length(pts);
    EXPECT_NEAR(m.summary.of(LineKind::Mountain).length_mm, drawn, 1e-3 * drawn) << cleaned;
    EXPECT_GT(testing::sharpest_input_angle(m), 3.99);
    MeshOptions off;
    off.open_cusps_deg = 0;
    const auto raw = crease_mesh(p, off);  // fails the length invariant
    EXPECT_LT(raw.summary.of(LineKind::Mountain).length_mm, drawn - 1e-3 * drawn);
  }
}

// A mountain arc too tight for a wide chord within the merge tolerance of
// its length (R 12.9 mm, scale's mountains leaving their valleys' ends
// tangent, 0.5° chords) opens as far as fits: a wider --open-cusps never
// leaves a narrower wedge (at 15° and 20° it fell back to the first point
// 4° off, narrower than at 6°), and the arc keeps its length.
TEST(CreaseMesh, AWiderOpenCuspsNeverLeavesANarrowerWedge) {
  std::vector<Vec> pts;
  constexpr double R = 12.9;
  for (int i = 0; i <= 180; ++i) {
    const double t = 0.5 * i * std::numbers::pi / 180;
    pts.emplace_back(50 + R * (1 - std::cos(t)), 50 + R * std::sin(t));
  }
  const auto p =
      pattern_of({square(0, 0, 100, "sheet"), line({{50, 50}, {50, 95}}, LineKind::Valley, 90, "straight"),
                  line(pts, LineKind::Mountain, -90, "arc")});
  const double drawn = polyline_length(pts);
  double last = 0;
  for (const double deg : {6.0, 10.0, 15.0, 20.0}) {
    SCOPED_TRACE(deg);
    MeshOptions o;
    o.open_cusps_deg = deg;
    const auto m = checked_mesh(p, o, "tight arc ending tangent");
    const double wedge = testing::sharpest_input_angle(m);
    std::printf("--open-cusps %.0f: wedge %.3f deg\n", deg, wedge);
    EXPECT_GE(wedge, 4 - 1e-6);
    EXPECT_GE(wedge, last - 1e-9);
    last = wedge;
    EXPECT_NEAR(m.summary.of(LineKind::Mountain).length_mm, drawn, 1e-3 * drawn);
  }
}

// Mountain arcs too gentle for a 4° chord within the snap distance of them
// (R(1 - cos 4°) beyond it: R over about 410 snap distances; R 1000 mm on
// the 100 mm sheet stays within it of the valley for 16.8 mm) ending tangent
// on a straight valley: at the valley's dangling end, at a vertex (a second
// valley leaves it across), part-way along it, and on the sheet's edge,
// drawn in 1 mm chords, on a 100 mm sheet (snap distance 0.141 mm) and a
// 400 mm one (0.566 mm). No 4° wedge fits, so the rule for lines alongside
// each other moved the arc's points within the snap distance onto the
// valley, a stretch the arc lost (R 100 mm on the 100 mm sheet: 3.6% of
// it). Now the arc keeps its drawn length within 0.1%, the valley and the
// outline theirs, and the smallest angle in the mesh is the bound or the
// input's own angle, no sharper (what every invariant checks too).
TEST(CreaseMesh, GentleArcsEndingTangentKeepTheirLength) {
  for (const double sheet : {100.0, 400.0})
    for (const double r : {50.0, 100.0, 200.0, 1000.0})
      for (const std::string at : {"dangling end", "vertex", "part-way", "sheet's edge"}) {
        SCOPED_TRACE(at);
        SCOPED_TRACE(r);
        SCOPED_TRACE(sheet);
        const double span = std::min(40 * std::numbers::pi / 180, 0.38 * sheet / r);
        const bool edge = at == "sheet's edge";
        const Vec end(sheet / 2, edge ? sheet : sheet / 2);
        // The arc ends at `end` tangent to the horizontal, bending away from
        // the valley (up), or into the sheet from its top edge (down).
        const double bend = edge ? -1 : 1;
        std::vector<Vec> pts;
        const int n = static_cast<int>(std::ceil(r * span));
        for (int i = 0; i <= n; ++i) {
          const double t = span * (n - i) / n;
          pts.emplace_back(end.x() - r * std::sin(t), end.y() + bend * r * (1 - std::cos(t)));
        }
        std::vector<Line> lines{square(0, 0, sheet, "sheet")};
        double valley = 0;
        if (!edge) {
          const Vec from(at == "part-way" ? 0.9 * sheet : end.x(), end.y());
          lines.push_back(line({{0.1 * sheet, end.y()}, from}, LineKind::Valley, 90, "straight"));
          valley = (from - Vec(0.1 * sheet, end.y())).norm();
          if (at == "vertex") {
            lines.push_back(line({end, {end.x(), 0.1 * sheet}}, LineKind::Valley, 90, "across"));
            valley += end.y() - 0.1 * sheet;
          }
        }
        // Drawn last: the rule for lines alongside each other moves a later
        // line onto an earlier one.
        lines.push_back(line(pts, LineKind::Mountain, -90, "arc"));
        const auto p = pattern_of(lines);
        const auto m = checked_mesh(p, {}, "gentle arc ending tangent");
        std::string cleaned;
        for (const auto& c : m.summary.cleaned) cleaned += c + "; ";
        const double drawn = polyline_length(pts);
        EXPECT_NEAR(m.summary.of(LineKind::Mountain).length_mm, drawn, 1e-3 * drawn) << cleaned;
        EXPECT_NEAR(m.summary.of(LineKind::Valley).length_mm, valley, 1e-9);
        EXPECT_NEAR(m.summary.of(LineKind::Boundary).length_mm, 4 * sheet, 1e-9);
        const double input = testing::sharpest_input_angle(m);
        EXPECT_GE(m.summary.smallest_angle_deg, std::min(25.0, input) - 1e-6) << cleaned;
        EXPECT_EQ(cleaned.find("alongside"), std::string::npos) << cleaned;
      }
}

// Lines meeting at one vertex drawn as scattered ends (Sweet_Dreams: seven
// lines end at points 0.026-0.13 mm apart, Illustrator's coordinates rounded
// to 0.1 unit, where the merge tolerance is 0.0135 mm) meet at one point,
// and the summary names them; without gathering the same drawing leaves a
// cluster of junctions a few hundredths of a mm apart.
std::vector<Line> vertex_drawn_scattered(double scale, double length) {
  const Vec hub(50, 50);
  const Vec off[] = {{0, 0}, {0.05, 0}, {0, 0.06}, {-0.04, -0.03}, {0.03, -0.05}};
  std::vector<Line> lines{square(0, 0, 100, "sheet")};
  for (int i = 0; i < 5; ++i) {
    const double a = (2 * i + 1) * std::numbers::pi / 5;
    const Vec end = hub + scale * off[i];
    lines.push_back(line({end, end + length * Vec(std::cos(a), std::sin(a))},
                         i % 2 ? LineKind::Valley : LineKind::Mountain, i % 2 ? 90 : -90,
                         "l" + std::to_string(i)));
  }
  return lines;
}

int vertices_near(const CreaseMesh& m, Vec c, double r) {
  int n = 0;
  for (int v = 0; v < m.V.rows(); ++v) n += (Vec(m.V.row(v).transpose()) - c).norm() < r;
  return n;
}

std::string gathered_line(const CreaseMesh& m) {
  for (const auto& c : m.summary.cleaned)
    if (c.find("gathered onto one") != std::string::npos) return c;
  return "";
}

MeshOptions not_gathering() {
  MeshOptions o;
  o.gather_ends = 0;
  return o;
}

// The drawn length of the lines of `kind`.
double drawn_length(const CreasePattern& p, LineKind kind) {
  double out = 0;
  for (const auto& l : p.lines)
    if (l.kind == kind)
      for (size_t i = 0; i + 1 < l.points.size(); ++i) out += (l.points[i + 1] - l.points[i]).norm();
  return out;
}

// The length of the mesh edges drawn from lines of `kind`.
double mesh_length(const CreasePattern& p, const CreaseMesh& m, LineKind kind) {
  double out = 0;
  for (int e = 0; e < m.E.rows(); ++e)
    if (m.edge_source[e] >= 0 && p.lines[m.edge_source[e]].kind == kind)
      out += (m.V.row(m.E(e, 0)) - m.V.row(m.E(e, 1))).norm();
  return out;
}

double moved_of(const CreaseMesh& m, LineKind kind) {
  return m.summary.gathered_moved_mm[pattern::kLineKindLetters.find(static_cast<char>(kind))];
}

// By default: the five ends become one vertex, the summary names them and
// says how far they moved, which is what their lines' lengths changed by at
// most (the triangle inequality) and here exactly (each line's end moves
// along no line but its own, straight). With gathering off the same drawing
// leaves a cluster.
TEST(CreaseMesh, EndsOfAVertexDrawnScatteredAreGathered) {
  const auto p = pattern_of(vertex_drawn_scattered(1, 30));  // merge tolerance 0.0141 mm, reach 0.141 mm
  const auto m = checked_mesh(p, {}, "scattered vertex");
  const std::string g = gathered_line(m);
  EXPECT_NE(g.find("5 line end(s)"), std::string::npos) << g;
  EXPECT_NE(g.find("(ends moved: M "), std::string::npos) << g;
  for (const char* l : {"l0", "l1", "l2", "l3", "l4"}) EXPECT_NE(g.find(l), std::string::npos) << g;
  EXPECT_EQ(vertices_near(m, {50, 50}, 0.2), 1);
  int hub = -1;
  for (int v = 0; v < m.V.rows(); ++v)
    if ((Vec(m.V.row(v).transpose()) - Vec(50, 50)).norm() < 0.2) hub = v;
  ASSERT_GE(hub, 0);
  const Vec at = m.V.row(hub).transpose();
  for (LineKind k : {LineKind::Mountain, LineKind::Valley}) {
    double moved = 0, change = 0;
    for (const auto& l : p.lines)
      if (l.kind == k) {
        moved += (l.points[0] - at).norm();
        change += (l.points[1] - at).norm() - (l.points[1] - l.points[0]).norm();
      }
    EXPECT_NEAR(moved_of(m, k), moved, 1e-12) << static_cast<char>(k);
    EXPECT_GT(moved_of(m, k), 0.01) << static_cast<char>(k);
    const double diff = mesh_length(p, m, k) - drawn_length(p, k);
    EXPECT_NEAR(diff, change, 1e-9) << static_cast<char>(k);
    EXPECT_LE(std::abs(diff), moved_of(m, k) + 1e-12) << static_cast<char>(k);
  }
  const auto raw = checked_mesh(p, not_gathering(), "scattered vertex, not gathered");
  EXPECT_EQ(gathered_line(raw), "");
  EXPECT_GT(vertices_near(raw, {50, 50}, 0.2), 2);
  for (double x : raw.summary.gathered_moved_mm) EXPECT_EQ(x, 0);
}

// Meshes `p` with and without gathering and expects the same mesh.
void expect_not_gathered(const CreasePattern& p, const std::string& name, bool check = true) {
  SCOPED_TRACE(name);
  const auto m = check ? checked_mesh(p, {}, name) : crease_mesh(p, {});
  EXPECT_EQ(gathered_line(m), "");
  const auto raw = crease_mesh(p, not_gathering());
  ASSERT_EQ(m.V.rows(), raw.V.rows());
  EXPECT_EQ(m.V, raw.V);
  EXPECT_EQ(m.F, raw.F);
}

// What is not a vertex drawn scattered meshes as without gathering: ends
// further apart than the reach (three times as scattered, 0.29-0.34 mm
// apart), and a small drawn feature (the same five ends on lines 0.5 mm
// long, under four reaches; its dangling ends still snap one by one onto
// the nearest line, which changes its lengths by more than the invariants
// allow, so it is meshed unchecked).
TEST(CreaseMesh, EndsFurtherApartOrOfShortLinesAreNotGathered) {
  expect_not_gathered(pattern_of(vertex_drawn_scattered(3, 30)), "3x scattered");
  expect_not_gathered(pattern_of(vertex_drawn_scattered(1, 0.5)), "short lines", false);
}

// A vertex whose scattered ends are linked within the reach but spread
// wider than it (Sweet_Dreams: seven ends of <line> #88, #101, #102, #189,
// #190 and <path> #49, #52 over 0.19 mm, 1.41 reaches, each within a reach
// of another) is gathered too, up to 1.5 reaches: here the same five ends
// 1.7 times as scattered, 0.085-0.194 mm apart (1.37 reaches). Lengths
// change by no more than the ends moved. 2.6 times as scattered (0.13-0.30
// mm, four of them linked, 1.73 reaches wide) they are left as drawn (their
// dangling ends then snap one by one onto the nearest line, moving them
// further than the invariants allow, so that mesh is unchecked), and
// two vertices each drawn as one exact point 0.2 mm apart (1.4 reaches, as
// wide as a group now gathered, but no end of one within a reach of the
// other) stay two vertices.
TEST(CreaseMesh, EndsLinkedWithinTheReachUpToOneAndAHalfReachesWideAreGathered) {
  const auto p = pattern_of(vertex_drawn_scattered(1.7, 30));
  const auto m = checked_mesh(p, {}, "1.7x scattered");
  const std::string g = gathered_line(m);
  EXPECT_NE(g.find("5 line end(s)"), std::string::npos) << g;
  EXPECT_EQ(vertices_near(m, {50, 50}, 0.4), 1);
  for (LineKind k : {LineKind::Mountain, LineKind::Valley})
    EXPECT_LE(std::abs(mesh_length(p, m, k) - drawn_length(p, k)), moved_of(m, k) + 1e-12) << static_cast<char>(k);
  expect_not_gathered(pattern_of(vertex_drawn_scattered(2.6, 30)), "2.6x scattered", false);
  const Vec a(50, 50), b(50.2, 50);
  std::vector<Line> lines{square(0, 0, 100, "sheet")};
  for (int i = 0; i < 3; ++i) {
    const double t = (i - 1) * 0.9;
    lines.push_back(
        line({a, a + 30 * Vec(-std::cos(t), std::sin(t))}, LineKind::Mountain, -90, "a" + std::to_string(i)));
    lines.push_back(
        line({b, b + 30 * Vec(std::cos(t), std::sin(t))}, LineKind::Valley, 90, "b" + std::to_string(i)));
  }
  const auto two = pattern_of(lines);
  expect_not_gathered(two, "two vertices 0.2 mm apart");
  const auto mt = crease_mesh(two, {});
  EXPECT_EQ(vertices_near(mt, a, 1e-12), 1);
  EXPECT_EQ(vertices_near(mt, b, 1e-12), 1);
}

// Two distinct vertices of a fine design 0.1 mm apart (under the 0.141 mm
// reach), joined by a drawn 0.1 mm crease with three long lines at each: the
// group of ends has a line with both ends in it, which is no scattered
// vertex, so both vertices stay where they are drawn. And a vertex whose
// lines end exactly at one point is left as it is.
TEST(CreaseMesh, DistinctNearbyVerticesAndExactVerticesAreNotGathered) {
  const Vec a(50, 50), b(50.1, 50);
  std::vector<Line> lines{square(0, 0, 100, "sheet"), line({a, b}, LineKind::Valley, 90, "link")};
  for (int i = 0; i < 3; ++i) {
    const double t = (i - 1) * 0.9;
    lines.push_back(
        line({a, a + 30 * Vec(-std::cos(t), std::sin(t))}, LineKind::Mountain, -90, "a" + std::to_string(i)));
    lines.push_back(
        line({b, b + 30 * Vec(std::cos(t), std::sin(t))}, LineKind::Mountain, -90, "b" + std::to_string(i)));
  }
  const auto p = pattern_of(lines);
  expect_not_gathered(p, "two vertices 0.1 mm apart");
  const auto m = crease_mesh(p, {});
  EXPECT_EQ(vertices_near(m, a, 1e-12), 1);
  EXPECT_EQ(vertices_near(m, b, 1e-12), 1);
  expect_not_gathered(pattern_of(vertex_drawn_scattered(0, 30)), "one exact vertex");
}

// Issue 12's angle rule at a gathered vertex whose own drawing is sharp: two
// of the scattered lines 12° apart. Once gathered, every triangle within
// 2 mm of the vertex keeps at least the bound or that vertex's drawn angle,
// and the wedge between the two lines is one triangle whose smallest angle
// is exactly the drawn angle there.
TEST(CreaseMesh, AGatheredVertexKeepsItsDrawnAngle) {
  const Vec hub(50, 50);
  const Vec off[] = {{0, 0}, {0.05, 0}, {0, 0.06}, {-0.04, -0.03}};
  const double dir[] = {0.2, 0.2 + 12 * std::numbers::pi / 180, 2.2, 4.2};
  std::vector<Line> lines{square(0, 0, 100, "sheet")};
  for (int i = 0; i < 4; ++i)
    lines.push_back(line({hub + off[i], hub + off[i] + 30 * Vec(std::cos(dir[i]), std::sin(dir[i]))},
                         i % 2 ? LineKind::Valley : LineKind::Mountain, i % 2 ? 90 : -90,
                         "l" + std::to_string(i)));
  const auto p = pattern_of(lines);
  const auto m = checked_mesh(p, {}, "sharp scattered vertex");
  ASSERT_NE(gathered_line(m), "");
  int v0 = -1;
  for (int v = 0; v < m.V.rows(); ++v)
    if ((Vec(m.V.row(v).transpose()) - hub).norm() < 0.2) v0 = v;
  ASSERT_GE(v0, 0);
  const double drawn = testing::sharpest_drawn_angle_at(m)[v0];
  EXPECT_NEAR(drawn, 12, 0.5);  // the gathered ends turn the lines by a little
  double at_hub = 180, near = 180;
  for (int f = 0; f < m.F.rows(); ++f) {
    const double a = testing::smallest_angle_deg(m, f);
    double dist = INFINITY;
    for (int k = 0; k < 3; ++k) dist = std::min(dist, (Vec(m.V.row(m.F(f, k)).transpose()) - hub).norm());
    if (m.F(f, 0) == v0 || m.F(f, 1) == v0 || m.F(f, 2) == v0) at_hub = std::min(at_hub, a);
    if (dist < 2) near = std::min(near, a);
  }
  EXPECT_NEAR(at_hub, drawn, 1e-9);
  EXPECT_GE(near, std::min(drawn, m.summary.min_angle_deg) - 1e-9);
}

// A value in [0, 1) from an integer, the same on every platform (a
// splitmix64 step): the jitter below must not depend on the library.
double unit_hash(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return static_cast<double>((x ^ (x >> 31)) >> 11) / 9007199254740992.0;
}

// A Miura patch drawn as a vector editor exports it: every crease segment its
// own line, each line end displaced by up to `jitter` mm from the vertex and
// rounded to a grid of 0.025 mm (the class of drawing Sweet_Dreams is, not
// a copy of it: 6 x 6 panels of 30 x 22.5 mm on a sheet of about 190 mm).
std::vector<Line> jittered_miura(double jitter) {
  constexpr int n = 6;
  constexpr double a = 30, b = 22.5, shift = 10, grid = 0.025;
  auto P = [&](int i, int j) { return Vec(i * a + (j % 2 ? shift : 0), j * b); };
  std::vector<Vec> outline;
  for (int j = 0; j <= n; ++j) outline.push_back(P(0, j));
  for (int j = n; j >= 0; --j) outline.push_back(P(n, j));
  std::vector<Line> lines{line(outline, LineKind::Boundary, 0, "sheet", true)};
  int k = 0;
  auto add = [&](Vec p, Vec q, bool valley) {
    for (Vec* e : {&p, &q}) {
      const double t = 2 * std::numbers::pi * unit_hash(k++), r = jitter * std::sqrt(unit_hash(k++));
      *e += r * Vec(std::cos(t), std::sin(t));
      *e = (*e / grid).array().round().matrix() * grid;
    }
    lines.push_back(line({p, q}, valley ? LineKind::Valley : LineKind::Mountain, valley ? 180 : -180,
                         "m" + std::to_string(lines.size())));
  };
  for (int i = 1; i < n; ++i)
    for (int j = 0; j < n; ++j) add(P(i, j), P(i, j + 1), i % 2);
  for (int j = 1; j < n; ++j)
    for (int i = 0; i < n; ++i) add(P(i, j), P(i + 1, j), (i + j) % 2);
  return lines;
}

double smallest_angle_away_from_splits(const CreaseMesh& m) {
  const std::set<int> split(m.crease_split_vertices.begin(), m.crease_split_vertices.end());
  double out = 180;
  for (int f = 0; f < m.F.rows(); ++f) {
    if (split.count(m.F(f, 0)) || split.count(m.F(f, 1)) || split.count(m.F(f, 2))) continue;
    out = std::min(out, testing::smallest_angle_deg(m, f));
  }
  return out;
}

// On that drawing, ends scattered by up to 0.07 mm (the merge tolerance is
// 0.0191 mm): without gathering the mesher leaves clusters of junctions and
// triangles down to about 13°; by default every interior vertex is one point,
// no triangle is under the 25° bound (beside the vertices that split
// triangles on two creases too, since the vertices of triangles sharper than
// their local bound are moved; 24.18° there before, as on the drawing
// without scatter), and each kind's length differs from the
// drawing by no more than the moves the summary reports plus the 0.1% the
// other cleaning is held to (the ends on the outline snap onto it).
TEST(CreaseMesh, AJitteredMiuraMeshesCleanlyByDefault) {
  const auto p = pattern_of(jittered_miura(0.07));
  const auto raw = checked_mesh(p, not_gathering(), "jittered Miura, not gathered");
  const auto m = checked_mesh(p, {}, "jittered Miura");
  // The bound everywhere, beside the vertices inserted after refinement to
  // split triangles on two creases too, as on the drawing without scatter.
  EXPECT_GE(smallest_angle_away_from_splits(m), m.summary.min_angle_deg - 1e-9);
  EXPECT_GE(m.summary.smallest_angle_deg, m.summary.min_angle_deg - 1e-9);
  const auto exact = checked_mesh(pattern_of(jittered_miura(0)), {}, "Miura drawn exactly");
  EXPECT_GE(exact.summary.smallest_angle_deg, exact.summary.min_angle_deg - 1e-9);
  EXPECT_LT(raw.summary.smallest_angle_deg, 20);
  EXPECT_LT(m.F.rows(), raw.F.rows());
  // Every interior vertex of the design: one mesh vertex within 0.2 mm, where
  // without gathering most are clusters.
  int clusters = 0;
  for (int i = 1; i < 6; ++i)
    for (int j = 1; j < 6; ++j) {
      const Vec v(i * 30 + (j % 2 ? 10 : 0), j * 22.5);
      EXPECT_EQ(vertices_near(m, v, 0.2), 1) << i << " " << j;
      clusters += vertices_near(raw, v, 0.2) > 1;
    }
  EXPECT_GT(clusters, 12);
  for (LineKind k : {LineKind::Mountain, LineKind::Valley}) {
    EXPECT_GT(moved_of(m, k), 0) << static_cast<char>(k);
    EXPECT_LE(std::abs(mesh_length(p, m, k) - drawn_length(p, k)), moved_of(m, k) + 1e-3 * drawn_length(p, k))
        << static_cast<char>(k);
  }
}

}  // namespace
}  // namespace cf::mesh

namespace cf::mesh {
namespace {

// The local angle rule (testing::local_angle_check): a triangle keeps the
// bound unless one of its corners lies in a drawn wedge sharper than the
// bound, and then it keeps that wedge's angle, so only the triangle filling
// a sharp wedge is that sharp and its neighbours meet the bound. Refinement
// leaves triangles under the bound beside sharp wedges (CGAL's terminator);
// moving the free vertices there, and flipping edges, meets the rule at a
// boundary corner of 7° and 12° with a crease across the sheet near it and
// at a vertex where a 4° wedge sits between blunt ones (as scale's), away
// from the vertices inserted after refinement. Not met, only the global
// rule (none sharper than the sharpest input angle or the bound): two
// creases meeting at 7° inside the sheet keep one triangle of 20.5° beside
// their wedge, and fans 9° apart from two hubs 0.1 mm apart (huffmanTower's)
// five (worst 16.1°; 9.66° unsmoothed) whose corners all lie on drawn lines.
TEST(CreaseMesh, LocalAngleRuleBesideSharpInputAngles) {
  struct Case {
    std::string name;
    CreasePattern pattern;
    bool local_rule_met;
  };
  std::vector<Case> cases;
  auto dir = [](double deg) {
    return Vec(std::cos(deg * std::numbers::pi / 180), std::sin(deg * std::numbers::pi / 180));
  };
  {
    const Vec o(20, 50);
    cases.push_back(
        {"creases at 7°",
         pattern_of({square(0, 0, 100, "sheet"), line({o, o + 70 * dir(3.5)}, LineKind::Valley, 90, "v"),
                     line({o, o + 70 * dir(-3.5)}, LineKind::Mountain, -90, "m")}),
         false});
  }
  for (double deg : {7.0, 12.0}) {
    const Vec tip(0, 0), a = 100 * dir(0), b = 100 * dir(deg);
    cases.push_back({"boundary corner of " + std::to_string(deg) + "°",
                     pattern_of({line({tip, a, b}, LineKind::Boundary, 0, "sheet", true),
                                 line({0.6 * a, 0.6 * b}, LineKind::Valley, 90, "across")}),
                     true});
  }
  {
    const Vec o(50, 50);
    cases.push_back(
        {"4° wedge among blunt ones",
         pattern_of({square(0, 0, 100, "sheet"), line({o, o + 40 * dir(0)}, LineKind::Mountain, -90, "a"),
                     line({o, o + 40 * dir(4)}, LineKind::Valley, 90, "b"),
                     line({o, o + 40 * dir(92.5)}, LineKind::Facet, 0, "c"),
                     line({o, o + 40 * dir(219.3)}, LineKind::Valley, 90, "d")}),
         true});
  }
  {
    const Vec a(50, 50), b(50.1, 50);
    std::vector<Line> lines = {square(0, 0, 100, "sheet"), line({a, b}, LineKind::Facet, 0, "link"),
                               line({b, b + Vec(0, -30)}, LineKind::Mountain, -90, "stem")};
    for (int i = 0; i < 11; ++i) {
      const Vec d = dir(9.0 * i);
      lines.push_back(line({b, b + 4.7 * d}, LineKind::Facet, 0, "b" + std::to_string(i)));
      if (i > 0)
        lines.push_back(line({a, a + 4.7 * Vec(-d.y(), d.x())}, LineKind::Facet, 0, "a" + std::to_string(i)));
    }
    cases.push_back({"fans 9° apart from hubs 0.1 mm apart", pattern_of(lines), false});
  }
  for (const auto& c : cases) {
    const auto m = checked_mesh(c.pattern, {}, c.name);
    const double input = sharpest_input_angle(m);
    EXPECT_GE(m.summary.smallest_angle_deg, std::min(input, m.summary.min_angle_deg) - 1e-6) << c.name;
    if (!c.local_rule_met) continue;
    const auto check = testing::local_angle_check(m, m.summary.min_angle_deg);
    EXPECT_EQ(check.violations, 0) << c.name << ": worst " << check.worst << "° against " << check.worst_bound
                                   << "° " << check.worst_where;
  }
}

// Issue 12's curls (hooked_hub.h): the snap distance is 0.5 mm there.
using testing::hooked_curve;
using testing::hooked_hub;
using testing::kHookedHubCentre;
constexpr double kCurlSnap = 10 * testing::kHookedHubTolerance;

MeshOptions curl_options(double clean_curls_deg = MeshOptions{}.clean_curls_deg) {
  MeshOptions o;
  o.merge_tolerance_mm = testing::kHookedHubTolerance;
  o.clean_curls_deg = clean_curls_deg;
  return o;
}

std::string curl_line(const CreaseMesh& m) {
  for (const auto& c : m.summary.cleaned)
    if (c.find("curl(s) of a curve ending on a junction") != std::string::npos) return c;
  return "";
}

double taken_of(const CreaseMesh& m, LineKind kind) {
  return m.summary.curl_taken_mm[pattern::kLineKindLetters.find(static_cast<char>(kind))];
}

// The shortest mesh edge with an end within r of c.
double shortest_edge_near(const CreaseMesh& m, Vec c, double r) {
  double out = INFINITY;
  for (int e = 0; e < m.E.rows(); ++e) {
    const Vec a = m.V.row(m.E(e, 0)).transpose(), b = m.V.row(m.E(e, 1)).transpose();
    if ((a - c).norm() < r || (b - c).norm() < r) out = std::min(out, (a - b).norm());
  }
  return out;
}

// By default each hook's points within the snap distance of the hub become
// one chord from it: every crease edge with an end inside that distance
// lies on a line through the hub, the summary names each curve and the
// length the chords took, which is exactly what the creases lost against the
// drawing (the chord is shorter than the hook it replaces), and the hub's
// shortest edge within 1 mm grows to the chords' 0.07 mm (measured, 4 hooks
// of 0.4 mm: 0.0444 -> 0.0697 mm, 4,790 -> 4,373 triangles).
TEST(CreaseMesh, CurlsOfCurvesEndingOnAJunctionAreReplacedByAChord) {
  const auto p = hooked_hub(4, 0.4);
  const auto m = checked_mesh(p, curl_options(), "hooked hub");
  const std::string c = curl_line(m);
  EXPECT_EQ(c.rfind("4 curl(s)", 0), 0u) << c;
  EXPECT_NE(c.find("(length taken: M "), std::string::npos) << c;
  EXPECT_NE(c.find(": c0, c1, c2, c3"), std::string::npos) << c;
  int at_hub = 0;
  for (int e = 0; e < m.E.rows(); ++e) {
    if (m.assignment[e] != 'M' && m.assignment[e] != 'V') continue;
    const Vec a = Vec(m.V.row(m.E(e, 0)).transpose()) - kHookedHubCentre,
              b = Vec(m.V.row(m.E(e, 1)).transpose()) - kHookedHubCentre;
    if (std::min(a.norm(), b.norm()) > kCurlSnap - 1e-9) continue;
    at_hub += std::min(a.norm(), b.norm()) < 1e-12;
    EXPECT_LT(std::abs(a.x() * b.y() - a.y() * b.x()), 1e-9 * std::max(a.norm(), b.norm()))
        << "a crease edge within the snap distance off the chords: " << a.transpose() << " " << b.transpose();
  }
  EXPECT_EQ(at_hub, 4);
  for (LineKind k : {LineKind::Mountain, LineKind::Valley}) {
    const double lost = drawn_length(p, k) - mesh_length(p, m, k);
    EXPECT_GT(taken_of(m, k), 0.01) << static_cast<char>(k);
    EXPECT_NEAR(lost, taken_of(m, k), 1e-9) << static_cast<char>(k);
  }
  const auto raw = checked_mesh(p, curl_options(0), "hooked hub, as drawn");
  EXPECT_EQ(curl_line(raw), "");
  for (double x : raw.summary.curl_taken_mm) EXPECT_EQ(x, 0);
  EXPECT_NEAR(drawn_length(p, LineKind::Mountain), mesh_length(p, raw, LineKind::Mountain), 1e-9);
  const double before = shortest_edge_near(raw, kHookedHubCentre, 1),
               after = shortest_edge_near(m, kHookedHubCentre, 1);
  std::printf("hooked hub: shortest edge within 1 mm %.4f -> %.4f mm, triangles %ld -> %ld\n", before, after,
              static_cast<long>(raw.F.rows()), static_cast<long>(m.F.rows()));
  EXPECT_GT(after, 1.5 * before);
}

// Left as drawn, the same bytes as with the rule off: a gentle curve ending
// on the hub (R 3 mm in 2° chords, turning about 9.5° within the snap
// distance), a hook too gentle for the threshold (R 1.5 mm: 90° turned over
// 2.4 mm, about 19° within it), and a hook at a curve's free end (its other
// end on the sheet's edge), which no junction fixes in place: a dangling end
// is the snapping pass's to place, and a curl there is a drawn feature the
// rule has no reason to straighten.
TEST(CreaseMesh, GentleCurvesAndCurlsAtFreeEndsAreLeftAsDrawn) {
  const auto same_as_off = [](const CreasePattern& p, const std::string& name) {
    SCOPED_TRACE(name);
    const auto m = checked_mesh(p, curl_options(), name);
    EXPECT_EQ(curl_line(m), "");
    const auto raw = crease_mesh(p, curl_options(0));
    ASSERT_EQ(m.V.rows(), raw.V.rows());
    EXPECT_EQ(m.V, raw.V);
    EXPECT_EQ(m.F, raw.F);
  };
  for (const double r : {3.0, 1.5}) {
    std::vector<Line> lines{square(0, 0, 40, "sheet")};
    lines.push_back(line({kHookedHubCentre, {20, 38}}, LineKind::Mountain, -90, "up"));
    lines.push_back(line({kHookedHubCentre, {3, 10}}, LineKind::Valley, 90, "left"));
    std::vector<Vec> arc_pts =
        arc(kHookedHubCentre + Vec(0, -r), r, std::numbers::pi / 2, -std::numbers::pi / 6, 60);
    const Vec tail = arc_pts.back();
    arc_pts.push_back(tail + Vec(12, 0));
    lines.push_back(line(arc_pts, LineKind::Mountain, -90, "gentle"));
    // Points of the drawn curve lie within the snap distance, so the rule looked at it.
    ASSERT_LT((lines.back().points[2] - kHookedHubCentre).norm(), kCurlSnap);
    same_as_off(pattern_of(lines), "R " + std::to_string(r));
  }
  std::vector<Line> lines{square(0, 0, 40, "sheet")};
  std::vector<Vec> free_end = hooked_curve({20, 20}, std::numbers::pi, 0.4);
  free_end.push_back({0, free_end.back().y()});
  lines.push_back(line(free_end, LineKind::Mountain, -90, "free"));
  lines.push_back(line({{30, 0}, {30, 40}}, LineKind::Valley, 90, "across"));
  same_as_off(pattern_of(lines), "curl at a free end");
}

// A curl whose first point carries another line's end (HexSpiralTess's hub
// at (199, 326): a valley ends on a mountain's first curl point, a second
// junction just beyond the join reach). Here a 0.6 mm hook c0 ends on a hub
// a straight mountain passes through (so no three line ends lie near
// enough to gather), and valley v ends on c0's first point, 0.105 mm from
// the hub, past the join reach of 0.1 mm. By default the curl is still
// cleaned: v's end moves onto the hub, the summary names it and how far
// it moved, which bounds v's length change; v still reaches the hub and
// every crease edge within the snap distance lies on a line through it.
TEST(CreaseMesh, CurlsCarryTheLineEndsOnTheirPointsOntoTheJunction) {
  std::vector<Line> lines{square(0, 0, 40, "sheet")};
  lines.push_back(line({{5, 5}, kHookedHubCentre, {35, 35}}, LineKind::Mountain, -90, "d"));
  const std::vector<Vec> hook = hooked_curve(kHookedHubCentre, 0, 0.6);
  const Vec first = hook[1], far{10, 0};
  ASSERT_GT((first - kHookedHubCentre).norm(), 2 * testing::kHookedHubTolerance);  // beyond the join reach
  lines.push_back(line(hook, LineKind::Mountain, -90, "c0"));
  lines.push_back(line({first, far}, LineKind::Valley, 90, "v"));
  const auto p = pattern_of(lines);
  const auto m = checked_mesh(p, curl_options(), "curl carrying a valley's end");
  const std::string c = curl_line(m);
  EXPECT_EQ(c.rfind("1 curl(s)", 0), 0u) << c;
  std::string carried;
  for (const auto& l : m.summary.cleaned)
    if (l.find("line end(s) on a curl's points") != std::string::npos) carried = l;
  EXPECT_EQ(
      carried.rfind("1 line end(s) on a curl's points moved onto its junction with the chord (ends moved: V ", 0),
      0u)
      << carried;
  EXPECT_NE(carried.find(": v onto c0"), std::string::npos) << carried;
  const size_t V = pattern::kLineKindLetters.find('V'), M = pattern::kLineKindLetters.find('M');
  EXPECT_NEAR(m.summary.curl_ends_moved_mm[V], (first - kHookedHubCentre).norm(), 1e-9);
  EXPECT_EQ(m.summary.curl_ends_moved_mm[M], 0);
  int at_hub = 0, valley_at_hub = 0;
  for (int e = 0; e < m.E.rows(); ++e) {
    if (m.assignment[e] != 'M' && m.assignment[e] != 'V') continue;
    const Vec a = Vec(m.V.row(m.E(e, 0)).transpose()) - kHookedHubCentre,
              b = Vec(m.V.row(m.E(e, 1)).transpose()) - kHookedHubCentre;
    if (std::min(a.norm(), b.norm()) > kCurlSnap - 1e-9) continue;
    const bool on_hub = std::min(a.norm(), b.norm()) < 1e-12;
    at_hub += on_hub;
    valley_at_hub += on_hub && m.assignment[e] == 'V';
    EXPECT_LT(std::abs(a.x() * b.y() - a.y() * b.x()), 1e-9 * std::max(a.norm(), b.norm()))
        << "a crease edge within the snap distance off the lines through the hub: " << a.transpose() << " "
        << b.transpose();
  }
  EXPECT_EQ(at_hub, 4);  // d twice, c0's chord, v
  EXPECT_EQ(valley_at_hub, 1);
  // The mountains lose exactly the chord's take; the valley changes by at
  // most the distance its end moved (here it is longer: the hub lies
  // beyond its end, nearly in line).
  EXPECT_NEAR(drawn_length(p, LineKind::Mountain) - mesh_length(p, m, LineKind::Mountain),
              taken_of(m, LineKind::Mountain), 1e-9);
  EXPECT_GT(taken_of(m, LineKind::Mountain), 0.01);
  const double valley_change = mesh_length(p, m, LineKind::Valley) - drawn_length(p, LineKind::Valley);
  EXPECT_LE(std::abs(valley_change), m.summary.curl_ends_moved_mm[V] + 1e-9);
  EXPECT_GT(std::abs(valley_change), 0.05);  // it did move
  const double input = sharpest_input_angle(m);
  EXPECT_GE(m.summary.smallest_angle_deg, std::min(input, m.summary.min_angle_deg) - 1e-6);
  const auto raw = checked_mesh(p, curl_options(0), "curl carrying a valley's end, as drawn");
  EXPECT_EQ(curl_line(raw), "");
  for (double x : raw.summary.curl_ends_moved_mm) EXPECT_EQ(x, 0);
  const double before = shortest_edge_near(raw, kHookedHubCentre, 1),
               after = shortest_edge_near(m, kHookedHubCentre, 1);
  std::printf(
      "curl carrying an end: shortest edge within 1 mm %.4f -> %.4f mm, smallest angle %.2f -> %.2f, "
      "triangles %ld -> %ld\n",
      before, after, raw.summary.smallest_angle_deg, m.summary.smallest_angle_deg, static_cast<long>(raw.F.rows()),
      static_cast<long>(m.F.rows()));
  EXPECT_GT(after, 1.5 * before);
}

// A carried end's segment from the hub is held to the chord's rules: where
// it would leave the hub less than 4° from another line there (valley v
// drawn 3.3° off mountain d, so no rule for lines alongside each other
// takes it, reaching a point 3.5° off d seen from the hub), the curl stays
// as drawn, the same bytes as with the rule off.
TEST(CreaseMesh, CurlsWhoseCarriedEndWouldNotBeClearAreLeftAsDrawn) {
  std::vector<Line> lines{square(0, 0, 40, "sheet")};
  lines.push_back(line({{5, 5}, kHookedHubCentre, {35, 35}}, LineKind::Mountain, -90, "d"));
  const std::vector<Vec> hook = hooked_curve(kHookedHubCentre, 0, 0.6);
  const double off = (225 + 3.5) * std::numbers::pi / 180;
  lines.push_back(line(hook, LineKind::Mountain, -90, "c0"));
  lines.push_back(
      line({hook[1], kHookedHubCentre + 20 * Vec(std::cos(off), std::sin(off))}, LineKind::Valley, 90, "v"));
  const auto p = pattern_of(lines);
  const auto m = checked_mesh(p, curl_options(), "curl carrying an end that would not be clear");
  EXPECT_EQ(curl_line(m), "");
  const auto raw = crease_mesh(p, curl_options(0));
  ASSERT_EQ(m.V.rows(), raw.V.rows());
  EXPECT_EQ(m.V, raw.V);
  EXPECT_EQ(m.F, raw.F);
}

}  // namespace
}  // namespace cf::mesh
