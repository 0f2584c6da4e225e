#include "mesh_invariants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <numeric>
#include <set>
#include <unordered_map>

namespace cf::mesh::testing {
namespace {

using pattern::LineKind;
using Vec = Eigen::Vector2d;

// Uniform grid of boxes for "what is near this point".
class BoxGrid {
 public:
  BoxGrid(double cell) : m_cell(cell) {}
  void add(Vec lo, Vec hi, int item) {
    for (long long x = c(lo.x()); x <= c(hi.x()); ++x)
      for (long long y = c(lo.y()); y <= c(hi.y()); ++y) m_cells[k(x, y)].push_back(item);
  }
  template <typename F>
  void near(Vec p, double r, F f) const {
    for (long long x = c(p.x() - r); x <= c(p.x() + r); ++x)
      for (long long y = c(p.y() - r); y <= c(p.y() + r); ++y)
        if (auto it = m_cells.find(k(x, y)); it != m_cells.end())
          for (int i : it->second) f(i);
  }

 private:
  long long c(double v) const { return static_cast<long long>(std::floor(v / m_cell)); }
  static long long k(long long x, long long y) { return x * 1000003LL + y; }
  double m_cell;
  std::unordered_map<long long, std::vector<int>> m_cells;
};

double segment_distance(Vec p, Vec a, Vec b) {
  const Vec d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

double cross(Vec a, Vec b) { return a.x() * b.y() - a.y() * b.x(); }

bool is_crease(char a) { return a == 'M' || a == 'V' || a == 'U'; }

}  // namespace

void expect_mesh_invariants(const pattern::CreasePattern& pat, const MeshOptions& options, const CreaseMesh& mesh,
                            const std::string& name) {
  SCOPED_TRACE(name);
  const auto& V = mesh.V;
  const auto& F = mesh.F;
  const auto& E = mesh.E;
  const int nv = static_cast<int>(V.rows()), nf = static_cast<int>(F.rows()), ne = static_cast<int>(E.rows());
  ASSERT_GT(nf, 0);
  ASSERT_EQ(static_cast<int>(mesh.assignment.size()), ne);
  ASSERT_EQ(mesh.fold_angle.size(), ne);
  ASSERT_EQ(static_cast<int>(mesh.edge_source.size()), ne);
  const MeshSummary& s = mesh.summary;
  EXPECT_EQ(s.vertices, nv);
  EXPECT_EQ(s.triangles, nf);
  auto P = [&](int v) { return Vec(V(v, 0), V(v, 1)); };

  // Triangles: valid indices, counter-clockwise, non-degenerate.
  int bad_orientation = 0;
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(F(f, k) >= 0 && F(f, k) < nv);
    if (!(cross(P(F(f, 1)) - P(F(f, 0)), P(F(f, 2)) - P(F(f, 0))) > 0)) ++bad_orientation;
  }
  EXPECT_EQ(bad_orientation, 0) << "triangles not counter-clockwise";

  // Edges: each side of each triangle is exactly one listed edge; one face on
  // the boundary and along cuts, two elsewhere.
  std::map<std::pair<int, int>, int> edge_index;
  for (int e = 0; e < ne; ++e) {
    const auto key = std::minmax(E(e, 0), E(e, 1));
    EXPECT_TRUE(edge_index.emplace(key, e).second) << "edge listed twice: " << key.first << "-" << key.second;
  }
  std::vector<int> faces_of_edge(ne, 0);
  std::vector<std::array<int, 3>> face_edges(nf);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      auto it = edge_index.find(std::minmax(F(f, k), F(f, (k + 1) % 3)));
      ASSERT_NE(it, edge_index.end()) << "triangle side missing from edges_vertices";
      ++faces_of_edge[it->second];
      face_edges[f][k] = it->second;
    }
  int wrong_boundary = 0, non_manifold_edges = 0;
  for (int e = 0; e < ne; ++e) {
    const char a = mesh.assignment[e];
    if (faces_of_edge[e] < 1 || faces_of_edge[e] > 2)
      ++non_manifold_edges;
    else if ((faces_of_edge[e] == 1) != (a == 'B' || a == 'C'))
      ++wrong_boundary;
    if (!is_crease(a)) {
      EXPECT_EQ(mesh.fold_angle(e), 0) << "edge " << e << " " << a;
    }
    if (mesh.edge_source[e] < 0) {
      EXPECT_EQ(a, 'F') << "edge " << e << " has no source";
    }
  }
  EXPECT_EQ(non_manifold_edges, 0);
  EXPECT_EQ(wrong_boundary, 0) << "edges with one face must be B or C, and only those";

