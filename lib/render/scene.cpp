#include "render/scene.h"

// A scene file read part by part: film (its size decides auto-framing's
// aspect), materials, objects (the meshes' bounds place "bounds" lights and
// the auto camera), camera, environment, lights. The parts' readers live in
// scene_materials.cpp, scene_objects.cpp and scene_lights.cpp.

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "render/scene_reader.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/resource_limit.h"

namespace cf::render {
namespace {

using scene_reader::Context;
using scene_reader::Object;
using scene_reader::positive;
using scene_reader::unit;

// A film holds several float channels a pixel (beauty and AOVs): 8192 x 8192
// is gigabytes already.
constexpr ResourceLimit kMaxPixels{"CF_MAX_PIXELS", 8192.0 * 8192.0};
// Samples one render may trace: 1e11 is hours on a workstation.
constexpr ResourceLimit kMaxSamples{"CF_MAX_SAMPLES", 1e11};

void read_film(const Context& c, Object& root, const SceneOverrides& ov, Scene& s) {
  // Film first: its size decides the aspect ratio auto-framing needs.
  if (const auto j = root.get("film")) {
    Object f(c, *j);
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
}

void read_camera(const Context& c, Object& root, Scene& s) {
  if (const auto j = root.get("camera")) {
    Object cam(c, *j);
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
    const double half_v = s.camera.fov_deg * std::numbers::pi / 360;
    const double half_h = std::atan(std::tan(half_v) * aspect);
    const double half = std::min(half_v, half_h);
    const double dist = s.bounds_radius * s.camera.margin / std::sin(half);
    s.camera.eye = s.camera.target + s.camera.direction * dist;
  }
  if ((s.camera.eye - s.camera.target).norm() == 0) c.fail("eye and target coincide", "camera.eye");
  if ((s.camera.eye - s.camera.target).normalized().cross(s.camera.up).norm() < 1e-9)
    c.fail("view direction is parallel to up", "camera.up");
}

}  // namespace

Scene parse_scene(const std::string& text, const std::filesystem::path& file, const SceneOverrides& ov) {
  Scene s;
  s.file = file;
  s.inputs.push_back(file);
  if (ov.mesh) s.inputs.push_back(*ov.mesh);
  const Context c{file.string(), file.parent_path(), &s.inputs};
  Object root(c, io::parse_json(text, c.file));
  read_film(c, root, ov, s);
  std::map<std::string, int> material_index;
  s.materials = scene_reader::materials(c, root.get("materials"), material_index);
  scene_reader::read_objects(c, root, material_index, ov, s);
  read_camera(c, root, s);
  if (const auto j = root.get("environment")) scene_reader::read_environment(c, *j, s);
  if (const auto j = root.get("lights")) scene_reader::read_lights(c, *j, s);
  root.finish();
  return s;
}

Scene load_scene(const std::filesystem::path& file, const SceneOverrides& overrides) {
  return parse_scene(read_file(file), file, overrides);
}

}  // namespace cf::render
