#include "raw_scene.h"

#include <algorithm>
#include <stdexcept>

#include "bench_common.h"

namespace pathcast::bench {

bool RawScene::monitor(void* user, ssize_t bytes, bool /*post*/) {
  auto* self = static_cast<RawScene*>(user);
  const std::int64_t now = self->now_.fetch_add(bytes) + bytes;
  std::int64_t peak = self->peak_.load();
  while (now > peak && !self->peak_.compare_exchange_weak(peak, now)) {
  }
  return true;
}

RawScene::RawScene(const scene::SceneGeometry& geometry, RTCSceneFlags flags) {
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw std::runtime_error("rtcNewDevice failed");
  rtcSetDeviceMemoryMonitorFunction(device_, &RawScene::monitor, this);
  scene_ = rtcNewScene(device_);
  rtcSetSceneFlags(scene_, flags);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);  // as render/embree_scene.cpp
  unsigned id = 0;
  for (const scene::TriangleMesh& mesh : geometry.meshes) {
    if (mesh.triangle_count() == 0) continue;
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), mesh.vertex_count()));
    auto* i = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                             3 * sizeof(unsigned), mesh.triangle_count()));
    std::copy(mesh.positions.begin(), mesh.positions.end(), v);
    std::copy(mesh.indices.begin(), mesh.indices.end(), i);
    rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_HIGH);
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(scene_, g, id++);
    rtcReleaseGeometry(g);
  }
  for (const scene::Sphere& s : geometry.spheres) {
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_SPHERE_POINT);
    auto* v = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), 1));
    v[0] = float(s.center.x), v[1] = float(s.center.y), v[2] = float(s.center.z), v[3] = float(s.radius);
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(scene_, g, id++);
    rtcReleaseGeometry(g);
  }
  buffer_bytes_ = now_.load();
  const auto start = Clock::now();
  rtcCommitScene(scene_);
  build_seconds_ = seconds_since(start);
  total_bytes_ = now_.load();
  if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) throw std::runtime_error("Embree build failed");
}

RawScene::~RawScene() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

}  // namespace pathcast::bench