  // Vertices: one fan each (cuts opened, no pinches), and Euler's formula for
  // a planar surface: V - E + F = 2 * components - boundary loops.
  std::vector<std::vector<int>> vf(nv);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) vf[F(f, k)].push_back(f);
  int multi_fan = 0, unused = 0;
  for (int v = 0; v < nv; ++v) {
    if (vf[v].empty()) {
      ++unused;
      continue;
    }
    std::map<int, std::vector<int>> by_edge;
    for (int i = 0; i < static_cast<int>(vf[v].size()); ++i)
      for (int e : face_edges[vf[v][i]])
        if (E(e, 0) == v || E(e, 1) == v) by_edge[e].push_back(i);
    std::vector<int> comp(vf[v].size());
    std::iota(comp.begin(), comp.end(), 0);
    std::function<int(int)> find = [&](int i) { return comp[i] == i ? i : comp[i] = find(comp[i]); };
    for (auto& [e, l] : by_edge)
      if (l.size() == 2) comp[find(l[0])] = find(l[1]);
    std::set<int> roots;
    for (size_t i = 0; i < comp.size(); ++i) roots.insert(find(static_cast<int>(i)));
    if (roots.size() != 1) ++multi_fan;
  }
  EXPECT_EQ(unused, 0) << "vertices in no triangle";
  EXPECT_EQ(multi_fan, 0) << "vertices where separate fans meet";
  {
    std::vector<int> comp(nf);
    std::iota(comp.begin(), comp.end(), 0);
    std::function<int(int)> find = [&](int i) { return comp[i] == i ? i : comp[i] = find(comp[i]); };
    std::vector<int> first_face(ne, -1);
    for (int f = 0; f < nf; ++f)
      for (int e : face_edges[f]) {
        if (first_face[e] < 0)
          first_face[e] = f;
        else
          comp[find(f)] = find(first_face[e]);
      }
    std::set<int> roots;
    for (int f = 0; f < nf; ++f) roots.insert(find(f));
    // Boundary loops = cycle rank of the boundary graph (vertex-manifold).
    std::map<int, int> bcomp;
    std::function<int(int)> bfind = [&](int i) {
      auto it = bcomp.find(i);
      if (it == bcomp.end()) return bcomp[i] = i;
      return it->second == i ? i : it->second = bfind(it->second);
    };
    int bedges = 0;
    for (int e = 0; e < ne; ++e)
      if (faces_of_edge[e] == 1) {
        ++bedges;
        int a = bfind(E(e, 0)), b = bfind(E(e, 1));
        if (a != b) bcomp[a] = b;
      }
    std::set<int> broots;
    for (auto& [v, r] : bcomp) broots.insert(bfind(v));
    const int loops = bedges - static_cast<int>(bcomp.size()) + static_cast<int>(broots.size());
    EXPECT_EQ(nv - ne + nf, 2 * static_cast<int>(roots.size()) - loops) << "Euler characteristic";
  }

  // No triangle on two creases (the folder couples faces across each crease),
  // except one filling the wedge between two creases that meet at less than
  // twice the angle bound, where a split would cut the drawing's angle.
  int two_crease = 0, sharp_wedges = 0;
  std::vector<char> wedge(nf, 0);
  for (int f = 0; f < nf; ++f) {
    int n = 0, free = 0;
    for (int k = 0; k < 3; ++k)
      if (is_crease(mesh.assignment[face_edges[f][k]]))
        ++n;
      else
        free = k;
    // Side k runs from corner k to k + 1: the apex is opposite the free side.
    if (n == 2 && corner_angle_deg(mesh, f, (free + 2) % 3) < 2 * s.min_angle_deg)
      ++sharp_wedges, wedge[f] = 1;
    else if (n >= 2)
      ++two_crease;
  }
  EXPECT_EQ(two_crease, 0) << "triangles with two or more crease edges";
  EXPECT_EQ(sharp_wedges, s.sharp_wedges);
  // Nor one from a crease to another crease (free_strips): each strip between
  // creases keeps triangles off the crease units.
  if (options.free_strips) {
    std::vector<char> on_crease(nv, 0);
    for (int e = 0; e < ne; ++e)
      if (is_crease(mesh.assignment[e])) on_crease[E(e, 0)] = on_crease[E(e, 1)] = 1;
    int spanning = 0;
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k)
        if (!wedge[f] && is_crease(mesh.assignment[face_edges[f][k]]) && on_crease[F(f, (k + 2) % 3)]) ++spanning;
    EXPECT_EQ(spanning, 0) << "triangles from one crease to another";
  }

  // Angles: no triangle under the bound, except where no Delaunay refiner can
  // keep it: near an input vertex at which two drawn lines (edges with a
  // source) meet at less than 60°. CGAL protects such vertices with
  // concentric shells of split points (its "clusters") and leaves the
  // triangles between the shells as they come. Also exempt: triangles around the vertices that split triangles
  // lying on two creases, inserted after refinement.
  const std::vector<double> drawn_angle = sharpest_drawn_angle_at(mesh);
  std::vector<char> sharp(nv, 0), near_sharp(nv, 0);
  for (int v = 0; v < nv; ++v) sharp[v] = drawn_angle[v] < 60 - 1e-9 * 180 / std::numbers::pi;
  // "Near": within twice the longest drawn edge at the sharp vertex, the
  // reach of its shells.
  {
    std::vector<double> reach(nv, 0);
    for (int e = 0; e < ne; ++e)
      if (mesh.edge_source[e] >= 0)
        for (int k = 0; k < 2; ++k)
          reach[E(e, k)] = std::max(reach[E(e, k)], 2 * (P(E(e, 0)) - P(E(e, 1))).norm());
    BoxGrid vertices(std::max(s.max_edge_mm, 1e-9));
    for (int v = 0; v < nv; ++v) vertices.add(P(v), P(v), v);
    for (int v = 0; v < nv; ++v)
      if (sharp[v])
        vertices.near(P(v), reach[v], [&](int w) {
          if ((P(w) - P(v)).norm() <= reach[v]) near_sharp[w] = 1;
        });
  }
  EXPECT_EQ(static_cast<int>(mesh.crease_split_vertices.size()), s.crease_pair_splits + s.strip_splits);
  for (int v : mesh.crease_split_vertices) near_sharp[v] = 1;
  int below = 0, exempt = 0;
  double worst_below = 180;
  std::string worst_where;
  for (int f = 0; f < nf; ++f) {
    const double m = smallest_angle_deg(mesh, f);
    if (m >= s.min_angle_deg - 1e-6) continue;
    if (near_sharp[F(f, 0)] || near_sharp[F(f, 1)] || near_sharp[F(f, 2)])
      ++exempt;
    else {
      ++below;
      if (m < worst_below) {
        worst_below = m;
        worst_where = "at (" + std::to_string(V(F(f, 0), 0)) + ", " + std::to_string(V(F(f, 0), 1)) + ")";
      }
    }
  }
  EXPECT_EQ(below, 0) << "triangles under the " << s.min_angle_deg
                      << "° bound away from sharp input angles and crease splits (" << exempt
                      << " next to them); worst " << worst_below << "° " << worst_where;
  // Edge lengths: refinement bounds every edge.
  // (Not the edges from the vertices splitting triangles on two creases,
  // inserted after refinement: one reaches across the old triangle's
  // Delaunay cavity, which may be up to 2/√3 of the bound wide.)
  std::vector<char> split_vertex(nv, 0);
  for (int v : mesh.crease_split_vertices) split_vertex[v] = 1;
  double longest = 0;
  for (int e = 0; e < ne; ++e)
    if (!split_vertex[E(e, 0)] && !split_vertex[E(e, 1)])
      longest = std::max(longest, (P(E(e, 0)) - P(E(e, 1))).norm());
  EXPECT_LE(longest, s.max_edge_mm * (1 + 1e-9));

  // Every drawn line is a chain of mesh edges with its assignment and angle:
  // points along each of its segments lie on an edge from that line (or from
  // a line drawn over it), unless they are outside the sheet.
  // Within the snap tolerance: how far a dangling end may have moved.
  const double tol = s.snap_tolerance_mm * 1.01 + 1e-9 * std::max(1.0, V.cwiseAbs().maxCoeff());
  const double cell = std::max(s.max_edge_mm, 4 * tol);
  BoxGrid edges(cell), faces(cell), lines(cell);
  for (int e = 0; e < ne; ++e)
    if (mesh.edge_source[e] >= 0) edges.add(P(E(e, 0)).cwiseMin(P(E(e, 1))), P(E(e, 0)).cwiseMax(P(E(e, 1))), e);
  for (int f = 0; f < nf; ++f) {
    const Vec a = P(F(f, 0)), b = P(F(f, 1)), c = P(F(f, 2));
    faces.add(a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c), f);
  }
  struct Seg {
    Vec a, b;
    int line;
  };
  std::vector<Seg> segs;
  for (size_t l = 0; l < pat.lines.size(); ++l) {
    const auto& pts = pat.lines[l].points;
    for (size_t i = 0; i + 1 < pts.size(); ++i) segs.push_back({pts[i], pts[i + 1], static_cast<int>(l)});
    if (pat.lines[l].closed && pts.size() > 2) segs.push_back({pts.back(), pts.front(), static_cast<int>(l)});
  }
  for (size_t i = 0; i < segs.size(); ++i)
    lines.add(segs[i].a.cwiseMin(segs[i].b), segs[i].a.cwiseMax(segs[i].b), static_cast<int>(i));
  auto inside_sheet = [&](Vec p) {
    bool in = false;
    faces.near(p, 0, [&](int f) {
      const Vec a = P(F(f, 0)), b = P(F(f, 1)), c = P(F(f, 2));
      if (cross(b - a, p - a) > 0 && cross(c - b, p - b) > 0 && cross(a - c, p - c) > 0) in = true;
    });
    return in;
  };
  auto line_passes = [&](int line, Vec p) {
    bool yes = false;
    lines.near(p, tol, [&](int i) {
      if (segs[i].line == line && segment_distance(p, segs[i].a, segs[i].b) <= tol) yes = true;
    });
    return yes;
  };
  int uncovered = 0, wrong_kind = 0, wrong_angle = 0, samples = 0;
  std::string first_problem;
  for (const auto& sg : segs) {
    const double len = (sg.b - sg.a).norm();
    if (len < 4 * tol) continue;  // within the snap tolerance, snapping may move it whole
    const int n = static_cast<int>(std::clamp(len / (4 * tol), 1.0, 6.0));
    for (int i = 0; i < n; ++i) {
      const Vec p = sg.a + (i + 0.5) / n * (sg.b - sg.a);
      ++samples;
      int best = -1;
      double best_d = INFINITY;
      edges.near(p, tol, [&](int e) {
        const double d = segment_distance(p, P(E(e, 0)), P(E(e, 1)));
        // Prefer an edge of this very line among equally near ones.
        if (d < best_d - 1e-12 || (d <= best_d + 1e-12 && mesh.edge_source[e] == sg.line)) best = e, best_d = d;
      });
      if (best < 0 || best_d > tol) {
        if (inside_sheet(p)) {
          ++uncovered;
          if (first_problem.empty()) first_problem = "uncovered point on " + pat.lines[sg.line].source;
        }
        continue;
      }
      const int src = mesh.edge_source[best];
      if (src != sg.line && !line_passes(src, p)) {
        ++wrong_kind;
        if (first_problem.empty())
          first_problem = "edge from " + mesh.sources[src] + " on " + pat.lines[sg.line].source;
        continue;
      }
      const auto& line = pat.lines[src];
      const char a = mesh.assignment[best];
      char expected = static_cast<char>(line.kind);
      if (faces_of_edge[best] == 1 && expected != 'C') expected = 'B';
      if (faces_of_edge[best] == 2 && expected == 'B') expected = 'F';
      if (a != expected) {
        ++wrong_kind;
        if (first_problem.empty()) first_problem = std::string("edge ") + a + " on " + line.source;
      } else if (is_crease(a) && mesh.fold_angle(best) != line.fold_angle_deg) {
        ++wrong_angle;
      }
    }
  }
  EXPECT_EQ(uncovered, 0) << "of " << samples << " samples; " << first_problem;
  EXPECT_EQ(wrong_kind, 0) << "of " << samples << " samples; " << first_problem;
  EXPECT_EQ(wrong_angle, 0) << "of " << samples << " samples";

  // Total mountain and valley length: the mesh edges drawn from mountain
  // (valley) lines add up to the lines' length, within 0.5%. Those on the
  // sheet's outline (no boundary drawn) count, though they are B now.
  for (LineKind k : {LineKind::Mountain, LineKind::Valley}) {
    double got = 0;
    for (int e = 0; e < ne; ++e)
      if (mesh.edge_source[e] >= 0 && pat.lines[mesh.edge_source[e]].kind == k)
        got += (P(E(e, 0)) - P(E(e, 1))).norm();
    const double src = pat.length(k);
    EXPECT_NEAR(got, src, 0.005 * src + 1e-9) << "length of edges from " << static_cast<char>(k) << " lines";
    EXPECT_LE(s.of(k).length_mm, got + 1e-9);
  }
}

