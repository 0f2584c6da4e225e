#include "pattern/svg_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "pattern/curve_flattening.h"

namespace cf::pattern {
namespace {

using Eigen::Vector2d;
using Kind = PathSegment::Kind;

// The polyline through the segment ends only (curves as their chords).
std::vector<Vector2d> ends(const Subpath& p) {
  std::vector<Vector2d> out{p.start};
  for (const auto& s : p.segments) out.push_back(s.end);
  return out;
}

void expect_points(const std::vector<Vector2d>& got, const std::vector<Vector2d>& want) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) {
    EXPECT_NEAR(got[i].x(), want[i].x(), 1e-12) << "point " << i;
    EXPECT_NEAR(got[i].y(), want[i].y(), 1e-12) << "point " << i;
  }
}

TEST(SvgPath, MovetoLinetoAbsoluteAndRelative) {
  auto a = parse_path_data("M 1 2 L 3 4 L 5 -6");
  auto r = parse_path_data("m 1 2 l 2 2 l 2 -10");
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(r.size(), 1u);
  expect_points(ends(a[0]), {{1, 2}, {3, 4}, {5, -6}});
  expect_points(ends(r[0]), ends(a[0]));
  EXPECT_FALSE(a[0].closed);
}

TEST(SvgPath, ImplicitLinetoAfterMoveto) {
  auto a = parse_path_data("M1,2 3,4 5,6");
  auto r = parse_path_data("m1,2 2,2 2,2");
  expect_points(ends(a[0]), {{1, 2}, {3, 4}, {5, 6}});
  expect_points(ends(r[0]), ends(a[0]));
  for (const auto& s : a[0].segments) EXPECT_EQ(s.kind, Kind::Line);
}

TEST(SvgPath, HorizontalAndVertical) {
  auto a = parse_path_data("M10 10 H 20 V 30 H 5 V 0");
  auto r = parse_path_data("M10 10 h 10 v 20 h -15 v -30");
  expect_points(ends(a[0]), {{10, 10}, {20, 10}, {20, 30}, {5, 30}, {5, 0}});
  expect_points(ends(r[0]), ends(a[0]));
  // Implicit repeats of H and V.
  expect_points(ends(parse_path_data("M0 0 H 1 2 3")[0]), {{0, 0}, {1, 0}, {2, 0}, {3, 0}});
  expect_points(ends(parse_path_data("M0 0 v 1 1 1")[0]), {{0, 0}, {0, 1}, {0, 2}, {0, 3}});
}

TEST(SvgPath, CompactNumbers) {
  // "1.5.5" is 1.5 then .5; "-1-2" two numbers; exponents; no separators.
  expect_points(ends(parse_path_data("M1.5.5L-1-2l1e1-1E-1")[0]), {{1.5, 0.5}, {-1, -2}, {9, -2.1}});
  expect_points(ends(parse_path_data("M+1,+2L3.e1,4")[0]), {{1, 2}, {30, 4}});
  expect_points(ends(parse_path_data("  M\t1\n2\r\nL 3 , 4  ")[0]), {{1, 2}, {3, 4}});
}

TEST(SvgPath, CubicAbsoluteRelativeAndImplicit) {
  auto a = parse_path_data("M0 0 C 1 2 3 4 5 6 7 8 9 10 11 12");
  auto r = parse_path_data("M0 0 c 1 2 3 4 5 6 2 2 4 4 6 6");
  ASSERT_EQ(a[0].segments.size(), 2u);
  ASSERT_EQ(r[0].segments.size(), 2u);
  for (int k = 0; k < 2; ++k) {
    const auto& sa = a[0].segments[k];
    const auto& sr = r[0].segments[k];
    EXPECT_EQ(sa.kind, Kind::Cubic);
    EXPECT_TRUE(sa.c1.isApprox(sr.c1) && sa.c2.isApprox(sr.c2) && sa.end.isApprox(sr.end)) << k;
  }
  EXPECT_EQ(a[0].segments[1].c1, Vector2d(7, 8));
  EXPECT_EQ(a[0].segments[1].end, Vector2d(11, 12));
}

