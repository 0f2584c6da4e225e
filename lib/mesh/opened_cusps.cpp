// cleaned_soup's rule for near-tangent meetings (cusps): two lines leaving a
// point nearly tangent, and a line ending nearly tangent on another's inside.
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
// `open_sine` costs more, to the widest chord at least 4° off that fits; within kCuspRun snap
// distances too), the points moved are the line's own
// (two segments, no other line there) and the other line stays on one side
// of the chord. A chord is its own answer on a later round (its first point
// is already that far off), so rounds agree. A curve too gentle for a 4°
// chord within the snap distance (R over about 410 snap distances) is
// opened by the widest chord that fits, and its points within the snap
// distance of the other line are kept from the rule for lines alongside
// each other, which would take that stretch off it: the wedge stays under
// 4°, the input's own angle, and the line keeps its length.
//
// A line whose end lies on another line's inside (drawn there, or short of
// it by up to the snap distance, where the snapping pass puts it; or short
// of the other's dangling end, when the snapping pass moves this one) arriving
// less than the trigger from that line's direction is the same wedge, seen
// one round early: the two share no vertex yet, so the pair above misses
// it, and in the same round the rule for lines alongside each other moved
// the arriving line's last points onto the other line (1.04-1.07 mm of a
// 90 mm curve ending 0.05-0.2 mm short of a straight valley). The arriving
// line (never the boundary) is opened the same way from where its end
// lands, and the end is put there at once.
std::vector<Cleaning> opened_cusps(const std::vector<Seg>& segs, std::vector<Eigen::Vector2d>& pos,
                                   double tolerance, double snap, double open_sine,
                                   const std::vector<char>& boundary_line, std::vector<char>& placed,
                                   std::vector<char>& kept) {
  constexpr double kCuspRun = 100, kFarRuns = 10;
  placed.assign(pos.size(), 0);
  kept.assign(pos.size(), 0);
  const std::vector<std::vector<int>> own = segments_at(segs, pos.size());
  // The points along s's line from p through s, until `len` mm along it or
  // where the line ends or branches.
  auto run = [&](int p, int s, double len) {
    const int line = segs[s].line;
    std::vector<int> out{p, segs[s].other(p)};
    double along = (pos[out[1]] - pos[p]).norm();
    while (along <= len && out.size() < 4096) {
      const int prev = out[out.size() - 2], cur = out.back();
      int next = -1, count = 0;
      for (int t : own[cur])
        if (segs[t].line == line) ++count, next = segs[t].other(cur) != prev ? segs[t].other(cur) : next;
      if (count != 2 || next < 0 || next == p) break;
      along += (pos[next] - pos[cur]).norm();
      out.push_back(next);
    }
    return out;
  };
  // The positions of run(p, s, len), the first replaced by `from`.
  auto run_from = [&](const Eigen::Vector2d& from, int p, int s, double len) {
    std::vector<Eigen::Vector2d> out;
    for (int i : run(p, s, len)) out.push_back(pos[i]);
    out[0] = from;
    return out;
  };
  // The distance from x to the chain of positions, and the direction (unit)
  // of its segment nearest x.
  auto distance_to = [&](const Eigen::Vector2d& x, const std::vector<Eigen::Vector2d>& chain,
                         Eigen::Vector2d& along) {
    double best = INFINITY;
    for (size_t i = 0; i + 1 < chain.size(); ++i) {
      const Eigen::Vector2d a = chain[i], d = chain[i + 1] - a;
      const double to = ((d.squaredNorm() > 0 ? foot_on_segment(x, a, d) : a) - x).norm();
      if (to < best) best = to, along = d.normalized();
    }
    return best;
  };
  const double reach = kCuspRun * snap;
  // How far along the lines the fallback below looks, and where it sees
  // whether the line leaves the snap band: a curve of R 1000 mm on a 100 mm
  // sheet stays within 0.141 mm of its tangent for 16.8 mm, beyond `reach`.
  const double far = kFarRuns * reach;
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
  // Whether directions u and v (unit) leave a point less than that apart.
  auto near_tangent = [&](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
    return u.dot(v) > 0 && std::abs(cross(u, v)) < trigger_sine;
  };
  std::vector<char> locked(pos.size(), 0);
  std::vector<Cleaning> out;
  // Opens the wedge at `apex` between line p (its points, p[0] the one at
  // or nearest the apex) and line q (positions from the apex) by moving
  // p's points onto a chord from the apex; whether it did, or p's first
  // point already lies the least angle off.
  enum class Opened { No, Already, Now };
  // Marks p's first points within the snap distance of q kept from the rule
  // for lines alongside each other, where p leaves that band further on (a
  // curve turning away from q: sharing the stretch would take its length;
  // a line drawn a hair off another all along is that rule's).
  auto keep = [&](const std::vector<int>& p, const std::vector<Eigen::Vector2d>& q) {
    Eigen::Vector2d along;
    size_t i = 1;
    while (i < p.size() && distance_to(pos[p[i]], q, along) <= snap) ++i;
    if (i < p.size())
      for (size_t j = 1; j < i; ++j) kept[p[j]] = 1;
  };
  auto open = [&](const Eigen::Vector2d& apex, const std::vector<int>& p, const std::vector<Eigen::Vector2d>& q,
                  Cleaning::Kind kind, int lp, int lq) {
    // e: the first point open_sine off; `least` the first least_sine off,
    // the answer where reaching e would cost more length than allowed.
    size_t e = 0, least = 0;
    double arc = 0;
    std::vector<std::pair<double, size_t>> ends;  // (sine off q, index): where a chord may end
    std::vector<std::pair<double, size_t>> wide;  // those of them within reach, least_sine off or more
    for (size_t i = 1; i < p.size() && !e; ++i) {
      Eigen::Vector2d along = Eigen::Vector2d::Zero();
      const double r = (pos[p[i]] - apex).norm(), d = distance_to(pos[p[i]], q, along);
      arc += (pos[p[i]] - pos[p[i - 1]]).norm();
      if (arc - r > tolerance) break;
      // A point the rule for lines alongside each other would still move
      // (within the snap distance, its line going on within 3° of parallel:
      // an end drawn short of the line, running beside it) is no place for
      // the chord to end.
      const bool beside = d <= snap && i + 1 < p.size() &&
                          std::abs(cross(along, (pos[p[i + 1]] - pos[p[i]]).normalized())) < kParallelSine;
      if (d <= tolerance || beside) continue;
      ends.emplace_back(d / r, i);
      if (r > reach) continue;
      if (d >= least_sine * r) {
        wide.emplace_back(d / r, i);
        if (!least) least = i;
      }
      if (d >= open_sine * r) e = i;
    }
    // Whether the chord to p[k] keeps the line within the snap distance of
    // where it is drawn, moves only its own points, and leaves q on one side.
    auto fits = [&](size_t k) {
      if (k < 2) return false;  // open already at its first point
      const Eigen::Vector2d c = pos[p[k]] - apex;
      for (size_t i = 1; i < k; ++i) {
        if (own[p[i]].size() != 2 || locked[p[i]]) return false;
        if ((foot_on_segment(pos[p[i]], apex, c) - pos[p[i]]).norm() > snap) return false;
      }
      int side = 0;
      for (size_t i = 1; i < q.size(); ++i) {
        const Eigen::Vector2d v = q[i] - apex;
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
    // A chord the fallback below opened (narrower than least_sine, the line's
    // first two points on one ray from the apex) is its own answer on a later
    // round: opening it again, judged by the moved points, would move them
    // further (up to the snap distance a round) from where they were drawn.
    Eigen::Vector2d along;
    const Eigen::Vector2d first = pos[p[1]] - apex;
    const double first_sine = distance_to(pos[p[1]], q, along) / first.norm();
    if (first_sine < least_sine && p.size() > 2 &&
        std::abs(cross(pos[p[2]] - apex, first)) <= 1e-6 * tolerance * (pos[p[2]] - apex).norm())
      return keep(p, q), Opened::Already;
    // The end of the widest chord among `candidates` wider than `above`
    // that fits, or 0.
    auto widest_fitting = [&](const std::vector<std::pair<double, size_t>>& candidates, double above) {
      size_t best = 0;
      for (const auto& [sine, k] : candidates)
        if (sine > above && fits(k)) above = sine, best = k;
      return best;
    };
    // Where the chord to e does not fit, the widest that does from
    // least_sine up: scale's mountains leave their valleys' ends tangent on
    // R 12.9 mm, and `--open-cusps 15` fell back to the first point 4° off
    // (a 4.8° wedge), narrower than the default's 8.1°.
    if (!fits(e)) e = widest_fitting(wide, 0);
    if (!fits(e)) {
      if (least == 1) return keep(p, q), Opened::Already;
      // No chord that wide fits: a curve too gentle for it within the snap
      // distance (R(1 - cos 4°) beyond it, R over about 410 snap distances).
      // Left so, the rule for lines alongside each other moved its points
      // within the snap distance onto the other line, a stretch it lost
      // (R 100 mm on a 100 mm sheet: 4.7 mm of 38, its first chord). The
      // widest chord that fits opens it instead, less than 4° but wider than
      // drawn, and its points there are kept from that rule: the wedge is
      // then the input's own angle, which the triangulation keeps.
      e = widest_fitting(ends, first_sine);
      if (!e) return keep(p, q), Opened::No;
    }
    const Eigen::Vector2d c = pos[p[e]] - apex;
    for (size_t i = 1; i < e; ++i) {
      const Eigen::Vector2d onto = foot_on_segment(pos[p[i]], apex, c);
      out.push_back({kind, lp, lq, (onto - pos[p[i]]).norm()});
      pos[p[i]] = onto, locked[p[i]] = 1;
    }
    keep(p, q);
    return Opened::Now;
  };
  for (size_t x = 0; x < pos.size(); ++x) {
    const auto& at = own[x];
    const int xi = static_cast<int>(x);
    for (size_t i = 0; i < at.size(); ++i)
      for (size_t j = i + 1; j < at.size(); ++j) {
        int s1 = at[i], s2 = at[j];
        const int l1 = segs[s1].line, l2 = segs[s2].line;
        if (l1 == l2 || (boundary_line[l1] && boundary_line[l2])) continue;
        if (!near_tangent((pos[segs[s1].other(xi)] - pos[x]).normalized(),
                          (pos[segs[s2].other(xi)] - pos[x]).normalized()))
          continue;
        // The later drawn line moves, unless it is the boundary; failing
        // that (a straight line against a curve: nothing to move), the other.
        if (boundary_line[l2] || (!boundary_line[l1] && l1 > l2)) std::swap(s1, s2);
        auto opened = [&](int sp, int sq) {
          return open(pos[x], run(xi, sp, far), run_from(pos[x], xi, sq, far + snap), Cleaning::Kind::Cusp,
                      segs[sp].line, segs[sq].line);
        };
        if (opened(s2, s1) != Opened::Now && !boundary_line[segs[s1].line]) opened(s1, s2);
      }
  }
  // Lines ending on another's inside: where the snapping pass will put the
  // end (snap_target, the very choice it makes), and the other line's
  // directions from there.
  const Grid grid = segment_grid(segs, pos, snap);
  for (size_t x = 0; x < pos.size(); ++x) {
    if (own[x].size() != 1) continue;
    const int xi = static_cast<int>(x), s = own[x][0], line = segs[s].line;
    if (boundary_line[line]) continue;
    const SnapTarget target = snap_target(segs, pos, own, x, grid, tolerance, snap, boundary_line);
    if (target.seg < 0) continue;
    const double best_d = target.dist;
    const Seg& t = segs[target.seg];
    std::vector<std::vector<Eigen::Vector2d>> ways;
    Eigen::Vector2d foot = pos[t.a] + target.t * (pos[t.b] - pos[t.a]);
    if (target.end < 0) {
      ways.push_back(run_from(foot, t.b, target.seg, far + snap));
      ways.push_back(run_from(foot, t.a, target.seg, far + snap));
    } else {
      // At one of a segment's points (within the tolerance of it): the
      // other lines' directions there.
      const int y = target.end;
      foot = pos[y];
      for (int sy : own[y])
        if (segs[sy].line != line) ways.push_back(run_from(foot, y, sy, far + snap));
    }
    const std::vector<int> p = run(xi, s, far);
    const Eigen::Vector2d arrives = (pos[p[1]] - pos[x]).normalized();
    for (const auto& q : ways)
      if (near_tangent(arrives, (q[1] - q[0]).normalized())) {
        // An end on the line whose next points lie within the merge
        // tolerance of it too is the tangential-touch rule's (snaps.cpp),
        // which keeps the curve's length closer, where the wedge it leaves
        // (the chord to where the curve leaves that band) is wider than
        // lines alongside each other: on a gentle curve (R 20 mm, 1°
        // chords) that chord makes 1.5°, and the rule for lines alongside
        // each other then moved the curve's next points onto the line.
        if (best_d <= tolerance) {
          Eigen::Vector2d along;
          size_t exit = 1;
          double off = distance_to(pos[p[exit]], q, along);
          while (exit + 1 < p.size() && off <= tolerance) off = distance_to(pos[p[++exit]], q, along);
          if (exit > 1 && off > tolerance && off >= kParallelSine * (pos[p[exit]] - foot).norm()) break;
        }
        // The end lands where the chord starts, now: the snapping pass
        // judging lines alongside others by where it was drawn would move
        // the line's next points onto the other line (an end drawn 0.1 mm
        // short, the last chord running beside the line).
        const Cleaning::Kind reach = end_snap_kind(pos[x], pos[segs[s].other(xi)], foot);
        if (open(foot, p, q, Cleaning::Kind::CuspEnd, line, t.line) != Opened::No && pos[x] != foot) {
          out.push_back({reach, line, t.line, (foot - pos[x]).norm()});
          pos[x] = foot, placed[x] = 1;
        }
        break;
      }
  }
  return out;
}

}  // namespace cf::mesh::cleaning