namespace {

Vec point(const CreaseMesh& mesh, int v) { return Vec(mesh.V(v, 0), mesh.V(v, 1)); }

// Per vertex, the ascending atan2 directions of its drawn edges (those with
// a source) and, with `rim`, of the sheet's rim (edges of one face).
std::vector<std::vector<double>> drawn_directions(const CreaseMesh& mesh, bool rim) {
  std::map<std::pair<int, int>, int> faces_of;
  if (rim)
    for (int f = 0; f < mesh.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) ++faces_of[std::minmax(mesh.F(f, k), mesh.F(f, (k + 1) % 3))];
  std::vector<std::vector<double>> dirs(mesh.V.rows());
  for (int e = 0; e < mesh.E.rows(); ++e) {
    const int a = mesh.E(e, 0), b = mesh.E(e, 1);
    if (mesh.edge_source[e] < 0 && !(rim && faces_of[std::minmax(a, b)] == 1)) continue;
    const Vec d = point(mesh, b) - point(mesh, a);
    dirs[a].push_back(std::atan2(d.y(), d.x()));
    dirs[b].push_back(std::atan2(-d.y(), -d.x()));
  }
  for (auto& d : dirs) std::sort(d.begin(), d.end());
  return dirs;
}

}  // namespace

double corner_angle_deg(const CreaseMesh& mesh, int f, int k) {
  const Vec o = point(mesh, mesh.F(f, k));
  const Vec u = point(mesh, mesh.F(f, (k + 1) % 3)) - o, w = point(mesh, mesh.F(f, (k + 2) % 3)) - o;
  return std::atan2(std::abs(cross(u, w)), u.dot(w)) * 180 / std::numbers::pi;
}

