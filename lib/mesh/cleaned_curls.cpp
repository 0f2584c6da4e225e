// cleaned_soup's rule for a curve that curls where it ends on a junction.
#include "mesh/plane_angle.h"
#include "mesh/soup_cleaning.h"

namespace cf::mesh::cleaning {
namespace {

// The least distance between segments pq and rs (0 if they cross).
double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r,
                        const Eigen::Vector2d& s) {
  const Eigen::Vector2d d = q - p, e = s - r;
  const double c1 = cross(d, r - p), c2 = cross(d, s - p), c3 = cross(e, p - r), c4 = cross(e, q - r);
  if (((c1 > 0 && c2 < 0) || (c1 < 0 && c2 > 0)) && ((c3 > 0 && c4 < 0) || (c3 < 0 && c4 > 0))) return 0;
  double best = INFINITY;
  if (d.squaredNorm() > 0) {
    best = std::min(best, (r - foot_on_segment(r, p, d)).norm());
    best = std::min(best, (s - foot_on_segment(s, p, d)).norm());
  }
  if (e.squaredNorm() > 0) {
    best = std::min(best, (p - foot_on_segment(p, r, e)).norm());
    best = std::min(best, (q - foot_on_segment(q, r, e)).norm());
  }
  return best;
}

// A curl found at a junction: the curve's points from the junction to where
// it leaves the snap distance, and where its chord ends.
struct Curl {
  int line = -1;
  std::vector<int> points;  // the junction, then the curve's points inside the distance
  std::vector<int> segs;    // the segments between them, and the one leaving the distance
  int exit = -1;            // the first point beyond the distance
  Eigen::Vector2d end;      // where the chord ends: on the circle, or the exit point itself
  bool to_exit = false;     // the chord ends at the exit point (the circle is a hair from it)
  double turn = 0;          // the curve's turning inside the distance (radians)
  double taken = 0;         // the curve's length there less the chord's (mm)
  // Other lines' ends on the curl's points inside the distance, which move
  // onto the junction with it: (their segment, the curl point it ends on).
  std::vector<std::pair<int, int>> carried;
};

// Where the cleaning puts a new segment from the junction: the curl's chord
// (to c.end) or a carried end's segment (to its other point), and the point
// whose segments it meets there (-1: none).
struct Spoke {
  Eigen::Vector2d to;
  int far = -1;
};

std::vector<Spoke> spokes_of(const std::vector<Seg>& segs, const std::vector<Eigen::Vector2d>& pos,
                             const Curl& c) {
  std::vector<Spoke> out{{c.end, c.to_exit ? c.exit : -1}};
  for (const auto& [t, p] : c.carried) {
    const int far = segs[t].other(p);
    out.push_back({pos[far], far});
  }
  return out;
}

// The curve of line `s`'s segment from junction j, followed through points
// of its own line, up to the first point beyond `snap` of j; false if it
// ends, or meets a line passing through one of its points, or the
// boundary, before that. Other lines ending on its points there are
// carried (HexSpiralTess: a valley ends on a mountain's first curl point,
// 0.0956 mm from the hub, a junction just beyond the join reach of
// 0.0898 mm). A carried line whose segment runs back to j, or to another of
// the curl's points, would collapse or lose its place: none is followed.
bool follow(const std::vector<Seg>& segs, const std::vector<Eigen::Vector2d>& pos,
            const std::vector<std::vector<int>>& own, int j, int s, double snap,
            const std::vector<char>& boundary_line, Curl& c) {
  c.line = segs[s].line;
  c.points = {j};
  c.segs = {s};
  int cur = segs[s].other(j), at = s;
  for (size_t steps = 0; steps < segs.size(); ++steps) {
    if ((pos[cur] - pos[j]).norm() > snap) {
      c.exit = cur;
      if (c.points.size() < 2) return false;
      for (const auto& [t, p] : c.carried)
        if (std::find(c.points.begin(), c.points.end(), segs[t].other(p)) != c.points.end()) return false;
      return true;
    }
    if (cur == j) return false;
    int next = -1;
    for (int t : own[cur]) {
      if (t == at) continue;
      const int l = segs[t].line;
      if (l == c.line) {
        if (next >= 0) return false;
        next = t;
        continue;
      }
      int of_line = 0;
      for (int u : own[cur]) of_line += segs[u].line == l;
      if (of_line != 1 || boundary_line[l]) return false;  // it passes here, or is the sheet's edge
      c.carried.push_back({t, cur});
    }
    if (next < 0) return false;
    c.points.push_back(cur);
    c.segs.push_back(next);
    at = next;
    cur = segs[next].other(cur);
  }
  return false;
}

// Turning, chord end and length taken of a curl that follow() found.
void measure(const std::vector<Eigen::Vector2d>& pos, double tolerance, double snap, Curl& c) {
  const Eigen::Vector2d j = pos[c.points.front()];
  std::vector<Eigen::Vector2d> p;
  for (int v : c.points) p.push_back(pos[v]);
  p.push_back(pos[c.exit]);
  for (size_t i = 1; i + 1 < p.size(); ++i) c.turn += angle_between(p[i] - p[i - 1], p[i + 1] - p[i]);
  // Where the last segment, from inside the distance to beyond it, crosses
  // the circle of radius snap about the junction.
  const Eigen::Vector2d a = p[p.size() - 2], d = p.back() - a;
  const double b = (a - j).dot(d), dd = d.squaredNorm(), cc = (a - j).squaredNorm() - snap * snap;
  const double t = std::clamp((-b + std::sqrt(std::max(0.0, b * b - dd * cc))) / dd, 0.0, 1.0);
  c.end = a + t * d;
  c.to_exit = (p.back() - c.end).norm() < 2 * tolerance;
  if (c.to_exit) c.end = p.back();
  double arc = 0;
  for (size_t i = 1; i + 1 < p.size(); ++i) arc += (p[i] - p[i - 1]).norm();
  arc += (c.end - a).norm();
  c.taken = std::max(0.0, arc - (c.end - j).norm());
}

// The chord of curl `c`, and the segments its carried ends will run from
// the junction on, stay clear of every other line: each leaves the junction
// at least kCuspAngle from the lines there and from the others of these
// (`curls`' chords and carried ends, whose own segments none is checked
// against), and no other segment but those at its far end comes within
// `tolerance` of it. A dangling end within `snap` of the junction counts as
// there, as the snapping pass will put it (HexSpiralTess: valleys ending
// 0.05–0.08 mm short of their hub).
bool chord_clear(const std::vector<Seg>& segs, const std::vector<Eigen::Vector2d>& pos,
                 const std::vector<std::vector<int>>& own, const Grid& grid, const Curl& c,
                 const std::vector<Curl>& curls, double tolerance, double snap) {
  constexpr double kCuspAngle = 4 * std::numbers::pi / 180;
  const int j = c.points.front();
  const Eigen::Vector2d from = pos[j];
  const auto at_junction = [&](int v) { return v == j || (own[v].size() == 1 && (pos[v] - from).norm() <= snap); };
  const auto replaced = [&](int s) {
    for (const Curl& o : curls) {
      if (std::find(o.segs.begin(), o.segs.end(), s) != o.segs.end()) return true;
      for (const auto& [t, p] : o.carried)
        if (t == s) return true;
    }
    return false;
  };
  const std::vector<Spoke> mine = spokes_of(segs, pos, c);
  std::vector<Spoke> theirs;
  for (const Curl& o : curls)
    if (&o != &c)
      for (const Spoke& sp : spokes_of(segs, pos, o)) theirs.push_back(sp);
  bool clear = true;
  for (size_t k = 0; k < mine.size() && clear; ++k) {
    const Spoke& sp = mine[k];
    const Eigen::Vector2d dir = sp.to - from;
    for (const Spoke& other : theirs) clear = clear && angle_between(other.to - from, dir) >= kCuspAngle;
    for (size_t m = 0; m < mine.size(); ++m)
      if (m != k) clear = clear && angle_between(mine[m].to - from, dir) >= kCuspAngle;
    const auto check = [&](int s) {
      if (!clear || replaced(s)) return;
      const Seg& g = segs[s];
      if (at_junction(g.a) || at_junction(g.b)) {
        const Eigen::Vector2d other = pos[at_junction(g.a) ? g.b : g.a] - from;
        clear = angle_between(other, dir) >= kCuspAngle;
        return;
      }
      if (sp.far >= 0 && (g.a == sp.far || g.b == sp.far)) return;
      // A carried end's line meets what it met at its far point before (a
      // line it ends on, split there by the snapping pass later).
      if (k > 0 && pos[g.a] != pos[g.b] &&
          (pos[sp.far] - foot_on_segment(pos[sp.far], pos[g.a], pos[g.b] - pos[g.a])).norm() <= tolerance)
        return;
      clear = segment_distance(from, sp.to, pos[g.a], pos[g.b]) > tolerance;
    };
    grid.near(from, snap, check);
    // A carried end's segment may reach beyond the distance.
    if (k > 0) grid.near((from + sp.to) / 2, dir.norm() / 2 + tolerance, check);
  }
  return clear;
}

}  // namespace

