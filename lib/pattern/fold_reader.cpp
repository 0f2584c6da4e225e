#include "pattern/fold_reader.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>

#include "io/fold_document.h"
#include "io/json.h"
#include "pattern/fold_edge_chains.h"
#include "util/error.h"
#include "util/number_format.h"

namespace cf::pattern {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr double kAbsurdMm = 1e7;

double polygon_area(const std::vector<Vector2d>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Vector2d& u = p[i];
    const Vector2d& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - u.y() * v.x();
  }
  return a / 2;
}

double convex_hull_area(std::vector<Vector2d> p) {
  std::sort(p.begin(), p.end(),
            [](const Vector2d& a, const Vector2d& b) { return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y(); });
  if (p.size() < 3) return 0;
  auto cross = [](const Vector2d& o, const Vector2d& a, const Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return polygon_area(h);
}

double unit_mm(const std::string& unit, const std::string& name) {
  static const std::map<std::string, double> kUnits = {
      {"", 1},      {"unit", 1},  {"mm", 1},    {"cm", 10},        {"m", 1000},
      {"um", 1e-3}, {"nm", 1e-6}, {"in", 25.4}, {"pt", 25.4 / 72}, {"px", 25.4 / 96}};
  auto it = kUnits.find(unit);
  if (it == kUnits.end()) throw Error(name, "unknown frame_unit \"" + unit + "\"", "frame_unit");
  return it->second;
}

// A file with no physical unit ("unit" or none) is read as mm. Where that
// makes a sheet smaller than any paper (under 10 mm across, as the unit
// squares of many FOLD writers are), says so and how to give it a size.
std::optional<std::string> unitless_size_note(const std::string& unit, const std::vector<Vector2d>& P) {
  if (!(unit.empty() || unit == "unit") || P.empty()) return std::nullopt;
  Eigen::AlignedBox2d box;
  for (const auto& p : P) box.extend(p);
  if (!(box.sizes().maxCoeff() < 10)) return std::nullopt;
  const std::string size = format_significant(box.sizes().x(), 3) + " x " + format_significant(box.sizes().y(), 3);
  return std::string("no physical unit (") + (unit.empty() ? "no frame_unit" : "frame_unit \"unit\"") +
         "): read as mm, a " + size + " mm sheet; --width-mm gives it its size";
}

const std::string kFolded = "is a folded state, not a crease pattern";

// The vertices X (#V by 2 or 3, in the file's unit) on the sheet's plane, in
// mm. Refuses 3-D vertices that leave their best-fit plane.
std::vector<Vector2d> sheet_points(const Eigen::MatrixXd& X, double to_mm, const std::string& name) {
  const Eigen::Index nv = X.rows();
  std::vector<Vector2d> P(static_cast<size_t>(nv));
  if (X.cols() == 2) {
    for (Eigen::Index i = 0; i < nv; ++i) P[i] = Vector2d(X(i, 0), X(i, 1));
  } else {
    const Vector3d c = X.colwise().mean().transpose();
    const Eigen::MatrixXd D = X.rowwise() - c.transpose();
    const double extent = (X.colwise().maxCoeff() - X.colwise().minCoeff()).maxCoeff();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(D.transpose() * D);
    Vector3d n = es.eigenvectors().col(0);  // smallest spread
    const double off = (D * n).cwiseAbs().maxCoeff();
    // Writers that store single-precision floats leave ~1e-7 of noise; a
    // folded form leaves the plane by a sizeable fraction of the sheet.
    if (off > 1e-6 * std::max(extent, 1e-300)) {
      throw Error(name,
                  kFolded + ": its vertices leave their best-fit plane by up to " +
                      format_significant(off * to_mm, 3) + " mm",
                  "vertices_coords");
    }
    Vector3d u, v;
    int axis = -1;
    n.cwiseAbs().maxCoeff(&axis);
    bool axis_plane = std::abs(n(axis)) > 1 - 1e-12 ||
                      (X.col(axis).maxCoeff() - X.col(axis).minCoeff()) <= 1e-12 * std::max(extent, 1e-300);
    if (axis_plane && axis == 2) {
      u = Vector3d::UnitX(), v = Vector3d::UnitY();
    } else if (axis_plane && axis == 1) {
      // Origami Simulator's sheet lies in x,z with SVG's y (down the page)
      // along +z: (x, -z) is its drawing with y up.
      u = Vector3d::UnitX(), v = -Vector3d::UnitZ();
    } else if (axis_plane) {
      u = Vector3d::UnitY(), v = Vector3d::UnitZ();
    } else {
      u = es.eigenvectors().col(2);
      v = n.cross(u);
    }
    for (Eigen::Index i = 0; i < nv; ++i) {
      const Vector3d p = X.row(i).transpose();
      P[i] = Vector2d(p.dot(u), p.dot(v));
    }
  }
  for (auto& p : P) p *= to_mm;
  return P;
}

// The signed area of every face (positive counter-clockwise).
std::vector<double> face_areas(const io::FoldDocument& doc, const std::vector<Vector2d>& P) {
  std::vector<double> areas;
  std::vector<Vector2d> poly;
  for (const auto& f : doc.faces_vertices) {
    poly.clear();
    for (int i : f) poly.push_back(P[static_cast<size_t>(i)]);
    areas.push_back(polygon_area(poly));
  }
  return areas;
}

// Some writers list the outer face too: one face, turning the other way, as
// large as all the others together. It is not a flipped layer, nor paper.
std::optional<size_t> outer_face(const std::vector<double>& areas) {
  if (areas.size() <= 2) return std::nullopt;
  double positive = 0, negative = 0;
  for (double a : areas) (a > 0 ? positive : negative) += std::abs(a);
  const auto n_neg = std::count_if(areas.begin(), areas.end(), [](double a) { return a < 0; });
  const auto n_pos = std::count_if(areas.begin(), areas.end(), [](double a) { return a > 0; });
  const double close = 1e-9 * std::max(positive, negative);
  if (std::abs(negative - positive) > close) return std::nullopt;
  if (n_neg == 1 && n_pos > 1)
    return static_cast<size_t>(std::find_if(areas.begin(), areas.end(), [](double a) { return a < 0; }) -
                               areas.begin());
  if (n_pos == 1 && n_neg > 1)
    return static_cast<size_t>(std::find_if(areas.begin(), areas.end(), [](double a) { return a > 0; }) -
                               areas.begin());
  return std::nullopt;
}

// Refuses a flat state that has been folded: faces facing both ways or
// overlapping, or labelled foldedForm with vertices on one another. Faces
// run counter-clockwise, as FOLD draws them, once P is returned. Returns
// the outer face (outer_face), if the file lists one.
std::optional<size_t> refuse_folded(const io::FoldDocument& doc, bool labelled_folded, const std::string& name,
                                    std::vector<Vector2d>& P) {
  std::optional<size_t> outer;
  if (!doc.faces_vertices.empty()) {
    const std::vector<double> areas = face_areas(doc, P);
    double positive = 0, negative = 0;
    for (double a : areas) (a > 0 ? positive : negative) += std::abs(a);
    outer = outer_face(areas);
    if (outer) (areas[*outer] > 0 ? positive : negative) = 0;
    const double total = positive + negative;
    if (total > 0 && std::min(positive, negative) > 1e-9 * total)
      throw Error(name, kFolded + ": some faces are flipped over (flat-folded)", "faces_vertices");
    if (total > 0 && total > convex_hull_area(P) * (1 + 1e-6))
      throw Error(name, kFolded + ": its faces overlap", "faces_vertices");
    // Faces counter-clockwise, as FOLD draws them, with y up.
    if (negative > positive)
      for (auto& p : P) p.y() = -p.y();
  } else if (labelled_folded) {
    std::vector<Vector2d> sorted = P;
    std::sort(sorted.begin(), sorted.end(),
              [](const Vector2d& a, const Vector2d& b) { return a.x() != b.x() ? a.x() < b.x() : a.y() < b.y(); });
    for (size_t i = 1; i < sorted.size(); ++i)
      if ((sorted[i] - sorted[i - 1]).norm() <= 1e-12 * (1 + sorted[i].norm()))
        throw Error(name, kFolded + ": labelled foldedForm and vertices lie on one another", "vertices_coords");
  }
  return outer;
}

// One Line per edge (join edges skipped), with the warnings the edges give.
struct EdgeLines {
  std::vector<Line> lines;
  std::vector<std::array<int, 2>> ends;  // each line's vertex indices
  std::vector<int> edge;                 // each line's index in edges_vertices
  bool any_crease = false;               // a driven or unassigned edge
};

// FOLD's fold angles are degrees, but some writers store radians: every
// given angle of a mountain or valley within ±π, the largest over half a
// degree and one of them not a whole number (3.14159, 1.5708) reads as a
// fold of at most 3.14°, which is named; the values are kept as written.
std::optional<std::string> radians_warning(const io::FoldDocument& doc, const std::vector<Line>& lines,
                                           const std::vector<int>& edge) {
  if (!doc.edges_foldAngle.size()) return std::nullopt;
  double largest = 0;
  int at = -1;
  bool fractional = false;
  for (size_t k = 0; k < lines.size(); ++k) {
    const double a = doc.edges_foldAngle(edge[k]);
    if (!is_driven(lines[k].kind) || !std::isfinite(a)) continue;
    if (std::abs(a) > std::numbers::pi + 1e-6) return std::nullopt;
    fractional = fractional || a != std::round(a);
    if (std::abs(a) > largest) largest = std::abs(a), at = edge[k];
  }
  if (at < 0 || largest <= 0.5 || !fractional) return std::nullopt;
  const std::string value = format_significant(largest, 6);
  return std::string("every mountain and valley edges_foldAngle lies within ±π (largest ") + value +
         " at edges_foldAngle[" + std::to_string(at) + "]): FOLD gives degrees, so they fold at most " + value +
         "°; if the file's writer stored radians, multiply them by 180/π";
}

EdgeLines edge_lines(const io::FoldDocument& doc, const std::vector<Vector2d>& P, const std::string& name,
                     std::vector<std::string>& warnings) {
  const Eigen::Index ne = doc.edges_vertices.rows();
  EdgeLines out;
  const bool has_assignment = !doc.edges_assignment.empty();
  // Without assignments, a fold angle's sign is the assignment (FOLD: "positive
  // for valley folds, negative for mountain folds, and zero for flat,
  // unassigned, and border folds"); without either, every edge is unassigned.
  auto assignment_by_angle = [&](Eigen::Index e) {
    const double angle =
        doc.edges_foldAngle.size() && std::isfinite(doc.edges_foldAngle(e)) ? doc.edges_foldAngle(e) : 0.0;
    return angle > 0 ? 'V' : angle < 0 ? 'M' : 'U';
  };
  int by_sign[2] = {0, 0};  // valleys, mountains
  for (Eigen::Index e = 0; e < ne && !has_assignment; ++e) {
    const char a = assignment_by_angle(e);
    if (a != 'U') ++by_sign[a == 'V' ? 0 : 1];
  }
  if (!has_assignment && by_sign[0] + by_sign[1] > 0)
    warnings.push_back("no edges_assignment: edges read by the sign of edges_foldAngle, " +
                       std::to_string(by_sign[0]) + " as valleys (+), " + std::to_string(by_sign[1]) +
                       " as mountains (-), the other " + std::to_string(ne - by_sign[0] - by_sign[1]) +
                       " as unassigned (U)");
  else if (!has_assignment)
    warnings.push_back("no edges_assignment: every edge read as unassigned (U)");
  std::vector<std::string> sign_mismatch, angle_ignored;
  for (Eigen::Index e = 0; e < ne; ++e) {
    const char a = has_assignment
                       ? static_cast<char>(std::toupper(static_cast<unsigned char>(doc.edges_assignment[e])))
                       : assignment_by_angle(e);
    if (a == 'J') continue;  // join edges only split faces for rendering
    const std::string where = io::json_path("edges_vertices", static_cast<size_t>(e));
    const int i = doc.edges_vertices(e, 0), j = doc.edges_vertices(e, 1);
    if (i == j || P[static_cast<size_t>(i)] == P[static_cast<size_t>(j)])
      throw Error(name, "edge of zero length (vertices " + std::to_string(i) + " and " + std::to_string(j) + ")",
                  where);
    Line l;
    l.points = {P[static_cast<size_t>(i)], P[static_cast<size_t>(j)]};
    l.source = where;
    const std::optional<LineKind> kind = line_kind_of(a);
    if (!kind)
      throw Error(name, std::string("unknown assignment \"") + a + "\"",
                  io::json_path("edges_assignment", static_cast<size_t>(e)));
    l.kind = *kind;
    if (is_driven(l.kind)) {
      const double sign = l.kind == LineKind::Valley ? 1 : -1;
      double angle = sign * 180;
      if (doc.edges_foldAngle.size() && std::isfinite(doc.edges_foldAngle(e))) {
        angle = doc.edges_foldAngle(e);
        if (angle * sign < 0) {
          sign_mismatch.push_back(std::to_string(e));
          angle = -angle;
        }
      }
      l.fold_angle_deg = angle;
    } else if (doc.edges_foldAngle.size() && std::isfinite(doc.edges_foldAngle(e)) &&
               doc.edges_foldAngle(e) != 0) {
      angle_ignored.push_back(std::to_string(e));
    }
    out.any_crease = out.any_crease || is_driven(l.kind) || l.kind == LineKind::Unassigned;
    out.lines.push_back(std::move(l));
    out.ends.push_back({i, j});
    out.edge.push_back(static_cast<int>(e));
  }
  if (const auto w = radians_warning(doc, out.lines, out.edge)) warnings.push_back(*w);
  if (!angle_ignored.empty())
    warnings.push_back("edges_foldAngle ignored on " + std::to_string(angle_ignored.size()) +
                       " edges that are not M or V (first: edges_foldAngle[" + angle_ignored.front() +
                       "]): only mountains and valleys are driven, U creases fold freely; assign M or V to drive "
                       "them");
  if (!sign_mismatch.empty())
    warnings.push_back("edges_foldAngle sign disagrees with the assignment (valley +, mountain -) on " +
                       std::to_string(sign_mismatch.size()) + " edges (first: edges_foldAngle[" +
                       sign_mismatch.front() + "]); the assignment was kept");
  return out;
}

// Scales the lines so the boundary's box (everything's without a boundary) is width_mm wide.
void scale_to_width(CreasePattern& cp, double width_mm, const std::string& name) {
  const bool has_b = cp.has_boundary();
  Eigen::AlignedBox2d box;
  for (const auto& l : cp.lines)
    if (!has_b || l.kind == LineKind::Boundary)
      for (const auto& p : l.points) box.extend(p);
  if (!(box.sizes().x() > 0))
    throw Error(name, "cannot scale to a width: the pattern has no width", "vertices_coords");
  const double s = width_mm / box.sizes().x();
  for (auto& l : cp.lines)
    for (auto& p : l.points) p *= s;
}

// A file that lists its faces but not its edges (FOLD allows either): the
// edges are the faces' sides, each once (the outer face `outer`, from
// outer_face, left out). A side of one face is the sheet's boundary (B); a
// side two faces share has no assignment in the file, so it is unassigned
// (U), as an edge without edges_assignment is. A side of three or more
// faces is not a sheet.
void derive_edges(io::FoldDocument& doc, std::optional<size_t> outer, const std::string& name,
                  std::vector<std::string>& warnings) {
  std::map<std::pair<int, int>, std::vector<size_t>> sides;  // (low, high) vertex -> faces
  std::vector<std::pair<int, int>> order;                    // first appearance
  for (size_t f = 0; f < doc.faces_vertices.size(); ++f) {
    if (f == outer) continue;
    const std::vector<int>& face = doc.faces_vertices[f];
    for (size_t k = 0; k < face.size(); ++k) {
      const int a = face[k], b = face[(k + 1) % face.size()];
      if (a == b)
        throw Error(name, "face repeats vertex " + std::to_string(a) + " on consecutive corners",
                    io::json_path("faces_vertices", f));
      const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
      std::vector<size_t>& of = sides[key];
      if (of.empty()) order.push_back(key);
      of.push_back(f);
      if (of.size() > 2)
        throw Error(name,
                    "the side " + std::to_string(key.first) + "-" + std::to_string(key.second) +
                        " is shared by 3 or more faces (not a sheet)",
                    io::json_path("faces_vertices", f));
    }
  }
  doc.edges_vertices.resize(static_cast<Eigen::Index>(order.size()), 2);
  doc.edges_assignment.clear();
  size_t boundary = 0;
  for (size_t e = 0; e < order.size(); ++e) {
    doc.edges_vertices(static_cast<Eigen::Index>(e), 0) = order[e].first;
    doc.edges_vertices(static_cast<Eigen::Index>(e), 1) = order[e].second;
    const bool outer = sides[order[e]].size() == 1;
    boundary += outer;
    doc.edges_assignment.push_back(outer ? 'B' : 'U');
  }
  warnings.push_back("no edges_vertices: " + std::to_string(order.size()) + " edges taken from faces_vertices, " +
                     std::to_string(boundary) + " on one face read as boundary (B), " +
                     std::to_string(order.size() - boundary) + " between two faces as unassigned (U)");
}

bool has_class(const std::vector<std::string>& classes, const std::string& c) {
  return std::find(classes.begin(), classes.end(), c) != classes.end();
}

// A key frame that is not the crease pattern, with a frame of file_frames
// that is (Rabbit Ear saves a folded model so: the folded key frame, then a
// creasePattern frame with flat vertices_coords inheriting the edges): that
// frame as a document of its own, each key from the nearest frame up its
// frame_inherit chain (frame_parent 0 is the key frame, k is file_frames[k-1]),
// and the index of the frame read. nullopt when there is no such frame.
std::optional<std::pair<io::FoldDocument, size_t>> crease_pattern_frame(const std::string& text,
                                                                        const io::FoldDocument& doc,
                                                                        const std::string& name) {
  if (has_class(doc.frame_classes, "creasePattern")) return std::nullopt;
  size_t chosen = doc.frames.size();
  for (size_t i = 0; i < doc.frames.size() && chosen == doc.frames.size(); ++i)
    if (has_class(doc.frames[i].frame_classes, "creasePattern")) chosen = i;
  if (chosen == doc.frames.size()) return std::nullopt;
  const io::JsonValue root = io::parse_json(text, name);
  const std::vector<io::JsonValue> frames = root.at("file_frames").elements();
  // The chain from the chosen frame up to the first that does not inherit.
  std::vector<io::JsonValue> chain;
  bool reaches_key_frame = false;
  for (size_t k = chosen + 1, steps = 0;; ++steps) {
    if (steps > frames.size())
      throw Error(name, "frame_parent links form a cycle", io::json_path("file_frames", chosen));
    const io::FoldFrame& f = doc.frames[k - 1];
    chain.push_back(frames[k - 1]);
    if (!f.inherit) break;
    const int parent = std::max(f.parent, 0);
    if (parent == 0) {
      reaches_key_frame = true;
      break;
    }
    if (static_cast<size_t>(parent) > frames.size())
      throw Error(name, "frame_parent " + std::to_string(parent) + " is not a frame of this file",
                  io::json_path(io::json_path("file_frames", k - 1), "frame_parent"));
    k = static_cast<size_t>(parent);
  }
  // File metadata always, the key frame's keys when the chain reaches it,
  // then each frame's from the top of the chain down.
  std::map<std::string, std::string> merged;
  for (const std::string& key : root.keys())
    if (key != "file_frames" && (reaches_key_frame || key.starts_with("file_"))) merged[key] = root.at(key).dump();
  for (auto it = chain.rbegin(); it != chain.rend(); ++it)
    for (const std::string& key : it->keys())
      if (key != "frame_parent" && key != "frame_inherit") merged[key] = it->at(key).dump();
  io::JsonWriter w;
  w.begin_object();
  for (const auto& [key, value] : merged) w.key(key).raw(value);
  w.end_object();
  try {
    return std::pair{io::parse_fold(w.text(), name), chosen};
  } catch (const Error& e) {
    throw Error(name, e.what_is_wrong(),
                io::json_path("file_frames", chosen) + " with what it inherits" +
                    (e.where().empty() ? "" : ": " + e.where()));
  }
}

}  // namespace