double smallest_angle_deg(const CreaseMesh& mesh, int f) {
  return std::min({corner_angle_deg(mesh, f, 0), corner_angle_deg(mesh, f, 1), corner_angle_deg(mesh, f, 2)});
}

std::vector<double> sharpest_drawn_angle_at(const CreaseMesh& mesh) {
  const std::vector<std::vector<double>> dirs = drawn_directions(mesh, false);
  std::vector<double> sharpest(dirs.size(), 180);
  for (size_t v = 0; v < dirs.size(); ++v) {
    const auto& d = dirs[v];
    if (d.size() < 2) continue;
    for (size_t i = 0; i < d.size(); ++i) {
      const double gap = (i + 1 < d.size() ? d[i + 1] : d[0] + 2 * std::numbers::pi) - d[i];
      sharpest[v] = std::min(sharpest[v], gap * 180 / std::numbers::pi);
    }
  }
  return sharpest;
}

double sharpest_input_angle(const CreaseMesh& mesh) {
  const std::vector<double> at = sharpest_drawn_angle_at(mesh);
  return at.empty() ? 180 : *std::min_element(at.begin(), at.end());
}

LocalAngleCheck local_angle_check(const CreaseMesh& mesh, double bound_deg) {
  const auto& V = mesh.V;
  const auto& F = mesh.F;
  // Drawn edges and the sheet's rim, as directions at each end.
  const std::vector<std::vector<double>> dirs = drawn_directions(mesh, true);
  // The angle (degrees) of the wedge at v holding direction t.
  auto wedge = [&](int v, double t) {
    const auto& d = dirs[v];
    if (d.size() < 2) return 360.0;
    size_t i = 0;
    while (i < d.size() && d[i] <= t) ++i;
    const double gap = i == 0 || i == d.size() ? d.front() + 2 * std::numbers::pi - d.back() : d[i] - d[i - 1];
    return gap * 180 / std::numbers::pi;
  };
  const std::set<int> split(mesh.crease_split_vertices.begin(), mesh.crease_split_vertices.end());
  LocalAngleCheck out;
  for (int f = 0; f < F.rows(); ++f) {
    const double smallest = smallest_angle_deg(mesh, f);
    double bound = bound_deg;
    for (int k = 0; k < 3; ++k) {
      const int v = F(f, k);
      const Vec mid = (point(mesh, F(f, (k + 1) % 3)) - point(mesh, v)).normalized() +
                      (point(mesh, F(f, (k + 2) % 3)) - point(mesh, v)).normalized();
      bound = std::min(bound, wedge(v, std::atan2(mid.y(), mid.x())));
    }
    if (smallest >= bound - 1e-6) continue;
    if (split.count(F(f, 0)) || split.count(F(f, 1)) || split.count(F(f, 2))) {
      ++out.violations_at_splits;
      continue;
    }
    ++out.violations;
    if (smallest < out.worst) {
      out.worst = smallest, out.worst_bound = bound;
      out.worst_where = "at (" + std::to_string(V(F(f, 0), 0)) + ", " + std::to_string(V(F(f, 0), 1)) + ")";
    }
  }
  return out;
}

}  // namespace cf::mesh::testing
