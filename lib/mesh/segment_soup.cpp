#include "mesh/segment_soup.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <unordered_map>

#include "util/disjoint_sets.h"
#include "util/error.h"
#include "util/number_format.h"

namespace cf::mesh {
namespace {

constexpr double kAbsurdCoordinate = 1e9;
// Two segments within 3° of parallel run alongside each other.
const double kParallelSine = std::sin(3 * std::numbers::pi / 180);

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

}  // namespace

SegmentSoup segment_soup(const pattern::CreasePattern& pattern) {
  SegmentSoup soup;
  for (size_t l = 0; l < pattern.lines.size(); ++l) {
    const auto& line = pattern.lines[l];
    const int first = static_cast<int>(soup.points.size());
    for (const auto& p : line.points) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
        throw Error(pattern.file, "coordinate is not finite", line.source);
      if (std::abs(p.x()) > kAbsurdCoordinate || std::abs(p.y()) > kAbsurdCoordinate)
        throw Error(pattern.file,
                    "absurd coordinate " + format_number(std::max(std::abs(p.x()), std::abs(p.y()))) + " mm",
                    line.source);
      soup.points.push_back(p);
    }
    const int n = static_cast<int>(line.points.size());
    for (int i = 0; i + 1 < n; ++i) soup.segments.push_back({first + i, first + i + 1});
    if (line.closed && n > 2) soup.segments.push_back({first + n - 1, first});
    soup.segment_line.resize(soup.segments.size(), static_cast<int>(l));
  }
  return soup;
}

namespace {

// A segment between representative points, of one pattern line.
struct Seg {
  int a, b, line;
};

// Per point, the segments that end there.
std::vector<std::vector<int>> segments_at(const std::vector<Seg>& segs, size_t points) {
  std::vector<std::vector<int>> own(points);
  for (size_t s = 0; s < segs.size(); ++s)
    own[segs[s].a].push_back(static_cast<int>(s)), own[segs[s].b].push_back(static_cast<int>(s));
  return own;
}

// The point of the segment from a along d nearest x (d must not be zero).
Eigen::Vector2d foot_on_segment(const Eigen::Vector2d& x, const Eigen::Vector2d& a, const Eigen::Vector2d& d) {
  return a + std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0) * d;
}

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

// Merge points within the tolerance of an earlier kept point, greedily in
// document order. Not transitively: creases converging on a spine would
// otherwise chain into one cluster far wider than the tolerance.
// Returns each point's representative; `changed` is set when one moved.
std::vector<int> merged_points(const std::vector<Eigen::Vector2d>& raw, double tolerance, bool& changed,
                               std::vector<int>& moved_points) {
  DisjointSets uf(raw.size());  // representatives: the earliest point
  Grid grid(tolerance);
  for (size_t i = 0; i < raw.size(); ++i) {
    int rep = -1;
    double best = INFINITY;
    grid.near(raw[i], tolerance, [&](int j) {
      const double d = (raw[i] - raw[j]).norm();
      if (d <= tolerance && (d < best || (d == best && j < rep))) rep = j, best = d;
    });
    if (rep < 0) {
      grid.add_box(raw[i], raw[i], static_cast<int>(i));
    } else {
      if (raw[i] != raw[rep]) changed = true, moved_points.push_back(static_cast<int>(i));
      uf.unite(static_cast<int>(i), rep);  // rep < i: only representatives enter the grid
    }
  }
  std::vector<int> rep(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) rep[i] = uf.find(static_cast<int>(i));
  return rep;
}

