// cleaned_soup's rule for two lines leaving a point nearly tangent (a cusp).
#include "mesh/soup_cleaning.h"

namespace cf::mesh::cleaning {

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

}  // namespace cf::mesh::cleaning
