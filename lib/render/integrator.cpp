#include "render/integrator.h"

#include <pmmintrin.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <xmmintrin.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <thread>

#include "render/camera.h"
#include "render/diffuse_bsdf.h"
#include "render/lights.h"
#include "render/paper_bsdf.h"
#include "render/rng.h"
#include "render/sampling.h"
#include "util/check.h"
#include "util/cpu_timer.h"
#include "util/progress.h"
#include "util/timer.h"

namespace cf::render {
namespace {

// What an Embree geometry index stands for.
struct GeometryInfo {
  enum class Kind { kMesh, kPlane, kLight } kind;
  int index;  // into scene.meshes, scene.planes or scene.quads
};

// A triangle list for a ground plane: a square of side 400 radii centred
// under the meshes; far enough that it reads as infinite, small enough that
// single-precision intersection stays accurate.
void plane_triangles(const PlaneDesc& p, const Eigen::Vector3d& center, double radius, Eigen::MatrixX3d& V,
                     Eigen::MatrixX3i& F) {
  Eigen::Vector3d s, t;
  orthonormal_basis(p.normal, s, t);
  const Eigen::Vector3d c = center - (center.dot(p.normal) - p.height) * p.normal;
  const double h = 200 * radius;
  V.resize(4, 3);
  V.row(0) = c - h * s - h * t;
  V.row(1) = c + h * s - h * t;
  V.row(2) = c + h * s + h * t;
  V.row(3) = c - h * s + h * t;
  // Counter-clockwise seen from the normal's side, whichever way s × t points.
  if (s.cross(t).dot(p.normal) > 0)
    F = (Eigen::MatrixX3i(2, 3) << 0, 1, 2, 0, 2, 3).finished();
  else
    F = (Eigen::MatrixX3i(2, 3) << 0, 2, 1, 0, 3, 2).finished();
}

double power_heuristic(double a, double b) {
  const double a2 = a * a, b2 = b * b;
  return a2 + b2 > 0 ? a2 / (a2 + b2) : 0;
}

struct Frame {
  Eigen::Vector3d s, t, n;
  explicit Frame(const Eigen::Vector3d& normal) : n(normal) { orthonormal_basis(n, s, t); }
  Eigen::Vector3d to_local(const Eigen::Vector3d& w) const { return {w.dot(s), w.dot(t), w.dot(n)}; }
  Eigen::Vector3d to_world(const Eigen::Vector3d& w) const { return w.x() * s + w.y() * t + w.z() * n; }
};

// The BSDF at one hit, built in place (no allocation per hit). A Lambertian
// one is called directly, inline, not through the interface.
class HitBsdf {
 public:
  void use(const Bsdf* bsdf, const DiffuseBsdf* lambert) {
    m_bsdf = bsdf;
    m_lambert = lambert;
  }
  void diffuse(const Color& albedo) { m_bsdf = m_lambert = &m_diffuse.emplace(albedo); }
  void paper(const PaperParams& p) {
    m_bsdf = &m_paper.emplace(p);
    m_lambert = nullptr;
  }
  Color albedo(const Eigen::Vector3d& wo) const { return m_lambert ? m_lambert->albedo(wo) : m_bsdf->albedo(wo); }
  Color eval_pdf(const Eigen::Vector3d& wo, const Eigen::Vector3d& wi, double& pdf) const {
    return m_lambert ? m_lambert->eval_pdf(wo, wi, pdf) : m_bsdf->eval_pdf(wo, wi, pdf);
  }
  std::optional<BsdfSample> sample(const Eigen::Vector3d& wo, double u_lobe, const Eigen::Vector2d& u) const {
    return m_lambert ? m_lambert->sample(wo, u_lobe, u) : m_bsdf->sample(wo, u_lobe, u);
  }

 private:
  std::optional<DiffuseBsdf> m_diffuse;
  std::optional<PaperBsdf> m_paper;
  const Bsdf* m_bsdf = nullptr;
  const DiffuseBsdf* m_lambert = nullptr;  // m_bsdf when it is Lambertian
};

// Restores the caller's MXCSR after a tile: denormals flushed to zero inside
// the path tracer (they only cost time there), untouched outside it.
class FlushDenormals {
 public:
  FlushDenormals() : m_csr(_mm_getcsr()) {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
  }
  ~FlushDenormals() { _mm_setcsr(m_csr); }