TEST(SvgPath, SmoothCubicReflectsThePreviousControlPoint) {
  auto a = parse_path_data("M0 0 C 0 1 2 1 2 0 S 4 -1 4 0");
  auto r = parse_path_data("M0 0 c 0 1 2 1 2 0 s 2 -1 2 0");
  const auto& s = a[0].segments[1];
  EXPECT_EQ(s.kind, Kind::Cubic);
  EXPECT_EQ(s.c1, Vector2d(2, -1));  // reflection of (2, 1) about (2, 0)
  EXPECT_EQ(s.c2, Vector2d(4, -1));
  EXPECT_TRUE(r[0].segments[1].c1.isApprox(s.c1));
  // Without a previous cubic the first control point is the current point.
  auto lone = parse_path_data("M1 1 S 2 2 3 1");
  EXPECT_EQ(lone[0].segments[0].c1, Vector2d(1, 1));
  // After a line, too.
  auto after_line = parse_path_data("M0 0 L 1 1 S 2 2 3 1");
  EXPECT_EQ(after_line[0].segments[1].c1, Vector2d(1, 1));
}

TEST(SvgPath, QuadraticsBecomeExactCubics) {
  auto q = parse_path_data("M0 0 Q 1 2 2 0");
  const auto& s = q[0].segments[0];
  EXPECT_EQ(s.kind, Kind::Cubic);
  for (double u : {0.0, 0.25, 0.5, 0.8, 1.0}) {
    const Vector2d want =
        (1 - u) * (1 - u) * Vector2d(0, 0) + 2 * u * (1 - u) * Vector2d(1, 2) + u * u * Vector2d(2, 0);
    EXPECT_LT((segment_point(q[0].start, s, u) - want).norm(), 1e-14) << u;
  }
  auto r = parse_path_data("m0 0 q 1 2 2 0");
  EXPECT_TRUE(r[0].segments[0].c1.isApprox(s.c1));
}

TEST(SvgPath, SmoothQuadraticReflects) {
  // T after Q reflects the control point: (1,2) about (2,0) is (3,-2).
  auto t = parse_path_data("M0 0 Q 1 2 2 0 T 4 0");
  auto rt = parse_path_data("M0 0 q 1 2 2 0 t 2 0");
  auto want = parse_path_data("M0 0 Q 1 2 2 0 Q 3 -2 4 0");
  for (auto* p : {&t, &rt}) {
    const auto& s = (*p)[0].segments[1];
    const auto& w = want[0].segments[1];
    EXPECT_TRUE(s.c1.isApprox(w.c1) && s.c2.isApprox(w.c2) && s.end.isApprox(w.end));
  }
  // Chained T keeps reflecting; T without a previous Q is a straight line.
  auto tt = parse_path_data("M0 0 Q 1 2 2 0 T 4 0 T 6 0");
  auto wt = parse_path_data("M0 0 Q 1 2 2 0 Q 3 -2 4 0 Q 5 2 6 0");
  EXPECT_TRUE(tt[0].segments[2].c1.isApprox(wt[0].segments[2].c1));
  auto lone = parse_path_data("M0 0 T 3 0");
  EXPECT_TRUE(lone[0].segments[0].c1.isApprox(Vector2d(0, 0)));
  EXPECT_TRUE(lone[0].segments[0].c2.isApprox(Vector2d(1, 0)));
}

TEST(SvgPath, ClosepathAndSubpaths) {
  auto p = parse_path_data("M0 0 L1 0 L1 1 Z M 5 5 l 1 0 z");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_TRUE(p[0].closed);
  EXPECT_TRUE(p[1].closed);
  expect_points(ends(p[1]), {{5, 5}, {6, 5}});
  // After Z a drawing command starts a new subpath at the closed one's start.
  auto q = parse_path_data("M0 0 L1 0 L1 1 Z L 3 3");
  ASSERT_EQ(q.size(), 2u);
  expect_points(ends(q[1]), {{0, 0}, {3, 3}});
  auto rel = parse_path_data("M2 2 l1 0 z l 1 1");
  expect_points(ends(rel[1]), {{2, 2}, {3, 3}});
  // A relative moveto after Z is relative to the subpath start.
  auto m = parse_path_data("M2 2 l1 0 z m 1 1 l 1 0");
  expect_points(ends(m[1]), {{3, 3}, {4, 3}});
  // Bare movetos draw nothing.
  EXPECT_TRUE(parse_path_data("M1 1").empty());
  EXPECT_EQ(parse_path_data("M1 1 M2 2 L3 3").size(), 1u);
  // A first relative moveto is absolute.
  expect_points(ends(parse_path_data("m 4 5 l 1 1")[0]), {{4, 5}, {5, 6}});
}

