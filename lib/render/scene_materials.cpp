// The "materials" of a scene file: diffuse and paper, with procedural or
// image textures.

#include <memory>

#include "render/scene_reader.h"

namespace cf::render::scene_reader {
namespace {

std::shared_ptr<const Texture> texture(const Context& c, const io::JsonValue& j) {
  if (j.is_string()) return std::make_shared<ImageTexture>(read_image(c.resolve(j.string())));
  Object o(c, j);
  const std::string type = o.string("type");
  auto values = [&](Color& a, Color& b) {
    a = Color::Zero();
    b = Color::Ones();
    if (const auto v = o.get("values")) {
      if (!v->is_array() || v->size() != 2) c.fail("expected two values", o.path("values"));
      a = Object::color((*v)[0]);
      b = Object::color((*v)[1]);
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
    if (const auto n = o.get("cells")) {
      if (n->is_number()) {
        cells.setConstant(positive(c, n->number(), o.path("cells")));
      } else if (n->is_array() && n->size() == 2) {
        for (int i = 0; i < 2; ++i) cells[i] = positive(c, (*n)[static_cast<size_t>(i)].number(), o.path("cells"));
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

void paper(Object& o, PaperParams& p) {
  const Context& c = o.context();
  auto pos = [&](const char* key, double& v) { v = positive(c, o.number(key, v), o.path(key)); };
  auto nonneg = [&](const char* key, double& v) {
    v = o.number(key, v);
    if (!(v >= 0)) c.fail("must not be negative", o.path(key));
  };
  auto in_range = [&](const char* key, double& v, double lo, double hi) {
    v = o.number(key, v);
    if (!(v >= lo && v <= hi))
      c.fail("must be in [" + std::to_string(lo).substr(0, 4) + ", " + std::to_string(hi).substr(0, 4) + "]",
             o.path(key));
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
}

MaterialDesc material(const Context& c, const std::string& name, const io::JsonValue& j) {
  Object o(c, j);
  MaterialDesc m;
  m.name = name;
  const std::string type = o.string("type");
  auto tex = [&](const char* key) -> std::shared_ptr<const Texture> {
    const auto t = o.get(key);
    return t ? texture(c, *t) : nullptr;
  };
  if (type == "diffuse") {
    m.type = MaterialDesc::Type::kDiffuse;
    m.albedo = o.color("albedo", m.albedo);
    if ((m.albedo > 1).any()) c.fail("albedo must not exceed 1", o.path("albedo"));
  } else if (type == "paper") {
    m.type = MaterialDesc::Type::kPaper;
    paper(o, m.paper);
    m.thickness_texture = tex("thickness_texture");
  } else {
    c.fail("unknown material type \"" + type + "\" (paper, diffuse)", o.path("type"));
  }
  m.front_texture = tex("front_texture");
  m.back_texture = tex("back_texture");
  o.finish();
  return m;
}

}  // namespace

std::vector<MaterialDesc> materials(const Context& c, const std::optional<io::JsonValue>& j,
                                    std::map<std::string, int>& index) {
  std::vector<MaterialDesc> out;
  if (!j) return out;
  if (!j->is_object()) c.fail("expected an object of named materials", "materials");
  for (const std::string& name : j->keys()) {
    index[name] = static_cast<int>(out.size());
    out.push_back(material(c, name, j->at(name)));
  }
  return out;
}

double positive(const Context& c, double v, const std::string& where) {
  if (!(v > 0)) c.fail("must be positive", where);
  return v;
}

Eigen::Vector3d unit(const Context& c, const Eigen::Vector3d& v, const std::string& where) {
  if (!(v.norm() > 0)) c.fail("must be a non-zero vector", where);
  return v.normalized();
}

}  // namespace cf::render::scene_reader
