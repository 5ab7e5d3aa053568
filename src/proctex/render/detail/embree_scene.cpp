#include "proctex/render/detail/embree_scene.h"

#include <cmath>
#include <limits>
#include <string>

#include "proctex/base/error.h"
#include "proctex/render/shapes.h"

namespace proctex::render::detail {
namespace {

const PreparedObject& object_of(void* user) { return *static_cast<const PreparedObject*>(user); }

void shape_bounds(const RTCBoundsFunctionArguments* args) {
  const PreparedObject& o = object_of(args->geometryUserPtr);
  const Box3 box = bounds(o.source->shape);
  Vec3f lo = vec3(1e30f, 1e30f, 1e30f), hi = vec3(-1e30f, -1e30f, -1e30f);
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3f p = o.to_world.point(vec3(corner & 1 ? box.hi[0] : box.lo[0],
                                          corner & 2 ? box.hi[1] : box.lo[1],
                                          corner & 4 ? box.hi[2] : box.lo[2]));
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  RTCBounds* b = args->bounds_o;
  b->lower_x = lo[0];
  b->lower_y = lo[1];
  b->lower_z = lo[2];
  b->upper_x = hi[0];
  b->upper_y = hi[1];
  b->upper_z = hi[2];
}

// The ray in object space; t keeps its meaning because the map is affine.
Ray object_ray(const PreparedObject& o, RTCRayN* ray, unsigned n, unsigned i) {
  Ray r;
  r.origin = o.to_object.point(
      vec3(RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i)));
  r.direction = o.to_object.vector(
      vec3(RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i)));
  r.tmin = RTCRayN_tnear(ray, n, i);
  r.tmax = RTCRayN_tfar(ray, n, i);
  return r;
}

void shape_intersect(const RTCIntersectFunctionNArguments* args) {
  const PreparedObject& o = object_of(args->geometryUserPtr);
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const std::optional<SurfaceHit> h = intersect(o.source->shape, object_ray(o, ray, args->N, i));
    if (!h) continue;
    RTCRayN_tfar(ray, args->N, i) = h->t;
    RTCHitN_Ng_x(hit, args->N, i) = h->normal[0];
    RTCHitN_Ng_y(hit, args->N, i) = h->normal[1];
    RTCHitN_Ng_z(hit, args->N, i) = h->normal[2];
    RTCHitN_u(hit, args->N, i) = h->uv[0];
    RTCHitN_v(hit, args->N, i) = h->uv[1];
    RTCHitN_primID(hit, args->N, i) = args->primID;
    RTCHitN_geomID(hit, args->N, i) = args->geomID;
    RTCHitN_instID(hit, args->N, i, 0) = args->context->instID[0];
  }
}

// Transmissive objects let shadow rays through (unattenuated: a cheap stand-in for caustics,
// better than the black shadow a glass ball would otherwise cast).
bool casts_shadow(const PreparedObject& o) { return o.source->material.transmission <= 0.0f; }

void pass_transmissive(const RTCFilterFunctionNArguments* args) {
  for (unsigned i = 0; i < args->N; ++i) args->valid[i] = 0;
}

void shape_occluded(const RTCOccludedFunctionNArguments* args) {
  const PreparedObject& o = object_of(args->geometryUserPtr);
  if (!casts_shadow(o)) return;
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    if (intersect(o.source->shape, object_ray(o, args->ray, args->N, i)))
      RTCRayN_tfar(args->ray, args->N, i) = -std::numeric_limits<float>::infinity();
  }
}

RTCGeometry analytic_geometry(RTCDevice device, const PreparedObject& o) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(g, 1);
  rtcSetGeometryUserData(g, const_cast<PreparedObject*>(&o));
  rtcSetGeometryBoundsFunction(g, shape_bounds, nullptr);
  rtcSetGeometryIntersectFunction(g, shape_intersect);
  rtcSetGeometryOccludedFunction(g, shape_occluded);
  return g;
}

RTCGeometry triangle_geometry(RTCDevice device, const PreparedObject& o) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), o.mesh.positions.size()));
  for (std::size_t v = 0; v < o.mesh.positions.size(); ++v) {
    const Vec3f p = o.to_world.point(o.mesh.positions[v]);
    vertices[3 * v] = p[0];
    vertices[3 * v + 1] = p[1];
    vertices[3 * v + 2] = p[2];
  }
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), o.mesh.triangles.size()));
  for (std::size_t t = 0; t < o.mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) indices[3 * t + static_cast<std::size_t>(k)] = o.mesh.triangles[t][static_cast<std::size_t>(k)];
  return g;
}

}  // namespace

EmbreeScene::EmbreeScene(const PreparedScene& prepared) {
  device_ = rtcNewDevice(nullptr);
  if (!device_) throw UserError("Embree: cannot create a device");
  scene_ = rtcNewScene(device_);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);  // no rays slipping between triangles
  for (std::size_t i = 0; i < prepared.objects.size(); ++i) {
    const PreparedObject& o = prepared.objects[i];
    RTCGeometry g = o.triangles ? triangle_geometry(device_, o) : analytic_geometry(device_, o);
    if (o.triangles && !casts_shadow(o)) rtcSetGeometryOccludedFilterFunction(g, pass_transmissive);
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(scene_, g, static_cast<unsigned>(i));
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(scene_);
}

SceneBounds EmbreeScene::bounds() const {
  RTCBounds b;
  rtcGetSceneBounds(scene_, &b);
  // Widened a little, so that rays grazing the box are never culled by rounding.
  const Vec3f lower = vec3(b.lower_x, b.lower_y, b.lower_z);
  const Vec3f upper = vec3(b.upper_x, b.upper_y, b.upper_z);
  const Vec3f margin = (upper - lower) * 1e-3f + vec3(1e-4f, 1e-4f, 1e-4f);
  return {lower - margin, upper + margin};
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

}  // namespace proctex::render::detail
