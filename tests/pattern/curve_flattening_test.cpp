#include "pattern/curve_flattening.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace cf::pattern {
namespace {

using Eigen::Vector2d;

double segment_distance(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d ab = b - a;
  const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double polyline_distance(const Vector2d& p, const std::vector<Vector2d>& poly) {
  double best = 1e300;
  for (size_t i = 1; i < poly.size(); ++i) best = std::min(best, segment_distance(p, poly[i - 1], poly[i]));
  return best;
}

// Two-sided distance between a segment and its polyline, from dense samples.
// Sample spacing is kept far below the tolerance so sampling error is small.
std::pair<double, double> distances(const Vector2d& start, const PathSegment& s, const std::vector<Vector2d>& poly,
                                    int samples) {
  std::vector<Vector2d> curve(static_cast<size_t>(samples) + 1);
  for (int k = 0; k <= samples; ++k) curve[static_cast<size_t>(k)] = segment_point(start, s, double(k) / samples);
  double curve_to_poly = 0;
  for (const auto& c : curve) curve_to_poly = std::max(curve_to_poly, polyline_distance(c, poly));
  double poly_to_curve = 0;
  for (size_t i = 1; i < poly.size(); ++i) {
    for (double u = 0; u <= 1.0001; u += 0.125) {
      const Vector2d q = (1 - u) * poly[i - 1] + u * poly[i];
      double best = 1e300;
      for (const auto& c : curve) best = std::min(best, (c - q).squaredNorm());
      poly_to_curve = std::max(poly_to_curve, std::sqrt(best));
    }
  }
  return {curve_to_poly, poly_to_curve};
}

TEST(CurveFlattening, RandomCubicsStayWithinTolerance) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-50, 50);
  for (int trial = 0; trial < 20; ++trial) {
    PathSegment s;
    s.kind = PathSegment::Kind::Cubic;
    const Vector2d start(coord(rng), coord(rng));
    s.c1 = Vector2d(coord(rng), coord(rng));
    s.c2 = Vector2d(coord(rng), coord(rng));
    s.end = Vector2d(coord(rng), coord(rng));
    for (double tol : {0.5, 0.05}) {
      std::vector<Vector2d> poly{start};
      append_flattened(start, s, tol, poly);
      EXPECT_EQ(poly.back(), s.end);
      auto [c2p, p2c] = distances(start, s, poly, 6000);
      // The curve is at most ~150 long, so 6000 samples are < 0.03 apart:
      // sampling can overstate poly-to-curve by half that.
      EXPECT_LE(c2p, tol) << trial;
      EXPECT_LE(p2c, tol + 0.015) << trial;
      // And not over-refined: the worst chord is a fair fraction of the bound
      // (at 0.5 on curves of radius 10-100 the length rule splits further:
      // its chords stay within 2.5e-4 of their piece's length).
      EXPECT_GT(c2p, tol > 0.1 ? tol / 64 : tol / 16) << trial;
    }
  }
}

TEST(CurveFlattening, PieceCountGrowsAsTheInverseSquareRootOfTheTolerance) {
  PathSegment s;
  s.kind = PathSegment::Kind::Cubic;
  s.c1 = Vector2d(0, 100);
  s.c2 = Vector2d(100, 100);
  s.end = Vector2d(100, 0);
  std::vector<Vector2d> coarse{Vector2d(0, 0)}, fine{Vector2d(0, 0)};
  append_flattened(Vector2d(0, 0), s, 1e-2, coarse);
  append_flattened(Vector2d(0, 0), s, 1e-4, fine);
  // Halving gives powers of two, so allow a factor of two around 10x.
  const double ratio = double(fine.size() - 1) / double(coarse.size() - 1);
  EXPECT_GE(ratio, 5);
  EXPECT_LE(ratio, 20);
}

TEST(CurveFlattening, StraightCubicIsOnePiece) {
  PathSegment s;
  s.kind = PathSegment::Kind::Cubic;
  s.c1 = Vector2d(1, 1);
  s.c2 = Vector2d(2, 2);
  s.end = Vector2d(3, 3);
  std::vector<Vector2d> poly{Vector2d(0, 0)};
  append_flattened(Vector2d(0, 0), s, 1e-6, poly);
  EXPECT_EQ(poly.size(), 2u);
}

TEST(CurveFlattening, CuspAndLoopCubics) {
  // A cusp (control points crossed) and a loop; both must stay within tolerance.
  for (auto [c1, c2] :
       {std::pair{Vector2d(100, 100), Vector2d(0, 100)}, std::pair{Vector2d(150, 100), Vector2d(-50, 100)}}) {
    PathSegment s;
    s.kind = PathSegment::Kind::Cubic;
    s.c1 = c1;
    s.c2 = c2;
    s.end = Vector2d(100, 0);
    std::vector<Vector2d> poly{Vector2d(0, 0)};
    append_flattened(Vector2d(0, 0), s, 0.05, poly);
    auto [c2p, p2c] = distances(Vector2d(0, 0), s, poly, 8000);
    EXPECT_LE(c2p, 0.05);
    EXPECT_LE(p2c, 0.05 + 0.02);
  }
}

