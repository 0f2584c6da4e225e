#include "io/triangle_mesh_check.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <initializer_list>
#include <tuple>
#include <vector>

#include "util/disjoint_sets.h"
#include "util/error.h"

namespace cf::io {
namespace {

std::string vertex_list(std::initializer_list<int> vs) {
  std::string s;
  for (int v : vs) s += (s.empty() ? "" : ", ") + std::to_string(v);
  return s;
}

}  // namespace

void check_triangle_mesh(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const std::string& name) {
  const int nv = static_cast<int>(V.rows());
  const int nf = static_cast<int>(F.rows());
  if (nf == 0) throw Error(name, "mesh has no faces");
  for (int v = 0; v < nv; ++v)
    if (!V.row(v).allFinite()) throw Error(name, "coordinate is not finite", "vertex " + std::to_string(v));

  for (int f = 0; f < nf; ++f) {
    const std::string where = "face " + std::to_string(f);
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= nv)
        throw Error(
            name,
            "vertex index " + std::to_string(F(f, k)) + " out of range (" + std::to_string(nv) + " vertices)",
            where);
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    if (a == b || b == c || a == c)
      throw Error(name, "degenerate face: repeated vertex (" + vertex_list({a, b, c}) + ")", where);
    const Eigen::Vector3d pa = V.row(a), pb = V.row(b), pc = V.row(c);
    const double longest = std::max({(pb - pa).squaredNorm(), (pc - pb).squaredNorm(), (pa - pc).squaredNorm()});
    // Twice the area against the longest edge squared: the sine of the
    // largest angle's supplement, scale-free; 1e-12 is collinear to rounding.
    if (!((pb - pa).cross(pc - pa).norm() > 1e-12 * longest))
      throw Error(name, "degenerate face: zero area (" + vertex_list({a, b, c}) + ")", where);
  }

  // Edges: sort the half-edges by their undirected key; a group of more than
  // two is a non-manifold edge, two running the same way a flipped face.
  struct HalfEdge {
    int lo, hi, from, face;
  };
  std::vector<HalfEdge> hes;
  hes.reserve(3 * static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      hes.push_back({std::min(a, b), std::max(a, b), a, f});
    }
  std::sort(hes.begin(), hes.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return std::tie(x.lo, x.hi, x.face) < std::tie(y.lo, y.hi, y.face);
  });
  for (size_t i = 0; i < hes.size();) {
    size_t j = i;
    while (j < hes.size() && hes[j].lo == hes[i].lo && hes[j].hi == hes[i].hi) ++j;
    const std::string edge = "edge " + std::to_string(hes[i].lo) + "-" + std::to_string(hes[i].hi);
    if (j - i > 2)
      throw Error(name, "non-manifold edge in " + std::to_string(j - i) + " faces",
                  edge + ", faces " + vertex_list({hes[i].face, hes[i + 1].face, hes[i + 2].face}));
    if (j - i == 2 && hes[i].from == hes[i + 1].from)
      throw Error(name, "inconsistently oriented faces",
                  edge + ", faces " + vertex_list({hes[i].face, hes[i + 1].face}));
    i = j;
  }

  // Vertices: the faces around a vertex must form one fan, i.e. their edges
  // opposite the vertex (the link) must be connected.
  std::vector<std::vector<std::array<int, 2>>> link(nv);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) link[F(f, k)].push_back({F(f, (k + 1) % 3), F(f, (k + 2) % 3)});
  std::vector<int> local;
  for (int v = 0; v < nv; ++v) {
    if (link[v].size() < 2) continue;
    local.clear();
    for (const auto& e : link[v]) local.insert(local.end(), e.begin(), e.end());
    std::sort(local.begin(), local.end());
    local.erase(std::unique(local.begin(), local.end()), local.end());
    auto id = [&](int u) {
      return static_cast<int>(std::lower_bound(local.begin(), local.end(), u) - local.begin());
    };
    DisjointSets sets(local.size());
    for (const auto& e : link[v]) sets.unite(id(e[0]), id(e[1]));
    for (size_t u = 1; u < local.size(); ++u)
      if (sets.find(static_cast<int>(u)) != 0)
        throw Error(name, "non-manifold vertex (faces around it form more than one fan)",
                    "vertex " + std::to_string(v));
  }
}

}  // namespace cf::io
