#include "deform/demo_meshes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "util/error.h"
#include "util/resource_limit.h"

namespace cf::deform {
namespace {

// Faces a demo mesh may have (the solver's memory grows with them).
constexpr ResourceLimit kMaxFaces{"CF_MAX_TRIANGLES", 4e6};

int segments_for(int explicit_count, double length, double resolution, int minimum) {
  if (explicit_count > 0) return std::max(explicit_count, minimum);
  // Clamped before the cast, so an absurd resolution reaches check_count as a huge count.
  return std::max(minimum, static_cast<int>(std::min(std::round(length * resolution), 1e9)));
}

struct Builder {
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<int, 3>> f;
  int vertex(double x, double y, double z) {
    v.push_back({x, y, z});
    return static_cast<int>(v.size()) - 1;
  }
  // Quad a b c d counter-clockwise as seen from its front.
  void quad(int a, int b, int c, int d) {
    f.push_back({a, b, c});
    f.push_back({a, c, d});
  }
  TriangleMesh mesh() const {
    TriangleMesh m;
    m.V.resize(static_cast<Eigen::Index>(v.size()), 3);
    for (size_t i = 0; i < v.size(); ++i) m.V.row(static_cast<Eigen::Index>(i)) << v[i][0], v[i][1], v[i][2];
    m.F.resize(static_cast<Eigen::Index>(f.size()), 3);
    for (size_t i = 0; i < f.size(); ++i) m.F.row(static_cast<Eigen::Index>(i)) << f[i][0], f[i][1], f[i][2];
    return m;
  }
};

void check_count(long long faces) {
  check_resource(kMaxFaces, static_cast<double>(faces), "faces", "the demo mesh");
}

TriangleMesh bar(const Eigen::Vector3d& s, const DemoMeshOptions& o) {
  const int n[3] = {segments_for(o.segments[0], s[0], o.resolution, 1),
                    segments_for(o.segments[1], s[1], o.resolution, 1),
                    segments_for(o.segments[2], s[2], o.resolution, 1)};
  check_count(4LL * (1LL * n[0] * n[1] + 1LL * n[1] * n[2] + 1LL * n[0] * n[2]));
  // Surface lattice points, numbered in (i, j, k) order.
  std::vector<int> id(static_cast<size_t>(n[0] + 1) * (n[1] + 1) * (n[2] + 1), -1);
  auto at = [&](int i, int j, int k) -> int& {
    return id[(static_cast<size_t>(i) * (n[1] + 1) + j) * (n[2] + 1) + k];
  };
  Builder b;
  for (int i = 0; i <= n[0]; ++i)
    for (int j = 0; j <= n[1]; ++j)
      for (int k = 0; k <= n[2]; ++k)
        if (i == 0 || i == n[0] || j == 0 || j == n[1] || k == 0 || k == n[2])
          at(i, j, k) = b.vertex(s[0] * i / n[0], s[1] * (static_cast<double>(j) / n[1] - 0.5),
                                 s[2] * (static_cast<double>(k) / n[2] - 0.5));
  // Each side: fixed axis a at lattice value c, in-plane axes u, v with
  // e_u × e_v pointing outward.
  auto side = [&](int a, int c, int u, int v) {
    for (int p = 0; p < n[u]; ++p)
      for (int q = 0; q < n[v]; ++q) {
        auto corner = [&](int dp, int dq) {
          int ijk[3];
          ijk[a] = c;
          ijk[u] = p + dp;
          ijk[v] = q + dq;
          return at(ijk[0], ijk[1], ijk[2]);
        };
        b.quad(corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1));
      }
  };
  side(0, n[0], 1, 2);  // +x: y × z = +x
  side(0, 0, 2, 1);     // -x
  side(1, n[1], 2, 0);  // +y: z × x = +y
  side(1, 0, 0, 2);
  side(2, n[2], 0, 1);  // +z: x × y = +z
  side(2, 0, 1, 0);
  return b.mesh();
}

TriangleMesh plane(const Eigen::Vector3d& s, const DemoMeshOptions& o) {
  const int nx = segments_for(o.segments[0], s[0], o.resolution, 1);
  const int ny = segments_for(o.segments[1], s[1], o.resolution, 1);
  check_count(2LL * nx * ny);
  Builder b;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      b.vertex(s[0] * (static_cast<double>(i) / nx - 0.5), s[1] * (static_cast<double>(j) / ny - 0.5), 0);
  auto at = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) b.quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  return b.mesh();
}

