#include "deform/deform_constraints.h"

#include <cmath>
#include <initializer_list>
#include <nlohmann/json.hpp>

#include "util/atomic_file.h"
#include "util/error.h"

namespace cf::deform {
namespace {

using nlohmann::json;

// Walks the JSON with the path of every value at hand, so each error names
// exactly where it is ("handles[0].transform.rotate.axis[2]").
class Reader {
 public:
  explicit Reader(std::string file) : m_file(std::move(file)) {}

  [[noreturn]] void fail(const std::string& what, const std::string& where) const {
    throw Error(m_file, what, where.empty() ? "top level" : where);
  }

  void only_keys(const json& j, const std::string& where, std::initializer_list<const char*> keys) const {
    if (!j.is_object()) fail("expected an object", where);
    for (const auto& item : j.items()) {
      bool known = false;
      for (const char* k : keys) known = known || item.key() == k;
      if (!known) fail("unknown key '" + item.key() + "'", join(where, item.key()));
    }
  }

  double number(const json& j, const std::string& where) const {
    if (!j.is_number()) fail("expected a number", where);
    const double x = j.get<double>();
    if (!std::isfinite(x)) fail("number is not finite", where);
    return x;
  }

  Eigen::Vector3d vec3(const json& j, const std::string& where) const {
    if (!j.is_array() || j.size() != 3) fail("expected an array of 3 numbers", where);
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) v[k] = number(j[k], where + "[" + std::to_string(k) + "]");
    return v;
  }

  std::vector<int> indices(const json& j, const std::string& where) const {
    if (!j.is_array()) fail("expected an array of indices", where);
    std::vector<int> out;
    out.reserve(j.size());
    for (size_t i = 0; i < j.size(); ++i) {
      const std::string w = where + "[" + std::to_string(i) + "]";
      if (!j[i].is_number_integer()) fail("expected an integer index", w);
      const auto v = j[i].get<long long>();
      if (v < 0 || v > 2147483647LL) fail("index " + std::to_string(v) + " out of range", w);
      out.push_back(static_cast<int>(v));
    }
    return out;
  }

  static std::string join(const std::string& where, const std::string& key) {
    return where.empty() ? key : where + "." + key;
  }

  const std::string& file() const { return m_file; }

 private:
  std::string m_file;
};

void read_region_keys(const Reader& r, const json& j, const std::string& where, ConstraintRegion& region) {
  region.where = where;
  if (j.contains("vertices")) region.vertices = r.indices(j["vertices"], where + ".vertices");
  if (j.contains("faces")) region.faces = r.indices(j["faces"], where + ".faces");
  if (j.contains("box")) {
    const std::string w = where + ".box";
    r.only_keys(j["box"], w, {"min", "max"});
    if (!j["box"].contains("min")) r.fail("missing key 'min'", w);
    if (!j["box"].contains("max")) r.fail("missing key 'max'", w);
    ConstraintRegion::Box box{r.vec3(j["box"]["min"], w + ".min"), r.vec3(j["box"]["max"], w + ".max")};
    if ((box.min.array() > box.max.array()).any()) r.fail("box min exceeds max", w);
    region.boxes.push_back(box);
  }
  if (!j.contains("vertices") && !j.contains("faces") && !j.contains("box"))
    r.fail("region needs 'vertices', 'faces' or 'box'", where);
}

HandleTransform read_transform(const Reader& r, const json& j, const std::string& where) {
  r.only_keys(j, where, {"rotate", "translate"});
  HandleTransform t;
  if (j.contains("rotate")) {
    const std::string w = where + ".rotate";
    r.only_keys(j["rotate"], w, {"axis", "angle_deg", "center"});
    if (!j["rotate"].contains("axis")) r.fail("missing key 'axis'", w);
    if (!j["rotate"].contains("angle_deg")) r.fail("missing key 'angle_deg'", w);
    t.axis = r.vec3(j["rotate"]["axis"], w + ".axis");
    if (!(t.axis.norm() > 0)) r.fail("rotation axis is zero", w + ".axis");
    t.angle_deg = r.number(j["rotate"]["angle_deg"], w + ".angle_deg");
    if (j["rotate"].contains("center")) t.center = r.vec3(j["rotate"]["center"], w + ".center");
  }
  if (j.contains("translate")) t.translate = r.vec3(j["translate"], where + ".translate");
  return t;
}

}  // namespace

primo::RigidMotion HandleTransform::motion(double fraction) const {
  const primo::RigidMotion rot = primo::RigidMotion::about_axis(center, axis, fraction * angle_deg * M_PI / 180.0);
  return rot.then(primo::RigidMotion::translation(fraction * translate));
}

