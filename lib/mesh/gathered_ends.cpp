// cleaned_soup's rule for a vertex drawn as scattered line ends.
#include "mesh/soup_cleaning.h"

#include <map>

#include "util/disjoint_sets.h"

namespace cf::mesh::cleaning {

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

}  // namespace cf::mesh::cleaning
