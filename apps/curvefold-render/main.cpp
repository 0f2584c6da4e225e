// curvefold-render SCENE.json -o OUT.exr: path-traces a scene (any OBJ, e.g.
// one fold step with --mesh) to an OpenEXR frame with AOVs, and optionally an
// sRGB PNG preview. Command-line values override the scene's.

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "common/app_main.h"
#include "common/option_checks.h"
#include "render/exr_output.h"
#include "render/integrator.h"
#include "render/png_output.h"
#include "render/scene.h"
#include "util/atomic_file.h"
#include "util/depfile.h"

namespace {

// "WxH" with whole numbers in [1, 2^30]; false otherwise.
bool parse_size(const std::string& text, int& w, int& h) {
  const auto x = text.find('x');
  auto num = [](std::string_view s, int& v) {
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    return r.ec == std::errc() && r.ptr == s.data() + s.size() && v >= 1 && v <= (1 << 30);
  };
  return x != std::string::npos && num(std::string_view(text).substr(0, x), w) &&
         num(std::string_view(text).substr(x + 1), h);
}

CLI::Validator image_size() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        int w = 0, h = 0;
        return parse_size(value, w, h) ? "" : "must be WxH in whole pixels, got \"" + value + "\"";
      },
      "");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Path-trace a curvefold scene to OpenEXR (beauty + albedo, normal, depth AOVs)."};
  std::string scene_file, exr_file, png_file, depfile, mesh, size, crop;
  std::optional<int> spp, max_depth;
  std::optional<std::uint64_t> seed;
  double exposure = 0;
  int threads = 0;
  bool half = false, trace_all = false;
  using namespace cf::app;
  app.add_option("SCENE", scene_file, "scene JSON")->required()->check(existing_file());
  // Outputs are checked before rendering, so a bad path fails in a second, not after the render.
  app.add_option("-o,--output", exr_file, "OpenEXR frame to write")->required()->check(writable_file());
  app.add_option("--mesh", mesh, "OBJ replacing the first object's mesh (e.g. a fold step)")
      ->check(existing_file());
  app.add_option("--png", png_file, "also write an sRGB tone-mapped PNG preview")->check(writable_file());
  app.add_option("--depfile", depfile,
                 "also write a make rule: the outputs depend on every file the scene read (meshes, textures)")
      ->check(writable_file());
  app.add_option("--exposure", exposure, "PNG exposure in stops (EV)")
      ->capture_default_str()
      ->check(number_in(-100, 100, "EV"));
  app.add_option("--spp", spp, "samples per pixel")->check(integer_in(1, 1 << 30));
  app.add_option("--seed", seed, "random seed");
  app.add_option("--size", size, "image size WxH in pixels")->check(image_size());
  app.add_option("--crop", crop,
                 "render only pixels X0,Y0,X1,Y1 (X1, Y1 exclusive); the EXR keeps the full display window");
  app.add_option("--threads", threads, "worker threads (0: all cores)")
      ->capture_default_str()
      ->check(integer_in(0, 1024));
  app.add_option("--max-depth", max_depth, "scattering events per path")->check(integer_in(1, 10000));
  app.add_flag("--half", half, "write 16-bit half floats instead of 32-bit floats");
  app.add_flag("--trace-all-camera-rays", trace_all,
               "send Embree even the camera rays of pixels nothing can be seen in (same image; for comparisons)");
  return run_app("curvefold-render", app, argc, argv, [&] {
    cf::render::SceneOverrides ov;
    if (!mesh.empty()) ov.mesh = mesh;
    if (!size.empty()) {
      int w = 0, h = 0;
      parse_size(size, w, h);
      ov.width = w;
      ov.height = h;
    }
    ov.spp = spp;
    ov.seed = seed;
    ov.max_depth = max_depth;
    const cf::render::Scene scene = cf::render::load_scene(scene_file, ov);
    cf::render::RenderOptions options;
    options.threads = threads;
    options.trace_all_camera_rays = trace_all;
    if (!crop.empty()) options.crop = cf::render::parse_crop(crop, scene.film.width, scene.film.height, "--crop");

    // A killed render of these outputs left its temporary files; a live one keeps its own.
    for (const std::string& out : {exr_file, png_file, depfile})
      if (!out.empty()) cf::remove_stale_temps(out);

    const cf::render::Renderer renderer(scene);
    cf::render::RenderStats stats;
    const cf::render::Film film = renderer.render(options, &stats);
    cf::render::write_exr(exr_file, film, {.half = half});
    if (!png_file.empty()) cf::render::write_png(png_file, film, {.exposure = exposure});
    if (!depfile.empty()) {
      std::vector<std::filesystem::path> outputs{exr_file};
      if (!png_file.empty()) outputs.emplace_back(png_file);
      cf::write_depfile(depfile, outputs, scene.inputs);
    }
    const double s = std::max(stats.seconds, 1e-9);
    std::fprintf(stderr,
                 "curvefold-render: %lld samples in %.2f s: %.4g samples/s, %.4g rays/s; %.4g samples/CPU-s; "
                 "%.4f of camera rays untraced\n",
                 static_cast<long long>(stats.samples), stats.seconds, static_cast<double>(stats.samples) / s,
                 static_cast<double>(stats.rays) / s,
                 static_cast<double>(stats.samples) / std::max(stats.cpu_seconds, 1e-9),
                 static_cast<double>(stats.camera_rays_untraced) /
                     static_cast<double>(std::max<std::int64_t>(stats.samples, 1)));
    return 0;
  });
}
