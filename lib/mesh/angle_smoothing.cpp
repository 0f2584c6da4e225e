#include "mesh/angle_smoothing.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include "mesh/plane_angle.h"

namespace cf::mesh {
namespace {

using Vec = Eigen::Vector2d;

double cross(const Vec& u, const Vec& w) { return u.x() * w.y() - u.y() * w.x(); }

double smallest_angle(const Vec& a, const Vec& b, const Vec& c) {
  return std::min({angle_at(a, b, c), angle_at(b, c, a), angle_at(c, a, b)});
}

// Per vertex, the ascending atan2 directions of its constrained edges.
std::vector<std::vector<double>> constrained_directions(const Triangulation& tri) {
  std::vector<std::vector<double>> dirs(tri.V.size());
  for (const auto& [a, b] : tri.edges) {
    const Vec d = tri.V[b] - tri.V[a];
    dirs[a].push_back(std::atan2(d.y(), d.x()));
    dirs[b].push_back(std::atan2(-d.y(), -d.x()));
  }
  for (auto& d : dirs) std::sort(d.begin(), d.end());
  return dirs;
}

// The local bound of triangle t: `bound`, or the sharpest wedge between
// consecutive directions of `dirs` one of its corners lies in.
double triangle_bound(const Triangulation& tri, const std::vector<std::vector<double>>& dirs,
                      const std::array<int, 3>& t, double bound) {
  for (int k = 0; k < 3; ++k) {
    const int v = t[k];
    if (dirs[v].size() < 2) continue;
    const Vec o = tri.V[v];
    const Vec mid = (tri.V[t[(k + 1) % 3]] - o).normalized() + (tri.V[t[(k + 2) % 3]] - o).normalized();
    bound = std::min(bound, wedge_holding(dirs[v], std::atan2(mid.y(), mid.x())));
  }
  return bound;
}

}  // namespace

int smooth_sharp_triangles(Triangulation& tri, const std::vector<char>& is_crease, double bound) {
  const std::vector<std::vector<double>> dirs = constrained_directions(tri);
  // Per triangle, the angle (radians) its smallest angle should keep.
  std::vector<double> bounds;
  for (const auto& t : tri.F) bounds.push_back(triangle_bound(tri, dirs, t, bound));
  using Key = std::pair<int, int>;
  auto key = [](int a, int b) { return a < b ? Key{a, b} : Key{b, a}; };
  std::set<Key> constrained_edges, crease_edges;
  std::vector<char> on_crease(tri.V.size(), 0);
  for (size_t e = 0; e < tri.edges.size(); ++e) {
    const auto [a, b] = tri.edges[e];
    constrained_edges.insert(key(a, b));
    if (is_crease[tri.edge_piece[e]]) crease_edges.insert(key(a, b)), on_crease[a] = on_crease[b] = 1;
  }
  // A triangle's shortfall against its local bound (radians, negative: short).
  auto margin = [&](const std::array<int, 3>& t, double t_bound) {
    return smallest_angle(tri.V[t[0]], tri.V[t[1]], tri.V[t[2]]) - t_bound * (1 - 1e-9);
  };
  auto bound_of = [&](const std::array<int, 3>& t) { return triangle_bound(tri, dirs, t, bound); };
  // A flip may not make a triangle on two creases, or one from a crease to
  // another (see refined_triangulation).
  auto crease_sides = [&](const std::array<int, 3>& t, int* opposite) {
    int n = 0;
    for (int k = 0; k < 3; ++k)
      if (crease_edges.count(key(t[k], t[(k + 1) % 3]))) ++n, *opposite = t[(k + 2) % 3];
    return n;
  };
  auto creases_allow = [&](const std::array<int, 3>& t) {
    int opposite = -1;
    const int n = crease_sides(t, &opposite);
    return n == 0 || (n == 1 && !on_crease[opposite]);
  };
  std::vector<std::vector<int>> star(tri.V.size());  // faces around each vertex
  for (size_t f = 0; f < tri.F.size(); ++f)
    for (int v : tri.F[f]) star[v].push_back(static_cast<int>(f));
  auto replace_in_star = [&](int v, int from, int to) {
    auto& st = star[v];
    if (from >= 0) st.erase(std::find(st.begin(), st.end(), from));
    if (to >= 0) st.push_back(to);
  };
  // Faces changed in this sweep (a vertex moved, a flip): the next sweep
  // looks again only around them.
  std::vector<char> changed(tri.F.size(), 1), changing(tri.F.size(), 0);
  // Flips a free side of a triangle short of its bound where the two
  // triangles it makes are better than the two it had (fewer short, or a
  // less short worst, neither worse). Returns how many.
  auto flip_pass = [&] {
    std::vector<char> touched(tri.F.size(), 0);
    int flips = 0;
    for (int f = 0; f < static_cast<int>(tri.F.size()); ++f) {
      for (int kf = 0; kf < 3 && !touched[f]; ++kf) {
        const double mf = margin(tri.F[f], bounds[f]);
        if (mf >= 0) break;
        const int a = tri.F[f][kf], b = tri.F[f][(kf + 1) % 3], c = tri.F[f][(kf + 2) % 3];
        if (constrained_edges.count(key(a, b))) continue;
        int g = -1, kg = -1;  // the face beyond, its corner at b
        for (int h : star[a])
          for (int k = 0; k < 3; ++k)
            if (h != f && tri.F[h][k] == b && tri.F[h][(k + 1) % 3] == a) g = h, kg = k;
        // Nor take apart a triangle kept whole in a sharp wedge between two creases.
        int unused = -1;
        if (g < 0 || touched[g] || crease_sides(tri.F[f], &unused) >= 2 || crease_sides(tri.F[g], &unused) >= 2)
          continue;
        const double mg = margin(tri.F[g], bounds[g]);
        const int d = tri.F[g][(kg + 2) % 3];
        const std::array<int, 3> t1 = {a, d, c}, t2 = {d, b, c};
        if (cross(tri.V[d] - tri.V[a], tri.V[c] - tri.V[a]) <= 0 ||
            cross(tri.V[b] - tri.V[d], tri.V[c] - tri.V[d]) <= 0)
          continue;
        if (!creases_allow(t1) || !creases_allow(t2)) continue;
        const double b1 = bound_of(t1), b2 = bound_of(t2), m1 = margin(t1, b1), m2 = margin(t2, b2);
        const int before = (mf < 0) + (mg < 0), after = (m1 < 0) + (m2 < 0);
        const double worst_before = std::min(mf, mg), worst_after = std::min(m1, m2);
        if (!((after < before && worst_after >= worst_before) || (after <= before && worst_after > worst_before)))
          continue;
        tri.F[f] = t1, tri.F[g] = t2, bounds[f] = b1, bounds[g] = b2;
        replace_in_star(b, f, -1), replace_in_star(d, -1, f), replace_in_star(a, g, -1), replace_in_star(c, -1, g);
        touched[f] = touched[g] = changing[f] = changing[g] = 1;
        ++flips;
      }
    }
    return flips;
  };
  // Per vertex, how it may move: freely (no constrained edge), along its
  // piece (inside one piece: two constrained edges from it, which stay in
  // line), or not at all.
  std::vector<int> n_constrained(tri.V.size(), 0), piece(tri.V.size(), -1);
  std::vector<Vec> along(tri.V.size(), Vec::Zero());
  std::vector<char> mixed(tri.V.size(), 0);
  for (size_t e = 0; e < tri.edges.size(); ++e)
    for (int k = 0; k < 2; ++k) {
      const int v = tri.edges[e][k];
      ++n_constrained[v];
      if (piece[v] >= 0 && piece[v] != tri.edge_piece[e]) mixed[v] = 1;
      piece[v] = tri.edge_piece[e];
      along[v] = (tri.V[tri.edges[e][1]] - tri.V[tri.edges[e][0]]).normalized();
    }
  auto movable = [&](int v) { return n_constrained[v] == 0 || (n_constrained[v] == 2 && !mixed[v]); };
  // The triangles around v with v at p: how many fall short of their local
  // bound, how far the worst does (radians, negative: short), and their
  // longest edge. Better: one of the first two better, neither worse, so
  // that no move makes the mesh's smallest angle smaller or adds a short
  // triangle; {max, -inf, ..} if a triangle turns over.
  struct Score {
    int short_of = 0;
    double worst = INFINITY;
    double longest = 0;
    bool better_than(const Score& o) const {
      return (short_of < o.short_of && worst >= o.worst) || (short_of <= o.short_of && worst > o.worst);
    }
  };
  auto score = [&](int v, const Vec& p) {
    Score sc;
    for (int f : star[v]) {
      Vec c[3];
      for (int k = 0; k < 3; ++k) c[k] = tri.F[f][k] == v ? p : tri.V[tri.F[f][k]];
      if (cross(c[1] - c[0], c[2] - c[0]) <= 0) return Score{std::numeric_limits<int>::max(), -INFINITY, INFINITY};
      const double m = smallest_angle(c[0], c[1], c[2]) - bounds[f] * (1 - 1e-9);
      sc.short_of += m < 0;
      sc.worst = std::min(sc.worst, m);
      for (int k = 0; k < 3; ++k) sc.longest = std::max(sc.longest, (c[k] - c[(k + 1) % 3]).norm());
    }
    return sc;
  };
  std::vector<char> moved(tri.V.size(), 0);
  for (int sweep = 0; sweep < 12; ++sweep) {
    // The free vertices of the triangles short of their bound, in order.
    std::vector<char> wanted(tri.V.size(), 0);
    for (size_t f = 0; f < tri.F.size(); ++f) {
      if (margin(tri.F[f], bounds[f]) >= 0) continue;
      for (int v : tri.F[f])
        if (movable(v)) wanted[v] = 1;
    }
    for (size_t v = 0; v < tri.V.size(); ++v) {
      bool near_change = false;
      for (int f : star[v]) near_change |= changed[f] != 0;
      if (!near_change) wanted[v] = 0;
    }
    bool any = false;
    for (size_t v = 0; v < tri.V.size(); ++v) {
      if (!wanted[v]) continue;
      const int iv = static_cast<int>(v);
      Vec best = tri.V[v];
      Score best_score = score(iv, best);
      const double longest0 = best_score.longest;
      if (best_score.short_of == 0) continue;
      double step = INFINITY;  // a quarter of the shortest edge around v
      for (int f : star[v])
        for (int k = 0; k < 3; ++k)
          if (tri.F[f][k] == iv)
            step = std::min({step, (tri.V[tri.F[f][(k + 1) % 3]] - best).norm(),
                             (tri.V[tri.F[f][(k + 2) % 3]] - best).norm()});
      step /= 4;
      // Pattern search: the best of eight neighbours (two, along a piece),
      // else a smaller step.
      const bool free = n_constrained[v] == 0;
      for (int it = 0; it < 40 && step > 1e-12 * (1 + best.norm()); ++it) {
        Vec next = best;
        Score next_score = best_score;
        for (int d = 0; d < (free ? 8 : 2); ++d) {
          const double t = d * std::numbers::pi / 4;
          const Vec p = best + step * (free ? Vec(std::cos(t), std::sin(t)) : (d == 0 ? 1.0 : -1.0) * along[v]);
          const Score sc = score(iv, p);
          if (sc.better_than(next_score) && sc.longest <= longest0) next = p, next_score = sc;
        }
        if (next_score.better_than(best_score))
          best = next, best_score = next_score;
        else
          step /= 2;
      }
      if (best != tri.V[v]) {
        tri.V[v] = best, moved[v] = 1, any = true;
        for (int f : star[v]) changing[f] = 1;
      }
    }
    any |= flip_pass() > 0;
    if (!any) break;
    changed.swap(changing);
    std::fill(changing.begin(), changing.end(), 0);
  }
  return static_cast<int>(std::count(moved.begin(), moved.end(), 1));
}

}  // namespace cf::mesh
