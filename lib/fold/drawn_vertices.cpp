#include "fold/drawn_vertices.h"

#include <algorithm>
#include <map>

namespace cf::fold {

std::vector<DrawnVertex> drawn_vertices(const FoldMesh& mesh, const std::vector<CreaseLine>& lines) {
  const size_t nv = static_cast<size_t>(mesh.V.rows());
  std::vector<int> degree(nv, 0);
  std::vector<bool> on_outline(nv, false);
  for (Eigen::Index e = 0; e < mesh.E.rows(); ++e) {
    const EdgeRole role = mesh.role[static_cast<size_t>(e)];
    for (int k = 0; k < 2; ++k) {
      const size_t v = static_cast<size_t>(mesh.E(e, k));
      if (role == EdgeRole::kDriven || role == EdgeRole::kFreeHinge) ++degree[v];
      if (role == EdgeRole::kBoundary) on_outline[v] = true;
    }
  }
  std::map<int, DrawnVertex> at;
  for (size_t v = 0; v < nv; ++v)
    if (degree[v] >= 3 && !on_outline[v])
      at[static_cast<int>(v)] = DrawnVertex{static_cast<int>(v), degree[v], {}};
  const std::vector<int> line_of = line_of_edges(mesh, lines);
  for (Eigen::Index e = 0; e < mesh.E.rows(); ++e) {
    const int l = line_of[static_cast<size_t>(e)];
    if (l < 0) continue;
    for (int k = 0; k < 2; ++k) {
      const auto it = at.find(mesh.E(e, k));
      if (it == at.end()) continue;
      std::vector<std::pair<int, int>>& here = it->second.lines;  // sorted by line
      const auto pos = std::lower_bound(here.begin(), here.end(), l,
                                        [](const std::pair<int, int>& p, int line) { return p.first < line; });
      if (pos != here.end() && pos->first == l)
        ++pos->second;
      else
        here.insert(pos, {l, 1});
    }
  }
  std::vector<DrawnVertex> out;
  out.reserve(at.size());
  for (auto& [v, d] : at) out.push_back(std::move(d));
  return out;
}

}  // namespace cf::fold
