// The "environment" and "lights" of a scene file: a constant or lat-long
// environment, quad lights (world or bounding-sphere coordinates) and suns.

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <numbers>

#include "render/scene_reader.h"

namespace cf::render::scene_reader {

void read_environment(const Context& c, const io::JsonValue& j, Scene& s) {
  {
    Object e(c, j);
    EnvironmentDesc& env = s.environment;
    env.constant = e.color("constant", Color::Zero());
    if (const auto m = e.get("map")) {
      if (!m->is_string()) c.fail("expected a file name", e.path("map"));
      if (e.has("constant")) c.fail("give constant or map, not both", e.path("map"));
      env.map = std::make_shared<Image>(read_image(c.resolve(m->string())));
    }
    env.intensity = e.number("intensity", 1);
    if (!(env.intensity >= 0)) c.fail("must not be negative", e.path("intensity"));
    env.rotation_deg = e.number("rotation_deg", 0);
    e.finish();
  }
}

void read_lights(const Context& c, const io::JsonValue& j, Scene& s) {
  {
    if (!j.is_array()) c.fail("expected an array", "lights");
    for (const io::JsonValue& light : j.elements()) {
      Object l(c, light);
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
        const double half = sun.angle_deg * std::numbers::pi / 360;
        const double solid_factor = std::numbers::pi * std::sin(half) * std::sin(half);  // E = L π sin²θ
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
}

}  // namespace cf::render::scene_reader
