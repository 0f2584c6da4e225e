#include "fold/fold_mesh.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "util/error.h"
#include "util/number_format.h"

namespace cf::fold {
namespace {

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

std::string at(const char* array, Eigen::Index i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

}  // namespace

int FoldMesh::num_driven() const {
  int n = 0;
  for (EdgeRole r : role) n += r == EdgeRole::kDriven;
  return n;
}

FoldMesh fold_mesh_from_document(const io::FoldDocument& doc, const std::string& name) {
  auto fail = [&](const std::string& what, const std::string& where) -> void { throw Error(name, what, where); };
  FoldMesh m;
  m.name = name;
  m.source = doc;

  const Eigen::Index nv = doc.vertices_coords.rows();
  if (nv == 0) fail("no vertices_coords", "vertices_coords");
  if (doc.faces_vertices.empty())
    fail("no faces_vertices (a mesh.fold from curvefold-mesh has triangles)", "faces_vertices");
  if (doc.edges_vertices.rows() == 0) fail("no edges_vertices", "edges_vertices");
  if (doc.edges_assignment.empty()) fail("no edges_assignment", "edges_assignment");

  // Flat coordinates: 2-D, or 3-D with every z exactly 0 (some writers pad).
  m.flat = doc.vertices_coords.leftCols(2);
  if (doc.vertices_coords.cols() == 3)
    for (Eigen::Index v = 0; v < nv; ++v)
      if (doc.vertices_coords(v, 2) != 0)
        fail("vertex is not flat (z = " + format_number(doc.vertices_coords(v, 2)) +
                 "): curvefold-fold folds a flat mesh.fold, not a folded form",
             at("vertices_coords", v) + "[2]");
  m.V = Eigen::MatrixX3d::Zero(nv, 3);
  m.V.leftCols(2) = m.flat;

  const Eigen::Index nf = static_cast<Eigen::Index>(doc.faces_vertices.size());
  m.F.resize(nf, 3);
  for (Eigen::Index f = 0; f < nf; ++f) {
    const auto& face = doc.faces_vertices[static_cast<size_t>(f)];
    if (face.size() != 3)
      fail("face has " + std::to_string(face.size()) + " vertices; mesh.fold must be triangles",
           at("faces_vertices", f));
    for (int k = 0; k < 3; ++k) m.F(f, k) = face[static_cast<size_t>(k)];
    if (m.F(f, 0) == m.F(f, 1) || m.F(f, 1) == m.F(f, 2) || m.F(f, 0) == m.F(f, 2))
      fail("face repeats a vertex", at("faces_vertices", f));
    const Eigen::Vector2d a = m.flat.row(m.F(f, 0)), b = m.flat.row(m.F(f, 1)), c = m.flat.row(m.F(f, 2));
    const Eigen::Vector2d u = b - a, w = c - a;
    const double area2 = u.x() * w.y() - u.y() * w.x();
    const double scale = std::max({u.squaredNorm(), w.squaredNorm(), (c - b).squaredNorm()});
    if (!(area2 > 1e-12 * scale)) {
      if (area2 < -1e-12 * scale)
        fail("face is clockwise; mesh.fold triangles are counter-clockwise", at("faces_vertices", f));
      fail("face is degenerate (zero area)", at("faces_vertices", f));
    }
  }
  std::vector<bool> used(static_cast<size_t>(nv), false);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) used[static_cast<size_t>(m.F(f, k))] = true;
  for (Eigen::Index v = 0; v < nv; ++v)
    if (!used[static_cast<size_t>(v)]) fail("vertex belongs to no face", at("vertices_coords", v));

  const Eigen::Index ne = doc.edges_vertices.rows();
  m.E = doc.edges_vertices;
  m.assignment = doc.edges_assignment;
  std::unordered_map<std::uint64_t, int> edge_of;
  edge_of.reserve(static_cast<size_t>(ne) * 2);
  for (Eigen::Index e = 0; e < ne; ++e)
    if (!edge_of.emplace(edge_key(m.E(e, 0), m.E(e, 1)), static_cast<int>(e)).second)
      fail("edge repeats an earlier edge", at("edges_vertices", e));

  m.edge_faces = Eigen::MatrixX2i::Constant(ne, 2, -1);
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      const auto it = edge_of.find(edge_key(a, b));
      if (it == edge_of.end())
        fail("face edge " + std::to_string(a) + "-" + std::to_string(b) + " is not in edges_vertices",
             at("faces_vertices", f));
      const int e = it->second;
      const int side = m.E(e, 0) == a ? 0 : 1;
      if (m.edge_faces(e, side) != -1)
        fail("edge has more than one face on the same side (overlapping or non-manifold faces " +
                 std::to_string(m.edge_faces(e, side)) + " and " + std::to_string(f) + ")",
             at("edges_vertices", e));
      m.edge_faces(e, side) = static_cast<int>(f);
    }

  m.target_deg = Eigen::VectorXd::Zero(ne);
  m.role.assign(static_cast<size_t>(ne), EdgeRole::kFlat);
  for (Eigen::Index e = 0; e < ne; ++e) {
    const int faces = (m.edge_faces(e, 0) >= 0) + (m.edge_faces(e, 1) >= 0);
    if (faces == 0) fail("edge belongs to no face", at("edges_vertices", e));
    const char a = m.assignment[static_cast<size_t>(e)];
    if (faces == 1) {
      m.role[static_cast<size_t>(e)] = EdgeRole::kBoundary;
      continue;
    }
    if (a == 'C')
      fail("cut has faces on both sides; mesh.fold must split the sheet along cuts", at("edges_assignment", e));
    if (a == 'U') m.role[static_cast<size_t>(e)] = EdgeRole::kFreeHinge;
    if (a != 'M' && a != 'V') continue;
    const double sign = a == 'V' ? 1.0 : -1.0;
    double angle = doc.edges_foldAngle.size() ? doc.edges_foldAngle(e) : std::nan("");
    if (std::isnan(angle)) angle = sign * 180.0;  // FOLD: a missing angle means folded flat
    if (angle * sign < 0)
      fail(std::string(a == 'V' ? "valley" : "mountain") + " crease has fold angle " + format_number(angle) +
               " of the wrong sign (valley +, mountain −)",
           at("edges_foldAngle", e));
    m.target_deg(e) = angle;
    m.role[static_cast<size_t>(e)] = EdgeRole::kDriven;
  }
  if (m.num_driven() == 0)
    fail("no mountain or valley crease between two faces: nothing to fold", "edges_assignment");
  // A drawing whose creases are all at opacity 0 (or edges_foldAngle 0) has
  // no angle to schedule: refused here rather than dividing by it.
  if (m.target_deg.cwiseAbs().maxCoeff() == 0)
    fail("every mountain and valley crease has a 0° target: nothing to fold", "edges_foldAngle");
  return m;
}

FoldMesh read_fold_mesh(const std::filesystem::path& path) {
  return fold_mesh_from_document(io::read_fold(path), path.string());
}

}  // namespace cf::fold