 private:
  unsigned m_csr;
};

}  // namespace

// A triangle's corners and unit normal, stored together: one cache line
// pair per hit instead of Eigen's column-major strides through V and F.
struct Triangle {
  Eigen::Vector3d v0, v1, v2, n;
};

std::vector<Triangle> triangles(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  std::vector<Triangle> out(static_cast<size_t>(F.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    Triangle& t = out[static_cast<size_t>(f)];
    t.v0 = V.row(F(f, 0)).transpose();
    t.v1 = V.row(F(f, 1)).transpose();
    t.v2 = V.row(F(f, 2)).transpose();
    t.n = (t.v1 - t.v0).cross(t.v2 - t.v0);
    const double len = t.n.norm();
    t.n = len > 0 ? Eigen::Vector3d(t.n / len) : Eigen::Vector3d(0, 0, 1);
  }
  return out;
}

// A triangle's unit shading normals at its corners (turned to its face's side).
struct CornerNormals {
  Eigen::Vector3d n0, n1, n2;
};

std::vector<CornerNormals> corner_normals(const Eigen::MatrixX3d& N) {
  std::vector<CornerNormals> out(static_cast<size_t>(N.rows() / 3));
  for (size_t f = 0; f < out.size(); ++f) {
    const Eigen::Index c = static_cast<Eigen::Index>(f) * 3;
    out[f] = {N.row(c).transpose(), N.row(c + 1).transpose(), N.row(c + 2).transpose()};
  }
  return out;
}

// The axis-aligned boxes of a triangle and of a quad light.
Eigen::AlignedBox3d box_of(const Triangle& t) { return Eigen::AlignedBox3d(t.v0).extend(t.v1).extend(t.v2); }
Eigen::AlignedBox3d box_of(const QuadLightDesc& q) {
  return Eigen::AlignedBox3d(q.corner).extend(q.corner + q.u).extend(q.corner + q.u + q.v).extend(q.corner + q.v);
}

// The distance along o + t·d past which the ray is outside box b for good.
// Not positive when the box is behind the ray or empty; an axis the ray runs
// along gives -inf or NaN (then so may the answer): callers treat any answer
// that is not positive as none.
double box_exit(const Eigen::AlignedBox3d& b, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const Eigen::Vector3d &lo = b.min(), &hi = b.max();
  const double tx = ((d.x() > 0 ? hi.x() : lo.x()) - o.x()) / d.x();
  const double ty = ((d.y() > 0 ? hi.y() : lo.y()) - o.y()) / d.y();
  const double tz = ((d.z() > 0 ? hi.z() : lo.z()) - o.z()) / d.z();
  return std::min(tx, std::min(ty, tz));
}

bool textured(const MaterialDesc& m) { return m.front_texture || m.back_texture || m.thickness_texture; }

struct Renderer::Impl {
  const Scene& scene;
  Accel accel;
  Lights lights;
  Camera camera;
  std::vector<GeometryInfo> geometry;
  std::vector<std::vector<Triangle>> tris;          // per geometry (meshes and planes)
  std::vector<std::vector<CornerNormals>> normals;  // per geometry; empty: flat shading
  std::vector<int> geometry_material;
  // Untextured materials are the same BSDF at every hit: built once.
  std::vector<std::unique_ptr<Bsdf>> fixed_bsdf;
  std::vector<const DiffuseBsdf*> fixed_lambert;  // per material: fixed_bsdf's when Lambertian
  double offset_scale;                            // self-intersection offsets grow with coordinates
  PixelSampler::SeedKey seed_key;
  // Pixels some camera ray of which may meet a triangle (row-major over
  // the film); empty with a thin lens or a triangle reaching behind the eye:
  // then every camera ray is traced.
  std::vector<std::uint8_t> camera_mask;
  // What escapes sees is the same along every direction (a constant
  // environment, no sun).
  bool uniform_sky = false;
  // Per quad light: the box of every triangle but that quad's own, widened
  // far above Embree's single-precision error. A shadow ray aimed at the
  // quad cannot be blocked beyond it (the quad itself lies past its end).
  std::vector<Eigen::AlignedBox3d> quad_occluders;
  // Under a uniform sky, the L of a path whose camera ray escaped (escaped()
  // once, the same bits for every such path; at the camera there is no MIS).
  Color camera_escape = Color::Zero();

  // Widens a box that is not empty far above Embree's single-precision
  // error, so that what Embree finds inside the box stays inside.
  void widen(Eigen::AlignedBox3d& b) const {
    if (b.isEmpty()) return;
    const double margin =
        1e-4 * (offset_scale + std::max(b.min().cwiseAbs().maxCoeff(), b.max().cwiseAbs().maxCoeff()));
    b.min().array() -= margin;
    b.max().array() += margin;
  }

  // The pixels (inclusive) whose camera rays may meet what lies in the box
  // (widened, and by one pixel); false when the box reaches behind the eye. The box's projection
  // is the convex hull of its corners' projections, so the corners' bounding
  // rectangle covers it.
  bool film_rect(Eigen::AlignedBox3d box, int& x0, int& x1, int& y0, int& y1) const {
    widen(box);
    const Eigen::Vector3d &lo = box.min(), &hi = box.max();
    double fx0 = INFINITY, fx1 = -INFINITY, fy0 = INFINITY, fy1 = -INFINITY;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(), c & 4 ? hi.z() : lo.z());
      double x = 0, y = 0;
      if (!camera.film_position(corner, x, y) || !std::isfinite(x) || !std::isfinite(y)) return false;
      fx0 = std::min(fx0, x);
      fx1 = std::max(fx1, x);
      fy0 = std::min(fy0, y);
      fy1 = std::max(fy1, y);
    }
    // Pixel x holds film positions [x, x + 1).
    const double w = scene.film.width, h = scene.film.height;
    x0 = static_cast<int>(std::floor(std::clamp(fx0 - 1, -1.0, w)));
    x1 = static_cast<int>(std::floor(std::clamp(fx1 + 1, -1.0, w)));
    y0 = static_cast<int>(std::floor(std::clamp(fy0 - 1, -1.0, h)));
    y1 = static_cast<int>(std::floor(std::clamp(fy1 + 1, -1.0, h)));
    return true;
  }

