#include "primo/mesh_topology.h"

#include <Eigen/Geometry>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Utils/GenProg.hh>
#include <algorithm>
#include <array>
#include <string>
#include <tuple>

#include "io/triangle_mesh_check.h"
#include "util/error.h"

namespace cf::primo {
namespace {

struct Traits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<Traits>;

[[noreturn]] void fail(const std::string& what, int face) {
  throw Error("", what, "face " + std::to_string(face));
}

}  // namespace

MeshTopology mesh_topology(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  const int nv = int(V.rows()), nf = int(F.rows());
  // OpenMesh refuses some bad input only with a message on its log: check
  // first, so the error names the face.
  io::check_triangle_mesh(V, F, "");

  TriMesh mesh;
  std::vector<TriMesh::VertexHandle> vh(static_cast<size_t>(nv));
  for (int v = 0; v < nv; ++v) vh[size_t(v)] = mesh.add_vertex(TriMesh::Point(V(v, 0), V(v, 1), V(v, 2)));
  for (int f = 0; f < nf; ++f) {
    const TriMesh::FaceHandle fh = mesh.add_face(vh[size_t(F(f, 0))], vh[size_t(F(f, 1))], vh[size_t(F(f, 2))]);
    if (!fh.is_valid()) fail("non-manifold vertex", f);
    if (fh.idx() != f) fail("face could not be added in order", f);
  }

  MeshTopology out;
  out.face_areas.resize(nf);
  out.vertex_normals = Eigen::MatrixX3d::Zero(nv, 3);
  std::vector<Eigen::Vector3d> face_normal(static_cast<size_t>(nf));
  for (const TriMesh::FaceHandle fh : mesh.faces()) {
    std::array<Eigen::Vector3d, 3> p;
    int k = 0;
    for (const TriMesh::VertexHandle v : mesh.fv_range(fh)) {
      const TriMesh::Point& q = mesh.point(v);
      p[size_t(k++)] = Eigen::Vector3d(q[0], q[1], q[2]);
    }
    const Eigen::Vector3d n2 = (p[1] - p[0]).cross(p[2] - p[0]);  // twice the area times the unit normal
    face_normal[size_t(fh.idx())] = n2;
    out.face_areas(fh.idx()) = 0.5 * n2.norm();
  }
  // Area-weighted vertex normals: the sum of the (area-scaled) face normals
  // around the vertex, in OpenMesh's fixed circulation order. A flat sheet
  // gets the same normal everywhere, which makes the rest prisms coincide.
  for (const TriMesh::VertexHandle v : mesh.vertices()) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    for (const TriMesh::FaceHandle fh : mesh.vf_range(v)) n += face_normal[size_t(fh.idx())];
    const double len = n.norm();
    if (len > 0) {
      out.vertex_normals.row(v.idx()) = n / len;
    } else if (!mesh.is_isolated(v)) {
      // Normals cancelling (a pinched fan): fall back to one face's normal.
      const TriMesh::FaceHandle fh = *mesh.vf_range(v).begin();
      out.vertex_normals.row(v.idx()) = face_normal[size_t(fh.idx())].normalized();
    }
  }
  double total_length = 0;
  for (const TriMesh::EdgeHandle e : mesh.edges()) {
    const TriMesh::HalfedgeHandle h0 = mesh.halfedge_handle(e, 0), h1 = mesh.halfedge_handle(e, 1);
    total_length += mesh.calc_edge_length(e);
    if (mesh.is_boundary(e)) continue;
    InteriorEdge ie;
    ie.face_a = mesh.face_handle(h0).idx();
    ie.face_b = mesh.face_handle(h1).idx();
    ie.v0 = mesh.from_vertex_handle(h0).idx();
    ie.v1 = mesh.to_vertex_handle(h0).idx();
    out.interior_edges.push_back(ie);
  }
  out.mean_edge_length = total_length / double(mesh.n_edges());
  return out;
}

}  // namespace cf::primo
