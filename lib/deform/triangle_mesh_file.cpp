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
#include "util/atomic_file.h"
#include "util/error.h"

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

std::string vertex_list(std::initializer_list<int> vs) {
  std::string s;
  for (int v : vs) s += (s.empty() ? "" : ", ") + std::to_string(v);
  return s;
}

struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int root(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(int a, int b) { parent[root(a)] = root(b); }
};

}  // namespace

void check_triangle_mesh(const TriangleMesh& mesh, const std::string& name) {
  const int nv = static_cast<int>(mesh.V.rows());
  const int nf = static_cast<int>(mesh.F.rows());
  if (nf == 0) throw Error(name, "mesh has no faces");
  for (int v = 0; v < nv; ++v)
    if (!mesh.V.row(v).allFinite()) throw Error(name, "coordinate is not finite", "vertex " + std::to_string(v));

  for (int f = 0; f < nf; ++f) {
    const std::string where = "face " + std::to_string(f);
    for (int k = 0; k < 3; ++k)
      if (mesh.F(f, k) < 0 || mesh.F(f, k) >= nv)
        throw Error(name, "vertex index " + std::to_string(mesh.F(f, k)) + " out of range (" + std::to_string(nv) +
                              " vertices)", where);
    const int a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
    if (a == b || b == c || a == c)
      throw Error(name, "degenerate face: repeated vertex (" + vertex_list({a, b, c}) + ")", where);
    const Eigen::Vector3d pa = mesh.V.row(a), pb = mesh.V.row(b), pc = mesh.V.row(c);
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
      const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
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
      throw Error(name, "inconsistently oriented faces", edge + ", faces " + vertex_list({hes[i].face, hes[i + 1].face}));
    i = j;
  }

  // Vertices: the faces around a vertex must form one fan, i.e. their edges
  // opposite the vertex (the link) must be connected.
  std::vector<std::vector<std::array<int, 2>>> link(nv);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) link[mesh.F(f, k)].push_back({mesh.F(f, (k + 1) % 3), mesh.F(f, (k + 2) % 3)});
  std::vector<int> local;
  for (int v = 0; v < nv; ++v) {
    if (link[v].size() < 2) continue;
    local.clear();
    for (const auto& e : link[v]) local.insert(local.end(), e.begin(), e.end());
    std::sort(local.begin(), local.end());
    local.erase(std::unique(local.begin(), local.end()), local.end());
    auto id = [&](int u) { return static_cast<int>(std::lower_bound(local.begin(), local.end(), u) - local.begin()); };
    DisjointSets sets(static_cast<int>(local.size()));
    for (const auto& e : link[v]) sets.join(id(e[0]), id(e[1]));
    for (size_t u = 1; u < local.size(); ++u)
      if (sets.root(static_cast<int>(u)) != sets.root(0))
        throw Error(name, "non-manifold vertex (faces around it form more than one fan)", "vertex " + std::to_string(v));
  }
}

TriangleMesh read_triangle_mesh(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw Error(name, "cannot read (no such file)");
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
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
    mesh.V.row(static_cast<Eigen::Index>(v)) << importer.points[v][0], importer.points[v][1], importer.points[v][2];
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
