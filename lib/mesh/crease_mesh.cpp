#include "mesh/crease_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <numeric>

#include "io/json.h"
#include "mesh/angle_smoothing.h"
#include "mesh/mesh_size.h"
#include "mesh/plane_angle.h"
#include "mesh/segment_soup.h"
#include "mesh/sheet_triangulation.h"
#include "mesh/short_ends.h"
#include "util/check.h"
#include "util/error.h"
#include "util/number_format.h"
#include "util/resource_limit.h"
#include "util/text.h"

namespace cf::mesh {
namespace {

// Triangles one mesh may have: a 10^7-triangle mesh takes minutes to refine
// and gigabytes to fold; more is a mistyped max edge.
constexpr ResourceLimit kMaxTriangles{"CF_MAX_TRIANGLES", 1e7};

using pattern::LineKind;

int kind_slot(LineKind k) { return static_cast<int>(pattern::kLineKindLetters.find(static_cast<char>(k))); }

// What a piece of the arrangement becomes in the mesh.
struct PieceRole {
  LineKind kind = LineKind::Facet;
  double angle = 0;
  int line = -1;  // the pattern line it is attributed to
};

// Several lines may run along one piece (duplicated strokes, a crease drawn
// on the boundary). On the outline it is boundary; inside, a cut wins (the
// sheet is split whatever else is drawn there), then the driven creases, then
// undriven ones, then facet lines; the first drawn breaks ties.
PieceRole piece_role(const pattern::CreasePattern& pat, const std::vector<int>& lines, PieceSide side) {
  auto rank = [](LineKind k) {
    switch (k) {
      case LineKind::Cut:
        return 0;
      case LineKind::Mountain:
      case LineKind::Valley:
        return 1;
      case LineKind::Unassigned:
        return 2;
      case LineKind::Facet:
        return 3;
      case LineKind::Boundary:
        return 4;
    }
    return 5;
  };
  PieceRole r;
  if (side == PieceSide::Outline) {
    // Boundary edges, but attributed to a crease drawn along the outline when
    // there is one (the first drawn), so that its drawn length stays in the
    // mesh (curvefold:edges_source) though it folds nothing there.
    r.kind = LineKind::Boundary;
    r.line = lines.front();
    bool crease = false;
    for (int l : lines) {
      const LineKind k = pat.lines[l].kind;
      if (pattern::is_crease(k) && !crease) {
        r.line = l, crease = true;
      } else if (!crease && k == LineKind::Boundary && pat.lines[r.line].kind != LineKind::Boundary) {
        r.line = l;
      }
    }
    return r;
  }
  int best = lines.front();
  for (int l : lines)
    if (rank(pat.lines[l].kind) < rank(pat.lines[best].kind)) best = l;
  r.line = best;
  r.kind = pat.lines[best].kind;
  // A boundary stroke inside the sheet encloses nothing; it stays a line of the mesh.
  if (r.kind == LineKind::Boundary) r.kind = LineKind::Facet;
  if (r.kind == LineKind::Mountain || r.kind == LineKind::Valley || r.kind == LineKind::Unassigned)
    r.angle = pat.lines[best].fold_angle_deg;
  return r;
}

double triangle_min_angle_deg(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return std::min({angle_at(a, b, c), angle_at(b, c, a), angle_at(c, a, b)}) * 180 / std::numbers::pi;
}

// The diagonal of the pattern's bounding box (mm); refuses empty, non-finite
// and zero-area patterns.
double checked_diagonal(const pattern::CreasePattern& pat) {
  if (pat.lines.empty()) throw Error(pat.file, "no lines to mesh");
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  for (const auto& l : pat.lines)
    for (const auto& p : l.points) {
      if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
        throw Error(pat.file, "coordinate is not finite", l.source);
      lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    }
  const double diagonal = (hi - lo).norm();
  if (!(diagonal > 0)) throw Error(pat.file, "the pattern has zero area (all its points coincide)");
  return diagonal;
}

// Per line kind (kind_slot), the sum of moved_mm over the cleanings of
// `kind` (mm): how far gathering moved its lines' ends in all (moving an
// end by d changes a line's length by at most d), or the length the chords
// replacing curls took.
std::array<double, 6> moved_by_kind(const pattern::CreasePattern& pat, const std::vector<Cleaning>& all,
                                    Cleaning::Kind kind) {
  std::array<double, 6> moved{};
  for (const auto& c : all)
    if (c.kind == kind && c.line >= 0) moved[kind_slot(pat.lines[c.line].kind)] += c.moved_mm;
  return moved;
}

// " (ends moved: M 0.0812 mm, V 0.0903 mm)" (`head` "ends moved"): the
// figures by kind, rounded up to 0.1 µm so that a check reading them as a
// bound never gets less.
std::string moves_by_kind(const char* head, const std::array<double, 6>& moved) {
  std::string out;
  for (size_t k = 0; k < moved.size(); ++k) {
    if (moved[k] <= 0) continue;
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s%s%c %.4f mm", out.empty() ? " (" : ", ", out.empty() ? head : "",
                  pattern::kLineKindLetters[k], std::ceil(moved[k] * 1e4) / 1e4);
    out += buf;
  }
  return out.empty() ? out : out + ")";
}

// One line per kind of repair: how many, and which lines moved onto which;
// for gathering also how far it moved the ends of each kind (`moved`), for
// curls the length their chords took (`curled`) and how far the ends they
// carried moved (`carried`; all from moved_by_kind).
std::vector<std::string> cleaning_report(const pattern::CreasePattern& pat, const std::vector<Cleaning>& all,
                                         const std::array<double, 6>& moved, const std::array<double, 6>& curled,
                                         const std::array<double, 6>& carried) {
  const std::pair<Cleaning::Kind, const char*> kinds[] = {
      {Cleaning::Kind::Merged, "near-coincident point(s) merged"},
      {Cleaning::Kind::Routed, "line(s) routed through a point they missed by a hair"},
      {Cleaning::Kind::Snapped, "dangling end(s) snapped onto the line they stopped short of"},
      {Cleaning::Kind::Overshot, "dangling end(s) run a hair past a line, moved back onto it"},
      {Cleaning::Kind::Alongside, "point(s) of a line running alongside another (near-tangent) moved onto it"},
      {Cleaning::Kind::Joined, "junction(s) a hair from another joined to it"},
      {Cleaning::Kind::Touching,
       "point(s) of a curve touching a line tangentially moved onto the chord to where it touches"},
      {Cleaning::Kind::Stub, "stub(s) a hair past a junction folded onto it"},
      {Cleaning::Kind::Gathered, "line end(s) of a vertex drawn as scattered points gathered onto one"},
      {Cleaning::Kind::Cusp,
       "point(s) of a line leaving a vertex less than 4 degrees from another (a near-tangent meeting) moved onto "
       "the chord that opens the wedge"},
      {Cleaning::Kind::CuspEnd,
       "point(s) of a line ending on another less than 4 degrees from it (a near-tangent meeting) moved onto the "
       "chord that opens the wedge"},
      {Cleaning::Kind::Curl,
       "curl(s) of a curve ending on a junction (turning by more than --clean-curls within the snap distance) "
       "replaced by a chord"},
      {Cleaning::Kind::CurlEnd, "line end(s) on a curl's points moved onto its junction with the chord"},
      {Cleaning::Kind::Flattened,
       "point(s) the curve flattening made moved along their chords to meet a line end landing beside them"}};
  std::vector<std::string> out;
  for (const auto& [kind, what] : kinds) {
    int n = 0;
    std::vector<std::string> pairs;
    for (const auto& c : all) {
      if (c.kind != kind) continue;
      ++n;
      std::string p = c.line >= 0 ? pat.lines[c.line].source : "?";
      if (c.onto >= 0) p += " onto " + (c.onto == c.line ? std::string("itself") : pat.lines[c.onto].source);
      if (std::find(pairs.begin(), pairs.end(), p) == pairs.end()) pairs.push_back(p);
    }
    const std::string how_far = kind == Cleaning::Kind::Gathered  ? moves_by_kind("ends moved: ", moved)
                                : kind == Cleaning::Kind::Curl    ? moves_by_kind("length taken: ", curled)
                                : kind == Cleaning::Kind::CurlEnd ? moves_by_kind("ends moved: ", carried)
                                                                  : "";
    // The widest gap a snap or a routing closed: one a designer cannot see
    // (Inkscape's 8 digits through a rotated group) reads as such.
    double farthest = 0;
    for (const auto& c : all)
      if (c.kind == kind) farthest = std::max(farthest, c.moved_mm);
    const bool gap =
        kind == Cleaning::Kind::Snapped || kind == Cleaning::Kind::Overshot || kind == Cleaning::Kind::Routed;
    const std::string at_most = gap && farthest > 0 ? " (at most " + format_significant(farthest, 2) + " mm)" : "";
    if (n) out.push_back(std::to_string(n) + " " + what + how_far + at_most + ": " + short_list(pairs));
  }
  return out;
}

// 1. The arrangement and the sheet.
SheetPieces arranged_sheet(const pattern::CreasePattern& pat, const MeshOptions& options, MeshSummary& sum) {
  const bool has_boundary = pat.has_boundary();
  std::vector<char> toggles(pat.lines.size()), creases(pat.lines.size());
  for (size_t l = 0; l < pat.lines.size(); ++l) {
    const LineKind k = pat.lines[l].kind;
    toggles[l] = !has_boundary || k == LineKind::Boundary;
    creases[l] = k == LineKind::Mountain || k == LineKind::Valley || k == LineKind::Unassigned;
  }
  // Lines meeting at a drawn hub reach as far as dangling ends do; the
  // arrangement's own crossings (below) only by the merge tolerance.
  // Only the drawing's own line ends are gathered (the first round).
  const double open_cusps_deg = std::max(0.0, options.open_cusps_deg);
  const double curl_deg = std::max(0.0, options.clean_curls_deg);
  SegmentSoup first = cleaned_soup(
      segment_soup(pat), sum.merge_tolerance_mm, sum.snap_tolerance_mm, sum.snap_tolerance_mm, toggles, creases,
      std::max(0.0, options.gather_ends) * sum.merge_tolerance_mm, open_cusps_deg, curl_deg);
  std::vector<Cleaning> cleanings = first.cleanings;
  SheetPieces pieces = sheet_pieces(first, toggles, has_boundary);
  // Crossings computed by the arrangement may land within the tolerance of
  // other points or lines (three creases nearly meeting in one point): clean
  // the arrangement's own pieces and build it again until nothing moves.
  for (int round = 0; round < 3 && pieces.dimension == 2; ++round) {
    SegmentSoup again;
    again.points = pieces.points;
    for (size_t p = 0; p < pieces.pieces.size(); ++p)
      for (int l : pieces.lines[p]) again.segments.push_back(pieces.pieces[p]), again.segment_line.push_back(l);
    again = cleaned_soup(again, sum.merge_tolerance_mm, sum.snap_tolerance_mm, 0, toggles, creases, 0,
                         open_cusps_deg, curl_deg);
    cleanings.insert(cleanings.end(), again.cleanings.begin(), again.cleanings.end());
    if (!again.changed) break;
    pieces = sheet_pieces(again, toggles, has_boundary);
  }
  if (pieces.dimension < 2)
    throw Error(pat.file, "the pattern has zero area (all its lines lie on one straight line)");
  if (!(pieces.area > 0))
    throw Error(pat.file, has_boundary ? "boundary lines enclose no area" : "lines enclose no area");
  sum.sheet_area_mm2 = pieces.area;
  const std::array<double, 6> moved = moved_by_kind(pat, cleanings, Cleaning::Kind::Gathered),
                              curled = moved_by_kind(pat, cleanings, Cleaning::Kind::Curl),
                              carried = moved_by_kind(pat, cleanings, Cleaning::Kind::CurlEnd);
  std::copy(moved.begin(), moved.end(), sum.gathered_moved_mm);
  std::copy(curled.begin(), curled.end(), sum.curl_taken_mm);
  std::copy(carried.begin(), carried.end(), sum.curl_ends_moved_mm);
  sum.cleaned = cleaning_report(pat, cleanings, moved, curled, carried);
  return pieces;
}

// Lines (or parts of them) outside the sheet are dropped, and said so.
void warn_outside(const pattern::CreasePattern& pat, const SheetPieces& pieces, MeshSummary& sum) {
  std::vector<double> inside(pat.lines.size(), 0), outside(pat.lines.size(), 0);
  for (size_t p = 0; p < pieces.pieces.size(); ++p) {
    const double len = (pieces.points[pieces.pieces[p][0]] - pieces.points[pieces.pieces[p][1]]).norm();
    for (int l : pieces.lines[p]) (pieces.side[p] == PieceSide::Outside ? outside : inside)[l] += len;
  }
  std::vector<std::string> dropped, clipped;
  for (size_t l = 0; l < pat.lines.size(); ++l) {
    if (outside[l] > 0 && inside[l] == 0)
      dropped.push_back(pat.lines[l].source);
    else if (outside[l] > sum.merge_tolerance_mm)
      clipped.push_back(pat.lines[l].source);
  }
  if (!dropped.empty())
    sum.warnings.push_back(std::to_string(dropped.size()) +
                           " line(s) outside the sheet dropped: " + short_list(dropped));
  if (!clipped.empty())
    sum.warnings.push_back(
        std::to_string(clipped.size()) +
        " line(s) run past the sheet's outline, the parts outside dropped: " + short_list(clipped));
}

// The pieces inside the sheet with what each becomes.
struct KeptPieces {
  SheetPieces pieces;
  std::vector<PieceRole> roles;
  std::vector<char> is_crease;
};

// 2. Roles of the kept pieces; interior cuts get a midpoint so that even a
// one-segment cut has a vertex to open.
KeptPieces kept_pieces(const pattern::CreasePattern& pat, const SheetPieces& pieces, MeshSummary& sum) {
  KeptPieces out;
  SheetPieces& kept = out.pieces;
  kept.points = pieces.points;
  std::vector<std::string> inner_boundary;
  for (size_t p = 0; p < pieces.pieces.size(); ++p) {
    if (pieces.side[p] == PieceSide::Outside) continue;
    PieceRole role = piece_role(pat, pieces.lines[p], pieces.side[p]);
    if (pieces.side[p] == PieceSide::Interior && pat.lines[role.line].kind == LineKind::Boundary)
      inner_boundary.push_back(pat.lines[role.line].source);
    auto add = [&](int a, int b) {
      kept.pieces.push_back({a, b});
      kept.lines.push_back(pieces.lines[p]);
      kept.side.push_back(pieces.side[p]);
      out.roles.push_back(role);
      out.is_crease.push_back(role.kind == LineKind::Mountain || role.kind == LineKind::Valley ||
                              role.kind == LineKind::Unassigned);
    };
    auto [a, b] = pieces.pieces[p];
    if (role.kind == LineKind::Cut && pieces.side[p] == PieceSide::Interior) {
      const int m = static_cast<int>(kept.points.size());
      kept.points.push_back(0.5 * (pieces.points[a] + pieces.points[b]));
      add(a, m), add(m, b);
    } else {
      add(a, b);
    }
  }
  if (!inner_boundary.empty()) {
    std::sort(inner_boundary.begin(), inner_boundary.end());
    inner_boundary.erase(std::unique(inner_boundary.begin(), inner_boundary.end()), inner_boundary.end());
    sum.warnings.push_back("boundary line(s) inside the sheet kept as facet lines: " + short_list(inner_boundary));
  }
  return out;
}

// The kept pieces without `drop` (ascending indices): their points are no
// longer any piece's, so the triangulation does not take them either.
void drop_pieces(KeptPieces& kept, const std::vector<int>& drop) {
  if (drop.empty()) return;
  KeptPieces out;
  out.pieces.points = kept.pieces.points;
  out.pieces.area = kept.pieces.area;
  out.pieces.dimension = kept.pieces.dimension;
  for (size_t p = 0, d = 0; p < kept.pieces.pieces.size(); ++p) {
    if (d < drop.size() && static_cast<size_t>(drop[d]) == p) {
      ++d;
      continue;
    }
    out.pieces.pieces.push_back(kept.pieces.pieces[p]);
    out.pieces.lines.push_back(kept.pieces.lines[p]);
    out.pieces.side.push_back(kept.pieces.side[p]);
    out.roles.push_back(kept.roles[p]);
    out.is_crease.push_back(kept.is_crease[p]);
  }
  kept = std::move(out);
}

// 3. Refinement.
Triangulation refined(const KeptPieces& kept, double area, const MeshOptions& options, MeshSummary& sum) {
  RefineOptions ro;
  ro.max_edge = sum.max_edge_mm;
  ro.min_angle_deg = sum.min_angle_deg;
  ro.refine = options.refine;
  ro.free_strips = options.free_strips;
  // Enough for any mesh the bounds ask for (equilateral triangles of the max
  // edge, with ample room for grading towards short input segments).
  ro.max_vertices = options.max_vertices > 0
                        ? options.max_vertices
                        : static_cast<long>(std::min(2e7, 40 * area / (0.43 * sum.max_edge_mm * sum.max_edge_mm) +
                                                              200.0 * kept.pieces.points.size() + 10000));
  SizeOptions so;
  so.max_edge = sum.max_edge_mm;
  so.curvature_strain = options.curvature_strain;
  so.end_ratio = options.end_size_ratio;
  const SizeField field = crease_size_field(kept.pieces, kept.is_crease, so);
  sum.curvature_strain = options.curvature_strain;
  sum.size_sources = static_cast<int>(field.sources().size());
  sum.smallest_size_mm = field.sources().empty() ? sum.max_edge_mm : field.sources().front().size;
  ro.size = &field;
  Triangulation tri = refined_triangulation(kept.pieces, kept.is_crease, ro);
  if (options.refine) smooth_sharp_triangles(tri, kept.is_crease, sum.min_angle_deg * std::numbers::pi / 180);
  sum.crease_pair_splits = tri.crease_pair_splits;
  sum.sharp_wedges = tri.sharp_wedges;
  sum.strip_splits = tri.strip_splits;
  if (tri.capped)
    sum.warnings.push_back("refinement stopped at " + std::to_string(tri.V.size()) +
                           " vertices before meeting the angle and size bounds (vertex limit " +
                           std::to_string(ro.max_vertices) + ", or no progress)");
  return tri;
}

using Faces = std::vector<std::array<int, 3>>;
using Key = std::pair<int, int>;
Key key(int a, int b) { return a < b ? Key{a, b} : Key{b, a}; }

void canonical_faces(Faces& F) {
  for (auto& f : F) std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
  std::sort(F.begin(), F.end());
}

// 4. Canonical numbering: vertices by coordinates, faces rotated to start at
// their lowest vertex and sorted, so equal inputs give equal files.
struct Numbered {
  std::vector<int> order;  // canonical index -> triangulation vertex
  std::vector<int> rank;   // triangulation vertex -> canonical index
  Faces F;
  std::map<Key, int> edge_role;  // canonical vertex pair -> index into kept pieces
};

Numbered numbered(const Triangulation& tri) {
  Numbered n;
  const int nv0 = static_cast<int>(tri.V.size());
  n.order.resize(nv0);
  std::iota(n.order.begin(), n.order.end(), 0);
  std::sort(n.order.begin(), n.order.end(), [&](int a, int b) {
    return tri.V[a].x() != tri.V[b].x() ? tri.V[a].x() < tri.V[b].x() : tri.V[a].y() < tri.V[b].y();
  });
  n.rank.assign(nv0, -1);
  for (int i = 0; i < nv0; ++i) n.rank[n.order[i]] = i;
  for (const auto& f : tri.F) n.F.push_back({n.rank[f[0]], n.rank[f[1]], n.rank[f[2]]});
  canonical_faces(n.F);
  for (size_t e = 0; e < tri.edges.size(); ++e)
    n.edge_role[key(n.rank[tri.edges[e][0]], n.rank[tri.edges[e][1]])] = tri.edge_piece[e];
  return n;
}

// The sheet with its cuts opened: faces on vertex copies.
struct Opened {
  Faces G;
  std::vector<int> original;  // copy -> canonical vertex
  std::vector<int> first_id;  // canonical vertex -> its first copy
};

// 5. Open the cuts: around each vertex, the triangles that stay connected
// without crossing a cut share one copy of it; every further group gets its
// own. At a cut's end inside the sheet the fan closes around, so that
// vertex stays shared.
Opened opened_cuts(const Numbered& n, const KeptPieces& kept) {
  const Faces& F = n.F;
  const int nv0 = static_cast<int>(n.order.size());
  auto is_cut = [&](int a, int b) {
    auto it = n.edge_role.find(key(a, b));
    return it != n.edge_role.end() && kept.roles[it->second].kind == LineKind::Cut &&
           kept.pieces.side[it->second] == PieceSide::Interior;
  };
  std::vector<std::vector<int>> vertex_faces(nv0);
  for (size_t f = 0; f < F.size(); ++f)
    for (int v : F[f]) vertex_faces[v].push_back(static_cast<int>(f));
  std::vector<std::array<int, 3>> corner_copy(F.size(), {-1, -1, -1});  // copy rank per corner
  std::vector<int> copies(nv0, 1);
  std::vector<std::pair<int, int>> by_other;
  for (int v = 0; v < nv0; ++v) {
    const auto& fs = vertex_faces[v];
    // Faces around v are neighbours when they share an edge v-w that is not
    // a cut. Every vertex, not only a cut's: two parts of the sheet touching
    // at one point (two squares corner to corner, rabbit-ear's
    // kissing-squares) meet at a vertex with two fans, which the folder
    // refuses as non-manifold; each fan gets its own copy.
    std::vector<int> comp(fs.size());
    std::iota(comp.begin(), comp.end(), 0);
    by_other.clear();  // (w, local face) for every edge v-w of the faces around v
    for (size_t i = 0; i < fs.size(); ++i)
      for (int w : F[fs[i]])
        if (w != v) by_other.emplace_back(w, static_cast<int>(i));
    std::sort(by_other.begin(), by_other.end());
    auto find = [&](int i) {
      while (comp[i] != i) i = comp[i] = comp[comp[i]];
      return i;
    };
    for (size_t j = 1; j < by_other.size(); ++j)
      if (by_other[j].first == by_other[j - 1].first && !is_cut(v, by_other[j].first)) {
        const int a = find(by_other[j - 1].second), b = find(by_other[j].second);
        if (a != b) comp[std::max(a, b)] = std::min(a, b);
      }
    for (size_t i = 0; i < fs.size(); ++i) comp[i] = find(static_cast<int>(i));
    // Copies numbered in order of their first face.
    std::map<int, int> copy_of_root;
    for (size_t i = 0; i < fs.size(); ++i) {
      auto [it, fresh] = copy_of_root.emplace(comp[i], static_cast<int>(copy_of_root.size()));
      for (int k = 0; k < 3; ++k)
        if (F[fs[i]][k] == v) corner_copy[fs[i]][k] = it->second;
    }
    copies[v] = std::max<int>(1, static_cast<int>(copy_of_root.size()));
  }
  Opened o;
  o.first_id.assign(nv0 + 1, 0);
  for (int v = 0; v < nv0; ++v) o.first_id[v + 1] = o.first_id[v] + copies[v];
  const int nv = o.first_id[nv0];
  o.original.resize(nv);
  for (int v = 0; v < nv0; ++v)
    for (int c = 0; c < copies[v]; ++c) o.original[o.first_id[v] + c] = v;
  o.G.resize(F.size());
  for (size_t f = 0; f < F.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      CHECK_GE(corner_copy[f][k], 0);
      o.G[f][k] = o.first_id[F[f][k]] + corner_copy[f][k];
    }
  canonical_faces(o.G);
  return o;
}

// 6. Edges: every side of every triangle once, with its role.
void fill_mesh(const Triangulation& tri, const Numbered& n, const Opened& o, const KeptPieces& kept,
               CreaseMesh& mesh) {
  MeshSummary& sum = mesh.summary;
  const Faces& G = o.G;
  const int nv = static_cast<int>(o.original.size());
  std::map<Key, int> face_count;
  for (const auto& f : G)
    for (int k = 0; k < 3; ++k) ++face_count[key(f[k], f[(k + 1) % 3])];
  mesh.V.resize(nv, 2);
  for (int v = 0; v < nv; ++v) mesh.V.row(v) = tri.V[n.order[o.original[v]]].transpose();
  mesh.F.resize(static_cast<Eigen::Index>(G.size()), 3);
  for (size_t f = 0; f < G.size(); ++f) mesh.F.row(f) << G[f][0], G[f][1], G[f][2];
  const Eigen::Index ne = static_cast<Eigen::Index>(face_count.size());
  mesh.E.resize(ne, 2);
  mesh.fold_angle.resize(ne);
  mesh.assignment.resize(ne);
  mesh.edge_source.resize(ne);
  Eigen::Index e = 0;
  for (const auto& [k, count] : face_count) {
    CHECK_LE(count, 2);
    mesh.E.row(e) << k.first, k.second;
    auto it = n.edge_role.find(key(o.original[k.first], o.original[k.second]));
    LineKind kind = LineKind::Facet;
    double angle = 0;
    int source = -1;
    if (it != n.edge_role.end()) {
      const PieceRole& r = kept.roles[it->second];
      kind = r.kind, angle = r.angle, source = r.line;
      // A crease can only lie on the outline if rounding put it there.
      if (count == 1 && kind != LineKind::Cut) kind = LineKind::Boundary, angle = 0;
    } else {
      CHECK_EQ(count, 2);  // the sheet's outline is always constrained
    }
    mesh.assignment[e] = static_cast<char>(kind);
    mesh.fold_angle(e) = angle;
    mesh.edge_source[e] = source;
    KindTotals& t = sum.kinds[kind_slot(kind)];
    ++t.edges;
    t.length_mm += (mesh.V.row(k.first) - mesh.V.row(k.second)).norm();
    ++e;
  }
  // Triangulation edges are F too but are not facet lines; count only drawn ones.
  sum.kinds[kind_slot(LineKind::Facet)] = {};
  for (Eigen::Index i = 0; i < ne; ++i)
    if (mesh.assignment[i] == 'F' && mesh.edge_source[i] >= 0) {
      ++sum.kinds[kind_slot(LineKind::Facet)].edges;
      sum.kinds[kind_slot(LineKind::Facet)].length_mm +=
          (mesh.V.row(mesh.E(i, 0)) - mesh.V.row(mesh.E(i, 1))).norm();
    }

  for (int v : tri.split_vertices) mesh.crease_split_vertices.push_back(o.first_id[n.rank[v]]);
  std::sort(mesh.crease_split_vertices.begin(), mesh.crease_split_vertices.end());
  sum.vertices = nv;
  sum.triangles = static_cast<int>(G.size());
  sum.smallest_angle_deg = 180;
  for (const auto& f : G)
    sum.smallest_angle_deg = std::min(
        sum.smallest_angle_deg, triangle_min_angle_deg(mesh.V.row(f[0]).transpose(), mesh.V.row(f[1]).transpose(),
                                                       mesh.V.row(f[2]).transpose()));
}

}  // namespace

const KindTotals& MeshSummary::of(LineKind k) const { return kinds[kind_slot(k)]; }

CreaseMesh crease_mesh(const pattern::CreasePattern& pat, const MeshOptions& options) {
  const double diagonal = checked_diagonal(pat);
  CreaseMesh mesh;
  MeshSummary& sum = mesh.summary;
  sum.merge_tolerance_mm = options.merge_tolerance_mm > 0 ? options.merge_tolerance_mm : 1e-4 * diagonal;
  sum.snap_tolerance_mm = 10 * sum.merge_tolerance_mm;
  if (!(options.max_edge_scale > 0 && std::isfinite(options.max_edge_scale)))
    throw Error(pat.file,
                "the max edge scale must be a positive number, not " + format_number(options.max_edge_scale));
  sum.max_edge_mm = (options.max_edge_mm > 0 ? options.max_edge_mm : diagonal / 40) * options.max_edge_scale;
  sum.min_angle_deg = options.min_angle_deg;
  if (!(sum.min_angle_deg >= 0 && sum.min_angle_deg <= kMaxMinAngleDeg))
    throw Error(pat.file, "the smallest-angle bound must lie in [0, " + format_number(kMaxMinAngleDeg) +
                              "] degrees, not " + format_number(sum.min_angle_deg));
  for (const auto& l : pat.lines)
    mesh.sources.push_back(l.source), mesh.source_assignment += static_cast<char>(l.kind);

  const SheetPieces pieces = arranged_sheet(pat, options, sum);
  warn_outside(pat, pieces, sum);
  KeptPieces kept = kept_pieces(pat, pieces, sum);
  ShortEnds ends = short_ends(pat, kept.pieces, sum.snap_tolerance_mm);
  for (std::string& w : ends.warnings) sum.warnings.push_back(std::move(w));
  drop_pieces(kept, ends.stub_pieces);
  // Refused before refinement when the size bound alone asks for more
  // triangles than could be built (equilateral ones of the max edge tiling the sheet).
  check_resource(kMaxTriangles, pieces.area / (0.433 * sum.max_edge_mm * sum.max_edge_mm), "triangles",
                 "a largest edge of " + format_number(sum.max_edge_mm) + " mm on this sheet", pat.file);
  Triangulation tri;
  try {
    tri = refined(kept, pieces.area, options, sum);
  } catch (const RefinementFailed& e) {
    const std::string tolerance = format_significant(sum.merge_tolerance_mm, 4);
    throw Error(pat.file, "refining the triangulation failed where drawn lines nearly meet (CGAL's check " +
                              std::string(e.what()) + "); a larger --merge-tolerance (now " + tolerance +
                              " mm) merges such points");
  }
  const Numbered n = numbered(tri);
  const Opened o = opened_cuts(n, kept);
  fill_mesh(tri, n, o, kept, mesh);
  return mesh;
}

io::FoldDocument mesh_fold_document(const CreaseMesh& mesh, const std::string& creator) {
  io::FoldDocument doc;
  doc.file_spec = 1.2;
  doc.file_creator = creator;
  doc.file_classes = {"singleModel"};
  doc.frame_classes = {"creasePattern"};
  doc.frame_unit = "mm";
  doc.vertices_coords = mesh.V;
  doc.edges_vertices = mesh.E;
  doc.edges_assignment = mesh.assignment;
  doc.edges_foldAngle = mesh.fold_angle;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    doc.faces_vertices.push_back({mesh.F(f, 0), mesh.F(f, 1), mesh.F(f, 2)});
  std::string src = "[";
  for (size_t i = 0; i < mesh.edge_source.size(); ++i) src += (i ? "," : "") + std::to_string(mesh.edge_source[i]);
  doc.extra["curvefold:edges_source"] = src + "]";
  std::string names = "[";
  for (size_t i = 0; i < mesh.sources.size(); ++i) names += (i ? "," : "") + io::json_quoted(mesh.sources[i]);
  doc.extra["curvefold:sources"] = names + "]";
  std::string kinds = "[";
  for (size_t i = 0; i < mesh.source_assignment.size(); ++i)
    kinds += (i ? ",\"" : "\"") + std::string(1, mesh.source_assignment[i]) + "\"";
  doc.extra["curvefold:sources_assignment"] = kinds + "]";
  return doc;
}

io::ObjMesh mesh_obj(const CreaseMesh& mesh) {
  io::ObjMesh obj;
  obj.V.setZero(mesh.V.rows(), 3);
  obj.V.leftCols(2) = mesh.V;
  obj.UV = mesh.V;
  obj.F = mesh.F;
  obj.FT = mesh.F;
  obj.comments = {"curvefold-mesh: flat crease pattern mesh, mm"};
  return obj;
}

}  // namespace cf::mesh
