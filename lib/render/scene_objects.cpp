// The "objects" and "ground" of a scene file: meshes read from OBJ files
// (texture coordinates mapped, shading normals checked) and ground planes,
// whose default height is the meshes' lowest point.

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "io/obj_file.h"
#include "render/scene_reader.h"

namespace cf::render::scene_reader {
namespace {

// Maps an OBJ's vt (flat-pattern position, mm) to [0,1]²: an explicit affine
// map, a uniform scale, or by default the bounding box of the vt.
Eigen::MatrixX2d mapped_uv(const io::ObjMesh& mesh, Object& o) {
  if (mesh.FT.rows() == 0 || mesh.UV.rows() == 0) {
    o.get("uv_transform");
    o.get("texture_scale");
    return {};
  }
  Eigen::Matrix<double, 2, 3> A = Eigen::Matrix<double, 2, 3>::Zero();
  if (const auto t = o.get("uv_transform")) {
    if (!t->is_array() || t->size() != 6)
      o.context().fail("expected 6 numbers [a,b,c,d,e,f]: u' = a u + b v + c, v' = d u + e v + f",
                       o.path("uv_transform"));
    for (int i = 0; i < 6; ++i) A(i / 3, i % 3) = (*t)[static_cast<size_t>(i)].number();
    if (o.has("texture_scale"))
      o.context().fail("give uv_transform or texture_scale, not both", o.path("texture_scale"));
  } else if (const auto s = o.get("texture_scale")) {
    const double k = positive(o.context(), s->number(), o.path("texture_scale"));
    A(0, 0) = A(1, 1) = k;
  } else {
    const Eigen::Vector2d lo = mesh.UV.colwise().minCoeff(), hi = mesh.UV.colwise().maxCoeff();
    for (int i = 0; i < 2; ++i) {
      const double ext = hi[i] - lo[i];
      A(i, i) = ext > 0 ? 1 / ext : 1;
      A(i, 2) = -lo[i] * A(i, i);
    }
  }
  Eigen::MatrixX2d uv(mesh.F.rows() * 3, 2);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d t = mesh.UV.row(mesh.FT(f, k)).transpose();
      uv.row(f * 3 + k) = (A.leftCols<2>() * t + A.col(2)).transpose();
    }
  return uv;
}

// Per-corner shading normals from the OBJ's vn ("smooth": false or no vn:
// none). Each is turned to its face's side; one farther than the crease angle
// from the face normal, or degenerate, is replaced by the face normal, so
// sharp folds stay sharp while coarse curved panels shade smooth.
Eigen::MatrixX3d corner_normals(const io::ObjMesh& mesh, Object& o) {
  const bool smooth = o.boolean("smooth", true);
  const double crease = o.number("smooth_angle_deg", 30);
  if (!(crease >= 0 && crease <= 90)) o.context().fail("must be in [0, 90]", o.path("smooth_angle_deg"));
  if (!smooth || mesh.N.rows() == 0 || mesh.FN.rows() != mesh.F.rows()) return {};
  const double cos_crease = std::cos(crease * std::numbers::pi / 180);
  Eigen::MatrixX3d N(mesh.F.rows() * 3, 3);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    Eigen::Vector3d ng = (b - a).cross(c - a);
    ng = ng.norm() > 0 ? Eigen::Vector3d(ng.normalized()) : Eigen::Vector3d(0, 0, 1);
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d n = mesh.N.row(mesh.FN(f, k)).transpose();
      const double len = n.norm();
      n = len > 0 && std::isfinite(len) ? Eigen::Vector3d(n / len) : ng;
      if (n.dot(ng) < 0) n = -n;
      if (n.dot(ng) < cos_crease) n = ng;
      N.row(f * 3 + k) = n.transpose();
    }
  }
  return N;
}

// replaceable: --mesh could stand in for this one (the first mesh, no --mesh
// given), so the message says so: a scene kept without its mesh (a generated
// file) still renders any OBJ.
io::ObjMesh read_mesh(const Context& c, const std::filesystem::path& path, const std::string& where, bool from_cli,
                      bool replaceable) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    if (from_cli) throw Error(path.string(), "cannot read mesh", where);
    c.fail("cannot read mesh \"" + path.string() + "\"" +
               (replaceable ? "; a fold step's OBJ can stand in for it" : ""),
           where);
  }
  return io::read_obj(path);
}