// The points the flattening makes are marked, the drawn ones (the start and
// every segment's end, a line's too) are not: cleaning may slide only the
// former along the curve (lib/mesh curve_points.cpp).
TEST(CurveFlattening, MarksThePointsItMade) {
  auto p = parse_path_data("M0 0 L 10 0 C 20 0 20 10 10 10 A 5 5 0 0 1 10 0");
  std::vector<char> made;
  const auto pts = flattened(p[0], 0.01, made);
  ASSERT_EQ(made.size(), pts.size());
  EXPECT_EQ(pts, flattened(p[0], 0.01));
  std::vector<Vector2d> drawn;
  for (size_t i = 0; i < pts.size(); ++i)
    if (!made[i]) drawn.push_back(pts[i]);
  ASSERT_EQ(drawn.size(), 4u);
  EXPECT_EQ(drawn[0], Vector2d(0, 0));
  EXPECT_EQ(drawn[1], Vector2d(10, 0));
  EXPECT_EQ(drawn[2], Vector2d(10, 10));
  EXPECT_EQ(drawn[3], Vector2d(10, 0));
  EXPECT_GT(pts.size() - drawn.size(), 8u);
}

TEST(CurveFlattening, WholeSubpath) {
  auto p = parse_path_data("M0 0 L 10 0 C 20 0 20 10 10 10 A 5 5 0 0 1 10 0");
  auto pts = flattened(p[0], 0.01);
  EXPECT_EQ(pts.front(), Vector2d(0, 0));
  EXPECT_EQ(pts[1], Vector2d(10, 0));
  EXPECT_EQ(pts.back(), Vector2d(10, 0));
  EXPECT_GT(pts.size(), 10u);
}

TEST(CurveFlattening, SizeBoundHoldsWithoutFlattening) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coord(-100, 100);
  std::uniform_real_distribution<double> log_tol(-4, 1);
  for (int trial = 0; trial < 300; ++trial) {
    const Vector2d start(coord(rng), coord(rng));
    PathSegment s;
    const double tol = std::pow(10.0, log_tol(rng));
    if (trial % 3 == 0) {
      const double rx = std::abs(coord(rng)) + 1, ry = std::abs(coord(rng)) + 1;
      if (!arc_segment(start, rx, ry, coord(rng), trial % 2 == 0, trial % 4 < 2, Vector2d(coord(rng), coord(rng)),
                       s))
        continue;
    } else {
      s.kind = PathSegment::Kind::Cubic;
      s.c1 = Vector2d(coord(rng), coord(rng));
      s.c2 = Vector2d(coord(rng), coord(rng));
      s.end = trial % 5 == 0 ? start : Vector2d(coord(rng), coord(rng));  // some loops back to the start
    }
    std::vector<Vector2d> out;
    append_flattened(start, s, tol, out);
    const double bound = flattened_size_bound(start, s, tol);
    if (s.kind == PathSegment::Kind::Arc || s.kind == PathSegment::Kind::Line) {
      EXPECT_EQ(bound, static_cast<double>(out.size())) << trial;  // exact
    } else {
      EXPECT_GE(bound, static_cast<double>(out.size())) << trial;
    }
  }
  // A whole subpath: its start plus every segment's points.
  auto p = parse_path_data("M0 0 L 10 0 C 20 0 20 10 10 10 A 5 5 0 0 1 10 0");
  EXPECT_GE(flattened_size_bound(p[0], 0.01), static_cast<double>(flattened(p[0], 0.01).size()));
}

}  // namespace
}  // namespace cf::pattern

namespace cf::pattern {
namespace {

double length_of(const std::vector<Eigen::Vector2d>& p) {
  double l = 0;
  for (size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

// A chord of sagitta s on a curve of radius R is short by about s / 3R of
// it, so a tolerance fixed by the sheet's size made small curves short
// (HexSpiralTess's spirals by 0.1-0.2%). The flattening also bounds that
// share: here a circle of R 20 mm at the 0.138 mm tolerance of a 550 mm
// sheet (0.23% short by the tolerance alone), as arcs and as the usual four
// cubics, comes out within 2.5e-4 of its length.
TEST(CurveFlattening, ChordsKeepTheLengthOfSmallCurves) {
  const double r = 20, tol = 0.138;
  auto arcs = parse_path_data("M20 0 A 20 20 0 0 1 -20 0 A 20 20 0 0 1 20 0");
  const double k = 4.0 / 3 * (std::sqrt(2.0) - 1) * r;  // cubic quarter circles
  auto cubics = parse_path_data("M20 0 C 20 " + std::to_string(k) + " " + std::to_string(k) + " 20 0 20 C " +
                                std::to_string(-k) + " 20 -20 " + std::to_string(k) + " -20 0 C -20 " +
                                std::to_string(-k) + " " + std::to_string(-k) + " -20 0 -20 C " +
                                std::to_string(k) + " -20 20 " + std::to_string(-k) + " 20 0");
  for (const auto* p : {&arcs, &cubics}) {
    const Subpath& sub = (*p)[0];
    // The curve's own length, from 20000 points a segment (the cubics are
    // 1.4e-4 longer than the circle they approximate).
    double exact = 0;
    Vector2d cur = sub.start;
    for (const auto& s : sub.segments) {
      Vector2d prev = cur;
      for (int i = 1; i <= 20000; ++i) {
        const Vector2d q = segment_point(cur, s, i / 20000.0);
        exact += (q - prev).norm(), prev = q;
      }
      cur = s.end;
    }
    EXPECT_NEAR(exact, 2 * std::numbers::pi * r, 2e-4 * exact);
    const double l = length_of(flattened(sub, tol));
    EXPECT_LE(l, exact) << (p == &arcs ? "arcs" : "cubics");
    EXPECT_GT(l, exact * (1 - 2.5e-4)) << (p == &arcs ? "arcs" : "cubics");
  }
}

}  // namespace
}  // namespace cf::pattern
