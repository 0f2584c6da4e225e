// cleaned_soup's snapping pass: splits at points lying on segments, dangling
// ends moved onto what they stop short of, lines alongside others.
#include "mesh/soup_cleaning.h"

namespace cf::mesh::cleaning {
// Segments go into the cells along them (with their neighbours, so that a
// query within one cell of the segment finds it), not into their bounding
// boxes, which for a long diagonal would be millions of cells.
Grid segment_grid(const std::vector<Seg>& segs, const std::vector<Eigen::Vector2d>& pos, double reach) {
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  for (const auto& p : pos) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const double cell = std::max(reach * 2, (hi - lo).norm() / 512);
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

namespace {
// The segments of `grid` that may lie within r of p, each once, in order.
std::vector<int> segments_near(const Grid& grid, const Eigen::Vector2d& p, double r) {
  std::vector<int> near;
  grid.near(p, r, [&](int s) { near.push_back(s); });
  std::sort(near.begin(), near.end());
  near.erase(std::unique(near.begin(), near.end()), near.end());
  return near;
}
}  // namespace

// Where dangling end v moves: the nearest point of another line, or of
// another segment's inside, within `reach`. A boundary's end looks for the
// boundary first: the outline must close even where a crease passes nearer
// than the stroke it was meant to meet. Its own line near it is no target: a
// finely flattened curve has points within the snap distance of its end, and
// snapping onto them cut the curve's last chords off, one more each round;
// the line's points within twice the reach along it are skipped (its other
// end, closing an outline, is further along). Of two dangling ends facing
// each other the later one moves, else they would swap places.
SnapTarget snap_target(const std::vector<Seg>& segs, const std::vector<Eigen::Vector2d>& pos,
                       const std::vector<std::vector<int>>& own, size_t v, const Grid& grid, double tolerance,
                       double reach, const std::vector<char>& boundary_line) {
  const int line = segs[own[v][0]].line;
  const std::vector<int> near = segments_near(grid, pos[v], reach);
  const bool outline = boundary_line[line];
  std::vector<int> own_run;
  int prev = -1, cur = static_cast<int>(v);
  double along = 0;
  for (int i = 0; i < 1024 && cur >= 0 && along <= 2 * reach; ++i) {
    own_run.push_back(cur);
    int nx = -1;
    for (int s : own[cur]) {
      if (segs[s].line != line) continue;
      const int o = segs[s].other(cur);
      if (o != prev) nx = o;
    }
    if (nx >= 0) along += (pos[nx] - pos[cur]).norm();
    prev = cur, cur = nx;
  }
  std::sort(own_run.begin(), own_run.end());
  auto near_on_own_line = [&](int x) { return std::binary_search(own_run.begin(), own_run.end(), x); };
  SnapTarget best;
  bool best_outline = false;
  const Eigen::Vector2d p = pos[v];
  for (int s : near) {
    const auto& sg = segs[s];
    const bool target_outline = boundary_line[sg.line];
    if (outline && best_outline && !target_outline) continue;
    if (sg.a == static_cast<int>(v) || sg.b == static_cast<int>(v)) continue;
    if (near_on_own_line(sg.a) && near_on_own_line(sg.b)) continue;
    const Eigen::Vector2d a = pos[sg.a], b = pos[sg.b], d = b - a;
    const double t = (p - a).dot(d) / d.squaredNorm();
    const Eigen::Vector2d foot = a + std::clamp(t, 0.0, 1.0) * d;
    const double dist = (foot - p).norm();
    if (dist > reach) continue;
    const bool better_kind = outline && target_outline && !best_outline;
    if ((foot - a).norm() > tolerance && (foot - b).norm() > tolerance) {
      if (dist < best.dist || better_kind) best = {-1, s, t, dist}, best_outline = target_outline;
    } else {
      const int end = (foot - a).norm() <= (foot - b).norm() ? sg.a : sg.b;
      const double de = (pos[end] - p).norm();
      if (own[end].size() == 1 && end > static_cast<int>(v)) continue;
      if (de <= reach && (de < best.dist || better_kind)) best = {end, s, 0, de}, best_outline = target_outline;
    }
  }
  return best;
}

// A point within the merge tolerance of a segment it is not on splits it,
// so the two meet there (a crease drawn through a vertex it misses by a
// rounding error). A dangling end (a point of one segment only) reaches
// further, to the snap tolerance: to the nearest point or line, for a
// stroke that stops just short of the boundary or of another crease; it
// moves onto the foot of the perpendicular (or onto the point), and the line
// it lands on is split there.
Snaps snaps(const std::vector<Seg>& segs, const std::vector<Eigen::Vector2d>& raw,
            const std::vector<Eigen::Vector2d>& pos, double tolerance, double snap, double hub_reach,
            const std::vector<char>& boundary_line, const std::vector<char>& crease_line,
            const std::vector<char>& kept, bool& changed) {
  std::vector<int> degree(raw.size(), 0), v_line(raw.size(), 0);
  for (const auto& s : segs) ++degree[s.a], ++degree[s.b], v_line[s.a] = v_line[s.b] = s.line;
  const Grid grid = segment_grid(segs, pos, snap);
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
  const SoupView view{segs, pos, own, degree, v_line};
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
    int best_end = -1, best_seg = -1;
    double best_d = INFINITY, best_t = 0;
    if (dangling) {
      const SnapTarget target = snap_target(segs, pos, own, v, grid, tolerance, reach, boundary_line);
      best_end = target.end, best_seg = target.end >= 0 ? -1 : target.seg, best_t = target.t;
    } else {
      for (int s : segments_near(grid, p, reach)) {
        const auto& sg = segs[s];
        if (sg.a == static_cast<int>(v) || sg.b == static_cast<int>(v)) continue;
        const Eigen::Vector2d a = pos[sg.a], b = pos[sg.b], d = b - a;
        const double t = (p - a).dot(d) / d.squaredNorm();
        const Eigen::Vector2d foot = a + std::clamp(t, 0.0, 1.0) * d;
        const double dist = (foot - p).norm();
        if (dist > reach || (foot - a).norm() <= tolerance || (foot - b).norm() <= tolerance) continue;
        if (dist <= pass_reach) {
          Eigen::Vector2d onto;
          // A point the near-tangent rule kept (its curve ending tangent on
          // the sheet's edge, say) meets any line so, not only a crease.
          const Touch touch = crease_line[v_line[v]] && (crease_line[sg.line] || kept[v])
                                  ? tangent_touch(view, v, sg, tolerance, pass_reach, onto)
                                  : Touch::Route;
          if (touch == Touch::Move && !out.moves[v]) {
            out.moved[v] = onto, out.moves[v] = 1;
            out.move_notes[v] = {Cleaning::Kind::Touching, v_line[v], sg.line};
          }
          if (touch != Touch::Route) continue;
          out.splits[s].emplace_back(t, static_cast<int>(v)), changed = true;
          if (dist > kRoundingMiss * tolerance)
            out.cleanings.push_back({Cleaning::Kind::Routed, sg.line, v_line[v], dist});
        } else if (degree[v] == 2 && !kept[v] && dist < best_d && alongside(v, sg) &&
                   (sg.line < v_line[v] || boundary_line[sg.line]) &&
                   !(boundary_line[v_line[v]] && !boundary_line[sg.line])) {
          best_d = dist, best_seg = s, best_t = t;
        }
      }
    }
    auto end_kind = [&](const Eigen::Vector2d& onto) {
      return end_snap_kind(p, pos[segs[own[v][0]].other(static_cast<int>(v))], onto);
    };
    if (best_end >= 0) {
      out.moved[v] = pos[best_end], out.moves[v] = 1;
      out.move_notes[v] = {end_kind(pos[best_end]), v_line[v], v_line[best_end]};
    } else if (best_seg >= 0) {
      const auto& sg = segs[best_seg];
      out.moved[v] = pos[sg.a] + best_t * (pos[sg.b] - pos[sg.a]), out.moves[v] = 1;
      out.splits[best_seg].emplace_back(best_t, static_cast<int>(v));
      out.move_notes[v] = {dangling ? end_kind(out.moved[v]) : Cleaning::Kind::Alongside, v_line[v], sg.line};
    }
  }
  return out;
}

}  // namespace cf::mesh::cleaning