// Stored vertices must be finite whatever the reader accepted: Embree and the
// bounds would silently turn a NaN into a broken image.
void check_finite(const io::ObjMesh& m, const std::filesystem::path& path) {
  if (!m.V.allFinite()) throw Error(path.string(), "vertex coordinates are not finite");
}

}  // namespace

void read_objects(const Context& c, Object& root, const std::map<std::string, int>& material_index,
                  const SceneOverrides& ov, Scene& s) {
  auto material_of = [&](Object& obj) {
    const std::string name = obj.string("material");
    const auto it = material_index.find(name);
    if (it == material_index.end()) c.fail("unknown material \"" + name + "\"", obj.path("material"));
    return it->second;
  };
  // Objects: meshes and planes. Plane heights may default to the meshes'
  // bottom, so they are finished after the meshes are read.
  struct PendingPlane {
    PlaneDesc plane;
    bool has_height;
  };
  std::vector<PendingPlane> planes;
  auto parse_plane = [&](Object& p) {
    PendingPlane pp;
    pp.plane.normal = unit(c, p.vec3("normal", pp.plane.normal), p.path("normal"));
    pp.has_height = p.has("height");
    pp.plane.height = p.number("height", 0);
    pp.plane.material = material_of(p);
    planes.push_back(pp);
  };
  const io::JsonValue objects = root.required("objects");
  if (!objects.is_array() || objects.size() == 0) c.fail("expected a non-empty array", "objects");
  bool mesh_replaced = false;
  for (const io::JsonValue& object : objects.elements()) {
    Object ob(c, object);
    const std::string type = ob.string("type", "mesh");
    if (type == "plane") {
      parse_plane(ob);
    } else if (type == "mesh") {
      const std::string mesh_key = ob.string("mesh");
      const bool replace = ov.mesh && !mesh_replaced;
      const std::filesystem::path path = replace ? *ov.mesh : c.resolve(mesh_key);
      mesh_replaced = mesh_replaced || replace;
      io::ObjMesh mesh = read_mesh(c, path, replace ? "in place of objects[0].mesh" : ob.path("mesh"), replace,
                                   !ov.mesh && s.meshes.empty());
      check_finite(mesh, path);
      MeshObject m;
      m.source = path.string();
      m.material = material_of(ob);
      m.UV = mapped_uv(mesh, ob);
      m.N = corner_normals(mesh, ob);
      const MaterialDesc& mat = s.materials[static_cast<size_t>(m.material)];
      if ((mat.front_texture || mat.back_texture || mat.thickness_texture) && m.UV.rows() == 0)
        c.fail("textured material \"" + mat.name + "\" needs texture coordinates (vt) in " + path.string(),
               ob.path("material"));
      m.V = std::move(mesh.V);
      m.F = std::move(mesh.F);
      s.meshes.push_back(std::move(m));
    } else {
      c.fail("unknown object type \"" + type + "\" (mesh, plane)", ob.path("type"));
    }
    ob.finish();
  }
  if (s.meshes.empty()) c.fail("no mesh among the objects", "objects");
  if (const auto j = root.get("ground")) {
    Object g(c, *j);
    parse_plane(g);
    g.finish();
  }

  // Bounding sphere of the meshes (centre of the box, farthest vertex).
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (const auto& m : s.meshes) {
    lo = lo.cwiseMin(m.V.colwise().minCoeff().transpose());
    hi = hi.cwiseMax(m.V.colwise().maxCoeff().transpose());
  }
  s.bounds_center = (lo + hi) / 2;
  double r = 0;
  for (const auto& m : s.meshes)
    r = std::max(r, (m.V.rowwise() - s.bounds_center.transpose()).rowwise().norm().maxCoeff());
  s.bounds_radius = r > 0 ? r : 1;
  for (auto& pp : planes) {
    if (!pp.has_height) {
      double h = INFINITY;
      for (const auto& m : s.meshes) h = std::min(h, (m.V * pp.plane.normal).minCoeff());
      pp.plane.height = h;
    }
    s.planes.push_back(pp.plane);
  }
}

}  // namespace cf::render::scene_reader
