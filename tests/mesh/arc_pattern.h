#pragma once
// The exact-isometry pattern of the mesh convergence test and benchmark: a
// 200 x 120 mm sheet with one valley, an arc of radius 100 mm about (-80, 60)
// from the bottom edge to the top, folded to 90°. Both sides fold into cones
// over the circle's centre, so a perfect mesh and solver show no strain.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "mesh/crease_mesh.h"
#include "pattern/crease_pattern.h"

namespace cf::mesh::testing {

inline constexpr double kArcRadius = 100;
inline const Eigen::Vector2d kArcCentre{-80, 60};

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
  const double r = kArcRadius, half = std::asin(60.0 / r);
  const int n = std::max(2, static_cast<int>(std::ceil(2 * half / (2 * std::acos(1 - tol / r)))));
  for (int i = 0; i <= n; ++i) {
    const double t = -half + 2 * half * i / n;
    arc.points.emplace_back(kArcCentre.x() + r * std::cos(t), kArcCentre.y() + r * std::sin(t));
  }
  arc.kind = pattern::LineKind::Valley;
  arc.fold_angle_deg = 90;
  arc.source = "arc";
  p.lines.push_back(arc);
  return p;
}

/// The mesh options at `scale` times the default size: max edge, and the
/// curvature grading's strain with it (so that the size next to the crease
/// scales too).
inline MeshOptions arc_mesh_options(double scale) {
  MeshOptions o;
  o.max_edge_mm = scale * std::hypot(200, 120) / 40;
  o.curvature_strain *= scale * scale;
  return o;
}

/// The arc's chord sagitta at `scale` times the default size, scaled with
/// the mesh: chords of 3.1 mm at the default (max edge 5.8 mm), short enough
/// that refinement splits none, so every crease vertex lies on the circle.
inline double arc_chord_sagitta(double scale) { return 0.0125 * scale * scale; }

/// The mesh of the arc mapped onto its exact fold.
struct MappedArc {
  double strain_max = 0;  ///< max |l / l0 − 1| over the mesh's edges
  int strain_max_edge = -1;
  /// Every crease vertex lies on the circle (within 1e-9 of R) and no
  /// triangle has vertices on both sides of it: the map is then one exact
  /// isometry of the sheet folded along the mesh's own crease.
  bool crease_on_circle = true;
};

/// The discretisation error of a mesh of the arc, measured without a
/// solver: every vertex is placed where the exact fold at `fold_deg` takes
/// it (point at distance r from the centre and angle θ: at r cos(ρ/2) from
/// the cones' axis, angle θ / cos(ρ/2) about it, height r sin(ρ/2) inside
/// the circle and (2R − r) sin(ρ/2) outside), and each edge's length is
/// compared with its flat length. The map is an isometry, so the strain is
/// only the mesh's: flat triangles with straight edges laid on curved
/// cones, and the crease's chords on the folded circle. It bounds the strain
/// of the mesh's best state near the exact fold from above.
inline MappedArc mapped_arc_strain(const CreaseMesh& m, double fold_deg) {
  const double a = fold_deg * std::numbers::pi / 360, R = kArcRadius, eps = 1e-9 * R;
  MappedArc out;
  Eigen::MatrixX3d X(m.V.rows(), 3);
  std::vector<double> r(static_cast<size_t>(m.V.rows()));
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    const Eigen::Vector2d d = m.V.row(v).transpose() - kArcCentre;
    const double rv = d.norm(), phi = std::atan2(d.y(), d.x()) / std::cos(a);
    r[static_cast<size_t>(v)] = rv;
    X.row(v) << rv * std::cos(a) * std::cos(phi), rv * std::cos(a) * std::sin(phi),
        (rv <= R ? rv : 2 * R - rv) * std::sin(a);
  }
  for (Eigen::Index e = 0; e < m.E.rows(); ++e) {
    const int p = m.E(e, 0), q = m.E(e, 1);
    if (m.assignment[static_cast<size_t>(e)] == 'V')
      for (int v : {p, q}) out.crease_on_circle &= std::abs(r[static_cast<size_t>(v)] - R) <= eps;
    const double l0 = (m.V.row(q) - m.V.row(p)).norm(), l = (X.row(q) - X.row(p)).norm();
    if (std::abs(l / l0 - 1) > out.strain_max)
      out.strain_max = std::abs(l / l0 - 1), out.strain_max_edge = static_cast<int>(e);
  }
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    bool in = false, outside = false;
    for (int k = 0; k < 3; ++k) {
      const double rv = r[static_cast<size_t>(m.F(f, k))];
      in |= rv<R - eps, outside |= rv> R + eps;
    }
    out.crease_on_circle &= !(in && outside);
  }
  return out;
}

}  // namespace cf::mesh::testing
