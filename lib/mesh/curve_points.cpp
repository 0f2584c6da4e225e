// A line's end landing on a flattened curve beside one of the points the
// flattening made: that point slides along its chord onto the landing point.
//
// The points of a flattened curve are the flattener's choice, not the
// designer's: a crease ending on a circle drawn as an arc lands on a chord
// wherever the drawing puts it, and the snapping pass splitting the chord
// there left a piece as short as the rounding of the angles made it (a
// radial pleat ending on a hole of R 15 mm, chords of 1.15 mm: 0.19 mm from
// a point, where the fold reached 4% strain; the same design with the hole
// drawn through the ends folds at 0.1%; split 1/3 of a chord from one,
// 0.38 mm, a line still stopped at 40° of 90° and the edge reached 1.2%).
// Moving the nearer made point instead leaves the pieces there at least
// half a chord: the point moves at most half the chord along it, its other
// chord grows by at most half (sagitta 2.25 times, over that one chord);
// landing past a quarter of the chord, the chord's other point evens the
// two pieces past the end, so none is under 3/4 of a chord. A point moves
// only where the polyline stays within the snap distance of where it was
// (the point's old place from its new chord), the distance cleaning moves
// any snapped end by. Measured on that hole with its R 80 mm outline (snap
// 0.226 mm; at 2x edge, --step 10): with the hole's points moved but held
// to a quarter of the snap distance (the default curve tolerance), the
// outline's 6 mm chords stayed split where the ends land (2.1 / 3.9 mm)
// and a line still backed off from 30° (0.42%, 54° of 90°); with the snap
// distance, 0.13% and every line within 1° of 90°, as the same design with
// the hole drawn as a polygon through the ends. Drawn points (a path's
// nodes, a polyline's corners, a subpath's start) never move.
#include "mesh/soup_cleaning.h"

namespace cf::mesh::cleaning {
namespace {

// The farthest a made point moves, as a share of the chord the end lands
// on (the nearer end of the chord always is within half of it), and how far
// the polyline may shift, in snap distances.
constexpr double kMoveShare = 0.5;
constexpr double kShiftSnaps = 1;

struct Decision {
  int end, point, curve;
  Eigen::Vector2d onto;
  double moved, gap;  // how far the point moves, and the end (mm)
  int next = -1;      // the chord's other point, moved to even the two chords past the end, or -1
  Eigen::Vector2d next_onto{0, 0};
};

}  // namespace

std::vector<Cleaning> curve_points_onto_ends(std::vector<Seg>& segs, std::vector<Eigen::Vector2d>& pos,
                                             const std::vector<char>& made, double tolerance, double snap,
                                             const std::vector<char>& boundary_line) {
  const std::vector<std::vector<int>> own = segments_at(segs, pos.size());
  const Grid grid = segment_grid(segs, pos, snap);
  // Decided on the positions as they are, then applied, so the order of the
  // ends does not matter; a point (and its two chords) serves one end.
  std::vector<char> claimed(segs.size(), 0);
  std::vector<Decision> decisions;
  for (size_t v = 0; v < pos.size(); ++v) {
    if (own[v].size() != 1) continue;
    const SnapTarget target = snap_target(segs, pos, own, v, grid, tolerance, snap, boundary_line);
    if (target.seg < 0 || target.end >= 0) continue;
    const Seg& sg = segs[target.seg];
    const Eigen::Vector2d a = pos[sg.a], d = pos[sg.b] - a, onto = a + target.t * d;
    const int c = (onto - a).norm() <= (onto - pos[sg.b]).norm() ? sg.a : sg.b;
    const double moved = (onto - pos[c]).norm();
    if (!made[c] || own[c].size() != 2 || moved > kMoveShare * d.norm()) continue;
    const int s0 = own[c][0], s1 = own[c][1];
    if (segs[s0].line != sg.line || segs[s1].line != sg.line || claimed[s0] || claimed[s1]) continue;
    const int w = segs[target.seg == s0 ? s1 : s0].other(c);  // across c from the chord
    if ((foot_on_segment(pos[c], pos[w], onto - pos[w]) - pos[c]).norm() > kShiftSnaps * snap) continue;
    claimed[s0] = claimed[s1] = 1;
    Decision x{static_cast<int>(v), c, sg.line, onto, moved, target.dist};
    // Landing past a quarter of the chord, the rest of it would be a short
    // piece beside a long one: the chord's other point, if made, moves along
    // its next chord to halve the two pieces past the end.
    const int b = sg.other(c);
    const double rest = (pos[b] - onto).norm();
    if (moved > kMoveShare / 2 * d.norm() && made[b] && own[b].size() == 2) {
      const int sb = own[b][0] == target.seg ? own[b][1] : own[b][0];
      const Eigen::Vector2d along = pos[segs[sb].other(b)] - pos[b];
      const double step = (along.norm() - rest) / 2;
      const Eigen::Vector2d next = pos[b] + step / along.norm() * along;
      if (segs[sb].line == sg.line && !claimed[sb] && step > 0 &&
          (foot_on_segment(pos[b], onto, next - onto) - pos[b]).norm() <= kShiftSnaps * snap)
        claimed[sb] = 1, x.next = b, x.next_onto = next;
    }
    decisions.push_back(x);
  }
  std::vector<Cleaning> out;
  for (const Decision& x : decisions) {
    Seg& s = segs[own[x.end][0]];
    const Cleaning::Kind reach = end_snap_kind(pos[x.end], pos[s.other(x.end)], x.onto);
    (s.a == x.end ? s.a : s.b) = x.point;
    pos[x.point] = x.onto;
    out.push_back({Cleaning::Kind::Flattened, x.curve, s.line, x.moved});
    if (x.next >= 0) {
      out.push_back({Cleaning::Kind::Flattened, x.curve, s.line, (x.next_onto - pos[x.next]).norm()});
      pos[x.next] = x.next_onto;
    }
    // The end moves onto the curve as the snapping pass would have moved it.
    if (x.gap > kRoundingMiss * tolerance) out.push_back({reach, s.line, x.curve, x.gap});
  }
  return out;
}

}  // namespace cf::mesh::cleaning
