// How a curve touching a crease tangentially meets it (read by snaps.cpp).
#include "mesh/soup_cleaning.h"

namespace cf::mesh::cleaning {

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
Touch tangent_touch(const SoupView& soup, size_t v, const Seg& t, double tolerance, double band,
                    Eigen::Vector2d& onto) {
  const auto& segs = soup.segs;
  const auto& pos = soup.pos;
  const auto& own = soup.own;
  const auto& degree = soup.degree;
  const auto& v_line = soup.v_line;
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
      const int o = segs[s].other(cur);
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
    int prev = vi, cur = segs[s].other(vi);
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
}

}  // namespace cf::mesh::cleaning
