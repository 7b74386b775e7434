#include "luxbound/embree_polygon_scene.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>

#include "absl/strings/str_cat.h"

namespace luxbound {
namespace {

const char* error_name(RTCError e) {
  switch (e) {
    case RTC_ERROR_NONE:
      return "no error";
    case RTC_ERROR_UNKNOWN:
      return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
  }
  return "unrecognised error";
}

// For a call that returned null: never OK, even if Embree recorded no error.
absl::Status embree_failure(RTCDevice device, const char* call) {
  absl::Status st = embree_status(device, call);
  return st.ok() ? absl::InternalError(absl::StrCat("Embree ", call, " returned null")) : st;
}

}  // namespace

float to_embree_float(double v) { return static_cast<float>(v); }

bool fits_embree_float(double v) {
  return std::isfinite(v) && std::fabs(v) <= std::numeric_limits<float>::max();
}

absl::Status embree_status(RTCDevice device, const char* call) {
  const RTCError e = rtcGetDeviceError(device);
  if (e == RTC_ERROR_NONE) return absl::OkStatus();
  return absl::InternalError(absl::StrCat("Embree ", call, " failed: ", error_name(e)));
}

void EmbreePolygonScene::DeviceRelease::operator()(RTCDeviceTy* device) const {
  rtcReleaseDevice(device);
}
void EmbreePolygonScene::SceneRelease::operator()(RTCSceneTy* scene) const {
  rtcReleaseScene(scene);
}

EmbreePolygonScene::EmbreePolygonScene(EmbreePolygonScene&&) noexcept = default;
EmbreePolygonScene& EmbreePolygonScene::operator=(EmbreePolygonScene&& other) noexcept {
  if (this != &other) {
    scene_ = std::move(other.scene_);  // the scene before the device it belongs to
    device_ = std::move(other.device_);
    triangle_polygon_ = std::move(other.triangle_polygon_);
  }
  return *this;
}
EmbreePolygonScene::~EmbreePolygonScene() {
  scene_.reset();
  device_.reset();
}

absl::StatusOr<EmbreePolygonScene> EmbreePolygonScene::build(
    std::span<const std::span<const Vec3>> polygons) {
  size_t vertex_count = 0, triangle_count = 0;
  for (std::span<const Vec3> v : polygons) {
    vertex_count += v.size();
    triangle_count += v.size() >= 3 ? v.size() - 2 : 0;
  }
  if (vertex_count > std::numeric_limits<unsigned>::max() ||
      polygons.size() > static_cast<size_t>(std::numeric_limits<int>::max())) {
    return absl::InvalidArgumentError("too many vertices for Embree's 32-bit indices");
  }
  EmbreePolygonScene s;
  s.device_.reset(rtcNewDevice(nullptr));
  if (!s.device_) return embree_failure(nullptr, "rtcNewDevice");
  RTCDevice device = s.device_.get();
  // Queries ignore polygons through filter functions, and occluders block from both sides.
  if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_FILTER_FUNCTION_SUPPORTED) != 1) {
    return absl::FailedPreconditionError("Embree was built without filter functions");
  }
  if (rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_BACKFACE_CULLING_ENABLED) != 0) {
    return absl::FailedPreconditionError("Embree was built with back-face culling");
  }
  s.scene_.reset(rtcNewScene(device));
  if (!s.scene_) return embree_failure(device, "rtcNewScene");
  RTCScene scene = s.scene_.get();
  // ROBUST: no accuracy-reducing shortcuts; CONTEXT_FILTER: the per-query filters.
  rtcSetSceneFlags(scene, static_cast<RTCSceneFlags>(RTC_SCENE_FLAG_ROBUST |
                                                     RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION));
  if (absl::Status st = embree_status(device, "rtcSetSceneFlags"); !st.ok()) return st;

  if (triangle_count > 0) {
    std::unique_ptr<RTCGeometryTy, void (*)(RTCGeometry)> geometry(
        rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE), rtcReleaseGeometry);
    if (!geometry) return embree_failure(device, "rtcNewGeometry");
    auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_VERTEX,
                                                           0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                           vertex_count));
    auto* ib = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geometry.get(), RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), triangle_count));
    if (!vb || !ib) return embree_failure(device, "rtcSetNewGeometryBuffer");
    s.triangle_polygon_.reserve(triangle_count);
    unsigned base = 0;
    for (size_t i = 0; i < polygons.size(); ++i) {
      const std::span<const Vec3> v = polygons[i];
      for (const Vec3& p : v) {
        *vb++ = to_embree_float(p.x);
        *vb++ = to_embree_float(p.y);
        *vb++ = to_embree_float(p.z);
      }
      for (unsigned k = 1; k + 1 < v.size(); ++k) {
        *ib++ = base;
        *ib++ = base + k;
        *ib++ = base + k + 1;
        s.triangle_polygon_.push_back(static_cast<int>(i));
      }
      base += static_cast<unsigned>(v.size());
    }
    rtcCommitGeometry(geometry.get());
    rtcAttachGeometry(scene, geometry.get());
    if (absl::Status st = embree_status(device, "rtcAttachGeometry"); !st.ok()) return st;
  }
  rtcCommitScene(scene);
  if (absl::Status st = embree_status(device, "rtcCommitScene"); !st.ok()) return st;
  return s;
}

}  // namespace luxbound
