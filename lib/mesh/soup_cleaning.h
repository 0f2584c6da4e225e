#pragma once
// Internal to lib/mesh: the drawing-cleaning rules cleaned_soup
// (segment_soup.cpp) applies, one file each, and what they share. Not a
// public header: nothing outside lib/mesh includes it.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>
#include <utility>
#include <vector>

#include "mesh/sheet_triangulation.h"

namespace cf::mesh::cleaning {

// Two segments within 3° of parallel run alongside each other.
inline const double kParallelSine = std::sin(3 * std::numbers::pi / 180);

// A point a line misses, or an end moves, by less than this fraction of the
// merge tolerance (1e-10 of the diagonal by default) was drawn on it: the gap
// is the arithmetic's rounding (a transform, the foot of a perpendicular), so
// the summary does not report the split or the move as a repair.
inline constexpr double kRoundingMiss = 1e-6;

// A uniform grid over the plane for neighbour queries within the tolerance.
class Grid {
 public:
  explicit Grid(double cell) : m_cell(cell) {}
  long long key(long long ix, long long iy) const { return ix * 73856093LL ^ iy * 19349663LL; }
  long long cell_of(double x) const { return static_cast<long long>(std::floor(x / m_cell)); }
  void add_box(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int item) {
    for (long long ix = cell_of(lo.x()); ix <= cell_of(hi.x()); ++ix)
      for (long long iy = cell_of(lo.y()); iy <= cell_of(hi.y()); ++iy) {
        auto& items = m_cells[key(ix, iy)];
        if (items.empty() || items.back() != item) items.push_back(item);
      }
  }
  // Items whose boxes may lie within r of p (duplicates possible).
  template <typename F>
  void near(const Eigen::Vector2d& p, double r, F f) const {
    for (long long ix = cell_of(p.x() - r); ix <= cell_of(p.x() + r); ++ix)
      for (long long iy = cell_of(p.y() - r); iy <= cell_of(p.y() + r); ++iy) {
        auto it = m_cells.find(key(ix, iy));
        if (it == m_cells.end()) continue;
        for (int item : it->second) f(item);
      }
  }

 private:
  double m_cell;
  std::unordered_map<long long, std::vector<int>> m_cells;
};

// A segment between representative points, of one pattern line.
struct Seg {
  int a, b, line;
  // The end that is not `p` (p one of a, b).
  int other(int p) const { return a == p ? b : a; }
};

// Per point, the segments that end there.
inline std::vector<std::vector<int>> segments_at(const std::vector<Seg>& segs, size_t points) {
  std::vector<std::vector<int>> own(points);
  for (size_t s = 0; s < segs.size(); ++s)
    own[segs[s].a].push_back(static_cast<int>(s)), own[segs[s].b].push_back(static_cast<int>(s));
  return own;
}

// The point of the segment from a along d nearest x (d must not be zero).
inline Eigen::Vector2d foot_on_segment(const Eigen::Vector2d& x, const Eigen::Vector2d& a,
                                       const Eigen::Vector2d& d) {
  return a + std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0) * d;
}

inline double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

/// How a dangling end drawn at `end`, its line's previous point `before`,
/// reaches `onto`: on along its line (Snapped: it stopped short) or back
/// (Overshot: it ran a hair past what it meets).
inline Cleaning::Kind end_snap_kind(const Eigen::Vector2d& end, const Eigen::Vector2d& before,
                                    const Eigen::Vector2d& onto) {
  return (onto - end).dot(end - before) < 0 ? Cleaning::Kind::Overshot : Cleaning::Kind::Snapped;
}

/// The segments in a Grid of cells at least twice `reach` (mm): a query
/// within `reach` of a point finds every segment that near (snaps.cpp).
Grid segment_grid(const std::vector<Seg>& segs, const std::vector<Eigen::Vector2d>& pos, double reach);

/// Each point's representative, points within `tolerance` (mm) of an earlier
/// kept point merged (merged_points.cpp); `changed` is set and the point
/// appended to `moved_points` when one moved.
std::vector<int> merged_points(const std::vector<Eigen::Vector2d>& raw, double tolerance, bool& changed,
                               std::vector<int>& moved_points);

/// The ends of three or more lines within `reach` (mm) of each other of
/// `in`, moved in `raw` onto one point (gathered_ends.cpp); what moved.
std::vector<Cleaning> gathered_ends(std::vector<Eigen::Vector2d>& raw, const SegmentSoup& in, double reach,
                                    double tolerance);

/// Junctions joined by a segment shorter than `reach` (mm), and stubs that
/// short, made one point, `segs` and `pos` rewritten (joined_junctions.cpp).
std::vector<Cleaning> joined_junctions(std::vector<Seg>& segs, std::vector<Eigen::Vector2d>& pos, double reach);

