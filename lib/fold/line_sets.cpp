#include "fold/line_sets.h"

#include <cstddef>

#include "util/disjoint_sets.h"

namespace cf::fold {
namespace {

size_t root(DisjointSets& sets, size_t x) { return static_cast<size_t>(sets.find(static_cast<int>(x))); }

// Per mesh vertex: is it on an outer boundary loop, one with the sheet on its
// inside? The boundary edges are walked with the sheet on their left (p→q
// when the face is left of it, q→p else) and grouped into loops through
// shared vertices; a loop's signed area is positive when it encloses the
// sheet (outline), negative around a hole. A slit cut from the outline
// belongs to the outline's loop (its two sides cancel).
std::vector<bool> on_outer_outline(const FoldMesh& mesh, std::vector<bool>& on_hole) {
  const size_t nv = static_cast<size_t>(mesh.V.rows());
  DisjointSets loops(nv);
  std::vector<bool> boundary(nv, false);
  for (Eigen::Index e = 0; e < mesh.E.rows(); ++e) {
    if (mesh.role[static_cast<size_t>(e)] != EdgeRole::kBoundary) continue;
    const size_t p = static_cast<size_t>(mesh.E(e, 0)), q = static_cast<size_t>(mesh.E(e, 1));
    boundary[p] = boundary[q] = true;
    loops.unite(static_cast<int>(p), static_cast<int>(q));
  }
  std::vector<double> area(nv, 0.0);
  for (Eigen::Index e = 0; e < mesh.E.rows(); ++e) {
    if (mesh.role[static_cast<size_t>(e)] != EdgeRole::kBoundary) continue;
    Eigen::Index p = mesh.E(e, 0), q = mesh.E(e, 1);
    if (mesh.edge_faces(e, 0) < 0) std::swap(p, q);
    area[root(loops, static_cast<size_t>(p))] +=
        0.5 * (mesh.flat(p, 0) * mesh.flat(q, 1) - mesh.flat(q, 0) * mesh.flat(p, 1));
  }
  std::vector<bool> outer(nv, false);
  on_hole.assign(nv, false);
  for (size_t v = 0; v < nv; ++v) {
    if (!boundary[v]) continue;
    (area[root(loops, v)] < 0 ? on_hole : outer)[v] = true;
  }
  return outer;
}

}  // namespace

std::vector<int> linked_line_sets(const FoldMesh& mesh, const std::vector<CreaseLine>& lines) {
  const size_t nv = static_cast<size_t>(mesh.V.rows()), nl = lines.size();
  std::vector<bool> on_hole;
  const std::vector<bool> outer = on_outer_outline(mesh, on_hole);
  // Nodes: the mesh vertices, then one per line.
  DisjointSets sets(nv + nl);
  for (Eigen::Index e = 0; e < mesh.E.rows(); ++e) {
    const EdgeRole role = mesh.role[static_cast<size_t>(e)];
    const size_t p = static_cast<size_t>(mesh.E(e, 0)), q = static_cast<size_t>(mesh.E(e, 1));
    // A hole's outline is one vertex.
    if (role == EdgeRole::kBoundary && on_hole[p] && on_hole[q])
      sets.unite(static_cast<int>(p), static_cast<int>(q));
  }
  const std::vector<int> line_of = line_of_edges(mesh, lines);
  for (Eigen::Index e = 0; e < mesh.E.rows(); ++e) {
    const EdgeRole role = mesh.role[static_cast<size_t>(e)];
    if (role != EdgeRole::kDriven && role != EdgeRole::kFreeHinge) continue;
    const int l = line_of[static_cast<size_t>(e)];
    const size_t p = static_cast<size_t>(mesh.E(e, 0)), q = static_cast<size_t>(mesh.E(e, 1));
    if (l >= 0) {
      // A line's edges are one node, so its own ends on the outline link it to nothing.
      for (const size_t v : {p, q})
        if (!outer[v]) sets.unite(static_cast<int>(v), static_cast<int>(nv) + l);
    } else if (!outer[p] && !outer[q]) {
      sets.unite(static_cast<int>(p), static_cast<int>(q));  // a U crease links what meets at its two ends
    }
  }
  std::vector<int> set_of(nl, -1), number(nv + nl, -1);
  int next = 0;
  for (size_t l = 0; l < nl; ++l) {
    int& n = number[root(sets, nv + l)];
    if (n < 0) n = next++;
    set_of[l] = n;
  }
  return set_of;
}

}  // namespace cf::fold