  // camera_mask from the film rectangles of every triangle and quad light
  // (summed by differences: constant work per triangle however many pixels
  // it covers). Left empty for a thin lens, or when one reaches behind the eye.
  void build_camera_mask() {
    if (camera.has_lens()) return;
    const int w = scene.film.width, h = scene.film.height;
    std::vector<int> diff(static_cast<size_t>(w + 1) * static_cast<size_t>(h + 1), 0);
    auto at = [&](int x, int y) -> int& { return diff[static_cast<size_t>(y) * (w + 1) + x]; };
    auto add = [&](const Eigen::AlignedBox3d& box) {
      int x0 = 0, x1 = 0, y0 = 0, y1 = 0;
      if (!film_rect(box, x0, x1, y0, y1)) return false;
      x0 = std::max(x0, 0);
      y0 = std::max(y0, 0);
      x1 = std::min(x1, w - 1);
      y1 = std::min(y1, h - 1);
      if (x0 <= x1 && y0 <= y1) {
        ++at(x0, y0);
        --at(x1 + 1, y0);
        --at(x0, y1 + 1);
        ++at(x1 + 1, y1 + 1);
      }
      return true;
    };
    for (const auto& list : tris)
      for (const Triangle& t : list)
        if (!add(box_of(t))) return;
    for (const QuadLightDesc& q : scene.quads)
      if (!add(box_of(q))) return;
    camera_mask.assign(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
    std::vector<int> column(static_cast<size_t>(w), 0);
    for (int y = 0; y < h; ++y) {
      int run = 0;
      for (int x = 0; x < w; ++x) {
        run += at(x, y);
        column[static_cast<size_t>(x)] += run;
        camera_mask[static_cast<size_t>(y) * w + x] = column[static_cast<size_t>(x)] > 0;
      }
    }
  }

  // Whether no camera ray of pixel (x, y) can meet anything: then Embree
  // would find nothing, and is not asked.
  bool camera_misses(int x, int y) const {
    return !camera_mask.empty() && !camera_mask[static_cast<size_t>(y) * scene.film.width + x];
  }

  void build_quad_occluders() {
    Eigen::AlignedBox3d meshes;
    for (const auto& list : tris)
      for (const Triangle& t : list) meshes.extend(box_of(t));
    for (size_t i = 0; i < scene.quads.size(); ++i) {
      Eigen::AlignedBox3d b = meshes;
      for (size_t j = 0; j < scene.quads.size(); ++j)
        if (j != i) b.extend(box_of(scene.quads[j]));
      widen(b);
      quad_occluders.push_back(b);
    }
  }

  Impl(const Scene& s, LightChoice light_choice)
      : scene(s), lights(s, light_choice), camera(s.camera, s.film.width, s.film.height) {
    for (size_t i = 0; i < s.meshes.size(); ++i) {
      CHECK_EQ(accel.add_triangles(s.meshes[i].V, s.meshes[i].F), static_cast<int>(geometry.size()));
      geometry.push_back({GeometryInfo::Kind::kMesh, static_cast<int>(i)});
      tris.push_back(triangles(s.meshes[i].V, s.meshes[i].F));
      normals.push_back(corner_normals(s.meshes[i].N));
      geometry_material.push_back(s.meshes[i].material);
    }
    for (size_t i = 0; i < s.planes.size(); ++i) {
      Eigen::MatrixX3d V;
      Eigen::MatrixX3i F;
      plane_triangles(s.planes[i], s.bounds_center, s.bounds_radius, V, F);
      CHECK_EQ(accel.add_triangles(V, F), static_cast<int>(geometry.size()));
      geometry.push_back({GeometryInfo::Kind::kPlane, static_cast<int>(i)});
      tris.push_back(triangles(V, F));
      normals.emplace_back();
      geometry_material.push_back(s.planes[i].material);
    }
    for (size_t i = 0; i < s.quads.size(); ++i) {
      const auto& q = s.quads[i];
      Eigen::MatrixX3d V(4, 3);
      V.row(0) = q.corner;
      V.row(1) = q.corner + q.u;
      V.row(2) = q.corner + q.u + q.v;
      V.row(3) = q.corner + q.v;
      const Eigen::MatrixX3i F = (Eigen::MatrixX3i(2, 3) << 0, 1, 2, 0, 2, 3).finished();
      CHECK_EQ(accel.add_triangles(V, F), static_cast<int>(geometry.size()));
      geometry.push_back({GeometryInfo::Kind::kLight, static_cast<int>(i)});
    }
    accel.commit();
    for (const MaterialDesc& m : s.materials) {
      fixed_lambert.push_back(nullptr);
      if (textured(m)) {
        fixed_bsdf.push_back(nullptr);
      } else if (m.type == MaterialDesc::Type::kDiffuse) {
        auto lambert = std::make_unique<DiffuseBsdf>(m.albedo);
        fixed_lambert.back() = lambert.get();
        fixed_bsdf.push_back(std::move(lambert));
      } else {
        fixed_bsdf.push_back(std::make_unique<PaperBsdf>(m.paper));
      }
    }
    offset_scale = s.bounds_center.cwiseAbs().maxCoeff() + s.bounds_radius;
    seed_key = PixelSampler::seed_key(s.film.seed);
    build_camera_mask();
    build_quad_occluders();
    uniform_sky = !s.environment.map && s.suns.empty();
    if (uniform_sky) {
      Path p{PixelSampler(PixelSampler::PixelKey{0}, 0)};
      p.d = camera.forward();
      escaped(p, RenderOptions{});
      camera_escape = p.L;
    }
  }

  // How far a ray origin at p moves off the surface along its normal: a
  // margin above single-precision hit error.
  double offset_margin(const Eigen::Vector3d& p) const {
    return 2e-5 * (p.cwiseAbs().maxCoeff() + 1e-3 * offset_scale);
  }

  struct Surface {
    Eigen::Vector3d p, n;  // position, unit geometric (front) normal
    Eigen::Vector3d ns;    // unit shading normal, on n's side (n when flat)
    // Hanika's shading points: p moved onto the corners' tangent planes on
    // the front side and on the back side (p when flat), and their offset
    // margins (found once per hit, not once per ray leaving it).
    Eigen::Vector3d p_front, p_back;
    double eps_front = 0, eps_back = 0;
    Eigen::Vector2d uv{0, 0};
    int material = 0;
    bool has_uv = false;
    bool smooth = false;  // ns differs from n
  };

  // Hanika, "Hacking the shadow terminator" (Ray Tracing Gems II, 2021): the
  // flat triangle lies below the smooth surface its normals describe, so rays
  // leaving it graze neighbouring facets (the faceted terminator). Each
  // corner's tangent plane lifts p by its distance below that plane (never
  // pushes it down), the lifts blended barycentrically. sign: +1 for rays
  // leaving on the normals' side, -1 for the other side (then the corners'
  // planes face the other way and lift only where that side is convex).
  static Eigen::Vector3d shading_point(const Triangle& t, const CornerNormals& cn, double b0, double b1, double b2,
                                       const Eigen::Vector3d& p, double sign) {
    auto lifted = [&](const Eigen::Vector3d& v, const Eigen::Vector3d& n) {
      const Eigen::Vector3d d = p - v;
      const double below = std::min(0.0, sign * d.dot(n));
      return Eigen::Vector3d(v + d - below * sign * n);
    };
    return b0 * lifted(t.v0, cn.n0) + b1 * lifted(t.v1, cn.n1) + b2 * lifted(t.v2, cn.n2);
  }

  // The hit's surface. Inline in shade(), its one caller (GCC kept it out of
  // line; inline, the Surface is not stored and reloaded: measured 0.8 % fewer
  // instructions on the paper scene, 1.2 % on the Lambertian one).
  [[gnu::always_inline]] Surface surface(const RayHit& h) const {
    Surface sf;
    const size_t g = static_cast<size_t>(h.geometry);
    const Triangle& t = tris[g][static_cast<size_t>(h.primitive)];
    sf.material = geometry_material[g];
    // Texture coordinates only where a texture reads them: a fixed BSDF does
    // not, and the per-corner UV columns cost two cache misses a hit.
    if (geometry[g].kind == GeometryInfo::Kind::kMesh && !fixed_bsdf[static_cast<size_t>(sf.material)]) {
      const auto& m = scene.meshes[static_cast<size_t>(geometry[g].index)];
      if (m.UV.rows() > 0) {
        const Eigen::Index c = static_cast<Eigen::Index>(h.primitive) * 3;
        sf.uv = ((1 - h.u - h.v) * m.UV.row(c) + h.u * m.UV.row(c + 1) + h.v * m.UV.row(c + 2)).transpose();
        sf.has_uv = true;
      }
    }
    // From the double-precision triangle, not origin + t·d: the hit point then
    // lies on the surface to double precision whatever Embree's float error.
    const double b0 = 1 - h.u - h.v;
    sf.p = b0 * t.v0 + h.u * t.v1 + h.v * t.v2;
    sf.n = t.n;
    sf.ns = t.n;
    sf.p_front = sf.p_back = sf.p;
    const auto& cn_list = normals[g];
    if (!cn_list.empty()) {
      const CornerNormals& cn = cn_list[static_cast<size_t>(h.primitive)];
      const Eigen::Vector3d ns = b0 * cn.n0 + h.u * cn.n1 + h.v * cn.n2;
      const double len = ns.norm();
      if (len > 1e-6 && ns.dot(t.n) > 0) {
        sf.ns = ns / len;
        sf.smooth = true;
        sf.p_front = shading_point(t, cn, b0, h.u, h.v, sf.p, 1);
        sf.p_back = shading_point(t, cn, b0, h.u, h.v, sf.p, -1);
        sf.eps_front = offset_margin(sf.p_front);
        sf.eps_back = offset_margin(sf.p_back);
        return sf;
      }
    }
    sf.eps_front = sf.eps_back = offset_margin(sf.p);
    return sf;
  }

  void bsdf_at(const Surface& sf, bool front_side, HitBsdf& out) const {
    const size_t material = static_cast<size_t>(sf.material);
    if (const Bsdf* fixed = fixed_bsdf[material].get()) {
      out.use(fixed, fixed_lambert[material]);
      return;
    }
    const MaterialDesc& m = scene.materials[material];
    if (m.type == MaterialDesc::Type::kDiffuse) {
      Color a = m.albedo;
      const Texture* tex = front_side ? m.front_texture.get() : m.back_texture.get();
      if (tex && sf.has_uv) a *= tex->eval(sf.uv).min(1.0).max(0.0);
      out.diffuse(a);
      return;
    }
    PaperParams p = m.paper;
    if (sf.has_uv) {
      if (m.front_texture) p.tint_front *= m.front_texture->eval(sf.uv).max(0.0);
      if (m.back_texture) p.tint_back *= m.back_texture->eval(sf.uv).max(0.0);
      if (m.thickness_texture) p.thickness *= std::max(1e-3, m.thickness_texture->eval(sf.uv)[0]);
    }
    out.paper(p);
  }

  struct PathStats {
    std::int64_t rays = 0, shadow = 0, untraced = 0;
  };

  struct Aov {
    Color albedo = Color::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    double depth = 0;
    bool hit = false;
  };

  // One path between its ray queries: where it goes next, what it carries.
  struct Path {
    explicit Path(const PixelSampler& r) : rng(r) {}
    // The path as its camera ray leaves: what Path(r) holds, with o and d.
    void start(const PixelSampler& r, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir) {
      rng = r;
      o = origin;
      d = dir;
      L = Color::Zero();
      beta = Color::Ones();
      prev_pdf = 0;
      bounce = 0;
      aov = Aov{};
    }
    PixelSampler rng;
    Eigen::Vector3d o, d;  // the next ray
    Color L = Color::Zero(), beta = Color::Ones();
    double prev_pdf = 0;  // BSDF density of d (for MIS at what d finds)
    int bounce = 0;
    Aov aov;
  };

  // A pixel's paths and the batches their rays go out in, reused across
  // pixels (no allocation per pixel once warm).
  struct Wavefront {
    std::vector<Path> paths;
    std::vector<int> active, next;  // path indices, in sample order
    std::vector<Ray> rays;
    std::vector<RayHit> hits;
    std::vector<Ray> shadow_rays;
    std::vector<int> shadow_path;
    std::vector<Color> shadow_value;  // what the shadow ray adds to L when unblocked
    std::vector<std::uint8_t> blocked;
    HitBsdf bsdf;  // the BSDF at the hit being shaded
  };

  // Path p's ray escaped the scene: adds what the environment and the suns
  // send along it. Inline: most camera rays of a framed sheet escape.
  void escaped(Path& p, const RenderOptions& opt) const {
    const Eigen::Vector3d& d = p.d;
    const bool mis = opt.next_event && lights.count() > 0 && p.bounce > 0;
    const Color env = lights.environment(d);
    if ((env > 0).any())
      p.L += p.beta * env * (mis ? power_heuristic(p.prev_pdf, lights.environment_pdf(d)) : 1.0);
    for (int i = 0; i < lights.sun_count(); ++i) {
      const Color ls = lights.sun(i, d);
      if ((ls > 0).any()) p.L += p.beta * ls * (mis ? power_heuristic(p.prev_pdf, lights.sun_pdf(i, d)) : 1.0);
    }
  }

  // Continues path p after its ray hit something: adds what it found when it
  // found a light, queues at most one shadow ray (next-event estimation) in
  // w, and samples the next direction. false: the path has ended. Not
  // inlined into trace_pixel (measured: with Lights::sample inline in it,
  // fewer instructions on both scenes than GCC's own choice of inlining).
  [[gnu::noinline]] bool shade(Path& p, int index, const RayHit& h, const RenderOptions& opt, Wavefront& w) const {
    const Eigen::Vector3d d = p.d;
    const bool nee = opt.next_event && lights.count() > 0;
    const bool mis = nee && p.bounce > 0;
    const GeometryInfo& g = geometry[static_cast<size_t>(h.geometry)];
    if (p.bounce == 0) {
      p.aov.hit = true;
      p.aov.depth = h.t * d.dot(camera.forward());
    }
    if (g.kind == GeometryInfo::Kind::kLight) {
      const Color le = lights.quad_radiance(g.index, d);
      if ((le > 0).any())
        p.L += p.beta * le * (mis ? power_heuristic(p.prev_pdf, lights.quad_pdf(g.index, d, h.t)) : 1.0);
      if (p.bounce == 0) p.aov.normal = -d;
      return false;  // emitters do not reflect
    }
    const Surface sf = surface(h);
    // Shading frame from the smooth normal, unless it puts the viewer on the
    // other side than the geometry does (silhouettes of coarse meshes): then
    // the facet's own normal. Reflection or transmission is always decided
    // by the geometric normal: a direction the two frames put on different
    // sides contributes nothing, so no light leaks through the sheet.
    const double wo_g = -d.dot(sf.n);
    if (wo_g == 0) return false;
    const Frame frame(sf.smooth && (-d).dot(sf.ns) * wo_g > 0 ? sf.ns : sf.n);
    const Eigen::Vector3d wo = frame.to_local(-d);
    if (wo.z() == 0) return false;
    auto consistent = [&](const Eigen::Vector3d& w_world, const Eigen::Vector3d& w_local) {
      return w_world.dot(sf.n) * w_local.z() > 0;
    };
    // The origin for rays leaving towards direction v: Hanika's point on v's
    // side, moved off the surface to that side.
    auto origin = [&](const Eigen::Vector3d& v) -> Eigen::Vector3d {
      if (v.dot(sf.n) > 0) return sf.p_front + sf.eps_front * sf.n;
      return sf.p_back + (-sf.eps_back) * sf.n;
    };
    HitBsdf& bsdf = w.bsdf;
    bsdf_at(sf, wo.z() > 0, bsdf);
    if (p.bounce == 0) {
      p.aov.albedo = bsdf.albedo(wo);
      p.aov.normal = wo.z() > 0 ? frame.n : Eigen::Vector3d(-frame.n);
    }
    if (p.bounce >= scene.film.max_depth) return false;

    if (nee) {
      const double uc = p.rng.next();
      const Eigen::Vector2d ul = p.rng.next2();
      if (const auto ls = lights.sample(sf.p, uc, ul)) {
        const Eigen::Vector3d wi = frame.to_local(ls->wi);
        double bsdf_pdf = 0;
        const Color f =
            consistent(ls->wi, wi) ? Color(bsdf.eval_pdf(wo, wi, bsdf_pdf) * std::abs(wi.z())) : Color::Zero();
        if ((f > 0).any()) {
          // Aimed at the sampled light point itself from the moved origin:
          // stopping short along ls->wi instead can overshoot the light's
          // plane when the origin was lifted towards it, and the light
          // would shadow itself (1-3 % too dark near grazing light).
          const Eigen::Vector3d so = origin(ls->wi);
          Eigen::Vector3d sd = ls->wi;
          double tfar = INFINITY;
          if (!std::isinf(ls->distance)) {
            sd = sf.p + ls->distance * ls->wi - so;
            const double len = sd.norm();
            sd /= len;
            tfar = len * (1 - 1e-4);
            // Past the other triangles' box nothing can block it: Embree then
            // need not reach the quad's own box, which the ray ends in.
            const double out = box_exit(quad_occluders[static_cast<size_t>(ls->quad)], so, sd);
            if (out > 0 && out < tfar) tfar = out;
          }
          const double mis_w = ls->delta ? 1.0 : power_heuristic(ls->pdf, bsdf_pdf);
          w.shadow_rays.push_back({so, sd, 0, tfar});
          w.shadow_path.push_back(index);
          w.shadow_value.push_back(p.beta * f * ls->radiance * (mis_w / ls->pdf));
        }
      }
    }

    const double ulobe = p.rng.next();
    const Eigen::Vector2d ud = p.rng.next2();
    const auto bs = bsdf.sample(wo, ulobe, ud);
    if (!bs || !(bs->pdf > 0) || !bs->weight.allFinite()) return false;
    p.d = frame.to_world(bs->wi).normalized();
    if (!consistent(p.d, bs->wi)) return false;
    p.beta *= bs->weight;
    p.prev_pdf = bs->pdf;
    p.o = origin(p.d);
    if (p.bounce >= 2) {
      const double q = std::min(0.95, p.beta.maxCoeff());
      if (!(p.rng.next() < q)) return false;
      p.beta /= q;
    }
    ++p.bounce;
    return true;
  }

  static void record_ray(const Path& p, std::vector<RawRay>& record) {
    record.push_back({{static_cast<float>(p.o.x()), static_cast<float>(p.o.y()), static_cast<float>(p.o.z())},
                      {static_cast<float>(p.d.x()), static_cast<float>(p.d.y()), static_cast<float>(p.d.z())},
                      0.f,
                      INFINITY});
  }

  // The spp paths of pixel (x, y), traced together: each round sends the
  // live paths' rays as one batch (camera rays coherent, as packets), shades
  // every hit in sample order, then sends the shadow rays those hits queued
  // as a second batch, incoherent (measured: as packets even the first
  // bounce's shadow rays cost more instructions than one by one). A batch holds one pixel's paths only, so what
  // Embree sees, and every bit of the pixel, is the same whatever the tiling, threads or crop. Each path draws its
  // numbers from its own sampler, in the order a path-at-a-time tracer would.
  // Not inlined into the tile, calling shade() only for rays that hit
  // something (escaped rays inline): the split measured best (callgrind).
  [[gnu::noinline]] void trace_pixel(int x, int y, const RenderOptions& opt, Wavefront& w, PathStats& st,
                                     std::vector<RawRay>* record) const {
    const int spp = scene.film.spp;
    // The pixel's part of the samplers' keys, mixed once for its spp samples.
    const PixelSampler::PixelKey pixel_key = PixelSampler::pixel_key(seed_key, x, y);
    const bool misses = !opt.trace_all_camera_rays && camera_misses(x, y);
    if (misses && uniform_sky && !record) {
      // Every camera ray escapes to the same radiance: each path is the one
      // escaped() makes, whatever its numbers and direction, so none are drawn.
      Path p{PixelSampler(pixel_key, 0)};
      p.L = camera_escape;
      if (!p.L.allFinite()) p.L = Color::Zero();
      w.paths.assign(static_cast<size_t>(spp), p);
      st.rays += spp;
      st.untraced += spp;
      return;
    }
    // Every path is set afresh below: the vectors are sized once, not regrown.
    if (w.paths.size() != static_cast<size_t>(spp))
      w.paths.assign(static_cast<size_t>(spp), Path(PixelSampler(pixel_key, 0)));
    w.active.resize(static_cast<size_t>(spp));
    w.rays.resize(static_cast<size_t>(spp));
    Path* const camera_paths = w.paths.data();
    int* const camera_active = w.active.data();
    Ray* const camera_rays = w.rays.data();  // the first batch, filled here
    for (int s = 0; s < spp; ++s) {
      // Drawn in locals, then stored field by field: built whole on the
      // stack and copied, the path cost 26 more moves per sample.
      PixelSampler rng(pixel_key, s);
      const Eigen::Vector2d jitter = rng.next2();
      // A pinhole ignores the lens numbers: passed over, not computed, so
      // every later number of the path is the one drawing them would give.
      Eigen::Vector3d o, d;
      if (camera.has_lens()) {
        camera.ray(x + jitter.x(), y + jitter.y(), rng.next2(), o, d);
      } else {
        rng.skip(2);
        o = camera.eye();
        d = camera.pinhole_direction(x + jitter.x(), y + jitter.y());
      }
      camera_active[s] = s;
      camera_rays[s] = {o, d, 0, INFINITY};
      Path& p = camera_paths[s];
      p.start(rng, o, d);
      if (record) record_ray(p, *record);
    }
    if (misses) {
      // Every camera ray escapes, as Embree would have answered: nothing is
      // left to trace.
      for (Path& p : w.paths) escaped(p, opt);
      st.rays += spp;
      st.untraced += spp;
      w.active.clear();
    }
    for (bool camera_round = true; !w.active.empty(); camera_round = false) {
      // The batch through plain pointers: w is the thread's own, and through
      // the vectors GCC reloads it and their bounds at every element.
      const size_t n = w.active.size();
      const int* active = w.active.data();
      Path* paths = w.paths.data();
      w.hits.resize(n);
      if (!camera_round) {  // the camera rays were written with their paths
        w.rays.resize(n);
        Ray* rays = w.rays.data();
        for (size_t k = 0; k < n; ++k) {
          const Path& p = paths[active[k]];
          rays[k] = {p.o, p.d, 0, INFINITY};
          if (record) record_ray(p, *record);
        }
      }
      accel.intersect(w.rays, w.hits, camera_round);
      st.rays += static_cast<std::int64_t>(n);

      w.shadow_rays.clear();
      w.shadow_path.clear();
      w.shadow_value.clear();
      w.next.clear();
      const RayHit* hits = w.hits.data();
      for (size_t k = 0; k < n; ++k) {
        const int i = active[k];
        Path& p = paths[i];
        const RayHit& h = hits[k];
        if (h.geometry < 0) {
          if (camera_round && uniform_sky)
            p.L = camera_escape;  // p.L was zero: what escaped() would add
          else
            escaped(p, opt);
        } else if (shade(p, i, h, opt, w))
          w.next.push_back(i);
      }
      if (!w.shadow_rays.empty()) {
        w.blocked.resize(w.shadow_rays.size());
        accel.occluded(w.shadow_rays, w.blocked, false);
        st.rays += static_cast<std::int64_t>(w.shadow_rays.size());
        st.shadow += static_cast<std::int64_t>(w.shadow_rays.size());
        for (size_t k = 0; k < w.shadow_rays.size(); ++k)
          if (!w.blocked[k]) w.paths[static_cast<size_t>(w.shadow_path[k])].L += w.shadow_value[k];
      }
      std::swap(w.active, w.next);
    }
    for (Path& p : w.paths)
      if (!p.L.allFinite()) p.L = Color::Zero();
  }
};

Renderer::Renderer(const Scene& scene, LightChoice light_choice)
    : m(std::make_unique<Impl>(scene, light_choice)) {}
Renderer::~Renderer() = default;
const Accel& Renderer::accel() const { return m->accel; }

Film Renderer::render(const RenderOptions& opt, RenderStats* stats) const {
  const Scene& scene = m->scene;
  const PixelRect window = opt.crop.value_or(PixelRect{0, 0, scene.film.width, scene.film.height});
  CHECK(window.x0 >= 0 && window.y0 >= 0 && window.x1 <= scene.film.width && window.y1 <= scene.film.height);
  Film film(scene.film.width, scene.film.height, window);
  const int ts = std::max(1, opt.tile_size);
  const int tiles_x = (window.width() + ts - 1) / ts, tiles_y = (window.height() + ts - 1) / ts;
  const int tiles = tiles_x * tiles_y;
  const int spp = scene.film.spp;
  std::atomic<std::int64_t> rays{0}, shadow{0}, untraced{0};
  std::atomic<int> done{0};
  std::mutex record_mutex;
  std::optional<Progress> progress;
  if (opt.progress) progress.emplace("render", tiles);
  const Timer timer;
  const CpuTimer cpu_timer;

  auto render_tile = [&](int tile) {
    const FlushDenormals ftz;
    const int x0 = window.x0 + (tile % tiles_x) * ts, y0 = window.y0 + (tile / tiles_x) * ts;
    const int x1 = std::min(x0 + ts, window.x1), y1 = std::min(y0 + ts, window.y1);
    Impl::PathStats st;
    thread_local Impl::Wavefront wave;
    std::vector<RawRay> local;
    std::vector<RawRay>* rec = opt.record ? &local : nullptr;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        m->trace_pixel(x, y, opt, wave, st, rec);
        Color sum = Color::Zero(), albedo = Color::Zero();
        Eigen::Vector3d normal = Eigen::Vector3d::Zero();
        double depth = 0;
        int hits = 0;
        for (const Impl::Path& p : wave.paths) {
          sum += p.L;
          if (p.aov.hit) {
            ++hits;
            albedo += p.aov.albedo;
            normal += p.aov.normal;
            depth += p.aov.depth;
          }
        }
        const size_t i = film.index(x, y);
        for (int c = 0; c < 3; ++c) {
          film.rgb[3 * i + c] = static_cast<float>(sum[c] / spp);
          film.albedo[3 * i + c] = static_cast<float>(albedo[c] / spp);
        }
        film.alpha[i] = static_cast<float>(static_cast<double>(hits) / spp);
        if (hits > 0) {
          const double len = normal.norm();
          if (len > 0)
            for (int c = 0; c < 3; ++c) film.normal[3 * i + c] = static_cast<float>(normal[c] / len);
          film.depth[i] = static_cast<float>(depth / hits);
        }
      }
    rays += st.rays;
    shadow += st.shadow;
    untraced += st.untraced;
    if (rec) {
      const std::lock_guard<std::mutex> lock(record_mutex);
      opt.record->insert(opt.record->end(), local.begin(), local.end());
    }
    const int n = ++done;
    if (progress) progress->update(n);
  };

  const int threads =
      opt.threads > 0 ? opt.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<int>(0, tiles, 1), [&](const tbb::blocked_range<int>& r) {
      for (int t = r.begin(); t != r.end(); ++t) render_tile(t);
    });
  });

  const double seconds = timer.seconds(), cpu_seconds = cpu_timer.seconds();
  const std::int64_t samples = static_cast<std::int64_t>(film.pixel_count()) * spp;
  if (progress) {
    char note[160];
    std::snprintf(note, sizeof note, "%.3g samples/s, %.3g rays/s", samples / std::max(seconds, 1e-9),
                  static_cast<double>(rays.load()) / std::max(seconds, 1e-9));
    progress->finish(note);
  }
  if (stats) {
    stats->seconds = seconds;
    stats->cpu_seconds = cpu_seconds;
    stats->samples = samples;
    stats->rays = rays.load();
    stats->shadow_rays = shadow.load();
    stats->camera_rays_untraced = untraced.load();
  }
  return film;
}

}  // namespace cf::render
