#include "render/scene.h"

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "io/obj_file.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/resource_limit.h"

namespace cf::render {
namespace {

// A film holds several float channels a pixel (beauty and AOVs): 8192 x 8192
// is gigabytes already.
constexpr ResourceLimit kMaxPixels{"CF_MAX_PIXELS", 8192.0 * 8192.0};
// Samples one render may trace: 1e11 is hours on a workstation.
constexpr ResourceLimit kMaxSamples{"CF_MAX_SAMPLES", 1e11};

using Json = nlohmann::json;
namespace fs = std::filesystem;

struct Context {
  std::string file;  // the scene file, as given
  fs::path dir;      // relative paths start here
  [[noreturn]] void fail(const std::string& what, const std::string& where) const {
    throw Error(file, what, where);
  }
  fs::path resolve(const std::string& p) const {
    const fs::path path(p);
    return path.is_absolute() ? path : dir / path;
  }
};

// A JSON object whose keys must all be read: finish() reports the first key
// nobody asked for, so a typo never silently falls back to a default.
class Object {
 public:
  Object(const Context& c, const Json& j, std::string path) : m_c(c), m_j(j), m_path(std::move(path)) {
    if (!j.is_object()) c.fail("expected an object", m_path.empty() ? "root" : m_path);
  }
  std::string path(const std::string& key) const { return m_path.empty() ? key : m_path + "." + key; }
  const Context& context() const { return m_c; }
  bool has(const std::string& key) const { return m_j.contains(key); }
  const Json* get(const std::string& key) {
    m_used.insert(key);
    const auto it = m_j.find(key);
    return it == m_j.end() ? nullptr : &*it;
  }
  const Json& required(const std::string& key) {
    const Json* j = get(key);
    if (!j) m_c.fail("missing key", path(key));
    return *j;
  }
  double number(const std::string& key, double fallback) {
    const Json* j = get(key);
    return j ? as_number(*j, path(key)) : fallback;
  }
  double as_number(const Json& j, const std::string& where) const {
    if (!j.is_number()) m_c.fail("expected a number", where);
    return j.get<double>();
  }
  int integer(const std::string& key, int fallback, int min) {
    const Json* j = get(key);
    if (!j) return fallback;
    if (!j->is_number_integer()) m_c.fail("expected an integer", path(key));
    if (j->is_number_unsigned() && j->get<unsigned long long>() > (1ull << 30))
      m_c.fail("must be at most " + std::to_string(1 << 30), path(key));
    const auto v = j->get<long long>();
    if (v < min) m_c.fail("must be at least " + std::to_string(min), path(key));
    if (v > 1 << 30) m_c.fail("must be at most " + std::to_string(1 << 30), path(key));
    return static_cast<int>(v);
  }
  bool boolean(const std::string& key, bool fallback) {
    const Json* j = get(key);
    if (!j) return fallback;
    if (!j->is_boolean()) m_c.fail("expected true or false", path(key));
    return j->get<bool>();
  }
  std::string string(const std::string& key) {
    const Json& j = required(key);
    if (!j.is_string()) m_c.fail("expected a string", path(key));
    return j.get<std::string>();
  }
  std::string string(const std::string& key, const std::string& fallback) {
    return has(key) ? string(key) : (get(key), fallback);
  }
  Eigen::Vector3d vec3(const Json& j, const std::string& where) const {
    if (!j.is_array() || j.size() != 3) m_c.fail("expected an array of 3 numbers", where);
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) v[i] = as_number(j[i], where + "[" + std::to_string(i) + "]");
    return v;
  }
  Eigen::Vector3d vec3(const std::string& key) { return vec3(required(key), path(key)); }
  Eigen::Vector3d vec3(const std::string& key, const Eigen::Vector3d& fallback) {
    return has(key) ? vec3(key) : (get(key), fallback);
  }
  /// A colour: [r, g, b] or one number for grey; non-negative.
  Color color(const Json& j, const std::string& where) const {
    Color c = j.is_number() ? Color::Constant(j.get<double>()) : Color(vec3(j, where).array());
    if ((c < 0).any()) m_c.fail("colour must not be negative", where);
    return c;
  }
  Color color(const std::string& key, const Color& fallback) {
    const Json* j = get(key);
    return j ? color(*j, path(key)) : fallback;
  }
  void finish() const {
    for (const auto& [key, value] : m_j.items())
      if (!m_used.count(key)) m_c.fail("unknown key", path(key));
  }