// The ends of three or more lines within `reach` of each other are one
// vertex drawn as scattered ends: a drawing exported with coordinates rounded
// coarser than the merge tolerance draws the lines meeting at a vertex to
// points up to a few roundings apart (Sweet_Dreams: ends 0.026-0.13 mm apart
// at a hub of seven lines, 0.1 of an Illustrator unit), and merging and
// snapping them one by one onto each other's lines leaves a cluster of
// junctions joined by hundredth-of-a-mm edges. They all move to one point:
// where most of them already meet (within `tolerance`), else their mean.
// (Counting the points of lines passing there too, or the last point before
// each end, so that ends overshooting a crossing come back to it, moved
// HexSpiralTess's hubs onto points of the 0.5 mm curls its spirals start
// with: 19 edges under 0.01 mm instead of 4, a 12.9° triangle instead of
// 16.3°. The cost: a vertex drawn as two junctions a hair apart whose
// lines' ends are on both can gather onto the one fewer lines pass, leaving
// the line that passes the other with a last segment a hair long.)
// Only a tight group is gathered: ends linked within `reach` whose group is
// no wider than kGatherWidth times `reach` (Sweet_Dreams: seven ends over
// 0.19 mm, 1.41 reaches, at <path> #52's end, each within a reach of
// another; linked groups much wider are chains along a spine, not one
// vertex), of distinct lines each at least `kGatherLength`
// times `reach` long and with one end in the group (so no line collapses and
// no small drawn feature is flattened), and not already within `tolerance`
// of their mean (merging does that). `raw` moves in place.
std::vector<Cleaning> gathered_ends(std::vector<Eigen::Vector2d>& raw, const SegmentSoup& in, double reach,
                                    double tolerance) {
  constexpr double kGatherLength = 4, kGatherWidth = 1.5;
  std::vector<Cleaning> out;
  std::vector<int> degree(raw.size(), 0), v_line(raw.size(), -1);
  std::vector<double> length;
  for (size_t s = 0; s < in.segments.size(); ++s) {
    const int a = in.segments[s][0], b = in.segments[s][1], l = in.segment_line[s];
    ++degree[a], ++degree[b], v_line[a] = v_line[b] = l;
    if (static_cast<int>(length.size()) <= l) length.resize(l + 1, 0);
    length[l] += (raw[a] - raw[b]).norm();
  }
  std::vector<int> ends;
  for (size_t i = 0; i < raw.size(); ++i)
    if (degree[i] == 1) ends.push_back(static_cast<int>(i));
  Grid grid(reach);
  for (size_t k = 0; k < ends.size(); ++k) grid.add_box(raw[ends[k]], raw[ends[k]], static_cast<int>(k));
  DisjointSets uf(ends.size());
  for (size_t k = 0; k < ends.size(); ++k)
    grid.near(raw[ends[k]], reach, [&](int j) {
      if ((raw[ends[k]] - raw[ends[j]]).norm() <= reach) uf.unite(static_cast<int>(k), j);
    });
  std::map<int, std::vector<int>> groups;  // by representative, members in order
  for (size_t k = 0; k < ends.size(); ++k) groups[uf.find(static_cast<int>(k))].push_back(ends[k]);
  for (const auto& [rep, g] : groups) {
    if (g.size() < 3) continue;
    std::vector<int> lines;
    bool ok = true;
    Eigen::Vector2d at = Eigen::Vector2d::Zero();  // the mean, until a point where most meet
    for (int v : g) {
      lines.push_back(v_line[v]), at += raw[v];
      if (length[v_line[v]] < kGatherLength * reach) ok = false;
      for (int w : g)
        if ((raw[v] - raw[w]).norm() > kGatherWidth * reach) ok = false;
    }
    std::sort(lines.begin(), lines.end());
    if (!ok || std::adjacent_find(lines.begin(), lines.end()) != lines.end()) continue;
    at /= static_cast<double>(g.size());
    int most = 1;
    for (int v : g) {
      int n = 0;
      for (int w : g) n += (raw[v] - raw[w]).norm() <= tolerance;
      if (n > most) most = n, at = raw[v];
    }
    double spread = 0;
    for (int v : g) spread = std::max(spread, (raw[v] - at).norm());
    if (spread <= tolerance) continue;
    for (int v : g)
      if (raw[v] != at) {
        out.push_back({Cleaning::Kind::Gathered, v_line[v], -1, (raw[v] - at).norm()});
        raw[v] = at;
      }
  }
  return out;
}

// Segments go into the cells along them (with their neighbours, so that a
// query within one cell of the segment finds it), not into their bounding
// boxes, which for a long diagonal would be millions of cells.
Grid segment_grid(const std::vector<Seg>& segs, const std::vector<Eigen::Vector2d>& pos, double cell) {
  Grid grid(cell);
  for (size_t s = 0; s < segs.size(); ++s) {
    const Eigen::Vector2d p = pos[segs[s].a], q = pos[segs[s].b];
    const int steps = 1 + static_cast<int>((q - p).norm() / (0.5 * cell));
    const Eigen::Vector2d pad = Eigen::Vector2d::Constant(cell);
    for (int i = 0; i <= steps; ++i) {
      const Eigen::Vector2d x = p + (q - p) * (double(i) / steps);
      grid.add_box(x - pad, x + pad, static_cast<int>(s));
    }
  }
  return grid;
}

