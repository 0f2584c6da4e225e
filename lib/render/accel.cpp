#include "render/accel.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "util/check.h"
#include "util/error.h"

namespace cf::render {

struct Accel::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  int geometries = 0;
  bool committed = false;
};

namespace {
void device_error(void*, RTCError code, const char* str) {
  // Reported by the failing call's check below; stay quiet here.
  (void)code;
  (void)str;
}

void set_ray(RTCRay& r, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double tnear, double tfar) {
  r.org_x = static_cast<float>(o.x());
  r.org_y = static_cast<float>(o.y());
  r.org_z = static_cast<float>(o.z());
  r.dir_x = static_cast<float>(d.x());
  r.dir_y = static_cast<float>(d.y());
  r.dir_z = static_cast<float>(d.z());
  r.tnear = static_cast<float>(tnear);
  r.tfar = std::isinf(tfar) ? std::numeric_limits<float>::infinity() : static_cast<float>(tfar);
  r.time = 0;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
}
}  // namespace

Accel::Accel() : m(std::make_unique<Impl>()) {
  m->device = rtcNewDevice("verbose=0");
  if (!m->device)
    throw Error("cannot create the Embree device (error " + std::to_string(rtcGetDeviceError(nullptr)) + ")");
  rtcSetDeviceErrorFunction(m->device, device_error, nullptr);
  m->scene = rtcNewScene(m->device);
  rtcSetSceneBuildQuality(m->scene, RTC_BUILD_QUALITY_HIGH);
  // Robust mode costs about 15 % of a render's CPU time, but without it 3.9 %
  // of rays aimed at shared edges slip between the triangles (with it 0.005 %;
  // tests/render/accel_test.cpp): light would leak through the sheet.
  rtcSetSceneFlags(m->scene, RTC_SCENE_FLAG_ROBUST);
}

Accel::~Accel() {
  if (m->scene) rtcReleaseScene(m->scene);
  if (m->device) rtcReleaseDevice(m->device);
}

int Accel::add_triangles(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
  CHECK(!m->committed);
  RTCGeometry g = rtcNewGeometry(m->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                         3 * sizeof(float), static_cast<size_t>(V.rows())));
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                            3 * sizeof(unsigned), static_cast<size_t>(F.rows())));
  CHECK(vb != nullptr && ib != nullptr);
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    for (int k = 0; k < 3; ++k) vb[i * 3 + k] = static_cast<float>(V(i, k));
  for (Eigen::Index i = 0; i < F.rows(); ++i)
    for (int k = 0; k < 3; ++k) ib[i * 3 + k] = static_cast<unsigned>(F(i, k));
  rtcCommitGeometry(g);
  const unsigned id = rtcAttachGeometry(m->scene, g);
  rtcReleaseGeometry(g);
  CHECK_EQ(static_cast<int>(id), m->geometries);
  return m->geometries++;
}

void Accel::commit() {
  rtcCommitScene(m->scene);
  const RTCError err = rtcGetDeviceError(m->device);
  if (err != RTC_ERROR_NONE) throw Error("Embree failed to build the scene (error " + std::to_string(err) + ")");
  m->committed = true;
}

bool Accel::intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double tnear, double tfar,
                      RayHit& hit) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh;
  set_ray(rh.ray, o, d, tnear, tfar);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(m->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  hit.t = rh.ray.tfar;
  hit.geometry = static_cast<int>(rh.hit.geomID);
  hit.primitive = static_cast<int>(rh.hit.primID);
  hit.u = rh.hit.u;
  hit.v = rh.hit.v;
  return true;
}

bool Accel::occluded(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double tnear, double tfar) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay r;
  set_ray(r, o, d, tnear, tfar);
  rtcOccluded1(m->scene, &ctx, &r);
  return r.tfar < 0;  // Embree sets tfar to -inf on a hit
}