 private:
  const Context& m_c;
  const Json& m_j;
  std::string m_path;
  std::set<std::string> m_used;
};

double positive(const Context& c, double v, const std::string& where) {
  if (!(v > 0)) c.fail("must be positive", where);
  return v;
}

Eigen::Vector3d unit(const Context& c, const Eigen::Vector3d& v, const std::string& where) {
  if (!(v.norm() > 0)) c.fail("must be a non-zero vector", where);
  return v.normalized();
}

std::shared_ptr<const Texture> parse_texture(const Context& c, const Json& j, const std::string& where) {
  if (j.is_string()) return std::make_shared<ImageTexture>(read_image(c.resolve(j.get<std::string>())));
  Object o(c, j, where);
  const std::string type = o.string("type");
  auto values = [&](Color& a, Color& b) {
    a = Color::Zero();
    b = Color::Ones();
    if (const Json* v = o.get("values")) {
      if (!v->is_array() || v->size() != 2) c.fail("expected two values", o.path("values"));
      a = o.color((*v)[0], o.path("values") + "[0]");
      b = o.color((*v)[1], o.path("values") + "[1]");
    }
  };
  std::shared_ptr<const Texture> tex;
  Color a, b;
  if (type == "image") {
    const std::string file = o.string("file");
    const bool linear = o.boolean("linear", false);
    tex = std::make_shared<ImageTexture>(read_image(c.resolve(file), linear));
  } else if (type == "checker") {
    Eigen::Vector2d cells(8, 8);
    if (const Json* n = o.get("cells")) {
      if (n->is_number()) {
        cells.setConstant(positive(c, n->get<double>(), o.path("cells")));
      } else if (n->is_array() && n->size() == 2) {
        for (int i = 0; i < 2; ++i) cells[i] = positive(c, o.as_number((*n)[i], o.path("cells")), o.path("cells"));
      } else {
        c.fail("expected a number or two numbers", o.path("cells"));
      }
    }
    values(a, b);
    tex = std::make_shared<CheckerTexture>(cells, a, b);
  } else if (type == "stripes") {
    const double count = positive(c, o.number("count", 10), o.path("count"));
    const double angle = o.number("angle_deg", 0);
    const double duty = o.number("duty", 0.5);
    if (!(duty >= 0 && duty <= 1)) c.fail("must be in [0, 1]", o.path("duty"));
    values(a, b);
    tex = std::make_shared<StripesTexture>(count, angle, duty, a, b);
  } else if (type == "noise") {
    const double freq = positive(c, o.number("frequency", 8), o.path("frequency"));
    const int octaves = o.integer("octaves", 4, 1);
    const int seed = o.integer("seed", 0, 0);
    values(a, b);
    tex = std::make_shared<NoiseTexture>(freq, octaves, static_cast<std::uint64_t>(seed), a, b);
  } else {
    c.fail("unknown texture type \"" + type + "\" (image, checker, stripes, noise)", o.path("type"));
  }
  o.finish();
  return tex;
}

MaterialDesc parse_material(const Context& c, const std::string& name, const Json& j, const std::string& where) {
  Object o(c, j, where);
  MaterialDesc m;
  m.name = name;
  const std::string type = o.string("type");
  auto texture = [&](const char* key) -> std::shared_ptr<const Texture> {
    const Json* t = o.get(key);
    return t ? parse_texture(c, *t, o.path(key)) : nullptr;
  };
  if (type == "diffuse") {
    m.type = MaterialDesc::Type::kDiffuse;
    m.albedo = o.color("albedo", m.albedo);
    if ((m.albedo > 1).any()) c.fail("albedo must not exceed 1", o.path("albedo"));
  } else if (type == "paper") {
    m.type = MaterialDesc::Type::kPaper;
    PaperParams& p = m.paper;
    auto pos = [&](const char* key, double& v) { v = positive(c, o.number(key, v), o.path(key)); };
    auto nonneg = [&](const char* key, double& v) {
      v = o.number(key, v);
      if (!(v >= 0)) c.fail("must not be negative", o.path(key));
    };
    auto in_range = [&](const char* key, double& v, double lo, double hi) {
      v = o.number(key, v);
      if (!(v >= lo && v <= hi)) c.fail("must be in [" + std::to_string(lo).substr(0, 4) + ", " +
                                            std::to_string(hi).substr(0, 4) + "]", o.path(key));
    };
    pos("thickness", p.thickness);
    nonneg("sigma_s", p.sigma_s);
    nonneg("sigma_a", p.sigma_a);
    if (!(p.sigma_s + p.sigma_a > 0)) c.fail("sigma_s + sigma_a must be positive", o.path("sigma_s"));
    in_range("g_forward", p.g_forward, -0.999, 0.999);
    in_range("g_backward", p.g_backward, -0.999, 0.999);
    in_range("forward_weight", p.forward_weight, 0, 1);
    pos("ior_front", p.ior_front);
    pos("ior_back", p.ior_back);
    in_range("roughness_front", p.roughness_front, 0.001, 1);
    in_range("roughness_back", p.roughness_back, 0.001, 1);
    p.tint_front = o.color("tint_front", p.tint_front);
    p.tint_back = o.color("tint_back", p.tint_back);
    m.thickness_texture = texture("thickness_texture");
  } else {
    c.fail("unknown material type \"" + type + "\" (paper, diffuse)", o.path("type"));
  }
  m.front_texture = texture("front_texture");
  m.back_texture = texture("back_texture");
  o.finish();
  return m;
}

// Maps an OBJ's vt (flat-pattern position, mm) to [0,1]²: an explicit affine
// map, a uniform scale, or by default the bounding box of the vt.
Eigen::MatrixX2d mapped_uv(const io::ObjMesh& mesh, Object& o) {
  if (mesh.FT.rows() == 0 || mesh.UV.rows() == 0) {
    o.get("uv_transform");
    o.get("texture_scale");
    return {};
  }
  Eigen::Matrix<double, 2, 3> A = Eigen::Matrix<double, 2, 3>::Zero();
  if (const Json* t = o.get("uv_transform")) {
    if (!t->is_array() || t->size() != 6) o.context().fail("expected 6 numbers [a,b,c,d,e,f]: u' = a u + b v + c, v' = d u + e v + f", o.path("uv_transform"));
    for (int i = 0; i < 6; ++i) A(i / 3, i % 3) = o.as_number((*t)[i], o.path("uv_transform"));
    if (o.has("texture_scale")) o.context().fail("give uv_transform or texture_scale, not both", o.path("texture_scale"));
  } else if (const Json* s = o.get("texture_scale")) {
    const double k = positive(o.context(), o.as_number(*s, o.path("texture_scale")), o.path("texture_scale"));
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

// replaceable: a command-line mesh could stand in for this one (the first mesh, no --mesh
// given), so the message says so: a scene kept without its mesh (a generated
// file) still renders any OBJ.
io::ObjMesh read_mesh(const Context& c, const fs::path& path, const std::string& where, bool from_cli,
                      bool replaceable) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    if (from_cli) throw Error(path.string(), "cannot read mesh", where);
    c.fail("cannot read mesh \"" + path.string() + "\"" + (replaceable ? "; a fold step's OBJ can stand in for it" : ""), where);
  }
  return io::read_obj(path);
}

// Stored vertices must be finite whatever the reader accepted: Embree and the
// bounds would silently turn a NaN into a broken image.
void check_finite(const io::ObjMesh& m, const fs::path& path) {
  if (!m.V.allFinite()) throw Error(path.string(), "vertex coordinates are not finite");
}

}  // namespace

