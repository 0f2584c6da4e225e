#include "fold/free_drive.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "fold/drawn_vertices.h"
#include "util/number_format.h"

namespace cf::fold {
namespace {

// The vertex's flat position to 0.1 mm.
std::string place(const FoldMesh& mesh, const DrawnVertex& d) {
  const auto mm = [&](int k) { return format_number(std::round(mesh.flat(d.vertex, k) * 10) / 10); };
  return "(" + mm(0) + ", " + mm(1) + ")";
}

}  // namespace

DriveChoice free_drive(const FoldMesh& mesh, const std::vector<CreaseLine>& lines,
                       const std::vector<bool>& candidates, const std::vector<int>& set_of) {
  const std::vector<DrawnVertex> vertices = drawn_vertices(mesh, lines);
  // Per line: (index into vertices, its edges there).
  std::vector<std::vector<std::pair<size_t, int>>> meets(lines.size());
  for (size_t v = 0; v < vertices.size(); ++v)
    for (const auto& [l, k] : vertices[v].lines) meets[static_cast<size_t>(l)].push_back({v, k});
  std::vector<size_t> order;
  for (size_t l = 0; l < lines.size(); ++l)
    if (candidates[l]) order.push_back(l);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return lines[a].length_mm > lines[b].length_mm; });

  DriveChoice c{std::vector<bool>(lines.size(), false),
                std::vector<std::string>(lines.size(),
                                         "spring: not a candidate (auto drives only curved lines, the "
                                         "longest straight one and the longest line of each linked set "
                                         "without those)")};
  std::vector<int> driving_at(vertices.size(), 0);
  const auto drive = [&](size_t l) {
    c.driving[l] = true;
    for (const auto& [v, k] : meets[l]) driving_at[v] += k;
  };
  // The first vertex a line would over-constrain and the line's edges
  // there, or null.
  const auto blocked_at = [&](size_t l) -> const std::pair<size_t, int>* {
    for (const auto& m : meets[l])
      if (driving_at[m.first] + m.second > vertices[m.first].free_creases()) return &m;
    return nullptr;
  };
  // Per linked set, its candidates longest first; a set whose every
  // candidate is blocked alone gets its longest. Sets share no drawn vertex,
  // so one set's choice does not block another's.
  std::vector<std::vector<size_t>> by_set;
  for (const size_t l : order) {
    const size_t s = static_cast<size_t>(set_of[l]);
    if (by_set.size() <= s) by_set.resize(s + 1);
    by_set[s].push_back(l);
  }
  for (const std::vector<size_t>& set : by_set) {
    if (set.empty() || !std::all_of(set.begin(), set.end(), [&](size_t l) { return blocked_at(l) != nullptr; }))
      continue;
    const size_t l = set.front();
    const DrawnVertex& d = vertices[blocked_at(l)->first];
    drive(l);
    c.why[l] = "driving although it over-constrains the drawn vertex " + place(mesh, d) + ", of degree " +
               std::to_string(d.degree) +
               ": every candidate of its linked set over-constrains some drawn vertex alone, and it is the "
               "longest";
  }
  for (const size_t l : order) {
    if (c.driving[l]) continue;
    const std::pair<size_t, int>* at = blocked_at(l);
    if (!at) {
      drive(l);
      c.why[l] = meets[l].empty() ? "driving: it meets no drawn vertex"
                                  : "driving: no drawn vertex it meets gets more driving creases than its degree "
                                    "minus 3";
      continue;
    }
    const auto [v, here] = *at;
    const DrawnVertex& d = vertices[v];
    c.why[l] = "spring: driving it would give the drawn vertex " + place(mesh, d) + ", of degree " +
               std::to_string(d.degree) + ", " + std::to_string(driving_at[v] + here) +
               " driving creases (a rigid fold leaves it " + std::to_string(d.free_creases()) + " free)";
  }
  return c;
}

}  // namespace cf::fold
