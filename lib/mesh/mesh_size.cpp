#include "mesh/mesh_size.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mesh/plane_angle.h"
#include "util/check.h"

namespace cf::mesh {
namespace {

// A polyline point turning by more than this is a corner, not a curve: its
// "radius" says nothing about the bend of the sheet, so it counts as a
// crossing.
constexpr double kCornerRad = 30 * std::numbers::pi / 180;

}  // namespace

SizeField::SizeField(std::vector<SizeSource> sources, double max_edge, double grading)
    : m_sources(std::move(sources)), m_max_edge(max_edge), m_grading(grading) {
  CHECK_GT(max_edge, 0.0);
  CHECK_GT(grading, 0.0);
  std::erase_if(m_sources, [&](const SizeSource& s) { return !(s.size < max_edge); });
  std::stable_sort(m_sources.begin(), m_sources.end(),
                   [](const SizeSource& a, const SizeSource& b) { return a.size < b.size; });
  if (m_sources.empty()) return;
  // A source reaches (max_edge − size) / grading; cells of that reach mean a
  // query looks at its own cell and the eight around it.
  m_cell = m_max_edge / m_grading;
  Eigen::Vector2d hi = m_sources.front().at;
  m_lo = hi;
  for (const auto& s : m_sources) m_lo = m_lo.cwiseMin(s.at), hi = hi.cwiseMax(s.at);
  m_nx = static_cast<long long>((hi.x() - m_lo.x()) / m_cell) + 1;
  m_ny = static_cast<long long>((hi.y() - m_lo.y()) / m_cell) + 1;
  m_cells.resize(static_cast<size_t>(m_nx * m_ny));
  for (size_t i = 0; i < m_sources.size(); ++i) {
    const auto c = ((m_sources[i].at - m_lo) / m_cell).array().floor().cast<long long>();
    m_cells[static_cast<size_t>(c.y() * m_nx + c.x())].push_back(static_cast<int>(i));
  }
}

double SizeField::size_at(const Eigen::Vector2d& p) const {
  double h = m_max_edge;
  if (m_sources.empty()) return h;
  const long long cx = static_cast<long long>(std::floor((p.x() - m_lo.x()) / m_cell));
  const long long cy = static_cast<long long>(std::floor((p.y() - m_lo.y()) / m_cell));
  for (long long y = std::max(0LL, cy - 1); y <= std::min(m_ny - 1, cy + 1); ++y)
    for (long long x = std::max(0LL, cx - 1); x <= std::min(m_nx - 1, cx + 1); ++x)
      for (int i : m_cells[static_cast<size_t>(y * m_nx + x)]) {
        const SizeSource& s = m_sources[i];
        if (s.size >= h) break;  // sorted within the cell: nothing further can be smaller
        h = std::min(h, s.size + m_grading * (p - s.at).norm());
      }
  return h;
}

SizeField crease_size_field(const SheetPieces& pieces, const std::vector<char>& is_crease,
                            const SizeOptions& options) {
  const size_t np = pieces.points.size();
  std::vector<std::vector<int>> crease_at(np);  // point -> crease pieces ending there
  std::vector<char> on_outline(np, 0);
  for (size_t p = 0; p < pieces.pieces.size(); ++p) {
    if (pieces.side[p] == PieceSide::Outside) continue;
    for (int v : pieces.pieces[p]) {
      if (pieces.side[p] == PieceSide::Outline) on_outline[v] = 1;
      if (is_crease[p]) crease_at[v].push_back(static_cast<int>(p));
    }
  }
  const double ratio = std::sqrt(24 * std::max(0.0, options.curvature_strain));
  const double end_size = options.end_ratio * options.max_edge;
  std::vector<SizeSource> sources;
  for (size_t v = 0; v < np; ++v) {
    const auto& c = crease_at[v];
    if (c.empty()) continue;
    const Eigen::Vector2d x = pieces.points[v];
    auto other = [&](int p) {
      return pieces.points[pieces.pieces[p][0] == static_cast<int>(v) ? pieces.pieces[p][1] : pieces.pieces[p][0]];
    };
    bool corner = c.size() >= 3 || (c.size() == 1 && !on_outline[v]);
    if (c.size() == 2) {
      const Eigen::Vector2d a = x - other(c[0]), b = other(c[1]) - x;
      const double turn = angle_between(a, b);
      if (turn > kCornerRad) {
        corner = true;
      } else if (ratio > 0 && turn > 0) {
        const double radius = 0.5 * (a.norm() + b.norm()) / turn;
        sources.push_back({x, std::max(ratio * radius, options.min_ratio * options.max_edge)});
      }
    }
    if (corner && end_size > 0) sources.push_back({x, std::max(end_size, options.min_ratio * options.max_edge)});
  }
  return SizeField(std::move(sources), options.max_edge, options.grading);
}

}  // namespace cf::mesh