// A curve ending on a junction (a point where three or more segments end)
// that turns by more than `curl` (radians) within `snap` of it is a hook
// drawn smaller than the cleaning's own reach: HexSpiralTess's spirals each
// leave their hub turning about 55° in the first 0.5 mm (the inner
// quarter-turns of an illustration program's spiral), flattened to
// 0.02–0.07 mm chords, and the triangles between those chords carry the
// folded sheet's worst strain. Its points there are replaced by one chord
// from the junction to where the curve leaves that distance (the point on
// the circle of that radius, which its last point inside moves onto; or the
// first point beyond it, if that lies within twice `tolerance` of the
// circle). Only where the chord stays clear of the other lines (see
// chord_clear) and the curve is one line from the junction to beyond the
// distance; never a boundary line. Other lines' ends on the curl's points
// there move onto the junction with it (their segment from the junction on
// kept clear as the chord is): such a point is the junction drawn a second
// time, on the hook, as HexSpiralTess draws its hub at (199, 326), and kept
// it would hold the hook's first chord, the short edge this rule removes.
// Curls are found on the segments as they were, then all applied; `segs`
// and `pos` are rewritten, the points left out keep their place but no
// segment.
std::vector<Cleaning> cleaned_curls(std::vector<Seg>& segs, std::vector<Eigen::Vector2d>& pos, double tolerance,
                                    double snap, double curl, const std::vector<char>& boundary_line) {
  std::vector<Cleaning> out;
  const std::vector<std::vector<int>> own = segments_at(segs, pos.size());
  const Grid grid = segment_grid(segs, pos, snap);
  std::vector<Curl> found;
  std::vector<char> taken(segs.size(), 0);
  for (size_t j = 0; j < pos.size(); ++j) {
    if (own[j].size() < 3) continue;
    std::vector<Curl> here;  // the curls at j, until one's chord is not clear
    for (int s : own[j]) {
      const int l = segs[s].line;
      if (boundary_line[l]) continue;
      int of_line = 0;
      for (int t : own[j]) of_line += segs[t].line == l;
      if (of_line != 1) continue;  // the line passes the junction rather than ending there
      Curl c;
      if (!follow(segs, pos, own, static_cast<int>(j), s, snap, boundary_line, c)) continue;
      measure(pos, tolerance, snap, c);
      bool fresh = c.turn > curl;
      for (int t : c.segs) fresh = fresh && !taken[t];
      for (const auto& [t, p] : c.carried) fresh = fresh && !taken[t];
      if (fresh) here.push_back(std::move(c));
    }
    // A curl whose chord is not clear stays as drawn, and the others are
    // checked again against it.
    for (bool dropped = true; dropped;) {
      dropped = false;
      for (size_t k = 0; k < here.size() && !dropped; ++k)
        if (!chord_clear(segs, pos, own, grid, here[k], here, tolerance, snap)) {
          here.erase(here.begin() + static_cast<long>(k)), dropped = true;
        }
    }
    for (Curl& c : here) {
      for (int t : c.segs) taken[t] = 1;
      for (const auto& [t, p] : c.carried) taken[t] = 1;
      found.push_back(std::move(c));
    }
  }
  if (found.empty()) return out;
  // Every segment of the curl goes; the chord takes the first one's place
  // in the order, and the rest of the segment leaving the distance, from
  // the chord's end on to the exit point, the last one's.
  std::vector<char> drop(segs.size(), 0);
  for (const Curl& c : found) {
    const int j = c.points.front(), last = c.points.back();
    const int first = c.segs.front(), leaving = c.segs.back();
    // Each keeps the direction its line was drawn in.
    const bool onward = segs[leaving].b == c.exit;  // drawn from the junction outward
    const auto put = [&](int t, int inner, int outer) {
      segs[t] = onward ? Seg{inner, outer, c.line} : Seg{outer, inner, c.line};
    };
    // A carried end moves onto the junction (moving a line's end by d
    // changes its length by at most d), before the chord's end moves.
    for (const auto& [t, p] : c.carried) {
      out.push_back({Cleaning::Kind::CurlEnd, segs[t].line, c.line, (pos[p] - pos[j]).norm()});
      (segs[t].a == p ? segs[t].a : segs[t].b) = j;
    }
    for (int t : c.segs) drop[t] = 1;
    drop[first] = 0;
    put(first, j, c.to_exit ? c.exit : last);
    if (!c.to_exit) {
      pos[last] = c.end;
      drop[leaving] = 0;
      put(leaving, last, c.exit);
    }
    out.push_back({Cleaning::Kind::Curl, c.line, -1, c.taken});
  }
  std::vector<Seg> kept;
  for (size_t s = 0; s < segs.size(); ++s)
    if (!drop[s]) kept.push_back(segs[s]);
  segs = std::move(kept);
  return out;
}

}  // namespace cf::mesh::cleaning
