#include "deform/triangle_mesh_file.h"

#include <Eigen/Geometry>
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/ImporterT.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <system_error>

#include "io/obj_file.h"
#include "io/triangle_mesh_check.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/text.h"

namespace cf::deform {
namespace {

using OmMesh = OpenMesh::PolyMesh_ArrayKernelT<OpenMesh::DefaultTraitsDouble>;

// OpenMesh's own importer repairs what it cannot store (it duplicates the
// vertices of a non-manifold face and drops faces with repeated vertices),
// which would silently change vertex order and count. This one records the
// file's vertices and faces exactly as the reader delivers them, then lets the
// base importer do its work so the reader's handles stay valid.
class RecordingImporter : public OpenMesh::IO::ImporterT<OmMesh> {
 public:
  explicit RecordingImporter(OmMesh& mesh) : ImporterT<OmMesh>(mesh) {}

  OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3f& p) override {
    return record(ImporterT<OmMesh>::add_vertex(p), {p[0], p[1], p[2]});
  }
  OpenMesh::VertexHandle add_vertex(const OpenMesh::Vec3d& p) override {
    return record(ImporterT<OmMesh>::add_vertex(p), {p[0], p[1], p[2]});
  }
  // The PLY reader adds blank vertices, then sets their points.
  OpenMesh::VertexHandle add_vertex() override { return record(ImporterT<OmMesh>::add_vertex(), {0, 0, 0}); }
  void set_point(OpenMesh::VertexHandle vh, const OpenMesh::Vec3f& p) override {
    ImporterT<OmMesh>::set_point(vh, p);
    const int raw = raw_index(vh);
    if (raw >= 0) points[static_cast<size_t>(raw)] = {p[0], p[1], p[2]};
  }
  OpenMesh::FaceHandle add_face(const VHandles& vs) override {
    std::vector<int> face;
    face.reserve(vs.size());
    for (const auto& vh : vs) face.push_back(raw_index(vh));
    faces.push_back(std::move(face));
    return ImporterT<OmMesh>::add_face(vs);
  }

  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<int>> faces;

 private:
  int raw_index(OpenMesh::VertexHandle vh) const {
    const int h = vh.idx();
    return h >= 0 && h < static_cast<int>(raw_of_handle.size()) ? raw_of_handle[static_cast<size_t>(h)] : -1;
  }
  OpenMesh::VertexHandle record(OpenMesh::VertexHandle vh, std::array<double, 3> p) {
    if (vh.idx() >= static_cast<int>(raw_of_handle.size())) raw_of_handle.resize(vh.idx() + 1, -1);
    raw_of_handle[vh.idx()] = static_cast<int>(points.size());
    points.push_back(p);
    return vh;
  }
  // Mesh vertex handle -> index in the file (-1 for copies the importer made).
  std::vector<int> raw_of_handle;
};

}  // namespace

void check_triangle_mesh(const TriangleMesh& mesh, const std::string& name) {
  io::check_triangle_mesh(mesh.V, mesh.F, name);
}

TriangleMesh read_triangle_mesh(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(name, "cannot read (no such file)");
  const std::string ext = lowercase(path.extension().string());
  if (ext != ".obj" && ext != ".off" && ext != ".ply" && ext != ".stl" && ext != ".om")
    throw Error(name, "unknown mesh format '" + ext + "' (expected .obj, .off, .ply, .stl or .om)");

  TriangleMesh mesh;
  if (ext == ".obj") {
    // OpenMesh's OBJ reader parses single precision and drops faces with a
    // repeated vertex; the project's reader keeps doubles and every face.
    io::ObjMesh obj = io::read_obj(path);
    mesh.V = std::move(obj.V);
    mesh.F = std::move(obj.F);
    check_triangle_mesh(mesh, name);
    return mesh;
  }

  check_input_file(path);
  OmMesh om;
  RecordingImporter importer(om);
  OpenMesh::IO::Options opt;
  // OpenMesh reports details on its own stream; ours is the one-line error.
  omerr().disable();
  omlog().disable();
  const bool ok = OpenMesh::IO::IOManager().read(name, importer, opt);
  omerr().enable();
  if (!ok) throw Error(name, "cannot read as a mesh (OpenMesh's " + ext.substr(1) + " reader failed)");
  if (importer.points.empty()) throw Error(name, "mesh has no vertices");

  mesh.V.resize(static_cast<Eigen::Index>(importer.points.size()), 3);
  for (size_t v = 0; v < importer.points.size(); ++v)
    mesh.V.row(static_cast<Eigen::Index>(v)) << importer.points[v][0], importer.points[v][1],
        importer.points[v][2];
  std::vector<std::array<int, 3>> tris;
  for (size_t f = 0; f < importer.faces.size(); ++f) {
    const auto& poly = importer.faces[f];
    if (poly.size() < 3) throw Error(name, "face with fewer than 3 vertices", "face " + std::to_string(f));
    for (size_t k = 1; k + 1 < poly.size(); ++k) tris.push_back({poly[0], poly[k], poly[k + 1]});
  }
  mesh.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (size_t f = 0; f < tris.size(); ++f)
    mesh.F.row(static_cast<Eigen::Index>(f)) << tris[f][0], tris[f][1], tris[f][2];
  check_triangle_mesh(mesh, name);
  return mesh;
}

std::string triangle_mesh_obj_text(const TriangleMesh& mesh, const std::vector<std::string>& comments) {
  io::ObjMesh obj;
  obj.V = mesh.V;
  obj.F = mesh.F;
  obj.comments = comments;
  return io::obj_text(obj);
}

void write_triangle_mesh_obj(const std::filesystem::path& path, const TriangleMesh& mesh,
                             const std::vector<std::string>& comments) {
  io::ObjMesh obj;
  obj.V = mesh.V;
  obj.F = mesh.F;
  obj.comments = comments;
  io::write_obj(path, obj);
}

}  // namespace cf::deform