/// Curves ending on a junction that turn by more than `curl` (radians)
/// within `snap` (mm) of it, their points there replaced by one chord
/// (cleaned_curls.cpp), other lines' ends on those points moved onto the
/// junction; `segs` and `pos` rewritten, never a boundary line's.
std::vector<Cleaning> cleaned_curls(std::vector<Seg>& segs, std::vector<Eigen::Vector2d>& pos, double tolerance,
                                    double snap, double curl, const std::vector<char>& boundary_line);

/// Dangling ends landing on a curve's chord, where the snapping pass would
/// split it: the chord's nearer end, if the flattening made it (made[point]:
/// pattern::Line::made, merged), moved along the chord onto the end's
/// landing point and the end joined to it (and, where the end lands past a
/// quarter of the chord, its other point, if made, along its next chord to
/// even the pieces past the end), wherever the curve stays within `snap`
/// (mm) of where it was (curve_points.cpp); `segs` and `pos` rewritten.
std::vector<Cleaning> curve_points_onto_ends(std::vector<Seg>& segs, std::vector<Eigen::Vector2d>& pos,
                                             const std::vector<char>& made, double tolerance, double snap,
                                             const std::vector<char>& boundary_line);

/// Wedges between two lines leaving a point nearly tangent, or a line
/// ending nearly tangent on another's inside, opened to `open_sine` by
/// moving one line's points in `pos` (opened_cusps.cpp). placed[point]: a
/// dangling end it moved onto another line's inside, which the snapping
/// pass splits that line at but does not move again. kept[point]: a point of
/// such a line within the snap distance of the other that the rule for lines
/// alongside each other leaves where it is (the line turns away further on).
std::vector<Cleaning> opened_cusps(const std::vector<Seg>& segs, std::vector<Eigen::Vector2d>& pos,
                                   double tolerance, double snap, double open_sine,
                                   const std::vector<char>& boundary_line, std::vector<char>& placed,
                                   std::vector<char>& kept);

/// How a crease point meets another crease's segment it lies near
/// (tangent_touch.cpp): routed through the point, kept where it is, or moved.
enum class Touch { Route, Keep, Move };

/// The points, segments and per-point adjacency the snapping pass reads.
struct SoupView {
  const std::vector<Seg>& segs;
  const std::vector<Eigen::Vector2d>& pos;
  const std::vector<std::vector<int>>& own;  // per point, its segments
  const std::vector<int>& degree;            // per point, how many segments end there
  const std::vector<int>& v_line;            // per point, a line it is on
};

/// How point v of a crease, within `band` (mm) of crease segment t, meets
/// it; `onto` is where v moves for Touch::Move (tangent_touch.cpp).
Touch tangent_touch(const SoupView& soup, size_t v, const Seg& t, double tolerance, double band,
                    Eigen::Vector2d& onto);

/// Where a dangling end snaps: onto a point (end >= 0) of segment seg, or
/// else onto segment seg's inside (at parameter t), `dist` (mm) from it;
/// seg < 0 if nothing lies within the reach.
struct SnapTarget {
  int end = -1, seg = -1;
  double t = 0, dist = INFINITY;
};

/// Where dangling end v (a point of one segment) snaps within `reach` (mm)
/// (snaps.cpp): the snapping pass moves it there, and the near-tangent rule
/// (opened_cusps.cpp) opens the wedge it will make there, so the two agree.
SnapTarget snap_target(const std::vector<Seg>& segs, const std::vector<Eigen::Vector2d>& pos,
                       const std::vector<std::vector<int>>& own, size_t v, const Grid& grid, double tolerance,
                       double reach, const std::vector<char>& boundary_line);

/// What the snapping pass decided: where segments split, and where dangling
/// ends move.
struct Snaps {
  std::vector<std::vector<std::pair<double, int>>> splits;  // per segment: (parameter, point)
  std::vector<Cleaning> cleanings;
  std::vector<Cleaning> move_notes;  // per point, what its move repairs (when it moves)
  std::vector<Eigen::Vector2d> moved;
  std::vector<char> moves;
};

/// Splits at points lying on segments and moves of dangling ends, hub
/// passes and lines alongside others (snaps.cpp), but no point `kept` moved
/// alongside another line; nothing applied yet.
Snaps snaps(const std::vector<Seg>& segs, const std::vector<Eigen::Vector2d>& raw,
            const std::vector<Eigen::Vector2d>& pos, double tolerance, double snap, double hub_reach,
            const std::vector<char>& boundary_line, const std::vector<char>& crease_line,
            const std::vector<char>& kept, bool& changed);

}  // namespace cf::mesh::cleaning