// Incoherent batches go through Embree's stream interface (rtcIntersect1M /
// rtcOccluded1M), which traces them one by one with no call overhead between
// them (measured: as many instructions as a loop of rtcIntersect1), converted
// in a per-thread scratch array, so a batch allocates nothing once warm.
namespace {
// Coherent rays in packets of 8 straight through rtcIntersect8: the stream
// interface's gathering into packets costs more than filling them here.
void intersect_packets(RTCScene scene, std::span<const Ray> rays, std::span<RayHit> hits) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  for (size_t begin = 0; begin < rays.size(); begin += 8) {
    const size_t n = std::min<size_t>(8, rays.size() - begin);
    alignas(32) int valid[8];
    alignas(32) RTCRayHit8 rh;
    for (size_t k = 0; k < 8; ++k) {
      valid[k] = k < n ? -1 : 0;
      const Ray& r = rays[begin + std::min(k, n - 1)];
      rh.ray.org_x[k] = static_cast<float>(r.origin.x());
      rh.ray.org_y[k] = static_cast<float>(r.origin.y());
      rh.ray.org_z[k] = static_cast<float>(r.origin.z());
      rh.ray.dir_x[k] = static_cast<float>(r.dir.x());
      rh.ray.dir_y[k] = static_cast<float>(r.dir.y());
      rh.ray.dir_z[k] = static_cast<float>(r.dir.z());
      rh.ray.tnear[k] = static_cast<float>(r.tnear);
      rh.ray.tfar[k] = static_cast<float>(r.tfar);
      rh.ray.time[k] = 0;
      rh.ray.mask[k] = 0xFFFFFFFFu;
      rh.ray.id[k] = 0;
      rh.ray.flags[k] = 0;
      rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.primID[k] = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect8(valid, scene, &ctx, &rh);
    for (size_t k = 0; k < n; ++k) {
      RayHit& h = hits[begin + k];
      if (rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {
        h = RayHit{};
        continue;
      }
      h.t = rh.ray.tfar[k];
      h.geometry = static_cast<int>(rh.hit.geomID[k]);
      h.primitive = static_cast<int>(rh.hit.primID[k]);
      h.u = rh.hit.u[k];
      h.v = rh.hit.v[k];
    }
  }
}

}  // namespace

void Accel::intersect(std::span<const Ray> rays, std::span<RayHit> hits, bool coherent) const {
  CHECK_EQ(rays.size(), hits.size());
  if (coherent) {
    intersect_packets(m->scene, rays, hits);
    return;
  }
  thread_local std::vector<RTCRayHit> scratch;
  if (scratch.size() < rays.size()) scratch.resize(rays.size());
  for (size_t i = 0; i < rays.size(); ++i) {
    RTCRayHit& rh = scratch[i];
    set_ray(rh.ray, rays[i].origin, rays[i].dir, rays[i].tnear, rays[i].tfar);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  }
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;  // coherent batches went to intersect_packets
  rtcIntersect1M(m->scene, &ctx, scratch.data(), static_cast<unsigned>(rays.size()), sizeof(RTCRayHit));
  for (size_t i = 0; i < rays.size(); ++i) {
    const RTCRayHit& rh = scratch[i];
    RayHit& h = hits[i];
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) {
      h = RayHit{};
      continue;
    }
    h.t = rh.ray.tfar;
    h.geometry = static_cast<int>(rh.hit.geomID);
    h.primitive = static_cast<int>(rh.hit.primID);
    h.u = rh.hit.u;
    h.v = rh.hit.v;
  }
}

void Accel::occluded(std::span<const Ray> rays, std::span<std::uint8_t> blocked, bool coherent) const {
  CHECK_EQ(rays.size(), blocked.size());
  thread_local std::vector<RTCRay> scratch;
  if (scratch.size() < rays.size()) scratch.resize(rays.size());
  for (size_t i = 0; i < rays.size(); ++i)
    set_ray(scratch[i], rays[i].origin, rays[i].dir, rays[i].tnear, rays[i].tfar);
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  rtcOccluded1M(m->scene, &ctx, scratch.data(), static_cast<unsigned>(rays.size()), sizeof(RTCRay));
  for (size_t i = 0; i < rays.size(); ++i) blocked[i] = scratch[i].tfar < 0 ? 1 : 0;
}

std::int64_t Accel::intersect_raw(const std::vector<RawRay>& rays, size_t begin, size_t end) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  std::int64_t hits = 0;
  for (size_t i = begin; i < end; ++i) {
    const RawRay& s = rays[i];
    RTCRayHit rh;
    rh.ray.org_x = s.org[0];
    rh.ray.org_y = s.org[1];
    rh.ray.org_z = s.org[2];
    rh.ray.dir_x = s.dir[0];
    rh.ray.dir_y = s.dir[1];
    rh.ray.dir_z = s.dir[2];
    rh.ray.tnear = s.tnear;
    rh.ray.tfar = s.tfar;
    rh.ray.time = 0;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(m->scene, &ctx, &rh);
    hits += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
  }
  return hits;
}

}  // namespace cf::render
