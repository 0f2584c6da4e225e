#include "mesh/sheet_triangulation.h"

// The only file that includes CGAL: its headers cost most of the module's
// compile time.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Constrained_triangulation_plus_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
// The mesher's own assertions stay on in release builds (they are cheap
// orientation and conflict checks): on near-degenerate input the midpoint of
// a constrained edge, rounded, can fall outside both triangles beside it
// (Mesh_2/Refine_edges.h, "n == zone.fh"), and without the check the
// mesher walks freed faces and crashes (rabbit-ear's 500 random crossing
// lines, non-planar-500-chaotic.fold, segfaulted). With it the refinement
// throws and refined_triangulation() reports it.
#pragma push_macro("CGAL_assertion")
#pragma push_macro("CGAL_assertion_code")
#undef CGAL_assertion
#undef CGAL_assertion_code
#define CGAL_assertion(EX) \
  (CGAL::possibly(EX) ? static_cast<void>(0) : ::CGAL::assertion_fail(#EX, __FILE__, __LINE__))
#define CGAL_assertion_code(CODE) CODE
#include <CGAL/Delaunay_mesher_2.h>
#pragma pop_macro("CGAL_assertion_code")
#pragma pop_macro("CGAL_assertion")

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numbers>
#include <set>

#include "mesh/mesh_size.h"
#include "mesh/plane_angle.h"
#include "util/check.h"

namespace cf::mesh {
namespace {

// ---- Pass 1: the arrangement, exact. Crossing constraints are split at their
// exact intersection points (EPECK + Exact_intersections_tag), so nothing
// depends on how two nearly parallel creases round.
namespace arr {
using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fb0 = CGAL::Constrained_triangulation_face_base_2<K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<int, K, Fb0>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_intersections_tag>;
using Tr = CGAL::Constrained_triangulation_plus_2<Cdt>;
}  // namespace arr

// ---- Pass 2: refinement on doubles. The pieces no longer cross, so exact
// constructions would only slow the many circumcentre insertions down.
namespace ref {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb0 = CGAL::Delaunay_mesh_face_base_2<K>;
using Fb = CGAL::Triangulation_face_base_with_info_2<int, K, Fb0>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using Tr = CGAL::Constrained_triangulation_plus_2<Cdt>;
using SizeCriteria = CGAL::Delaunay_mesh_size_criteria_2<Tr>;

// CGAL's size criteria with the bound read from a size field at each
// triangle's centroid instead of one number for the whole mesh.
class Criteria : public SizeCriteria {
 public:
  using Quality = SizeCriteria::Quality;
  Criteria(double aspect_bound, double size_bound, const SizeField* field, double imperative_bound)
      : CGAL::Delaunay_mesh_criteria_2<Tr>(aspect_bound),
        SizeCriteria(aspect_bound, size_bound),
        m_field(field),
        m_imperative(imperative_bound) {}

  class Is_bad : public SizeCriteria::Is_bad {
   public:
    Is_bad(double aspect_bound, double size_bound, const Geom_traits& traits, const SizeField* field,
           double imperative_bound)
        : SizeCriteria::Is_bad(aspect_bound, size_bound, traits),
          m_field(field),
          m_size(size_bound),
          m_imperative(imperative_bound) {}
    CGAL::Mesh_2::Face_badness operator()(const Quality q) const {
      if (q.sine() < m_imperative) return CGAL::Mesh_2::IMPERATIVELY_BAD;
      return SizeCriteria::Is_bad::operator()(q);
    }
    CGAL::Mesh_2::Face_badness operator()(const Tr::Face_handle& fh, Quality& q) const {
      const auto &pa = fh->vertex(0)->point(), &pb = fh->vertex(1)->point(), &pc = fh->vertex(2)->point();
      double l[3] = {CGAL::squared_distance(pb, pc), CGAL::squared_distance(pc, pa),
                     CGAL::squared_distance(pa, pb)};
      std::sort(l, l + 3);
      double size = m_size;
      if (m_field)
        size = m_field->size_at(Eigen::Vector2d((pa.x() + pb.x() + pc.x()) / 3, (pa.y() + pb.y() + pc.y()) / 3));
      q.second = 0;
      if (size > 0) {
        q.second = l[2] / (size * size);
        if (q.size() > 1) {
          q.first = 1;
          return CGAL::Mesh_2::IMPERATIVELY_BAD;
        }
      }
      const double area = 2 * CGAL::area(pa, pb, pc);
      q.first = area * area / (l[2] * l[1]);
      if (q.sine() < m_imperative) return CGAL::Mesh_2::IMPERATIVELY_BAD;
      return q.sine() < this->B ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }

   private:
    const SizeField* m_field;
    double m_size;
    double m_imperative;
  };
  Is_bad is_bad_object() const {
    return Is_bad(this->bound(), this->size_bound(), this->traits, m_field, m_imperative);
  }

 private:
  const SizeField* m_field;
  double m_imperative;
};
using Mesher = CGAL::Delaunay_mesher_2<Tr, Criteria>;
}  // namespace ref

// Nesting level of every face: the least number of sheet-toggling constrained
// edges crossed on the way from the infinite face (CGAL's mark_domains idea,
// written as a level-by-level flood fill). toggles(face, i) says whether edge i
// of face toggles.
template <typename Tr, typename Toggles>
void nesting_levels(Tr& tr, Toggles toggles) {
  for (auto f = tr.all_faces_begin(); f != tr.all_faces_end(); ++f) f->info() = -1;
  std::deque<typename Tr::Face_handle> current{tr.infinite_face()}, next;
  tr.infinite_face()->info() = 0;
  for (int level = 0; !current.empty(); ++level) {
    while (!current.empty()) {
      auto f = current.front();
      current.pop_front();
      for (int i = 0; i < 3; ++i) {
        auto n = f->neighbor(i);
        if (n->info() != -1) continue;
        if (toggles(f, i)) {
          next.push_back(n);
        } else {
          n->info() = level;
          current.push_back(n);
        }
      }
    }
    for (auto f : next)
      if (f->info() == -1) f->info() = level + 1, current.push_back(f);
    // Faces across a toggling edge may have been reached at this level
    // through another path; only the unvisited ones start the next level.
    next.clear();
  }
}

// For every finite face: whether its region (the faces reached from it
// without crossing a toggling edge) has a constrained edge that does not
// toggle, on its inside or its rim.
template <typename Tr, typename Toggles>
std::map<typename Tr::Face_handle, char> lined_regions(Tr& tr, Toggles toggles) {
  std::map<typename Tr::Face_handle, char> out;
  for (auto start = tr.finite_faces_begin(); start != tr.finite_faces_end(); ++start) {
    typename Tr::Face_handle s = start;
    if (out.count(s)) continue;
    std::vector<typename Tr::Face_handle> region{s}, stack{s};
    out[s] = 0;
    bool lined = false;
    while (!stack.empty()) {
      auto f = stack.back();
      stack.pop_back();
      for (int i = 0; i < 3; ++i) {
        if (toggles(f, i)) continue;
        if (f->is_constrained(i)) lined = true;
        auto n = f->neighbor(i);
        if (tr.is_infinite(n) || out.count(n)) continue;
        out[n] = 0;
        region.push_back(n), stack.push_back(n);
      }
    }
    if (lined)
      for (auto f : region) out[f] = 1;
  }
  return out;
}

// The smallest angle (radians) between two kept pieces at a shared point.
double sharpest_angle(const SheetPieces& pieces) {
  std::vector<std::vector<double>> dirs(pieces.points.size());
  for (size_t p = 0; p < pieces.pieces.size(); ++p) {
    if (pieces.side[p] == PieceSide::Outside) continue;
    const auto [a, b] = pieces.pieces[p];
    const Eigen::Vector2d d = pieces.points[b] - pieces.points[a];
    dirs[a].push_back(std::atan2(d.y(), d.x()));
    dirs[b].push_back(std::atan2(-d.y(), -d.x()));
  }
  double sharpest = std::numbers::pi;
  for (auto& d : dirs) {
    if (d.size() < 2) continue;
    std::sort(d.begin(), d.end());
    for (size_t i = 0; i < d.size(); ++i)
      sharpest = std::min(sharpest, (i + 1 < d.size() ? d[i + 1] : d[0] + 2 * std::numbers::pi) - d[i]);
  }
  return sharpest;
}

bool lex_less(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y();
}

}  // namespace

SheetPieces sheet_pieces(const SegmentSoup& soup, const std::vector<char>& toggles_sheet, bool nesting_parity) {
  using namespace arr;
  SheetPieces out;
  Tr tr;
  std::vector<Tr::Vertex_handle> vh(soup.points.size());
  for (size_t i = 0; i < soup.points.size(); ++i) {
    vh[i] = tr.insert(K::Point_2(soup.points[i].x(), soup.points[i].y()));
    vh[i]->info() = static_cast<int>(i);
  }
  std::map<const void*, int> constraint_segment;
  for (size_t s = 0; s < soup.segments.size(); ++s) {
    auto [a, b] = soup.segments[s];
    if (vh[a] == vh[b]) continue;
    auto cid = tr.insert_constraint(vh[a], vh[b]);
    constraint_segment[cid.vl_ptr()] = static_cast<int>(s);
  }
  out.dimension = tr.dimension();
  if (tr.dimension() < 2) return out;

  auto lines_of = [&](Tr::Vertex_handle a, Tr::Vertex_handle b) {
    std::vector<int> lines;
    for (auto c = tr.contexts_begin(a, b); c != tr.contexts_end(a, b); ++c)
      lines.push_back(soup.segment_line[constraint_segment.at(c->id().vl_ptr())]);
    std::sort(lines.begin(), lines.end());
    lines.erase(std::unique(lines.begin(), lines.end()), lines.end());
    return lines;
  };
  auto toggles = [&](Tr::Face_handle f, int i) {
    if (!f->is_constrained(i)) return false;
    for (int l : lines_of(f->vertex(Tr::cw(i)), f->vertex(Tr::ccw(i))))
      if (toggles_sheet[l]) return true;
    return false;
  };
  nesting_levels(tr, toggles);
  // The sheet rule: an odd level is sheet; an even level inside the sheet is
  // a hole only when it is an empty cut-out, nothing but boundary lines
  // touching it from inside. A region that any crease, cut or facet line
  // crosses or ends in is sheet, its enclosing boundary lines flat lines.
  std::map<Tr::Face_handle, char> lined;  // region faces -> a non-boundary line touches the region
  if (nesting_parity) lined = lined_regions(tr, toggles);
  auto in_sheet = [&](Tr::Face_handle f) {
    if (tr.is_infinite(f)) return false;
    if (!nesting_parity) return f->info() >= 1;
    return f->info() % 2 == 1 || (f->info() >= 2 && lined.at(f));
  };
  for (auto f = tr.finite_faces_begin(); f != tr.finite_faces_end(); ++f)
    if (in_sheet(f)) out.area += CGAL::to_double(tr.triangle(f).area());

  // Vertices in coordinate order, so the result does not depend on CGAL's
  // storage order.
  std::vector<std::pair<Eigen::Vector2d, Tr::Vertex_handle>> verts;
  for (auto v = tr.finite_vertices_begin(); v != tr.finite_vertices_end(); ++v)
    verts.emplace_back(Eigen::Vector2d(CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y())), v);
  std::sort(verts.begin(), verts.end(), [](const auto& a, const auto& b) { return lex_less(a.first, b.first); });
  for (size_t i = 0; i < verts.size(); ++i) {
    verts[i].second->info() = static_cast<int>(i);
    out.points.push_back(verts[i].first);
  }
  struct Piece {
    std::array<int, 2> ends;
    std::vector<int> lines;
    PieceSide side;
  };
  std::vector<Piece> pieces;
  for (auto e = tr.finite_edges_begin(); e != tr.finite_edges_end(); ++e) {
    auto [f, i] = *e;
    if (!f->is_constrained(i)) continue;
    auto a = f->vertex(Tr::cw(i)), b = f->vertex(Tr::ccw(i));
    const int inside = int(in_sheet(f)) + int(in_sheet(f->neighbor(i)));
    int ia = a->info(), ib = b->info();
    if (ia > ib) std::swap(ia, ib);
    pieces.push_back({{ia, ib}, lines_of(a, b), static_cast<PieceSide>(inside)});
  }
  std::sort(pieces.begin(), pieces.end(), [](const Piece& x, const Piece& y) { return x.ends < y.ends; });
  for (auto& p : pieces) {
    out.pieces.push_back(p.ends);
    out.lines.push_back(std::move(p.lines));
    out.side.push_back(p.side);
  }
  return out;
}

Triangulation refined_triangulation(const SheetPieces& pieces, const std::vector<char>& is_crease,
                                    const RefineOptions& options) {
  using namespace ref;
  Tr tr;
  // Only the points of kept pieces: the ends of dropped ones would be stray
  // vertices.
  std::vector<Tr::Vertex_handle> vh(pieces.points.size());
  for (size_t p = 0; p < pieces.pieces.size(); ++p)
    if (pieces.side[p] != PieceSide::Outside)
      for (int i : pieces.pieces[p])
        if (vh[i] == Tr::Vertex_handle())
          vh[i] = tr.insert(K::Point_2(pieces.points[i].x(), pieces.points[i].y()));
  std::map<const void*, int> constraint_piece;
  for (size_t p = 0; p < pieces.pieces.size(); ++p) {
    if (pieces.side[p] == PieceSide::Outside) continue;
    auto cid = tr.insert_constraint(vh[pieces.pieces[p][0]], vh[pieces.pieces[p][1]]);
    constraint_piece[cid.vl_ptr()] = static_cast<int>(p);
  }
  CHECK_EQ(tr.dimension(), 2);

  // The lowest-numbered piece along a constrained edge (two only where
  // rounding made kept pieces overlap).
  auto piece_of = [&](Tr::Vertex_handle a, Tr::Vertex_handle b) {
    int best = -1;
    for (auto c = tr.contexts_begin(a, b); c != tr.contexts_end(a, b); ++c) {
      int p = constraint_piece.at(c->id().vl_ptr());
      if (best < 0 || p < best) best = p;
    }
    return best;
  };
  auto edge_piece = [&](Tr::Face_handle f, int i) {
    return piece_of(f->vertex(Tr::cw(i)), f->vertex(Tr::ccw(i)));
  };
  // The sheet: crossing an outline piece enters or leaves it.
  auto mark_sheet = [&] {
    nesting_levels(tr, [&](Tr::Face_handle f, int i) {
      return f->is_constrained(i) && pieces.side[edge_piece(f, i)] == PieceSide::Outline;
    });
    for (auto f = tr.all_faces_begin(); f != tr.all_faces_end(); ++f)
      f->set_in_domain(!tr.is_infinite(f) && f->info() % 2 == 1);
  };
  auto crease_edges = [&](Tr::Face_handle f) {
    int n = 0;
    for (int i = 0; i < 3; ++i)
      if (f->is_constrained(i) && is_crease[edge_piece(f, i)]) ++n;
    return n;
  };

  Triangulation out;
  const double s = std::sin(options.min_angle_deg * std::numbers::pi / 180);
  // A triangle sharper than the drawing's sharpest angle (or the bound, if
  // smaller) is refined imperatively, as an oversized one is: CGAL's
  // terminator (Shewchuk's rule) drops a bad triangle whose circumcentre
  // encroaches a segment of a reduced cluster (segments meeting at under
  // 60°, split to equal lengths) when splitting it would insert a shorter
  // edge than the triangle's shortest; beside clusters of drawn lines that
  // left triangles of 1.53° (Sweet_Dreams), 7.00° (comet) and 2.93°
  // (huffmanTower) where no input angle is that small. The terminator still
  // governs every triangle at least as blunt as the sharpest input angle,
  // which is where the ping-pong it guards against happens (a triangle
  // filling a wedge of that very angle is not imperative: the factor below
  // keeps rounding from making it so). Measured: no file of the corpus or
  // patterns/ hits the vertex cap or stalls.
  const double sharpest_sine =
      std::sin(std::min(options.min_angle_deg * std::numbers::pi / 180, sharpest_angle(pieces)));
  Criteria criteria(s * s, options.max_edge, options.size, sharpest_sine * sharpest_sine * (1 - 1e-9));
  mark_sheet();
  if (options.refine) {
    try {
      Mesher mesher(tr, criteria);
      mesher.init(true);
      int stalled = 0;
      while (!mesher.is_refinement_done()) {
        if (options.max_vertices > 0 && static_cast<long>(tr.number_of_vertices()) >= options.max_vertices) {
          out.capped = true;
          break;
        }
        // A refinement point that rounds onto an existing vertex inserts
        // nothing, and the mesher would try it forever.
        const size_t before = tr.number_of_vertices();
        mesher.step_by_step_refine_mesh();
        stalled = tr.number_of_vertices() == before ? stalled + 1 : 0;
        if (stalled > 100) {
          out.capped = true;
          break;
        }
      }
    } catch (const CGAL::Failure_exception& e) {
      throw RefinementFailed(e.expression() + " (" + e.filename() + ":" + std::to_string(e.line_number()) + ")");
    }
  }
  // Split every triangle lying on two creases. Its new triangles have one
  // old side each, so at most one crease edge; the flips that follow only
  // make triangles around the new vertex, which has no crease. Refinement is
  // not run again: a point between two creases meeting at a vertex
  // encroaches both, and re-refining would split them back into a triangle
  // spanning the wedge. The price is that the new triangles divide angles
  // of the old: a point inside the triangle (its incentre) halves all three,
  // a point on its free side (when that side is a plain triangulation edge)
  // divides only the two angles facing that side, its own and its
  // neighbour's; whichever leaves the largest smallest angle is taken
  // (best_split). A triangle filling the wedge between two creases that meet
  // at less than twice the angle bound is kept whole: any vertex inside that
  // wedge would cut the drawing's own angle there. The folder takes a
  // triangle on two creases as a stiff hinge between units
  // (fold/crease_units.h).
  const double keep_below = 2 * options.min_angle_deg * std::numbers::pi / 180;
  auto at = [](Tr::Vertex_handle v) { return Eigen::Vector2d(v->point().x(), v->point().y()); };
  // The angle at the vertex the triangle's two crease edges share.
  auto wedge_angle = [&](Tr::Face_handle f) {
    int free = 0;  // the side that is not a crease: the wedge's apex is opposite it
    for (int i = 0; i < 3; ++i)
      if (!(f->is_constrained(i) && is_crease[edge_piece(f, i)])) free = i;
    return angle_at(at(f->vertex(free)), at(f->vertex(Tr::cw(free))), at(f->vertex(Tr::ccw(free))));
  };
  // The smallest angle (radians) of the triangles fanning from p over the
  // polygon `ring` (closed).
  auto fan_min_angle = [](const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& ring) {
    double m = std::numbers::pi;
    for (size_t k = 0; k < ring.size(); ++k) {
      const Eigen::Vector2d &x = ring[k], &y = ring[(k + 1) % ring.size()];
      m = std::min({m, angle_at(p, x, y), angle_at(x, y, p), angle_at(y, p, x)});
    }
    return m;
  };
  // Where to split face f: its incentre, or a point of one of `sides` (a
  // side is named by the vertex opposite it; only plain triangulation edges
  // with a sheet face beyond on at most one crease, which is split too),
  // whichever leaves the largest smallest angle. side -1: the incentre.
  struct Split {
    Eigen::Vector2d point;
    int side = -1;
  };
  auto best_split = [&](Tr::Face_handle f, const std::vector<int>& sides) {
    const Eigen::Vector2d a = at(f->vertex(0)), b = at(f->vertex(1)), c = at(f->vertex(2));
    const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
    Split best{(la * a + lb * b + lc * c) / (la + lb + lc), -1};
    double best_angle = fan_min_angle(best.point, {a, b, c});
    for (int i : sides) {
      const Tr::Face_handle n = f->neighbor(i);
      // Not into a face on two creases: a sharp wedge kept whole stays whole.
      if (f->is_constrained(i) || tr.is_infinite(n) || !n->is_in_domain() || crease_edges(n) >= 2) continue;
      const Eigen::Vector2d u = at(f->vertex(Tr::cw(i))), w = at(f->vertex(Tr::ccw(i)));
      const std::vector<Eigen::Vector2d> ring = {at(f->vertex(i)), u, at(n->vertex(n->index(f))), w};
      for (int k = 6; k <= 14; ++k) {
        const Eigen::Vector2d p = u + (k / 20.0) * (w - u);
        const double m = fan_min_angle(p, ring);
        if (m > best_angle) best_angle = m, best = {p, i};
      }
    }
    return best;
  };
  // Chooses a split for every face `wanted` names, one per face and its
  // neighbour in a round (a split on a side changes both), inserts them and
  // returns how many.
  std::vector<Tr::Vertex_handle> splits;
  auto split_round = [&](const std::vector<std::pair<Tr::Face_handle, std::vector<int>>>& wanted) {
    std::set<Tr::Face_handle> touched;
    std::vector<K::Point_2> points;
    for (const auto& [f, sides] : wanted) {
      if (touched.count(f)) continue;
      Split s = best_split(f, sides);
      if (s.side >= 0) {
        if (touched.count(f->neighbor(s.side)))
          s = best_split(f, {});
        else
          touched.insert(f->neighbor(s.side));
      }
      touched.insert(f);
      points.emplace_back(s.point.x(), s.point.y());
    }
    for (const auto& p : points) splits.push_back(tr.insert(p));
    return static_cast<int>(points.size());
  };
  for (int round = 0; round < 8; ++round) {
    mark_sheet();
    std::vector<std::pair<Tr::Face_handle, std::vector<int>>> wanted;
    int kept = 0;
    for (auto f = tr.finite_faces_begin(); f != tr.finite_faces_end(); ++f) {
      if (!f->is_in_domain() || crease_edges(f) < 2) continue;
      if (crease_edges(f) == 2 && wedge_angle(f) < keep_below) {
        ++kept;
        continue;
      }
      std::vector<int> sides;
      for (int i = 0; i < 3; ++i)
        if (!(f->is_constrained(i) && is_crease[edge_piece(f, i)])) sides.push_back(i);
      wanted.emplace_back(f, sides);
    }
    out.sharp_wedges = kept;
    if (wanted.empty()) break;
    out.crease_pair_splits += split_round(wanted);
  }
  mark_sheet();

  // A triangle on one crease whose third vertex lies on another crease spans
  // the strip between them. The folder moves each crease edge's two
  // triangles as one unit, so a strip made only of such triangles would be
  // frozen rigid; a vertex off the creases (best_split: inside it, or on one
  // of its other two sides) gives the strip free triangles: the new
  // triangles either keep the old crease edge with the new vertex opposite,
  // or have no crease edge.
  if (options.free_strips) {
    auto on_crease = [&](Tr::Vertex_handle v) {
      auto e = tr.incident_edges(v), end = e;
      do {
        if (!tr.is_infinite(*e) && e->first->is_constrained(e->second) &&
            is_crease[edge_piece(e->first, e->second)])
          return true;
      } while (++e != end);
      return false;
    };
    for (int round = 0; round < 8; ++round) {
      std::vector<std::pair<Tr::Face_handle, std::vector<int>>> wanted;
      for (auto f = tr.finite_faces_begin(); f != tr.finite_faces_end(); ++f) {
        if (!f->is_in_domain() || crease_edges(f) != 1) continue;
        int i = 0;
        while (!(f->is_constrained(i) && is_crease[edge_piece(f, i)])) ++i;
        if (!on_crease(f->vertex(i))) continue;
        wanted.emplace_back(f, std::vector<int>{Tr::cw(i), Tr::ccw(i)});
      }
      if (wanted.empty()) break;
      out.strip_splits += split_round(wanted);
      mark_sheet();
    }
  }

  // Vertices of sheet triangles only (refinement may have put some outside
  // it, on the outline's far side, none of which a triangle uses).
  std::map<Tr::Vertex_handle, int> index;
  for (auto f = tr.finite_faces_begin(); f != tr.finite_faces_end(); ++f) {
    if (!f->is_in_domain()) continue;
    std::array<int, 3> t;
    for (int k = 0; k < 3; ++k) {
      auto [it, fresh] = index.emplace(f->vertex(k), static_cast<int>(out.V.size()));
      if (fresh) out.V.emplace_back(f->vertex(k)->point().x(), f->vertex(k)->point().y());
      t[k] = it->second;
    }
    out.F.push_back(t);
  }
  for (auto e = tr.finite_edges_begin(); e != tr.finite_edges_end(); ++e) {
    auto [f, i] = *e;
    if (!f->is_constrained(i)) continue;
    auto n = f->neighbor(i);
    if (!f->is_in_domain() && !n->is_in_domain()) continue;
    out.edges.push_back({index[f->vertex(Tr::cw(i))], index[f->vertex(Tr::ccw(i))]});
    out.edge_piece.push_back(edge_piece(f, i));
  }
  for (auto v : splits) out.split_vertices.push_back(index.at(v));
  return out;
}

}  // namespace cf::mesh
