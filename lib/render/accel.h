#pragma once
// Ray queries against triangle meshes through Embree 3 (one device, one
// scene, one geometry per mesh). Embree's types stay in accel.cpp.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace cf::render {

struct RayHit {
  double t = 0;       ///< distance along the (unit) direction
  int geometry = -1;  ///< index returned by add_triangles()
  int primitive = -1;
  double u = 0, v = 0;  ///< barycentrics of vertices 1 and 2
};

/// A ray of a batched query: origin, unit direction, and the interval
/// (tnear, tfar) of distances searched.
struct Ray {
  Eigen::Vector3d origin, dir;
  double tnear = 0, tfar = 0;  ///< tfar may be infinity
};

/// A ray as Embree stores it (single precision), for replaying recorded rays.
struct RawRay {
  float org[3], dir[3];
  float tnear, tfar;
};

class Accel {
 public:
  Accel();
  ~Accel();
  Accel(const Accel&) = delete;
  Accel& operator=(const Accel&) = delete;

  /// Adds a triangle mesh (V #V by 3, F #F by 3); returns its geometry index.
  int add_triangles(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F);
  /// Builds the BVH; call once after all meshes are added.
  void commit();

  /// Closest hit with t in (tnear, tfar); false when none. Thread-safe.
  bool intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double tnear, double tfar,
                 RayHit& hit) const;
  /// Whether anything lies on the ray with t in (tnear, tfar). Thread-safe.
  bool occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double tnear, double tfar) const;

  /// Closest hits of a batch (hits.size() == rays.size(); geometry -1 where
  /// none). coherent: the rays share origin and direction closely (camera
  /// rays of one pixel), so Embree traces them as packets. Thread-safe.
  void intersect(std::span<const Ray> rays, std::span<RayHit> hits, bool coherent) const;
  /// Occlusion of a batch: blocked[i] 1 when something lies on ray i. Thread-safe.
  void occluded(std::span<const Ray> rays, std::span<std::uint8_t> blocked, bool coherent) const;

  /// Traces rays[begin, end) with rtcIntersect1 alone, nothing else per ray
  /// (the raw-throughput baseline of the benchmark); returns how many hit.
  std::int64_t intersect_raw(const std::vector<RawRay>& rays, size_t begin, size_t end) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m;
};

}  // namespace cf::render
