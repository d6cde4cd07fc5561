#include "raycast/BoundaryEntries.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <embree3/rtcore.h>
#include <glm/geometric.hpp>

#include "core/Error.h"
#include "core/OutOfMemory.h"

namespace ptvr::raycast {

namespace {

// Embree's rays start at tnear ≥ 0; ours run along the whole line (the walk starts at the
// first entry even behind the eye), so its rays start this far before o: beyond the unit
// sphere the normalised mesh lies in.
constexpr float kLead = 4.f;

// Embree's error code, in words.
std::string embreeError(RTCError e) {
  switch (e) {
    case RTC_ERROR_OUT_OF_MEMORY: return outOfMemoryMessage();
    case RTC_ERROR_UNSUPPORTED_CPU: return "this CPU is not supported";
    case RTC_ERROR_INVALID_ARGUMENT: return "an invalid argument";
    case RTC_ERROR_INVALID_OPERATION: return "an invalid operation";
    case RTC_ERROR_CANCELLED: return "cancelled";
    default: return "error " + std::to_string(int(e));
  }
}

// The intersect context of one query: Embree's first, then where the hits go.
struct CollectContext {
  RTCIntersectContext embree;
  std::vector<Entry>* out;
};

// Records the hits the ray enters through (outward normal against the direction) and
// rejects every hit, so that the traversal goes on to the next.
void collectEntering(const RTCFilterFunctionNArguments* args) {
  const auto* normals = static_cast<const glm::vec3*>(args->geometryUserPtr);
  auto* context = reinterpret_cast<const CollectContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    args->valid[i] = 0;
    const glm::vec3 d(RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i),
                      RTCRayN_dir_z(args->ray, args->N, i));
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    if (glm::dot(normals[prim], d) < 0.f)
      context->out->push_back({std::int32_t(prim), RTCRayN_tfar(args->ray, args->N, i) - kLead});
  }
}

}  // namespace

BoundaryEntries::BoundaryEntries(const WalkMesh& mesh) {
  device_ = rtcNewDevice("verbose=0");
  if (!device_) throw Error("raycast: Embree: rtcNewDevice failed: " + embreeError(rtcGetDeviceError(nullptr)));
  scene_ = rtcNewScene(device_);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
  if (!mesh.boundary.empty()) {
    RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT3, 4 * sizeof(float),
                                                          mesh.vertices.size()));
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.boundary.size()));
    if (!v || !idx) {
      rtcReleaseGeometry(g);
      release();
      throw Error("raycast: Embree could not allocate buffers for " + std::to_string(mesh.boundary.size()) +
                  " boundary triangles: " + outOfMemoryMessage());
    }
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
      for (int k = 0; k < 4; ++k) v[4 * i + k] = mesh.vertices[i][k];
    for (std::size_t i = 0; i < mesh.boundary.size(); ++i)
      for (int k = 0; k < 3; ++k) idx[3 * i + k] = mesh.boundary[i].v[k];
    rtcSetGeometryUserData(g, const_cast<glm::vec3*>(mesh.boundaryNormals.data()));
    rtcSetGeometryIntersectFilterFunction(g, collectEntering);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene_, g);
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(scene_);
  if (const RTCError e = rtcGetDeviceError(device_); e != RTC_ERROR_NONE) {
    release();
    throw Error("raycast: Embree scene build failed: " + embreeError(e));
  }
}

BoundaryEntries::~BoundaryEntries() { release(); }

BoundaryEntries::BoundaryEntries(BoundaryEntries&& o) noexcept
    : device_(std::exchange(o.device_, nullptr)), scene_(std::exchange(o.scene_, nullptr)) {}

BoundaryEntries& BoundaryEntries::operator=(BoundaryEntries&& o) noexcept {
  if (this != &o) {
    release();
    device_ = std::exchange(o.device_, nullptr);
    scene_ = std::exchange(o.scene_, nullptr);
  }
  return *this;
}

void BoundaryEntries::release() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
  scene_ = nullptr;
  device_ = nullptr;
}

void BoundaryEntries::entering(const glm::vec3& o, const glm::vec3& d, float tMax,
                               std::vector<Entry>& out) const {
  out.clear();
  if (!scene_) return;
  CollectContext context;
  rtcInitIntersectContext(&context.embree);
  context.out = &out;
  RTCRayHit rh{};
  rh.ray.org_x = o.x - kLead * d.x;
  rh.ray.org_y = o.y - kLead * d.y;
  rh.ray.org_z = o.z - kLead * d.z;
  rh.ray.dir_x = d.x;
  rh.ray.dir_y = d.y;
  rh.ray.dir_z = d.z;
  rh.ray.tnear = 0.f;
  rh.ray.tfar = std::isfinite(tMax) ? tMax + kLead : std::numeric_limits<float>::infinity();
  rh.ray.mask = ~0u;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene_, &context.embree, &rh);
  std::sort(out.begin(), out.end(), [](const Entry& a, const Entry& b) { return a.t < b.t; });
}

}  // namespace ptvr::raycast