CreasePattern read_fold_pattern(const std::string& text, const std::string& name, const PatternOptions& options) {
  io::FoldDocument doc = io::parse_fold(text, name);
  std::string frame_note;
  if (auto frame = crease_pattern_frame(text, doc, name)) {
    doc = std::move(frame->first);
    frame_note = "the key frame is not the crease pattern; read " + io::json_path("file_frames", frame->second) +
                 " (frame_classes creasePattern)";
  }
  const Eigen::MatrixXd& X = doc.vertices_coords;
  if (X.rows() == 0) throw Error(name, "no vertices", "vertices_coords");
  if (doc.edges_vertices.rows() == 0 && doc.faces_vertices.empty())
    throw Error(name, "no edges and no faces", "edges_vertices");
  const double to_mm = unit_mm(doc.frame_unit, name);
  const bool labelled_folded = has_class(doc.frame_classes, "foldedForm");

  std::vector<Vector2d> P = sheet_points(X, to_mm, name);
  const std::optional<size_t> outer = refuse_folded(doc, labelled_folded, name, P);
  std::vector<std::string> derived;
  if (doc.edges_vertices.rows() == 0) derive_edges(doc, outer, name, derived);

  CreasePattern cp;
  cp.file = name;
  if (!frame_note.empty()) cp.warnings.push_back(frame_note);
  cp.warnings.insert(cp.warnings.end(), derived.begin(), derived.end());
  if (labelled_folded)
    cp.warnings.push_back("labelled foldedForm but flat and unfolded; read as a crease pattern");
  for (const auto& p : P)
    if (!(p.allFinite() && p.cwiseAbs().maxCoeff() <= kAbsurdMm))
      throw Error(name, "coordinate out of range (|x| > 1e7 mm)", "vertices_coords");

  EdgeLines edges = edge_lines(doc, P, name, cp.warnings);
  cp.lines = joined_edge_chains(std::move(edges.lines), edges.ends, edges.edge);
  if (!edges.any_crease) {
    if (!options.unassigned_when_no_creases)
      throw Error(name,
                  "no creases: every edge is B, F or C; --unassigned-when-no-creases reads the F edges as "
                  "unassigned creases",
                  "edges_assignment");
    for (auto& l : cp.lines)
      if (l.kind == LineKind::Facet) l.kind = LineKind::Unassigned;
    cp.warnings.push_back("no creases: facet edges read as unassigned creases (U)");
  }

  if (options.width_mm > 0)
    scale_to_width(cp, options.width_mm, name);
  else if (auto note = unitless_size_note(doc.frame_unit, P))
    cp.warnings.push_back(*note);
  return cp;
}

}  // namespace cf::pattern