// What the snapping pass decided: where segments split, and where dangling
// ends move.
struct Snaps {
  std::vector<std::vector<std::pair<double, int>>> splits;  // per segment: (parameter, point)
  std::vector<Cleaning> cleanings;
  std::vector<Cleaning> move_notes;  // per point, what its move repairs (when it moves)
  std::vector<Eigen::Vector2d> moved;
  std::vector<char> moves;
};

// A point within the merge tolerance of a segment it is not on splits it,
// so the two meet there (a crease drawn through a vertex it misses by a
// rounding error). A dangling end (a point of one segment only) reaches
// further, to the snap tolerance: to the nearest point or line, for a
// stroke that stops just short of the boundary or of another crease; it
// moves onto the foot of the perpendicular (or onto the point), and the line
// it lands on is split there.
Snaps snaps(const std::vector<Seg>& segs, const std::vector<Eigen::Vector2d>& raw,
            const std::vector<Eigen::Vector2d>& pos, double tolerance, double snap, double hub_reach,
            const std::vector<char>& boundary_line, const std::vector<char>& crease_line, bool& changed) {
  std::vector<int> degree(raw.size(), 0), v_line(raw.size(), 0);
  for (const auto& s : segs) ++degree[s.a], ++degree[s.b], v_line[s.a] = v_line[s.b] = s.line;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  for (const auto& p : raw) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Grid grid = segment_grid(segs, pos, std::max(snap * 2, (hi - lo).norm() / 512));
  const std::vector<std::vector<int>> own = segments_at(segs, raw.size());
  // Whether one of v's own segments runs within kParallel of segment t.
  auto alongside = [&](size_t v, const Seg& t) {
    const Eigen::Vector2d d = (pos[t.b] - pos[t.a]).normalized();
    for (int s : own[v]) {
      const Eigen::Vector2d e = (pos[segs[s].b] - pos[segs[s].a]).normalized();
      if (std::abs(cross(d, e)) < kParallelSine) return true;
    }
    return false;
  };
  // A point v of a crease within `band` (the merge tolerance) of another
  // crease's segment t, on a curve that meets t's line tangentially: along
  // the curve on both sides of v it stays on one side of the line and within
  // the band until it either leaves the band or ends. Routing the line
  // through every such point would make the two share a stretch and take
  // the curve's length onto the line (scale's mountains end tangent to
  // straight valleys: 0.68 mm each, once curves are flattened finely enough
  // to have several points there). So the curve meets the line at one point:
  // where it ends inside the band, or else its point nearest the line (routed
  // as before, Touch::Route); the run's other points move onto the chord from
  // there to where the curve leaves the band (`onto`, Touch::Move; Touch::Keep
  // when they are on it already or it is further than `band`), which keeps
  // the curve's length and leaves one wedge of the chord's angle. A line
  // lying in the band from end to end, or crossing the line, is routed as
  // before (Route).
  enum class Touch { Route, Keep, Move };
  auto tangent_touch = [&](size_t v, const Seg& t, double band, Eigen::Vector2d& onto) {
    constexpr int kMaxSteps = 256;
    const int vi = static_cast<int>(v);
    if (degree[v] != 2) return Touch::Route;
    const Eigen::Vector2d a = pos[t.a], e = (pos[t.b] - a).normalized();
    auto dist = [&](int x) { return e.x() * (pos[x].y() - a.y()) - e.y() * (pos[x].x() - a.x()); };
    const bool above = dist(vi) > 0;
    auto crosses = [&](int x) { return std::abs(dist(x)) > tolerance && (dist(x) > 0) != above; };
    // The point after `cur` coming from `prev` along v's line, -1 at its end
    // (other lines may pass through it: the touching line once routed).
    auto next = [&](int prev, int cur) {
      int count = 0, out = -1;
      for (int s : own[cur]) {
        if (segs[s].line != v_line[v]) continue;
        const int o = segs[s].a == cur ? segs[s].b : segs[s].a;
        ++count;
        if (o != prev) out = o;
      }
      return count == 2 ? out : -1;
    };
    if (next(-1, vi) < 0) return Touch::Route;
    // The run within the band, in order along the line; the point where each
    // side stops and whether it left the band there.
    std::vector<int> side[2];
    int stop[2];
    bool left[2];
    int k = 0;
    for (int s : own[v]) {
      int prev = vi, cur = segs[s].a == vi ? segs[s].b : segs[s].a;
      for (int i = 0;; ++i) {
        if (i == kMaxSteps || crosses(cur)) return Touch::Route;
        if (std::abs(dist(cur)) > band) {
          left[k] = true;
          break;
        }
        const int nx = next(prev, cur);
        if (nx < 0) {
          left[k] = false;
          break;
        }
        side[k].push_back(cur);
        prev = cur, cur = nx;
      }
      stop[k++] = cur;
    }
    if (!left[0] && !left[1]) return Touch::Route;
    int anchor, exit;
    if (left[0] && left[1]) {
      // The nearest point of the run, and the side of it v lies on.
      int m = vi, m_side = -1;
      for (int k2 = 0; k2 < 2; ++k2)
        for (int x : side[k2])
          if (std::abs(dist(x)) < std::abs(dist(m))) m = x, m_side = k2;
      if (m == vi) return Touch::Route;
      anchor = m, exit = stop[1 - m_side];
    } else {
      anchor = left[0] ? stop[1] : stop[0], exit = left[0] ? stop[0] : stop[1];
    }
    const Eigen::Vector2d p = pos[anchor], d = pos[exit] - p;
    onto = foot_on_segment(pos[v], p, d);
    // Already on it (a later round): nothing moves.
    const double moved = (onto - pos[v]).norm();
    return moved <= band && moved > 1e-6 * tolerance ? Touch::Move : Touch::Keep;
  };
  Snaps out;
  out.splits.resize(segs.size());
  out.moved.resize(raw.size());
  out.moves.assign(raw.size(), 0);
  out.move_notes.resize(raw.size(), {Cleaning::Kind::Snapped, -1, -1});
  for (size_t v = 0; v < raw.size(); ++v) {
    if (degree[v] == 0) continue;
    const bool dangling = degree[v] == 1;
    // A hub (three or more segments end there) draws lines that pass it by
    // less than `hub_reach`: a line drawn through a hub that misses it by a
    // hair would otherwise cross the hub's lines in a cluster of points
    // micrometres apart, which no sound triangles can mesh.
    // A point of a line running alongside another (nearly parallel, within
    // the snap distance: a crease drawn a hair off the boundary, two curves
    // leaving a point almost tangentially) moves onto it, so the two share
    // that stretch instead of enclosing a sliver.
    const double reach = dangling ? snap : degree[v] >= 3 ? std::max({tolerance, hub_reach, snap}) : snap;
    const double pass_reach = degree[v] >= 3 ? std::max(tolerance, hub_reach) : tolerance;
    const Eigen::Vector2d p = pos[v];
    std::vector<int> near;
    grid.near(p, reach, [&](int s) { near.push_back(s); });
    std::sort(near.begin(), near.end());
    near.erase(std::unique(near.begin(), near.end()), near.end());
    // For a dangling end, the nearest target: a point (end >= 0) or the
    // inside of a segment (seg >= 0, parameter t).
    // A boundary's end looks for the boundary first: the outline must close
    // even where a crease passes nearer than the stroke it was meant to meet.
    const bool outline = dangling && boundary_line[v_line[v]];
    // A dangling end's own line near it is no target: a finely flattened
    // curve has points within the snap distance of its end, and snapping
    // onto them cut the curve's last chords off, one more each round. The
    // line's points within twice the reach along it are skipped (its other
    // end, closing an outline, is further along).
    std::vector<int> own_run;
    if (dangling) {
      int prev = -1, cur = static_cast<int>(v);
      double along = 0;
      for (int i = 0; i < 1024 && cur >= 0 && along <= 2 * reach; ++i) {
        own_run.push_back(cur);
        int nx = -1;
        for (int s : own[cur]) {
          if (segs[s].line != v_line[v]) continue;
          const int o = segs[s].a == cur ? segs[s].b : segs[s].a;
          if (o != prev) nx = o;
        }
        if (nx >= 0) along += (pos[nx] - pos[cur]).norm();
        prev = cur, cur = nx;
      }
      std::sort(own_run.begin(), own_run.end());
    }
    auto near_on_own_line = [&](int x) { return std::binary_search(own_run.begin(), own_run.end(), x); };
    int best_end = -1, best_seg = -1;
    double best_d = INFINITY, best_t = 0;
    bool best_outline = false;
    for (int s : near) {
      const auto& sg = segs[s];
      const bool target_outline = boundary_line[sg.line];
      if (outline && best_outline && !target_outline) continue;
      if (sg.a == static_cast<int>(v) || sg.b == static_cast<int>(v)) continue;
      if (dangling && near_on_own_line(sg.a) && near_on_own_line(sg.b)) continue;
      const Eigen::Vector2d a = pos[sg.a], b = pos[sg.b], d = b - a;
      const double t = (p - a).dot(d) / d.squaredNorm();
      const Eigen::Vector2d foot = a + std::clamp(t, 0.0, 1.0) * d;
      const double dist = (foot - p).norm();
      if (dist > reach) continue;
      const bool inside = (foot - a).norm() > tolerance && (foot - b).norm() > tolerance;
      if (!dangling) {
        if (!inside) continue;
        if (dist <= pass_reach) {
          Eigen::Vector2d onto;
          const Touch touch = crease_line[v_line[v]] && crease_line[sg.line]
                                  ? tangent_touch(v, sg, pass_reach, onto)
                                  : Touch::Route;
          if (touch == Touch::Move && !out.moves[v]) {
            out.moved[v] = onto, out.moves[v] = 1;
            out.move_notes[v] = {Cleaning::Kind::Touching, v_line[v], sg.line};
          }
          if (touch != Touch::Route) continue;
          out.splits[s].emplace_back(t, static_cast<int>(v)), changed = true;
          out.cleanings.push_back({Cleaning::Kind::Routed, sg.line, v_line[v]});
        } else if (degree[v] == 2 && dist < best_d && alongside(v, sg) &&
                   (sg.line < v_line[v] || boundary_line[sg.line]) &&
                   !(boundary_line[v_line[v]] && !boundary_line[sg.line])) {
          best_d = dist, best_seg = s, best_t = t;
        }
        continue;
      }
      const bool better_kind = outline && target_outline && !best_outline;
      if (inside) {
        if (dist < best_d || better_kind)
          best_d = dist, best_seg = s, best_end = -1, best_t = t, best_outline = target_outline;
      } else {
        const int end = (foot - a).norm() <= (foot - b).norm() ? sg.a : sg.b;
        const double de = (pos[end] - p).norm();
        // Two dangling ends facing each other: the later one moves, else
        // they would swap places.
        if (degree[end] == 1 && end > static_cast<int>(v)) continue;
        if (de <= reach && (de < best_d || better_kind))
          best_d = de, best_end = end, best_seg = -1, best_outline = target_outline;
      }
    }
    if (best_end >= 0) {
      out.moved[v] = pos[best_end], out.moves[v] = 1;
      out.move_notes[v] = {Cleaning::Kind::Snapped, v_line[v], v_line[best_end]};
    } else if (best_seg >= 0) {
      const auto& sg = segs[best_seg];
      out.moved[v] = pos[sg.a] + best_t * (pos[sg.b] - pos[sg.a]), out.moves[v] = 1;
      out.splits[best_seg].emplace_back(best_t, static_cast<int>(v));
      out.move_notes[v] = {dangling ? Cleaning::Kind::Snapped : Cleaning::Kind::Alongside, v_line[v], sg.line};
    }
  }
  return out;
}

