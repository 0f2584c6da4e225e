#pragma once
// Subpaths flattened to polylines: cubic Béziers by recursive halving until
// the control polygon is within the tolerance of its chord (the convex-hull
// bound), arcs by uniform steps in angle sized from the ellipse's largest
// radius. Either way every point of the polyline is within the tolerance of
// the curve and every point of the curve within the tolerance of the polyline.
// Pieces are split further until each chord is within 2.5e-4 of its piece's
// length (down to a sagitta of 1/16 of the tolerance), so small curves on a
// large sheet keep their length.

#include <Eigen/Core>
#include <vector>

#include "pattern/svg_path.h"

namespace cf::pattern {

/// Appends the points after `start` of one segment's polyline (its end last,
/// exactly) to `out`. tolerance in the segment's units, > 0.
void append_flattened(const Eigen::Vector2d& start, const PathSegment& s, double tolerance,
                      std::vector<Eigen::Vector2d>& out);

/// An upper bound on the number of points append_flattened() adds for one
/// segment (exact for lines and arcs), found without flattening it.
double flattened_size_bound(const Eigen::Vector2d& start, const PathSegment& s, double tolerance);

/// An upper bound on the number of points flattened() gives for a subpath.
double flattened_size_bound(const Subpath& p, double tolerance);

/// The whole subpath as a polyline: start, then every segment's points.
std::vector<Eigen::Vector2d> flattened(const Subpath& p, double tolerance);

/// The same, with made[i] set to 1 where point i is one the flattener made
/// inside a curved segment (not the subpath's start nor any segment's end,
/// which the drawing placed).
std::vector<Eigen::Vector2d> flattened(const Subpath& p, double tolerance, std::vector<char>& made);

}  // namespace cf::pattern
