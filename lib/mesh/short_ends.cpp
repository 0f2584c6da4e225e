#include "mesh/short_ends.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

#include "mesh/soup_cleaning.h"
#include "util/number_format.h"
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

ShortEnds short_ends(const pattern::CreasePattern& pat, const SheetPieces& pieces, double snap) {
  ShortEnds out;
  // The pieces at each point (its degree is their count).
  std::vector<std::vector<int>> pieces_at(pieces.points.size());
  for (size_t p = 0; p < pieces.pieces.size(); ++p)
    for (int v : pieces.pieces[p]) pieces_at[static_cast<size_t>(v)].push_back(static_cast<int>(p));
  // Only pieces within the reach matter: the pieces in a neighbour grid.
  const double reach = kReachInSnaps * snap;
  std::vector<cleaning::Seg> segs;
  for (size_t p = 0; p < pieces.pieces.size(); ++p)
    segs.push_back({pieces.pieces[p][0], pieces.pieces[p][1], static_cast<int>(p)});
  const cleaning::Grid grid = cleaning::segment_grid(segs, pieces.points, reach);
  // Whether the end v, walked back along its own line (through points only
  // it passes) for at most the reach, comes to a point where `target` meets
  // it: then v ends a stub past target, not short of it.
  auto runs_past = [&](size_t v, int target, std::vector<int>& stub) {
    double walked = 0;
    int p = pieces_at[v][0];
    stub.clear();
    for (size_t at = v; walked <= reach;) {
      stub.push_back(p);
      const auto& ends = pieces.pieces[static_cast<size_t>(p)];
      const size_t next =
          static_cast<size_t>(ends[0]) == at ? static_cast<size_t>(ends[1]) : static_cast<size_t>(ends[0]);
      walked += (pieces.points[next] - pieces.points[at]).norm();
      if (walked > reach) return false;
      for (int q : pieces_at[next])
        if (std::binary_search(pieces.lines[static_cast<size_t>(q)].begin(),
                               pieces.lines[static_cast<size_t>(q)].end(), target))
          return true;
      if (pieces_at[next].size() != 2) return false;
      p = pieces_at[next][0] == p ? pieces_at[next][1] : pieces_at[next][0];
      at = next;
    }
    return false;
  };
  // Per crease line, its widest such gap and the line it stops short of (or runs past).
  std::map<int, std::pair<double, int>> gaps[2];  // short of, run past
  int ends[2] = {0, 0};
  for (size_t v = 0; v < pieces.points.size(); ++v) {
    if (pieces_at[v].size() != 1) continue;
    const std::vector<int>& own = pieces.lines[static_cast<size_t>(pieces_at[v][0])];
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
    std::vector<int> stub;
    const int kind = runs_past(v, target, stub) ? 1 : 0;
    if (kind) out.stub_pieces.insert(out.stub_pieces.end(), stub.begin(), stub.end());
    ++ends[kind];
    auto it = gaps[kind].find(line);
    if (it == gaps[kind].end() || best > it->second.first) gaps[kind][line] = {best, target};
  }
  const std::string snap_mm = format_significant(snap, 4);
  for (int kind : {0, 1}) {
    if (!ends[kind]) continue;
    std::vector<std::string> named;
    for (const auto& [line, gap] : gaps[kind]) {
      named.push_back(pat.lines[static_cast<size_t>(line)].source + " (" + format_significant(gap.first, 3) +
                      (kind ? " mm past " : " mm short of ") + pat.lines[static_cast<size_t>(gap.second)].source +
                      ")");
    }
    out.warnings.push_back(
        std::to_string(ends[kind]) +
        (kind ? " crease end(s) run past a line they meet by more than the snap distance (" + snap_mm +
                    " mm): the stub beyond it is dropped, the crease ending where it crosses, since as a crease "
                    "the stub would fold with its line and bend the paper at its end: " +
                    short_list(named) +
                    "; if they are meant to end on it, draw them onto it or give a larger --merge-tolerance"
              : " crease end(s) stop short of a line by more than the snap distance (" + snap_mm +
                    " mm), so they stay apart from it and the paper between holds them: " + short_list(named) +
                    "; if they are meant to meet it, draw them onto it or give a larger --merge-tolerance"));
  }
  std::sort(out.stub_pieces.begin(), out.stub_pieces.end());
  out.stub_pieces.erase(std::unique(out.stub_pieces.begin(), out.stub_pieces.end()), out.stub_pieces.end());
  return out;
}

}  // namespace cf::mesh
