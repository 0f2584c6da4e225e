// cleaned_soup's rule for a vertex drawn twice, and for stubs past a junction.
#include "mesh/soup_cleaning.h"

#include <map>

namespace cf::mesh::cleaning {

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

}  // namespace cf::mesh::cleaning
