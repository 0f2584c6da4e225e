// The acceleration structure's watertightness: rays aimed exactly at the
// shared edges and corners of a folded sheet, where a non-watertight test lets
// rays slip between two triangles, must hit it from either side. Embree's
// robust mode is not perfectly watertight either (embree issue 387): measured,
// 32 of 600k such rays miss with it, 23k without it.

#include "render/accel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "test_meshes.h"

namespace cf::render {
namespace {

// Rays towards random points on random edges of the bench's folded sheet (a
// height field over x, y), within 30° of vertical, starting 80 mm away above
// (or below) it; targets keep 45 mm from the border so every such ray crosses
// the sheet. Returns how many found nothing.
int edge_misses(int rays, bool from_below, std::uint32_t seed) {
  const io::ObjMesh sheet = testing::folded_sheet_mesh(100, 100, 6, 50);
  Accel accel;
  accel.add_triangles(sheet.V, sheet.F);
  accel.commit();
  const double x_max = sheet.V.col(0).maxCoeff(), y_max = sheet.V.col(1).maxCoeff();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<Eigen::Index> face(0, sheet.F.rows() - 1);
  int misses = 0, cast = 0;
  while (cast < rays) {
    const Eigen::Index f = face(rng);
    const int k = static_cast<int>(3 * u(rng)) % 3;
    const Eigen::Vector3d a = sheet.V.row(sheet.F(f, k)).transpose(),
                          b = sheet.V.row(sheet.F(f, (k + 1) % 3)).transpose();
    // Every eighth target a corner, where six triangles meet.
    const double t = cast % 8 == 0 ? 0.0 : u(rng);
    const Eigen::Vector3d target = a + t * (b - a);
    if (target.x() < 45 || target.x() > x_max - 45 || target.y() < 45 || target.y() > y_max - 45) continue;
    const double cos_t = 1 - u(rng) * (1 - std::cos(std::numbers::pi / 6)), phi = 2 * std::numbers::pi * u(rng);
    const double sin_t = std::sqrt(1 - cos_t * cos_t);
    const Eigen::Vector3d d(sin_t * std::cos(phi), sin_t * std::sin(phi), from_below ? cos_t : -cos_t);
    RayHit hit;
    if (!accel.intersect(target - 80 * d, d, 0, INFINITY, hit)) ++misses;
    ++cast;
  }
  return misses;
}

TEST(Accel, RaysAimedAtSharedEdgesAlmostNeverSlipThroughTheSheet) {
  // At most 1 in 10^3 (robust mode: 1 in 2·10^4; without: 1 in 26).
  EXPECT_LE(edge_misses(300000, false, 1), 300);
  EXPECT_LE(edge_misses(300000, true, 2), 300);
}

}  // namespace
}  // namespace cf::render
