#pragma once
// A pinhole camera: look-at, vertical field of view. Screen x runs along cross(up, forward),
// which is +x for a camera on -z looking at the origin, as in POV-Ray's default camera.
#include <cmath>

#include "proctex/base/transform.h"
#include "proctex/render/scene.h"

namespace proctex::render {

class CameraRays {
 public:
  CameraRays(const Camera& camera, int width, int height)
      : origin_(camera.position) {
    forward_ = normalize(camera.look_at - camera.position);
    right_ = normalize(cross(camera.up, forward_));
    up_ = cross(forward_, right_);
    const float tan_half = std::tan(camera.fov_degrees * 3.14159265358979323846f / 360.0f);
    const float aspect = static_cast<float>(width) / static_cast<float>(height);
    // direction() runs for every camera ray: scales, not divisions.
    x_scale_ = 2.0f * aspect * tan_half / static_cast<float>(width);
    x_offset_ = -aspect * tan_half;
    y_scale_ = -2.0f * tan_half / static_cast<float>(height);
    y_offset_ = tan_half;
  }
  const Vec3f& origin() const { return origin_; }
  // The (unnormalised) direction through film position (x, y), in pixels, y down.
  Vec3f direction(float x, float y) const {
    const float sx = x * x_scale_ + x_offset_;
    const float sy = y * y_scale_ + y_offset_;
    return forward_ + right_ * sx + up_ * sy;
  }
  // False when no ray through film positions [x0, x1] x [y0, y1] can reach the box
  // [lower, upper]: when the box lies wholly outside one side of that pyramid of rays. True
  // may still be a miss (a box beside a corner of the pyramid).
  bool may_reach(float x0, float y0, float x1, float y1, const Vec3f& lower,
                 const Vec3f& upper) const {
    if (!(lower[0] <= upper[0] && lower[1] <= upper[1] && lower[2] <= upper[2])) return false;
    const Vec3f corner[4] = {direction(x0, y0), direction(x1, y0), direction(x1, y1),
                             direction(x0, y1)};
    const Vec3f centre = direction(0.5f * (x0 + x1), 0.5f * (y0 + y1));
    // The pyramid's four sides, then the plane through the eye facing forward (the sides
    // alone also pass the mirrored pyramid behind the eye).
    for (int side = 0; side < 5; ++side) {
      Vec3f n = side < 4 ? cross(corner[side], corner[(side + 1) % 4]) : centre;
      if (dot(n, centre) < 0.0f) n = n * -1.0f;  // pointing into the pyramid
      bool all_outside = true;
      for (int k = 0; k < 8 && all_outside; ++k) {
        const Vec3f p = vec3(k & 1 ? upper[0] : lower[0], k & 2 ? upper[1] : lower[1],
                             k & 4 ? upper[2] : lower[2]);
        all_outside = dot(n, p - origin_) < 0.0f;
      }
      if (all_outside) return false;
    }
    return true;
  }

 private:
  Vec3f origin_, forward_, right_, up_;
  float x_scale_ = 0.0f, x_offset_ = 0.0f, y_scale_ = 0.0f, y_offset_ = 0.0f;
};

}  // namespace proctex::render