// Two junctions (points where three or more segments end) joined by a
// segment shorter than `reach` are one vertex drawn twice: a hub whose lines
// a drawing ends at two points a few hundredths of a mm apart (HexSpiralTess:
// a valley ending 0.075 mm short of the hub of five other creases, on a
// mountain that runs on to it). Kept apart, they leave a cluster of
// micrometre triangles that strain far more than the sheet around them. The
// junction with fewer segments moves onto the other (the earlier point on a
// tie); a point that moved takes no other, nor does one that took another
// move, so clusters do not chain. A stub is joined the same way: a segment
// under `reach` from a junction that ends its line at a point where at most
// one other line ends, a line drawn a hair past the junction (that point
// moves onto the junction). Segments are rewritten in place and those left
// of zero length dropped.
std::vector<Cleaning> joined_junctions(std::vector<Seg>& segs, std::vector<Eigen::Vector2d>& pos, double reach) {
  std::vector<int> degree(pos.size(), 0);
  for (const auto& s : segs) ++degree[s.a], ++degree[s.b];
  std::vector<int> onto(pos.size(), -1);
  std::vector<char> took(pos.size(), 0);
  std::vector<Cleaning> out;
  // Segments of each line at each point, for the stubs below.
  std::map<std::pair<int, int>, int> line_at;
  for (const auto& s : segs) ++line_at[{s.a, s.line}], ++line_at[{s.b, s.line}];
  for (const auto& s : segs) {
    if (onto[s.a] >= 0 || onto[s.b] >= 0) continue;
    if (!((pos[s.a] - pos[s.b]).norm() < reach)) continue;
    int keep = s.a, go = s.b;
    if (degree[go] > degree[keep] || (degree[go] == degree[keep] && go < keep)) std::swap(keep, go);
    if (took[go] || degree[keep] < 3) continue;
    Cleaning::Kind kind = Cleaning::Kind::Joined;
    if (degree[go] < 3) {
      // A stub: the segment ends its line at `go`, where at most one other
      // line ends (comet: two valleys crossing at a hub overshoot it by
      // 0.033 mm, one onto a facet line's end).
      if (line_at[{go, s.line}] != 1) continue;
      kind = Cleaning::Kind::Stub;
    }
    onto[go] = keep, took[keep] = 1;
    out.push_back({kind, s.line, -1});
  }
  if (out.empty()) return out;
  std::vector<Seg> kept;
  for (auto s : segs) {
    if (onto[s.a] >= 0) s.a = onto[s.a];
    if (onto[s.b] >= 0) s.b = onto[s.b];
    if (s.a != s.b) kept.push_back(s);
  }
  for (size_t i = 0; i < pos.size(); ++i)
    if (onto[i] >= 0) pos[i] = pos[onto[i]];
  segs = std::move(kept);
  return out;
}

