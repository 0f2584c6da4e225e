#pragma once
// A scene file (JSON) read into what the renderer needs: camera, film,
// lights, materials and meshes. Keys are checked strictly: an unknown key, a
// wrong type or a missing file is a cf::Error naming the scene file and the
// JSON path ("lights[0].radiance"). Paths are relative to the scene file.

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/bsdf.h"
#include "render/paper_bsdf.h"
#include "render/texture.h"

namespace cf::render {

/// Pinhole or thin-lens camera. Either eye/target/up, or auto-framing.
struct CameraDesc {
  Eigen::Vector3d eye{0, -4, 2}, target{0, 0, 0}, up{0, 0, 1};
  double fov_deg = 35;                       ///< vertical field of view
  double aperture = 0;                       ///< lens diameter, scene units; 0: pinhole
  double focus_distance = 0;                 ///< scene units; 0: the distance from eye to target
  bool auto_frame = false;                   ///< frame the meshes' bounding sphere
  Eigen::Vector3d direction{0.35, -1, 0.7};  ///< auto: from target towards the eye
  double margin = 1.1;                       ///< auto: bounding-sphere radius multiplier
};

struct FilmDesc {
  int width = 640, height = 480;  ///< pixels
  int spp = 64;                   ///< samples per pixel
  std::uint64_t seed = 0;
  int max_depth = 8;  ///< scattering events per path
};

/// Lat-long (equirectangular) environment, z up: u = φ/2π with φ = atan2(y, x)
/// (after rotation about z), v = θ/π from +z at the top row. Or a constant.
struct EnvironmentDesc {
  Color constant = Color::Zero();
  std::shared_ptr<const Image> map;  ///< null: constant only
  double intensity = 1;
  double rotation_deg = 0;  ///< about +z, counter-clockwise seen from above
};

/// One-sided emitting parallelogram corner + s·u + t·v, s, t in [0, 1];
/// emits towards u × v (both sides when two_sided).
struct QuadLightDesc {
  Eigen::Vector3d corner, u, v;
  Color radiance;
  bool two_sided = false;
};

/// A distant light of angular diameter angle_deg around `direction` (the
/// direction towards the light). angle 0: a delta light given by irradiance.
struct SunLightDesc {
  Eigen::Vector3d direction;  ///< unit, towards the sun
  Color radiance;             ///< per steradian over the disc (angle > 0)
  Color irradiance;           ///< on a surface facing the sun
  double angle_deg = 0;
};

struct MaterialDesc {
  enum class Type { kDiffuse, kPaper } type = Type::kDiffuse;
  std::string name;
  Color albedo = Color::Constant(0.5);  ///< diffuse
  PaperParams paper;                    ///< paper
  /// Colour textures multiplying the diffuse albedo or paper tint per side (null: none).
  std::shared_ptr<const Texture> front_texture, back_texture;
  /// Scales paper thickness per hit (its red channel); null: none.
  std::shared_ptr<const Texture> thickness_texture;
};

/// A triangle mesh with its material and texture coordinates in [0, 1)
/// (already mapped from the OBJ's vt).
struct MeshObject {
  std::string source;   ///< the OBJ file
  Eigen::MatrixX3d V;   ///< #V by 3
  Eigen::MatrixX3i F;   ///< #F by 3, CCW seen from the front
  Eigen::MatrixX2d UV;  ///< per corner: 3·#F by 2 mapped texture coordinates, or 0 rows
  /// Per corner: 3·#F by 3 unit shading normals (the OBJ's vn, turned to the
  /// face's side), or 0 rows for flat shading. A corner whose vn lies more
  /// than smooth_angle_deg from its face normal keeps the face normal (creases).
  Eigen::MatrixX3d N;
  int material = 0;
};

/// An infinite ground plane (built as a large quad around the meshes).
struct PlaneDesc {
  double height = 0;  ///< offset along `normal`
  Eigen::Vector3d normal{0, 0, 1};
  int material = 0;
};

struct Scene {
  std::filesystem::path file;
  /// Every file the scene read, in reading order: the scene itself, its
  /// meshes (or the --mesh replacement), textures and environment map.
  std::vector<std::filesystem::path> inputs;
  CameraDesc camera;
  FilmDesc film;
  EnvironmentDesc environment;
  std::vector<QuadLightDesc> quads;
  std::vector<SunLightDesc> suns;
  std::vector<MaterialDesc> materials;
  std::vector<MeshObject> meshes;
  std::vector<PlaneDesc> planes;
  /// Bounding sphere of all meshes (planes excluded).
  Eigen::Vector3d bounds_center = Eigen::Vector3d::Zero();
  double bounds_radius = 1;
};

/// Command-line values that replace the scene's.
struct SceneOverrides {
  std::optional<std::filesystem::path> mesh;  ///< replaces objects[0].mesh
  std::optional<int> width, height, spp, max_depth;
  std::optional<std::uint64_t> seed;
};

/// Reads and validates a scene file, loading meshes and textures.
/// Throws cf::Error "FILE: what (json.path)".
Scene load_scene(const std::filesystem::path& file, const SceneOverrides& overrides = {});

/// Builds a scene from JSON text as if read from `file` (for tests and tools).
Scene parse_scene(const std::string& text, const std::filesystem::path& file,
                  const SceneOverrides& overrides = {});

}  // namespace cf::render