TEST(SvgPath, ArcEndpointsAreExact) {
  auto a = parse_path_data("M 10 20 A 5 5 0 0 1 20 20");
  ASSERT_EQ(a[0].segments.size(), 1u);
  const auto& s = a[0].segments[0];
  EXPECT_EQ(s.kind, Kind::Arc);
  EXPECT_EQ(s.end, Vector2d(20, 20));
  EXPECT_LT((segment_point(a[0].start, s, 0) - Vector2d(10, 20)).norm(), 1e-12);
  EXPECT_LT((segment_point(a[0].start, s, 1 - 1e-12) - Vector2d(20, 20)).norm(), 1e-9);
  EXPECT_LT((s.centre - Vector2d(15, 20)).norm(), 1e-12);
  auto r = parse_path_data("m 10 20 a 5 5 0 0 1 10 0");
  EXPECT_EQ(r[0].segments[0].end, Vector2d(20, 20));
}

TEST(SvgPath, ArcFlagsPickTheFourArcs) {
  // From (0,0) to (10,0) with radius 10: two centres, small and large arcs.
  // In SVG's y-down frame sweep=1 runs with increasing angle.
  struct Case {
    bool large, sweep;
    double expect_dt_sign;
    bool expect_large;
  };
  for (Case c : {Case{false, false, -1, false}, Case{false, true, 1, false}, Case{true, false, -1, true},
                 Case{true, true, 1, true}}) {
    PathSegment s;
    ASSERT_TRUE(arc_segment({0, 0}, 10, 10, 0, c.large, c.sweep, {10, 0}, s));
    EXPECT_EQ(s.dt > 0 ? 1 : -1, c.expect_dt_sign) << c.large << c.sweep;
    EXPECT_EQ(std::abs(s.dt) > std::numbers::pi, c.expect_large) << c.large << c.sweep;
    // The small and large arcs of one sweep are on opposite centres and sum to a full turn.
    EXPECT_NEAR(s.centre.x(), 5, 1e-12);
    EXPECT_NEAR(std::abs(s.centre.y()), std::sqrt(75.0), 1e-12);
    EXPECT_NEAR(std::abs(s.dt), c.large ? 2 * std::numbers::pi - std::acos(0.5) : std::acos(0.5), 1e-12);
  }
  // The centre lies on the side the flags say (F.6.5: sign from fA != fS).
  PathSegment s;
  arc_segment({0, 0}, 10, 10, 0, false, true, {10, 0}, s);
  EXPECT_GT(s.centre.y(), 0);
  arc_segment({0, 0}, 10, 10, 0, true, true, {10, 0}, s);
  EXPECT_LT(s.centre.y(), 0);
}

TEST(SvgPath, ArcFlagsWithoutSeparators) {
  // "a5 5 0 015 5": flags 0 and 1 then 5 5; also "0,1".
  auto a = parse_path_data("M0 0a5 5 0 015 5");
  auto b = parse_path_data("M0 0a5,5,0,0,1,5,5");
  ASSERT_EQ(a[0].segments.size(), 1u);
  EXPECT_EQ(a[0].segments[0].end, Vector2d(5, 5));
  EXPECT_NEAR(a[0].segments[0].dt, b[0].segments[0].dt, 1e-15);
  EXPECT_TRUE(a[0].segments[0].centre.isApprox(b[0].segments[0].centre));
  // Implicit repeat of arcs.
  auto c = parse_path_data("M0 0 A 1 1 0 0 1 2 0 1 1 0 0 1 4 0");
  EXPECT_EQ(c[0].segments.size(), 2u);
}

TEST(SvgPath, ArcRadiiTooSmallAreScaledUp) {
  // Radius 1 cannot span 10: scaled to exactly 5, a half circle about the midpoint.
  PathSegment s;
  ASSERT_TRUE(arc_segment({0, 0}, 1, 1, 0, false, true, {10, 0}, s));
  EXPECT_NEAR(s.a.norm(), 5, 1e-12);
  EXPECT_NEAR(s.b.norm(), 5, 1e-12);
  EXPECT_LT((s.centre - Vector2d(5, 0)).norm(), 1e-12);
  EXPECT_NEAR(std::abs(s.dt), std::numbers::pi, 1e-12);
  // An ellipse: ratio kept (2:1), scaled until it fits.
  ASSERT_TRUE(arc_segment({0, 0}, 2, 1, 0, false, true, {0, 10}, s));
  EXPECT_NEAR(s.a.norm() / s.b.norm(), 2, 1e-12);
  EXPECT_NEAR(s.b.norm(), 5, 1e-12);
}

