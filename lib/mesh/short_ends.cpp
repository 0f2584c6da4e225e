#include "mesh/short_ends.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "mesh/soup_cleaning.h"
#include "util/text.h"

namespace cf::mesh {
namespace {

// How far past the snap distance an end still counts as meant to meet the
// line: a pleat drawn 0.15-0.3 mm short of the edge of a 100 mm sheet (snap
// 0.141 mm) folded nothing; an end a few snap distances off is a design's.
constexpr double kReachInSnaps = 3;

bool shares_line(const std::vector<int>& a, const std::vector<int>& b) {
  for (int l : a)
    if (std::binary_search(b.begin(), b.end(), l)) return true;
  return false;
}

}  // namespace

std::string short_ends_warning(const pattern::CreasePattern& pat, const SheetPieces& pieces, double snap) {
  std::vector<int> degree(pieces.points.size(), 0), piece_at(pieces.points.size(), -1);
  for (size_t p = 0; p < pieces.pieces.size(); ++p)
    for (int v : pieces.pieces[p])
      ++degree[static_cast<size_t>(v)], piece_at[static_cast<size_t>(v)] = static_cast<int>(p);
  // Only pieces within the reach matter: the pieces in a neighbour grid.
  const double reach = kReachInSnaps * snap;
  std::vector<cleaning::Seg> segs;
  for (size_t p = 0; p < pieces.pieces.size(); ++p)
    segs.push_back({pieces.pieces[p][0], pieces.pieces[p][1], static_cast<int>(p)});
  const cleaning::Grid grid = cleaning::segment_grid(segs, pieces.points, reach);
  // Per crease line, its widest such gap and the line it stops short of.
  std::map<int, std::pair<double, int>> short_of;
  int ends = 0;
  for (size_t v = 0; v < pieces.points.size(); ++v) {
    if (degree[v] != 1) continue;
    const std::vector<int>& own = pieces.lines[static_cast<size_t>(piece_at[v])];
    const int line = own.front();
    if (!pattern::is_crease(pat.lines[static_cast<size_t>(line)].kind)) continue;
    double best = INFINITY;
    int target = -1, nearest = -1;
    // The grid visits pieces in its own order: ties go to the lowest piece.
    grid.near(pieces.points[v], reach, [&](int p) {
      const Eigen::Vector2d a = pieces.points[segs[p].a], d = pieces.points[segs[p].b] - a;
      if (shares_line(pieces.lines[p], own)) return;
      const Eigen::Vector2d x = pieces.points[v];
      const double dist = ((d.squaredNorm() > 0 ? cleaning::foot_on_segment(x, a, d) : a) - x).norm();
      if (dist < best || (dist == best && p < nearest)) best = dist, nearest = p, target = pieces.lines[p].front();
    });
    if (!(best > snap && best <= reach)) continue;
    ++ends;
    auto it = short_of.find(line);
    if (it == short_of.end() || best > it->second.first) short_of[line] = {best, target};
  }
  if (!ends) return "";
  std::vector<std::string> named;
  for (const auto& [line, gap] : short_of) {
    char mm[32];
    std::snprintf(mm, sizeof mm, "%.3g", gap.first);
    named.push_back(pat.lines[static_cast<size_t>(line)].source + " (" + mm + " mm short of " +
                    pat.lines[static_cast<size_t>(gap.second)].source + ")");
  }
  char snap_mm[32];
  std::snprintf(snap_mm, sizeof snap_mm, "%.4g", snap);
  return std::to_string(ends) + " crease end(s) stop short of a line by more than the snap distance (" + snap_mm +
         " mm), so they stay apart from it and the paper between holds them: " + short_list(named) +
         "; if they are meant to meet it, draw them onto it or give a larger --merge-tolerance";
}

}  // namespace cf::mesh
