#include "proctex/texture/bake.h"

#include <algorithm>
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
  if (options.first_row < 0 || options.first_row % 2 != 0 || options.row_count < 0 ||
      options.first_row + std::max(options.row_count, 1) > options.height)
    throw UserError("rows " + std::to_string(options.first_row) + " + " + std::to_string(options.row_count) +
                    ": a band of the image's rows must start at an even row inside it");
}

// Where the lanes of one row of quads sit. A row of quads covers sample rows `upper` (window
// y + 1, lanes 2 and 3 of each quad) and `lower` = upper + 1 (lanes 0 and 1); everything that
// depends only on the column is the same for every row of quads, so it is computed once.
struct QuadLayout {
  std::size_t lanes = 0;
  std::vector<float> u, px, pz, fx;      // per lane (fx: gl_FragCoord.x)
  std::vector<std::uint32_t> column;     // per lane: its pixel column, or kOutside
  static constexpr std::uint32_t kOutside = 0xffffffffu;

  QuadLayout(std::size_t sample_width, int n, float x0, float x1) {
    const std::size_t quad_columns = (sample_width + 1) / 2;
    lanes = quad_columns * 4;
    u.resize(lanes);
    px.resize(lanes);
    pz.assign(lanes, 0.0f);
    fx.resize(lanes);
    column.resize(lanes);
    for (std::size_t lane = 0; lane < lanes; ++lane) {
      const std::size_t sx = 2 * (lane >> 2) + (lane & 1);
      u[lane] = (static_cast<float>(sx) + 0.5f) / static_cast<float>(sample_width);
      px[lane] = x0 + u[lane] * (x1 - x0);
      fx[lane] = (static_cast<float>(sx) + 0.5f) / static_cast<float>(n);
      column[lane] = sx < sample_width ? static_cast<std::uint32_t>(sx / n) : kOutside;
    }
  }
};

// One thread's buffers for a row of quads: the varying v, P.y and gl_FragCoord.y, and the outputs.
struct QuadRow {
  std::vector<float> v, py, fy, r, g, b, a, opacity;
  std::vector<std::vector<float>> named;  // bake_outputs: one plane per channel
  QuadRow(std::size_t lanes, std::size_t named_channels) : named(named_channels, std::vector<float>(lanes, 0.0f)) {
    for (auto* plane : {&v, &py, &fy, &r, &g, &b, &a, &opacity}) plane->assign(lanes, 0.0f);
  }
};

// The channels of the named outputs, in order: each output's components.
std::size_t channels_of(const Texture& texture, const std::vector<std::string>& names) {
  std::size_t channels = 0;
  for (const std::string& name : names) {
    const auto& outputs = texture.program().outputs;
    const auto found = std::find_if(outputs.begin(), outputs.end(), [&](const ir::Output& o) { return o.name == name; });
    if (found == outputs.end()) throw UserError("the texture has no output '" + name + "'");
    channels += found->regs.size();
  }
  return channels;
}

void bake_channels(const Texture& texture, const vm::ParameterValues& parameters, const BakeOptions& options,
                   const std::vector<std::string>& names, image::Image& image);

constexpr std::size_t kUnitsPerChunk = 8;

}  // namespace

image::Image bake(const Texture& texture, const vm::ParameterValues& parameters,
                  const BakeOptions& options) {
  image::Image image;
  bake_into(texture, parameters, options, image);
  return image;
}

void bake_into(const Texture& texture, const vm::ParameterValues& parameters,
               const BakeOptions& options, image::Image& image) {
  bake_channels(texture, parameters, options, {}, image);
}

image::Image bake_outputs(const Texture& texture, const vm::ParameterValues& parameters, const BakeOptions& options,
                          const std::vector<std::string>& names) {
  image::Image image;
  bake_channels(texture, parameters, options, names, image);
  return image;
}

