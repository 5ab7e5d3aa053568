#include "proctex/texture/points.h"

#include <algorithm>
#include <string>

#include "proctex/base/error.h"
#include "proctex/base/parallel.h"
#include "proctex/texture/evaluator.h"

namespace proctex::texture {

namespace {

// Evaluates the texture at the points: their colours into `colors`, and the float outputs
// `names` into `named` (one vector per name) when it is given.
void run_points(const Texture& texture, const vm::ParameterValues& parameters, const std::vector<std::array<float, 3>>& points,
                const PointOptions& options, const std::vector<std::string>& names,
                std::vector<std::array<float, 4>>& colors, std::vector<std::vector<float>>* named) {
  for (std::size_t i = 0; i < options.fields.size(); ++i) {
    const PointField& field = options.fields[i];
    for (std::size_t j = 0; j < i; ++j)
      if (options.fields[j].name == field.name)
        throw UserError("surface field '" + field.name + "' is given twice");
    if (field.values.size() != points.size())
      throw UserError("surface field '" + field.name + "' needs " + std::to_string(points.size()) +
                      " values (one per point), got " + std::to_string(field.values.size()));
  }
  if (!options.normals.empty() && options.normals.size() != points.size())
    throw UserError("the normals need one per point: " + std::to_string(points.size()) + ", got " +
                    std::to_string(options.normals.size()));
  if (!options.uvs.empty() && options.uvs.size() != points.size())
    throw UserError("the uv coordinates need one per point: " + std::to_string(points.size()) + ", got " +
                    std::to_string(options.uvs.size()));
  colors.assign(points.size(), {});
  if (named) named->assign(names.size(), std::vector<float>(points.size(), 0.0f));
  EvaluatorOptions evaluator_options;
  evaluator_options.max_iterations = options.max_iterations;
  evaluator_options.reference = options.reference;
  evaluator_options.time = options.time;
  constexpr std::size_t kChunk = 4096;
  parallel_for_chunks(points.size(), kChunk, options.threads, [&](std::size_t begin, std::size_t end) {
    Evaluator evaluator(texture, parameters, evaluator_options);
    const std::size_t count = end - begin;
    std::vector<float> planes(count * 13);
    float* x = planes.data();
    float* y = x + count;
    float* z = y + count;
    float* rgba[4] = {z + count, z + 2 * count, z + 3 * count, z + 4 * count};
    float* opacity = z + 5 * count;
    float* n[3] = {z + 6 * count, z + 7 * count, z + 8 * count};
    float* uv[2] = {z + 9 * count, z + 10 * count};
    for (std::size_t i = 0; i < count; ++i) {
      x[i] = points[begin + i][0];
      y[i] = points[begin + i][1];
      z[i] = points[begin + i][2];
    }
    vm::ShadingBatch batch;
    batch.count = count;
    batch.P[0] = x;
    batch.P[1] = y;
    batch.P[2] = z;
    batch.uv[0] = x;
    batch.uv[1] = y;
    if (!options.normals.empty()) {
      for (std::size_t i = 0; i < count; ++i)
        for (int a = 0; a < 3; ++a) n[a][i] = options.normals[begin + i][static_cast<std::size_t>(a)];
      for (int a = 0; a < 3; ++a) batch.N[a] = n[a];
    }
    if (!options.uvs.empty()) {
      for (std::size_t i = 0; i < count; ++i)
        for (int a = 0; a < 2; ++a) uv[a][i] = options.uvs[begin + i][static_cast<std::size_t>(a)];
      for (int a = 0; a < 2; ++a) batch.uv[a] = uv[a];
    }
    std::vector<vm::FieldInput> fields;
    for (const PointField& field : options.fields)
      fields.push_back({field.name, field.values.data() + begin});
    batch.fields = fields;
    vm::OutputBatch out;
    for (int c = 0; c < 4; ++c) out.color[c] = rgba[c];
    out.opacity = opacity;
    if (named)
      for (std::size_t k = 0; k < names.size(); ++k) out.other.push_back({names[k], {(*named)[k].data() + begin}});
    evaluator.run(batch, out);
    for (std::size_t i = 0; i < count; ++i)
      colors[begin + i] = {rgba[0][i], rgba[1][i], rgba[2][i], rgba[3][i] * opacity[i]};
  });
}

}  // namespace

std::vector<std::array<float, 4>> evaluate_points(const Texture& texture,
                                                  const vm::ParameterValues& parameters,
                                                  const std::vector<std::array<float, 3>>& points,
                                                  const PointOptions& options) {
  std::vector<std::array<float, 4>> colors;
  run_points(texture, parameters, points, options, {}, colors, nullptr);
  return colors;
}

std::vector<std::vector<float>> evaluate_point_outputs(const Texture& texture, const vm::ParameterValues& parameters,
                                                       const std::vector<std::array<float, 3>>& points,
                                                       const std::vector<std::string>& names,
                                                       const PointOptions& options) {
  for (const std::string& name : names) {
    const auto& outputs = texture.program().outputs;
    const auto found = std::find_if(outputs.begin(), outputs.end(), [&](const ir::Output& o) { return o.name == name; });
    if (found == outputs.end() || found->regs.size() != 1)
      throw UserError("the texture has no float output '" + name + "'");
  }
  std::vector<std::array<float, 4>> colors;
  std::vector<std::vector<float>> named;
  run_points(texture, parameters, points, options, names, colors, &named);
  return named;
}

}  // namespace proctex::texture
