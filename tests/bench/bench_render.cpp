// curvefold-bench-render: path-tracer throughput on a folded sheet of paper
// (~20k triangles, paper BSDF, studio lights), against Embree alone tracing
// the same rays. The camera and bounce rays of a first pass are recorded and
// replayed through rtcIntersect1 with nothing else per ray: the ratio says
// how much of the time goes into everything that is not ray traversal
// (sampling, BSDF evaluation, shadow rays count as rays). Runs at 1 thread
// and at all threads; each ratio is given per wall second and per CPU-second
// (steadier when other processes share the cores). The last line is JSON.
// curvefold-bench-render [WIDTH [SPP]]: 320 pixels across (3/4 of it down)
// and 8 samples per pixel by default. Options are checked before any work
// (--help lists them); a bad one is a line on stderr and exit 2.

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <string>
#include <thread>

#include "common/app_main.h"
#include "common/option_checks.h"
#include "render/integrator.h"
#include "render/scene.h"
#include "test_meshes.h"
#include "util/cpu_timer.h"
#include "util/timer.h"

namespace {

using namespace cf::render;

// Rays per wall second; cpu_rate: per CPU-second of the process.
double raw_rays_per_s(const Accel& accel, const std::vector<RawRay>& rays, int threads, std::int64_t& hits,
                      double& cpu_rate) {
  tbb::task_arena arena(threads);
  std::atomic<std::int64_t> h{0};
  const cf::Timer t;
  const cf::CpuTimer cpu;
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, rays.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
      h += accel.intersect_raw(rays, r.begin(), r.end());
    });
  });
  const double s = t.seconds();
  cpu_rate = static_cast<double>(rays.size()) / std::max(cpu.seconds(), 1e-9);
  hits = h.load();
  return static_cast<double>(rays.size()) / s;
}

