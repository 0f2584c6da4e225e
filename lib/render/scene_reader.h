#pragma once
// Reading a scene file's parts (internal to lib/render): strict objects on
// io/json.h whose every member must be read, with the scene's number, vector
// and colour conventions, and one reader per part of the scene.

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "io/json.h"
#include "render/scene.h"
#include "util/error.h"

namespace cf::render::scene_reader {

/// The scene file being read: errors name it, relative paths start beside it.
struct Context {
  std::string file;           ///< the scene file, as given
  std::filesystem::path dir;  ///< relative paths start here
  /// Every path resolve() returned is appended here (the files the scene reads).
  std::vector<std::filesystem::path>* inputs = nullptr;
  [[noreturn]] void fail(const std::string& what, const std::string& where) const {
    throw Error(file, what, where);
  }
  std::filesystem::path resolve(const std::string& p) const {
    const std::filesystem::path path(p);
    std::filesystem::path resolved = path.is_absolute() ? path : dir / path;
    if (inputs) inputs->push_back(resolved);
    return resolved;
  }
};

/// A JSON object of the scene; finish() reports the first member never read.
class Object {
 public:
  Object(const Context& c, const io::JsonValue& j) : m_c(c), m_o(j) {}
  const Context& context() const { return m_c; }
  /// JSON path of member `key` ("lights[0].u").
  std::string path(const std::string& key) const { return io::json_path(m_o.value().path(), key); }
  bool has(const std::string& key) const { return m_o.value().find(key).has_value(); }
  std::optional<io::JsonValue> get(const std::string& key) { return m_o.get(key); }
  io::JsonValue required(const std::string& key) { return m_o.required(key); }
  double number(const std::string& key, double fallback) {
    const auto j = get(key);
    return j ? j->number() : fallback;
  }
  /// An integer from min to 2^30.
  int integer(const std::string& key, int fallback, int min) {
    const auto j = get(key);
    if (!j) return fallback;
    if (!j->is_number()) j->fail("expected an integer, found " + j->type_name());
    const double v = j->number();
    if (v != std::floor(v)) j->fail("expected an integer, found " + std::to_string(v));
    if (v < min) j->fail("must be at least " + std::to_string(min));
    if (v > (1 << 30)) j->fail("must be at most " + std::to_string(1 << 30));
    return static_cast<int>(v);
  }
  bool boolean(const std::string& key, bool fallback) {
    const auto j = get(key);
    return j ? j->boolean() : fallback;
  }
  std::string string(const std::string& key) { return required(key).string(); }
  std::string string(const std::string& key, const std::string& fallback) {
    const auto j = get(key);
    return j ? j->string() : fallback;
  }
  static Eigen::Vector3d vec3(const io::JsonValue& j) {
    const std::vector<double> v = j.numbers(3);
    return {v[0], v[1], v[2]};
  }
  Eigen::Vector3d vec3(const std::string& key) { return vec3(required(key)); }
  Eigen::Vector3d vec3(const std::string& key, const Eigen::Vector3d& fallback) {
    const auto j = get(key);
    return j ? vec3(*j) : fallback;
  }
  /// A colour: [r, g, b] or one number for grey; non-negative.
  static Color color(const io::JsonValue& j) {
    const Color c = j.is_number() ? Color::Constant(j.number()) : Color(vec3(j).array());
    if ((c < 0).any()) j.fail("colour must not be negative");
    return c;
  }
  Color color(const std::string& key, const Color& fallback) {
    const auto j = get(key);
    return j ? color(*j) : fallback;
  }
  void finish() const { m_o.finish(); }

 private:
  const Context& m_c;
  io::JsonObject m_o;
};

/// v when positive; "must be positive" at `where` otherwise.
double positive(const Context& c, double v, const std::string& where);
/// v normalised; "must be a non-zero vector" at `where` when zero.
Eigen::Vector3d unit(const Context& c, const Eigen::Vector3d& v, const std::string& where);

/// "materials": named materials in key order, and each name's index.
std::vector<MaterialDesc> materials(const Context& c, const std::optional<io::JsonValue>& j,
                                    std::map<std::string, int>& index);
/// "objects" and "ground": meshes (loaded, --mesh replacing the first) and
/// planes into `s`, and the meshes' bounding sphere.
void read_objects(const Context& c, Object& root, const std::map<std::string, int>& material_index,
                  const SceneOverrides& ov, Scene& s);
/// "environment" into s.environment.
void read_environment(const Context& c, const io::JsonValue& j, Scene& s);
/// "lights" (quads, suns) into `s` (bounds already known).
void read_lights(const Context& c, const io::JsonValue& j, Scene& s);

}  // namespace cf::render::scene_reader