Scene parse_scene(const std::string& text, const fs::path& file, const SceneOverrides& ov) {
  Context c{file.string(), file.parent_path()};
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::parse_error& e) {
    std::string msg = e.what();
    const auto pos = msg.find("] ");
    if (pos != std::string::npos) msg = msg.substr(pos + 2);
    c.fail("malformed JSON: " + msg, "byte " + std::to_string(e.byte));
  } catch (const Json::exception& e) {  // out_of_range.406: a number beyond a double
    std::string msg = e.what();
    const auto pos = msg.find("] ");
    if (pos != std::string::npos) msg = msg.substr(pos + 2);
    c.fail("malformed JSON: " + msg, "");
  }
  Scene s;
  s.file = file;
  Object o(c, root, "");

  // Film first: its size decides the aspect ratio auto-framing needs.
  if (const Json* j = o.get("film")) {
    Object f(c, *j, "film");
    s.film.width = f.integer("width", s.film.width, 1);
    s.film.height = f.integer("height", s.film.height, 1);
    s.film.spp = f.integer("spp", s.film.spp, 1);
    s.film.seed = static_cast<std::uint64_t>(f.integer("seed", 0, 0));
    s.film.max_depth = f.integer("max_depth", s.film.max_depth, 1);
    f.finish();
  }
  if (ov.width) s.film.width = *ov.width;
  if (ov.height) s.film.height = *ov.height;
  if (ov.spp) s.film.spp = *ov.spp;
  if (ov.seed) s.film.seed = *ov.seed;
  if (ov.max_depth) s.film.max_depth = *ov.max_depth;
  if (s.film.width <= 0 || s.film.height <= 0) c.fail("image has zero area", "film");
  if (s.film.spp <= 0) c.fail("must be positive", "film.spp");
  if (s.film.max_depth <= 0) c.fail("must be positive", "film.max_depth");
  // Refused before any mesh is loaded or pixel traced.
  const double pixels = static_cast<double>(s.film.width) * s.film.height;
  const std::string frame = "a " + std::to_string(s.film.width) + "x" + std::to_string(s.film.height) + " image";
  check_resource(kMaxPixels, pixels, "pixels", frame, c.file);
  check_resource(kMaxSamples, pixels * s.film.spp, "samples", frame + " at " + std::to_string(s.film.spp) + " spp",
                 c.file);

  std::map<std::string, int> material_index;
  if (const Json* j = o.get("materials")) {
    if (!j->is_object()) c.fail("expected an object of named materials", "materials");
    for (const auto& [name, m] : j->items()) {
      material_index[name] = static_cast<int>(s.materials.size());
      s.materials.push_back(parse_material(c, name, m, "materials." + name));
    }
  }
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
  const Json* objects = o.get("objects");
  if (!objects || !objects->is_array() || objects->empty())
    c.fail(objects ? "expected a non-empty array" : "missing key", "objects");
  bool mesh_replaced = false;
  for (size_t i = 0; i < objects->size(); ++i) {
    const std::string where = "objects[" + std::to_string(i) + "]";
    Object ob(c, (*objects)[i], where);
    const std::string type = ob.string("type", "mesh");
    if (type == "plane") {
      parse_plane(ob);
    } else if (type == "mesh") {
      const std::string mesh_key = ob.string("mesh");
      const bool replace = ov.mesh && !mesh_replaced;
      const fs::path path = replace ? *ov.mesh : c.resolve(mesh_key);
      mesh_replaced = mesh_replaced || replace;
      io::ObjMesh mesh =
          read_mesh(c, path, replace ? "in place of objects[0].mesh" : ob.path("mesh"), replace, !ov.mesh && s.meshes.empty());
      check_finite(mesh, path);
      MeshObject m;
      m.source = path.string();
      m.material = material_of(ob);
      m.UV = mapped_uv(mesh, ob);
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
  if (const Json* j = o.get("ground")) {
    Object g(c, *j, "ground");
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

  if (const Json* j = o.get("camera")) {
    Object cam(c, *j, "camera");
    CameraDesc& d = s.camera;
    const bool has_eye = cam.has("eye");
    d.auto_frame = cam.boolean("auto", !has_eye);
    if (d.auto_frame && has_eye) c.fail("give eye or auto, not both", cam.path("eye"));
    if (has_eye) d.eye = cam.vec3("eye");
    d.target = cam.vec3("target", d.auto_frame ? s.bounds_center : d.target);
    d.up = unit(c, cam.vec3("up", d.up), cam.path("up"));
    d.fov_deg = cam.number("fov_deg", d.fov_deg);
    if (!(d.fov_deg > 0 && d.fov_deg < 180)) c.fail("must be in (0, 180)", cam.path("fov_deg"));
    d.aperture = cam.number("aperture", 0);
    if (!(d.aperture >= 0)) c.fail("must not be negative", cam.path("aperture"));
    d.focus_distance = cam.number("focus_distance", 0);
    if (!(d.focus_distance >= 0)) c.fail("must not be negative", cam.path("focus_distance"));
    d.direction = unit(c, cam.vec3("direction", d.direction), cam.path("direction"));
    d.margin = positive(c, cam.number("margin", d.margin), cam.path("margin"));
    cam.finish();
  } else {
    s.camera.auto_frame = true;
    s.camera.target = s.bounds_center;
    s.camera.direction.normalize();
  }
  if (s.camera.auto_frame) {
    // Distance at which the bounding sphere fits the narrower field of view.
    const double aspect = static_cast<double>(s.film.width) / s.film.height;
    const double half_v = s.camera.fov_deg * M_PI / 360;
    const double half_h = std::atan(std::tan(half_v) * aspect);
    const double half = std::min(half_v, half_h);
    const double dist = s.bounds_radius * s.camera.margin / std::sin(half);
    s.camera.eye = s.camera.target + s.camera.direction * dist;
  }
  if ((s.camera.eye - s.camera.target).norm() == 0) c.fail("eye and target coincide", "camera.eye");
  if ((s.camera.eye - s.camera.target).normalized().cross(s.camera.up).norm() < 1e-9)
    c.fail("view direction is parallel to up", "camera.up");

  if (const Json* j = o.get("environment")) {
    Object e(c, *j, "environment");
    EnvironmentDesc& env = s.environment;
    env.constant = e.color("constant", Color::Zero());
    if (const Json* m = e.get("map")) {
      if (!m->is_string()) c.fail("expected a file name", e.path("map"));
      if (e.has("constant")) c.fail("give constant or map, not both", e.path("map"));
      env.map = std::make_shared<Image>(read_image(c.resolve(m->get<std::string>())));
    }
    env.intensity = e.number("intensity", 1);
    if (!(env.intensity >= 0)) c.fail("must not be negative", e.path("intensity"));
    env.rotation_deg = e.number("rotation_deg", 0);
    e.finish();
  }

  if (const Json* j = o.get("lights")) {
    if (!j->is_array()) c.fail("expected an array", "lights");
    for (size_t i = 0; i < j->size(); ++i) {
      Object l(c, (*j)[i], "lights[" + std::to_string(i) + "]");
      const std::string type = l.string("type");
      if (type == "quad") {
        QuadLightDesc q;
        q.corner = l.vec3("corner");
        q.u = l.vec3("u");
        q.v = l.vec3("v");
        q.radiance = l.color("radiance", Color::Zero());
        if (!l.has("radiance")) c.fail("missing key", l.path("radiance"));
        q.two_sided = l.boolean("two_sided", false);
        // "bounds": coordinates in bounding-sphere radii about its centre, so
        // one scene lights any fold step whatever its size.
        const std::string space = l.string("space", "world");
        if (space == "bounds") {
          q.corner = s.bounds_center + q.corner * s.bounds_radius;
          q.u *= s.bounds_radius;
          q.v *= s.bounds_radius;
        } else if (space != "world") {
          c.fail("expected \"world\" or \"bounds\"", l.path("space"));
        }
        if (!(q.u.cross(q.v).norm() > 0)) c.fail("quad has zero area", l.path("u"));
        s.quads.push_back(q);
      } else if (type == "sun" || type == "distant") {
        SunLightDesc sun;
        sun.direction = unit(c, l.vec3("direction"), l.path("direction"));
        sun.angle_deg = l.number("angle_deg", 0);
        if (!(sun.angle_deg >= 0 && sun.angle_deg < 90)) c.fail("must be in [0, 90)", l.path("angle_deg"));
        const bool has_rad = l.has("radiance"), has_irr = l.has("irradiance");
        if (has_rad == has_irr) c.fail("give radiance or irradiance", l.path(has_rad ? "irradiance" : "radiance"));
        const double half = sun.angle_deg * M_PI / 360;
        const double solid_factor = M_PI * std::sin(half) * std::sin(half);  // E = L π sin²θ
        if (has_rad) {
          if (sun.angle_deg == 0) c.fail("a sun of angle 0 needs irradiance", l.path("radiance"));
          sun.radiance = l.color("radiance", Color::Zero());
          sun.irradiance = sun.radiance * solid_factor;
        } else {
          sun.irradiance = l.color("irradiance", Color::Zero());
          sun.radiance = sun.angle_deg > 0 ? Color(sun.irradiance / solid_factor) : Color::Zero();
        }
        s.suns.push_back(sun);
      } else {
        c.fail("unknown light type \"" + type + "\" (quad, sun)", l.path("type"));
      }
      l.finish();
    }
  }
  o.finish();
  return s;
}

Scene load_scene(const fs::path& file, const SceneOverrides& overrides) {
  return parse_scene(read_file(file), file, overrides);
}

}  // namespace cf::render
