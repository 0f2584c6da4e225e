#include "pattern/fold_edge_chains.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>

#include "util/text.h"

namespace cf::pattern {
namespace {

bool joinable(const Line& l) { return l.kind == LineKind::Mountain || l.kind == LineKind::Valley; }

bool same_crease(const Line& a, const Line& b) {
  return a.kind == b.kind &&
         std::abs(a.fold_angle_deg - b.fold_angle_deg) <= 1e-9 * std::max(1.0, std::abs(a.fold_angle_deg));
}

}  // namespace

std::vector<Line> joined_edge_chains(std::vector<Line> lines, const std::vector<std::array<int, 2>>& ends,
                                     const std::vector<int>& edge) {
  // The lines at each vertex; a vertex joins when exactly two lines meet
  // there, both the same crease.
  std::map<int, std::vector<size_t>> at;
  for (size_t i = 0; i < lines.size(); ++i)
    for (int v : ends[i]) at[v].push_back(i);
  const auto next_at = [&](int v, size_t from) -> std::optional<size_t> {
    const std::vector<size_t>& here = at[v];
    if (here.size() != 2 || here[0] == here[1]) return std::nullopt;
    const size_t other = here[0] == from ? here[1] : here[0];
    if (!joinable(lines[other]) || !same_crease(lines[from], lines[other])) return std::nullopt;
    return other;
  };
  const auto far_end = [&](size_t line, int v) { return ends[line][0] == v ? ends[line][1] : ends[line][0]; };

  std::vector<char> used(lines.size(), 0);
  std::vector<Line> out;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (used[i]) continue;
    if (!joinable(lines[i])) {
      used[i] = 1;
      out.push_back(std::move(lines[i]));
      continue;
    }
    // Walk back from the first end to the chain's start (or round a loop).
    size_t first = i;
    int start = ends[i][0];
    for (std::optional<size_t> p = next_at(start, first); p && *p != i; p = next_at(start, first)) {
      first = *p;
      start = far_end(first, start);
    }
    // Then forward from there, taking each line once.
    std::vector<int> vertices = {start}, chain_edges;
    std::vector<Eigen::Vector2d> points = {ends[first][0] == start ? lines[first].points[0]
                                                                   : lines[first].points[1]};
    size_t cur = first;
    int v = start;
    bool closed = false;
    while (true) {
      used[cur] = 1;
      chain_edges.push_back(edge[cur]);
      const bool forward = ends[cur][0] == v;
      v = far_end(cur, v);
      const std::optional<size_t> n = next_at(v, cur);
      if (v == start) {
        closed = true;
        break;
      }
      points.push_back(forward ? lines[cur].points[1] : lines[cur].points[0]);
      if (!n || used[*n]) break;
      cur = *n;
    }
    if (chain_edges.size() == 1) {
      out.push_back(std::move(lines[i]));
      continue;
    }
    Line l;
    l.points = std::move(points);
    l.closed = closed && l.points.size() > 2;
    l.kind = lines[i].kind;
    l.fold_angle_deg = lines[i].fold_angle_deg;
    l.source = "edges_vertices[" + index_ranges(chain_edges, ",") + "]";
    out.push_back(std::move(l));
  }
  return out;
}

}  // namespace cf::pattern
