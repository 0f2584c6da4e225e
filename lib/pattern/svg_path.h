#pragma once
// SVG path data ("d" attribute) parsed into subpaths of lines, cubic Béziers
// and elliptical arcs, in user units. Quadratics become exact cubics and arcs
// get the centre parameterisation of SVG 1.1 appendix F.6, so that a
// transform and the flattening (curve_flattening.h) see only three kinds.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace cf::pattern {

/// One piece of a subpath, starting where the previous one ended.
struct PathSegment {
  enum class Kind { Line, Cubic, Arc };
  Kind kind = Kind::Line;
  /// Line: end. Cubic: c1, c2, end. Arc: end (exact, as written).
  Eigen::Vector2d c1{0, 0}, c2{0, 0}, end{0, 0};
  /// Arc as centre + a cos t + b sin t for t from t0 to t0 + dt (radians);
  /// a and b are the ellipse's scaled axes (conjugate after a skew).
  Eigen::Vector2d centre{0, 0}, a{0, 0}, b{0, 0};
  double t0 = 0, dt = 0;
};

/// A run of segments from one moveto; closed when it ended with Z.
struct Subpath {
  Eigen::Vector2d start{0, 0};
  std::vector<PathSegment> segments;
  bool closed = false;
};

/// Thrown for malformed path data; what() names the offending token and its
/// offset. The SVG reader adds the file and element.
class PathDataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses path data with every command (M L H V C S Q T A Z, absolute and
/// relative, implicit repeats, compact numbers such as "1.5.5" and arc flags
/// such as "01"). Subpaths that are a bare moveto are dropped.
std::vector<Subpath> parse_path_data(std::string_view d);

/// The arc segment from `from` to `to` with SVG's endpoint parameters (radii in
/// user units, x-axis rotation in degrees); out-of-range radii are scaled up as
/// F.6.6 says. A zero radius gives a Line segment; equal endpoints give none
/// (returns false).
bool arc_segment(const Eigen::Vector2d& from, double rx, double ry, double rotation_deg, bool large_arc,
                 bool sweep, const Eigen::Vector2d& to, PathSegment& out);

/// The point of a segment at parameter u in [0, 1] (arcs by angle), given its start.
Eigen::Vector2d segment_point(const Eigen::Vector2d& start, const PathSegment& s, double u);

/// The subpath mapped by an affine transform (exact for all three kinds; the
/// points a kind does not use are left as they were).
Subpath transformed(const Subpath& p, const Eigen::Affine2d& m);

}  // namespace cf::pattern