DeformConstraints parse_deform_constraints(const std::string& text, const std::string& name) {
  Reader r(name);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann's message starts "[json.exception.parse_error.101] parse error at line 1, column 5: ..."
    std::string what = e.what();
    const auto colon = what.find("parse error");
    if (colon != std::string::npos) what = what.substr(colon);
    throw Error(name, "malformed JSON: " + what);
  }
  r.only_keys(j, "", {"fixed", "handles", "substeps"});
  DeformConstraints c;
  c.file = name;
  if (j.contains("fixed")) {
    if (!j["fixed"].is_array()) r.fail("expected an array of regions", "fixed");
    for (size_t i = 0; i < j["fixed"].size(); ++i) {
      const std::string w = "fixed[" + std::to_string(i) + "]";
      r.only_keys(j["fixed"][i], w, {"vertices", "faces", "box"});
      ConstraintRegion region;
      read_region_keys(r, j["fixed"][i], w, region);
      c.fixed.push_back(std::move(region));
    }
  }
  if (j.contains("handles")) {
    if (!j["handles"].is_array()) r.fail("expected an array of handles", "handles");
    for (size_t i = 0; i < j["handles"].size(); ++i) {
      const std::string w = "handles[" + std::to_string(i) + "]";
      const json& h = j["handles"][i];
      r.only_keys(h, w, {"vertices", "faces", "box", "transform"});
      ConstraintHandle handle;
      read_region_keys(r, h, w, handle.region);
      if (!h.contains("transform")) r.fail("missing key 'transform'", w);
      handle.transform = read_transform(r, h["transform"], w + ".transform");
      c.handles.push_back(std::move(handle));
    }
  }
  if (j.contains("substeps")) {
    if (!j["substeps"].is_number_integer() || j["substeps"].get<long long>() < 1 ||
        j["substeps"].get<long long>() > 10000)
      r.fail("expected an integer from 1 to 10000", "substeps");
    c.substeps = j["substeps"].get<int>();
  }
  return c;
}

DeformConstraints read_deform_constraints(const std::filesystem::path& path) {
  return parse_deform_constraints(read_file(path), path.string());
}

namespace {
// Faces of one region, ascending; throws for indices out of range.
std::vector<int> region_faces(const ConstraintRegion& region, const TriangleMesh& mesh, const std::string& file) {
  const int nv = static_cast<int>(mesh.V.rows()), nf = static_cast<int>(mesh.F.rows());
  std::vector<char> in(nf, 0);
  for (size_t i = 0; i < region.faces.size(); ++i) {
    const int f = region.faces[i];
    if (f >= nf)
      throw Error(file, "face index " + std::to_string(f) + " out of range (" + std::to_string(nf) + " faces)",
                  region.where + ".faces[" + std::to_string(i) + "]");
    in[f] = 1;
  }
  if (!region.vertices.empty()) {
    std::vector<char> listed(nv, 0);
    for (size_t i = 0; i < region.vertices.size(); ++i) {
      const int v = region.vertices[i];
      if (v >= nv)
        throw Error(file, "vertex index " + std::to_string(v) + " out of range (" + std::to_string(nv) + " vertices)",
                    region.where + ".vertices[" + std::to_string(i) + "]");
      listed[v] = 1;
    }
    for (int f = 0; f < nf; ++f)
      if (listed[mesh.F(f, 0)] && listed[mesh.F(f, 1)] && listed[mesh.F(f, 2)]) in[f] = 1;
  }
  for (const auto& box : region.boxes)
    for (int f = 0; f < nf; ++f) {
      const Eigen::Vector3d c =
          (mesh.V.row(mesh.F(f, 0)) + mesh.V.row(mesh.F(f, 1)) + mesh.V.row(mesh.F(f, 2))).transpose() / 3.0;
      if ((c.array() >= box.min.array()).all() && (c.array() <= box.max.array()).all()) in[f] = 1;
    }
  std::vector<int> out;
  for (int f = 0; f < nf; ++f)
    if (in[f]) out.push_back(f);
  if (out.empty()) throw Error(file, "region selects no faces", region.where);
  return out;
}
}  // namespace

FaceRoles face_roles(const DeformConstraints& constraints, const TriangleMesh& mesh) {
  const std::string& file = constraints.file;
  FaceRoles roles;
  roles.role.assign(mesh.F.rows(), FaceRoles::kFree);
  std::vector<std::string> owner(mesh.F.rows());
  for (const auto& region : constraints.fixed)
    for (int f : region_faces(region, mesh, file)) {
      if (roles.role[f] == FaceRoles::kFree) ++roles.fixed_faces;
      roles.role[f] = FaceRoles::kFixed;
      owner[f] = region.where;
    }
  for (size_t h = 0; h < constraints.handles.size(); ++h) {
    const auto& region = constraints.handles[h].region;
    for (int f : region_faces(region, mesh, file)) {
      if (roles.role[f] == FaceRoles::kFixed)
        throw Error(file, "handle overlaps a fixed region", region.where + " and " + owner[f] + ", face " + std::to_string(f));
      if (roles.role[f] >= 0 && roles.role[f] != static_cast<int>(h))
        throw Error(file, "handles overlap", owner[f] + " and " + region.where + ", face " + std::to_string(f));
      if (roles.role[f] == FaceRoles::kFree) ++roles.handle_faces;
      roles.role[f] = static_cast<int>(h);
      owner[f] = region.where;
    }
  }
  return roles;
}

}  // namespace cf::deform
