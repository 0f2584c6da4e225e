#include "pattern/curve_flattening.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "util/check.h"

namespace cf::pattern {
namespace {

using Eigen::Vector2d;

// A point as two doubles: flatten_cubic() is the reader's innermost loop, and
// the fuzz build (UBSan) does not inline Eigen's 2-vector expressions, which
// made them most of its time on curves. The operations are Eigen's, in its
// order (a squared norm is x² + y²), so the points are the same to the bit.
struct Point {
  double x, y;
};

Point midpoint(const Point& a, const Point& b) { return {(a.x + b.x) / 2, (a.y + b.y) / 2}; }

double distance(const Point& a, const Point& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  return std::sqrt(dx * dx + dy * dy);
}

// The distance from p to the segment from a to a + ab (len2 = |ab|²).
double segment_distance(const Point& p, const Point& a, double abx, double aby, double len2) {
  const double t = len2 > 0 ? std::clamp(((p.x - a.x) * abx + (p.y - a.y) * aby) / len2, 0.0, 1.0) : 0.0;
  const double dx = p.x - (a.x + t * abx), dy = p.y - (a.y + t * aby);
  return std::sqrt(dx * dx + dy * dy);
}

// A chord of a piece of curve turning through an angle θ is shorter than the
// piece by about θ²/24 of it whatever the tolerance, which on a curve of
// radius R is the sagitta s over 3R: a fixed tolerance makes small curves of a
// large sheet short (HexSpiralTess, 0.138 mm on spirals of a few tens of mm:
// -0.2%; -0.08% with this rule, which doubles its triangles). So a piece is also split until its chord is within
// this share of its length, down to a sagitta of kLengthFloor times the tolerance (tiny curves, whose share of a
// sheet's crease length is small, stop there).
constexpr double kRelativeLength = 2.5e-4;
constexpr double kLengthFloor = 1.0 / 16;

// The curve lies in the hull of its control points, so when both inner
// points are within tol of the chord the whole curve is, and (being a path
// from one end of the chord to the other inside that band) it passes within
// tol of every chord point too. A cubic's length lies between its chord c and
// its control polygon p, about (c + p) / 2 (Gravesen), so p - c <= 2 ε c keeps
// the chord within ε of the piece's length (exact to 0.1% on circle pieces).
void flatten_cubic(const Point& p0, const Point& p1, const Point& p2, const Point& p3, double tol, int depth,
                   std::vector<Vector2d>& out) {
  const double abx = p3.x - p0.x, aby = p3.y - p0.y;  // the chord, measured once
  const double len2 = abx * abx + aby * aby;
  const double flatness =
      std::max(segment_distance(p1, p0, abx, aby, len2), segment_distance(p2, p0, abx, aby, len2));
  const double chord = std::sqrt(len2);
  const double polygon = distance(p0, p1) + distance(p1, p2) + distance(p2, p3);
  if (depth == 0 ||
      (flatness <= tol && (flatness <= kLengthFloor * tol || polygon - chord <= 2 * kRelativeLength * chord))) {
    out.emplace_back(p3.x, p3.y);
    return;
  }
  const Point p01 = midpoint(p0, p1), p12 = midpoint(p1, p2), p23 = midpoint(p2, p3);
  const Point p012 = midpoint(p01, p12), p123 = midpoint(p12, p23);
  const Point mid = midpoint(p012, p123);
  flatten_cubic(p0, p01, p012, mid, tol, depth - 1, out);
  flatten_cubic(mid, p123, p23, p3, tol, depth - 1, out);
}

// The effective tolerance of a cubic: halving 30 times reaches pieces 1e-9
// of the curve, past that the tolerance is below what doubles resolve.
double cubic_tolerance(const Vector2d& start, const PathSegment& s, double tolerance) {
  const double scale = std::max({start.cwiseAbs().maxCoeff(), s.end.cwiseAbs().maxCoeff(),
                                 s.c1.cwiseAbs().maxCoeff(), s.c2.cwiseAbs().maxCoeff()});
  return std::max(tolerance, 1e-13 * scale);
}

// The number of equal steps in angle of an arc's polyline.
long arc_pieces(const PathSegment& s, double tolerance) {
  // Relative to the chord of an ellipse piece of half-angle h, the curve
  // deviates by at most R (1 - cos h), R its largest radius.
  Eigen::Matrix2d axes;
  axes << s.a, s.b;
  const Eigen::Vector2d radii = Eigen::JacobiSVD<Eigen::Matrix2d>(axes).singularValues();
  const double r = radii(0);
  double h = std::numbers::pi / 4;  // at least 4 pieces per half turn keeps the shape
  if (tolerance < r) h = std::min(h, std::acos(1 - tolerance / r));
  // A step of 2h in the parameter turns the tangent by at most 2h r / r_min,
  // and a chord turning through 2h is short by about h² / 6 of its piece.
  const double h_length = std::sqrt(6 * kRelativeLength) * radii(1) / r;
  const double floor = kLengthFloor * tolerance;
  if (floor < r) h = std::min(h, std::max(h_length, std::acos(1 - floor / r)));
  h = std::max(h, 1e-6);
  return std::max(1L, static_cast<long>(std::ceil(std::abs(s.dt) / (2 * h))));
}

}  // namespace

double flattened_size_bound(const Vector2d& start, const PathSegment& s, double tolerance) {
  switch (s.kind) {
    case PathSegment::Kind::Line:
      return 1;
    case PathSegment::Kind::Cubic: {
      // The inner control points lie within M = the largest second difference
      // of the chord's third points, so within M of the chord; each halving
      // divides the second differences by at least 4. So after
      // ceil(log4(M / tol)) levels (at most 30) every piece is flat enough,
      // tol here the floor of the length rule.
      const double tol = kLengthFloor * cubic_tolerance(start, s, tolerance);
      const double m = std::max((start - 2 * s.c1 + s.c2).norm(), (s.c1 - 2 * s.c2 + s.end).norm());
      if (!(m > tol)) return 1;
      const double levels = std::min(30.0, std::ceil(std::log(m / tol) / std::log(4.0)));
      return std::exp2(levels);
    }
    case PathSegment::Kind::Arc:
      return static_cast<double>(arc_pieces(s, tolerance));
  }
  return 1;
}

double flattened_size_bound(const Subpath& p, double tolerance) {
  double n = 1;
  Vector2d cur = p.start;
  for (const auto& s : p.segments) {
    n += flattened_size_bound(cur, s, tolerance);
    cur = s.end;
  }
  return n;
}

void append_flattened(const Vector2d& start, const PathSegment& s, double tolerance, std::vector<Vector2d>& out) {
  CHECK_GT(tolerance, 0.0);
  switch (s.kind) {
    case PathSegment::Kind::Line:
      out.push_back(s.end);
      return;
    case PathSegment::Kind::Cubic:
      flatten_cubic({start.x(), start.y()}, {s.c1.x(), s.c1.y()}, {s.c2.x(), s.c2.y()}, {s.end.x(), s.end.y()},
                    cubic_tolerance(start, s, tolerance), 30, out);
      return;
    case PathSegment::Kind::Arc: {
      const long n = arc_pieces(s, tolerance);
      for (long i = 1; i < n; ++i) {
        const double t = s.t0 + s.dt * static_cast<double>(i) / static_cast<double>(n);
        out.push_back(s.centre + s.a * std::cos(t) + s.b * std::sin(t));
      }
      out.push_back(s.end);
      return;
    }
  }
}

std::vector<Vector2d> flattened(const Subpath& p, double tolerance) {
  std::vector<char> made;
  return flattened(p, tolerance, made);
}

std::vector<Vector2d> flattened(const Subpath& p, double tolerance, std::vector<char>& made) {
  std::vector<Vector2d> out{p.start};
  made.assign(1, 0);
  Vector2d cur = p.start;
  for (const auto& s : p.segments) {
    append_flattened(cur, s, tolerance, out);
    made.resize(out.size(), 1);
    made.back() = 0;  // the segment's end, exactly
    cur = s.end;
  }
  return out;
}

}  // namespace cf::pattern