TriangleMesh cylinder(const Eigen::Vector3d& s, const DemoMeshOptions& o) {
  const double r = s[0] / 2, h = s[2];
  const int na = segments_for(o.segments[0], std::numbers::pi * s[0], o.resolution, 3);
  const int nz = segments_for(o.segments[1], h, o.resolution, 1);
  check_count(2LL * na * nz);
  Builder b;
  for (int k = 0; k <= nz; ++k)
    for (int i = 0; i < na; ++i) {
      const double phi = 2 * std::numbers::pi * i / na;
      b.vertex(r * std::cos(phi), r * std::sin(phi), h * k / nz);
    }
  auto at = [&](int i, int k) { return k * na + (i % na); };
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < na; ++i) b.quad(at(i, k), at(i + 1, k), at(i + 1, k + 1), at(i, k + 1));
  return b.mesh();
}

TriangleMesh sphere(const Eigen::Vector3d& s, const DemoMeshOptions& o) {
  const double r = s[0] / 2;
  const int na = segments_for(o.segments[0], std::numbers::pi * s[0], o.resolution, 3);
  const int nr = o.segments[1] > 0 ? std::max(2, o.segments[1]) : std::max(2, (na + 1) / 2);
  check_count(2LL * na * (nr - 1));
  Builder b;
  const int north = b.vertex(0, 0, r);
  for (int k = 1; k < nr; ++k) {
    const double theta = std::numbers::pi * k / nr;
    for (int i = 0; i < na; ++i) {
      const double phi = 2 * std::numbers::pi * i / na;
      b.vertex(r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi), r * std::cos(theta));
    }
  }
  const int south = b.vertex(0, 0, -r);
  auto at = [&](int i, int k) { return 1 + (k - 1) * na + (i % na); };  // k in [1, nr-1]
  for (int i = 0; i < na; ++i) b.f.push_back({north, at(i, 1), at(i + 1, 1)});
  for (int k = 1; k + 1 < nr; ++k)
    for (int i = 0; i < na; ++i) b.quad(at(i, k), at(i, k + 1), at(i + 1, k + 1), at(i + 1, k));
  for (int i = 0; i < na; ++i) b.f.push_back({south, at(i + 1, nr - 1), at(i, nr - 1)});
  return b.mesh();
}

}  // namespace

TriangleMesh demo_mesh(const DemoMeshOptions& o) {
  if (!(o.resolution > 0) || !std::isfinite(o.resolution)) throw Error("demo mesh resolution must be positive");
  if ((o.segments.array() < 0).any()) throw Error("demo mesh segment counts must not be negative");
  Eigen::Vector3d s = o.size;
  if (!s.allFinite()) throw Error("demo mesh size must be finite");
  const Eigen::Vector3d def = o.shape == DemoShape::kBar        ? Eigen::Vector3d(8, 1, 1)
                              : o.shape == DemoShape::kPlane    ? Eigen::Vector3d(4, 4, 0)
                              : o.shape == DemoShape::kCylinder ? Eigen::Vector3d(1, 1, 4)
                                                                : Eigen::Vector3d(2, 2, 2);
  for (int k = 0; k < 3; ++k)
    if (!(s[k] > 0)) s[k] = def[k];
  switch (o.shape) {
    case DemoShape::kBar:
      return bar(s, o);
    case DemoShape::kPlane:
      return plane(s, o);
    case DemoShape::kCylinder:
      return cylinder(s, o);
    case DemoShape::kSphere:
      return sphere(s, o);
  }
  throw Error("unknown demo shape");
}

DemoShape demo_shape_named(const std::string& name) {
  if (name == "bar") return DemoShape::kBar;
  if (name == "plane") return DemoShape::kPlane;
  if (name == "cylinder") return DemoShape::kCylinder;
  if (name == "sphere") return DemoShape::kSphere;
  throw Error("unknown demo shape '" + name + "' (expected bar, plane, cylinder or sphere)");
}

std::string demo_shape_name(DemoShape shape) {
  switch (shape) {
    case DemoShape::kBar:
      return "bar";
    case DemoShape::kPlane:
      return "plane";
    case DemoShape::kCylinder:
      return "cylinder";
    case DemoShape::kSphere:
      return "sphere";
  }
  return "?";
}

}  // namespace cf::deform
