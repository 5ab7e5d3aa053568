#pragma once
// Rendering a scene, wavefront style (../../../../shared/design/ARCHITECTURE.md): the image is
// cut into 16 x 16 pixel tiles; a tile's camera rays (spp x spp stratified samples per pixel,
// in 2x2 pixel quads so that textures get screen-space derivatives) are intersected as one
// Embree stream, the hits of each object become one shading batch for the texture VM, and the
// shadow, reflection and refraction rays they spawn are the next batches. Samples are splatted
// with the scene's filter; tiles are merged in a fixed order, so the image has the same bits for
// any thread count.
#include <array>
#include <functional>
#include <optional>

#include "proctex/image/image.h"
#include "proctex/render/scene.h"

namespace proctex::render {

struct RenderOptions {
  int threads = 0;      // 0: all hardware threads
  float time = 0.0f;    // the textures' input `time`
  // For the uniforms shader tools bind by themselves (texture/conventions.h): the frame's
  // number, the time since the previous frame (0: a still) and the mouse in window pixels.
  int frame = 0;
  float time_delta = 0.0f;
  std::optional<std::array<float, 2>> mouse;
  bool aovs = false;    // also fill RenderResult's normal, depth and albedo
  // Only rows [first, first + count) of the image (a band of a job split over machines): the
  // result holds just them, the same bits as those rows of the whole image, for only the tiles
  // whose filter margin reaches them. (The film is still the whole image's.)
  struct Rows {
    int first = 0, count = 0;
  };
  std::optional<Rows> rows;
  std::function<void(int done, int total)> progress;  // tiles
};

struct RenderResult {
  image::Image color;   // linear RGB
  // With RenderOptions::aovs (else empty):
  image::Image normal;  // world-space shading normal of the first hit, 0 on misses
  image::Image depth;   // distance to the first hit, 0 on misses
  image::Image albedo;  // the first hit's texture colour
  double seconds = 0.0;
  double rays = 0.0;    // camera, shadow and secondary rays traced
};

// UserError for a scene that cannot be prepared (a texture that does not compile, a mesh that
// cannot be read, a bad parameter).
RenderResult render(const Scene& scene, const RenderOptions& options = {});

}  // namespace proctex::render
