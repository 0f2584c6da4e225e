#pragma once
// Unidirectional path tracing: next-event estimation to one light per vertex
// (chosen by power) and BSDF sampling, combined by multiple importance
// sampling (power heuristic); Russian roulette after three bounces. Tiles run on oneTBB with
// flush-to-zero on; a pixel's samples are traced together, their rays sent to
// Embree in batches of that pixel alone (camera rays as packets); every number
// is drawn from a per-(pixel, sample) counter hash, so a pixel is the same
// bits whatever the threads, tiles or crop.

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "render/accel.h"
#include "render/film.h"
#include "render/lights.h"
#include "render/scene.h"

namespace cf::render {

struct RenderOptions {
  int threads = 0;                ///< worker threads; 0: all cores
  std::optional<PixelRect> crop;  ///< pixels to render; none: the whole image
  bool next_event = true;         ///< light sampling + MIS (off: BSDF sampling only, for tests)
  bool progress = true;           ///< report on stderr
  int tile_size = 16;             ///< pixels per tile side
  /// When set, camera and bounce rays (not shadow rays) are appended here,
  /// for the benchmark's replay through Embree alone.
  std::vector<RawRay>* record = nullptr;
  /// Send every camera ray to Embree, as Mitsuba does, even those of pixels
  /// no triangle or light can reach (same image bits; for the comparison).
  bool trace_all_camera_rays = false;
};

struct RenderStats {
  double seconds = 0;
  double cpu_seconds = 0;    ///< process CPU time during the render (all threads)
  std::int64_t samples = 0;  ///< pixel samples (pixels · spp)
  std::int64_t rays = 0;     ///< all rays traced: camera, bounce and shadow
  std::int64_t shadow_rays = 0;
  /// Camera rays answered without Embree (their pixels cannot meet
  /// anything); counted in rays and samples all the same.
  std::int64_t camera_rays_untraced = 0;
};

/// The BVH, lights and camera of one scene, built once and rendered any
/// number of times. The scene must outlive the renderer.
class Renderer {
 public:
  explicit Renderer(const Scene& scene, LightChoice light_choice = LightChoice::kPower);
  ~Renderer();

  /// Renders the options' window of the scene's film.
  Film render(const RenderOptions& options, RenderStats* stats = nullptr) const;
  /// The acceleration structure every ray goes through (for the benchmark).
  const Accel& accel() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m;
};

}  // namespace cf::render