TEST(SvgPath, DegenerateArcs) {
  PathSegment s;
  EXPECT_FALSE(arc_segment({1, 1}, 5, 5, 0, false, false, {1, 1}, s));  // same endpoints: omitted
  ASSERT_TRUE(arc_segment({0, 0}, 0, 5, 0, false, false, {3, 4}, s));   // zero radius: a line
  EXPECT_EQ(s.kind, Kind::Line);
  auto p = parse_path_data("M0 0 A 5 5 0 0 0 0 0 L 1 1");
  ASSERT_EQ(p[0].segments.size(), 1u);
  EXPECT_EQ(p[0].segments[0].kind, Kind::Line);
  // Negative radii are taken as absolute values.
  PathSegment a, b;
  arc_segment({0, 0}, -5, -5, 0, false, true, {5, 5}, a);
  arc_segment({0, 0}, 5, 5, 0, false, true, {5, 5}, b);
  EXPECT_TRUE(a.centre.isApprox(b.centre));
}

TEST(SvgPath, RotatedEllipticalArcPointsLieOnTheEllipse) {
  // Ellipse rx=8, ry=3 rotated 30°, centre (4,5): pick two points on it and
  // check every flattened point satisfies the ellipse equation within tolerance.
  const double rx = 8, ry = 3, phi = 30 * std::numbers::pi / 180;
  const Vector2d c(4, 5);
  auto on = [&](double t) {
    return Vector2d(c.x() + rx * std::cos(phi) * std::cos(t) - ry * std::sin(phi) * std::sin(t),
                    c.y() + rx * std::sin(phi) * std::cos(t) + ry * std::cos(phi) * std::sin(t));
  };
  const Vector2d p0 = on(0.3), p1 = on(2.5);
  int on_original = 0;
  for (bool large : {false, true}) {
    for (bool sweep : {false, true}) {
      PathSegment s;
      ASSERT_TRUE(arc_segment(p0, rx, ry, 30, large, sweep, p1, s));
      const double tol = 1e-3;
      std::vector<Vector2d> pts{p0};
      append_flattened(p0, s, tol, pts);
      EXPECT_EQ(pts.back(), p1);
      // Distance to the ellipse, to first order: |implicit| / |gradient|.
      auto distance = [&](const Vector2d& p) {
        const Vector2d d = p - s.centre;
        const double x = std::cos(phi) * d.x() + std::sin(phi) * d.y();
        const double y = -std::sin(phi) * d.x() + std::cos(phi) * d.y();
        const double f = x * x / (rx * rx) + y * y / (ry * ry) - 1;
        const double g = 2 * std::hypot(x / (rx * rx), y / (ry * ry));
        return std::abs(f) / g;
      };
      // Two of the four flag choices use the ellipse the points came from.
      if ((s.centre - c).norm() < 1e-12) ++on_original;
      for (const auto& p : pts) EXPECT_LT(distance(p), 1e-9) << large << sweep;
      // Chords stay within the tolerance: check points along each chord.
      double worst = 0;
      for (size_t i = 1; i < pts.size(); ++i)
        for (double u = 0; u <= 1; u += 0.125)
          worst = std::max(worst, distance((1 - u) * pts[i - 1] + u * pts[i]));
      EXPECT_LE(worst, tol * 1.01);
      EXPECT_GT(worst, tol * 0.1);  // not wildly over-refined either
    }
  }
  EXPECT_EQ(on_original, 2);
}

TEST(SvgPath, TransformedArcStaysExact) {
  auto p = parse_path_data("M 0 0 A 5 5 0 0 1 10 0");
  Eigen::Affine2d m = Eigen::Affine2d::Identity();
  m.matrix() << 2, 0.5, 3, 0.1, -1, 4, 0, 0, 1;  // skewing, mirroring
  Subpath t = transformed(p[0], m);
  for (double u : {0.0, 0.3, 0.7, 1.0}) {
    const Vector2d a = m * segment_point(p[0].start, p[0].segments[0], u);
    const Vector2d b = segment_point(t.start, t.segments[0], u);
    EXPECT_LT((a - b).norm(), 1e-12) << u;
  }
}

