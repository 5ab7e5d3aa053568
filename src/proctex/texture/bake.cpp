#include "proctex/texture/bake.h"

#include <cmath>
#include <string>
#include <vector>

#include "proctex/base/error.h"
#include "proctex/base/parallel.h"
#include "proctex/texture/evaluator.h"

namespace proctex::texture {

namespace {

void check(const BakeOptions& options) {
  if (options.width < 1 || options.height < 1 || options.width > 65536 || options.height > 65536)
    throw UserError("--size " + std::to_string(options.width) + "x" +
                    std::to_string(options.height) + ": width and height must be 1 to 65536");
  if (options.spp < 1 || options.spp > 64)
    throw UserError("--spp " + std::to_string(options.spp) + ": must be 1 to 64");
  for (float value : options.region)
    if (!std::isfinite(value)) throw UserError("--region: values must be finite numbers");
  if (options.region[0] == options.region[2] || options.region[1] == options.region[3])
    throw UserError("--region: x0 = x1 or y0 = y1 leaves nothing to bake");
}

// The samples of one strip of pixel rows, laid out as 2x2 quads for the executor.
struct Strip {
  std::vector<float> px, py, pz, u, v;
  std::vector<float> r, g, b, a, opacity;
  void resize(std::size_t lanes) {
    for (auto* plane : {&px, &py, &pz, &u, &v, &r, &g, &b, &a, &opacity}) plane->assign(lanes, 0.0f);
  }
};

}  // namespace

image::Image bake(const Texture& texture, const vm::ParameterValues& parameters,
                  const BakeOptions& options) {
  check(options);
  const int n = options.spp;
  const std::size_t width = static_cast<std::size_t>(options.width);
  const std::size_t sample_width = width * n;
  const std::size_t sample_height = static_cast<std::size_t>(options.height) * n;
  const std::size_t quad_columns = (sample_width + 1) / 2;
  // One work unit is two pixel rows: 2n sample rows, n rows of quads, for any n.
  const std::size_t units = (static_cast<std::size_t>(options.height) + 1) / 2;
  const auto [x0, y0, x1, y1] = options.region;
  image::Image image(options.width, options.height, 4);
  const float weight = 1.0f / static_cast<float>(n * n);

  EvaluatorOptions evaluator_options;
  evaluator_options.max_iterations = options.max_iterations;
  evaluator_options.reference = options.reference;
  evaluator_options.time = options.time;
  if (options.tileable) evaluator_options.tile = {x1 - x0, y1 - y0};

  parallel_for_chunks(units, 1, options.threads, [&](std::size_t begin, std::size_t end) {
    Evaluator evaluator(texture, parameters, evaluator_options);
    Strip strip;
    const std::size_t lanes = quad_columns * 4;
    strip.resize(lanes);
    std::vector<float> accumulator(2 * width * 4);
    for (std::size_t unit = begin; unit < end; ++unit) {
      std::fill(accumulator.begin(), accumulator.end(), 0.0f);
      for (std::size_t quad_row = 0; quad_row < static_cast<std::size_t>(n); ++quad_row) {
        // Sample rows (from the top) of this quad row: `upper` is window y + 1.
        const std::size_t lower = unit * 2 * n + 2 * quad_row + 1, upper = lower - 1;
        for (std::size_t q = 0; q < quad_columns; ++q)
          for (std::size_t k = 0; k < 4; ++k) {
            const std::size_t lane = 4 * q + k;
            const std::size_t sx = 2 * q + (k & 1), sy = (k & 2) ? upper : lower;
            const float u = (static_cast<float>(sx) + 0.5f) / static_cast<float>(sample_width);
            const float v = 1.0f - (static_cast<float>(sy) + 0.5f) / static_cast<float>(sample_height);
            strip.u[lane] = u;
            strip.v[lane] = v;
            strip.px[lane] = x0 + u * (x1 - x0);
            strip.py[lane] = y0 + v * (y1 - y0);
          }
        vm::ShadingBatch batch;
        batch.count = lanes;
        batch.quads = true;
        batch.P[0] = strip.px.data();
        batch.P[1] = strip.py.data();
        batch.P[2] = strip.pz.data();
        batch.uv[0] = strip.u.data();
        batch.uv[1] = strip.v.data();
        vm::OutputBatch out;
        out.color[0] = strip.r.data();
        out.color[1] = strip.g.data();
        out.color[2] = strip.b.data();
        out.color[3] = strip.a.data();
        out.opacity = strip.opacity.data();
        evaluator.run(batch, out);
        // Box filter: each sample adds to its pixel, in a fixed order.
        for (std::size_t lane = 0; lane < lanes; ++lane) {
          const std::size_t k = lane & 3, q = lane >> 2;
          const std::size_t sx = 2 * q + (k & 1), sy = (k & 2) ? upper : lower;
          if (sx >= sample_width || sy >= sample_height) continue;
          const std::size_t row = sy / n - unit * 2, column = sx / n;
          float* pixel = &accumulator[(row * width + column) * 4];
          pixel[0] += strip.r[lane] * weight;
          pixel[1] += strip.g[lane] * weight;
          pixel[2] += strip.b[lane] * weight;
          pixel[3] += strip.a[lane] * strip.opacity[lane] * weight;
        }
      }
      for (std::size_t row = 0; row < 2; ++row) {
        const std::size_t y = unit * 2 + row;
        if (y >= static_cast<std::size_t>(options.height)) break;
        std::copy_n(&accumulator[row * width * 4], width * 4,
                    &image.pixels[y * width * 4]);
      }
    }
  });
  return image;
}

}  // namespace proctex::texture
