// FOLD edges that continue one crease (a curve stored as a chain of straight
// edges) are read as one polyline, as the SVG reader reads a path.
#include "pattern/fold_edge_chains.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "pattern/fold_reader.h"

namespace cf::pattern {
namespace {

// A 100 × 60 mm sheet; a valley half circle of radius 30 about (50, 0) in
// `n` edges from (80, 0) to (20, 0) on the bottom edge, at `angle` except the
// edges listed in `other_angle` (at angle / 2); optionally a mountain from
// the arc's top to the top edge.
std::string arc_sheet(int n, bool stem, const std::vector<int>& other_angle = {}, double angle = 120) {
  std::ostringstream v, e, a, f;
  v << std::setprecision(17);
  v << "[0,0],[20,0],[80,0],[100,0],[100,60],[0,60]";  // 0..5
  e << "[0,1],[2,3],[3,4],[4,5],[5,0]";
  a << "\"B\",\"B\",\"B\",\"B\",\"B\"";
  f << "0,0,0,0,0";
  int edges = 5;
  // arc points 6 .. 6+n-2 between the ends 2 (angle 0) and 1 (angle pi)
  for (int k = 1; k < n; ++k) {
    const double t = std::numbers::pi * k / n;
    v << ",[" << 50 + 30 * std::cos(t) << "," << 30 * std::sin(t) << "]";
  }
  for (int k = 0; k < n; ++k) {
    const int p = k == 0 ? 2 : 5 + k, q = k == n - 1 ? 1 : 6 + k;
    e << ",[" << p << "," << q << "]";
    a << ",\"V\"";
    const bool half = std::find(other_angle.begin(), other_angle.end(), edges) != other_angle.end();
    f << "," << (half ? angle / 2 : angle);
    ++edges;
  }
  if (stem) {  // arc's top is point 6 + n/2 - 1 (n even)
    v << ",[50,60]";
    e << ",[" << 5 + n / 2 << "," << 5 + n << "]";
    a << ",\"M\"";
    f << ",-90";
  }
  return "{\"file_spec\":1.1,\"frame_classes\":[\"creasePattern\"],\"frame_unit\":\"mm\",\"vertices_coords\":[" +
         v.str() + "],\"edges_vertices\":[" + e.str() + "],\"edges_assignment\":[" + a.str() +
         "],\"edges_foldAngle\":[" + f.str() + "]}";
}

std::vector<const Line*> of_kind(const CreasePattern& cp, LineKind k) {
  std::vector<const Line*> out;
  for (const auto& l : cp.lines)
    if (l.kind == k) out.push_back(&l);
  return out;
}

double length(const Line& l) {
  double s = 0;
  for (size_t i = 0; i + 1 < l.points.size(); ++i) s += (l.points[i + 1] - l.points[i]).norm();
  return s + (l.closed ? (l.points.front() - l.points.back()).norm() : 0);
}

TEST(FoldEdgeChains, ACurveOfEdgesIsOnePolyline) {
  const CreasePattern cp = read_fold_pattern(arc_sheet(24, false), "arc.fold", {});
  const auto valleys = of_kind(cp, LineKind::Valley);
  ASSERT_EQ(valleys.size(), 1u);
  const Line& arc = *valleys[0];
  EXPECT_EQ(arc.source, "edges_vertices[5-28]");
  EXPECT_EQ(arc.points.size(), 25u);
  EXPECT_FALSE(arc.closed);
  EXPECT_DOUBLE_EQ(arc.fold_angle_deg, 120);
  EXPECT_NEAR(length(arc), 2 * 24 * 30 * std::sin(std::numbers::pi / 48), 1e-9);
  // In order along the curve, from one end on the bottom edge to the other.
  EXPECT_NEAR(std::abs(arc.points.front().y()) + std::abs(arc.points.back().y()), 0, 1e-12);
  for (size_t i = 0; i + 1 < arc.points.size(); ++i)
    EXPECT_NEAR((arc.points[i + 1] - arc.points[i]).norm(), 2 * 30 * std::sin(std::numbers::pi / 48), 1e-9);
  // Boundary edges stay one line each.
  EXPECT_EQ(of_kind(cp, LineKind::Boundary).size(), 5u);
}

TEST(FoldEdgeChains, ChainsStopWhereAnotherLineMeetsOrTheAngleChanges) {
  // The stem meets the arc's top: two chains of 12 edges and the stem.
  const CreasePattern stem = read_fold_pattern(arc_sheet(24, true), "arc.fold", {});
  const auto v = of_kind(stem, LineKind::Valley);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0]->points.size(), 13u);
  EXPECT_EQ(v[1]->points.size(), 13u);
  ASSERT_EQ(of_kind(stem, LineKind::Mountain).size(), 1u);
  EXPECT_EQ(of_kind(stem, LineKind::Mountain)[0]->source, "edges_vertices[29]");
  // Edges 10 and 11 at half the angle: chains 5-9, 10-11, 12-28.
  const CreasePattern angles = read_fold_pattern(arc_sheet(24, false, {10, 11}), "arc.fold", {});
  std::vector<std::string> sources;
  for (const Line* l : of_kind(angles, LineKind::Valley)) sources.push_back(l->source);
  EXPECT_EQ(sources,
            (std::vector<std::string>{"edges_vertices[5-9]", "edges_vertices[10-11]", "edges_vertices[12-28]"}));
}

TEST(FoldEdgeChains, ALoopOfEdgesIsAClosedLine) {
  // A square of four valley edges inside a boundary square: every corner
  // meets two of them.
  const char* text = R"json({"file_spec":1.1,"frame_unit":"mm",
    "vertices_coords":[[0,0],[10,0],[10,10],[0,10],[3,3],[7,3],[7,7],[3,7]],
    "edges_vertices":[[0,1],[1,2],[2,3],[3,0],[6,7],[4,5],[7,4],[5,6]],
    "edges_assignment":["B","B","B","B","V","V","V","V"],
    "edges_foldAngle":[0,0,0,0,90,90,90,90]})json";
  const CreasePattern cp = read_fold_pattern(text, "loop.fold", {});
  const auto v = of_kind(cp, LineKind::Valley);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_TRUE(v[0]->closed);
  EXPECT_EQ(v[0]->points.size(), 4u);
  EXPECT_EQ(v[0]->source, "edges_vertices[4-7]");
  EXPECT_NEAR(length(*v[0]), 16, 1e-12);
}

}  // namespace
}  // namespace cf::pattern