struct BadPath {
  const char* d;
  const char* message;
};

class SvgPathErrors : public testing::TestWithParam<BadPath> {};

TEST_P(SvgPathErrors, NameTheTokenAndOffset) {
  try {
    parse_path_data(GetParam().d);
    FAIL() << "no error for " << GetParam().d;
  } catch (const PathDataError& e) {
    EXPECT_EQ(std::string(e.what()), GetParam().message);
  }
}

INSTANTIATE_TEST_SUITE_P(
    All, SvgPathErrors,
    testing::Values(BadPath{"L 1 2", "path data must begin with a moveto at \"L 1 2\" (offset 0)"},
                    BadPath{"1 2", "path data must begin with a moveto at \"1 2\" (offset 0)"},
                    BadPath{"M 1 x", "expected a number at \"x\" (offset 4)"},
                    BadPath{"M 1", "expected a number at end of data (offset 3)"},
                    BadPath{"M 0 0 L 1 2 3", "expected a number at end of data (offset 13)"},
                    BadPath{"M 0 0 K 1 2", "unknown path command at \"K 1 2\" (offset 6)"},
                    BadPath{"M 0 0 A 1 1 0 2 0 5 5", "expected an arc flag (0 or 1) at \"2 0 5 5\" (offset 14)"},
                    BadPath{"M 0 0 L 1e999 0", "number out of range at \"1e999 0\" (offset 8)"},
                    BadPath{"M 0 0 L nan 0", "expected a number at \"nan 0\" (offset 8)"},
                    BadPath{"M 0 0 Z 5", "expected a command after Z at \"5\" (offset 8)"},
                    BadPath{"M 0 0 L 1,,2", "expected a number at \",2\" (offset 10)"}));

}  // namespace
}  // namespace cf::pattern

namespace cf::pattern {
namespace {

// Whatever the bytes, path data parses or fails with a PathDataError, and
// what parses has only finite coordinates and non-empty subpaths.
TEST(SvgPathFuzz, RandomPathDataParsesOrFailsCleanly) {
  std::mt19937 rng(11);
  // Tokens rather than characters, so that a fair share is valid: commands,
  // numbers in SVG's many spellings, separators, and the odd stray byte.
  const std::vector<std::string> commands = {"M", "m", "L", "l", "H", "h", "V", "v", "C", "c",
                                             "S", "s", "Q", "q", "T", "t", "A", "a", "Z", "z"};
  const std::vector<std::string> numbers = {"0", "1", "-2.5", ".5", "1e2", "-1E-1", "3.", "+4", "1.5.5", "01"};
  const std::vector<std::string> separators = {" ", ",", "", "\n", " , "};
  const std::string junk = "x#(%e";
  std::uniform_int_distribution<size_t> tokens(0, 30), any(0, 1000);
  size_t parsed = 0, failed = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    std::string d = "M0 0";
    for (size_t i = tokens(rng); i > 0; --i) {
      const size_t r = any(rng);
      if (r < 180)
        d += commands[r % commands.size()];
      else if (r < 990)
        d += numbers[r % numbers.size()];
      else
        d += junk[r % junk.size()];
      d += separators[any(rng) % separators.size()];
    }
    try {
      for (const auto& p : parse_path_data(d)) {
        EXPECT_FALSE(p.segments.empty()) << d;
        EXPECT_TRUE(p.start.allFinite()) << d;
        for (const auto& s : p.segments) {
          EXPECT_TRUE(s.end.allFinite() && s.c1.allFinite() && s.c2.allFinite()) << d;
          EXPECT_TRUE(s.centre.allFinite() && s.a.allFinite() && s.b.allFinite()) << d;
        }
      }
      ++parsed;
    } catch (const PathDataError&) {
      ++failed;
    }
  }
  // Both outcomes happen, or the generator is not exercising anything.
  EXPECT_GT(parsed, 100u);
  EXPECT_GT(failed, 100u);
}

}  // namespace
}  // namespace cf::pattern
