#pragma once
// The exact-isometry pattern of the mesh convergence test and benchmark: a
// 200 x 120 mm sheet with one valley, an arc of radius 100 mm about (-80, 60)
// from the bottom edge to the top, folded to 90°. Both sides fold into cones
// over the circle's centre, so a perfect mesh and solver show no strain.

#include <algorithm>
#include <cmath>

#include "pattern/crease_pattern.h"

namespace cf::mesh::testing {

/// The arc pattern, its valley flattened to chords of sagitta `tol` mm.
inline pattern::CreasePattern isometric_arc_pattern(double tol) {
  pattern::CreasePattern p;
  p.file = "arc";
  pattern::Line sheet;
  sheet.points = {{0, 0}, {200, 0}, {200, 120}, {0, 120}};
  sheet.closed = true;
  sheet.source = "sheet";
  p.lines.push_back(sheet);
  pattern::Line arc;
  const double r = 100, half = std::asin(60.0 / r);
  const int n = std::max(2, static_cast<int>(std::ceil(2 * half / (2 * std::acos(1 - tol / r)))));
  for (int i = 0; i <= n; ++i) {
    const double t = -half + 2 * half * i / n;
    arc.points.emplace_back(-80 + r * std::cos(t), 60 + r * std::sin(t));
  }
  arc.kind = pattern::LineKind::Valley;
  arc.fold_angle_deg = 90;
  arc.source = "arc";
  p.lines.push_back(arc);
  return p;
}

}  // namespace cf::mesh::testing
