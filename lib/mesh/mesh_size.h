#pragma once
// The local triangle size the refinement aims for (mm): small next to curved
// creases, in proportion to their radius of curvature, and next to crease
// ends inside the sheet and crease crossings, growing away from them at a
// bounded rate up to the size far from any crease.

#include <Eigen/Core>
#include <vector>

#include "mesh/sheet_triangulation.h"

namespace cf::mesh {

struct SizeOptions {
  double max_edge = 0;  ///< mm, the size away from creases (> 0)
  /// Chord strain allowed where a crease bends the sheet: a triangle of size
  /// h across a bend of radius R (the crease's radius of curvature) stretches
  /// its chords by about (h / R)² / 24, so h = sqrt(24 ε) · R there. <= 0: off.
  double curvature_strain = 1e-3;
  /// Size at a crease's end inside the sheet and where creases cross or turn
  /// sharply, as a fraction of max_edge. <= 0: off.
  double end_ratio = 0.5;
  /// How fast the size grows with distance from those places (mm per mm).
  double grading = 0.3;
  /// No size below this fraction of max_edge: a drawing's micro-segments
  /// would otherwise estimate a tiny radius and ask for a flood of triangles.
  double min_ratio = 1.0 / 8;
};

/// Where a crease asks for small triangles: a point and the size there (mm).
struct SizeSource {
  Eigen::Vector2d at;
  double size = 0;
};

/// A size field h(x) = min(max_edge, min over sources of size + grading · |x − at|).
class SizeField {
 public:
  SizeField(std::vector<SizeSource> sources, double max_edge, double grading);
  /// The size at p (mm).
  double size_at(const Eigen::Vector2d& p) const;
  /// The sources, smallest size first.
  const std::vector<SizeSource>& sources() const { return m_sources; }

 private:
  std::vector<SizeSource> m_sources;
  double m_max_edge, m_grading, m_cell;
  Eigen::Vector2d m_lo;
  long long m_nx = 0, m_ny = 0;
  std::vector<std::vector<int>> m_cells;
};

/// The size field of the kept pieces (side != Outside) of a sheet;
/// is_crease[piece]: M, V or U. A crease's radius of curvature at a point of
/// its polyline is estimated from the turning angle there and the lengths of
/// the two pieces meeting (a turn of φ over a mean piece length l: R = l / φ).
SizeField crease_size_field(const SheetPieces& pieces, const std::vector<char>& is_crease,
                            const SizeOptions& options);

}  // namespace cf::mesh