namespace {

// The colour (no names) or the named outputs' channels, box-filtered over each pixel's samples.
void bake_channels(const Texture& texture, const vm::ParameterValues& parameters, const BakeOptions& options,
                   const std::vector<std::string>& names, image::Image& image) {
  check(options);
  const std::size_t named = channels_of(texture, names);
  const std::size_t channels = names.empty() ? 4 : named;
  const int n = options.spp;
  const std::size_t width = static_cast<std::size_t>(options.width);
  const std::size_t height = static_cast<std::size_t>(options.height);
  const std::size_t sample_width = width * n;
  const std::size_t sample_height = height * n;
  // A band of rows (BakeOptions::first_row): the units that cover it; the image holds its rows.
  const std::size_t first_row = static_cast<std::size_t>(options.first_row);
  const std::size_t rows = options.row_count > 0 ? static_cast<std::size_t>(options.row_count) : height - first_row;
  // One work unit is two pixel rows: 2n sample rows, n rows of quads, for any n.
  const std::size_t first_unit = first_row / 2;
  const std::size_t units = (first_row + rows + 1) / 2 - first_unit;
  // Plain names, not a structured binding: clang 14 (the fuzz preset's) cannot capture those.
  const float x0 = options.region[0], y0 = options.region[1], x1 = options.region[2], y1 = options.region[3];
  const QuadLayout layout(sample_width, n, x0, x1);
  const std::size_t lanes = layout.lanes;
  if (image.width != options.width || image.height != static_cast<int>(rows) || image.channels != static_cast<int>(channels))
    image = image::Image(options.width, static_cast<int>(rows), static_cast<int>(channels));
  const float weight = 1.0f / static_cast<float>(n * n);

  EvaluatorOptions evaluator_options;
  evaluator_options.max_iterations = options.max_iterations;
  evaluator_options.reference = options.reference;
  evaluator_options.time = options.time;
  if (options.tileable) evaluator_options.tile = {x1 - x0, y1 - y0};

  // Chunks of several units: each chunk builds its own executor (registers, noise tables).
  parallel_for_chunks(units, kUnitsPerChunk, options.threads, [&](std::size_t begin, std::size_t end) {
    Evaluator evaluator(texture, parameters, evaluator_options);
    QuadRow row(lanes, named);
    vm::ShadingBatch batch;
    batch.count = lanes;
    batch.quads = true;
    batch.P[0] = layout.px.data();
    batch.P[1] = row.py.data();
    batch.P[2] = layout.pz.data();
    batch.uv[0] = layout.u.data();
    batch.uv[1] = row.v.data();
    batch.frag_coord[0] = layout.fx.data();
    batch.frag_coord[1] = row.fy.data();
    vm::OutputBatch out;
    if (names.empty()) {
      out.color[0] = row.r.data();
      out.color[1] = row.g.data();
      out.color[2] = row.b.data();
      out.color[3] = row.a.data();
      out.opacity = row.opacity.data();
    }
    for (std::size_t i = 0, c = 0; i < names.size(); ++i) {
      vm::NamedOutput o{names[i], {}};
      const std::size_t count = channels_of(texture, {names[i]});
      for (std::size_t k = 0; k < count; ++k) o.planes.push_back(row.named[c++].data());
      out.other.push_back(std::move(o));
    }
    std::vector<float> accumulator(2 * width * channels);
    for (std::size_t unit = first_unit + begin; unit < first_unit + end; ++unit) {
      std::fill(accumulator.begin(), accumulator.end(), 0.0f);
      for (std::size_t quad_row = 0; quad_row < static_cast<std::size_t>(n); ++quad_row) {
        // Sample rows from the top; `upper` is window y + 1 (lanes 2 and 3).
        const std::size_t upper = unit * 2 * n + 2 * quad_row, lower = upper + 1;
        const float v_of[2] = {
            1.0f - (static_cast<float>(lower) + 0.5f) / static_cast<float>(sample_height),
            1.0f - (static_cast<float>(upper) + 0.5f) / static_cast<float>(sample_height)};
        const float py_of[2] = {y0 + v_of[0] * (y1 - y0), y0 + v_of[1] * (y1 - y0)};
        // Window y of the sample, from the bottom: H - (row + 0.5) / n.
        const float fy_of[2] = {
            static_cast<float>(height) - (static_cast<float>(lower) + 0.5f) / static_cast<float>(n),
            static_cast<float>(height) - (static_cast<float>(upper) + 0.5f) / static_cast<float>(n)};
        for (std::size_t lane = 0; lane < lanes; ++lane) {
          const std::size_t up = (lane >> 1) & 1;
          row.v[lane] = v_of[up];
          row.py[lane] = py_of[up];
          row.fy[lane] = fy_of[up];
        }
        evaluator.run(batch, out);
        // Box filter: each sample adds to its pixel, in a fixed order. The rows of this quad
        // row within the unit's two pixel rows (a sample row past the image is dropped).
        const std::size_t pixel_row[2] = {lower < sample_height ? lower / n - unit * 2 : 2,
                                          upper < sample_height ? upper / n - unit * 2 : 2};
        for (std::size_t lane = 0; lane < lanes; ++lane) {
          const std::size_t y = pixel_row[(lane >> 1) & 1];
          const std::uint32_t x = layout.column[lane];
          if (y > 1 || x == QuadLayout::kOutside) continue;
          float* pixel = &accumulator[(y * width + x) * channels];
          if (!names.empty()) {
            for (std::size_t c = 0; c < channels; ++c) pixel[c] += row.named[c][lane] * weight;
            continue;
          }
          pixel[0] += row.r[lane] * weight;
          pixel[1] += row.g[lane] * weight;
          pixel[2] += row.b[lane] * weight;
          pixel[3] += row.a[lane] * row.opacity[lane] * weight;
        }
      }
      for (std::size_t y = 0; y < 2 && unit * 2 + y < first_row + rows; ++y)
        std::copy_n(&accumulator[y * width * channels], width * channels,
                    &image.pixels[(unit * 2 + y - first_row) * width * channels]);
    }
  });
}

}  // namespace

}  // namespace proctex::texture
