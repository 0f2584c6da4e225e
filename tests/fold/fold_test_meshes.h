#pragma once
// Small mesh.fold documents built in code for the folding tests and the fold
// benchmark: a rectangle with one straight crease, and an annular sector with
// concentric arc creases (the curved crease of the seed's figures). Each is a
// regular grid split into CCW triangles, so every crease is a chain of mesh
// edges and no triangle touches two creases, as curvefold-mesh guarantees.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include "io/fold_document.h"

namespace cf::fold::testing {

/// Fills edges_vertices / edges_assignment / edges_foldAngle from faces;
/// crease(u, v) returns the assignment letter and angle of an interior edge
/// ('F' for an ordinary one), boundary edges get 'B'.
template <typename CreaseOf>
void add_edges(io::FoldDocument& doc, CreaseOf crease) {
  std::map<std::pair<int, int>, int> count;
  std::vector<std::pair<int, int>> order;
  for (const auto& f : doc.faces_vertices)
    for (int k = 0; k < 3; ++k) {
      int a = f[static_cast<size_t>(k)], b = f[static_cast<size_t>((k + 1) % 3)];
      if (a > b) std::swap(a, b);
      if (count[{a, b}]++ == 0) order.push_back({a, b});
    }
  doc.edges_vertices.resize(static_cast<Eigen::Index>(order.size()), 2);
  doc.edges_foldAngle.resize(static_cast<Eigen::Index>(order.size()));
  doc.edges_assignment.clear();
  for (size_t e = 0; e < order.size(); ++e) {
    const auto [a, b] = order[e];
    doc.edges_vertices(static_cast<Eigen::Index>(e), 0) = a;
    doc.edges_vertices(static_cast<Eigen::Index>(e), 1) = b;
    char letter = 'B';
    double angle = 0;
    if (count[{a, b}] == 2) {
      const auto c = crease(a, b);
      letter = c.first;
      angle = c.second;
    }
    doc.edges_assignment.push_back(letter);
    doc.edges_foldAngle(static_cast<Eigen::Index>(e)) = angle;
  }
}

/// Appends triangle (a, b, c) counter-clockwise in the document's 2-D coordinates.
inline void push_ccw(io::FoldDocument& doc, int a, int b, int c) {
  const auto& X = doc.vertices_coords;
  const double cross = (X(b, 0) - X(a, 0)) * (X(c, 1) - X(a, 1)) - (X(b, 1) - X(a, 1)) * (X(c, 0) - X(a, 0));
  if (cross > 0)
    doc.faces_vertices.push_back({a, b, c});
  else
    doc.faces_vertices.push_back({a, c, b});
}

inline io::FoldDocument base_document() {
  io::FoldDocument doc;
  doc.file_creator = "fold tests";
  doc.frame_classes = {"creasePattern"};
  doc.frame_unit = "mm";
  return doc;
}

/// A w × h mm rectangle, nx × ny quads (nx even), crease on x = w/2 with the
/// given letter and signed angle. Diagonals alternate so the mesh is not
/// biased to one direction.
inline io::FoldDocument straight_crease_sheet(int nx, int ny, double w, double h, char letter, double angle) {
  io::FoldDocument doc = base_document();
  doc.vertices_coords.resize((nx + 1) * (ny + 1), 2);
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      doc.vertices_coords(id(i, j), 0) = w * i / nx;
      doc.vertices_coords(id(i, j), 1) = h * j / ny;
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if ((i + j) % 2) {
        push_ccw(doc, a, b, c);
        push_ccw(doc, a, c, d);
      } else {
        push_ccw(doc, a, b, d);
        push_ccw(doc, b, c, d);
      }
    }
  const int mid = nx / 2;
  add_edges(doc, [&](int a, int b) {
    const bool on = a % (nx + 1) == mid && b % (nx + 1) == mid;
    return on ? std::make_pair(letter, angle) : std::make_pair('F', 0.0);
  });
  return doc;
}

/// An annular sector (radii r_in..r_out mm, opening `span_deg` about +x), nr
/// rings × na sectors of quads; ring boundary k (0 < k < nr) is a crease when
/// letters[k] is 'M' or 'V' (angle ±angle_deg), so concentric arcs alternate
/// however the caller likes. Ring spacing is chosen so quads are near square.
inline io::FoldDocument arc_crease_sheet(int nr, int na, double r_in, double r_out, double span_deg,
                                         const std::map<int, char>& letters, double angle_deg) {
  io::FoldDocument doc = base_document();
  doc.vertices_coords.resize((nr + 1) * (na + 1), 2);
  auto id = [&](int k, int i) { return k * (na + 1) + i; };
  const double span = span_deg * std::numbers::pi / 180.0;
  for (int k = 0; k <= nr; ++k) {
    // Geometric radii: quads keep their aspect ratio from inner to outer ring.
    const double r = r_in * std::pow(r_out / r_in, static_cast<double>(k) / nr);
    for (int i = 0; i <= na; ++i) {
      const double phi = -0.5 * span + span * i / na;
      doc.vertices_coords(id(k, i), 0) = r * std::cos(phi);
      doc.vertices_coords(id(k, i), 1) = r * std::sin(phi);
    }
  }
  for (int k = 0; k < nr; ++k)
    for (int i = 0; i < na; ++i) {
      const int a = id(k, i), b = id(k, i + 1), c = id(k + 1, i + 1), d = id(k + 1, i);
      if ((k + i) % 2) {
        push_ccw(doc, a, b, c);
        push_ccw(doc, a, c, d);
      } else {
        push_ccw(doc, a, b, d);
        push_ccw(doc, b, c, d);
      }
    }
  add_edges(doc, [&](int a, int b) {
    const int ka = a / (na + 1), kb = b / (na + 1);
    const auto it = letters.find(ka);
    if (ka == kb && it != letters.end() && (it->second == 'M' || it->second == 'V'))
      return std::make_pair(it->second, it->second == 'V' ? angle_deg : -angle_deg);
    return std::make_pair('F', 0.0);
  });
  return doc;
}

/// Ring count and sector count for an arc sheet of about `faces` triangles
/// with near-square quads.
inline std::pair<int, int> arc_grid_for(int faces, double r_in, double r_out, double span_deg) {
  // Quad aspect: radial step r·ln(ro/ri)/nr vs angular r·span/na → na/nr = span / ln(ro/ri).
  const double ratio = (span_deg * std::numbers::pi / 180.0) / std::log(r_out / r_in);
  const int nr = std::max(2, static_cast<int>(std::lround(std::sqrt(faces / 2.0 / ratio))));
  const int na = std::max(2, static_cast<int>(std::lround(faces / 2.0 / nr)));
  return {nr, na};
}

}  // namespace cf::fold::testing