// Two lines leaving a point less than 4° apart draw a wedge that
// narrows to nothing: a curve drawn to end tangent to a line (scale: each
// mountain curve ends on a straight valley's end leaving in its direction,
// 0.044 mm from it 1.7 mm on), or two curves drawn from one point in almost
// the same direction (Sweet_Dreams: 0.48° apart). Meshed as drawn, the
// sliver between them is a cluster of hundredth-of-a-mm triangles, and the
// rule for lines alongside each other moves the curve onto the line further
// on, leaving a lens (scale) or sharing a stretch, whose length the curve
// loses. One of the two (the later drawn, never the boundary) is opened
// instead: its points from the vertex up to the first one that lies
// `open_sine` of its distance from the vertex off the other line move onto
// the chord to that point, which then leaves the vertex at least that far
// from the other line. Only where the chord is shorter than the curve it
// replaces by at most `tolerance` (so the line keeps its length; where
// `open_sine` costs more, to the first point 4° off; within kCuspRun snap
// distances too), the points moved are the line's own
// (two segments, no other line there) and the other line stays on one side
// of the chord. A chord is its own answer on a later round (its first point
// is already that far off), so rounds agree.
std::vector<Cleaning> opened_cusps(const std::vector<Seg>& segs, std::vector<Eigen::Vector2d>& pos,
                                   double tolerance, double snap, double open_sine,
                                   const std::vector<char>& boundary_line) {
  constexpr double kCuspRun = 100;
  const std::vector<std::vector<int>> own = segments_at(segs, pos.size());
  auto other = [&](int s, int p) { return segs[s].a == p ? segs[s].b : segs[s].a; };
  // The points along s's line from p through s, until `len` mm along it or
  // where the line ends or branches.
  auto run = [&](int p, int s, double len) {
    const int line = segs[s].line;
    std::vector<int> out{p, other(s, p)};
    double along = (pos[out[1]] - pos[p]).norm();
    while (along <= len && out.size() < 4096) {
      const int prev = out[out.size() - 2], cur = out.back();
      int next = -1, count = 0;
      for (int t : own[cur])
        if (segs[t].line == line) ++count, next = other(t, cur) != prev ? other(t, cur) : next;
      if (count != 2 || next < 0 || next == p) break;
      along += (pos[next] - pos[cur]).norm();
      out.push_back(next);
    }
    return out;
  };
  auto distance_to = [&](const Eigen::Vector2d& x, const std::vector<int>& chain) {
    double best = INFINITY;
    for (size_t i = 0; i + 1 < chain.size(); ++i) {
      const Eigen::Vector2d a = pos[chain[i]], d = pos[chain[i + 1]] - a;
      best = std::min(best, ((d.squaredNorm() > 0 ? foot_on_segment(x, a, d) : a) - x).norm());
    }
    return best;
  };
  const double reach = kCuspRun * snap;
  // Where opening to open_sine would cost more length than the tolerance,
  // the wedge opens as far as it allows, if that is at least 4° (clear of
  // the 3° of lines alongside each other).
  const double least_sine = std::min(open_sine, std::sin(4 * std::numbers::pi / 180));
  // A wedge narrower than that is opened, not only one within the 3° of
  // lines alongside each other: Sweet_Dreams's <path> #56 ends 0.035 mm off
  // <path> #53's start and crosses it 0.56 mm on at 4.5°; gathered onto it,
  // the two leave the vertex 3.09° apart, 0.021 mm apart 0.39 mm on (1.6
  // merge tolerances), meshed as a 3.08° triangle among 0.017 mm edges.
  const double trigger_sine = std::max(kParallelSine, least_sine);
  std::vector<char> locked(pos.size(), 0);
  std::vector<Cleaning> out;
  // Opens the wedge by moving line sp's points; whether it did.
  auto open = [&](int x, int sp, int sq) {
    const std::vector<int> p = run(x, sp, reach), q = run(x, sq, reach + snap);
    // e: the first point open_sine off; `least` the first least_sine off,
    // the answer where reaching e would cost more length than allowed.
    size_t e = 0, least = 0;
    double arc = 0;
    for (size_t i = 1; i < p.size() && !e; ++i) {
      const double r = (pos[p[i]] - pos[x]).norm(), d = distance_to(pos[p[i]], q);
      arc += (pos[p[i]] - pos[p[i - 1]]).norm();
      if (r > reach || arc - r > tolerance) break;
      if (d > tolerance && d >= least_sine * r && !least) least = i;
      if (d > tolerance && d >= open_sine * r) e = i;
    }
    // Whether the chord to p[k] keeps the line within the snap distance of
    // where it is drawn, moves only its own points, and leaves q on one side.
    auto fits = [&](size_t k) {
      if (k < 2) return false;  // open already at its first point
      const Eigen::Vector2d a = pos[x], c = pos[p[k]] - a;
      for (size_t i = 1; i < k; ++i) {
        if (own[p[i]].size() != 2 || locked[p[i]]) return false;
        if ((foot_on_segment(pos[p[i]], a, c) - pos[p[i]]).norm() > snap) return false;
      }
      int side = 0;
      for (size_t i = 1; i < q.size(); ++i) {
        const Eigen::Vector2d v = pos[q[i]] - a;
        const double t = v.dot(c) / c.squaredNorm();
        if (t <= 0 || t > 1) continue;
        const double s = cross(c, v) / c.norm();
        if (std::abs(s) <= tolerance) return false;
        const int sg = s > 0 ? 1 : -1;
        if (side && sg != side) return false;
        side = sg;
      }
      return true;
    };
    if (!fits(e)) e = least;
    if (!fits(e)) return false;
    const Eigen::Vector2d a = pos[x], c = pos[p[e]] - a;
    const int lp = segs[sp].line, lq = segs[sq].line;
    for (size_t i = 1; i < e; ++i) {
      const Eigen::Vector2d onto = foot_on_segment(pos[p[i]], a, c);
      out.push_back({Cleaning::Kind::Cusp, lp, lq, (onto - pos[p[i]]).norm()});
      pos[p[i]] = onto, locked[p[i]] = 1;
    }
    return true;
  };
  for (size_t x = 0; x < pos.size(); ++x) {
    const auto& at = own[x];
    for (size_t i = 0; i < at.size(); ++i)
      for (size_t j = i + 1; j < at.size(); ++j) {
        int s1 = at[i], s2 = at[j];
        const int l1 = segs[s1].line, l2 = segs[s2].line;
        if (l1 == l2 || (boundary_line[l1] && boundary_line[l2])) continue;
        const int xi = static_cast<int>(x);
        const Eigen::Vector2d d1 = (pos[other(s1, xi)] - pos[x]).normalized(),
                              d2 = (pos[other(s2, xi)] - pos[x]).normalized();
        if (!(d1.dot(d2) > 0 && std::abs(cross(d1, d2)) < trigger_sine)) continue;
        // The later drawn line moves, unless it is the boundary; failing
        // that (a straight line against a curve: nothing to move), the other.
        if (boundary_line[l2] || (!boundary_line[l1] && l1 > l2)) std::swap(s1, s2);
        if (!open(xi, s2, s1) && !boundary_line[segs[s1].line]) open(xi, s1, s2);
      }
  }
  return out;
}