// The whole benchmark at `width` pixels across (3/4 of it down) and `spp`
// samples per pixel: exit status 0.
int render_bench(int width, int spp) {
  const int all = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // The machine's load as the run starts: wall-clock rates mean little when it exceeds the cores.
  double load = -1;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1;
    std::fclose(f);
  }
  const int height = width * 3 / 4;
  // A fresh scratch folder of this run, removed at the end.
  const auto dir =
      std::filesystem::temp_directory_path() / ("curvefold-bench-render-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const cf::io::ObjMesh sheet = testing::folded_sheet_mesh(100, 100, 6, 50);
  cf::io::write_obj(dir / "sheet.obj", sheet);
  const std::string json = R"({
    "camera": {"auto": true, "direction": [0.55, -1, 0.75], "fov_deg": 32, "margin": 0.9},
    "film": {"width": )" + std::to_string(width) +
                           R"(, "height": )" + std::to_string(height) + R"(, "spp": )" + std::to_string(spp) +
                           R"(, "max_depth": 8},
    "environment": {"constant": [0.16, 0.18, 0.21]},
    "lights": [
      {"type": "quad", "space": "bounds", "corner": [-2.6, -2.2, 2.2], "u": [0, 1.2, 0.9], "v": [1.6, 0, 0],
       "radiance": [9, 8.6, 8]},
      {"type": "sun", "direction": [1, 0.6, 1.4], "irradiance": [0.5, 0.52, 0.58], "angle_deg": 20}],
    "materials": {"paper": {"type": "paper"}, "floor": {"type": "diffuse", "albedo": [0.62, 0.6, 0.57]}},
    "objects": [{"mesh": "sheet.obj", "material": "paper"}],
    "ground": {"material": "floor"}})";
  // The quad emits towards u × v: down onto the sheet.
  const Scene scene = parse_scene(json, dir / "scene.json");
  const Renderer renderer(scene);

  // First pass: the rays the integrator traces (camera and bounce).
  std::vector<RawRay> recorded;
  RenderOptions rec;
  rec.progress = false;
  rec.threads = all;
  rec.record = &recorded;
  RenderStats rec_stats;
  renderer.render(rec, &rec_stats);
  std::printf("scene: %lld triangles, %dx%d, %d spp; %zu camera+bounce rays, %lld shadow rays\n",
              static_cast<long long>(sheet.F.rows()), width, height, spp, recorded.size(),
              static_cast<long long>(rec_stats.shadow_rays));

  double pt[2] = {0, 0}, pt_isect[2] = {0, 0}, raw[2] = {0, 0}, pt_cpu[2] = {0, 0}, raw_cpu[2] = {0, 0};
  const int counts[2] = {1, all};
  // Camera rays answered without Embree (pixels nothing can be seen in),
  // counted in the rays above: their share says how much of the figure they make.
  double untraced_share = 0;
  for (int k = 0; k < 2; ++k) {
    // Best of three runs each: the machine may be shared, and the best run is
    // the one least disturbed.
    for (int rep = 0; rep < 3; ++rep) {
      RenderOptions o;
      o.progress = false;
      o.threads = counts[k];
      RenderStats st;
      renderer.render(o, &st);
      pt[k] = std::max(pt[k], static_cast<double>(st.rays) / st.seconds);
      pt_isect[k] = std::max(pt_isect[k], static_cast<double>(st.rays - st.shadow_rays) / st.seconds);
      pt_cpu[k] = std::max(pt_cpu[k], static_cast<double>(st.rays) / std::max(st.cpu_seconds, 1e-9));
      untraced_share = static_cast<double>(st.camera_rays_untraced) / static_cast<double>(st.samples);
      std::int64_t hits = 0;
      double cpu_rate = 0;
      raw[k] = std::max(raw[k], raw_rays_per_s(renderer.accel(), recorded, counts[k], hits, cpu_rate));
      raw_cpu[k] = std::max(raw_cpu[k], cpu_rate);
    }
    std::printf(
        "threads %d: path tracer %.4g rays/s (%.4g camera+bounce rays/s), rtcIntersect1 alone %.4g rays/s, ratio "
        "%.3f\n",
        counts[k], pt[k], pt_isect[k], raw[k], pt[k] / raw[k]);
    std::printf("threads %d, per CPU-second: path tracer %.4g rays, rtcIntersect1 alone %.4g rays, ratio %.3f\n",
                counts[k], pt_cpu[k], raw_cpu[k], pt_cpu[k] / raw_cpu[k]);
  }
  std::printf("camera rays answered without Embree: %.4f\n", untraced_share);
  std::printf("scaling 1 -> %d threads: path tracer %.2fx, raw Embree %.2fx\n", all, pt[1] / pt[0],
              raw[1] / raw[0]);

  // Diagnostic: the same scene with a Lambertian sheet, so the integrator's
  // own overhead shows apart from the paper BSDF's cost.
  std::string diffuse_json = json;
  diffuse_json.replace(diffuse_json.find(R"("paper": {"type": "paper"})"), 26,
                       R"("paper": {"type": "diffuse", "albedo": 0.8})");
  const Scene diffuse_scene = parse_scene(diffuse_json, dir / "scene.json");
  const Renderer diffuse_renderer(diffuse_scene);
  std::vector<RawRay> diffuse_rays;
  rec.record = &diffuse_rays;
  diffuse_renderer.render(rec);
  double pt_diffuse = 0, raw_diffuse = 0, pt_diffuse_cpu = 0, raw_diffuse_cpu = 0;
  for (int rep = 0; rep < 2; ++rep) {
    RenderOptions o;
    o.progress = false;
    o.threads = all;
    RenderStats st;
    diffuse_renderer.render(o, &st);
    pt_diffuse = std::max(pt_diffuse, static_cast<double>(st.rays) / st.seconds);
    pt_diffuse_cpu = std::max(pt_diffuse_cpu, static_cast<double>(st.rays) / std::max(st.cpu_seconds, 1e-9));
    std::int64_t hits = 0;
    double cpu_rate = 0;
    raw_diffuse =
        std::max(raw_diffuse, raw_rays_per_s(diffuse_renderer.accel(), diffuse_rays, all, hits, cpu_rate));
    raw_diffuse_cpu = std::max(raw_diffuse_cpu, cpu_rate);
  }
  std::printf("diffuse sheet, %d threads: path tracer %.4g rays/s, rtcIntersect1 alone %.4g rays/s, ratio %.3f\n",
              all, pt_diffuse, raw_diffuse, pt_diffuse / raw_diffuse);
  std::filesystem::remove_all(dir);
  std::printf(
      "{\"bench\":\"render\",\"rays_per_s\":%.6g,\"embree_raw_rays_per_s\":%.6g,\"over_embree_raw\":%.4f,"
      "\"threads\":%d,\"rays_per_s_1_thread\":%.6g,\"embree_raw_rays_per_s_1_thread\":%.6g,"
      "\"camera_bounce_rays_per_s\":%.6g,\"scaling\":%.3f,\"over_embree_raw_diffuse\":%.4f,"
      "\"over_embree_raw_cpu\":%.4f,\"over_embree_raw_cpu_1_thread\":%.4f,\"over_embree_raw_diffuse_cpu\":%.4f,"
      "\"camera_rays_untraced_share\":%.4f,\"load_1min\":%.2f,\"triangles\":%lld}\n",
      pt[1], raw[1], pt[1] / raw[1], all, pt[0], raw[0], pt_isect[1], pt[1] / pt[0], pt_diffuse / raw_diffuse,
      pt_cpu[1] / raw_cpu[1], pt_cpu[0] / raw_cpu[0], pt_diffuse_cpu / raw_diffuse_cpu, untraced_share, load,
      static_cast<long long>(sheet.F.rows()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Path-tracer throughput on a folded paper sheet against Embree alone tracing the same rays, at 1 and all "
      "threads; the last line is JSON."};
  int width = 320, spp = 8;
  using cf::app::integer_in;
  app.add_option("WIDTH", width, "image width in pixels (the height is 3/4 of it)")
      ->capture_default_str()
      ->check(integer_in(2, 8192));
  app.add_option("SPP", spp, "samples per pixel")->capture_default_str()->check(integer_in(1, 1 << 20));
  return cf::app::run_app("curvefold-bench-render", app, argc, argv, [&] { return render_bench(width, spp); });
}
