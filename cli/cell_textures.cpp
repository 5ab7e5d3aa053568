#include "cli/cell_textures.h"

#include <algorithm>

#include "proctex/base/error.h"
#include "proctex/base/parallel.h"
#include "proctex/base/transform.h"
#include "proctex/texture/evaluator.h"
#include "proctex/vm/parameter_values.h"

namespace proctex::cli {
namespace {

constexpr std::size_t kChunk = 256;

// Runs the texture over the cells in chunks; `fill` receives each chunk's outputs.
template <class Fill>
void shade_cells(const texture::Texture& texture, const surface::CellGraph& cells, int threads,
                 bool want_direction, Fill&& fill) {
  const vm::ParameterValues parameters(texture.executable());
  parallel_for_chunks(cells.size(), kChunk, threads, [&](std::size_t begin, std::size_t end) {
    texture::Evaluator evaluator(texture, parameters, {});
    const std::size_t n = end - begin;
    std::vector<float> planes(13 * n);
    float* p[3] = {planes.data(), planes.data() + n, planes.data() + 2 * n};
    float* nn[3] = {p[2] + n, p[2] + 2 * n, p[2] + 3 * n};
    float* color[4] = {nn[2] + n, nn[2] + 2 * n, nn[2] + 3 * n, nn[2] + 4 * n};
    float* dir[3] = {color[3] + n, color[3] + 2 * n, color[3] + 3 * n};
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) {
        p[c][i] = cells.sites[begin + i].position[c];
        nn[c][i] = cells.normals[begin + i][c];
      }
    vm::ShadingBatch batch;
    batch.count = n;
    for (int c = 0; c < 3; ++c) batch.P[c] = p[c], batch.N[c] = nn[c];
    vm::OutputBatch out;
    for (int c = 0; c < 4; ++c) out.color[c] = color[c];
    if (want_direction) out.other.push_back({"direction", {dir[0], dir[1], dir[2]}});
    evaluator.run(batch, out);
    fill(begin, n, color, dir);
  });
}

}  // namespace

std::vector<float> luminance_at_cells(const texture::Texture& texture, const surface::CellGraph& cells,
                                      int threads) {
  std::vector<float> out(cells.size());
  shade_cells(texture, cells, threads, false, [&](std::size_t begin, std::size_t n, float* const* color, float* const*) {
    for (std::size_t i = 0; i < n; ++i)
      out[begin + i] = 0.2126f * color[0][i] + 0.7152f * color[1][i] + 0.0722f * color[2][i];
  });
  return out;
}

void check_direction_output(const texture::Texture& texture) {
  bool found = false;
  for (const auto& output : texture.program().outputs) found = found || (output.name == "direction" && output.regs.size() == 3);
  if (!found)
    throw UserError(texture.file_name() + ": a direction field needs the texture to write `out vec3 direction;`");
}

std::vector<Vec3f> direction_at_cells(const texture::Texture& texture, const surface::CellGraph& cells,
                                      int threads) {
  check_direction_output(texture);
  std::vector<Vec3f> out(cells.size());
  shade_cells(texture, cells, threads, true, [&](std::size_t begin, std::size_t n, float* const*, float* const* dir) {
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3f d{{dir[0][i], dir[1][i], dir[2][i]}};
      const Vec3f normal = cells.normals[begin + i];
      out[begin + i] = normalize(d - normal * dot(d, normal));
    }
  });
  return out;
}

}  // namespace proctex::cli
