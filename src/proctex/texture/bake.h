#pragma once
// Baking a texture into an image: the program evaluated over a pixel grid of the plane z = 0.
//
// Pixel (i, j), j = 0 the top row, is shaded at u = (i + 0.5) / W, v = 1 - (j + 0.5) / H with
// uv = (u, v), P = (x0 + u (x1 - x0), y0 + v (y1 - y0), 0) for the region (x0, y0, x1, y1),
// N = (0, 0, 1) and gl_FragCoord.xy = (i + 0.5, H - j - 0.5), GL's window coordinates. With
// spp = n, each pixel is the box-filtered mean of n x n stratified samples (sub-pixel centres,
// gl_FragCoord at each sample's own place). Samples are shaded in 2x2 quads (window y up), so dFdx, dFdy and fwidth
// are the change to the next sample across and up, as on a GPU.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "proctex/image/image.h"
#include "proctex/texture/texture.h"
#include "proctex/vm/parameter_values.h"

namespace proctex::texture {

struct BakeOptions {
  int width = 512;
  int height = 512;
  std::array<float, 4> region{0.0f, 0.0f, 1.0f, 1.0f};  // x0, y0, x1, y1
  int spp = 1;                                          // n: n x n samples per pixel
  // Sets the uniform input `tile` to the region's size, so that textures whose periodic noises
  // take their period from it (pnoise(p, tile * f), ...) repeat exactly once over the region.
  bool tileable = false;
  int threads = 0;  // 0: all hardware threads
  float time = 0.0f;
  std::uint64_t max_iterations = 1'000'000;
  bool reference = false;  // use the scalar reference executor (tests)
  // Only rows [first_row, first_row + row_count) of the width x height image (a band of a job
  // split over machines; first_row even, as pixel quads pair rows): the image holds just them,
  // the same bits as those rows of the whole bake. row_count 0: every row.
  int first_row = 0, row_count = 0;
};

// RGBA: the program's colour, alpha times its opacity. Throws UserError for bad options and for
// run-time errors of the program (a loop over its budget).
image::Image bake(const Texture& texture, const vm::ParameterValues& parameters,
                  const BakeOptions& options);

// As bake(), into `image`, whose storage is reused when it already has the size (a fresh 64 MB
// image costs more to fault in, on some machines, than baking a simple texture into it).
void bake_into(const Texture& texture, const vm::ParameterValues& parameters,
               const BakeOptions& options, image::Image& image);

// The named outputs (`out float height;`, ...) instead of the colour: their components, in the
// order named, as the image's channels, box-filtered as the colour is. UserError for a name the
// texture does not output.
image::Image bake_outputs(const Texture& texture, const vm::ParameterValues& parameters, const BakeOptions& options,
                          const std::vector<std::string>& names);

}  // namespace proctex::texture