// The soup of `segs` split at their split points, points renumbered in order
// of first use.
SegmentSoup split_soup(const std::vector<Seg>& segs, const std::vector<Eigen::Vector2d>& pos,
                       std::vector<std::vector<std::pair<double, int>>>& splits) {
  SegmentSoup soup;
  std::vector<int> index(pos.size(), -1);
  auto point = [&](int i) {
    if (index[i] < 0) {
      index[i] = static_cast<int>(soup.points.size());
      soup.points.push_back(pos[i]);
    }
    return index[i];
  };
  for (size_t s = 0; s < segs.size(); ++s) {
    auto& sp = splits[s];
    std::sort(sp.begin(), sp.end());
    int prev = point(segs[s].a);
    for (const auto& [t, v] : sp) {
      int next = point(v);
      if (next != prev) soup.segments.push_back({prev, next}), soup.segment_line.push_back(segs[s].line);
      prev = next;
    }
    int last = point(segs[s].b);
    if (last != prev) soup.segments.push_back({prev, last}), soup.segment_line.push_back(segs[s].line);
  }
  return soup;
}

}  // namespace

SegmentSoup cleaned_soup(const SegmentSoup& in, double tolerance, double snap, double hub_reach,
                         const std::vector<char>& boundary_line, const std::vector<char>& crease_line,
                         double gather, double open_deg) {
  std::vector<Eigen::Vector2d> raw = in.points;
  const std::vector<Cleaning> gathered =
      gather > 0 ? gathered_ends(raw, in, gather, tolerance) : std::vector<Cleaning>{};
  bool changed = !gathered.empty();
  std::vector<int> merged;
  const std::vector<int> rep = merged_points(raw, tolerance, changed, merged);
  std::vector<Eigen::Vector2d> pos(raw.size());
  for (size_t i = 0; i < raw.size(); ++i) pos[i] = raw[rep[i]];

  // Segments between representatives; degenerate ones vanish.
  std::vector<Seg> segs;
  for (size_t s = 0; s < in.segments.size(); ++s) {
    int a = rep[in.segments[s][0]], b = rep[in.segments[s][1]];
    if (a != b) segs.push_back({a, b, in.segment_line[s]});
  }

  std::vector<Cleaning> joined = joined_junctions(segs, pos, 2 * tolerance);
  changed |= !joined.empty();
  const std::vector<Cleaning> cusps =
      open_deg > 0
          ? opened_cusps(segs, pos, tolerance, snap, std::sin(open_deg * std::numbers::pi / 180), boundary_line)
          : std::vector<Cleaning>{};
  changed |= !cusps.empty();

  Snaps sn = snaps(segs, raw, pos, tolerance, snap, hub_reach, boundary_line, crease_line, changed);
  // Applied after all decisions, so they do not depend on the order; a point
  // landing on another that moved too is caught by the caller's next round.
  for (size_t v = 0; v < raw.size(); ++v)
    if (sn.moves[v] && pos[v] != sn.moved[v]) {
      pos[v] = sn.moved[v], changed = true;
      sn.cleanings.push_back(sn.move_notes[v]);
    }

  SegmentSoup soup = split_soup(segs, pos, sn.splits);
  soup.changed = changed;
  if (!merged.empty()) {
    std::vector<int> line_of(raw.size(), -1);
    for (size_t s = 0; s < in.segments.size(); ++s)
      line_of[in.segments[s][0]] = line_of[in.segments[s][1]] = in.segment_line[s];
    for (int i : merged) soup.cleanings.push_back({Cleaning::Kind::Merged, line_of[i], line_of[rep[i]]});
  }
  soup.cleanings.insert(soup.cleanings.end(), gathered.begin(), gathered.end());
  soup.cleanings.insert(soup.cleanings.end(), joined.begin(), joined.end());
  soup.cleanings.insert(soup.cleanings.end(), cusps.begin(), cusps.end());
  soup.cleanings.insert(soup.cleanings.end(), sn.cleanings.begin(), sn.cleanings.end());
  return soup;
}

}  // namespace cf::mesh
