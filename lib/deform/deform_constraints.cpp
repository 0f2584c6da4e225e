#include "deform/deform_constraints.h"

#include <cmath>
#include <numbers>
#include <optional>

#include "io/json.h"
#include "util/atomic_file.h"
#include "util/error.h"

namespace cf::deform {
namespace {

using io::JsonValue;

Eigen::Vector3d vec3(const JsonValue& v) {
  const std::vector<double> x = v.numbers(3);
  return {x[0], x[1], x[2]};
}

std::vector<int> indices(const JsonValue& v) {
  std::vector<int> out;
  for (const JsonValue& i : v.elements()) out.push_back(i.index());
  return out;
}

void read_region_keys(const JsonValue& j, ConstraintRegion& region) {
  region.where = j.path();
  const std::optional<JsonValue> vertices = j.find("vertices"), faces = j.find("faces"), box = j.find("box");
  if (vertices) region.vertices = indices(*vertices);
  if (faces) region.faces = indices(*faces);
  if (box) {
    box->allow_keys({"min", "max"});
    const JsonValue min = box->at("min"), max = box->at("max");
    ConstraintRegion::Box b{vec3(min), vec3(max)};
    if ((b.min.array() > b.max.array()).any()) box->fail("box min exceeds max");
    region.boxes.push_back(b);
  }
  if (!vertices && !faces && !box) j.fail("region needs 'vertices', 'faces' or 'box'");
}

HandleTransform read_transform(const JsonValue& j) {
  j.allow_keys({"rotate", "translate"});
  HandleTransform t;
  if (const std::optional<JsonValue> rotate = j.find("rotate")) {
    rotate->allow_keys({"axis", "angle_deg", "center"});
    const JsonValue axis = rotate->at("axis");
    const JsonValue angle = rotate->at("angle_deg");
    t.axis = vec3(axis);
    if (!(t.axis.norm() > 0)) axis.fail("rotation axis is zero");
    t.angle_deg = angle.number();
    if (const std::optional<JsonValue> center = rotate->find("center")) t.center = vec3(*center);
  }
  if (const std::optional<JsonValue> translate = j.find("translate")) t.translate = vec3(*translate);
  return t;
}

}  // namespace

primo::RigidMotion HandleTransform::motion(double fraction) const {
  const primo::RigidMotion rot =
      primo::RigidMotion::about_axis(center, axis, fraction * angle_deg * std::numbers::pi / 180.0);
  return rot.then(primo::RigidMotion::translation(fraction * translate));
}

DeformConstraints parse_deform_constraints(const std::string& text, const std::string& name) {
  const JsonValue j = io::parse_json(text, name);
  j.allow_keys({"fixed", "handles", "substeps"});
  DeformConstraints c;
  c.file = name;
  if (const std::optional<JsonValue> fixed = j.find("fixed")) {
    if (!fixed->is_array()) fixed->fail("expected an array of regions, found " + fixed->type_name());
    for (const JsonValue& f : fixed->elements()) {
      f.allow_keys({"vertices", "faces", "box"});
      ConstraintRegion region;
      read_region_keys(f, region);
      c.fixed.push_back(std::move(region));
    }
  }
  if (const std::optional<JsonValue> handles = j.find("handles")) {
    if (!handles->is_array()) handles->fail("expected an array of handles, found " + handles->type_name());
    for (const JsonValue& h : handles->elements()) {
      h.allow_keys({"vertices", "faces", "box", "transform"});
      ConstraintHandle handle;
      read_region_keys(h, handle.region);
      handle.transform = read_transform(h.at("transform"));
      c.handles.push_back(std::move(handle));
    }
  }
  if (const std::optional<JsonValue> substeps = j.find("substeps"))
    c.substeps = static_cast<int>(substeps->integer(1, 10000));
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
        throw Error(file,
                    "vertex index " + std::to_string(v) + " out of range (" + std::to_string(nv) + " vertices)",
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
        throw Error(file, "handle overlaps a fixed region",
                    region.where + " and " + owner[f] + ", face " + std::to_string(f));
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
