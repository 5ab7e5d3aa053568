#pragma once
// The prepared objects as one Embree scene. Analytic shapes are user geometries whose callbacks
// move the ray into object space and call shapes.h; tessellated objects are triangle meshes in
// world space. Geometry ID = object index. For every hit the ray's Ng holds the OBJECT-space
// shading normal and (u, v) the surface uv (analytic shapes) or the barycentrics (triangles).
#include <embree3/rtcore.h>

#include "proctex/render/detail/prepared.h"

namespace proctex::render::detail {

// An axis-aligned box around every object, in world space; empty (lower > upper) for no objects.
struct SceneBounds {
  Vec3f lower, upper;
};

class EmbreeScene {
 public:
  explicit EmbreeScene(const PreparedScene& scene);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene handle() const { return scene_; }
  SceneBounds bounds() const;

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

}  // namespace proctex::render::detail
